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

/* A polygon's vertices mapped to the window, snapped and faced (and
 * with igl_prim_window_polygon, given the colours of the side shown),
 * the same on every thread: primitive_emit.c says how. */
int igl_prim_window_points(const struct igl_window_map *map, int backface,
                           int frontface, int twoside, long m,
                           const float *pos, size_t stride, int32_t *X,
                           int32_t *Y, double *Z, int *back);
int igl_prim_window_polygon(const struct igl_window_map *map, int backface,
                            int frontface, int twoside, long m,
                            const float *pos, const float *front,
                            const float *back_colors, size_t stride,
                            int32_t *X, int32_t *Y, double *Z,
                            float (*col)[4], int *back);

/* Polygon v[0..n-1] whose vertices were all left unlit, their normals
 * going to eye space with nm, lit on the drawing threads when it may go
 * there (primitive_emit.c's tests, then setup.c's): 1, or 0 when the
 * caller must light its vertices and emit it the usual way. */
int igl_prim_emit_unlit_polygon(struct igl_context *c, struct igl_window *w,
                                const struct igl_vertex *v, long n,
                                long flat, const float nm[3][3]);

/* ---- setup.c: polygons left to the drawing threads ------------------ */

/* Whether polygons begun now are likely to go to the drawing threads:
 * then their vertices' lighting may wait for them. */
int igl_prim_threads_take_polygons(struct igl_context *c);

/* Leaves polygon v[0..n-1] (no user clip planes, no depth cue) to the
 * drawing threads when the sink lets it: 1, or 0 when it must go the
 * usual way.  outside is its vertices' clip outcodes or'ed: 0 inside the
 * view volume, else it is clipped there (one-sided edges only). */
int igl_prim_defer_polygon(struct igl_context *c, struct igl_window *w,
                           const struct igl_sink *sink,
                           const struct igl_vertex *v, long n, long flat,
                           int twoside, int inclusive, unsigned outside);

/* The same for a polygon of unlit vertices, lit there (0 also when the
 * lighting setups are stale: then they must be lit as built). */
int igl_prim_defer_unlit_polygon(struct igl_context *c, struct igl_window *w,
                                 const struct igl_vertex *v, long n,
                                 long flat, int twoside,
                                 const float nm[3][3]);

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
