/* SPDX-License-Identifier: MIT */
/*
 * planes.h - drawing modes, the system planes (overlay, underlay, pop-up,
 * cursor) and the one resolve from stored pixels to the colour shown.
 */
#ifndef IGL_PLANES_H
#define IGL_PLANES_H

#include "context.h"

/* Planes of each system kind on the IRIS-4D/70G: the 4 system planes
 * beside the 24 colour planes, 2 for the pop-up menus (shared with the
 * overlay or the underlay) and 2 for the cursor. */
#define PLANES_PER_KIND 2

/* The system plane kind a drawmode draws into, or -1 for NORMALDRAW. */
int igl_planes_kind(int drawmode);

/* Whether the window's current planes take colour indices (a colour-map
 * window, or any window drawing into a system plane). */
int igl_planes_index(const struct igl_window *w);

/* The mask of a value of planes bitplanes (the low planes bits). */
static inline uint32_t igl_planes_mask(int planes)
{
    return planes >= 32 ? 0xffffffffu : ((uint32_t)1 << planes) - 1;
}

/* Bitplanes the window has in a drawing mode (getplanes). */
int igl_planes_count(const struct igl_context *c, const struct igl_window *w,
                     int drawmode);

/* The window's buffer for a plane kind, allocated (cleared to 0) on first
 * use; NULL when memory runs out. */
uint32_t *igl_planes_buffer(struct igl_window *w, int kind);

/* A new window's system planes: overlay(2), underlay(0), onemap. */
void igl_planes_config_init(struct igl_config *cfg);

/* gconfig: the new configuration's planes and colour-map mode take
 * effect; write masks, logic op and drawing mode return to their
 * defaults (gconfig(3G)).  The caller has settled the framebuffer
 * (igl_frame_settle): planes given to the other kind are freed. */
void igl_planes_gconfig(struct igl_context *c, struct igl_window *w);

/* The drawing mode and write masks as gconfig leaves them: NORMALDRAW,
 * every plane writable, each mode's saved colour and mask cleared. */
void igl_planes_mode_reset(struct igl_state *st);

/* Loads the default maps of the system planes (greset). */
void igl_planes_map_init(struct igl_context *c);

/* The map entry (r, g, b) a colour index of the current drawing mode
 * names, for mapcolor and getmcolor. */
short *igl_planes_map_entry(struct igl_context *c, const struct igl_window *w,
                            long index);

/* The colour pixel i of buf (one of w's colour buffers) shows, packed
 * 0xAABBGGRR: overlay, pop-up and cursor planes over it, the underlay
 * under it, indices through their maps, the gamma ramp applied.  Every
 * reader of frames as RGB goes through this. */
uint32_t igl_frame_rgba(const struct igl_context *c,
                        const struct igl_window *w, const uint32_t *buf,
                        size_t i);

/* Whether buf's stored values differ from what is shown (colour-map
 * window, system planes in use, or a gamma ramp). */
int igl_frame_needs_resolve(const struct igl_context *c,
                            const struct igl_window *w);

/* The whole of buf resolved into out (width * height values). */
void igl_frame_resolve(const struct igl_context *c, const struct igl_window *w,
                       const uint32_t *buf, uint32_t *out);

#endif
