/* SPDX-License-Identifier: MIT */
/*
 * primitive_emit.c - the primitive stage's last step: a finished
 * polygon, line segment or point is clipped (view volume, then the user
 * clip planes), mapped through the viewport to window coordinates, given
 * its fragment mode (flat colour, depth cue, line style phase) and
 * handed to the current sink (route.h): the framebuffer when drawing,
 * the selection stage when picking, selecting or feeding back.  Which
 * sink that is was decided when the mode began; nothing here asks.
 * A polygon inside the view volume on its way to the framebuffer may
 * have its last steps done on the drawing threads instead (bands.h):
 * the same function does them there as here.
 */
#include "primitive.h"
#include "primitive_int.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "bands.h"
#include "clip.h"
#include "cmap.h"
#include "fragment.h"
#include "light.h"
#include "raster.h"
#include "route.h"

void igl_viewport_map(const struct igl_state *st, struct igl_window_map *m)
{
    const struct igl_rect *v = &st->viewport;
    /* NDC -1..1 covers the pixel edges left .. right+1 (and reflected
     * when right < left, as the Personal Iris allowed). */
    m->cx = (v->left + v->right + 1) * 0.5;
    m->hx = (v->right - v->left + (v->right >= v->left ? 1 : -1)) * 0.5;
    m->cy = (v->bottom + v->top + 1) * 0.5;
    m->hy = (v->top - v->bottom + (v->top >= v->bottom ? 1 : -1)) * 0.5;
    m->zn = (double)st->znear;
    m->zspan = (double)st->zfar - (double)st->znear;
}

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

/* A polygon's steps after clipping, the same on every thread: its m
 * vertices (positions pos, front and back colours, each stride bytes
 * from the last) mapped to the window and snapped into X, Y, Z, then
 * faced and given the colours of the side shown in col.  Returns 0 when
 * backface or frontface culls it, else 1 with *back set when two-sided
 * lighting shows its back. */
static int window_polygon(const struct igl_window_map *map, int backface,
                          int frontface, int twoside, long m,
                          const float *pos, const float *front,
                          const float *back_colors, size_t stride,
                          int32_t *X, int32_t *Y, double *Z,
                          float (*col)[4], int *back)
{
    double area;
    for (long i = 0; i < m; i++) {
        double win[3];
        igl_window_map_point(map, (const float *)((const char *)pos +
                                                  (size_t)i * stride), win);
        X[i] = igl_raster_snap((float)win[0]);
        Y[i] = igl_raster_snap((float)win[1]);
        Z[i] = win[2];
    }
    /* Facing is decided on the snapped coordinates the fill uses:
     * counter-clockwise on the y-up screen is front (backface(3G)). */
    area = igl_raster_area2(X, Y, (int)m);
    if ((backface && area < 0) || (frontface && area > 0))
        return 0;
    *back = twoside && area < 0;
    for (long i = 0; i < m; i++)
        memcpy(col[i], (const char *)(*back ? back_colors : front) +
                       (size_t)i * stride, sizeof col[i]);
    return 1;
}

/* ---- set-up on the drawing threads ------------------------------------ */

/* The most vertices a polygon left to the threads may have: its arrays
 * are on the stack there. */
#define SETUP_MOST_VERTICES 32

/* One polygon: n vertices, each its clip-space position and front
 * colour, then its back colour when two-sided lighting is on (vertex
 * floats apart), and which of them flat shading takes.  Kept small: the
 * drawing thread reads it from another core's cache. */
struct setup_job {
    int n, flat;
    float v[];
};

static size_t setup_vertex_floats(int twoside)
{
    return twoside ? 12 : 8;
}

/* Runs on a drawing thread (igl_band_setup_fn): reads only its state
 * and job. */
static void setup_on_thread(const void *state, const void *job,
                            struct igl_band_out *out)
{
    const struct igl_setup_state *s = state;
    const struct setup_job *j = job;
    size_t stride = setup_vertex_floats(s->twoside);
    const float *flat = j->v + (size_t)j->flat * stride;
    int32_t X[SETUP_MOST_VERTICES], Y[SETUP_MOST_VERTICES];
    double Z[SETUP_MOST_VERTICES];
    float col[SETUP_MOST_VERTICES][4];
    struct igl_raster_mode mode;
    struct igl_raster_polygon poly;
    int back;
    if (!window_polygon(&s->map, s->backface, s->frontface, s->twoside,
                        j->n, j->v, j->v + 4, j->v + 8,
                        stride * sizeof *j->v, X, Y, Z, col, &back))
        return;
    mode = s->mode;
    if (s->pattern_shorts)
        mode.pattern = s->pattern;
    memcpy(mode.flat_color, flat + (back ? 8 : 4), sizeof mode.flat_color);
    poly.n = j->n;
    poly.X = X;
    poly.Y = Y;
    poly.z = Z;
    poly.color = (const float (*)[4])col;
    igl_band_out_polygon(out, &mode, &poly);
}

/* The window's set-up state for a polygon (inclusive edges or not, two
 * sided or not), rebuilt only when a field it comes from changed: NULL
 * when its pattern is too long to copy. */
static struct igl_setup_cache *setup_state(struct igl_context *c,
                                           struct igl_window *w, int twoside,
                                           int inclusive)
{
    const struct igl_state *st = &w->st;
    struct igl_setup_cache *sc = &w->st.setup_cache;
    struct igl_setup_state *s = &sc->state;
    unsigned long builds = igl_fragment_mode_builds(c, w);
    size_t pattern_bytes = 0;
    if (sc->valid && sc->mode_builds == builds &&
        sc->inclusive == inclusive && sc->twoside == twoside &&
        sc->backface == st->backface && sc->frontface == st->frontface &&
        sc->znear == st->znear && sc->zfar == st->zfar &&
        memcmp(&sc->viewport, &st->viewport, sizeof sc->viewport) == 0)
        return sc->bytes ? sc : NULL;
    memset(sc, 0, offsetof(struct igl_setup_cache, state) +
                  offsetof(struct igl_setup_state, pattern));
    sc->valid = 1;
    sc->mode_builds = builds;
    sc->inclusive = inclusive;
    sc->twoside = twoside;
    sc->backface = st->backface;
    sc->frontface = st->frontface;
    sc->znear = st->znear;
    sc->zfar = st->zfar;
    sc->viewport = st->viewport;
    igl_fragment_mode(c, w, &s->mode, 1, inclusive);
    if (s->mode.pattern) {
        pattern_bytes = (size_t)s->mode.pattern_size *
                        (size_t)(s->mode.pattern_size / 16) *
                        sizeof *s->pattern;
        if (pattern_bytes > sizeof s->pattern)
            return NULL;        /* bytes 0: asked again, NULL again */
        memcpy(s->pattern, s->mode.pattern, pattern_bytes);
        s->pattern_shorts = (int)(pattern_bytes / sizeof *s->pattern);
        s->mode.pattern = NULL;
    }
    memset(s->mode.flat_color, 0, sizeof s->mode.flat_color);
    igl_viewport_map(st, &s->map);
    s->backface = st->backface != 0;
    s->frontface = st->frontface != 0;
    s->twoside = twoside;
    sc->bytes = offsetof(struct igl_setup_state, pattern) + pattern_bytes;
    return sc;
}

/* Leaves polygon v[0..n-1] (inside the view volume, no user clip planes,
 * no depth cue) to the drawing threads when the sink lets it: 1, or 0
 * when it must go the usual way. */
static int defer_polygon(struct igl_context *c, struct igl_window *w,
                         const struct igl_sink *sink,
                         const struct igl_vertex *v, long n, long flat,
                         int twoside, int inclusive)
{
    struct igl_raster_target t;
    struct igl_setup_cache *sc;
    union {                     /* a job with room for its vertices */
        struct setup_job j;
        float room[2 + SETUP_MOST_VERTICES * 12];
    } job;
    size_t stride = setup_vertex_floats(twoside);
    double box[4];
    if (n > SETUP_MOST_VERTICES || !sink->defer_target ||
        !igl_bands_defer_open(c) || !sink->defer_target(c, w, &t) ||
        !(sc = setup_state(c, w, twoside, inclusive)))
        return 0;
    box[0] = box[2] = HUGE_VAL;
    box[1] = box[3] = -HUGE_VAL;
    /* The vertices are inside the view volume, so no coordinate is NaN
     * and plain comparisons do what fmin and fmax (calls into libm)
     * would. */
    for (long i = 0; i < n; i++) {
        double win[3];
        igl_window_map_point(&sc->state.map, v[i].clip, win);
        box[0] = win[0] < box[0] ? win[0] : box[0];
        box[1] = win[0] > box[1] ? win[0] : box[1];
        box[2] = win[1] < box[2] ? win[1] : box[2];
        box[3] = win[1] > box[3] ? win[1] : box[3];
    }
    job.j.n = (int)n;
    job.j.flat = (int)flat;
    for (long i = 0; i < n; i++) {
        float *jv = job.j.v + (size_t)i * stride;
        memcpy(jv, v[i].clip, sizeof v[i].clip);
        memcpy(jv + 4, v[i].front, sizeof v[i].front);
        if (twoside)
            memcpy(jv + 8, v[i].back, sizeof v[i].back);
    }
    return igl_bands_defer_polygon(c, &t, box, setup_on_thread, &sc->state,
                                   sc->bytes, &sc->name, &job,
                                   offsetof(struct setup_job, v) +
                                   (size_t)n * stride * sizeof *job.j.v);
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

    if (n < least || np < 0)
        return;
    for (long i = 0; i < n; i++)
        inside &= igl_clip_inside(v[i].clip);
    if (inside && !np && !st->depthcue &&
        defer_polygon(c, w, sink, v, n, flat, twoside, inclusive))
        return;
    if (!inside && sink->note_clip)
        for (long i = 0; i < n; i++)
            sink->note_clip(c, v[i].clip);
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
    if (out ? !window_polygon(&map, st->backface, st->frontface, twoside, m,
                              out[0].p, out[0].a, out[0].a + 4, sizeof *out,
                              X, Y, Z, col, &back)
            : !window_polygon(&map, st->backface, st->frontface, twoside, m,
                              v[0].clip, v[0].front, v[0].back, sizeof *v,
                              X, Y, Z, col, &back))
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
