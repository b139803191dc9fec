/* SPDX-License-Identifier: MIT */
/*
 * curve.h - cubic curves and patches from basis matrices (curve.c).
 */
#ifndef IGL_CURVE_H
#define IGL_CURVE_H

#include "context.h"

/* Largest curveprecision, patchprecision and patchcurves honoured: more
 * is clamped with a warning (bounds the work and memory of one call). */
#define IGL_CURVE_MAX_PRECISION 1024

/* A basis matrix from defbasis. */
struct igl_basis {
    long id;
    float m[4][4];
};

/* The bases defbasis defined in the process (the context's bases,
 * allocated by curve.c at the first defbasis). */
struct igl_curve_bases {
    struct igl_basis *list;
    long n;
    size_t cap;
};

/* ops (see ops.def) */
void igl_curve_defbasis(struct igl_context *c, long id, const float *m16,
                        long n);
void igl_curve_basis(struct igl_context *c, long id);
void igl_curve_precision(struct igl_context *c, long n);
void igl_curve_crvn(struct igl_context *c, const float *xyz, long nfloats);
void igl_curve_rcrvn(struct igl_context *c, const float *xyzw, long nfloats);
void igl_curve_curveit(struct igl_context *c, long count);
void igl_patch_basis(struct igl_context *c, long uid, long vid);
void igl_patch_precision(struct igl_context *c, long u, long v);
void igl_patch_curves(struct igl_context *c, long u, long v);
/* geometry matrices x, y, z (and w for rpatch), 16 floats each */
void igl_patch_patch(struct igl_context *c, const float *g, long nfloats);
void igl_patch_rpatch(struct igl_context *c, const float *g, long nfloats);

#endif
