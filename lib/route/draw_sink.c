/* SPDX-License-Identifier: MIT */
/*
 * draw_sink.c - the draw sink: where clipped primitives go when nothing
 * is picked, selected or fed back.  It takes the window's draw buffers
 * from the framebuffer stage, marks the window drawn into, grows the
 * screen box (scrbox(3G)), outlines polygons as polymode(3G) says and
 * records everything with the bands (which draw it band by band on the
 * raster threads).  Points are pntsize(3G)'s squares here.
 */
#include "route.h"

#include <math.h>
#include <string.h>

#include "bands.h"
#include "context.h"
#include "fragment.h"
#include "frame.h"

/* The window's draw buffers; 0 when nothing can be drawn.  The one
 * place a primitive marks its window changed since last written. */
static int target(struct igl_context *c, struct igl_window *w,
                  struct igl_raster_target *t)
{
    if (!igl_frame_target(c, w, t))
        return 0;
    w->dirty = 1;
    return 1;
}

/* Grows the screen box (when tracking) by the pixels x0..x1, y0..y1
 * (window pixel coordinates, pixel i spanning [i, i+1)).  scrbox(3G):
 * the box is in window pixels, clipped to the window. */
static void scrbox_note(struct igl_window *w, double x0, double x1,
                        double y0, double y1)
{
    struct igl_state *st = &w->st;
    double lo[2] = { fmin(x0, x1), fmin(y0, y1) };
    double hi[2] = { fmax(x0, x1), fmax(y0, y1) };
    double size[2] = { w->fb.width - 1, w->fb.height - 1 };
    long b[4];
    if (!st->scrbox_mode)
        return;
    for (int k = 0; k < 2; k++) {
        if (!(hi[k] >= 0) || !(lo[k] < size[k] + 1))
            return;                     /* off the window (or NaN) */
        b[2 * k] = (long)floor(fmax(lo[k], 0));
        b[2 * k + 1] = (long)floor(fmin(hi[k], size[k]));
    }
    if (!st->scrbox_set) {
        memcpy(st->scrbox, b, sizeof b);
        st->scrbox_set = 1;
        return;
    }
    for (int k = 0; k < 2; k++) {
        if (b[2 * k] < st->scrbox[2 * k])
            st->scrbox[2 * k] = b[2 * k];
        if (b[2 * k + 1] > st->scrbox[2 * k + 1])
            st->scrbox[2 * k + 1] = b[2 * k + 1];
    }
}

/* pntsize(3G): an n x n square of pixels, centred as a wide line is. */
static void point_square(struct igl_context *c,
                         const struct igl_raster_target *t,
                         const struct igl_raster_mode *m, int size,
                         const float p[2], double z, const float col[4])
{
    for (int j = 0; j < size; j++)
        for (int i = 0; i < size; i++) {
            float q[2] = { p[0] + (float)(i - (size - 1) / 2),
                           p[1] + (float)(j - (size - 1) / 2) };
            igl_bands_point(c, t, m, q, z, col);
        }
}

/* polymode(3G) PYM_LINE and PYM_POINT: the snapped polygon's edges or
 * vertices, with the colours and flat colour its fill would have. */
static void outline(struct igl_context *c, struct igl_window *w,
                    const struct igl_raster_target *t,
                    const struct igl_raster_mode *fill,
                    const struct igl_raster_polygon *p)
{
    const struct igl_state *st = &w->st;
    struct igl_raster_mode m;
    igl_fragment_mode(c, w, &m, 0, 0);
    m.flat = fill->flat;
    memcpy(m.flat_color, fill->flat_color, sizeof m.flat_color);
    for (int i = 0; i < p->n; i++) {
        int j = (i + 1) % p->n;
        /* X, Y are 1/256 pixel with pixel i's centre at i + 0.5. */
        float a[2] = { p->X[i] / 256.0f, p->Y[i] / 256.0f };
        float b[2] = { p->X[j] / 256.0f, p->Y[j] / 256.0f };
        if (st->polymode == PYM_POINT) {
            point_square(c, t, &m, st->pntsize, a, p->z[i], p->color[i]);
            continue;
        }
        igl_bands_line(c, t, &m, a, p->z[i], p->color[i], b, p->z[j],
                       p->color[j], st->linewidth);
    }
}

static void draw_polygon(struct igl_context *c, struct igl_window *w,
                         const struct igl_raster_mode *m,
                         const struct igl_raster_polygon *p)
{
    const struct igl_state *st = &w->st;
    struct igl_raster_target t;
    if (!target(c, w, &t))
        return;
    if (st->scrbox_mode) {
        int32_t x0 = p->X[0], x1 = p->X[0], y0 = p->Y[0], y1 = p->Y[0];
        for (int i = 1; i < p->n; i++) {
            x0 = p->X[i] < x0 ? p->X[i] : x0;
            x1 = p->X[i] > x1 ? p->X[i] : x1;
            y0 = p->Y[i] < y0 ? p->Y[i] : y0;
            y1 = p->Y[i] > y1 ? p->Y[i] : y1;
        }
        scrbox_note(w, x0 / 256.0, x1 / 256.0, y0 / 256.0, y1 / 256.0);
    }
    if (st->polymode != 0 && st->polymode != PYM_FILL) {
        outline(c, w, &t, m, p);
        return;
    }
    igl_bands_polygon(c, &t, m, p);
}

static void draw_line(struct igl_context *c, struct igl_window *w,
                      const struct igl_raster_mode *m, const float p[2][2],
                      const double z[2], const float *const col[2])
{
    const struct igl_state *st = &w->st;
    struct igl_raster_target t;
    if (!target(c, w, &t))
        return;
    if (st->scrbox_mode) {
        double half = (st->linewidth - 1) / 2.0;  /* wide lines' reach */
        scrbox_note(w, fmin(p[0][0], p[1][0]) - half,
                    fmax(p[0][0], p[1][0]) + half,
                    fmin(p[0][1], p[1][1]) - half,
                    fmax(p[0][1], p[1][1]) + half);
    }
    igl_bands_line(c, &t, m, p[0], z[0], col[0], p[1], z[1], col[1],
                   st->linewidth);
}

static void draw_point(struct igl_context *c, struct igl_window *w,
                       const struct igl_raster_mode *m, const float p[2],
                       double z, const float col[4])
{
    const struct igl_state *st = &w->st;
    struct igl_raster_target t;
    if (!target(c, w, &t))
        return;
    scrbox_note(w, p[0] - (st->pntsize - 1) / 2, p[0] + st->pntsize / 2,
                p[1] - (st->pntsize - 1) / 2, p[1] + st->pntsize / 2);
    point_square(c, &t, m, st->pntsize, p, z, col);
}

/* Nothing here needs a filled polygon's window coordinates unless the
 * screen box is tracked or polymode outlines it; the window is marked
 * drawn into now, as draw_polygon would. */
static int defer_target(struct igl_context *c, struct igl_window *w,
                        struct igl_raster_target *t)
{
    const struct igl_state *st = &w->st;
    if (st->scrbox_mode || (st->polymode != 0 && st->polymode != PYM_FILL))
        return 0;
    return target(c, w, t);
}

const struct igl_sink igl_draw_sink = {
    .note_clip = NULL,
    .polygon = draw_polygon,
    .line = draw_line,
    .point = draw_point,
    .defer_target = defer_target,
};
