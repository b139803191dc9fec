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
 * screen mask inside the window); returns 0 when nothing can be drawn
 * (nor while picking, selecting or feeding back).  For the bands: t is
 * drawn through igl_bands_*; whoever then draws marks the window dirty
 * (changed since written). */
int igl_frame_target(struct igl_context *c, struct igl_window *w,
                     struct igl_raster_target *t);

/* ---- the framebuffer door -------------------------------------------
 * Primitives and clears reach the buffers through the bands, which may
 * still be drawing them on other threads.  Everything else that touches
 * a window's buffers comes through here, and these calls wait for the
 * bands first, so their callers never do. */

/* Returns when everything drawn so far is in the buffers: before
 * reading them (igl_frame_read, readdisplay, output), swapping, or
 * reallocating and freeing them. */
void igl_frame_settle(struct igl_context *c);

/* For drawing on the calling thread (pixel writes, text): the target as
 * igl_frame_target gives it with its clip narrowed to the viewport too,
 * after the bands are settled; 0 when nothing can be drawn.  The caller
 * marks the window dirty when it changes a pixel. */
int igl_frame_direct(struct igl_context *c, struct igl_window *w,
                     struct igl_raster_target *t);

/* Swaps a double-buffered window's buffers (after settling them). */
void igl_frame_swap(struct igl_context *c, struct igl_window *w);

/* Reads a rectangle (pixels outside the window read as 0); the caller
 * has settled the framebuffer (igl_frame_settle) first. */
long igl_frame_read(struct igl_window *w, long x1, long y1, long x2, long y2,
                    unsigned long *out);
void igl_frame_write(struct igl_context *c, struct igl_window *w, long x1,
                     long y1, long x2, long y2, const unsigned long *in);

#endif
