/* SPDX-License-Identifier: MIT */
/*
 * raster.h - the interface of the scan-conversion stage: window-space
 * polygons, lines and points to pixels, with the z test, Gouraud or flat
 * colour, stipples, masks, logic ops and blending.  It stands on its own
 * small types (no context: the stage can be read and tested apart); the
 * hot loops behind it are in raster_span.c, raster_edge.c,
 * raster_polygon.c and raster_line.c (raster_int.h says which holds what).
 *
 * Tokens in the mode (zfunc, blend_src/blend_dst, logicop) are IRIS GL's
 * ZF_*, BF_* and LO_* values (irisgl.h).
 */
#ifndef IGL_RASTER_H
#define IGL_RASTER_H

#include <stddef.h>
#include <stdint.h>

/* The IRIS-4D's 24-bit signed z range (getgdesc GD_ZMIN, GD_ZMAX): what
 * the z-buffer stores. */
#define IGL_ZMIN (-0x800000L)
#define IGL_ZMAX 0x7fffffL

/* 8 subpixel bits: vertices are snapped once to 24.8 fixed point. */
#define IGL_SUBPIXEL_BITS 8
#define IGL_SUBPIXEL_ONE (1 << IGL_SUBPIXEL_BITS)

struct igl_rect {
    int left, right, bottom, top;       /* inclusive pixel bounds */
};

/* Memory the rasterizer reuses between polygons (its edge lists): size
 * bytes at buf, grown as needed, freed by the owner. */
struct igl_raster_work {
    void *buf;
    size_t size;
};

/* Where fragments go. */
struct igl_raster_target {
    struct igl_raster_work *work;
    uint32_t *color[2];         /* draw buffers; color[1] may be NULL */
    int32_t *z;
    int width, height;
    struct igl_rect clip;       /* inclusive pixel rectangle, inside the
                                   framebuffer */
    /* The tile window: only pixels inside both clip and tile are written.
     * clip alone decides where edges and spans start their interpolation,
     * so a pixel inside the tile gets exactly the colour, depth and
     * stipple phase it gets with tile == clip (the untiled draw), which
     * is what every target builder sets (igl_frame_target). */
    struct igl_rect tile;
};

/* How fragments are made.  Build it with igl_fragment_mode (fragment.h),
 * which fills every field from the window's state; whoever draws pixels
 * (text, arcs, ...) goes through it, so indices, masks, logic ops,
 * patterns and drawing modes apply to everything alike. */
struct igl_raster_mode {
    int flat;                   /* one colour for the whole primitive */
    /* Colours: r, g, b, a in 0..1 in an RGB target; in a colour-index
     * target (index set) channel 0 is the colour index itself, 0..planes,
     * and the other channels are ignored. */
    float flat_color[4];
    /* Every field below is off when zero, so a mode cleared with memset
     * draws plain solid fragments as before. */
    int index;                  /* the target stores colour indices */
    uint32_t planes;            /* index targets: the bits pixels have */
    uint32_t keepmask;          /* bits no fragment may change (writemask) */
    int logicop_on;             /* logicop other than LO_SRC ... */
    int logicop;                /* ... the LO_* operation */
    /* Polygon stipple: NULL for solid, else pattern_size rows of
     * pattern_size / 16 shorts, bottom row first, most significant bit
     * leftmost (defpattern(3G)), anchored at the window's pixel (0, 0). */
    const unsigned short *pattern;
    int pattern_size;
    /* Line stipple when lsrepeat > 0: pixel k of a segment is drawn when
     * bit (k / lsrepeat) % 16 of linestyle is set, least significant bit
     * first (deflinestyle(3G), lsrepeat(3G)); it restarts at every
     * segment. */
    unsigned short linestyle;
    int lsrepeat;
    /* Where the segment began before clipping cut it (window pixels), so
     * the style keeps its phase; unset: the p0 igl_raster_line gets. */
    int ls_origin_set;
    double ls_origin[2];
    int64_t ls_phase;           /* style pixels used by earlier segments */
    int lsbackup;               /* the last two pixels are drawn anyway */
    int ztest;                  /* zbuffer(TRUE): test and maybe write z */
    int zfunc;                  /* ZF_* */
    int zwrite;
    int blend_src, blend_dst;   /* BF_*; BF_ONE, BF_ZERO is no blending */
    int inclusive;              /* old-style polygon coverage */
    /* afunction(3G): RGB fragments whose alpha (0..255) fails
     * "alpha afunc aref" are dropped before the z test; AF_* are the
     * ZF_* comparisons. */
    int atest;
    int afunc, aref;
};

/* Whether the mode's polygon stipple lets pixel (x, y) (x, y >= 0) be
 * drawn. */
static inline int igl_raster_pattern_on(const struct igl_raster_mode *m,
                                        int64_t x, int64_t y)
{
    int size = m->pattern_size, words = size / 16;
    int px = (int)(x % size), py = (int)(y % size);
    unsigned short row = m->pattern[py * words + px / 16];
    return (row >> (15 - px % 16)) & 1;
}

/* A polygon snapped to fixed point: X, Y in 1/256 pixel, y up, pixel
 * centres at 256*i + 128; z in z-buffer units; colours 0..1. */
struct igl_raster_polygon {
    int n;
    const int32_t *X, *Y;
    const double *z;
    const float (*color)[4];
};

/* Snaps a window coordinate (pixels) to fixed point. */
int32_t igl_raster_snap(float v);

/* Twice the signed area of the snapped polygon, in 1/256-pixel squared
 * units (positive: counter-clockwise on the y-up screen), as a double
 * whose sign is exact. */
double igl_raster_area2(const int32_t *X, const int32_t *Y, int n);

void igl_raster_fill_polygon(const struct igl_raster_target *t,
                             const struct igl_raster_mode *m,
                             const struct igl_raster_polygon *p);

/* Lines include both end pixels; colours are interpolated unless the
 * mode is flat.  width >= 1 replicates along the minor axis. */
void igl_raster_line(const struct igl_raster_target *t,
                     const struct igl_raster_mode *m,
                     const float p0[2], double z0, const float c0[4],
                     const float p1[2], double z1, const float c1[4],
                     int width);

void igl_raster_point(const struct igl_raster_target *t,
                      const struct igl_raster_mode *m,
                      const float p[2], double z, const float c[4]);

#endif
