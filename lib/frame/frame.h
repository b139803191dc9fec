/* SPDX-License-Identifier: MIT */
/*
 * frame.h - the framebuffer stage: colour and z buffers of a window,
 * clearing, swapping, reading and writing pixel rectangles, and the
 * raster target a primitive draws into.
 */
#ifndef IGL_FRAME_H
#define IGL_FRAME_H

#include "context.h"
#include "raster.h"

/* ops (see ops.def) */
void igl_frame_clear(struct igl_context *c);
void igl_frame_zclear(struct igl_context *c);
void igl_frame_czclear(struct igl_context *c, long cval, long zval);

/* (Re)allocates the buffers for a size and configuration: colour cleared
 * to black, z to GD_ZMAX.  Returns 0, or -1 when memory runs out (the
 * old buffers are kept then). */
int igl_frame_alloc(struct igl_framebuffer *fb, int width, int height,
                    int doublebuffer);
void igl_frame_release(struct igl_framebuffer *fb);

/* The buffer on screen, and the one being drawn when double-buffered. */
uint32_t *igl_frame_visible(const struct igl_window *w);

/* Fills t with the window's draw buffers and the clip rectangle (the
 * screen mask inside the window); returns 0 when nothing can be drawn.
 * Whoever then draws marks the window dirty (changed since written). */
int igl_frame_target(struct igl_context *c, struct igl_window *w,
                     struct igl_raster_target *t);

void igl_frame_swap(struct igl_window *w);

long igl_frame_read(struct igl_window *w, long x1, long y1, long x2, long y2,
                    unsigned long *out);
void igl_frame_write(struct igl_context *c, struct igl_window *w, long x1,
                     long y1, long x2, long y2, const unsigned long *in);

#endif
