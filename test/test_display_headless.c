/* SPDX-License-Identifier: MIT */
/*
 * test_display_headless.c - the live window (IRISGL_DISPLAY=window).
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
 * This program: without a desktop, and IRISGL_DISPLAY's values.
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
int main(int argc, char **argv)
{
    if (argc > 1)
        return strcmp(argv[1], "window") == 0 ? dp_child_window() : 125;
    TEST_RUN(no_desktop_runs_headless);
    TEST_RUN(unknown_display_value_warns);
    return test_finish();
}
