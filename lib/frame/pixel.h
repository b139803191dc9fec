/* SPDX-License-Identifier: MIT */
/*
 * pixel.h - the pixel-transfer stage: rectangles and runs of pixels
 * between memory and the framebuffer (lrectread/lrectwrite, rectread/
 * rectwrite, crectread/crectwrite, readpixels/writepixels, readRGB/
 * writeRGB, rectcopy) with rectzoom and the pixmode formats.
 */
#ifndef IGL_PIXEL_H
#define IGL_PIXEL_H

#include "context.h"
#include "raster.h"

/* The window's raster target with its clip rectangle narrowed to the
 * viewport as well as the screen mask (what text and pixel writes may
 * touch); 0 when nothing can be drawn. */
int igl_pixel_target(struct igl_context *c, struct igl_window *w,
                     struct igl_raster_target *t);

/* The bytes of one element of a caller's pixel array of element_size
 * bytes: 4 where the elements are 4 bytes (an unsigned long on the IRIS),
 * else an unsigned long (irisgl.h, "64-bit out-parameters"). */
size_t igl_pixel_word(size_t element_size);

#endif
