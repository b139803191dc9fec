/* SPDX-License-Identifier: MIT */
/*
 * primitive_emit.c - the primitive stage's last step: a finished
 * polygon, line segment or point is clipped (view volume, then the user
 * clip planes), mapped through the viewport to window coordinates, given
 * its fragment mode (flat colour, depth cue, line style phase) and
 * handed to the current sink (route.h): the framebuffer when drawing,
 * the selection stage when picking, selecting or feeding back.  Which
 * sink that is was decided when the mode began; nothing here asks.
 * Its last steps, the window mapping, snapping and facing, are
 * setup.c's, the same on every thread; a polygon inside the view volume
 * on its way to the framebuffer may have them done on the drawing
 * threads instead.
 */
#include "primitive.h"
#include "primitive_int.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "clip.h"
#include "cmap.h"
#include "fragment.h"
#include "light.h"
#include "raster.h"
#include "route.h"

/* depthcue(3G): a cued primitive takes its colours from its depth, so
 * it is drawn Gouraud from the cued vertex colours. */
static void cue(const struct igl_state *st, struct igl_raster_mode *m,
                double z, float c[4])
{
    if (st->depthcue) {
        igl_cmap_cue(st, m->index, z, c);
        m->flat = 0;
    }
}

/* Scratch slots for one polygon on its way to the sink. */
enum { SLOT_CLIP, SLOT_WINDOW };

/* Clips polygon v[0..n-1] with its front (and, two-sided, back) colours;
 * returns the clipped vertices and their count in *m, or NULL. */
static const struct igl_clip_vertex *clip_vertices(struct igl_context *c,
                                                   const struct igl_vertex *v,
                                                   long n, int twoside,
                                                   long *m)
{
    struct igl_clip_vertex *cv = igl_scratch(c, SLOT_CLIP,
                                             (size_t)n * sizeof *cv);
    if (!cv)
        return NULL;
    for (long i = 0; i < n; i++) {
        memcpy(cv[i].p, v[i].clip, sizeof cv[i].p);
        memcpy(cv[i].a, v[i].front, sizeof v[i].front);
        if (twoside)
            memcpy(cv[i].a + 4, v[i].back, sizeof v[i].back);
    }
    return igl_clip_polygon(&c->work.clip, cv, n, twoside ? 8 : 4, m);
}

/* Clips, projects, snaps, culls and routes one polygon.  flat is the
 * index of the vertex whose colour a flat-shaded polygon takes.  A
 * polygon inside the view volume (most of them) goes straight from its
 * vertices to the window, with no copy through the clipper. */
void igl_prim_emit_polygon(struct igl_context *c, struct igl_window *w,
                           const struct igl_vertex *v, long n, long flat,
                           int oldstyle)
{
    struct igl_state *st = &w->st;
    const struct igl_sink *sink = igl_route_sink(&c->route);
    int twoside = igl_light_enabled(st) && igl_light_twoside(c, st);
    int inclusive = oldstyle && st->oldpolygon;
    long m = n, least = inclusive ? 1 : 3;
    int inside = 1;
    const struct igl_clip_vertex *out = NULL;
    struct igl_raster_mode mode;
    struct igl_raster_polygon poly;
    struct igl_window_map map;
    int32_t *X, *Y;
    double *Z, planes[IGL_USER_CLIP_PLANES][4];
    float (*col)[4];
    int back, np = igl_prim_user_planes(c, st, planes);
    unsigned outside = 0, all_outside = ~0u;

    if (n < least || np < 0)
        return;
    for (long i = 0; i < n; i++)
        inside &= igl_clip_inside(v[i].clip);
    if (!inside) {
        if (sink->note_clip)
            for (long i = 0; i < n; i++)
                sink->note_clip(c, v[i].clip);
        for (long i = 0; i < n; i++) {
            unsigned code = igl_clip_outcode(v[i].clip);
            outside |= code;
            all_outside &= code;
        }
        if (all_outside)
            return;             /* outside one plane: nothing is left */
    }
    /* A polygon the view volume cuts is clipped on the threads too; an
     * old-style one (whose edges count) here. */
    if (!np && !st->depthcue && (inside || !inclusive) &&
        igl_prim_defer_polygon(c, w, sink, v, n, flat, twoside, inclusive,
                               outside))
        return;
    if (!inside || np) {
        out = clip_vertices(c, v, n, twoside, &m);
        if (out && np)
            out = igl_prim_user_clip_polygon(c, planes, np, out, m,
                                             twoside ? 8 : 4, &m);
        if (!out)
            return;
    }
    if (m < least || m > 0x7fffffffL / 2)
        return;
    /* one block: colours, then depths, then x and y (each aligned) */
    col = igl_scratch(c, SLOT_WINDOW,
                      (size_t)m * (sizeof *col + sizeof *Z + 2 * sizeof *X));
    if (!col)
        return;
    Z = (double *)(col + m);
    X = (int32_t *)(Z + m);
    Y = X + m;
    igl_viewport_map(st, &map);
    if (out ? !igl_prim_window_polygon(&map, st->backface, st->frontface,
                                       twoside, m, out[0].p, out[0].a,
                                       out[0].a + 4, sizeof *out, X, Y, Z,
                                       col, &back)
            : !igl_prim_window_polygon(&map, st->backface, st->frontface,
                                       twoside, m, v[0].clip, v[0].front,
                                       v[0].back, sizeof *v, X, Y, Z, col,
                                       &back))
        return;
    igl_fragment_mode(c, w, &mode, 1, inclusive);
    memcpy(mode.flat_color, back ? v[flat].back : v[flat].front,
           sizeof mode.flat_color);
    if (st->depthcue)
        for (long i = 0; i < m; i++)
            cue(st, &mode, Z[i], col[i]);
    poly.n = (int)m;
    poly.X = X;
    poly.Y = Y;
    poly.z = Z;
    poly.color = (const float (*)[4])col;
    sink->polygon(c, w, &mode, &poly);
}

/* Unlit vertices (primitive.c) are lit on the drawing threads only when
 * their polygon would be left there whole: inside the view volume, no
 * user clip planes, no depth cue (igl_prim_emit_polygon's tests). */
int igl_prim_emit_unlit_polygon(struct igl_context *c, struct igl_window *w,
                                const struct igl_vertex *v, long n,
                                long flat, const float nm[3][3])
{
    struct igl_state *st = &w->st;
    double planes[IGL_USER_CLIP_PLANES][4];
    if (n < 3 || st->depthcue || igl_prim_user_planes(c, st, planes) != 0)
        return 0;
    for (long i = 0; i < n; i++)
        if (!igl_clip_inside(v[i].clip))
            return 0;
    return igl_prim_defer_unlit_polygon(c, w, v, n, flat,
                                        igl_light_enabled(st) &&
                                        igl_light_twoside(c, st), nm);
}

/* The line style's phase for a segment from clip position a to b: it
 * starts where the segment does, even when clipping moved its first end,
 * and with resetls(FALSE) continues from the previous segment
 * (resetls(3G)), which then counts this segment's pixels.  (Its ends are
 * divided by w, not multiplied by 1/w as igl_window_map_point does: the
 * phase counts whole pixels, and a last-bit difference could move one.) */
static void style_phase(struct igl_state *st, struct igl_raster_mode *m,
                        const struct igl_window_map *map, const float a[4],
                        const float b[4])
{
    double pa[2], pb[2], n;
    if (!(a[3] > 0) || !(b[3] > 0)) {
        st->ls_phase = 0;
        return;
    }
    pa[0] = map->cx + a[0] / a[3] * map->hx;
    pa[1] = map->cy + a[1] / a[3] * map->hy;
    pb[0] = map->cx + b[0] / b[3] * map->hx;
    pb[1] = map->cy + b[1] / b[3] * map->hy;
    m->ls_origin_set = 1;
    m->ls_origin[0] = pa[0];
    m->ls_origin[1] = pa[1];
    m->lsbackup = st->lsbackup;
    if (st->resetls)
        return;
    m->ls_phase = st->ls_phase;
    /* the segment's pixels, both ends included, the count of its walk */
    n = fmax(fabs(floor(pb[0]) - floor(pa[0])),
             fabs(floor(pb[1]) - floor(pa[1]))) + 1.0;
    st->ls_phase = isfinite(n) && n < 1e15
        ? (st->ls_phase + (int64_t)n) % (16 * (int64_t)m->lsrepeat) : 0;
}

void igl_prim_emit_line(struct igl_context *c, struct igl_window *w,
                        const struct igl_vertex *a,
                        const struct igl_vertex *b)
{
    struct igl_state *st = &w->st;
    const struct igl_sink *sink = igl_route_sink(&c->route);
    struct igl_clip_vertex ca, cb;
    struct igl_raster_mode mode;
    struct igl_window_map map;
    double wa[3], wb[3];
    memcpy(ca.p, a->clip, sizeof ca.p);
    memcpy(ca.a, a->front, sizeof a->front);
    memcpy(cb.p, b->clip, sizeof cb.p);
    memcpy(cb.a, b->front, sizeof b->front);
    if (sink->note_clip) {
        sink->note_clip(c, a->clip);
        sink->note_clip(c, b->clip);
    }
    if (!igl_clip_line(&ca, &cb, 4))
        return;
    {
        double planes[IGL_USER_CLIP_PLANES][4];
        int np = igl_prim_user_planes(c, st, planes);
        if (np < 0 || (np && !igl_prim_user_clip_line(planes, np, &ca, &cb, 4)))
            return;
    }
    igl_viewport_map(st, &map);
    igl_window_map_point(&map, ca.p, wa);
    igl_window_map_point(&map, cb.p, wb);
    igl_fragment_mode(c, w, &mode, 0, 0);
    if (mode.lsrepeat > 0)
        style_phase(st, &mode, &map, a->clip, b->clip);
    /* shademodel(3G): a flat line segment takes its second vertex's
     * colour. */
    memcpy(mode.flat_color, b->front, sizeof mode.flat_color);
    cue(st, &mode, wa[2], ca.a);
    cue(st, &mode, wb[2], cb.a);
    {
        const float p[2][2] = { { (float)wa[0], (float)wa[1] },
                                { (float)wb[0], (float)wb[1] } };
        const double z[2] = { wa[2], wb[2] };
        const float *const col[2] = { ca.a, cb.a };
        sink->line(c, w, &mode, p, z, col);
    }
}

void igl_prim_emit_point(struct igl_context *c, struct igl_window *w,
                         const struct igl_vertex *v)
{
    struct igl_state *st = &w->st;
    const struct igl_sink *sink = igl_route_sink(&c->route);
    struct igl_raster_mode mode;
    struct igl_window_map map;
    float p[2], col[4];
    double win[3];
    if (sink->note_clip)
        sink->note_clip(c, v->clip);
    if (igl_clip_outcode(v->clip))
        return;
    {
        double planes[IGL_USER_CLIP_PLANES][4];
        int np = igl_prim_user_planes(c, st, planes);
        if (np < 0 || (np && !igl_prim_user_point_kept(planes, np, v->clip)))
            return;
    }
    igl_viewport_map(st, &map);
    igl_window_map_point(&map, v->clip, win);
    p[0] = (float)win[0];
    p[1] = (float)win[1];
    igl_fragment_mode(c, w, &mode, 0, 0);
    memcpy(mode.flat_color, v->front, sizeof mode.flat_color);
    memcpy(col, v->front, sizeof col);
    cue(st, &mode, win[2], col);
    sink->point(c, w, &mode, p, win[2], col);
}

/* ---- for the stages that draw pixels of their own (text) -------------- */

void igl_prim_window_coords(const struct igl_state *st, const float clip[4],
                            double out[3])
{
    struct igl_window_map map;
    igl_viewport_map(st, &map);
    igl_window_map_point(&map, clip, out);
}
