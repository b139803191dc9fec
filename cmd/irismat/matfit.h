/* SPDX-License-Identifier: MIT */
/*
 * matfit.h - the material finder's mathematics: the library's lighting
 * equation for one white infinite light and an infinite viewer, and the
 * constrained least-squares fit of a material to target colours.
 *
 * For a surface point with N.L = ndl and N.H = ndh, lib/vertex/light.c computes
 * per channel
 *
 *   C = Cme + A*Cma + Cmd*max(ndl, 0) + [ndl > 0] Cms*max(ndh, 0)^Emss
 *
 * clamped to 0..1, with A the lighting model's scene ambient (the light
 * has LCOLOR 1 1 1 and no ambient of its own) and no specular term when
 * Emss = 0.  The fit solves for Cma, Cmd, Cms (each in 0..1) and Emss
 * (0..128) with the emission held fixed.
 */
#ifndef IRISMAT_MATFIT_H
#define IRISMAT_MATFIT_H

#include <stddef.h>

#define MF_MAX_SHININESS 128.0

/* One observed colour and the geometry it was seen with. */
struct mf_sample {
    double ndl;         /* N.L */
    double ndh;         /* N.H */
    double rgb[3];      /* target colour, 0..1 */
};

struct mf_material {
    double emission[3];
    double ambient[3];
    double diffuse[3];
    double specular[3];
    double shininess;   /* 0..128; 0: no specular term */
};

struct mf_problem {
    const struct mf_sample *samples;
    size_t n;
    double scene_ambient;   /* the lighting model's AMBIENT (grey) */
    double emission[3];     /* held fixed */
    double shininess;       /* < 0: searched; else held fixed */
};

struct mf_result {
    struct mf_material m;
    double rms;         /* root mean square error over samples and
                           channels, 0..1 */
    double max_error;   /* largest absolute channel error */
};

/* The colour the library's equation gives material m at (ndl, ndh). */
void mf_shade(const struct mf_material *m, double scene_ambient, double ndl,
              double ndh, double out[3]);

/* Fits a material to the samples.  Always produces the best valid
 * material it finds (every coefficient in range), however unreachable
 * the targets; returns 0, or -1 if there are no samples. */
int mf_fit(const struct mf_problem *p, struct mf_result *r);

/* Box-constrained linear least squares in three unknowns: minimises
 * x'Gx - 2b'x over 0 <= x <= 1 exactly (G symmetric positive
 * semi-definite), by trying every assignment of each unknown to free, 0
 * or 1 and keeping the best feasible one.  Returns the objective. */
double mf_box_lsq3(const double G[3][3], const double b[3], double x[3]);

#endif
