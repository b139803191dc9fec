/* SPDX-License-Identifier: MIT */
/*
 * nurbs_int.h - the NURBS stage's own state, shared by nurbs.c (the
 * calls and their checks) and nurbs_tess.c (tessellation).
 */
#ifndef IGL_NURBS_INT_H
#define IGL_NURBS_INT_H

#include "nurbs.h"
#include "nurbs_eval.h"

/* A closed trimming loop in (s, t). */
struct igl_trim_loop {
    double *st;                 /* n points, s and t */
    long n;
    size_t cap;
};

struct igl_nurbs {
    float props[N_TMP6 + 1];    /* setnurbsproperty values */
    int in_surface, in_trim, in_curve;

    /* the surface being defined */
    int have_surface;
    double *sknots, *tknots, *ctl;  /* ctl: ns * nt points of dim */
    struct igl_bspline s, t;
    int dim;                    /* 3, or 4 when rational */

    /* trimming loops: done, and the one being built */
    struct igl_trim_loop *loops;
    long nloops;
    size_t loops_cap;
    struct igl_trim_loop building;
    long trim_points;           /* in all loops, for the cap */

    /* bgncurve: the curve to draw at endcurve */
    int have_curve;
    double *cknots, *cctl;
    struct igl_bspline curve;
    int cdim;
};

/* Tessellates and draws the defined surface (endsurface). */
void igl_nurbs_draw_surface(struct igl_context *c, struct igl_window *w,
                            struct igl_nurbs *n);

/* Draws the defined curve as a line strip (endcurve). */
void igl_nurbs_draw_curve(struct igl_context *c, struct igl_window *w,
                          struct igl_nurbs *n);

/* Appends the samples of a trimming NURBS curve to loop (endtrim closes
 * it). */
int igl_nurbs_trim_curve(struct igl_context *c, struct igl_nurbs *n,
                         const struct igl_bspline *b, const double *ctl,
                         int dim, struct igl_trim_loop *loop);

/* Evaluates the B-spline curve of dim-coordinate control points at u. */
void igl_nurbs_curve_point(const struct igl_bspline *b, const double *ctl,
                           int dim, double u, double out[4]);

/* Sample spacing for a tolerance in pixels, from the projected second
 * differences of control points (pixels; 0 when unknown). */
double igl_nurbs_step(const struct igl_bspline *b, double second_diff,
                      double tolerance);

/* Appends (s, t) to a loop; -1 when memory runs out. */
int igl_nurbs_loop_add(struct igl_trim_loop *loop, double s, double t);

/* Appends a trimming point to the loop being built, unless it repeats
 * the last one; -1 (after one warning naming call) when the cap on trim
 * points is reached or memory runs out. */
int igl_nurbs_trim_add(struct igl_context *c, struct igl_nurbs *n,
                       const char *call, double s, double t);

#endif
