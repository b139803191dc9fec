/* SPDX-License-Identifier: MIT */
/*
 * test_sinks.c - where primitives go and the door to the framebuffer:
 * the sink chosen when gselect begins and ends, the user clip planes'
 * projection inverse kept only while the projection stays, and pixel
 * reads, pixel writes and text in order with primitives the raster
 * threads draw.  Expectations come from the manual pages and from the
 * window mapping worked out by hand in each case.
 */
#include <stdlib.h>
#include <string.h>

#include "glfix.h"
#include "harness.h"

#define PX_BLACK 0xff000000u
#define PX_RED 0xff0000ffu
#define PX_WHITE 0xffffffffu

/* clipplane(3G): a plane is kept in eye space, and clipping uses it
 * through the projection in effect at drawing time.  With ortho2(-0.5,
 * 63.5, ...) eye x = 32 falls on pixel 32's centre; after ortho2(15.5,
 * 79.5, ...) it falls on pixel 16's, so a rectangle covering the window
 * loses pixels 0..15 only.  A projection inverse kept from before the
 * change would still cut at 32. */
static void clip_planes_follow_a_new_projection(void)
{
    const float x_at_32[4] = { 1, 0, 0, -32 };
    fx_open(64, 64, 0);
    mmode(MVIEWING);
    ortho2(-0.5f, 63.5f, -0.5f, 63.5f);
    cpack(PX_WHITE);
    clipplane(0, CP_DEFINE, x_at_32);
    clipplane(0, CP_ON, NULL);
    rectfi(0, 0, 63, 63);
    CHECK(fx_pixel(31, 8) == PX_BLACK && fx_pixel(32, 8) == PX_WHITE,
          "first projection: x = 31 %#x, x = 32 %#x", fx_pixel(31, 8),
          fx_pixel(32, 8));
    czclear(PX_BLACK, getgdesc(GD_ZMAX));
    ortho2(15.5f, 79.5f, -0.5f, 63.5f);
    rectfi(16, 0, 79, 63);
    CHECK(fx_pixel(15, 8) == PX_BLACK && fx_pixel(16, 8) == PX_WHITE,
          "second projection: x = 15 %#x, x = 16 %#x", fx_pixel(15, 8),
          fx_pixel(16, 8));
    CHECK(fx_count_not(PX_BLACK) == 48 * 64, "%ld pixels drawn, want 48 x 64",
          fx_count_not(PX_BLACK));
    /* back to the first: the cut returns to 32 */
    czclear(PX_BLACK, getgdesc(GD_ZMAX));
    ortho2(-0.5f, 63.5f, -0.5f, 63.5f);
    rectfi(0, 0, 63, 63);
    CHECK(fx_count_not(PX_BLACK) == 32 * 64, "%ld pixels drawn, want 32 x 64",
          fx_count_not(PX_BLACK));
    clipplane(0, CP_OFF, NULL);
}

/* gselect(3G): while selecting nothing is drawn (clears and pixel
 * writes included: the framebuffer is left alone) and a primitive in the
 * view volume is a hit; endselect returns the hit count and drawing goes
 * on as before. */
static void selecting_draws_nothing_until_it_ends(void)
{
    short buf[64];
    unsigned long row[8];
    long hits;
    fx_open(32, 32, 0);
    for (int i = 0; i < 8; i++)
        row[i] = PX_RED;
    gselect(buf, 64);
    initnames();
    loadname(7);
    cpack(PX_WHITE);
    rectfi(4, 4, 20, 20);
    polymode(PYM_LINE);
    rectfi(2, 2, 10, 10);
    polymode(PYM_FILL);
    pnt2i(25, 25);
    clear();
    lrectwrite(0, 0, 7, 0, row);
    hits = endselect(buf);
    CHECK(fx_count_not(PX_BLACK) == 0, "%ld pixels changed while selecting",
          fx_count_not(PX_BLACK));
    CHECK(hits == 1 && buf[0] == 1 && buf[1] == 7,
          "hits %ld, record %d %d: want 1 hit of name 7", hits, buf[0],
          buf[1]);
    rectfi(4, 4, 20, 20);
    CHECK(fx_count_not(PX_BLACK) == 17 * 17, "after endselect %ld pixels, "
          "want 17 x 17", fx_count_not(PX_BLACK));
    CHECK(fx_pixel(4, 4) == PX_WHITE && fx_pixel(3, 4) == PX_BLACK,
          "the rectangle's corner %#x, beside it %#x", fx_pixel(4, 4),
          fx_pixel(3, 4));
}

/* The raster threads may still be drawing what came before a pixel read,
 * a pixel write or a character; each of them sees or covers it as if it
 * had been drawn at once. */
static void reads_writes_and_text_keep_the_drawing_order(void)
{
    unsigned long got[64 * 64], stripe[64];
    long n, white = 0, red = 0;
    int saved = irisgl_get_threads();
    irisgl_set_threads(4);
    fx_open(64, 64, 0);
    for (int k = 0; k < 64; k++) {      /* enough work to go to threads */
        cpack(k & 1 ? PX_RED : PX_WHITE);
        rectfi(0, 0, 63, 63);
    }
    n = lrectread(0, 0, 63, 63, got);
    CHECK(n == 64 * 64, "lrectread read %ld pixels", n);
    for (long i = 0; i < n; i++)
        red += (got[i] & 0xffffffffUL) == PX_RED;
    CHECK(red == 64 * 64, "%ld of 4096 pixels red after 64 rectangles, "
          "the last red", red);
    for (int i = 0; i < 64; i++)
        stripe[i] = PX_WHITE;
    cpack(PX_BLACK);
    rectfi(0, 10, 63, 10);              /* row 10 black, then written */
    lrectwrite(0, 10, 63, 10, stripe);
    n = lrectread(0, 10, 63, 10, got);
    white = 0;
    for (long i = 0; i < n; i++)
        white += (got[i] & 0xffffffffUL) == PX_WHITE;
    CHECK(white == 64, "%ld of 64 pixels of the written row white", white);
    /* a character over a rectangle drawn just before it */
    cpack(PX_RED);
    rectfi(0, 0, 63, 63);
    cpack(PX_WHITE);
    cmov2i(20, 20);
    charstr("H");
    white = 64 * 64 - fx_count_not(PX_WHITE);
    CHECK(white > 0 && fx_count_not(PX_RED) == white,
          "%ld white pixels, %ld not red: the character must lie over the "
          "rectangle", white, fx_count_not(PX_RED));
    irisgl_set_threads(saved);
}

int main(void)
{
    TEST_RUN(clip_planes_follow_a_new_projection);
    TEST_RUN(selecting_draws_nothing_until_it_ends);
    TEST_RUN(reads_writes_and_text_keep_the_drawing_order);
    return test_finish();
}
