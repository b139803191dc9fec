/* SPDX-License-Identifier: MIT */
/*
 * raster_line.c - lines and points: a segment cut to the clip rectangle
 * in window space, then walked pixel by pixel along its major axis (both
 * end pixels drawn, as IRIS GL draws lines), widened along the minor axis
 * and stippled by the line style; a point is one pixel.  Every pixel goes
 * through igl_raster_fragment.
 */
#include "raster_int.h"

#include <math.h>
#include <string.h>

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
    igl_raster_fragment(t, m, (size_t)y * (size_t)t->width + (size_t)x,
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
