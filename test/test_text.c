/* SPDX-License-Identifier: MIT */
/*
 * test_text.c - raster text against the manual pages: cmov(3G) maps its
 * point through the matrices and the viewport, charstr(3G) draws the
 * current font's bitmaps in the current colour from the character
 * position and advances it, strwidth(3G) equals that advance and gives
 * undefined characters no width, font(3G) falls back to font 0,
 * defrasterfont(3G) fonts (bits left-justified, rows bottom to top) are
 * drawn bit for bit, and the default font is 9 wide and 16 high.
 *
 * Font 0's expected pixels come from lib/frame/font_fixed.c read as text by
 * this test (its own parser of the table), not from the library.
 */
#include "base.h"
#include "glfix.h"
#include "harness.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 160, H = 48 };
#define BG 0xff000000u
#define INK 0xff40c0ffu

/* ---- font 0 as written in lib/frame/font_fixed.c -------------------------- */

struct ref_char { int offset, w, h, xoff, yoff, width; };
static struct ref_char ref_chars[128];
static unsigned short *ref_raster;
static long ref_nraster;

static int load_reference(void)
{
    size_t len;
    char *text = test_slurp("lib/frame/font_fixed.c", &len), *p;
    size_t cap = 0;
    if (ref_nraster > 0) {
        free(text);
        return 1;
    }
    if (!text)
        return 0;
    p = strstr(text, "fixed_chars[128] = {");
    if (p)
        p = strchr(p, '{');
    for (int i = 0; p && i < 128; i++) {
        struct ref_char *r = &ref_chars[i];
        p = strchr(p + 1, '{');
        if (!p || sscanf(p, "{ %d, %d, %d, %d, %d, %d }", &r->offset, &r->w,
                         &r->h, &r->xoff, &r->yoff, &r->width) != 6)
            p = NULL;
    }
    if (p && (p = strstr(p, "fixed_raster[")) && (p = strchr(p, '{'))) {
        unsigned v;
        int used;
        p++;
        while (sscanf(p, " 0x%x ,%n", &v, &used) == 1) {
            unsigned short *grown = igl_grow(ref_raster, &cap,
                                             (size_t)ref_nraster + 1,
                                             sizeof *grown);
            if (!grown)
                break;
            ref_raster = grown;
            ref_raster[ref_nraster++] = (unsigned short)v;
            p += used;
        }
    }
    free(text);
    return p != NULL && ref_nraster > 0;
}

/* Bit (i, j) of a glyph: rows bottom to top, bits left-justified. */
static int ref_bit(const unsigned short *raster, int offset, int w, int i,
                   int j)
{
    int words = (w + 15) / 16;
    return (raster[offset + j * words + i / 16] >> (15 - i % 16)) & 1;
}

static long text_window(void)
{
    long gid = fx_open(W, H, 0);
    cpack(BG);
    clear();
    cpack(INK);
    return gid;
}

/* Counts pixels of the window that differ from the expected picture of
 * a string drawn at (x, y): ink where the glyph bits are set. */
static long mismatches(const char *s, int x, int y,
                       const struct ref_char *chars,
                       const unsigned short *raster, long *inked)
{
    static unsigned want[W * H];
    long bad = 0;
    for (int i = 0; i < W * H; i++)
        want[i] = BG;
    *inked = 0;
    for (; *s; s++) {
        const struct ref_char *r = &chars[(unsigned char)*s];
        for (int j = 0; j < r->h; j++)
            for (int i = 0; i < r->w; i++) {
                int px = x + r->xoff + i, py = y + r->yoff + j;
                if (ref_bit(raster, r->offset, r->w, i, j) && px >= 0 &&
                    py >= 0 && px < W && py < H) {
                    want[py * W + px] = INK;
                    ++*inked;
                }
            }
        x += r->width;
    }
    for (int yy = 0; yy < H; yy++)
        for (int xx = 0; xx < W; xx++)
            if (fx_pixel(xx, yy) != want[yy * W + xx]) {
                if (bad < 3)
                    test_note("pixel (%d, %d) is %08x, want %08x", xx, yy,
                              fx_pixel(xx, yy), want[yy * W + xx]);
                bad++;
            }
    return bad;
}

static void font0_every_printable_glyph_pixel_exact(void)
{
    char line[17];
    CHECK(load_reference(), "cannot read the table in lib/frame/font_fixed.c");
    if (!ref_nraster)
        return;
    for (int first = 32; first < 127; first += 16) {
        long gid = text_window(), inked, bad;
        int n = 0;
        for (int ch = first; ch < first + 16 && ch < 127; ch++)
            line[n++] = (char)ch;
        line[n] = 0;
        cmov2i(4, 20);
        charstr(line);
        bad = mismatches(line, 4, 20, ref_chars, ref_raster, &inked);
        CHECK(bad == 0, "characters %d..%d: %ld pixels differ", first,
              first + n - 1, bad);
        CHECK(first == 32 || inked > 0, "characters %d..: no ink at all", first);
        winclose(gid);
    }
    /* Every printable character has a glyph with ink (except space). */
    for (int ch = 33; ch < 127; ch++) {
        const struct ref_char *r = &ref_chars[ch];
        int ink = 0;
        for (int j = 0; j < r->h; j++)
            for (int i = 0; i < r->w; i++)
                ink |= ref_bit(ref_raster, r->offset, r->w, i, j);
        CHECK(ink, "character %d has an empty glyph", ch);
    }
}

static void default_font_metrics_follow_the_man_page(void)
{
    long gid = text_window();
    Screencoord x, y;
    /* defrasterfont(3G): "a fixed-pitch font with a height of 16 and
     * width of 9". */
    CHECK(getfont() == 0, "getfont() = %ld", getfont());
    CHECK(getheight() == 16, "getheight() = %ld", getheight());
    CHECK(strwidth("M") == 9, "strwidth(\"M\") = %ld", strwidth("M"));
    CHECK(strwidth("Hello, world") == 12 * 9, "strwidth = %ld",
          strwidth("Hello, world"));
    CHECK(getdescender() == 3, "getdescender() = %ld", getdescender());
    {
        char enc[24];
        getfontencoding(enc);
        CHECK(strcmp(enc, "ISO646.1991-IRV") == 0, "font 0 encoding \"%s\"",
              enc);
    }
    cmov2i(7, 11);
    getcpos(&x, &y);
    CHECK(x == 7 && y == 11, "getcpos after cmov2i(7, 11): %d %d", x, y);
    charstr("Hello, world");
    getcpos(&x, &y);
    CHECK(x == 7 + strwidth("Hello, world") && y == 11,
          "getcpos after charstr: %d %d, want %ld 11", x, y,
          7 + strwidth("Hello, world"));
    /* strwidth is the advance charstr makes, character by character. */
    for (int ch = 1; ch < 256; ch++) {
        char one[2] = { (char)ch, 0 };
        cmov2i(3, 20);
        charstr(one);
        getcpos(&x, &y);
        CHECK(x - 3 == strwidth(one) && y == 20,
              "character %d: advance %d, strwidth %ld", ch, x - 3,
              strwidth(one));
        CHECK(strwidth(one) == (ch >= 32 && ch < 127 ? 9 : 0),
              "character %d: strwidth %ld", ch, strwidth(one));
    }
    /* Control characters are not defined in font 0: no width, nothing
     * drawn, the position does not move. */
    CHECK(strwidth("\t\001") == 0, "strwidth of control characters = %ld",
          strwidth("\t\001"));
    cpack(BG);
    clear();
    cpack(INK);
    cmov2i(3, 20);
    charstr("\t\001\177\200\377");
    CHECK(fx_count_not(BG) == 0, "undefined characters drew %ld pixels",
          fx_count_not(BG));
    winclose(gid);
}

static void cmov_goes_through_the_matrices(void)
{
    long gid = text_window();
    Screencoord x, y;
    pushmatrix();
    translate(10, 5, 0);
    scale(2, 2, 1);
    cmov2(3, 4);
    getcpos(&x, &y);
    CHECK(x == 16 && y == 13, "cmov2(3, 4) after translate/scale: %d %d", x,
          y);
    popmatrix();
    cmovs(20, 21, 0);
    getcpos(&x, &y);
    CHECK(x == 20 && y == 21, "cmovs: %d %d", x, y);
    cmovi(22, 23, 0);
    getcpos(&x, &y);
    CHECK(x == 22 && y == 23, "cmovi: %d %d", x, y);
    cmov2s(24, 25);
    getcpos(&x, &y);
    CHECK(x == 24 && y == 25, "cmov2s: %d %d", x, y);
    cmov(26.2f, 27.4f, 0);
    getcpos(&x, &y);
    CHECK(x == 26 && y == 27, "cmov(26.2, 27.4): %d %d", x, y);
    winclose(gid);
}

static void text_is_clipped_to_viewport_and_scrmask(void)
{
    long gid = text_window(), inked;
    int l = 20, r = 40;
    viewport(l, r, 0, H - 1);
    /* The viewport mapping changed: the default matrix still maps user
     * x to the full window, so position in window pixels through
     * ortho2 over the new viewport. */
    ortho2(l - 0.5f, r + 0.5f, -0.5f, H - 0.5f);
    cpack(BG);
    clear();
    cpack(INK);
    cmov2i(25, 20);
    charstr("WWWW");
    {
        long outside = 0, inside = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                if (fx_pixel(x, y) == INK) {
                    if (x < l || x > r)
                        outside++;
                    else
                        inside++;
                }
            }
        CHECK(outside == 0, "%ld text pixels outside the viewport", outside);
        CHECK(inside > 0, "no text pixels inside the viewport");
    }
    /* cmov(3G): a point outside the viewport leaves the position
     * undefined; nothing is drawn from it. */
    cpack(BG);
    clear();
    cpack(INK);
    cmov2i(5, 20);
    charstr("WWWW");
    CHECK(fx_count_not(BG) == 0, "%ld pixels drawn from a position outside "
          "the viewport", fx_count_not(BG));
    /* scrmask clips too. */
    viewport(0, W - 1, 0, H - 1);
    ortho2(-0.5f, W - 0.5f, -0.5f, H - 0.5f);
    scrmask(0, W - 1, 0, 22);
    cmov2i(4, 20);
    charstr("HIJ");
    for (int y = 23; y < H; y++)
        for (int x = 0; x < W; x++)
            CHECK(fx_pixel(x, y) == BG, "pixel (%d, %d) above the screen mask "
                  "drawn", x, y);
    CHECK(fx_count_not(BG) > 0, "nothing drawn below the screen mask");
    (void)inked;
    winclose(gid);
}

/* A three-character font: 'a' 3x2, 'b' 20 wide (two words a row) with
 * negative offsets, 'c' undefined (all zero), and a space-like 'd' with
 * no bitmap but an advance. */
static const unsigned short user_raster[] = {
    /* a: rows bottom to top */
    0xa000, 0x4000,
    /* b: 20x3, two words per row */
    0xffff, 0xf000, 0x8000, 0x1000, 0xaaaa, 0xa000,
};

static void user_font_drawn_bit_for_bit(void)
{
    Fontchar chars[101];
    struct ref_char ref[128];
    long gid = text_window(), inked, bad;
    Screencoord x, y;
    memset(chars, 0, sizeof chars);
    memset(ref, 0, sizeof ref);
    chars['a'] = (Fontchar){ 0, 3, 2, 1, 0, 5 };
    chars['b'] = (Fontchar){ 2, 20, 3, -2, -1, 22 };
    chars['d'] = (Fontchar){ 0, 0, 0, 0, 0, 7 };
    defrasterfont(3, 12, 101, chars, 8, user_raster);
    font(3);
    CHECK(getfont() == 3, "getfont() = %ld", getfont());
    CHECK(getheight() == 12, "getheight() = %ld", getheight());
    CHECK(getdescender() == 1, "getdescender() = %ld", getdescender());
    {
        char enc[24] = "x";
        getfontencoding(enc);
        CHECK(enc[0] == 0, "user font encoding \"%s\"", enc);
    }
    CHECK(strwidth("abdcb") == 5 + 22 + 7 + 0 + 22, "strwidth = %ld",
          strwidth("abdcb"));
    ref['a'] = (struct ref_char){ 0, 3, 2, 1, 0, 5 };
    ref['b'] = (struct ref_char){ 2, 20, 3, -2, -1, 22 };
    ref['d'] = (struct ref_char){ 0, 0, 0, 0, 0, 7 };
    cmov2i(10, 10);
    charstr("abdcb");
    bad = mismatches("abdcb", 10, 10, ref, user_raster, &inked);
    CHECK(bad == 0, "%ld pixels differ from the user font's bits", bad);
    /* a: 2 + 1 bits; b: 20 + 2 + 10 bits, twice. */
    CHECK(inked == 3 + 2 * 32, "%ld bits set in the reference", inked);
    getcpos(&x, &y);
    CHECK(x == 10 + 56 && y == 10, "getcpos %d %d", x, y);
    /* Fonts belong to every window; deleting with nc = 0 falls back. */
    defrasterfont(3, 12, 0, chars, 0, user_raster);
    CHECK(strwidth("M") == 9, "after deleting font 3 strwidth(\"M\") = %ld",
          strwidth("M"));
    winclose(gid);
}

static void lfont_and_lcharstr(void)
{
    static const unsigned short raster[] = { 0xc000, 0xc000 };
    Lfontchar lc[2];
    unsigned short s16[] = { 300, 70000 % 65536, 300, 0 };
    unsigned long s32[] = { 70000, 300, 0 };
    unsigned char s2b[] = { 1, 44, 0, 0 };
    long gid = text_window();
    memset(lc, 0, sizeof lc);
    lc[0] = (Lfontchar){ 300, 0, 2, 2, 0, 0, 4, 0 };
    lc[1] = (Lfontchar){ 70000, 0, 2, 2, 0, 0, 3, 1 };
    deflfont(5, 2, lc, 2, raster);
    font(5);
    CHECK(lstrwidth(STR_16, s16) == 8, "lstrwidth(STR_16) = %ld",
          lstrwidth(STR_16, s16));
    CHECK(lstrwidth(STR_32, s32) == 7, "lstrwidth(STR_32) = %ld",
          lstrwidth(STR_32, s32));
    CHECK(lstrwidth(STR_2B, s2b) == 4, "lstrwidth(STR_2B) = %ld",
          lstrwidth(STR_2B, s2b));
    cmov2i(10, 10);
    lcharstr(STR_32, s32);
    CHECK(fx_pixel(10, 10) == INK && fx_pixel(11, 11) == INK, "70000 not drawn");
    /* 70000 moved x by 3 and y by 1: 300 is drawn at (13, 11). */
    CHECK(fx_pixel(13, 11) == INK && fx_pixel(14, 12) == INK &&
              fx_pixel(15, 13) == BG, "300 not drawn at (13, 11)");
    CHECK(fx_count_not(BG) == 8, "%ld pixels drawn", fx_count_not(BG));
    font(0);
    winclose(gid);
}

static void text_in_display_lists(void)
{
    long gid = text_window();
    Screencoord x, y;
    makeobj(7);
    cmov2i(3, 30);
    charstr("AB");
    closeobj();
    CHECK(fx_count_not(BG) == 0, "makeobj drew text");
    cmov2i(50, 5);
    callobj(7);
    getcpos(&x, &y);
    CHECK(x == 3 + 18 && y == 30, "after callobj getcpos %d %d", x, y);
    CHECK(fx_count_not(BG) > 0, "callobj drew nothing");
    delobj(7);
    winclose(gid);
}

static void bad_input_warns_and_is_harmless(void)
{
    Fontchar chars[2];
    static const unsigned short raster[2] = { 0xffff, 0xffff };
    long gid = text_window();
    fx_warn_begin();
    font(99);
    CHECK(getfont() == 0, "font(99): getfont() = %ld", getfont());
    CHECK(fx_warn_find("font: font 99 is not defined") == 1,
          "font(99) warning missing");
    font(-4);
    CHECK(getfont() == 0, "font(-4): getfont() = %ld", getfont());
    memset(chars, 0, sizeof chars);
    chars[1] = (Fontchar){ 1, 16, 4, 0, 0, 16 };      /* needs 4 words */
    defrasterfont(0, 10, 2, chars, 2, raster);
    CHECK(fx_warn_find("defrasterfont: font 0 cannot be redefined") == 1,
          "redefining font 0 did not warn");
    CHECK(strwidth("M") == 9, "font 0 changed");
    defrasterfont(4, 10, 2, chars, 2, raster);
    CHECK(fx_warn_find("defrasterfont: a character's bitmap runs past") == 1,
          "a bitmap past the raster did not warn");
    defrasterfont(-2, 10, 2, chars, 2, raster);
    CHECK(fx_warn_find("font number -2 is negative") == 1,
          "negative font number did not warn");
    defrasterfont(6, 10, -1, chars, 2, raster);
    CHECK(fx_warn_find("negative count") == 1, "negative count did not warn");
    font(4);
    CHECK(getfont() == 4, "font 4 (defined, glyph dropped): %ld", getfont());
    {
        char s[2] = { 1, 0 };
        CHECK(strwidth(s) == 0, "the dropped glyph has width %ld",
              strwidth(s));
        cmov2i(1, 1);
        charstr(s);
        CHECK(fx_count_not(BG) == 0, "the dropped glyph was drawn");
    }
    {
        Lfontchar lc = { 65, 0, -3, 2, 0, 0, 4, 0 };
        deflfont(8, 1, &lc, 2, raster);
        CHECK(fx_warn_find("deflfont: a character's bitmap runs past the "
                           "raster array or has a negative size") == 1,
              "a negative glyph width did not warn");
        font(8);
        CHECK(strwidth("A") == 0, "the negative-width glyph was kept");
    }
    font(0);
    charstr(NULL);
    CHECK(fx_warn_find("charstr: string is NULL") == 1, "charstr(NULL)");
    CHECK(strwidth(NULL) == 0, "strwidth(NULL)");
    lcharstr(77, "x");
    CHECK(fx_warn_find("lcharstr: unknown string type 77") == 1,
          "lcharstr bad type");
    /* Far away and non-finite positions draw nothing and do not crash. */
    cmov2(1e30f, 1e30f);
    charstr("xyz");
    cmov2(0.0f / 0.0f, 3);
    charstr("xyz");
    cmov2i(W - 3, 5);
    for (int i = 0; i < 1000; i++)
        charstr("WWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWW");
    CHECK(fx_count_not(BG) < 3 * 16, "%ld pixels drawn beyond the edge",
          fx_count_not(BG));
    fx_warn_end();
    winclose(gid);
}

/* charstr(3G): "drawn in the current raster font and color, using the
 * current writemask": in a colour-map window the pixels hold the index,
 * through the write mask. */
static void text_in_colour_map_window_through_writemask(void)
{
    Colorindex px[9 * 16];
    long gid, set = 0, bad = 0;
    prefsize(W, H);
    gid = winopen("text-cmap");
    cmode();
    gconfig();
    color(0x100);
    clear();
    color(0x0ff);
    writemask(0x00f);
    cmov2i(0, 3);                       /* descender rows at y = 0 */
    charstr("M");
    writemask(0xfff);
    rectread(0, 0, 8, 15, px);
    CHECK(load_reference(), "cannot read the table in lib/frame/font_fixed.c");
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 9; i++) {
            const struct ref_char *r = &ref_chars['M'];
            int gx = i - r->xoff, gy = j - 3 - r->yoff;
            int ink = gx >= 0 && gy >= 0 && gx < r->w && gy < r->h &&
                      ref_bit(ref_raster, r->offset, r->w, gx, gy);
            Colorindex want = ink ? 0x10f : 0x100;
            set += ink;
            if (px[j * 9 + i] != want && bad++ < 3)
                test_note("(%d, %d) = %#x, want %#x", i, j, px[j * 9 + i],
                          want);
        }
    CHECK(bad == 0, "%ld pixels differ", bad);
    CHECK(set > 10, "'M' has only %ld set pixels", set);
    winclose(gid);
}

/* Characters are drawn at the z of the character position and take the
 * z test like a point (docs/design.md, Text and fonts). */
static void text_is_depth_tested_at_the_position(void)
{
    long gid = text_window();
    zbuffer(TRUE);
    czclear(BG, getgdesc(GD_ZMIN));     /* everything is behind */
    cpack(INK);
    cmov2i(4, 20);
    charstr("HI");
    CHECK(fx_count_not(BG) == 0, "text drawn behind the z-buffer: %ld",
          fx_count_not(BG));
    czclear(BG, getgdesc(GD_ZMAX));
    cpack(INK);
    cmov2i(4, 20);
    charstr("HI");
    CHECK(fx_count_not(BG) > 0, "text not drawn in front");
    zbuffer(FALSE);
    winclose(gid);
}

int main(void)
{
    TEST_RUN(text_is_depth_tested_at_the_position);
    TEST_RUN(text_in_colour_map_window_through_writemask);
    TEST_RUN(font0_every_printable_glyph_pixel_exact);
    TEST_RUN(default_font_metrics_follow_the_man_page);
    TEST_RUN(cmov_goes_through_the_matrices);
    TEST_RUN(text_is_clipped_to_viewport_and_scrmask);
    TEST_RUN(user_font_drawn_bit_for_bit);
    TEST_RUN(lfont_and_lcharstr);
    TEST_RUN(text_in_display_lists);
    TEST_RUN(bad_input_warns_and_is_harmless);
    return test_finish();
}
