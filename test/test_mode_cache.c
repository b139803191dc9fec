/* SPDX-License-Identifier: MIT */
/*
 * test_mode_cache.c - the raster mode is kept between primitives and
 * built anew when one of its inputs changes.  Each case draws a
 * primitive, changes one input (shademodel, zbuffer, zfunction,
 * zwritemask, blendfunction, the write masks, logicop, afunction,
 * setpattern, defpattern, setlinestyle, lsrepeat, deflinestyle,
 * drawmode, gconfig's RGB or colour-map mode, multimap in another
 * window, popattributes, greset; a clear after a mask or pattern
 * change) and checks the second primitive's pixels against what the
 * input's man page says they must be.  A setter that forgot to mark the
 * mode stale makes its case fail: the second primitive would be drawn
 * with the first one's mode.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <stdint.h>

#define W 16
#define H 16
#define PX_RED 0xff0000ffu
#define PX_GREEN 0xff00ff00u
#define PX_BLUE 0xffff0000u
#define PX_YELLOW 0xff00ffffu
#define PX_BLACK 0xff000000u          /* fx_open's clear */

/* The stored value of pixel (x, y) of the draw buffer. */
static uint32_t stored(int x, int y)
{
    return fx_draw_pixels()[(size_t)y * W + x];
}

/* A square of pixel centres x0..x1, y0..y1 at depth z (user units). */
static void square(int x0, int y0, int x1, int y1, float z)
{
    float v[4][3] = { { x0 - 0.5f, y0 - 0.5f, z }, { x1 + 0.5f, y0 - 0.5f, z },
                      { x1 + 0.5f, y1 + 0.5f, z }, { x0 - 0.5f, y1 + 0.5f, z } };
    bgnpolygon();
    for (int k = 0; k < 4; k++)
        v3f(v[k]);
    endpolygon();
}

/* An RGB window, black, z at its far end, with z in -1..1 user units:
 * ortho(3G)'s near plane -1 is z = +1, so larger z is nearer. */
static long rgb_window(void)
{
    long gid = fx_open(W, H, 0);
    ortho(-0.5f, W - 0.5f, -0.5f, H - 0.5f, -1.0f, 1.0f);
    return gid;
}

static void shademodel_both_ways(void)
{
    long gid = rgb_window();
    unsigned first;
    /* Gouraud: red at the left, blue at the right; flat: one colour. */
    float v[4][2] = { { -0.5f, -0.5f }, { 7.5f, -0.5f }, { 7.5f, 7.5f },
                      { -0.5f, 7.5f } };
    float col[4][3] = { { 1, 0, 0 }, { 0, 0, 1 }, { 0, 0, 1 }, { 1, 0, 0 } };
    for (int pass = 0; pass < 3; pass++) {
        int flat = pass == 1;
        shademodel(flat ? FLAT : GOURAUD);
        bgnpolygon();
        for (int k = 0; k < 4; k++) {
            c3f(col[k]);
            v2f(v[k]);
        }
        endpolygon();
        int n = fx_distinct(0, 0, 7, 7, &first);
        CHECK(flat ? n == 1 : n > 4, "pass %d (%s): %d colours", pass,
              flat ? "FLAT" : "GOURAUD", n);
    }
    winclose(gid);
}

static void zbuffer_on_and_off(void)
{
    long gid = rgb_window();
    zbuffer(1);
    cpack(PX_RED);
    square(2, 2, 9, 9, 0.5f);
    cpack(PX_GREEN);
    square(4, 4, 12, 12, -0.5f);
    CHECK(stored(6, 6) == PX_RED, "z buffer on: the far green is hidden: %08x",
          stored(6, 6));
    CHECK(stored(11, 11) == PX_GREEN, "outside the red: %08x", stored(11, 11));
    zbuffer(0);
    cpack(PX_BLUE);
    square(5, 5, 6, 6, -0.9f);
    CHECK(stored(5, 5) == PX_BLUE, "z buffer off: drawn over: %08x",
          stored(5, 5));
    zbuffer(1);
    cpack(PX_GREEN);
    square(7, 7, 8, 8, -0.9f);
    CHECK(stored(7, 7) == PX_RED, "on again: hidden again: %08x", stored(7, 7));
    zbuffer(0);
    winclose(gid);
}

static void zfunction_changes(void)
{
    long gid = rgb_window();
    zbuffer(1);
    cpack(PX_RED);
    square(2, 2, 9, 9, 0.0f);
    /* zfunction(3G): ZF_GREATER passes a fragment farther than the
     * stored one; ZF_LEQUAL (the default) a nearer or equal one. */
    zfunction(ZF_GREATER);
    cpack(PX_GREEN);
    square(2, 2, 4, 4, -0.5f);
    CHECK(stored(3, 3) == PX_GREEN, "ZF_GREATER: farther passes: %08x",
          stored(3, 3));
    zfunction(ZF_LEQUAL);
    cpack(PX_BLUE);
    square(6, 6, 8, 8, -0.5f);
    CHECK(stored(7, 7) == PX_RED, "ZF_LEQUAL: farther fails: %08x", stored(7, 7));
    zfunction(ZF_NEVER);
    cpack(PX_BLUE);
    square(6, 6, 8, 8, 0.9f);
    CHECK(stored(7, 7) == PX_RED, "ZF_NEVER: nothing passes: %08x", stored(7, 7));
    zfunction(ZF_LEQUAL);
    zbuffer(0);
    winclose(gid);
}

static void zwritemask_changes(void)
{
    long gid = rgb_window();
    zbuffer(1);
    /* zwritemask(3G) 0: colours are written, depths are not. */
    zwritemask(0);
    cpack(PX_RED);
    square(2, 2, 9, 9, 0.5f);
    zwritemask(0xffffff);
    cpack(PX_GREEN);
    square(2, 2, 9, 9, -0.5f);
    CHECK(stored(5, 5) == PX_GREEN, "the red left z at the far end: %08x",
          stored(5, 5));
    cpack(PX_BLUE);
    square(2, 2, 9, 9, -0.6f);
    CHECK(stored(5, 5) == PX_GREEN, "the green wrote its z: %08x", stored(5, 5));
    zbuffer(0);
    winclose(gid);
}

static void blendfunction_changes(void)
{
    long gid = rgb_window();
    cpack(PX_RED);
    square(2, 2, 9, 9, 0);
    /* BF_ONE, BF_ONE adds the source to the destination. */
    blendfunction(BF_ONE, BF_ONE);
    cpack(PX_GREEN);
    square(2, 2, 9, 9, 0);
    CHECK((stored(5, 5) & 0xffffff) == (PX_YELLOW & 0xffffff), "red + green: "
          "%08x", stored(5, 5));
    blendfunction(BF_ONE, BF_ZERO);
    cpack(PX_BLUE);
    square(2, 2, 9, 9, 0);
    CHECK(stored(5, 5) == PX_BLUE, "no blending again: %08x", stored(5, 5));
    winclose(gid);
}

static void write_masks_change(void)
{
    long gid = rgb_window();
    cpack(0xffffffffu);
    square(0, 0, 3, 3, 0);
    CHECK(stored(1, 1) == 0xffffffffu, "all planes: %08x", stored(1, 1));
    /* RGBwritemask(3G): only red is written; alpha keeps its mask. */
    RGBwritemask(0xff, 0, 0);
    square(5, 5, 8, 8, 0);
    CHECK(stored(6, 6) == 0xff0000ffu, "red planes only: %08x", stored(6, 6));
    wmpack(0xffffffffu);
    cpack(0xff00ff00u);
    square(5, 5, 8, 8, 0);
    CHECK(stored(6, 6) == 0xff00ff00u, "wmpack all again: %08x",
          stored(6, 6));
    wmpack(0x00ff0000u);
    cpack(0xffffffffu);
    square(5, 5, 8, 8, 0);
    CHECK(stored(6, 6) == 0xffffff00u, "wmpack blue only: %08x",
          stored(6, 6));
    wmpack(0xffffffffu);
    winclose(gid);
}

static void logicop_changes(void)
{
    long gid = rgb_window();
    cpack(0xff00ff0fu);
    square(2, 2, 9, 9, 0);
    /* logicop(3G) LO_XOR: source xor destination, bit by bit. */
    logicop(LO_XOR);
    cpack(0x00ffff01u);
    square(2, 2, 9, 9, 0);
    CHECK(stored(4, 4) == (0xff00ff0fu ^ 0x00ffff01u), "xor: %08x",
          stored(4, 4));
    logicop(LO_SRC);
    cpack(PX_RED);
    square(2, 2, 9, 9, 0);
    CHECK(stored(4, 4) == PX_RED, "LO_SRC again: %08x", stored(4, 4));
    /* blendfunction clears the logic op (logicop(3G): exclusive). */
    logicop(LO_ZERO);
    blendfunction(BF_ONE, BF_ONE);
    cpack(PX_GREEN);
    square(2, 2, 9, 9, 0);
    CHECK((stored(4, 4) & 0xffffff) == (PX_YELLOW & 0xffffff), "blending "
          "replaced LO_ZERO: %08x", stored(4, 4));
    blendfunction(BF_ONE, BF_ZERO);
    winclose(gid);
}

static void afunction_changes(void)
{
    long gid = rgb_window();
    cpack(0x40ff0000u);                 /* blue, alpha 64 */
    square(2, 2, 9, 9, 0);
    CHECK(stored(3, 3) == 0x40ff0000u, "no alpha test: %08x", stored(3, 3));
    /* afunction(3G): kept when alpha > 128. */
    afunction(128, AF_GREATER);
    cpack(0x400000ffu);
    square(2, 2, 9, 9, 0);
    CHECK(stored(3, 3) == 0x40ff0000u, "alpha 64 fails > 128: %08x",
          stored(3, 3));
    afunction(32, AF_GREATER);
    square(2, 2, 9, 9, 0);
    CHECK(stored(3, 3) == 0x400000ffu, "alpha 64 passes > 32: %08x",
          stored(3, 3));
    afunction(0, AF_ALWAYS);
    winclose(gid);
}

/* A 16x16 pattern whose row r is all ones when r is even (bits), else 0. */
static void define_rows(short n, int odd)
{
    unsigned short rows[16];
    for (int r = 0; r < 16; r++)
        rows[r] = (unsigned short)((r % 2 == odd) ? 0xffff : 0);
    defpattern(n, PATTERN_16, rows);
}

static void patterns_change(void)
{
    long gid = rgb_window();
    define_rows(1, 0);
    cpack(PX_RED);
    square(0, 0, 7, 7, 0);
    CHECK(stored(3, 3) == PX_RED && stored(3, 4) == PX_RED, "solid first");
    /* defpattern(3G): bottom row first, anchored at the window's (0, 0). */
    setpattern(1);
    cpack(PX_GREEN);
    square(0, 0, 7, 7, 0);
    CHECK(stored(3, 4) == PX_GREEN && stored(3, 3) == PX_RED, "even rows only: "
          "%08x %08x", stored(3, 4), stored(3, 3));
    /* The pattern redefined while in use: the next polygon takes it. */
    define_rows(1, 1);
    cpack(PX_BLUE);
    square(0, 0, 7, 7, 0);
    CHECK(stored(3, 3) == PX_BLUE && stored(3, 4) == PX_GREEN, "odd rows now: "
          "%08x %08x", stored(3, 3), stored(3, 4));
    /* Patterns are for polygons: a line is solid under setpattern. */
    cpack(PX_RED);
    fx_line2(0, 10, 7, 10);
    fx_line2(0, 11, 7, 11);
    CHECK(stored(2, 10) == PX_RED && stored(2, 11) == PX_RED, "lines unpatterned");
    setpattern(0);
    cpack(PX_RED);
    square(0, 0, 7, 7, 0);
    CHECK(stored(3, 3) == PX_RED && stored(3, 4) == PX_RED, "solid again");
    winclose(gid);
}

static void line_styles_change(void)
{
    long gid = rgb_window();
    /* deflinestyle(3G): pixel k of a segment is drawn when bit k % 16 is
     * set, least significant first; lsrepeat(3G) stretches each bit. */
    deflinestyle(1, 0x5555);
    cpack(PX_RED);
    fx_line2(0, 1, 15, 1);
    CHECK(stored(1, 1) == PX_RED, "solid first");
    setlinestyle(1);
    fx_line2(0, 3, 15, 3);
    CHECK(stored(0, 3) == PX_RED && stored(1, 3) == PX_BLACK && stored(2, 3) == PX_RED,
          "every other pixel: %08x %08x %08x", stored(0, 3), stored(1, 3),
          stored(2, 3));
    lsrepeat(2);
    fx_line2(0, 5, 15, 5);
    CHECK(stored(1, 5) == PX_RED && stored(2, 5) == PX_BLACK && stored(4, 5) == PX_RED,
          "pairs: %08x %08x %08x", stored(1, 5), stored(2, 5), stored(4, 5));
    lsrepeat(1);
    fx_line2(0, 6, 15, 6);
    CHECK(stored(0, 6) == PX_RED && stored(1, 6) == PX_BLACK, "repeat 1 "
          "again: %08x %08x", stored(0, 6), stored(1, 6));
    deflinestyle(1, 0xfffe);            /* redefined while in use */
    fx_line2(0, 7, 15, 7);
    CHECK(stored(0, 7) == PX_BLACK && stored(1, 7) == PX_RED && stored(2, 7) == PX_RED,
          "the new style: %08x %08x %08x", stored(0, 7), stored(1, 7),
          stored(2, 7));
    setlinestyle(0);
    fx_line2(0, 9, 15, 9);
    CHECK(stored(0, 9) == PX_RED && stored(1, 9) == PX_RED, "solid again");
    winclose(gid);
}

static void attributes_and_greset(void)
{
    long gid = rgb_window();
    pushattributes();
    wmpack(0x000000ffu);                /* red only */
    cpack(0xffffffffu);
    square(0, 0, 3, 3, 0);
    CHECK(stored(1, 1) == 0xff0000ffu, "red only (alpha kept): %08x",
          stored(1, 1));
    /* popattributes(3G) restores the write mask (and the colour). */
    popattributes();
    cpack(0xffffffffu);
    square(5, 5, 8, 8, 0);
    CHECK(stored(6, 6) == 0xffffffffu, "mask restored: %08x", stored(6, 6));
    /* greset(3G): the default state, no blending. */
    blendfunction(BF_ONE, BF_ONE);
    cpack(0xff000001u);
    square(10, 10, 12, 12, 0);
    square(10, 10, 12, 12, 0);
    CHECK((stored(11, 11) & 0xff) == 2, "added twice: %08x", stored(11, 11));
    greset();
    ortho2(-0.5f, W - 0.5f, -0.5f, H - 0.5f);
    cpack(0xff000001u);
    square(10, 10, 12, 12, 0);
    CHECK(stored(11, 11) == 0xff000001u, "greset: replaced: %08x",
          stored(11, 11));
    winclose(gid);
}

static void drawmode_changes(void)
{
    long gid = rgb_window();
    cpack(PX_RED);
    square(0, 0, 3, 3, 0);
    /* drawmode(PUPDRAW): the pop-up planes, colour indices; PUP_WHITE
     * shows white and the normal planes are untouched. */
    drawmode(PUPDRAW);
    color(PUP_WHITE);
    square(5, 5, 8, 8, 0);
    drawmode(NORMALDRAW);
    CHECK(stored(6, 6) == PX_BLACK, "normal planes untouched: %08x", stored(6, 6));
    CHECK(fx_rgba(6, 6) == 0xffffffffu, "pop-up white shown: %08x",
          fx_rgba(6, 6));
    cpack(PX_GREEN);
    square(10, 10, 12, 12, 0);
    CHECK(stored(11, 11) == PX_GREEN, "normal planes again: %08x",
          stored(11, 11));
    winclose(gid);
}

static void gconfig_rgb_to_colour_map(void)
{
    long gid = rgb_window();
    cpack(PX_RED);
    square(0, 0, 3, 3, 0);
    CHECK(stored(1, 1) == PX_RED, "RGB: %08x", stored(1, 1));
    cmode();
    gconfig();
    color(5);
    square(5, 5, 8, 8, 0);
    CHECK(stored(6, 6) == 5, "colour map: index 5 stored: %08x",
          stored(6, 6));
    RGBmode();
    gconfig();
    cpack(PX_GREEN);
    square(10, 10, 12, 12, 0);
    CHECK(stored(11, 11) == PX_GREEN, "RGB again: %08x", stored(11, 11));
    winclose(gid);
}

static void multimap_in_another_window(void)
{
    long a, b;
    prefsize(W, H);
    a = winopen("onemap");              /* colour map, onemap: 12 planes */
    color(0xfff);
    square(0, 0, 3, 3, 0);
    CHECK(stored(1, 1) == 0xfff, "12 planes: %03x", stored(1, 1));
    prefsize(W, H);
    b = winopen("multimap");
    multimap();
    gconfig();
    /* multimap(3G): 16 maps of 256 entries, 8 planes: the first window's
     * next polygon keeps the low 8 bits of its index. */
    winset(a);
    square(5, 5, 8, 8, 0);
    CHECK(stored(6, 6) == 0xff, "8 planes after multimap: %03x",
          stored(6, 6));
    winset(b);
    onemap();
    gconfig();
    winset(a);
    square(10, 10, 12, 12, 0);
    CHECK(stored(11, 11) == 0xfff, "12 planes again: %03x", stored(11, 11));
    winclose(b);
    winclose(a);
}

/* clear(3G) uses "the current writemask and pattern" through the same
 * mode: a clear after each change takes the new one. */
static void clears_take_the_changes(void)
{
    long gid = rgb_window();
    cpack(0xffffffffu);
    clear();
    CHECK(stored(4, 4) == 0xffffffffu, "white: %08x", stored(4, 4));
    wmpack(0x0000ff00u);                /* green planes only */
    cpack(0);
    clear();
    CHECK(stored(4, 4) == 0xffff00ffu, "green cleared alone: %08x",
          stored(4, 4));
    wmpack(0xffffffffu);
    define_rows(2, 0);
    setpattern(2);
    clear();
    CHECK(stored(4, 4) == 0 && stored(4, 5) == 0xffff00ffu, "even rows "
          "cleared: %08x %08x", stored(4, 4), stored(4, 5));
    setpattern(0);
    clear();
    CHECK(stored(4, 5) == 0, "all rows: %08x", stored(4, 5));
    winclose(gid);
}

int main(void)
{
    TEST_RUN(shademodel_both_ways);
    TEST_RUN(zbuffer_on_and_off);
    TEST_RUN(zfunction_changes);
    TEST_RUN(zwritemask_changes);
    TEST_RUN(blendfunction_changes);
    TEST_RUN(write_masks_change);
    TEST_RUN(logicop_changes);
    TEST_RUN(afunction_changes);
    TEST_RUN(patterns_change);
    TEST_RUN(line_styles_change);
    TEST_RUN(attributes_and_greset);
    TEST_RUN(drawmode_changes);
    TEST_RUN(gconfig_rgb_to_colour_map);
    TEST_RUN(multimap_in_another_window);
    TEST_RUN(clears_take_the_changes);
    return test_finish();
}
