/* SPDX-License-Identifier: MIT */
/*
 * raster_int.h - what the rasterizer's own files share, and nothing
 * outside them sees: fixed-point helpers, the span and edge records, the
 * state one primitive's spans share, and the calls between the files:
 *
 *   raster_span.c     fragments and span loops: the work per pixel
 *                     (the fast loops are listed in raster_spans.def)
 *   raster_edge.c     edges: set-up at their first row (the span between
 *                     two crossings, fill_between, is inline below)
 *   raster_polygon.c  polygons: the two-chain walk and the edge table
 *   raster_line.c     lines and points
 *
 * Fixed point: vertices 24.8 (raster.h), span colours 16.16, span depths
 * 24.8; edges carry colour and depth in doubles and their crossing
 * exactly, as quotient and remainder of a 64-bit DDA.
 */
#ifndef IGL_RASTER_INT_H
#define IGL_RASTER_INT_H

#include "irisgl.h"             /* the ZF_*, BF_* and LO_* tokens */
#include "raster.h"

#include <string.h>

#define HALF (IGL_SUBPIXEL_ONE / 2)

/* ---- exact integer helpers ------------------------------------------- */

static inline int64_t floor_div(int64_t a, int64_t b)
{
    int64_t q = a / b;
    return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

/* The same for the fixed-point grid (b = 256), by shifts: gcc and clang
 * shift signed integers arithmetically. */
static inline int64_t floor_grid(int64_t a)
{
    return a >> IGL_SUBPIXEL_BITS;
}

static inline int64_t ceil_grid(int64_t a)
{
    return (a + IGL_SUBPIXEL_ONE - 1) >> IGL_SUBPIXEL_BITS;
}

/* ---- fixed-point values ------------------------------------------- */

#define PACK(r, g, b, a) \
    ((uint32_t)(r) | (uint32_t)(g) << 8 | (uint32_t)(b) << 16 | \
     (uint32_t)(a) << 24)

/* Start values and per-pixel steps of one span, in fixed point: colour
 * 16.16 (0 .. 255), z 24.8 (the 24-bit depth range times 256 fits an
 * int32).  Kept in 64 bits; the vector loops use them modulo 2^32, which
 * gives the same value at every pixel inside the span. */
struct span {
    int64_t c[4], dc[4];
    int64_t z, dz;
};

/* Vertex values are brought into range once, at the edges, so that the
 * spans' fixed-point arithmetic can never overflow (NaN becomes 0 or the
 * far end; colours are bounded in bounded()). */
static inline double depth(double z)
{
    return z >= (double)IGL_ZMIN ? (z < (double)IGL_ZMAX ? z : (double)IGL_ZMAX)
                                 : (z < (double)IGL_ZMIN ? (double)IGL_ZMIN
                                                         : (double)IGL_ZMAX);
}

/* Colours within 0..1 and depths within the z range (the edges clamp
 * them) need no clamping per span: the +0.5 rounding offset absorbs any
 * interpolation error. */
static inline int64_t color_fixed(double v, double scale)
{
    return (int64_t)(v * (scale * 65536.0) + 32768.0);
}

static inline int64_t z_fixed(double z)
{
    /* floor(z * 256 + 128) by truncating a positive number */
    return (int64_t)(z * 256.0 + (128.0 + 4294967296.0)) - 4294967296LL;
}

static inline uint32_t pack_fixed(int64_t r, int64_t g, int64_t b, int64_t a)
{
    return PACK(r >> 16, g >> 16, b >> 16, a >> 16);
}

/* How channel values are scaled and bounded: RGB channels 0..1 become
 * 0..255; an index target's channel 0 is the index, 0..planes, and its
 * other channels stay 0. */
struct channels {
    double scale;
    double max[4];
};

static inline void channels_init(struct channels *ch,
                                 const struct igl_raster_mode *m)
{
    if (!m->index) {
        ch->scale = 255.0;
        ch->max[0] = ch->max[1] = ch->max[2] = ch->max[3] = 1.0;
        return;
    }
    ch->scale = 1.0;
    ch->max[0] = (double)m->planes;
    ch->max[1] = ch->max[2] = ch->max[3] = 0.0;
}

static inline double bounded(double v, double max)
{
    return v > 0.0 ? (v < max ? v : max) : 0.0;
}

static inline uint32_t pack_color(const struct channels *ch, const float c[4])
{
    int64_t f[4];
    for (int k = 0; k < 4; k++)
        f[k] = color_fixed(bounded(c[k], ch->max[k]), ch->scale);
    return pack_fixed(f[0], f[1], f[2], f[3]);
}

/* ---- one primitive's spans ---------------------------------------- */

/* The pixels a primitive may write: the clip rectangle cut by the tile
 * window; 0 when that leaves none.  Only writes are cut: every start
 * value is still taken at the clip rectangle's edge. */
static inline int write_window(const struct igl_raster_target *t,
                               struct igl_rect *w)
{
    w->left = t->tile.left > t->clip.left ? t->tile.left : t->clip.left;
    w->right = t->tile.right < t->clip.right ? t->tile.right : t->clip.right;
    w->bottom = t->tile.bottom > t->clip.bottom ? t->tile.bottom
                                                : t->clip.bottom;
    w->top = t->tile.top < t->clip.top ? t->tile.top : t->clip.top;
    return w->left <= w->right && w->bottom <= w->top;
}

/* What stays the same for every span of one primitive: where it goes,
 * how, and the span loop that draws it, chosen once per primitive. */
struct fill;
typedef void (*span_loop)(const struct fill *f, size_t base, int n,
                          const struct span *s);

struct fill {
    const struct igl_raster_target *t;
    const struct igl_raster_mode *m;
    struct channels ch;
    uint32_t flat_rgba;
    span_loop loop;
    struct igl_rect win;        /* the pixels it may write (write_window) */
};

/* Chooses the span loop for the mode and target and fills f; returns 0
 * when the primitive may write no pixel (raster_span.c). */
int igl_raster_fill_init(struct fill *f, const struct igl_raster_target *t,
                         const struct igl_raster_mode *m);

/* One fragment through the z test, blending and every draw buffer, at
 * pixel index of the target (raster_span.c). */
void igl_raster_fragment(const struct igl_raster_target *t,
                         const struct igl_raster_mode *m, size_t index,
                         int32_t z, uint32_t rgba);

/* ---- edges ------------------------------------------------------------- */

struct edge {
    int j0, j1;                 /* first and last row it crosses */
    int64_t xq, xr, dy;         /* crossing at the current row: xq + xr/dy */
    int64_t sq, sr;             /* per-row step of the crossing */
    double c[4], dc[4];         /* colour at the crossing, per-row step */
    double z, dz;
    double inv_dy;              /* 1/dy, to place the crossing cheaply */
};

/* One row up: the crossing and the depth (all a flat polygon's spans
 * read), then the colours. */
static inline void step_edge_z(struct edge *e)
{
    e->xq += e->sq;
    e->xr += e->sr;
    if (e->xr >= e->dy) {
        e->xr -= e->dy;
        e->xq++;
    }
    e->z += e->dz;
}

static inline void step_edge(struct edge *e)
{
    step_edge_z(e);
    for (int k = 0; k < 4; k++)
        e->c[k] += e->dc[k];
}

/* Exact order of two crossings on the same row. */
static inline int crossing_before(const struct edge *a, const struct edge *b)
{
    if (a->xq != b->xq)
        return a->xq < b->xq;
    return a->xr * b->dy < b->xr * a->dy;
}

static inline double crossing(const struct edge *e)
{
    return (double)e->xq + (double)e->xr * e->inv_dy;
}

/* Sets up the edge from vertex a to vertex b (a lower than b) for rows
 * whose centre lies in [Ya, Yb) (half-open) or [Ya, Yb] (inclusive),
 * starting at the first such row inside the clip rectangle; 0 when there
 * is none.  Without colours (a flat polygon) only the crossing and depth
 * are set, and the edge must be stepped with step_edge_z (raster_edge.c). */
int igl_raster_setup_edge(struct edge *e, const struct igl_raster_polygon *p,
                          int a, int b, int inclusive,
                          const struct igl_rect *clip,
                          const struct channels *ch, int colours);

/* Inclusive coverage of a horizontal edge lying exactly on a row's centre
 * line: vertex v becomes a crossing of that one row (raster_edge.c). */
int igl_raster_setup_point(struct edge *e, const struct igl_raster_polygon *p,
                           int v, const struct igl_rect *clip,
                           const struct channels *ch);

/* fmax(-lim, fmin(lim, v)) without the library calls: NaN gives lim. */
static inline double within(double lim, double v)
{
    v = v < lim ? v : lim;
    return v > -lim ? v : -lim;
}

/* Fills the part of row j between the crossings of l and r.  Colour and
 * z start at the first pixel centre inside the clip rectangle and step by
 * their gradient along the span; a step is rounded towards zero, so the
 * last pixel never passes the value at the right crossing.  A span that
 * starts left of the tile window has its start advanced by whole steps,
 * which is exactly where the span loops would have brought it. */
static inline void fill_between(const struct fill *f, int j,
                                const struct edge *l, const struct edge *r,
                                int inclusive)
{
    const struct igl_raster_target *t = f->t;
    int64_t i0 = ceil_grid(l->xq + (l->xr > 0) - HALF);
    int64_t i1 = inclusive ? floor_grid(r->xq - HALF) + 1
                           : ceil_grid(r->xq + (r->xr > 0) - HALF);
    double xl, width, per_pixel, u0;
    struct span s;
    if (i0 < t->clip.left)
        i0 = t->clip.left;
    if (i1 > (int64_t)f->win.right + 1)
        i1 = (int64_t)f->win.right + 1;
    if (i1 <= i0 || i1 <= f->win.left)
        return;
    xl = crossing(l);
    width = crossing(r) - xl;
    /* The span's share per pixel, and where its first pixel centre is. */
    per_pixel = width > 1e-9 ? IGL_SUBPIXEL_ONE / width : 0.0;
    u0 = ((double)(i0 * IGL_SUBPIXEL_ONE + HALF) - xl) *
         (per_pixel / IGL_SUBPIXEL_ONE);
    s.z = z_fixed(l->z + u0 * (r->z - l->z));
    s.dz = (int64_t)within(0x1p40, (r->z - l->z) * (256.0 * per_pixel));
    if (f->m->flat) {
        memset(s.c, 0, sizeof s.c);
        memset(s.dc, 0, sizeof s.dc);
    } else {
        for (int k = 0; k < 4; k++) {
            double d = r->c[k] - l->c[k];
            s.c[k] = color_fixed(l->c[k] + u0 * d, f->ch.scale);
            s.dc[k] = (int64_t)(d * (f->ch.scale * 65536.0 * per_pixel));
        }
    }
    if (i0 < f->win.left) {
        int64_t skip = f->win.left - i0;
        for (int k = 0; k < 4; k++)
            s.c[k] += skip * s.dc[k];
        s.z += skip * s.dz;
        i0 = f->win.left;
    }
    f->loop(f, (size_t)j * (size_t)t->width + (size_t)i0, (int)(i1 - i0), &s);
}

#endif
