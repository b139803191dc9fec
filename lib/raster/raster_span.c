/* SPDX-License-Identifier: MIT */
/*
 * raster_span.c - the rasterizer's work per pixel: fragments through the
 * z test, logic op or blending and the write mask into every draw
 * buffer, and the span loops that polygons are drawn with.
 *
 * A span is drawn by one of a few specialised loops chosen once per
 * primitive: the fast loops of raster_spans.def (flat or Gouraud, no z
 * test, ZF_LEQUAL or ZF_LESS, four pixels at a time through GCC vector
 * types unless IGL_NO_VECTOR_SPANS), or the general per-pixel loop for
 * everything else.  Both walk the same integer steps: 16.16 colour and
 * 24.8 z.
 *
 * A colour-index target (a colour-map window, or an overlay, underlay,
 * pop-up or cursor plane) stores the index itself: channel 0 carries it
 * through the same loops (16.16 index, the other channels zero), so
 * colour-map Gouraud shading interpolates indices.  Write masks, logic
 * operations and polygon stipples act on the stored 32-bit value in the
 * per-pixel loop; a mode without them takes the fast loops.
 */
#include "raster_int.h"

#include <string.h>

/* The zfunc of a raster_spans.def line that tests no z (ZF_* are 0..7). */
#define SPAN_NO_Z (-1)

/* ---- fragments ------------------------------------------------------- */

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

void igl_raster_fragment(const struct igl_raster_target *t,
                         const struct igl_raster_mode *m, size_t index,
                         int32_t z, uint32_t rgba)
{
    if (m->atest && !z_pass(m->afunc, (int32_t)(rgba >> 24), m->aref))
        return;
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
    if (zmode != SPAN_NO_Z) {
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

/* The fast span: one draw buffer, no blending, z written when tested
 * with zmode (ZF_LEQUAL or ZF_LESS; SPAN_NO_Z: no z test).  flat and
 * zmode are constants at each call site (raster_spans.def), so the
 * compiler makes a separate loop for each line.  Four pixels at a time through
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
        if (zmode != SPAN_NO_Z) {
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
            igl_raster_fragment(t, m, base + (size_t)i, (int32_t)(z >> 8),
                                rgba);
        z += s->dz;
        for (int k = 0; k < 4; k++)
            c[k] += s->dc[k];
    }
}

/* ---- the loops, and the choice of one per primitive --------------------- */

#define SPAN(name, flat, zfunc)                                             \
    static void span_##name(const struct fill *f, size_t base, int n,       \
                            const struct span *s)                           \
    {                                                                       \
        span_fast(f->t->color[0] + base, f->t->z + base, n, s,              \
                  f->flat_rgba, flat, zfunc);                               \
    }
#include "raster_spans.def"
#undef SPAN

static void span_any(const struct fill *f, size_t base, int n,
                     const struct span *s)
{
    span_general(f->t, f->m, base, n, s, f->flat_rgba);
}

/* The loop for the mode: the general one when the mode or target needs
 * per-pixel work, else the first line of raster_spans.def it matches. */
static span_loop choose_loop(const struct igl_raster_target *t,
                             const struct igl_raster_mode *m)
{
    int flat = m->flat != 0;
    if (!is_plain(m) || t->color[1] || (m->ztest && !m->zwrite) ||
        m->logicop_on || m->keepmask || m->pattern || m->atest)
        return span_any;
#define SPAN(name, f, z)                                                    \
    if (flat == (f) &&                                                      \
        ((z) == SPAN_NO_Z ? !m->ztest : m->ztest && m->zfunc == (z)))       \
        return span_##name;
#include "raster_spans.def"
#undef SPAN
    return span_any;
}

int igl_raster_fill_init(struct fill *f, const struct igl_raster_target *t,
                         const struct igl_raster_mode *m)
{
    f->t = t;
    f->m = m;
    channels_init(&f->ch, m);
    f->flat_rgba = m->flat ? pack_color(&f->ch, m->flat_color) : 0;
    f->loop = choose_loop(t, m);
    return write_window(t, &f->win);
}
