/* SPDX-License-Identifier: MIT */
/*
 * test_colour_files.c - the written images say what their colours are:
 * the PNG carries an sRGB chunk (PNG spec 11.3.3.5, read here straight
 * from the file's bytes), the EXR holds scene-linear colour (the sRGB
 * decode of the PNG's values) with a chromaticities attribute of the
 * Rec. 709 primaries and D65 white (read back through OpenEXR's core, an
 * independent reader), and its Z is exactly the far distance given to
 * perspective() wherever nothing was drawn.
 */
#include "exr_read.h"
#include "glfix.h"
#include "harness.h"

#include <math.h>
#include <openexr.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 32
#define H 24
#define FAR 100.0f

static char png_path[512], exr_path[512];

/* A perspective view of one quad 10 units away filling the middle of
 * the window, on black; written as PNG and EXR. */
static void render(void)
{
    const char *dir = test_case_dir("colour_files", "frame");

    snprintf(png_path, sizeof png_path, "%s/f.png", dir);
    snprintf(exr_path, sizeof exr_path, "%s/f.exr", dir);
    fx_open(W, H, 0);
    zbuffer(TRUE);
    perspective(400, (float)W / H, 1.0f, FAR);
    cpack(0xff000000);
    clear();
    zclear();
    cpack(0xff2080c0);   /* r 0xc0, g 0x80, b 0x20 */
    pmv(-1, -1, -10);
    pdr(1, -1, -10);
    pdr(1, 1, -10);
    pdr(-1, 1, -10);
    pclos();
    CHECK(irisgl_save_frame(png_path) == 0, "cannot write %s", png_path);
    CHECK(irisgl_save_frame(exr_path) == 0, "cannot write %s", exr_path);
}

static unsigned long be32(const unsigned char *p)
{
    return (unsigned long)p[0] << 24 | (unsigned long)p[1] << 16 |
           (unsigned long)p[2] << 8 | p[3];
}

static void png_has_srgb_chunk(void)
{
    static unsigned char buf[1 << 16];
    FILE *fp = fopen(png_path, "rb");
    size_t n = fp ? fread(buf, 1, sizeof buf, fp) : 0, at = 8;
    int srgb = -1, before_idat = 0;

    if (fp)
        fclose(fp);
    CHECK(n > 8 && memcmp(buf, "\211PNG\r\n\032\n", 8) == 0, "%s is not a PNG",
          png_path);
    while (at + 12 <= n) {
        unsigned long len = be32(buf + at);
        if (memcmp(buf + at + 4, "sRGB", 4) == 0 && len == 1) {
            srgb = buf[at + 8];
            before_idat = 1;
        }
        if (memcmp(buf + at + 4, "IDAT", 4) == 0)
            break;
        at += 12 + len;
    }
    CHECK(before_idat, "no sRGB chunk before the image data");
    /* 0 = perceptual, the rendering intent libpng's simplified API uses */
    CHECK(srgb >= 0 && srgb <= 3, "sRGB rendering intent %d", srgb);
}

static void exr_has_srgb_chromaticities(void)
{
    exr_context_t ctx = NULL;
    exr_attr_chromaticities_t c;
    int rc = exr_start_read(&ctx, exr_path, NULL);

    CHECK(rc == EXR_ERR_SUCCESS, "cannot open %s", exr_path);
    if (rc != EXR_ERR_SUCCESS)
        return;
    rc = exr_attr_get_chromaticities(ctx, 0, "chromaticities", &c);
    CHECK(rc == EXR_ERR_SUCCESS, "no chromaticities attribute");
    if (rc == EXR_ERR_SUCCESS) {
        /* ITU-R BT.709 primaries, CIE D65 white (sRGB's, IEC 61966-2-1) */
        CHECK_NEAR(c.red_x, 0.64, 1e-6, "red x");
        CHECK_NEAR(c.red_y, 0.33, 1e-6, "red y");
        CHECK_NEAR(c.green_x, 0.30, 1e-6, "green x");
        CHECK_NEAR(c.green_y, 0.60, 1e-6, "green y");
        CHECK_NEAR(c.blue_x, 0.15, 1e-6, "blue x");
        CHECK_NEAR(c.blue_y, 0.06, 1e-6, "blue y");
        CHECK_NEAR(c.white_x, 0.3127, 1e-6, "white x");
        CHECK_NEAR(c.white_y, 0.3290, 1e-6, "white y");
    }
    exr_finish(&ctx);
}

static void exr_colour_is_linear_and_z_exact(void)
{
    struct test_exr e;
    char err[256];
    int w = 0, h = 0;
    unsigned *png = test_read_png(png_path, &w, &h);
    long bad = 0, far_exact = 0, background = 0, quad = 0;

    memset(&e, 0, sizeof e);
    if (!png || test_read_exr(exr_path, &e, err, sizeof err) != 0) {
        test_fail(__FILE__, __LINE__, "cannot read the frame back: %s", err);
        free(png);
        return;
    }
    CHECK(e.width == W && e.height == H && e.z, "EXR %dx%d, Z %p", e.width,
          e.height, (void *)e.z);
    for (int i = 0; e.z && i < W * H; i++) {
        /* test_read_png returns rows top first; the EXR reader bottom
         * first, like the framebuffer */
        int x = i % W, y = i / W;
        unsigned p = png[(size_t)(H - 1 - y) * W + x];
        for (int k = 0; k < 3; k++) {
            double want = test_srgb_linear(p >> (8 * k) & 0xff);
            if (fabs(e.rgba[4 * i + k] - want) > want / 1024 + 1e-7)
                bad++;
        }
        if ((p & 0xffffff) == 0) {
            background++;
            far_exact += e.z[i] == FAR;
        } else {
            quad++;
            if (fabs(e.z[i] - 10.0) > 0.01)
                bad++;
        }
    }
    CHECK(quad > 0 && background > 0, "%ld quad and %ld background pixels",
          quad, background);
    CHECK(bad == 0, "%ld values differ from the sRGB decode / depth 10", bad);
    CHECK(far_exact == background, "Z is exactly %g at %ld of %ld background "
          "pixels", FAR, far_exact, background);
    /* a mid value decodes far below itself: 0x80 -> 0.2158605 */
    CHECK_NEAR(test_srgb_linear(0x80), 0.2158605, 1e-6, "sRGB decode of 128");
    test_exr_free(&e);
    free(png);
}

int main(void)
{
    render();
    TEST_RUN(png_has_srgb_chunk);
    TEST_RUN(exr_has_srgb_chromaticities);
    TEST_RUN(exr_colour_is_linear_and_z_exact);
    return test_finish();
}
