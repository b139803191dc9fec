/* SPDX-License-Identifier: MIT */
/*
 * test_raster_fill_rule.c - the rasterization rules (docs/design.md,
 * "Scan conversion"), part 2: the bottom-left fill rule and its corner
 * cases, and subpixel positions.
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
    rt_polygon_user(sq, 4);
    CHECK(rt_only_rect(2, 5, 2, 5, "ccw square") == 0,
          "square on centres: want exactly pixels 2..5 x 2..5");
    CHECK(fx_red(2, 2) == 1 && fx_red(6, 6) == 0 && fx_red(6, 2) == 0 &&
          fx_red(2, 6) == 0, "corner pixels: bottom-left in, others out");
    fx_count_begin();
    rt_polygon_user(sq_cw, 4);
    CHECK(rt_only_rect(2, 5, 2, 5, "cw square") == 0,
          "the rule must not depend on the orientation");
    /* The same through the internal rasterizer. */
    {
        fx_target pt;
        int32_t X[4], Y[4];
        fx_target_init(&pt, 16, 16);
        rt_user_to_fixed(sq, 4, X, Y);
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
    rt_polygon_user(up, 3);
    for (int x = 0; x < 16; x++)
        CHECK(fx_red(x, 1) == (x >= 1 && x <= 8), "apex up: row 1 pixel %d",
              x);
    CHECK(fx_red(5, 9) == 0, "apex up: the apex pixel is on the top: out");
    CHECK(fx_red(5, 8) == 1, "apex up: the pixel below the apex is in");
    rt_user_to_fixed(up, 3, X, Y);
    CHECK(fx_window_vs_ref(X, Y, 3, 0, "apex up") == 0, "apex up vs reference");

    fx_count_begin();
    rt_polygon_user(left, 3);
    CHECK(fx_red(2, 5) == 1, "apex left on a centre: in");
    CHECK(fx_red(1, 5) == 0, "left of the apex: out");
    CHECK(fx_red(8, 5) == 0 && fx_red(7, 5) == 1,
          "the vertical right edge on centres x=8: out, x=7 in");
    rt_user_to_fixed(left, 3, X, Y);
    CHECK(fx_window_vs_ref(X, Y, 3, 0, "apex left") == 0,
          "apex left vs reference");

    fx_count_begin();
    rt_polygon_user(right, 3);
    CHECK(fx_red(8, 5) == 0, "apex right on a centre: out");
    CHECK(fx_red(7, 5) == 1, "next to the apex: in");
    CHECK(fx_red(2, 5) == 1 && fx_red(2, 2) == 1 && fx_red(2, 9) == 0,
          "the vertical left edge on centres x=2: in below the top row");
    /* The bottom-left vertex (2,1) on a centre: both edges cross row 1
     * at x=2, the span is empty (the sample moved by (eps, eps^2) leaves
     * the wedge). */
    CHECK(fx_red(2, 1) == 0, "bottom corner on a centre: out");
    rt_user_to_fixed(right, 3, X, Y);
    CHECK(fx_window_vs_ref(X, Y, 3, 0, "apex right") == 0,
          "apex right vs reference");

    fx_count_begin();
    rt_polygon_user(down, 3);
    CHECK(fx_red(5, 1) == 0, "apex down on a centre: the span is empty");
    CHECK(fx_red(5, 2) == 1, "just above the apex: in");
    CHECK(fx_red(5, 9) == 0 && fx_red(4, 8) == 1,
          "the top edge on row 9's centres: out");
    rt_user_to_fixed(down, 3, X, Y);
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
    rt_polygon_user(a, 4);
    CHECK(rt_only_rect(1, 6, 2, 5, "edges on centres") == 0,
          "edges on centres");
    fx_count_begin();
    rt_polygon_user(b, 4);
    CHECK(rt_only_rect(1, 4, 1, 3, "edges between centres") == 0,
          "edges between centres");
    fx_count_begin();
    rt_polygon_user(c, 4);
    CHECK(rt_only_rect(4, 8, 4, 8, "edges just past centres") == 0,
          "edges 1/256 past the centres");
    fx_count_begin();
    rt_polygon_user(d, 4);
    CHECK(rt_only_rect(3, 7, 3, 7, "edges just before centres") == 0,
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
    rt_polygon_user(s1, 4);
    CHECK(rt_only_rect(3, 3, 0, 19, "sliver") == 0, "0.8 px sliver: column 3");
    fx_count_begin();
    rt_polygon_user(s2, 4);
    CHECK(fx_drawn() == 0, "0.3 px sliver between centres draws nothing");
    fx_count_begin();
    rt_polygon_user(s3, 4);
    CHECK(rt_only_rect(0, 24, 4, 4, "1 px sliver") == 0,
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
        rt_polygon_user(t1, 3);
        rt_polygon_user(t2, 3);
        rt_user_to_fixed(un, 4, X, Y);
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
    rt_polygon_user(lr, 3);
    rt_polygon_user(ul, 3);
    CHECK(rt_only_rect(0, 7, 0, 7, "diagonal") == 0,
          "two triangles sharing a diagonal: each pixel once");
    blendfunction(BF_ONE, BF_ZERO);
    cpack(0xff0000ff);
    rt_polygon_user(lr, 3);
    cpack(0xff00ff00);
    rt_polygon_user(ul, 3);
    for (int k = 0; k < 8; k++)
        CHECK(rt_pixel(k, k) == 0xff0000ffu, "diagonal pixel (%d,%d) belongs to "
              "the lower-right triangle: got %08x", k, k, rt_pixel(k, k));
    fx_count_begin();
    rt_polygon_user(ll, 3);
    rt_polygon_user(ur, 3);
    CHECK(rt_only_rect(0, 7, 0, 7, "anti-diagonal") == 0,
          "the other diagonal: each pixel once");
    blendfunction(BF_ONE, BF_ZERO);
    cpack(0xff0000ff);
    rt_polygon_user(ll, 3);
    cpack(0xff00ff00);
    rt_polygon_user(ur, 3);
    for (int k = 1; k < 8; k++)
        CHECK(rt_pixel(k, 8 - k) == 0xff00ff00u, "anti-diagonal pixel (%d,%d) "
              "belongs to the upper-right triangle: got %08x", k, 8 - k,
              rt_pixel(k, 8 - k));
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

int main(void)
{
    TEST_RUN(fill_rule_edges_on_centres);
    TEST_RUN(fill_rule_vertex_on_centre);
    TEST_RUN(fill_rule_horizontal_vertical_edges);
    TEST_RUN(fill_rule_slivers);
    TEST_RUN(fill_rule_shared_diagonal);
    TEST_RUN(fill_rule_random_vs_reference);
    TEST_RUN(subpixel_steps);
    TEST_RUN(subpixel_rect_area);
    return test_finish();
}
