/* SPDX-License-Identifier: MIT */
/*
 * test_robust_extremes.c - never crash, never write out of bounds, whatever
 * the program does (docs/design.md, "Errors"): calls before winopen, misused
 * calls and unknown tokens (one warning each, naming the call, then
 * ignored), NaN, infinities, 1e30, w <= 0, huge viewports, huge and
 * degenerate polygons, lines and points, and a fixed-seed fuzz loop of
 * random primitives and state changes.  Run it under `make test SANITIZE=1`
 * for the out-of-bounds half; without the sanitizer a canary window checks
 * that nothing else was written.
 *
 * The library reports each kind of warning once per process; every case
 * runs in its own child process (forked from a parent that opened no
 * window), so each starts with no kind reported yet, and a case that
 * crashes or hangs fails on its own instead of taking the rest along.
 *
 * This program: NaN, infinities, 1e30, w <= 0, huge viewports, huge
 * and degenerate polygons, lines and points.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include "robust_help.h"

static const double PI = 3.14159265358979323846;

/* ---- extreme coordinates --------------------------------------------------------- */

static void tri(double ax, double ay, double bx, double by, double cx,
                double cy)
{
    bgnpolygon();
    fx_vtx2(ax, ay);
    fx_vtx2(bx, by);
    fx_vtx2(cx, cy);
    endpolygon();
}

static void nan_inf_huge_vertices(void)
{
    const double bad[] = { NAN, INFINITY, -INFINITY };
    long gid = fx_window(64, 48, 0);
    fx_warn_begin();
    for (int b = 0; b < 3; b++)
        for (int pos = 0; pos < 6; pos++) {
            double c[6] = { 10, 10, 50, 12, 30, 40 };
            c[pos] = bad[b];
            rb_blank();
            tri(c[0], c[1], c[2], c[3], c[4], c[5]);
            CHECK(fx_drawn() == 0, "a triangle with %g in coordinate %d is "
                  "dropped (%ld pixels)", bad[b], pos, fx_drawn());
            rb_blank();
            bgnline();
            fx_vtx2(c[0], c[1]);
            fx_vtx2(c[2], c[3]);
            fx_vtx2(c[4], c[5]);
            endline();
            bgnpoint();
            fx_vtx2(c[pos & ~1], c[pos | 1]);
            endpoint();
            pnt2(c[pos & ~1], c[pos | 1]);
            CHECK(fx_drawn() <= 64, "lines/points with %g: only the finite "
                  "segment (%ld)", bad[b], fx_drawn());
        }
    /* w = NaN, w = inf */
    rb_blank();
    bgnpolygon();
    fx_vtx4(10, 10, 0, 1);
    fx_vtx4(50, 10, 0, NAN);
    fx_vtx4(30, 40, 0, 1);
    endpolygon();
    bgnpolygon();
    fx_vtx4(10, 10, 0, INFINITY);
    fx_vtx4(50, 10, 0, 1);
    fx_vtx4(30, 40, 0, 1);
    endpolygon();
    CHECK(fx_drawn() == 0, "w = NaN or inf: dropped (%ld)", fx_drawn());
    /* (0,0) (1e30,0) (0,1e30): everything from the centre of pixel
     * (0,0) up and right - the whole window (its left and bottom edges
     * lie on centres and are in). */
    rb_blank();
    tri(0, 0, 1e30, 0, 0, 1e30);
    CHECK(fx_drawn() == 64 * 48, "1e30 triangle covers the window: %ld",
          fx_drawn());
    rb_blank();
    tri(0, 0, -1e30, 0, 0, -1e30);
    CHECK(fx_drawn() == 0, "-1e30 triangle is below and left: %ld", fx_drawn());
    rb_blank();
    tri(-1e30, -1e30, 1e30, -1e30, 0, 1e30);
    CHECK(fx_drawn() == 64 * 48, "+-1e30 triangle covers the window: %ld",
          fx_drawn());
    rb_blank();
    tri(1e38, 1e38, -1e38, 1e38, 0, -1e38);
    CHECK(fx_drawn() == 64 * 48, "+-1e38 triangle covers the window: %ld",
          fx_drawn());
    /* lines: (0,0)-(1e30,1e30) is the diagonal, (-1e30,5)-(1e30,5) a row */
    rb_blank();
    fx_line2(0, 0, 1e30, 1e30);
    {
        long diag = 0;
        for (int k = 0; k < 48; k++)
            diag += fx_draw_pixels()[k * 64 + k] != 0;
        CHECK(diag == 48 && fx_drawn() == 48, "1e30 diagonal: %ld on it, %ld "
              "drawn", diag, fx_drawn());
    }
    rb_blank();
    fx_line2(-1e30, 5, 1e30, 5);
    {
        long row = 0;
        for (int x = 0; x < 64; x++)
            row += fx_draw_pixels()[5 * 64 + x] != 0;
        CHECK(row == 64 && fx_drawn() == 64, "1e30 horizontal line: row 5 "
              "(%ld, %ld drawn)", row, fx_drawn());
    }
    rb_blank();
    pnt2(1e30f, 5);
    pnt2(-1e30f, 5);
    pnt2(5, 1e30f);
    CHECK(fx_drawn() == 0, "points at 1e30 draw nothing");
    /* transforms that overflow to infinity */
    rb_blank();
    pushmatrix();
    scale(1e30f, 1e30f, 1);
    tri(1e10, 1e10, 2e10, 1e10, 1e10, 2e10);
    tri(0.1, 0.1, 0.2, 0.1, 0.1, 0.2);
    popmatrix();
    /* Every vertex lands at 1e29 or more (or overflows to infinity):
     * both triangles lie wholly off the window. */
    CHECK(fx_drawn() == 0, "overflowing transforms drew %ld pixels",
          fx_drawn());
    fx_warn_end();
    winclose(gid);
}

static void w_zero_and_negative(void)
{
    long gid = fx_window(64, 48, 0);
    fx_rng r;
    fx_seed(&r, 41);
    /* random mixtures of w > 0, w = 0, w < 0 (the clipper keeps only the
     * w > 0 side); nothing may be drawn outside the window */
    for (int k = 0; k < 300; k++) {
        int n = 3 + (int)fx_below(&r, 6);
        rb_blank();
        bgnpolygon();
        for (int i = 0; i < n; i++) {
            double w = fx_below(&r, 3) == 0 ? 0 : fx_uniform(&r, -2, 2);
            fx_vtx4(fx_uniform(&r, -100, 200) * w, fx_uniform(&r, -100, 200) * w,
                    fx_uniform(&r, -2, 2), w);
        }
        endpolygon();
        bgnline();
        fx_vtx4(fx_uniform(&r, -100, 200), 3, 0, fx_uniform(&r, -1, 1));
        fx_vtx4(fx_uniform(&r, -100, 200), 9, 0, fx_uniform(&r, -1, 1));
        endline();
    }
    /* a triangle with one vertex at w = 0 under perspective */
    perspective(600, 64.0f / 48, 0.1f, 100);
    rb_blank();
    bgnpolygon();
    fx_vtx4(-1, -1, -5, 1);
    fx_vtx4(1, -1, -5, 1);
    fx_vtx4(0, 1, -1, 0);
    endpolygon();
    CHECK(fx_drawn() > 0 && fx_drawn() <= 64 * 48, "w = 0 vertex under "
          "perspective: %ld pixels", fx_drawn());
    winclose(gid);
}

static void huge_viewports(void)
{
    long gid = fx_window(64, 48, 0);
    const short vps[][4] = {
        { -32768, 32767, -32768, 32767 },
        { 32767, -32768, 32767, -32768 },       /* reflected */
        { -32768, -30000, -32768, -30000 },     /* far off the window */
        { 30000, 32767, 30000, 32767 },
        { 10, 10, 20, 20 },                     /* one pixel wide */
        { 20, 10, 10, 20 },
    };
    /* What the full-window quad must cover: the viewport's pixels inside
     * the window (viewport(3G): left..right x bottom..top, either way
     * round). */
    const long want_fill[] = {64 * 48, 64 * 48, 0, 0, 1, 11 * 11};
    for (int k = 0; k < 6; k++) {
        int lo_x = vps[k][0] < vps[k][1] ? vps[k][0] : vps[k][1];
        int hi_x = vps[k][0] < vps[k][1] ? vps[k][1] : vps[k][0];
        int lo_y = vps[k][2] < vps[k][3] ? vps[k][2] : vps[k][3];
        int hi_y = vps[k][2] < vps[k][3] ? vps[k][3] : vps[k][2];
        long outside = 0;
        viewport(vps[k][0], vps[k][1], vps[k][2], vps[k][3]);
        scrmask(0, 63, 0, 47);
        rb_blank();
        tri(-0.5, -0.5, 63.5, -0.5, 63.5, 47.5);
        tri(-0.5, -0.5, 63.5, 47.5, -0.5, 47.5);
        rectfi(0, 0, 63, 47);
        CHECK(fx_drawn() == want_fill[k], "viewport %d: the quad covers %ld "
              "pixels, want %ld", k, fx_drawn(), want_fill[k]);
        linewidth(5);
        fx_line2(-0.5, -0.5, 63.5, 47.5);
        linewidth(1);
        pnt2(32, 24);
        /* The 5-wide line may stand out of the viewport by its half
         * width (2) and an end pixel, no more. */
        for (int y = 0; y < 48; y++)
            for (int x = 0; x < 64; x++)
                outside += fx_draw_pixels()[y * 64 + x] != 0 &&
                           (x < lo_x - 3 || x > hi_x + 3 || y < lo_y - 3 ||
                            y > hi_y + 3);
        CHECK(outside == 0, "viewport %d: %ld pixels far outside it", k,
              outside);
        if (k == 0) {
            /* the window is a small part of the viewport's middle: the
             * full-NDC quad covers it all */
            CHECK(fx_drawn() == 64 * 48, "huge viewport: the window is "
                  "covered (%ld)", fx_drawn());
        }
        if (k == 2 || k == 3)
            CHECK(fx_drawn() == 0, "viewport %d off the window: nothing "
                  "(%ld)", k, fx_drawn());
    }
    /* the screen mask beyond the window */
    viewport(0, 63, 0, 47);
    scrmask(-32768, 32767, -32768, 32767);
    rb_blank();
    rectfi(-100, -100, 200, 200);
    CHECK(fx_drawn() == 64 * 48, "a huge screen mask is cut to the window");
    rb_blank();
    scrmask(100, 200, 100, 200);
    rectfi(-100, -100, 200, 200);
    CHECK(fx_drawn() == 0, "a screen mask off the window draws nothing");
    winclose(gid);
}

static void huge_and_degenerate_polygons(void)
{
    enum { N = 100000 };
    static float pts[N][2];
    long gid = fx_window(64, 48, 0);
    long single;
    fx_rng r;
    fx_seed(&r, 42);
    /* degenerate ones draw nothing and do not crash */
    rb_blank();
    for (int k = 0; k < 200; k++) {
        /* integer points and quarter steps: exactly collinear */
        int n = (int)fx_below(&r, 6);
        double x = (double)fx_below(&r, 64), y = (double)fx_below(&r, 48);
        double dx = (double)(fx_below(&r, 61) - 30);
        double dy = (double)(fx_below(&r, 61) - 30);
        bgnpolygon();
        for (int i = 0; i < n; i++) {
            double t = fx_below(&r, 5) / 4.0;
            fx_vtx2(k & 1 ? x : x + t * dx, k & 1 ? y : y + t * dy);
        }
        endpolygon();
    }
    CHECK(fx_drawn() == 0, "collinear and coincident polygons: %ld pixels",
          fx_drawn());
    /* a 10,000-vertex random polygon, clipped */
    rb_blank();
    bgnpolygon();
    for (int i = 0; i < 10000; i++)
        fx_vtx2(fx_uniform(&r, -20, 84), fx_uniform(&r, -20, 68));
    endpolygon();
    CHECK(fx_drawn() > 0, "10,000 random vertices draw something");
    /* A circle traced once, then 5 times over the same 20,000 vertices
     * (100,000 in all): even-odd, 5 coincident windings = 1.  Traced 4
     * times (80,000): nothing. */
    for (int i = 0; i < N; i++) {
        double a = 2 * PI * (i % 20000) / 20000;
        pts[i][0] = (float)fx_grid(31.7 + 20 * cos(a));
        pts[i][1] = (float)fx_grid(23.2 + 20 * sin(a));
    }
    fx_count_begin();
    bgnpolygon();
    for (int i = 0; i < 20000; i++)
        v2f(pts[i]);
    endpolygon();
    single = fx_drawn();
    {
        unsigned *once = malloc(sizeof *once * 64 * 48);
        long diff = 0;
        memcpy(once, fx_draw_pixels(), sizeof *once * 64 * 48);
        fx_count_begin();
        bgnpolygon();
        for (int i = 0; i < N; i++)
            v2f(pts[i]);
        endpolygon();
        for (int i = 0; i < 64 * 48; i++)
            diff += fx_draw_pixels()[i] != once[i];
        CHECK(single > 1000 && diff == 0, "100,000 vertices, 5 windings: "
              "the single circle (%ld pixels differ)", diff);
        free(once);
    }
    fx_count_begin();
    bgnpolygon();
    for (int i = 0; i < 80000; i++)
        v2f(pts[i]);
    endpolygon();
    CHECK(fx_drawn() == 0, "80,000 vertices, 4 windings: even, nothing (%ld)",
          fx_drawn());
    fx_count_end();
    /* a 100,000-vertex self-intersecting random walk */
    {
        double x = 32, y = 24;
        rb_blank();
        bgnpolygon();
        for (int i = 0; i < N; i++) {
            x += fx_uniform(&r, -3, 3);
            y += fx_uniform(&r, -3, 3);
            x = x < -10 ? -10 : x > 74 ? 74 : x;
            y = y < -10 ? -10 : y > 58 ? 58 : y;
            fx_vtx2(x, y);
        }
        endpolygon();
        CHECK(fx_drawn() > 0 && fx_drawn() <= 64 * 48, "100,000-vertex random "
              "walk: %ld pixels", fx_drawn());
    }
    /* polf and old-style polygons of 10,000 vertices */
    {
        static float fp[10000][3];
        for (int i = 0; i < 10000; i++) {
            double a = 2 * PI * i / 10000;
            fp[i][0] = (float)(30 + 15 * cos(a));
            fp[i][1] = (float)(24 + 15 * sin(a));
            fp[i][2] = 0;
        }
        rb_blank();
        polf(10000, fp);
        CHECK(fx_drawn() > 600, "polf with 10,000 vertices (%ld)", fx_drawn());
        rb_blank();
        poly(10000, fp);
        CHECK(fx_drawn() > 60, "poly with 10,000 vertices (%ld)", fx_drawn());
    }
    winclose(gid);
}

static void far_off_screen(void)
{
    long gid = fx_window(64, 48, 0);
    const double off[4][2] = { { 1e9, 0 }, { -1e9, 0 }, { 0, 1e9 },
                               { 0, -1e9 } };
    for (int k = 0; k < 4; k++) {
        double ox = off[k][0], oy = off[k][1];
        rb_blank();
        tri(ox + 10, oy + 10, ox + 50, oy + 10, ox + 30, oy + 40);
        tri(ox - 1e6, oy - 1e6, ox + 1e6, oy - 1e6, ox, oy + 1e6);
        fx_line2(ox, oy, ox + 60, oy + 40);
        pnt2((float)ox, (float)oy);
        rectf((float)(ox - 5), (float)(oy - 5), (float)(ox + 5),
              (float)(oy + 5));
        CHECK(fx_drawn() == 0, "1e9 off-screen (%g, %g): %ld pixels", ox, oy,
              fx_drawn());
        /* the same through a translation */
        pushmatrix();
        translate((float)ox, (float)oy, 0);
        tri(10, 10, 50, 10, 30, 40);
        popmatrix();
        CHECK(fx_drawn() == 0, "translated 1e9 off-screen: %ld pixels",
              fx_drawn());
    }
    winclose(gid);
}

static void lines_and_points_extreme(void)
{
    long gid = fx_window(64, 48, 0);
    const double vals[] = { 0, 10, -10, 63, 1e30, -1e30, 1e9, NAN, INFINITY,
                            -INFINITY, 1e-30, 47.5 };
    enum { NV = sizeof vals / sizeof vals[0] };
    for (int w = 1; w <= 255; w += 127) {
        linewidth((short)w);
        unsigned *all = NULL, *finite = NULL;
        long differ = 0;
        /* Everything, then only the primitives whose coordinates are all
         * finite: a NaN or infinite end must draw nothing at all. */
        for (int pass = 0; pass < 2; pass++) {
            rb_blank();
            for (int a = 0; a < NV; a++)
                for (int b = 0; b < NV; b++) {
                    double c = vals[(a + b) % NV], d = vals[(a + 3) % NV];
                    int ab = isfinite(vals[a]) && isfinite(vals[b]);
                    if (!pass || (ab && isfinite(c)))
                        fx_line2(vals[a], vals[b], vals[b], c);
                    if (!pass || (ab && isfinite(d))) {
                        move2((float)vals[a], (float)vals[b]);
                        draw2((float)d, (float)vals[b]);
                    }
                    if (!pass || ab)
                        pnt2((float)vals[a], (float)vals[b]);
                }
            if (pass)
                finite = fx_copy_pixels();
            else
                all = fx_copy_pixels();
        }
        for (int i = 0; all && finite && i < 64 * 48; i++)
            differ += all[i] != finite[i];
        CHECK(differ == 0, "linewidth %d: the non-finite primitives changed "
              "%ld pixels", w, differ);
        CHECK(fx_drawn() > 0, "linewidth %d: the finite ones drew nothing", w);
        free(all);
        free(finite);
    }
    linewidth(1);
    /* a wide line along the border stays inside */
    linewidth(9);
    rb_blank();
    fx_line2(0, 0, 63, 0);
    {
        long rows = 0;
        for (int y = 0; y < 48; y++)
            rows += fx_draw_pixels()[y * 64 + 30] != 0;
        CHECK(rows == 5, "a 9-wide line on row 0 keeps rows 0..4 (%ld)",
              rows);
    }
    linewidth(1);
    winclose(gid);
}

/* ---- lines that must return ---------------------------------------------------- */

/* A line from w = 1e17 to a point at infinity (w = 0), through the
 * identity matrix: the clipper leaves the w = 0 end, 1/w makes the
 * window coordinates NaN. */
static void line_to_w0_returns(void)
{
    Matrix id = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 },
                  { 0, 0, 0, 1 } };
    const float a[4] = { 0, 0, 0, 1e17f }, b[4] = { 0, 0, 0, 0 };
    const float c[4] = { 0, 0, 0, -1 };
    fx_window(16, 16, 0);
    loadmatrix(id);
    bgnline();
    v4f(a);
    v4f(b);
    endline();
    bgnline();
    v4f(a);
    v4f(c);
    endline();
    /* Every point of both lines is the origin in normalized coordinates
     * (x = y = 0, whatever w): at most the window's centre pixel. */
    CHECK(fx_drawn() == 0 || (fx_drawn() == 1 && fx_draw_pixels()[8 * 16 + 8]),
          "the lines drew %ld pixels, not just the centre", fx_drawn());
}

/* NaN window coordinates straight into the line rasterizer. */
static void raster_nan_line_returns(void)
{
    fx_target pt;
    struct igl_raster_mode m;
    const float p0[2] = { 5.5f, 5.5f }, p1[2] = { NAN, NAN };
    const float p2[2] = { INFINITY, 3.5f };
    const float c[4] = { 1, 1, 1, 1 };
    long n = 0;
    fx_target_init(&pt, 16, 16);
    memset(&m, 0, sizeof m);
    m.blend_src = BF_ONE;
    m.blend_dst = BF_ZERO;
    igl_raster_line(&pt.t, &m, p0, 0, c, p1, 0, c, 1);
    igl_raster_line(&pt.t, &m, p1, 0, c, p0, 0, c, 3);
    igl_raster_line(&pt.t, &m, p0, 0, c, p2, 0, c, 1);
    igl_raster_point(&pt.t, &m, p1, 0, c);
    for (int i = 0; i < 16 * 16; i++)
        n += pt.color[i] != 0;
    CHECK(n <= 16 + 16 * 3, "NaN lines draw at most their finite part (%ld)",
          n);
    fx_target_free(&pt);
}

int main(void)
{
    CHILD_RUN(nan_inf_huge_vertices);
    CHILD_RUN(w_zero_and_negative);
    CHILD_RUN(huge_viewports);
    CHILD_RUN(huge_and_degenerate_polygons);
    CHILD_RUN(far_off_screen);
    CHILD_RUN(lines_and_points_extreme);
    CHILD_RUN(line_to_w0_returns);
    CHILD_RUN(raster_nan_line_returns);
    return test_finish() || rb_any_child_failed;
}
