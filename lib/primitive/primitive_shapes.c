/* SPDX-License-Identifier: MIT */
/*
 * primitive_shapes.c - the primitives IRIS GL builds from a few numbers:
 * old-style polygons (pmv, pdr, pclos, polf, poly), rectangles, circles,
 * and move/draw lines and points.  Each becomes vertices of the
 * assembly in primitive.c, so it is lit, clipped and drawn as the same
 * shape made with bgnpolygon or bgnline would be.
 */
#include "primitive.h"
#include "primitive_int.h"

#include <math.h>
#include <string.h>

#include "matrix.h"

/* ---- old-style polygons (pmv, pdr, pclos, polf, rectf) ---------------- */

static void set_cpos(struct igl_state *st, float x, float y, float z)
{
    st->cpos[0] = x;
    st->cpos[1] = y;
    st->cpos[2] = z;
}

static void old_vertex(struct igl_context *c, struct igl_window *w, float x,
                       float y, float z)
{
    igl_prim_polygon_vertex(c, &w->st, x, y, z, 1.0f);
    set_cpos(&w->st, x, y, z);
}

void igl_prim_pmv(struct igl_context *c, float x, float y, float z)
{
    struct igl_window *w = igl_window_for(c, "pmv");
    if (!w)
        return;
    if (w->st.as.prim != IGL_PRIM_NONE) {
        igl_warn(c, "pmv", "%s was not closed; closed it first",
                 w->st.as.begun_by);
        igl_prim_finish(c, w);
    }
    igl_prim_start(&w->st, IGL_PRIM_OLDPOLYGON);
    old_vertex(c, w, x, y, z);
}

void igl_prim_pdr(struct igl_context *c, float x, float y, float z)
{
    struct igl_window *w = igl_window_for(c, "pdr");
    if (!w)
        return;
    if (w->st.as.prim != IGL_PRIM_OLDPOLYGON) {
        igl_warn(c, "pdr", "no polygon was started with pmv (ignored)");
        return;
    }
    old_vertex(c, w, x, y, z);
}

void igl_prim_rpmv(struct igl_context *c, float dx, float dy, float dz)
{
    struct igl_window *w = igl_window_for(c, "rpmv");
    if (w)
        igl_prim_pmv(c, w->st.cpos[0] + dx, w->st.cpos[1] + dy,
                     w->st.cpos[2] + dz);
}

void igl_prim_rpdr(struct igl_context *c, float dx, float dy, float dz)
{
    struct igl_window *w = igl_window_for(c, "rpdr");
    if (w)
        igl_prim_pdr(c, w->st.cpos[0] + dx, w->st.cpos[1] + dy,
                     w->st.cpos[2] + dz);
}

void igl_prim_pclos(struct igl_context *c)
{
    struct igl_window *w = igl_window_for(c, "pclos");
    if (!w)
        return;
    if (w->st.as.prim != IGL_PRIM_OLDPOLYGON) {
        igl_warn(c, "pclos", "no polygon was started with pmv (ignored)");
        return;
    }
    igl_prim_finish(c, w);
}

struct igl_window *igl_prim_idle_window(struct igl_context *c,
                                       const char *call)
{
    struct igl_window *w = igl_window_for(c, call);
    if (w && w->st.as.prim != IGL_PRIM_NONE) {
        igl_warn(c, call, "called inside %s (ignored)", w->st.as.begun_by);
        return NULL;
    }
    return w;
}

/* polf(3G): the vertices close automatically; afterwards the current
 * graphics position is the first vertex. */
static void filled_polygon(struct igl_context *c, struct igl_window *w,
                           const float *xyz, long n)
{
    igl_prim_start(&w->st, IGL_PRIM_OLDPOLYGON);
    for (long i = 0; i < n; i++)
        old_vertex(c, w, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    igl_prim_finish(c, w);
    if (n > 0)
        set_cpos(&w->st, xyz[0], xyz[1], xyz[2]);
}

void igl_prim_polf(struct igl_context *c, const float *xyz, long nfloats)
{
    struct igl_window *w = igl_prim_idle_window(c, "polf");
    if (w && xyz)
        filled_polygon(c, w, xyz, nfloats / 3);
}

static void outline(struct igl_context *c, struct igl_window *w,
                    const float *xyz, long n)
{
    igl_prim_start(&w->st, IGL_PRIM_CLOSEDLINE);
    for (long i = 0; i < n; i++)
        igl_prim_vertex(c, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], 1.0f);
    igl_prim_finish(c, w);
    if (n > 0)
        set_cpos(&w->st, xyz[0], xyz[1], xyz[2]);
}

void igl_prim_poly(struct igl_context *c, const float *xyz, long nfloats)
{
    struct igl_window *w = igl_prim_idle_window(c, "poly");
    if (w && xyz)
        outline(c, w, xyz, nfloats / 3);
}

/* rect and rectf lie in z = 0 and leave the graphics position at the
 * first corner (rectf(3G)). */
static void rect_corners(float out[12], float x1, float y1, float x2,
                         float y2)
{
    const float v[12] = { x1, y1, 0, x2, y1, 0, x2, y2, 0, x1, y2, 0 };
    memcpy(out, v, sizeof v);
}

static void rectangle(struct igl_context *c, const char *call, float x1,
                      float y1, float x2, float y2, int filled)
{
    struct igl_window *w = igl_prim_idle_window(c, call);
    float v[12];
    if (!w)
        return;
    rect_corners(v, x1, y1, x2, y2);
    if (filled)
        filled_polygon(c, w, v, 4);
    else
        outline(c, w, v, 4);
}

void igl_prim_rect(struct igl_context *c, float x1, float y1, float x2,
                   float y2)
{
    rectangle(c, "rect", x1, y1, x2, y2, 0);
}

void igl_prim_rectf(struct igl_context *c, float x1, float y1, float x2,
                    float y2)
{
    rectangle(c, "rectf", x1, y1, x2, y2, 1);
}

/* Circles are drawn as polygons fine enough to look round at any size. */
#define CIRCLE_SEGMENTS 96

static void circle_points(float *v, float x, float y, float r)
{
    for (int i = 0; i < CIRCLE_SEGMENTS; i++) {
        double a = 2.0 * 3.14159265358979323846 * i / CIRCLE_SEGMENTS;
        v[3 * i] = (float)(x + r * cos(a));
        v[3 * i + 1] = (float)(y + r * sin(a));
        v[3 * i + 2] = 0.0f;
    }
}

static void circle(struct igl_context *c, const char *call, float x, float y,
                   float r, int filled)
{
    struct igl_window *w = igl_prim_idle_window(c, call);
    float v[3 * CIRCLE_SEGMENTS];
    if (!w)
        return;
    circle_points(v, x, y, r);
    if (filled)
        filled_polygon(c, w, v, CIRCLE_SEGMENTS);
    else
        outline(c, w, v, CIRCLE_SEGMENTS);
    set_cpos(&w->st, x, y, 0);
}

void igl_prim_circ(struct igl_context *c, float x, float y, float r)
{
    circle(c, "circ", x, y, r, 0);
}

void igl_prim_circf(struct igl_context *c, float x, float y, float r)
{
    circle(c, "circf", x, y, r, 1);
}

/* ---- move/draw lines and points ---------------------------------------- */

void igl_prim_move(struct igl_context *c, float x, float y, float z)
{
    struct igl_window *w = igl_prim_idle_window(c, "move");
    if (w)
        set_cpos(&w->st, x, y, z);
}

void igl_prim_draw(struct igl_context *c, float x, float y, float z)
{
    struct igl_window *w = igl_prim_idle_window(c, "draw");
    float a[4], b[4] = { x, y, z, 1.0f };
    struct igl_vertex va, vb;
    if (!w)
        return;
    memcpy(a, w->st.cpos, sizeof w->st.cpos);
    a[3] = 1.0f;
    igl_prim_make_vertex(c, &w->st, a, &va);
    igl_prim_make_vertex(c, &w->st, b, &vb);
    igl_prim_emit_line(c, w, &va, &vb);
    set_cpos(&w->st, x, y, z);
}

void igl_prim_rmv(struct igl_context *c, float dx, float dy, float dz)
{
    struct igl_window *w = igl_prim_idle_window(c, "rmv");
    if (w)
        set_cpos(&w->st, w->st.cpos[0] + dx, w->st.cpos[1] + dy,
                 w->st.cpos[2] + dz);
}

void igl_prim_rdr(struct igl_context *c, float dx, float dy, float dz)
{
    struct igl_window *w = igl_prim_idle_window(c, "rdr");
    if (w)
        igl_prim_draw(c, w->st.cpos[0] + dx, w->st.cpos[1] + dy,
                      w->st.cpos[2] + dz);
}

void igl_prim_pnt(struct igl_context *c, float x, float y, float z)
{
    struct igl_window *w = igl_prim_idle_window(c, "pnt");
    float p[4] = { x, y, z, 1.0f };
    struct igl_vertex v;
    if (!w)
        return;
    igl_prim_make_vertex(c, &w->st, p, &v);
    igl_prim_emit_point(c, w, &v);
    set_cpos(&w->st, x, y, z);
}

/* ---- getgpos ------------------------------------------------------------ */

/* getgpos(3G): "the current graphics position after transformation by
 * the current matrix", all four homogeneous coordinates (with MVIEWING,
 * through both ModelView and Projection, as every vertex is). */
void getgpos(Coord *fx, Coord *fy, Coord *fz, Coord *fw)
{
    struct igl_window *w = igl_window_for(igl_context(), "getgpos");
    Coord *out[4] = { fx, fy, fz, fw };
    float r[4] = { 0, 0, 0, 0 };
    if (w) {
        const float *p = w->st.cpos;
        igl_matrix_update(&w->st.m);
        for (int j = 0; j < 4; j++)
            r[j] = (float)((double)p[0] * w->st.m.object_to_clip[0][j] +
                           (double)p[1] * w->st.m.object_to_clip[1][j] +
                           (double)p[2] * w->st.m.object_to_clip[2][j] +
                           w->st.m.object_to_clip[3][j]);
    }
    for (int j = 0; j < 4; j++)
        if (out[j])
            *out[j] = r[j];
}
