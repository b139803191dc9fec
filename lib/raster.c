/* SPDX-License-Identifier: MIT */
/*
 * raster.c - scan conversion, the library's hot loops in one place.
 *
 * Polygons arrive snapped to 24.8 fixed point.  An edge table feeds an
 * active edge list row by row; each edge keeps its crossing with the
 * row's pixel-centre line exactly, as quotient and remainder of a 64-bit
 * DDA, so polygons that share an edge agree on every crossing.  Rows and
 * columns are sampled at pixel centres with the bottom-left rule (the
 * top-left rule of a y-down screen, mirrored for IRIS GL's y-up window):
 * a centre on a left or bottom edge is inside, on a right or top edge
 * outside.  Old-style polygons use inclusive coverage instead (every
 * centre on the boundary is inside), IRIS GL's glcompat(GLC_OLDPOLYGON).
 *
 * Gouraud shading is the thesis's bilinear interpolation (II.E.2.a):
 * colour and z are carried down each edge to the row (I_J, I_K) and then
 * across the span between the two crossings (I_Z).  Spans are drawn by
 * small specialised loops in fixed point: 16.16 colour, 32.32 z.
 *
 * A colour-index target (a colour-map window, or an overlay, underlay,
 * pop-up or cursor plane) stores the index itself: channel 0 carries it
 * through the same loops (16.16 index, the other channels zero), so
 * colour-map Gouraud shading interpolates indices.  Write masks, logic
 * operations and polygon stipples act on the stored 32-bit value in the
 * per-pixel loop; a mode without them takes the fast loops.
 */
#include "raster.h"

#include <math.h>
#include <stdlib.h>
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

int32_t igl_raster_snap(float v)
{
    double s = (double)v * IGL_SUBPIXEL_ONE;
    /* Clipping keeps coordinates within the viewport; this bound only
     * guards the conversion against anything that slipped through. */
    if (!(s > -1e9))
        s = -1e9;
    if (!(s < 1e9))
        s = 1e9;
    return (int32_t)llrint(s);
}

double igl_raster_area2(const int32_t *X, const int32_t *Y, int n)
{
#ifdef __SIZEOF_INT128__
    __int128 sum = 0;
#else
    long double sum = 0;
#endif
    for (int i = 1; i + 1 < n; i++) {
        int64_t ax = (int64_t)X[i] - X[0], ay = (int64_t)Y[i] - Y[0];
        int64_t bx = (int64_t)X[i + 1] - X[0], by = (int64_t)Y[i + 1] - Y[0];
        sum += ax * by - bx * ay;
    }
    return (double)sum;
}

/* ---- fragments ------------------------------------------------------- */

#define PACK(r, g, b, a) \
    ((uint32_t)(r) | (uint32_t)(g) << 8 | (uint32_t)(b) << 16 | \
     (uint32_t)(a) << 24)

static inline int z_pass(int func, int32_t incoming, int32_t stored)
{
    switch (func) {
    case ZF_NEVER: return 0;
    case ZF_LESS: return incoming < stored;
    case ZF_EQUAL: return incoming == stored;
    case ZF_LEQUAL: return incoming <= stored;
    case ZF_GREATER: return incoming > stored;
    case ZF_NOTEQUAL: return incoming != stored;
    case ZF_GEQUAL: return incoming >= stored;
    default: return 1;
    }
}

/* blendfunction factor for one channel, 0..255 (IRIS GL BF_* tokens; the
 * source factor reads BF_DC/BF_MDC, the destination BF_SC/BF_MSC). */
static inline int blend_factor(int f, int is_src, int s, int d, int sa, int da)
{
    switch (f) {
    case BF_ZERO: return 0;
    case BF_ONE: return 255;
    case BF_DC: return is_src ? d : s;
    case BF_MDC: return 255 - (is_src ? d : s);
    case BF_SA: return sa;
    case BF_MSA: return 255 - sa;
    case BF_DA: return da;
    case BF_MDA: return 255 - da;
    default: return 255;
    }
}

static uint32_t blend(const struct igl_raster_mode *m, uint32_t src,
                      uint32_t dst)
{
    int sa = (int)(src >> 24), da = (int)(dst >> 24);
    uint32_t out = 0;
    for (int shift = 0; shift < 32; shift += 8) {
        int s = (int)((src >> shift) & 0xff), d = (int)((dst >> shift) & 0xff);
        int fs = blend_factor(m->blend_src, 1, s, d, sa, da);
        int fd = blend_factor(m->blend_dst, 0, s, d, sa, da);
        int v = (s * fs + d * fd + 127) / 255;
        out |= (uint32_t)(v > 255 ? 255 : v) << shift;
    }
    return out;
}

static inline int is_plain(const struct igl_raster_mode *m)
{
    return m->blend_src == BF_ONE && m->blend_dst == BF_ZERO;
}

/* logicop(3G): the 16 operations of source s and destination d. */
static inline uint32_t logic_op(int op, uint32_t s, uint32_t d)
{
    switch (op & 0xf) {
    case LO_ZERO: return 0;
    case LO_AND: return s & d;
    case LO_ANDR: return s & ~d;
    case LO_SRC: return s;
    case LO_ANDI: return ~s & d;
    case LO_DST: return d;
    case LO_XOR: return s ^ d;
    case LO_OR: return s | d;
    case LO_NOR: return ~(s | d);
    case LO_XNOR: return ~(s ^ d);
    case LO_NDST: return ~d;
    case LO_ORR: return s | ~d;
    case LO_NSRC: return ~s;
    case LO_ORI: return ~s | d;
    case LO_NAND: return ~(s & d);
    default: return 0xffffffffu;            /* LO_ONE */
    }
}

/* The value stored when fragment value v meets stored value d: logic op
 * or blending (never both: logicop(3G)), then the write mask keeps the
 * protected bits of d.  An index target has only its planes' bits. */
static inline uint32_t combine(const struct igl_raster_mode *m, uint32_t v,
                               uint32_t d)
{
    if (m->logicop_on)
        v = logic_op(m->logicop, v, d);
    else if (!is_plain(m))
        v = blend(m, v, d);
    v = (v & ~m->keepmask) | (d & m->keepmask);
    return m->index ? v & m->planes : v;
}

/* The pixels a primitive may write: the clip rectangle cut by the tile
 * window; 0 when that leaves none.  Only writes are cut: every start
 * value is still taken at the clip rectangle's edge. */
static int write_window(const struct igl_raster_target *t, struct igl_rect *w)
{
    w->left = t->tile.left > t->clip.left ? t->tile.left : t->clip.left;
    w->right = t->tile.right < t->clip.right ? t->tile.right : t->clip.right;
    w->bottom = t->tile.bottom > t->clip.bottom ? t->tile.bottom
                                                : t->clip.bottom;
    w->top = t->tile.top < t->clip.top ? t->tile.top : t->clip.top;
    return w->left <= w->right && w->bottom <= w->top;
}

/* One fragment through the z test, blending and every draw buffer. */
static void fragment(const struct igl_raster_target *t,
                     const struct igl_raster_mode *m, size_t index,
                     int32_t z, uint32_t rgba)
{
    if (m->ztest) {
        if (!z_pass(m->zfunc, z, t->z[index]))
            return;
        if (m->zwrite)
            t->z[index] = z;
    }
    for (int b = 0; b < 2; b++) {
        uint32_t *cb = t->color[b];
        if (!cb)
            continue;
        cb[index] = combine(m, rgba, cb[index]);
    }
}


/* ---- spans ----------------------------------------------------------- */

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

#if defined(__GNUC__) && !defined(IGL_NO_VECTOR_SPANS)
#define IGL_VECTOR_SPANS 1
typedef uint32_t u32x4 __attribute__((vector_size(16)));
typedef int32_t i32x4 __attribute__((vector_size(16)));

/* v, v+d, v+2d, v+3d modulo 2^32 (SSE2 has no 32-bit lane multiply). */
static inline u32x4 lanes(int64_t v, int64_t d)
{
    uint32_t v0 = (uint32_t)v, dd = (uint32_t)d;
    return (u32x4){ v0, v0 + dd, v0 + 2 * dd, v0 + 3 * dd };
}
#endif

/* Four pixels of a fast span: colour lanes r, g, b, a and depth lanes z
 * at pixels cp[0..3], zp[0..3]. */
#ifdef IGL_VECTOR_SPANS
static inline __attribute__((always_inline)) void
quad_pixels(uint32_t *cp, int32_t *zp, u32x4 r, u32x4 g, u32x4 b, u32x4 a,
            u32x4 z, uint32_t flat_rgba, const int flat, const int zmode)
{
    u32x4 rgba;
    if (flat)
        rgba = (u32x4){ 0, 0, 0, 0 } + flat_rgba;
    else
        rgba = (r >> 16) | ((g >> 16) << 8) | ((b >> 16) << 16) |
               ((a >> 16) << 24);
    if (zmode) {
        i32x4 zi = (i32x4)z >> 8, zs, pass;
        u32x4 cs;
        memcpy(&zs, zp, sizeof zs);
        memcpy(&cs, cp, sizeof cs);
        pass = zmode == ZF_LESS ? zi < zs : zi <= zs;
        zs = (zi & pass) | (zs & ~pass);
        cs = (rgba & (u32x4)pass) | (cs & ~(u32x4)pass);
        memcpy(zp, &zs, sizeof zs);
        memcpy(cp, &cs, sizeof cs);
    } else {
        memcpy(cp, &rgba, sizeof rgba);
    }
}
#endif

/* The fast span: one draw buffer, no blending, z written when tested.
 * flat and zmode are constants at each call site, so the compiler makes
 * a separate loop for each combination.  Four pixels at a time through
 * GCC vector types (SSE2 on x86-64); a span's last pixels are done as the
 * four ending at its end, overlapping pixels already drawn - redrawing a
 * pixel with its own value and depth changes nothing under no z test,
 * ZF_LEQUAL or ZF_LESS.  Spans shorter than four go one pixel at a time;
 * both ways walk the same integer steps, so they agree exactly. */
static inline __attribute__((always_inline)) void
span_fast(uint32_t *restrict cp, int32_t *restrict zp, int n,
          const struct span *s, uint32_t flat_rgba, const int flat,
          const int zmode)
{
    int i = 0;
#ifdef IGL_VECTOR_SPANS
    if (n >= 4) {
        u32x4 r = lanes(s->c[0], s->dc[0]), g = lanes(s->c[1], s->dc[1]);
        u32x4 b = lanes(s->c[2], s->dc[2]), a = lanes(s->c[3], s->dc[3]);
        u32x4 z = lanes(s->z, s->dz);
        const uint32_t dr = 4u * (uint32_t)s->dc[0], dg = 4u * (uint32_t)s->dc[1];
        const uint32_t db = 4u * (uint32_t)s->dc[2], da = 4u * (uint32_t)s->dc[3];
        const uint32_t dz = 4u * (uint32_t)s->dz;
        for (; i + 4 <= n; i += 4) {
            quad_pixels(cp + i, zp + i, r, g, b, a, z, flat_rgba, flat, zmode);
            z += dz;
            if (!flat) {
                r += dr;
                g += dg;
                b += db;
                a += da;
            }
        }
        if (i < n) {
            /* lanes at n-4 .. n-1: back up by k = i - (n - 4) pixels */
            uint32_t k = (uint32_t)(i - (n - 4));
            quad_pixels(cp + n - 4, zp + n - 4, r - k * (uint32_t)s->dc[0],
                        g - k * (uint32_t)s->dc[1], b - k * (uint32_t)s->dc[2],
                        a - k * (uint32_t)s->dc[3], z - k * (uint32_t)s->dz,
                        flat_rgba, flat, zmode);
        }
        return;
    }
#endif
    int64_t r = s->c[0], g = s->c[1], b = s->c[2], a = s->c[3];
    int64_t z = s->z;
    for (; i < n; i++) {
        uint32_t rgba = flat ? flat_rgba : pack_fixed(r, g, b, a);
        if (zmode) {
            int32_t zi = (int32_t)(z >> 8);
            int pass = zmode == ZF_LESS ? zi < zp[i] : zi <= zp[i];
            if (pass) {
                zp[i] = zi;
                cp[i] = rgba;
            }
            z += s->dz;
        } else {
            cp[i] = rgba;
        }
        if (!flat) {
            r += s->dc[0];
            g += s->dc[1];
            b += s->dc[2];
            a += s->dc[3];
        }
    }
}

static void span_general(const struct igl_raster_target *t,
                         const struct igl_raster_mode *m, size_t base, int n,
                         const struct span *s, uint32_t flat_rgba)
{
    int64_t c[4] = { s->c[0], s->c[1], s->c[2], s->c[3] };
    int64_t z = s->z;
    int64_t x0 = (int64_t)(base % (size_t)t->width);
    int64_t y = (int64_t)(base / (size_t)t->width);
    for (int i = 0; i < n; i++) {
        uint32_t rgba = m->flat ? flat_rgba
                                : pack_fixed(c[0], c[1], c[2], c[3]);
        if (!m->pattern || igl_raster_pattern_on(m, x0 + i, y))
            fragment(t, m, base + (size_t)i, (int32_t)(z >> 8), rgba);
        z += s->dz;
        for (int k = 0; k < 4; k++)
            c[k] += s->dc[k];
    }
}

/* How channel values are scaled and bounded: RGB channels 0..1 become
 * 0..255; an index target's channel 0 is the index, 0..planes, and its
 * other channels stay 0. */
struct channels {
    double scale;
    double max[4];
};

static void channels_init(struct channels *ch, const struct igl_raster_mode *m)
{
    ch->scale = m->index ? 1.0 : 255.0;
    for (int k = 0; k < 4; k++)
        ch->max[k] = m->index ? (k ? 0.0 : (double)m->planes) : 1.0;
}

static inline double bounded(double v, double max)
{
    return v > 0.0 ? (v < max ? v : max) : 0.0;
}

static uint32_t pack_color(const struct channels *ch, const float c[4])
{
    int64_t f[4];
    for (int k = 0; k < 4; k++)
        f[k] = color_fixed(bounded(c[k], ch->max[k]), ch->scale);
    return pack_fixed(f[0], f[1], f[2], f[3]);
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

#define SPAN_LOOP(name, flat, zmode)                                        \
    static void name(const struct fill *f, size_t base, int n,              \
                     const struct span *s)                                  \
    {                                                                       \
        span_fast(f->t->color[0] + base, f->t->z + base, n, s,              \
                  f->flat_rgba, flat, zmode);                               \
    }
SPAN_LOOP(span_gouraud, 0, 0)
SPAN_LOOP(span_flat, 1, 0)
SPAN_LOOP(span_gouraud_lequal, 0, ZF_LEQUAL)
SPAN_LOOP(span_flat_lequal, 1, ZF_LEQUAL)
SPAN_LOOP(span_gouraud_less, 0, ZF_LESS)
SPAN_LOOP(span_flat_less, 1, ZF_LESS)

static void span_any(const struct fill *f, size_t base, int n,
                     const struct span *s)
{
    span_general(f->t, f->m, base, n, s, f->flat_rgba);
}

/* Returns 0 when the primitive may write no pixel. */
static int fill_init(struct fill *f, const struct igl_raster_target *t,
                     const struct igl_raster_mode *m)
{
    int flat = m->flat;
    f->t = t;
    f->m = m;
    channels_init(&f->ch, m);
    f->flat_rgba = flat ? pack_color(&f->ch, m->flat_color) : 0;
    if (!is_plain(m) || t->color[1] || (m->ztest && !m->zwrite) ||
        m->logicop_on || m->keepmask || m->pattern)
        f->loop = span_any;
    else if (!m->ztest)
        f->loop = flat ? span_flat : span_gouraud;
    else if (m->zfunc == ZF_LEQUAL)
        f->loop = flat ? span_flat_lequal : span_gouraud_lequal;
    else if (m->zfunc == ZF_LESS)
        f->loop = flat ? span_flat_less : span_gouraud_less;
    else
        f->loop = span_any;
    return write_window(t, &f->win);
}

/* ---- edges ----------------------------------------------------------- */

struct edge {
    int j0, j1;                 /* first and last row it crosses */
    int64_t xq, xr, dy;         /* crossing at the current row: xq + xr/dy */
    int64_t sq, sr;             /* per-row step of the crossing */
    double c[4], dc[4];         /* colour at the crossing, per-row step */
    double z, dz;
    double inv_dy;              /* 1/dy, to place the crossing cheaply */
};

/* Sets up the edge from vertex a to vertex b (a lower than b) for rows
 * whose centre lies in [Ya, Yb) (half-open) or [Ya, Yb] (inclusive),
 * starting at the first such row inside the clip rectangle. */
static int setup_edge(struct edge *e, const struct igl_raster_polygon *p,
                      int a, int b, int inclusive,
                      const struct igl_rect *clip, const struct channels *ch)
{
    int64_t Xa = p->X[a], Ya = p->Y[a], Xb = p->X[b], Yb = p->Y[b];
    int64_t dy = Yb - Ya, dx = Xb - Xa;
    int64_t j0 = ceil_grid(Ya - HALF);
    int64_t j1 = inclusive ? floor_grid(Yb - HALF) : ceil_grid(Yb - HALF) - 1;
    int64_t yc, num, q;
    double tt;
    if (j0 < clip->bottom)
        j0 = clip->bottom;
    if (j1 > clip->top)
        j1 = clip->top;
    if (j1 < j0)
        return 0;
    yc = j0 * IGL_SUBPIXEL_ONE + HALF - Ya;
    num = yc * dx;
    q = floor_div(num, dy);
    e->j0 = (int)j0;
    e->j1 = (int)j1;
    e->dy = dy;
    e->xq = Xa + q;
    e->xr = num - q * dy;
    e->sq = floor_div(dx * IGL_SUBPIXEL_ONE, dy);
    e->sr = dx * IGL_SUBPIXEL_ONE - e->sq * dy;
    e->inv_dy = 1.0 / (double)dy;
    tt = (double)yc * e->inv_dy;
    double row = IGL_SUBPIXEL_ONE * e->inv_dy;
    for (int k = 0; k < 4; k++) {
        double ca = bounded(p->color[a][k], ch->max[k]);
        double cb = bounded(p->color[b][k], ch->max[k]);
        e->c[k] = ca + tt * (cb - ca);
        e->dc[k] = (cb - ca) * row;
    }
    double za = depth(p->z[a]), zb = depth(p->z[b]);
    e->z = za + tt * (zb - za);
    e->dz = (zb - za) * row;
    return 1;
}

/* Inclusive coverage of a horizontal edge lying exactly on a row's centre
 * line: its two ends become crossings of that one row. */
static int setup_point(struct edge *e, const struct igl_raster_polygon *p,
                       int v, const struct igl_rect *clip,
                       const struct channels *ch)
{
    int64_t Y = p->Y[v];
    int64_t j;
    if ((Y - HALF) % IGL_SUBPIXEL_ONE != 0)
        return 0;
    j = (Y - HALF) / IGL_SUBPIXEL_ONE;
    if (j < clip->bottom || j > clip->top)
        return 0;
    memset(e, 0, sizeof *e);
    e->j0 = e->j1 = (int)j;
    e->xq = p->X[v];
    e->dy = 1;
    e->inv_dy = 1.0;
    for (int k = 0; k < 4; k++)
        e->c[k] = bounded(p->color[v][k], ch->max[k]);
    e->z = depth(p->z[v]);
    return 1;
}

static inline void step_edge(struct edge *e)
{
    e->xq += e->sq;
    e->xr += e->sr;
    if (e->xr >= e->dy) {
        e->xr -= e->dy;
        e->xq++;
    }
    for (int k = 0; k < 4; k++)
        e->c[k] += e->dc[k];
    e->z += e->dz;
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

/* Fills the part of row j between the crossings of l and r.  Colour and
 * z start at the first pixel centre inside the clip rectangle and step by
 * their gradient along the span; a step is rounded towards zero, so the
 * last pixel never passes the value at the right crossing.  A span that
 * starts left of the tile window has its start advanced by whole steps,
 * which is exactly where the span loops would have brought it. */
static void fill_between(const struct fill *f, int j, const struct edge *l,
                         const struct edge *r, int inclusive)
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
    s.dz = (int64_t)fmax(-0x1p40, fmin(0x1p40, (r->z - l->z) *
                                                (256.0 * per_pixel)));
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

/* How many times the boundary turns from rising to falling or back, going
 * round once: 2 for a polygon whose every row crosses it twice (y-monotone),
 * 0 for one with no height. */
static int y_turns(const struct igl_raster_polygon *p)
{
    int first = 0, last = 0, turns = 0;
    for (int i = 0; i < p->n; i++) {
        int32_t a = p->Y[i], b = p->Y[i + 1 < p->n ? i + 1 : 0];
        int d = (b > a) - (b < a);
        if (!d)
            continue;
        if (!first)
            first = d;
        else if (d != last)
            turns++;
        last = d;
    }
    return turns + (first && last != first);
}

/* Whether consecutive edges all turn the same way (collinear ones count
 * as either). */
static int turns_one_way(const struct igl_raster_polygon *p)
{
    int sign = 0;
    for (int i = 0; i < p->n; i++) {
        int j = (i + 1) % p->n, k = (i + 2) % p->n;
        int64_t ax = (int64_t)p->X[j] - p->X[i], ay = (int64_t)p->Y[j] - p->Y[i];
        int64_t bx = (int64_t)p->X[k] - p->X[j], by = (int64_t)p->Y[k] - p->Y[j];
        int64_t cr = ax * by - ay * bx;
        int sg = (cr > 0) - (cr < 0);
        if (sg && sign && sg != sign)
            return 0;
        if (sg)
            sign = sg;
    }
    return 1;
}

/* ---- monotone polygons: two chains ------------------------------------- */

/* One side of a y-monotone polygon, walked upwards edge by edge from the
 * lowest vertex (step +1 or -1 around the polygon) to a highest one. */
struct chain {
    const struct igl_raster_polygon *p;
    const struct channels *ch;
    int at, step;
    int32_t ymax;
    struct edge e;
};

/* Moves to the chain's next edge that crosses a row inside the clip
 * rectangle at or above row j, brought to row j at the earliest (stepped
 * row by row from its first row, as drawing would have); 0 at the top. */
static int chain_next(struct chain *ch, int j, int inclusive,
                      const struct igl_rect *clip)
{
    const struct igl_raster_polygon *p = ch->p;
    while (p->Y[ch->at] != ch->ymax) {
        int a = ch->at, b = (a + ch->step + p->n) % p->n;
        ch->at = b;
        if (p->Y[b] == p->Y[a] ||
            !setup_edge(&ch->e, p, a, b, inclusive, clip, ch->ch) ||
            ch->e.j1 < j)
            continue;
        /* Inclusive edges share the row of their common vertex. */
        while (ch->e.j0 < j && ch->e.j0 <= ch->e.j1) {
            step_edge(&ch->e);
            ch->e.j0++;
        }
        if (ch->e.j0 <= ch->e.j1)
            return 1;
    }
    return 0;
}

/* Scan converts a polygon every row of which crosses its boundary twice:
 * no edge table or sorting, just the two chains, from the window's first
 * row to its last. */
static void fill_monotone(const struct fill *f,
                          const struct igl_raster_polygon *p, int inclusive)
{
    const struct igl_rect *clip = &f->t->clip;
    int first = f->win.bottom, last = f->win.top;
    struct chain a, b;
    int lowest = 0;
    int32_t ymax = p->Y[0];
    for (int i = 1; i < p->n; i++) {
        if (p->Y[i] < p->Y[lowest])
            lowest = i;
        if (p->Y[i] > ymax)
            ymax = p->Y[i];
    }
    a.p = b.p = p;
    a.ch = b.ch = &f->ch;
    a.at = b.at = lowest;
    a.step = 1;
    b.step = -1;
    a.ymax = b.ymax = ymax;
    if (!chain_next(&a, first, inclusive, clip) ||
        !chain_next(&b, first, inclusive, clip))
        return;
    for (int j = a.e.j0 > b.e.j0 ? a.e.j0 : b.e.j0; j <= last; j++) {
        while (a.e.j1 < j)
            if (!chain_next(&a, j, inclusive, clip))
                return;
        while (b.e.j1 < j)
            if (!chain_next(&b, j, inclusive, clip))
                return;
        while (a.e.j0 < j) {
            step_edge(&a.e);
            a.e.j0++;
        }
        while (b.e.j0 < j) {
            step_edge(&b.e);
            b.e.j0++;
        }
        if (crossing_before(&b.e, &a.e))
            fill_between(f, j, &b.e, &a.e, inclusive);
        else
            fill_between(f, j, &a.e, &b.e, inclusive);
        step_edge(&a.e);
        step_edge(&b.e);
        a.e.j0++;
        b.e.j0++;
    }
}

/* The work buffer: count edges, then two arrays of count edge pointers
 * (the active list and the scratch it is merged through). */
static struct edge *work_edges(struct igl_raster_work *w, size_t count,
                               struct edge ***active, struct edge ***scratch)
{
    size_t need = count * (sizeof(struct edge) + 2 * sizeof(struct edge *));
    if (need > w->size) {
        void *p = realloc(w->buf, need + need / 2);
        if (!p)
            return NULL;
        w->buf = p;
        w->size = need + need / 2;
    }
    *active = (struct edge **)((struct edge *)w->buf + count);
    *scratch = *active + count;
    return w->buf;
}

/* Orders edges by their first row: insertion sort, since most polygons
 * have a handful of edges and qsort's call overhead would dominate. */
static void sort_by_start(struct edge *e, int n)
{
    for (int k = 1; k < n; k++) {
        struct edge tmp = e[k];
        int q = k - 1;
        while (q >= 0 && e[q].j0 > tmp.j0) {
            e[q + 1] = e[q];
            q--;
        }
        e[q + 1] = tmp;
    }
}

static int compare_start(const void *a, const void *b)
{
    const struct edge *ea = a, *eb = b;
    return (ea->j0 > eb->j0) - (ea->j0 < eb->j0);
}

/* Crossing order of two active edges; ties keep edge-table order, so
 * the result never depends on qsort's instability. */
static int compare_crossing(const void *a, const void *b)
{
    const struct edge *ea = *(const struct edge *const *)a;
    const struct edge *eb = *(const struct edge *const *)b;
    if (crossing_before(ea, eb))
        return -1;
    if (crossing_before(eb, ea))
        return 1;
    return (ea > eb) - (ea < eb);
}

/* Restores crossing order after a row step.  Edges of a simple polygon
 * never cross between rows, so this is one linear pass; each pair of
 * edges that did cross costs one swap. */
static void resort_active(struct edge **active, int n)
{
    for (int k = 1; k < n; k++) {
        struct edge *e = active[k];
        int q = k - 1;
        while (q >= 0 && crossing_before(e, active[q])) {
            active[q + 1] = active[q];
            q--;
        }
        active[q + 1] = e;
    }
}

/* Adds the edges starting at this row (fresh[0..nfresh)) to the sorted
 * active list: sorted among themselves, then merged in, O(n + k log k)
 * where appending and insertion-sorting was O(n k).  Returns the new
 * length; scratch holds n + nfresh pointers. */
static int merge_fresh(struct edge **active, int n, struct edge **fresh,
                       int nfresh, struct edge **scratch)
{
    int a = 0, b = 0, o = 0;
    if (nfresh > 1)
        qsort(fresh, (size_t)nfresh, sizeof *fresh, compare_crossing);
    while (a < n && b < nfresh)
        scratch[o++] = crossing_before(fresh[b], active[a]) ? fresh[b++]
                                                            : active[a++];
    while (a < n)
        scratch[o++] = active[a++];
    while (b < nfresh)
        scratch[o++] = fresh[b++];
    memcpy(active, scratch, (size_t)o * sizeof *active);
    return o;
}

/* Whether every vertex has the same colour. */
static int same_colors(const struct igl_raster_polygon *p)
{
    for (int i = 1; i < p->n; i++)
        if (memcmp(p->color[i], p->color[0], sizeof p->color[0]) != 0)
            return 0;
    return 1;
}

/* The general scan conversion: an edge table sorted by first row and an
 * active edge list, filled even-odd (or min to max when inclusive).  Rows
 * below the window are walked without filling: the active list's order
 * between equal crossings depends on the rows before, so it is kept as
 * drawing the whole polygon would keep it. */
static void fill_table(const struct fill *f, const struct igl_raster_polygon *p,
                       int inclusive)
{
    const struct igl_raster_target *t = f->t;
    struct edge *edges, **active, **scratch;
    int nedges = 0, nactive = 0, next = 0;
    edges = work_edges(t->work, (size_t)p->n * 2 + 2, &active, &scratch);
    if (!edges)
        return;
    for (int i = 0; i < p->n; i++) {
        int a = i, b = (i + 1) % p->n;
        if (p->Y[a] == p->Y[b]) {
            if (inclusive) {
                nedges += setup_point(&edges[nedges], p, a, &t->clip, &f->ch);
                nedges += setup_point(&edges[nedges], p, b, &t->clip, &f->ch);
            }
            continue;
        }
        if (p->Y[a] > p->Y[b]) {
            int tmp = a;
            a = b;
            b = tmp;
        }
        nedges += setup_edge(&edges[nedges], p, a, b, inclusive, &t->clip,
                             &f->ch);
    }
    if (nedges == 0)
        return;
    if (nedges > 32)
        qsort(edges, (size_t)nedges, sizeof *edges, compare_start);
    else
        sort_by_start(edges, nedges);
    for (int j = edges[0].j0; (next < nedges || nactive > 0) &&
                              j <= f->win.top; j++) {
        int keep = 0, nfresh = 0;
        for (int k = 0; k < nactive; k++)
            if (active[k]->j1 >= j)
                active[keep++] = active[k];
        nactive = keep;
        resort_active(active, nactive);
        /* The new edges go through the scratch array's far end, which
         * the merge does not reach before it has read them. */
        while (next < nedges && edges[next].j0 == j)
            scratch[nedges - 1 - nfresh++] = &edges[next++];
        if (nfresh > 0)
            nactive = merge_fresh(active, nactive,
                                  &scratch[nedges - nfresh], nfresh, scratch);
        if (nactive == 0) {
            if (next < nedges)
                j = edges[next].j0 - 1;
            continue;
        }
        if (j >= f->win.bottom && inclusive)
            fill_between(f, j, active[0], active[nactive - 1], 1);
        else if (j >= f->win.bottom)
            for (int k = 0; k + 1 < nactive; k += 2)
                fill_between(f, j, active[k], active[k + 1], 0);
        for (int k = 0; k < nactive; k++)
            step_edge(active[k]);
    }
}

void igl_raster_fill_polygon(const struct igl_raster_target *t,
                             const struct igl_raster_mode *m,
                             const struct igl_raster_polygon *p)
{
    struct igl_raster_mode flat;
    struct fill f;
    int turns = y_turns(p);
    /* Inclusive coverage needs a convex polygon: a concave old-style one
     * is point sampled (design notes). */
    int inclusive = m->inclusive && turns <= 2 && turns_one_way(p);
    if (p->n < 3 && !(inclusive && p->n >= 1))
        return;
    if (!m->flat && same_colors(p)) {
        /* A Gouraud polygon with one colour at every vertex (a lit plane
         * under an infinite light and viewer: the thesis's ocean) is
         * filled by the cheaper flat loops, to the same pixels. */
        flat = *m;
        flat.flat = 1;
        memcpy(flat.flat_color, p->color[0], sizeof flat.flat_color);
        m = &flat;
    }
    if (!fill_init(&f, t, m))
        return;
    if (turns == 2)
        fill_monotone(&f, p, inclusive);
    else
        fill_table(&f, p, inclusive);
}

/* ---- lines and points ------------------------------------------------- */

static int inside(const struct igl_rect *r, int64_t x, int64_t y)
{
    return x >= r->left && x <= r->right && y >= r->bottom && y <= r->top;
}

/* One pixel of a line or point, when it lies in the write window win. */
static void plot(const struct igl_raster_target *t,
                 const struct igl_raster_mode *m, const struct channels *ch,
                 const struct igl_rect *win, int64_t x, int64_t y, double z,
                 const double c[4])
{
    float cf[4] = { (float)c[0], (float)c[1], (float)c[2], (float)c[3] };
    if (!inside(win, x, y))
        return;
    fragment(t, m, (size_t)y * (size_t)t->width + (size_t)x,
             (int32_t)(z_fixed(depth(z)) >> 8),
             pack_color(ch, m->flat ? m->flat_color : cf));
}

/* Whether pixel k of a line segment is drawn under the line style. */
static inline int linestyle_on(const struct igl_raster_mode *m, int64_t k)
{
    if (m->lsrepeat <= 0)
        return 1;
    return (m->linestyle >> ((k / m->lsrepeat) % 16)) & 1;
}

static int64_t pixel_of(double v)
{
    return (int64_t)floor(v);
}

/* Cuts the segment to the clip rectangle (one pixel of margin) in window
 * space, so the walk below stays short whatever the caller passed. */
static int clip_segment(const struct igl_raster_target *t, double p[2][2],
                        double z[2], double c[2][4])
{
    double lo[2] = { t->clip.left - 1.0, t->clip.bottom - 1.0 };
    double hi[2] = { t->clip.right + 2.0, t->clip.top + 2.0 };
    double t0 = 0, t1 = 1, d[2];
    for (int k = 0; k < 2; k++)
        if (!isfinite(p[0][k]) || !isfinite(p[1][k]))
            return 0;
    for (int k = 0; k < 2; k++) {
        d[k] = p[1][k] - p[0][k];
        for (int side = 0; side < 2; side++) {
            double q = side ? hi[k] - p[0][k] : p[0][k] - lo[k];
            double r = side ? d[k] : -d[k];
            if (r == 0) {
                if (q < 0)
                    return 0;
            } else if (r > 0) {
                if (q / r < t1)
                    t1 = q / r;
            } else if (q / r > t0) {
                t0 = q / r;
            }
        }
    }
    if (t0 > t1)
        return 0;
    double np[2][2], nz[2], nc[2][4];
    for (int e = 0; e < 2; e++) {
        double u = e ? t1 : t0;
        for (int k = 0; k < 2; k++)
            np[e][k] = p[0][k] + u * d[k];
        nz[e] = z[0] + u * (z[1] - z[0]);
        for (int k = 0; k < 4; k++)
            nc[e][k] = c[0][k] + u * (c[1][k] - c[0][k]);
    }
    memcpy(p, np, sizeof np);
    memcpy(z, nz, sizeof nz);
    memcpy(c, nc, sizeof nc);
    return 1;
}

/* Whether the pixels of the walk from (x0, y0) to (x1, y1), widened along
 * the minor axis, can meet the window: the walk stays inside the box of
 * its two ends. */
static int line_meets(const struct igl_rect *win, int64_t x0, int64_t y0,
                      int64_t x1, int64_t y1, int xmajor, int width)
{
    int64_t lo = -(int64_t)((width - 1) / 2);
    int64_t hi = lo + (width > 1 ? width - 1 : 0);
    int64_t xl = x0 < x1 ? x0 : x1, xh = x0 < x1 ? x1 : x0;
    int64_t yl = y0 < y1 ? y0 : y1, yh = y0 < y1 ? y1 : y0;
    if (xmajor) {
        yl += lo;
        yh += hi;
    } else {
        xl += lo;
        xh += hi;
    }
    return xh >= win->left && xl <= win->right && yh >= win->bottom &&
           yl <= win->top;
}

void igl_raster_line(const struct igl_raster_target *t,
                     const struct igl_raster_mode *m,
                     const float p0[2], double z0, const float c0[4],
                     const float p1[2], double z1, const float c1[4],
                     int width)
{
    double p[2][2] = { { p0[0], p0[1] }, { p1[0], p1[1] } };
    double z[2] = { z0, z1 };
    double c[2][4] = { { c0[0], c0[1], c0[2], c0[3] },
                       { c1[0], c1[1], c1[2], c1[3] } };
    struct channels ch;
    struct igl_rect win;
    int64_t first;
    if (!isfinite(z0) || !isfinite(z1) || !isfinite(p0[0]) ||
        !isfinite(p0[1]) || !write_window(t, &win) ||
        !clip_segment(t, p, z, c))
        return;
    channels_init(&ch, m);
    int64_t x0 = pixel_of(p[0][0]), y0 = pixel_of(p[0][1]);
    int64_t x1 = pixel_of(p[1][0]), y1 = pixel_of(p[1][1]);
    int64_t dx = x1 - x0, dy = y1 - y0;
    int64_t adx = dx < 0 ? -dx : dx, ady = dy < 0 ? -dy : dy;
    int64_t steps = adx > ady ? adx : ady;
    int xmajor = adx >= ady;
    if (!line_meets(&win, x0, y0, x1, y1, xmajor, width))
        return;
    /* The line style counts pixels from the segment's own first pixel,
     * before clipping cut it. */
    if (m->lsrepeat > 0) {
        double ox = m->ls_origin_set ? m->ls_origin[0] : (double)p0[0];
        double oy = m->ls_origin_set ? m->ls_origin[1] : (double)p0[1];
        double d = xmajor ? floor(p[0][0]) - floor(ox)
                          : floor(p[0][1]) - floor(oy);
        if (!isfinite(d))
            d = 0;
        first = (int64_t)fmod(fabs(d) + (double)(m->ls_phase %
                                                  (16 * m->lsrepeat)),
                              16.0 * m->lsrepeat);
    } else {
        first = 0;
    }
    /* Both end pixels are drawn, as IRIS GL draws lines. */
    for (int64_t k = 0; k <= steps; k++) {
        /* lsbackup(3G): the last two pixels are drawn whatever the style
         * (the segment's own last two, when clipping left them). */
        if (!linestyle_on(m, first + k) && !(m->lsbackup && k + 2 > steps))
            continue;
        double u = steps ? (double)k / (double)steps : 0.0;
        int64_t x = x0 + (steps ? (int64_t)llround(u * (double)dx) : 0);
        int64_t y = y0 + (steps ? (int64_t)llround(u * (double)dy) : 0);
        double cc[4];
        for (int q = 0; q < 4; q++)
            cc[q] = c[0][q] + u * (c[1][q] - c[0][q]);
        for (int w = 0; w < width; w++) {
            int64_t off = w - (width - 1) / 2;
            plot(t, m, &ch, &win, xmajor ? x : x + off, xmajor ? y + off : y,
                 z[0] + u * (z[1] - z[0]), cc);
        }
    }
}

void igl_raster_point(const struct igl_raster_target *t,
                      const struct igl_raster_mode *m,
                      const float p[2], double z, const float c[4])
{
    double cd[4] = { c[0], c[1], c[2], c[3] };
    struct channels ch;
    struct igl_rect win;
    if (!isfinite(p[0]) || !isfinite(p[1]) || !isfinite(z) ||
        fabs(p[0]) > 1e9 || fabs(p[1]) > 1e9 || !write_window(t, &win))
        return;
    channels_init(&ch, m);
    plot(t, m, &ch, &win, pixel_of(p[0]), pixel_of(p[1]), z, cd);
}
