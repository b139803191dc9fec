/* SPDX-License-Identifier: MIT */
/*
 * cmap.h - colour-map tools: depth cueing, shade ranges, the multimap
 * organisation of the colour map, blinking, cycling and the gamma ramp.
 */
#ifndef IGL_CMAP_H
#define IGL_CMAP_H

#include "context.h"

/* ops (see ops.def) */
void igl_cmap_shaderange(struct igl_context *c, long lo, long hi, long z1,
                         long z2);
void igl_cmap_rgbrange(struct igl_context *c, long lo, long hi, long z1,
                       long z2);
void igl_cmap_depthcue(struct igl_context *c, long on);

/* The depth-cued colour at window depth z (z-buffer units): a colour index
 * in out[0] (colour-index planes) or RGB in out[0..2], 0..1. */
void igl_cmap_cue(const struct igl_state *st, int index, double z,
                  float out[4]);

/* A window's depth-cue state: off, lshaderange(0, 7, GD_ZMIN, GD_ZMAX)
 * (lshaderange(3G)'s default) and lRGBrange from black to white. */
void igl_cmap_state_init(struct igl_state *st);

/* Fills map (entries long) with the colour map SGI's makemap loaded at
 * login for a screen whose colour-map windows have planes bitplanes. */
void igl_cmap_login_map(short (*map)[3], long entries, int planes);

/* Resets the gamma ramp to the identity (greset). */
void igl_cmap_gamma_init(struct igl_context *c);

#endif
