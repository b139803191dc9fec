/* SPDX-License-Identifier: MIT */
/*
 * primitive_int.h - the vertex and primitive stage's steps that
 * primitive_shapes.c builds its shapes from, the last step
 * (primitive_emit.c) and the user clip planes of primitive_modes.c;
 * nothing outside the stage's files includes it.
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

/* primitive_emit.c: clips one polygon, line segment or point, maps it
 * to the window and hands it to the current sink (route.h).  flat is the
 * polygon's vertex whose colour flat shading takes. */
void igl_prim_emit_polygon(struct igl_context *c, struct igl_window *w,
                           const struct igl_vertex *v, long n, long flat,
                           int oldstyle);
void igl_prim_emit_line(struct igl_context *c, struct igl_window *w,
                        const struct igl_vertex *a,
                        const struct igl_vertex *b);
void igl_prim_emit_point(struct igl_context *c, struct igl_window *w,
                         const struct igl_vertex *v);

/* ---- user_clip.c: the user clip planes ------------------------------ */

/* The enabled user clip planes in clip space, in planes; their count, or
 * -1 when the projection cannot be inverted (nothing is drawn).  The
 * projection's inverse is kept in c->work while the projection stays. */
int igl_prim_user_planes(struct igl_context *c, const struct igl_state *st,
                         double planes[IGL_USER_CLIP_PLANES][4]);

/* Whether clip-space point p is on the kept side of every plane. */
int igl_prim_user_point_kept(const double planes[][4], int np,
                             const float p[4]);

/* Clips polygon in[0..n-1] by the planes; the result (in scratch slots
 * 2 and 3, or in itself) with its count in *nout, or NULL. */
const struct igl_clip_vertex *
igl_prim_user_clip_polygon(struct igl_context *c, const double planes[][4],
                           int np, const struct igl_clip_vertex *in, long n,
                           int nattr, long *nout);

/* Clips segment a-b in place by the planes; 0 when nothing is left. */
int igl_prim_user_clip_line(const double planes[][4], int np,
                            struct igl_clip_vertex *a,
                            struct igl_clip_vertex *b, int nattr);

#endif
