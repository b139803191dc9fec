/* SPDX-License-Identifier: MIT */
/*
 * test_display_live.c - the live window (IRISGL_DISPLAY=window).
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
 * This program: the window under Xvfb, irisrender's window, a display
 * lost mid-run, timers at retraces.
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

static void compare_screen(const char *dir, const char *dp_dpy)
{
    char cmd[1400], path[1200];
    int sw = 0, sh = 0, fw = 0, fh = 0;
    uint32_t *screen;
    unsigned *frame;
    long differ = 0;
    snprintf(path, sizeof path, "%s/screen.xwd", dir);
    snprintf(cmd, sizeof cmd, "xwd -root -silent -display %s > %s", dp_dpy,
             path);
    CHECK(dp_run(cmd) == 0, "xwd failed");
    screen = dp_read_xwd(path, &sw, &sh);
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
        dp_wait_ms(5);
    }
    return 0;
}

/* Starts the child `mode` shown on the Xvfb display, its frames going
 * to dir/f.png, and reads its "ready"; returns its stdout and its pid in
 * *prog, or NULL when it did not start. */
static FILE *spawn_ready(const char *mode, const char *dir, pid_t *prog)
{
    char line[128] = "", out[1200];
    FILE *from = NULL;
    snprintf(out, sizeof out, "%s/f.png", dir);
    *prog = dp_spawn_shown(mode, dp_dpy, out, NULL, &from);
    CHECK(*prog > 0 && from, "the program did not start");
    if (*prog <= 0 || !from)
        return NULL;
    CHECK(dp_read_line(from, line, sizeof line) && !strcmp(line, "ready\n"),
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
    dp_wait_ms(300);                       /* the window is mapped and drawn */
    compare_screen(dir, dp_dpy);
    /* screen (150, 273) in IRIS coordinates is desktop (150, 750) */
    snprintf(cmd, sizeof cmd, "DISPLAY=%s xdotool mousemove 150 750 click 1 "
             "type q", dp_dpy);
    CHECK(dp_run(cmd) == 0, "xdotool failed");
    line[0] = 0;
    CHECK(dp_read_line(from, line, sizeof line) &&
          !strcmp(line, "press 150 273\n"), "after the click: '%s'", line);
    line[0] = 0;
    CHECK(dp_read_line(from, line, sizeof line) && !strcmp(line, "quit\n"),
          "after typing q: '%s'", line);
    status = dp_wait_end(prog, 3000);
    CHECK(status >= 0, "the program did not end");
    CHECK(status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0,
          "program status %#x", status);
    fclose(from);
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
    dp_no_leak_check();                    /* for the irisrender runs */
    /* 10 frames at 50 frames/s take at least 0.2 s when paced */
    snprintf(cmd, sizeof cmd, "DISPLAY=%s SDL_VIDEODRIVER=x11 %s/irisrender "
             "--window -n 10 -r 50 -q -s 160x120 scenes/bridge.scene", dp_dpy,
             bindir);
    t0 = seconds();
    rc = dp_run(cmd);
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
             "done; rm -f \"$e\"; exit $rc", dp_dpy, bindir);
    rc = dp_run(cmd);
    CHECK(rc == 0, "irisrender --window ended by Esc: exit %d", rc);
}

/* The X server dies mid-run: one warning, the program goes on headless
 * and writes every frame (Xlib alone would end the process). */
static void display_lost_mid_run(void)
{
    const char *dir = test_case_dir("display", "lost");
    char name[32], line[128] = "", out[1200], err[1200], *text;
    pid_t server = dp_start_xvfb(name, sizeof name), prog;
    int status;
    FILE *from = NULL;
    CHECK(server > 0, "a second Xvfb did not start");
    if (server <= 0)
        return;
    snprintf(out, sizeof out, "%s/f%%04d.png", dir);
    snprintf(err, sizeof err, "%s/stderr", dir);
    prog = dp_spawn_shown("lost", name, out, err, &from);
    CHECK(prog > 0 && from, "the program did not start");
    if (prog <= 0 || !from) {
        kill(server, SIGKILL);
        waitpid(server, NULL, 0);
        return;
    }
    CHECK(dp_read_line(from, line, sizeof line) && !strcmp(line, "ready\n"),
          "the program said '%s'", line);
    kill(server, SIGKILL);
    waitpid(server, NULL, 0);
    status = dp_wait_end(prog, 20000);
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
    CHECK(dp_read_line(from, line, sizeof line) &&
              sscanf(line, "timer %lf", &took) == 1,
          "no timer events came: '%s'", line);
    CHECK(took >= 1.9 && took < 5.0, "20 events every 6 retraces took %.3f s, "
          "want 2", took);
    CHECK(dp_wait_end(prog, 3000) >= 0, "the program did not end");
    fclose(from);
}
int main(int argc, char **argv)
{
    if (argc > 1)
        return strcmp(argv[1], "window") == 0 ? dp_child_window()
               : strcmp(argv[1], "lost") == 0 ? child_lost()
               : strcmp(argv[1], "timer") == 0 ? child_timer() : 125;
    if (dp_xvfb_begin("live_window_under_xvfb")) {
        TEST_RUN(live_window_under_xvfb);
        TEST_RUN(irisrender_window_under_xvfb);
        TEST_RUN(display_lost_mid_run);
        TEST_RUN(timers_tick_at_retraces_under_xvfb);
        dp_xvfb_end();
    }
    return test_finish();
}
