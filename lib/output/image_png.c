/* SPDX-License-Identifier: MIT */
/*
 * image_png.c - the PNG writer: a frame to an 8-bit RGB or RGBA PNG.
 *
 * Owns the libpng side of the output stage.  It uses libpng's simplified
 * API, which turns the bottom-up frame the right way up (a negative row
 * stride), tags the file sRGB (an sRGB chunk: the framebuffer's 8-bit
 * values are what the IRIS sent to its monitor, i.e. display-encoded
 * colour) and reports every error as a message instead of a longjmp, so
 * nothing jumps out of the library, aborts, or prints on its own.
 */
#include "image.h"

#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The framebuffer's 0xAABBGGRR words as bytes in memory: R G B A on a
 * little-endian machine, A B G R on a big-endian one. */
static png_uint_32 rgba_word_format(void)
{
    const uint32_t one = 1;
    unsigned char first;

    memcpy(&first, &one, 1);
    return first ? PNG_FORMAT_RGBA : PNG_FORMAT_ABGR;
}

/* The RGB bytes of a frame without alpha, rows in framebuffer order;
 * NULL when out of memory (width * height is within the image limits). */
static png_bytep rgb_copy(const struct igl_image *img)
{
    size_t n = (size_t)img->width * (size_t)img->height;
    png_bytep out = malloc(n * 3), d = out;

    for (size_t i = 0; out && i < n; i++) {
        uint32_t p = img->rgba[i];
        *d++ = (png_byte)(p & 0xff);
        *d++ = (png_byte)(p >> 8 & 0xff);
        *d++ = (png_byte)(p >> 16 & 0xff);
    }
    return out;
}

int igl_image_write_png_fd(int fd, const char *name,
                           const struct igl_image *img, char *err,
                           size_t errlen)
{
    png_image im;
    png_bytep rgb = NULL;
    const void *pixels = img->rgba;
    png_int_32 stride;
    FILE *fp;
    int dupfd, ok, write_errno = 0;

    if (igl_image_check(img, name, err, errlen))
        return -1;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    im.width = (png_uint_32)img->width;
    im.height = (png_uint_32)img->height;
    im.format = img->has_alpha ? rgba_word_format() : PNG_FORMAT_RGB;
    if (!img->has_alpha && !(pixels = rgb = rgb_copy(img)))
        return igl_image_fail(err, errlen, name, "%s", strerror(ENOMEM));
    /* Negative: the first row in memory is the bottom of the picture. */
    stride = -(png_int_32)PNG_IMAGE_ROW_STRIDE(im);
    /* stdio on a duplicate, so the caller's descriptor stays open. */
    dupfd = dup(fd);
    fp = dupfd < 0 ? NULL : fdopen(dupfd, "wb");
    if (!fp) {
        int e = errno;
        if (dupfd >= 0)
            close(dupfd);
        free(rgb);
        return igl_image_fail(err, errlen, name, "%s", strerror(e));
    }
    errno = 0;
    ok = png_image_write_to_stdio(&im, fp, 0, pixels, stride, NULL);
    if (fflush(fp) != 0 || ferror(fp))
        write_errno = errno ? errno : EIO;
    if (fclose(fp) != 0 && !write_errno)
        write_errno = errno ? errno : EIO;
    free(rgb);
    if (write_errno) {
        png_image_free(&im);
        return igl_image_fail(err, errlen, name, "%s", strerror(write_errno));
    }
    if (!ok) {
        int rc = igl_image_fail(err, errlen, name, "libpng: %s", im.message);
        png_image_free(&im);
        return rc;
    }
    return 0;
}
