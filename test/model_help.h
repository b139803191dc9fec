/* SPDX-License-Identifier: MIT */
/*
 * model_help.h - helpers shared by the test_model_* programs.
 */
#ifndef TEST_MODEL_HELP_H
#define TEST_MODEL_HELP_H

#include <stddef.h>

#include "irisgl.h"

/* --- helpers ------------------------------------------------------------ */

enum fmt { SHIP, OBJ, MATS };

/* Parses text in format f; returns 0 or -1 with the message in err. */
int md_parse(enum fmt f, const char *text, irisgl_model **m,
             irisgl_matlib **lib, char *err, size_t errlen);

/* Reads a ship coordinate text and computes its normals; NULL (with a
 * failed check) on any error. */
irisgl_model *md_ship(const char *text, double tol, double crease);

/* A growing string for building model texts. */
struct text {
    char *s;
    size_t len, cap;
};

void md_add(struct text *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

void md_add_poly(struct text *t, const char *kind, int n,
                 const double (*v)[3]);

/* Writes m as object data into a malloc'd string. */
char *md_objdata_text(const irisgl_model *m);

char *md_objmaker_text(const irisgl_model *m, const irisgl_matlib *lib,
                       const irisgl_objmaker_options *o, char *err,
                       size_t errlen);

extern const char md_cube_ship[];

/* --- vertex normals --------------------------------------------------------- */

#define CYL_N 12

#define CYL_R 5.0

#define CYL_H 4.0

/* A 12-sided cylinder: sides (vnorm), top and bottom caps (vnorm), with
 * an Area line before each group when split. */
char *md_cylinder(int split);

extern const char md_sample_lib[];

#endif
