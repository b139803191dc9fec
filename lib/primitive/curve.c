/* SPDX-License-Identifier: MIT */
/*
 * curve.c - cubic curves and patches (crv(3G), crvn(3G), defbasis(3G),
 * curveprecision(3G), curveit(3G), patch(3G) and their neighbours; GL2
 * manual and Programming Guide chapter 11).
 *
 * A curve segment is C(t) = [t^3 t^2 t 1] B G for t in 0..1, with B the
 * current basis matrix and G four control points (rows); a patch is
 * S(u, v) = U Bu G Bv^T V^T for each coordinate's geometry matrix G.
 * Rational forms carry w and are divided by the pipeline like any
 * homogeneous vertex.  Curves are drawn as line strips through the
 * primitive stage, so everything that applies to lines applies to them.
 */
#include "curve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "matrix.h"
#include "primitive.h"

/* Defaults when a program sets none (the manual gives none). */
#define DEFAULT_PRECISION 10

static const struct igl_basis *find_basis(const struct igl_context *c,
                                          long id)
{
    const struct igl_curve_bases *t = c->bases;
    for (long i = 0; t && i < t->n; i++)
        if (t->list[i].id == id)
            return &t->list[i];
    return NULL;
}

static long precision_of(long p)
{
    return p > 0 ? p : DEFAULT_PRECISION;
}

/* A precision argument checked and clamped; 0 when it is refused. */
static long checked_precision(struct igl_context *c, const char *call, long n)
{
    if (n <= 0) {
        igl_warn(c, call, "%ld is not a positive number of segments "
                 "(ignored)", n);
        return 0;
    }
    if (n > IGL_CURVE_MAX_PRECISION) {
        igl_warn(c, call, "%ld segments clamped to %d", n,
                 IGL_CURVE_MAX_PRECISION);
        return IGL_CURVE_MAX_PRECISION;
    }
    return n;
}

/* [t^3 t^2 t 1] B */
static void weights(const float b[4][4], double t, double w[4])
{
    const double T[4] = { t * t * t, t * t, t, 1.0 };
    for (int j = 0; j < 4; j++)
        w[j] = T[0] * b[0][j] + T[1] * b[1][j] + T[2] * b[2][j] +
               T[3] * b[3][j];
}

/* ---- bases and settings -------------------------------------------------- */

void igl_curve_defbasis(struct igl_context *c, long id, const float *m16,
                        long n)
{
    struct igl_basis *b;
    if (!m16 || n < 16)
        return;
    /* Any finite matrix is a basis: defbasis(3G) "saves" it.  Singular
     * ones are legitimate (a quadratic spline has no t^3 row, end-segment
     * splines repeat a column); only a matrix with NaN or inf, which
     * would put non-finite vertices in the pipeline, is refused. */
    for (int i = 0; i < 16; i++)
        if (!isfinite(m16[i])) {
            igl_warn(c, "defbasis", "basis %ld is not finite (ignored)", id);
            return;
        }
    b = (struct igl_basis *)find_basis(c, id);
    if (!b) {
        struct igl_curve_bases *t = c->bases;
        if (!t)
            t = c->bases = calloc(1, sizeof *t);
        b = t ? igl_grow(t->list, &t->cap, (size_t)t->n + 1, sizeof *b)
              : NULL;
        if (!b) {
            igl_warn(c, "defbasis", "out of memory (ignored)");
            return;
        }
        t->list = b;
        b = &t->list[t->n++];
        b->id = id;
    }
    memcpy(b->m, m16, sizeof b->m);
}

/* The basis named id, or NULL after one warning naming call. */
static const struct igl_basis *basis_or_warn(struct igl_context *c,
                                             const char *call, long id)
{
    const struct igl_basis *b = find_basis(c, id);
    if (!b)
        igl_warn(c, call, "basis %ld was not defined with defbasis "
                 "(ignored)", id);
    return b;
}

void igl_curve_basis(struct igl_context *c, long id)
{
    struct igl_window *w = igl_window_for(c, "curvebasis");
    if (w && basis_or_warn(c, "curvebasis", id))
        w->st.curve_basis = id;
}

void igl_curve_precision(struct igl_context *c, long n)
{
    struct igl_window *w = igl_window_for(c, "curveprecision");
    if (w && (n = checked_precision(c, "curveprecision", n)) > 0)
        w->st.curve_precision = n;
}

void igl_patch_basis(struct igl_context *c, long uid, long vid)
{
    struct igl_window *w = igl_window_for(c, "patchbasis");
    if (!w || !basis_or_warn(c, "patchbasis", uid) ||
        !basis_or_warn(c, "patchbasis", vid))
        return;
    w->st.patch_basis[0] = uid;
    w->st.patch_basis[1] = vid;
}

void igl_patch_precision(struct igl_context *c, long u, long v)
{
    struct igl_window *w = igl_window_for(c, "patchprecision");
    if (!w || (u = checked_precision(c, "patchprecision", u)) == 0 ||
        (v = checked_precision(c, "patchprecision", v)) == 0)
        return;
    w->st.patch_precision[0] = u;
    w->st.patch_precision[1] = v;
}

void igl_patch_curves(struct igl_context *c, long u, long v)
{
    struct igl_window *w = igl_window_for(c, "patchcurves");
    if (!w || (u = checked_precision(c, "patchcurves", u)) == 0 ||
        (v = checked_precision(c, "patchcurves", v)) == 0)
        return;
    w->st.patch_curves[0] = u;
    w->st.patch_curves[1] = v;
}

/* ---- curves ----------------------------------------------------------- */

static struct igl_window *curve_window(struct igl_context *c,
                                       const char *call,
                                       const struct igl_basis **b)
{
    struct igl_window *w = igl_prim_idle_window(c, call);
    if (!w)
        return NULL;
    *b = find_basis(c, w->st.curve_basis);
    if (!*b) {
        igl_warn(c, call, "no curve basis (call defbasis and curvebasis "
                 "first); ignored");
        return NULL;
    }
    return w;
}

/* Draws the curve segments of points p (dim 3 or 4 floats each). */
static void draw_curves(struct igl_context *c, const char *call,
                        const float *p, long npoints, int dim)
{
    const struct igl_basis *b;
    struct igl_window *w = curve_window(c, call, &b);
    long segs;
    if (!w)
        return;
    if (npoints < 4) {
        igl_warn(c, call, "fewer than 4 control points (ignored)");
        return;
    }
    segs = precision_of(w->st.curve_precision);
    for (long s = 0; s + 4 <= npoints; s++) {
        const float *g = p + s * dim;
        igl_prim_begin(c, IGL_PRIM_LINE);
        for (long i = 0; i <= segs; i++) {
            double wt[4], v[4] = { 0, 0, 0, dim == 4 ? 0 : 1 };
            weights((const float (*)[4])b->m, (double)i / (double)segs, wt);
            for (int k = 0; k < dim; k++)
                v[k] = wt[0] * g[k] + wt[1] * g[dim + k] +
                       wt[2] * g[2 * dim + k] + wt[3] * g[3 * dim + k];
            igl_prim_vertex(c, (float)v[0], (float)v[1], (float)v[2],
                            (float)v[3]);
        }
        igl_prim_end(c, IGL_PRIM_LINE);
    }
}

void igl_curve_crvn(struct igl_context *c, const float *xyz, long nfloats)
{
    if (xyz)
        draw_curves(c, "crvn", xyz, nfloats / 3, 3);
}

void igl_curve_rcrvn(struct igl_context *c, const float *xyzw, long nfloats)
{
    if (xyzw)
        draw_curves(c, "rcrvn", xyzw, nfloats / 4, 4);
}

/* curveit(3G) "iterates the forward differences of the matrix on top of
 * the transformation matrix stack" (here: the whole object-to-clip
 * matrix, as GL2's stack held the full transform).  The rows are in the
 * order of the GL2 precision matrix (the library's gl_makediffmatrix,
 * gl2/common/curve/diffmat.c, with rows (6e^3 0 0 0), (6e^3 2e^2 0 0),
 * (e^3 e^2 e 0), (0 0 0 1) for e = 1/n): row 0 the third difference,
 * row 1 the second, row 2 the first and row 3 the point -- the point
 * move(0, 0, 0) reaches, which is how crv starts its curve before
 * curveit.  Each iteration adds row 2 to row 3, row 1 to row 2, row 0
 * to row 1 (gl_iter in gl2/common/feedback/iterate.c) and draws to the
 * new row 3.  The matrix itself is left unchanged. */
void igl_curve_curveit(struct igl_context *c, long count)
{
    struct igl_window *w = igl_window_for(c, "curveit");
    struct igl_matrices saved;
    double r[4][4];
    if (!w)
        return;
    if (count <= 0 || w->st.as.prim != IGL_PRIM_NONE) {
        igl_warn(c, "curveit", "needs a positive count outside any "
                 "primitive (ignored)");
        return;
    }
    if (count > IGL_CURVE_MAX_PRECISION * IGL_CURVE_MAX_PRECISION) {
        igl_warn(c, "curveit", "count clamped to %d",
                 IGL_CURVE_MAX_PRECISION * IGL_CURVE_MAX_PRECISION);
        count = IGL_CURVE_MAX_PRECISION * IGL_CURVE_MAX_PRECISION;
    }
    igl_matrix_update(&w->st.m);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            r[i][j] = w->st.m.object_to_clip[i][j];
    /* Vertices are given in clip space: identity matrices meanwhile. */
    saved = w->st.m;
    w->st.m.mode = MSINGLE;
    w->st.m.depth = 1;
    igl_mat4_identity(w->st.m.stack[0]);
    w->st.m.dirty = 1;
    igl_prim_begin(c, IGL_PRIM_LINE);
    igl_prim_vertex(c, (float)r[3][0], (float)r[3][1], (float)r[3][2],
                    (float)r[3][3]);
    for (long n = 0; n < count; n++) {
        for (int k = 0; k < 4; k++) {
            r[3][k] += r[2][k];
            r[2][k] += r[1][k];
            r[1][k] += r[0][k];
        }
        igl_prim_vertex(c, (float)r[3][0], (float)r[3][1], (float)r[3][2],
                        (float)r[3][3]);
    }
    igl_prim_end(c, IGL_PRIM_LINE);
    w->st.m = saved;
}

/* ---- patches ---------------------------------------------------------- */

/* S(u, v) for each of the dim geometry matrices. */
static void patch_point(const float bu[4][4], const float bv[4][4],
                        const float *g, int dim, double u, double v,
                        double out[4])
{
    double wu[4], wv[4];
    weights(bu, u, wu);
    weights(bv, v, wv);
    out[3] = 1;
    for (int k = 0; k < dim; k++) {
        const float *m = g + 16 * k;
        double s = 0;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                s += wu[i] * m[4 * i + j] * wv[j];
        out[k] = s;
    }
}

/* patchcurves(u, v): u curves run along u (v fixed), v curves along v;
 * patchprecision(u, v) gives each kind's segments. */
static void draw_patch(struct igl_context *c, const char *call,
                       const float *g, long nfloats, int dim)
{
    struct igl_window *w = igl_prim_idle_window(c, call);
    const struct igl_basis *bu, *bv;
    if (!w || !g || nfloats < 16 * dim)
        return;
    bu = find_basis(c, w->st.patch_basis[0]);
    bv = find_basis(c, w->st.patch_basis[1]);
    if (!bu || !bv) {
        igl_warn(c, call, "no patch basis (call defbasis and patchbasis "
                 "first); ignored");
        return;
    }
    for (int dir = 0; dir < 2; dir++) {
        long ncurves = precision_of(w->st.patch_curves[dir]);
        long segs = precision_of(w->st.patch_precision[dir]);
        for (long i = 0; i < ncurves; i++) {
            double fixed = ncurves > 1 ? (double)i / (double)(ncurves - 1) : 0;
            igl_prim_begin(c, IGL_PRIM_LINE);
            for (long j = 0; j <= segs; j++) {
                double t = (double)j / (double)segs, p[4];
                patch_point((const float (*)[4])bu->m,
                            (const float (*)[4])bv->m, g, dim,
                            dir == 0 ? t : fixed, dir == 0 ? fixed : t, p);
                igl_prim_vertex(c, (float)p[0], (float)p[1], (float)p[2],
                                (float)p[3]);
            }
            igl_prim_end(c, IGL_PRIM_LINE);
        }
    }
}

void igl_patch_patch(struct igl_context *c, const float *g, long nfloats)
{
    draw_patch(c, "patch", g, nfloats, 3);
}

void igl_patch_rpatch(struct igl_context *c, const float *g, long nfloats)
{
    draw_patch(c, "rpatch", g, nfloats, 4);
}

