/* SPDX-License-Identifier: MIT */
/*
 * fragment.h - the per-fragment drawing state (write masks, logic
 * operations, line styles, polygon patterns, smoothing) and the raster
 * mode built from a window's whole drawing state.
 */
#ifndef IGL_FRAGMENT_H
#define IGL_FRAGMENT_H

#include "context.h"
#include "raster.h"

/* Fills m from the window's state for a primitive: shading, z test,
 * blending, colour index or RGB target, write mask, logic op, pattern
 * (polygons: pass polygon = 1), line style, and flat_color = the current
 * colour (an index in channel 0 when m->index).  Everything that draws
 * pixels builds its mode here.  The window keeps the mode between calls
 * (struct igl_mode_cache): whoever changes a field it reads calls
 * igl_state_mode_changed. */
void igl_fragment_mode(const struct igl_context *c, struct igl_window *w,
                       struct igl_raster_mode *m, int polygon, int inclusive);

/* How many times the window's raster mode has been built: the same
 * number means the same mode, so what is built from it (the polygon
 * set-up state, primitive/setup.h) need not be built again.  Builds the
 * mode first if it is stale. */
unsigned long igl_fragment_mode_builds(const struct igl_context *c,
                                       struct igl_window *w);

/* ops (see ops.def) */
void igl_fragment_writemask(struct igl_context *c, long mask, long call);
void igl_fragment_rgbwritemask(struct igl_context *c, long r, long g, long b);
void igl_fragment_logicop(struct igl_context *c, long op);
void igl_fragment_linestyle(struct igl_context *c, long n);
void igl_fragment_lsrepeat(struct igl_context *c, long factor);
void igl_fragment_resetls(struct igl_context *c, long on);
void igl_fragment_lsbackup(struct igl_context *c, long on);
void igl_fragment_pntsize(struct igl_context *c, long n);
void igl_fragment_afunction(struct igl_context *c, long ref, long func);
void igl_fragment_pattern(struct igl_context *c, long n);

/* The writemask calls, so that messages name the one the program made. */
enum { IGL_WRITEMASK, IGL_WMPACK };

/* A window's fragment state after winopen (and greset). */
void igl_fragment_state_init(struct igl_state *st);


/* getgdesc answers for write masks, logic ops, patterns, smoothing,
 * colour maps and the system planes; 0 for inquiries it does not know. */
long igl_fragment_gdesc(long inquiry);

#endif
