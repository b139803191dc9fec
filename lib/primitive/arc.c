/* SPDX-License-Identifier: MIT */
/*
 * arc.c - arcs, screen boxes, shaded polygons (splf), bounding boxes
 * (bbox2), screenspace and the screen-to-world mapping (mapw, mapw2).
 *
 * Everything here is drawn by handing vertices to the primitive stage
 * (bgnline / bgnpolygon), so clipping, colour-map mode, write masks,
 * patterns, picking and feedback apply as to any other primitive.
 */
#include "arc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "color.h"
#include "matrix.h"
#include "object.h"
#include "ops.h"
#include "primitive.h"

#define PI 3.14159265358979323846

/* arc(3G): counter-clockwise from start to end, in tenths of degrees; an
 * arc from 100 to 50 is almost a full circle.  Equal angles draw nothing;
 * a sweep that is a non-zero multiple of 3600 is a full circle. */
static double sweep_tenths(float start, float end)
{
    double d = (double)end - (double)start;
    double s;
    if (!isfinite(d) || d == 0)
        return 0;
    s = fmod(d, 3600.0);
    if (s < 0)
        s += 3600.0;
    return s == 0 ? 3600.0 : s;
}

/* Segments for a sweep: IGL_ARC_SEGMENTS per full turn, at least one. */
static int arc_segments(double sweep)
{
    int n = (int)ceil(IGL_ARC_SEGMENTS * sweep / 3600.0);
    return n < 1 ? 1 : n;
}

/* A point of the ellipse with radii rx, ry (a circle when equal) at
 * the angle, measured as arc(3G) measures it: from the +x axis. */
static void arc_vertex(struct igl_context *c, float x, float y, float rx,
                       float ry, double tenths)
{
    double a = tenths * PI / 1800.0;
    igl_prim_vertex(c, (float)(x + rx * cos(a)), (float)(y + ry * sin(a)),
                    0, 1);
}

static void draw_arc(struct igl_context *c, const char *call, float x,
                     float y, float rx, float ry, float start, float end,
                     int filled)
{
    struct igl_window *w = igl_prim_idle_window(c, call);
    double sweep = sweep_tenths(start, end);
    int n, full;
    if (!w || sweep == 0)
        return;
    n = arc_segments(sweep);
    full = sweep >= 3600.0;
    if (filled) {
        /* A pie slice: the centre, then the arc (a circle has no centre
         * vertex). */
        igl_prim_begin(c, IGL_PRIM_POLYGON);
        if (!full)
            igl_prim_vertex(c, x, y, 0, 1);
        for (int i = 0; i < (full ? n : n + 1); i++)
            arc_vertex(c, x, y, rx, ry, start + sweep * i / n);
        igl_prim_end(c, IGL_PRIM_POLYGON);
    } else {
        igl_prim_begin(c, full ? IGL_PRIM_CLOSEDLINE : IGL_PRIM_LINE);
        for (int i = 0; i < (full ? n : n + 1); i++)
            arc_vertex(c, x, y, rx, ry, start + sweep * i / n);
        igl_prim_end(c, full ? IGL_PRIM_CLOSEDLINE : IGL_PRIM_LINE);
    }
}

void igl_arc_arc(struct igl_context *c, float x, float y, float r,
                 float start, float end)
{
    draw_arc(c, "arc", x, y, r, r, start, end, 0);
}

void igl_arc_arcf(struct igl_context *c, float x, float y, float r,
                  float start, float end)
{
    draw_arc(c, "arcf", x, y, r, r, start, end, 1);
}

/* arcx and arcxf (SGI's libgl, not in gl.h): arc and arcf of an ellipse
 * whose axes lie along x and y, with radii rx and ry. */
void igl_arc_arcx(struct igl_context *c, float x, float y, float rx,
                  float ry, float start, float end)
{
    draw_arc(c, "arcx", x, y, rx, ry, start, end, 0);
}

void igl_arc_arcxf(struct igl_context *c, float x, float y, float rx,
                   float ry, float start, float end)
{
    draw_arc(c, "arcxf", x, y, rx, ry, start, end, 1);
}

/* sbox and sboxf are the 4D's fast screen-aligned rectangles: here they
 * are rect and rectf (the speed difference does not exist in software). */
void igl_arc_sbox(struct igl_context *c, float x1, float y1, float x2,
                  float y2)
{
    igl_prim_rect(c, x1, y1, x2, y2);
}

void igl_arc_sboxf(struct igl_context *c, float x1, float y1, float x2,
                   float y2)
{
    igl_prim_rectf(c, x1, y1, x2, y2);
}

/* splf(3G): a Gouraud-shaded polygon with a colour index per vertex; the
 * graphics position ends on the first point.  The current colour is
 * left as it was. */
void igl_arc_splf(struct igl_context *c, const float *xyzi, long nfloats)
{
    struct igl_window *w = igl_prim_idle_window(c, "splf");
    long n = nfloats / 4;
    float color[4];
    long index;
    enum igl_last_attribute last;
    if (!w || !xyzi || n < 1)
        return;
    if (w->config.rgb)
        igl_warn(c, "splf", "colour indices in an RGB window; drawn in the "
                 "current colour");
    memcpy(color, w->st.color, sizeof color);
    index = w->st.color_index;
    last = w->st.last_attribute;
    /* An old-style polygon, like polf: pmv, pdr ..., pclos. */
    for (long i = 0; i < n; i++) {
        const float *v = xyzi + 4 * i;
        if (!w->config.rgb)
            igl_color_index(c, (long)v[3]);
        w->st.last_attribute = IGL_LAST_COLOR;
        if (i == 0)
            igl_prim_pmv(c, v[0], v[1], v[2]);
        else
            igl_prim_pdr(c, v[0], v[1], v[2]);
    }
    igl_prim_pclos(c);
    memcpy(w->st.color, color, sizeof color);
    w->st.color_index = index;
    w->st.last_attribute = last;
    memcpy(w->st.cpos, xyzi, sizeof w->st.cpos);
}

/* bbox2(3G): inside an object, the rest of the object is skipped when the
 * box lies wholly outside the viewport, or is smaller than xmin by ymin
 * pixels in both directions.  A box that reaches behind the eye is never
 * culled. */
void igl_arc_bbox2(struct igl_context *c, float xmin, float ymin, float x1,
                   float y1, float x2, float y2)
{
    struct igl_window *w = igl_window_for(c, "bbox2");
    const float corner[4][4] = { { x1, y1, 0, 1 }, { x2, y1, 0, 1 },
                                 { x2, y2, 0, 1 }, { x1, y2, 0, 1 } };
    double lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
    const struct igl_rect *v;
    if (!w)
        return;
    if (c->objects.replay_depth == 0)
        return;                 /* outside an object there is no "rest" */
    igl_matrix_update(&w->st.m);
    for (int i = 0; i < 4; i++) {
        float p[4];
        double s[3];
        igl_mat4_apply((const float (*)[4])w->st.m.object_to_clip, corner[i],
                       p);
        if (!(p[3] > 0) || !isfinite(p[0]) || !isfinite(p[1]))
            return;
        igl_prim_window_coords(&w->st, p, s);
        for (int k = 0; k < 2; k++) {
            lo[k] = fmin(lo[k], s[k]);
            hi[k] = fmax(hi[k], s[k]);
        }
    }
    v = &w->st.viewport;
    if (hi[0] < v->left || lo[0] > v->right + 1.0 || hi[1] < v->bottom ||
        lo[1] > v->top + 1.0 ||
        (hi[0] - lo[0] < xmin && hi[1] - lo[1] < ymin))
        c->bbox_culled = 1;
}

/* ---- immediate-mode calls ---------------------------------------------- */

void screenspace(void)
{
    struct igl_context *c = igl_context();
    long x, y;
    if (c->objects.recording) {
        igl_warn(c, "screenspace", "available only in immediate mode "
                 "(ignored)");
        return;
    }
    if (!igl_window_for(c, "screenspace"))
        return;
    /* screenspace(3G), with the IRIS-4D's 1280 x 1024 screen in place of
     * GL2's 1024 x 768. */
    getorigin(&x, &y);
    viewport((Screencoord)-x, (Screencoord)(XMAXSCREEN - x),
             (Screencoord)-y, (Screencoord)(YMAXSCREEN - y));
    ortho2(-0.5f, XMAXSCREEN + 0.5f, -0.5f, YMAXSCREEN + 0.5f);
}

/* The object-space points at NDC depths -1 and +1 under window pixel
 * (sx, sy), after running the viewing object vobj on a copy of the
 * current matrices and viewport.  0 on success. */
static int unproject(struct igl_context *c, const char *call, Object vobj,
                     Screencoord sx, Screencoord sy, double near[3],
                     double far[3])
{
    struct igl_window *w = igl_window_for(c, call);
    struct igl_matrices saved_m;
    struct igl_rect saved_vp, saved_stack[IGL_VIEWPORT_STACK_DEPTH];
    int saved_depth;
    struct igl_window_map map;
    double inv[4][4], ndc[2];
    int ok;
    if (!w)
        return -1;
    if (c->objects.recording) {
        igl_warn(c, call, "available only in immediate mode (ignored)");
        return -1;
    }
    saved_m = w->st.m;
    saved_vp = w->st.viewport;
    memcpy(saved_stack, w->st.viewport_stack, sizeof saved_stack);
    saved_depth = w->st.viewport_depth;
    if (igl_object_find(c, vobj))
        igl_object_call(c, vobj);
    else
        igl_warn(c, call, "viewing object %ld does not exist; the current "
                 "matrices are used", (long)vobj);
    igl_matrix_update(&w->st.m);
    igl_viewport_map(&w->st, &map);
    ok = igl_mat4_invert(inv, (const float (*)[4])w->st.m.object_to_clip);
    w->st.m = saved_m;
    w->st.viewport = saved_vp;
    memcpy(w->st.viewport_stack, saved_stack, sizeof saved_stack);
    w->st.viewport_depth = saved_depth;
    if (ok < 0) {
        igl_warn(c, call, "the viewing matrices are singular (no result)");
        return -1;
    }
    /* Pixel sx's centre is at window coordinate sx + 0.5. */
    ndc[0] = (sx + 0.5 - map.cx) / map.hx;
    ndc[1] = (sy + 0.5 - map.cy) / map.hy;
    for (int e = 0; e < 2; e++) {
        double p[4] = { ndc[0], ndc[1], e ? 1.0 : -1.0, 1.0 }, q[4];
        double *out = e ? far : near;
        for (int j = 0; j < 4; j++)
            q[j] = p[0] * inv[0][j] + p[1] * inv[1][j] + p[2] * inv[2][j] +
                   p[3] * inv[3][j];
        for (int k = 0; k < 3; k++)
            out[k] = q[3] != 0 ? q[k] / q[3] : q[k];
    }
    return 0;
}

void mapw(Object vobj, Screencoord sx, Screencoord sy, Coord *wx1,
          Coord *wy1, Coord *wz1, Coord *wx2, Coord *wy2, Coord *wz2)
{
    double a[3], b[3];
    if (unproject(igl_context(), "mapw", vobj, sx, sy, a, b) < 0)
        return;
    if (wx1) *wx1 = (Coord)a[0];
    if (wy1) *wy1 = (Coord)a[1];
    if (wz1) *wz1 = (Coord)a[2];
    if (wx2) *wx2 = (Coord)b[0];
    if (wy2) *wy2 = (Coord)b[1];
    if (wz2) *wz2 = (Coord)b[2];
}

/* mapw2: the world point in the plane z = 0 under the pixel (for the
 * usual ortho2 view, where the line is parallel to z, its x and y). */
void mapw2(Object vobj, Screencoord sx, Screencoord sy, Coord *wx, Coord *wy)
{
    double a[3], b[3], t = 0;
    if (unproject(igl_context(), "mapw2", vobj, sx, sy, a, b) < 0)
        return;
    if (b[2] != a[2])
        t = -a[2] / (b[2] - a[2]);
    if (wx) *wx = (Coord)(a[0] + t * (b[0] - a[0]));
    if (wy) *wy = (Coord)(a[1] + t * (b[1] - a[1]));
}

/* ---- entry points (recorded) ------------------------------------------- */

#define ARC_FORM(name, code, T)                                             \
    void name(T x, T y, T r, Angle s, Angle e)                              \
    {                                                                       \
        const float v[5] = { (float)x, (float)y, (float)r, s, e };          \
        igl_submit_floats(code, 5, v);                                          \
    }
ARC_FORM(arc, IGL_OP_ARC, Coord)
ARC_FORM(arci, IGL_OP_ARC, Icoord)
ARC_FORM(arcs, IGL_OP_ARC, Scoord)
ARC_FORM(arcf, IGL_OP_ARCF, Coord)
ARC_FORM(arcfi, IGL_OP_ARCF, Icoord)
ARC_FORM(arcfs, IGL_OP_ARCF, Scoord)

#define ARCX_FORM(name, code, T)                                            \
    void name(T x, T y, T rx, T ry, Angle s, Angle e)                       \
    {                                                                       \
        const float v[6] = { (float)x, (float)y, (float)rx, (float)ry,      \
                             s, e };                                        \
        igl_submit_floats(code, 6, v);                                      \
    }
ARCX_FORM(arcx, IGL_OP_ARCX, Coord)
ARCX_FORM(arcxi, IGL_OP_ARCX, Icoord)
ARCX_FORM(arcxs, IGL_OP_ARCX, Scoord)
ARCX_FORM(arcxf, IGL_OP_ARCXF, Coord)
ARCX_FORM(arcxfi, IGL_OP_ARCXF, Icoord)
ARCX_FORM(arcxfs, IGL_OP_ARCXF, Scoord)

#define BOX_FORM(name, code, T)                                             \
    void name(T x1, T y1, T x2, T y2)                                       \
    {                                                                       \
        const float v[4] = { (float)x1, (float)y1, (float)x2, (float)y2 };  \
        igl_submit_floats(code, 4, v);                                          \
    }
BOX_FORM(sbox, IGL_OP_SBOX, Coord)
BOX_FORM(sboxi, IGL_OP_SBOX, Icoord)
BOX_FORM(sboxs, IGL_OP_SBOX, Scoord)
BOX_FORM(sboxf, IGL_OP_SBOXF, Coord)
BOX_FORM(sboxfi, IGL_OP_SBOXF, Icoord)
BOX_FORM(sboxfs, IGL_OP_SBOXF, Scoord)

#define BBOX_FORM(name, T)                                                  \
    void name(Screencoord xmin, Screencoord ymin, T x1, T y1, T x2, T y2)   \
    {                                                                       \
        const float v[6] = { xmin, ymin, (float)x1, (float)y1, (float)x2,   \
                             (float)y2 };                                   \
        igl_submit_floats(IGL_OP_BBOX2, 6, v);                                  \
    }
BBOX_FORM(bbox2, Coord)
BBOX_FORM(bbox2i, Icoord)
BBOX_FORM(bbox2s, Scoord)

/* splf's points and indices packed as x, y, z, index per vertex. */
#define SPLF_FORM(name, T, dim)                                             \
    void name(long n, const T p[][dim], const Colorindex ind[])             \
    {                                                                       \
        struct igl_context *c = igl_context();                             \
        float *v;                                                           \
        if (n <= 0 || !p || !ind) {                                         \
            igl_warn(c, #name, "no points (ignored)");                      \
            return;                                                         \
        }                                                                   \
        if ((size_t)n > (size_t)-1 / (4 * sizeof *v) ||                     \
            !(v = malloc(sizeof *v * 4 * (size_t)n))) {                                                           \
            igl_warn(c, #name, "out of memory (ignored)");                  \
            return;                                                         \
        }                                                                   \
        for (long i = 0; i < n; i++) {                                      \
            v[4 * i] = (float)p[i][0];                                      \
            v[4 * i + 1] = (float)p[i][1];                                  \
            v[4 * i + 2] = dim == 3 ? (float)p[i][dim - 1] : 0.0f;          \
            v[4 * i + 3] = ind[i];                                          \
        }                                                                   \
        igl_submit_ints(IGL_OP_SPLF, 0, NULL, v, 4 * n);                    \
        free(v);                                                            \
    }
SPLF_FORM(splf, Coord, 3)
SPLF_FORM(splfi, Icoord, 3)
SPLF_FORM(splfs, Scoord, 3)
SPLF_FORM(splf2, Coord, 2)
SPLF_FORM(splf2i, Icoord, 2)
SPLF_FORM(splf2s, Scoord, 2)
