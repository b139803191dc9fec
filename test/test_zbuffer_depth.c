/* SPDX-License-Identifier: MIT */
/*
 * test_zbuffer_depth.c - hidden surfaces and the framebuffer (docs/design.md,
 * "Depth"): drawing-order independence with the z-buffer, every
 * zfunction, zwritemask, lsetdepth, czclear/zclear, getgdesc's z range,
 * backface/frontface (thesis III.B, Figure 3.3), front and back buffers,
 * lrectread/lrectwrite packing, colour-map mode and the clear area.
 *
 * Expected z values come from the projection worked out in double
 * precision in the test; expected pictures from drawing each polygon
 * alone and choosing, per pixel, the nearest one.
 *
 * This program: the z-buffer (order independence, zfunction,
 * zwritemask, lsetdepth, czclear/zclear).
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "zbuffer_help.h"

static void quad_z(double x0, double y0, double x1, double y1, double z)
{
    bgnpolygon();
    fx_vtx3(x0, y0, z);
    fx_vtx3(x1, y0, z);
    fx_vtx3(x1, y1, z);
    fx_vtx3(x0, y1, z);
    endpolygon();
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
        fx_vtx3(t->x[v], t->y[v], t->z[v]);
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
        zb_clear_all(0);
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
        zb_clear_all(0);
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
    zb_clear_all(0);
    for (int k = 0; k < NTRI; k++)
        draw_tri(&t[k]);
    memcpy(first, fx_draw_pixels(), sizeof first);
    zb_clear_all(0);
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
    zb_clear_all(0);
    quad_z(4, 4, 27, 27, 0.0);
    za = zb_read_z(10, 10);
    for (int r = 0; r < 3; r++) {
        zb_clear_all(0);
        quad_z(16, 16, 39, 39, zb[r]);
        zbv[r] = zb_read_z(30, 30);
    }
    CHECK(zbv[0] < za && zbv[1] == za && zbv[2] > za,
          "test setup: user z 0.5 / 0 / -0.5 must be nearer / level / "
          "farther (%ld %ld %ld vs %ld)", zbv[0], zbv[1], zbv[2], za);
    for (long f = ZF_NEVER; f <= ZF_ALWAYS; f++)
        for (int r = 0; r < 3; r++) {
            int over = fx_zpasses(f, zbv[r], za);
            int alone = fx_zpasses(f, zbv[r], zmax);
            irisgl_framebuffer fb;
            long z_over, z_alone;
            zfunction(ZF_LEQUAL);
            zb_clear_all(0);
            cpack(ca);
            quad_z(4, 4, 27, 27, 0.0);
            zfunction(f);
            cpack(cb);
            quad_z(16, 16, 39, 39, zb[r]);
            z_over = zb_read_z(20, 20);
            z_alone = zb_read_z(35, 35);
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
    zb_clear_all(0);
    cpack(0xff0000ff);
    quad_z(4, 4, 40, 40, -0.5);             /* A, far */
    za = zb_read_z(20, 20);
    zwritemask(0);
    cpack(0xff00ff00);
    quad_z(10, 10, 30, 30, 0.5);            /* B, near: drawn, z kept */
    CHECK(zb_read_rgba(20, 20) == 0xff00ff00u, "zwritemask(0): B still tested "
          "and drawn");
    CHECK(zb_read_z(20, 20) == za, "zwritemask(0): z not written (%ld, A had "
          "%ld)", zb_read_z(20, 20), za);
    cpack(0xffff0000);
    quad_z(10, 10, 30, 30, -0.8);           /* behind A: still tested */
    CHECK(zb_read_rgba(20, 20) == 0xff00ff00u, "zwritemask(0): a polygon "
          "behind A fails the test");
    zwritemask(0xffffff);
    cpack(0xffffff00);
    quad_z(12, 12, 28, 28, 0.0);            /* C between A and B */
    zb = zb_read_z(20, 20);
    CHECK(zb_read_rgba(20, 20) == 0xffffff00u, "C (between) wins over B, whose "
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
    zb_clear_all(0);
    quad_z(0, 0, 10, 31, zn);
    quad_z(11, 0, 20, 31, zm);
    quad_z(21, 0, 31, 31, zf);
    CHECK_NEAR(zb_read_z(5, 5), stored(ortho_ndc(zn), -8388608, 8388607), 8,
               "default: the near plane at GD_ZMIN");
    CHECK_NEAR(zb_read_z(15, 5), 0, 8, "default: the middle at 0");
    CHECK_NEAR(zb_read_z(25, 5), stored(ortho_ndc(zf), -8388608, 8388607), 8,
               "default: the far plane at GD_ZMAX");
    lsetdepth(-1000, 50000);
    zb_clear_all(0);
    quad_z(0, 0, 10, 31, zn);
    quad_z(11, 0, 20, 31, zm);
    quad_z(21, 0, 31, 31, zf);
    CHECK_NEAR(zb_read_z(5, 5), -1000, 2, "lsetdepth(-1000, 50000): near");
    CHECK_NEAR(zb_read_z(15, 5), 24500, 2, "lsetdepth(-1000, 50000): middle");
    CHECK_NEAR(zb_read_z(25, 5), 50000, 2, "lsetdepth(-1000, 50000): far");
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
        CHECK(zb_read_rgba(15, 10) == 0xff0000ff, "reversed depth, order %d: "
              "near wins (%08x)", order, zb_read_rgba(15, 10));
        CHECK(zb_read_rgba(24, 10) == 0xff00ff00 && zb_read_rgba(6, 10) ==
                  0xff0000ff, "reversed depth: both drawn where alone");
        CHECK_NEAR(zb_read_z(15, 10), stored(ortho_ndc(-2.0), 0x7fffff, 0), 2,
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

int main(void)
{
    TEST_RUN(zbuffer_order_independence);
    TEST_RUN(zfunction_modes);
    TEST_RUN(zwritemask_tests_only);
    TEST_RUN(lsetdepth_mapping);
    TEST_RUN(zclear_czclear_values);
    return test_finish();
}
