/* SPDX-License-Identifier: MIT */
/*
 * setup.c - a polygon's set-up after clipping: the viewport mapping,
 * snapping, facing and the colours of the side shown, the same steps on
 * every thread.  And polygons left to the drawing threads (bands.h): a
 * polygon on its way to the framebuffer is recorded as a job, and each
 * band it reaches sets it up there with the steps primitive_emit.c would
 * take, so the bits are the same.  A polygon whose vertices were left
 * unlit (light.h, "lighting left for later") is lit there too, from a
 * copy of the window's lighting setups, and only on the side it shows:
 * a culled polygon is never lit.  One the view volume cuts is clipped
 * there when it reaches a single band.  Work each band would do again
 * (lighting, clipping) is done once on the program's thread for a
 * polygon reaching several.  Each window keeps the state its jobs share
 * (setup.h), rebuilt when what it comes from changes.
 */
#include "primitive.h"
#include "primitive_int.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "bands.h"
#include "clip.h"
#include "fragment.h"
#include "light.h"
#include "matrix.h"
#include "route.h"

/* ---- the steps after clipping, on every thread ------------------------ */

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

/* A polygon's steps after clipping, the same on every thread: its m
 * vertices (positions pos, each stride bytes from the last) mapped to
 * the window and snapped into X, Y, Z, then faced.  Returns 0 when
 * backface or frontface culls it, else 1 with *back set when two-sided
 * lighting shows its back. */
int igl_prim_window_points(const struct igl_window_map *map, int backface,
                           int frontface, int twoside, long m,
                           const float *pos, size_t stride, int32_t *X,
                           int32_t *Y, double *Z, int *back)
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
    return 1;
}

int igl_prim_window_polygon(const struct igl_window_map *map, int backface,
                            int frontface, int twoside, long m,
                            const float *pos, const float *front,
                            const float *back_colors, size_t stride,
                            int32_t *X, int32_t *Y, double *Z,
                            float (*col)[4], int *back)
{
    if (!igl_prim_window_points(map, backface, frontface, twoside, m, pos,
                                stride, X, Y, Z, back))
        return 0;
    for (long i = 0; i < m; i++)
        memcpy(col[i], (const char *)(*back ? back_colors : front) +
                       (size_t)i * stride, sizeof col[i]);
    return 1;
}

/* ---- polygons left to the drawing threads ------------------------------ */

/* The most vertices a polygon left to the threads may have: its arrays
 * are on the stack there; and the most it may have clipped. */
#define SETUP_MOST_VERTICES 32
#define SETUP_CLIPPED_MOST (SETUP_MOST_VERTICES + IGL_CLIP_PLANES)

/* One polygon: n vertices, each of lit_vertex_floats or (unless
 * JOB_LIT) unlit_vertex_floats (below), and which of them flat shading
 * takes; JOB_CLIP when the view volume cuts it.  Kept small: the
 * drawing thread reads it from another core's cache. */
struct setup_job {
    short n, flat;
    int flags;
    float v[];
};
enum { JOB_LIT = 1, JOB_CLIP = 2 };

/* A lit vertex: its clip-space position and front colour, then its back
 * colour when two-sided lighting is on. */
static size_t lit_vertex_floats(int twoside)
{
    return twoside ? 12 : 8;
}

/* An unlit vertex: its clip-space position and normal as given, then
 * its eye point when the lighting reads eye points. */
static size_t unlit_vertex_floats(int needs_eye)
{
    return needs_eye ? 10 : 7;
}

/* Where a job's polygon goes after its set-up: its own mode, the state's
 * with its pattern and flat colour. */
static void draw_polygon(const struct igl_setup_state *s,
                         const float flat_color[4], int n, int32_t *X,
                         int32_t *Y, double *Z, float (*col)[4],
                         struct igl_band_out *out)
{
    struct igl_raster_mode mode = s->mode;
    struct igl_raster_polygon poly;
    if (s->pattern_shorts)
        mode.pattern = s->pattern;
    memcpy(mode.flat_color, flat_color, sizeof mode.flat_color);
    poly.n = n;
    poly.X = X;
    poly.Y = Y;
    poly.z = Z;
    poly.color = (const float (*)[4])col;
    igl_band_out_polygon(out, &mode, &poly);
}

/* A job of lit vertices under set-up state s, m of them from pos, front
 * and back_colors, each step bytes from the last (the job's own, or its
 * polygon clipped). */
static void setup_lit_from(const struct igl_setup_state *s,
                           const struct setup_job *j, long m,
                           const float *pos, const float *front,
                           const float *back_colors, size_t step,
                           struct igl_band_out *out)
{
    const float *flat = j->v + (size_t)j->flat * lit_vertex_floats(s->twoside);
    int32_t X[SETUP_CLIPPED_MOST], Y[SETUP_CLIPPED_MOST];
    double Z[SETUP_CLIPPED_MOST];
    float col[SETUP_CLIPPED_MOST][4];
    int back;
    if (!igl_prim_window_polygon(&s->map, s->backface, s->frontface,
                                 s->twoside, m, pos, front, back_colors, step,
                                 X, Y, Z, col, &back))
        return;
    draw_polygon(s, flat + (back ? 8 : 4), (int)m, X, Y, Z, col, out);
}

/* The same for a polygon the view volume cuts: clipped first, with its
 * colours, as primitive_emit.c clips it, the clipper's buffers lent from
 * the stack (IGL_CLIP_ROOM), so nothing is allocated here. */
static void setup_clipped(const struct igl_setup_state *s,
                          const struct setup_job *j, struct igl_band_out *out)
{
    size_t stride = lit_vertex_floats(s->twoside);
    int nattr = s->twoside ? 8 : 4;
    struct igl_clip_vertex in[SETUP_MOST_VERTICES];
    struct igl_clip_vertex room[2][IGL_CLIP_ROOM(SETUP_MOST_VERTICES)];
    struct igl_clip_work work = { { room[0], room[1] },
                                  { IGL_CLIP_ROOM(SETUP_MOST_VERTICES),
                                    IGL_CLIP_ROOM(SETUP_MOST_VERTICES) } };
    const struct igl_clip_vertex *cv;
    long m;
    for (int i = 0; i < j->n; i++) {
        const float *v = j->v + (size_t)i * stride;
        memcpy(in[i].p, v, sizeof in[i].p);
        memcpy(in[i].a, v + 4, (size_t)nattr * sizeof *v);
    }
    cv = igl_clip_polygon(&work, in, j->n, nattr, &m);
    if (cv && m >= 3)
        setup_lit_from(s, j, m, cv->p, cv->a, cv->a + 4, sizeof *cv, out);
}

/* A job of lit vertices under set-up state s. */
static void setup_lit(const struct igl_setup_state *s,
                      const struct setup_job *j, struct igl_band_out *out)
{
    size_t stride = lit_vertex_floats(s->twoside);
    if (j->flags & JOB_CLIP)
        setup_clipped(s, j, out);
    else
        setup_lit_from(s, j, j->n, j->v, j->v + 4, j->v + 8,
                       stride * sizeof *j->v, out);
}

/* Runs on a drawing thread (igl_band_setup_fn): reads only its state
 * and job. */
static void setup_on_thread(const void *state, const void *job,
                            struct igl_band_out *out)
{
    setup_lit(state, job, out);
}

/* The state of jobs whose vertices are lit on the drawing threads: this
 * head with the normal matrix their normals go to eye space with, the
 * lighting copy (igl_light_copy) and, at setup_at, the set-up state
 * through its pattern's rows. */
struct lit_state_head {
    _Alignas(16) float nm[3][3];
    uint32_t setup_at;
    int needs_eye;
};
_Static_assert(sizeof(struct lit_state_head) <= IGL_LIT_HEAD_MOST,
               "the lit state's head outgrew its room (setup.h)");

/* The same for the jobs of polygons whose vertices were left unlit
 * (lit ones too, that the program's thread lit: one state for both).
 * Unlit vertices are lit for the side the polygon shows once it is
 * faced.  A vertex with the normal of the one before it takes that
 * one's colour when the lighting reads no eye points: the same inputs
 * give the same bits. */
static void lit_setup_on_thread(const void *state, const void *job,
                                struct igl_band_out *out)
{
    const struct lit_state_head *h = state;
    const void *light = h + 1;
    const struct igl_setup_state *s =
        (const void *)((const char *)state + h->setup_at);
    const struct setup_job *j = job;
    size_t stride = unlit_vertex_floats(h->needs_eye);
    int32_t X[SETUP_MOST_VERTICES], Y[SETUP_MOST_VERTICES];
    double Z[SETUP_MOST_VERTICES];
    float col[SETUP_MOST_VERTICES][4];
    int back;
    if (j->flags & JOB_LIT) {
        setup_lit(s, j, out);
        return;
    }
    if (!igl_prim_window_points(&s->map, s->backface, s->frontface,
                                s->twoside, j->n, j->v, stride * sizeof *j->v,
                                X, Y, Z, &back))
        return;
    for (int i = 0; i < j->n; i++) {
        const float *v = j->v + (size_t)i * stride;
        float en[3];
        if (i > 0 && !h->needs_eye &&
            memcmp(v + 4, v + 4 - stride, 3 * sizeof *v) == 0) {
            memcpy(col[i], col[i - 1], sizeof col[i]);
            continue;
        }
        igl_normal_to_eye(h->nm, v + 4, en);
        igl_light_copy_vertex(light, h->needs_eye ? v + 7 : NULL, en, back,
                              col[i]);
    }
    draw_polygon(s, col[j->flat], j->n, X, Y, Z, col, out);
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
    unsigned long rebuilds = sc->rebuilds + 1;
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
    sc->rebuilds = rebuilds;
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

/* The window's state for polygons of unlit vertices: its set-up state
 * sc, normal matrix nm and a copy of its lighting setups, which must be
 * built; rebuilt when any of them is. */
static struct igl_lit_cache *lit_state(struct igl_state *st,
                                       const struct igl_setup_cache *sc,
                                       const float nm[3][3])
{
    struct igl_lit_cache *lc = &st->lit_cache;
    struct lit_state_head *h = (struct lit_state_head *)lc->state;
    size_t light_bytes;
    if (lc->valid && lc->setup_rebuilds == sc->rebuilds &&
        lc->light_builds == st->light.builds &&
        memcmp(h->nm, nm, sizeof h->nm) == 0)
        return lc;
    light_bytes = igl_light_copy(st, h + 1);
    memset(h, 0, sizeof *h);
    memcpy(h->nm, nm, sizeof h->nm);
    h->setup_at = (uint32_t)(sizeof *h + light_bytes);
    h->needs_eye = igl_light_copy_needs_eye(h + 1);
    memcpy(lc->state + h->setup_at, &sc->state, sc->bytes);
    lc->bytes = h->setup_at + sc->bytes;
    lc->setup_rebuilds = sc->rebuilds;
    lc->light_builds = st->light.builds;
    lc->name = 0;
    lc->valid = 1;
    return lc;
}

int igl_prim_threads_take_polygons(struct igl_context *c)
{
    return igl_route_sink(&c->route)->defer_target &&
           igl_bands_defer_open(c);
}

/* The window pixels polygon v[0..n-1] lies in (x0, x1, y0, y1).  The
 * vertices are inside the view volume, so no coordinate is NaN and plain
 * comparisons do what fmin and fmax (calls into libm) would. */
static void window_box(const struct igl_window_map *map,
                       const struct igl_vertex *v, long n, double box[4])
{
    box[0] = box[2] = HUGE_VAL;
    box[1] = box[3] = -HUGE_VAL;
    for (long i = 0; i < n; i++) {
        double win[3];
        igl_window_map_point(map, v[i].clip, win);
        box[0] = win[0] < box[0] ? win[0] : box[0];
        box[1] = win[0] > box[1] ? win[0] : box[1];
        box[2] = win[1] < box[2] ? win[1] : box[2];
        box[3] = win[1] > box[3] ? win[1] : box[3];
    }
}

/* A job with room for its vertices, lit or not. */
union job_room {
    struct setup_job j;
    float room[2 + SETUP_MOST_VERTICES * 12];
};

/* A job's head; its vertices go after it. */
static float *job_head(union job_room *job, long n, long flat, int flags)
{
    job->j.n = (short)n;
    job->j.flat = (short)flat;
    job->j.flags = flags;
    return job->j.v;
}

/* The bytes of a job of n vertices of stride floats. */
static size_t job_bytes(long n, size_t stride)
{
    return offsetof(struct setup_job, v) + (size_t)n * stride * sizeof(float);
}

/* The job of lit vertices (clip: of a polygon the view volume cuts):
 * colours as given, or (st not NULL) the unlit vertices lit here from
 * st's setups as built, their normals taken to eye space with nm. */
static size_t lit_job(union job_room *job, const struct igl_vertex *v,
                      long n, long flat, int twoside, int clip,
                      const struct igl_state *st, const float nm[3][3])
{
    size_t stride = lit_vertex_floats(twoside);
    float *jv = job_head(job, n, flat, JOB_LIT | (clip ? JOB_CLIP : 0));
    for (long i = 0; i < n; i++, jv += stride) {
        memcpy(jv, v[i].clip, sizeof v[i].clip);
        if (st) {
            float en[3];
            igl_normal_to_eye(nm, v[i].normal, en);
            igl_light_vertex_as_built(st, v[i].eye, en, jv + 4,
                                      twoside ? jv + 8 : NULL);
            continue;
        }
        memcpy(jv + 4, v[i].front, sizeof v[i].front);
        if (twoside)
            memcpy(jv + 8, v[i].back, sizeof v[i].back);
    }
    return job_bytes(n, stride);
}

/* The job of unlit vertices, with eye points when needs_eye. */
static size_t unlit_job(union job_room *job, const struct igl_vertex *v,
                        long n, long flat, int needs_eye)
{
    size_t stride = unlit_vertex_floats(needs_eye);
    float *jv = job_head(job, n, flat, 0);
    for (long i = 0; i < n; i++, jv += stride) {
        memcpy(jv, v[i].clip, sizeof v[i].clip);
        memcpy(jv + 4, v[i].normal, sizeof v[i].normal);
        if (needs_eye)
            memcpy(jv + 7, v[i].eye, sizeof v[i].eye);
    }
    return job_bytes(n, stride);
}

/* The target of a polygon that may go to the threads now, in t: 1, or 0
 * when it must go the usual way. */
static int thread_target(struct igl_context *c, struct igl_window *w,
                         const struct igl_sink *sink, long n,
                         struct igl_raster_target *t)
{
    return n <= SETUP_MOST_VERTICES && sink->defer_target &&
           igl_bands_defer_open(c) && sink->defer_target(c, w, t);
}

/* The window pixels a polygon the view volume cuts may reach: its
 * vertices' box when none is behind the eye (the clipped polygon lies
 * inside their projection then), else the whole clip rectangle, and
 * never more than that. */
static void clipped_box(const struct igl_raster_target *t,
                        const struct igl_window_map *map,
                        const struct igl_vertex *v, long n, unsigned outside,
                        double box[4])
{
    const double whole[4] = { t->clip.left, t->clip.right + 1.0,
                              t->clip.bottom, t->clip.top + 1.0 };
    if (outside & 1u << (IGL_CLIP_PLANES - 1)) {
        memcpy(box, whole, sizeof whole);
        return;
    }
    window_box(map, v, n, box);
    box[0] = box[0] > whole[0] ? box[0] : whole[0];
    box[1] = box[1] < whole[1] ? box[1] : whole[1];
    box[2] = box[2] > whole[2] ? box[2] : whole[2];
    box[3] = box[3] < whole[3] ? box[3] : whole[3];
}

int igl_prim_defer_polygon(struct igl_context *c, struct igl_window *w,
                           const struct igl_sink *sink,
                           const struct igl_vertex *v, long n, long flat,
                           int twoside, int inclusive, unsigned outside)
{
    struct igl_raster_target t;
    struct igl_setup_cache *sc;
    union job_room job;
    double box[4];
    size_t bytes;
    if (!thread_target(c, w, sink, n, &t) ||
        !(sc = setup_state(c, w, twoside, inclusive)))
        return 0;
    if (!outside) {
        window_box(&sc->state.map, v, n, box);
    } else {
        /* each band would clip it again: only one may */
        clipped_box(&t, &sc->state.map, v, n, outside, box);
        if (igl_bands_job_reach(&t, box) > 1)
            return 0;
    }
    bytes = lit_job(&job, v, n, flat, twoside, outside != 0, NULL, NULL);
    return igl_bands_defer_polygon(c, &t, box, setup_on_thread, &sc->state,
                                   sc->bytes, &sc->name, &job, bytes);
}

/* Each band a job reaches runs it, so a polygon reaching several is lit
 * here, once, and goes as lit vertices, under the same state. */
int igl_prim_defer_unlit_polygon(struct igl_context *c, struct igl_window *w,
                                 const struct igl_vertex *v, long n,
                                 long flat, int twoside,
                                 const float nm[3][3])
{
    struct igl_raster_target t;
    struct igl_setup_cache *sc;
    struct igl_lit_cache *lc;
    const struct lit_state_head *h;
    union job_room job;
    double box[4];
    size_t bytes;
    /* Unless the setups are as the vertices were made under, they are
     * lit at once from those (igl_light_vertex_as_built). */
    if (!igl_light_built(&w->st) ||
        !thread_target(c, w, igl_route_sink(&c->route), n, &t) ||
        !(sc = setup_state(c, w, twoside, 0)))
        return 0;
    lc = lit_state(&w->st, sc, nm);
    h = (const struct lit_state_head *)lc->state;
    window_box(&sc->state.map, v, n, box);
    if (igl_bands_job_reach(&t, box) > 1)
        bytes = lit_job(&job, v, n, flat, twoside, 0, &w->st, nm);
    else
        bytes = unlit_job(&job, v, n, flat, h->needs_eye);
    return igl_bands_defer_polygon(c, &t, box, lit_setup_on_thread,
                                   lc->state, lc->bytes, &lc->name, &job,
                                   bytes);
}
