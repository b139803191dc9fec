/* SPDX-License-Identifier: MIT */
/*
 * test_clip_scenes.c - homogeneous clipping (docs/design.md, "Clipping"): the
 * near plane with colour and z interpolated at the clip points, polygons
 * fully outside each plane, w <= 0, the thesis's one-polygon ocean seen
 * from a bridge, shared edges that cross clip planes, and the clipper's
 * own functions igl_clip_polygon, igl_clip_line and igl_clip_outcode.
 *
 * Expected values are worked out from the projection by hand (in the
 * comments) or in double precision in the test, never read back from
 * the library.
 *
 * This program: clipping seen in drawn pictures (the near plane,
 * polygons outside each plane, w <= 0, the ocean, shared edges).
 */
#include "clip.h"
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

static void col3(double r, double g, double b)
{
    float c[3] = { (float)r, (float)g, (float)b };
    c3f(c);
}

static void clear_all(void)
{
    cpack(0);
    clear();
    zclear();
}

/* ---- the near plane ------------------------------------------------------ */

/* perspective(900, 1, 1, 100), eye at the origin looking down -z.  The
 * triangle A(-1,-1,-3) red, B(1,-1,-3) green, C(0,-0.5,1) blue has C
 * behind the eye.  The near plane z = -1 cuts A-C and B-C half-way
 * (z: -3 + 4t = -1), and clip space is linear in eye space, so the clip
 * points are P(-0.5,-0.75,-1) with (A+C)/2's colour and Q(0.5,-0.75,-1)
 * with (B+C)/2's, both at the near depth. */
static void near_ab(void)
{
    col3(1, 0, 0);
    fx_vtx3(-1, -1, -3);
    col3(0, 1, 0);
    fx_vtx3(1, -1, -3);
}

static void near_plane_against_hand_clipped(void)
{
    long gid = fx_window(64, 64, 0);
    unsigned *got, *want;
    int *zgot, *zwant;
    long diff_cov = 0, diff_col = 0, diff_z = 0, n = 0;
    int worst_c = 0, worst_z = 0;
    perspective(900, 1.0f, 1.0f, 100.0f);
    zbuffer(TRUE);
    shademodel(GOURAUD);
    clear_all();
    bgnpolygon();
    near_ab();
    col3(0, 0, 1);
    fx_vtx3(0, -0.5, 1);
    endpolygon();
    got = fx_copy_pixels();
    zgot = fx_copy_z();
    clear_all();
    bgnpolygon();
    near_ab();
    col3(0, 0.5, 0.5);
    fx_vtx3(0.5, -0.75, -1.0000001);
    col3(0.5, 0, 0.5);
    fx_vtx3(-0.5, -0.75, -1.0000001);
    endpolygon();
    want = fx_copy_pixels();
    zwant = fx_copy_z();
    for (int i = 0; i < 64 * 64; i++) {
        int a = got[i] != 0, b = want[i] != 0;
        if (a != b) {
            diff_cov++;
            continue;
        }
        if (!a)
            continue;
        n++;
        for (int k = 0; k < 3; k++) {
            int d = abs((int)((got[i] >> (8 * k)) & 0xff) -
                        (int)((want[i] >> (8 * k)) & 0xff));
            if (d > worst_c)
                worst_c = d;
            diff_col += d > 1;
        }
        {
            int d = abs(zgot[i] - zwant[i]);
            if (d > worst_z)
                worst_z = d;
            diff_z += d > 64;
        }
    }
    CHECK(n > 300, "the visible part must be drawn (%ld pixels)", n);
    CHECK(diff_cov == 0, "coverage differs from the hand-clipped polygon in "
          "%ld pixels", diff_cov);
    CHECK(diff_col == 0, "colour differs by more than 1/255 in %ld channels "
          "(worst %d)", diff_col, worst_c);
    CHECK(diff_z == 0, "z differs by more than 64 units in %ld pixels "
          "(worst %d)", diff_z, worst_z);
    /* The near edge P-Q lies at window y = 32 + 32 * (-0.75) = 8: rows
     * 8.. are drawn, row 7 is not; the near clip points sit at GD_ZMIN. */
    {
        int w = 64;
        long row7 = 0, row8 = 0;
        for (int x = 0; x < w; x++) {
            row7 += got[7 * w + x] != 0;
            row8 += got[8 * w + x] != 0;
        }
        CHECK(row7 == 0 && row8 >= 30, "the near edge is at y = 8 (row 7: "
              "%ld pixels, row 8: %ld)", row7, row8);
        /* z_ndc is affine on the screen: -1 at the near edge (y = 8),
         * (303 - 200) / 297 at A and B (z = -3, y = 21.33); at the
         * centre of pixel (32, 8), y = 8.5. */
        {
            double za = 103.0 / 297.0, t = 0.5 / (64.0 / 3 - 8);
            double zn = -1 + t * (za + 1);
            double want = -8388608.0 + (zn + 1) / 2 * 16777215.0;
            CHECK_NEAR(zgot[8 * w + 32], want, 256, "z just inside the near "
                       "edge");
        }
    }
    free(got);
    free(want);
    free(zgot);
    free(zwant);
    winclose(gid);
}

static void near_plane_line(void)
{
    /* 65 x 64: the vertical line x = 0 lands on the pixel centre column
     * 32 (window x 32.5).  From (0,-0.4,-3) to (0,-0.4,1) behind the
     * eye the near plane leaves (0,-0.4,-1): window y = 32 - 12.8 = 19.2;
     * the far end is at y = 32 - 12.8/3 = 27.73: rows 19..27. */
    long gid = fx_window(65, 64, 0);
    unsigned *a;
    perspective(900, 65.0f / 64.0f, 1.0f, 100.0f);
    cpack(0);
    clear();
    cpack(0xffffffff);
    bgnline();
    fx_vtx3(0, -0.4, -3);
    fx_vtx3(0, -0.4, 1);
    endline();
    a = fx_copy_pixels();
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 65; x++) {
            int want = x == 32 && y >= 19 && y <= 27;
            CHECK((a[y * 65 + x] != 0) == want, "line pixel (%d,%d): %08x",
                  x, y, a[y * 65 + x]);
        }
    free(a);
    winclose(gid);
}

/* ---- fully outside --------------------------------------------------------- */

static void fully_outside_each_side(void)
{
    long gid = fx_window(64, 64, 0);
    /* eye space triangles outside one plane of perspective(900,1,1,100):
     * |x| > -z, |y| > -z, z > -1 (in front of near, or behind the eye),
     * z < -100 */
    const double tris[][9] = {
        { -5, 0, -2, -4, 1, -2, -6, 1, -3 },        /* left */
        { 5, 0, -2, 4, 1, -2, 6, 1, -3 },           /* right */
        { 0, -5, -2, 1, -4, -2, 1, -6, -3 },        /* bottom */
        { 0, 5, -2, 1, 4, -2, 1, 6, -3 },           /* top */
        { -0.1, 0, -0.5, 0.1, 0, -0.5, 0, 0.1, -0.9 },  /* near */
        { -1, 0, 2, 1, 0, 2, 0, 1, 3 },             /* behind the eye */
        { -1, 0, -150, 1, 0, -150, 0, 1, -200 },    /* far */
    };
    const char *names[] = { "left", "right", "bottom", "top", "near",
                            "behind", "far" };
    perspective(900, 1.0f, 1.0f, 100.0f);
    cpack(0);
    clear();
    cpack(0xffffffff);
    for (int t = 0; t < 7; t++) {
        bgnpolygon();
        for (int v = 0; v < 3; v++)
            fx_vtx3(tris[t][3 * v], tris[t][3 * v + 1], tris[t][3 * v + 2]);
        endpolygon();
        CHECK(fx_drawn() == 0, "triangle outside %s: %ld pixels drawn",
              names[t], fx_drawn());
    }
    /* a control: the same colour inside is drawn */
    bgnpolygon();
    fx_vtx3(-1, -1, -5);
    fx_vtx3(1, -1, -5);
    fx_vtx3(0, 1, -5);
    endpolygon();
    CHECK(fx_drawn() > 50, "control triangle inside: %ld pixels", fx_drawn());
    winclose(gid);
}

/* A triangle outside the window that no single plane rejects: its
 * vertices are outside the left, the top and both; the edge A-B passes
 * the top-left corner (-0.5, 63.5) half a pixel above it. */
static void outside_past_a_corner(void)
{
    long gid = fx_window(64, 64, 0);
    cpack(0);
    clear();
    cpack(0xffffffff);
    bgnpolygon();
    fx_vtx3(-3, 61.5, 0);
    fx_vtx3(4, 68.5, 0);
    fx_vtx3(-20, 90, 0);
    endpolygon();
    CHECK(fx_drawn() == 0, "past the corner: %ld pixels drawn", fx_drawn());
    /* moved 1 px down-right it covers the corner pixel (0,63) */
    bgnpolygon();
    fx_vtx3(-2, 60.5, 0);
    fx_vtx3(5, 67.5, 0);
    fx_vtx3(-19, 89, 0);
    endpolygon();
    CHECK(fx_drawn() >= 1 && fx_draw_pixels()[63 * 64] != 0,
          "moved over the corner: %ld pixels", fx_drawn());
    winclose(gid);
}

static void w_not_positive(void)
{
    long gid = fx_window(64, 64, 0);
    cpack(0);
    clear();
    cpack(0xffffffff);
    /* (x, y, 0, -1) is the point (-x, -y) projectively, but w < 0 is
     * outside the view volume: nothing. */
    bgnpolygon();
    fx_vtx4(-10, -10, 0, -1);
    fx_vtx4(-50, -10, 0, -1);
    fx_vtx4(-30, -50, 0, -1);
    endpolygon();
    CHECK(fx_drawn() == 0, "all w = -1: %ld pixels drawn", fx_drawn());
    bgnpolygon();
    fx_vtx4(10, 10, 0, 0);
    fx_vtx4(50, 10, 0, 0);
    fx_vtx4(30, 50, 0, 0);
    endpolygon();
    CHECK(fx_drawn() == 0, "all w = 0: %ld pixels drawn", fx_drawn());
    bgnpolygon();
    fx_vtx4(10, 10, 0, 0);
    fx_vtx4(-50, -10, 0, -2);
    fx_vtx4(30, 50, 0, -1e-9);
    fx_vtx4(0, 0, 0, -0.0);
    endpolygon();
    CHECK(fx_drawn() == 0, "w = 0 and w < 0 mixed: %ld pixels drawn", fx_drawn());
    /* All vertices behind the eye in a perspective view. */
    perspective(900, 1.0f, 1.0f, 100.0f);
    bgnpolygon();
    fx_vtx3(-1, -1, 3);
    fx_vtx3(1, -1, 3);
    fx_vtx3(0, 1, 3);
    endpolygon();
    CHECK(fx_drawn() == 0, "triangle behind the eye: %ld pixels drawn",
          fx_drawn());
    bgnline();
    fx_vtx3(-1, -1, 3);
    fx_vtx3(1, 1, 2);
    endline();
    bgnpoint();
    fx_vtx3(0.1, 0.1, 2);
    endpoint();
    CHECK(fx_drawn() == 0, "line and point behind the eye: %ld pixels",
          fx_drawn());
    /* One vertex at infinity in direction +x (w = 0): the triangle is
     * the half-strip x >= 10, 10 <= y <= 20 (user coordinates = pixel
     * centres), half-open at the top: rows 10..19, columns 10..63. */
    ortho2(-0.5f, 63.5f, -0.5f, 63.5f);
    cpack(0);
    clear();
    cpack(0xffffffff);
    bgnpolygon();
    fx_vtx4(10, 10, 0, 1);
    fx_vtx4(1, 0, 0, 0);
    fx_vtx4(10, 20, 0, 1);
    endpolygon();
    {
        long bad = 0;
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++) {
                int want = x >= 10 && y >= 10 && y <= 19;
                bad += (fx_draw_pixels()[y * 64 + x] != 0) != want;
            }
        CHECK(bad == 0, "vertex at infinity: %ld pixels wrong (drawn %ld, "
              "want %d)", bad, fx_drawn(), 54 * 10);
    }
    winclose(gid);
}

/* ---- the ocean seen from a bridge (thesis IV) -------------------------------- */

/* One quad at y = 0, from 1 km behind the viewer to D ahead, 200 km
 * wide; the eye 20 m up looking level.  Row j is filled exactly when its
 * centre lies below the far edge's image y = H/2 (1 + f * (-20/D)),
 * f = cot(fovy/2). */
static void ocean_case(double fovy_deg, double far, double D, int W, int H)
{
    double f = 1.0 / tan(fovy_deg * PI / 360.0);
    double edge = D < far ? D : far;
    double yh = H / 2.0 * (1.0 + f * (-20.0 / edge));
    int rows = (int)floor(yh - 0.5) + 1;        /* centres j + 0.5 < yh */
    long bad = 0;
    int *z;
    CHECK(fabs(yh - floor(yh) - 0.5) > 0.05, "test setup: horizon %.3f is "
          "too close to a pixel centre", yh);
    perspective((Angle)(fovy_deg * 10), (float)W / H, 1.0f, (float)far);
    translate(0, -20, 0);
    zbuffer(TRUE);
    cpack(0);
    clear();
    zclear();
    bgnpolygon();
    cpack(0xffff8000);
    fx_vtx3(-1e5, 0, 1e3);
    fx_vtx3(1e5, 0, 1e3);
    cpack(0xffffc080);
    fx_vtx3(1e5, 0, -D);
    fx_vtx3(-1e5, 0, -D);
    endpolygon();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int want = y < rows;
            int got = fx_draw_pixels()[y * W + x] != 0;
            if (got != want) {
                if (bad < 4)
                    test_note("ocean (far %g, D %g): pixel (%d,%d) %s", far,
                              D, x, y, got ? "drawn" : "empty");
                bad++;
            }
        }
    CHECK(bad == 0, "ocean: want rows 0..%d filled (horizon at y = %.3f), "
          "%ld pixels wrong", rows - 1, yh, bad);
    /* Further up the screen is further away: z grows with the row. */
    z = fx_zbuf();
    for (int y = 1; y < rows; y++)
        CHECK(z[y * W + W / 2] >= z[(y - 1) * W + W / 2],
              "ocean z must grow towards the horizon (row %d)", y);
    CHECK(z[0 * W + W / 2] < z[(rows - 1) * W + W / 2],
          "ocean z: bottom row nearer than the horizon row");
}

static void ocean_from_a_bridge(void)
{
    long gid = fx_window(160, 120, 0);
    /* far edge inside the view volume: horizon 60 - 60*1.732*20/500 */
    ocean_case(60, 10000, 500, 160, 120);
    /* far edge beyond the far plane: the far plane cuts at 300 m */
    ocean_case(60, 300, 1e5, 160, 120);
    /* a narrower lens */
    ocean_case(30, 10000, 2000, 160, 120);
    winclose(gid);
}

/* ---- shared edges crossing clip planes --------------------------------------- */

static void draw_ground_mesh(double y0, double x0, double x1, double z0,
                             double z1, int n, fx_rng *r)
{
    double dx = (x1 - x0) / n, dz = (z1 - z0) / n;
    double *gx = malloc(sizeof(double) * (n + 1) * (n + 1));
    double *gz = malloc(sizeof(double) * (n + 1) * (n + 1));
    for (int j = 0; j <= n; j++)
        for (int i = 0; i <= n; i++) {
            gx[j * (n + 1) + i] = x0 + i * dx + fx_uniform(r, -0.2, 0.2) * dx;
            gz[j * (n + 1) + i] = z0 + j * dz + fx_uniform(r, -0.2, 0.2) * dz;
        }
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
            int t[2][3];
            if (fx_below(r, 2)) {
                int u[2][3] = { { a, b, c }, { a, c, d } };
                memcpy(t, u, sizeof t);
            } else {
                int u[2][3] = { { a, b, d }, { b, c, d } };
                memcpy(t, u, sizeof t);
            }
            for (int q = 0; q < 2; q++) {
                bgnpolygon();
                for (int v = 0; v < 3; v++)
                    fx_vtx3(gx[t[q][v]], y0, gz[t[q][v]]);
                endpolygon();
            }
        }
    free(gx);
    free(gz);
}

static void shared_edges_across_planes(void)
{
    long gid = fx_window(160, 120, 0);
    fx_rng r;
    long bad = 0;
    /* Looking steeply down from 20 m at a jittered ground mesh that
     * reaches behind the eye: every ray hits it, so every pixel is drawn
     * exactly once though most shared edges cross a side plane and those
     * at the back cross the near and eye planes. */
    fx_seed(&r, 21);
    perspective(600, 160.0f / 120.0f, 0.5f, 1000.0f);
    lookat(0, 20, 0, 0, 0, -3.5f, 0);
    fx_count_begin();
    draw_ground_mesh(0, -300, 300, -300, 300, 60, &r);
    for (int y = 0; y < 120; y++)
        for (int x = 0; x < 160; x++)
            if (fx_red(x, y) != 1) {
                if (bad < 4)
                    test_note("ground: pixel (%d,%d) drawn %d times", x, y,
                              fx_red(x, y));
                bad++;
            }
    CHECK(bad == 0, "ground mesh: %ld pixels not drawn exactly once", bad);
    /* A floor 0.1 below the eye, looking level: the near plane (0.5)
     * cuts it at window y = 60 (1 - f 0.1/0.5), the far plane (40) at
     * 60 (1 - f 0.1/40), f = cot 30deg; between them every row is drawn
     * once, across the whole width, by triangles whose shared edges
     * cross the near plane, the eye plane and the far plane. */
    {
        double f = 1.0 / tan(PI / 6);
        double ylo = 60.0 * (1 - f * 0.1 / 0.5), yhi = 60.0 * (1 - f * 0.1 / 40);
        int j0 = (int)ceil(ylo - 0.5), j1 = (int)ceil(yhi - 0.5) - 1;
        bad = 0;
        perspective(600, 160.0f / 120.0f, 0.5f, 40.0f);
        fx_count_begin();
        draw_ground_mesh(-0.1, -50, 50, -60, 10, 35, &r);
        for (int y = 0; y < 120; y++)
            for (int x = 0; x < 160; x++) {
                int want = y >= j0 && y <= j1;
                if (fx_red(x, y) != want) {
                    if (bad < 4)
                        test_note("floor: pixel (%d,%d) drawn %d times, want "
                                  "%d (rows %d..%d)", x, y, fx_red(x, y),
                                  want, j0, j1);
                    bad++;
                }
            }
        CHECK(bad == 0, "floor through the near plane: %ld pixels wrong",
              bad);
        CHECK(j0 == 39 && j1 == 59, "test setup: rows %d..%d", j0, j1);
    }
    fx_count_end();
    winclose(gid);
}

int main(void)
{
    TEST_RUN(near_plane_against_hand_clipped);
    TEST_RUN(near_plane_line);
    TEST_RUN(fully_outside_each_side);
    TEST_RUN(outside_past_a_corner);
    TEST_RUN(w_not_positive);
    TEST_RUN(ocean_from_a_bridge);
    TEST_RUN(shared_edges_across_planes);
    return test_finish();
}
