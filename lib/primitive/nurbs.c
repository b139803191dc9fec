/* SPDX-License-Identifier: MIT */
/*
 * nurbs.c - the IRIS-4D GL's NURBS calls: bgnsurface, nurbssurface,
 * bgntrim, pwlcurve, nurbscurve, endtrim, endsurface, bgncurve,
 * endcurve, setnurbsproperty and getnurbsproperty (4D GL manual pages;
 * GL2 had no NURBS).  This file keeps the definitions and checks them
 * (the handlers ops.def names; the entry points convert and pack them in
 * dispatch/api_shapes.c); nurbs_tess.c tessellates and draws at
 * endsurface / endcurve.
 */
#include "nurbs_int.h"

#include <stdlib.h>
#include <string.h>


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
    int dim = igl_nurbs_type_dim(type, 0);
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

void igl_nurbs_pwlcurve(struct igl_context *c, long count, long type,
                        const float *data, long ndata)
{
    struct igl_nurbs *n = state(c);
    int dim = igl_nurbs_type_dim(type, 1);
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
    int dim = igl_nurbs_type_dim(type, parametric);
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

/* getnurbsproperty's value of property; -1 when it is not one. */
int igl_nurbs_getproperty(struct igl_context *c, long property, float *value)
{
    struct igl_nurbs *n = state(c);
    if (!n || property < N_PIXEL_TOLERANCE || property > N_TMP6)
        return -1;
    *value = n->props[property];
    return 0;
}
