/* SPDX-License-Identifier: MIT */
/*
 * light_int.h - between the lighting stage's two files: light.c keeps
 * the definitions and bindings, light_setup.c builds the setups from the
 * bound ones and evaluates the equation.
 */
#ifndef IGL_LIGHT_INT_H
#define IGL_LIGHT_INT_H

#include "light_state.h"

#include <math.h>

#include "context.h"

/* Makes v a unit vector (in double, rounded back), unless its length is
 * 0 or not finite. */
static inline void igl_light_normalize3(float v[3])
{
    double len = sqrt((double)v[0] * v[0] + (double)v[1] * v[1] +
                      (double)v[2] * v[2]);
    if (len > 0 && isfinite(len)) {
        v[0] = (float)(v[0] / len);
        v[1] = (float)(v[1] / len);
        v[2] = (float)(v[2] / len);
    }
}

/* The bound lighting model's definition, or its defaults filled into
 * room when index 0 (or an undefined one) is bound. */
const struct igl_lmodel *igl_light_bound_lmodel(struct igl_context *c,
                                                const struct igl_state *st,
                                                struct igl_lmodel *room);

/* The light bound to slot (LIGHT0 + slot), or NULL. */
const struct igl_light *igl_light_bound_light(struct igl_context *c,
                                              const struct igl_state *st,
                                              int slot);

#endif
