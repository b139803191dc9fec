/* SPDX-License-Identifier: MIT */
/*
 * pixmode.h - the pixel-transfer state of a window, as its state
 * (struct igl_state, context.h) embeds it; pixel.c sets and reads it.
 */
#ifndef IGL_PIXMODE_H
#define IGL_PIXMODE_H

#include <stdint.h>

/* pixmode(3G) and rectzoom(3G) state, all zero by default (pixel.c
 * reads size 0 as 32 and zoom 0 as 1). */
struct igl_pixmode {
    int shift;                  /* PM_SHIFT: left on write, right on read */
    int expand;                 /* PM_EXPAND: 1-bit data to c0/c1 */
    uint32_t c0, c1;            /* PM_C0, PM_C1 */
    int32_t add24;              /* PM_ADD24 */
    int size;                   /* PM_SIZE: bits per pixel in memory */
    long offset, stride;        /* PM_OFFSET, PM_STRIDE, in pixels */
    int ttob, rtol;             /* PM_TTOB, PM_RTOL */
    int zdata;                  /* PM_ZDATA: writes carry z values */
    float zoom_x, zoom_y;       /* rectzoom */
    int zdraw;                  /* zdraw(TRUE) */
};

#endif
