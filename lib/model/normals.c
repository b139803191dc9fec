/* SPDX-License-Identifier: MIT */
/*
 * normals.c - ADDNORM's computation (thesis IV.D, Appendix A):
 * unit surface normals that face away from the subobject's inside point,
 * and vertex normals averaged over the polygons of the same Area that
 * share the vertex.
 *
 * Departures from the seed, each fixing one of its defects:
 *  - the surface normal is Newell's (summed over every edge), not the
 *    cross product of the first two edges, so collinear first vertices
 *    and slightly non-planar polygons still get the right normal;
 *  - sharing is "within a tolerance", found through a hash grid of the
 *    distinct positions (so a vertex shared by thousands of polygons
 *    costs linear, not quadratic, time), instead
 *    of exact float equality against only ncoords vertices of each
 *    neighbour, and every sharing polygon counts once (the seed's
 *    `if (num_adj_pts = 1)` replaced each sum by the last normal);
 *  - an optional crease angle splits the smoothing inside an Area;
 *  - the vertex normal is not flipped towards the inside point again:
 *    the surface normals it averages already face outwards, and a second
 *    test per vertex can only go wrong on concave solids.
 */
#include "model.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846   /* M_PI is not C11 */

/* --- surface normals ------------------------------------------------------ */

struct facet {
    double n[3];        /* Newell vector, then the unit normal */
    double c[3];        /* centroid of the vertices */
    double diag;        /* bounding-box diagonal */
};

static void newell(const irisgl_model *m, const irisgl_polygon *p,
                   struct facet *f)
{
    double lo[3], hi[3], d[3];
    size_t i, k;

    memset(f, 0, sizeof *f);
    for (k = 0; k < 3; k++)
        lo[k] = hi[k] = m->vertices[p->first].pos[k];
    for (i = 0; i < p->count; i++) {
        const float *a = m->vertices[p->first + i].pos;
        const float *b = m->vertices[p->first + (i + 1) % p->count].pos;
        f->n[0] += ((double)a[1] - b[1]) * ((double)a[2] + b[2]);
        f->n[1] += ((double)a[2] - b[2]) * ((double)a[0] + b[0]);
        f->n[2] += ((double)a[0] - b[0]) * ((double)a[1] + b[1]);
        for (k = 0; k < 3; k++) {
            f->c[k] += a[k];
            if (a[k] < lo[k])
                lo[k] = a[k];
            if (a[k] > hi[k])
                hi[k] = a[k];
        }
    }
    for (k = 0; k < 3; k++) {
        f->c[k] /= (double)p->count;
        d[k] = hi[k] - lo[k];
    }
    f->diag = igl_length3(d);
}

/* |Newell| is twice the area.  A polygon thinner than the tolerance, or
 * with an area lost in rounding, has no trustworthy normal. */
static int degenerate(double twice_area, double diag, double tol)
{
    return twice_area <= tol * diag || twice_area <= 1e-12 * diag * diag;
}

static int surface_normal(irisgl_model *m, irisgl_polygon *p,
                          struct facet *f, double tol, struct igl_errbuf *e)
{
    double len, dist, d[3];
    size_t k;

    newell(m, p, f);
    len = igl_normalize3(f->n);
    if (degenerate(len, f->diag, tol)) {
        igl_error_at(e, m->name, p->line, "degenerate polygon (zero area "
                     "or thinner than the tolerance): no surface normal");
        return -1;
    }
    if (p->inside == IRISGL_NONE)
        return 0;           /* no inside point: right-hand rule */
    for (k = 0; k < 3; k++)
        d[k] = m->inside[3 * p->inside + k] - f->c[k];
    dist = igl_dot3(f->n, d);
    if (fabs(dist) <= tol || fabs(dist) <= 1e-9 * f->diag) {
        igl_error_at(e, m->name, p->line, "the inside point lies in the "
                     "plane of this polygon, so its outside is unknown");
        return -1;
    }
    if (dist > 0)           /* n faces the inside point: turn it round */
        for (k = 0; k < 3; k++)
            f->n[k] = -f->n[k];
    return 0;
}

/* --- sites: the distinct positions of each Area ------------------------- */

/*
 * Smoothing is done per site, not per vertex: all the vertices of one
 * Area at exactly one position (the 20,000 apexes of a fan) share their
 * neighbours, which are found once for the site.  The sites go into a
 * hash grid of cells twice the tolerance wide, so a query looks at 27
 * cells of sites rather than at every vertex stacked there, and the work
 * is linear in the polygons that share a position instead of quadratic.
 */
struct sites {
    size_t n;
    size_t *of;             /* per vertex: its site */
    size_t *rep;            /* per site: one of its vertices */
    size_t *first;          /* site s's vertices are member[first[s] ..
                               first[s + 1]) */
    size_t *member;
};

struct grid {
    size_t *head;           /* per bucket: first site, or IRISGL_NONE */
    size_t *next;           /* per site: next in its bucket */
    size_t mask;
    double cell;            /* cell edge, at least twice the tolerance */
};

static uint64_t splitmix(uint64_t x)
{
    x += 0x9e3779b97f4a7c15u;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9u;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebu;
    return x ^ (x >> 31);
}

static uint64_t double_bits(double d)
{
    uint64_t u;

    d += 0.0;               /* -0.0 and 0.0 must land in one cell */
    memcpy(&u, &d, sizeof u);
    return u;
}

static uint64_t hash3(size_t area, const double c[3])
{
    uint64_t h = splitmix(area);

    h = splitmix(h ^ double_bits(c[0]));
    h = splitmix(h ^ double_bits(c[1]));
    return splitmix(h ^ double_bits(c[2]));
}

/* A power of two at least twice n (and 16); 0 when that overflows. */
static size_t table_size(size_t n)
{
    size_t t = 16;

    while (t < n) {
        if (t > SIZE_MAX / 4 / sizeof(size_t))
            return 0;
        t *= 2;
    }
    return 2 * t;
}

static int same_site(const irisgl_model *m, const size_t *owner, size_t u,
                     size_t v)
{
    const float *a = m->vertices[u].pos, *b = m->vertices[v].pos;

    return m->polygons[owner[u]].area == m->polygons[owner[v]].area &&
           a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/* Numbers the sites (open addressing on the exact position) and lists
 * each site's vertices (a counting sort by site). */
static int sites_build(struct sites *st, const irisgl_model *m,
                       const size_t *owner)
{
    size_t nv = m->nvertices, t = table_size(nv), v, s, *slot, *fill;

    memset(st, 0, sizeof *st);
    if (!t)
        return -1;
    slot = malloc(t * sizeof *slot);
    st->of = malloc((nv ? nv : 1) * sizeof *st->of);
    st->rep = malloc((nv ? nv : 1) * sizeof *st->rep);
    st->first = calloc(nv + 2, sizeof *st->first);
    st->member = malloc((nv ? nv : 1) * sizeof *st->member);
    if (!slot || !st->of || !st->rep || !st->first || !st->member) {
        free(slot);
        return -1;
    }
    memset(slot, 0xff, t * sizeof *slot);
    for (v = 0; v < nv; v++) {
        const float *pos = m->vertices[v].pos;
        double c[3] = {pos[0], pos[1], pos[2]};
        size_t h = (size_t)hash3(m->polygons[owner[v]].area, c) & (t - 1);
        while (slot[h] != IRISGL_NONE && !same_site(m, owner, st->rep[slot[h]], v))
            h = (h + 1) & (t - 1);
        if (slot[h] == IRISGL_NONE) {
            slot[h] = st->n;
            st->rep[st->n++] = v;
        }
        st->of[v] = slot[h];
        st->first[slot[h] + 2]++;
    }
    free(slot);
    for (s = 2; s < st->n + 2; s++)
        st->first[s] += st->first[s - 1];
    fill = st->first + 1;       /* fill[s] runs from first[s] upwards */
    for (v = 0; v < nv; v++)
        st->member[fill[st->of[v]]++] = v;
    return 0;
}

static void sites_free(struct sites *st)
{
    free(st->of);
    free(st->rep);
    free(st->first);
    free(st->member);
}

/* Cell indices stay doubles: floor(x / cell) of a huge coordinate may
 * not fit any integer type, and hashing its bits needs no conversion. */
static void cell_of(const struct grid *g, const float pos[3], double c[3])
{
    size_t k;

    for (k = 0; k < 3; k++)
        c[k] = floor(pos[k] / g->cell);
}

static size_t bucket_of(const struct grid *g, size_t area, const double c[3])
{
    return (size_t)hash3(area, c) & g->mask;
}

static int grid_build(struct grid *g, const irisgl_model *m,
                      const size_t *owner, const struct sites *st, double tol)
{
    size_t n = table_size(st->n), s;
    double c[3];

    if (!n)
        return -1;
    g->mask = n - 1;
    g->cell = tol > 0 ? 2 * tol : 1.0;
    g->head = malloc(n * sizeof *g->head);
    g->next = malloc((st->n ? st->n : 1) * sizeof *g->next);
    if (!g->head || !g->next)
        return -1;
    memset(g->head, 0xff, n * sizeof *g->head);     /* IRISGL_NONE */
    for (s = 0; s < st->n; s++) {
        size_t v = st->rep[s], b;
        cell_of(g, m->vertices[v].pos, c);
        b = bucket_of(g, m->polygons[owner[v]].area, c);
        g->next[s] = g->head[b];
        g->head[b] = s;
    }
    return 0;
}

static void grid_free(struct grid *g)
{
    free(g->head);
    free(g->next);
}

/* --- vertex normals ------------------------------------------------------- */

struct smoothing {
    const irisgl_model *m;
    const struct facet *f;
    const size_t *owner;    /* vertex -> polygon */
    size_t *stamp;          /* polygon -> last site query that listed it */
    size_t query;
    size_t *near_polys;     /* the polygons sharing the current site */
    size_t nnear;
    struct sites st;
    struct grid g;
    double tol;
    double min_cos;         /* a neighbour counts if n.n' >= min_cos */
};

static int near(const float a[3], const float b[3], double tol)
{
    double dx = (double)a[0] - b[0], dy = (double)a[1] - b[1],
           dz = (double)a[2] - b[2];

    return dx * dx + dy * dy + dz * dz <= tol * tol;
}

/* Lists (once each) the polygons of the site's Area with a vertex within
 * the tolerance of its position, from the sites in one grid bucket. */
static void list_bucket(struct smoothing *s, size_t b, size_t area,
                        const float pos[3])
{
    size_t u, i;

    for (u = s->g.head[b]; u != IRISGL_NONE; u = s->g.next[u]) {
        size_t rep = s->st.rep[u];
        if (s->m->polygons[s->owner[rep]].area != area ||
            !near(s->m->vertices[rep].pos, pos, s->tol))
            continue;
        for (i = s->st.first[u]; i < s->st.first[u + 1]; i++) {
            size_t q = s->owner[s->st.member[i]];
            if (s->stamp[q] == s->query)
                continue;
            s->stamp[q] = s->query;
            s->near_polys[s->nnear++] = q;
        }
    }
}

static void list_neighbours(struct smoothing *s, size_t site)
{
    size_t rep = s->st.rep[site];
    size_t area = s->m->polygons[s->owner[rep]].area;
    const float *pos = s->m->vertices[rep].pos;
    double c[3], nc[3];
    int dx, dy, dz;

    s->query++;
    s->nnear = 0;
    cell_of(&s->g, pos, c);
    for (dx = -1; dx <= 1; dx++)
        for (dy = -1; dy <= 1; dy++)
            for (dz = -1; dz <= 1; dz++) {
                nc[0] = c[0] + dx;
                nc[1] = c[1] + dy;
                nc[2] = c[2] + dz;
                list_bucket(s, bucket_of(&s->g, area, nc), area, pos);
            }
}

/* The unit sum of the listed normals within the crease angle of polygon
 * self's (all of them with no crease). */
static void smooth_sum(const struct smoothing *s, size_t self, double sum[3])
{
    const double *ns = s->f[self].n;
    size_t i, k;

    sum[0] = sum[1] = sum[2] = 0;
    for (i = 0; i < s->nnear; i++) {
        const double *nq = s->f[s->near_polys[i]].n;
        if (igl_dot3(ns, nq) < s->min_cos)
            continue;
        for (k = 0; k < 3; k++)
            sum[k] += nq[k];
    }
    /* Opposed faces can cancel; the polygon's own normal is then the
     * only sensible answer. */
    if (igl_normalize3(sum) < 1e-6)
        memcpy(sum, ns, 3 * sizeof *sum);
}

/* The vertex normals of one site's vnorm vertices.  A sum depends on the
 * site and on the owner's normal only (through the crease angle), so it
 * is reused while consecutive owners have the same normal: once per
 * site without a crease or on a flat fan. */
static void smooth_site(struct smoothing *s, irisgl_model *m, size_t site)
{
    const double *last = NULL;
    double sum[3];
    size_t i, k;

    list_neighbours(s, site);
    for (i = s->st.first[site]; i < s->st.first[site + 1]; i++) {
        size_t v = s->st.member[i], self = s->owner[v];
        const double *ns = s->f[self].n;
        if (m->polygons[self].kind != IRISGL_VNORM)
            continue;
        if (!last || (s->min_cos >= -1 && memcmp(last, ns, 3 * sizeof *ns)))
            smooth_sum(s, self, sum);
        last = ns;
        for (k = 0; k < 3; k++)
            m->vertices[v].normal[k] = (float)sum[k];
    }
}

static void store_normals(struct smoothing *s, irisgl_model *m)
{
    size_t i, j, k;

    for (i = 0; i < m->npolygons; i++) {
        irisgl_polygon *p = &m->polygons[i];
        for (k = 0; k < 3; k++)
            p->normal[k] = (float)s->f[i].n[k];
        if (p->kind != IRISGL_VNORM)
            for (j = 0; j < p->count; j++)
                memcpy(m->vertices[p->first + j].normal, p->normal,
                       sizeof p->normal);
    }
    for (i = 0; i < s->st.n; i++)
        smooth_site(s, m, i);
}

static int check_options(const irisgl_model *m, double tol, double crease,
                         struct igl_errbuf *e)
{
    if (!(tol >= 0) || !isfinite(tol)) {
        igl_error_at(e, m->name, 0, "the tolerance must be a finite "
                     "number >= 0");
        return -1;
    }
    if (!(crease >= 0 && crease <= 180)) {
        igl_error_at(e, m->name, 0, "the crease angle must be between 0 "
                     "and 180 degrees");
        return -1;
    }
    return 0;
}

static size_t *owners(const irisgl_model *m)
{
    size_t *owner = malloc((m->nvertices ? m->nvertices : 1) *
                           sizeof *owner);
    size_t i, j;

    if (!owner)
        return NULL;
    for (i = 0; i < m->npolygons; i++)
        for (j = 0; j < m->polygons[i].count; j++)
            owner[m->polygons[i].first + j] = i;
    return owner;
}

IRISGL_API int irisgl_model_compute_normals(irisgl_model *m,
                                            double tolerance,
                                            double crease_deg, char *err,
                                            size_t errlen)
{
    struct igl_errbuf e = {err, errlen};
    struct smoothing s;
    struct facet *f;
    size_t i;
    int rc = -1;

    if (err && errlen)
        err[0] = '\0';
    if (check_options(m, tolerance, crease_deg, &e) < 0)
        return -1;
    memset(&s, 0, sizeof s);
    f = calloc(m->npolygons ? m->npolygons : 1, sizeof *f);
    s.stamp = calloc(m->npolygons ? m->npolygons : 1, sizeof *s.stamp);
    s.owner = owners(m);
    s.near_polys = malloc((m->npolygons ? m->npolygons : 1) *
                          sizeof *s.near_polys);
    if (!f || !s.stamp || !s.owner || !s.near_polys ||
        sites_build(&s.st, m, s.owner) < 0 ||
        grid_build(&s.g, m, s.owner, &s.st, tolerance) < 0) {
        igl_error_at(&e, m->name, 0, "out of memory");
        goto done;
    }
    for (i = 0; i < m->npolygons; i++)
        if (surface_normal(m, &m->polygons[i], &f[i], tolerance, &e) < 0)
            goto done;
    s.m = m;
    s.f = f;
    s.tol = tolerance;
    /* 1e-9 of slack so that faces at exactly the crease angle count. */
    s.min_cos = crease_deg >= 180 ? -2.0
                                  : cos(crease_deg * (PI / 180)) - 1e-9;
    store_normals(&s, m);
    rc = 0;
done:
    grid_free(&s.g);
    sites_free(&s.st);
    free(s.near_polys);
    free((void *)s.owner);
    free(s.stamp);
    free(f);
    return rc;
}
