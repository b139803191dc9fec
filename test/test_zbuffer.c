/* SPDX-License-Identifier: MIT */
/*
 * test_zbuffer.c - hidden surfaces and the framebuffer (docs/design.md,
 * "Depth"): drawing-order independence with the z-buffer, every
 * zfunction, zwritemask, lsetdepth, czclear/zclear, getgdesc's z range,
 * backface/frontface (thesis III.B, Figure 3.3), front and back buffers,
 * lrectread/lrectwrite packing, colour-map mode and the clear area.
 *
 * Expected z values come from the projection worked out in double
 * precision in the test; expected pictures from drawing each polygon
 * alone and choosing, per pixel, the nearest one.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void vtx3(double x, double y, double z)
{
    float v[3] = { (float)x, (float)y, (float)z };
    v3f(v);
}

static void quad_z(double x0, double y0, double x1, double y1, double z)
{
    bgnpolygon();
    vtx3(x0, y0, z);
    vtx3(x1, y0, z);
    vtx3(x1, y1, z);
    vtx3(x0, y1, z);
    endpolygon();
}

static long read_z(int x, int y)
{
    unsigned long v = 0;
    long src = SRC_ZBUFFER;
    readsource(src);
    lrectread((Screencoord)x, (Screencoord)y, (Screencoord)x, (Screencoord)y,
              &v);
    readsource(SRC_AUTO);
    return (long)(int32_t)(uint32_t)v;
}

static unsigned read_rgba(int x, int y)
{
    unsigned long v = 0;
    lrectread((Screencoord)x, (Screencoord)y, (Screencoord)x, (Screencoord)y,
              &v);
    return (unsigned)(v & 0xffffffffUL);
}

static void clear_all(unsigned rgba)
{
    cpack(rgba);
    clear();
    zclear();
}

/* ---- drawing-order independence --------------------------------------------- */

enum { ZW = 96, NTRI = 24 };

struct tri {
    double x[3], y[3], z[3];
    unsigned color;
};

static void draw_tri(const struct tri *t)
{
    cpack(t->color);
    bgnpolygon();
    for (int v = 0; v < 3; v++)
        vtx3(t->x[v], t->y[v], t->z[v]);
    endpolygon();
}

static void zbuffer_order_independence(void)
{
    static int zs[NTRI][ZW * ZW];
    static unsigned cover[NTRI][ZW * ZW];
    static unsigned expect[ZW * ZW], first[ZW * ZW];
    struct tri t[NTRI];
    fx_rng r;
    long gid = fx_window(ZW, ZW, 0);
    long ties = 0, covered = 0;
    fx_seed(&r, 31);
    for (int k = 0; k < NTRI; k++) {
        double cx = fx_uniform(&r, 10, ZW - 10), cy = fx_uniform(&r, 10, ZW - 10);
        for (int v = 0; v < 3; v++) {
            t[k].x[v] = cx + fx_uniform(&r, -40, 40);
            t[k].y[v] = cy + fx_uniform(&r, -40, 40);
            t[k].z[v] = fx_uniform(&r, -0.95, 0.95);
        }
        t[k].color = 0xff000000u | (unsigned)(k + 1) * 0x0a1b2c;
    }
    zbuffer(TRUE);
    /* Each triangle alone: its coverage and z per pixel. */
    for (int k = 0; k < NTRI; k++) {
        clear_all(0);
        draw_tri(&t[k]);
        memcpy(zs[k], fx_zbuf(), sizeof zs[k]);
        memcpy(cover[k], fx_draw_pixels(), sizeof cover[k]);
    }
    /* The picture the z-buffer must make: the nearest (smallest z) one,
     * where it is unique. */
    for (int i = 0; i < ZW * ZW; i++) {
        int best = -1, tie = 0;
        for (int k = 0; k < NTRI; k++) {
            if (!cover[k][i])
                continue;
            if (best < 0 || zs[k][i] < zs[best][i]) {
                best = k;
                tie = 0;
            } else if (zs[k][i] == zs[best][i]) {
                tie = 1;
            }
        }
        covered += best >= 0;
        ties += tie;
        expect[i] = tie ? 1u : best < 0 ? 0u : t[best].color;
    }
    CHECK(covered > ZW * ZW / 2, "test setup: %ld pixels covered", covered);
    CHECK(ties * 100 < covered, "test setup: %ld equal-z pixels", ties);
    for (int order = 0; order < 5; order++) {
        int perm[NTRI];
        long bad = 0, diff = 0;
        for (int k = 0; k < NTRI; k++)
            perm[k] = k;
        if (order == 1)
            for (int k = 0; k < NTRI; k++)
                perm[k] = NTRI - 1 - k;
        else if (order > 1)
            for (int k = NTRI - 1; k > 0; k--) {
                int j = (int)fx_below(&r, k + 1), tmp = perm[k];
                perm[k] = perm[j];
                perm[j] = tmp;
            }
        clear_all(0);
        for (int k = 0; k < NTRI; k++)
            draw_tri(&t[perm[k]]);
        for (int i = 0; i < ZW * ZW; i++) {
            unsigned got = fx_draw_pixels()[i];
            if (expect[i] == 1u)
                continue;
            if (got != expect[i]) {
                if (bad < 3)
                    test_note("order %d: pixel (%d,%d) %08x, nearest is "
                              "%08x", order, i % ZW, i / ZW, got, expect[i]);
                bad++;
            }
            if (order == 0)
                first[i] = got;
            else
                diff += got != first[i];
        }
        CHECK(bad == 0, "order %d: %ld pixels not the nearest triangle",
              order, bad);
        CHECK(diff == 0, "order %d: %ld pixels differ from order 0", order,
              diff);
    }
    /* Without the z-buffer the order shows. */
    zbuffer(FALSE);
    clear_all(0);
    for (int k = 0; k < NTRI; k++)
        draw_tri(&t[k]);
    memcpy(first, fx_draw_pixels(), sizeof first);
    clear_all(0);
    for (int k = NTRI - 1; k >= 0; k--)
        draw_tri(&t[k]);
    {
        long diff = 0;
        for (int i = 0; i < ZW * ZW; i++)
            diff += fx_draw_pixels()[i] != first[i];
        CHECK(diff > 100, "control: without the z-buffer the order must "
              "matter (%ld pixels)", diff);
    }
    winclose(gid);
}

/* ---- zfunction ------------------------------------------------------------- */

static int zpass(long func, long in, long stored)
{
    switch (func) {
    case ZF_NEVER: return 0;
    case ZF_LESS: return in < stored;
    case ZF_EQUAL: return in == stored;
    case ZF_LEQUAL: return in <= stored;
    case ZF_GREATER: return in > stored;
    case ZF_NOTEQUAL: return in != stored;
    case ZF_GEQUAL: return in >= stored;
    default: return 1;
    }
}

/* A (x 4..27, y 4..27) drawn first with ZF_LEQUAL, then B (x 16..39,
 * y 16..39) with the mode under test, nearer, level or farther.  With
 * both = 1 the window is double-buffered drawing into front and back
 * (the rasterizer's general fragment path, not its fast spans), and
 * both buffers are checked. */
static void zfunction_case(int both)
{
    const char *names[] = { "ZF_NEVER", "ZF_LESS", "ZF_EQUAL", "ZF_LEQUAL",
                            "ZF_GREATER", "ZF_NOTEQUAL", "ZF_GEQUAL",
                            "ZF_ALWAYS" };
    const char *rel[] = { "nearer", "level", "farther" };
    const double zb[3] = { 0.5, 0.0, -0.5 };
    const unsigned ca = 0xff0000ff, cb = 0xff00ff00;
    long gid = fx_window(48, 48, both);
    long za, zbv[3], zmax = getgdesc(GD_ZMAX);
    if (both)
        frontbuffer(TRUE);
    zbuffer(TRUE);
    clear_all(0);
    quad_z(4, 4, 27, 27, 0.0);
    za = read_z(10, 10);
    for (int r = 0; r < 3; r++) {
        clear_all(0);
        quad_z(16, 16, 39, 39, zb[r]);
        zbv[r] = read_z(30, 30);
    }
    CHECK(zbv[0] < za && zbv[1] == za && zbv[2] > za,
          "test setup: user z 0.5 / 0 / -0.5 must be nearer / level / "
          "farther (%ld %ld %ld vs %ld)", zbv[0], zbv[1], zbv[2], za);
    for (long f = ZF_NEVER; f <= ZF_ALWAYS; f++)
        for (int r = 0; r < 3; r++) {
            int over = zpass(f, zbv[r], za), alone = zpass(f, zbv[r], zmax);
            irisgl_framebuffer fb;
            long z_over, z_alone;
            zfunction(ZF_LEQUAL);
            clear_all(0);
            cpack(ca);
            quad_z(4, 4, 27, 27, 0.0);
            zfunction(f);
            cpack(cb);
            quad_z(16, 16, 39, 39, zb[r]);
            z_over = read_z(20, 20);
            z_alone = read_z(35, 35);
            irisgl_get_framebuffer(&fb);
            for (int k = 0; k < (both ? 2 : 1); k++) {
                const unsigned *p = k ? fb.back : fb.front;
                CHECK(p[20 * 48 + 20] == (over ? cb : ca),
                      "%s%s, B %s: overlap %08x", names[f],
                      both ? " (both buffers)" : "", rel[r], p[20 * 48 + 20]);
                CHECK(p[35 * 48 + 35] == (alone ? cb : 0u),
                      "%s%s, B %s: over the cleared z %08x", names[f],
                      both ? " (both buffers)" : "", rel[r], p[35 * 48 + 35]);
                CHECK(p[8 * 48 + 8] == ca, "%s: A alone untouched", names[f]);
            }
            CHECK(z_over == (over ? zbv[r] : za) &&
                      z_alone == (alone ? zbv[r] : zmax),
                  "%s%s, B %s: z %ld / %ld", names[f],
                  both ? " (both buffers)" : "", rel[r], z_over, z_alone);
        }
    zfunction(ZF_LEQUAL);
    winclose(gid);
}

static void zfunction_modes(void)
{
    zfunction_case(0);
    zfunction_case(1);
}

static void zwritemask_tests_only(void)
{
    long gid = fx_window(48, 48, 0);
    long za, zb;
    zbuffer(TRUE);
    clear_all(0);
    cpack(0xff0000ff);
    quad_z(4, 4, 40, 40, -0.5);             /* A, far */
    za = read_z(20, 20);
    zwritemask(0);
    cpack(0xff00ff00);
    quad_z(10, 10, 30, 30, 0.5);            /* B, near: drawn, z kept */
    CHECK(read_rgba(20, 20) == 0xff00ff00u, "zwritemask(0): B still tested "
          "and drawn");
    CHECK(read_z(20, 20) == za, "zwritemask(0): z not written (%ld, A had "
          "%ld)", read_z(20, 20), za);
    cpack(0xffff0000);
    quad_z(10, 10, 30, 30, -0.8);           /* behind A: still tested */
    CHECK(read_rgba(20, 20) == 0xff00ff00u, "zwritemask(0): a polygon "
          "behind A fails the test");
    zwritemask(0xffffff);
    cpack(0xffffff00);
    quad_z(12, 12, 28, 28, 0.0);            /* C between A and B */
    zb = read_z(20, 20);
    CHECK(read_rgba(20, 20) == 0xffffff00u, "C (between) wins over B, whose "
          "z was never written");
    CHECK(zb < za, "zwritemask(0xffffff): C's z written");
    winclose(gid);
}

/* ---- depth range -------------------------------------------------------------- */

/* ortho(..., near 1, far 10): z_ndc = -2/9 z - 11/9. */
static double ortho_ndc(double z)
{
    return -2.0 / 9.0 * z - 11.0 / 9.0;
}

static double stored(double ndc, double znear, double zfar)
{
    return znear + (ndc + 1) / 2 * (zfar - znear);
}

static void lsetdepth_mapping(void)
{
    long gid = fx_window(32, 32, 0);
    const double zn = -1.0001, zf = -9.9999, zm = -5.5;
    ortho(-0.5f, 31.5f, -0.5f, 31.5f, 1.0f, 10.0f);
    zbuffer(TRUE);
    /* the default maps near/far onto GD_ZMIN/GD_ZMAX */
    clear_all(0);
    quad_z(0, 0, 10, 31, zn);
    quad_z(11, 0, 20, 31, zm);
    quad_z(21, 0, 31, 31, zf);
    CHECK_NEAR(read_z(5, 5), stored(ortho_ndc(zn), -8388608, 8388607), 8,
               "default: the near plane at GD_ZMIN");
    CHECK_NEAR(read_z(15, 5), 0, 8, "default: the middle at 0");
    CHECK_NEAR(read_z(25, 5), stored(ortho_ndc(zf), -8388608, 8388607), 8,
               "default: the far plane at GD_ZMAX");
    lsetdepth(-1000, 50000);
    clear_all(0);
    quad_z(0, 0, 10, 31, zn);
    quad_z(11, 0, 20, 31, zm);
    quad_z(21, 0, 31, 31, zf);
    CHECK_NEAR(read_z(5, 5), -1000, 2, "lsetdepth(-1000, 50000): near");
    CHECK_NEAR(read_z(15, 5), 24500, 2, "lsetdepth(-1000, 50000): middle");
    CHECK_NEAR(read_z(25, 5), 50000, 2, "lsetdepth(-1000, 50000): far");
    /* Reversed: near is the largest value; with ZF_GEQUAL and z cleared
     * to the far value 0, near still hides far in either order. */
    lsetdepth(0x7fffff, 0);
    zfunction(ZF_GEQUAL);
    for (int order = 0; order < 2; order++) {
        cpack(0);
        clear();
        czclear(0, 0);
        for (int k = 0; k < 2; k++) {
            int near_one = (k == 0) == (order == 0);
            cpack(near_one ? 0xff0000ff : 0xff00ff00);
            quad_z(near_one ? 4 : 10, 4, near_one ? 20 : 26, 20,
                   near_one ? -2.0 : -8.0);
        }
        CHECK(read_rgba(15, 10) == 0xff0000ff, "reversed depth, order %d: "
              "near wins (%08x)", order, read_rgba(15, 10));
        CHECK(read_rgba(24, 10) == 0xff00ff00 && read_rgba(6, 10) ==
                  0xff0000ff, "reversed depth: both drawn where alone");
        CHECK_NEAR(read_z(15, 10), stored(ortho_ndc(-2.0), 0x7fffff, 0), 2,
                   "reversed depth: the near polygon's z");
    }
    zfunction(ZF_LEQUAL);
    winclose(gid);
}

static void zclear_czclear_values(void)
{
    long gid = fx_window(16, 8, 0);
    unsigned long buf[16 * 8];
    long n, bad = 0;
    CHECK(getgdesc(GD_ZMIN) == -0x800000L, "GD_ZMIN %ld", getgdesc(GD_ZMIN));
    CHECK(getgdesc(GD_ZMAX) == 0x7fffffL, "GD_ZMAX %ld", getgdesc(GD_ZMAX));
    CHECK(getgdesc(GD_BITS_NORM_ZBUFFER) == 24, "GD_BITS_NORM_ZBUFFER %ld",
          getgdesc(GD_BITS_NORM_ZBUFFER));
    czclear(0xff000000, 77);
    zclear();
    readsource(SRC_ZBUFFER);
    n = lrectread(0, 0, 15, 7, buf);
    CHECK(n == 16 * 8, "lrectread returns the pixel count (%ld)", n);
    for (int i = 0; i < 16 * 8; i++)
        bad += (long)(int32_t)(uint32_t)buf[i] != getgdesc(GD_ZMAX);
    CHECK(bad == 0, "after zclear every z is GD_ZMAX (%ld wrong)", bad);
    czclear(0xff112233, 1234);
    lrectread(0, 0, 15, 7, buf);
    bad = 0;
    for (int i = 0; i < 16 * 8; i++)
        bad += (long)(int32_t)(uint32_t)buf[i] != 1234;
    CHECK(bad == 0, "czclear z 1234 (%ld wrong)", bad);
    czclear(0xff112233, -5000);
    lrectread(3, 2, 3, 2, buf);
    CHECK((long)(int32_t)(uint32_t)buf[0] == -5000, "czclear negative z: %ld",
          (long)(int32_t)(uint32_t)buf[0]);
    readsource(SRC_AUTO);
    lrectread(0, 0, 15, 7, buf);
    bad = 0;
    for (int i = 0; i < 16 * 8; i++)
        bad += (buf[i] & 0xffffffffUL) != 0xff112233UL;
    CHECK(bad == 0, "czclear colour 0xff112233 (%ld wrong)", bad);
    winclose(gid);
}

/* ---- facing -------------------------------------------------------------------- */

static void tri2(double ax, double ay, double bx, double by, double cx,
                 double cy)
{
    bgnpolygon();
    vtx3(ax, ay, 0);
    vtx3(bx, by, 0);
    vtx3(cx, cy, 0);
    endpolygon();
}

static void ccw(void) { tri2(10, 10, 50, 10, 30, 50); }

static void bow_tie(void)
{
    bgnpolygon();
    vtx3(10, 10, 0);
    vtx3(30, 30, 0);
    vtx3(30, 10, 0);
    vtx3(10, 30, 0);
    endpolygon();
}
static void cw(void) { tri2(10, 10, 30, 50, 50, 10); }

static void backface_frontface(void)
{
    long gid = fx_window(64, 64, 0);
    long all;
    cpack(0);
    clear();
    cpack(0xffffffff);
    ccw();
    all = fx_drawn();
    CHECK(all > 500, "control: %ld pixels", all);
    for (int mode = 0; mode < 4; mode++) {
        int bf = mode & 1, ff = (mode >> 1) & 1;
        backface(bf);
        frontface(ff);
        cpack(0);
        clear();
        cpack(0xffffffff);
        ccw();
        CHECK(fx_drawn() == (ff ? 0 : all), "backface %d frontface %d: "
              "CCW drew %ld", bf, ff, fx_drawn());
        cpack(0);
        clear();
        cpack(0xffffffff);
        cw();
        CHECK(fx_drawn() == (bf ? 0 : all), "backface %d frontface %d: "
              "CW drew %ld", bf, ff, fx_drawn());
        /* old-style polygons too */
        cpack(0);
        clear();
        cpack(0xffffffff);
        pmv2i(10, 10);
        pdr2i(30, 50);
        pdr2i(50, 10);
        pclos();
        CHECK((fx_drawn() == 0) == (bf != 0), "backface %d frontface %d: "
              "CW pmv polygon drew %ld", bf, ff, fx_drawn());
    }
    backface(FALSE);
    frontface(FALSE);
    CHECK(getbackface() == 0, "getbackface after backface(FALSE)");
    backface(TRUE);
    CHECK(getbackface() != 0, "getbackface after backface(TRUE)");
    /* A mirroring scale flips the sense on the screen: the triangle that
     * is clockwise in object coordinates is counter-clockwise drawn. */
    ortho2(-63.5f, 0.5f, -0.5f, 63.5f);
    scale(-1, 1, 1);
    cpack(0);
    clear();
    cpack(0xffffffff);
    cw();
    CHECK(fx_drawn() == all, "mirrored: the object-space CW triangle is "
          "CCW on screen and kept (%ld)", fx_drawn());
    cpack(0);
    clear();
    cpack(0xffffffff);
    ccw();
    CHECK(fx_drawn() == 0, "mirrored: the object-space CCW triangle is "
          "removed (%ld)", fx_drawn());
    ortho2(-0.5f, 63.5f, -0.5f, 63.5f);
    /* Zero-area polygons are never culled, even with both on. */
    backface(TRUE);
    frontface(TRUE);
    cpack(0);
    clear();
    cpack(0xffffffff);
    pmv2i(2, 5);
    pdr2i(8, 5);
    pdr2i(5, 5);
    pclos();
    CHECK(fx_drawn() == 7, "a collinear old-style polygon is not culled "
          "(%ld pixels, want row 5 x 2..8)", fx_drawn());
    cpack(0);
    clear();
    cpack(0xffffffff);
    /* a bow tie: signed area 0, two triangles of coverage */
    bow_tie();
    {
        long with = fx_drawn();
        backface(FALSE);
        frontface(FALSE);
        cpack(0);
        clear();
        cpack(0xffffffff);
        bow_tie();
        CHECK(with > 100 && with == fx_drawn(), "a zero-area bow tie is "
              "not culled (%ld vs %ld)", with, fx_drawn());
    }
    winclose(gid);
}

/* ---- thesis Figure 3.3: a box on a flat surface ------------------------------- */

static void face(const double v[4][3], unsigned color)
{
    cpack(color);
    bgnpolygon();
    for (int i = 0; i < 4; i++)
        vtx3(v[i][0], v[i][1], v[i][2]);
    endpolygon();
}

enum { FRONT = 0xff0000ffu, TOP = 0xff00ff00u, SIDE = 0xffff0000u,
       BACK = 0xff00ffffu, GROUND = 0xff808080u };

/* Faces counter-clockwise seen from outside; the back ones last. */
static void box(void)
{
    const double front[4][3] = { { -1, 0, 1 }, { 1, 0, 1 }, { 1, 2, 1 },
                                 { -1, 2, 1 } };
    const double top[4][3] = { { -1, 2, 1 }, { 1, 2, 1 }, { 1, 2, -1 },
                               { -1, 2, -1 } };
    const double left[4][3] = { { -1, 0, -1 }, { -1, 0, 1 }, { -1, 2, 1 },
                                { -1, 2, -1 } };
    const double right[4][3] = { { 1, 0, 1 }, { 1, 0, -1 }, { 1, 2, -1 },
                                 { 1, 2, 1 } };
    const double bottom[4][3] = { { -1, 0, -1 }, { 1, 0, -1 }, { 1, 0, 1 },
                                  { -1, 0, 1 } };
    const double back[4][3] = { { 1, 0, -1 }, { -1, 0, -1 }, { -1, 2, -1 },
                                { 1, 2, -1 } };
    face(front, FRONT);
    face(top, TOP);
    face(left, SIDE);
    face(right, SIDE);
    face(bottom, BACK);
    face(back, BACK);
}

static void ground(void)
{
    const double g[4][3] = { { -10, 0, 10 }, { 10, 0, 10 }, { 10, 0, -10 },
                             { -10, 0, -10 } };
    face(g, GROUND);
}

static unsigned *scene(int zb, int box_first)
{
    unsigned *img = malloc(sizeof *img * 64 * 64);
    zbuffer(zb);
    clear_all(0);
    if (box_first) {
        box();
        ground();
    } else {
        ground();
        box();
    }
    memcpy(img, fx_draw_pixels(), sizeof *img * 64 * 64);
    return img;
}

static void figure_3_3_drawing_order(void)
{
    long gid = fx_window(64, 64, 0);
    unsigned *good, *wrong, *fixed;
    long d_wrong = 0, d_fixed = 0;
    /* The window centre looks at (0,1.5,1), the middle of the front. */
    perspective(450, 1.0f, 1.0f, 100.0f);
    lookat(0, 6, 10, 0, 1, 0, 0);
    /* The box alone, its back faces drawn last: without backface they
     * cover the front, with it the front shows. */
    zbuffer(FALSE);
    clear_all(0);
    box();
    CHECK(fx_draw_pixels()[32 * 64 + 32] == BACK, "no backface: the back face "
          "drawn last shows (%08x)", fx_draw_pixels()[32 * 64 + 32]);
    backface(TRUE);
    clear_all(0);
    box();
    CHECK(fx_draw_pixels()[32 * 64 + 32] == FRONT, "backface: the front shows "
          "(%08x)", fx_draw_pixels()[32 * 64 + 32]);
    good = scene(FALSE, 0);
    wrong = scene(FALSE, 1);
    fixed = scene(TRUE, 1);
    CHECK(good[32 * 64 + 32] == FRONT, "surface first, then the box: "
          "correct (%08x)", good[32 * 64 + 32]);
    CHECK(wrong[32 * 64 + 32] == GROUND, "box first: the surface covers it "
          "(Figure 3.3b) (%08x)", wrong[32 * 64 + 32]);
    CHECK(fixed[32 * 64 + 32] == FRONT, "box first with the z-buffer: "
          "correct (%08x)", fixed[32 * 64 + 32]);
    for (int i = 0; i < 64 * 64; i++) {
        d_wrong += wrong[i] != good[i];
        d_fixed += fixed[i] != good[i];
    }
    CHECK(d_wrong > 200, "the wrong order loses the box (%ld pixels)",
          d_wrong);
    /* Only the base edge, where box and surface meet at equal depth, may
     * differ. */
    CHECK(d_fixed < 64, "with the z-buffer the picture is the correct one "
          "(%ld pixels differ)", d_fixed);
    backface(FALSE);
    free(good);
    free(wrong);
    free(fixed);
    winclose(gid);
}

/* ---- buffers --------------------------------------------------------------------- */

static unsigned at(const unsigned *p, int x, int y)
{
    return p[y * 32 + x];
}

static void front_back_buffers(void)
{
    long gid = fx_window(32, 32, 1);
    irisgl_framebuffer fb;
    unsigned long v;
    CHECK(getgconfig(GC_DOUBLE) == 1, "double-buffered");
    CHECK(getbuffer() == 1, "doublebuffer draws into the back buffer "
          "(getbuffer %ld)", getbuffer());
    cpack(0);
    clear();
    swapbuffers();
    clear();
    cpack(0xff0000ff);
    rectfi(5, 5, 5, 5);
    irisgl_get_framebuffer(&fb);
    CHECK(at(fb.back, 5, 5) == 0xff0000ff && at(fb.front, 5, 5) == 0,
          "drawn into the back only (back %08x front %08x)",
          at(fb.back, 5, 5), at(fb.front, 5, 5));
    swapbuffers();
    irisgl_get_framebuffer(&fb);
    CHECK(at(fb.front, 5, 5) == 0xff0000ff && at(fb.back, 5, 5) == 0,
          "swapbuffers shows it (front %08x back %08x)", at(fb.front, 5, 5),
          at(fb.back, 5, 5));
    /* frontbuffer(TRUE): front and back */
    frontbuffer(TRUE);
    CHECK(getbuffer() == 3, "getbuffer with both: %ld", getbuffer());
    cpack(0xff00ff00);
    rectfi(10, 10, 10, 10);
    irisgl_get_framebuffer(&fb);
    CHECK(at(fb.front, 10, 10) == 0xff00ff00 &&
              at(fb.back, 10, 10) == 0xff00ff00, "frontbuffer(TRUE) draws "
          "into both");
    backbuffer(FALSE);
    cpack(0xffff0000);
    rectfi(12, 12, 12, 12);
    irisgl_get_framebuffer(&fb);
    CHECK(at(fb.front, 12, 12) == 0xffff0000 && at(fb.back, 12, 12) == 0,
          "front only");
    /* readsource picks the buffer lrectread reads */
    readsource(SRC_FRONT);
    lrectread(12, 12, 12, 12, &v);
    CHECK((v & 0xffffffffUL) == 0xffff0000UL, "SRC_FRONT reads the front");
    readsource(SRC_BACK);
    lrectread(12, 12, 12, 12, &v);
    CHECK((v & 0xffffffffUL) == 0, "SRC_BACK reads the back");
    lrectread(5, 5, 5, 5, &v);
    CHECK((v & 0xffffffffUL) == 0, "SRC_BACK: (5,5) is on the front now");
    readsource(SRC_AUTO);
    backbuffer(TRUE);
    frontbuffer(FALSE);
    winclose(gid);
    /* single-buffered: swapbuffers does nothing */
    gid = fx_window(32, 32, 0);
    cpack(0);
    clear();
    cpack(0xff0000ff);
    rectfi(3, 3, 3, 3);
    swapbuffers();
    irisgl_get_framebuffer(&fb);
    CHECK(fb.front == fb.back && at(fb.front, 3, 3) == 0xff0000ff,
          "single buffer: drawn and still visible after swapbuffers");
    winclose(gid);
}

static void pixel_packing(void)
{
    long gid = fx_window(32, 32, 0);
    unsigned long v = 0, rect[6];
    const unsigned long in[6] = { 0x11, 0x22, 0x33, 0x44, 0x55, 0x66 };
    irisgl_framebuffer fb;
    cpack(0);
    clear();
    cpack(0xFF004080);
    rectfi(2, 2, 2, 2);
    lrectread(2, 2, 2, 2, &v);
    CHECK((v & 0xff) == 0x80 && ((v >> 8) & 0xff) == 0x40 &&
              ((v >> 16) & 0xff) == 0 && ((v >> 24) & 0xff) == 0xff,
          "cpack(0xFF004080) reads back R=0x80 G=0x40 B=0 A=0xff: %08lx", v);
    /* lrectwrite: rows bottom first, each left to right */
    lrectwrite(1, 1, 3, 2, in);
    irisgl_get_framebuffer(&fb);
    CHECK(at(fb.front, 1, 1) == 0x11 && at(fb.front, 2, 1) == 0x22 &&
              at(fb.front, 3, 1) == 0x33 && at(fb.front, 1, 2) == 0x44 &&
              at(fb.front, 3, 2) == 0x66, "lrectwrite: bottom row first");
    CHECK(lrectread(1, 1, 3, 2, rect) == 6, "lrectread count");
    CHECK(rect[0] == 0x11 && rect[2] == 0x33 && rect[3] == 0x44 &&
              rect[5] == 0x66, "lrectread: bottom row first");
    /* drawn pixels read back in the same order */
    cpack(0xff0000aa);
    pnt2i(20, 20);
    cpack(0xff0000bb);
    pnt2i(21, 20);
    cpack(0xff0000cc);
    pnt2i(20, 21);
    lrectread(20, 20, 21, 21, rect);
    CHECK((rect[0] & 0xff) == 0xaa && (rect[1] & 0xff) == 0xbb &&
              (rect[2] & 0xff) == 0xcc && rect[3] == 0,
          "drawn points read back bottom row first");
    winclose(gid);
}

static void colour_map_mode(void)
{
    long gid;
    unsigned long v = 0;
    short r, g, b;
    prefsize(16, 16);
    gid = winopen("cmap");          /* a new window is in colour-map mode */
    CHECK(getdisplaymode() == 1, "colour-map single (DMSINGLE): %ld",
          getdisplaymode());
    mapcolor(100, 10, 20, 30);
    getmcolor(100, &r, &g, &b);
    CHECK(r == 10 && g == 20 && b == 30, "getmcolor(100): %d %d %d", r, g, b);
    color(BLACK);
    clear();
    color(100);
    rectfi(2, 2, 5, 5);
    /* A colour-map window stores the index (lrectread(3G) returns it);
     * the colour shown goes through the map. */
    lrectread(3, 3, 3, 3, &v);
    CHECK(v == 100, "color(100) stores index 100: %lx", v);
    CHECK((fx_rgba(3, 3) & 0xffffff) == (30u << 16 | 20u << 8 | 10u),
          "index 100 is shown through the map: %06x", fx_rgba(3, 3) & 0xffffff);
    /* winopen loads the default map: entries 0..7 are BLACK, RED, GREEN,
     * YELLOW, BLUE, MAGENTA, CYAN, WHITE (irisgl.h; IRIS GL's map). */
    getmcolor(RED, &r, &g, &b);
    CHECK(r == 255 && g == 0 && b == 0, "getmcolor(RED) after winopen: %d %d "
          "%d", r, g, b);
    getmcolor(WHITE, &r, &g, &b);
    CHECK(r == 255 && g == 255 && b == 255, "getmcolor(WHITE) after winopen: "
          "%d %d %d", r, g, b);
    color(RED);
    rectfi(8, 8, 8, 8);
    lrectread(8, 8, 8, 8, &v);
    CHECK(v == RED, "color(RED) stores index 1: %lx", v);
    CHECK((fx_rgba(8, 8) & 0xffffff) == 0xff, "RED is shown as 255,0,0: "
          "%06x", fx_rgba(8, 8) & 0xffffff);
    czclear(100, getgdesc(GD_ZMAX));
    lrectread(0, 0, 0, 0, &v);
    CHECK(v == 100, "czclear(100) in colour-map mode stores 100: %lx", v);
    CHECK((fx_rgba(0, 0) & 0xffffff) == (30u << 16 | 20u << 8 | 10u),
          "czclear(100) is shown through the map: %06x",
          fx_rgba(0, 0) & 0xffffff);
    winclose(gid);
}

static void clear_area(void)
{
    long gid = fx_window(32, 32, 0);
    long bad = 0;
    cpack(0xff0000ff);
    clear();
    viewport(8, 15, 4, 11);
    cpack(0xff00ff00);
    clear();
    scrmask(10, 12, 6, 7);
    cpack(0xffff0000);
    clear();
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            unsigned want = (x >= 10 && x <= 12 && y >= 6 && y <= 7)
                                ? 0xffff0000u
                                : (x >= 8 && x <= 15 && y >= 4 && y <= 11)
                                      ? 0xff00ff00u
                                      : 0xff0000ffu;
            bad += read_rgba(x, y) != want;
        }
    CHECK(bad == 0, "clear fills the viewport, then the screen mask only "
          "(%ld pixels wrong)", bad);
    /* zclear likewise */
    viewport(0, 31, 0, 31);
    czclear(0xff000000, 100);
    scrmask(2, 3, 2, 3);
    zclear();
    CHECK(read_z(2, 2) == getgdesc(GD_ZMAX) && read_z(3, 3) ==
              getgdesc(GD_ZMAX) && read_z(4, 4) == 100 && read_z(1, 2) == 100,
          "zclear inside the screen mask only");
    winclose(gid);
}

int main(void)
{
    TEST_RUN(zbuffer_order_independence);
    TEST_RUN(zfunction_modes);
    TEST_RUN(zwritemask_tests_only);
    TEST_RUN(lsetdepth_mapping);
    TEST_RUN(zclear_czclear_values);
    TEST_RUN(backface_frontface);
    TEST_RUN(figure_3_3_drawing_order);
    TEST_RUN(front_back_buffers);
    TEST_RUN(pixel_packing);
    TEST_RUN(colour_map_mode);
    TEST_RUN(clear_area);
    return test_finish();
}
