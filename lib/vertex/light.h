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

/* ---- lighting left for later ----
 * The primitive stage may keep a polygon's vertices unlit, with their
 * eye points and unit eye-space normals, and light them when the
 * polygon is drawn: here, or on a drawing thread from a copy.  They must
 * be lit from the setups (the lighting equation's terms) as they were
 * when the vertices were made.  Bindings and definitions only mark the
 * setups stale; igl_light_vertex, igl_light_needs_eye and igl_light_build
 * rebuild them.  So a caller holding unlit vertices lights them with
 * igl_light_vertex_as_built before it calls those while igl_light_built
 * says no. */

/* Whether the setups are built for the current bindings (both sides,
 * with two-sided lighting).  Asked before every vertex left unlit. */
static inline int igl_light_built(const struct igl_state *st)
{
    const struct igl_lighting *l = &st->light;
    return l->front_setup.valid &&
           (!l->front_setup.twoside || l->back_setup.valid);
}

/* igl_light_needs_eye of built setups, without building. */
static inline int igl_light_built_needs_eye(const struct igl_state *st)
{
    return st->light.front_setup.needs_eye;
}

/* Builds them if they are stale. */
void igl_light_build(struct igl_context *c, struct igl_state *st);

/* Lights one vertex as igl_light_vertex does, from the setups as last
 * built, stale or not. */
void igl_light_vertex_as_built(const struct igl_state *st, const float eye[3],
                               const float normal[3], float front[4],
                               float back[4]);

/* Copies the setups as last built into copy (16-byte aligned, room for
 * IGL_LIGHT_COPY_MOST bytes); returns the bytes written, a multiple of
 * 16.  The copy is plain bytes: it may be moved and read on any thread. */
size_t igl_light_copy(const struct igl_state *st, void *copy);

/* Whether the copy's lighting reads eye points (igl_light_needs_eye). */
int igl_light_copy_needs_eye(const void *copy);

/* The colour of the side shown of a vertex lit from a copy: back_shown
 * is whether two-sided lighting shows the polygon's back.  The bits
 * igl_light_vertex gives that side. */
void igl_light_copy_vertex(const void *copy, const float eye[3],
                           const float normal[3], int back_shown,
                           float out[4]);

#endif
