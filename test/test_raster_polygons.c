/* SPDX-License-Identifier: MIT */
/*
 * test_raster_polygons.c - the rasterization rules (docs/design.md,
 * "Scan conversion"), part 3: concave and self-intersecting polygons,
 * polygons of any vertex count, old-style inclusive coverage and
 * degenerate polygons.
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

static const double PI = 3.14159265358979323846;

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
    rt_polygon_user(L, 6);
    CHECK(fx_drawn() == 51, "L shape: %ld pixels, want 10*3 + 3*7 = 51",
          fx_drawn());
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            int want = (x >= 2 && x < 12 && y >= 2 && y < 5) ||
                       (x >= 2 && x < 5 && y >= 5 && y < 12);
            CHECK(fx_red(x, y) == want, "L: pixel (%d,%d)", x, y);
        }
    fx_count_begin();
    rt_polygon_user(U, 8);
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
    rt_polygon_user(star, 5);
    rt_user_to_fixed(star, 5, X, Y);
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
    rt_user_to_fixed(xy, N, X, Y);
    fx_target_init(&pt, S, S);
    fx_fill(&pt, X, Y, N, 0);
    CHECK(fx_compare_ref(&pt, X, Y, N, 0, "random 400-gon") == 0,
          "a random self-intersecting polygon: even-odd, exactly");
    fx_target_free(&pt);
    /* Through the API as well (inside the window: no clip points, whose
     * rounding would move edges by up to 1/512 px). */
    gid = fx_window(S, S, 0);
    fx_count_begin();
    rt_polygon_user(xy, N);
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
    rt_polygon_user(xy, N);
    rt_user_to_fixed(xy, N, X, Y);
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
    CHECK(rt_only_rect(0, 9, 0, 9, "rectfi") == 0,
          "rectfi(0,0,9,9) fills exactly 10x10 pixels");
    fx_count_begin();
    rectf(2.0f, 3.0f, 5.0f, 7.0f);
    CHECK(rt_only_rect(2, 5, 3, 7, "rectf") == 0, "rectf(2,3,5,7): 4x5 pixels");
    fx_count_begin();
    rectfi(9, 9, 0, 0);
    CHECK(rt_only_rect(0, 9, 0, 9, "rectfi reversed") == 0,
          "rectfi with the corners swapped: the same 10x10");
    fx_count_begin();
    pmv2i(2, 2);
    pdr2i(7, 2);
    pdr2i(7, 7);
    pdr2i(2, 7);
    pclos();
    CHECK(rt_only_rect(2, 7, 2, 7, "pmv square") == 0,
          "pmv/pdr/pclos square (2,2)-(7,7): 6x6 pixels");
    {
        /* polf with a general triangle: every centre on or inside */
        const Icoord tri[3][2] = { { 1, 1 }, { 20, 5 }, { 6, 18 } };
        const double txy[6] = { 1, 1, 20, 5, 6, 18 };
        int32_t X[3], Y[3];
        fx_count_begin();
        polf2i(3, tri);
        rt_user_to_fixed(txy, 3, X, Y);
        CHECK(fx_window_vs_ref(X, Y, 3, 1, "polf2i") == 0,
              "polf2i: inclusive coverage");
        CHECK(fx_red(20, 5) == 1 && fx_red(6, 18) == 1 && fx_red(1, 1) == 1,
              "polf2i: every vertex on a centre is drawn");
    }
    /* Degenerate old-style rectangles: the centres on the boundary. */
    fx_count_begin();
    rectfi(3, 3, 3, 3);
    CHECK(rt_only_rect(3, 3, 3, 3, "point rect") == 0,
          "rectfi(3,3,3,3) draws pixel (3,3)");
    fx_count_begin();
    rectfi(2, 5, 8, 5);
    CHECK(rt_only_rect(2, 8, 5, 5, "line rect") == 0,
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
        rt_user_to_fixed(Lxy, 6, X, Y);
        CHECK(fx_window_vs_ref(X, Y, 6, 0, "old-style L") == 0,
              "a concave pmv polygon falls back to point sampling");
    }
    /* glcompat(GLC_OLDPOLYGON, 0): point sampled like bgnpolygon. */
    glcompat(GLC_OLDPOLYGON, 0);
    fx_count_begin();
    rectfi(0, 0, 9, 9);
    CHECK(rt_only_rect(0, 8, 0, 8, "rectfi, GLC_OLDPOLYGON 0") == 0,
          "GLC_OLDPOLYGON 0: rectfi(0,0,9,9) is half-open, 9x9");
    fx_count_begin();
    pmv2i(2, 2);
    pdr2i(7, 2);
    pdr2i(7, 7);
    pdr2i(2, 7);
    pclos();
    CHECK(rt_only_rect(2, 6, 2, 6, "pmv, GLC_OLDPOLYGON 0") == 0,
          "GLC_OLDPOLYGON 0: pmv square is 5x5");
    fx_count_begin();
    rectfi(0, 0, 4, 9);
    rectfi(4, 0, 9, 9);
    CHECK(rt_only_rect(0, 8, 0, 8, "adjacent, GLC_OLDPOLYGON 0") == 0,
          "GLC_OLDPOLYGON 0: adjacent rects share no pixel");
    glcompat(GLC_OLDPOLYGON, 1);
    fx_count_begin();
    rectfi(0, 0, 9, 9);
    CHECK(rt_only_rect(0, 9, 0, 9, "rectfi, GLC_OLDPOLYGON 1") == 0,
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
    fx_vtx2(5, 5);
    endpolygon();
    rt_polygon_user(two, 2);
    rt_polygon_user(line3, 3);
    rt_polygon_user(same3, 3);
    rt_polygon_user(back, 4);
    for (int i = 0; i < 100; i++) {
        many[2 * i] = fx_grid(1 + 0.25 * i);
        many[2 * i + 1] = fx_grid(2 + 0.125 * i);
    }
    rt_polygon_user(many, 100);
    CHECK(fx_drawn() == 0, "degenerate bgnpolygons must draw nothing, "
          "%ld pixels drawn", fx_drawn());
    /* Repeated vertices do not change a real polygon. */
    {
        const double tri[6] = { 2, 2, 20, 4, 8, 19 };
        const double dup[12] = { 2, 2, 2, 2, 20, 4, 20, 4, 8, 19, 2, 2 };
        int32_t X[3], Y[3];
        fx_count_begin();
        rt_polygon_user(dup, 6);
        rt_user_to_fixed(tri, 3, X, Y);
        CHECK(fx_window_vs_ref(X, Y, 3, 0, "duplicated vertices") == 0,
              "a triangle with repeated vertices fills like the triangle");
    }
    fx_count_end();
    winclose(gid);
}

int main(void)
{
    TEST_RUN(concave_L_U_star);
    TEST_RUN(concave_random_self_intersecting);
    TEST_RUN(circle_10000_vertices);
    TEST_RUN(oldstyle_inclusive);
    TEST_RUN(degenerate_polygons);
    return test_finish();
}
