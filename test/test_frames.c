/* SPDX-License-Identifier: MIT */
/*
 * test_frames.c - frames from programs that never swap.
 *
 * A while (1) single-buffered program headless writes one frame per
 * iteration (at its whole-window clear, or at gflush) and ends under
 * IRISGL_FRAMES; IRISGL_SECONDS ends a program that reaches no frame
 * boundary at all; SIGTERM in the middle of a loop leaves the last
 * complete frame, never a half-drawn one, and no temporary file; SIGTERM
 * to a program that drew its picture and sleeps writes that picture.
 * Each case runs this program again as a child.
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "glfix.h"
#include "harness.h"
#include "irisgl.h"

/* The colours of frames 0, 1, 2, ... (0xAABBGGRR), all different. */
static unsigned long frame_colour(long i)
{
    return 0xff000000UL | (unsigned long)((i * 40 + 20) & 0xff) |
           (unsigned long)(((i % 2) ? 0xff : 0x40) << 8);
}

static void open_small(void)
{
    prefsize(8, 6);
    winopen("frames");
    RGBmode();
    gconfig();
}

/* One frame: the background cleared to black, then two rectangles that
 * together cover the window in frame i's colour.  A picture caught half
 * way would be partly black. */
static void draw_frame(long i)
{
    cpack(0);
    clear();
    cpack(frame_colour(i));
    rectfi(0, 0, 7, 2);
    rectfi(0, 3, 7, 5);
}

static int child_clear_loop(void)
{
    open_small();
    for (long i = 0;; i++)
        draw_frame(i);
    return 0;
}

static int child_gflush_loop(void)
{
    open_small();
    for (long i = 0;; i++) {
        cpack(frame_colour(i));
        clear();
        gflush();
    }
    return 0;
}

static int child_draw_and_sleep(void)
{
    open_small();
    draw_frame(3);
    printf("drawn\n");
    fflush(stdout);
    for (;;)
        pause();
    return 0;
}

static int child_no_boundary(void)
{
    open_small();
    /* No clear, no flush, no swap: only the look at the queue that a
     * period program's loop makes (qtest), where IRISGL_SECONDS is
     * checked for a program without frames (docs/design.md). */
    for (long i = 0;; i++) {
        cpack(frame_colour(i % 5));
        rectfi(0, 0, 7, 5);
        qtest();
    }
    return 0;
}

/* Every pixel of the PNG is one colour: returns it, or 1 when they differ
 * or the file is unreadable. */
static unsigned long png_colour(const char *path)
{
    int w = 0, h = 0;
    unsigned *px = test_read_png(path, &w, &h);
    unsigned long c = 1;
    if (!px)
        return 1;
    c = px[0] & 0xffffff;
    for (int i = 1; i < w * h; i++)
        if ((px[i] & 0xffffff) != c)
            c = 1;
    free(px);
    return c;
}

static const char *in_dir(const char *dir, const char *name)
{
    static char path[1200];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return path;
}

/* Runs mode with IRISGL_OUTPUT=<dir>/<pattern> and the setting limit;
 * passes when it exits 0 having written exactly files, frame i in file
 * i with frame i's colour. */
static void expect_frames(const char *mode, const char *pattern,
                          const char *limit, const char *files, int nfiles)
{
    const char *dir = test_case_dir("frames", mode);
    char output[1100];
    const char *env[] = { output, "IRISGL_FRAMES=", "IRISGL_EVENTS=",
                          "IRISGL_SECONDS=", limit, NULL };
    char *out = NULL;
    int rc;
    snprintf(output, sizeof output, "IRISGL_OUTPUT=%s/%s", dir, pattern);
    rc = test_run_self(mode, "", env, &out);
    CHECK(rc == 0, "%s: child exited %d: %s", mode, rc, out ? out : "");
    CHECK(strcmp(test_listing(dir), files) == 0, "%s: files: %s", mode,
          test_listing(dir));
    for (long i = 0; i < nfiles; i++) {
        char name[16];
        snprintf(name, sizeof name, pattern, (int)i);
        CHECK(png_colour(in_dir(dir, name)) == (frame_colour(i) & 0xffffff),
              "%s is %06lx, want frame %ld's %06lx", name,
              png_colour(in_dir(dir, name)), i, frame_colour(i) & 0xffffff);
    }
    free(out);
}

static void clear_loop_ends_under_irisgl_frames(void)
{
    expect_frames("clear-loop", "f%d.png", "IRISGL_FRAMES=5",
                  "f0.png f1.png f2.png f3.png f4.png", 5);
}

static void gflush_loop_ends_under_irisgl_frames(void)
{
    expect_frames("gflush-loop", "g%d.png", "IRISGL_FRAMES=3",
                  "g0.png g1.png g2.png", 3);
}

static void irisgl_seconds_ends_a_program_without_frames(void)
{
    const char *dir = test_case_dir("frames", "no-boundary");
    char output[1100];
    const char *env[] = { output, "IRISGL_SECONDS=0.3", "IRISGL_FRAMES=",
                          "IRISGL_EVENTS=", NULL };
    char *out = NULL;
    unsigned long c;
    int rc;
    snprintf(output, sizeof output, "IRISGL_OUTPUT=%s/n.png", dir);
    rc = test_run_self("no-boundary", "", env, &out);
    CHECK(rc == 0, "child exited %d: %s", rc, out ? out : "");
    c = png_colour(in_dir(dir, "n.png"));
    CHECK(c != 1, "n.png missing or not one colour");
    free(out);
}

/* Starts "<self> mode" with IRISGL_OUTPUT=dir/name, stdout to a pipe;
 * returns its pid. */
static pid_t start_child(const char *mode, const char *dir, const char *name,
                         int *outfd)
{
    int fd[2];
    pid_t pid;
    if (pipe(fd) != 0)
        return -1;
    fflush(stdout);
    pid = fork();
    if (pid == 0) {
        char output[1200];
        snprintf(output, sizeof output, "%s/%s", dir, name);
        setenv("IRISGL_OUTPUT", output, 1);
        unsetenv("IRISGL_FRAMES");
        unsetenv("IRISGL_EVENTS");
        unsetenv("IRISGL_SECONDS");
        /* A test run in the background has SIGINT ignored, and the
         * library leaves ignored signals alone. */
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        dup2(fd[1], 1);
        close(fd[0]);
        close(fd[1]);
        execl("/proc/self/exe", "child", mode, (char *)NULL);
        _exit(127);
    }
    close(fd[1]);
    *outfd = fd[0];
    return pid;
}

static void wait_ms(long ms)
{
    struct timespec ts = { ms / 1000, (ms % 1000) * 1000000L };
    nanosleep(&ts, NULL);
}

/* Sends sig and waits (up to 10 s, then SIGKILL) for the child's end. */
static int kill_and_wait(pid_t pid, int sig)
{
    int status = 0;
    kill(pid, sig);
    for (int i = 0; i < 1000; i++) {
        if (waitpid(pid, &status, WNOHANG) == pid)
            return status;
        wait_ms(10);
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return status;
}

/* A clear loop killed by sig after its first frames are on disk. */
static void signal_mid_loop(int sig, const char *name)
{
    const char *dir = test_case_dir("frames", name);
    int fd, status = 0;
    pid_t pid = start_child("clear-loop", dir, "f.png", &fd);
    unsigned long c;
    int complete = 0;
    CHECK(pid > 0, "fork");
    if (pid <= 0)
        return;
    /* until the first frames are on disk */
    for (int i = 0; i < 200 && access(in_dir(dir, "f.png"), F_OK) != 0; i++)
        wait_ms(10);
    wait_ms(100);
    status = kill_and_wait(pid, sig);
    close(fd);
    CHECK(WIFSIGNALED(status) && WTERMSIG(status) == sig,
          "the child did not die of signal %d (status %#x)", sig, status);
    CHECK(strcmp(test_listing(dir), "f.png") == 0,
          "files left: '%s' (a temporary, or no frame)", test_listing(dir));
    c = png_colour(in_dir(dir, "f.png"));
    for (long i = 0; i < 64; i++)      /* the colours repeat every 64 */
        complete |= c == (frame_colour(i) & 0xffffff);
    CHECK(complete, "f.png is %06lx: not one complete frame", c);
}

static void sigterm_mid_loop_leaves_the_last_complete_frame(void)
{
    signal_mid_loop(SIGTERM, "sigterm-loop");
}

static void sigint_mid_loop_leaves_the_last_complete_frame(void)
{
    signal_mid_loop(SIGINT, "sigint-loop");
}

static void sigterm_writes_the_picture_of_a_sleeping_program(void)
{
    const char *dir = test_case_dir("frames", "sigterm-sleep");
    int fd, status = 0;
    char buf[16] = "";
    pid_t pid = start_child("draw-and-sleep", dir, "s.png", &fd);
    CHECK(pid > 0, "fork");
    if (pid <= 0)
        return;
    /* "drawn": the picture is there, and the program sleeps */
    CHECK(read(fd, buf, 6) == 6 && strncmp(buf, "drawn", 5) == 0,
          "child said '%s'", buf);
    CHECK(access(in_dir(dir, "s.png"), F_OK) != 0,
          "written before any frame boundary or signal");
    status = kill_and_wait(pid, SIGTERM);
    close(fd);
    CHECK(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM,
          "the child did not die of SIGTERM (status %#x)", status);
    CHECK(png_colour(in_dir(dir, "s.png")) == (frame_colour(3) & 0xffffff),
          "s.png is %06lx, want the picture %06lx",
          png_colour(in_dir(dir, "s.png")), frame_colour(3) & 0xffffff);
    CHECK(strcmp(test_listing(dir), "s.png") == 0, "files left: '%s'",
          test_listing(dir));
}

int main(int argc, char **argv)
{
    if (argc > 1) {
        if (!strcmp(argv[1], "clear-loop")) return child_clear_loop();
        if (!strcmp(argv[1], "gflush-loop")) return child_gflush_loop();
        if (!strcmp(argv[1], "draw-and-sleep")) return child_draw_and_sleep();
        if (!strcmp(argv[1], "no-boundary")) return child_no_boundary();
        return 125;
    }
    TEST_RUN(clear_loop_ends_under_irisgl_frames);
    TEST_RUN(gflush_loop_ends_under_irisgl_frames);
    TEST_RUN(irisgl_seconds_ends_a_program_without_frames);
    TEST_RUN(sigterm_mid_loop_leaves_the_last_complete_frame);
    TEST_RUN(sigint_mid_loop_leaves_the_last_complete_frame);
    TEST_RUN(sigterm_writes_the_picture_of_a_sleeping_program);
    return test_finish();
}
