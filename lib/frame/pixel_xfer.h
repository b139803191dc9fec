/* SPDX-License-Identifier: MIT */
/*
 * pixel_xfer.h - the 4D's pixel-transfer operations on rectangles of
 * RGB pixels (pixel_xfer.c): scale and bias, convolution, colour maps,
 * histogram and minimum/maximum, and the component lrectread and
 * readRGB return.  pixel.c hands its rectangles through here.
 */
#ifndef IGL_PIXEL_XFER_H
#define IGL_PIXEL_XFER_H

#include "context.h"

/* Whether a write of the window's pixels must go through
 * igl_xfer_write (some operation is on and the window is RGB). */
int igl_xfer_active(const struct igl_context *c, const struct igl_window *w);

/* Runs the transfer on the w x h rectangle px (ABGR, bottom row first).
 * Returns a malloc'd result of *rw x *rh pixels to write (convolution
 * with CV_REDUCE shrinks it), or NULL when nothing is to be written:
 * the histogram or minmax took the pixels, or memory ran out (after a
 * warning).  px is left as it was. */
unsigned long *igl_xfer_write(struct igl_context *c, const char *call,
                              const unsigned long *px, long w, long h,
                              long *rw, long *rh);

/* For a read of n pixels px (ABGR): whether the histogram or minmax
 * takes them (and the array is then not written); they are counted. */
int igl_xfer_read_sunk(struct igl_context *c, const struct igl_window *w,
                       const unsigned long *px, size_t n);

/* The value lrectread stores for pixel v under readcomponent (RGB
 * windows): v itself, or the chosen component in the low byte. */
unsigned long igl_xfer_component(const struct igl_context *c,
                                 unsigned long v);

/* readcomponent's choice: -1 for all of ABGR, else 0 red .. 3 alpha. */
int igl_xfer_read_channel(const struct igl_context *c);

#endif
