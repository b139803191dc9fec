/* SPDX-License-Identifier: MIT */
/*
 * image_check.c - what the image writers share beneath the format
 * choice (image.c) and the encoders (image_png.c, image_exr.c): the
 * check of an image description against the size limits, and the
 * one-line "cannot write <name>: <why>" message every failure returns.
 */
#include "image.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>

int igl_image_fail(char *err, size_t errlen, const char *name,
                   const char *fmt, ...)
{
    va_list ap;
    int n;

    if (!err || errlen == 0)
        return -1;
    n = snprintf(err, errlen, "cannot write %s: ", name ? name : "(no name)");
    if (n >= 0 && (size_t)n < errlen) {
        va_start(ap, fmt);
        vsnprintf(err + n, errlen - (size_t)n, fmt, ap);
        va_end(ap);
    }
    /* The caller prints this as one line of a log; a path or a library
     * message with a newline in it must not break that. */
    for (char *p = err; *p; p++)
        if ((unsigned char)*p < 0x20 || *p == 0x7f)
            *p = '?';
    return -1;
}

int igl_image_check(const struct igl_image *img, const char *name,
                    char *err, size_t errlen)
{
    if (!img)
        return igl_image_fail(err, errlen, name, "no image");
    if (img->width <= 0 || img->height <= 0)
        return igl_image_fail(err, errlen, name, "bad image size %dx%d",
                              img->width, img->height);
    /* Both sides are bounded first, so the product below is at most
     * 2^32 and cannot overflow size_t on any machine this builds for. */
    if (img->width > IGL_IMAGE_MAX_SIDE || img->height > IGL_IMAGE_MAX_SIDE ||
        (uint64_t)img->width * (uint64_t)img->height > IGL_IMAGE_MAX_PIXELS)
        return igl_image_fail(err, errlen, name,
                              "image size %dx%d is too large (at most %d "
                              "per side and %zu pixels)",
                              img->width, img->height, IGL_IMAGE_MAX_SIDE,
                              (size_t)IGL_IMAGE_MAX_PIXELS);
    if (!img->rgba)
        return igl_image_fail(err, errlen, name, "no pixels");
    return 0;
}
