/* SPDX-License-Identifier: MIT */
/*
 * test_popup.c - what the live window draws over a frame, without a
 * desktop: a pop-up menu's layout and the item the pointer picks
 * (popup.c), and the cursor glyph with its colours (cursor.c), with
 * RGBcursor and gRGBcursor.  The expected geometry is worked out here
 * from the rules in docs/design.md (20-pixel rows, 16-pixel margins,
 * font 0's 9-pixel advance), not taken from the library.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"
#include "harness.h"
#include "irisgl.h"

enum { W = 400, H = 300, ROW = 20, ADVANCE = 9, MARGIN = 16 };

static struct igl_context *open_window(void)
{
    prefsize(W, H);
    winopen("popup");
    return igl_context();
}

/* "Tools %t|alpha|beta" at the pointer (200, 150): 3 rows of 20, the
 * widest label 5 characters; the pointer in the middle of the title. */
static void menu_opens_with_the_pointer_on_its_top_row(void)
{
    struct igl_context *c = open_window();
    long menu = defpup("Tools %t|alpha|beta");
    struct igl_popup p;
    long path[4];
    CHECK(igl_popup_open(c, &p, menu, 200, 150, W, H), "not opened");
    CHECK(p.nlevels == 1, "%ld levels", p.nlevels);
    if (p.nlevels != 1)
        return;
    const struct igl_popup_level *l = &p.levels[0];
    int w = 5 * ADVANCE + 2 * MARGIN;
    CHECK(l->w == w && l->h == 3 * ROW, "size %dx%d", l->w, l->h);
    /* the title row's middle, y + h - ROW/2, is the pointer */
    CHECK(l->x == 200 - w / 2 && l->y + l->h - ROW / 2 == 150,
          "at (%d, %d)", l->x, l->y);
    igl_popup_track(c, &p, 200, 150);
    CHECK(p.levels[0].item == 0 && igl_popup_path(c, &p, path) == 0,
          "the title is chosen");
    igl_popup_track(c, &p, 200, 130);
    CHECK(p.levels[0].item == 1 && igl_popup_path(c, &p, path) == 1 &&
          path[0] == 1, "alpha: item %ld", p.levels[0].item);
    igl_popup_track(c, &p, 200, 110);
    CHECK(p.levels[0].item == 2, "beta: item %ld", p.levels[0].item);
    igl_popup_track(c, &p, 200, 60);
    CHECK(p.levels[0].item == -1 && igl_popup_path(c, &p, path) == 0,
          "below the menu: item %ld", p.levels[0].item);
    igl_popup_free(&p);
    freepup(menu);
    winclose(winget());
}

/* Opened at the window's lower-right corner, the menu moves inside. */
static void menu_kept_inside_the_window(void)
{
    struct igl_context *c = open_window();
    long menu = defpup("Tools %t|alpha|beta");
    struct igl_popup p;
    CHECK(igl_popup_open(c, &p, menu, W - 5, 5, W, H), "not opened");
    CHECK(p.nlevels == 1 && p.levels[0].x == W - (5 * ADVANCE + 2 * MARGIN)
          && p.levels[0].y == 0, "at (%d, %d)", p.levels[0].x,
          p.levels[0].y);
    igl_popup_free(&p);
    freepup(menu);
    winclose(winget());
}

/* "m %t|a|b %m|c" at (200, 150): 4 rows, so rows a, b, c have their
 * middles at 130, 110, 90 and the left edge is 200 - 41/2. */
static void rolling_off_a_side_opens_the_submenu(void)
{
    struct igl_context *c = open_window();
    long sub = defpup("s %t|x %x7|y");
    long menu = defpup("m %t|a|b %m|c", sub);
    struct igl_popup p;
    long path[4] = { 0 };
    CHECK(igl_popup_open(c, &p, menu, 200, 150, W, H), "not opened");
    /* off the left side of a (no submenu): nothing opens, nothing chosen */
    igl_popup_track(c, &p, 200, 130);
    igl_popup_track(c, &p, 100, 130);
    CHECK(p.nlevels == 1 && igl_popup_path(c, &p, path) == 0,
          "a plain item rolled off: %ld levels", p.nlevels);
    /* over b, not rolled into: nothing chosen */
    igl_popup_track(c, &p, 200, 110);
    CHECK(igl_popup_path(c, &p, path) == 0, "b chosen without its submenu");
    /* off b's left side ("rolled off to either side", defpup(3G)): the
     * submenu opens with the pointer on its first item, x */
    igl_popup_track(c, &p, 100, 110);
    CHECK(p.nlevels == 2, "%ld levels after rolling off b", p.nlevels);
    CHECK(igl_popup_path(c, &p, path) == 2 && path[0] == 2 && path[1] == 1,
          "path %ld %ld", path[0], path[1]);
    /* back into the menu, on c: the submenu closes */
    igl_popup_track(c, &p, 200, 90);
    CHECK(p.nlevels == 1 && igl_popup_path(c, &p, path) == 1 && path[0] == 3,
          "after moving back: %ld levels, path %ld", p.nlevels, path[0]);
    /* a greyed item is not chosen, and its submenu does not open */
    setpup(menu, 2, PUP_GREY);
    igl_popup_track(c, &p, 200, 110);
    igl_popup_track(c, &p, 300, 110);
    CHECK(p.nlevels == 1 && igl_popup_path(c, &p, path) == 0,
          "a greyed submenu item opened or was chosen");
    setpup(menu, 1, PUP_GREY);
    igl_popup_track(c, &p, 200, 130);
    CHECK(igl_popup_path(c, &p, path) == 0, "a greyed item was chosen");
    igl_popup_free(&p);
    freepup(menu);
    freepup(sub);
    winclose(winget());
}

/* The menu is drawn inside its rectangle only, in the pop-up map's
 * colours: black border and title row, white items, PUP_COLOR (red)
 * under the pointer. */
static void menu_drawn_in_its_rectangle(void)
{
    struct igl_context *c = open_window();
    long menu = defpup("Tools %t|alpha|beta");
    struct igl_popup p;
    uint32_t *px = malloc((size_t)W * H * sizeof *px);
    long outside = 0;
    CHECK(px && igl_popup_open(c, &p, menu, 200, 150, W, H), "not opened");
    if (!px || p.nlevels != 1) {
        free(px);
        return;
    }
    for (size_t i = 0; i < (size_t)W * H; i++)
        px[i] = 0x12345678;
    igl_popup_track(c, &p, 200, 130);
    igl_popup_draw(c, &p, px, W, H);
    const struct igl_popup_level *l = &p.levels[0];
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            if ((x < l->x || x >= l->x + l->w || y < l->y ||
                 y >= l->y + l->h) && px[(size_t)y * W + x] != 0x12345678)
                outside++;
    CHECK(outside == 0, "%ld pixels drawn outside the menu", outside);
#define AT(x, y) px[(size_t)(y) * W + (size_t)(x)]
    CHECK(AT(l->x, l->y) == 0xff000000u, "border %08x", AT(l->x, l->y));
    /* the left margin of each row holds no text */
    CHECK(AT(l->x + 3, l->y + l->h - ROW / 2) == 0xff000000u,
          "title row %08x", AT(l->x + 3, l->y + l->h - ROW / 2));
    CHECK(AT(l->x + 3, l->y + l->h - ROW - ROW / 2) == 0xff0000ffu,
          "highlighted alpha %08x", AT(l->x + 3, l->y + l->h - 3 * ROW / 2));
    CHECK(AT(l->x + 3, l->y + ROW / 2) == 0xffffffffu, "beta %08x",
          AT(l->x + 3, l->y + ROW / 2));
#undef AT
    free(px);
    igl_popup_free(&p);
    freepup(menu);
    winclose(winget());
}

static uint32_t *canvas(int w, int h, uint32_t fill)
{
    uint32_t *px = malloc((size_t)w * (size_t)h * sizeof *px);
    for (size_t i = 0; px && i < (size_t)w * (size_t)h; i++)
        px[i] = fill;
    return px;
}

/* A C16X2 glyph: plane 1 rows 0xff00, plane 2 rows 0xf0f0, so columns
 * 0-3 are colour 3, 4-7 colour 1, 8-11 colour 2, 12-15 clear; drawn with
 * its origin (curorigin 0, 0: the lower left) at (10, 20). */
static void two_plane_cursor_in_the_cursor_map(void)
{
    struct igl_context *c = open_window();
    unsigned short bits[32];
    const uint32_t want[4] = { 0x11111111u, 0xff030201u, 0xff060504u,
                               0xff090807u };
    uint32_t *px = canvas(64, 64, 0x11111111u);
    long wrong = 0;
    for (int j = 0; j < 16; j++) {
        bits[j] = 0xff00;
        bits[16 + j] = 0xf0f0;
    }
    curstype(C16X2);
    defcursor(2, bits);
    curorigin(2, 0, 0);
    setcursor(2, 0, 0);
    drawmode(CURSORDRAW);
    mapcolor(1, 1, 2, 3);
    mapcolor(2, 4, 5, 6);
    mapcolor(3, 7, 8, 9);
    drawmode(NORMALDRAW);
    if (!px)
        return;
    igl_cursor_draw(c, px, 64, 64, 10, 20);
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            int i = x - 10, j = y - 20, index = 0;
            if (i >= 0 && i < 16 && j >= 0 && j < 16)
                index = (i < 8) | (i / 4 % 2 == 0) << 1;
            if (px[y * 64 + x] != want[index])
                wrong++;
        }
    CHECK(wrong == 0, "%ld pixels wrong", wrong);
    /* cursoff: nothing drawn; a cursor far off the picture: nothing */
    for (int i = 0; i < 64 * 64; i++)
        px[i] = 0x11111111u;
    cursoff();
    igl_cursor_draw(c, px, 64, 64, 10, 20);
    curson();
    igl_cursor_draw(c, px, 64, 64, 100000, -100000);
    igl_cursor_draw(c, px, 64, 64, -8, 70);
    wrong = 0;
    for (int i = 0; i < 64 * 64; i++)
        wrong += px[i] != 0x11111111u;
    CHECK(wrong == 0, "%ld pixels drawn by a hidden or far cursor", wrong);
    free(px);
    curstype(C16X1);
    winclose(winget());
}

/* Cursor 0 is the arrow with its origin at its tip (top-left), red (the
 * cursor map's colour 1 at start). */
static void arrow_at_start(void)
{
    struct igl_context *c = open_window();
    uint32_t *px = canvas(32, 32, 0);
    greset();
    if (!px)
        return;
    igl_cursor_draw(c, px, 32, 32, 5, 25);
    CHECK(px[25 * 32 + 5] == 0xff0000ffu, "tip %08x", px[25 * 32 + 5]);
    CHECK(px[25 * 32 + 6] == 0 && px[26 * 32 + 5] == 0,
          "drawn beside or above the tip");
    /* the arrow's left edge runs down from the tip */
    CHECK(px[18 * 32 + 5] == 0xff0000ffu, "left edge %08x", px[18 * 32 + 5]);
    free(px);
    winclose(winget());
}

/* RGBcursor: the glyph and colour 1 of one-plane glyphs and the cross-
 * hair; gRGBcursor reports them; setcursor returns to the cursor map. */
static void rgb_cursor_colour(void)
{
    struct igl_context *c = open_window();
    short index = -1, r = -1, g = -1, b = -1, rm = -1, gm = -1, bm = -1;
    Boolean on = 0;
    uint32_t *px = canvas(16, 16, 0);
    long lit = 0, warnings = irisgl_warning_count();
    curstype(CCROSS);
    defcursor(3, NULL);
    RGBcursor(3, 300, -5, 40, 0x1ff, 0x0f, 0xf0);
    gRGBcursor(&index, &r, &g, &b, &rm, &gm, &bm, &on);
    CHECK(index == 3 && r == 255 && g == 0 && b == 40,
          "glyph %d colour %d %d %d (components clamp to 0..255)", index, r,
          g, b);
    CHECK(rm == 0xff && gm == 0x0f && bm == 0xf0 && on == 1,
          "masks %x %x %x, on %d", rm, gm, bm, (int)on);
    if (!px)
        return;
    igl_cursor_draw(c, px, 16, 16, 4, 9);
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            uint32_t want = x == 4 || y == 9 ? 0xff2800ffu : 0;
            lit += px[y * 16 + x] != want;
        }
    CHECK(lit == 0, "%ld cross-hair pixels wrong", lit);
    RGBcursor(99, 1, 2, 3, 0, 0, 0);
    CHECK(irisgl_warning_count() == warnings + 1,
          "undefined glyph: no warning");
    setcursor(3, 0, 0);
    px[9 * 16 + 0] = 0;
    igl_cursor_draw(c, px, 16, 16, 4, 9);
    CHECK(px[9 * 16 + 0] == 0xff0000ffu, "after setcursor %08x",
          px[9 * 16 + 0]);
    free(px);
    curstype(C16X1);
    winclose(winget());
}

int main(void)
{
    TEST_RUN(menu_opens_with_the_pointer_on_its_top_row);
    TEST_RUN(menu_kept_inside_the_window);
    TEST_RUN(rolling_off_a_side_opens_the_submenu);
    TEST_RUN(menu_drawn_in_its_rectangle);
    TEST_RUN(two_plane_cursor_in_the_cursor_map);
    TEST_RUN(arrow_at_start);
    TEST_RUN(rgb_cursor_colour);
    return test_finish();
}
