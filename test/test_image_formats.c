/* SPDX-License-Identifier: MIT */
/*
 * test_image_formats.c - the image-output stage (lib/image*.c): PNG and EXR
 * round trips, orientation, the atomic replace and its failure modes, the
 * size guards, and the float-to-half conversion.
 *
 * Every case works in its own directory under $BUILD/test/image/, so
 * "no temporary file left behind" can be checked by listing it.
 *
 * This program: PNG and EXR round trips, orientation, the EXR reader
 * and the float-to-half conversion.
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

/* --- cases ---------------------------------------------------------- */

static void png_rgb_gradient_odd_size(void)
{
    const char *d = im_case_dir("png_rgb");
    im_png_roundtrip(im_join(d, "grad.png"), 37, 23, 0);
    CHECK_DIR_HOLDS(d, "grad.png");
}

static void png_rgba_keeps_alpha(void)
{
    const char *d = im_case_dir("png_rgba");
    im_png_roundtrip(im_join(d, "alpha.png"), 37, 23, 1);
}

static void png_bottom_row_is_row_zero(void)
{
    /* Only framebuffer row 0 is white: it must come back as the bottom
     * row of the picture, i.e. the last row in the file. */
    const char *d = im_case_dir("png_orient");
    const char *path = im_join(d, "o.png");
    uint32_t px[5 * 4] = {0};
    struct igl_image img = {5, 4, px, 0, NULL};
    uint32_t top[5];
    char err[256];
    int w, h;
    unsigned *back;

    for (int x = 0; x < 5; x++)
        px[x] = 0xffffffffu;
    CHECK(igl_image_write(path, &img, err, sizeof err) == 0, "%s", err);
    CHECK(im_png_top_row(path, top, 5) && top[0] == 0xff000000u,
          "top row is %08x, want black", top[0]);
    back = test_read_png(path, &w, &h);
    CHECK(back && back[0] == 0xffffffffu && back[5 * 3] == 0xff000000u,
          "row 0 / row 3 wrong");
    free(back);
}

static void exr_rgb_z_roundtrip(void)
{
    const char *d = im_case_dir("exr_rgbz");
    double worst = im_exr_roundtrip(im_join(d, "f.exr"), 37, 23, 0, 1);
    test_note("largest EXR colour error %.3g (half step at 1.0: %.3g)", worst,
              1.0 / 2048);
    CHECK(worst <= 1.0 / 4096, "error %.3g above 2^-12", worst);
    CHECK_DIR_HOLDS(d, "f.exr");
}

static void exr_rgba_and_no_z(void)
{
    const char *d = im_case_dir("exr_rgba");
    im_exr_roundtrip(im_join(d, "a.exr"), 37, 23, 1, 0);
    im_exr_roundtrip(im_join(d, "az.exr"), 20, 17, 1, 1);
    im_exr_roundtrip(im_join(d, "rgb.exr"), 16, 16, 0, 0);
}

static void exr_every_value_is_nearest_half(void)
{
    /* All 256 levels in one row: each colour must be the half nearest the
     * sRGB decode of v/255, and alpha the half nearest v/255. */
    const char *d = im_case_dir("exr_levels");
    const char *path = im_join(d, "levels.exr");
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

static void exr_reader_reports_bad_files(void)
{
    const char *d = im_case_dir("exr_bad");
    struct test_exr back;
    char err[256] = "";
    FILE *f = fopen(im_join(d, "junk.exr"), "w");
    fputs("not an exr file at all", f);
    fclose(f);
    CHECK(test_read_exr(im_join(d, "junk.exr"), &back, err, sizeof err) == -1,
          "junk read as EXR");
    CHECK(strncmp(err, "cannot read ", 12) == 0, "message \"%s\"", err);
    CHECK(test_read_exr(im_join(d, "none.exr"), &back, err, sizeof err) == -1,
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
    im_setup();
    TEST_RUN(png_rgb_gradient_odd_size);
    TEST_RUN(png_rgba_keeps_alpha);
    TEST_RUN(png_bottom_row_is_row_zero);
    TEST_RUN(exr_rgb_z_roundtrip);
    TEST_RUN(exr_rgba_and_no_z);
    TEST_RUN(exr_every_value_is_nearest_half);
    TEST_RUN(exr_reader_reports_bad_files);
    TEST_RUN(float_to_half_rounds_to_nearest_even);
    return test_finish();
}
