/* SPDX-License-Identifier: MIT */
/*
 * test_image_files.c - the image-output stage (lib/image*.c): PNG and EXR
 * round trips, orientation, the atomic replace and its failure modes, the
 * size guards, and the float-to-half conversion.
 *
 * Every case works in its own directory under $BUILD/test/image/, so
 * "no temporary file left behind" can be checked by listing it.
 *
 * This program: file names, the atomic replace and its failure modes,
 * the size guards and the messages.
 */
#include "exr_read.h"
#include "glfix.h"
#include "harness.h"
#include "image.h"

#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <openexr.h>
#include <png.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include "image_help.h"

/* Noise compresses badly: a file of it is near its raw size. */
static uint32_t *noise_pixels(int w, int h)
{
    uint32_t *p = malloc((size_t)w * (size_t)h * sizeof *p);
    uint32_t s = 12345;
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
        s = s * 1664525u + 1013904223u;
        p[i] = s;
    }
    return p;
}

/* Writes img to path, expecting failure with exactly the message
 * "cannot write <path>: <strerror(e)>". */
static void expect_errno(const char *path, const struct igl_image *img, int e)
{
    char err[256] = "", want[900];
    CHECK(igl_image_write(path, img, err, sizeof err) == -1,
          "writing %s succeeded", path);
    snprintf(want, sizeof want, "cannot write %s: %s", path, strerror(e));
    CHECK(strcmp(err, want) == 0, "message \"%s\", want \"%s\"", err, want);
}

static void extensions_are_case_insensitive(void)
{
    const char *d = im_case_dir("ext_case");
    uint32_t *px = im_pattern(9, 7, 1);
    struct igl_image img = {9, 7, px, 0, NULL};
    char err[256];
    unsigned w, h;
    int depth, ctype;
    struct test_exr back;

    CHECK(igl_image_write(im_join(d, "up.PNG"), &img, err, sizeof err) == 0,
          "%s", err);
    CHECK(im_png_header(im_join(d, "up.PNG"), &w, &h, &depth, &ctype),
          ".PNG did not give a PNG");
    CHECK(igl_image_write(im_join(d, "mixed.Exr"), &img, err, sizeof err) == 0,
          "%s", err);
    CHECK(test_read_exr(im_join(d, "mixed.Exr"), &back, err, sizeof err) == 0,
          ".Exr did not give an EXR: %s", err);
    test_exr_free(&back);
    /* Only the last extension counts. */
    CHECK(igl_image_write(im_join(d, "x.png.exr"), &img, err, sizeof err) == 0,
          "%s", err);
    CHECK(test_read_exr(im_join(d, "x.png.exr"), &back, err, sizeof err) == 0,
          "x.png.exr is not an EXR: %s", err);
    test_exr_free(&back);
    CHECK_DIR_HOLDS(d, "mixed.Exr up.PNG x.png.exr");
    free(px);
}

static void unknown_extension_rejected(void)
{
    const char *d = im_case_dir("ext_bad");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};
    const char *names[] = {"x.jpg", "noext", "x.png.bak", "x.", "x.pngx"};
    char err[256], want[600];

    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        const char *p = im_join(d, names[i]);
        err[0] = 0;
        CHECK(igl_image_write(p, &img, err, sizeof err) == -1,
              "%s accepted", names[i]);
        snprintf(want, sizeof want,
                 "cannot write %s: unknown image format (the name must end "
                 "in .png or .exr)",
                 p);
        CHECK(strcmp(err, want) == 0, "message \"%s\"", err);
    }
    /* A dot in a directory name is not an extension. */
    CHECK(igl_image_write(im_join(d, "dir.png/frame"), &img, err, sizeof err) ==
              -1,
          "dir.png/frame accepted");
    CHECK(strstr(err, "unknown image format") != NULL, "message \"%s\"", err);
    CHECK(igl_image_write("", &img, err, sizeof err) == -1, "\"\" accepted");
    CHECK(igl_image_write(NULL, &img, err, sizeof err) == -1, "NULL accepted");
    CHECK_DIR_HOLDS(d, "");
}

static void missing_directory_fails_cleanly(void)
{
    const char *d = im_case_dir("missing_dir");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};

    expect_errno(im_join(d, "nope/x.png"), &img, ENOENT);
    expect_errno(im_join(d, "nope/x.exr"), &img, ENOENT);
    CHECK_DIR_HOLDS(d, "");
}

static void unwritable_paths_fail_cleanly(void)
{
    const char *d = im_case_dir("unwritable");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};
    FILE *f;

    /* A regular file where a directory should be. */
    f = fopen(im_join(d, "plain"), "w");
    if (f)
        fclose(f);
    expect_errno(im_join(d, "plain/x.png"), &img, ENOTDIR);

    /* The target is a directory: the temporary file is written, the
     * rename fails, and the temporary file must go. */
    mkdir(im_join(d, "isdir.png"), 0777);
    expect_errno(im_join(d, "isdir.png"), &img, EISDIR);
    CHECK_DIR_HOLDS(d, "isdir.png plain");
    CHECK(strcmp(test_listing(im_join(d, "isdir.png")), "") == 0,
          "isdir.png holds: %s", test_listing(im_join(d, "isdir.png")));

    /* A read-only directory (root ignores the mode, so only as a user). */
    if (geteuid() != 0) {
        mkdir(im_join(d, "ro"), 0555);
        expect_errno(im_join(d, "ro/x.exr"), &img, EACCES);
        CHECK(strcmp(test_listing(im_join(d, "ro")), "") == 0, "ro holds: %s",
              test_listing(im_join(d, "ro")));
        chmod(im_join(d, "ro"), 0755);
    } else {
        test_note("running as root: read-only directory case skipped");
    }
}

/* A write that fails half way (the file size limit stands in for a full
 * disk) must leave the old file as it was and no temporary file. */
static void failed_write_keeps_existing_file(void)
{
    const char *d = im_case_dir("keep");
    const int w = 256, h = 256;
    uint32_t *px = noise_pixels(w, h);
    float *z = im_depth_pattern(w, h);
    struct igl_image img = {w, h, px, 1, z};
    const char *names[] = {"keep.png", "keep.exr"};
    struct rlimit old, lim;
    void (*old_handler)(int);

    getrlimit(RLIMIT_FSIZE, &old);
    for (int i = 0; i < 2; i++) {
        const char *p = im_join(d, names[i]);
        size_t len = 0;
        char *before, *after;
        FILE *f = fopen(p, "w");
        fputs("the previous frame\n", f);
        fclose(f);
        before = test_slurp(p, &len);

        lim = old;
        lim.rlim_cur = 20000; /* far below 256*256*4 bytes of noise */
        old_handler = signal(SIGXFSZ, SIG_IGN);
        setrlimit(RLIMIT_FSIZE, &lim);
        expect_errno(p, &img, EFBIG);
        setrlimit(RLIMIT_FSIZE, &old);
        signal(SIGXFSZ, old_handler);
        after = test_slurp(p, NULL);
        CHECK(before && after && strcmp(before, after) == 0,
              "%s was changed", names[i]);
        free(before);
        free(after);
    }
    CHECK_DIR_HOLDS(d, "keep.exr keep.png");

    /* And a successful write does replace it. */
    {
        char err[256];
        unsigned pw, ph;
        int depth, ctype;
        struct test_exr back;
        CHECK(igl_image_write(im_join(d, "keep.png"), &img, err,
                              sizeof err) == 0, "%s", err);
        CHECK(im_png_header(im_join(d, "keep.png"), &pw, &ph, &depth, &ctype) &&
                  pw == (unsigned)w,
              "keep.png not replaced");
        CHECK(igl_image_write(im_join(d, "keep.exr"), &img, err,
                              sizeof err) == 0, "%s", err);
        CHECK(test_read_exr(im_join(d, "keep.exr"), &back, err,
                            sizeof err) == 0, "keep.exr not replaced: %s", err);
        test_exr_free(&back);
    }
    free(px);
    free(z);
}

static void long_name_uses_short_temp_name(void)
{
    /* A 255-byte name leaves no room for ".<name>.XXXXXX": the temporary
     * file must fall back to a short name, and still vanish. */
    const char *d = im_case_dir("long_name");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};
    char name[256], err[256];

    memset(name, 'n', 251);
    memcpy(name + 251, ".png", 5);
    CHECK(igl_image_write(im_join(d, name), &img, err, sizeof err) == 0, "%s",
          err);
    CHECK_DIR_HOLDS(d, name);
}

static void new_file_mode_follows_umask(void)
{
    const char *d = im_case_dir("mode");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};
    const mode_t masks[] = {022, 027, 0};
    char err[256];
    mode_t old = umask(022);

    for (int i = 0; i < 3; i++) {
        struct stat st;
        const char *p = im_join(d, i == 1 ? "m.exr" : "m.png");
        umask(masks[i]);
        CHECK(igl_image_write(p, &img, err, sizeof err) == 0, "%s", err);
        CHECK(stat(p, &st) == 0 && (st.st_mode & 0777) == (0666 & ~masks[i]),
              "umask %03o: mode %03o, want %03o", (unsigned)masks[i],
              (unsigned)(st.st_mode & 0777), (unsigned)(0666 & ~masks[i]));
    }
    umask(old);
}

static void bad_sizes_rejected(void)
{
    const char *d = im_case_dir("sizes");
    uint32_t px[4] = {0};
    const struct {
        int w, h;
    } bad[] = {{0, 5},       {5, 0},          {-1, 5},         {5, -3},
               {65537, 1},   {1, 65537},      {65536, 4097},   {INT_MAX, 1},
               {INT_MAX, INT_MAX}, {INT_MIN, INT_MIN}};
    char err[256], sample[256] = "";
    const char *exts[] = {"s.png", "s.exr"};

    for (int e = 0; e < 2; e++) {
        const char *p = im_join(d, exts[e]);
        for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
            struct igl_image img = {bad[i].w, bad[i].h, px, 0, NULL};
            err[0] = 0;
            CHECK(igl_image_write(p, &img, err, sizeof err) == -1,
                  "%dx%d accepted", bad[i].w, bad[i].h);
            CHECK(strncmp(err, "cannot write ", 13) == 0 &&
                      strstr(err, p) != NULL,
                  "%dx%d: message \"%s\"", bad[i].w, bad[i].h, err);
            if (bad[i].w == 65536)
                snprintf(sample, sizeof sample, "%s", err);
        }
        {
            struct igl_image img = {2, 2, NULL, 0, NULL};
            CHECK(igl_image_write(p, &img, err, sizeof err) == -1,
                  "NULL pixels accepted");
            CHECK(strstr(err, "no pixels") != NULL, "message \"%s\"", err);
            CHECK(igl_image_write(p, NULL, err, sizeof err) == -1,
                  "NULL image accepted");
        }
    }
    test_note("e.g. %s", sample);
    CHECK_DIR_HOLDS(d, "");
}

static void tiny_and_wide_images(void)
{
    const char *d = im_case_dir("shapes");
    im_png_roundtrip(im_join(d, "one.png"), 1, 1, 0);
    im_png_roundtrip(im_join(d, "one_a.png"), 1, 1, 1);
    im_exr_roundtrip(im_join(d, "one.exr"), 1, 1, 0, 1);
    im_png_roundtrip(im_join(d, "wide.png"), 4096, 3, 0);
    im_exr_roundtrip(im_join(d, "wide.exr"), 4096, 3, 1, 1);
    im_png_roundtrip(im_join(d, "tall.png"), 2, 1500, 1);
    im_exr_roundtrip(im_join(d, "tall.exr"), 3, 1500, 0, 1);
}

static void full_screen_frame(void)
{
    /* The IRIS-4D/70G's 1280x1024, as the renderer will write it. */
    const char *d = im_case_dir("screen");
    im_png_roundtrip(im_join(d, "screen.png"), 1280, 1024, 0);
    im_exr_roundtrip(im_join(d, "screen.exr"), 1280, 1024, 0, 1);
}

static void messages_are_one_bounded_line(void)
{
    const char *d = im_case_dir("messages");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};
    char small[12], err[256];

    memset(small, 'x', sizeof small);
    CHECK(igl_image_write(im_join(d, "a.gif"), &img, small, sizeof small) == -1,
          "a.gif accepted");
    CHECK(memchr(small, 0, sizeof small) != NULL &&
              strcmp(small, "cannot writ") == 0,
          "truncated message \"%.12s\"", small);
    CHECK(igl_image_write(im_join(d, "a.gif"), &img, NULL, 0) == -1,
          "NULL err: a.gif accepted");
    CHECK(igl_image_write(im_join(d, "line\nbreak/a.png"), &img, err,
                          sizeof err) == -1,
          "write succeeded");
    CHECK(strchr(err, '\n') == NULL && strstr(err, "line?break"),
          "message \"%s\"", err);
}

int main(void)
{
    im_setup();
    TEST_RUN(extensions_are_case_insensitive);
    TEST_RUN(unknown_extension_rejected);
    TEST_RUN(missing_directory_fails_cleanly);
    TEST_RUN(unwritable_paths_fail_cleanly);
    TEST_RUN(failed_write_keeps_existing_file);
    TEST_RUN(long_name_uses_short_temp_name);
    TEST_RUN(new_file_mode_follows_umask);
    TEST_RUN(bad_sizes_rejected);
    TEST_RUN(tiny_and_wide_images);
    TEST_RUN(full_screen_frame);
    TEST_RUN(messages_are_one_bounded_line);
    return test_finish();
}
