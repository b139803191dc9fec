/* SPDX-License-Identifier: MIT */
/*
 * nurbs_eval.h - evaluating B-spline curves and tensor-product surfaces
 * (de Boor's algorithm) in homogeneous coordinates, and choosing how
 * finely to sample them for a pixel tolerance.
 */
#ifndef IGL_NURBS_EVAL_H
#define IGL_NURBS_EVAL_H

/* A B-spline in one parameter: n control points of dim doubles (stride
 * apart), order k, n + k knots. */
struct igl_bspline {
    const double *knots;
    long n;
    int order;
};

/* The knot span index for parameter u (order - 1 <= span < n). */
long igl_bspline_span(const struct igl_bspline *b, double u);

/* The order non-zero basis functions at u in span (Cox-de Boor). */
void igl_bspline_basis(const struct igl_bspline *b, long span, double u,
                       double *out);

/* The parameter domain [knots[order-1], knots[n]]. */
void igl_bspline_domain(const struct igl_bspline *b, double *lo, double *hi);

/* Checks counts and knots; returns NULL or what is wrong. */
const char *igl_bspline_check(long nknots, const double *knots, int order,
                              int max_order);

/* Sample parameters over the domain: every distinct knot, each span cut
 * into equal steps of at most h.  Writes at most max values into out and
 * returns how many it wrote. */
long igl_bspline_samples(const struct igl_bspline *b, double h, double *out,
                         long max);

#endif
