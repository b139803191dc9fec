/* SPDX-License-Identifier: MIT */
/*
 * select.h - the selection stage: picking, selecting and feedback.
 *
 * While pick, gselect or feedback is in effect, the route's sink
 * (route.h) is this stage's: every primitive that survived clipping (in
 * window coordinates) comes here instead of the rasterizer; nothing
 * reaches the framebuffer.  The name stack lives here too.
 */
#ifndef IGL_SELECT_H
#define IGL_SELECT_H

#include "context.h"
#include "raster.h"

/* ops (see ops.def) */
void igl_select_initnames(struct igl_context *c);
void igl_select_loadname(struct igl_context *c, long name);
void igl_select_pushname(struct igl_context *c, long name);
void igl_select_popname(struct igl_context *c);
void igl_select_passthrough(struct igl_context *c, long token);

#endif
