/* SPDX-License-Identifier: MIT */
/*
 * setup.h - what the polygon set-up on the drawing threads reads besides
 * the polygon (primitive_emit.c builds it, bands/ copies it into a batch
 * once for each run of polygons that share it), and each window's copy
 * of it, chosen once: rebuilt when one of the fields it comes from
 * changes, not for every polygon.
 */
#ifndef IGL_SETUP_H
#define IGL_SETUP_H

#include <stddef.h>

#include "light_state.h"
#include "raster.h"

/* The viewport as the window mapping uses it: NDC -1..1 covers the
 * pixel edges left .. right+1; z maps to lsetdepth's near .. far. */
struct igl_window_map {
    double cx, hx, cy, hy;      /* viewport centre and half size, pixels */
    double zn, zspan;           /* lsetdepth near, far - near */
};

/* The longest polygon stipple (defpattern(3G): 64 rows of 4 shorts). */
#define IGL_SETUP_PATTERN_SHORTS (64 * 4)

/* The viewport mapping, the culling, two-sided lighting and the polygon
 * mode (flat colour zero, its pattern's rows in pattern, pattern_shorts
 * of them, the pointer NULL). */
struct igl_setup_state {
    struct igl_window_map map;
    int backface, frontface, twoside;
    int pattern_shorts;
    struct igl_raster_mode mode;
    unsigned short pattern[IGL_SETUP_PATTERN_SHORTS];
};

/* A window's set-up state and what it was built from: the raster mode's
 * build (igl_fragment_mode_builds), the viewport, lsetdepth, backface,
 * frontface, two-sided lighting and the old-style polygons' inclusive
 * edges.  name is what the bands call its bytes (igl_bands_defer_polygon),
 * 0 until they name them; zeroed with the rest when the state is.
 * rebuilds counts the builds, for the state built from this one. */
struct igl_setup_cache {
    int valid;
    unsigned long rebuilds;
    unsigned long mode_builds;
    struct igl_rect viewport;
    long znear, zfar;
    int backface, frontface, twoside, inclusive;
    size_t bytes;               /* of state, through its pattern's rows */
    unsigned long name;
    struct igl_setup_state state;
};

/* The most bytes of the head of that state (setup.c). */
#define IGL_LIT_HEAD_MOST 64

/* A window's state for polygons whose vertices are lit on the drawing
 * threads (setup.c lays it out): a head with the normal matrix, a copy
 * of the lighting setups (light.h) and the set-up state above, with the
 * builds of the last two it was made from; name as above. */
struct igl_lit_cache {
    int valid;
    unsigned long setup_rebuilds, light_builds;
    size_t bytes;
    unsigned long name;
    _Alignas(16) unsigned char state[IGL_LIT_HEAD_MOST + IGL_LIGHT_COPY_MOST +
                                     sizeof(struct igl_setup_state)];
};

#endif
