/* SPDX-License-Identifier: MIT */
/*
 * nurbs_eval.c - B-spline basis functions and sampling (de Boor;
 * Piegl and Tiller's formulation of the Cox-de Boor recurrence).
 */
#include "nurbs_eval.h"

#include <math.h>
#include <stddef.h>

long igl_bspline_span(const struct igl_bspline *b, double u)
{
    long lo = b->order - 1, hi = b->n;
    const double *k = b->knots;
    if (u >= k[hi])
        u = k[hi];
    /* The last non-empty span that starts at or before u. */
    while (hi - lo > 1) {
        long mid = (lo + hi) / 2;
        if (u < k[mid])
            hi = mid;
        else
            lo = mid;
    }
    while (lo > b->order - 1 && k[lo] == k[lo + 1])
        lo--;
    return lo;
}

void igl_bspline_basis(const struct igl_bspline *b, long span, double u,
                       double *out)
{
    const double *k = b->knots;
    double left[16], right[16];
    int p = b->order - 1;
    out[0] = 1.0;
    for (int j = 1; j <= p; j++) {
        double saved = 0.0;
        left[j] = u - k[span + 1 - j];
        right[j] = k[span + j] - u;
        for (int r = 0; r < j; r++) {
            double d = right[r + 1] + left[j - r];
            double t = d != 0 ? out[r] / d : 0.0;
            out[r] = saved + right[r + 1] * t;
            saved = left[j - r] * t;
        }
        out[j] = saved;
    }
}

void igl_bspline_domain(const struct igl_bspline *b, double *lo, double *hi)
{
    *lo = b->knots[b->order - 1];
    *hi = b->knots[b->n];
}

const char *igl_bspline_check(long nknots, const double *knots, int order,
                              int max_order)
{
    if (order < 2 || order > max_order)
        return "order out of range";
    if (nknots - order < order)
        return "the knot count does not leave order control points";
    for (long i = 0; i < nknots; i++) {
        if (!isfinite(knots[i]))
            return "a knot is not finite";
        if (i > 0 && knots[i] < knots[i - 1])
            return "the knots decrease";
    }
    if (!(knots[nknots - order] > knots[order - 1]))
        return "the knots leave an empty parameter range";
    return NULL;
}

long igl_bspline_samples(const struct igl_bspline *b, double h, double *out,
                         long max)
{
    long m = 0;
    for (long i = b->order - 1; i < b->n && m < max; i++) {
        double a = b->knots[i], z = b->knots[i + 1];
        long steps;
        if (!(z > a))
            continue;
        steps = h > 0 ? (long)ceil((z - a) / h) : 1;
        if (steps < 1)
            steps = 1;
        for (long s = 0; s < steps && m < max; s++)
            out[m++] = a + (z - a) * (double)s / (double)steps;
    }
    if (m < max || m == 0)
        out[m < max ? m++ : m - 1] = b->knots[b->n];
    else
        out[m - 1] = b->knots[b->n];
    return m;
}
