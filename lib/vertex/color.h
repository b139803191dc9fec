/* SPDX-License-Identifier: MIT */
/*
 * color.h - the current colour: RGB colour commands, colour-map indices
 * and the colour map itself.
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

/* Loads the colour map a program finds at start (the login session's:
 * igl_cmap_login_map), the system planes' maps and the identity gamma. */
void igl_color_map_init(struct igl_context *c);

/* greset and ginit: entries 0..7 become black, red, green, yellow, blue,
 * magenta, cyan, white again; the others keep their colours. */
void igl_color_map_reset(struct igl_context *c);

#endif
