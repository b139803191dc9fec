/* SPDX-License-Identifier: MIT */
/*
 * pixel.c - the pixel-transfer stage.
 *
 * Writes (lrectwrite, rectwrite, crectwrite, writepixels, writeRGB and
 * rectcopy's destination) build the destination values of the part of
 * the rectangle that survives clipping - window, screen mask and
 * viewport (rectcopy(3G): "The current viewport and screenmask mask the
 * drawing") - and draw them through the raster stage as single pixels,
 * so write masks, logic ops and drawing modes apply to them.  A
 * rectangle is never walked beyond that clipped part, so no zoom factor
 * or coordinate can make a write go outside a buffer.
 *
 * rectzoom(3G) replicates each source pixel into a block of
 * xfactor x yfactor destination pixels for lrectwrite, rectwrite and
 * rectcopy.  pixmode(3G) (4D) shapes lrectread/lrectwrite memory (size,
 * offset, stride, order) and values (shift, expansion, add24) and
 * rectcopy's values; PM_ZDATA makes lrectwrite write the z-buffer.
 * The 4D's transfer operations (pixel_xfer.c) take the colours of
 * lrectwrite and rectcopy in RGB windows before they are written, and
 * choose what lrectread and readRGB return.
 * docs/design.md, "Pixel rectangles", records what the pages leave open.
 */
#include "pixel.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fragment.h"
#include "frame.h"
#include "pixel_xfer.h"
#include "planes.h"

/* ---- pixmode memory layouts ------------------------------------------- */

static int pm_size(const struct igl_pixmode *pm)
{
    return pm->size ? pm->size : 32;
}

/* Pixel k of memory holding size-bit pixels: 1 and 4 bits packed into
 * bytes, first pixel in the high bits; 8 bits a byte; 12 and 16 bits an
 * unsigned short; 24 and 32 bits an element of word bytes (igl_pixel_word). */
static uint32_t mem_get(const void *base, int size, size_t word, size_t k)
{
    const unsigned char *b = base;
    if ((size == 24 || size == 32) && word == sizeof(uint32_t))
        return ((const uint32_t *)base)[k] & (size == 24 ? 0xffffffu
                                                         : 0xffffffffu);
    switch (size) {
    case 1: return (uint32_t)(b[k >> 3] >> (7 - (k & 7))) & 1u;
    case 4: return (uint32_t)(b[k >> 1] >> ((k & 1) ? 0 : 4)) & 0xfu;
    case 8: return b[k];
    case 12: return ((const unsigned short *)base)[k] & 0xfffu;
    case 16: return ((const unsigned short *)base)[k];
    case 24: return (uint32_t)(((const unsigned long *)base)[k] & 0xffffffUL);
    default: return (uint32_t)(((const unsigned long *)base)[k] & 0xffffffffUL);
    }
}

static void mem_put(void *base, int size, size_t word, size_t k, uint32_t v)
{
    unsigned char *b = base;
    unsigned shift;
    if ((size == 24 || size == 32) && word == sizeof(uint32_t)) {
        ((uint32_t *)base)[k] = size == 24 ? v & 0xffffffu : v;
        return;
    }
    switch (size) {
    case 1:
        shift = 7 - (unsigned)(k & 7);
        b[k >> 3] = (unsigned char)((b[k >> 3] & ~(1u << shift)) |
                                    ((v & 1u) << shift));
        break;
    case 4:
        shift = (k & 1) ? 0 : 4;
        b[k >> 1] = (unsigned char)((b[k >> 1] & ~(0xfu << shift)) |
                                    ((v & 0xfu) << shift));
        break;
    case 8: b[k] = (unsigned char)v; break;
    case 12: ((unsigned short *)base)[k] = (unsigned short)(v & 0xfffu); break;
    case 16: ((unsigned short *)base)[k] = (unsigned short)v; break;
    case 24: ((unsigned long *)base)[k] = v & 0xffffffu; break;
    default: ((unsigned long *)base)[k] = v; break;
    }
}

/* Where pixel (i, j) of a w x h rectangle (from its lower-left corner)
 * lives in memory under pixmode's order, offset and stride. */
static size_t mem_index(const struct igl_pixmode *pm, long w, long h, long i,
                        long j)
{
    long row = pm->ttob ? h - 1 - j : j;
    long col = pm->rtol ? w - 1 - i : i;
    long stride = pm->stride > 0 ? pm->stride : w;
    return (size_t)pm->offset + (size_t)row * (size_t)stride + (size_t)col;
}

static uint32_t shifted(uint32_t v, int left)
{
    if (left >= 32 || left <= -32)
        return 0;
    return left >= 0 ? v << left : v >> -left;
}

/* PM_ADD24: a signed addition to the low 24 bits, which wrap. */
static uint32_t add24(uint32_t v, int32_t a)
{
    return (v & 0xff000000u) | ((v + (uint32_t)a) & 0x00ffffffu);
}

/* ---- writing --------------------------------------------------------- */

/* Where a rectangle's values come from: memory through pixmode, a
 * plain array of one element type, or (rectcopy) the window's own read
 * buffer, read pixel by pixel as the clipped destination needs them. */
enum source_kind { SRC_PIXMODE, SRC_LONGS, SRC_SHORTS, SRC_BYTES, SRC_RGB,
                   SRC_FRAME };

struct source {
    enum source_kind kind;
    const void *data;
    const void *g, *b;          /* SRC_RGB: green and blue arrays */
    struct igl_window *frame;   /* SRC_FRAME: the window read, and */
    long frame_x, frame_y;      /* the source's lower-left corner in it */
    long w, h;
    const struct igl_pixmode *pm;       /* SRC_PIXMODE, and the value steps
                                           of copies (NULL: none) */
    size_t word;                /* SRC_PIXMODE: see igl_pixel_word */
};

static uint32_t source_value(const struct source *s, long i, long j)
{
    size_t k = (size_t)j * (size_t)s->w + (size_t)i;
    uint32_t v;
    switch (s->kind) {
    case SRC_SHORTS: return ((const unsigned short *)s->data)[k];
    case SRC_BYTES: return ((const unsigned char *)s->data)[k];
    case SRC_RGB:
        return (uint32_t)((const unsigned char *)s->data)[k] |
               (uint32_t)((const unsigned char *)s->g)[k] << 8 |
               (uint32_t)((const unsigned char *)s->b)[k] << 16 | 0xff000000u;
    case SRC_LONGS:
        v = (uint32_t)(((const unsigned long *)s->data)[k] & 0xffffffffUL);
        break;
    case SRC_FRAME: {
        unsigned long px;
        igl_frame_read(s->frame, s->frame_x + i, s->frame_y + j,
                       s->frame_x + i, s->frame_y + j, &px);
        v = (uint32_t)(px & 0xffffffffUL);
        break;
    }
    default:
        v = mem_get(s->data, pm_size(s->pm), s->word,
                    mem_index(s->pm, s->w, s->h, i, j));
        if (s->pm->expand)
            v = (v & 1u) ? s->pm->c1 : s->pm->c0;
        break;
    }
    if (s->pm)
        v = add24(shifted(v, s->pm->shift), s->pm->add24);
    return v;
}

/* Stores the values of the rectangle [x0, x1] x [y0, y1] (inside t's
 * clip) through the raster stage, one flat point each, so that the
 * write mask, logic op and drawing mode apply as to any fragment; no z
 * test and no blending touch pixel writes. */
static void put_pixels(const struct igl_context *c, struct igl_window *w,
                       const struct igl_raster_target *t, long x0, long y0,
                       long x1, long y1, const unsigned long *vals)
{
    struct igl_raster_mode m;
    long n = 0;
    igl_fragment_mode(c, w, &m, 0, 0);
    m.flat = 1;
    m.ztest = 0;
    m.blend_src = BF_ONE;
    m.blend_dst = BF_ZERO;
    w->dirty = 1;
    for (long py = y0; py <= y1; py++)
        for (long px = x0; px <= x1; px++, n++) {
            uint32_t v = (uint32_t)(vals[n] & 0xffffffffUL);
            float p[2] = { (float)px + 0.5f, (float)py + 0.5f };
            if (m.index) {
                m.flat_color[0] = (float)(v & m.planes);
            } else {
                for (int k = 0; k < 4; k++)
                    m.flat_color[k] = (float)((v >> (8 * k)) & 0xffu) / 255.0f;
            }
            igl_raster_point(t, &m, p, 0.0, m.flat_color);
        }
}

static double zoom_factor(float f)
{
    return f > 0.0f ? (double)f : 1.0;
}

/* Writes source s with its lower-left corner at (x, y), zoomed, into the
 * clipped part of the destination; to_z sends values to the z-buffer. */
static void write_rect(struct igl_context *c, struct igl_window *w,
                       const char *call, long x, long y,
                       const struct source *s, int zoom, int to_z)
{
    struct igl_raster_target t;
    double zx = zoom ? zoom_factor(w->st.pix.zoom_x) : 1.0;
    double zy = zoom ? zoom_factor(w->st.pix.zoom_y) : 1.0;
    double dw = floor((double)s->w * zx), dh = floor((double)s->h * zy);
    long x0, y0, x1, y1, n = 0;
    unsigned long *vals;
    if (s->w <= 0 || s->h <= 0 || !igl_frame_direct(c, w, &t))
        return;
    /* The destination, clipped in double so huge zooms cannot overflow. */
    x0 = x > t.clip.left ? x : t.clip.left;
    y0 = y > t.clip.bottom ? y : t.clip.bottom;
    x1 = (double)x + dw - 1 < t.clip.right ? (long)((double)x + dw - 1)
                                           : t.clip.right;
    y1 = (double)y + dh - 1 < t.clip.top ? (long)((double)y + dh - 1)
                                         : t.clip.top;
    if (x0 > x1 || y0 > y1)
        return;
    vals = malloc((size_t)(x1 - x0 + 1) * (size_t)(y1 - y0 + 1) * sizeof *vals);
    if (!vals) {
        igl_warn(c, call, "out of memory for the rectangle (ignored)");
        return;
    }
    for (long py = y0; py <= y1; py++) {
        long j = (long)floor((double)(py - y) / zy);
        for (long px = x0; px <= x1; px++) {
            long i = (long)floor((double)(px - x) / zx);
            vals[n++] = source_value(s, i < s->w ? i : s->w - 1,
                                     j < s->h ? j : s->h - 1);
        }
    }
    /* All values are taken before any is stored, so a copy onto itself
     * moves the old pixels; the z-buffer (zdraw) gets the same values. */
    if (!to_z)
        put_pixels(c, w, &t, x0, y0, x1, y1, vals);
    if (to_z || w->st.pix.zdraw) {
        n = 0;
        for (long py = y0; py <= y1; py++)
            for (long px = x0; px <= x1; px++, n++) {
                int32_t z = (int32_t)(uint32_t)vals[n];
                z = z < IGL_ZMIN ? (int32_t)IGL_ZMIN
                  : z > IGL_ZMAX ? (int32_t)IGL_ZMAX : z;
                w->fb.z[(size_t)py * (size_t)w->fb.width + (size_t)px] = z;
            }
        w->dirty = 1;
    }
    free(vals);
}

/* Writes s through the pixel-transfer operations (pixel_xfer.c): its
 * values, as pixmode unpacks them, become the rectangle the transfer
 * gives, written from (x, y) - or nothing, when the histogram or minmax
 * takes them. */
static void write_transferred(struct igl_context *c, struct igl_window *w,
                              const char *call, long x, long y,
                              const struct source *s)
{
    size_t n = (size_t)s->w * (size_t)s->h, k = 0;
    unsigned long *in = n <= SIZE_MAX / sizeof *in ? malloc(n * sizeof *in)
                                                   : NULL;
    struct source t = { .kind = SRC_LONGS };
    if (!in) {
        igl_warn(c, call, "out of memory for the rectangle (ignored)");
        return;
    }
    for (long j = 0; j < s->h; j++)
        for (long i = 0; i < s->w; i++)
            in[k++] = source_value(s, i, j);
    t.data = igl_xfer_write(c, call, in, s->w, s->h, &t.w, &t.h);
    free(in);
    if (t.data)
        write_rect(c, w, call, x, y, &t, 1, 0);
    free((void *)t.data);
}

/* The window for a rectangle call, or NULL (with a warning for bad
 * sizes or a missing array). */
static struct igl_window *rect_window(struct igl_context *c, const char *call,
                                      long x1, long y1, long x2, long y2,
                                      const void *array)
{
    struct igl_window *w = igl_window_for(c, call);
    if (!w)
        return NULL;
    if (x2 < x1 || y2 < y1) {
        igl_warn(c, call, "negative size (x2 < x1 or y2 < y1; ignored)");
        return NULL;
    }
    if (!array) {
        igl_warn(c, call, "the pixel array is NULL (ignored)");
        return NULL;
    }
    if (c->objects.recording)
        igl_warn(c, call, "pixel writes are not recorded in objects; "
                 "written now");
    return w;
}

static void write_call(const char *call, long x1, long y1, long x2, long y2,
                       enum source_kind kind, const void *data, size_t word)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = rect_window(c, call, x1, y1, x2, y2, data);
    struct source s = { .kind = kind, .data = data, .word = word };
    if (!w)
        return;
    s.w = x2 - x1 + 1;
    s.h = y2 - y1 + 1;
    if (kind == SRC_PIXMODE)
        s.pm = &w->st.pix;
    if (kind == SRC_PIXMODE && !w->st.pix.zdata && igl_xfer_active(c, w))
        write_transferred(c, w, call, x1, y1, &s);
    else
        write_rect(c, w, call, x1, y1, &s, 1,
                   kind == SRC_PIXMODE && w->st.pix.zdata);
}

/* (lrectwrite) and (lrectread): the real functions; the header's sized
 * macros of the same names call the irisgl_sized_ forms. */
void (lrectwrite)(Screencoord x1, Screencoord y1, Screencoord x2,
                  Screencoord y2, const unsigned long parray[])
{
    write_call("lrectwrite", x1, y1, x2, y2, SRC_PIXMODE, parray,
               sizeof(unsigned long));
}

void irisgl_sized_lrectwrite(Screencoord x1, Screencoord y1, Screencoord x2,
                             Screencoord y2, const void *parray,
                             size_t element_size)
{
    write_call("lrectwrite", x1, y1, x2, y2, SRC_PIXMODE, parray,
               igl_pixel_word(element_size));
}

void rectwrite(Screencoord x1, Screencoord y1, Screencoord x2,
               Screencoord y2, const Colorindex parray[])
{
    write_call("rectwrite", x1, y1, x2, y2, SRC_SHORTS, parray, 0);
}

void crectwrite(Screencoord x1, Screencoord y1, Screencoord x2,
                Screencoord y2, const unsigned char parray[])
{
    write_call("crectwrite", x1, y1, x2, y2, SRC_BYTES, parray, 0);
}

/* ---- reading ---------------------------------------------------------- */

/* The rectangle's stored values, bottom row first (0 outside the
 * window); malloc'd, NULL after a warning. */
static unsigned long *read_values(struct igl_context *c, struct igl_window *w,
                                  const char *call, long x1, long y1, long x2,
                                  long y2)
{
    size_t n = (size_t)(x2 - x1 + 1) * (size_t)(y2 - y1 + 1);
    unsigned long *v = malloc(n * sizeof *v);
    if (!v)
        igl_warn(c, call, "out of memory for the rectangle (ignored)");
    else {
        igl_frame_settle(c);
        igl_frame_read(w, x1, y1, x2, y2, v);
    }
    return v;
}

static long read_pixmode(Screencoord x1, Screencoord y1, Screencoord x2,
                         Screencoord y2, void *parray, size_t word)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "lrectread");
    const struct igl_pixmode *pm;
    unsigned long *v;
    long wd, ht;
    if (!w)
        return 0;
    if (x2 < x1 || y2 < y1 || !parray) {
        igl_warn(c, "lrectread", "negative size or NULL array (ignored)");
        return 0;
    }
    if (!(v = read_values(c, w, "lrectread", x1, y1, x2, y2)))
        return 0;
    pm = &w->st.pix;
    wd = (long)x2 - x1 + 1;
    ht = (long)y2 - y1 + 1;
    /* hgram and minmax take the colours they count: parray is left
     * alone (depths are not colours) */
    if (w->st.readsource != SRC_ZBUFFER &&
        igl_xfer_read_sunk(c, w, v, (size_t)wd * (size_t)ht)) {
        free(v);
        return wd * ht;
    }
    /* Read transfers shift right and then add (pixmode(3G)). */
    for (long j = 0; j < ht; j++)
        for (long i = 0; i < wd; i++) {
            uint32_t val = (uint32_t)v[(size_t)j * (size_t)wd + (size_t)i];
            if (w->config.rgb && w->st.readsource != SRC_ZBUFFER)
                val = (uint32_t)igl_xfer_component(c, val);
            val = add24(shifted(val, -pm->shift), pm->add24);
            mem_put(parray, pm_size(pm), word, mem_index(pm, wd, ht, i, j),
                    val);
        }
    free(v);
    return wd * ht;
}

long (lrectread)(Screencoord x1, Screencoord y1, Screencoord x2,
                 Screencoord y2, unsigned long parray[])
{
    return read_pixmode(x1, y1, x2, y2, parray, sizeof(unsigned long));
}

long irisgl_sized_lrectread(Screencoord x1, Screencoord y1, Screencoord x2,
                            Screencoord y2, void *parray, size_t element_size)
{
    return read_pixmode(x1, y1, x2, y2, parray, igl_pixel_word(element_size));
}

static long read_call(const char *call, long x1, long y1, long x2, long y2,
                      void *out, int bytes)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, call);
    unsigned long *v;
    size_t n;
    if (!w)
        return 0;
    if (x2 < x1 || y2 < y1 || !out) {
        igl_warn(c, call, "negative size or NULL array (ignored)");
        return 0;
    }
    if (!(v = read_values(c, w, call, x1, y1, x2, y2)))
        return 0;
    n = (size_t)(x2 - x1 + 1) * (size_t)(y2 - y1 + 1);
    for (size_t k = 0; k < n; k++) {
        if (bytes)
            ((unsigned char *)out)[k] = (unsigned char)(v[k] & 0xff);
        else
            ((Colorindex *)out)[k] = (Colorindex)(v[k] & 0xffff);
    }
    free(v);
    return (long)n;
}

long rectread(Screencoord x1, Screencoord y1, Screencoord x2,
              Screencoord y2, Colorindex parray[])
{
    return read_call("rectread", x1, y1, x2, y2, parray, 0);
}

long crectread(Screencoord x1, Screencoord y1, Screencoord x2,
               Screencoord y2, unsigned char parray[])
{
    return read_call("crectread", x1, y1, x2, y2, parray, 1);
}

/* ---- rectcopy ----------------------------------------------------------- */

void rectcopy(Screencoord x1, Screencoord y1, Screencoord x2, Screencoord y2,
              Screencoord newx, Screencoord newy)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "rectcopy");
    struct source s = { .kind = SRC_FRAME };
    if (!w)
        return;
    if (x2 < x1 || y2 < y1) {
        igl_warn(c, "rectcopy", "negative size (x2 < x1 or y2 < y1; ignored)");
        return;
    }
    /* The destination is clipped first (write_rect), and only the source
     * pixels its clipped part shows are read, so the work and memory
     * follow what is drawn, not the size asked for: a 65536 x 65536
     * source into a 64 x 64 window reads 4096 pixels.  write_rect takes
     * every value before it stores one, so overlapping copies still move
     * the old pixels. */
    igl_frame_settle(c);
    s.frame = w;
    s.frame_x = x1;
    s.frame_y = y1;
    s.w = (long)x2 - x1 + 1;
    s.h = (long)y2 - y1 + 1;
    s.pm = &w->st.pix;
    if (igl_xfer_active(c, w))
        write_transferred(c, w, "rectcopy", newx, newy, &s);
    else
        write_rect(c, w, "rectcopy", newx, newy, &s, 1, 0);
}

/* ---- runs from the character position ---------------------------------- */

/* readpixels(3G)/writepixels: n pixels along the row of the character
 * position; returns how many lie inside the window, and moves the
 * position past them. */
static long run_start(struct igl_context *c, const char *call, short n,
                      const void *array, struct igl_window **wp, long *x,
                      long *y)
{
    struct igl_window *w = igl_window_for(c, call);
    long avail;
    *wp = w;
    if (!w)
        return 0;
    if (n < 0 || (n > 0 && !array)) {
        igl_warn(c, call, "negative count or NULL array (ignored)");
        return 0;
    }
    *x = w->st.charpos.x;
    *y = w->st.charpos.y;
    avail = *x >= 0 && *x < w->fb.width && *y >= 0 && *y < w->fb.height
                ? w->fb.width - *x : 0;
    return n < avail ? n : avail;
}

long readpixels(short n, Colorindex colors[])
{
    struct igl_context *c = igl_context();
    struct igl_window *w;
    long x, y, k = run_start(c, "readpixels", n, colors, &w, &x, &y);
    unsigned long *v;
    if (k <= 0 || !(v = read_values(c, w, "readpixels", x, y, x + k - 1, y)))
        return 0;
    for (long i = 0; i < k; i++)
        colors[i] = (Colorindex)(v[i] & 0xffff);
    free(v);
    w->st.charpos.x += k;
    return k;
}

long readRGB(short n, RGBvalue red[], RGBvalue green[], RGBvalue blue[])
{
    struct igl_context *c = igl_context();
    struct igl_window *w;
    long x, y, k = run_start(c, "readRGB", n, red, &w, &x, &y);
    unsigned long *v;
    if (k > 0 && (!green || !blue)) {
        igl_warn(c, "readRGB", "NULL array (ignored)");
        return 0;
    }
    if (k <= 0 || !(v = read_values(c, w, "readRGB", x, y, x + k - 1, y)))
        return 0;
    for (long i = 0; i < k; i++) {
        if (!w->config.rgb) {
            /* A colour-map window stores indices: report the colour the
             * map gives each. */
            const short *rgb = igl_planes_map_entry(c, w, (long)v[i]);
            red[i] = (RGBvalue)rgb[0];
            green[i] = (RGBvalue)rgb[1];
            blue[i] = (RGBvalue)rgb[2];
            continue;
        }
        if (igl_xfer_read_channel(c) >= 0) {
            /* readcomponent: the one component, in all three */
            red[i] = green[i] = blue[i] =
                (RGBvalue)igl_xfer_component(c, v[i]);
            continue;
        }
        red[i] = (RGBvalue)(v[i] & 0xff);
        green[i] = (RGBvalue)((v[i] >> 8) & 0xff);
        blue[i] = (RGBvalue)((v[i] >> 16) & 0xff);
    }
    free(v);
    w->st.charpos.x += k;
    return k;
}

static void write_run(const char *call, short n, enum source_kind kind,
                      const void *r, const void *g, const void *b)
{
    struct igl_context *c = igl_context();
    struct igl_window *w;
    long x, y;
    struct source s = { .kind = kind, .data = r, .g = g, .b = b, .h = 1 };
    run_start(c, call, n, r, &w, &x, &y);
    if (!w || n <= 0 || !r || (kind == SRC_RGB && (!g || !b)))
        return;
    s.w = n;
    write_rect(c, w, call, x, y, &s, 0, 0);
    w->st.charpos.x += n;
}

void writepixels(short n, const Colorindex colors[])
{
    write_run("writepixels", n, SRC_SHORTS, colors, NULL, NULL);
}

void writeRGB(short n, const RGBvalue red[], const RGBvalue green[],
              const RGBvalue blue[])
{
    write_run("writeRGB", n, SRC_RGB, red, green, blue);
}

/* ---- modes ------------------------------------------------------------ */

void rectzoom(float xfactor, float yfactor)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "rectzoom");
    if (!w)
        return;
    if (!(xfactor > 0.0f) || !(yfactor > 0.0f) || !isfinite(xfactor) ||
        !isfinite(yfactor)) {
        igl_warn(c, "rectzoom", "zoom factors must be positive (ignored)");
        return;
    }
    w->st.pix.zoom_x = xfactor;
    w->st.pix.zoom_y = yfactor;
}

static int valid_shift(long v)
{
    /* Range first: -LONG_MIN does not exist. */
    long a;
    if (v < -24 || v > 24)
        return 0;
    a = v < 0 ? -v : v;
    return a == 0 || a == 1 || a == 4 || a == 8 || a == 12 || a == 16 ||
           a == 24;
}

static int valid_size(long v)
{
    return v == 1 || v == 4 || v == 8 || v == 12 || v == 16 || v == 24 ||
           v == 32;
}

void pixmode(long mode, long value)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "pixmode");
    struct igl_pixmode *pm;
    int ok = 1;
    if (!w)
        return;
    pm = &w->st.pix;
    switch (mode) {
    case PM_SHIFT: ok = valid_shift(value); if (ok) pm->shift = (int)value; break;
    case PM_EXPAND: ok = value == 0 || value == 1; if (ok) pm->expand = (int)value; break;
    case PM_C0: pm->c0 = (uint32_t)((unsigned long)value & 0xffffffffUL); break;
    case PM_C1: pm->c1 = (uint32_t)((unsigned long)value & 0xffffffffUL); break;
    case PM_ADD24:
        ok = value >= -0x800000L && value <= 0x7fffffL;
        if (ok) pm->add24 = (int32_t)value;
        break;
    case PM_SIZE: ok = valid_size(value); if (ok) pm->size = (int)value; break;
    case PM_OFFSET: ok = value >= 0 && value <= 31; if (ok) pm->offset = value; break;
    case PM_STRIDE: ok = value >= 0 && value <= 0x7fffffffL; if (ok) pm->stride = value; break;
    case PM_TTOB: ok = value == 0 || value == 1; if (ok) pm->ttob = (int)value; break;
    case PM_RTOL: ok = value == 0 || value == 1; if (ok) pm->rtol = (int)value; break;
    case PM_ZDATA: ok = value == 0 || value == 1; if (ok) pm->zdata = (int)value; break;
    default:
        igl_warn(c, "pixmode", "mode %ld is not one the 4D has (ignored)", mode);
        return;
    }
    if (!ok)
        igl_warn(c, "pixmode", "value %ld is not valid for mode %ld (ignored)",
                 value, mode);
}

/* pixmodef: pixmode with a float value.  Every pixmode parameter of the
 * 70G is an integer, so an integral value is pixmode's; anything else
 * names no setting there is. */
void pixmodef(long mode, float value)
{
    if (!(value >= -2147483648.0f && value < 2147483648.0f) ||
        value != floorf(value)) {
        igl_warn(igl_context(), "pixmodef", "value %g for mode %ld: the "
                 "70G's pixmode parameters are integers (ignored)",
                 (double)value, mode);
        return;
    }
    pixmode(mode, (long)value);
}

void zdraw(Boolean b)
{
    struct igl_window *w = igl_window_for(igl_context(), "zdraw");
    if (w)
        w->st.pix.zdraw = b != 0;
}

void zsource(long src)
{
    struct igl_context *c = igl_context();
    if (src == ZSRC_COLOR)
        igl_warn(c, "zsource", "ZSRC_COLOR is not on the 4D/70G; the z "
                 "test keeps comparing with the z-buffer");
    else if (src != ZSRC_DEPTH)
        igl_warn(c, "zsource", "unknown source %ld (ignored)", src);
}
