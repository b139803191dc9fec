/* SPDX-License-Identifier: MIT */
/*
 * test_bounds.c - arguments checked before any arithmetic or work that
 * they could overflow or blow up: NURBS orders and byte offsets at the
 * ends of a long, non-finite control points, pixmode(PM_SHIFT, LONG_MIN),
 * rectcopy of a 65536 x 65536 source into a small window (only what the
 * clipped destination shows is read), FORTRAN's addtop with an INTEGER
 * where a C function would go, and forked children, which never write
 * the frames of a window their parent opened.  Event script lines are
 * capped, and a NUL byte or a read error is an error, never an end.  The undefined-behaviour
 * half (signed overflow) shows under `make test SANITIZE=1`; each case
 * also checks an outcome (a warning naming the call, pixels, files).
 */
#include "glfix.h"
#include "harness.h"
#include "irisgl.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

/* The FORTRAN binding's entry point (addtopup(3G): addtop(pup, str,
 * length, args)), called as gfortran calls it: by reference, with the
 * hidden CHARACTER length last. */
void addtop_(const int32_t *pup, const char *str, const int32_t *length,
             const int32_t *arg, size_t str_len);

static const double cubic_knots[8] = { 0, 0, 0, 0, 1, 1, 1, 1 };
static const double cubic_ctl[4][3] = { { 2, 2, 0 }, { 10, 30, 0 },
                                        { 20, 30, 0 }, { 30, 2, 0 } };

/* The order is a long: 2^32 + 2 is not order 2 (an (int) cast made it
 * one), and LONG_MIN is refused before count - order overflows. */
static void nurbs_order_checked_as_a_long(void)
{
    fx_open(32, 32, 0);
    fx_warn_begin();
    bgncurve();
    nurbscurve(8, cubic_knots, sizeof cubic_ctl[0], &cubic_ctl[0][0],
               (long)(((unsigned long)1 << 32) + 2), N_V3D);
    nurbscurve(8, cubic_knots, sizeof cubic_ctl[0], &cubic_ctl[0][0],
               LONG_MIN, N_V3D);
    endcurve();
    bgnsurface();
    nurbssurface(8, cubic_knots, 8, cubic_knots, 24, 96, &cubic_ctl[0][0],
                 LONG_MIN, 4, N_V3D);
    endsurface();
    fx_warn_end();
    CHECK(fx_warn_find("nurbscurve: order out of range") == 1,
          "nurbscurve's huge orders were not refused as out of range");
    CHECK(fx_warn_find("nurbssurface: order out of range") == 1,
          "nurbssurface's order LONG_MIN was not refused as out of range");
    CHECK(fx_warn_find("out of memory") == 0,
          "a huge order reached the allocation");
    CHECK(fx_count_not(0xff000000u) == 0, "%ld pixels drawn",
          fx_count_not(0xff000000u));
    winclose(winget());
}

/* soffset = LONG_MAX / 2 with 4 points along s: 3 * soffset overflows,
 * so the control points cannot be anywhere in memory; refused with a
 * warning instead of reading wild addresses.  The same for a toffset of
 * LONG_MAX and a curve whose last point lies LONG_MAX - 1 bytes on. */
static void nurbs_offsets_beyond_memory(void)
{
    fx_open(32, 32, 0);
    fx_warn_begin();
    bgnsurface();
    nurbssurface(8, cubic_knots, 8, cubic_knots, LONG_MAX / 2, 24,
                 &cubic_ctl[0][0], 4, 4, N_V3D);
    nurbssurface(8, cubic_knots, 8, cubic_knots, 24, LONG_MAX,
                 &cubic_ctl[0][0], 4, 4, N_V3D);
    endsurface();
    bgncurve();
    nurbscurve(8, cubic_knots, LONG_MAX / 3, &cubic_ctl[0][0], 4, N_V3D);
    endcurve();
    fx_warn_end();
    CHECK(fx_warn_find("nurbssurface: no control points, offsets not "
                       "positive or beyond the address space") == 1,
          "nurbssurface's overflowing offsets were not refused");
    CHECK(fx_warn_find("nurbscurve: bad type, no control points or offset "
                       "not positive or beyond the address space") == 1,
          "nurbscurve's overflowing offset was not refused");
    CHECK(fx_count_not(0xff000000u) == 0, "%ld pixels drawn",
          fx_count_not(0xff000000u));
    winclose(winget());
}

/* A NaN or infinite control point: one warning, nothing drawn.  The same
 * curve with finite points draws (so the refusal is the point's fault). */
static void nurbs_nonfinite_control_points(void)
{
    double ctl[4][3];
    const double bad[] = { NAN, INFINITY, -INFINITY };
    fx_open(32, 32, 0);
    ortho2(-0.5f, 31.5f, -0.5f, 31.5f);
    cpack(0xffffffffUL);
    fx_warn_begin();
    for (int k = 0; k < 3; k++) {
        memcpy(ctl, cubic_ctl, sizeof ctl);
        ctl[1][k % 3] = bad[k];
        bgncurve();
        nurbscurve(8, cubic_knots, sizeof ctl[0], &ctl[0][0], 4, N_V3D);
        endcurve();
    }
    fx_warn_end();
    CHECK(fx_warn_find("nurbscurve: a control point is not finite") == 1,
          "non-finite control points were accepted silently");
    CHECK(fx_count_not(0xff000000u) == 0, "%ld pixels drawn from NaN points",
          fx_count_not(0xff000000u));
    bgncurve();
    nurbscurve(8, cubic_knots, sizeof cubic_ctl[0], &cubic_ctl[0][0], 4,
               N_V3D);
    endcurve();
    CHECK(fx_count_not(0xff000000u) > 20, "the finite curve drew %ld pixels",
          fx_count_not(0xff000000u));
    winclose(winget());
}

/* pixmode(3G): PM_SHIFT takes 0, +-1, 4, 8, 12, 16, 24; LONG_MIN is out
 * of range (its negation does not exist) and -8 is in. */
static void pixmode_shift_extremes(void)
{
    fx_open(8, 8, 0);
    fx_warn_begin();
    pixmode(PM_SHIFT, LONG_MIN);
    pixmode(PM_SHIFT, LONG_MAX);
    CHECK(fx_warn_lines() == 1 && fx_warn_find("pixmode") == 1,
          "%d warnings for out-of-range shifts, want 1 naming pixmode",
          fx_warn_lines());
    pixmode(PM_SHIFT, -8);
    pixmode(PM_SHIFT, 0);
    CHECK(fx_warn_lines() == 1, "a valid shift warned: %s", fx_warn_msg(1));
    fx_warn_end();
    winclose(winget());
}

/* rectcopy(3G) of the largest source a Screencoord can name, placed so
 * that window pixel x shows source pixel x - 8: the copy is clipped to
 * the 64x64 window first, so it reads 4096 pixels instead of asking for
 * 2^32 (the copy used to be dropped as out of memory).  Source pixels
 * outside the window read as 0. */
static void rectcopy_huge_source_small_window(void)
{
    fx_open(64, 64, 0);
    cpack(0xffffffffUL);
    clear();
    cpack(0xff0000ffUL);
    rectfi(0, 0, 0, 63);                /* red column at x = 0 */
    fx_warn_begin();
    rectcopy(-32768, -32768, 32767, 32767, -32760, -32768);
    fx_warn_end();
    CHECK(fx_warn_lines() == 0, "rectcopy warned: %s", fx_warn_msg(0));
    for (int y = 0; y < 64; y += 21) {
        CHECK(fx_pixel(3, y) == 0, "(3,%d) is %08x, want 0 (outside)", y,
              fx_pixel(3, y));
        CHECK_RGB(fx_pixel(8, y), 1, 0, 0);
        CHECK_RGB(fx_pixel(9, y), 1, 1, 1);
        CHECK_RGB(fx_pixel(63, y), 1, 1, 1);
    }
    winclose(winget());
}

/* A zoomed copy, clipped: 2x2 blocks of the source's lower-left 32x32
 * pixels fill the window, and nothing past it is touched. */
static void rectcopy_zoomed_and_clipped(void)
{
    fx_open(64, 64, 0);
    cpack(0xff000000UL);
    clear();
    cpack(0xff00ff00UL);
    rectfi(1, 1, 1, 1);                 /* one green pixel */
    rectzoom(2, 2);
    rectcopy(0, 0, 32767, 32767, 0, 0);
    rectzoom(1, 1);
    CHECK_RGB(fx_pixel(2, 2), 0, 1, 0);
    CHECK_RGB(fx_pixel(3, 3), 0, 1, 0);
    CHECK(fx_pixel(1, 1) == 0xff000000u && fx_pixel(4, 4) == 0xff000000u,
          "zoomed copy: (1,1) %08x (4,4) %08x", fx_pixel(1, 1),
          fx_pixel(4, 4));
    winclose(winget());
}

/* ---- child programs ---------------------------------------------------- */

/* addtop with "%f" and the INTEGER 12345: the item gets no function (the
 * INTEGER is never called), and a second %m gets no argument that was
 * never passed.  Prints what dopup returns for the script's choices. */
static int child_addtop(void)
{
    const int32_t item_f = 7, twice = 9, twelve = 12345, none = 0;
    const int32_t one = 1;
    int32_t menu, sub;
    winopen("addtop");
    menu = (int32_t)newpup();
    sub = (int32_t)newpup();
    addtop_(&sub, "s", &one, &none, 1);
    addtop_(&menu, "item %f", &item_f, &twelve, 7);
    addtop_(&menu, "a %m|b %m", &twice, &sub, 9);
    printf("choices");
    for (int i = 0; i < 3; i++)
        printf(" %ld", dopup(menu));
    printf("\n");
    fflush(stdout);
    return 0;
}

/* Single-buffered, so a dirty window is written at exit: the parent
 * draws red and flushes (frame 0), a forked child draws over it and
 * exits; only the parent's frame may exist.  With "own", the child opens
 * a window of its own as well, whose frame it does write. */
static int child_fork(const char *own)
{
    pid_t pid;
    int status = 0;
    winopen("parent");
    RGBmode();
    singlebuffer();
    gconfig();
    cpack(0xff0000ffUL);
    clear();
    gflush();
    pid = fork();
    if (pid == 0) {
        cpack(0xff00ff00UL);
        clear();
        if (*own) {
            winopen("child");
            RGBmode();
            gconfig();
            cpack(0xffff0000UL);
            clear();
        }
        exit(0);
    }
    if (pid < 0 || waitpid(pid, &status, 0) != pid || status != 0)
        return 3;
    return 0;
}

/* Opens a window, which reads the event script, and says so. */
static int child_events(void)
{
    winopen("events");
    printf("drew\n");
    return 0;
}

/* Runs the "events" child with the script at path (written from text,
 * len bytes, unless text is NULL); its exit status, its output in *out. */
static int run_events(const char *path, const char *text, size_t len,
                      char **out)
{
    static char events[1100];
    const char *env[] = { events, "IRISGL_OUTPUT=", "IRISGL_QUIET=1", NULL };
    if (text) {
        FILE *f = fopen(path, "wb");
        if (!f || fwrite(text, 1, len, f) != len) {
            if (f)
                fclose(f);
            return -1;
        }
        fclose(f);
    }
    snprintf(events, sizeof events, "IRISGL_EVENTS=%s", path);
    return test_run_self("events", "", env, out);
}

/* Every line of an event script is at most 1 MiB (base.h): a longer one,
 * a NUL byte or a read error (a directory) ends the program before it
 * draws, exit 2, "file:line: what"; a bad token of 200 kB is quoted
 * short.  The script used to grow without limit, truncate its line at
 * the NUL and echo the whole token. */
static void event_script_lines_are_bounded(void)
{
    const char *dir = test_case_dir("bounds", "events");
    size_t big = 1100000, len;
    char path[1024], want[1200], *text = malloc(big + 64), *out = NULL;
    int rc;
    if (!text) {
        CHECK(0, "out of memory");
        return;
    }
    snprintf(path, sizeof path, "%s/long.txt", dir);
    len = (size_t)sprintf(text, "key a\nkey ");
    memset(text + len, 'b', big);
    len += big;
    text[len++] = '\n';
    rc = run_events(path, text, len, &out);
    snprintf(want, sizeof want, "%s:2: line longer than 1048576 bytes", path);
    CHECK(rc == 2, "over-long line: exit %d, want 2", rc);
    CHECK(out && strstr(out, want) && !strstr(out, "drew"),
          "over-long line:\n%.300s", out ? out : "");
    free(out);
    out = NULL;

    snprintf(path, sizeof path, "%s/nul.txt", dir);
    rc = run_events(path, "key a\nkey q\0garbage\n", 20, &out);
    snprintf(want, sizeof want, "%s:2: NUL byte", path);
    CHECK(rc == 2, "NUL byte: exit %d, want 2", rc);
    CHECK(out && strstr(out, want), "NUL byte:\n%.300s", out ? out : "");
    free(out);
    out = NULL;

    snprintf(path, sizeof path, "%s/token.txt", dir);
    len = (size_t)sprintf(text, "key ");
    memset(text + len, 'c', 200000);
    len += 200000;
    text[len++] = '\n';
    rc = run_events(path, text, len, &out);
    CHECK(rc == 2, "bad token: exit %d, want 2", rc);
    CHECK(out && strstr(out, "token.txt:1:") && strlen(out) < 600,
          "bad token: %zu bytes of message", out ? strlen(out) : 0);
    free(out);
    out = NULL;

    rc = run_events(dir, NULL, 0, &out);
    snprintf(want, sizeof want, "%s:1: read error", dir);
    CHECK(rc == 2, "directory: exit %d, want 2", rc);
    CHECK(out && strstr(out, want), "directory:\n%.300s", out ? out : "");
    free(out);
    free(text);
}

static void addtop_integer_is_never_a_function(void)
{
    const char *dir = test_case_dir("bounds", "addtop");
    static char events[1100];
    const char *env[] = { events, "IRISGL_OUTPUT=", "IRISGL_QUIET=1", NULL };
    char path[1024], *out = NULL;
    FILE *f;
    int rc;
    snprintf(path, sizeof path, "%s/events.txt", dir);
    f = fopen(path, "w");
    if (!f) {
        CHECK(0, "cannot write %s", path);
        return;
    }
    fputs("menu 1\nmenu 2 1\nmenu 3\n", f);
    fclose(f);
    snprintf(events, sizeof events, "IRISGL_EVENTS=%s", path);
    rc = test_run_self("addtop", "", env, &out);
    /* item 1 returns its position (no function); "a" rolls into sub,
     * whose item 1 returns 1; "b" has no submenu and returns 3 */
    CHECK(rc == 0, "child exited %d:\n%s", rc, out ? out : "");
    CHECK(out && strstr(out, "choices 1 1 3"), "dopup gave:\n%s",
          out ? out : "");
    CHECK(out && test_count_lines(out, "addtop: %f and %F need a C function")
                     == 1,
          "no warning for %%f from FORTRAN:\n%s", out ? out : "");
    CHECK(out && test_count_lines(out, "addtop: more than one %m or %f") == 1,
          "no warning for the second %%m:\n%s", out ? out : "");
    free(out);
}

static void forked_child_never_writes_parent_frames(void)
{
    const char *dir = test_case_dir("bounds", "fork");
    static char output[1100];
    const char *env[] = { output, "IRISGL_EVENTS=", "IRISGL_QUIET=1", NULL };
    char *out = NULL;
    int rc;
    snprintf(output, sizeof output, "IRISGL_OUTPUT=%s/f%%d.png", dir);
    rc = test_run_self("fork", "", env, &out);
    CHECK(rc == 0, "child exited %d:\n%s", rc, out ? out : "");
    CHECK(strcmp(test_listing(dir), "f0.png") == 0,
          "files %s, want only the parent's f0.png", test_listing(dir));
    free(out);
    dir = test_case_dir("bounds", "fork-own");
    snprintf(output, sizeof output, "IRISGL_OUTPUT=%s/f%%d.png", dir);
    rc = test_run_self("fork-own", "own", env, &out);
    CHECK(rc == 0, "child exited %d:\n%s", rc, out ? out : "");
    CHECK(strncmp(test_listing(dir), "f0", 2) == 0 &&
              strchr(test_listing(dir), ' ') &&
              !strchr(strchr(test_listing(dir), ' ') + 1, ' '),
          "files %s, want the parent's f0.png and the child's own window's",
          test_listing(dir));
    free(out);
}

int main(int argc, char **argv)
{
    if (argc > 1) {
        if (!strcmp(argv[1], "addtop")) return child_addtop();
        if (!strcmp(argv[1], "events")) return child_events();
        if (!strcmp(argv[1], "fork")) return child_fork("");
        if (!strcmp(argv[1], "fork-own")) return child_fork("own");
        return 125;
    }
    irisgl_set_output(NULL);
    TEST_RUN(nurbs_order_checked_as_a_long);
    TEST_RUN(nurbs_offsets_beyond_memory);
    TEST_RUN(nurbs_nonfinite_control_points);
    TEST_RUN(pixmode_shift_extremes);
    TEST_RUN(rectcopy_huge_source_small_window);
    TEST_RUN(rectcopy_zoomed_and_clipped);
    TEST_RUN(event_script_lines_are_bounded);
    TEST_RUN(addtop_integer_is_never_a_function);
    TEST_RUN(forked_child_never_writes_parent_frames);
    return test_finish();
}
