/* SPDX-License-Identifier: MIT */
/*
 * test_input.c - the event script (IRISGL_EVENTS) driving programs
 * headless: a click at a point gives the qread events and getvaluator
 * values it would give on the IRIS; devices never queued put nothing in
 * the queue; ties; events at frames and times; a qread that waits gets
 * the next event at once; REDRAW, INPUTCHANGE, WINQUIT; menu choices
 * come back from dopup with their functions and submenus applied; and
 * every kind of malformed script ends the program with file:line before
 * it draws.
 *
 * Each case runs this program again as a child with its own script (the
 * script is read once, when the library starts).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "glfix.h"
#include "harness.h"
#include "irisgl.h"

static const char *script_path(const char *dir)
{
    static char path[1024];
    snprintf(path, sizeof path, "%s/events.txt", dir);
    return path;
}

static const char *last_dir;

/* Writes text as the case's script and runs "<self> mode" with it, in a
 * fresh directory (last_dir) where the child writes its frames. */
static int run_script(const char *mode, const char *text, char **out)
{
    const char *dir = last_dir = test_case_dir("input", mode);
    static char env_events[1100], env_output[1100];
    const char *env[] = { env_events, env_output, "IRISGL_FRAMES=",
                          "IRISGL_SECONDS=", NULL };
    FILE *f = fopen(script_path(dir), "w");
    if (!f)
        return -1;
    fputs(text, f);
    fclose(f);
    snprintf(env_events, sizeof env_events, "IRISGL_EVENTS=%s",
             script_path(dir));
    snprintf(env_output, sizeof env_output, "IRISGL_OUTPUT=%s/f.png", dir);
    return test_run_self(mode, dir, env, out);
}

/* ---- the child programs -------------------------------------------- */

static void print_event(long dev, short val)
{
    printf("%ld %d\n", dev, val);
    fflush(stdout);
}

/* Prints every event until the queue runs dry (qread then ends it). */
static int child_click(void)
{
    long ox, oy;
    short val;
    prefposition(50, 249, 100, 299);
    winopen("click");
    getorigin(&ox, &oy);
    qdevice(LEFTMOUSE);
    tie(LEFTMOUSE, MOUSEX, MOUSEY);
    for (;;) {
        long dev = qread(&val);
        if (dev == LEFTMOUSE && val == 1)
            printf("press at %ld %ld\n", getvaluator(MOUSEX) - ox,
                   getvaluator(MOUSEY) - oy);
        print_event(dev, val);
    }
    return 0;
}

static int child_ignored(void)
{
    short val;
    winopen("ignored");
    qdevice(KEYBD);
    for (;;) {
        long dev = qread(&val);
        print_event(dev, val);
        if (dev == KEYBD && val == 'b') {
            printf("DIAL0 %ld MIDDLEMOUSE %ld RIGHTMOUSE %ld\n",
                   getvaluator(DIAL0), (long)getbutton(MIDDLEMOUSE),
                   (long)getbutton(RIGHTMOUSE));
            return 0;
        }
    }
}

static int times_ten(long v) { return (int)(v * 10); }
static int plus_100(long v) { return (int)(v + 100); }

static int child_menu(void)
{
    short val;
    long sub, menu, built;
    winopen("menu");
    qdevice(RIGHTMOUSE);
    sub = defpup("rotate %f|scale %x20", plus_100);
    menu = defpup("main %t %F|one|two %x7|three %m|four|five %n", times_ten,
                  sub);
    setpup(menu, 4, PUP_GREY);
    while (qread(&val) != RIGHTMOUSE || val != 1)
        ;
    for (int i = 0; i < 7; i++)
        printf("%ld ", dopup(menu));
    /* the same menu built the FORTRAN way, item by item */
    built = newpup();
    addtopup(built, "main %t %F", times_ten);
    addtopup(built, "one|two %x7");
    addtopup(built, "three %m", sub);
    printf("| %ld ", dopup(built));
    printf("%ld\n", dopup(built));
    return 0;
}

static int child_frames(void)
{
    short val;
    winopen("frames");
    doublebuffer();
    gconfig();
    qdevice(KEYBD);
    qreset();
    for (int i = 0;; i++) {
        if (qtest()) {
            long dev = qread(&val);
            printf("%d %ld %d\n", i, dev, val);
            return 0;
        }
        swapbuffers();
    }
}

static int child_wait(void)
{
    short val;
    winopen("wait");
    qdevice(KEYBD);
    qreset();
    for (;;) {
        long dev = qread(&val);
        print_event(dev, val);
    }
    return 0;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

static int child_time(void)
{
    short val;
    double start = now();
    winopen("time");
    qdevice(KEYBD);
    qreset();
    for (;;) {
        if (qtest()) {
            long dev = qread(&val);
            printf("%ld %d %s\n", dev, val,
                   now() - start >= 0.25 ? "on time" : "early");
            return 0;
        }
        struct timespec pause = { 0, 2000000 };
        nanosleep(&pause, NULL);
    }
}

static int child_winquit(const char *queued)
{
    short val;
    winopen("quit");
    if (strcmp(queued, "queued") == 0)
        qdevice(WINQUIT);
    qdevice(REDRAW);
    qdevice(INPUTCHANGE);
    for (;;) {
        long dev = qread(&val);
        print_event(dev, val);
    }
    return 0;
}

static int child_draw(void)
{
    winopen("draw");
    RGBmode();
    gconfig();
    cpack(0xff0000ff);
    clear();
    rectfi(0, 0, 5, 5);
    gflush();
    printf("drew\n");
    return 0;
}

/* ---- the cases ------------------------------------------------------ */

/* Runs mode with script; passes when it exits 0 and its output begins
 * with want. */
static void expect_output(const char *mode, const char *script,
                          const char *want)
{
    char *out = NULL;
    int rc = run_script(mode, script, &out);
    CHECK(rc == 0 && out && strncmp(out, want, strlen(want)) == 0,
          "%s: rc %d, got:\n%s\nwant:\n%s", mode, rc, out ? out : "", want);
    free(out);
}

static void click_gives_events_and_valuators(void)
{
    char *out = NULL;
    int rc = run_script("click", "# a click at screen (150, 300)\n"
                        "move 150 300\nclick LEFTMOUSE\n", &out);
    const char *want = "534 1\n528 1\npress at 100 200\n103 1\n266 150\n"
                       "267 300\n103 0\n266 150\n267 300\n";
    CHECK(rc == 0, "child exited %d", rc);
    CHECK(out && strncmp(out, want, strlen(want)) == 0,
          "events:\n%s\nwant:\n%s", out ? out : "", want);
    CHECK(out && strstr(out, "irisgl: qread: the event queue is empty"),
          "the end of the script ends the program: %s", out ? out : "");
    free(out);
}

static void devices_never_queued_are_ignored(void)
{
    expect_output("ignored", "key a\npress MIDDLEMOUSE\nclick RIGHTMOUSE\n"
                  "valuator DIAL0 9\nmove 10 10\nkey b\n",
                  "534 1\n528 1\n513 97\n513 98\n"
                  "DIAL0 9 MIDDLEMOUSE 1 RIGHTMOUSE 0\n");
}

static void menu_choices_come_back_from_dopup(void)
{
    char *out = NULL;
    int rc = run_script("menu", "click RIGHTMOUSE\nmenu 2\nmenu 3 1\n"
                        "menu none\nmenu 4\nmenu 5\nmenu 9\n"
                        "frame 1 menu 3 2\nmenu 1\n", &out);
    /* two %x7 through %F; rotate's %f(1) = 101 through %F; no choice;
     * greyed item 4; %n item 5 bypasses %F; no item 9; the submenu's
     * scale %x20 through %F; then the addtopup menu: one through %F, and
     * the script has no choice left */
    const char *want = "70 1010 -1 -1 5 -1 200 | 10 -1\n";
    CHECK(rc == 0, "child exited %d: %s", rc, out ? out : "");
    CHECK(out && strstr(out, want), "dopup results:\n%s\nwant: %s",
          out ? out : "", want);
    CHECK(out && test_count_lines(out, "item 9 of menu") == 1,
          "no warning for a missing item: %s", out ? out : "");
    free(out);
}

static void events_arrive_at_their_frame(void)
{
    expect_output("frames", "frame 3 key q\n", "3 513 113\n");
}

static void waiting_qread_gets_the_next_event(void)
{
    expect_output("wait", "frame 100 key x\nkey y\ntime 1000 key z\n",
                  "513 120\n513 121\n513 122\n");
}

static void events_arrive_at_their_time(void)
{
    expect_output("time", "time 0.25s key t\n", "513 116 on time\n");
}

static void window_manager_events(void)
{
    char *out = NULL;
    int rc = run_script("winquit", "redraw\ninputchange 0\ninputchange 1\n"
                        "frame 1 winquit\n", &out);
    CHECK(rc == 0, "child exited %d", rc);
    CHECK(out && strstr(out, "528 1\n534 0\n534 1\n") &&
          strstr(out, "WINQUIT is not queued, so the window manager ends"),
          "unqueued WINQUIT: %s", out ? out : "");
    free(out);
    out = NULL;
    rc = run_script("winquit-queued", "winquit\n", &out);
    CHECK(rc == 0 && out && strstr(out, "542 1\n"),
          "queued WINQUIT: rc %d %s", rc, out ? out : "");
    free(out);
}

static void malformed_scripts_stop_before_drawing(void)
{
    static const struct { const char *text, *line, *msg; } cases[] = {
        { "key a\njump 3\n", ":2: ", "unknown event 'jump'" },
        { "click LEFTMOUSE\nclick DIAL0\n", ":2: ", "'DIAL0' is not a button" },
        { "move 1\n", ":1: ", "'move' needs more arguments" },
        { "move 1 2 3\n", ":1: ", "too many arguments to 'move'" },
        { "move 1 x\n", ":1: ", "y must be an integer" },
        { "\n\nframe 5 key a\nframe 2 key b\n", ":4: ",
          "frame 2 is before the frame of an earlier line" },
        { "time -1 key a\n", ":1: ", "the time must be seconds" },
        { "press NOSUCHKEY\n", ":1: ", "unknown device 'NOSUCHKEY'" },
        { "valuator LEFTMOUSE 3\n", ":1: ", "'LEFTMOUSE' is not a valuator" },
        { "menu 0\n", ":1: ", "a menu item number must be an integer" },
        { "frame 3\n", ":1: ", "'frame' needs a moment and an event" },
        { "key toolong\n", ":1: ", "unknown device 'toolong'" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        char *out = NULL, want[1200];
        int rc = run_script("draw", cases[i].text, &out);
        snprintf(want, sizeof want, "irisgl: %s%s%s", script_path(last_dir),
                 cases[i].line, cases[i].msg);
        CHECK(strcmp(test_listing(last_dir), "events.txt") == 0,
              "case %zu: files written: %s", i, test_listing(last_dir));
        CHECK(rc == 2, "case %zu: exit %d, want 2", i, rc);
        CHECK(out && strncmp(out, want, strlen(want)) == 0,
              "case %zu: got '%s', want '%s...'", i, out ? out : "", want);
        CHECK(out && !strstr(out, "drew"), "case %zu: the program ran", i);
        free(out);
    }
    /* a script that is not there */
    {
        const char *env[] = { "IRISGL_EVENTS=/nonexistent/events.txt", NULL };
        char *out = NULL;
        int rc = test_run_self("draw", "", env, &out);
        CHECK(rc == 2 && out && strstr(out, "irisgl: IRISGL_EVENTS: cannot "
                                       "open '/nonexistent/events.txt'"),
              "missing script: rc %d %s", rc, out ? out : "");
        free(out);
    }
    /* the good script draws (the case above was no false alarm) */
    {
        char *out = NULL;
        int rc = run_script("draw", "# nothing but a comment\n\n", &out);
        CHECK(rc == 0 && out && strstr(out, "drew"), "good script: rc %d %s",
              rc, out ? out : "");
        CHECK(strcmp(test_listing(last_dir), "events.txt f.png") == 0,
              "good script: files %s", test_listing(last_dir));
        free(out);
    }
}

int main(int argc, char **argv)
{
    if (argc > 1) {
        if (!strcmp(argv[1], "click")) return child_click();
        if (!strcmp(argv[1], "ignored")) return child_ignored();
        if (!strcmp(argv[1], "menu")) return child_menu();
        if (!strcmp(argv[1], "frames")) return child_frames();
        if (!strcmp(argv[1], "wait")) return child_wait();
        if (!strcmp(argv[1], "time")) return child_time();
        if (!strcmp(argv[1], "winquit")) return child_winquit("");
        if (!strcmp(argv[1], "winquit-queued"))
            return child_winquit("queued");
        if (!strcmp(argv[1], "draw")) return child_draw();
        return 125;
    }
    TEST_RUN(click_gives_events_and_valuators);
    TEST_RUN(devices_never_queued_are_ignored);
    TEST_RUN(menu_choices_come_back_from_dopup);
    TEST_RUN(events_arrive_at_their_frame);
    TEST_RUN(waiting_qread_gets_the_next_event);
    TEST_RUN(events_arrive_at_their_time);
    TEST_RUN(window_manager_events);
    TEST_RUN(malformed_scripts_stop_before_drawing);
    return test_finish();
}
