/* SPDX-License-Identifier: MIT */
/*
 * test_model_normals.c - the model-format library (lib/model/) through its
 * public API: ADDNORM's normals (outward, Newell, Area, crease angle,
 * tolerance), the ship coordinate, object data and materials.lib readers
 * with their file:line errors, the object data writer and OBJMAKER's
 * generated C, plus fuzzing of every reader.
 *
 * This program: ADDNORM's normals.
 */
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
#include "model_help.h"

#define PI 3.14159265358979323846

static double dot(const float *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void check_vec(const float *got, double x, double y, double z,
                      double tol, const char *what)
{
    double len = sqrt(x * x + y * y + z * z);

    CHECK(fabs(got[0] - x / len) <= tol && fabs(got[1] - y / len) <= tol &&
              fabs(got[2] - z / len) <= tol,
          "%s: got (%.6f %.6f %.6f), want (%.6f %.6f %.6f)", what, got[0],
          got[1], got[2], x / len, y / len, z / len);
}

static void centroid(const irisgl_model *m, const irisgl_polygon *p,
                     double c[3])
{
    size_t i, k;

    c[0] = c[1] = c[2] = 0;
    for (i = 0; i < p->count; i++)
        for (k = 0; k < 3; k++)
            c[k] += m->vertices[p->first + i].pos[k] / (double)p->count;
}

static void check_outward(const irisgl_model *m)
{
    size_t i, j, k;

    for (i = 0; i < m->npolygons; i++) {
        const irisgl_polygon *p = &m->polygons[i];
        const float *in = &m->inside[3 * p->inside];
        double c[3], out[3], len;
        centroid(m, p, c);
        for (k = 0; k < 3; k++)
            out[k] = c[k] - in[k];
        len = sqrt(dot(p->normal, (double[3]){p->normal[0], p->normal[1],
                                              p->normal[2]}));
        CHECK(fabs(len - 1) < 1e-6, "polygon %zu: |n| = %g", i, len);
        CHECK(dot(p->normal, out) > 0, "polygon at line %ld faces inwards",
              p->line);
        for (j = 1; j < p->count; j++) {    /* perpendicular to the plane */
            const float *a = m->vertices[p->first].pos;
            const float *b = m->vertices[p->first + j].pos;
            double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
            CHECK(fabs(dot(p->normal, e)) < 1e-5,
                  "polygon at line %ld: normal not perpendicular", p->line);
        }
    }
}

static void convex_cube_normals_point_outward(void)
{
    irisgl_model *m = md_ship(md_cube_ship, 1e-4, 180);

    if (!m)
        return;
    CHECK(m->npolygons == 6, "%zu polygons", m->npolygons);
    check_outward(m);
    irisgl_model_free(m);
}

/* A closed convex solid with many faces: a 16-sided bipyramid whose
 * triangles alternate winding, inside point off the axis. */
static void convex_bipyramid_normals_point_outward(void)
{
    struct text t = {0};
    irisgl_model *m;
    int i, n = 16;

    md_add(&t, "inside\n0.4 -0.3 0.2\n");
    for (i = 0; i < n; i++) {
        double a = 2 * PI * i / n, b = 2 * PI * (i + 1) / n;
        double v[3][3] = {{0, 3, 0}, {2 * cos(a), 0, 2 * sin(a)},
                          {2 * cos(b), 0, 2 * sin(b)}};
        double w[3][3] = {{0, -3, 0}, {2 * cos(b), 0, 2 * sin(b)},
                          {2 * cos(a), 0, 2 * sin(a)}};
        if (i % 2) {                    /* the other winding */
            double tmp[3];
            memcpy(tmp, v[1], sizeof tmp);
            memcpy(v[1], v[2], sizeof tmp);
            memcpy(v[2], tmp, sizeof tmp);
        }
        md_add_poly(&t, i % 3 ? "vnorm" : "snorm", 3, v);
        md_add_poly(&t, "snorm", 3, w);
    }
    m = md_ship(t.s, 1e-4, 180);
    if (m) {
        CHECK(m->npolygons == 32, "%zu polygons", m->npolygons);
        check_outward(m);
        irisgl_model_free(m);
    }
    free(t.s);
}

/* The seed's cross product of the first two edges is zero here. */
static void newell_handles_collinear_first_vertices(void)
{
    irisgl_model *m = md_ship("Inside-pt\n1 1 -1\n"
                              "snorm\n5\n0 0 0\n1 0 0\n2 0 0\n2 2 0\n0 2 0\n",
                              1e-4, 180);

    if (!m)
        return;
    check_vec(m->polygons[0].normal, 0, 0, 1, 1e-6, "collinear start");
    irisgl_model_free(m);
}

/* Side vertices: the mean of the two side faces meeting there is the
 * radial direction; caps stay flat. */
static void check_split_cylinder(const irisgl_model *m, double tol)
{
    size_t i, j;

    for (i = 0; i < CYL_N; i++) {
        const irisgl_polygon *p = &m->polygons[i];
        for (j = 0; j < 4; j++) {
            const float *v = m->vertices[p->first + j].pos;
            check_vec(m->vertices[p->first + j].normal, v[0], 0, v[2], tol,
                      "side vertex");
        }
    }
    for (j = 0; j < CYL_N; j++) {
        check_vec(m->vertices[m->polygons[CYL_N].first + j].normal, 0, 1, 0,
                  tol, "top cap");
        check_vec(m->vertices[m->polygons[CYL_N + 1].first + j].normal, 0,
                  -1, 0, tol, "bottom cap");
    }
}

static void cylinder_split_by_area_gives_expected_averages(void)
{
    char *text = md_cylinder(1);
    irisgl_model *m = md_ship(text, 1e-4, 180), *back = NULL;
    char *obj, err[256];

    if (m) {
        check_split_cylinder(m, 1e-4);
        /* and the same within 1e-4 after the object data round trip */
        obj = md_objdata_text(m);
        CHECK(md_parse(OBJ, obj, &back, NULL, err, sizeof err) == 0, "%s", err);
        if (back)
            check_split_cylinder(back, 1e-4);
        irisgl_model_free(back);
        free(obj);
        irisgl_model_free(m);
    }
    free(text);
}

/* One Area: the rim vertices average two sides and the cap. */
static void cylinder_in_one_area_averages_caps_too(void)
{
    char *text = md_cylinder(0);
    irisgl_model *m = md_ship(text, 1e-4, 180);
    size_t j;

    if (m) {
        for (j = 0; j < 4; j++) {
            const irisgl_vertex *v = &m->vertices[m->polygons[0].first + j];
            double r = hypot(v->pos[0], v->pos[2]);
            double c = cos(PI / CYL_N);   /* |mean of the 2 side normals| */
            double y = v->pos[1] > 0 ? 1 : -1;
            /* sum = 2c * radial + cap normal */
            check_vec(v->normal, 2 * c * v->pos[0] / r, y,
                      2 * c * v->pos[2] / r, 1e-4, "rim vertex");
        }
        irisgl_model_free(m);
    }
    free(text);
}

/* --- the crease angle --------------------------------------------------- */

/* Sides meet at 30 degrees, caps at 90: a 45 degree crease keeps the
 * sides smooth and the rim sharp, exactly like the Area split. */
static void crease_angle_splits_like_areas(void)
{
    char *text = md_cylinder(0);
    irisgl_model *m = md_ship(text, 1e-4, 45);
    size_t i, j;

    if (m) {
        check_split_cylinder(m, 1e-4);
        irisgl_model_free(m);
    }
    /* below 30 degrees even the sides are faceted */
    m = md_ship(text, 1e-4, 29);
    if (m) {
        for (i = 0; i < CYL_N; i++)
            for (j = 0; j < 4; j++)
                check_vec(m->vertices[m->polygons[i].first + j].normal,
                          m->polygons[i].normal[0], m->polygons[i].normal[1],
                          m->polygons[i].normal[2], 1e-6, "faceted side");
        irisgl_model_free(m);
    }
    free(text);
}

/* A face exactly at the crease angle counts; just beyond it does not. */
static void crease_angle_is_inclusive(void)
{
    irisgl_model *m = md_ship(md_cube_ship, 1e-4, 90);
    const irisgl_polygon *p;

    if (!m)
        return;
    /* polygon 2 is the x=0 face (vnorm): its corner (0,0,0) meets the
     * z=0 and y=0 faces at exactly 90 degrees */
    p = &m->polygons[2];
    check_vec(m->vertices[p->first].normal, -1, -1, -1, 1e-6, "corner, 90");
    irisgl_model_free(m);
    m = md_ship(md_cube_ship, 1e-4, 89.9);
    if (!m)
        return;
    p = &m->polygons[2];
    check_vec(m->vertices[p->first].normal, -1, 0, 0, 1e-6, "corner, 89.9");
    irisgl_model_free(m);
}

/* The crease compares with this polygon's own normal, so a vertex of a
 * gentle fan still averages neighbours its neighbours would not. */
static void crease_angle_is_relative_to_own_face(void)
{
    /* three quads around the edge x=0 with normals at -40, 0, +40 deg */
    struct text t = {0};
    irisgl_model *m;
    double s = sin(40 * PI / 180), c = cos(40 * PI / 180);
    double mid[4][3] = {{0, 0, 0}, {0, 0, 1}, {-1, 0, 1}, {-1, 0, 0}};
    double left[4][3] = {{0, 0, 0}, {c, -s, 0}, {c, -s, 1}, {0, 0, 1}};
    double right[4][3] = {{0, 0, 1}, {-c, -s, 1}, {-c, -s, 0}, {0, 0, 0}};

    /* normals: mid (0,1,0); left/right tilted 40 degrees each way */
    md_add(&t, "Inside-pt\n0 -5 0.5\n");
    md_add_poly(&t, "vnorm", 4, mid);
    md_add_poly(&t, "vnorm", 4, left);
    md_add_poly(&t, "vnorm", 4, right);
    m = md_ship(t.s, 1e-4, 50);
    if (m) {
        const irisgl_vertex *v0 = &m->vertices[m->polygons[0].first];
        const irisgl_polygon *l = &m->polygons[1];
        /* the middle face averages all three (40 < 50 both ways)... */
        double sum[3] = {0, 0, 0};
        int k;
        size_t q;
        for (q = 0; q < 3; q++)
            for (k = 0; k < 3; k++)
                sum[k] += m->polygons[q].normal[k];
        check_vec(v0->normal, sum[0], sum[1], sum[2], 1e-6, "middle");
        /* ...the left face skips the right one (80 > 50) */
        for (k = 0; k < 3; k++)
            sum[k] = m->polygons[0].normal[k] + l->normal[k];
        check_vec(m->vertices[l->first].normal, sum[0], sum[1], sum[2], 1e-6,
                  "left");
        irisgl_model_free(m);
    }
    free(t.s);
}

/* --- the tolerance -------------------------------------------------------- */

/* Two quads folded along x = 0; the second's copy of the shared edge is
 * displaced by `off`. */
static char *fold(double off)
{
    struct text t = {0};
    double a[4][3] = {{-1, 0, 0}, {0, 0, 0}, {0, 0, 1}, {-1, 0, 1}};
    double b[4][3] = {{off, off, 0}, {1, 1, 0}, {1, 1, 1}, {off, off, 1}};

    md_add(&t, "Inside-pt\n0 -1 0.5\nArea\n");
    md_add_poly(&t, "vnorm", 4, a);
    md_add_poly(&t, "vnorm", 4, b);
    return t.s;
}

static int fold_is_smooth(const char *text, double tol)
{
    irisgl_model *m = md_ship(text, tol, 180);
    int smooth;

    if (!m)
        return -1;
    /* smooth: the shared vertex of quad a no longer has a's normal */
    smooth = fabs(m->vertices[m->polygons[0].first + 1].normal[1] -
                  m->polygons[0].normal[1]) > 1e-3;
    irisgl_model_free(m);
    return smooth;
}

static void tolerance_decides_what_is_shared(void)
{
    char *near = fold(5e-5), *far = fold(2e-4), *exact = fold(0);

    CHECK(fold_is_smooth(near, 1e-4) == 1, "5e-5 apart, tol 1e-4: shared");
    CHECK(fold_is_smooth(far, 1e-4) == 0, "2e-4 apart, tol 1e-4: apart");
    CHECK(fold_is_smooth(far, 3e-4) == 1, "2e-4 apart, tol 3e-4: shared");
    CHECK(fold_is_smooth(near, 0) == 0, "5e-5 apart, tol 0: apart");
    CHECK(fold_is_smooth(exact, 0) == 1, "same point, tol 0: shared");
    free(near);
    free(far);
    free(exact);
}

/* The default of docs/format-shipcoord.md is 1e-4 m. */
static void default_tolerance_is_1e_4(void)
{
    CHECK(IRISGL_DEFAULT_TOLERANCE == 1e-4, "%g",
          (double)IRISGL_DEFAULT_TOLERANCE);
}

/* Positions far from the origin still hash and match (no integer
 * conversion of huge cell indices). */
static void huge_coordinates_are_handled(void)
{
    char *text = fold(0);
    struct text t = {0};
    irisgl_model *m;

    md_add(&t, "Inside-pt\n1e30 -1e30 0\n"
            "vnorm\n3\n1e30 0 0\n-1e30 0 0\n0 0 1e30\n");
    m = md_ship(t.s, 1e-4, 180);
    if (m) {
        CHECK(isfinite(m->vertices[0].normal[1]), "finite normal");
        irisgl_model_free(m);
    }
    m = md_ship(text, 1e-310, 180);     /* x / cell overflows to inf */
    if (m)
        irisgl_model_free(m);
    free(text);
    free(t.s);
}

/* 100k polygons must not be quadratic. */
static void hundred_thousand_polygons_are_fast(void)
{
    struct text t = {0};
    irisgl_model *m;
    clock_t start;
    double secs;
    int i, j, n = 250;      /* 250 x 400 = 100000 quads */

    md_add(&t, "Inside-pt\n0 -10 0\nArea\n");
    for (i = 0; i < n; i++)
        for (j = 0; j < 400; j++)
            md_add(&t, "vnorm\n4\n%d 0 %d\n%d 0 %d\n%d 0 %d\n%d 0 %d\n", i, j,
                   i, j + 1, i + 1, j + 1, i + 1, j);
    start = clock();
    m = md_ship(t.s, 1e-4, 180);
    secs = (double)(clock() - start) / CLOCKS_PER_SEC;
    if (m) {
        CHECK(m->npolygons == 100000, "%zu polygons", m->npolygons);
        test_note("100000 polygons read and smoothed in %.2f s", secs);
        CHECK(secs < 20, "took %.1f s", secs);
        irisgl_model_free(m);
    }
    free(t.s);
}

int main(void)
{
    TEST_RUN(convex_cube_normals_point_outward);
    TEST_RUN(convex_bipyramid_normals_point_outward);
    TEST_RUN(newell_handles_collinear_first_vertices);
    TEST_RUN(cylinder_split_by_area_gives_expected_averages);
    TEST_RUN(cylinder_in_one_area_averages_caps_too);
    TEST_RUN(crease_angle_splits_like_areas);
    TEST_RUN(crease_angle_is_inclusive);
    TEST_RUN(crease_angle_is_relative_to_own_face);
    TEST_RUN(tolerance_decides_what_is_shared);
    TEST_RUN(default_tolerance_is_1e_4);
    TEST_RUN(huge_coordinates_are_handled);
    TEST_RUN(hundred_thousand_polygons_are_fast);
    return test_finish();
}
