/* SPDX-License-Identifier: MIT */
/*
 * test_zbuffer_buffers.c - hidden surfaces and the framebuffer
 * (docs/design.md, "Depth"): drawing-order independence with the z-buffer,
 * every zfunction, zwritemask, lsetdepth, czclear/zclear, getgdesc's z
 * range, backface/frontface (thesis III.B, Figure 3.3), front and back
 * buffers, lrectread/lrectwrite packing, colour-map mode and the clear area.
 *
 * Expected z values come from the projection worked out in double
 * precision in the test; expected pictures from drawing each polygon
 * alone and choosing, per pixel, the nearest one.
 *
 * This program: backface/frontface, Figure 3.3, front and back
 * buffers, lrectread/lrectwrite packing, colour-map mode, the clear area.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "zbuffer_help.h"

/* ---- facing -------------------------------------------------------------------- */

static void tri2(double ax, double ay, double bx, double by, double cx,
                 double cy)
{
    bgnpolygon();
    fx_vtx3(ax, ay, 0);
    fx_vtx3(bx, by, 0);
    fx_vtx3(cx, cy, 0);
    endpolygon();
}

static void ccw(void) { tri2(10, 10, 50, 10, 30, 50); }

static void bow_tie(void)
{
    bgnpolygon();
    fx_vtx3(10, 10, 0);
    fx_vtx3(30, 30, 0);
    fx_vtx3(30, 10, 0);
    fx_vtx3(10, 30, 0);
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
        fx_vtx3(v[i][0], v[i][1], v[i][2]);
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
    zb_clear_all(0);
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
    zb_clear_all(0);
    box();
    CHECK(fx_draw_pixels()[32 * 64 + 32] == BACK, "no backface: the back face "
          "drawn last shows (%08x)", fx_draw_pixels()[32 * 64 + 32]);
    backface(TRUE);
    zb_clear_all(0);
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
            bad += zb_read_rgba(x, y) != want;
        }
    CHECK(bad == 0, "clear fills the viewport, then the screen mask only "
          "(%ld pixels wrong)", bad);
    /* zclear likewise */
    viewport(0, 31, 0, 31);
    czclear(0xff000000, 100);
    scrmask(2, 3, 2, 3);
    zclear();
    CHECK(zb_read_z(2, 2) == getgdesc(GD_ZMAX) && zb_read_z(3, 3) ==
              getgdesc(GD_ZMAX) && zb_read_z(4, 4) == 100 && zb_read_z(1, 2) == 100,
          "zclear inside the screen mask only");
    winclose(gid);
}

int main(void)
{
    TEST_RUN(backface_frontface);
    TEST_RUN(figure_3_3_drawing_order);
    TEST_RUN(front_back_buffers);
    TEST_RUN(pixel_packing);
    TEST_RUN(colour_map_mode);
    TEST_RUN(clear_area);
    return test_finish();
}
