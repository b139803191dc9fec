/* SPDX-License-Identifier: MIT */
/*
 * image_exr.c - the OpenEXR writer: a frame to a scanline EXR file.
 *
 * Owns the OpenEXR side of the output stage and the float-to-half
 * conversion.  It uses only OpenEXR's pure-C core (openexr.h, library
 * OpenEXRCore), so libirisgl has no C++ dependency.
 *
 * The file: one scanline part, ZIP compression (lossless, 16 lines per
 * chunk), channels R, G, B (and A with has_alpha) as HALF, plus Z as FLOAT
 * when the frame has a depth buffer.  EXR colour is scene-linear by
 * convention (compositors and viewers display it through an sRGB or
 * other view transform), while the framebuffer holds what the IRIS sent
 * to its monitor; so R, G and B are the sRGB decode of the 8-bit values,
 * and a chromaticities attribute says they are Rec. 709/sRGB primaries
 * with a D65 white.  Displayed as usual, the EXR then looks like the PNG.
 * Alpha is coverage, kept linear (v/255).  Z is copied bit for bit from
 * the depth the frame stage supplies (eye-space depth, see
 * docs/design.md).
 */
#include "image.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <openexr.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define IMATH_HALF_NO_LOOKUP_TABLE
#include <half.h>

/* Imath's C conversion (round to nearest even, overflow to infinity);
 * the half-to-float table it can use lives in libImath, which this
 * library does not link, so it is turned off. */
uint16_t igl_float_to_half(float f)
{
    return imath_float_to_half(f);
}

/* The sRGB transfer function undone (IEC 61966-2-1): the light a
 * display-encoded value v/255 stands for. */
static double srgb_to_linear(int v)
{
    double c = v / 255.0;

    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

/* What the callbacks learn about a failure. */
struct exr_out {
    int fd;
    int write_errno;    /* errno of the pwrite() that failed, or 0 */
    char msg[200];      /* the library's first error message */
};

/* The library's default handler prints on stderr; keep the first message
 * for our one-line error instead. */
static void on_error(exr_const_context_t ctxt, exr_result_t code,
                     const char *msg)
{
    void *user = NULL;

    (void)code;
    if (exr_get_user_data(ctxt, &user) == EXR_ERR_SUCCESS && user) {
        struct exr_out *out = user;
        if (!out->msg[0])
            snprintf(out->msg, sizeof out->msg, "%s", msg ? msg : "");
    }
}

/* The library writes by absolute offset (the chunk offset table is filled
 * in last), hence pwrite on the caller's descriptor. */
static int64_t on_write(exr_const_context_t ctxt, void *user,
                        const void *buffer, uint64_t sz, uint64_t offset,
                        exr_stream_error_func_ptr_t error_cb)
{
    struct exr_out *out = user;
    const unsigned char *p = buffer;
    uint64_t done = 0;

    (void)ctxt;
    (void)error_cb;
    if (sz > INT64_MAX || offset > (uint64_t)INT64_MAX - sz) {
        out->write_errno = EFBIG;
        return -1;
    }
    while (done < sz) {
        uint64_t want = sz - done;
        ssize_t n;
        if (want > SSIZE_MAX)
            want = SSIZE_MAX;
        n = pwrite(out->fd, p + done, (size_t)want, (off_t)(offset + done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            if (!out->write_errno)
                out->write_errno = n < 0 ? errno : EIO;
            return -1;
        }
        done += (uint64_t)n;
    }
    return (int64_t)done;
}

/* One channel as the encoder reads it from this file's scratch planes. */
struct plane {
    const char *name;
    exr_pixel_type_t type;
    int shift;          /* colour: byte position in 0xAABBGGRR; Z: -1 */
    void *data;         /* lines_per_chunk * width values, top line first */
};

/* Builds the header and writes every chunk.  Returns an exr_result_t. */
static exr_result_t write_image(exr_context_t ctx, const struct igl_image *img)
{
    const int w = img->width, h = img->height;
    struct plane planes[5];
    int nplanes = 0, part = 0;
    int32_t lpc = 0;
    uint16_t half_of[256], alpha_half_of[256];
    unsigned char *scratch = NULL;
    exr_encode_pipeline_t enc;
    int enc_ready = 0;
    exr_result_t rc;

    planes[nplanes++] = (struct plane){"R", EXR_PIXEL_HALF, 0, NULL};
    planes[nplanes++] = (struct plane){"G", EXR_PIXEL_HALF, 8, NULL};
    planes[nplanes++] = (struct plane){"B", EXR_PIXEL_HALF, 16, NULL};
    if (img->has_alpha)
        planes[nplanes++] = (struct plane){"A", EXR_PIXEL_HALF, 24, NULL};
    if (img->depth)
        planes[nplanes++] = (struct plane){"Z", EXR_PIXEL_FLOAT, -1, NULL};

    rc = exr_add_part(ctx, "", EXR_STORAGE_SCANLINE, &part);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_initialize_required_attr_simple(ctx, part, w, h,
                                                 EXR_COMPRESSION_ZIP);
    /* pLinear = 0 (perceptually logarithmic) is OpenEXR's default for
     * every channel; it only matters to the lossy B44 codec anyway. */
    for (int i = 0; i < nplanes && rc == EXR_ERR_SUCCESS; i++)
        rc = exr_add_channel(ctx, part, planes[i].name, planes[i].type,
                             EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1);
    if (rc == EXR_ERR_SUCCESS) {
        /* Rec. 709 primaries and D65 white: sRGB's (IEC 61966-2-1). */
        const exr_attr_chromaticities_t srgb = {
            0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
        rc = exr_attr_set_chromaticities(ctx, part, "chromaticities", &srgb);
    }
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_write_header(ctx);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_get_scanlines_per_chunk(ctx, part, &lpc);
    if (rc != EXR_ERR_SUCCESS)
        return rc;
    if (lpc < 1 || lpc > 1024)
        return EXR_ERR_UNKNOWN;

    /* The 256 possible values of a colour and of alpha as halves,
     * converted once. */
    for (int v = 0; v < 256; v++) {
        half_of[v] = igl_float_to_half((float)srgb_to_linear(v));
        alpha_half_of[v] = igl_float_to_half((float)v / 255.0f);
    }

    /* One chunk of every channel: at most 1024 * 65536 * (4*2 + 4) bytes
     * by the image limits, well inside size_t. */
    {
        size_t per_line = 0, off = 0;
        for (int i = 0; i < nplanes; i++)
            per_line += (size_t)w * (planes[i].type == EXR_PIXEL_HALF ? 2 : 4);
        scratch = malloc(per_line * (size_t)lpc);
        if (!scratch)
            return EXR_ERR_OUT_OF_MEMORY;
        for (int i = 0; i < nplanes; i++) {
            planes[i].data = scratch + off;
            off += (size_t)w * (size_t)lpc *
                   (planes[i].type == EXR_PIXEL_HALF ? 2 : 4);
        }
    }

    memset(&enc, 0, sizeof enc);
    for (int y0 = 0; y0 < h && rc == EXR_ERR_SUCCESS; y0 += lpc) {
        exr_chunk_info_t cinfo;
        const int first = !enc_ready;
        int lines;

        rc = exr_write_scanline_chunk_info(ctx, part, y0, &cinfo);
        if (rc != EXR_ERR_SUCCESS)
            break;
        lines = cinfo.height;
        if (lines < 1 || lines > lpc || y0 + lines > h) {
            rc = EXR_ERR_UNKNOWN;
            break;
        }
        /* EXR line y counts from the top; framebuffer row 0 is the bottom. */
        for (int l = 0; l < lines; l++) {
            size_t src = (size_t)(h - 1 - (y0 + l)) * (size_t)w;
            size_t dst = (size_t)l * (size_t)w;
            for (int i = 0; i < nplanes; i++) {
                if (planes[i].shift < 0) {
                    memcpy((float *)planes[i].data + dst, img->depth + src,
                           (size_t)w * sizeof(float));
                    continue;
                }
                uint16_t *d = (uint16_t *)planes[i].data + dst;
                const uint32_t *s = img->rgba + src;
                const uint16_t *to_half =
                    planes[i].shift == 24 ? alpha_half_of : half_of;
                for (int x = 0; x < w; x++)
                    d[x] = to_half[s[x] >> planes[i].shift & 0xff];
            }
        }
        rc = enc_ready ? exr_encoding_update(ctx, part, &cinfo, &enc)
                       : exr_encoding_initialize(ctx, part, &cinfo, &enc);
        if (rc != EXR_ERR_SUCCESS)
            break;
        enc_ready = 1;
        /* The library lists channels sorted by name (A, B, G, R, Z), not
         * in the order they were added: match them by name. */
        for (int c = 0; c < enc.channel_count; c++) {
            exr_coding_channel_info_t *ch = &enc.channels[c];
            const struct plane *pl = NULL;
            for (int i = 0; i < nplanes; i++)
                if (strcmp(ch->channel_name, planes[i].name) == 0)
                    pl = &planes[i];
            if (!pl) {
                rc = EXR_ERR_UNKNOWN;
                break;
            }
            ch->user_bytes_per_element = pl->type == EXR_PIXEL_HALF ? 2 : 4;
            ch->user_data_type = (uint16_t)pl->type;
            ch->user_pixel_stride = ch->user_bytes_per_element;
            ch->user_line_stride = ch->user_bytes_per_element * w;
            ch->encode_from_ptr = pl->data;
        }
        if (rc == EXR_ERR_SUCCESS && first)
            rc = exr_encoding_choose_default_routines(ctx, part, &enc);
        if (rc == EXR_ERR_SUCCESS)
            rc = exr_encoding_run(ctx, part, &enc);
    }
    if (enc_ready) {
        exr_result_t drc = exr_encoding_destroy(ctx, &enc);
        if (rc == EXR_ERR_SUCCESS)
            rc = drc;
    }
    free(scratch);
    return rc;
}

int igl_image_write_exr_fd(int fd, const char *name,
                           const struct igl_image *img, char *err,
                           size_t errlen)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_context_t ctx = NULL;
    struct exr_out out;
    exr_result_t rc;

    if (igl_image_check(img, name, err, errlen))
        return -1;
    memset(&out, 0, sizeof out);
    out.fd = fd;
    init.error_handler_fn = on_error;
    init.user_data = &out;
    init.write_fn = on_write;
    /* With a write function of our own the mode is ignored and the name
     * only labels messages: the caller owns the file and its removal. */
    rc = exr_start_write(&ctx, name ? name : "image.exr",
                         EXR_WRITE_FILE_DIRECTLY, &init);
    if (rc == EXR_ERR_SUCCESS)
        rc = write_image(ctx, img);
    if (ctx) {
        /* exr_finish writes the chunk offset table, so it can fail too. */
        exr_result_t frc = exr_finish(&ctx);
        if (rc == EXR_ERR_SUCCESS)
            rc = frc;
    }
    if (rc == EXR_ERR_SUCCESS)
        return 0;
    if (out.write_errno)
        return igl_image_fail(err, errlen, name, "%s",
                              strerror(out.write_errno));
    return igl_image_fail(err, errlen, name, "OpenEXR: %s",
                          out.msg[0] ? out.msg
                                     : exr_get_default_error_message(rc));
}
