/* SPDX-License-Identifier: MIT */
/*
 * test_linestyle.c - line styles (deflinestyle(3G), setlinestyle, lsrepeat),
 * polygon patterns (defpattern(3G), setpattern, Pattern16/32/64),
 * linewidthf and the smoothing calls the IRIS-4D/70G lacks, recorded in
 * display lists, with their bad input.
 *
 * Expected pixels come from the pattern maths: pixel k of a segment is lit
 * when bit (k / repeat) % 16 of the style is set (least significant bit
 * first); pattern pixel (x, y) is bit 15 - x % 16 of short x % size / 16
 * of row y % size (rows bottom to top, most significant bit leftmost).
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <stdint.h>

static int style_on(unsigned style, int repeat, long k)
{
    return (style >> ((k / repeat) % 16)) & 1;
}

/* Clears to black and draws in white. */
static void blank(void)
{
    cpack(0);
    clear();
    cpack(0xffffffff);
}

static int lit(int x, int y)
{
    int w, h;
    fx_size(&w, &h);
    return fx_draw_pixels()[(size_t)y * w + x] != 0;
}

static void dashed_lines(void)
{
    long gid = fx_window(128, 128, 0);
    long count = 0, want = 0, bad = 0;
    deflinestyle(1, 0x00ff);
    setlinestyle(1);
    CHECK(getlstyle() == 1 && getlsrepeat() == 1, "style 1, repeat 1");
    blank();
    move2i(0, 2);
    draw2i(99, 2);
    for (int x = 0; x < 128; x++) {
        count += lit(x, 2);
        want += x <= 99 && style_on(0x00ff, 1, x);
        if (lit(x, 2) != (x <= 99 && style_on(0x00ff, 1, x)) && bad++ < 3)
            CHECK(0, "pixel %d of the dashed line", x);
    }
    CHECK(want == 52 && count == want, "0x00ff over 100 pixels lights 52: "
          "%ld", count);
    /* lsrepeat(3) on 0x5555: three on, three off, along a y-major line. */
    lsrepeat(3);
    CHECK(getlsrepeat() == 3, "getlsrepeat");
    deflinestyle(2, 0x5555);
    setlinestyle(2);
    bgnline();
    {
        float a[2] = { 10, 0 }, b[2] = { 10, 120 };
        v2f(a);
        v2f(b);
    }
    endline();
    count = want = bad = 0;
    for (int y = 0; y <= 120; y++) {
        count += lit(10, y);
        want += style_on(0x5555, 3, y);
        if (lit(10, y) != style_on(0x5555, 3, y) && bad++ < 3)
            CHECK(0, "pixel %d of the repeated style", y);
    }
    CHECK(count == want && want == 61, "0x5555 x3 over 121 pixels lights "
          "20 * 3 + 1: %ld", count);
    /* The style counts from the segment's own start, off the window. */
    blank();
    lsrepeat(1);
    setlinestyle(1);
    move2i(-10, 50);
    draw2i(60, 50);
    bad = 0;
    for (int x = 0; x <= 60; x++)
        if (lit(x, 50) != style_on(0x00ff, 1, x + 10) && bad++ < 3)
            CHECK(0, "clipped line pixel %d", x);
    CHECK(bad == 0, "clipped line keeps its phase");
    setlinestyle(0);
    winclose(gid);
}

static void two_segments(void)
{
    blank();
    move2i(0, 4);
    draw2i(9, 4);
    draw2i(30, 4);
}

static void continuity_and_backup(void)
{
    long gid = fx_window(64, 16, 0);
    long bad = 0;
    deflinestyle(5, 0x0707);        /* 3 on, 5 off, twice */
    setlinestyle(5);
    CHECK(getresetls() && !getlsbackup(), "resetls TRUE, lsbackup FALSE by "
          "default");
    /* resetls(FALSE): the second segment continues the first's pattern.
     * Segment 1 walks pixels 0..9 (style 0..9), segment 2 from 9 to 30
     * carries on at style pixel 10. */
    resetls(FALSE);
    CHECK(!getresetls(), "getresetls");
    two_segments();
    for (int x = 10; x <= 30; x++)
        if (lit(x, 4) != style_on(0x0707, 1, 10 + (x - 9)) && bad++ < 3)
            CHECK(0, "continued pixel %d", x);
    CHECK(bad == 0, "the style continues across segments");
    resetls(TRUE);
    /* Reset per segment: the second segment starts at style pixel 0. */
    two_segments();
    bad = 0;
    for (int x = 10; x <= 30; x++)
        if (lit(x, 4) != style_on(0x0707, 1, x - 9) && bad++ < 3)
            CHECK(0, "reset pixel %d", x);
    CHECK(bad == 0, "the style restarts at each segment");
    /* lsbackup(TRUE): the last two pixels of a line are drawn. A line of
     * 13 pixels ends at style pixels 11 and 12, both off in 0x0707. */
    lsbackup(TRUE);
    CHECK(getlsbackup(), "getlsbackup");
    blank();
    move2i(0, 8);
    draw2i(12, 8);
    CHECK(!style_on(0x0707, 1, 11) && !style_on(0x0707, 1, 12) &&
              lit(11, 8) && lit(12, 8) && !lit(7, 8) && lit(10, 8),
          "the last two pixels drawn, the others as the style says");
    lsbackup(FALSE);
    setlinestyle(0);
    winclose(gid);
}

static void point_sizes(void)
{
    long gid = fx_window(16, 16, 0);
    long n = 0;
    blank();
    pntsize(3);
    pnt2i(5, 5);
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            n += lit(x, y);
    CHECK(n == 9 && lit(4, 4) && lit(6, 6), "a 3 x 3 point around (5,5): "
          "%ld pixels", n);
    pntsizef(1.2f);
    blank();
    pnt2i(9, 9);
    CHECK(lit(9, 9) && !lit(10, 9), "pntsizef(1.2) is one pixel");
    fx_warn_begin();
    pntsize(0);
    pntsizef(-3.0f);
    fx_warn_end();
    CHECK(fx_warn_find("pntsize:") == 1 &&
              fx_warn_find("pntsizef") == 1,
          "bad sizes warn:\n%s", fx_warn_text());
    winclose(gid);
}

/* Pattern bit at (x, y) for a size-wide pattern of shorts. */
static int pattern_bit(const unsigned short *rows, int size, int x, int y)
{
    int words = size / 16;
    unsigned short r = rows[(y % size) * words + (x % size) / 16];
    return (r >> (15 - (x % size) % 16)) & 1;
}

static void check_pattern(short n, short size, const unsigned short *rows)
{
    long bad = 0;
    cpack(0);
    clear();
    defpattern(n, size, rows);
    setpattern(n);
    CHECK(getpattern() == n, "getpattern %ld", getpattern());
    cpack(0xff00ff00u);
    rectfi(0, 0, 139, 139);
    for (int y = 0; y < 140; y++)
        for (int x = 0; x < 140; x++)
            if (lit(x, y) != pattern_bit(rows, size, x, y) && bad++ < 3)
                CHECK(0, "pattern %d pixel (%d,%d): %d", size, x, y,
                      lit(x, y));
    CHECK(bad == 0, "%ld pixels differ from the %d-pattern", bad, size);
    setpattern(0);
}

static void stippled_rects(void)
{
    long gid = fx_window(140, 140, 0);
    Pattern16 p16;
    Pattern32 p32;
    Pattern64 p64;
    /* Rows that tell bottom from top and left from right. */
    for (int y = 0; y < 16; y++)
        p16[y] = (unsigned short)((0x8000u >> y) | 0x0003u);
    for (int i = 0; i < PATTERN_32_SIZE; i++)
        p32[i] = (unsigned short)(i % 2 ? 0x000f : (0xf000u >> (i / 2 % 13)));
    for (int i = 0; i < PATTERN_64_SIZE; i++)
        p64[i] = (unsigned short)(i * 2654435761u >> 7);
    check_pattern(1, PATTERN_16, p16);
    check_pattern(2, PATTERN_32, p32);
    check_pattern(3, PATTERN_64, p64);
    /* clear(3G) uses "the current writemask and pattern". */
    cpack(0);
    clear();
    setpattern(1);
    cpack(0xffffffff);
    clear();
    setpattern(0);
    {
        long bad = 0;
        for (int y = 0; y < 140; y++)
            for (int x = 0; x < 140; x++)
                if (lit(x, y) != pattern_bit(p16, 16, x, y) && bad++ < 3)
                    CHECK(0, "cleared pixel (%d,%d)", x, y);
        CHECK(bad == 0, "clear through the pattern");
    }
    /* Lines are not stippled by the pattern. */
    setpattern(1);
    blank();
    move2i(0, 5);
    draw2i(30, 5);
    for (int x = 0; x <= 30; x++)
        CHECK(lit(x, 5), "line pixel %d under a pattern", x);
    setpattern(0);
    winclose(gid);
}

static void widths_and_smoothing(void)
{
    long gid = fx_window(16, 16, 0);
    linewidthf(3.4f);
    CHECK(getlwidth() == 3, "linewidthf(3.4) draws 3 wide: %ld",
          getlwidth());
    blank();
    move2i(2, 8);
    draw2i(12, 8);
    CHECK(lit(5, 7) && lit(5, 8) && lit(5, 9) && !lit(5, 10) && !lit(5, 6),
          "three rows");
    linewidth(1);
    fx_warn_begin();
    linesmooth(SML_ON);
    pntsmooth(SMP_ON);
    polysmooth(PYSM_ON);
    linesmooth(SML_ON);
    fx_warn_end();
    CHECK(fx_warn_find("linesmooth") == 1 &&
              fx_warn_find("pntsmooth") == 1 &&
              fx_warn_find("polysmooth") == 1,
          "one warning each:\n%s", fx_warn_text());
    CHECK(getgdesc(GD_LINESMOOTH_RGB) == 0 && getgdesc(GD_LINESMOOTH_CMODE) == 0
              && getgdesc(GD_PNTSMOOTH_RGB) == 0 &&
              getgdesc(GD_POLYSMOOTH) == 0,
          "getgdesc reports no smoothing on the 70G");
    CHECK(getgdesc(GD_LOGICOP) == 1 && getgdesc(GD_PATSIZE_64) == 1,
          "logic ops and 64x64 patterns");
    winclose(gid);
}

static void linestyles_recorded_in_objects(void)
{
    long gid = fx_window(16, 16, 0);
    deflinestyle(4, 0x0f0f);
    makeobj(10);
    setlinestyle(4);
    lsrepeat(2);
    logicop(LO_XOR);
    closeobj();
    CHECK(getlstyle() == 0 && getlsrepeat() == 1, "not executed while "
          "recording");
    callobj(10);
    CHECK(getlstyle() == 4 && getlsrepeat() == 2, "executed by callobj: %ld "
          "%ld", getlstyle(), getlsrepeat());
    cpack(0x0000ff00u);
    clear();
    cpack(0x00ff0000u);
    pnt2i(1, 1);                    /* XOR from the object */
    CHECK(fx_draw_pixels()[16 + 1] == 0x00ffff00u, "logicop replayed: %08x",
          fx_draw_pixels()[16 + 1]);
    logicop(LO_SRC);
    setlinestyle(0);
    lsrepeat(1);
    delobj(10);
    winclose(gid);
}

static void bad_styles_warn_once(void)
{
    long gid = fx_window(8, 8, 0);
    unsigned short rows[16] = { 0 };
    fx_warn_begin();
    deflinestyle(0, 0x1234);        /* style 0 is fixed */
    setlinestyle(99);               /* never defined */
    lsrepeat(0);
    lsrepeat(300);
    defpattern(0, 16, rows);
    defpattern(5, 20, rows);        /* not 16, 32, 64 */
    setpattern(77);
    linewidthf(0.2f);
    fx_warn_end();
    CHECK(fx_warn_find("deflinestyle") == 1, "deflinestyle:\n%s",
          fx_warn_text());
    CHECK(fx_warn_find("setlinestyle") == 1, "setlinestyle");
    CHECK(fx_warn_find("lsrepeat") == 1, "lsrepeat: one kind");
    CHECK(fx_warn_find("defpattern") == 2, "defpattern: index and size");
    CHECK(fx_warn_find("setpattern") == 1, "setpattern");
    CHECK(fx_warn_find("linewidthf") == 1, "linewidthf");
    CHECK(getlstyle() == 0 && getlsrepeat() == 1 && getpattern() == 0 &&
              getlwidth() == 1,
          "state unchanged");
    winclose(gid);
}

int main(void)
{
    TEST_RUN(dashed_lines);
    TEST_RUN(continuity_and_backup);
    TEST_RUN(point_sizes);
    TEST_RUN(stippled_rects);
    TEST_RUN(widths_and_smoothing);
    TEST_RUN(linestyles_recorded_in_objects);
    TEST_RUN(bad_styles_warn_once);
    return test_finish();
}
