/* SPDX-License-Identifier: MIT */
/*
 * cmap.h - the colour map (struct igl_cmap, embedded in the context)
 * and its tools: depth cueing, shade ranges, the multimap organisation
 * of the colour map, blinking, cycling and the gamma ramp.  context.h
 * includes this header, so it includes nothing of the library's but
 * irisgl.h.
 */
#ifndef IGL_CMAP_H
#define IGL_CMAP_H

#include "irisgl.h"

struct igl_context;
struct igl_state;

#define IGL_COLORMAP_SIZE 4096
/* Bitplanes of a colour-map window (getplanes; 4096 map entries). */
#define IGL_CMAP_PLANES 12

/* The system planes beside the normal colour planes, each a colour-map
 * plane of its own (drawmode(3G)): overlay, underlay, pop-up, cursor.
 * Their small maps are part of the colour map. */
enum igl_plane_kind { IGL_PLANE_OVER, IGL_PLANE_UNDER, IGL_PLANE_PUP,
                      IGL_PLANE_CURSOR, IGL_PLANE_KINDS };
#define IGL_PLANE_MAP_SIZE 16           /* up to 4 planes per kind */

/* The colour map of the process (mapcolor writes it, the frame's resolve
 * in planes.c reads it when a frame is shown), with the system planes'
 * maps and the gamma ramp every frame passes through.  One per process:
 * the IRIS-4D has one colour map, whatever the windows. */
struct igl_cmap {
    short map[IGL_COLORMAP_SIZE][3];
    int multimap;                       /* in effect: 16 maps of 256 */
    int current_map;                    /* setmap */
    short plane_map[IGL_PLANE_KINDS][IGL_PLANE_MAP_SIZE][3];
    unsigned char gamma[3][256];        /* gammaramp, applied on output */
    int gamma_set;                      /* not the identity */
};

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

/* Loads the colour map a program finds at start (the one SGI's makemap
 * loaded at login), the system planes' maps and the identity gamma. */
void igl_cmap_init(struct igl_context *c);

/* greset and ginit: entries 0..7 become black, red, green, yellow, blue,
 * magenta, cyan, white again, the others keep their colours; the system
 * planes' maps and the gamma ramp start again. */
void igl_cmap_reset(struct igl_context *c);

#endif
