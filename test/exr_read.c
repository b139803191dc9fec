/* SPDX-License-Identifier: MIT */
/*
 * exr_read.c - the tests' OpenEXR reader (see exr_read.h).
 *
 * Test-side only: it reads back what lib/output/image_exr.c writes, and whatever
 * the renderer's tests write later, through OpenEXR's C core.  Each
 * channel is decoded in its own file type into a planar scratch plane
 * (HALF as HALF, FLOAT as FLOAT, UINT as UINT) and converted here; the
 * library's half-to-float conversion is never asked for, because 3.1.5
 * hands interleaved channels back reversed.
 */
#include "exr_read.h"

#include <math.h>
#include <openexr.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The tests are single-threaded; the library's error callback has no
 * reliable way back to a caller's buffer on a read context (3.1.x keeps
 * its own file handle there), so the last message lands here. */
static char last_msg[256];

static void on_error(exr_const_context_t ctxt, exr_result_t code,
                     const char *msg)
{
    (void)ctxt;
    (void)code;
    snprintf(last_msg, sizeof last_msg, "%s", msg ? msg : "");
}

static int fail(char *err, size_t errlen, const char *path, const char *fmt,
                ...) __attribute__((format(printf, 4, 5)));

static int fail(char *err, size_t errlen, const char *path, const char *fmt,
                ...)
{
    va_list ap;
    int n;
    if (!err || !errlen)
        return -1;
    n = snprintf(err, errlen, "cannot read %s: ", path);
    if (n >= 0 && (size_t)n < errlen) {
        va_start(ap, fmt);
        vsnprintf(err + n, errlen - (size_t)n, fmt, ap);
        va_end(ap);
    }
    return -1;
}

float test_half_to_float(uint16_t h)
{
    uint32_t sign = (uint32_t)(h & 0x8000) << 16;
    uint32_t exp = h >> 10 & 0x1f, mant = h & 0x3ff, bits;
    float f;

    if (exp == 0x1f) {
        bits = sign | 0x7f800000u | mant << 13;
    } else if (exp != 0) {
        bits = sign | (exp + 112) << 23 | mant << 13;
    } else if (mant == 0) {
        bits = sign;
    } else {
        /* Subnormal: mant * 2^-24, exact in float. */
        f = (float)mant * (1.0f / 16777216.0f);
        return sign ? -f : f;
    }
    memcpy(&f, &bits, sizeof f);
    return f;
}

static const char *type_name(int t)
{
    return t == EXR_PIXEL_HALF ? "half" : t == EXR_PIXEL_FLOAT ? "float"
                                                               : "uint";
}

/* Where a channel goes: 0..3 an RGBA slot, 4 the Z array, -1 nowhere. */
static int slot_of(const char *name)
{
    static const char *const names[] = {"R", "G", "B", "A", "Z"};
    for (int i = 0; i < 5; i++)
        if (strcmp(name, names[i]) == 0)
            return i;
    return -1;
}

void test_exr_free(struct test_exr *img)
{
    if (!img)
        return;
    free(img->rgba);
    free(img->z);
    img->rgba = NULL;
    img->z = NULL;
}

/* Decodes every chunk; called with the header read and img sized. */
static exr_result_t read_chunks(exr_context_t ctx, const exr_attr_box2i_t *dw,
                                struct test_exr *img, const char *path,
                                char *err, size_t errlen)
{
    const int w = img->width, h = img->height;
    int32_t lpc = 0;
    exr_decode_pipeline_t dec;
    int dec_ready = 0;
    unsigned char *scratch = NULL;
    exr_result_t rc = exr_get_scanlines_per_chunk(ctx, 0, &lpc);

    if (rc != EXR_ERR_SUCCESS)
        return rc;
    if (lpc < 1 || lpc > 1024) {
        fail(err, errlen, path, "odd scanlines per chunk %d", (int)lpc);
        return EXR_ERR_UNKNOWN;
    }
    memset(&dec, 0, sizeof dec);
    for (int y0 = 0; y0 < h && rc == EXR_ERR_SUCCESS; y0 += lpc) {
        exr_chunk_info_t cinfo;
        const int first = !dec_ready;

        rc = exr_read_scanline_chunk_info(ctx, 0, dw->min.y + y0, &cinfo);
        if (rc != EXR_ERR_SUCCESS)
            break;
        rc = first ? exr_decoding_initialize(ctx, 0, &cinfo, &dec)
                   : exr_decoding_update(ctx, 0, &cinfo, &dec);
        if (rc != EXR_ERR_SUCCESS)
            break;
        dec_ready = 1;
        if (first) {
            /* 4 bytes per value covers every type. */
            scratch = calloc((size_t)dec.channel_count * (size_t)lpc *
                                 (size_t)w,
                             4);
            if (!scratch) {
                rc = EXR_ERR_OUT_OF_MEMORY;
                break;
            }
        }
        for (int c = 0; c < dec.channel_count; c++) {
            exr_coding_channel_info_t *ch = &dec.channels[c];
            if (ch->x_samples != 1 || ch->y_samples != 1) {
                fail(err, errlen, path, "channel %s is subsampled",
                     ch->channel_name);
                rc = EXR_ERR_FEATURE_NOT_IMPLEMENTED;
                break;
            }
            ch->user_bytes_per_element = ch->bytes_per_element;
            ch->user_data_type = ch->data_type;
            ch->user_pixel_stride = ch->bytes_per_element;
            ch->user_line_stride = ch->bytes_per_element * w;
            ch->decode_to_ptr =
                slot_of(ch->channel_name) < 0
                    ? NULL
                    : scratch + (size_t)c * (size_t)lpc * (size_t)w * 4;
        }
        if (rc == EXR_ERR_SUCCESS && first)
            rc = exr_decoding_choose_default_routines(ctx, 0, &dec);
        if (rc == EXR_ERR_SUCCESS)
            rc = exr_decoding_run(ctx, 0, &dec);
        if (rc != EXR_ERR_SUCCESS)
            break;
        /* EXR line y counts from the top; framebuffer row 0 is the bottom. */
        for (int c = 0; c < dec.channel_count; c++) {
            const exr_coding_channel_info_t *ch = &dec.channels[c];
            const int slot = slot_of(ch->channel_name);
            const unsigned char *plane =
                scratch + (size_t)c * (size_t)lpc * (size_t)w * 4;
            if (slot < 0)
                continue;
            for (int l = 0; l < cinfo.height && y0 + l < h; l++) {
                size_t row = (size_t)(h - 1 - (y0 + l)) * (size_t)w;
                for (int x = 0; x < w; x++) {
                    const unsigned char *s =
                        plane + ((size_t)l * (size_t)w + (size_t)x) *
                                    (size_t)ch->bytes_per_element;
                    float v;
                    if (ch->data_type == EXR_PIXEL_HALF) {
                        uint16_t hv;
                        memcpy(&hv, s, 2);
                        v = test_half_to_float(hv);
                    } else if (ch->data_type == EXR_PIXEL_FLOAT) {
                        memcpy(&v, s, 4);
                    } else {
                        uint32_t u;
                        memcpy(&u, s, 4);
                        v = (float)u;
                    }
                    if (slot == 4)
                        img->z[row + (size_t)x] = v;
                    else
                        img->rgba[(row + (size_t)x) * 4 + (size_t)slot] = v;
                }
            }
        }
    }
    if (dec_ready)
        exr_decoding_destroy(ctx, &dec);
    free(scratch);
    return rc;
}

int test_read_exr(const char *path, struct test_exr *img, char *err,
                  size_t errlen)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_context_t ctx = NULL;
    exr_storage_t storage;
    exr_compression_t comp;
    exr_attr_box2i_t dw;
    const exr_attr_chlist_t *chl = NULL;
    exr_result_t rc;
    int64_t w, h;
    int has_z = 0;

    memset(img, 0, sizeof *img);
    if (err && errlen)
        err[0] = 0;
    last_msg[0] = 0;
    init.error_handler_fn = on_error;
    rc = exr_start_read(&ctx, path, &init);
    if (rc != EXR_ERR_SUCCESS)
        return fail(err, errlen, path, "%s",
                    last_msg[0] ? last_msg
                                : exr_get_default_error_message(rc));
    rc = exr_get_storage(ctx, 0, &storage);
    if (rc == EXR_ERR_SUCCESS && storage != EXR_STORAGE_SCANLINE) {
        exr_finish(&ctx);
        return fail(err, errlen, path, "not a scanline image");
    }
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_get_compression(ctx, 0, &comp);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_get_data_window(ctx, 0, &dw);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_get_channels(ctx, 0, &chl);
    if (rc != EXR_ERR_SUCCESS) {
        exr_finish(&ctx);
        return fail(err, errlen, path, "%s",
                    exr_get_default_error_message(rc));
    }
    w = (int64_t)dw.max.x - dw.min.x + 1;
    h = (int64_t)dw.max.y - dw.min.y + 1;
    if (w < 1 || h < 1 || w > 65536 || h > 65536 || w * h > (1 << 28)) {
        exr_finish(&ctx);
        return fail(err, errlen, path, "unreasonable size %lldx%lld",
                    (long long)w, (long long)h);
    }
    img->width = (int)w;
    img->height = (int)h;
    img->compression = (int)comp;
    for (int i = 0; i < chl->num_channels; i++) {
        const exr_attr_chlist_entry_t *e = &chl->entries[i];
        size_t len = strlen(img->channels);
        snprintf(img->channels + len, sizeof img->channels - len, "%s%s:%s",
                 i ? " " : "", e->name.str, type_name(e->pixel_type));
        if (strcmp(e->name.str, "A") == 0)
            img->has_alpha = 1;
        if (strcmp(e->name.str, "Z") == 0)
            has_z = 1;
    }
    img->rgba = malloc((size_t)w * (size_t)h * 4 * sizeof(float));
    img->z = has_z ? malloc((size_t)w * (size_t)h * sizeof(float)) : NULL;
    if (!img->rgba || (has_z && !img->z)) {
        exr_finish(&ctx);
        test_exr_free(img);
        return fail(err, errlen, path, "out of memory");
    }
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
        img->rgba[i * 4 + 0] = img->rgba[i * 4 + 1] = img->rgba[i * 4 + 2] = 0;
        img->rgba[i * 4 + 3] = 1;
    }
    rc = read_chunks(ctx, &dw, img, path, err, errlen);
    exr_finish(&ctx);
    if (rc != EXR_ERR_SUCCESS) {
        test_exr_free(img);
        if (err && errlen && !err[0])
            fail(err, errlen, path, "%s",
                 last_msg[0] ? last_msg : exr_get_default_error_message(rc));
        return -1;
    }
    return 0;
}

double test_srgb_linear(unsigned v)
{
    double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}
