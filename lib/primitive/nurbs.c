/* SPDX-License-Identifier: MIT */
/*
 * nurbs.c - the IRIS-4D GL's NURBS calls: bgnsurface, nurbssurface,
 * bgntrim, pwlcurve, nurbscurve, endtrim, endsurface, bgncurve,
 * endcurve, setnurbsproperty and getnurbsproperty (4D GL manual pages;
 * GL2 had no NURBS).  This file keeps the definitions and checks them;
 * nurbs_tess.c tessellates and draws at endsurface / endcurve.
 */
#include "nurbs_int.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ops.h"

/* N_PIXEL_TOLERANCE's default, as in SGI's (and GLU's) NURBS code. */
#define DEFAULT_TOLERANCE 50.0f

static struct igl_nurbs *state(struct igl_context *c)
{
    if (!c->nurbs) {
        c->nurbs = calloc(1, sizeof *c->nurbs);
        if (c->nurbs) {
            c->nurbs->props[N_PIXEL_TOLERANCE] = DEFAULT_TOLERANCE;
            c->nurbs->props[N_DISPLAY] = (float)N_FILL;
            c->nurbs->props[N_ERRORCHECKING] = 1.0f;
        } else {
            igl_warn(c, "bgnsurface", "out of memory (NURBS ignored)");
        }
    }
    return c->nurbs;
}

static void free_loops(struct igl_nurbs *n)
{
    for (long i = 0; i < n->nloops; i++)
        free(n->loops[i].st);
    n->nloops = 0;
    n->building.n = 0;
}

static void forget_surface(struct igl_nurbs *n)
{
    free(n->sknots);
    free(n->tknots);
    free(n->ctl);
    n->sknots = n->tknots = n->ctl = NULL;
    n->have_surface = 0;
    free_loops(n);
    n->trim_points = 0;
}

static void forget_curve(struct igl_nurbs *n)
{
    free(n->cknots);
    free(n->cctl);
    n->cknots = n->cctl = NULL;
    n->have_curve = 0;
}

/* Control point dimension of a type: 3 or 4 for N_V3D / N_V3DR, 2 or 3
 * for N_P2D / N_P2DR; 0 for the types the 70G's NURBS did not take. */
static int type_dim(long type, int parametric)
{
    if (parametric)
        return type == N_P2D ? 2 : type == N_P2DR ? 3 : 0;
    return type == N_V3D ? 3 : type == N_V3DR ? 4 : 0;
}

/* Copies count floats to a fresh double array. */
static double *doubles(const float *f, long count)
{
    double *d = malloc(sizeof *d * (size_t)(count > 0 ? count : 1));
    if (d)
        for (long i = 0; i < count; i++)
            d[i] = f[i];
    return d;
}

/* ---- surfaces ----------------------------------------------------------- */

void igl_nurbs_bgnsurface(struct igl_context *c)
{
    struct igl_nurbs *n = state(c);
    if (!n)
        return;
    if (n->in_surface || n->in_curve) {
        igl_warn(c, "bgnsurface", "a surface or curve is already open; it "
                 "is discarded");
        forget_surface(n);
        forget_curve(n);
    }
    n->in_surface = 1;
    n->in_curve = 0;
    n->in_trim = 0;
}

void igl_nurbs_surface(struct igl_context *c, long sknots, long tknots,
                       long sorder, long torder, long type, const float *data,
                       long ndata)
{
    struct igl_nurbs *n = state(c);
    int dim = type_dim(type, 0);
    long ns = sknots - sorder, nt = tknots - torder;
    if (!n)
        return;
    if (!n->in_surface) {
        igl_warn(c, "nurbssurface", "outside bgnsurface/endsurface "
                 "(ignored)");
        return;
    }
    if (dim == 0) {
        igl_warn(c, "nurbssurface", "only N_V3D and N_V3DR surfaces are "
                 "drawn (ignored)");
        return;
    }
    if (!data || ns < 1 || nt < 1 ||
        ndata != sknots + tknots + ns * nt * dim)
        return;                 /* the entry point has warned */
    forget_surface(n);
    n->sknots = doubles(data, sknots);
    n->tknots = doubles(data + sknots, tknots);
    n->ctl = doubles(data + sknots + tknots, ns * nt * dim);
    if (!n->sknots || !n->tknots || !n->ctl) {
        forget_surface(n);
        igl_warn(c, "nurbssurface", "out of memory (ignored)");
        return;
    }
    /* Knots arrive as floats: check them again at that precision. */
    if (igl_bspline_check(sknots, n->sknots, (int)sorder,
                          IGL_NURBS_MAX_ORDER) ||
        igl_bspline_check(tknots, n->tknots, (int)torder,
                          IGL_NURBS_MAX_ORDER)) {
        forget_surface(n);
        igl_warn(c, "nurbssurface", "knots too close for single precision "
                 "(ignored)");
        return;
    }
    n->s = (struct igl_bspline){ n->sknots, ns, (int)sorder };
    n->t = (struct igl_bspline){ n->tknots, nt, (int)torder };
    n->dim = dim;
    n->have_surface = 1;
}

void igl_nurbs_endsurface(struct igl_context *c)
{
    struct igl_nurbs *n = state(c);
    struct igl_window *w = igl_window_for(c, "endsurface");
    if (!n)
        return;
    if (!n->in_surface) {
        igl_warn(c, "endsurface", "no bgnsurface (ignored)");
        return;
    }
    if (n->in_trim) {
        igl_warn(c, "endsurface", "bgntrim was not ended; ended it first");
        igl_nurbs_endtrim(c);
    }
    if (w && n->have_surface)
        igl_nurbs_draw_surface(c, w, n);
    forget_surface(n);
    n->in_surface = 0;
}

/* ---- trimming ----------------------------------------------------------- */

void igl_nurbs_bgntrim(struct igl_context *c)
{
    struct igl_nurbs *n = state(c);
    if (!n)
        return;
    if (!n->in_surface || n->in_trim) {
        igl_warn(c, "bgntrim", "needs an open surface and no open trim "
                 "(ignored)");
        return;
    }
    n->in_trim = 1;
    n->building.n = 0;
}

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

void igl_nurbs_endtrim(struct igl_context *c)
{
    struct igl_nurbs *n = state(c);
    struct igl_trim_loop *b;
    if (!n)
        return;
    if (!n->in_trim) {
        igl_warn(c, "endtrim", "no bgntrim (ignored)");
        return;
    }
    n->in_trim = 0;
    b = &n->building;
    if (b->n < 3) {
        igl_warn(c, "endtrim", "a trimming loop needs at least 3 points "
                 "(ignored)");
        b->n = 0;
        return;
    }
    /* The pieces of a loop must join up and close; a gap is closed with
     * a straight edge after a warning. */
    if (b->st[0] != b->st[2 * b->n - 2] || b->st[1] != b->st[2 * b->n - 1])
        igl_warn(c, "endtrim", "the trimming loop is not closed; closed "
                 "with a straight edge");
    else
        b->n--;                 /* the closing point repeats the first */
    void *loops = igl_grow(n->loops, &n->loops_cap, (size_t)n->nloops + 1,
                           sizeof *n->loops);
    if (!loops) {
        igl_warn(c, "endtrim", "out of memory (loop ignored)");
        b->n = 0;
        return;
    }
    n->loops = loops;
    n->loops[n->nloops++] = *b;
    memset(b, 0, sizeof *b);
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

void igl_nurbs_pwlcurve(struct igl_context *c, long count, long type,
                        const float *data, long ndata)
{
    struct igl_nurbs *n = state(c);
    int dim = type_dim(type, 1);
    if (!n)
        return;
    if (!n->in_trim) {
        igl_warn(c, "pwlcurve", "outside bgntrim/endtrim (ignored)");
        return;
    }
    if (dim == 0 || !data || count < 2 || ndata != count * dim) {
        igl_warn(c, "pwlcurve", "needs 2 or more N_P2D or N_P2DR points "
                 "(ignored)");
        return;
    }
    for (long i = 0; i < count; i++) {
        const float *p = data + i * dim;
        double w = dim == 3 ? p[2] : 1.0;
        if (w == 0) {
            igl_warn(c, "pwlcurve", "a point at infinity (ignored)");
            continue;
        }
        if (igl_nurbs_trim_add(c, n, "pwlcurve", p[0] / w, p[1] / w) < 0)
            return;
    }
}

void igl_nurbs_curve(struct igl_context *c, long knots, long order,
                     long type, const float *data, long ndata)
{
    struct igl_nurbs *n = state(c);
    int parametric = n && n->in_trim;
    int dim = type_dim(type, parametric);
    long np = knots - order;
    struct igl_bspline b;
    double *k, *ctl;
    if (!n)
        return;
    if (!n->in_trim && !n->in_curve) {
        igl_warn(c, "nurbscurve", "outside bgntrim/endtrim and "
                 "bgncurve/endcurve (ignored)");
        return;
    }
    if (dim == 0) {
        igl_warn(c, "nurbscurve", "type must be N_P2D or N_P2DR in a trim, "
                 "N_V3D or N_V3DR in a curve (ignored)");
        return;
    }
    if (!data || np < 1 || ndata != knots + np * dim)
        return;                 /* the entry point has warned */
    k = doubles(data, knots);
    ctl = doubles(data + knots, np * dim);
    if (!k || !ctl) {
        free(k);
        free(ctl);
        igl_warn(c, "nurbscurve", "out of memory (ignored)");
        return;
    }
    if (igl_bspline_check(knots, k, (int)order, IGL_NURBS_MAX_ORDER)) {
        free(k);
        free(ctl);
        igl_warn(c, "nurbscurve", "knots too close for single precision "
                 "(ignored)");
        return;
    }
    b = (struct igl_bspline){ k, np, (int)order };
    if (parametric) {
        igl_nurbs_trim_curve(c, n, &b, ctl, dim, &n->building);
        free(k);
        free(ctl);
        return;
    }
    forget_curve(n);
    n->cknots = k;
    n->cctl = ctl;
    n->curve = b;
    n->cdim = dim;
    n->have_curve = 1;
}

/* ---- curves ------------------------------------------------------------- */

void igl_nurbs_bgncurve(struct igl_context *c)
{
    struct igl_nurbs *n = state(c);
    if (!n)
        return;
    if (n->in_surface || n->in_curve) {
        igl_warn(c, "bgncurve", "a surface or curve is already open "
                 "(ignored)");
        return;
    }
    n->in_curve = 1;
}

void igl_nurbs_endcurve(struct igl_context *c)
{
    struct igl_nurbs *n = state(c);
    struct igl_window *w = igl_window_for(c, "endcurve");
    if (!n)
        return;
    if (!n->in_curve) {
        igl_warn(c, "endcurve", "no bgncurve (ignored)");
        return;
    }
    if (w && n->have_curve)
        igl_nurbs_draw_curve(c, w, n);
    forget_curve(n);
    n->in_curve = 0;
}

/* ---- properties ---------------------------------------------------------- */

void igl_nurbs_setproperty(struct igl_context *c, float value, long property)
{
    struct igl_nurbs *n = state(c);
    if (!n)
        return;
    if (property < N_PIXEL_TOLERANCE || property > N_TMP6) {
        igl_warn(c, "setnurbsproperty", "unknown property %ld (ignored)",
                 property);
        return;
    }
    if (property == N_PIXEL_TOLERANCE && !(value > 0)) {
        igl_warn(c, "setnurbsproperty", "N_PIXEL_TOLERANCE must be "
                 "positive (ignored)");
        return;
    }
    n->props[property] = value;
}

void getnurbsproperty(long property, float *value)
{
    struct igl_context *c = igl_context();
    struct igl_nurbs *n = state(c);
    if (!value)
        return;
    if (!n || property < N_PIXEL_TOLERANCE || property > N_TMP6) {
        igl_warn(c, "getnurbsproperty", "unknown property %ld (ignored)",
                 property);
        return;
    }
    *value = n->props[property];
}

/* ---- entry points (recorded) ------------------------------------------- */

#define submit igl_submit_ints

void bgnsurface(void) { submit(IGL_OP_BGNSURFACE, 0, NULL, NULL, 0); }
void endsurface(void) { submit(IGL_OP_ENDSURFACE, 0, NULL, NULL, 0); }
void bgntrim(void) { submit(IGL_OP_BGNTRIM, 0, NULL, NULL, 0); }
void endtrim(void) { submit(IGL_OP_ENDTRIM, 0, NULL, NULL, 0); }
void bgncurve(void) { submit(IGL_OP_BGNCURVE, 0, NULL, NULL, 0); }
void endcurve(void) { submit(IGL_OP_ENDCURVE, 0, NULL, NULL, 0); }

void setnurbsproperty(long property, float value)
{
    struct igl_op op = { .code = IGL_OP_SETNURBSPROPERTY, .nargs = 2 };
    op.a[0].f = value;
    op.a[1].i = property;
    igl_submit(igl_context(), &op);
}

/* Whether count points of dim doubles, offset bytes apart from ctl, can
 * be one array: the last one's byte offset is computed without overflow
 * (an offset of LONG_MAX / 2 would otherwise wrap i * offset and send the
 * reads anywhere), is no larger than any C object can be (PTRDIFF_MAX)
 * and does not run past the end of the address space.  count2/offset2: a second direction (the
 * surface's t), or 1 and 0. */
static int points_addressable(const double *ctl, long count, long offset,
                              long count2, long offset2, int dim)
{
    long last, last2, span;
    if (count < 1 || count2 < 1)
        return 1;
    if (__builtin_mul_overflow(count - 1, offset, &last) ||
        __builtin_mul_overflow(count2 - 1, offset2, &last2) ||
        __builtin_add_overflow(last, last2, &span) ||
        __builtin_add_overflow(span, (long)sizeof(double) * dim, &span))
        return 0;
    return span <= PTRDIFF_MAX &&
           (uintptr_t)span <= UINTPTR_MAX - (uintptr_t)ctl;
}

/* Whether the dim coordinates of every point in data[0..n) are finite: a
 * NaN or infinite control point makes every point of the spans it weighs
 * undefined, so the call is refused instead of drawing garbage. */
static int points_finite(const float *data, long n)
{
    for (long i = 0; i < n; i++)
        if (!isfinite(data[i]))
            return 0;
    return 1;
}

/* Reads the control point at byte offset off from ctl. */
static void read_point(const double *ctl, long off, int dim, float *out)
{
    const unsigned char *p = (const unsigned char *)ctl + off;
    for (int k = 0; k < dim; k++) {
        double v;
        memcpy(&v, p + sizeof v * (size_t)k, sizeof v);
        out[k] = (float)v;
    }
}

/* Checks a knot vector for call; 0 when it is usable. */
static int knots_ok(const char *call, long count, const double *knots,
                    long order)
{
    const char *why;
    if (!knots || count < 1 || count > 0x1000000L) {
        igl_warn(igl_context(), call, "no knots or too many (ignored)");
        return 0;
    }
    /* Checked as a long: (int) of 2^32 + 2 would pass as order 2, and
     * count - LONG_MIN overflows. */
    if (order < 2 || order > IGL_NURBS_MAX_ORDER) {
        igl_warn_text(igl_context(), call, "order out of range (ignored)");
        return 0;
    }
    why = igl_bspline_check(count, knots, (int)order, IGL_NURBS_MAX_ORDER);
    if (why) {
        /* One warning per kind of problem, not one for all of them. */
        char msg[160];
        snprintf(msg, sizeof msg, "%s (ignored)", why);
        igl_warn_text(igl_context(), call, msg);
        return 0;
    }
    return 1;
}

void nurbssurface(long scount, const double sknot[], long tcount,
                  const double tknot[], long soffset, long toffset,
                  const double ctlarray[], long sorder, long torder,
                  long type)
{
    struct igl_context *c = igl_context();
    int dim = type_dim(type, 0);
    long ns, nt, at;
    float *data;
    if (!knots_ok("nurbssurface", scount, sknot, sorder) ||
        !knots_ok("nurbssurface", tcount, tknot, torder))
        return;
    /* Both within 1..2^24 now, so neither difference overflows. */
    ns = scount - sorder;
    nt = tcount - torder;
    if (dim == 0) {
        igl_warn(c, "nurbssurface", "only N_V3D and N_V3DR surfaces are "
                 "drawn (ignored)");
        return;
    }
    if (!ctlarray || soffset <= 0 || toffset <= 0 ||
        ns > 0x1000000L / nt / dim ||
        !points_addressable(ctlarray, ns, soffset, nt, toffset, dim)) {
        igl_warn(c, "nurbssurface", "no control points, offsets not "
                 "positive or beyond the address space, or too many points "
                 "(ignored)");
        return;
    }
    data = malloc(sizeof *data * (size_t)(scount + tcount + ns * nt * dim));
    if (!data) {
        igl_warn(c, "nurbssurface", "out of memory (ignored)");
        return;
    }
    for (long i = 0; i < scount; i++)
        data[i] = (float)sknot[i];
    for (long i = 0; i < tcount; i++)
        data[scount + i] = (float)tknot[i];
    at = scount + tcount;
    /* nurbssurface: offsets are in bytes between successive points. */
    for (long i = 0; i < ns; i++)
        for (long j = 0; j < nt; j++, at += dim)
            read_point(ctlarray, i * soffset + j * toffset, dim, data + at);
    if (!points_finite(data + scount + tcount, ns * nt * dim)) {
        igl_warn(c, "nurbssurface", "a control point is not finite "
                 "(ignored)");
        free(data);
        return;
    }
    submit(IGL_OP_NURBSSURFACE, 5,
           (const long[]){ scount, tcount, sorder, torder, type }, data, at);
    free(data);
}

void nurbscurve(long knot_count, const double knots[], long offset,
                const double ctlarray[], long order, long type)
{
    struct igl_context *c = igl_context();
    int dim = type_dim(type, 1) ? type_dim(type, 1) : type_dim(type, 0);
    long np, at;
    float *data;
    if (!knots_ok("nurbscurve", knot_count, knots, order))
        return;
    np = knot_count - order;
    if (dim == 0 || !ctlarray || offset <= 0 ||
        !points_addressable(ctlarray, np, offset, 1, 0, dim)) {
        igl_warn(c, "nurbscurve", "bad type, no control points or offset "
                 "not positive or beyond the address space (ignored)");
        return;
    }
    data = malloc(sizeof *data * (size_t)(knot_count + np * dim));
    if (!data) {
        igl_warn(c, "nurbscurve", "out of memory (ignored)");
        return;
    }
    for (long i = 0; i < knot_count; i++)
        data[i] = (float)knots[i];
    at = knot_count;
    for (long i = 0; i < np; i++, at += dim)
        read_point(ctlarray, i * offset, dim, data + at);
    if (!points_finite(data + knot_count, np * dim)) {
        igl_warn(c, "nurbscurve", "a control point is not finite (ignored)");
        free(data);
        return;
    }
    submit(IGL_OP_NURBSCURVE, 3, (const long[]){ knot_count, order, type },
           data, at);
    free(data);
}

void pwlcurve(long n, const double data[], long offset, long type)
{
    struct igl_context *c = igl_context();
    int dim = type_dim(type, 1);
    float *pts;
    if (dim == 0 || !data || n < 2 || n > 0x1000000L || offset <= 0 ||
        !points_addressable(data, n, offset, 1, 0, dim)) {
        igl_warn(c, "pwlcurve", "needs 2 or more N_P2D or N_P2DR points "
                 "and a positive offset within the address space "
                 "(ignored)");
        return;
    }
    pts = malloc(sizeof *pts * (size_t)(n * dim));
    if (!pts) {
        igl_warn(c, "pwlcurve", "out of memory (ignored)");
        return;
    }
    for (long i = 0; i < n; i++)
        read_point(data, i * offset, dim, pts + i * dim);
    if (!points_finite(pts, n * dim)) {
        igl_warn(c, "pwlcurve", "a point is not finite (ignored)");
        free(pts);
        return;
    }
    submit(IGL_OP_PWLCURVE, 2, (const long[]){ n, type }, pts, n * dim);
    free(pts);
}
