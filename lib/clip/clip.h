/* SPDX-License-Identifier: MIT */
/*
 * clip.h - clipping in homogeneous clip space, before the divide, against
 * the view volume -w <= x, y, z <= w and the plane w >= epsilon.
 */
#ifndef IGL_CLIP_H
#define IGL_CLIP_H

#include <float.h>
#include <math.h>
#include <stddef.h>

#define IGL_CLIP_MAX_ATTR 8
#define IGL_CLIP_PLANES 7

/* Keeps points behind (or at) the eye out of the divide. */
#define IGL_CLIP_W_EPSILON 1e-5

/* A clip-space position with the attributes interpolated along with it
 * (front and back RGBA). */
struct igl_clip_vertex {
    float p[4];
    float a[IGL_CLIP_MAX_ATTR];
};

/* Buffers the clipper reuses between polygons (owned by the caller).
 * It grows a buffer only when it holds fewer vertices than
 * IGL_CLIP_ROOM(n) for a polygon of n vertices, so a caller that must
 * not allocate (a drawing thread) may lend buffers that large. */
struct igl_clip_work {
    struct igl_clip_vertex *buf[2];
    size_t cap[2];
};

/* Each plane adds a vertex at most, and each pass asks for room for
 * twice what it is given. */
#define IGL_CLIP_ROOM(n) (2 * ((n) + IGL_CLIP_PLANES))

/* Bit i set: outside plane i (-x, +x, -y, +y, -z, +z, w epsilon).
 * Non-finite positions are outside all.  The sums are float: the sign of
 * a correctly rounded sum of two finite floats is the sign of the exact
 * sum (a non-zero sum of floats is at least the smallest subnormal, so it
 * never rounds to zero), so each test agrees with the clipper's double
 * plane distances. */
static inline unsigned igl_clip_outcode(const float p[4])
{
    float x = p[0], y = p[1], z = p[2], w = p[3];
    if (!(isfinite(x) && isfinite(y) && isfinite(z) && isfinite(w)))
        return (1u << IGL_CLIP_PLANES) - 1;
    return (unsigned)(w + x < 0) | (unsigned)(w - x < 0) << 1 |
           (unsigned)(w + y < 0) << 2 | (unsigned)(w - y < 0) << 3 |
           (unsigned)(w + z < 0) << 4 | (unsigned)(w - z < 0) << 5 |
           (unsigned)((double)w < IGL_CLIP_W_EPSILON) << 6;
}

/* Whether p is inside every plane: exactly igl_clip_outcode(p) == 0,
 * since w + x >= 0 and w - x >= 0 say -w <= x <= w, and a finite w at
 * least epsilon with |x|, |y|, |z| <= w leaves nothing non-finite (NaN
 * fails every comparison). */
static inline int igl_clip_inside(const float p[4])
{
    float w = p[3];
    return (fabsf(p[0]) <= w) & (fabsf(p[1]) <= w) & (fabsf(p[2]) <= w) &
           ((double)w >= IGL_CLIP_W_EPSILON) & (w <= FLT_MAX);
}

/* Clips polygon in[0..n-1] (nattr attributes each); returns the clipped
 * polygon (inside work, or in itself when nothing needs clipping) and
 * its vertex count in *nout (0: nothing left). */
const struct igl_clip_vertex *igl_clip_polygon(struct igl_clip_work *work,
                                               const struct igl_clip_vertex *in,
                                               long n, int nattr, long *nout);

/* Clips the segment a-b in place; returns 0 when nothing is left. */
int igl_clip_line(struct igl_clip_vertex *a, struct igl_clip_vertex *b,
                  int nattr);

void igl_clip_free(struct igl_clip_work *work);

#endif
