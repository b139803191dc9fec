/* SPDX-License-Identifier: MIT */
/*
 * test_display.c - the live window (IRISGL_DISPLAY=window).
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

/* The window: 200x150 with its lower-left corner at screen (100, 200). */
enum { WX = 100, WY = 200, WW = 200, WH = 150 };

static void wait_ms(long ms);

static int child_window(void)
{
    short val;
    prefposition(WX, WX + WW - 1, WY, WY + WH - 1);
    winopen("live");
    RGBmode();
    doublebuffer();
    gconfig();
    qdevice(LEFTMOUSE);
    qdevice(KEYBD);
    cpack(0xff2040c0);
    clear();
    cpack(0xff10e020);
    rectfi(0, 0, WW / 2 - 1, WH - 1);
    cpack(0xffe01010);
    rectfi(20, 30, 59, 99);
    swapbuffers();
    printf("ready\n");
    fflush(stdout);
    for (;;) {
        long dev = qread(&val);
        if (dev == LEFTMOUSE && val == 1) {
            printf("press %ld %ld\n", getvaluator(MOUSEX),
                   getvaluator(MOUSEY));
            fflush(stdout);
        }
        if (dev == KEYBD && val == 'q') {
            printf("quit\n");
            return 0;
        }
    }
    return 0;
}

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

static void no_desktop_runs_headless(void)
{
    const char *dir = test_case_dir("display", "headless");
    char output[1100];
    const char *env[] = { "IRISGL_DISPLAY=window", "DISPLAY=",
                          "WAYLAND_DISPLAY=", "SDL_VIDEODRIVER=", output,
                          "IRISGL_EVENTS=", NULL };
    char *out = NULL;
    int rc;
    snprintf(output, sizeof output, "IRISGL_OUTPUT=%s/f.png", dir);
    /* with no script, the qread after "ready" ends the program */
    rc = test_run_self("window", "", env, &out);
    CHECK(rc == 0, "child exited %d: %s", rc, out ? out : "");
    CHECK(out && test_count_lines(out, "irisgl: IRISGL_DISPLAY: ") == 1 &&
          strstr(out, "running headless"), "one warning: %s",
          out ? out : "");
    CHECK(strcmp(test_listing(dir), "f.png") == 0, "frame not written: %s",
          test_listing(dir));
    free(out);
}

/* A value that is neither "window" nor "headless" is one warning naming
 * it; "headless" is silent.  Both run headless, the frame written. */
static void unknown_display_value_warns(void)
{
    const char *dir = test_case_dir("display", "unknown");
    char output[1100];
    const char *bad[] = { "IRISGL_DISPLAY=windwo", output, "IRISGL_EVENTS=",
                          NULL };
    const char *quiet[] = { "IRISGL_DISPLAY=headless", output,
                            "IRISGL_EVENTS=", NULL };
    char *out = NULL;
    snprintf(output, sizeof output, "IRISGL_OUTPUT=%s/f.png", dir);
    CHECK(test_run_self("window", "", bad, &out) == 0, "child: %s",
          out ? out : "");
    CHECK(out && test_count_lines(out, "irisgl: IRISGL_DISPLAY: 'windwo' is "
                                     "not 'window' or 'headless'") == 1,
          "one warning naming the value: %s", out ? out : "");
    free(out);
    out = NULL;
    CHECK(test_run_self("window", "", quiet, &out) == 0, "child: %s",
          out ? out : "");
    CHECK(out && !strstr(out, "IRISGL_DISPLAY"), "headless is silent: %s",
          out);
    CHECK(strcmp(test_listing(dir), "f.png") == 0, "frame not written: %s",
          test_listing(dir));
    free(out);
}

/* ---- Xvfb ----------------------------------------------------------- */

static int have(const char *prog)
{
    char cmd[256];
    snprintf(cmd, sizeof cmd, "command -v %s >/dev/null 2>&1", prog);
    return system(cmd) == 0;
}

static void wait_ms(long ms)
{
    struct timespec ts = { ms / 1000, (ms % 1000) * 1000000L };
    nanosleep(&ts, NULL);
}

/* Starts Xvfb on a free display; returns its pid and the display name. */
static pid_t start_xvfb(char *name, size_t size)
{
    int fd[2];
    char buf[32] = "";
    ssize_t n = 0;
    pid_t pid;
    if (pipe(fd) != 0)
        return -1;
    pid = fork();
    if (pid == 0) {
        char fdarg[16];
        int null = open("/dev/null", O_WRONLY);
        close(fd[0]);
        snprintf(fdarg, sizeof fdarg, "%d", fd[1]);
        dup2(null, 1);
        dup2(null, 2);
        execlp("Xvfb", "Xvfb", "-displayfd", fdarg, "-screen", "0",
               "1280x1024x24", "-nolisten", "tcp", (char *)NULL);
        _exit(127);
    }
    close(fd[1]);
    /* Xvfb writes the display number and a newline, perhaps in two
     * writes, once it accepts connections; closing the pipe before the
     * newline would kill it. */
    while (n < (ssize_t)sizeof buf - 1 && !memchr(buf, '\n', (size_t)n)) {
        ssize_t got = read(fd[0], buf + n, sizeof buf - 1 - (size_t)n);
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0)
            break;
        n += got;
    }
    close(fd[0]);
    if (n <= 0 || !memchr(buf, '\n', (size_t)n)) {
        kill(pid, SIGTERM);
        waitpid(pid, NULL, 0);
        return -1;
    }
    buf[n] = 0;
    buf[strcspn(buf, "\n")] = 0;
    snprintf(name, size, ":%s", buf);
    return pid;
}

static uint32_t be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 |
           p[3];
}

static int shift_of(uint32_t mask)
{
    int s = 0;
    while (mask && !(mask & 1)) {
        mask >>= 1;
        s++;
    }
    return s;
}

/* Reads an xwd dump of the screen (ZPixmap, 3 or 4 bytes a pixel) as
 * 0xBBGGRR pixels, top row first; NULL if it is not one. */
static uint32_t *read_xwd(const char *path, int *w, int *h)
{
    size_t len = 0;
    unsigned char *d = (unsigned char *)test_slurp(path, &len);
    uint32_t *px = NULL;
    if (d && len >= 100) {
        uint32_t hsize = be32(d), bpl = be32(d + 48), bpp = be32(d + 44);
        uint32_t rm = be32(d + 56), gm = be32(d + 60), bm = be32(d + 64);
        uint32_t ncolors = be32(d + 76), order = be32(d + 28);
        size_t off = hsize + (size_t)ncolors * 12;
        uint32_t bytes;                 /* per pixel, as stored */
        *w = (int)be32(d + 16);
        *h = (int)be32(d + 20);
        bytes = bpp / 8;
        if (be32(d + 8) == 2 && (bpp == 24 || bpp == 32) && *w > 0 &&
            *h > 0 && (size_t)bpl >= (size_t)*w * bytes &&
            off + (size_t)bpl * (size_t)*h <= len &&
            (px = malloc((size_t)*w * (size_t)*h * sizeof *px))) {
            for (int y = 0; y < *h; y++)
                for (int x = 0; x < *w; x++) {
                    const unsigned char *p = d + off + (size_t)y * bpl +
                                             (size_t)x * bytes;
                    uint32_t v = 0;
                    for (uint32_t k = 0; k < bytes; k++)
                        v |= (uint32_t)p[order ? k : bytes - 1 - k]
                             << (8 * (bytes - 1 - k));
                    uint32_t r = (v & rm) >> shift_of(rm);
                    uint32_t g = (v & gm) >> shift_of(gm);
                    uint32_t b = (v & bm) >> shift_of(bm);
                    px[(size_t)y * *w + x] = b << 16 | g << 8 | r;
                }
        }
    }
    free(d);
    return px;
}

static int run(const char *cmd)
{
    int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/* Reads one line from the child (up to 5 s). */
static int read_line(FILE *f, char *buf, int size)
{
    for (int i = 0; i < 500; i++) {
        if (fgets(buf, size, f))
            return 1;
        clearerr(f);
        wait_ms(10);
    }
    return 0;
}

static void compare_screen(const char *dir, const char *dpy)
{
    char cmd[1400], path[1200];
    int sw = 0, sh = 0, fw = 0, fh = 0;
    uint32_t *screen;
    unsigned *frame;
    long differ = 0;
    snprintf(path, sizeof path, "%s/screen.xwd", dir);
    snprintf(cmd, sizeof cmd, "xwd -root -silent -display %s > %s", dpy, path);
    CHECK(run(cmd) == 0, "xwd failed");
    screen = read_xwd(path, &sw, &sh);
    snprintf(path, sizeof path, "%s/f.png", dir);
    frame = test_read_png(path, &fw, &fh);
    CHECK(screen && sw == 1280 && sh == 1024, "screenshot %dx%d", sw, sh);
    CHECK(frame && fw == WW && fh == WH, "frame %dx%d", fw, fh);
    if (screen && frame && sw == 1280 && sh == 1024 && fw == WW && fh == WH)
        for (int y = 0; y < WH; y++)
            for (int x = 0; x < WW; x++) {
                /* frame row 0 is its bottom, screen row 0 the top */
                uint32_t s = screen[(size_t)(1024 - WY - 1 - y) * 1280 +
                                    (size_t)(WX + x)];
                if ((frame[(size_t)y * WW + x] & 0xffffff) != s)
                    differ++;
            }
    CHECK(differ == 0, "%ld of %d window pixels differ from the PNG",
          differ, WW * WH);
    free(screen);
    free(frame);
}
/* Draws 300 frames, 5 ms apart, in a shown window; says "ready" after
 * the first, so the desktop can be taken away while it runs. */
static int child_lost(void)
{
    prefsize(64, 48);
    winopen("lost");
    RGBmode();
    doublebuffer();
    gconfig();
    for (int k = 0; k < 300; k++) {
        cpack(k & 1 ? 0xff0000ffu : 0xff00ff00u);
        clear();
        swapbuffers();
        if (k == 0) {
            printf("ready\n");
            fflush(stdout);
        }
        wait_ms(5);
    }
    return 0;
}

/* Under AddressSanitizer: SDL's D-Bus library leaves an allocation at
 * exit (not libirisgl's), so the programs shown on the desktop run with
 * leak detection off, every other sanitizer check on. */
static void no_leak_check(void)
{
    const char *old = getenv("ASAN_OPTIONS");
    char opts[512];
    snprintf(opts, sizeof opts, "%s%sdetect_leaks=0", old ? old : "",
             old && *old ? ":" : "");
    setenv("ASAN_OPTIONS", opts, 1);
}

static char dpy[32];
static pid_t xvfb = -1;

/* Why the Xvfb case cannot run here, or NULL (Xvfb then runs). */
static const char *xvfb_skip_reason(void)
{
    static char why[64];
    const char *need[] = { "Xvfb", "xdotool", "xwd" };
    const char *env[] = { "IRISGL_DISPLAY=window", "DISPLAY=", NULL };
    char *probe = NULL;
    int no_sdl;
    for (int i = 0; i < 3; i++)
        if (!have(need[i])) {
            snprintf(why, sizeof why, "%s is not installed", need[i]);
            return why;
        }
    test_run_self("window", "", env, &probe);
    no_sdl = probe && strstr(probe, "built without SDL2");
    free(probe);
    if (no_sdl)
        return "libirisgl was built without SDL2";
    if ((xvfb = start_xvfb(dpy, sizeof dpy)) < 0)
        return "Xvfb did not start";
    return NULL;
}

/* Runs this program as the child `mode` on display `name`, shown live,
 * its frames going to `output` and (when err is not NULL) its stderr to
 * err; returns its pid and its stdout in *from. */
static pid_t spawn_shown(const char *mode, const char *name,
                         const char *output, const char *err, FILE **from)
{
    int fd[2];
    pid_t prog;
    if (pipe(fd) != 0)
        return -1;
    fflush(stdout);
    prog = fork();
    if (prog == 0) {
        setenv("DISPLAY", name, 1);
        setenv("IRISGL_DISPLAY", "window", 1);
        setenv("IRISGL_OUTPUT", output, 1);
        setenv("SDL_VIDEODRIVER", "x11", 1);
        no_leak_check();
        unsetenv("IRISGL_EVENTS");
        unsetenv("IRISGL_FRAMES");
        if (err && !freopen(err, "w", stderr))
            _exit(126);
        dup2(fd[1], 1);
        close(fd[0]);
        close(fd[1]);
        execl("/proc/self/exe", "child", mode, (char *)NULL);
        _exit(127);
    }
    close(fd[1]);
    fcntl(fd[0], F_SETFL, O_NONBLOCK);
    *from = fdopen(fd[0], "r");
    return prog;
}

/* Waits up to ms for prog to end (killing it after); its status, or -1. */
static int wait_end(pid_t prog, long ms)
{
    int status = 0;
    for (long i = 0; i < ms / 10 && waitpid(prog, &status, WNOHANG) == 0; i++)
        wait_ms(10);
    if (waitpid(prog, &status, WNOHANG) == 0) {
        kill(prog, SIGKILL);
        waitpid(prog, &status, 0);
        return -1;
    }
    return status;
}

/* Starts the child `mode` shown on the Xvfb display, its frames going
 * to dir/f.png, and reads its "ready"; returns its stdout and its pid in
 * *prog, or NULL when it did not start. */
static FILE *spawn_ready(const char *mode, const char *dir, pid_t *prog)
{
    char line[128] = "", out[1200];
    FILE *from = NULL;
    snprintf(out, sizeof out, "%s/f.png", dir);
    *prog = spawn_shown(mode, dpy, out, NULL, &from);
    CHECK(*prog > 0 && from, "the program did not start");
    if (*prog <= 0 || !from)
        return NULL;
    CHECK(read_line(from, line, sizeof line) && !strcmp(line, "ready\n"),
          "the program said '%s'", line);
    return from;
}

static void live_window_under_xvfb(void)
{
    const char *dir = test_case_dir("display", "xvfb");
    char line[128] = "", cmd[256];
    FILE *from;
    pid_t prog;
    int status;
    if (!(from = spawn_ready("window", dir, &prog)))
        return;
    wait_ms(300);                       /* the window is mapped and drawn */
    compare_screen(dir, dpy);
    /* screen (150, 273) in IRIS coordinates is desktop (150, 750) */
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool mousemove 150 750 click 1 "
             "type q", dpy);
    CHECK(run(cmd) == 0, "xdotool failed");
    line[0] = 0;
    CHECK(read_line(from, line, sizeof line) &&
          !strcmp(line, "press 150 273\n"), "after the click: '%s'", line);
    line[0] = 0;
    CHECK(read_line(from, line, sizeof line) && !strcmp(line, "quit\n"),
          "after typing q: '%s'", line);
    status = wait_end(prog, 3000);
    CHECK(status >= 0, "the program did not end");
    CHECK(status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0,
          "program status %#x", status);
    fclose(from);
}

/* The screen as 0xBBGGRR pixels, top row first (1280x1024), or NULL. */
static uint32_t *grab_screen(const char *dir)
{
    char cmd[1400], path[1200];
    int sw = 0, sh = 0;
    uint32_t *screen;
    snprintf(path, sizeof path, "%s/screen.xwd", dir);
    snprintf(cmd, sizeof cmd, "xwd -root -silent -display %s > %s", dpy, path);
    if (run(cmd) != 0)
        return NULL;
    screen = read_xwd(path, &sw, &sh);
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
        wait_ms(100);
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
    prog = spawn_shown(mode, dpy, out, NULL, from);
    CHECK(prog > 0 && *from, "the program did not start");
    if (prog <= 0 || !*from)
        return -1;
    CHECK(read_line(*from, line, sizeof line) && !strcmp(line, "ready\n"),
          "the program said '%s'", line);
    return prog;
}

/* The child ends (within 5 s) with status 0. */
static void ends_cleanly(pid_t prog, FILE *from)
{
    int status = wait_end(prog, 5000);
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
             "mousedown 3", dpy);
    CHECK(run(cmd) == 0, "xdotool failed");
    CHECK(wait_for_pixel(dir, 290, 693, 0xffffff, 1),
          "no menu drawn at the pointer");
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool %s sleep 0.2 mouseup 3",
             dpy, moves);
    CHECK(run(cmd) == 0, "xdotool failed");
    CHECK(read_line(from, line, sizeof line) &&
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
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool type q", dpy);
    CHECK(run(cmd) == 0, "xdotool failed");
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
        wait_ms(100);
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
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool mousemove 150 763", dpy);
    CHECK(run(cmd) == 0, "xdotool failed");
    misses = cursor_settles(dir, 50, 60, 0x1ec80a);
    CHECK(misses == 0, "%ld of 256 cursor pixels wrong at the pointer in "
          "the cursor map's colour (10, 200, 30)", misses);
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool type r", dpy);
    CHECK(run(cmd) == 0, "xdotool failed");
    CHECK(read_line(from, line, sizeof line) && !strcmp(line, "rgb\n"),
          "after r: '%s'", line);
    /* the new colour shows without a move (the IRIS redraws the cursor
     * at every retrace) */
    misses = cursor_settles(dir, 50, 60, 0x2814fa);
    CHECK(misses == 0, "%ld of 256 cursor pixels wrong in RGBcursor's "
          "colour (250, 20, 40) before any move", misses);
    /* window pixel (120, 90): desktop (220, 733) */
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool mousemove 220 733", dpy);
    CHECK(run(cmd) == 0, "xdotool failed");
    misses = cursor_settles(dir, 120, 90, 0x2814fa);
    CHECK(misses == 0, "%ld of 256 cursor pixels wrong where the pointer "
          "went", misses);
    /* where it was, the window's own colour is back */
    CHECK(cursor_misses(dir, 50, 60, bgr_of(0xff2040c0)) == 0,
          "the cursor stayed where the pointer was");
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool type q", dpy);
    CHECK(run(cmd) == 0, "xdotool failed");
    CHECK(read_line(from, line, sizeof line) &&
          sscanf(line, "under %lx", &under) == 1 && under == 0xff2040c0,
          "lrectread under the cursor: '%s'", line);
    ends_cleanly(prog, from);
}

static double seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* irisrender --window: live at its frame rate, Esc ends it. */
static void irisrender_window_under_xvfb(void)
{
    const char *bindir = getenv("BINDIR") ? getenv("BINDIR") : "bin";
    char cmd[1400];
    double t0;
    int rc;
    no_leak_check();                    /* for the irisrender runs */
    /* 10 frames at 50 frames/s take at least 0.2 s when paced */
    snprintf(cmd, sizeof cmd, "DISPLAY=%s SDL_VIDEODRIVER=x11 %s/irisrender "
             "--window -n 10 -r 50 -q -s 160x120 scenes/bridge.scene", dpy,
             bindir);
    t0 = seconds();
    rc = run(cmd);
    CHECK(rc == 0, "irisrender --window -n 10: exit %d", rc);
    CHECK(seconds() - t0 >= 0.2, "10 frames at 50/s took %.3f s",
          seconds() - t0);
    /* without --frames it runs until Esc (pointer in its window: the
     * window at the screen's lower left has the keyboard).  A loaded
     * Xvfb now and then refuses one client's connection (SDL then says
     * "x11 not available" and the window cannot be shown): that start,
     * and only that, is tried again, up to three times. */
    snprintf(cmd, sizeof cmd, "export DISPLAY=%s SDL_VIDEODRIVER=x11; "
             "e=$(mktemp) || exit 1; for try in 1 2 3; do "
             "timeout 20 %s/irisrender --window -q -s 160x120 "
             "scenes/bridge.scene 2>\"$e\" & pid=$!; "
             "for i in $(seq 200); do "
             "xdotool search --name irisrender >/dev/null 2>&1 && break; "
             "sleep 0.05; done; sleep 1; xdotool mousemove 20 1000 "
             "key Escape; sleep 3; xdotool key Escape 2>/dev/null; "
             "wait $pid; rc=$?; cat \"$e\" >&2; "
             "grep -q 'cannot be shown' \"$e\" || break; "
             "done; rm -f \"$e\"; exit $rc", dpy, bindir);
    rc = run(cmd);
    CHECK(rc == 0, "irisrender --window ended by Esc: exit %d", rc);
}

/* The X server dies mid-run: one warning, the program goes on headless
 * and writes every frame (Xlib alone would end the process). */
static void display_lost_mid_run(void)
{
    const char *dir = test_case_dir("display", "lost");
    char name[32], line[128] = "", out[1200], err[1200], *text;
    pid_t server = start_xvfb(name, sizeof name), prog;
    int status;
    FILE *from = NULL;
    CHECK(server > 0, "a second Xvfb did not start");
    if (server <= 0)
        return;
    snprintf(out, sizeof out, "%s/f%%04d.png", dir);
    snprintf(err, sizeof err, "%s/stderr", dir);
    prog = spawn_shown("lost", name, out, err, &from);
    CHECK(prog > 0 && from, "the program did not start");
    if (prog <= 0 || !from) {
        kill(server, SIGKILL);
        waitpid(server, NULL, 0);
        return;
    }
    CHECK(read_line(from, line, sizeof line) && !strcmp(line, "ready\n"),
          "the program said '%s'", line);
    kill(server, SIGKILL);
    waitpid(server, NULL, 0);
    status = wait_end(prog, 20000);
    CHECK(status >= 0, "the program did not end");
    CHECK(status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0,
          "program status %#x after the desktop went away", status);
    snprintf(out, sizeof out, "%s/f0299.png", dir);
    CHECK(access(out, F_OK) == 0, "the last frame %s was not written", out);
    text = test_slurp(err, NULL);
    CHECK(text && strstr(text, "IRISGL_DISPLAY: the desktop went away; "
                               "continuing headless"),
          "stderr: %s", text ? text : "(none)");
    if (text) {
        char *first = strstr(text, "went away");
        CHECK(!first || !strstr(first + 1, "went away"), "warned twice: %s",
              text);
    }
    free(text);
    fclose(from);
}

/* ---- timers in the live window ---------------------------------------- */

/* noise(TIMER0, 6) in a shown window: 20 timer events, then the seconds
 * they took.  A tick is a vertical retrace, 1/60 s (qdevice(3G),
 * noise(3G)). */
static int child_timer(void)
{
    short val;
    int n = 0;
    double t0;
    prefsize(64, 48);
    winopen("timer");
    qdevice(TIMER0);
    noise(TIMER0, 6);
    t0 = seconds();
    printf("ready\n");
    fflush(stdout);
    while (n < 20)
        if (qread(&val) == TIMER0)
            n++;
    printf("timer %.3f\n", seconds() - t0);
    fflush(stdout);
    return 0;
}

static void timers_tick_at_retraces_under_xvfb(void)
{
    char line[128] = "";
    double took = 0;
    FILE *from;
    pid_t prog;
    if (!(from = spawn_ready("timer", test_case_dir("display", "timer"),
                             &prog)))
        return;
    /* 20 events 6 retraces apart: 2 s, never less (the first comes 6
     * retraces after qdevice). */
    CHECK(read_line(from, line, sizeof line) &&
              sscanf(line, "timer %lf", &took) == 1,
          "no timer events came: '%s'", line);
    CHECK(took >= 1.9 && took < 5.0, "20 events every 6 retraces took %.3f s, "
          "want 2", took);
    CHECK(wait_end(prog, 3000) >= 0, "the program did not end");
    fclose(from);
}

int main(int argc, char **argv)
{
    if (argc > 1)
        return strcmp(argv[1], "window") == 0 ? child_window()
               : strcmp(argv[1], "lost") == 0 ? child_lost()
               : strcmp(argv[1], "timer") == 0 ? child_timer()
               : strcmp(argv[1], "menu") == 0 ? child_menu()
               : strcmp(argv[1], "cursor") == 0 ? child_cursor() : 125;
    const char *why;
    TEST_RUN(no_desktop_runs_headless);
    TEST_RUN(unknown_display_value_warns);
    if ((why = xvfb_skip_reason())) {
        printf("ok - live_window_under_xvfb # SKIP %s\n", why);
    } else if (getenv("SANFLAGS") && strstr(getenv("SANFLAGS"), "thread")) {
        /* SDL2 and Mesa's llvmpipe, built without ThreadSanitizer, run
         * too slowly under it for the cases' timeouts. */
        printf("ok - live_window_under_xvfb # SKIP under ThreadSanitizer\n");
        kill(xvfb, SIGTERM);
        waitpid(xvfb, NULL, 0);
    } else {
        TEST_RUN(live_window_under_xvfb);
        TEST_RUN(dopup_picks_with_the_mouse);
        TEST_RUN(cursor_drawn_at_the_pointer);
        TEST_RUN(irisrender_window_under_xvfb);
        TEST_RUN(display_lost_mid_run);
        TEST_RUN(timers_tick_at_retraces_under_xvfb);
        kill(xvfb, SIGTERM);
        waitpid(xvfb, NULL, 0);
    }
    return test_finish();
}
