/* SPDX-License-Identifier: MIT */
/*
 * state.h - plain drawing-state settings: shading, z-buffer mode, facing,
 * blending, draw buffers and compatibility switches.  The stages that use
 * them read the values straight from struct igl_state.
 */
#ifndef IGL_STATE_H
#define IGL_STATE_H

#include "context.h"

void igl_state_shademodel(struct igl_context *c, long model);
void igl_state_zbuffer(struct igl_context *c, long on);
void igl_state_zfunction(struct igl_context *c, long func);
void igl_state_zwritemask(struct igl_context *c, long mask);
void igl_state_lsetdepth(struct igl_context *c, long near, long far);
void igl_state_backface(struct igl_context *c, long on);
void igl_state_frontface(struct igl_context *c, long on);
void igl_state_blendfunction(struct igl_context *c, long sfactor,
                             long dfactor);
void igl_state_frontbuffer(struct igl_context *c, long on);
void igl_state_backbuffer(struct igl_context *c, long on);
void igl_state_linewidth(struct igl_context *c, long width);
void igl_state_nmode(struct igl_context *c, long mode);

/* The draw buffers a configuration starts with (gconfig). */
void igl_state_default_buffers(struct igl_state *st, int doublebuffer);

#endif
