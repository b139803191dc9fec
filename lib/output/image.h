/* SPDX-License-Identifier: MIT */
/*
 * image.h - the image-output stage: a finished frame to a file.
 *
 * The frame stage hands over a plain description of the visible buffer;
 * image.c picks the writer from the path's extension (.png through
 * libpng, .exr through OpenEXR's C core), writes to a registered
 * temporary file in the same directory (tempfile.h) and renames it into
 * place, so a failed or interrupted write never leaves a truncated file
 * under the final name.
 *
 * Everything here is internal (hidden visibility); only the frame stage
 * and the tests call it.
 */
#ifndef IGL_IMAGE_H
#define IGL_IMAGE_H

#include <stddef.h>
#include <stdint.h>
#include "irisgl.h"

struct igl_image {
    int width;
    int height;
    const uint32_t *rgba;   /* 0xAABBGGRR (red in the low byte), row 0 at
                               the bottom, stride = width */
    int has_alpha;          /* write an alpha channel (PNG RGBA, EXR A) */
    const float *depth;     /* optional, width*height values laid out like
                               rgba: the EXR Z channel (see design notes);
                               NULL writes no Z */
};

/* The largest image accepted: each side at most IGL_IMAGE_MAX_SIDE and at
 * most IGL_IMAGE_MAX_PIXELS pixels (1 GiB of RGBA), so that no size
 * arithmetic can overflow and a corrupt size fails cleanly. */
#define IGL_IMAGE_MAX_SIDE 65536
#define IGL_IMAGE_MAX_PIXELS ((size_t)IRISGL_IMAGE_MAX_PIXELS)

/* Writes img to path; the format follows the extension (case-insensitive
 * .png or .exr).  Returns 0, or -1 with a one-line reason in err, of the
 * form "cannot write <path>: <why>".  On failure any file already at path
 * is left untouched and no temporary file remains.  The new file gets the
 * mode a plain creat() would give (0666 minus the umask).  err may be NULL;
 * a message longer than errlen is cut short. */
int igl_image_write(const char *path, const struct igl_image *img,
                    char *err, size_t errlen);

/* The first half of igl_image_write: the complete image in a registered
 * temporary next to path, whose malloc'd name is put in *tmp; the caller
 * renames it into place with igl_tempfile_commit (or discards it).  0, or
 * -1 with the reason in err and no temporary left. */
int igl_image_write_temp(const char *path, const struct igl_image *img,
                         char **tmp, char *err, size_t errlen);

/* Whether the format path's extension names keeps a depth channel (EXR),
 * so the caller knows whether to compute one. */
int igl_image_stores_depth(const char *path);

/* Whether path's extension names a format there is a writer for. */
int igl_image_known_format(const char *path);

/* The format encoders, called by igl_image_write_temp only.  Each writes
 * the whole file to fd, which must be an empty regular file open for
 * writing (the temporary: the EXR writer places data by absolute offset),
 * and names the file `name` in its messages.  fd is left open: the caller
 * closes it and checks that close. */
int igl_image_write_png_fd(int fd, const char *name,
                           const struct igl_image *img, char *err,
                           size_t errlen);
int igl_image_write_exr_fd(int fd, const char *name,
                           const struct igl_image *img, char *err,
                           size_t errlen);

/* Checks that img can be written (sizes within the limits above, pixels
 * present).  Returns 0, or -1 with the reason in err, naming `name`. */
int igl_image_check(const struct igl_image *img, const char *name,
                    char *err, size_t errlen);

/* Puts "cannot write <name>: <fmt...>" into err (one line: control
 * characters become '?') and returns -1. */
int igl_image_fail(char *err, size_t errlen, const char *name,
                   const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* float to IEEE 754 binary16 bits, rounding to nearest even; overflow
 * becomes infinity, NaN stays NaN.  The EXR writer's half channels. */
uint16_t igl_float_to_half(float f);

#endif
