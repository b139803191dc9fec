/* SPDX-License-Identifier: MIT */
/*
 * test_cmap.c - colour-map windows store indices (docs/design.md,
 * "Colour-map windows, masks, styles and planes"): mapcolor after drawing
 * recolours it, in the framebuffer and in the written frame; colour-map
 * Gouraud shading interpolates indices; depth cueing maps z onto the
 * shade range (lshaderange(3G), lRGBrange(3G)); multimap/setmap, the
 * gamma ramp, getmcolors, getplanes and the bad input of those calls.
 *
 * Expected indices come from the interpolation worked out here: a span
 * from pixel edge to pixel edge with indices a and b puts a + (i + 0.5)
 * (b - a) / n at pixel centre i.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static long cmap_window(int w, int h)
{
    prefsize(w, h);
    return winopen("cmap");         /* a new window is in colour-map mode */
}

static unsigned stored(int x, int y)
{
    int w, h;
    fx_size(&w, &h);
    return fx_draw_pixels()[(size_t)y * w + x];
}

static void mapcolor_recolours_drawing(void)
{
    long gid = cmap_window(16, 16);
    const char *path = "build/test/out/cmap_recolour.png";
    unsigned *png;
    int pw = 0, ph = 0;
    mapcolor(20, 10, 20, 30);
    color(BLACK);
    clear();
    color(20);
    rectfi(2, 2, 9, 9);
    CHECK(stored(5, 5) == 20, "the pixel stores index 20: %u", stored(5, 5));
    CHECK(fx_rgba(5, 5) == 0xff1e140au, "shown through the map: %08x",
          fx_rgba(5, 5));
    /* The classic colour-map animation: change the map, not the pixels. */
    mapcolor(20, 200, 100, 50);
    CHECK(stored(5, 5) == 20, "mapcolor leaves the index: %u", stored(5, 5));
    CHECK(fx_rgba(5, 5) == 0xff3264c8u, "mapcolor after drawing recolours "
          "it: %08x", fx_rgba(5, 5));
    CHECK(fx_rgba(12, 12) == 0xff000000u, "index 0 stays black: %08x",
          fx_rgba(12, 12));
    /* The written frame goes through the same map. */
    CHECK(system("mkdir -p build/test/out") == 0, "mkdir");
    CHECK(irisgl_save_frame(path) == 0, "frame written");
    png = test_read_png(path, &pw, &ph);
    CHECK(png && pw == 16 && ph == 16, "PNG read back");
    if (png) {
        CHECK((png[5 * 16 + 5] & 0xffffff) == 0x3264c8u,
              "the PNG shows the new map entry: %06x",
              png[5 * 16 + 5] & 0xffffff);
        free(png);
    }
    winclose(gid);
}

static void gouraud_interpolates_indices(void)
{
    long gid = cmap_window(64, 8);
    long bad = 0;
    color(BLACK);
    clear();
    shademodel(GOURAUD);
    /* From pixel edge -0.5 (index 100) to edge 63.5 (index 228): pixel
     * centre i is at 2i + 1 of the 128-index rise, an integer. */
    bgnpolygon();
    color(100);
    fx_vtx2(-0.5, -0.5);
    color(228);
    fx_vtx2(63.5, -0.5);
    color(228);
    fx_vtx2(63.5, 7.5);
    color(100);
    fx_vtx2(-0.5, 7.5);
    endpolygon();
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 64; x++)
            if (stored(x, y) != (unsigned)(100 + 2 * x + 1) && bad++ < 3)
                CHECK(0, "pixel (%d,%d) index %u, want %d", x, y,
                      stored(x, y), 100 + 2 * x + 1);
    CHECK(bad == 0, "%ld pixels off the index ramp", bad);
    /* A Gouraud line: pixel k of 0..20 at 10 + k (both ends drawn). */
    color(BLACK);
    clear();
    bgnline();
    color(10);
    fx_vtx2(0, 3);
    color(30);
    fx_vtx2(20, 3);
    endline();
    bad = 0;
    for (int x = 0; x <= 20; x++)
        if (stored(x, 3) != (unsigned)(10 + x) && bad++ < 3)
            CHECK(0, "line pixel %d index %u, want %d", x, stored(x, 3),
                  10 + x);
    CHECK(bad == 0, "%ld line pixels off the ramp", bad);
    /* Flat shading takes the last vertex's index. */
    shademodel(FLAT);
    bgnpolygon();
    color(7);
    fx_vtx2(30, 0);
    color(8);
    fx_vtx2(40, 0);
    color(9);
    fx_vtx2(40, 5);
    endpolygon();
    CHECK(stored(38, 1) == 9, "flat polygon takes the last index: %u",
          stored(38, 1));
    winclose(gid);
}

static void depthcue_maps_z(void)
{
    long gid = cmap_window(40, 8);
    /* ortho2's z range [-1, 1] maps z onto the window depth
     * GD_ZMIN + (1 - z) / 2 * (GD_ZMAX - GD_ZMIN); lshaderange maps that
     * from znear (highindex) to zfar (lowindex). */
    static const double zs[5] = { 1.0, 0.5, 0.0, -0.5, -1.0 };
    static const unsigned want[5] = { 80, 64, 48, 32, 16 };
    long zmin = getgdesc(GD_ZMIN), zmax = getgdesc(GD_ZMAX);
    CHECK(!getdcm(), "depth cueing starts off");
    color(BLACK);
    clear();
    lshaderange(16, 80, zmin, zmax);
    depthcue(TRUE);
    CHECK(getdcm(), "getdcm after depthcue(TRUE)");
    color(3);                       /* ignored while cueing */
    for (int k = 0; k < 5; k++) {
        bgnpoint();
        fx_vtx3(2 + 2 * k, 1, zs[k]);
        endpoint();
        CHECK(stored(2 + 2 * k, 1) == want[k], "point at z %g: index %u, "
              "want %u", zs[k], stored(2 + 2 * k, 1), want[k]);
    }
    /* A line from z = 1 to z = -1 over 32 steps: 80 - 2k at pixel k. */
    bgnline();
    fx_vtx3(0, 4, 1.0);
    fx_vtx3(32, 4, -1.0);
    endline();
    for (int x = 0; x <= 32; x += 4)
        CHECK(stored(x, 4) == (unsigned)(80 - 2 * x), "cued line pixel %d: "
              "%u, want %d", x, stored(x, 4), 80 - 2 * x);
    /* Outside [znear, zfar] the index is clamped: a range covering only
     * the nearer half puts z <= 0 at the low index. */
    lshaderange(16, 80, zmin, zmin + (zmax - zmin) / 2);
    bgnpoint();
    fx_vtx3(30, 1, -0.75);
    endpoint();
    CHECK(stored(30, 1) == 16, "beyond zfar is lowindex: %u", stored(30, 1));
    depthcue(FALSE);
    winclose(gid);
}

static void rgb_depthcue(void)
{
    long gid = fx_window(8, 8, 0);
    unsigned v;
    cpack(0);
    clear();
    lRGBrange(0, 0, 0, 200, 100, 50, getgdesc(GD_ZMIN), getgdesc(GD_ZMAX));
    depthcue(TRUE);
    bgnpoint();
    fx_vtx3(3, 3, 0.0);               /* halfway: half the max colour */
    endpoint();
    depthcue(FALSE);
    v = fx_draw_pixels()[3 * 8 + 3];
    CHECK((v & 0xffffff) == (25u << 16 | 50u << 8 | 100u),
          "RGB depth cue halfway: %06x", v & 0xffffff);
    winclose(gid);
}

static void multimap_and_setmap(void)
{
    long gid = cmap_window(8, 8);
    short r[3], g[3], b[3];
    CHECK(getcmmode(), "onemap by default (getcmmode TRUE)");
    CHECK(getplanes() == 12, "12 planes in onemap mode: %ld", getplanes());
    multimap();
    gconfig();
    CHECK(!getcmmode(), "multimap after gconfig");
    CHECK(getplanes() == 8, "8 planes in multimap mode: %ld", getplanes());
    setmap(3);
    CHECK(getmap() == 3, "getmap: %ld", getmap());
    mapcolor(5, 9, 8, 7);
    color(5);
    clear();
    CHECK(fx_rgba(1, 1) == 0xff070809u, "index 5 through map 3: %08x",
          fx_rgba(1, 1));
    setmap(0);
    /* Map 0 is the first 256 entries: entry 5 is MAGENTA. */
    CHECK(fx_rgba(1, 1) == 0xffff00ffu, "index 5 through map 0: %08x",
          fx_rgba(1, 1));
    setmap(3);
    getmcolors(4, 6, r, g, b);
    CHECK(r[1] == 9 && g[1] == 8 && b[1] == 7, "getmcolors reads map 3: "
          "%d %d %d", r[1], g[1], b[1]);
    onemap();
    gconfig();
    CHECK(getcmmode() && getmap() == 0, "onemap again");
    getmcolors(RED, YELLOW, r, g, b);
    CHECK(r[0] == 255 && g[1] == 255 && b[2] == 0 && r[2] == 255 &&
          g[2] == 255, "getmcolors(RED..YELLOW) of the default map");
    winclose(gid);
}

static void gamma_ramp_applies_to_frames(void)
{
    long gid = fx_window(4, 4, 0);
    short ramp[256], id[256];
    for (int i = 0; i < 256; i++) {
        ramp[i] = (short)(255 - i);
        id[i] = (short)i;
    }
    cpack(0xff102040);
    clear();
    gammaramp(ramp, id, id);
    CHECK(fx_rgba(0, 0) == 0xff1020bfu, "red through the inverted ramp: "
          "%08x", fx_rgba(0, 0));
    CHECK(fx_draw_pixels()[0] == 0xff102040u, "the stored pixel is unchanged");
    gammaramp(id, id, id);
    CHECK(fx_rgba(0, 0) == 0xff102040u, "identity ramp: %08x",
          fx_rgba(0, 0));
    winclose(gid);
}

static void setshade_is_color(void)
{
    long gid = cmap_window(4, 4);
    setshade(42);
    CHECK(getshade() == 42 && getcolor() == 42, "setshade sets the index: "
          "%ld", getshade());
    clear();
    CHECK(stored(0, 0) == 42, "clear with the shade: %u", stored(0, 0));
    winclose(gid);
}

static void lighting_keeps_the_index(void)
{
    long gid = cmap_window(8, 8);
    float n[3] = { 0, 0, 1 };
    mmode(MVIEWING);
    lmdef(DEFMATERIAL, 1, 0, NULL);
    lmdef(DEFLIGHT, 1, 0, NULL);
    lmdef(DEFLMODEL, 1, 0, NULL);
    lmbind(MATERIAL, 1);
    lmbind(LMODEL, 1);
    lmbind(LIGHT0, 1);
    color(33);
    fx_warn_begin();
    n3f(n);                         /* a normal last: lit, in RGB mode */
    rectfi(1, 1, 4, 4);
    rectfi(1, 1, 4, 4);
    fx_warn_end();
    CHECK(stored(2, 2) == 33, "lit colour-map vertex keeps index 33: %u",
          stored(2, 2));
    CHECK(fx_warn_find("lmbind") == 1, "one warning:\n%s",
          fx_warn_text());
    lmbind(MATERIAL, 0);
    mmode(MSINGLE);
    winclose(gid);
}

static void bad_input_warns_once(void)
{
    long gid = cmap_window(4, 4);
    short r[2], g[2], b[2];
    fx_warn_begin();
    setmap(2);                      /* not in multimap mode */
    mapcolor(5000, 1, 2, 3);
    lshaderange(5000, 1, 0, 10);
    getmcolors(6, 2, r, g, b);
    gammaramp(NULL, NULL, NULL);
    RGBcolor(1, 2, 3);              /* RGB colour in colour-map mode */
    fx_warn_end();
    CHECK(fx_warn_find("setmap") == 1, "setmap warns once:\n%s",
          fx_warn_text());
    CHECK(fx_warn_find("mapcolor") == 1, "mapcolor warns once");
    CHECK(fx_warn_find("lshaderange") == 1, "lshaderange warns once");
    CHECK(fx_warn_find("getmcolors") == 1, "getmcolors warns once");
    CHECK(fx_warn_find("gammaramp") == 1, "gammaramp warns once");
    CHECK(fx_warn_find("RGBcolor") == 1, "RGBcolor warns once");
    CHECK(getmap() == 0, "setmap ignored");
    winclose(gid);
}

int main(void)
{
    TEST_RUN(mapcolor_recolours_drawing);
    TEST_RUN(gouraud_interpolates_indices);
    TEST_RUN(depthcue_maps_z);
    TEST_RUN(rgb_depthcue);
    TEST_RUN(multimap_and_setmap);
    TEST_RUN(gamma_ramp_applies_to_frames);
    TEST_RUN(setshade_is_color);
    TEST_RUN(lighting_keeps_the_index);
    TEST_RUN(bad_input_warns_once);
    return test_finish();
}
