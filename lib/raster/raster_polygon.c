/* SPDX-License-Identifier: MIT */
/*
 * raster_polygon.c - scan conversion of polygons: snapping, facing, and
 * the two ways rows are walked.  A polygon every row of which crosses its
 * boundary twice (y-monotone: every triangle, quad and convex polygon) is
 * walked as two chains of edges, with no table or sorting; any other
 * (concave, self-intersecting) goes through an edge table sorted by first
 * row and an active edge list, filled even-odd.  Each row's spans are
 * drawn by fill_between (raster_int.h).
 */
#include "raster_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"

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

/* How many times the boundary turns from rising to falling or back, going
 * round once: 2 for a polygon whose every row crosses it twice (y-monotone),
 * 0 for one with no height. */
static int y_turns(const struct igl_raster_polygon *p)
{
    int first = 0, last = 0, turns = 0;
    /* A triangle rises and falls once unless it has no height. */
    if (p->n == 3)
        return p->Y[0] == p->Y[1] && p->Y[1] == p->Y[2] ? 0 : 2;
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
 * lowest vertex (step +1 or -1 around the polygon) to a highest one.  A
 * flat polygon's edges carry no colours (its spans read none). */
struct chain {
    const struct igl_raster_polygon *p;
    const struct channels *ch;
    int at, step;
    int colours;
    int32_t ymax;
    struct edge e;
};

/* The chain's edge one row up. */
static inline void chain_step(struct chain *ch)
{
    if (ch->colours)
        step_edge(&ch->e);
    else
        step_edge_z(&ch->e);
    ch->e.j0++;
}

/* Moves to the chain's next edge that crosses a row inside the clip
 * rectangle at or above row j, brought to row j at the earliest (stepped
 * row by row from its first row, as drawing would have); 0 at the top. */
static int chain_next(struct chain *ch, int j, int inclusive,
                      const struct igl_rect *clip)
{
    const struct igl_raster_polygon *p = ch->p;
    while (p->Y[ch->at] != ch->ymax) {
        int a = ch->at, b = a + ch->step;
        b = b < 0 ? p->n - 1 : b == p->n ? 0 : b;
        ch->at = b;
        if (p->Y[b] == p->Y[a] ||
            !igl_raster_setup_edge(&ch->e, p, a, b, inclusive, clip, ch->ch,
                                   ch->colours) ||
            ch->e.j1 < j)
            continue;
        /* Inclusive edges share the row of their common vertex. */
        while (ch->e.j0 < j && ch->e.j0 <= ch->e.j1)
            chain_step(ch);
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
    a.colours = b.colours = !f->m->flat;
    a.ymax = b.ymax = ymax;
    if (!chain_next(&a, first, inclusive, clip) ||
        !chain_next(&b, first, inclusive, clip))
        return;
    for (int j = a.e.j0 > b.e.j0 ? a.e.j0 : b.e.j0; j <= last; j++) {
        int b_first;
        while (a.e.j1 < j)
            if (!chain_next(&a, j, inclusive, clip))
                return;
        while (b.e.j1 < j)
            if (!chain_next(&b, j, inclusive, clip))
                return;
        while (a.e.j0 < j)
            chain_step(&a);
        while (b.e.j0 < j)
            chain_step(&b);
        b_first = crossing_before(&b.e, &a.e);
        fill_between(f, j, b_first ? &b.e : &a.e, b_first ? &a.e : &b.e,
                     inclusive);
        chain_step(&a);
        chain_step(&b);
    }
}

/* The work buffer: count edges, then two arrays of count edge pointers
 * (the active list and the scratch it is merged through). */
static struct edge *work_edges(struct igl_raster_work *w, size_t count,
                               struct edge ***active, struct edge ***scratch)
{
    size_t need = count * (sizeof(struct edge) + 2 * sizeof(struct edge *));
    void *buf = igl_grow(w->buf, &w->size, need, 1);
    if (!buf)
        return NULL;
    w->buf = buf;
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
                nedges += igl_raster_setup_point(&edges[nedges], p, a,
                                                 &t->clip, &f->ch);
                nedges += igl_raster_setup_point(&edges[nedges], p, b,
                                                 &t->clip, &f->ch);
            }
            continue;
        }
        if (p->Y[a] > p->Y[b]) {
            int tmp = a;
            a = b;
            b = tmp;
        }
        nedges += igl_raster_setup_edge(&edges[nedges], p, a, b, inclusive,
                                        &t->clip, &f->ch, 1);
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
    if (!igl_raster_fill_init(&f, t, m))
        return;
    if (turns == 2)
        fill_monotone(&f, p, inclusive);
    else
        fill_table(&f, p, inclusive);
}
