/* SPDX-License-Identifier: MIT */
/*
 * nurbs_tess.c - tessellating NURBS surfaces and curves into polygons
 * and lines for the primitive stage.
 *
 * Sampling: each knot span is cut into equal steps short enough that the
 * chord error stays under N_PIXEL_TOLERANCE, estimated from the control
 * points' second differences projected to the window (a cubic's error
 * over a step h is at most h^2 |C''| / 8); knots are always samples, so
 * order-2 (degree 1) splines are reproduced exactly.  At most
 * IGL_NURBS_MAX_STEPS steps are taken in one direction.
 *
 * Trimming: the kept region is where the trimming loops wind positively
 * around a point (counter-clockwise loops keep their inside, clockwise
 * ones cut holes); no loops keep the whole domain.  The domain is cut
 * into vertical slabs at every s sample and every loop vertex, so no
 * loop vertex lies inside a slab; within a slab the loop edges crossing
 * it are ordered by t, and each stretch between two edges where the
 * winding is positive is a trapezoid.  Trapezoids are cut at the t
 * samples and handed on as convex polygons.  Loops must not cross (as
 * the 4D GL requires); neighbouring pieces then share their vertices.
 */
#include "nurbs_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "matrix.h"
#include "primitive.h"

/* Samples per span of a trimming curve of order > 2 (parameter space
 * has no pixel scale), and the most samples one trimming curve gets. */
#define TRIM_SAMPLES_PER_SPAN 16
#define TRIM_MAX_SAMPLES 4096

/* ---- evaluation ------------------------------------------------------- */

void igl_nurbs_curve_point(const struct igl_bspline *b, const double *ctl,
                           int dim, double u, double out[4])
{
    double N[IGL_NURBS_MAX_ORDER];
    long span = igl_bspline_span(b, u);
    memset(out, 0, 4 * sizeof *out);
    if (dim < 4)
        out[3] = 0;
    igl_bspline_basis(b, span, u, N);
    for (int i = 0; i < b->order; i++) {
        const double *p = ctl + (span - b->order + 1 + i) * dim;
        for (int k = 0; k < dim; k++)
            out[k] += N[i] * p[k];
    }
    if (dim == 3 || dim == 2)
        out[3] = 1.0;
}

/* The homogeneous surface point at (s, t). */
static void surface_point(const struct igl_nurbs *n, double s, double t,
                          double out[4])
{
    double Ns[IGL_NURBS_MAX_ORDER], Nt[IGL_NURBS_MAX_ORDER];
    long ss = igl_bspline_span(&n->s, s), ts = igl_bspline_span(&n->t, t);
    igl_bspline_basis(&n->s, ss, s, Ns);
    igl_bspline_basis(&n->t, ts, t, Nt);
    memset(out, 0, 4 * sizeof *out);
    for (int i = 0; i < n->s.order; i++) {
        long row = ss - n->s.order + 1 + i;
        for (int j = 0; j < n->t.order; j++) {
            const double *p =
                n->ctl + (row * n->t.n + ts - n->t.order + 1 + j) * n->dim;
            double f = Ns[i] * Nt[j];
            for (int k = 0; k < n->dim; k++)
                out[k] += f * p[k];
        }
    }
    if (n->dim == 3)
        out[3] = 1.0;
}

static void euclidean(const double h[4], double out[3])
{
    double w = h[3] != 0 ? h[3] : 1.0;
    for (int k = 0; k < 3; k++)
        out[k] = h[k] / w;
}

/* The unit normal dS/ds x dS/dt by central differences (one-sided at the
 * domain's edges). */
static void surface_normal(const struct igl_nurbs *n, double s, double t,
                           double nrm[3])
{
    double s0, s1, t0, t1, hs, ht, a[4], b[4], pa[3], pb[3], ds[3], dt[3];
    double len;
    igl_bspline_domain(&n->s, &s0, &s1);
    igl_bspline_domain(&n->t, &t0, &t1);
    hs = (s1 - s0) * 1e-4;
    ht = (t1 - t0) * 1e-4;
    surface_point(n, fmax(s - hs, s0), t, a);
    surface_point(n, fmin(s + hs, s1), t, b);
    euclidean(a, pa);
    euclidean(b, pb);
    for (int k = 0; k < 3; k++)
        ds[k] = pb[k] - pa[k];
    surface_point(n, s, fmax(t - ht, t0), a);
    surface_point(n, s, fmin(t + ht, t1), b);
    euclidean(a, pa);
    euclidean(b, pb);
    for (int k = 0; k < 3; k++)
        dt[k] = pb[k] - pa[k];
    nrm[0] = ds[1] * dt[2] - ds[2] * dt[1];
    nrm[1] = ds[2] * dt[0] - ds[0] * dt[2];
    nrm[2] = ds[0] * dt[1] - ds[1] * dt[0];
    len = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    if (len > 0 && isfinite(len)) {
        for (int k = 0; k < 3; k++)
            nrm[k] /= len;
    } else {
        nrm[0] = nrm[1] = 0;
        nrm[2] = 1;
    }
}

/* ---- sampling ---------------------------------------------------------- */

/* A point in window pixels; 0 when it is behind the eye. */
static int project(struct igl_window *w, const double h[4], double out[2])
{
    float p[4] = { (float)h[0], (float)h[1], (float)h[2], (float)h[3] }, q[4];
    double win[3];
    igl_matrix_update(&w->st.m);
    igl_mat4_apply((const float (*)[4])w->st.m.object_to_clip, p, q);
    if (!(q[3] > 0) || !isfinite(q[0]) || !isfinite(q[1]))
        return 0;
    igl_prim_window_coords(&w->st, q, win);
    out[0] = win[0];
    out[1] = win[1];
    return 1;
}

double igl_nurbs_step(const struct igl_bspline *b, double second_diff,
                      double tolerance)
{
    double lo, hi, dmin = INFINITY;
    int p = b->order - 1;
    igl_bspline_domain(b, &lo, &hi);
    if (p <= 1)
        return hi - lo;         /* linear between knots: knots suffice */
    for (long i = b->order - 1; i < b->n; i++) {
        double d = b->knots[i + 1] - b->knots[i];
        if (d > 0 && d < dmin)
            dmin = d;
    }
    if (!isfinite(second_diff))
        return 0;               /* unknown: as fine as allowed */
    if (second_diff <= 0 || !isfinite(dmin))
        return hi - lo;
    return dmin * sqrt(8.0 * tolerance / (p * (p - 1) * second_diff));
}

/* Samples of b for spacing h, coarsened until IGL_NURBS_MAX_STEPS steps
 * (or one per span) suffice.  Returns a malloc'd array and its length. */
static double *samples(const struct igl_bspline *b, double h, long *count)
{
    double lo, hi;
    long spans = 0, cap;
    double *out;
    igl_bspline_domain(b, &lo, &hi);
    for (long i = b->order - 1; i < b->n; i++)
        spans += b->knots[i + 1] > b->knots[i];
    cap = (spans > IGL_NURBS_MAX_STEPS ? spans : IGL_NURBS_MAX_STEPS) + 1;
    out = malloc(sizeof *out * (size_t)cap);
    if (!out)
        return NULL;
    /* Finer than a quarter of the cap over the domain is never kept. */
    if (!(h > (hi - lo) / (4.0 * IGL_NURBS_MAX_STEPS)))
        h = (hi - lo) / (4.0 * IGL_NURBS_MAX_STEPS);
    for (;;) {
        long need = 1;
        for (long i = b->order - 1; i < b->n && need <= cap; i++) {
            double d = b->knots[i + 1] - b->knots[i];
            if (d > 0)
                need += (long)fmin(fmax(1.0, ceil(d / h)), (double)cap + 1);
        }
        if (need <= cap || h >= hi - lo)
            break;
        h *= 1.25;
    }
    *count = igl_bspline_samples(b, h, out, cap);
    return out;
}

/* Largest projected second difference of the control points along one
 * parameter (pixels); INFINITY when a point is behind the eye. */
static double second_difference(struct igl_window *w, const double *ctl,
                                long rows, long cols, long row_stride,
                                long col_stride, int dim)
{
    double worst = 0;
    for (long r = 0; r < rows; r++) {
        double prev[2][2];
        for (long i = 0; i < cols; i++) {
            const double *p = ctl + (r * row_stride + i * col_stride) * dim;
            double h[4] = { p[0], p[1], p[2], dim == 4 ? p[3] : 1.0 }, q[2];
            if (!project(w, h, q))
                return INFINITY;
            if (i >= 2)
                worst = fmax(worst, hypot(q[0] - 2 * prev[1][0] + prev[0][0],
                                          q[1] - 2 * prev[1][1] + prev[0][1]));
            memcpy(prev[0], prev[1], sizeof prev[0]);
            memcpy(prev[1], q, sizeof q);
        }
    }
    return worst;
}

/* ---- trimming loops ----------------------------------------------------- */

int igl_nurbs_loop_add(struct igl_trim_loop *loop, double s, double t)
{
    double *st = igl_grow(loop->st, &loop->cap, 2 * (size_t)(loop->n + 1),
                          sizeof *st);
    if (!st)
        return -1;
    loop->st = st;
    loop->st[2 * loop->n] = s;
    loop->st[2 * loop->n + 1] = t;
    loop->n++;
    return 0;
}

int igl_nurbs_trim_add(struct igl_context *c, struct igl_nurbs *n,
                       const char *call, double s, double t)
{
    struct igl_trim_loop *loop = &n->building;
    /* Pieces join end to end: a piece may repeat the last point. */
    if (loop->n > 0 && loop->st[2 * loop->n - 2] == s &&
        loop->st[2 * loop->n - 1] == t)
        return 0;
    if (n->trim_points >= IGL_NURBS_MAX_TRIM_POINTS) {
        igl_warn(c, call, "more than %d trimming points in one surface; "
                 "the rest are dropped", IGL_NURBS_MAX_TRIM_POINTS);
        return -1;
    }
    if (igl_nurbs_loop_add(loop, s, t) < 0) {
        igl_warn(c, call, "out of memory (rest of the trim ignored)");
        return -1;
    }
    n->trim_points++;
    return 0;
}

/* ---- emitting ------------------------------------------------------------ */

static void emit_vertex(struct igl_context *c, const struct igl_nurbs *n,
                        double s, double t)
{
    double h[4], nrm[3];
    surface_point(n, s, t, h);
    surface_normal(n, s, t, nrm);
    igl_prim_normal(c, (float)nrm[0], (float)nrm[1], (float)nrm[2]);
    igl_prim_vertex(c, (float)h[0], (float)h[1], (float)h[2], (float)h[3]);
}

static void emit_piece(struct igl_context *c, const struct igl_nurbs *n,
                       const double (*v)[2], int m)
{
    int outline = n->props[N_DISPLAY] == (float)N_OUTLINE_POLY;
    long prim = outline ? IGL_PRIM_CLOSEDLINE : IGL_PRIM_POLYGON;
    if (m < 3)
        return;
    igl_prim_begin(c, prim);
    for (int i = 0; i < m; i++)
        emit_vertex(c, n, v[i][0], v[i][1]);
    igl_prim_end(c, prim);
}

/* Clips convex polygon v (m vertices) to t >= lo (keep_above) or t <= lo;
 * returns the new count. */
static int clip_t(double (*v)[2], int m, double lo, int keep_above)
{
    double out[12][2];
    int k = 0;
    for (int i = 0; i < m; i++) {
        const double *a = v[i], *b = v[(i + 1) % m];
        double da = keep_above ? a[1] - lo : lo - a[1];
        double db = keep_above ? b[1] - lo : lo - b[1];
        if (da >= 0 && k < 12) {
            out[k][0] = a[0];
            out[k][1] = a[1];
            k++;
        }
        if (((da < 0) != (db < 0)) && k < 12) {
            double f = da / (da - db);
            out[k][0] = a[0] + f * (b[0] - a[0]);
            out[k][1] = lo;
            k++;
        }
    }
    memcpy(v, out, sizeof out[0] * (size_t)k);
    return k;
}

/* Cuts the trapezoid between lower edge (ta0..tb0) and upper edge
 * (ta1..tb1) over s in [sa, sb] at the t samples. */
static void emit_trapezoid(struct igl_context *c, const struct igl_nurbs *n,
                           const double *tt, long mt, double sa, double sb,
                           double ta0, double tb0, double ta1, double tb1)
{
    double lo = fmin(ta0, tb0), hi = fmax(ta1, tb1);
    for (long j = 0; j + 1 < mt; j++) {
        double v[12][2] = { { sa, ta0 }, { sb, tb0 }, { sb, tb1 },
                            { sa, ta1 } };
        int m = 4;
        if (tt[j + 1] <= lo || tt[j] >= hi)
            continue;
        m = clip_t(v, m, tt[j], 1);
        m = clip_t(v, m, tt[j + 1], 0);
        emit_piece(c, n, (const double (*)[2])v, m);
    }
}

struct crossing {
    double ta, tb, tm;
    int dir;
};

static int by_t(const void *a, const void *b)
{
    const struct crossing *x = a, *y = b;
    return (x->tm > y->tm) - (x->tm < y->tm);
}

static int by_value(const void *a, const void *b)
{
    const double *x = a, *y = b;
    return (*x > *y) - (*x < *y);
}

/* A loop edge that is not vertical, from p to q. */
struct trim_edge {
    double smin, smax;
    const double *p, *q;
};

static int by_smin(const void *a, const void *b)
{
    const struct trim_edge *x = a, *y = b;
    return (x->smin > y->smin) - (x->smin < y->smin);
}

/* The loops' edges, sorted by their smallest s; returns how many. */
static long loop_edges(const struct igl_trim_loop *loops, long nloops,
                       struct trim_edge *e)
{
    long k = 0;
    for (long l = 0; l < nloops; l++) {
        const struct igl_trim_loop *L = &loops[l];
        for (long i = 0; i < L->n; i++) {
            const double *p = L->st + 2 * i, *q = L->st + 2 * ((i + 1) % L->n);
            if (p[0] == q[0])
                continue;       /* vertical edges cross no slab */
            e[k].smin = fmin(p[0], q[0]);
            e[k].smax = fmax(p[0], q[0]);
            e[k].p = p;
            e[k].q = q;
            k++;
        }
    }
    qsort(e, (size_t)k, sizeof *e, by_smin);
    return k;
}

/* Sweeps the slabs left to right: active holds the edges that may cross
 * the current slab (sa, sb); their crossings go into cr, sorted by t. */
struct sweep {
    const struct trim_edge *e;
    long ne, next;
    long *active, nactive;
};

static long slab_crossings(struct sweep *sw, double sa, double sb,
                           struct crossing *cr)
{
    double sm = 0.5 * (sa + sb);
    long k = 0, kept = 0;
    while (sw->next < sw->ne && sw->e[sw->next].smin < sm)
        sw->active[sw->nactive++] = sw->next++;
    for (long a = 0; a < sw->nactive; a++) {
        const struct trim_edge *E = &sw->e[sw->active[a]];
        const double *p = E->p, *q = E->q;
        double f;
        if (E->smax <= sm)
            continue;           /* behind the sweep for good */
        sw->active[kept++] = sw->active[a];
        f = (q[1] - p[1]) / (q[0] - p[0]);
        cr[k].ta = p[1] + (sa - p[0]) * f;
        cr[k].tb = p[1] + (sb - p[0]) * f;
        cr[k].tm = p[1] + (sm - p[0]) * f;
        cr[k].dir = q[0] > p[0] ? 1 : -1;
        k++;
    }
    sw->nactive = kept;
    qsort(cr, (size_t)k, sizeof *cr, by_t);
    return k;
}

static void tessellate(struct igl_context *c, const struct igl_nurbs *n,
                       const struct igl_trim_loop *loops, long nloops,
                       const double *ss, long ms, const double *tt, long mt)
{
    long nedges = 0, nbreaks = ms;
    double *breaks;
    struct crossing *cr;
    struct trim_edge *edges;
    struct sweep sw;
    for (long l = 0; l < nloops; l++)
        nedges += loops[l].n;
    breaks = malloc(sizeof *breaks * (size_t)(ms + nedges));
    cr = malloc(sizeof *cr * (size_t)(nedges > 0 ? nedges : 1));
    edges = malloc(sizeof *edges * (size_t)(nedges > 0 ? nedges : 1));
    sw.active = malloc(sizeof *sw.active * (size_t)(nedges > 0 ? nedges : 1));
    if (!breaks || !cr || !edges || !sw.active) {
        igl_warn(c, "endsurface", "out of memory (surface not drawn)");
        free(breaks);
        free(cr);
        free(edges);
        free(sw.active);
        return;
    }
    sw.e = edges;
    sw.ne = loop_edges(loops, nloops, edges);
    sw.next = 0;
    sw.nactive = 0;
    memcpy(breaks, ss, sizeof *ss * (size_t)ms);
    for (long l = 0; l < nloops; l++)
        for (long i = 0; i < loops[l].n; i++) {
            double s = loops[l].st[2 * i];
            if (s > ss[0] && s < ss[ms - 1])
                breaks[nbreaks++] = s;
        }
    qsort(breaks, (size_t)nbreaks, sizeof *breaks, by_value);
    for (long b = 0; b + 1 < nbreaks; b++) {
        double sa = breaks[b], sb = breaks[b + 1];
        long k;
        int winding = 0;
        if (!(sb > sa))
            continue;
        k = slab_crossings(&sw, sa, sb, cr);
        for (long i = 0; i + 1 < k; i++) {
            winding += cr[i].dir;
            if (winding > 0)
                emit_trapezoid(c, n, tt, mt, sa, sb, cr[i].ta, cr[i].tb,
                               cr[i + 1].ta, cr[i + 1].tb);
        }
    }
    free(breaks);
    free(cr);
    free(edges);
    free(sw.active);
}

/* N_OUTLINE_PATCH: the loops (or the domain's edge) drawn on the
 * surface. */
static void outline_loops(struct igl_context *c, const struct igl_nurbs *n,
                          const struct igl_trim_loop *loops, long nloops)
{
    for (long l = 0; l < nloops; l++) {
        igl_prim_begin(c, IGL_PRIM_CLOSEDLINE);
        for (long i = 0; i < loops[l].n; i++)
            emit_vertex(c, n, loops[l].st[2 * i], loops[l].st[2 * i + 1]);
        igl_prim_end(c, IGL_PRIM_CLOSEDLINE);
    }
}

void igl_nurbs_draw_surface(struct igl_context *c, struct igl_window *w,
                            struct igl_nurbs *n)
{
    double tol = n->props[N_PIXEL_TOLERANCE], s0, s1, t0, t1;
    double dss, dtt, *ss, *tt;
    long ms = 0, mt = 0;
    struct igl_trim_loop domain = { NULL, 0, 0 };
    const struct igl_trim_loop *loops = n->loops;
    long nloops = n->nloops;
    if (w->st.as.prim != IGL_PRIM_NONE) {
        igl_warn(c, "endsurface", "called inside %s (ignored)",
                 w->st.as.begun_by);
        return;
    }
    igl_bspline_domain(&n->s, &s0, &s1);
    igl_bspline_domain(&n->t, &t0, &t1);
    /* Second differences along s run down the columns of the s-major
     * control net, along t along its rows. */
    dss = second_difference(w, n->ctl, n->t.n, n->s.n, 1, n->t.n, n->dim);
    dtt = second_difference(w, n->ctl, n->s.n, n->t.n, n->t.n, 1, n->dim);
    ss = samples(&n->s, igl_nurbs_step(&n->s, dss, tol), &ms);
    tt = samples(&n->t, igl_nurbs_step(&n->t, dtt, tol), &mt);
    if (nloops == 0) {
        if (igl_nurbs_loop_add(&domain, s0, t0) == 0 &&
            igl_nurbs_loop_add(&domain, s1, t0) == 0 &&
            igl_nurbs_loop_add(&domain, s1, t1) == 0 &&
            igl_nurbs_loop_add(&domain, s0, t1) == 0) {
            loops = &domain;
            nloops = 1;
        }
    }
    if (ss && tt && ms >= 2 && mt >= 2) {
        if (n->props[N_DISPLAY] == (float)N_OUTLINE_PATCH)
            outline_loops(c, n, loops, nloops);
        else
            tessellate(c, n, loops, nloops, ss, ms, tt, mt);
    } else {
        igl_warn(c, "endsurface", "out of memory (surface not drawn)");
    }
    free(domain.st);
    free(ss);
    free(tt);
}

/* ---- curves ----------------------------------------------------------- */

void igl_nurbs_draw_curve(struct igl_context *c, struct igl_window *w,
                          struct igl_nurbs *n)
{
    const struct igl_bspline *b = &n->curve;
    double d = second_difference(w, n->cctl, 1, b->n, 0, 1, n->cdim);
    long m = 0;
    double *u = samples(b, igl_nurbs_step(b, d, n->props[N_PIXEL_TOLERANCE]),
                        &m);
    if (!u) {
        igl_warn(c, "endcurve", "out of memory (curve not drawn)");
        return;
    }
    if (w->st.as.prim != IGL_PRIM_NONE) {
        igl_warn(c, "endcurve", "called inside %s (ignored)",
                 w->st.as.begun_by);
        free(u);
        return;
    }
    igl_prim_begin(c, IGL_PRIM_LINE);
    for (long i = 0; i < m; i++) {
        double h[4];
        igl_nurbs_curve_point(b, n->cctl, n->cdim, u[i], h);
        igl_prim_vertex(c, (float)h[0], (float)h[1], (float)h[2],
                        (float)h[3]);
    }
    igl_prim_end(c, IGL_PRIM_LINE);
    free(u);
}

int igl_nurbs_trim_curve(struct igl_context *c, struct igl_nurbs *n,
                         const struct igl_bspline *b, const double *ctl,
                         int dim, struct igl_trim_loop *loop)
{
    long spans = 0, per_span;
    (void)loop;                 /* always the loop being built */
    for (long i = b->order - 1; i < b->n; i++)
        spans += b->knots[i + 1] > b->knots[i];
    per_span = b->order > 2 ? TRIM_SAMPLES_PER_SPAN : 1;
    if (spans * per_span > TRIM_MAX_SAMPLES)
        per_span = 1;
    for (long i = b->order - 1; i < b->n; i++) {
        double a = b->knots[i], z = b->knots[i + 1];
        if (!(z > a))
            continue;
        for (long j = 0; j <= per_span; j++) {
            double h[4], u = j == per_span ? z : a + (z - a) * j / per_span;
            igl_nurbs_curve_point(b, ctl, dim, u, h);
            if (dim == 3) {     /* N_P2DR: s, t, w */
                if (h[2] == 0)
                    continue;
                h[0] /= h[2];
                h[1] /= h[2];
            }
            if (igl_nurbs_trim_add(c, n, "nurbscurve", h[0], h[1]) < 0)
                return -1;
        }
    }
    return 0;
}
