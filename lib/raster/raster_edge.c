/* SPDX-License-Identifier: MIT */
/*
 * raster_edge.c - polygon edges: each edge set up at the first row it
 * crosses inside the clip rectangle (the span of a row between two
 * crossings is drawn by fill_between, inline in raster_int.h).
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

#include <string.h>

int igl_raster_setup_edge(struct edge *e, const struct igl_raster_polygon *p,
                          int a, int b, int inclusive,
                          const struct igl_rect *clip,
                          const struct channels *ch, int colours)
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
    for (int k = 0; colours && k < 4; k++) {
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
