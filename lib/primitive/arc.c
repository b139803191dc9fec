/* SPDX-License-Identifier: MIT */
/*
 * arc.c - arcs, screen boxes, shaded polygons (splf) and bounding boxes
 * (bbox2): the handlers ops.def names (their entry points are in
 * dispatch/api_shapes.c; screenspace, mapw and mapw2 in mapw.c).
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
        c->route.bbox_culled = 1;
}
