/* SPDX-License-Identifier: MIT */
/*
 * primitive_int.h - the vertex and primitive stage's steps that
 * primitive_shapes.c builds its shapes from; nothing outside those two
 * files includes it.
 */
#ifndef IGL_PRIMITIVE_INT_H
#define IGL_PRIMITIVE_INT_H

#include "context.h"

/* Opens primitive prim in the assembly (bgnpolygon and friends). */
void igl_prim_start(struct igl_state *st, enum igl_primitive prim);

/* Ends the open primitive, drawing what it still holds. */
void igl_prim_finish(struct igl_context *c, struct igl_window *w);

/* Transforms and colours one vertex (a pending normal stays pending). */
void igl_prim_make_vertex(struct igl_context *c, struct igl_state *st,
                          const float obj[4], struct igl_vertex *v);

/* Appends the open polygon's next vertex. */
void igl_prim_polygon_vertex(struct igl_context *c, struct igl_state *st,
                             const float obj[4]);

/* Clips and draws one line segment or one point. */
void igl_prim_emit_line(struct igl_context *c, struct igl_window *w,
                        const struct igl_vertex *a,
                        const struct igl_vertex *b);
void igl_prim_emit_point(struct igl_context *c, struct igl_window *w,
                         const struct igl_vertex *v);

#endif
