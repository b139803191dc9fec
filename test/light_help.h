/* SPDX-License-Identifier: MIT */
/*
 * light_help.h - helpers shared by the test_light_* programs: the
 * window, the material and light definitions, the drawn patch.
 */
#ifndef TEST_LIGHT_HELP_H
#define TEST_LIGHT_HELP_H

#include "glfix.h"

extern const Matrix lt_identity;

extern short lt_next_index[3];

short lt_define(short deftype, const float *props);

#define MATERIAL_DEF(...) \
    lt_define(DEFMATERIAL, (const float[]){ __VA_ARGS__, LMNULL })

#define LIGHT_DEF(...) \
    lt_define(DEFLIGHT, (const float[]){ __VA_ARGS__, LMNULL })

#define LMODEL_DEF(...) \
    lt_define(DEFLMODEL, (const float[]){ __VA_ARGS__, LMNULL })

/* A material with nothing but what the case lists. */
#define BARE_MATERIAL(...)                                                 \
    MATERIAL_DEF(EMISSION, 0, 0, 0, AMBIENT, 0, 0, 0, DIFFUSE, 0, 0, 0,     \
                 SPECULAR, 0, 0, 0, SHININESS, 0, __VA_ARGS__)

#define DARK_LMODEL() LMODEL_DEF(AMBIENT, 0, 0, 0)

long lt_lit_window(void);

void lt_bind(short mat, short lm, short light);

void lt_nrm(double x, double y, double z);

/* The vertices of the square -2..2 at depth z (pixels 8..23 at 4 pixels
 * a unit), counter-clockwise. */
void lt_square_vertices(double z);

/* That square in z = 0 with one normal given before its first vertex. */
void lt_square(double nx, double ny, double nz);

unsigned lt_centre(void);

#endif
