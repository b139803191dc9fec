/* SPDX-License-Identifier: MIT */
/*
 * primitive_int.h - the vertex and primitive stage's steps that
 * primitive_shapes.c builds its shapes from, and the steps
 * primitive_modes.c adds to primitive.c's; nothing outside those three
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

/* ---- primitive_modes.c: user clip planes, polymode, the screen box -- */

/* The enabled user clip planes in clip space, in planes; their count, or
 * -1 when the projection cannot be inverted (nothing is drawn). */
int igl_prim_user_planes(const struct igl_state *st,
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

/* Whether polygons are filled (polymode PYM_FILL). */
int igl_prim_polymode_fills(const struct igl_state *st);

/* Draws snapped polygon p's edges or vertices as polymode says, with
 * the colours and flat colour fill has. */
void igl_prim_outline(struct igl_context *c, struct igl_window *w,
                      const struct igl_raster_target *t,
                      const struct igl_raster_mode *fill,
                      const struct igl_raster_polygon *p);

/* Grows the screen box (when tracking) by window pixels x0..x1, y0..y1. */
void igl_prim_scrbox_note(struct igl_window *w, double x0, double x1,
                          double y0, double y1);

#endif
