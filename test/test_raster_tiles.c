/* SPDX-License-Identifier: MIT */
/*
 * test_raster_tiles.c - the rasterizer's tile window.  A target's tile
 * restricts which pixels a primitive writes; its clip rectangle alone
 * decides where interpolation starts.  So drawing a scene once per tile
 * of any partition of the screen, each time from the same starting
 * buffers, must give back the untiled picture bit for bit: every pixel
 * inside a tile exactly as drawn untiled (colour in both draw buffers and
 * depth), every pixel outside it untouched.
 *
 * The scenes are random: monotone polygons (triangles, quads, convex
 * n-gons) and general ones (concave, self-intersecting), flat and
 * Gouraud, every z function with and without z writes, polygon stipples,
 * inclusive (old-style) coverage, blending, logic ops, write masks, two
 * draw buffers, colour-index targets; lines of widths 1 to 4 with and
 * without line styles (phase, origin before clipping, lsbackup); points.
 * Coordinates reach well outside the clip rectangle, which is inset in
 * the framebuffer so that clip-based starts differ from tile-based ones.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#define W 67
#define H 53
#define NPIX ((size_t)W * H)

enum kind { POLYGON, LINE, POINT };

struct prim {
    enum kind kind;
    struct igl_raster_mode m;
    int two_buffers;
    unsigned short pattern[32 * 2];
    int n;
    int32_t X[9], Y[9];
    double z[9];
    float c[9][4];
    int width;
};

struct buffers {
    uint32_t color[2][NPIX];
    int32_t z[NPIX];
};

struct scene {
    struct prim *prims;
    int n;
};

/* ---- random scenes --------------------------------------------------- */

static double unit(fx_rng *r)
{
    return fx_uniform(r, 0.0, 1.0);
}

/* A fixed-point coordinate from a margin outside the clip to past it,
 * sometimes on a pixel centre or edge, sometimes far outside. */
static int32_t coord(fx_rng *r, int lo, int hi)
{
    int64_t v;
    if (fx_below(r, 20) == 0)
        return (int32_t)(fx_below(r, 2) ? 100000 : -100000) * 256;
    v = (int64_t)(lo - 12 + fx_below(r, hi - lo + 25)) * IGL_SUBPIXEL_ONE;
    switch (fx_below(r, 4)) {
    case 0: return (int32_t)(v + IGL_SUBPIXEL_ONE / 2);
    case 1: return (int32_t)v;
    default: return (int32_t)(v + fx_below(r, IGL_SUBPIXEL_ONE));
    }
}

static double depth_value(fx_rng *r)
{
    if (fx_below(r, 16) == 0)
        return fx_below(r, 2) ? 3e7 : -3e7;     /* clamped at the edges */
    return fx_uniform(r, -0x800000, 0x7fffff);
}

static void random_color(fx_rng *r, float c[4], const struct igl_raster_mode *m)
{
    for (int k = 0; k < 4; k++)
        c[k] = (float)fx_uniform(r, -0.1, 1.1);
    if (m->index)
        c[0] = (float)fx_uniform(r, 0, (double)m->planes + 2);
}

static void random_mode(fx_rng *r, struct prim *p)
{
    struct igl_raster_mode *m = &p->m;
    memset(m, 0, sizeof *m);
    m->flat = fx_below(r, 3) == 0;
    m->blend_src = BF_ONE;
    m->blend_dst = BF_ZERO;
    m->zfunc = ZF_LEQUAL;
    switch (fx_below(r, 3)) {
    case 0: break;                              /* no z test */
    case 1:                                     /* the fast z loops */
        m->ztest = 1;
        m->zwrite = 1;
        m->zfunc = fx_below(r, 2) ? ZF_LEQUAL : ZF_LESS;
        break;
    default:                                    /* any z function */
        m->ztest = 1;
        m->zwrite = (int)fx_below(r, 2);
        m->zfunc = (int)fx_below(r, 8);
        break;
    }
    /* Half the primitives take the fast span loops; the rest add one or
     * more of what sends them to the general loop. */
    if (fx_below(r, 2) == 0)
        return;
    if (fx_below(r, 4) == 0) {
        static const int factors[] = { BF_ZERO, BF_ONE, BF_DC, BF_MDC,
                                       BF_SA, BF_MSA, BF_DA, BF_MDA };
        m->blend_src = factors[fx_below(r, 8)];
        m->blend_dst = factors[fx_below(r, 8)];
    }
    if (fx_below(r, 5) == 0) {
        m->logicop_on = 1;
        m->logicop = (int)fx_below(r, 16);
    }
    if (fx_below(r, 5) == 0)
        m->keepmask = (uint32_t)fx_next(r);
    if (fx_below(r, 3) == 0) {
        m->pattern_size = fx_below(r, 2) ? 16 : 32;
        for (int k = 0; k < 64; k++)
            p->pattern[k] = (unsigned short)fx_next(r);
    }
    if (fx_below(r, 5) == 0) {
        m->index = 1;
        m->planes = fx_below(r, 2) ? 0xfff : 0xff;
    }
    p->two_buffers = fx_below(r, 5) == 0;
}

static void random_polygon(fx_rng *r, struct prim *p,
                           const struct igl_rect *clip)
{
    int shape = (int)fx_below(r, 4);
    p->kind = POLYGON;
    p->m.inclusive = fx_below(r, 3) == 0;
    if (shape == 0 || shape == 1) {            /* triangles, quads */
        p->n = 3 + shape;
        for (int i = 0; i < p->n; i++) {
            p->X[i] = coord(r, clip->left, clip->right);
            p->Y[i] = coord(r, clip->bottom, clip->top);
        }
    } else if (shape == 2) {                    /* convex n-gon */
        double cx = fx_uniform(r, clip->left, clip->right);
        double cy = fx_uniform(r, clip->bottom, clip->top);
        double rad = fx_uniform(r, 1, 40), a0 = fx_uniform(r, 0, 6.283);
        p->n = 5 + (int)fx_below(r, 5);
        for (int i = 0; i < p->n; i++) {
            double a = a0 + 6.2831853 * i / p->n;
            p->X[i] = igl_raster_snap((float)(cx + rad * cos(a)));
            p->Y[i] = igl_raster_snap((float)(cy + rad * sin(a)));
        }
    } else {                                    /* anything: the edge table */
        p->n = 4 + (int)fx_below(r, 6);
        for (int i = 0; i < p->n; i++) {
            p->X[i] = coord(r, clip->left, clip->right);
            p->Y[i] = fx_below(r, 4) == 0 && i > 0
                          ? p->Y[i - 1]
                          : coord(r, clip->bottom, clip->top);
        }
    }
    for (int i = 0; i < p->n; i++) {
        p->z[i] = depth_value(r);
        random_color(r, p->c[i], &p->m);
    }
    random_color(r, p->m.flat_color, &p->m);
}

static void random_line(fx_rng *r, struct prim *p, const struct igl_rect *clip)
{
    p->kind = LINE;
    p->width = 1 + (int)fx_below(r, 4);
    for (int e = 0; e < 2; e++) {
        p->X[e] = coord(r, clip->left, clip->right);
        p->Y[e] = coord(r, clip->bottom, clip->top);
        p->z[e] = depth_value(r);
        random_color(r, p->c[e], &p->m);
    }
    random_color(r, p->m.flat_color, &p->m);
    if (fx_below(r, 2)) {
        p->m.linestyle = (unsigned short)fx_next(r);
        p->m.lsrepeat = 1 + (int)fx_below(r, 3);
        p->m.ls_phase = (int64_t)fx_below(r, 100);
        p->m.lsbackup = (int)fx_below(r, 2);
        if (fx_below(r, 2)) {
            p->m.ls_origin_set = 1;
            p->m.ls_origin[0] = p->X[0] / 256.0 - fx_uniform(r, 0, 30);
            p->m.ls_origin[1] = p->Y[0] / 256.0 - fx_uniform(r, 0, 30);
        }
    }
}

static void random_point(fx_rng *r, struct prim *p, const struct igl_rect *clip)
{
    p->kind = POINT;
    p->X[0] = coord(r, clip->left, clip->right);
    p->Y[0] = coord(r, clip->bottom, clip->top);
    p->z[0] = depth_value(r);
    random_color(r, p->c[0], &p->m);
    random_color(r, p->m.flat_color, &p->m);
}

static struct scene random_scene(fx_rng *r, int n, const struct igl_rect *clip)
{
    struct scene s;
    s.n = n;
    s.prims = calloc((size_t)n, sizeof *s.prims);
    if (!s.prims) {
        fprintf(stderr, "test_raster_tiles: out of memory\n");
        exit(2);
    }
    for (int i = 0; i < n; i++) {
        struct prim *p = &s.prims[i];
        int kind = (int)fx_below(r, 10);
        if (i > 0 && fx_below(r, 8) == 0 && s.prims[i - 1].kind == POLYGON) {
            /* the same polygon again at the same depth: ZF_EQUAL and
             * friends meet their own depths */
            *p = s.prims[i - 1];
            p->m.ztest = 1;
            p->m.zfunc = (int)fx_below(r, 8);
            p->m.flat = !p->m.flat;
            continue;
        }
        random_mode(r, p);
        if (kind < 7)
            random_polygon(r, p, clip);
        else if (kind < 9)
            random_line(r, p, clip);
        else
            random_point(r, p, clip);
    }
    return s;
}

/* ---- drawing --------------------------------------------------------- */

static void draw_scene(const struct scene *s, struct buffers *b,
                 struct igl_raster_work *work, const struct igl_rect *clip,
                 const struct igl_rect *tile)
{
    struct igl_raster_target t;
    memset(&t, 0, sizeof t);
    t.work = work;
    t.z = b->z;
    t.width = W;
    t.height = H;
    t.clip = *clip;
    t.tile = *tile;
    for (int i = 0; i < s->n; i++) {
        const struct prim *p = &s->prims[i];
        struct igl_raster_mode m = p->m;
        if (m.pattern_size)
            m.pattern = p->pattern;
        t.color[0] = b->color[0];
        t.color[1] = p->two_buffers ? b->color[1] : NULL;
        if (p->kind == POLYGON) {
            struct igl_raster_polygon poly = { p->n, p->X, p->Y, p->z,
                                               (const float (*)[4])p->c };
            igl_raster_fill_polygon(&t, &m, &poly);
        } else if (p->kind == LINE) {
            float p0[2] = { p->X[0] / 256.0f, p->Y[0] / 256.0f };
            float p1[2] = { p->X[1] / 256.0f, p->Y[1] / 256.0f };
            igl_raster_line(&t, &m, p0, p->z[0], p->c[0], p1, p->z[1],
                            p->c[1], p->width);
        } else {
            float q[2] = { p->X[0] / 256.0f, p->Y[0] / 256.0f };
            igl_raster_point(&t, &m, q, p->z[0], p->c[0]);
        }
    }
}

static void random_start(fx_rng *r, struct buffers *b)
{
    for (size_t i = 0; i < NPIX; i++) {
        b->color[0][i] = (uint32_t)fx_next(r);
        b->color[1][i] = (uint32_t)fx_next(r);
        b->z[i] = (int32_t)fx_uniform(r, -0x800000, 0x7fffff);
    }
}

static int in_rect(const struct igl_rect *t, int x, int y)
{
    return x >= t->left && x <= t->right && y >= t->bottom && y <= t->top;
}

/* Pixels where got differs from want inside the tile, or from start
 * outside it. */
static long tile_errors(const struct buffers *got, const struct buffers *want,
                        const struct buffers *start,
                        const struct igl_rect *tile, const char *what)
{
    long bad = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            size_t i = (size_t)y * W + x;
            const struct buffers *ref = in_rect(tile, x, y) ? want : start;
            if (got->color[0][i] == ref->color[0][i] &&
                got->color[1][i] == ref->color[1][i] && got->z[i] == ref->z[i])
                continue;
            if (bad++ < 3)
                test_note("%s: tile [%d..%d]x[%d..%d], pixel (%d, %d) %s: "
                          "colour %08x %08x z %d, want %08x %08x z %d",
                          what, tile->left, tile->right, tile->bottom,
                          tile->top, x, y, ref == want ? "inside" : "outside",
                          got->color[0][i], got->color[1][i], got->z[i],
                          ref->color[0][i], ref->color[1][i], ref->z[i]);
        }
    return bad;
}

static long changed_pixels(const struct buffers *a, const struct buffers *b)
{
    long n = 0;
    for (size_t i = 0; i < NPIX; i++)
        n += a->color[0][i] != b->color[0][i] ||
             a->color[1][i] != b->color[1][i] || a->z[i] != b->z[i];
    return n;
}

/* Cuts [lo, hi] at ncut random places: cuts[0..ncut+1], cuts[0] = lo,
 * cuts[ncut+1] = hi + 1, increasing. */
static int random_cuts(fx_rng *r, int lo, int hi, int ncut, int *cuts)
{
    int n = 1;
    cuts[0] = lo;
    for (int k = 0; k < ncut; k++) {
        int c = lo + 1 + (int)fx_below(r, hi - lo);
        int q = n;
        while (q > 1 && cuts[q - 1] > c) {
            cuts[q] = cuts[q - 1];
            q--;
        }
        if (cuts[q - 1] == c)
            continue;
        memmove(&cuts[q + 1], &cuts[q], (size_t)(n - q) * sizeof *cuts);
        cuts[q] = c;
        n++;
    }
    cuts[n] = hi + 1;
    return n;
}

/* Draws the scene untiled, then once per tile of several random
 * partitions of a rectangle reaching past the framebuffer, and once per
 * random single tile (one pixel, one row or column, empty, outside the
 * clip); returns the pixels that differ. */
static long check_scene(uint64_t seed, int nprims, const struct igl_rect *clip,
                        int partitions, long *drawn)
{
    static struct buffers start, want, got;
    struct igl_raster_work work = { NULL, 0 };
    struct igl_rect full = *clip;
    fx_rng r;
    long bad = 0;
    char what[64];
    fx_seed(&r, seed);
    struct scene s = random_scene(&r, nprims, clip);
    random_start(&r, &start);
    want = start;
    draw_scene(&s, &want, &work, clip, &full);
    *drawn = changed_pixels(&want, &start);
    snprintf(what, sizeof what, "scene %llu", (unsigned long long)seed);
    for (int part = 0; part < partitions && bad == 0; part++) {
        int xc[16], yc[16];
        int nx = random_cuts(&r, -4, W + 3, (int)fx_below(&r, 8), xc);
        int ny = random_cuts(&r, -4, H + 3, (int)fx_below(&r, 8), yc);
        for (int ty = 0; ty < ny; ty++)
            for (int tx = 0; tx < nx; tx++) {
                struct igl_rect tile = { xc[tx], xc[tx + 1] - 1, yc[ty],
                                         yc[ty + 1] - 1 };
                got = start;
                draw_scene(&s, &got, &work, clip, &tile);
                bad += tile_errors(&got, &want, &start, &tile, what);
            }
    }
    for (int k = 0; k < 8 && bad == 0; k++) {
        struct igl_rect tile;
        int x = (int)fx_below(&r, W + 8) - 4, y = (int)fx_below(&r, H + 8) - 4;
        switch (k % 4) {
        case 0: tile = (struct igl_rect){ x, x, y, y }; break;
        case 1: tile = (struct igl_rect){ -4, W + 3, y, y }; break;
        case 2: tile = (struct igl_rect){ x, x, -4, H + 3 }; break;
        default: tile = (struct igl_rect){ x, x - 1, y, y + 5 }; break;
        }
        got = start;
        draw_scene(&s, &got, &work, clip, &tile);
        bad += tile_errors(&got, &want, &start, &tile, what);
    }
    free(s.prims);
    free(work.buf);
    return bad;
}

/* ---- the cases ------------------------------------------------------- */

/* count scenes of nprims primitives from seed on, each checked on
 * partitions random partitions; together they must change more than
 * min_changed pixels, or the check proves nothing. */
static void check_scenes(uint64_t seed, int count, int nprims,
                         const struct igl_rect *clip, int partitions,
                         long min_changed)
{
    long bad = 0, drawn = 0, total = 0;
    for (int k = 0; k < count && bad == 0; k++) {
        bad += check_scene(seed + (uint64_t)k, nprims, clip, partitions,
                           &drawn);
        total += drawn;
    }
    CHECK(bad == 0, "%ld pixels differ from the untiled draw", bad);
    CHECK(total > min_changed, "the scenes changed only %ld pixels", total);
}

static void tiles_random_scenes_inset_clip(void)
{
    const struct igl_rect clip = { 5, W - 9, 3, H - 7 };
    /* most of the clip rectangle changes in each scene */
    check_scenes(1, 40, 60, &clip, 4, 40L * 1000);
}

static void tiles_random_scenes_whole_target(void)
{
    const struct igl_rect clip = { 0, W - 1, 0, H - 1 };
    check_scenes(100, 30, 60, &clip, 3, 30L * 1000);
}

/* One primitive at a time, so that each kind and mode is compared on its
 * own and not hidden under later primitives. */
static void tiles_single_primitives(void)
{
    const struct igl_rect clip = { 4, W - 6, 6, H - 3 };
    check_scenes(1000, 600, 1, &clip, 2, 600L * 50);
}

/* A ship-like frame: a large Gouraud ground plane cut by the clip, then
 * many small z-buffered triangles and quads over it, on tiles of 16x16
 * like a renderer's bins. */
static void tiles_ship_like_frame(void)
{
    static struct buffers start, want, got;
    const struct igl_rect clip = { 0, W - 1, 0, H - 1 };
    struct igl_raster_work work = { NULL, 0 };
    fx_rng r;
    long bad = 0;
    struct scene s;
    fx_seed(&r, 4242);
    s.n = 400;
    s.prims = calloc((size_t)s.n, sizeof *s.prims);
    if (!s.prims)
        exit(2);
    for (int i = 0; i < s.n; i++) {
        struct prim *p = &s.prims[i];
        p->kind = POLYGON;
        p->m.blend_src = BF_ONE;
        p->m.blend_dst = BF_ZERO;
        p->m.ztest = 1;
        p->m.zwrite = 1;
        p->m.zfunc = ZF_LEQUAL;
        if (i == 0) {
            int32_t X[4] = { -5000, 1000000, 900000, -800 };
            int32_t Y[4] = { -3000, -2000, 30 * 256 + 77, 28 * 256 + 3 };
            p->n = 4;
            memcpy(p->X, X, sizeof X);
            memcpy(p->Y, Y, sizeof Y);
            for (int k = 0; k < 4; k++) {
                p->z[k] = 0x7fff00 - 4000.0 * k;
                for (int q = 0; q < 4; q++)
                    p->c[k][q] = (float)(0.2 + 0.15 * q + 0.1 * k);
            }
            continue;
        }
        double cx = fx_uniform(&r, -3, W + 3), cy = fx_uniform(&r, -3, H + 3);
        p->n = 3 + (int)fx_below(&r, 2);
        for (int k = 0; k < p->n; k++) {
            p->X[k] = igl_raster_snap((float)(cx + fx_uniform(&r, -4, 4)));
            p->Y[k] = igl_raster_snap((float)(cy + fx_uniform(&r, -4, 4)));
            p->z[k] = fx_uniform(&r, -0x800000, 0x7f0000);
            for (int q = 0; q < 4; q++)
                p->c[k][q] = (float)unit(&r);
        }
    }
    for (size_t i = 0; i < NPIX; i++) {
        start.color[0][i] = 0x00402010u;
        start.color[1][i] = 0;
        start.z[i] = 0x7fffff;
    }
    want = start;
    draw_scene(&s, &want, &work, &clip, &clip);
    for (int y = 0; y < H; y += 16)
        for (int x = 0; x < W; x += 16) {
            struct igl_rect tile = { x, x + 15, y, y + 15 };
            got = start;
            draw_scene(&s, &got, &work, &clip, &tile);
            bad += tile_errors(&got, &want, &start, &tile, "ship-like frame");
        }
    CHECK(bad == 0, "%ld pixels differ from the untiled draw", bad);
    CHECK(changed_pixels(&want, &start) > (long)NPIX / 2,
          "the ground plane covers half the frame: %ld of %ld pixels changed",
          changed_pixels(&want, &start), (long)NPIX);
    free(s.prims);
    free(work.buf);
}

int main(void)
{
    TEST_RUN(tiles_random_scenes_inset_clip);
    TEST_RUN(tiles_random_scenes_whole_target);
    TEST_RUN(tiles_single_primitives);
    TEST_RUN(tiles_ship_like_frame);
    return test_finish();
}
