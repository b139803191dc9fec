/* SPDX-License-Identifier: MIT */
/*
 * test_masks.c - write masks and logic operations (writemask(3G),
 * RGBwritemask(3G), wmpack, logicop(3G)) in colour-map and RGB windows,
 * acting bit by bit on the stored value, and their bad input.
 *
 * The truth table is built here from logicop(3G)'s rule for the opcode
 * values: LO_SRC is 0011 and LO_DST 0101, so opcode bit 2*(1-s) + (1-d)
 * is the result for source bit s and destination bit d.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <stdint.h>

static long cmap_window(int w, int h)
{
    prefsize(w, h);
    return winopen("masks");
}

static uint32_t stored(int x, int y)
{
    int w, h;
    fx_size(&w, &h);
    return fx_draw_pixels()[(size_t)y * w + x];
}

/* The result of opcode op on every bit of s and d, from the table. */
static uint32_t truth(int op, uint32_t s, uint32_t d)
{
    uint32_t out = 0;
    for (int b = 0; b < 32; b++) {
        int sb = (s >> b) & 1, db = (d >> b) & 1;
        out |= (uint32_t)((op >> (2 * (1 - sb) + (1 - db))) & 1) << b;
    }
    return out;
}

static void writemask_bit_by_bit(void)
{
    long gid = cmap_window(16, 16);
    CHECK(getwritemask() == 0xfff, "all 12 planes writable: %lx",
          getwritemask());
    for (int b = 0; b < 12; b++) {
        writemask(0xfff);
        color(0);
        clear();
        writemask((Colorindex)(1 << b));
        CHECK(getwritemask() == (1L << b), "getwritemask %lx",
              getwritemask());
        color(0xfff);
        rectfi(1, 1, 4, 4);
        CHECK(stored(2, 2) == (1u << b), "bit %d alone is written: %03x", b,
              stored(2, 2));
        CHECK(stored(8, 8) == 0, "outside the rect untouched");
        writemask(0xfff);
        color(0xfff);
        clear();
        writemask((Colorindex)(1 << b));
        color(0);
        pnt2i(3, 3);
        CHECK(stored(3, 3) == (0xfffu & ~(1u << b)), "bit %d alone is "
              "cleared: %03x", b, stored(3, 3));
    }
    /* A mixed mask: protected bits keep the old index. */
    writemask(0xfff);
    color(0xaaa);
    clear();
    writemask(0x0f0);
    color(0xfff);
    rectfi(0, 0, 3, 3);
    CHECK(stored(1, 1) == 0xafa, "mask 0x0f0 over 0xaaa: %03x", stored(1, 1));
    /* clear honours the mask; czclear does not (czclear(3G)). */
    color(0x000);
    clear();
    CHECK(stored(9, 9) == 0xa0a, "clear through the mask: %03x",
          stored(9, 9));
    czclear(0x123, getgdesc(GD_ZMAX));
    CHECK(stored(9, 9) == 0x123, "czclear ignores the mask: %03x",
          stored(9, 9));
    /* gconfig resets the write mask (gconfig(3G)). */
    gconfig();
    CHECK(getwritemask() == 0xfff, "gconfig resets it: %lx", getwritemask());
    winclose(gid);
}

static void rgb_write_masks(void)
{
    long gid = fx_window(8, 8, 0);
    short r, g, b;
    cpack(0x11223344);
    clear();
    wmpack(0x00ff00ff);
    cpack(0xffffffff);
    rectfi(0, 0, 3, 3);
    CHECK(stored(1, 1) == 0x11ff33ffu, "wmpack 0x00ff00ff: %08x",
          stored(1, 1));
    gRGBmask(&r, &g, &b);
    CHECK(r == 0xff && g == 0 && b == 0xff, "gRGBmask %x %x %x", r, g, b);
    wmpack(0xffffffff);
    cpack(0x11223344);
    clear();
    RGBwritemask(0xf0, 0x00, 0x0f);
    cpack(0xffffffff);
    pnt2i(5, 5);
    /* alpha keeps its mask (all ones from wmpack) */
    CHECK(stored(5, 5) == 0xff2f33f4u, "RGBwritemask(f0, 0, 0f): %08x",
          stored(5, 5));
    gRGBmask(&r, &g, &b);
    CHECK(r == 0xf0 && g == 0 && b == 0x0f, "gRGBmask %x %x %x", r, g, b);
    winclose(gid);
}

static void logic_ops_colour_map(void)
{
    long gid = cmap_window(20, 4);
    const uint32_t s = 0x3c6, d = 0x5a3;
    for (int op = 0; op < 16; op++) {
        logicop(LO_SRC);
        color((Colorindex)d);
        clear();
        logicop(op);
        color((Colorindex)s);
        pnt2i(op, 1);
        CHECK(stored(op, 1) == (truth(op, s, d) & 0xfff), "op %d: %03x, "
              "want %03x", op, stored(op, 1), truth(op, s, d) & 0xfff);
    }
    /* Spot checks against logicop(3G)'s table as written. */
    CHECK(truth(LO_XOR, s, d) == (s ^ d) && truth(LO_NAND, s, d) == ~(s & d)
              && truth(LO_ANDR, s, d) == (s & ~d) &&
              truth(LO_ORI, s, d) == (~s | d),
          "the table matches the man page's operations");
    /* Logic op and write mask together: only masked bits change. */
    logicop(LO_SRC);
    color((Colorindex)d);
    clear();
    writemask(0x00f);
    logicop(LO_XOR);
    color(0xfff);
    pnt2i(2, 2);
    CHECK(stored(2, 2) == ((d & 0xff0) | ((d ^ 0xfff) & 0x00f)),
          "XOR through mask 0x00f: %03x", stored(2, 2));
    logicop(LO_SRC);
    writemask(0xfff);
    winclose(gid);
}

static void logic_ops_rgb(void)
{
    long gid = fx_window(20, 4, 0);
    const uint32_t s = 0xc3a55a3cu, d = 0x96e1f00fu;
    for (int op = 0; op < 16; op++) {
        logicop(LO_SRC);
        cpack(d);
        clear();
        logicop(op);
        cpack(s);
        rectfi(op, 0, op, 3);
        CHECK(stored(op, 2) == truth(op, s, d), "op %d: %08x, want %08x", op,
              stored(op, 2), truth(op, s, d));
    }
    logicop(LO_SRC);
    winclose(gid);
}

static void logicop_and_blending_exclude(void)
{
    long gid = fx_window(8, 8, 0);
    cpack(0x80808080u);
    clear();
    blendfunction(BF_ONE, BF_ONE);
    logicop(LO_XOR);                /* forces BF_ONE, BF_ZERO */
    cpack(0x0f0f0f0fu);
    pnt2i(1, 1);
    CHECK(stored(1, 1) == 0x8f8f8f8fu, "XOR, not added: %08x", stored(1, 1));
    blendfunction(BF_ONE, BF_ONE);  /* back to LO_SRC, blending */
    cpack(0x01010101u);
    pnt2i(1, 1);
    CHECK(stored(1, 1) == 0x90909090u, "added after blendfunction: %08x",
          stored(1, 1));
    blendfunction(BF_ONE, BF_ZERO);
    winclose(gid);
}

static void bad_masks_warn_once(void)
{
    long gid = cmap_window(4, 4), rgb;
    fx_warn_begin();
    writemask(0x1fff);              /* 13 bits: wider than 12 planes */
    wmpack(0xff);                   /* packed RGB in colour-map mode */
    RGBwritemask(1, 2, 3);
    logicop(0x13);                  /* only the low 4 bits count */
    CHECK(getwritemask() == 0xfff, "extra bits dropped: %lx", getwritemask());
    logicop(LO_SRC);
    rgb = fx_window(4, 4, 0);
    writemask(0xf);                 /* index mask in RGB mode */
    RGBwritemask(0x1ff, 0, 0);      /* 9 bits */
    fx_warn_end();
    CHECK(fx_warn_find("irisgl: writemask:") == 2, "writemask warns twice (too "
          "wide; RGB mode):\n%s", fx_warn_text());
    CHECK(fx_warn_find("wmpack") == 1, "wmpack warns once");
    CHECK(fx_warn_find("irisgl: RGBwritemask:") == 2, "RGBwritemask warns in "
          "colour-map mode and for 9 bits:\n%s", fx_warn_text());
    CHECK(fx_warn_find("logicop") == 1, "logicop warns once");
    winclose(rgb);
    winclose(gid);
}

int main(void)
{
    TEST_RUN(writemask_bit_by_bit);
    TEST_RUN(rgb_write_masks);
    TEST_RUN(logic_ops_colour_map);
    TEST_RUN(logic_ops_rgb);
    TEST_RUN(logicop_and_blending_exclude);
    TEST_RUN(bad_masks_warn_once);
    return test_finish();
}
