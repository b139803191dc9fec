/* SPDX-License-Identifier: MIT */
/*
 * test_planes.c - drawing modes and the system planes (drawmode(3G),
 * overlay(3G), underlay(3G)): overlay, pop-up and cursor indices composed
 * over the normal planes where they are not 0, the underlay showing where
 * the normal planes hold 0, each mode with its own map, colour and write
 * mask, the plane counts getgdesc and getplanes report, and bad input.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <stdio.h>
#include <stdlib.h>

#define RED_PIXEL 0xff0000ffu

static void overlay_composed_over(void)
{
    long gid = fx_window(16, 16, 0);
    unsigned *png;
    int pw = 0, ph = 0;
    const char *path = "build/test/out/planes_overlay.png";
    cpack(RED_PIXEL);
    clear();
    CHECK(getdrawmode() == NORMALDRAW, "NORMALDRAW by default");
    drawmode(OVERDRAW);
    CHECK(getdrawmode() == OVERDRAW, "getdrawmode");
    CHECK(getplanes() == 2, "2 overlay planes: %ld", getplanes());
    mapcolor(1, 0, 255, 0);
    color(1);
    rectfi(2, 2, 5, 5);
    drawmode(NORMALDRAW);
    CHECK(fx_rgba(3, 3) == 0xff00ff00u, "overlay index 1 wins: %08x",
          fx_rgba(3, 3));
    CHECK(fx_rgba(9, 9) == RED_PIXEL, "overlay 0 is transparent: %08x",
          fx_rgba(9, 9));
    CHECK(fx_draw_pixels()[3 * 16 + 3] == RED_PIXEL, "the normal planes are "
          "untouched");
    /* The normal planes' map is not the overlay's. */
    {
        short r, g, b;
        getmcolor(1, &r, &g, &b);
        CHECK(r == 255 && g == 0 && b == 0, "normal entry 1 still RED");
    }
    /* A written frame is composed the same way. */
    CHECK(system("mkdir -p build/test/out") == 0, "mkdir");
    CHECK(irisgl_save_frame(path) == 0, "frame written");
    png = test_read_png(path, &pw, &ph);
    if (png) {
        CHECK((png[3 * 16 + 3] & 0xffffff) == 0x00ff00u &&
                  (png[9 * 16 + 9] & 0xffffff) == 0x0000ffu,
              "PNG composed: %06x %06x", png[3 * 16 + 3] & 0xffffff,
              png[9 * 16 + 9] & 0xffffff);
        free(png);
    } else {
        CHECK(0, "PNG read back");
    }
    /* Pop-up planes win over the overlay: PUP_WHITE is white. */
    drawmode(PUPDRAW);
    color(PUP_WHITE);
    pnt2i(3, 3);
    drawmode(NORMALDRAW);
    CHECK(fx_rgba(3, 3) == 0xffffffffu, "pop-up over overlay: %08x",
          fx_rgba(3, 3));
    /* Clearing the overlay to 0 shows the normal planes again. */
    drawmode(OVERDRAW);
    color(0);
    clear();
    drawmode(NORMALDRAW);
    CHECK(fx_rgba(4, 4) == RED_PIXEL, "overlay cleared: %08x",
          fx_rgba(4, 4));
    winclose(gid);
}

static void underlay_composed_under(void)
{
    long gid = fx_window(16, 16, 0);
    CHECK(getgdesc(GD_OVERUNDER_SHARED) == 1 &&
              getgdesc(GD_BITS_UNDR_SNG_CMODE) == 2 &&
              getgdesc(GD_BITS_OVER_SNG_CMODE) == 2 &&
              getgdesc(GD_BITS_PUP_SNG_CMODE) == 2,
          "the 70G's system planes");
    underlay(2);
    RGBmode();
    gconfig();
    drawmode(OVERDRAW);
    CHECK(getplanes() == 0, "the shared planes went to the underlay: %ld",
          getplanes());
    drawmode(UNDERDRAW);
    CHECK(getplanes() == 2, "2 underlay planes: %ld", getplanes());
    mapcolor(2, 0, 0, 255);
    color(2);
    clear();
    drawmode(NORMALDRAW);
    cpack(0);
    clear();
    cpack(RED_PIXEL);
    rectfi(0, 0, 3, 3);
    CHECK(fx_rgba(1, 1) == RED_PIXEL, "normal planes over the underlay");
    CHECK(fx_rgba(8, 8) == 0xffff0000u, "underlay where normal is 0: %08x",
          fx_rgba(8, 8));
    winclose(gid);
}

static void each_mode_keeps_its_colour(void)
{
    long gid = fx_window(8, 8, 0);
    short r, g, b;
    zbuffer(TRUE);
    zclear();
    RGBcolor(10, 20, 30);
    drawmode(OVERDRAW);
    mapcolor(1, 255, 0, 0);         /* maps are shared by all windows */
    color(3);
    writemask(1);
    CHECK(getcolor() == 3 && getwritemask() == 1, "overlay colour and mask");
    rectfi(0, 0, 7, 7);             /* through mask 1: index 1 */
    drawmode(NORMALDRAW);
    gRGBcolor(&r, &g, &b);
    CHECK(r == 10 && g == 20 && b == 30, "normal colour kept: %d %d %d", r,
          g, b);
    CHECK((unsigned long)getwritemask() == 0xffffff, "normal mask kept: %lx",
          getwritemask());
    drawmode(OVERDRAW);
    CHECK(getcolor() == 3, "overlay colour kept: %ld", getcolor());
    drawmode(NORMALDRAW);
    /* The overlay rect drew index 3 & mask 1 = 1 and left the z buffer
     * alone. */
    CHECK(fx_rgba(4, 4) == RED_PIXEL, "overlay index 1 shown: %08x",
          fx_rgba(4, 4));
    CHECK(fx_zbuf()[4 * 8 + 4] == getgdesc(GD_ZMAX), "z untouched");
    zbuffer(FALSE);
    winclose(gid);
}

static void colour_map_window_planes(void)
{
    long gid;
    short r, g, b;
    prefsize(8, 8);
    gid = winopen("planes");
    CHECK(getplanes() == 12, "12 normal planes: %ld", getplanes());
    color(9);
    clear();
    drawmode(PUPDRAW);
    color(PUP_COLOR);
    pnt2i(2, 2);
    /* CURSORDRAW: "only mapcolor and getmcolor perform a function". */
    drawmode(CURSORDRAW);
    mapcolor(1, 1, 2, 3);
    getmcolor(1, &r, &g, &b);
    CHECK(r == 1 && g == 2 && b == 3, "the cursor map: %d %d %d", r, g, b);
    color(1);
    pnt2i(5, 5);
    drawmode(NORMALDRAW);
    CHECK(fx_rgba(2, 2) == 0xff0000ffu, "pop-up PUP_COLOR on top: %08x",
          fx_rgba(2, 2));
    CHECK(fx_draw_pixels()[2 * 8 + 2] == 9, "normal index kept under it");
    CHECK(fx_rgba(5, 5) == 0xff000000u, "nothing drawn in CURSORDRAW: %08x",
          fx_rgba(5, 5));
    winclose(gid);
}

static void planes_read_back(void)
{
    long gid = fx_window(8, 8, 0);
    unsigned long v[2] = { 99, 99 };
    cpack(RED_PIXEL);
    clear();
    drawmode(OVERDRAW);
    color(2);
    pnt2i(1, 1);
    /* SRC_AUTO in OVERDRAW reads the overlay being drawn. */
    lrectread(1, 1, 2, 1, v);
    CHECK(v[0] == 2 && v[1] == 0, "overlay read in OVERDRAW: %lu %lu", v[0],
          v[1]);
    drawmode(NORMALDRAW);
    lrectread(1, 1, 1, 1, v);
    CHECK(v[0] == RED_PIXEL, "normal planes in NORMALDRAW: %08lx", v[0]);
    readsource(SRC_OVER);
    lrectread(1, 1, 1, 1, v);
    CHECK(v[0] == 2, "readsource(SRC_OVER): %lu", v[0]);
    readsource(SRC_PUP);            /* never drawn: reads 0 */
    lrectread(1, 1, 1, 1, v);
    CHECK(v[0] == 0, "readsource(SRC_PUP): %lu", v[0]);
    readsource(SRC_AUTO);
    winclose(gid);
}

static void drawmode_is_immediate(void)
{
    long gid = fx_window(4, 4, 0);
    /* drawmode(3G): "available only in immediate mode". */
    makeobj(20);
    drawmode(OVERDRAW);
    closeobj();
    CHECK(getdrawmode() == OVERDRAW, "executed at once inside makeobj");
    drawmode(NORMALDRAW);
    callobj(20);
    CHECK(getdrawmode() == NORMALDRAW, "not replayed by callobj");
    delobj(20);
    winclose(gid);
}

static void bad_planes_warn_once(void)
{
    long gid = fx_window(8, 8, 0);
    fx_warn_begin();
    drawmode(0x999);
    overlay(3);
    underlay(-1);
    drawmode(OVERDRAW);
    cpack(0xffffffff);              /* RGB colour into index planes */
    mapcolor(40, 1, 2, 3);          /* the overlay map has 16 entries */
    drawmode(NORMALDRAW);
    fx_warn_end();
    CHECK(fx_warn_find("drawmode") == 1, "drawmode:\n%s", fx_warn_text());
    CHECK(fx_warn_find("overlay") == 1, "overlay");
    CHECK(fx_warn_find("underlay") == 1, "underlay");
    CHECK(fx_warn_find("cpack") == 1, "cpack in the overlay");
    CHECK(fx_warn_find("mapcolor") == 1, "mapcolor");
    CHECK(getdrawmode() == NORMALDRAW, "drawmode unchanged");
    winclose(gid);
}

int main(void)
{
    TEST_RUN(overlay_composed_over);
    TEST_RUN(underlay_composed_under);
    TEST_RUN(each_mode_keeps_its_colour);
    TEST_RUN(colour_map_window_planes);
    TEST_RUN(planes_read_back);
    TEST_RUN(drawmode_is_immediate);
    TEST_RUN(bad_planes_warn_once);
    return test_finish();
}
