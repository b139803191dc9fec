/* SPDX-License-Identifier: MIT */
/*
 * test_image.c - the image-output stage (lib/image*.c): PNG and EXR round
 * trips, orientation, the atomic replace and its failure modes, the size
 * guards, and the float-to-half conversion.
 *
 * Every case works in its own directory under $BUILD/test/image/, so
 * "no temporary file left behind" can be checked by listing it.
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

/* --- helpers -------------------------------------------------------- */

static char base_dir[512];

/* A fresh, empty directory for one case: $BUILD/test/image/<name>. */
static const char *case_dir(const char *name)
{
    static char dir[600];
    char cmd[1400];
    snprintf(dir, sizeof dir, "%s/%s", base_dir, name);
    snprintf(cmd, sizeof cmd, "chmod -R u+w '%s' 2>/dev/null; rm -rf '%s'",
             dir, dir);
    test_capture(cmd, NULL);
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
    test_capture(cmd, NULL);
    return dir;
}

static const char *join(const char *dir, const char *name)
{
    static char buf[4][800];
    static int next;
    char *b = buf[next++ & 3];
    snprintf(b, sizeof buf[0], "%s/%s", dir, name);
    return b;
}

/* The case's directory holds exactly want (sorted, space separated). */
#define CHECK_DIR_HOLDS(dir, want)                                         \
    CHECK(strcmp(test_listing(dir), (want)) == 0, "directory holds: %s",     \
          test_listing(dir))

/* A deterministic test pattern: every channel varies with x and y, so a
 * flip, a transpose or a channel swap all show.  Alpha is set too. */
static uint32_t *pattern(int w, int h, uint32_t seed)
{
    uint32_t *p = malloc((size_t)w * (size_t)h * sizeof *p);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint32_t r = (uint32_t)(x * 255 / (w > 1 ? w - 1 : 1));
            uint32_t g = (uint32_t)(y * 255 / (h > 1 ? h - 1 : 1));
            uint32_t b = (uint32_t)(x * 7 + y * 13 + seed) & 0xff;
            uint32_t a = (uint32_t)(x * 3 + y * 5 + seed * 11) & 0xff;
            p[(size_t)y * w + x] = r | g << 8 | b << 16 | a << 24;
        }
    return p;
}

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

static float *depth_pattern(int w, int h)
{
    float *z = malloc((size_t)w * (size_t)h * sizeof *z);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            z[(size_t)y * w + x] = -1.0f - 0.37f * (float)x -
                                   0.0131f * (float)(y * y) + 1e-7f * (float)x;
    /* Values a far plane or a careless caller might hand over. */
    z[0] = 1e30f;
    if ((size_t)w * (size_t)h > 2)
        z[1] = -0.0f;
    return z;
}

/* The PNG's IHDR fields, straight from the bytes. */
static int png_header(const char *path, unsigned *w, unsigned *h, int *depth,
                      int *ctype)
{
    size_t len;
    unsigned char *b = (unsigned char *)test_slurp(path, &len);
    int ok = b && len > 33 && memcmp(b, "\x89PNG\r\n\x1a\n", 8) == 0 &&
             memcmp(b + 12, "IHDR", 4) == 0;
    if (ok) {
        *w = (unsigned)b[16] << 24 | (unsigned)b[17] << 16 |
             (unsigned)b[18] << 8 | b[19];
        *h = (unsigned)b[20] << 24 | (unsigned)b[21] << 16 |
             (unsigned)b[22] << 8 | b[23];
        *depth = b[24];
        *ctype = b[25];
    }
    free(b);
    return ok;
}

/* The PNG's first row as stored (the top of the picture), as 0xAABBGGRR:
 * independent of the harness's flip, to pin the orientation. */
static int png_top_row(const char *path, uint32_t *row, int w)
{
    png_image im;
    unsigned char *buf;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&im, path))
        return 0;
    im.format = PNG_FORMAT_RGBA;
    buf = malloc(PNG_IMAGE_SIZE(im));
    if (!buf || (int)im.width != w ||
        !png_image_finish_read(&im, NULL, buf, 0, NULL)) {
        free(buf);
        png_image_free(&im);
        return 0;
    }
    for (int x = 0; x < w; x++)
        row[x] = buf[x * 4] | (uint32_t)buf[x * 4 + 1] << 8 |
                 (uint32_t)buf[x * 4 + 2] << 16 |
                 (uint32_t)buf[x * 4 + 3] << 24;
    free(buf);
    return 1;
}

/* The R channel of the EXR's line 0 (the top by the EXR spec), decoded
 * here rather than through test_read_exr so that the writer's and the
 * reader's flips cannot cancel out unnoticed. */
static int exr_top_red(const char *path, float *out, int w)
{
    exr_context_t ctx = NULL;
    exr_chunk_info_t ci;
    exr_decode_pipeline_t dec;
    uint16_t *buf = NULL;
    int ok = 0;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;

    memset(&dec, 0, sizeof dec);
    if (exr_start_read(&ctx, path, &init) != EXR_ERR_SUCCESS)
        return 0;
    if (exr_read_scanline_chunk_info(ctx, 0, 0, &ci) == EXR_ERR_SUCCESS &&
        exr_decoding_initialize(ctx, 0, &ci, &dec) == EXR_ERR_SUCCESS) {
        buf = calloc((size_t)w * (size_t)ci.height, 2);
        for (int c = 0; c < dec.channel_count; c++) {
            exr_coding_channel_info_t *ch = &dec.channels[c];
            ch->decode_to_ptr = NULL;
            if (strcmp(ch->channel_name, "R") == 0) {
                ch->user_bytes_per_element = 2;
                ch->user_data_type = EXR_PIXEL_HALF;
                ch->user_pixel_stride = 2;
                ch->user_line_stride = 2 * w;
                ch->decode_to_ptr = (uint8_t *)buf;
            }
        }
        if (buf &&
            exr_decoding_choose_default_routines(ctx, 0, &dec) ==
                EXR_ERR_SUCCESS &&
            exr_decoding_run(ctx, 0, &dec) == EXR_ERR_SUCCESS) {
            for (int x = 0; x < w; x++)
                out[x] = test_half_to_float(buf[x]);
            ok = 1;
        }
        exr_decoding_destroy(ctx, &dec);
    }
    free(buf);
    exr_finish(&ctx);
    return ok;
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

/* Writes, reads back with the harness and compares exactly (alpha forced
 * opaque for RGB files). */
static void png_roundtrip(const char *path, int w, int h, int has_alpha)
{
    uint32_t *px = pattern(w, h, (uint32_t)w);
    struct igl_image img = {w, h, px, has_alpha, NULL};
    char err[256] = "";
    int rw = 0, rh = 0;
    unsigned *back;
    unsigned hw, hh;
    int depth, ctype;

    CHECK(igl_image_write(path, &img, err, sizeof err) == 0,
          "write %s failed: %s", path, err);
    CHECK(png_header(path, &hw, &hh, &depth, &ctype), "%s: no IHDR", path);
    CHECK(hw == (unsigned)w && hh == (unsigned)h, "IHDR %ux%u, want %dx%d", hw,
          hh, w, h);
    CHECK(depth == 8, "bit depth %d, want 8", depth);
    CHECK(ctype == (has_alpha ? 6 : 2), "colour type %d, want %d", ctype,
          has_alpha ? 6 : 2);
    back = test_read_png(path, &rw, &rh);
    CHECK(back && rw == w && rh == h, "read back %s: %dx%d", path, rw, rh);
    if (back && rw == w && rh == h) {
        long bad = 0;
        for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
            uint32_t want = has_alpha ? px[i] : px[i] | 0xff000000u;
            if (back[i] != want && bad++ < 3)
                test_note("pixel %zu: got %08x, want %08x", i, back[i], want);
        }
        CHECK(bad == 0, "%ld of %d pixels differ", bad, w * h);
    }
    /* Orientation, without the harness's flip: the file's first row is
     * the framebuffer's top row, h - 1. */
    {
        uint32_t *top = malloc((size_t)w * sizeof *top);
        int ok = png_top_row(path, top, w);
        CHECK(ok, "cannot decode %s", path);
        for (int x = 0; ok && x < w; x++) {
            uint32_t want = px[(size_t)(h - 1) * w + x];
            if (!has_alpha)
                want |= 0xff000000u;
            if (top[x] != want) {
                test_fail(__FILE__, __LINE__,
                          "top row x=%d: got %08x, want framebuffer row %d "
                          "%08x",
                          x, top[x], h - 1, want);
                break;
            }
        }
        free(top);
    }
    free(back);
    free(px);
}

/* Writes an EXR and checks it: channel list and types, ZIP, colour within
 * half quantisation of the sRGB decode of value/255 (scene-linear) and
 * equal to the nearest half, alpha (value/255),
 * Z bit-exact, orientation.  Returns the largest colour error seen. */
static double exr_roundtrip(const char *path, int w, int h, int has_alpha,
                            int with_z)
{
    uint32_t *px = pattern(w, h, 7);
    float *z = with_z ? depth_pattern(w, h) : NULL;
    struct igl_image img = {w, h, px, has_alpha, z};
    struct test_exr back;
    char err[256] = "", want_ch[64];
    double worst = 0;

    CHECK(igl_image_write(path, &img, err, sizeof err) == 0,
          "write %s failed: %s", path, err);
    if (test_read_exr(path, &back, err, sizeof err) != 0) {
        test_fail(__FILE__, __LINE__, "read back: %s", err);
        free(px);
        free(z);
        return 1;
    }
    snprintf(want_ch, sizeof want_ch, "%sB:half G:half R:half%s",
             has_alpha ? "A:half " : "", with_z ? " Z:float" : "");
    CHECK(strcmp(back.channels, want_ch) == 0, "channels \"%s\", want \"%s\"",
          back.channels, want_ch);
    CHECK(back.compression == EXR_COMPRESSION_ZIP, "compression %d, want ZIP",
          back.compression);
    CHECK(back.width == w && back.height == h, "size %dx%d, want %dx%d",
          back.width, back.height, w, h);
    CHECK(back.has_alpha == has_alpha, "has_alpha %d", back.has_alpha);
    CHECK((back.z != NULL) == with_z, "Z present: %d", back.z != NULL);
    if (back.width == w && back.height == h) {
        long bad = 0, zbad = 0;
        for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
            for (int c = 0; c < 4; c++) {
                unsigned v = px[i] >> (8 * c) & 0xff;
                double want = c == 3 ? (has_alpha ? v / 255.0 : 1.0)
                                     : test_srgb_linear(v);
                float got = back.rgba[i * 4 + c];
                /* Half has 11 significant bits: in [2^-k, 2^-k+1) its
                 * spacing is 2^(-k-10), so the error bound is half that. */
                int ex = 0;
                double tol = 0;
                if (want > 0) {
                    frexp(want, &ex); /* want in [2^(ex-1), 2^ex) */
                    tol = ldexp(1.0, ex - 12);
                }
                double e = fabs(got - want);
                if (e > worst)
                    worst = e;
                if (!(e <= tol) ||
                    got != test_half_to_float(igl_float_to_half((float)want)))
                    if (bad++ < 3)
                        test_note("pixel %zu channel %d: got %.9g, want "
                                  "%.9g (+-%g)",
                                  i, c, got, want, tol);
            }
            if (with_z && back.z) {
                uint32_t a, b;
                memcpy(&a, &back.z[i], 4);
                memcpy(&b, &z[i], 4);
                if (a != b && zbad++ < 3)
                    test_note("Z %zu: got %.9g, want %.9g", i, back.z[i], z[i]);
            }
        }
        CHECK(bad == 0, "%ld colour values off", bad);
        CHECK(zbad == 0, "%ld Z values differ", zbad);
    }
    {
        float *top = malloc((size_t)w * sizeof *top);
        int ok = exr_top_red(path, top, w);
        CHECK(ok, "cannot decode line 0 of %s", path);
        for (int x = 0; ok && x < w; x++) {
            unsigned v = px[(size_t)(h - 1) * w + x] & 0xff;
            if (fabs(top[x] - test_srgb_linear(v)) > 1.0 / 2048) {
                test_fail(__FILE__, __LINE__,
                          "EXR line 0 x=%d: R %.5g, want framebuffer row %d "
                          "(%.5g)",
                          x, top[x], h - 1, test_srgb_linear(v));
                break;
            }
        }
        free(top);
    }
    test_exr_free(&back);
    free(px);
    free(z);
    return worst;
}

/* --- cases ---------------------------------------------------------- */

static void png_rgb_gradient_odd_size(void)
{
    const char *d = case_dir("png_rgb");
    png_roundtrip(join(d, "grad.png"), 37, 23, 0);
    CHECK_DIR_HOLDS(d, "grad.png");
}

static void png_rgba_keeps_alpha(void)
{
    const char *d = case_dir("png_rgba");
    png_roundtrip(join(d, "alpha.png"), 37, 23, 1);
}

static void png_bottom_row_is_row_zero(void)
{
    /* Only framebuffer row 0 is white: it must come back as the bottom
     * row of the picture, i.e. the last row in the file. */
    const char *d = case_dir("png_orient");
    const char *path = join(d, "o.png");
    uint32_t px[5 * 4] = {0};
    struct igl_image img = {5, 4, px, 0, NULL};
    uint32_t top[5];
    char err[256];
    int w, h;
    unsigned *back;

    for (int x = 0; x < 5; x++)
        px[x] = 0xffffffffu;
    CHECK(igl_image_write(path, &img, err, sizeof err) == 0, "%s", err);
    CHECK(png_top_row(path, top, 5) && top[0] == 0xff000000u,
          "top row is %08x, want black", top[0]);
    back = test_read_png(path, &w, &h);
    CHECK(back && back[0] == 0xffffffffu && back[5 * 3] == 0xff000000u,
          "row 0 / row 3 wrong");
    free(back);
}

static void exr_rgb_z_roundtrip(void)
{
    const char *d = case_dir("exr_rgbz");
    double worst = exr_roundtrip(join(d, "f.exr"), 37, 23, 0, 1);
    test_note("largest EXR colour error %.3g (half step at 1.0: %.3g)", worst,
              1.0 / 2048);
    CHECK(worst <= 1.0 / 4096, "error %.3g above 2^-12", worst);
    CHECK_DIR_HOLDS(d, "f.exr");
}

static void exr_rgba_and_no_z(void)
{
    const char *d = case_dir("exr_rgba");
    exr_roundtrip(join(d, "a.exr"), 37, 23, 1, 0);
    exr_roundtrip(join(d, "az.exr"), 20, 17, 1, 1);
    exr_roundtrip(join(d, "rgb.exr"), 16, 16, 0, 0);
}

static void exr_every_value_is_nearest_half(void)
{
    /* All 256 levels in one row: each colour must be the half nearest the
     * sRGB decode of v/255, and alpha the half nearest v/255. */
    const char *d = case_dir("exr_levels");
    const char *path = join(d, "levels.exr");
    uint32_t px[256];
    struct igl_image img = {256, 1, px, 1, NULL};
    struct test_exr back;
    char err[256];
    int bad = 0;

    for (int v = 0; v < 256; v++)
        px[v] = (uint32_t)v * 0x01010101u;
    CHECK(igl_image_write(path, &img, err, sizeof err) == 0, "%s", err);
    if (test_read_exr(path, &back, err, sizeof err) != 0) {
        test_fail(__FILE__, __LINE__, "%s", err);
        return;
    }
    for (int v = 0; v < 256; v++)
        for (int c = 0; c < 4; c++) {
            double want = c == 3 ? v / 255.0 : test_srgb_linear(v);
            float got = back.rgba[v * 4 + c];
            /* Nearest: no other half is closer (check both neighbours). */
            uint16_t h = igl_float_to_half(got);
            double lo = test_half_to_float((uint16_t)(h - (h > 0))),
                   hi = test_half_to_float((uint16_t)(h + 1));
            if ((fabs(got - want) > fabs(lo - want) ||
                 fabs(got - want) > fabs(hi - want)) && bad++ < 3)
                test_note("level %d channel %d: %.9g is not the nearest "
                          "half to %.9g", v, c, got, want);
        }
    CHECK(bad == 0, "%d levels wrong", bad);
    CHECK(back.rgba[0] == 0.0f && back.rgba[255 * 4] == 1.0f &&
          back.rgba[3] == 0.0f && back.rgba[255 * 4 + 3] == 1.0f,
          "0 and 255 must be exactly 0 and 1");
    test_exr_free(&back);
}

static void extensions_are_case_insensitive(void)
{
    const char *d = case_dir("ext_case");
    uint32_t *px = pattern(9, 7, 1);
    struct igl_image img = {9, 7, px, 0, NULL};
    char err[256];
    unsigned w, h;
    int depth, ctype;
    struct test_exr back;

    CHECK(igl_image_write(join(d, "up.PNG"), &img, err, sizeof err) == 0,
          "%s", err);
    CHECK(png_header(join(d, "up.PNG"), &w, &h, &depth, &ctype),
          ".PNG did not give a PNG");
    CHECK(igl_image_write(join(d, "mixed.Exr"), &img, err, sizeof err) == 0,
          "%s", err);
    CHECK(test_read_exr(join(d, "mixed.Exr"), &back, err, sizeof err) == 0,
          ".Exr did not give an EXR: %s", err);
    test_exr_free(&back);
    /* Only the last extension counts. */
    CHECK(igl_image_write(join(d, "x.png.exr"), &img, err, sizeof err) == 0,
          "%s", err);
    CHECK(test_read_exr(join(d, "x.png.exr"), &back, err, sizeof err) == 0,
          "x.png.exr is not an EXR: %s", err);
    test_exr_free(&back);
    CHECK_DIR_HOLDS(d, "mixed.Exr up.PNG x.png.exr");
    free(px);
}

static void unknown_extension_rejected(void)
{
    const char *d = case_dir("ext_bad");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};
    const char *names[] = {"x.jpg", "noext", "x.png.bak", "x.", "x.pngx"};
    char err[256], want[600];

    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        const char *p = join(d, names[i]);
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
    CHECK(igl_image_write(join(d, "dir.png/frame"), &img, err, sizeof err) ==
              -1,
          "dir.png/frame accepted");
    CHECK(strstr(err, "unknown image format") != NULL, "message \"%s\"", err);
    CHECK(igl_image_write("", &img, err, sizeof err) == -1, "\"\" accepted");
    CHECK(igl_image_write(NULL, &img, err, sizeof err) == -1, "NULL accepted");
    CHECK_DIR_HOLDS(d, "");
}

static void missing_directory_fails_cleanly(void)
{
    const char *d = case_dir("missing_dir");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};

    expect_errno(join(d, "nope/x.png"), &img, ENOENT);
    expect_errno(join(d, "nope/x.exr"), &img, ENOENT);
    CHECK_DIR_HOLDS(d, "");
}

static void unwritable_paths_fail_cleanly(void)
{
    const char *d = case_dir("unwritable");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};
    FILE *f;

    /* A regular file where a directory should be. */
    f = fopen(join(d, "plain"), "w");
    if (f)
        fclose(f);
    expect_errno(join(d, "plain/x.png"), &img, ENOTDIR);

    /* The target is a directory: the temporary file is written, the
     * rename fails, and the temporary file must go. */
    mkdir(join(d, "isdir.png"), 0777);
    expect_errno(join(d, "isdir.png"), &img, EISDIR);
    CHECK_DIR_HOLDS(d, "isdir.png plain");
    CHECK(strcmp(test_listing(join(d, "isdir.png")), "") == 0,
          "isdir.png holds: %s", test_listing(join(d, "isdir.png")));

    /* A read-only directory (root ignores the mode, so only as a user). */
    if (geteuid() != 0) {
        mkdir(join(d, "ro"), 0555);
        expect_errno(join(d, "ro/x.exr"), &img, EACCES);
        CHECK(strcmp(test_listing(join(d, "ro")), "") == 0, "ro holds: %s",
              test_listing(join(d, "ro")));
        chmod(join(d, "ro"), 0755);
    } else {
        test_note("running as root: read-only directory case skipped");
    }
}

/* A write that fails half way (the file size limit stands in for a full
 * disk) must leave the old file as it was and no temporary file. */
static void failed_write_keeps_existing_file(void)
{
    const char *d = case_dir("keep");
    const int w = 256, h = 256;
    uint32_t *px = noise_pixels(w, h);
    float *z = depth_pattern(w, h);
    struct igl_image img = {w, h, px, 1, z};
    const char *names[] = {"keep.png", "keep.exr"};
    struct rlimit old, lim;
    void (*old_handler)(int);

    getrlimit(RLIMIT_FSIZE, &old);
    for (int i = 0; i < 2; i++) {
        const char *p = join(d, names[i]);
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
        CHECK(igl_image_write(join(d, "keep.png"), &img, err, sizeof err) == 0,
              "%s", err);
        CHECK(png_header(join(d, "keep.png"), &pw, &ph, &depth, &ctype) &&
                  pw == (unsigned)w,
              "keep.png not replaced");
        CHECK(igl_image_write(join(d, "keep.exr"), &img, err, sizeof err) == 0,
              "%s", err);
        CHECK(test_read_exr(join(d, "keep.exr"), &back, err, sizeof err) == 0,
              "keep.exr not replaced: %s", err);
        test_exr_free(&back);
    }
    free(px);
    free(z);
}

static void long_name_uses_short_temp_name(void)
{
    /* A 255-byte name leaves no room for ".<name>.XXXXXX": the temporary
     * file must fall back to a short name, and still vanish. */
    const char *d = case_dir("long_name");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};
    char name[256], err[256];

    memset(name, 'n', 251);
    memcpy(name + 251, ".png", 5);
    CHECK(igl_image_write(join(d, name), &img, err, sizeof err) == 0, "%s",
          err);
    CHECK_DIR_HOLDS(d, name);
}

static void new_file_mode_follows_umask(void)
{
    const char *d = case_dir("mode");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};
    const mode_t masks[] = {022, 027, 0};
    char err[256];
    mode_t old = umask(022);

    for (int i = 0; i < 3; i++) {
        struct stat st;
        const char *p = join(d, i == 1 ? "m.exr" : "m.png");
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
    const char *d = case_dir("sizes");
    uint32_t px[4] = {0};
    const struct {
        int w, h;
    } bad[] = {{0, 5},       {5, 0},          {-1, 5},         {5, -3},
               {65537, 1},   {1, 65537},      {65536, 4097},   {INT_MAX, 1},
               {INT_MAX, INT_MAX}, {INT_MIN, INT_MIN}};
    char err[256], sample[256] = "";
    const char *exts[] = {"s.png", "s.exr"};

    for (int e = 0; e < 2; e++) {
        const char *p = join(d, exts[e]);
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
    const char *d = case_dir("shapes");
    png_roundtrip(join(d, "one.png"), 1, 1, 0);
    png_roundtrip(join(d, "one_a.png"), 1, 1, 1);
    exr_roundtrip(join(d, "one.exr"), 1, 1, 0, 1);
    png_roundtrip(join(d, "wide.png"), 4096, 3, 0);
    exr_roundtrip(join(d, "wide.exr"), 4096, 3, 1, 1);
    png_roundtrip(join(d, "tall.png"), 2, 1500, 1);
    exr_roundtrip(join(d, "tall.exr"), 3, 1500, 0, 1);
}

static void full_screen_frame(void)
{
    /* The IRIS-4D/70G's 1280x1024, as the renderer will write it. */
    const char *d = case_dir("screen");
    png_roundtrip(join(d, "screen.png"), 1280, 1024, 0);
    exr_roundtrip(join(d, "screen.exr"), 1280, 1024, 0, 1);
}

static void messages_are_one_bounded_line(void)
{
    const char *d = case_dir("messages");
    uint32_t px[4] = {0};
    struct igl_image img = {2, 2, px, 0, NULL};
    char small[12], err[256];

    memset(small, 'x', sizeof small);
    CHECK(igl_image_write(join(d, "a.gif"), &img, small, sizeof small) == -1,
          "a.gif accepted");
    CHECK(memchr(small, 0, sizeof small) != NULL &&
              strcmp(small, "cannot writ") == 0,
          "truncated message \"%.12s\"", small);
    CHECK(igl_image_write(join(d, "a.gif"), &img, NULL, 0) == -1,
          "NULL err: a.gif accepted");
    CHECK(igl_image_write(join(d, "line\nbreak/a.png"), &img, err,
                          sizeof err) == -1,
          "write succeeded");
    CHECK(strchr(err, '\n') == NULL && strstr(err, "line?break"),
          "message \"%s\"", err);
}

static void exr_reader_reports_bad_files(void)
{
    const char *d = case_dir("exr_bad");
    struct test_exr back;
    char err[256] = "";
    FILE *f = fopen(join(d, "junk.exr"), "w");
    fputs("not an exr file at all", f);
    fclose(f);
    CHECK(test_read_exr(join(d, "junk.exr"), &back, err, sizeof err) == -1,
          "junk read as EXR");
    CHECK(strncmp(err, "cannot read ", 12) == 0, "message \"%s\"", err);
    CHECK(test_read_exr(join(d, "none.exr"), &back, err, sizeof err) == -1,
          "missing file read");
    CHECK(back.rgba == NULL && back.z == NULL, "failed read left arrays");
}

/* The converter against its definition: every half converts back to
 * itself, midpoints round to even, and (where the compiler has _Float16)
 * a sweep of float bit patterns matches the compiler's conversion. */
static void float_to_half_rounds_to_nearest_even(void)
{
    long bad = 0, checked = 0;

    for (uint32_t h = 0; h < 0x10000; h++) {
        float f = test_half_to_float((uint16_t)h);
        uint16_t back = igl_float_to_half(f);
        int nan = (h & 0x7c00) == 0x7c00 && (h & 0x3ff);
        if (nan ? !((back & 0x7c00) == 0x7c00 && (back & 0x3ff))
                : back != h) {
            if (bad++ < 3)
                test_note("half %04x -> %.9g -> %04x", h, f, back);
        }
        /* The midpoint to the next half up (finite, same sign). */
        if (!nan && (h & 0x7fff) < 0x7bff) {
            float lo = f, hi = test_half_to_float((uint16_t)(h + 1));
            float mid = (lo + hi) / 2; /* exact: 12 significant bits */
            uint16_t even = (h & 1) ? (uint16_t)(h + 1) : (uint16_t)h;
            if (igl_float_to_half(mid) != even ||
                igl_float_to_half(nextafterf(mid, hi)) != (uint16_t)(h + 1) ||
                igl_float_to_half(nextafterf(mid, lo)) != (uint16_t)h)
                if (bad++ < 3)
                    test_note("midpoint after %04x rounds wrong", h);
        }
    }
    CHECK(igl_float_to_half(65520.0f) == 0x7c00, "65520 must overflow");
    CHECK(igl_float_to_half(nextafterf(65520.0f, 0)) == 0x7bff,
          "just below 65520 must stay 65504");
    CHECK(igl_float_to_half(-1e30f) == 0xfc00, "-1e30 must be -inf");
    CHECK(igl_float_to_half(ldexpf(1, -25)) == 0, "2^-25 ties to 0");
    CHECK(igl_float_to_half(nextafterf(ldexpf(1, -25), 1)) == 1,
          "just above 2^-25 is the smallest subnormal");
    CHECK(igl_float_to_half(1e-30f) == 0 && igl_float_to_half(-1e-30f) ==
                                               0x8000,
          "tiny values flush to signed zero");
#ifdef __FLT16_MAX__
    for (uint64_t b = 0; b <= 0xffffffffu; b += 65521) {
        uint32_t bits = (uint32_t)b;
        float f;
        __extension__ _Float16 ref;
        uint16_t rb;
        memcpy(&f, &bits, 4);
        ref = (__extension__(_Float16)f);
        memcpy(&rb, &ref, 2);
        uint16_t got = igl_float_to_half(f);
        checked++;
        if (f != f)
            continue; /* NaN payloads may differ; NaN-ness checked above */
        if (got != rb && bad++ < 6)
            test_note("float %08x: got %04x, _Float16 gives %04x", bits, got,
                      rb);
    }
    test_note("%ld float patterns compared with _Float16", checked);
#else
    test_note("no _Float16: compiler cross-check skipped (%ld)", checked);
#endif
    CHECK(bad == 0, "%ld conversions wrong", bad);
}

int main(void)
{
    const char *build = getenv("BUILD");
    char cmd[700];

    snprintf(base_dir, sizeof base_dir, "%s/test/image",
             build && *build ? build : "build");
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", base_dir);
    test_capture(cmd, NULL);

    TEST_RUN(png_rgb_gradient_odd_size);
    TEST_RUN(png_rgba_keeps_alpha);
    TEST_RUN(png_bottom_row_is_row_zero);
    TEST_RUN(exr_rgb_z_roundtrip);
    TEST_RUN(exr_rgba_and_no_z);
    TEST_RUN(exr_every_value_is_nearest_half);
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
    TEST_RUN(exr_reader_reports_bad_files);
    TEST_RUN(float_to_half_rounds_to_nearest_even);
    return test_finish();
}
