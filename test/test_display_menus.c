/* SPDX-License-Identifier: MIT */
/*
 * test_display_menus.c - the live window (IRISGL_DISPLAY=window).
 *
 * Without a desktop the program warns once and runs headless, its frames
 * still written.  Under a real X server - Xvfb, started here and stopped
 * after - a program's window appears where prefposition put it, showing
 * exactly the pixels of the frame the library wrote (a screenshot taken
 * with xwd is compared with the PNG), and input injected with xdotool
 * comes back from qread and getvaluator in IRIS screen coordinates.
 * dopup draws its menu at the pointer and returns what is picked with
 * the mouse (plain items, submenus rolled into, greyed items, titles),
 * and the cursor glyph is drawn at the pointer in its colour, neither of
 * them in what lrectread reads.
 * When Xvfb, xdotool or xwd is missing, or the library was built without
 * SDL2, the Xvfb case prints "ok - ... # SKIP reason".
 *
 * This program: dopup's menus and the cursor glyph under Xvfb.
 */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "glfix.h"
#include "harness.h"
#include "irisgl.h"
#include "display_help.h"

/* The menu window: 400x300 at screen (100, 200), its centre (200, 150)
 * at screen (300, 350), desktop (300, 673). */
enum { MX = 100, MY = 200, MW = 400, MH = 300 };
#define MENU_BACKGROUND 0xff804020u

/* Shows a menu at each right press and says what dopup returned and
 * what lrectread reads where the menu was. */
static int child_menu(void)
{
    long sub, menu;
    short val;
    prefposition(MX, MX + MW - 1, MY, MY + MH - 1);
    winopen("menu");
    RGBmode();
    gconfig();
    qdevice(RIGHTMOUSE);
    qdevice(KEYBD);
    cpack(MENU_BACKGROUND);
    clear();
    gflush();
    sub = defpup("sub %t|one %x11|two %x12");
    menu = defpup("Tools %t|alpha|beta %m|gamma|delta", sub);
    setpup(menu, 4, PUP_GREY);
    printf("ready\n");
    fflush(stdout);
    for (;;) {
        long dev = qread(&val);
        if (dev == RIGHTMOUSE && val == 1) {
            long v = dopup(menu);
            unsigned long px[4] = { 0 };
            lrectread(MW / 2 - 10, MH / 2 - 20, MW / 2 - 9, MH / 2 - 19, px);
            printf("pick %ld %08lx %08lx\n", v, px[0] & 0xffffffffUL,
                   px[3] & 0xffffffffUL);
            fflush(stdout);
        }
        if (dev == KEYBD && val == 'q')
            return 0;
    }
}

/* Cursor 1 of the cursor window: rows 0x0f0f and 0xffff by turns,
 * bottom row first, its origin in its middle. */
static unsigned short cursor_row(int j)
{
    return j % 2 ? 0xffff : 0x0f0f;
}

/* A cursor in the cursor map's colour 1 (mapcolor in CURSORDRAW); 'r'
 * makes it RGBcursor's colour, 'q' reads back under it and quits. */
static int child_cursor(void)
{
    unsigned short glyph[16];
    short val;
    for (int j = 0; j < 16; j++)
        glyph[j] = cursor_row(j);
    prefposition(WX, WX + WW - 1, WY, WY + WH - 1);
    winopen("cursor");
    RGBmode();
    gconfig();
    qdevice(KEYBD);
    cpack(0xff2040c0);
    clear();
    gflush();
    defcursor(1, glyph);
    curorigin(1, 8, 8);
    drawmode(CURSORDRAW);
    mapcolor(1, 10, 200, 30);
    drawmode(NORMALDRAW);
    setcursor(1, 1, 1);
    printf("ready\n");
    fflush(stdout);
    for (;;) {
        long dev = qread(&val);
        if (dev == KEYBD && val == 'r') {
            RGBcursor(1, 250, 20, 40, 255, 255, 255);
            printf("rgb\n");
            fflush(stdout);
        }
        if (dev == KEYBD && val == 'q') {
            unsigned long px = 0;
            lrectread((Screencoord)(getvaluator(MOUSEX) - WX),
                      (Screencoord)(getvaluator(MOUSEY) - WY),
                      (Screencoord)(getvaluator(MOUSEX) - WX),
                      (Screencoord)(getvaluator(MOUSEY) - WY), &px);
            printf("under %08lx\n", px & 0xffffffffUL);
            fflush(stdout);
            return 0;
        }
    }
}

/* The screen as 0xBBGGRR pixels, top row first (1280x1024), or NULL. */
static uint32_t *grab_screen(const char *dir)
{
    char cmd[1400], path[1200];
    int sw = 0, sh = 0;
    uint32_t *screen;
    snprintf(path, sizeof path, "%s/screen.xwd", dir);
    snprintf(cmd, sizeof cmd, "xwd -root -silent -display %s > %s", dp_dpy,
             path);
    if (dp_run(cmd) != 0)
        return NULL;
    screen = dp_read_xwd(path, &sw, &sh);
    if (screen && (sw != 1280 || sh != 1024)) {
        free(screen);
        return NULL;
    }
    return screen;
}

/* Waits (up to 10 s) until desktop pixel (x, y) is (or, with is 0, is
 * no longer) colour bgr; whether it came to be. */
static int wait_for_pixel(const char *dir, int x, int y, uint32_t bgr,
                          int is)
{
    for (int i = 0; i < 100; i++) {
        uint32_t *screen = grab_screen(dir);
        int now = screen && screen[(size_t)y * 1280 + (size_t)x] == bgr;
        free(screen);
        if (now == is)
            return 1;
        dp_wait_ms(100);
    }
    return 0;
}

/* Starts the child `mode` shown on the Xvfb display, its frames in dir,
 * and waits for its "ready"; its pid, or -1. */
static pid_t start_shown(const char *mode, const char *dir, FILE **from)
{
    char line[128] = "", out[1200];
    pid_t prog;
    snprintf(out, sizeof out, "%s/f.png", dir);
    prog = dp_spawn_shown(mode, dp_dpy, out, NULL, from);
    CHECK(prog > 0 && *from, "the program did not start");
    if (prog <= 0 || !*from)
        return -1;
    CHECK(dp_read_line(*from, line, sizeof line) && !strcmp(line, "ready\n"),
          "the program said '%s'", line);
    return prog;
}

/* The child ends (within 5 s) with status 0. */
static void ends_cleanly(pid_t prog, FILE *from)
{
    int status = dp_wait_end(prog, 5000);
    CHECK(status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0,
          "program status %#x", status);
    fclose(from);
}

/* 0xAABBGGRR as xwd's 0xBBGGRR. */
static uint32_t bgr_of(uint32_t abgr)
{
    return abgr & 0xffffff;
}

/* Opens the menu with the right button at the menu window's centre,
 * waits until it is drawn there (its first item's white row under the
 * title, where the window is MENU_BACKGROUND), makes `moves` with the
 * button held, releases it, and returns what dopup returned; *under
 * gets what the program read back where the menu was. */
static long menu_pick(FILE *from, const char *dir, const char *moves,
                 unsigned long *under)
{
    char cmd[512], line[128] = "";
    long v = -99;
    unsigned long a = 0, b = 0;
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool mousemove 300 673 "
             "mousedown 3", dp_dpy);
    CHECK(dp_run(cmd) == 0, "xdotool failed");
    CHECK(wait_for_pixel(dir, 290, 693, 0xffffff, 1),
          "no menu drawn at the pointer");
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool %s sleep 0.2 mouseup 3",
             dp_dpy, moves);
    CHECK(dp_run(cmd) == 0, "xdotool failed");
    CHECK(dp_read_line(from, line, sizeof line) &&
          sscanf(line, "pick %ld %lx %lx", &v, &a, &b) == 3,
          "after %s: '%s'", moves, line);
    *under = a == b ? a : 0;
    return v;
}

/* dopup in the live window: the user's pick, by the pop-up menu rules
 * of dopup(3G) and defpup(3G).  The menu "Tools %t|alpha|beta %m|gamma|
 * delta" (delta greyed) opens with the pointer on its title; rows are
 * 20 pixels (docs/design.md), so alpha is 20 below, beta 40 ... */
static void dopup_picks_with_the_mouse(void)
{
    const char *dir = test_case_dir("display", "menu");
    char cmd[256];
    FILE *from = NULL;
    unsigned long under = 0;
    pid_t prog = start_shown("menu", dir, &from);
    if (prog < 0)
        return;
    CHECK(wait_for_pixel(dir, 290, 693, bgr_of(MENU_BACKGROUND), 1),
          "the window was not shown");
    /* a plain item returns its position */
    CHECK(menu_pick(from, dir, "mousemove 300 693", &under) == 1,
          "alpha (item 1) not picked");
    CHECK(under == MENU_BACKGROUND, "the menu is in the framebuffer: "
          "lrectread gives %08lx", under);
    CHECK(wait_for_pixel(dir, 290, 693, bgr_of(MENU_BACKGROUND), 1),
          "the menu stayed on the screen after dopup");
    /* rolling off the right side of beta opens its submenu at the
     * pointer, on its first item; the item below is "two %x12" */
    CHECK(menu_pick(from, dir, "mousemove 300 713 sleep 0.1 mousemove 420 713 "
               "sleep 0.1 mousemove 420 733", &under) == 12,
          "two (submenu item 2, %%x12) not picked");
    /* back in the menu the submenu closes: gamma is picked */
    CHECK(menu_pick(from, dir, "mousemove 300 713 sleep 0.1 mousemove 420 713 "
               "sleep 0.1 mousemove 300 733", &under) == 3,
          "gamma (item 3) not picked after leaving the submenu");
    /* a greyed item, the title, and nothing at all choose nothing */
    CHECK(menu_pick(from, dir, "mousemove 300 753", &under) == -1,
          "the greyed delta was picked");
    CHECK(menu_pick(from, dir, "mousemove 300 693 sleep 0.1 mousemove 300 673",
               &under) == -1, "the title was picked");
    CHECK(menu_pick(from, dir, "mousemove 300 550", &under) == -1,
          "released outside the menu, something was picked");
    CHECK(under == MENU_BACKGROUND, "lrectread gives %08lx", under);
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool type q", dp_dpy);
    CHECK(dp_run(cmd) == 0, "xdotool failed");
    ends_cleanly(prog, from);
}

/* Pixels of the cursor glyph at window pixel (x, y) that are not what
 * they should be: colour bgr where the glyph has a bit (cursor_row), the
 * window's colour elsewhere. */
static long cursor_misses(const char *dir, int x, int y, uint32_t bgr)
{
    uint32_t *screen = grab_screen(dir);
    long misses = 0;
    if (!screen)
        return -1;
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++) {
            int wx = x - 8 + i, wy = y - 8 + j;
            int bit = (cursor_row(j) >> (15 - i)) & 1;
            uint32_t want = bit ? bgr : bgr_of(0xff2040c0);
            if (screen[(size_t)(1024 - WY - 1 - wy) * 1280 +
                       (size_t)(WX + wx)] != want)
                misses++;
        }
    free(screen);
    return misses;
}

/* cursor_misses once the screen has settled (up to 5 s for 0). */
static long cursor_settles(const char *dir, int x, int y, uint32_t bgr)
{
    long misses = -1;
    for (int i = 0; i < 50 && misses != 0; i++) {
        dp_wait_ms(100);
        misses = cursor_misses(dir, x, y, bgr);
    }
    return misses;
}

/* defcursor/curorigin/setcursor's glyph is drawn with its origin at the
 * pointer, in the cursor map's colour 1, then in RGBcursor's colour,
 * and follows the pointer; lrectread under it reads the program's own
 * pixel. */
static void cursor_drawn_at_the_pointer(void)
{
    const char *dir = test_case_dir("display", "cursor");
    char line[128] = "", cmd[256];
    FILE *from = NULL;
    unsigned long under = 0;
    long misses;
    pid_t prog = start_shown("cursor", dir, &from);
    if (prog < 0)
        return;
    /* window pixel (50, 60) is desktop (150, 1023 - 260) */
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool mousemove 150 763", dp_dpy);
    CHECK(dp_run(cmd) == 0, "xdotool failed");
    misses = cursor_settles(dir, 50, 60, 0x1ec80a);
    CHECK(misses == 0, "%ld of 256 cursor pixels wrong at the pointer in "
          "the cursor map's colour (10, 200, 30)", misses);
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool type r", dp_dpy);
    CHECK(dp_run(cmd) == 0, "xdotool failed");
    CHECK(dp_read_line(from, line, sizeof line) && !strcmp(line, "rgb\n"),
          "after r: '%s'", line);
    /* the new colour shows without a move (the IRIS redraws the cursor
     * at every retrace) */
    misses = cursor_settles(dir, 50, 60, 0x2814fa);
    CHECK(misses == 0, "%ld of 256 cursor pixels wrong in RGBcursor's "
          "colour (250, 20, 40) before any move", misses);
    /* window pixel (120, 90): desktop (220, 733) */
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool mousemove 220 733", dp_dpy);
    CHECK(dp_run(cmd) == 0, "xdotool failed");
    misses = cursor_settles(dir, 120, 90, 0x2814fa);
    CHECK(misses == 0, "%ld of 256 cursor pixels wrong where the pointer "
          "went", misses);
    /* where it was, the window's own colour is back */
    CHECK(cursor_misses(dir, 50, 60, bgr_of(0xff2040c0)) == 0,
          "the cursor stayed where the pointer was");
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool type q", dp_dpy);
    CHECK(dp_run(cmd) == 0, "xdotool failed");
    CHECK(dp_read_line(from, line, sizeof line) &&
          sscanf(line, "under %lx", &under) == 1 && under == 0xff2040c0,
          "lrectread under the cursor: '%s'", line);
    ends_cleanly(prog, from);
}
int main(int argc, char **argv)
{
    if (argc > 1)
        return strcmp(argv[1], "window") == 0 ? dp_child_window()
               : strcmp(argv[1], "menu") == 0 ? child_menu()
               : strcmp(argv[1], "cursor") == 0 ? child_cursor() : 125;
    if (dp_xvfb_begin("menus_and_cursor_under_xvfb")) {
        TEST_RUN(dopup_picks_with_the_mouse);
        TEST_RUN(cursor_drawn_at_the_pointer);
        dp_xvfb_end();
    }
    return test_finish();
}
