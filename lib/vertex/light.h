/* SPDX-License-Identifier: MIT */
/*
 * light.h - the lighting stage: lmdef tables, lmbind/lmcolor, and the
 * thesis's lighting equation evaluated per vertex.
 */
#ifndef IGL_LIGHT_H
#define IGL_LIGHT_H

#include "context.h"
#include "light_state.h"

/* ops (see ops.def) */
void igl_light_lmdef(struct igl_context *c, long deftype, long index,
                     const float *props, long np);
void igl_light_lmbind(struct igl_context *c, long target, long index);
void igl_light_lmcolor(struct igl_context *c, long mode);

/* How many floats of props lmdef will read: up to and including the
 * LMNULL that ends the list, never more than np when np > 0. */
long igl_light_props_length(long deftype, const float *props, long np);

void igl_light_state_init(struct igl_lighting *l);

/* True when vertices are lit: MVIEWING with a material and an lmodel
 * other than 0 bound (lmbind(3G)). */
static inline int igl_light_enabled(const struct igl_state *st)
{
    return st->m.mode == MVIEWING && st->light.material != 0 &&
           st->light.lmodel != 0;
}

/* lmcolor: a colour command while lighting is on may change the bound
 * material instead of the current colour.  Returns 1 if it did (or was
 * ignored by LMC_NULL), 0 if the colour is the current colour. */
int igl_light_color_command(struct igl_context *c, struct igl_state *st,
                            const float rgba[4]);

/* Lights one vertex: eye-space position and unit normal in, clamped
 * front colour (and back colour, when two-sided lighting is on) out. */
void igl_light_vertex(struct igl_context *c, struct igl_state *st,
                      const float eye[3], const float normal[3],
                      float front[4], float back[4]);

/* Whether lighting reads the vertices' eye-space positions (a local
 * light or a local viewer); otherwise igl_light_vertex ignores eye. */
int igl_light_needs_eye(struct igl_context *c, struct igl_state *st);

/* Whether the bound lighting model asks for two-sided lighting. */
int igl_light_twoside(struct igl_context *c, const struct igl_state *st);

#endif
