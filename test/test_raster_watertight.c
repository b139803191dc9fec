/* SPDX-License-Identifier: MIT */
/*
 * test_raster_watertight.c - the rasterization rules (docs/design.md,
 * "Scan conversion"), part 1: watertight meshes (grids, strips, fans,
 * many vertices, clipped meshes) - every pixel drawn exactly once.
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
#include "raster_help.h"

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
    fx_vtx2(g->x[k], g->y[k]);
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
                    fx_vtx2(cx, cy);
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
    fx_vtx2(fx_grid(57.3), fx_grid(71.9));
    fx_vtx2(px[0], py[0]);
    for (int k = 1; k <= n; k++) {
        swaptmesh();
        fx_vtx2(px[k % n], py[k % n]);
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
            fx_vtx2(lx[k][m], ly[k][m]);
        for (int m = M - 1; m >= 0; m--)
            fx_vtx2(lx[k + 1][m], ly[k + 1][m]);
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

int main(void)
{
    TEST_RUN(watertight_grid_mesh);
    TEST_RUN(watertight_many_seeds);
    TEST_RUN(watertight_qstrips);
    TEST_RUN(watertight_fan);
    TEST_RUN(watertight_many_vertex_bands);
    TEST_RUN(watertight_clipped_mesh);
    TEST_RUN(watertight_internal);
    return test_finish();
}
