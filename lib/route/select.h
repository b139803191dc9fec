/* SPDX-License-Identifier: MIT */
/*
 * select.h - the selection stage: picking, selecting and feedback.
 *
 * While pick, gselect or feedback is in effect, the primitive stage hands
 * every primitive that survived clipping (in window coordinates) to this
 * stage instead of the rasterizer; nothing reaches the framebuffer.  The
 * name stack lives here too.
 */
#ifndef IGL_SELECT_H
#define IGL_SELECT_H

#include "context.h"
#include "raster.h"

enum igl_select_kind { IGL_SEL_POINT, IGL_SEL_LINE, IGL_SEL_POLYGON };

/* Whether primitives go to this stage rather than to the rasterizer. */
int igl_select_active(const struct igl_context *c);

/* A primitive that survived clipping, snapped to window coordinates as
 * the rasterizer takes it (points: 1 vertex, lines: 2). */
void igl_select_primitive(struct igl_context *c, struct igl_window *w,
                          enum igl_select_kind kind,
                          const struct igl_raster_polygon *p);

/* Notes a vertex the clipper sees (clip space) in the hit code while
 * picking or selecting. */
void igl_select_note_clip(struct igl_context *c, const float clip[4]);

/* ops (see ops.def) */
void igl_select_initnames(struct igl_context *c);
void igl_select_loadname(struct igl_context *c, long name);
void igl_select_pushname(struct igl_context *c, long name);
void igl_select_popname(struct igl_context *c);
void igl_select_passthrough(struct igl_context *c, long token);

#endif
