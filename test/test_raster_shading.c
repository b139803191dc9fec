/* SPDX-License-Identifier: MIT */
/*
 * test_raster_shading.c - the rasterization rules (docs/design.md,
 * "Scan conversion"), part 4: Gouraud's bilinear interpolation, flat
 * shading, triangle meshes, quadrilateral strips, lines and points.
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
        fx_vtx2(xy[2 * i], xy[2 * i + 1]);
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
    rt_user_to_fixed(xy, n, X, Y);
    for (int i = 0; i < n; i++) {
        px[i] = xy[2 * i] + 0.5;        /* window coordinates */
        py[i] = xy[2 * i + 1] + 0.5;
    }
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double c[3];
            unsigned p = rt_pixel(x, y);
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
                int d = abs(fx_chan(p, k) - want);
                if (d > worst)
                    worst = d;
                if (d > 1) {
                    if (bad < 4)
                        test_note("%s: pixel (%d,%d) channel %d = %d, "
                                  "thesis formula %d", what, x, y, k,
                                  fx_chan(p, k), want);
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
    CHECK(abs(fx_chan(rt_pixel(32, 24), 0) - 64) <= 1,
          "bilinear centre: red %d, want 255/4", fx_chan(rt_pixel(32, 24), 0));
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
            unsigned p = rt_pixel(x, y);
            if (l0 < 0.02 || l1 < 0.02 || l2 < 0.02)
                continue;       /* the interior */
            checked++;
            for (int k = 0; k < 3; k++) {
                double v = l0 * col[0][k] + l1 * col[1][k] + l2 * col[2][k];
                int want = (int)floor(v * 255 + 0.5);
                if (abs(fx_chan(p, k) - want) > 1) {
                    if (bad < 4)
                        test_note("pixel (%d,%d) channel %d: %d, planar %d",
                                  x, y, k, fx_chan(p, k), want);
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
    fx_vtx2(2, 2);
    cpack(c[1]);
    fx_vtx2(30, 3);
    cpack(c[2]);
    fx_vtx2(33, 30);
    cpack(c[3]);
    fx_vtx2(4, 28);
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
        fx_vtx2(2 + (i / 2) * 15, i % 2 ? 30 : 2);
    }
    endtmesh();
    /* triangles: (v0,v1,v2) (v3,v2,v1) (v2,v3,v4) (v5,v4,v3) */
    {
        const int probe[4][2] = { { 5, 8 }, { 14, 26 }, { 20, 8 }, { 29, 26 } };
        for (int t = 0; t < 4; t++)
            CHECK(rt_pixel(probe[t][0], probe[t][1]) == c[t + 2],
                  "tmesh triangle %d: %08x, want vertex %d's colour %08x", t,
                  rt_pixel(probe[t][0], probe[t][1]), t + 2, c[t + 2]);
        CHECK(pixels_with(c[0]) == 0 && pixels_with(c[1]) == 0,
              "no tmesh triangle takes vertex 0 or 1's colour");
    }
    /* qstrip: quad k takes its last vertex, 2k+3 */
    cpack(0);
    clear();
    bgnqstrip();
    for (int i = 0; i < 6; i++) {
        cpack(c[i]);
        fx_vtx2(2 + (i / 2) * 15, i % 2 ? 30 : 2);
    }
    endqstrip();
    CHECK(rt_pixel(8, 15) == c[3] && rt_pixel(24, 15) == c[5],
          "qstrip quads take vertices 3 and 5: %08x %08x", rt_pixel(8, 15),
          rt_pixel(24, 15));
    /* a flat line takes its second vertex */
    cpack(0);
    clear();
    bgnline();
    cpack(c[0]);
    fx_vtx2(1, 35);
    cpack(c[1]);
    fx_vtx2(30, 35);
    endline();
    CHECK(rt_pixel(1, 35) == c[1] && rt_pixel(15, 35) == c[1] &&
              rt_pixel(30, 35) == c[1], "flat line: the second vertex's colour");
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
        rt_user_to_fixed(tri[t], 3, X[t], Y[t]);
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
        fx_vtx2(v[i][0], v[i][1]);
    endtmesh();
    CHECK(window_vs_triangles(strip, 2, "tmesh") == 0,
          "tmesh: triangles (v0,v1,v2) and (v3,v2,v1)");
    fx_count_begin();
    bgntmesh();
    fx_vtx2(v[0][0], v[0][1]);
    fx_vtx2(v[1][0], v[1][1]);
    swaptmesh();
    fx_vtx2(v[2][0], v[2][1]);
    fx_vtx2(v[3][0], v[3][1]);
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
            fx_vtx2(ccw[i][0], ccw[i][1]);
        endtmesh();
        CHECK(window_vs_triangles(ztri, 2, "tmesh, backface") == 0,
              "a CCW zigzag tmesh survives backface(TRUE) whole");
        fx_count_begin();
        bgntmesh();
        for (int i = 0; i < 4; i++)
            fx_vtx2(cw[i][0], cw[i][1]);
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
        fx_vtx2(x[i], y[i]);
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
            rt_user_to_fixed(outline, 8, OX, OY);
            CHECK(fx_window_vs_ref(OX, OY, 8, 0, "qstrip") == 0,
                  "three strip quads cover the strip's outline once");
        }
    }
    /* the second quad alone */
    fx_count_begin();
    {
        const double q[8] = { x[2], y[2], x[3], y[3], x[5], y[5], x[4], y[4] };
        rt_polygon_user(q, 4);
        rt_user_to_fixed(q, 4, X, Y);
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
    CHECK(rt_only_rect(2, 12, 3, 3, "horizontal line") == 0,
          "line (2,3)-(12,3): 11 pixels, both ends");
    fx_count_begin();
    fx_line2(12, 3, 2, 3);
    CHECK(rt_only_rect(2, 12, 3, 3, "reversed line") == 0,
          "reversed: the same 11 pixels");
    fx_count_begin();
    move2i(5, 1);
    draw2i(5, 20);
    CHECK(rt_only_rect(5, 5, 1, 20, "vertical draw") == 0,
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
    fx_vtx2(4, 4);
    fx_vtx2(14, 4);
    fx_vtx2(14, 14);
    fx_vtx2(4, 14);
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
    fx_vtx2(1, 25);
    cpack(0xffff0000);
    fx_vtx2(21, 25);
    endline();
    CHECK(rt_pixel(1, 25) == 0xff0000ff && rt_pixel(21, 25) == 0xffff0000,
          "Gouraud line ends: %08x %08x", rt_pixel(1, 25), rt_pixel(21, 25));
    CHECK(abs(fx_chan(rt_pixel(11, 25), 0) - 128) <= 1 &&
              abs(fx_chan(rt_pixel(11, 25), 2) - 128) <= 1,
          "Gouraud line middle: %08x", rt_pixel(11, 25));
    fx_count_end();
    winclose(gid);
}

static void points(void)
{
    long gid = fx_window(16, 16, 0);
    fx_count_begin();
    pnt2i(5, 6);
    CHECK(rt_only_rect(5, 5, 6, 6, "pnt2i") == 0, "pnt2i(5,6): pixel (5,6)");
    fx_count_begin();
    bgnpoint();
    fx_vtx2(1, 1);
    fx_vtx2(fx_grid(3.4), fx_grid(7.45));
    fx_vtx2(15, 15);
    fx_vtx2(16, 3);         /* outside: nothing */
    endpoint();
    CHECK(fx_drawn() == 3 && fx_red(1, 1) == 1 && fx_red(3, 7) == 1 &&
              fx_red(15, 15) == 1, "bgnpoint: three pixels (%ld)",
          fx_drawn());
    fx_count_end();
    winclose(gid);
}

int main(void)
{
    TEST_RUN(gouraud_quad_bilinear);
    TEST_RUN(gouraud_triangle_planar);
    TEST_RUN(flat_last_vertex);
    TEST_RUN(tmesh_triangles);
    TEST_RUN(qstrip_quads);
    TEST_RUN(lines_both_ends);
    TEST_RUN(points);
    return test_finish();
}
