/* SPDX-License-Identifier: MIT */
/*
 * vec.h - small vector maths on double[3], inline, for the model formats
 * and the tools (the pipeline's stages keep their own float arithmetic,
 * whose exact order decides pixels).
 */
#ifndef IGL_VEC_H
#define IGL_VEC_H

#include <math.h>

static inline double igl_dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* out = a x b (out may not alias a or b) */
static inline void igl_cross3(const double a[3], const double b[3],
                              double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* out = a - b */
static inline void igl_sub3(const double a[3], const double b[3],
                            double out[3])
{
    out[0] = a[0] - b[0];
    out[1] = a[1] - b[1];
    out[2] = a[2] - b[2];
}

/* out = a + b */
static inline void igl_add3(const double a[3], const double b[3],
                            double out[3])
{
    out[0] = a[0] + b[0];
    out[1] = a[1] + b[1];
    out[2] = a[2] + b[2];
}

/* v *= s */
static inline void igl_scale3(double v[3], double s)
{
    v[0] *= s;
    v[1] *= s;
    v[2] *= s;
}

static inline double igl_length3(const double v[3])
{
    return sqrt(igl_dot3(v, v));
}

/* Makes v a unit vector (dividing each component by the length; a zero
 * vector stays zero) and returns the length it had. */
static inline double igl_normalize3(double v[3])
{
    double len = igl_length3(v);

    if (len > 0) {
        v[0] /= len;
        v[1] /= len;
        v[2] /= len;
    }
    return len;
}

#endif
