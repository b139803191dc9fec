/* SPDX-License-Identifier: MIT */
/*
 * test_output.c - headless output and the warnings funnel
 * (docs/design.md "Output" and "Errors"):
 *
 *   IRISGL_OUTPUT=path: every swapbuffers in double-buffer mode writes the
 *   visible frame, numbered from 0 by %d/%04d; single-buffer windows are
 *   written once at gflush/finish/gexit/winclose/exit when they changed;
 *   .exr holds half RGB plus a float Z channel of eye-space depth;
 *   irisgl_save_frame and irisgl_set_output (which overrides the
 *   environment); a write failure warns once, naming the call, and leaves
 *   no file and no temporary file; IRISGL_FRAMES=N ends a program after N
 *   swaps; qread on an empty queue ends it after its frame is written;
 *   each kind of warning is printed once, routed to a handler if one is
 *   set, and counted; drawing before winopen warns and draws nothing.
 *
 * Cases that need a fresh process (the environment is read at start-up,
 * exit-time output, warnings not yet printed) run this program again as a
 * child: "test_output <mode> <dir>" (see child_main).
 */
#include "exr_read.h"
#include "glfix.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const Matrix IDENTITY = {
    { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 }
};

/* Frame i of the children is cleared to red 40 * (i + 1). */
static unsigned long frame_colour(int i)
{
    return 0xff000000UL | (unsigned long)(40 * (i + 1));
}

static const char *path_in(const char *dir, const char *name)
{
    static char buf[4][900];
    static int next;
    char *b = buf[next++ & 3];
    snprintf(b, sizeof buf[0], "%s/%s", dir, name);
    return b;
}

/* The red channel of pixel (x, y) of a PNG, or -1 if it cannot be read. */
static int png_red(const char *path, int x, int y)
{
    int w, h, r = -1;
    unsigned *px = test_read_png(path, &w, &h);
    if (px && x < w && y < h)
        r = (int)(px[(size_t)y * w + x] & 0xff);
    free(px);
    return r;
}

static char env_output[1000];

static const char *output_env(const char *dir, const char *name)
{
    snprintf(env_output, sizeof env_output, "IRISGL_OUTPUT=%s/%s", dir, name);
    return env_output;
}

/* ---- the children ------------------------------------------------------ */

static void child_window(int dbl)
{
    fx_open(16, 8, dbl);
}

static void child_frames(int n)
{
    child_window(1);
    for (int i = 0; i < n; i++) {
        cpack(frame_colour(i));
        clear();
        swapbuffers();
    }
}

static void print_warning(const char *msg, void *user)
{
    (void)user;
    printf("HANDLER %s\n", msg);
}

static int child_main(const char *mode, const char *dir)
{
    if (strcmp(mode, "double3") == 0) {
        child_frames(3);
        return 0;
    }
    if (strcmp(mode, "forever") == 0) {
        child_frames(1000);
        return 3;               /* IRISGL_FRAMES did not stop it */
    }
    if (strcmp(mode, "single-exit") == 0) {
        child_window(0);
        cpack(frame_colour(2));
        clear();
        return 0;               /* no gflush: exit writes the frame */
    }
    if (strcmp(mode, "override") == 0) {
        irisgl_set_output(path_in(dir, "b%d.png"));
        child_frames(1);
        return 0;
    }
    if (strcmp(mode, "override-off") == 0) {
        irisgl_set_output(NULL);
        child_frames(1);
        child_window(0);
        clear();
        return 0;
    }
    if (strcmp(mode, "qread") == 0) {
        short val;
        child_window(0);
        cpack(frame_colour(1));
        clear();
        qdevice(KEYBD);
        for (int i = 0; i < 100; i++)
            qread(&val);
        return 4;               /* qread never ended the program */
    }
    if (strcmp(mode, "close-fail") == 0 || strcmp(mode, "exit-fail") == 0 ||
        strcmp(mode, "gexit-fail") == 0) {
        long gid;
        child_window(0);
        gid = winget();
        cpack(frame_colour(0));
        clear();
        if (strcmp(mode, "close-fail") == 0)
            winclose(gid);
        else if (strcmp(mode, "gexit-fail") == 0)
            gexit();
        return 0;
    }
    if (strcmp(mode, "loop1000") == 0) {
        long before;
        child_window(0);
        /* 1000 empty-stack pops: one line on stderr. */
        for (int i = 0; i < 1000; i++)
            popmatrix();
        fflush(stderr);
        /* A handler gets the messages instead, and repeats are counted. */
        irisgl_set_warning_handler(print_warning, NULL);
        before = irisgl_warning_count();
        for (int i = 0; i < 1000; i++)
            pdr(1, 1, 0);
        printf("COUNTED %ld\n", irisgl_warning_count() - before);
        irisgl_set_warning_handler(NULL, NULL);
        for (int i = 0; i < 1000; i++)
            pclos();
        return 0;
    }
    if (strcmp(mode, "nowindow") == 0) {
        float v[3] = { 1, 1, 0 };
        irisgl_framebuffer fb;
        long drawn = 0;
        for (int i = 0; i < 1000; i++) {
            cpack(0xffffffffUL);
            clear();
            bgnpolygon();
            v3f(v);
            endpolygon();
            pmv(0, 0, 0);
            pdr(5, 0, 0);
            pclos();
            rectfi(0, 0, 5, 5);
            translate(1, 0, 0);
        }
        printf("FB %d\n", irisgl_get_framebuffer(&fb));
        fx_open(16, 8, 0);
        irisgl_get_framebuffer(&fb);
        for (long i = 0; i < (long)fb.width * fb.height; i++)
            drawn += (fb.front[i] & 0xffffffu) != 0;
        printf("DRAWN %ld\n", drawn);
        {
            /* The new window's matrix is its own default ortho2, whose
             * m[3][0] is -(w-1)/w: the translates did not reach it. */
            Matrix m;
            getmatrix(m);
            printf("TX %g\n", m[3][0] + 15.0 / 16.0);
        }
        return 0;
    }
    fprintf(stderr, "unknown child mode %s\n", mode);
    return 99;
}

/* ---- double and single buffering ----------------------------------------- */

static void doublebuffer_writes_each_swap(void)
{
    const char *dir = test_case_dir("output", "double");
    const char *env[] = { output_env(dir, "f%04d.png"), "IRISGL_FRAMES=",
                          NULL };
    char *out = NULL;
    int rc = test_run_self("double3", dir, env, &out);
    CHECK(rc == 0, "child exited %d: %s", rc, out);
    CHECK(strcmp(test_listing(dir), "f0000.png f0001.png f0002.png") == 0,
          "files: '%s', want f0000.png f0001.png f0002.png", test_listing(dir));
    /* Each file is the frame made visible by that swap. */
    for (int i = 0; i < 3; i++) {
        char name[32];
        snprintf(name, sizeof name, "f%04d.png", i);
        CHECK(png_red(path_in(dir, name), 3, 3) == 40 * (i + 1),
              "%s: red %d, want %d", name, png_red(path_in(dir, name), 3, 3),
              40 * (i + 1));
    }
    free(out);
}

static void singlebuffer_writes_at_exit(void)
{
    const char *dir = test_case_dir("output", "single-exit");
    const char *env[] = { output_env(dir, "s%d.png"), NULL };
    char *out = NULL;
    int rc = test_run_self("single-exit", dir, env, &out);
    CHECK(rc == 0, "child exited %d: %s", rc, out);
    CHECK(strcmp(test_listing(dir), "s0.png") == 0, "files: '%s', want s0.png",
          test_listing(dir));
    CHECK(png_red(path_in(dir, "s0.png"), 0, 0) == 120, "s0.png red %d",
          png_red(path_in(dir, "s0.png"), 0, 0));
    free(out);
}

static void singlebuffer_writes_at_gflush_winclose_gexit(void)
{
    const char *dir = test_case_dir("output", "single");
    char pattern[900];
    long gid;
    snprintf(pattern, sizeof pattern, "%s/s%%d.png", dir);
    irisgl_set_output(pattern);
    gid = fx_open(16, 8, 0);            /* fx_open clears: a change */
    cpack(frame_colour(0));
    clear();
    gflush();
    CHECK(strcmp(test_listing(dir), "s0.png") == 0, "after gflush: '%s'",
          test_listing(dir));
    CHECK(png_red(path_in(dir, "s0.png"), 1, 1) == 40, "s0 red %d",
          png_red(path_in(dir, "s0.png"), 1, 1));
    /* Nothing changed: no new frame. */
    gflush();
    finish();
    CHECK(strcmp(test_listing(dir), "s0.png") == 0, "unchanged frame written "
          "again: '%s'", test_listing(dir));
    /* finish writes a changed frame, winclose the last one. */
    cpack(frame_colour(1));
    clear();
    finish();
    cpack(frame_colour(2));
    clear();
    winclose(gid);
    CHECK(strcmp(test_listing(dir), "s0.png s1.png s2.png") == 0,
          "after finish and winclose: '%s'", test_listing(dir));
    CHECK(png_red(path_in(dir, "s1.png"), 1, 1) == 80 &&
              png_red(path_in(dir, "s2.png"), 1, 1) == 120,
          "s1 red %d (want 80), s2 red %d (want 120)",
          png_red(path_in(dir, "s1.png"), 1, 1),
          png_red(path_in(dir, "s2.png"), 1, 1));
    /* gexit writes too. */
    dir = test_case_dir("output", "single-gexit");
    snprintf(pattern, sizeof pattern, "%s/g.png", dir);
    irisgl_set_output(pattern);
    fx_open(16, 8, 0);
    cpack(frame_colour(3));
    clear();
    gexit();
    CHECK(png_red(path_in(dir, "g.png"), 1, 1) == 160, "gexit frame red %d",
          png_red(path_in(dir, "g.png"), 1, 1));
    /* Double-buffered windows are not written by gflush. */
    dir = test_case_dir("output", "double-gflush");
    snprintf(pattern, sizeof pattern, "%s/d%%d.png", dir);
    irisgl_set_output(pattern);
    gid = fx_open(16, 8, 1);
    clear();
    gflush();
    winclose(gid);
    CHECK(strcmp(test_listing(dir), "") == 0, "double-buffer gflush wrote "
          "'%s'", test_listing(dir));
    irisgl_set_output(NULL);
}

static void nothing_drawn_is_no_change(void)
{
    /* design.md: a single-buffered frame is written "if it changed since
     * the last write".  A polygon wholly outside the window changes no
     * pixel, so the next gflush writes nothing. */
    const char *dir = test_case_dir("output", "unchanged");
    char pattern[900];
    float v[3][2] = { { 100, 100 }, { 110, 100 }, { 110, 110 } };
    long gid;
    snprintf(pattern, sizeof pattern, "%s/u%%d.png", dir);
    irisgl_set_output(pattern);
    gid = fx_open(16, 8, 0);
    gflush();
    bgnpolygon();
    for (int i = 0; i < 3; i++)
        v2f(v[i]);
    endpolygon();
    CHECK(fx_count_not(0xff000000u) == 0, "the polygon drew something");
    gflush();
    CHECK(strcmp(test_listing(dir), "u0.png") == 0, "files '%s', want u0.png "
          "alone", test_listing(dir));
    irisgl_set_output(NULL);
    winclose(gid);
}

static void set_output_overrides_environment(void)
{
    const char *dir = test_case_dir("output", "override");
    const char *env[] = { output_env(dir, "a%d.png"), NULL };
    char *out = NULL;
    int rc = test_run_self("override", dir, env, &out);
    CHECK(rc == 0, "child exited %d: %s", rc, out);
    CHECK(strcmp(test_listing(dir), "b0.png") == 0, "files '%s', want b0.png",
          test_listing(dir));
    free(out);
    /* irisgl_set_output(NULL) turns the environment's output off. */
    dir = test_case_dir("output", "override-off");
    env[0] = output_env(dir, "a%d.png");
    rc = test_run_self("override-off", dir, env, &out);
    CHECK(rc == 0, "child exited %d: %s", rc, out);
    CHECK(strcmp(test_listing(dir), "") == 0, "files '%s', want none",
          test_listing(dir));
    free(out);
}

static void irisgl_frames_stops_the_program(void)
{
    const char *dir = test_case_dir("output", "frames");
    const char *env[] = { output_env(dir, "f%d.png"), "IRISGL_FRAMES=3",
                          NULL };
    char *out = NULL;
    int rc = test_run_self("forever", dir, env, &out);
    CHECK(rc == 0, "child exited %d, want 0 after 3 frames: %s", rc, out);
    CHECK(strcmp(test_listing(dir), "f0.png f1.png f2.png") == 0,
          "files '%s', want f0.png f1.png f2.png", test_listing(dir));
    CHECK(png_red(path_in(dir, "f2.png"), 0, 0) == 120, "last frame red %d",
          png_red(path_in(dir, "f2.png"), 0, 0));
    free(out);
}

static void qread_on_empty_queue_ends_the_program(void)
{
    const char *dir = test_case_dir("output", "qread");
    const char *env[] = { output_env(dir, "q.png"), NULL };
    char *out = NULL;
    int rc = test_run_self("qread", dir, env, &out);
    CHECK(rc == 0, "child exited %d, want 0: %s", rc, out);
    CHECK(strcmp(test_listing(dir), "q.png") == 0, "files '%s', want q.png",
          test_listing(dir));
    CHECK(png_red(path_in(dir, "q.png"), 2, 2) == 80, "frame red %d",
          png_red(path_in(dir, "q.png"), 2, 2));
    CHECK(test_count_lines(out, "irisgl: qread: ") == 1,
          "want one qread line, got: %s", out);
    free(out);
}

/* ---- EXR --------------------------------------------------------------- */

static void quad_at(double x0, double x1, double y0, double y1, double z)
{
    float v[4][3] = { { (float)x0, (float)y0, (float)z },
                      { (float)x1, (float)y0, (float)z },
                      { (float)x1, (float)y1, (float)z },
                      { (float)x0, (float)y1, (float)z } };
    bgnpolygon();
    for (int i = 0; i < 4; i++)
        v3f(v[i]);
    endpolygon();
}

static void exr_depth_and_colours_match_png(void)
{
    const char *dir = test_case_dir("output", "exr");
    const int W = 64, H = 48;
    struct test_exr img;
    char err[256];
    int pw, ph;
    unsigned *png;
    long gid = fx_open(W, H, 0);
    float floor_v[4][3] = { { -8, -1, -1.2f }, { 8, -1, -1.2f },
                            { 8, -1, -60 }, { -8, -1, -60 } };
    unsigned long floor_c[4] = { 0xff102030UL, 0xff405060UL, 0xffa0b0c0UL,
                                 0xff706050UL };
    mmode(MVIEWING);
    perspective(600, (float)W / H, 1, 100);
    loadmatrix(IDENTITY);
    zbuffer(TRUE);
    zclear();
    /* A Gouraud floor y = -1 from z = -1.2 to -60, a near square at
     * eye depth 5 (left) and a far one at depth 20 (right). */
    bgnpolygon();
    for (int i = 0; i < 4; i++) {
        cpack(floor_c[i]);
        v3f(floor_v[i]);
    }
    endpolygon();
    cpack(0xff2080e0UL);
    quad_at(-1.5, -0.5, -0.5, 0.5, -5);
    cpack(0xffe08020UL);
    quad_at(2, 6, -2, 2, -20);
    CHECK(irisgl_save_frame(path_in(dir, "f.exr")) == 0, "save .exr failed");
    CHECK(irisgl_save_frame(path_in(dir, "f.png")) == 0, "save .png failed");
    CHECK(strcmp(test_listing(dir), "f.exr f.png") == 0, "files '%s'",
          test_listing(dir));
    memset(&img, 0, sizeof img);
    if (test_read_exr(path_in(dir, "f.exr"), &img, err, sizeof err) != 0) {
        CHECK(0, "reading f.exr: %s", err);
        winclose(gid);
        return;
    }
    png = test_read_png(path_in(dir, "f.png"), &pw, &ph);
    CHECK(img.width == W && img.height == H && png && pw == W && ph == H,
          "sizes: exr %dx%d png %dx%d", img.width, img.height, pw, ph);
    CHECK(img.z != NULL && strstr(img.channels, "Z:float") &&
              strstr(img.channels, "R:half") && strstr(img.channels, "G:half")
              && strstr(img.channels, "B:half"),
          "channels '%s', want half R G B and float Z", img.channels);
    if (img.z && png && img.width == W && img.height == H && pw == W &&
        ph == H) {
        /* NDC x = (cot 30 / aspect) x / depth = 1.299 x / depth: the near
         * square covers window x 19.5..27.8, the far one 36.2..44.5, both
         * rows 20..28; the floor covers rows 0..23. */
        float znear = img.z[24 * W + 22], zfar = img.z[24 * W + 41];
        float zback = img.z[(H - 1) * W + 1];
        long bad = 0, worst_at = -1;
        double worst = 0;
        int increasing = 1;
        CHECK_NEAR(znear, 5, 0.01, "Z of the square at depth 5");
        CHECK_NEAR(zfar, 20, 0.05, "Z of the square at depth 20");
        CHECK_NEAR(zback, 100, 0.5, "Z where nothing was drawn (far plane)");
        /* Up the floor (rows 1..20 of column 5) depth grows. */
        for (int y = 1; y < 20; y++)
            if (!(img.z[(size_t)(y + 1) * W + 5] > img.z[(size_t)y * W + 5]))
                increasing = 0;
        CHECK(increasing && img.z[1 * W + 5] > 1 && img.z[20 * W + 5] < 60,
              "floor depth not increasing up the screen: row 1 %g, row 20 %g",
              img.z[1 * W + 5], img.z[20 * W + 5]);
        /* Every colour the sRGB decode of the PNG's, within half
         * quantisation (the EXR holds scene-linear light). */
        for (long i = 0; i < (long)W * H; i++) {
            for (int k = 0; k < 3; k++) {
                double d = fabs(img.rgba[4 * i + k] -
                                test_srgb_linear((png[i] >> (8 * k)) & 0xff));
                if (d > 1.0 / 2048) {
                    bad++;
                    if (d > worst) {
                        worst = d;
                        worst_at = i;
                    }
                }
            }
        }
        CHECK(bad == 0, "%ld channels differ from the PNG by more than "
              "0.5/255 (worst %g at pixel %ld)", bad, worst, worst_at);
        CHECK(fx_distinct(0, 0, 63, 10, NULL) > 10,
              "the floor is not shaded: the colour check proves little");
    }
    free(png);
    test_exr_free(&img);
    winclose(gid);
}

/* ---- irisgl_save_frame and write failures ------------------------------- */

static void save_frame_writes_the_visible_frame(void)
{
    const char *dir = test_case_dir("output", "save");
    long gid = fx_open(16, 8, 1);
    cpack(frame_colour(4));             /* back buffer: not visible yet */
    clear();
    CHECK(irisgl_save_frame(path_in(dir, "before.png")) == 0, "save failed");
    swapbuffers();
    CHECK(irisgl_save_frame(path_in(dir, "after.png")) == 0, "save failed");
    CHECK(png_red(path_in(dir, "before.png"), 1, 1) == 0 &&
              png_red(path_in(dir, "after.png"), 1, 1) == 200,
          "before swap red %d (want 0), after red %d (want 200)",
          png_red(path_in(dir, "before.png"), 1, 1),
          png_red(path_in(dir, "after.png"), 1, 1));
    fx_warn_begin();
    CHECK(irisgl_save_frame(path_in(dir, "no/such/dir/x.png")) == -1,
          "save into a missing directory did not fail");
    CHECK(fx_warn_lines() == 1 && strncmp(fx_warn_msg(0),
                                          "irisgl: irisgl_save_frame: ",
                                          27) == 0,
          "%d warnings ('%s'), want one naming irisgl_save_frame",
          fx_warn_lines(), fx_warn_msg(0));
    CHECK(irisgl_save_frame(path_in(dir, "x.bmp")) == -1,
          "an unknown extension did not fail");
    fx_warn_end();
    CHECK(strcmp(test_listing(dir), "after.png before.png") == 0,
          "files '%s'", test_listing(dir));
    winclose(gid);
}

static void write_failure_warns_once_leaves_nothing(void)
{
    const char *dir = test_case_dir("output", "fail");
    char pattern[900];
    long gid, before;
    /* The target name is a directory: the temporary file is made, the
     * rename fails, and it must be removed. */
    mkdir(path_in(dir, "f0.png"), 0777);
    mkdir(path_in(dir, "f1.png"), 0777);
    snprintf(pattern, sizeof pattern, "%s/f%%d.png", dir);
    irisgl_set_output(pattern);
    gid = fx_open(16, 8, 1);
    fx_warn_begin();
    before = irisgl_warning_count();
    swapbuffers();
    swapbuffers();
    CHECK(fx_warn_lines() == 1 && strncmp(fx_warn_msg(0),
                                          "irisgl: swapbuffers: ", 21) == 0,
          "%d warnings ('%s'), want one naming swapbuffers", fx_warn_lines(),
          fx_warn_msg(0));
    CHECK(strstr(fx_warn_msg(0), "f0.png") != NULL,
          "the message does not name the file: '%s'", fx_warn_msg(0));
    CHECK(irisgl_warning_count() - before == 2, "count grew by %ld, want 2",
          irisgl_warning_count() - before);
    CHECK(strcmp(test_listing(dir), "f0.png f1.png") == 0,
          "directory holds '%s', want only the two directories",
          test_listing(dir));
    CHECK(strcmp(test_listing(path_in(dir, "f0.png")), "") == 0,
          "something was written inside f0.png/: '%s'",
          test_listing(path_in(dir, "f0.png")));
    /* An unwritable place: a directory that does not exist. */
    snprintf(pattern, sizeof pattern, "%s/missing/f%%d.png", dir);
    irisgl_set_output(pattern);
    swapbuffers();
    CHECK(strcmp(test_listing(dir), "f0.png f1.png") == 0,
          "directory holds '%s'", test_listing(dir));
    /* A directory without write permission (root writes anyway, so only
     * for other users). */
    if (geteuid() != 0) {
        const char *ro = path_in(dir, "ro");
        mkdir(ro, 0555);
        snprintf(pattern, sizeof pattern, "%s/f%%d.png", ro);
        irisgl_set_output(pattern);
        swapbuffers();
        CHECK(strcmp(test_listing(ro), "") == 0, "read-only directory holds "
              "'%s'", test_listing(ro));
        chmod(ro, 0755);
    }
    fx_warn_end();
    irisgl_set_output(NULL);
    winclose(gid);
}

static void exit_time_write_failure_names_its_call(void)
{
    /* A single-buffered window written by winclose, gexit or at exit into
     * a path that cannot be written: one line, naming the call that did
     * the writing; then, no frame at all having been written, one line
     * saying so and exit status 1, so that the failure is not silent. */
    const struct { const char *mode, *call; } cases[] = {
        { "close-fail", "irisgl: winclose: " },
        { "gexit-fail", "irisgl: gexit: " },
        { "exit-fail", "irisgl: exit: " },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const char *dir = test_case_dir("output", cases[i].mode);
        const char *env[] = { output_env(dir, "missing/f.png"), NULL };
        char *out = NULL;
        int rc = test_run_self(cases[i].mode, dir, env, &out);
        CHECK(rc == 1, "%s: child exited %d, want 1", cases[i].mode, rc);
        CHECK(test_count_lines(out, "irisgl: ") == 2 &&
                  test_count_lines(out, "cannot write") == 1 &&
                  test_count_lines(out, "irisgl: exit: no frame could be "
                                      "written (1 failed)") == 1,
              "%s: want one 'cannot write' line and the summary, got: %s",
              cases[i].mode, out);
        CHECK(strncmp(out, cases[i].call, strlen(cases[i].call)) == 0,
              "%s: the first line does not start with '%s': %s",
              cases[i].mode, cases[i].call, out);
        CHECK(strcmp(test_listing(dir), "") == 0, "%s: left '%s'",
              cases[i].mode, test_listing(dir));
        free(out);
    }
}

/* ---- the warnings funnel -------------------------------------------------- */

static void each_warning_printed_once(void)
{
    const char *dir = test_case_dir("output", "loop");
    const char *env[] = { "IRISGL_OUTPUT=", "IRISGL_QUIET=1", NULL };
    char *out = NULL;
    int rc = test_run_self("loop1000", dir, env, &out);
    CHECK(rc == 0, "child exited %d", rc);
    /* 1000 empty pops: one stderr line naming popmatrix. */
    CHECK(test_count_lines(out, "irisgl: popmatrix: ") == 1,
          "popmatrix lines: %d in: %s",
          test_count_lines(out, "irisgl: popmatrix: "), out);
    /* The handler got "irisgl: pdr: ..." once, nothing went to stderr,
     * and all 1000 were counted. */
    CHECK(test_count_lines(out, "HANDLER irisgl: pdr: ") == 1 &&
              test_count_lines(out, "pdr") == 1,
          "pdr lines: handler %d, all %d in: %s",
          test_count_lines(out, "HANDLER irisgl: pdr: "),
          test_count_lines(out, "pdr"), out);
    CHECK(test_count_lines(out, "COUNTED 1000") == 1, "count line missing: %s",
          out);
    /* After the handler is removed, warnings go to stderr again. */
    CHECK(test_count_lines(out, "irisgl: pclos: ") == 1,
          "pclos lines: %d in: %s", test_count_lines(out, "irisgl: pclos: "),
          out);
    CHECK(test_count_lines(out, "irisgl:") == 3, "%d irisgl lines, want 3: %s",
          test_count_lines(out, "irisgl:"), out);
    free(out);
}

static void drawing_before_winopen_warns_does_nothing(void)
{
    const char *calls[] = { "cpack", "clear", "bgnpolygon", "v3f",
                            "endpolygon", "pmv", "pdr", "pclos", "rectfi",
                            "translate" };
    const char *dir = test_case_dir("output", "nowindow");
    const char *env[] = { "IRISGL_OUTPUT=", "IRISGL_QUIET=1", NULL };
    char *out = NULL;
    int rc = test_run_self("nowindow", dir, env, &out);
    CHECK(rc == 0, "child exited %d: %s", rc, out);
    CHECK(test_count_lines(out, "FB -1") == 1, "irisgl_get_framebuffer "
          "without a window did not fail: %s", out);
    CHECK(test_count_lines(out, "DRAWN 0") == 1 && test_count_lines(out, "TX 0")
          == 1, "something was kept for the window opened later: %s", out);
    for (size_t i = 0; i < sizeof calls / sizeof calls[0]; i++) {
        char want[64];
        /* rectfi may report as rectf, the call it is a form of. */
        snprintf(want, sizeof want, "irisgl: %s: ",
                 strcmp(calls[i], "rectfi") == 0 ? "rectf" : calls[i]);
        CHECK(test_count_lines(out, want) == 1,
              "%d lines starting '%s' (want 1)", test_count_lines(out, want),
              want);
    }
    CHECK(test_count_lines(out, "no window") == test_count_lines(out, "irisgl:")
          && test_count_lines(out, "irisgl:") <= 12,
          "%d warning lines for 10 calls x 1000: %s",
          test_count_lines(out, "irisgl:"), out);
    free(out);
}

int main(int argc, char **argv)
{
    if (argc >= 2)
        return child_main(argv[1], argc >= 3 ? argv[2] : "");
    /* The cases set the output themselves (children inherit this). */
    unsetenv("IRISGL_OUTPUT");
    unsetenv("IRISGL_FRAMES");
    TEST_RUN(doublebuffer_writes_each_swap);
    TEST_RUN(singlebuffer_writes_at_exit);
    TEST_RUN(singlebuffer_writes_at_gflush_winclose_gexit);
    TEST_RUN(nothing_drawn_is_no_change);
    TEST_RUN(set_output_overrides_environment);
    TEST_RUN(irisgl_frames_stops_the_program);
    TEST_RUN(qread_on_empty_queue_ends_the_program);
    TEST_RUN(exr_depth_and_colours_match_png);
    TEST_RUN(save_frame_writes_the_visible_frame);
    TEST_RUN(write_failure_warns_once_leaves_nothing);
    TEST_RUN(exit_time_write_failure_names_its_call);
    TEST_RUN(each_warning_printed_once);
    TEST_RUN(drawing_before_winopen_warns_does_nothing);
    return test_finish();
}
