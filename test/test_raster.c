/* SPDX-License-Identifier: MIT */
/*
 * test_raster.c - the rasterization rules (docs/design.md, "Scan
 * conversion"): watertight meshes, the bottom-left fill rule and its
 * corner cases, subpixel positions, concave and self-intersecting
 * polygons, polygons of any vertex count, old-style inclusive coverage,
 * degenerate polygons, Gouraud's bilinear interpolation, flat shading,
 * triangle meshes, quadrilateral strips, lines and points.
 *
 * Expected coverage comes from fx_ref_inside (glfix.c): the sample
 * point moved by (eps, eps^2), decided by exact cross products - a
 * different computation from the rasterizer's stepped DDA - and, for the
 * corner cases, from pixel sets worked out by hand in the comments.
 * Watertightness is counted with blendfunction(BF_ONE, BF_ONE) and the
 * colour 1/255, so the red channel holds how often a pixel was drawn.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

/* ---- helpers ------------------------------------------------------------ */

static void vtx(double x, double y)
{
    float v[2] = { (float)x, (float)y };
    v2f(v);
}

/* A bgnpolygon in user coordinates (xy pairs). */
static void polygon_user(const double *xy, int n)
{
    bgnpolygon();
    for (int i = 0; i < n; i++)
        vtx(xy[2 * i], xy[2 * i + 1]);
    endpolygon();
}

static void user_to_fixed(const double *xy, int n, int32_t *X, int32_t *Y)
{
    for (int i = 0; i < n; i++) {
        X[i] = fx_user_fixed(xy[2 * i]);
        Y[i] = fx_user_fixed(xy[2 * i + 1]);
    }
}

/* Pixels of the current window whose count is not want; reports a few. */
static long count_not(int want, const char *what)
{
    int w, h;
    long bad = 0;
    fx_size(&w, &h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int c = fx_red(x, y);
            if (c != want) {
                if (bad < 4)
                    test_note("%s: pixel (%d,%d) drawn %d times", what, x, y,
                              c);
                bad++;
            }
        }
    return bad;
}

/* Is exactly the rectangle x0..x1, y0..y1 (inclusive) drawn once? */
static long only_rect(int x0, int x1, int y0, int y1, const char *what)
{
    int w, h;
    long bad = 0;
    fx_size(&w, &h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int want = x >= x0 && x <= x1 && y >= y0 && y <= y1;
            int got = fx_red(x, y);
            if (got != want) {
                if (bad < 4)
                    test_note("%s: pixel (%d,%d) drawn %d times, want %d",
                              what, x, y, got, want);
                bad++;
            }
        }
    return bad;
}

static unsigned pixel(int x, int y)
{
    int w, h;
    fx_size(&w, &h);
    return fx_draw_pixels()[(size_t)y * w + x];
}

static int chan(unsigned p, int k)
{
    return (int)((p >> (8 * k)) & 0xff);
}

/* ---- watertight meshes (public API) --------------------------------------- */

#define GW 160
#define GH 120
#define CELL 10

struct grid {
    int nx, ny;
    double *x, *y;
};

/* A jittered grid of (nx+1) x (ny+1) shared vertices starting at
 * (x0, y0), CELL apart, moved by up to +-jit on the 1/256 grid; when
 * pin_border, the outermost vertices stay on the border lines. */
static void grid_make(struct grid *g, int nx, int ny, double x0, double y0,
                      double jit, int pin_border, fx_rng *r)
{
    g->nx = nx;
    g->ny = ny;
    g->x = malloc(sizeof(double) * (nx + 1) * (ny + 1));
    g->y = malloc(sizeof(double) * (nx + 1) * (ny + 1));
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++) {
            int k = j * (nx + 1) + i;
            int fx = pin_border && (i == 0 || i == nx);
            int fy = pin_border && (j == 0 || j == ny);
            g->x[k] = x0 + i * CELL + (fx ? 0 : fx_grid(fx_uniform(r, -jit,
                                                                    jit)));
            g->y[k] = y0 + j * CELL + (fy ? 0 : fx_grid(fx_uniform(r, -jit,
                                                                    jit)));
        }
}

static void grid_free(struct grid *g)
{
    free(g->x);
    free(g->y);
}

static void gv(const struct grid *g, int i, int j)
{
    int k = j * (g->nx + 1) + i;
    vtx(g->x[k], g->y[k]);
}

static void tri3(const struct grid *g, int ia, int ja, int ib, int jb,
                 int ic, int jc, int reverse)
{
    bgnpolygon();
    if (reverse) {
        gv(g, ic, jc);
        gv(g, ib, jb);
        gv(g, ia, ja);
    } else {
        gv(g, ia, ja);
        gv(g, ib, jb);
        gv(g, ic, jc);
    }
    endpolygon();
}

/* Draws every cell of g as a random choice of two triangles (either
 * diagonal), one quad, a fan of four triangles around a point inside, or
 * a two-triangle tmesh; each in a random orientation. */
static void grid_draw_mixed(const struct grid *g, fx_rng *r, int allow_fan)
{
    for (int j = 0; j < g->ny; j++)
        for (int i = 0; i < g->nx; i++) {
            int kind = (int)fx_below(r, allow_fan ? 5 : 4);
            int rev = (int)fx_below(r, 2);
            switch (kind) {
            case 0:
                tri3(g, i, j, i + 1, j, i + 1, j + 1, rev);
                tri3(g, i, j, i + 1, j + 1, i, j + 1, rev);
                break;
            case 1:
                tri3(g, i, j, i + 1, j, i, j + 1, rev);
                tri3(g, i + 1, j, i + 1, j + 1, i, j + 1, rev);
                break;
            case 2:
                bgnpolygon();
                if (rev) {
                    gv(g, i, j + 1);
                    gv(g, i + 1, j + 1);
                    gv(g, i + 1, j);
                    gv(g, i, j);
                } else {
                    gv(g, i, j);
                    gv(g, i + 1, j);
                    gv(g, i + 1, j + 1);
                    gv(g, i, j + 1);
                }
                endpolygon();
                break;
            case 3:
                bgntmesh();
                gv(g, i, j);
                gv(g, i + 1, j);
                gv(g, i, j + 1);
                gv(g, i + 1, j + 1);
                endtmesh();
                break;
            default: {
                /* The cell's quad is convex (jitter < CELL/4), so a
                 * point near its middle sees every edge. */
                int k = j * (g->nx + 1) + i;
                double cx = g->x[k] + CELL / 2.0 + fx_grid(fx_uniform(r, -1, 1));
                double cy = g->y[k] + CELL / 2.0 + fx_grid(fx_uniform(r, -1, 1));
                int ci[5] = { i, i + 1, i + 1, i, i };
                int cj[5] = { j, j, j + 1, j + 1, j };
                for (int e = 0; e < 4; e++) {
                    bgnpolygon();
                    vtx(cx, cy);
                    gv(g, ci[e], cj[e]);
                    gv(g, ci[e + 1], cj[e + 1]);
                    endpolygon();
                }
                break;
            }
            }
        }
}

static void watertight_grid_mesh(void)
{
    fx_rng r;
    struct grid g;
    long gid = fx_window(GW, GH, 0);
    fx_seed(&r, 1);
    /* The border vertices lie on the window's outer pixel edges
     * (user -0.5 and w-0.5), the others are jittered by up to 2 px. */
    grid_make(&g, GW / CELL, GH / CELL, -0.5, -0.5, 2.0, 1, &r);
    fx_count_begin();
    grid_draw_mixed(&g, &r, 1);
    CHECK(count_not(1, "mixed mesh") == 0,
          "a mesh covering the window must draw every pixel exactly once");
    fx_count_end();
    grid_free(&g);
    winclose(gid);
}

static void watertight_many_seeds(void)
{
    /* Smaller windows, many different jitters, some with vertices far
     * from any pixel centre and some snapped exactly onto centres. */
    long gid = fx_window(60, 40, 0);
    for (int seed = 10; seed < 40; seed++) {
        fx_rng r;
        struct grid g;
        char what[64];
        fx_seed(&r, (uint64_t)seed);
        grid_make(&g, 6, 4, -0.5, -0.5,
                  seed & 1 ? (seed % 3 == 0 ? 1.5 : 2.0) : 0.0, 1, &r);
        if (seed % 3 == 0) {
            /* interior vertices exactly on pixel centres */
            for (int k = 0; k < 7 * 5; k++) {
                int i = k % 7, j = k / 7;
                if (i > 0 && i < 6)
                    g.x[k] = floor(g.x[k] + 0.5);
                if (j > 0 && j < 4)
                    g.y[k] = floor(g.y[k] + 0.5);
            }
        }
        fx_count_begin();
        grid_draw_mixed(&g, &r, 1);
        snprintf(what, sizeof what, "seed %d", seed);
        CHECK(count_not(1, what) == 0, "%s: not watertight", what);
        grid_free(&g);
    }
    fx_count_end();
    winclose(gid);
}

static void watertight_qstrips(void)
{
    fx_rng r;
    struct grid g;
    long gid = fx_window(GW, GH, 0);
    fx_seed(&r, 2);
    grid_make(&g, GW / CELL, GH / CELL, -0.5, -0.5, 2.0, 1, &r);
    fx_count_begin();
    /* One quadrilateral strip per row of cells: bottom, top, bottom, ... */
    for (int j = 0; j < g.ny; j++) {
        bgnqstrip();
        for (int i = 0; i <= g.nx; i++) {
            gv(&g, i, j);
            gv(&g, i, j + 1);
        }
        endqstrip();
    }
    CHECK(count_not(1, "qstrips") == 0, "quad strips must be watertight");
    /* The same grid as long triangle meshes per row. */
    fx_count_begin();
    for (int j = 0; j < g.ny; j++) {
        bgntmesh();
        for (int i = 0; i <= g.nx; i++) {
            gv(&g, i, j);
            gv(&g, i, j + 1);
        }
        endtmesh();
    }
    CHECK(count_not(1, "tmesh rows") == 0, "tmesh rows must be watertight");
    fx_count_end();
    grid_free(&g);
    winclose(gid);
}

/* A fan around one point covering the whole window, built with
 * swaptmesh before each new perimeter vertex: (c, p0, p1), (c, p1, p2)... */
static void watertight_fan(void)
{
    fx_rng r;
    long gid = fx_window(GW, GH, 0);
    double px[200], py[200];
    int n = 0;
    const double l = -0.5, b = -0.5, rt = GW - 0.5, t = GH - 0.5;
    fx_seed(&r, 3);
    /* walk the border counter-clockwise from the bottom-left corner */
    for (int side = 0; side < 4; side++) {
        int k = 8 + (int)fx_below(&r, 20);
        double s[40];
        for (int q = 0; q < k; q++)
            s[q] = fx_grid(fx_uniform(&r, 0.02, 0.98));
        for (int q = 1; q < k; q++)     /* sort */
            for (int p = q; p > 0 && s[p - 1] > s[p]; p--) {
                double tmp = s[p];
                s[p] = s[p - 1];
                s[p - 1] = tmp;
            }
        px[n] = side == 0 || side == 3 ? l : rt;
        py[n] = side < 2 ? b : t;
        n++;
        for (int q = 0; q < k; q++, n++) {
            double u = s[q];
            switch (side) {
            case 0: px[n] = fx_grid(l + u * (rt - l)); py[n] = b; break;
            case 1: px[n] = rt; py[n] = fx_grid(b + u * (t - b)); break;
            case 2: px[n] = fx_grid(rt - u * (rt - l)); py[n] = t; break;
            default: px[n] = l; py[n] = fx_grid(t - u * (t - b)); break;
            }
        }
    }
    fx_count_begin();
    bgntmesh();
    vtx(fx_grid(57.3), fx_grid(71.9));
    vtx(px[0], py[0]);
    for (int k = 1; k <= n; k++) {
        swaptmesh();
        vtx(px[k % n], py[k % n]);
    }
    endtmesh();
    CHECK(count_not(1, "fan") == 0, "a %d-triangle fan must cover the "
          "window once", n);
    fx_count_end();
    winclose(gid);
}

/* Bands between random polylines: each band is one concave polygon of
 * 2*M vertices, sharing its polylines with the bands above and below. */
static void watertight_many_vertex_bands(void)
{
    enum { M = 240, K = 6 };
    fx_rng r;
    long gid = fx_window(GW, GH, 0);
    static double lx[K + 1][M], ly[K + 1][M];
    double band = (double)GH / K;
    fx_seed(&r, 4);
    for (int k = 0; k <= K; k++)
        for (int m = 0; m < M; m++) {
            double u = (m == 0 || m == M - 1) ? 0 : fx_uniform(&r, -0.3, 0.3);
            lx[k][m] = fx_grid(-0.5 + (m + u) * GW / (M - 1.0));
            ly[k][m] = -0.5 + k * band +
                       ((k == 0 || k == K) ? 0
                                          : fx_grid(fx_uniform(&r, -0.4, 0.4) *
                                                    band));
        }
    fx_count_begin();
    for (int k = 0; k < K; k++) {
        bgnpolygon();
        for (int m = 0; m < M; m++)
            vtx(lx[k][m], ly[k][m]);
        for (int m = M - 1; m >= 0; m--)
            vtx(lx[k + 1][m], ly[k + 1][m]);
        endpolygon();
    }
    CHECK(count_not(1, "bands") == 0,
          "%d-vertex concave bands must tile the window", 2 * M);
    fx_count_end();
    winclose(gid);
}

/* The mesh extends 40 px beyond every side: the clipper makes the shared
 * edges along the window border. */
static void watertight_clipped_mesh(void)
{
    fx_rng r;
    struct grid g;
    long gid = fx_window(GW, GH, 0);
    fx_seed(&r, 5);
    grid_make(&g, (GW + 80) / CELL, (GH + 80) / CELL, -40.5, -40.5, 2.0, 0,
              &r);
    fx_count_begin();
    grid_draw_mixed(&g, &r, 1);
    CHECK(count_not(1, "clipped mesh") == 0,
          "a mesh clipped at the window border must stay watertight");
    fx_count_end();
    grid_free(&g);
    winclose(gid);
}

/* The same with arbitrary fixed-point vertices straight into the
 * rasterizer, each triangle also checked against the reference. */
static void watertight_internal(void)
{
    enum { N = 8, S = 7 * IGL_SUBPIXEL_ONE, TW = N * 7 };
    fx_target pt;
    fx_rng r;
    int32_t X[(N + 1) * (N + 1)], Y[(N + 1) * (N + 1)];
    long bad = 0, refbad = 0;
    fx_target_init(&pt, TW, TW);
    fx_seed(&r, 6);
    for (int round = 0; round < 6; round++) {
        fx_target sub;
        fx_target_init(&sub, TW, TW);
        for (int j = 0; j <= N; j++)
            for (int i = 0; i <= N; i++) {
                int k = j * (N + 1) + i;
                /* up to S/5: every cell stays convex, either diagonal
                 * splits it into two triangles */
                int jx = (i == 0 || i == N) ? 0
                                            : (int)fx_below(&r, 2 * S / 5) - S / 5;
                int jy = (j == 0 || j == N) ? 0
                                            : (int)fx_below(&r, 2 * S / 5) - S / 5;
                X[k] = i * S + jx;
                Y[k] = j * S + jy;
            }
        fx_target_clear(&pt);
        for (int j = 0; j < N; j++)
            for (int i = 0; i < N; i++) {
                int a = j * (N + 1) + i, b = a + 1, c = a + N + 2, d = a + N + 1;
                int t1[3], t2[3];
                if (fx_below(&r, 2)) {
                    int u1[3] = { a, b, c }, u2[3] = { a, c, d };
                    memcpy(t1, u1, sizeof t1);
                    memcpy(t2, u2, sizeof t2);
                } else {
                    int u1[3] = { a, b, d }, u2[3] = { b, c, d };
                    memcpy(t1, u1, sizeof t1);
                    memcpy(t2, u2, sizeof t2);
                }
                for (int q = 0; q < 2; q++) {
                    int *t = q ? t2 : t1;
                    int32_t tx[3] = { X[t[0]], X[t[1]], X[t[2]] };
                    int32_t ty[3] = { Y[t[0]], Y[t[1]], Y[t[2]] };
                    fx_fill(&pt, tx, ty, 3, 0);
                    fx_target_clear(&sub);
                    fx_fill(&sub, tx, ty, 3, 0);
                    refbad += fx_compare_ref(&sub, tx, ty, 3, 0, "triangle");
                }
            }
        for (int y = 0; y < TW; y++)
            for (int x = 0; x < TW; x++)
                if (fx_count(&pt, x, y) != 1) {
                    if (bad < 4)
                        test_note("round %d: pixel (%d,%d) drawn %d times",
                                  round, x, y, fx_count(&pt, x, y));
                    bad++;
                }
        fx_target_free(&sub);
    }
    CHECK(bad == 0, "%ld pixels not drawn exactly once", bad);
    CHECK(refbad == 0, "%ld pixels differ from the reference", refbad);
    fx_target_free(&pt);
}

/* ---- fill-rule corner cases ------------------------------------------------ */

static void fill_rule_edges_on_centres(void)
{
    /* A square with its corners on the centres of pixels (2,2) and (6,6):
     * the centres on the left (x=2) and bottom (y=2) edges are in, those
     * on the right (x=6) and top (y=6) edges are out: pixels 2..5 x 2..5. */
    const double sq[8] = { 2, 2, 6, 2, 6, 6, 2, 6 };
    const double sq_cw[8] = { 2, 2, 2, 6, 6, 6, 6, 2 };
    long gid = fx_window(16, 16, 0);
    fx_count_begin();
    polygon_user(sq, 4);
    CHECK(only_rect(2, 5, 2, 5, "ccw square") == 0,
          "square on centres: want exactly pixels 2..5 x 2..5");
    CHECK(fx_red(2, 2) == 1 && fx_red(6, 6) == 0 && fx_red(6, 2) == 0 &&
          fx_red(2, 6) == 0, "corner pixels: bottom-left in, others out");
    fx_count_begin();
    polygon_user(sq_cw, 4);
    CHECK(only_rect(2, 5, 2, 5, "cw square") == 0,
          "the rule must not depend on the orientation");
    /* The same through the internal rasterizer. */
    {
        fx_target pt;
        int32_t X[4], Y[4];
        fx_target_init(&pt, 16, 16);
        user_to_fixed(sq, 4, X, Y);
        fx_fill(&pt, X, Y, 4, 0);
        CHECK(fx_count(&pt, 2, 2) == 1 && fx_count(&pt, 5, 5) == 1 &&
              fx_count(&pt, 6, 5) == 0 && fx_count(&pt, 5, 6) == 0,
              "internal rasterizer: same pixels");
        CHECK(fx_compare_ref(&pt, X, Y, 4, 0, "square") == 0,
              "internal rasterizer vs reference");
        fx_target_free(&pt);
    }
    fx_count_end();
    winclose(gid);
}

static void fill_rule_vertex_on_centre(void)
{
    long gid = fx_window(16, 16, 0);
    int32_t X[3], Y[3];
    /* Apex up on the centre of (5,9): row 9 is the top, out; the bottom
     * edge lies on row 1's centres, in from x=1 up to (not incl.) x=9. */
    const double up[6] = { 1, 1, 9, 1, 5, 9 };
    /* Apex left on the centre of (2,5): on the left edges, in. */
    const double left[6] = { 2, 5, 8, 1, 8, 9 };
    /* Apex right on the centre of (8,5): on the right edges, out. */
    const double right[6] = { 2, 1, 8, 5, 2, 9 };
    /* Apex down on the centre of (5,1): the span there is empty, out. */
    const double down[6] = { 5, 1, 9, 9, 1, 9 };
    fx_count_begin();
    polygon_user(up, 3);
    for (int x = 0; x < 16; x++)
        CHECK(fx_red(x, 1) == (x >= 1 && x <= 8), "apex up: row 1 pixel %d",
              x);
    CHECK(fx_red(5, 9) == 0, "apex up: the apex pixel is on the top: out");
    CHECK(fx_red(5, 8) == 1, "apex up: the pixel below the apex is in");
    user_to_fixed(up, 3, X, Y);
    CHECK(fx_window_vs_ref(X, Y, 3, 0, "apex up") == 0, "apex up vs reference");

    fx_count_begin();
    polygon_user(left, 3);
    CHECK(fx_red(2, 5) == 1, "apex left on a centre: in");
    CHECK(fx_red(1, 5) == 0, "left of the apex: out");
    CHECK(fx_red(8, 5) == 0 && fx_red(7, 5) == 1,
          "the vertical right edge on centres x=8: out, x=7 in");
    user_to_fixed(left, 3, X, Y);
    CHECK(fx_window_vs_ref(X, Y, 3, 0, "apex left") == 0,
          "apex left vs reference");

    fx_count_begin();
    polygon_user(right, 3);
    CHECK(fx_red(8, 5) == 0, "apex right on a centre: out");
    CHECK(fx_red(7, 5) == 1, "next to the apex: in");
    CHECK(fx_red(2, 5) == 1 && fx_red(2, 2) == 1 && fx_red(2, 9) == 0,
          "the vertical left edge on centres x=2: in below the top row");
    /* The bottom-left vertex (2,1) on a centre: both edges cross row 1
     * at x=2, the span is empty (the sample moved by (eps, eps^2) leaves
     * the wedge). */
    CHECK(fx_red(2, 1) == 0, "bottom corner on a centre: out");
    user_to_fixed(right, 3, X, Y);
    CHECK(fx_window_vs_ref(X, Y, 3, 0, "apex right") == 0,
          "apex right vs reference");

    fx_count_begin();
    polygon_user(down, 3);
    CHECK(fx_red(5, 1) == 0, "apex down on a centre: the span is empty");
    CHECK(fx_red(5, 2) == 1, "just above the apex: in");
    CHECK(fx_red(5, 9) == 0 && fx_red(4, 8) == 1,
          "the top edge on row 9's centres: out");
    user_to_fixed(down, 3, X, Y);
    CHECK(fx_window_vs_ref(X, Y, 3, 0, "apex down") == 0,
          "apex down vs reference");
    fx_count_end();
    winclose(gid);
}

static void fill_rule_horizontal_vertical_edges(void)
{
    long gid = fx_window(16, 16, 0);
    /* Edges through centres: x in [1,7), y in [2,6). */
    const double a[8] = { 1, 2, 7, 2, 7, 6, 1, 6 };
    /* Edges half-way between centres: x in [0.5,4.5) -> 1..4, y 1..3. */
    const double b[8] = { 0.5, 0.5, 4.5, 0.5, 4.5, 3.5, 0.5, 3.5 };
    /* Edges 1/256 px right of/above centres: the centres at 3 drop out. */
    const double e = 1.0 / 256;
    const double c[8] = { 3 + e, 3 + e, 8 + e, 3 + e, 8 + e, 8 + e, 3 + e,
                          8 + e };
    /* ... and 1/256 px left of/below: they come in. */
    const double d[8] = { 3 - e, 3 - e, 8 - e, 3 - e, 8 - e, 8 - e, 3 - e,
                          8 - e };
    fx_count_begin();
    polygon_user(a, 4);
    CHECK(only_rect(1, 6, 2, 5, "edges on centres") == 0, "edges on centres");
    fx_count_begin();
    polygon_user(b, 4);
    CHECK(only_rect(1, 4, 1, 3, "edges between centres") == 0,
          "edges between centres");
    fx_count_begin();
    polygon_user(c, 4);
    CHECK(only_rect(4, 8, 4, 8, "edges just past centres") == 0,
          "edges 1/256 past the centres");
    fx_count_begin();
    polygon_user(d, 4);
    CHECK(only_rect(3, 7, 3, 7, "edges just before centres") == 0,
          "edges 1/256 before the centres");
    fx_count_end();
    winclose(gid);
}

static void fill_rule_slivers(void)
{
    long gid = fx_window(32, 32, 0);
    /* A vertical sliver 0.8 px wide around column 3's centres. */
    const double s1[8] = { 2.6, 0, 3.4, 0, 3.4, 20, 2.6, 20 };
    /* 0.3 px wide between centres: nothing (point sampling). */
    const double s2[8] = { 2.6, 0, 2.9, 0, 2.9, 20, 2.6, 20 };
    /* A horizontal one, 1 px tall, its bottom on row 4's centres. */
    const double s3[8] = { 0, 4, 25, 4, 25, 5, 0, 5 };
    fx_count_begin();
    polygon_user(s1, 4);
    CHECK(only_rect(3, 3, 0, 19, "sliver") == 0, "0.8 px sliver: column 3");
    fx_count_begin();
    polygon_user(s2, 4);
    CHECK(fx_drawn() == 0, "0.3 px sliver between centres draws nothing");
    fx_count_begin();
    polygon_user(s3, 4);
    CHECK(only_rect(0, 24, 4, 4, "1 px sliver") == 0,
          "1 px tall sliver: exactly row 4");
    /* Two long thin triangles sharing their long edge: no pixel twice,
     * and together they cover what their union does. */
    {
        const double t1[6] = { fx_grid(0.3), fx_grid(1.1), fx_grid(30.2),
                               fx_grid(24.7), fx_grid(29.6), fx_grid(25.4) };
        const double t2[6] = { fx_grid(0.3), fx_grid(1.1), fx_grid(29.6),
                               fx_grid(25.4), fx_grid(0.1), fx_grid(1.9) };
        const double un[8] = { t1[0], t1[1], t1[2], t1[3], t1[4], t1[5],
                               t2[4], t2[5] };
        int32_t X[4], Y[4];
        fx_count_begin();
        polygon_user(t1, 3);
        polygon_user(t2, 3);
        user_to_fixed(un, 4, X, Y);
        CHECK(fx_window_vs_ref(X, Y, 4, 0, "two slivers") == 0,
              "two slivers sharing an edge = their union, once each");
    }
    fx_count_end();
    winclose(gid);
}

static void fill_rule_shared_diagonal(void)
{
    long gid = fx_window(16, 16, 0);
    /* The square [0,8) x [0,8) of centres split along the diagonal
     * through the centres (k,k): moved by (eps, eps^2) they fall below
     * the diagonal, so the lower-right triangle owns them. */
    const double lr[6] = { 0, 0, 8, 0, 8, 8 };
    const double ul[6] = { 0, 0, 8, 8, 0, 8 };
    /* The other diagonal, through (k, 8-k): x+y grows, the upper-right
     * triangle owns them. */
    const double ll[6] = { 0, 0, 8, 0, 0, 8 };
    const double ur[6] = { 8, 0, 8, 8, 0, 8 };
    fx_count_begin();
    polygon_user(lr, 3);
    polygon_user(ul, 3);
    CHECK(only_rect(0, 7, 0, 7, "diagonal") == 0,
          "two triangles sharing a diagonal: each pixel once");
    blendfunction(BF_ONE, BF_ZERO);
    cpack(0xff0000ff);
    polygon_user(lr, 3);
    cpack(0xff00ff00);
    polygon_user(ul, 3);
    for (int k = 0; k < 8; k++)
        CHECK(pixel(k, k) == 0xff0000ffu, "diagonal pixel (%d,%d) belongs to "
              "the lower-right triangle: got %08x", k, k, pixel(k, k));
    fx_count_begin();
    polygon_user(ll, 3);
    polygon_user(ur, 3);
    CHECK(only_rect(0, 7, 0, 7, "anti-diagonal") == 0,
          "the other diagonal: each pixel once");
    blendfunction(BF_ONE, BF_ZERO);
    cpack(0xff0000ff);
    polygon_user(ll, 3);
    cpack(0xff00ff00);
    polygon_user(ur, 3);
    for (int k = 1; k < 8; k++)
        CHECK(pixel(k, 8 - k) == 0xff00ff00u, "anti-diagonal pixel (%d,%d) "
              "belongs to the upper-right triangle: got %08x", k, 8 - k,
              pixel(k, 8 - k));
    fx_count_end();
    winclose(gid);
}

/* Random triangles, many of whose vertices sit exactly on pixel centres,
 * half-pixel lines or rows/columns shared with other vertices. */
static int32_t nasty_coord(fx_rng *r, int size)
{
    int32_t base = (int32_t)fx_below(r, size) * IGL_SUBPIXEL_ONE;
    switch (fx_below(r, 4)) {
    case 0: return base + IGL_SUBPIXEL_ONE / 2;         /* a centre */
    case 1: return base;                                /* a pixel edge */
    case 2: return base + IGL_SUBPIXEL_ONE / 2 + (fx_below(r, 2) ? 1 : -1);
    default: return base + (int32_t)fx_below(r, IGL_SUBPIXEL_ONE);
    }
}

static void fill_rule_random_vs_reference(void)
{
    fx_target pt;
    fx_rng r;
    long bad = 0;
    fx_target_init(&pt, 24, 24);
    fx_seed(&r, 7);
    for (int k = 0; k < 3000 && bad == 0; k++) {
        int n = 3 + (int)fx_below(&r, 4);
        int32_t X[6], Y[6];
        char what[48];
        for (int i = 0; i < n; i++) {
            X[i] = nasty_coord(&r, 24);
            Y[i] = fx_below(&r, 3) == 0 && i > 0 ? Y[i - 1]
                                                 : nasty_coord(&r, 24);
        }
        fx_target_clear(&pt);
        fx_fill(&pt, X, Y, n, 0);
        snprintf(what, sizeof what, "polygon %d (%d vertices)", k, n);
        bad += fx_compare_ref(&pt, X, Y, n, 0, what);
    }
    CHECK(bad == 0, "random polygons: %ld pixels differ from the reference",
          bad);
    fx_target_free(&pt);
}

/* ---- subpixel positions ---------------------------------------------------- */

static void subpixel_steps(void)
{
    fx_target pt, base;
    long bad = 0, changed = 0, shiftbad = 0;
    const int32_t X0[3] = { 3 * 256 + 17, 14 * 256 + 201, 6 * 256 + 99 };
    const int32_t Y0[3] = { 2 * 256 + 5, 7 * 256 + 77, 15 * 256 + 250 };
    fx_target_init(&pt, 24, 24);
    fx_target_init(&base, 24, 24);
    fx_fill(&base, X0, Y0, 3, 0);
    for (int axis = 0; axis < 2; axis++) {
        fx_target prev;
        fx_target_init(&prev, 24, 24);
        memcpy(prev.color, base.color, sizeof(uint32_t) * 24 * 24);
        for (int k = 1; k <= 512; k++) {
            int32_t X[3], Y[3];
            for (int i = 0; i < 3; i++) {
                X[i] = X0[i] + (axis == 0 ? k : 0);
                Y[i] = Y0[i] + (axis == 1 ? k : 0);
            }
            fx_target_clear(&pt);
            fx_fill(&pt, X, Y, 3, 0);
            bad += fx_compare_ref(&pt, X, Y, 3, 0, "moved triangle");
            for (int p = 0; p < 24 * 24; p++)
                changed += pt.color[p] != prev.color[p];
            memcpy(prev.color, pt.color, sizeof(uint32_t) * 24 * 24);
            if (k % 256 == 0) {
                /* whole-pixel moves: the same pixels, shifted */
                int s = k / 256;
                for (int y = 0; y < 24; y++)
                    for (int x = 0; x < 24; x++) {
                        int sx = x - (axis == 0 ? s : 0);
                        int sy = y - (axis == 1 ? s : 0);
                        int want = sx >= 0 && sy >= 0 ? fx_count(&base, sx, sy)
                                                      : 0;
                        shiftbad += fx_count(&pt, x, y) != want;
                    }
            }
        }
        fx_target_free(&prev);
    }
    CHECK(bad == 0, "%ld pixels differ from the reference over 1024 "
          "1/256-pixel steps", bad);
    CHECK(shiftbad == 0, "%ld pixels wrong after whole-pixel moves",
          shiftbad);
    /* Each 1/256 step changes only pixels whose centre an edge crossed:
     * far fewer than the triangle's area over 1024 steps. */
    CHECK(changed > 0 && changed < 1024 * 3, "pixel changes over the steps: "
          "%ld", changed);
    fx_target_free(&pt);
    fx_target_free(&base);
}

static long centres_in(int64_t a, int64_t b)
{
    /* #i with a <= 256 i + 128 < b */
    int64_t lo = a - 128, hi = b - 128;
    int64_t i0 = lo >= 0 ? (lo + 255) / 256 : -((-lo) / 256);
    int64_t i1 = hi >= 0 ? (hi + 255) / 256 : -((-hi) / 256);
    return (long)(i1 - i0);
}

static void subpixel_rect_area(void)
{
    enum { S = 400 };
    fx_target pt;
    fx_rng r;
    fx_target_init(&pt, S, S);
    fx_seed(&r, 8);
    for (int k = 0; k < 24; k++) {
        int aligned = k < 8;
        int32_t x0 = (int32_t)fx_below(&r, 100 * 256);
        int32_t y0 = (int32_t)fx_below(&r, 100 * 256);
        int32_t x1 = x0 + 256 * 100 + (int32_t)fx_below(&r, 190 * 256);
        int32_t y1 = y0 + 256 * 100 + (int32_t)fx_below(&r, 190 * 256);
        long count = 0, want;
        if (aligned) {
            x0 &= ~255;
            y0 &= ~255;
            x1 &= ~255;
            y1 &= ~255;
        }
        {
            int32_t X[4] = { x0, x1, x1, x0 }, Y[4] = { y0, y0, y1, y1 };
            fx_target_clear(&pt);
            fx_fill(&pt, X, Y, 4, 0);
        }
        for (int p = 0; p < S * S; p++)
            count += pt.color[p] & 0xff;
        want = centres_in(x0, x1) * centres_in(y0, y1);
        CHECK(count == want, "rect %d: %ld pixels, want %ld", k, count, want);
        if (aligned)
            CHECK(count == (long)(x1 - x0) / 256 * ((y1 - y0) / 256),
                  "pixel-aligned rect %d: count %ld must be its area", k,
                  count);
        else
            CHECK(fabs(count - (double)(x1 - x0) * (y1 - y0) / 65536.0) <=
                      (x1 - x0 + y1 - y0) / 256.0 + 1,
                  "rect %d: count %ld far from its area", k, count);
    }
    fx_target_free(&pt);
}

/* ---- concave and self-intersecting polygons --------------------------------- */

static void concave_L_U_star(void)
{
    long gid = fx_window(32, 32, 0);
    /* Corners on pixel edges (user = edge - 0.5): areas are exact. */
    double L[12] = { 2, 2, 12, 2, 12, 5, 5, 5, 5, 12, 2, 12 };
    double U[16] = { 2, 2, 14, 2, 14, 12, 11, 12, 11, 5, 5, 5, 5, 12, 2, 12 };
    double star[10];
    int32_t X[10], Y[10];
    for (int i = 0; i < 12; i++)
        L[i] -= 0.5;
    for (int i = 0; i < 16; i++)
        U[i] -= 0.5;
    fx_count_begin();
    polygon_user(L, 6);
    CHECK(fx_drawn() == 51, "L shape: %ld pixels, want 10*3 + 3*7 = 51",
          fx_drawn());
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            int want = (x >= 2 && x < 12 && y >= 2 && y < 5) ||
                       (x >= 2 && x < 5 && y >= 5 && y < 12);
            CHECK(fx_red(x, y) == want, "L: pixel (%d,%d)", x, y);
        }
    fx_count_begin();
    polygon_user(U, 8);
    CHECK(fx_drawn() == 78, "U shape: %ld pixels, want 12*3 + 2*3*7 = 78",
          fx_drawn());
    CHECK(fx_red(8, 8) == 0 && fx_red(3, 8) == 1 && fx_red(12, 8) == 1,
          "U: the gap is empty, the arms are drawn");
    /* A pentagram: the five tips are drawn once, the pentagon in the
     * middle is covered twice by the winding and is a hole (even-odd). */
    for (int i = 0; i < 5; i++) {
        double a = PI / 2 + (2 * i) * 2 * PI / 5;
        star[2 * i] = fx_grid(16 + 14 * cos(a));
        star[2 * i + 1] = fx_grid(16 + 14 * sin(a));
    }
    fx_count_begin();
    polygon_user(star, 5);
    user_to_fixed(star, 5, X, Y);
    CHECK(fx_window_vs_ref(X, Y, 5, 0, "star") == 0, "star vs reference");
    CHECK(fx_red(16, 16) == 0 && fx_red(15, 17) == 0,
          "the star's centre is an even-odd hole");
    CHECK(fx_red(16, 27) == 1 && fx_red(16, 8) == 0,
          "the top tip is drawn, below the centre the bottom notch is empty");
    fx_count_end();
    winclose(gid);
}

static void concave_random_self_intersecting(void)
{
    enum { N = 400, S = 48 };
    fx_target pt;
    fx_rng r;
    int32_t X[N], Y[N];
    double xy[2 * N];
    long gid;
    fx_seed(&r, 9);
    for (int i = 0; i < N; i++) {
        xy[2 * i] = fx_grid(fx_uniform(&r, 0, S - 1));
        xy[2 * i + 1] = fx_grid(fx_uniform(&r, 0, S - 1));
    }
    user_to_fixed(xy, N, X, Y);
    fx_target_init(&pt, S, S);
    fx_fill(&pt, X, Y, N, 0);
    CHECK(fx_compare_ref(&pt, X, Y, N, 0, "random 400-gon") == 0,
          "a random self-intersecting polygon: even-odd, exactly");
    fx_target_free(&pt);
    /* Through the API as well (inside the window: no clip points, whose
     * rounding would move edges by up to 1/512 px). */
    gid = fx_window(S, S, 0);
    fx_count_begin();
    polygon_user(xy, N);
    CHECK(fx_window_vs_ref(X, Y, N, 0, "random 400-gon via API") == 0,
          "the same through the pipeline");
    fx_count_end();
    winclose(gid);
}

static void circle_10000_vertices(void)
{
    enum { N = 10000 };
    static double xy[2 * N];
    static int32_t X[N], Y[N];
    long gid = fx_window(100, 100, 0);
    double rad = 40;
    long drawn;
    for (int i = 0; i < N; i++) {
        double a = 2 * PI * i / N;
        xy[2 * i] = fx_grid(49.3 + rad * cos(a));
        xy[2 * i + 1] = fx_grid(50.1 + rad * sin(a));
    }
    fx_count_begin();
    polygon_user(xy, N);
    user_to_fixed(xy, N, X, Y);
    CHECK(fx_window_vs_ref(X, Y, N, 0, "circle") == 0,
          "10,000-vertex circle vs reference");
    drawn = fx_drawn();
    CHECK(fabs(drawn - PI * rad * rad) < 2 * PI * rad,
          "circle: %ld pixels, area %.0f", drawn, PI * rad * rad);
    fx_count_end();
    winclose(gid);
}

/* ---- old-style polygons --------------------------------------------------- */

static void oldstyle_inclusive(void)
{
    long gid = fx_window(32, 32, 0);
    fx_count_begin();
    rectfi(0, 0, 9, 9);
    CHECK(only_rect(0, 9, 0, 9, "rectfi") == 0,
          "rectfi(0,0,9,9) fills exactly 10x10 pixels");
    fx_count_begin();
    rectf(2.0f, 3.0f, 5.0f, 7.0f);
    CHECK(only_rect(2, 5, 3, 7, "rectf") == 0, "rectf(2,3,5,7): 4x5 pixels");
    fx_count_begin();
    rectfi(9, 9, 0, 0);
    CHECK(only_rect(0, 9, 0, 9, "rectfi reversed") == 0,
          "rectfi with the corners swapped: the same 10x10");
    fx_count_begin();
    pmv2i(2, 2);
    pdr2i(7, 2);
    pdr2i(7, 7);
    pdr2i(2, 7);
    pclos();
    CHECK(only_rect(2, 7, 2, 7, "pmv square") == 0,
          "pmv/pdr/pclos square (2,2)-(7,7): 6x6 pixels");
    {
        /* polf with a general triangle: every centre on or inside */
        const Icoord tri[3][2] = { { 1, 1 }, { 20, 5 }, { 6, 18 } };
        const double txy[6] = { 1, 1, 20, 5, 6, 18 };
        int32_t X[3], Y[3];
        fx_count_begin();
        polf2i(3, tri);
        user_to_fixed(txy, 3, X, Y);
        CHECK(fx_window_vs_ref(X, Y, 3, 1, "polf2i") == 0,
              "polf2i: inclusive coverage");
        CHECK(fx_red(20, 5) == 1 && fx_red(6, 18) == 1 && fx_red(1, 1) == 1,
              "polf2i: every vertex on a centre is drawn");
    }
    /* Degenerate old-style rectangles: the centres on the boundary. */
    fx_count_begin();
    rectfi(3, 3, 3, 3);
    CHECK(only_rect(3, 3, 3, 3, "point rect") == 0,
          "rectfi(3,3,3,3) draws pixel (3,3)");
    fx_count_begin();
    rectfi(2, 5, 8, 5);
    CHECK(only_rect(2, 8, 5, 5, "line rect") == 0,
          "rectfi(2,5,8,5) draws row 5, x 2..8");
    /* Adjacent old-style polygons may share pixels but leave no gap. */
    fx_count_overlaps_begin();
    rectfi(0, 0, 4, 9);
    rectfi(4, 0, 9, 9);
    for (int y = 0; y < 10; y++)
        for (int x = 0; x < 10; x++)
            CHECK(fx_red(x, y) == (x == 4 ? 2 : 1), "adjacent rectfi: "
                  "pixel (%d,%d) drawn %d times", x, y, fx_red(x, y));
    /* A concave old-style polygon is point sampled. */
    {
        const double Lxy[12] = { 2, 2, 12, 2, 12, 5, 5, 5, 5, 12, 2, 12 };
        int32_t X[6], Y[6];
        fx_count_begin();
        pmv2i(2, 2);
        pdr2i(12, 2);
        pdr2i(12, 5);
        pdr2i(5, 5);
        pdr2i(5, 12);
        pdr2i(2, 12);
        pclos();
        user_to_fixed(Lxy, 6, X, Y);
        CHECK(fx_window_vs_ref(X, Y, 6, 0, "old-style L") == 0,
              "a concave pmv polygon falls back to point sampling");
    }
    /* glcompat(GLC_OLDPOLYGON, 0): point sampled like bgnpolygon. */
    glcompat(GLC_OLDPOLYGON, 0);
    fx_count_begin();
    rectfi(0, 0, 9, 9);
    CHECK(only_rect(0, 8, 0, 8, "rectfi, GLC_OLDPOLYGON 0") == 0,
          "GLC_OLDPOLYGON 0: rectfi(0,0,9,9) is half-open, 9x9");
    fx_count_begin();
    pmv2i(2, 2);
    pdr2i(7, 2);
    pdr2i(7, 7);
    pdr2i(2, 7);
    pclos();
    CHECK(only_rect(2, 6, 2, 6, "pmv, GLC_OLDPOLYGON 0") == 0,
          "GLC_OLDPOLYGON 0: pmv square is 5x5");
    fx_count_begin();
    rectfi(0, 0, 4, 9);
    rectfi(4, 0, 9, 9);
    CHECK(only_rect(0, 8, 0, 8, "adjacent, GLC_OLDPOLYGON 0") == 0,
          "GLC_OLDPOLYGON 0: adjacent rects share no pixel");
    glcompat(GLC_OLDPOLYGON, 1);
    fx_count_begin();
    rectfi(0, 0, 9, 9);
    CHECK(only_rect(0, 9, 0, 9, "rectfi, GLC_OLDPOLYGON 1") == 0,
          "GLC_OLDPOLYGON 1 again: inclusive");
    fx_count_end();
    winclose(gid);
}

/* ---- degenerate polygons ------------------------------------------------- */

static void degenerate_polygons(void)
{
    long gid = fx_window(32, 32, 0);
    const double line3[6] = { 1, 1, 10, 10, 20, 20 };
    const double same3[6] = { 5, 5, 5, 5, 5, 5 };
    const double back[8] = { 2, 4, 20, 4, 10, 4, 25, 4 };
    const double two[4] = { 3, 3, 20, 9 };
    double many[200];
    fx_count_begin();
    bgnpolygon();
    endpolygon();
    bgnpolygon();
    vtx(5, 5);
    endpolygon();
    polygon_user(two, 2);
    polygon_user(line3, 3);
    polygon_user(same3, 3);
    polygon_user(back, 4);
    for (int i = 0; i < 100; i++) {
        many[2 * i] = fx_grid(1 + 0.25 * i);
        many[2 * i + 1] = fx_grid(2 + 0.125 * i);
    }
    polygon_user(many, 100);
    CHECK(fx_drawn() == 0, "degenerate bgnpolygons must draw nothing, "
          "%ld pixels drawn", fx_drawn());
    /* Repeated vertices do not change a real polygon. */
    {
        const double tri[6] = { 2, 2, 20, 4, 8, 19 };
        const double dup[12] = { 2, 2, 2, 2, 20, 4, 20, 4, 8, 19, 2, 2 };
        int32_t X[3], Y[3];
        fx_count_begin();
        polygon_user(dup, 6);
        user_to_fixed(tri, 3, X, Y);
        CHECK(fx_window_vs_ref(X, Y, 3, 0, "duplicated vertices") == 0,
              "a triangle with repeated vertices fills like the triangle");
    }
    fx_count_end();
    winclose(gid);
}

/* ---- Gouraud -------------------------------------------------------------- */

/* The thesis's scheme (II.E.2.a) for a convex polygon in window
 * coordinates: at the row through the centre, I_J and I_K at the left
 * and right edge crossings (interpolated along the edges A-B, A-C), then
 * I_Z between them.  Returns 0 when no edge crosses the row. */
static int thesis_gouraud(const double *px, const double *py,
                          const double (*col)[3], int n, double xz, double ys,
                          double out[3])
{
    double xj = 1e30, xk = -1e30, ij[3] = { 0 }, ik[3] = { 0 };
    for (int i = 0; i < n; i++) {
        int a = i, b = (i + 1) % n;
        double ya = py[a], yb = py[b];
        if (ya == yb)
            continue;
        if (ya > yb) {
            int t = a;
            a = b;
            b = t;
            ya = py[a];
            yb = py[b];
        }
        if (ys < ya || ys >= yb)
            continue;
        {
            /* |AJ| / |AB| along the edge is (ys - ya) / (yb - ya) */
            double f = (ys - ya) / (yb - ya);
            double x = px[a] + f * (px[b] - px[a]);
            double c[3];
            for (int k = 0; k < 3; k++)
                c[k] = (1 - f) * col[a][k] + f * col[b][k];
            if (x < xj) {
                xj = x;
                memcpy(ij, c, sizeof c);
            }
            if (x > xk) {
                xk = x;
                memcpy(ik, c, sizeof c);
            }
        }
    }
    if (xj > xk)
        return 0;
    for (int k = 0; k < 3; k++) {
        double f = xk > xj ? (xk - xz) / (xk - xj) : 1.0;
        /* I_Z = |ZK|/|JK| I_J + |JZ|/|JK| I_K */
        out[k] = f * ij[k] + (1 - f) * ik[k];
    }
    return 1;
}

static void draw_shaded(const double *xy, const double (*col)[3], int n)
{
    bgnpolygon();
    for (int i = 0; i < n; i++) {
        float c[3] = { (float)col[i][0], (float)col[i][1], (float)col[i][2] };
        c3f(c);
        vtx(xy[2 * i], xy[2 * i + 1]);
    }
    endpolygon();
}

static long compare_gouraud(const double *xy, const double (*col)[3], int n,
                            const char *what, int *worst_out)
{
    double px[8], py[8];
    int w, h, worst = 0;
    long bad = 0, checked = 0;
    int32_t X[8], Y[8];
    fx_size(&w, &h);
    user_to_fixed(xy, n, X, Y);
    for (int i = 0; i < n; i++) {
        px[i] = xy[2 * i] + 0.5;        /* window coordinates */
        py[i] = xy[2 * i + 1] + 0.5;
    }
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double c[3];
            unsigned p = pixel(x, y);
            if (!fx_ref_inside(X, Y, n, fx_centre(x), fx_centre(y))) {
                if (p != 0)
                    bad++;
                continue;
            }
            if (!thesis_gouraud(px, py, col, n, x + 0.5, y + 0.5, c))
                continue;
            checked++;
            for (int k = 0; k < 3; k++) {
                int want = (int)floor(c[k] * 255 + 0.5);
                int d = abs(chan(p, k) - want);
                if (d > worst)
                    worst = d;
                if (d > 1) {
                    if (bad < 4)
                        test_note("%s: pixel (%d,%d) channel %d = %d, "
                                  "thesis formula %d", what, x, y, k,
                                  chan(p, k), want);
                    bad++;
                }
            }
        }
    if (checked < 100) {
        test_note("%s: only %ld pixels checked", what, checked);
        bad++;
    }
    *worst_out = worst;
    return bad;
}

static void gouraud_quad_bilinear(void)
{
    long gid = fx_window(64, 64, 0);
    const double rectxy[8] = { 8, 8, 56, 8, 56, 40, 8, 40 };
    const double quadxy[8] = { fx_grid(10.2), fx_grid(5.7), fx_grid(50.6),
                               fx_grid(12.1), fx_grid(58.3), fx_grid(50.9),
                               fx_grid(4.4), fx_grid(40.3) };
    const double col[4][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
                               { 1, 1, 1 } };
    const double one[4][3] = { { 1, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 },
                               { 0, 0, 0 } };
    int worst;
    shademodel(GOURAUD);
    cpack(0);
    clear();
    draw_shaded(rectxy, col, 4);
    CHECK(compare_gouraud(rectxy, col, 4, "rectangle", &worst) == 0,
          "rectangle, four colours: thesis I_J/I_K/I_Z within 1/255 "
          "(worst %d)", worst);
    /* Bilinear, not planar: with only one red corner the centre of the
     * rectangle is a quarter red (a triangulation would give 0 or 1/2). */
    cpack(0);
    clear();
    draw_shaded(rectxy, one, 4);
    CHECK(abs(chan(pixel(32, 24), 0) - 64) <= 1,
          "bilinear centre: red %d, want 255/4", chan(pixel(32, 24), 0));
    CHECK(compare_gouraud(rectxy, one, 4, "one corner", &worst) == 0,
          "one red corner: thesis formulas (worst %d)", worst);
    cpack(0);
    clear();
    draw_shaded(quadxy, col, 4);
    CHECK(compare_gouraud(quadxy, col, 4, "general quad", &worst) == 0,
          "general convex quad: thesis formulas (worst %d)", worst);
    winclose(gid);
}

static void gouraud_triangle_planar(void)
{
    long gid = fx_window(64, 64, 0);
    const double xy[6] = { fx_grid(3.3), fx_grid(4.1), fx_grid(60.2),
                           fx_grid(15.6), fx_grid(22.7), fx_grid(59.4) };
    const double col[3][3] = { { 1, 0.2, 0 }, { 0, 1, 0.4 }, { 0.3, 0, 1 } };
    double det;
    long bad = 0, checked = 0;
    cpack(0);
    clear();
    draw_shaded(xy, col, 3);
    det = (xy[2] - xy[0]) * (xy[5] - xy[1]) - (xy[4] - xy[0]) * (xy[3] - xy[1]);
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            /* barycentric coordinates of the centre (user coords x, y) */
            double l1 = ((x - xy[0]) * (xy[5] - xy[1]) -
                         (xy[4] - xy[0]) * (y - xy[1])) / det;
            double l2 = ((xy[2] - xy[0]) * (y - xy[1]) -
                         (x - xy[0]) * (xy[3] - xy[1])) / det;
            double l0 = 1 - l1 - l2;
            unsigned p = pixel(x, y);
            if (l0 < 0.02 || l1 < 0.02 || l2 < 0.02)
                continue;       /* the interior */
            checked++;
            for (int k = 0; k < 3; k++) {
                double v = l0 * col[0][k] + l1 * col[1][k] + l2 * col[2][k];
                int want = (int)floor(v * 255 + 0.5);
                if (abs(chan(p, k) - want) > 1) {
                    if (bad < 4)
                        test_note("pixel (%d,%d) channel %d: %d, planar %d",
                                  x, y, k, chan(p, k), want);
                    bad++;
                }
            }
        }
    CHECK(checked > 500 && bad == 0, "triangle interior must be the planar "
          "interpolation +-1/255: %ld of %ld off", bad, checked);
    winclose(gid);
}

/* ---- flat shading ----------------------------------------------------------- */

static long pixels_with(unsigned rgba)
{
    int w, h;
    long n = 0;
    fx_size(&w, &h);
    for (long i = 0; i < (long)w * h; i++)
        n += fx_draw_pixels()[i] == rgba;
    return n;
}

static void flat_last_vertex(void)
{
    long gid = fx_window(40, 40, 0);
    const unsigned c[6] = { 0xff0000ff, 0xff00ff00, 0xffff0000, 0xff00ffff,
                            0xffff00ff, 0xffffff00 };
    shademodel(FLAT);
    cpack(0);
    clear();
    bgnpolygon();
    cpack(c[0]);
    vtx(2, 2);
    cpack(c[1]);
    vtx(30, 3);
    cpack(c[2]);
    vtx(33, 30);
    cpack(c[3]);
    vtx(4, 28);
    endpolygon();
    CHECK(pixels_with(c[3]) > 600 && pixels_with(c[3]) + pixels_with(0) ==
              40 * 40, "flat polygon: every pixel has the last vertex's "
          "colour (%ld pixels)", pixels_with(c[3]));
    /* old style: the last pdr's colour */
    cpack(0);
    clear();
    cpack(c[0]);
    pmv2i(2, 2);
    cpack(c[1]);
    pdr2i(30, 2);
    cpack(c[2]);
    pdr2i(30, 30);
    pclos();
    CHECK(pixels_with(c[2]) > 300 && pixels_with(c[2]) + pixels_with(0) ==
              40 * 40, "flat pmv polygon: the last vertex's colour");
    /* tmesh: triangle n takes vertex n+2 */
    cpack(0);
    clear();
    bgntmesh();
    for (int i = 0; i < 6; i++) {
        cpack(c[i]);
        vtx(2 + (i / 2) * 15, i % 2 ? 30 : 2);
    }
    endtmesh();
    /* triangles: (v0,v1,v2) (v3,v2,v1) (v2,v3,v4) (v5,v4,v3) */
    {
        const int probe[4][2] = { { 5, 8 }, { 14, 26 }, { 20, 8 }, { 29, 26 } };
        for (int t = 0; t < 4; t++)
            CHECK(pixel(probe[t][0], probe[t][1]) == c[t + 2],
                  "tmesh triangle %d: %08x, want vertex %d's colour %08x", t,
                  pixel(probe[t][0], probe[t][1]), t + 2, c[t + 2]);
        CHECK(pixels_with(c[0]) == 0 && pixels_with(c[1]) == 0,
              "no tmesh triangle takes vertex 0 or 1's colour");
    }
    /* qstrip: quad k takes its last vertex, 2k+3 */
    cpack(0);
    clear();
    bgnqstrip();
    for (int i = 0; i < 6; i++) {
        cpack(c[i]);
        vtx(2 + (i / 2) * 15, i % 2 ? 30 : 2);
    }
    endqstrip();
    CHECK(pixel(8, 15) == c[3] && pixel(24, 15) == c[5],
          "qstrip quads take vertices 3 and 5: %08x %08x", pixel(8, 15),
          pixel(24, 15));
    /* a flat line takes its second vertex */
    cpack(0);
    clear();
    bgnline();
    cpack(c[0]);
    vtx(1, 35);
    cpack(c[1]);
    vtx(30, 35);
    endline();
    CHECK(pixel(1, 35) == c[1] && pixel(15, 35) == c[1] &&
              pixel(30, 35) == c[1], "flat line: the second vertex's colour");
    shademodel(GOURAUD);
    winclose(gid);
}

/* ---- triangle meshes and strips --------------------------------------------- */

static long window_vs_triangles(const double (*tri)[6], int ntri,
                                const char *what)
{
    int w, h;
    long bad = 0;
    int32_t X[3][3], Y[3][3];
    fx_size(&w, &h);
    for (int t = 0; t < ntri; t++)
        user_to_fixed(tri[t], 3, X[t], Y[t]);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int want = 0;
            for (int t = 0; t < ntri; t++)
                want += fx_ref_inside(X[t], Y[t], 3, fx_centre(x),
                                      fx_centre(y));
            if (fx_red(x, y) != want) {
                if (bad < 4)
                    test_note("%s: pixel (%d,%d) drawn %d times, want %d",
                              what, x, y, fx_red(x, y), want);
                bad++;
            }
        }
    return bad;
}

static void tmesh_triangles(void)
{
    long gid = fx_window(64, 64, 0);
    const double v[4][2] = { { 10, 10 }, { 50, 12 }, { 52, 50 }, { 8, 48 } };
    /* plain: (v0,v1,v2), (v3,v2,v1) */
    const double strip[2][6] = {
        { 10, 10, 50, 12, 52, 50 }, { 8, 48, 52, 50, 50, 12 } };
    /* swaptmesh after v1: (v0,v1,v2), (v0,v2,v3) */
    const double fan[2][6] = {
        { 10, 10, 50, 12, 52, 50 }, { 10, 10, 52, 50, 8, 48 } };
    fx_count_overlaps_begin();
    bgntmesh();
    for (int i = 0; i < 4; i++)
        vtx(v[i][0], v[i][1]);
    endtmesh();
    CHECK(window_vs_triangles(strip, 2, "tmesh") == 0,
          "tmesh: triangles (v0,v1,v2) and (v3,v2,v1)");
    fx_count_begin();
    bgntmesh();
    vtx(v[0][0], v[0][1]);
    vtx(v[1][0], v[1][1]);
    swaptmesh();
    vtx(v[2][0], v[2][1]);
    vtx(v[3][0], v[3][1]);
    endtmesh();
    CHECK(window_vs_triangles(fan, 2, "swaptmesh") == 0,
          "swaptmesh after v1: triangles (v0,v1,v2) and (v0,v2,v3)");
    /* Every triangle of a mesh keeps the first one's orientation: a
     * zigzag strip whose first triangle is counter-clockwise survives
     * backface(TRUE) whole, its mirror image (clockwise) goes whole. */
    backface(TRUE);
    {
        const double ccw[4][2] = { { 10, 10 }, { 50, 12 }, { 8, 48 },
                                   { 52, 50 } };
        const double cw[4][2] = { { 50, 12 }, { 10, 10 }, { 52, 50 },
                                  { 8, 48 } };
        const double ztri[2][6] = {
            { 10, 10, 50, 12, 8, 48 }, { 52, 50, 8, 48, 50, 12 } };
        fx_count_begin();
        bgntmesh();
        for (int i = 0; i < 4; i++)
            vtx(ccw[i][0], ccw[i][1]);
        endtmesh();
        CHECK(window_vs_triangles(ztri, 2, "tmesh, backface") == 0,
              "a CCW zigzag tmesh survives backface(TRUE) whole");
        fx_count_begin();
        bgntmesh();
        for (int i = 0; i < 4; i++)
            vtx(cw[i][0], cw[i][1]);
        endtmesh();
        CHECK(fx_drawn() == 0, "the CW zigzag is removed whole (%ld)",
              fx_drawn());
    }
    backface(FALSE);
    fx_count_end();
    winclose(gid);
}

static void qstrip_quads(void)
{
    long gid = fx_window(64, 32, 0);
    double x[8] = { 2, 2, 20, 21, 39, 40, 60, 61 };
    double y[8] = { 3, 28, 4, 27, 2, 29, 5, 26 };
    int32_t X[4], Y[4];
    fx_count_begin();
    bgnqstrip();
    for (int i = 0; i < 8; i++)
        vtx(x[i], y[i]);
    endqstrip();
    /* quads (v0,v1,v3,v2), (v2,v3,v5,v4), (v4,v5,v7,v6) tile the strip */
    {
        double outline[16];
        const int order[8] = { 0, 2, 4, 6, 7, 5, 3, 1 };
        for (int i = 0; i < 8; i++) {
            outline[2 * i] = x[order[i]];
            outline[2 * i + 1] = y[order[i]];
        }
        {
            int32_t OX[8], OY[8];
            user_to_fixed(outline, 8, OX, OY);
            CHECK(fx_window_vs_ref(OX, OY, 8, 0, "qstrip") == 0,
                  "three strip quads cover the strip's outline once");
        }
    }
    /* the second quad alone */
    fx_count_begin();
    {
        const double q[8] = { x[2], y[2], x[3], y[3], x[5], y[5], x[4], y[4] };
        polygon_user(q, 4);
        user_to_fixed(q, 4, X, Y);
    }
    CHECK(fx_window_vs_ref(X, Y, 4, 0, "quad 2") == 0, "quad (v2,v3,v5,v4)");
    fx_count_end();
    winclose(gid);
}

/* ---- lines and points ------------------------------------------------------- */

static void lines_both_ends(void)
{
    long gid = fx_window(32, 32, 0);
    fx_count_begin();
    fx_line2(2, 3, 12, 3);
    CHECK(only_rect(2, 12, 3, 3, "horizontal line") == 0,
          "line (2,3)-(12,3): 11 pixels, both ends");
    fx_count_begin();
    fx_line2(12, 3, 2, 3);
    CHECK(only_rect(2, 12, 3, 3, "reversed line") == 0,
          "reversed: the same 11 pixels");
    fx_count_begin();
    move2i(5, 1);
    draw2i(5, 20);
    CHECK(only_rect(5, 5, 1, 20, "vertical draw") == 0,
          "move/draw (5,1)-(5,20): 20 pixels");
    fx_count_begin();
    fx_line2(1, 1, 9, 9);
    CHECK(fx_drawn() == 9, "diagonal (1,1)-(9,9): 9 pixels, got %ld",
          fx_drawn());
    for (int k = 1; k <= 9; k++)
        CHECK(fx_red(k, k) == 1, "diagonal pixel (%d,%d)", k, k);
    fx_count_begin();
    fx_line2(2, 2, 7, 16);
    CHECK(fx_red(2, 2) == 1 && fx_red(7, 16) == 1 && fx_drawn() == 15,
          "steep line (2,2)-(7,16): both ends and one pixel per row (%ld)",
          fx_drawn());
    /* a closed line: the square's four sides, corners once each */
    fx_count_begin();
    blendfunction(BF_ONE, BF_ZERO);
    cpack(0x1);
    bgnclosedline();
    vtx(4, 4);
    vtx(14, 4);
    vtx(14, 14);
    vtx(4, 14);
    endclosedline();
    CHECK(fx_drawn() == 40, "closed 10x10 square outline: 40 pixels, "
          "got %ld", fx_drawn());
    CHECK(fx_red(4, 9) == 1 && fx_red(9, 14) == 1 && fx_red(9, 9) == 0,
          "the closing side is drawn, the inside is not");
    /* Gouraud along a line: ends have the vertex colours */
    cpack(0);
    clear();
    bgnline();
    cpack(0xff0000ff);
    vtx(1, 25);
    cpack(0xffff0000);
    vtx(21, 25);
    endline();
    CHECK(pixel(1, 25) == 0xff0000ff && pixel(21, 25) == 0xffff0000,
          "Gouraud line ends: %08x %08x", pixel(1, 25), pixel(21, 25));
    CHECK(abs(chan(pixel(11, 25), 0) - 128) <= 1 &&
              abs(chan(pixel(11, 25), 2) - 128) <= 1,
          "Gouraud line middle: %08x", pixel(11, 25));
    fx_count_end();
    winclose(gid);
}

static void points(void)
{
    long gid = fx_window(16, 16, 0);
    fx_count_begin();
    pnt2i(5, 6);
    CHECK(only_rect(5, 5, 6, 6, "pnt2i") == 0, "pnt2i(5,6): pixel (5,6)");
    fx_count_begin();
    bgnpoint();
    vtx(1, 1);
    vtx(fx_grid(3.4), fx_grid(7.45));
    vtx(15, 15);
    vtx(16, 3);         /* outside: nothing */
    endpoint();
    CHECK(fx_drawn() == 3 && fx_red(1, 1) == 1 && fx_red(3, 7) == 1 &&
              fx_red(15, 15) == 1, "bgnpoint: three pixels (%ld)",
          fx_drawn());
    fx_count_end();
    winclose(gid);
}

int main(void)
{
    TEST_RUN(watertight_grid_mesh);
    TEST_RUN(watertight_many_seeds);
    TEST_RUN(watertight_qstrips);
    TEST_RUN(watertight_fan);
    TEST_RUN(watertight_many_vertex_bands);
    TEST_RUN(watertight_clipped_mesh);
    TEST_RUN(watertight_internal);
    TEST_RUN(fill_rule_edges_on_centres);
    TEST_RUN(fill_rule_vertex_on_centre);
    TEST_RUN(fill_rule_horizontal_vertical_edges);
    TEST_RUN(fill_rule_slivers);
    TEST_RUN(fill_rule_shared_diagonal);
    TEST_RUN(fill_rule_random_vs_reference);
    TEST_RUN(subpixel_steps);
    TEST_RUN(subpixel_rect_area);
    TEST_RUN(concave_L_U_star);
    TEST_RUN(concave_random_self_intersecting);
    TEST_RUN(circle_10000_vertices);
    TEST_RUN(oldstyle_inclusive);
    TEST_RUN(degenerate_polygons);
    TEST_RUN(gouraud_quad_bilinear);
    TEST_RUN(gouraud_triangle_planar);
    TEST_RUN(flat_last_vertex);
    TEST_RUN(tmesh_triangles);
    TEST_RUN(qstrip_quads);
    TEST_RUN(lines_both_ends);
    TEST_RUN(points);
    return test_finish();
}
