/* SPDX-License-Identifier: MIT */
/*
 * image_help.c - see image_help.h.
 */
#include "image_help.h"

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

static char im_base_dir[512];

void im_setup(void)
{
    char cmd[700];

    snprintf(im_base_dir, sizeof im_base_dir, "%s/test/image",
             test_env_or("BUILD", "build"));
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", im_base_dir);
    test_capture(cmd, NULL);
}

/* A fresh, empty directory for one case: $BUILD/test/image/<name>. */
const char *im_case_dir(const char *name)
{
    static char dir[600];
    char cmd[1400];
    snprintf(dir, sizeof dir, "%s/%s", im_base_dir, name);
    snprintf(cmd, sizeof cmd, "chmod -R u+w '%s' 2>/dev/null; rm -rf '%s'",
             dir, dir);
    test_capture(cmd, NULL);
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
    test_capture(cmd, NULL);
    return dir;
}

const char *im_join(const char *dir, const char *name)
{
    static char buf[4][800];
    static int next;
    char *b = buf[next++ & 3];
    snprintf(b, sizeof buf[0], "%s/%s", dir, name);
    return b;
}

/* A deterministic test pattern: every channel varies with x and y, so a
 * flip, a transpose or a channel swap all show.  Alpha is set too. */
uint32_t *im_pattern(int w, int h, uint32_t seed)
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

float *im_depth_pattern(int w, int h)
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
int im_png_header(const char *path, unsigned *w, unsigned *h, int *depth,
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
int im_png_top_row(const char *path, uint32_t *row, int w)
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
int im_exr_top_red(const char *path, float *out, int w)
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

/* Writes, reads back with the harness and compares exactly (alpha forced
 * opaque for RGB files). */
void im_png_roundtrip(const char *path, int w, int h, int has_alpha)
{
    uint32_t *px = im_pattern(w, h, (uint32_t)w);
    struct igl_image img = {w, h, px, has_alpha, NULL};
    char err[256] = "";
    int rw = 0, rh = 0;
    unsigned *back;
    unsigned hw, hh;
    int depth, ctype;

    CHECK(igl_image_write(path, &img, err, sizeof err) == 0,
          "write %s failed: %s", path, err);
    CHECK(im_png_header(path, &hw, &hh, &depth, &ctype), "%s: no IHDR",
          path);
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
        int ok = im_png_top_row(path, top, w);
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
double im_exr_roundtrip(const char *path, int w, int h, int has_alpha,
                        int with_z)
{
    uint32_t *px = im_pattern(w, h, 7);
    float *z = with_z ? im_depth_pattern(w, h) : NULL;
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
        int ok = im_exr_top_red(path, top, w);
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
