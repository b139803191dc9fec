/* SPDX-License-Identifier: MIT */
/*
 * model_help.c - see model_help.h.
 */
#include "model_help.h"

#include "base.h"
#include "harness.h"
#include "irisgl.h"

#include <locale.h>
#include <stdarg.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define PI 3.14159265358979323846

/* Parses text in format f; returns 0 or -1 with the message in err. */
int md_parse(enum fmt f, const char *text, irisgl_model **m,
             irisgl_matlib **lib, char *err, size_t errlen)
{
    FILE *fp = fmemopen((void *)text, strlen(text), "r");
    int rc;

    if (!fp) {
        snprintf(err, errlen, "fmemopen failed");
        return -1;
    }
    if (f == SHIP)
        rc = irisgl_shipcoord_read(fp, "t.ship", m, err, errlen);
    else if (f == OBJ)
        rc = irisgl_objdata_read(fp, "t.obj", m, err, errlen);
    else
        rc = irisgl_matlib_read(fp, "t.lib", lib, err, errlen);
    fclose(fp);
    return rc;
}

/* Reads a ship coordinate text and computes its normals; NULL (with a
 * failed check) on any error. */
irisgl_model *md_ship(const char *text, double tol, double crease)
{
    char err[512];
    irisgl_model *m = NULL;

    if (md_parse(SHIP, text, &m, NULL, err, sizeof err) < 0 ||
        irisgl_model_compute_normals(m, tol, crease, err, sizeof err) < 0) {
        test_fail(__FILE__, __LINE__, "unexpected error: %s", err);
        irisgl_model_free(m);
        return NULL;
    }
    return m;
}
void md_add(struct text *t, const char *fmt, ...)
{
    va_list ap;
    int n;

    va_start(ap, fmt);
    n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *s = igl_grow(t->s, &t->cap, t->len + (size_t)n + 1, 1);
    if (!s)
        abort();
    t->s = s;
    va_start(ap, fmt);
    vsnprintf(t->s + t->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    t->len += (size_t)n;
}

void md_add_poly(struct text *t, const char *kind, int n,
                 const double (*v)[3])
{
    int i;

    md_add(t, "%s\n%d\n", kind, n);
    for (i = 0; i < n; i++)
        md_add(t, "%.9g %.9g %.9g\n", v[i][0], v[i][1], v[i][2]);
}

/* Writes m as object data into a malloc'd string. */
char *md_objdata_text(const irisgl_model *m)
{
    char *buf = NULL, err[256];
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);

    if (!fp)
        abort();
    CHECK(irisgl_objdata_write(fp, m, err, sizeof err) == 0, "write: %s", err);
    fclose(fp);
    return buf;
}

char *md_objmaker_text(const irisgl_model *m, const irisgl_matlib *lib,
                       const irisgl_objmaker_options *o, char *err,
                       size_t errlen)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    int rc;

    if (!fp)
        abort();
    rc = irisgl_objmaker_write(fp, m, lib, o, err, errlen);
    fclose(fp);
    if (rc < 0) {
        free(buf);
        return NULL;
    }
    return buf;
}

/* --- surface normals ------------------------------------------------------ */

/* A cube with faces wound both ways and an off-centre inside point. */
const char md_cube_ship[] =
    "Inside-pt\n0.3 0.6 0.2\n"
    "snorm\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"        /* z=0, ccw from +z */
    "snorm\n4\n0 0 1\n0 1 1\n1 1 1\n1 0 1\n"        /* z=1, cw from +z */
    "vnorm\n4\n0 0 0\n0 1 0\n0 1 1\n0 0 1\n"
    "vnorm\n4\n1 0 0\n1 0 1\n1 1 1\n1 1 0\n"
    "snorm\n4\n0 0 0\n0 0 1\n1 0 1\n1 0 0\n"
    "snorm\n4\n0 1 0\n1 1 0\n1 1 1\n0 1 1\n";

/* A 12-sided cylinder: sides (vnorm), top and bottom caps (vnorm), with
 * an Area line before each group when split. */
char *md_cylinder(int split)
{
    struct text t = {0};
    double top[CYL_N][3], bot[CYL_N][3];
    int i;

    md_add(&t, "# cylinder\nInside-pt\n0 2 0\n");
    if (split)
        md_add(&t, "Area\n");
    for (i = 0; i < CYL_N; i++) {
        double a = 2 * PI * i / CYL_N, b = 2 * PI * (i + 1) / CYL_N;
        double q[4][3] = {{CYL_R * cos(a), 0, CYL_R * sin(a)},
                          {CYL_R * cos(b), 0, CYL_R * sin(b)},
                          {CYL_R * cos(b), CYL_H, CYL_R * sin(b)},
                          {CYL_R * cos(a), CYL_H, CYL_R * sin(a)}};
        md_add_poly(&t, "vnorm", 4, q);
        top[i][0] = bot[CYL_N - 1 - i][0] = CYL_R * cos(a);
        top[i][1] = CYL_H;
        bot[CYL_N - 1 - i][1] = 0;
        top[i][2] = bot[CYL_N - 1 - i][2] = CYL_R * sin(a);
    }
    if (split)
        md_add(&t, "Area\n");
    md_add_poly(&t, "vnorm", CYL_N, top);
    if (split)
        md_add(&t, "Area\n");
    md_add_poly(&t, "vnorm", CYL_N, bot);
    return t.s;
}

const char md_sample_lib[] =
    "# sample\nmaterial haze_grey\n  emission 0 0 0\n  ambient 0.1 0.1 0.1\n"
    "  diffuse 0.4 0.4 0.4\n  specular 0.1 0.1 0.1\n  shininess 8\nend\n"
    "material Glass   # see-through\n  emission 0 0 0\n"
    "  ambient 0 0 0\n  diffuse 0.1 0.1 0.2\n  specular 0.9 0.9 0.9\n"
    "  shininess 96\n  alpha 0.4\nend\n";
