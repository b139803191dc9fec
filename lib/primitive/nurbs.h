/* SPDX-License-Identifier: MIT */
/*
 * nurbs.h - NURBS surfaces, trimming curves and NURBS curves (the
 * IRIS-4D GL's bgnsurface family; nurbs.c, nurbs_trim.c).
 */
#ifndef IGL_NURBS_H
#define IGL_NURBS_H

#include "context.h"

/* Largest number of tessellation steps across a surface or along a curve
 * in one direction, whatever the tolerance asks (bounds work and memory;
 * docs/design.md). */
#define IGL_NURBS_MAX_STEPS 256

/* Most trimming-loop points one surface keeps; more are dropped with a
 * warning (trimming time grows with the points). */
#define IGL_NURBS_MAX_TRIM_POINTS 65536

/* Largest NURBS order (getgdesc GD_NURBS_ORDER). */
#define IGL_NURBS_MAX_ORDER 8

/* ops (see ops.def).  nurbssurface's data: the s knots, the t knots, then
 * the control points densely, s-major (point (i, j) at i * tcount + j),
 * with the coordinates the type says. */
void igl_nurbs_bgnsurface(struct igl_context *c);
void igl_nurbs_endsurface(struct igl_context *c);
void igl_nurbs_surface(struct igl_context *c, long sknots, long tknots,
                       long sorder, long torder, long type, const float *data,
                       long ndata);
void igl_nurbs_bgntrim(struct igl_context *c);
void igl_nurbs_endtrim(struct igl_context *c);
/* pwlcurve's data: n points with the coordinates the type says */
void igl_nurbs_pwlcurve(struct igl_context *c, long n, long type,
                        const float *data, long ndata);
/* nurbscurve's data: the knots, then the control points densely */
void igl_nurbs_curve(struct igl_context *c, long knots, long order,
                     long type, const float *data, long ndata);
void igl_nurbs_bgncurve(struct igl_context *c);
void igl_nurbs_endcurve(struct igl_context *c);
void igl_nurbs_setproperty(struct igl_context *c, float value, long property);

/* getnurbsproperty's door: the value of property in *value, or -1 when
 * property is not one of N_PIXEL_TOLERANCE..N_TMP6. */
int igl_nurbs_getproperty(struct igl_context *c, long property, float *value);

/* Control point dimension of a type: 3 or 4 for N_V3D / N_V3DR, 2 or 3
 * for N_P2D / N_P2DR; 0 for the types the 70G's NURBS did not take.
 * The entry points check their arrays with it, the handlers their data. */
static inline int igl_nurbs_type_dim(long type, int parametric)
{
    if (parametric)
        return type == N_P2D ? 2 : type == N_P2DR ? 3 : 0;
    return type == N_V3D ? 3 : type == N_V3DR ? 4 : 0;
}

#endif
