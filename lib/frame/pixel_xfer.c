/* SPDX-License-Identifier: MIT */
/*
 * pixel_xfer.c - the 4D's pixel-transfer operations (pixeltransfer,
 * pixelmap, convolve, hgram/gethgram, minmax/getminmax), the component
 * lrectread and readRGB return (readcomponent), pixmodef, and
 * readdisplay (the composed screen).
 *
 * SGI added the transfer operations with the RealityEngine; convolve(3G)
 * gives their order: integer to float, scale, bias, convolution, float
 * to integer, table lookup.  Here they act on lrectwrite and rectcopy of
 * RGB windows, per component, with the 70G's 8 bits a component: a
 * component c is c/255 as a float, scaled and biased, convolved, and
 * turned back by clamping to [0, 1] and rounding c*255 - or, with
 * PT_MAP_COLOR, by looking round(c*(size-1)) up in the component's
 * pixelmap table (entries 0..255).  hgram and minmax then look at the
 * result; while either is enabled it takes the pixels and the
 * destination is unaffected (hgram(3G), minmax(3G)), for lrectread too.
 * Colour-map windows take none of this (their values are indices).
 * No SGI gl.h of that era was at hand, so the token values are this
 * library's; docs/design.md, "Pixel transfer", records the readings.
 */
#include "pixel_xfer.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fortran.h"
#include "frame.h"
#include "pixel.h"
#include "planes.h"

struct igl_xfer {
    float scale[4], bias[4];            /* pixeltransfer, r g b a */
    int map_color;                      /* PT_MAP_COLOR */
    unsigned short *map[4];             /* pixelmap: MAP_R_TO_R .. A */
    long map_size[4];
    long convop, border, kx, ky;        /* convolve */
    float *kernel;
    float conv_bias;
    int hist_on;                        /* hgram */
    unsigned long hist_bins;
    unsigned long *hist;                /* 4 * hist_bins: r, g, b, a */
    int minmax_on;                      /* minmax */
    float min[4], max[4];
    int read_channel;                   /* readcomponent: -1 all */
};

static struct igl_xfer *xfer_state(struct igl_context *c, const char *call)
{
    struct igl_xfer *x = c->xfer;
    if (x)
        return x;
    if (!(x = calloc(1, sizeof *x))) {
        igl_warn(c, call, "out of memory (ignored)");
        return NULL;
    }
    for (int k = 0; k < 4; k++) {
        x->scale[k] = 1;
        x->min[k] = INFINITY;
        x->max[k] = -INFINITY;
    }
    x->read_channel = -1;
    c->xfer = x;
    return x;
}

static int sinks(const struct igl_xfer *x)
{
    return x && ((x->hist_on && x->hist) || x->minmax_on);
}

int igl_xfer_active(const struct igl_context *c, const struct igl_window *w)
{
    const struct igl_xfer *x = c->xfer;
    if (!x || !w->config.rgb)
        return 0;
    for (int k = 0; k < 4; k++)
        if (x->scale[k] != 1 || x->bias[k] != 0)
            return 1;
    return x->map_color || x->convop != CV_OFF || sinks(x);
}

/* ---- the chain ---------------------------------------------------------- */

static float component(unsigned long v, int k)
{
    return (float)((v >> (8 * k)) & 0xffu) / 255.0f;
}

static float clamp01(float f)
{
    return f > 0 ? (f < 1 ? f : 1) : 0;     /* NaN goes to 0 */
}

/* float to integer, or through the component's table */
static unsigned long to_int(const struct igl_xfer *x, float f, int k)
{
    f = clamp01(f);
    if (x->map_color && x->map[k] && x->map_size[k] > 0) {
        /* in double: a float product could round past the last entry */
        long i = lrint((double)f * (double)(x->map_size[k] - 1));
        unsigned v = x->map[k][i];
        return v > 255 ? 255 : v;
    }
    return (unsigned long)lrintf(f * 255.0f);
}

/* The weight of kernel element (i, j), i along x. */
static float weight(const struct igl_xfer *x, long i, long j)
{
    if (x->convop == CV_SEPARABLE)
        return x->kernel[i] * x->kernel[x->kx + j];
    return x->kernel[j * x->kx + i];
}

/* Component k of source pixel (i, j), with the border rule for pixels
 * outside the rectangle. */
static float sample(const struct igl_xfer *x, const float *f, long w, long h,
                    long i, long j, int k)
{
    if (i < 0 || j < 0 || i >= w || j >= h) {
        if (x->border == CV_ZERO)
            return 0;
        i = i < 0 ? 0 : i >= w ? w - 1 : i;
        j = j < 0 ? 0 : j >= h ? h - 1 : j;
    }
    return f[4 * ((size_t)j * (size_t)w + (size_t)i) + (size_t)k];
}

static void count(struct igl_xfer *x, unsigned long v)
{
    for (int k = 0; k < 4; k++) {
        unsigned long c = (v >> (8 * k)) & 0xffu;
        float f = (float)c / 255.0f;
        if (x->hist_on && x->hist) {
            /* equally spaced bins over [0, 1] (hgram(3G)) */
            unsigned long b = (unsigned long)(c * x->hist_bins / 256);
            x->hist[(size_t)k * x->hist_bins + b]++;
        }
        if (x->minmax_on) {
            if (f < x->min[k]) x->min[k] = f;
            if (f > x->max[k]) x->max[k] = f;
        }
    }
}

unsigned long *igl_xfer_write(struct igl_context *c, const char *call,
                              const unsigned long *px, long w, long h,
                              long *rw, long *rh)
{
    struct igl_xfer *x = c->xfer;
    long ow = w, oh = h, hx = 0, hy = 0;
    size_t n = (size_t)w * (size_t)h;
    float *f;
    unsigned long *out;
    if (x->convop != CV_OFF && x->border == CV_REDUCE) {
        /* the result is what the whole kernel covers */
        ow = w - x->kx + 1;
        oh = h - x->ky + 1;
    }
    if (x->convop != CV_OFF) {
        hx = x->border == CV_REDUCE ? 0 : x->kx / 2;
        hy = x->border == CV_REDUCE ? 0 : x->ky / 2;
    }
    *rw = ow > 0 ? ow : 0;
    *rh = oh > 0 ? oh : 0;
    if (ow <= 0 || oh <= 0)
        return NULL;
    f = n <= SIZE_MAX / (4 * sizeof *f) ? malloc(4 * n * sizeof *f) : NULL;
    out = malloc((size_t)ow * (size_t)oh * sizeof *out);
    if (!f || !out) {
        igl_warn(c, call, "out of memory for the pixel transfer (ignored)");
        free(f);
        free(out);
        return NULL;
    }
    for (size_t p = 0; p < n; p++)
        for (int k = 0; k < 4; k++)
            f[4 * p + (size_t)k] = component(px[p], k) * x->scale[k] +
                                   x->bias[k];
    for (long j = 0; j < oh; j++)
        for (long i = 0; i < ow; i++) {
            unsigned long v = 0;
            for (int k = 0; k < 4; k++) {
                float s;
                if (x->convop == CV_OFF) {
                    s = f[4 * ((size_t)j * (size_t)w + (size_t)i) + (size_t)k];
                } else {
                    s = x->conv_bias;
                    for (long b = 0; b < x->ky; b++)
                        for (long a = 0; a < x->kx; a++)
                            s += weight(x, a, b) *
                                 sample(x, f, w, h, i + a - hx, j + b - hy, k);
                }
                v |= to_int(x, s, k) << (8 * k);
            }
            out[(size_t)j * (size_t)ow + (size_t)i] = v;
        }
    free(f);
    if (sinks(x)) {
        for (size_t p = 0; p < (size_t)ow * (size_t)oh; p++)
            count(x, out[p]);
        free(out);
        return NULL;
    }
    return out;
}

int igl_xfer_read_sunk(struct igl_context *c, const struct igl_window *w,
                       const unsigned long *px, size_t n)
{
    struct igl_xfer *x = c->xfer;
    if (!sinks(x) || !w->config.rgb)
        return 0;
    for (size_t p = 0; p < n; p++)
        count(x, px[p]);
    return 1;
}

int igl_xfer_read_channel(const struct igl_context *c)
{
    return c->xfer ? c->xfer->read_channel : -1;
}

unsigned long igl_xfer_component(const struct igl_context *c, unsigned long v)
{
    int k = igl_xfer_read_channel(c);
    return k < 0 ? v : (v >> (8 * k)) & 0xffu;
}

/* ---- entry points ------------------------------------------------------ */

void pixeltransfer(long mode, float value)
{
    struct igl_context *c = igl_context();
    struct igl_xfer *x;
    if (!isfinite(value)) {
        igl_warn(c, "pixeltransfer", "value is not finite (ignored)");
        return;
    }
    if (!(x = xfer_state(c, "pixeltransfer")))
        return;
    if (mode == PT_MAP_COLOR && (value == 0 || value == 1))
        x->map_color = value != 0;
    else if (mode >= PT_RED_SCALE && mode <= PT_ALPHA_SCALE)
        x->scale[mode - PT_RED_SCALE] = value;
    else if (mode >= PT_RED_BIAS && mode <= PT_ALPHA_BIAS)
        x->bias[mode - PT_RED_BIAS] = value;
    else
        igl_warn(c, "pixeltransfer", "mode %ld with value %g is not one "
                 "there is (ignored)", mode, (double)value);
}

void pixelmap(long map, long size, const unsigned short values[])
{
    struct igl_context *c = igl_context();
    struct igl_xfer *x;
    unsigned short *copy;
    if (map < MAP_R_TO_R || map > MAP_A_TO_A) {
        igl_warn(c, "pixelmap", "unknown map %ld (ignored)", map);
        return;
    }
    if (size < 1 || !values) {
        igl_warn(c, "pixelmap", "size %ld or a NULL table (ignored)", size);
        return;
    }
    if (!(x = xfer_state(c, "pixelmap")))
        return;
    if ((unsigned long)size > SIZE_MAX / sizeof *copy ||
        !(copy = malloc((size_t)size * sizeof *copy))) {
        igl_warn(c, "pixelmap", "out of memory for %ld entries (ignored)",
                 size);
        return;
    }
    memcpy(copy, values, (size_t)size * sizeof *copy);
    free(x->map[map - MAP_R_TO_R]);
    x->map[map - MAP_R_TO_R] = copy;
    x->map_size[map - MAP_R_TO_R] = size;
}

void convolve(long convop, long border, long xksize, long yksize,
              const float kernel[], float bias)
{
    struct igl_context *c = igl_context();
    struct igl_xfer *x;
    size_t n;
    float *copy;
    if (!(x = xfer_state(c, "convolve")))
        return;
    if (convop == CV_OFF) {
        x->convop = CV_OFF;
        return;
    }
    if ((convop != CV_GENERAL && convop != CV_SEPARABLE) ||
        (border != CV_REDUCE && border != CV_ZERO && border != CV_REPLICATE)) {
        igl_warn(c, "convolve", "mode %ld or border %ld is not one there is "
                 "(ignored)", convop, border);
        return;
    }
    if (xksize < 1 || yksize < 1 || xksize > 0x7fff || yksize > 0x7fff ||
        !kernel || !isfinite(bias)) {
        igl_warn(c, "convolve", "kernel %ld x %ld, NULL or a bias that is "
                 "not finite (ignored)", xksize, yksize);
        return;
    }
    n = convop == CV_SEPARABLE ? (size_t)xksize + (size_t)yksize
                               : (size_t)xksize * (size_t)yksize;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(kernel[i])) {
            igl_warn(c, "convolve", "kernel element %zu is not finite "
                     "(ignored)", i);
            return;
        }
    if (!(copy = malloc(n * sizeof *copy))) {
        igl_warn(c, "convolve", "out of memory for the kernel (ignored)");
        return;
    }
    memcpy(copy, kernel, n * sizeof *copy);
    free(x->kernel);
    x->kernel = copy;
    x->convop = convop;
    x->border = border;
    x->kx = xksize;
    x->ky = yksize;
    x->conv_bias = bias;
}

void hgram(unsigned long op, unsigned long value)
{
    struct igl_context *c = igl_context();
    struct igl_xfer *x = xfer_state(c, "hgram");
    if (!x)
        return;
    if (op == HIST_ENABLE) {
        unsigned long *h;
        if (value < 1 || value > 4096) {
            igl_warn(c, "hgram", "%lu bins: 1 to 4096 (ignored)", value);
            return;
        }
        if (value != x->hist_bins) {
            /* a new bin count starts empty: the old bins mean nothing */
            if (!(h = calloc(4 * value, sizeof *h))) {
                igl_warn(c, "hgram", "out of memory (ignored)");
                return;
            }
            free(x->hist);
            x->hist = h;
            x->hist_bins = value;
        }
        x->hist_on = 1;
    } else if (op == HIST_DISABLE) {
        x->hist_on = 0;
    } else if (op == HIST_CLEAR) {
        for (size_t i = 0; x->hist && i < 4 * x->hist_bins; i++)
            x->hist[i] = value;
    } else {
        igl_warn(c, "hgram", "unknown operation %lu (ignored)", op);
    }
}

/* gethgram: the bins, red's first, then green's, blue's and alpha's
 * (hist holds 4 times the bin count hgram enabled). */
static void get_hgram(void *hist, size_t word)
{
    struct igl_context *c = igl_context();
    const struct igl_xfer *x = c->xfer;
    if (!hist) {
        igl_warn(c, "gethgram", "NULL array (ignored)");
        return;
    }
    for (size_t i = 0; x && x->hist && i < 4 * x->hist_bins; i++) {
        if (word == sizeof(uint32_t))
            ((uint32_t *)hist)[i] = (uint32_t)x->hist[i];
        else
            ((unsigned long *)hist)[i] = x->hist[i];
    }
}

void (gethgram)(unsigned long hist[])
{
    get_hgram(hist, sizeof *hist);
}

/* The bins into an array of element_size-byte counts: 4-byte elements
 * are the IRIS's unsigned long. */
void irisgl_sized_gethgram(void *hist, size_t element_size)
{
    get_hgram(hist, igl_pixel_word(element_size));
}

long igl_fhgram_count(void)
{
    const struct igl_xfer *x = igl_context()->xfer;
    return x && x->hist ? (long)(4 * x->hist_bins) : 0;
}

void minmax(unsigned long op, unsigned long value)
{
    struct igl_context *c = igl_context();
    struct igl_xfer *x = xfer_state(c, "minmax");
    (void)value;                        /* ignored (minmax(3G)) */
    if (!x)
        return;
    if (op == MINMAX_ENABLE)
        x->minmax_on = 1;
    else if (op == MINMAX_DISABLE)
        x->minmax_on = 0;
    else if (op == MINMAX_INIT)
        for (int k = 0; k < 4; k++) {
            x->min[k] = INFINITY;
            x->max[k] = -INFINITY;
        }
    else
        igl_warn(c, "minmax", "unknown operation %lu (ignored)", op);
}

/* getminmax: the minima of red, green, blue, alpha, then the maxima, as
 * fractions of full intensity; +inf and -inf when nothing was seen. */
void getminmax(float values[8])
{
    struct igl_context *c = igl_context();
    struct igl_xfer *x = xfer_state(c, "getminmax");
    if (!values) {
        igl_warn(c, "getminmax", "NULL array (ignored)");
        return;
    }
    for (int k = 0; k < 4; k++) {
        values[k] = x ? x->min[k] : INFINITY;
        values[4 + k] = x ? x->max[k] : -INFINITY;
    }
}

void readcomponent(long mode)
{
    struct igl_context *c = igl_context();
    struct igl_xfer *x;
    if (mode < RC_ABGR || mode > RC_ALPHA) {
        igl_warn(c, "readcomponent", "unknown component %ld (ignored)",
                 mode);
        return;
    }
    if ((x = xfer_state(c, "readcomponent")))
        x->read_channel = mode == RC_ABGR ? -1 : (int)(mode - RC_RED);
}

/* ---- readdisplay ------------------------------------------------------- */

/* readdisplay(3G): screen coordinates, corners in either order, packed
 * ABGR as the screen shows it - whichever window is on top at each
 * pixel, its planes composed (igl_frame_rgba), black where no window
 * is.  Alpha is 0xff for colour-map windows and with RD_ALPHAONE; the
 * other hints ask for what a software screen always gives.  Returns
 * the pixel count of the rectangle. */
static long read_display(Screencoord x1, Screencoord y1, Screencoord x2,
                         Screencoord y2, void *parray, size_t word,
                         unsigned long hints)
{
    struct igl_context *c = igl_context();
    long xa = x1 < x2 ? x1 : x2, xb = x1 < x2 ? x2 : x1;
    long ya = y1 < y2 ? y1 : y2, yb = y1 < y2 ? y2 : y1;
    size_t n = 0;
    if (!parray) {
        igl_warn(c, "readdisplay", "NULL array (ignored)");
        return 0;
    }
    igl_frame_settle(c);
    for (long y = ya; y <= yb; y++)
        for (long x = xa; x <= xb; x++) {
            struct igl_window *w = igl_window_at(c, x, y);
            uint32_t v = 0xff000000u;
            if (w) {
                size_t i = (size_t)(y - w->y) * (size_t)w->fb.width +
                           (size_t)(x - w->x);
                const uint32_t *buf = igl_frame_visible(w);
                v = buf ? igl_frame_rgba(c, w, buf, i) : 0xff000000u;
                if (!w->config.rgb || (hints & RD_ALPHAONE))
                    v |= 0xff000000u;
            }
            if (word == sizeof(uint32_t))
                ((uint32_t *)parray)[n++] = v;
            else
                ((unsigned long *)parray)[n++] = v;
        }
    return (long)n;
}

long (readdisplay)(Screencoord x1, Screencoord y1, Screencoord x2,
                   Screencoord y2, unsigned long parray[], unsigned long hints)
{
    return read_display(x1, y1, x2, y2, parray, sizeof *parray, hints);
}

long irisgl_sized_readdisplay(Screencoord x1, Screencoord y1, Screencoord x2,
                              Screencoord y2, void *parray,
                              size_t element_size, unsigned long hints)
{
    return read_display(x1, y1, x2, y2, parray, igl_pixel_word(element_size),
                        hints);
}
