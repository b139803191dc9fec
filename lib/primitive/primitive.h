/* SPDX-License-Identifier: MIT */
/*
 * primitive.h - the vertex and primitive stage: vertices transformed and
 * lit, assembled into polygons, meshes, strips, lines and points, and
 * handed on through clipping to the rasterizer.
 */
#ifndef IGL_PRIMITIVE_H
#define IGL_PRIMITIVE_H

#include "context.h"

/* The viewport as the window mapping uses it (struct igl_window_map,
 * setup.h). */
void igl_viewport_map(const struct igl_state *st, struct igl_window_map *m);

/* Clip-space point p (w > 0) to window x, y (pixels) and z (z-buffer
 * units): the one viewport mapping every primitive goes through. */
static inline void igl_window_map_point(const struct igl_window_map *m,
                                        const float p[4], double out[3])
{
    double iw = 1.0 / p[3];
    out[0] = m->cx + p[0] * iw * m->hx;
    out[1] = m->cy + p[1] * iw * m->hy;
    out[2] = m->zn + (p[2] * iw + 1.0) * 0.5 * m->zspan;
}

/* The current window, unless none is open or a primitive is open (then
 * one warning naming call and NULL). */
struct igl_window *igl_prim_idle_window(struct igl_context *c,
                                        const char *call);

/* ---- the vertex calls' short way into an open polygon ---- */
/* The current window's state when a bgnpolygon polygon is open on it,
 * else NULL.  Then igl_prim_vertex would find the window and the polygon
 * and append the vertex; igl_prim_polygon_vertex appends it with the
 * same bits, without looking again (api_vertex.c's v2f, v3f, v4f). */
static inline struct igl_state *igl_prim_open_polygon(
    const struct igl_context *c)
{
    struct igl_window *w = c->cur;
    return w && w->st.as.prim == IGL_PRIM_POLYGON ? &w->st : NULL;
}

/* Appends the open polygon's next vertex (x, y, z, w): four values, not
 * an array (igl_mat4_apply_xyzw says why). */
void igl_prim_polygon_vertex(struct igl_context *c, struct igl_state *st,
                             float x, float y, float z, float w);
/* ---- end of the short way ---- */

/* ops (see ops.def) */
void igl_prim_begin(struct igl_context *c, long prim);
void igl_prim_polymode(struct igl_context *c, long mode);
void igl_prim_end(struct igl_context *c, long prim);
void igl_prim_swaptmesh(struct igl_context *c);
void igl_prim_vertex(struct igl_context *c, float x, float y, float z,
                     float w);
void igl_prim_normal(struct igl_context *c, float x, float y, float z);
void igl_prim_pmv(struct igl_context *c, float x, float y, float z);
void igl_prim_pdr(struct igl_context *c, float x, float y, float z);
void igl_prim_rpmv(struct igl_context *c, float dx, float dy, float dz);
void igl_prim_rpdr(struct igl_context *c, float dx, float dy, float dz);
void igl_prim_pclos(struct igl_context *c);
void igl_prim_polf(struct igl_context *c, const float *xyz, long nfloats);
void igl_prim_poly(struct igl_context *c, const float *xyz, long nfloats);
void igl_prim_rect(struct igl_context *c, float x1, float y1, float x2,
                   float y2);
void igl_prim_rectf(struct igl_context *c, float x1, float y1, float x2,
                    float y2);
void igl_prim_circ(struct igl_context *c, float x, float y, float r);
void igl_prim_circf(struct igl_context *c, float x, float y, float r);
void igl_prim_move(struct igl_context *c, float x, float y, float z);
void igl_prim_draw(struct igl_context *c, float x, float y, float z);
void igl_prim_rmv(struct igl_context *c, float dx, float dy, float dz);
void igl_prim_rdr(struct igl_context *c, float dx, float dy, float dz);
void igl_prim_pnt(struct igl_context *c, float x, float y, float z);

/* For stages that draw pixels of their own (text): a clip-space position
 * (w > 0) to window pixels and z-buffer units, through the viewport and
 * lsetdepth, as primitives are mapped. */
void igl_prim_window_coords(const struct igl_state *st, const float clip[4],
                            double out[3]);

#endif
