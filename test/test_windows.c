/* SPDX-License-Identifier: MIT */
/*
 * test_windows.c - GL2-style start-up and the window manager's calls,
 * in one process without an event script: ginit and gbegin open a
 * screen-sized window that draws, greset/gbegin and the colour map,
 * winmove, winposition, fullscrn, the size constraints, subwindows,
 * stacking, noport, titles, monitors; the cursor calls; the queue calls
 * that need no script (qgetfd, blkqread, tie, noise, getdev).
 */
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "context.h"             /* igl_context, struct igl_window */
#include "harness.h"
#include "input.h"               /* igl_cursor_draw */
#include "irisgl.h"
#include "menu.h"                /* igl_menu_find */
#include "window.h"              /* igl_window_find */

static char last_warning[512];
static int warnings;
static long warn_mark;

/* Warnings since the mark, repeats of a kind included. */
#define WARNED() (irisgl_warning_count() - warn_mark)

static void on_warning(const char *msg, void *user)
{
    (void)user;
    snprintf(last_warning, sizeof last_warning, "%s", msg);
    warnings++;
}

/* Closing the current window makes the last one opened current, so
 * this closes every window (winget is 0 with none open). */
static void close_all(void)
{
    for (long gid; (gid = winget()) != 0;)
        winclose(gid);
    qreset();
}

/* The RGB value of pixel (x, y) of the current window, read back the
 * way a program reads it. */
static unsigned long pixel(int x, int y)
{
    unsigned long p = 0;
    lrectread((Screencoord)x, (Screencoord)y, (Screencoord)x, (Screencoord)y,
              &p);
    return p & 0xffffff;
}

static void test_ginit_opens_the_screen_and_draws(void)
{
    long w, h, x, y;
    short r, g, b;
    ginit();
    CHECK(winget() != 0, "ginit opened no window");
    getsize(&w, &h);
    getorigin(&x, &y);
    CHECK(w == 1280 && h == 1024, "ginit window %ldx%ld, want 1280x1024", w,
          h);
    CHECK(x == 0 && y == 0, "ginit window at %ld,%ld", x, y);
    RGBmode();
    gconfig();
    RGBcolor(255, 0, 0);
    clear();
    cpack(0x00ff00);                    /* green, 0xBBGGRR */
    rectfi(100, 200, 109, 209);
    CHECK(pixel(0, 0) == 0x0000ff, "cleared pixel %06lx, want red",
          pixel(0, 0));
    CHECK(pixel(1279, 1023) == 0x0000ff, "far corner not red");
    CHECK(pixel(105, 205) == 0x00ff00, "rect pixel %06lx, want green",
          pixel(105, 205));
    CHECK(pixel(110, 205) == 0x0000ff, "pixel right of the rect drawn");
    /* greset(3G) reloads the default colour map; gbegin leaves it. */
    mapcolor(5, 1, 2, 3);
    gbegin();
    getmcolor(5, &r, &g, &b);
    CHECK(r == 1 && g == 2 && b == 3, "gbegin changed the colour map");
    ginit();
    getmcolor(5, &r, &g, &b);
    CHECK(r == 255 && g == 0 && b == 255, "ginit left map entry 5 at "
          "%d %d %d, want magenta", r, g, b);
    close_all();
}

static void test_winmove_winposition_fullscrn(void)
{
    long w, h, x, y;
    short dev, val;
    Screencoord l, r, bo, t;
    prefposition(10, 109, 20, 69);
    long gid = winopen("move");
    qreset();
    winmove(300, 400);
    getorigin(&x, &y);
    getsize(&w, &h);
    CHECK(x == 300 && y == 400 && w == 100 && h == 50,
          "after winmove: %ld,%ld %ldx%ld", x, y, w, h);
    winposition(500, 699, 600, 629);
    getorigin(&x, &y);
    getsize(&w, &h);
    CHECK(x == 500 && y == 600 && w == 200 && h == 30,
          "after winposition: %ld,%ld %ldx%ld", x, y, w, h);
    CHECK(qtest() == REDRAW, "a reshape queues REDRAW (got %ld)", qtest());
    dev = (short)qread(&val);
    CHECK(dev == REDRAW && val == gid, "REDRAW %d for window %d", dev, val);
    fullscrn();
    getsize(&w, &h);
    getviewport(&l, &r, &bo, &t);
    CHECK(w == 1280 && h == 1024, "fullscrn size %ldx%ld", w, h);
    CHECK(l == 0 && r == 1279 && bo == 0 && t == 1023,
          "fullscrn viewport %d %d %d %d", l, r, bo, t);
    endfullscrn();
    getsize(&w, &h);
    getorigin(&x, &y);
    CHECK(w == 200 && h == 30 && x == 500 && y == 600,
          "endfullscrn gives back %ld,%ld %ldx%ld", x, y, w, h);
    close_all();
}

static void size_of_next(long *w, long *h)
{
    winopen("constrained");
    getsize(w, h);
    close_all();
}

static void test_size_constraints(void)
{
    long w, h;
    maxsize(640, 480);
    size_of_next(&w, &h);
    CHECK(w == 640 && h == 480, "maxsize: %ldx%ld", w, h);
    maxsize(640, 480);
    keepaspect(1, 1);
    size_of_next(&w, &h);
    CHECK(w == 480 && h == 480, "maxsize+keepaspect(1,1): %ldx%ld", w, h);
    keepaspect(4, 1);
    size_of_next(&w, &h);
    CHECK(w == 1280 && h == 320, "keepaspect(4,1): %ldx%ld", w, h);
    /* stepunit with fudge: sizes are fudge + n * step */
    stepunit(100, 300);
    fudge(10, 20);
    size_of_next(&w, &h);
    CHECK(w == 1210 && h == 920, "stepunit(100,300)+fudge(10,20): %ldx%ld",
          w, h);
    maxsize(50, 50);
    minsize(200, 100);
    size_of_next(&w, &h);
    CHECK(w == 200 && h == 100, "minsize over maxsize: %ldx%ld", w, h);
    /* prefsize fixes the size; the constraints are for free sizes */
    maxsize(50, 50);
    prefsize(300, 200);
    size_of_next(&w, &h);
    CHECK(w == 300 && h == 200, "prefsize with maxsize: %ldx%ld", w, h);
    /* constraints are used up by the window they were given for */
    size_of_next(&w, &h);
    CHECK(w == 1280 && h == 1024, "constraints outlived their winopen");
    /* winconstraints applies new ones to the current window */
    prefsize(100, 100);
    winopen("reshape");
    keepaspect(2, 1);
    maxsize(400, 400);
    winconstraints();
    getsize(&w, &h);
    CHECK(w == 100 && h == 50, "winconstraints: %ldx%ld", w, h);
    close_all();
}

static void test_subwindows_and_stacking(void)
{
    long w, h, x, y;
    prefposition(100, 499, 200, 399);
    long parent = winopen("parent");
    prefposition(10, 59, 20, 39);
    long sub = swinopen(parent);
    CHECK(sub > 0 && sub != parent, "swinopen returned %ld", sub);
    getsize(&w, &h);
    getorigin(&x, &y);
    CHECK(w == 50 && h == 20 && x == 110 && y == 220,
          "subwindow %ld,%ld %ldx%ld", x, y, w, h);
    long full = swinopen(parent);
    getsize(&w, &h);
    CHECK(w == 400 && h == 200, "subwindow without a size is its parent's: "
          "%ldx%ld", w, h);
    CHECK(swinopen(9999) == -1, "swinopen of no parent");
    long other = winopen("other");
    winset(parent);
    winpush();
    winset(other);
    winpop();
    /* windepth(3G): 1 is the frontmost of the four windows; the pushed
     * one is behind all three others, the popped one in front of them. */
    CHECK(windepth(parent) == 4, "pushed window at depth %ld",
          windepth(parent));
    CHECK(windepth(other) == 1, "popped window at depth %ld",
          windepth(other));
    /* Between them, in the order they opened: the later one in front. */
    CHECK(windepth(full) == 2 && windepth(sub) == 3,
          "subwindows at depths %ld and %ld", windepth(sub), windepth(full));
    /* (300, 300) lies in the parent, its full-size subwindow and the
     * screen-sized other window: the popped one is on top there. */
    CHECK(gl_winat(300, 300) == other, "gl_winat over the popped window: "
          "%ld", gl_winat(300, 300));
    winset(other);
    winpush();
    CHECK(gl_winat(300, 300) == full && gl_winat(115, 225) == full &&
          gl_winat(50, 50) == other && gl_winat(-1, 50) == 0,
          "gl_winat with the big window pushed: %ld, %ld, %ld, %ld",
          gl_winat(300, 300), gl_winat(115, 225), gl_winat(50, 50),
          gl_winat(-1, 50));
    winclose(parent);
    warn_mark = irisgl_warning_count();
    winset(sub);
    winset(full);
    CHECK(WARNED() == 2, "subwindows outlived their parent");
    CHECK(winget() == other, "current window %ld after closing", winget());
    close_all();
}

/* The window manager's record of window gid (window.h's door): headless
 * no call reads titles back, so the test looks there. */
static const struct igl_window *managed(long gid)
{
    return igl_window_find(igl_context(), gid, NULL);
}

static void test_titles_monitor_noport(void)
{
    char dir[] = "/tmp/irisgl-noport.XXXXXX", path[64];
    const struct igl_window *w;
    long gid = winopen("first");
    wintitle("second");
    icontitle("icon");
    w = managed(gid);
    CHECK(w && strcmp(w->title, "second") == 0, "wintitle: %s",
          w ? w->title : "(no window)");
    CHECK(w && w->icon_title && strcmp(w->icon_title, "icon") == 0,
          "icontitle");
    iconsize(85, 67);
    w = managed(winopen("icon sized"));
    CHECK(w && w->icon_w == 85 && w->icon_h == 67, "iconsize");
    CHECK(getwscrn() == 0, "getwscrn");
    CHECK(getmonitor() == HZ60, "getmonitor default %ld", getmonitor());
    setmonitor(NTSC);
    CHECK(getmonitor() == NTSC && getothermonitor() == HZ60,
          "setmonitor(NTSC): %ld other %ld", getmonitor(),
          getothermonitor());
    warn_mark = irisgl_warning_count();
    setmonitor(77);
    CHECK(WARNED() == 1 && getmonitor() == NTSC, "bad monitor accepted");
    setmonitor(HZ60);
    close_all();
    /* noport: the program's window is never written */
    CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    snprintf(path, sizeof path, "%s/f.png", dir);
    irisgl_set_output(path);
    noport();
    winopen("noport");
    clear();
    rectfi(0, 0, 0, 0);
    gflush();
    CHECK(access(path, F_OK) != 0, "a noport window was written");
    close_all();
    irisgl_set_output(NULL);
    rmdir(dir);
}

static void test_cursor(void)
{
    short index;
    Colorindex color, wtm;
    Boolean on;
    Cursor arrow = { 0xffff };
    unsigned short big[64] = { 1, 2, 3 };
    getcursor(&index, &color, &wtm, &on);
    CHECK(index == 0 && color == 1 && on, "default cursor %d colour %d on %ld",
          index, color, (long)on);
    defcursor(3, arrow);
    curorigin(3, 8, 8);
    setcursor(3, 5, 7);
    cursoff();
    getcursor(&index, &color, &wtm, &on);
    CHECK(index == 3 && color == 5 && wtm == 7 && !on,
          "after setcursor: %d %d %d %ld", index, color, wtm, (long)on);
    curson();
    getcursor(NULL, NULL, NULL, &on);
    CHECK(on, "curson");
    curstype(C32X1);
    defcursor(4, big);
    {
        /* Drawn with its origin (the lower-left corner, curorigin(3G))
         * at (0, 0), a 32x32 one-plane glyph is two shorts a row, bottom
         * row first, the high bit leftmost (defcursor(3G)): shorts 1, 2
         * light (15, 0) and (30, 0); short 3 lights (14, 1), (15, 1).
         * Read as a 16x16 glyph it would light other pixels. */
        uint32_t px[32 * 32] = { 0 };
        long lit = 0;
        RGBcursor(4, 255, 255, 255, 0xff, 0xff, 0xff);
        igl_cursor_draw(igl_context(), px, 32, 32, 0, 0);
        for (int i = 0; i < 32 * 32; i++)
            lit += px[i] != 0;
        CHECK(lit == 4 && px[15] && px[30] && px[32 + 14] && px[32 + 15],
              "32x32 glyph: %ld pixels lit", lit);
        setcursor(3, 5, 7);         /* as it was */
    }
    curstype(C16X1);
    warn_mark = irisgl_warning_count();
    defcursor(0, arrow);                /* the arrow cannot be redefined */
    setcursor(9, 1, 1);                 /* never defined */
    curorigin(9, 0, 0);
    curstype(99);
    attachcursor(LEFTMOUSE, MOUSEY);
    CHECK(WARNED() == 5, "%ld warnings for 5 bad cursor calls", WARNED());
    getcursor(&index, NULL, NULL, NULL);
    CHECK(index == 3, "a bad setcursor changed the cursor");
    attachcursor(DIAL0, DIAL1);
    setvaluator(DIAL0, 12, 0, 100);
    CHECK(getvaluator(CURSORX) == 12, "the cursor follows DIAL0: %ld",
          getvaluator(CURSORX));
    attachcursor(MOUSEX, MOUSEY);
}

static void test_valuators_and_buttons(void)
{
    Device devs[3] = { MOUSEX, MOUSEY, LEFTMOUSE };
    short vals[3] = { -1, -1, -1 };
    CHECK(getvaluator(MOUSEX) == 640 && getvaluator(MOUSEY) == 512,
          "the pointer starts mid-screen");
    setvaluator(DIAL2, 50, 0, 10);
    CHECK(getvaluator(DIAL2) == 10, "setvaluator clamps init: %ld",
          getvaluator(DIAL2));
    setvaluator(DIAL2, 5, 0, 10);
    CHECK(getvaluator(DIAL2) == 5, "setvaluator: %ld", getvaluator(DIAL2));
    getdev(3, devs, vals);
    CHECK(vals[0] == 640 && vals[1] == 512 && vals[2] == 0,
          "getdev: %d %d %d", vals[0], vals[1], vals[2]);
    CHECK(getbutton(LEFTMOUSE) == 0, "a button nobody pressed");
    warn_mark = irisgl_warning_count();
    getvaluator(LEFTMOUSE);
    getbutton(MOUSEX);
    tie(MOUSEX, MOUSEY, 0);
    noise(LEFTMOUSE, 3);
    setvaluator(DIAL0, 0, 10, 5);
    CHECK(WARNED() == 5, "%ld warnings for 5 bad device calls", WARNED());
}

static void test_queue_fd_and_blkqread(void)
{
    short data[6] = { 0 };
    struct pollfd p;
    long fd;
    qreset();
    fd = qgetfd();
    CHECK(fd >= 0, "qgetfd: %ld", fd);
    p.fd = (int)fd;
    p.events = POLLIN;
    CHECK(poll(&p, 1, 0) == 0, "qgetfd readable with an empty queue");
    qenter(KEYBD, 'a');
    qenter(KEYBD, 'b');
    qenter(REDRAW, 3);
    CHECK(poll(&p, 1, 0) == 1 && (p.revents & POLLIN),
          "qgetfd not readable with events waiting");
    CHECK(blkqread(data, 5) == 2, "blkqread takes n/2 entries");
    CHECK(data[0] == KEYBD && data[1] == 'a' && data[2] == KEYBD &&
          data[3] == 'b', "blkqread data %d %d %d %d", data[0], data[1],
          data[2], data[3]);
    CHECK(poll(&p, 1, 0) == 1, "one event still waits");
    CHECK(blkqread(data, 6) == 1 && data[0] == REDRAW && data[1] == 3,
          "blkqread of the rest");
    CHECK(poll(&p, 1, 0) == 0, "qgetfd readable after the queue emptied");
}

static int menu_fn_calls;
static int times_ten(long v)
{
    menu_fn_calls++;
    return (int)(v * 10);
}

static void test_menus_without_script(void)
{
    struct igl_context *c = igl_context();
    long m, n;
    const struct igl_pup *q;
    struct igl_pup *p;
    warn_mark = irisgl_warning_count();
    m = defpup("title %t %F|one|two %x7|three %l|four %q|five %x|six %n",
               times_ten);
    p = igl_menu_find(c, m);
    CHECK(WARNED() == 2, "%ld warnings for two bad items (%s)", WARNED(),
          last_warning);
    CHECK(strstr(last_warning, "five") != NULL, "warning names the item: %s",
          last_warning);
    CHECK(p->nitems == 4, "%ld items, want 4 (two skipped)", p->nitems);
    CHECK(p->title && strcmp(p->title, "title") == 0, "title '%s'",
          p->title ? p->title : "(none)");
    CHECK(p->menu_fn == times_ten, "%%F function");
    CHECK(strcmp(p->items[1].label, "two") == 0 && p->items[1].value == 7,
          "item two: '%s' %ld", p->items[1].label, p->items[1].value);
    CHECK(p->items[2].line_after && p->items[2].value == 3, "item three");
    CHECK(p->items[3].bypass_menu_fn && strcmp(p->items[3].label, "six") == 0,
          "item six %%n");
    /* headless without a script nobody chooses */
    CHECK(dopup(m) == -1 && menu_fn_calls == 0, "dopup without a script");
    n = newpup();
    addtopup(n, "a|b %x20");
    addtopup(n, "c");
    q = igl_menu_find(c, n);
    CHECK(n != m && q && q->nitems == 3 && q->items[2].value == 3,
          "addtopup appends");
    warn_mark = irisgl_warning_count();
    setpup(n, 4, PUP_GREY);
    setpup(77, 1, PUP_GREY);
    addtopup(77, "x");
    CHECK(dopup(77) == -1, "dopup of no menu");
    CHECK(WARNED() == 4, "%ld warnings for 4 bad menu calls", WARNED());
    freepup(m);
    CHECK(newpup() == m, "a freed menu's id is given again");
}

static void test_hardware_calls_accepted(void)
{
    char text[8] = "abc";
    warn_mark = irisgl_warning_count();
    ringbell();
    setbell(1);
    lampon(0xf);
    lampoff(0xf);
    clkon();
    clkoff();
    dbtext(text);
    setdblights(0xff);
    blankscreen(FALSE);
    blanktime(1000);
    gsync();
    swapinterval(2);
    foreground();
    CHECK(WARNED() == 0, "hardware calls warned: %s", last_warning);
}

int main(void)
{
    irisgl_set_warning_handler(on_warning, NULL);
    TEST_RUN(test_ginit_opens_the_screen_and_draws);
    TEST_RUN(test_winmove_winposition_fullscrn);
    TEST_RUN(test_size_constraints);
    TEST_RUN(test_subwindows_and_stacking);
    TEST_RUN(test_titles_monitor_noport);
    TEST_RUN(test_cursor);
    TEST_RUN(test_valuators_and_buttons);
    TEST_RUN(test_queue_fd_and_blkqread);
    TEST_RUN(test_menus_without_script);
    TEST_RUN(test_hardware_calls_accepted);
    return test_finish();
}
