/* SPDX-License-Identifier: MIT */
/*
 * color.h - the current colour: RGB colour commands, colour-map indices
 * and mapcolor (the colour map itself is cmap.h's).
 */
#ifndef IGL_COLOR_H
#define IGL_COLOR_H

#include "context.h"

/* The RGB colour calls, so that messages name the one the program made. */
enum igl_color_call {
    IGL_CPACK, IGL_C3F, IGL_C4F, IGL_C3I, IGL_C4I, IGL_C3S, IGL_C4S,
    IGL_RGBCOLOR
};

/* ops (see ops.def) */
void igl_color_rgba(struct igl_context *c, float r, float g, float b, float a,
                    long call);
void igl_color_index(struct igl_context *c, long index);
void igl_color_mapcolor(struct igl_context *c, long index, long r, long g,
                        long b);

#endif
