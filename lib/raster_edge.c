/* SPDX-License-Identifier: MIT */
/*
 * raster_edge.c - polygon edges: each edge set up at the first row it
 * crosses inside the clip rectangle, and the span of a row between two
 * crossings.
 *
 * Polygons arrive snapped to 24.8 fixed point.  Each edge keeps its
 * crossing with the row's pixel-centre line exactly, as quotient and
 * remainder of a 64-bit DDA, so polygons that share an edge agree on
 * every crossing.  Rows and columns are sampled at pixel centres with the
 * bottom-left rule (the top-left rule of a y-down screen, mirrored for
 * IRIS GL's y-up window): a centre on a left or bottom edge is inside,
 * on a right or top edge outside.  Old-style polygons use inclusive
 * coverage instead (every centre on the boundary is inside), IRIS GL's
 * glcompat(GLC_OLDPOLYGON).
 *
 * Gouraud shading is the thesis's bilinear interpolation (II.E.2.a):
 * colour and z are carried down each edge to the row (I_J, I_K) and then
 * across the span between the two crossings (I_Z).
 */
#include "raster_int.h"

#include <math.h>
#include <string.h>

int igl_raster_setup_edge(struct edge *e, const struct igl_raster_polygon *p,
                          int a, int b, int inclusive,
                          const struct igl_rect *clip,
                          const struct channels *ch)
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
int igl_raster_setup_point(struct edge *e, const struct igl_raster_polygon *p,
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

/* Fills the part of row j between the crossings of l and r.  Colour and
 * z start at the first pixel centre inside the clip rectangle and step by
 * their gradient along the span; a step is rounded towards zero, so the
 * last pixel never passes the value at the right crossing.  A span that
 * starts left of the tile window has its start advanced by whole steps,
 * which is exactly where the span loops would have brought it. */
void igl_raster_fill_between(const struct fill *f, int j, const struct edge *l,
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
