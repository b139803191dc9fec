/* SPDX-License-Identifier: MIT */
/*
 * pixel.h - the pixel-transfer stage: rectangles and runs of pixels
 * between memory and the framebuffer (lrectread/lrectwrite, rectread/
 * rectwrite, crectread/crectwrite, readpixels/writepixels, readRGB/
 * writeRGB, rectcopy) with rectzoom and the pixmode formats.
 */
#ifndef IGL_PIXEL_H
#define IGL_PIXEL_H

#include <stddef.h>
#include <stdint.h>

/* The bytes of one element of a caller's pixel array of element_size
 * bytes: 4 where the elements are 4 bytes (an unsigned long on the IRIS),
 * else an unsigned long (irisgl.h, "64-bit out-parameters": on the IRIS
 * an unsigned long was 4 bytes).  Any other size, a row of a
 * two-dimensional array among them, is taken as unsigned long, as the
 * unsized calls take it. */
static inline size_t igl_pixel_word(size_t element_size)
{
    return element_size == sizeof(uint32_t) ? sizeof(uint32_t)
                                            : sizeof(unsigned long);
}

#endif
