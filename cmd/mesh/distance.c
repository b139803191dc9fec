/* SPDX-License-Identifier: MIT */
/*
 * distance.c - how far a simplified mesh is from the original: points
 * spread over each surface (its vertices and a lattice on each triangle,
 * denser on larger ones) are taken to the nearest point of the other
 * surface.  The largest distance either way is the (sampled, symmetric)
 * Hausdorff distance; the mean is the mean of the two one-way means.
 *
 * Nearest-triangle queries go through a uniform grid of the target's
 * triangles, searched ring by ring outwards until no nearer cell can
 * exist.
 */
#include "mesh.h"
#include "vec.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_CELLS_PER_AXIS 128
#define SAMPLES_ON_SMALL_SIDE 40000     /* lattice points over a surface */

struct grid {
    const struct mesh *m;
    double lo[3], h;
    int dim[3];
    size_t *start;          /* per cell: its first entry in tri */
    unsigned *tri;
    size_t *stamp;          /* per triangle: the last query that saw it */
    size_t query;
};

static void vertex(const struct mesh *m, unsigned i, double out[3])
{
    for (int k = 0; k < 3; k++)
        out[k] = m->pos[3 * (size_t)i + (size_t)k];
}

/* Squared distance from p to triangle abc: the closest point by the
 * Voronoi regions of the vertices, the edges and the face. */
static double point_triangle2(const double p[3], const double a[3],
                              const double b[3], const double c[3])
{
    double ab[3], ac[3], ap[3], bp[3], cp[3], q[3], d[3];
    double d1, d2, d3, d4, d5, d6, va, vb, vc, v, w, den;

    igl_sub3(b, a, ab);
    igl_sub3(c, a, ac);
    igl_sub3(p, a, ap);
    igl_sub3(p, b, bp);
    igl_sub3(p, c, cp);
    d1 = igl_dot3(ab, ap);
    d2 = igl_dot3(ac, ap);
    if (d1 <= 0 && d2 <= 0)
        return igl_dot3(ap, ap);
    d3 = igl_dot3(ab, bp);
    d4 = igl_dot3(ac, bp);
    if (d3 >= 0 && d4 <= d3)
        return igl_dot3(bp, bp);
    d5 = igl_dot3(ab, cp);
    d6 = igl_dot3(ac, cp);
    if (d6 >= 0 && d5 <= d6)
        return igl_dot3(cp, cp);
    vc = d1 * d4 - d3 * d2;
    vb = d5 * d2 - d1 * d6;
    va = d3 * d6 - d5 * d4;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        v = d1 / (d1 - d3);
        for (int k = 0; k < 3; k++)
            q[k] = a[k] + v * ab[k];
    } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        w = d2 / (d2 - d6);
        for (int k = 0; k < 3; k++)
            q[k] = a[k] + w * ac[k];
    } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        for (int k = 0; k < 3; k++)
            q[k] = b[k] + w * (c[k] - b[k]);
    } else {
        den = va + vb + vc;
        if (!(den > 0))     /* no area: the nearest vertex will do */
            return fmin(igl_dot3(ap, ap), fmin(igl_dot3(bp, bp), igl_dot3(cp, cp)));
        v = vb / den;
        w = vc / den;
        for (int k = 0; k < 3; k++)
            q[k] = a[k] + ab[k] * v + ac[k] * w;
    }
    igl_sub3(p, q, d);
    return igl_dot3(d, d);
}

/* ---- the grid ------------------------------------------------------------ */

static int cell_coord(const struct grid *g, double x, int k)
{
    double c = floor((x - g->lo[k]) / g->h);
    return c < 0 ? 0 : c >= g->dim[k] ? g->dim[k] - 1 : (int)c;
}

static size_t cell_index(const struct grid *g, int x, int y, int z)
{
    return ((size_t)z * (size_t)g->dim[1] + (size_t)y) * (size_t)g->dim[0] +
           (size_t)x;
}

/* The cells a triangle's bounding box covers: lo[] .. hi[]. */
static void tri_cells(const struct grid *g, size_t t, int lo[3], int hi[3])
{
    double p[3];

    for (int k = 0; k < 3; k++) {
        lo[k] = g->dim[k];
        hi[k] = -1;
    }
    for (int c = 0; c < 3; c++) {
        vertex(g->m, g->m->index[3 * t + (size_t)c], p);
        for (int k = 0; k < 3; k++) {
            int q = cell_coord(g, p[k], k);
            lo[k] = q < lo[k] ? q : lo[k];
            hi[k] = q > hi[k] ? q : hi[k];
        }
    }
}

static int grid_build(struct grid *g, const struct mesh *m)
{
    double ext[3], hi[3] = { -INFINITY, -INFINITY, -INFINITY }, side;
    size_t ncells, total = 0;
    int lo_c[3], hi_c[3];

    memset(g, 0, sizeof *g);
    g->m = m;
    for (int k = 0; k < 3; k++)
        g->lo[k] = INFINITY;
    for (size_t v = 0; v < m->nvertices; v++)
        for (int k = 0; k < 3; k++) {
            g->lo[k] = fmin(g->lo[k], m->pos[3 * v + (size_t)k]);
            hi[k] = fmax(hi[k], m->pos[3 * v + (size_t)k]);
        }
    for (int k = 0; k < 3; k++)
        ext[k] = hi[k] - g->lo[k];
    side = (ext[0] + ext[1] + ext[2]) / 3;
    g->h = side / cbrt((double)m->ntriangles) + 1e-30;
    ncells = 1;
    for (int k = 0; k < 3; k++) {
        double d = ceil(ext[k] / g->h);
        g->dim[k] = d < 1 ? 1 : d > MAX_CELLS_PER_AXIS ? MAX_CELLS_PER_AXIS
                                                       : (int)d;
        ncells *= (size_t)g->dim[k];
    }
    /* a capped axis gets larger cells: every cell stays cubic */
    for (int k = 0; k < 3; k++)
        if (g->dim[k] == MAX_CELLS_PER_AXIS && ext[k] / g->h > g->dim[k])
            g->h = fmax(g->h, ext[k] / MAX_CELLS_PER_AXIS * 1.000001);
    g->start = calloc(ncells + 1, sizeof *g->start);
    g->stamp = calloc(m->ntriangles ? m->ntriangles : 1, sizeof *g->stamp);
    if (!g->start || !g->stamp)
        return -1;
    for (size_t t = 0; t < m->ntriangles; t++) {
        tri_cells(g, t, lo_c, hi_c);
        for (int z = lo_c[2]; z <= hi_c[2]; z++)
            for (int y = lo_c[1]; y <= hi_c[1]; y++)
                for (int x = lo_c[0]; x <= hi_c[0]; x++)
                    g->start[cell_index(g, x, y, z) + 1]++;
    }
    for (size_t c = 0; c < ncells; c++)
        g->start[c + 1] += g->start[c];
    total = g->start[ncells];
    g->tri = malloc((total ? total : 1) * sizeof *g->tri);
    size_t *fill = malloc((ncells ? ncells : 1) * sizeof *fill);
    if (!g->tri || !fill) {
        free(fill);
        return -1;
    }
    memcpy(fill, g->start, ncells * sizeof *fill);
    for (size_t t = 0; t < m->ntriangles; t++) {
        tri_cells(g, t, lo_c, hi_c);
        for (int z = lo_c[2]; z <= hi_c[2]; z++)
            for (int y = lo_c[1]; y <= hi_c[1]; y++)
                for (int x = lo_c[0]; x <= hi_c[0]; x++)
                    g->tri[fill[cell_index(g, x, y, z)]++] = (unsigned)t;
    }
    free(fill);
    return 0;
}

static void grid_free(struct grid *g)
{
    free(g->start);
    free(g->tri);
    free(g->stamp);
}

static void visit_cell(struct grid *g, size_t cell, const double p[3],
                       double *best, unsigned *which)
{
    for (size_t e = g->start[cell]; e < g->start[cell + 1]; e++) {
        unsigned t = g->tri[e];
        double a[3], b[3], c[3], d;
        if (g->stamp[t] == g->query)
            continue;
        g->stamp[t] = g->query;
        vertex(g->m, g->m->index[3 * (size_t)t], a);
        vertex(g->m, g->m->index[3 * (size_t)t + 1], b);
        vertex(g->m, g->m->index[3 * (size_t)t + 2], c);
        d = point_triangle2(p, a, b, c);
        if (d < *best) {
            *best = d;
            *which = t;
        }
    }
}

/* Distance from p to the nearest triangle of the grid's mesh, and that
 * triangle in *which. */
static double nearest_triangle(struct grid *g, const double p[3],
                               unsigned *which)
{
    int c[3], maxr = 0;
    double best = INFINITY;

    g->query++;
    for (int k = 0; k < 3; k++) {
        c[k] = cell_coord(g, p[k], k);
        maxr = g->dim[k] > maxr ? g->dim[k] : maxr;
    }
    for (int r = 0; r <= maxr; r++) {
        /* the cells at Chebyshev distance r from p's cell; any cell
         * further out is at least r cell sides from p (p clamped into
         * the grid is no further from a cell than p itself) */
        for (int z = c[2] - r; z <= c[2] + r; z++) {
            if (z < 0 || z >= g->dim[2])
                continue;
            for (int y = c[1] - r; y <= c[1] + r; y++) {
                if (y < 0 || y >= g->dim[1])
                    continue;
                for (int x = c[0] - r; x <= c[0] + r; x++) {
                    if (x < 0 || x >= g->dim[0])
                        continue;
                    if (abs(x - c[0]) != r && abs(y - c[1]) != r &&
                        abs(z - c[2]) != r)
                        continue;
                    visit_cell(g, cell_index(g, x, y, z), p, &best, which);
                }
            }
        }
        if (best <= (r * g->h) * (r * g->h))
            break;
    }
    return sqrt(best);
}

static double nearest(struct grid *g, const double p[3])
{
    unsigned which = 0;
    return nearest_triangle(g, p, &which);
}

/* ---- sampling ------------------------------------------------------------ */

struct tally {
    double max, sum;
    size_t n;
};

static void take(struct tally *t, double d)
{
    t->max = d > t->max ? d : t->max;
    t->sum += d;
    t->n++;
}

/* The (unnormalised) normal of triangle t: twice its area long. */
static void tri_normal(const struct mesh *m, size_t t, double n[3])
{
    double a[3], b[3], c[3], e1[3], e2[3];

    vertex(m, m->index[3 * t], a);
    vertex(m, m->index[3 * t + 1], b);
    vertex(m, m->index[3 * t + 2], c);
    igl_sub3(b, a, e1);
    igl_sub3(c, a, e2);
    igl_cross3(e1, e2, n);
}

static double twice_area(const struct mesh *m, size_t t)
{
    double n[3];

    tri_normal(m, t, n);
    return igl_length3(n);
}

/* Points of `from` (vertices, then a lattice on each triangle with about
 * `samples` points in all) measured against the grid of the other. */
static void one_way(const struct mesh *from, struct grid *to, size_t samples,
                    struct tally *t)
{
    double total = 0, p[3];

    for (size_t v = 0; v < from->nvertices; v++) {
        vertex(from, (unsigned)v, p);
        take(t, nearest(to, p));
    }
    for (size_t f = 0; f < from->ntriangles; f++)
        total += twice_area(from, f);
    for (size_t f = 0; f < from->ntriangles; f++) {
        double a[3], b[3], c[3];
        double share = total > 0 ? twice_area(from, f) / total : 0;
        /* k(k+1)/2 lattice points inside the triangle, at least one */
        int k = (int)ceil(sqrt(2 * share * (double)samples));
        k = k < 1 ? 1 : k > 64 ? 64 : k;
        vertex(from, from->index[3 * f], a);
        vertex(from, from->index[3 * f + 1], b);
        vertex(from, from->index[3 * f + 2], c);
        for (int i = 0; i < k; i++)
            for (int j = 0; i + j < k; j++) {
                double u = (i + 1.0 / 3) / k, w = (j + 1.0 / 3) / k;
                for (int q = 0; q < 3; q++)
                    p[q] = a[q] + u * (b[q] - a[q]) + w * (c[q] - a[q]);
                take(t, nearest(to, p));
            }
    }
}

int mesh_distance(const struct mesh *a, const struct mesh *b,
                  double *hausdorff, double *mean)
{
    struct grid ga, gb;
    struct tally ab = { 0, 0, 0 }, ba = { 0, 0, 0 };
    int rc = -1;

    memset(&gb, 0, sizeof gb);
    if (grid_build(&ga, a) == 0 && grid_build(&gb, b) == 0) {
        one_way(a, &gb, SAMPLES_ON_SMALL_SIDE, &ab);
        one_way(b, &ga, SAMPLES_ON_SMALL_SIDE, &ba);
        *hausdorff = fmax(ab.max, ba.max);
        *mean = ((ab.n ? ab.sum / (double)ab.n : 0) +
                 (ba.n ? ba.sum / (double)ba.n : 0)) / 2;
        rc = 0;
    }
    grid_free(&ga);
    grid_free(&gb);
    return rc;
}

/* ---- folds --------------------------------------------------------------- */

size_t mesh_match_winding(struct mesh *simple, const struct mesh *original)
{
    struct grid g;
    size_t turned = 0;

    if (grid_build(&g, original) < 0) {
        grid_free(&g);
        return 0;
    }
    for (size_t t = 0; t < simple->ntriangles; t++) {
        double v[3][3], n[3], vote = 0, len;
        tri_normal(simple, t, n);
        len = igl_length3(n);
        for (int i = 0; i < 3; i++)
            vertex(simple, simple->index[3 * t + (size_t)i], v[i]);
        /* four points inside the triangle each ask the original surface
         * nearest to them which way it faces */
        for (int i = 0; i < 4; i++) {
            double p[3], m[3];
            unsigned which = 0;
            for (int k = 0; k < 3; k++) {
                p[k] = (v[0][k] + v[1][k] + v[2][k]) / 3;
                if (i < 3)
                    p[k] = (p[k] + v[i][k]) / 2;
            }
            nearest_triangle(&g, p, &which);
            tri_normal(original, which, m);
            double ml = igl_length3(m);
            if (len > 0 && ml > 0)
                vote += igl_dot3(n, m) / (len * ml);
        }
        if (vote < 0) {
            unsigned *i = simple->index + 3 * t, k = i[1];
            i[1] = i[2];
            i[2] = k;
            turned++;
        }
    }
    grid_free(&g);
    return turned;
}
