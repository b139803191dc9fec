/* SPDX-License-Identifier: MIT */
/*
 * test_model.c - the model-format library (lib/model/) through its
 * public API: ADDNORM's normals (outward, Newell, Area, crease angle,
 * tolerance), the ship coordinate, object data and materials.lib readers
 * with their file:line errors, the object data writer and OBJMAKER's
 * generated C, plus fuzzing of every reader.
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

#define PI 3.14159265358979323846

/* --- helpers ------------------------------------------------------------ */

enum fmt { SHIP, OBJ, MATS };

/* Parses text in format f; returns 0 or -1 with the message in err. */
static int parse(enum fmt f, const char *text, irisgl_model **m,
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
static irisgl_model *ship(const char *text, double tol, double crease)
{
    char err[512];
    irisgl_model *m = NULL;

    if (parse(SHIP, text, &m, NULL, err, sizeof err) < 0 ||
        irisgl_model_compute_normals(m, tol, crease, err, sizeof err) < 0) {
        test_fail(__FILE__, __LINE__, "unexpected error: %s", err);
        irisgl_model_free(m);
        return NULL;
    }
    return m;
}

/* A growing string for building model texts. */
struct text {
    char *s;
    size_t len, cap;
};

static void add(struct text *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void add(struct text *t, const char *fmt, ...)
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

static void add_poly(struct text *t, const char *kind, int n,
                     const double (*v)[3])
{
    int i;

    add(t, "%s\n%d\n", kind, n);
    for (i = 0; i < n; i++)
        add(t, "%.9g %.9g %.9g\n", v[i][0], v[i][1], v[i][2]);
}

/* Writes m as object data into a malloc'd string. */
static char *objdata_text(const irisgl_model *m)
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

static char *objmaker_text(const irisgl_model *m, const irisgl_matlib *lib,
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

/* --- surface normals ------------------------------------------------------ */

/* A cube with faces wound both ways and an off-centre inside point. */
static const char cube_ship[] =
    "Inside-pt\n0.3 0.6 0.2\n"
    "snorm\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"        /* z=0, ccw from +z */
    "snorm\n4\n0 0 1\n0 1 1\n1 1 1\n1 0 1\n"        /* z=1, cw from +z */
    "vnorm\n4\n0 0 0\n0 1 0\n0 1 1\n0 0 1\n"
    "vnorm\n4\n1 0 0\n1 0 1\n1 1 1\n1 1 0\n"
    "snorm\n4\n0 0 0\n0 0 1\n1 0 1\n1 0 0\n"
    "snorm\n4\n0 1 0\n1 1 0\n1 1 1\n0 1 1\n";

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
    irisgl_model *m = ship(cube_ship, 1e-4, 180);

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

    add(&t, "inside\n0.4 -0.3 0.2\n");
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
        add_poly(&t, i % 3 ? "vnorm" : "snorm", 3, v);
        add_poly(&t, "snorm", 3, w);
    }
    m = ship(t.s, 1e-4, 180);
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
    irisgl_model *m = ship("Inside-pt\n1 1 -1\n"
                           "snorm\n5\n0 0 0\n1 0 0\n2 0 0\n2 2 0\n0 2 0\n",
                           1e-4, 180);

    if (!m)
        return;
    check_vec(m->polygons[0].normal, 0, 0, 1, 1e-6, "collinear start");
    irisgl_model_free(m);
}

/* --- vertex normals --------------------------------------------------------- */

#define CYL_N 12
#define CYL_R 5.0
#define CYL_H 4.0

/* A 12-sided cylinder: sides (vnorm), top and bottom caps (vnorm), with
 * an Area line before each group when split. */
static char *cylinder(int split)
{
    struct text t = {0};
    double top[CYL_N][3], bot[CYL_N][3];
    int i;

    add(&t, "# cylinder\nInside-pt\n0 2 0\n");
    if (split)
        add(&t, "Area\n");
    for (i = 0; i < CYL_N; i++) {
        double a = 2 * PI * i / CYL_N, b = 2 * PI * (i + 1) / CYL_N;
        double q[4][3] = {{CYL_R * cos(a), 0, CYL_R * sin(a)},
                          {CYL_R * cos(b), 0, CYL_R * sin(b)},
                          {CYL_R * cos(b), CYL_H, CYL_R * sin(b)},
                          {CYL_R * cos(a), CYL_H, CYL_R * sin(a)}};
        add_poly(&t, "vnorm", 4, q);
        top[i][0] = bot[CYL_N - 1 - i][0] = CYL_R * cos(a);
        top[i][1] = CYL_H;
        bot[CYL_N - 1 - i][1] = 0;
        top[i][2] = bot[CYL_N - 1 - i][2] = CYL_R * sin(a);
    }
    if (split)
        add(&t, "Area\n");
    add_poly(&t, "vnorm", CYL_N, top);
    if (split)
        add(&t, "Area\n");
    add_poly(&t, "vnorm", CYL_N, bot);
    return t.s;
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
    char *text = cylinder(1);
    irisgl_model *m = ship(text, 1e-4, 180), *back = NULL;
    char *obj, err[256];

    if (m) {
        check_split_cylinder(m, 1e-4);
        /* and the same within 1e-4 after the object data round trip */
        obj = objdata_text(m);
        CHECK(parse(OBJ, obj, &back, NULL, err, sizeof err) == 0, "%s", err);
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
    char *text = cylinder(0);
    irisgl_model *m = ship(text, 1e-4, 180);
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
    char *text = cylinder(0);
    irisgl_model *m = ship(text, 1e-4, 45);
    size_t i, j;

    if (m) {
        check_split_cylinder(m, 1e-4);
        irisgl_model_free(m);
    }
    /* below 30 degrees even the sides are faceted */
    m = ship(text, 1e-4, 29);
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
    irisgl_model *m = ship(cube_ship, 1e-4, 90);
    const irisgl_polygon *p;

    if (!m)
        return;
    /* polygon 2 is the x=0 face (vnorm): its corner (0,0,0) meets the
     * z=0 and y=0 faces at exactly 90 degrees */
    p = &m->polygons[2];
    check_vec(m->vertices[p->first].normal, -1, -1, -1, 1e-6, "corner, 90");
    irisgl_model_free(m);
    m = ship(cube_ship, 1e-4, 89.9);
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
    add(&t, "Inside-pt\n0 -5 0.5\n");
    add_poly(&t, "vnorm", 4, mid);
    add_poly(&t, "vnorm", 4, left);
    add_poly(&t, "vnorm", 4, right);
    m = ship(t.s, 1e-4, 50);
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

    add(&t, "Inside-pt\n0 -1 0.5\nArea\n");
    add_poly(&t, "vnorm", 4, a);
    add_poly(&t, "vnorm", 4, b);
    return t.s;
}

static int fold_is_smooth(const char *text, double tol)
{
    irisgl_model *m = ship(text, tol, 180);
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

    add(&t, "Inside-pt\n1e30 -1e30 0\n"
            "vnorm\n3\n1e30 0 0\n-1e30 0 0\n0 0 1e30\n");
    m = ship(t.s, 1e-4, 180);
    if (m) {
        CHECK(isfinite(m->vertices[0].normal[1]), "finite normal");
        irisgl_model_free(m);
    }
    m = ship(text, 1e-310, 180);     /* x / cell overflows to inf */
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

    add(&t, "Inside-pt\n0 -10 0\nArea\n");
    for (i = 0; i < n; i++)
        for (j = 0; j < 400; j++)
            add(&t, "vnorm\n4\n%d 0 %d\n%d 0 %d\n%d 0 %d\n%d 0 %d\n", i, j,
                i, j + 1, i + 1, j + 1, i + 1, j);
    start = clock();
    m = ship(t.s, 1e-4, 180);
    secs = (double)(clock() - start) / CLOCKS_PER_SEC;
    if (m) {
        CHECK(m->npolygons == 100000, "%zu polygons", m->npolygons);
        test_note("100000 polygons read and smoothed in %.2f s", secs);
        CHECK(secs < 20, "took %.1f s", secs);
        irisgl_model_free(m);
    }
    free(t.s);
}

/* --- keywords ------------------------------------------------------------- */

static void keywords_are_whole_words_any_case(void)
{
    static const char *const inside[] = {"Inside-pt", "inside", "Inside-Pt",
                                         "INSIDE-PT", "  inside  "};
    size_t i;

    for (i = 0; i < sizeof inside / sizeof inside[0]; i++) {
        struct text t = {0};
        irisgl_model *m;
        add(&t, "%s\n0 0 -1\nAREA\nMATERIAL\nhaze_grey\nVNorm\n3\n"
                "0 0 0\n1 0 0\n0 1 0\nSNORM\n3\n0 0 0\n0 1 0\n1 0 0\n",
            inside[i]);
        m = ship(t.s, 1e-4, 180);
        CHECK(m && m->npolygons == 2, "'%s' not accepted", inside[i]);
        irisgl_model_free(m);
        free(t.s);
    }
}

/* The seed stopped at any line starting with h: haze_grey, hull. */
static void h_words_do_not_halt(void)
{
    irisgl_model *m = ship("Inside-pt\n0 0 -1\nMaterial\nhaze_grey\n"
                           "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n"
                           "Material\nhull_red\n"
                           "snorm\n3\n0 0 0\n0 1 0\n-1 0 0\n",
                           1e-4, 180);
    char err[256];
    irisgl_model *bad = NULL;

    CHECK(m && m->npolygons == 2, "stopped early");
    irisgl_model_free(m);
    CHECK(parse(SHIP, "Inside-pt\n0 0 -1\nhull\n", &bad, NULL, err,
                sizeof err) < 0 &&
              strstr(err, "t.ship:3: unknown command 'hull'"),
          "got: %s", err);
    irisgl_model_free(bad);
}

static void halt_ends_input(void)
{
    irisgl_model *m = ship("Inside-pt\n0 0 -1\n"
                           "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n"
                           "  HALT  \n"
                           "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n"
                           "garbage \x01\x02 nan 99999999999\n",
                           1e-4, 180);

    CHECK(m && m->npolygons == 1, "Halt did not stop the input");
    irisgl_model_free(m);
}

static void unknown_words_are_not_keywords(void)
{
    static const char *const words[] = {"Areas", "vnormal", "snorm2",
                                        "inside-ptx", "Halting", "Mat"};
    size_t i;

    for (i = 0; i < sizeof words / sizeof words[0]; i++) {
        char text[128], err[256], want[128];
        irisgl_model *m = NULL;
        snprintf(text, sizeof text, "Inside-pt\n0 0 -1\n%s\n", words[i]);
        snprintf(want, sizeof want, "t.ship:3: unknown command '%s'",
                 words[i]);
        CHECK(parse(SHIP, text, &m, NULL, err, sizeof err) < 0 &&
                  strcmp(err, want) == 0,
              "%s: got '%s'", words[i], err);
        irisgl_model_free(m);
    }
}

/* --- what passes through ------------------------------------------------ */

static void comments_pass_through_unchanged(void)
{
    static const char *const lines[] = {
        "#include \"gl.h\"", "#/* HULL */", "#   spaced\tand\ttabbed   ",
        "   # indented comment", "#", "#!/* scan artefact */"};
    struct text t = {0};
    irisgl_model *m;
    size_t i;

    add(&t, "%s\nInside-pt\n0 0 -1\n%s\nsnorm\n3\n0 0 0\n%s\n1 0 0\n"
            "0 1 0\n", lines[0], lines[1], lines[2]);
    for (i = 3; i < sizeof lines / sizeof lines[0]; i++)
        add(&t, "%s\n", lines[i]);
    m = ship(t.s, 1e-4, 180);
    if (m) {
        char *out = objdata_text(m), *p = out;
        for (i = 0; i < sizeof lines / sizeof lines[0]; i++) {
            char want[128];
            snprintf(want, sizeof want, "%s\n", lines[i]);
            p = strstr(p, want);
            CHECK(p != NULL, "comment '%s' missing or out of order", lines[i]);
            if (!p)
                break;
            p += strlen(want);
        }
        free(out);
        irisgl_model_free(m);
    }
    free(t.s);
}

static void material_lines_are_preserved(void)
{
    irisgl_model *m = ship("Inside-pt\n0 0 -1\nMaterial\nhaze_grey\n"
                           "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n"
                           "material\n  Dark_Grey  \nMaterial\nwhite\n",
                           1e-4, 180);

    if (m) {
        char *out = objdata_text(m);
        const char *a = strstr(out, "Material\nhaze_grey\nsnorm\n");
        const char *b = strstr(out, "Material\nDark_Grey\nMaterial\nwhite\n");
        CHECK(a && b && a < b, "got:\n%s", out);
        CHECK(m->polygons[0].material != IRISGL_NONE &&
                  strcmp(m->items[m->polygons[0].material].text,
                         "haze_grey") == 0,
              "polygon's material");
        free(out);
        irisgl_model_free(m);
    }
}

/* Object data written and read back is the same model. */
static void objdata_round_trip(void)
{
    char *text = cylinder(1), *out1, *out2, err[256];
    irisgl_model *m = ship(text, 1e-4, 180), *back = NULL;
    size_t i, k;

    if (!m) {
        free(text);
        return;
    }
    out1 = objdata_text(m);
    CHECK(parse(OBJ, out1, &back, NULL, err, sizeof err) == 0, "%s", err);
    if (back) {
        CHECK(back->npolygons == m->npolygons &&
                  back->nvertices == m->nvertices &&
                  back->nitems == m->nitems,
              "shape changed");
        for (i = 0; i < m->nvertices && i < back->nvertices; i++)
            for (k = 0; k < 3; k++) {
                CHECK(back->vertices[i].pos[k] == m->vertices[i].pos[k],
                      "vertex %zu moved", i);
                CHECK(fabs(back->vertices[i].normal[k] -
                           m->vertices[i].normal[k]) <= 5e-5,
                      "normal %zu changed", i);
            }
        out2 = objdata_text(back);
        CHECK(strcmp(out1, out2) == 0, "second write differs");
        free(out2);
    }
    irisgl_model_free(back);
    irisgl_model_free(m);
    free(out1);
    free(text);
}

/* --- malformed input -------------------------------------------------------- */

struct bad {
    enum fmt fmt;
    const char *text;
    const char *want;       /* the whole expected "file:line: ..." prefix */
};

static const struct bad bad_inputs[] = {
    /* truncated files */
    {SHIP, "Inside-pt\n", "t.ship:1: unexpected end of file: expected the "
                          "inside point"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n", "t.ship:3: unexpected end of file: "
                                         "expected a vertex count"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n4\n0 0 0\n1 0 0\n",
     "t.ship:6: unexpected end of file: expected a vertex line"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n3\n0 0 0\n1 0", "t.ship:6: expected 3 "
                                                      "numbers (x y z), "
                                                      "found 2"},
    {SHIP, "Inside-pt\n0 0 -1\nMaterial\n", "t.ship:3: unexpected end of "
                                            "file: expected a material name"},
    /* bad numbers */
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1 0 x\n0 1 0\n",
     "t.ship:6: 'x' is not a number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1,0 0 0\n0 1 0\n",
     "t.ship:6: '1,0' is not a number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n0x10 0 0\n0 1 0\n",
     "t.ship:6: '0x10' is not a number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1 0 0\n0 1 0 4\n",
     "t.ship:7: expected 3 numbers (x y z), found 4"},
    {SHIP, "Inside-pt\nNaN 0 0\n", "t.ship:2: 'NaN' is not a finite number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1 -inf 0\n0 1 0\n",
     "t.ship:6: '-inf' is not a finite number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1 nan(0x1) 0\n0 1 0\n",
     "t.ship:6: 'nan(0x1)' is not a finite number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1e39 0 0\n0 1 0\n",
     "t.ship:6: '1e39' is out of range"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1e999 0 0\n0 1 0\n",
     "t.ship:6: '1e999' is out of range"},
    /* counts */
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n99999999999\n0 0 0\n1 0 0\n",
     "t.ship:6: unexpected end of file: expected a vertex line"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n99999999999999999999999\n",
     "t.ship:4: vertex count '99999999999999999999999' is too large"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n-4\n", "t.ship:4: vertex count '-4' is "
                                             "negative"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n2\n0 0 0\n1 0 0\n",
     "t.ship:4: a polygon needs at least 3 vertices, not 2"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n3.5\n", "t.ship:4: vertex count '3.5' "
                                              "is not a whole number"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n4\n0 0 0\n1 0 0\n0 1 0\nArea\n",
     "t.ship:8: count mismatch: the polygon at line 3 declares 4 vertices "
     "but 'Area' follows after 3"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n3\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n",
     "t.ship:8: numbers where a keyword was expected"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\nsnorm\n", "t.ship:4: expected a vertex "
                                                "count, found 'snorm'"},
    /* structure */
    {SHIP, "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n",
     "t.ship:1: polygon before any Inside-pt"},
    {SHIP, "# no inside point here\nArea\nvnorm\n3\n0 0 0\n1 0 0\n0 1 0\n",
     "t.ship:3: polygon before any Inside-pt"},
    {SHIP, "Inside-pt\n0 0 -1\nfrobnicate\n", "t.ship:3: unknown command "
                                              "'frobnicate'"},
    {SHIP, "Inside-pt 0 0 -1\n", "t.ship:1: unexpected text after "
                                 "'Inside-pt'"},
    {SHIP, "Material haze_grey\n", "t.ship:1: unexpected text after "
                                   "'Material' (the name goes on the next "
                                   "line)"},
    {SHIP, "Material\nvnorm\n", "t.ship:2: expected a material name after "
                                "Material (line 1), found 'vnorm'"},
    {SHIP, "Material\nhaze grey\n", "t.ship:2: a material name is one word"},
    {SHIP, "Material\nhaze/grey\n", "t.ship:2: invalid material name "
                                    "'haze/grey'"},
    {SHIP, "Inside-pt\n0 0 0\nsnorm\n3\n0 0 0\n1 0 0\n2 0 0\n",
     "t.ship:3: degenerate polygon"},
    {SHIP, "Inside-pt\n0 0 0\nsnorm\n3\n0 0 0\n1 0 0\n1 0 0\n",
     "t.ship:3: degenerate polygon"},
    {SHIP, "Inside-pt\n0.2 0.2 0\nsnorm\n3\n0 0 0\n1 0 0\n0 1 0\n",
     "t.ship:3: the inside point lies in the plane of this polygon"},
    {SHIP, "Inside-pt\n0 0 -1\n\x7f" "ELF\x01\x02\x03\n",
     "t.ship:3: unknown command '\\x7fELF\\x01\\x02\\x03'"},
    {SHIP, "Inside-pt\n0 0 -1\nsn\0rm\n", "t.ship:3: NUL byte"},
    /* object data */
    {OBJ, "snorm\n3\n0 0 0\n1 0 0\n0 1 0\nvnorm\n",
     "t.obj:6: the snorm polygon at line 1 has no surface normal line"},
    {OBJ, "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n", "t.obj:5: unexpected end of "
                                             "file: expected the surface "
                                             "normal line"},
    {OBJ, "vnorm\n3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0\n",
     "t.obj:5: expected 6 numbers (x y z nx ny nz), found 3"},
    {OBJ, "vnorm\n3\n0 0 0 0 0 0\n", "t.obj:3: zero-length normal"},
    {OBJ, "vnorm\n3\n0 0 0 0 0 1\n1 0 0 0 NaN 1\n",
     "t.obj:4: 'NaN' is not a finite number"},
    {OBJ, "Area\n", "t.obj:1: 'Area' belongs to ship coordinate files"},
    {OBJ, "Inside-pt\n0 0 0\n", "t.obj:1: 'Inside-pt' belongs to ship "
                                "coordinate files"},
    {OBJ, "vnorm\n1000000000000\n", "t.obj:2: unexpected end of file: expected a "
                           "vertex line"},
    /* materials.lib */
    {MATS, "material a\nemission 0 0 0\nambient 0 0 0\ndiffuse 0 0 0\n"
           "shininess 1\nend\n",
     "t.lib:6: material 'a' (line 1) has no specular"},
    {MATS, "material a\nemission 0 0 0\nambient 0 0 0\ndiffuse 0 0 0\n"
           "specular 0 0 0\nshininess 1\ncolour 1 1 1\n",
     "t.lib:7: unknown keyword 'colour'"},
    {MATS, "material a\nemission 0 0 0\nambient 0 0 0\ndiffuse 0 0 0\n"
           "specular 0 0 0\nshininess 1\nend\n\nmaterial A\nemission 0 0 0\n"
           "ambient 0 0 0\ndiffuse 0 0 0\nspecular 0 0 0\nshininess 1\nend\n",
     "t.lib:9: duplicate material 'A' (already defined at line 1)"},
    {MATS, "material a\nemission 0 0 1.5\n", "t.lib:2: emission 1.5 is "
                                            "outside 0..1"},
    {MATS, "material a\nambient 0 -0.1 0\n", "t.lib:2: ambient -0.1 is "
                                            "outside 0..1"},
    {MATS, "material a\nshininess 129\n", "t.lib:2: shininess 129 is outside "
                                         "0..128"},
    {MATS, "material a\ndiffuse 0 0\n", "t.lib:2: diffuse takes 3 numbers"},
    {MATS, "material a\ndiffuse 0 nan 0\n", "t.lib:2: 'nan' is not a finite "
                                           "number"},
    {MATS, "material a\nalpha 1\nalpha 1\n", "t.lib:3: alpha given twice"},
    {MATS, "material a\nemission 0 0 0\n", "t.lib:2: unexpected end of file:"
                                          " material 'a' (line 1) has no "
                                          "'end'"},
    {MATS, "emission 0 0 0\n", "t.lib:1: 'emission' outside a material"},
    {MATS, "end\n", "t.lib:1: 'end' outside a material"},
    {MATS, "material a\nmaterial b\n", "t.lib:2: material 'a' (line 1) has "
                                      "no 'end'"},
    {MATS, "material\n", "t.lib:1: expected 'material NAME'"},
    {MATS, "material a b\n", "t.lib:1: expected 'material NAME'"},
    {MATS, "material bad!name\n", "t.lib:1: invalid material name"},
};

static void malformed_inputs_report_file_and_line(void)
{
    size_t i;

    for (i = 0; i < sizeof bad_inputs / sizeof bad_inputs[0]; i++) {
        const struct bad *b = &bad_inputs[i];
        char err[512] = "";
        irisgl_model *m = NULL;
        irisgl_matlib *lib = NULL;
        size_t len = strlen(b->text);
        FILE *fp;
        int rc;
        /* the NUL case needs its real length */
        if (strstr(b->want, "NUL byte"))
            len += 4;
        fp = fmemopen((void *)b->text, len, "r");
        if (b->fmt == SHIP) {
            rc = irisgl_shipcoord_read(fp, "t.ship", &m, err, sizeof err);
            if (rc == 0)
                rc = irisgl_model_compute_normals(m, 1e-4, 180, err,
                                                  sizeof err);
        } else if (b->fmt == OBJ) {
            rc = irisgl_objdata_read(fp, "t.obj", &m, err, sizeof err);
        } else {
            rc = irisgl_matlib_read(fp, "t.lib", &lib, err, sizeof err);
            CHECK(rc < 0 || lib != NULL, "no library");
        }
        fclose(fp);
        CHECK(rc < 0 && strncmp(err, b->want, strlen(b->want)) == 0,
              "case %zu: want '%s', got '%s'", i, b->want, err);
        irisgl_model_free(m);
        irisgl_matlib_free(lib);
    }
}

/* --- fuzzing ------------------------------------------------------------- */

static uint64_t rng = 88172645463325252u;

static unsigned next_rand(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (unsigned)(rng >> 11);
}

/* An error must be "name:" then a line number or a blank. */
static int well_formed_error(const char *err, const char *name)
{
    size_t n = strlen(name);
    const char *p = err + n + 1;

    if (strncmp(err, name, n) != 0 || err[n] != ':')
        return 0;
    if (*p == ' ')
        return 1;
    while (*p >= '0' && *p <= '9')
        p++;
    return p > err + n + 1 && p[0] == ':' && p[1] == ' ';
}

static int fuzz_one(enum fmt f, const char *data, size_t len)
{
    static const char *const names[] = {"t.ship", "t.obj", "t.lib"};
    char err[256] = "";
    irisgl_model *m = NULL;
    irisgl_matlib *lib = NULL;
    FILE *fp = fmemopen((void *)data, len ? len : 1, "r");
    int rc;

    if (!fp)
        return 1;
    if (!len)
        getc(fp);   /* fmemopen cannot open 0 bytes: read the one away */
    if (f == SHIP) {
        rc = irisgl_shipcoord_read(fp, names[f], &m, err, sizeof err);
        if (rc == 0)
            rc = irisgl_model_compute_normals(m, 1e-4, 40, err, sizeof err);
        if (rc == 0)
            free(objdata_text(m));
    } else if (f == OBJ) {
        rc = irisgl_objdata_read(fp, names[f], &m, err, sizeof err);
        if (rc == 0) {
            char *c = objmaker_text(m, NULL, NULL, err, sizeof err);
            free(c);
        }
    } else {
        rc = irisgl_matlib_read(fp, names[f], &lib, err, sizeof err);
    }
    fclose(fp);
    irisgl_model_free(m);
    irisgl_matlib_free(lib);
    if (rc < 0 && !well_formed_error(err, names[f])) {
        test_fail(__FILE__, __LINE__, "badly formed error '%s'", err);
        return 0;
    }
    return 1;
}

static void mutate(char *buf, size_t *len, size_t cap)
{
    static const char *const junk[] = {"\n", "vnorm\n", "99999999999\n",
                                       "nan", "1e30 ", "-", "#", "Halt\n",
                                       "\n\n", "Area\n", "inside\n", "\xff",
                                       "end\n", "material x\n", "0 0 0\n"};
    size_t at = *len ? next_rand() % *len : 0;
    const char *j;
    size_t jl;

    switch (next_rand() % 4) {
    case 0:             /* flip a byte */
        if (*len)
            buf[at] = (char)(next_rand() & 0xff);
        break;
    case 1:             /* delete a stretch */
        if (*len) {
            size_t n = next_rand() % 16;
            if (n > *len - at)
                n = *len - at;
            memmove(buf + at, buf + at + n, *len - at - n);
            *len -= n;
        }
        break;
    default:            /* insert something the parsers care about */
        j = junk[next_rand() % (sizeof junk / sizeof junk[0])];
        jl = strlen(j);
        if (*len + jl <= cap) {
            memmove(buf + at + jl, buf + at, *len - at);
            memcpy(buf + at, j, jl);
            *len += jl;
        }
    }
}

static void fuzz_text(enum fmt f, const char *seed, int rounds)
{
    size_t n = strlen(seed), cap = n + 4096, i, len;
    char *buf = malloc(cap);
    int r, k;

    if (!buf)
        abort();
    for (i = 0; i <= n; i++)        /* every truncation */
        if (!fuzz_one(f, seed, i))
            break;
    for (r = 0; r < rounds; r++) {
        memcpy(buf, seed, n);
        len = n;
        for (k = 1 + (int)(next_rand() % 8); k > 0; k--)
            mutate(buf, &len, cap);
        if (!fuzz_one(f, buf, len))
            break;
    }
    for (r = 0; r < 200; r++) {     /* pure garbage */
        for (len = 0; len < 300; len++)
            buf[len] = (char)(next_rand() & 0xff);
        if (!fuzz_one(f, buf, len))
            break;
    }
    free(buf);
}

static const char sample_lib[] =
    "# sample\nmaterial haze_grey\n  emission 0 0 0\n  ambient 0.1 0.1 0.1\n"
    "  diffuse 0.4 0.4 0.4\n  specular 0.1 0.1 0.1\n  shininess 8\nend\n"
    "material Glass   # see-through\n  emission 0 0 0\n"
    "  ambient 0 0 0\n  diffuse 0.1 0.1 0.2\n  specular 0.9 0.9 0.9\n"
    "  shininess 96\n  alpha 0.4\nend\n";

/* IRISGL_FUZZ=N multiplies the rounds for a longer run by hand. */
static void fuzzed_inputs_never_crash(void)
{
    char *cyl = cylinder(1);
    irisgl_model *m = ship(cyl, 1e-4, 180);
    char *obj = m ? objdata_text(m) : NULL;
    const char *env = getenv("IRISGL_FUZZ");
    int k = env && atoi(env) > 0 ? atoi(env) : 1;

    fuzz_text(SHIP, cube_ship, 3000 * k);
    fuzz_text(SHIP, cyl, 1500 * k);
    if (obj)
        fuzz_text(OBJ, obj, 1500 * k);
    fuzz_text(MATS, sample_lib, 3000 * k);
    free(obj);
    irisgl_model_free(m);
    free(cyl);
}

/* --- materials.lib --------------------------------------------------------- */

static void matlib_reads_and_finds_case_insensitively(void)
{
    irisgl_matlib *lib = NULL;
    float props[IRISGL_MATERIAL_NPROPS];
    char err[256];
    int n;

    CHECK(parse(MATS, sample_lib, NULL, &lib, err, sizeof err) == 0, "%s",
          err);
    if (!lib)
        return;
    CHECK(lib->count == 2, "%zu entries", lib->count);
    CHECK(irisgl_matlib_find(lib, "haze_grey") == 1, "haze_grey");
    CHECK(irisgl_matlib_find(lib, "HAZE_GREY") == 1, "HAZE_GREY");
    CHECK(irisgl_matlib_find(lib, "glass") == 2, "glass");
    CHECK(irisgl_matlib_find(lib, "haze") == 0, "prefix is no match");
    CHECK(lib->materials[0].alpha == 1, "alpha defaults to 1");
    CHECK(fabs(lib->materials[1].alpha - 0.4) < 1e-7, "alpha given");
    CHECK(lib->materials[1].line == 9, "line %ld", lib->materials[1].line);
    n = irisgl_material_props(&lib->materials[1], props);
    CHECK(n == IRISGL_MATERIAL_NPROPS, "%d props", n);
    CHECK(props[0] == EMISSION && props[4] == AMBIENT && props[8] == DIFFUSE &&
              props[12] == SPECULAR && props[16] == SHININESS &&
              props[17] == 96 && props[18] == ALPHA && props[20] == LMNULL,
          "props layout");
    CHECK(fabs(props[14] - 0.9) < 1e-7, "specular g");
    irisgl_matlib_free(lib);
}

static void bind_materials_reports_unknown_names(void)
{
    irisgl_matlib *lib = NULL;
    irisgl_model *m = NULL;
    char err[256];

    parse(MATS, sample_lib, NULL, &lib, err, sizeof err);
    parse(OBJ, "Material\nGLASS\n# x\nMaterial\nchartreuse\n", &m, NULL, err,
          sizeof err);
    if (!lib || !m) {
        test_fail(__FILE__, __LINE__, "setup: %s", err);
    } else {
        CHECK(irisgl_model_bind_materials(m, lib, err, sizeof err) < 0 &&
                  strcmp(err, "t.obj:4: unknown material 'chartreuse'") == 0,
              "got '%s'", err);
        CHECK(m->items[0].libindex == 2, "GLASS -> %ld", m->items[0].libindex);
    }
    irisgl_model_free(m);
    irisgl_matlib_free(lib);
}

/* --- OBJMAKER ------------------------------------------------------------------ */

/* Figure 4.4's two polygons as object data. */
static const char figure_4_4[] =
    "#/* HULL */\n"
    "vnorm\n4\n"
    "-70.00 3.00 7.00 -0.9941 0.0426 0.0994\n"
    "-68.00 0.00 4.00 -0.9983 0.0000 0.0587\n"
    "-60.00 0.00 6.50 -0.9942 0.0000 0.1077\n"
    "-60.00 3.00 8.50 -0.9889 0.0494 0.1401\n"
    "#/* AFT OF HULL */\n"
    "snorm\n4\n"
    "-70.00 3.00 -7.00\n-68.00 0.00 -4.00\n-68.00 0.00 4.00\n"
    "-70.00 3.00 7.00\n"
    "-0.8321 -0.5547 0.0000\n";

static const char figure_4_4_body[] =
    "/* HULL */\n"
    "xyznormal(-0.9941,0.0426,0.0994);\n"
    "pmv(-70.00,3.00,7.00);\n"
    "xyznormal(-0.9983,0.0000,0.0587);\n"
    "pdr(-68.00,0.00,4.00);\n"
    "xyznormal(-0.9942,0.0000,0.1077);\n"
    "pdr(-60.00,0.00,6.50);\n"
    "xyznormal(-0.9889,0.0494,0.1401);\n"
    "pdr(-60.00,3.00,8.50);\n"
    "pclos();\n"
    "\n"
    "/* AFT OF HULL */\n"
    "pmv(-70.00, 3.00, -7.00);\n"
    "pdr(-68.00, 0.00, -4.00);\n"
    "pdr(-68.00, 0.00, 4.00);\n"
    "pdr(-70.00, 3.00, 7.00);\n"
    "xyznormal(-0.8321,-0.5547,0.0000);\n"
    "pclos();\n";

static void objmaker_thesis_order_reproduces_figure_4_4(void)
{
    irisgl_objmaker_options o = {0};
    irisgl_model *m = NULL;
    char err[256], *c;

    parse(OBJ, figure_4_4, &m, NULL, err, sizeof err);
    if (!m) {
        test_fail(__FILE__, __LINE__, "%s", err);
        return;
    }
    o.thesis_order = 1;
    c = objmaker_text(m, NULL, &o, err, sizeof err);
    CHECK(c && strstr(c, figure_4_4_body), "Figure 4.4 not reproduced:\n%s",
          c ? c : err);
    CHECK(c && strstr(c, "\nvoid buildship()\n{\n/* HULL */"),
          "K&R buildship()");
    CHECK(c && strstr(c, "static void xyznormal(x, y, z)\nfloat x, y, z;\n"),
          "the appended xyznormal");
    free(c);
    irisgl_model_free(m);
}

static void objmaker_puts_surface_normal_first_by_default(void)
{
    irisgl_objmaker_options o = {0};
    irisgl_model *m = NULL;
    char err[256], *c;

    parse(OBJ, figure_4_4, &m, NULL, err, sizeof err);
    if (!m)
        return;
    o.function = "build_ffg7";
    o.prototypes = 1;
    c = objmaker_text(m, NULL, &o, err, sizeof err);
    CHECK(c && strstr(c, "/* AFT OF HULL */\n"
                         "xyznormal(-0.8321,-0.5547,0.0000);\n"
                         "pmv(-70.00, 3.00, -7.00);\n"),
          "normal not first:\n%s", c ? c : err);
    CHECK(c && strstr(c, "void build_ffg7(void)\n") &&
              strstr(c, "void build_ffg7_materials(void)\n") &&
              strstr(c, "static void xyznormal(float x, float y, float z)\n{"),
          "prototypes");
    free(c);
    irisgl_model_free(m);
}

static void objmaker_binds_and_defines_used_materials(void)
{
    irisgl_matlib *lib = NULL;
    irisgl_model *m = NULL;
    char err[256], *c;

    parse(MATS, sample_lib, NULL, &lib, err, sizeof err);
    parse(OBJ, "Material\nGlass\nMaterial\nglass\n", &m, NULL, err,
          sizeof err);
    if (!lib || !m) {
        test_fail(__FILE__, __LINE__, "setup: %s", err);
    } else {
        c = objmaker_text(m, lib, NULL, err, sizeof err);
        CHECK(c && strstr(c, "lmbind(MATERIAL, 2);\nlmbind(MATERIAL, 2);\n"),
              "lmbind");
        CHECK(c && strstr(c, "lmdef(DEFMATERIAL, 2, 21, m2);") &&
                  !strstr(c, "lmdef(DEFMATERIAL, 1,"),
              "lmdef only what is used:\n%s", c ? c : err);
        CHECK(c && strstr(c, "SHININESS, 96.00,\n        ALPHA, 0.40,\n"
                             "        LMNULL\n"),
              "props:\n%s", c ? c : err);
        free(c);
    }
    irisgl_model_free(m);
    irisgl_matlib_free(lib);
}

static void objmaker_rejects_unknown_material_and_bad_names(void)
{
    irisgl_objmaker_options o = {0};
    irisgl_matlib *lib = NULL;
    irisgl_model *m = NULL;
    char err[256], *c;

    parse(MATS, sample_lib, NULL, &lib, err, sizeof err);
    parse(OBJ, "#\n\nMaterial\nunobtainium\n", &m, NULL, err, sizeof err);
    if (!lib || !m) {
        test_fail(__FILE__, __LINE__, "setup: %s", err);
    } else {
        c = objmaker_text(m, lib, NULL, err, sizeof err);
        CHECK(!c && strcmp(err, "t.obj:3: unknown material 'unobtainium'") ==
                        0,
              "got '%s'", err);
        free(c);
        o.function = "int";
        c = objmaker_text(m, lib, &o, err, sizeof err);
        CHECK(!c && strstr(err, "not a usable C function name"), "int");
        free(c);
        o.function = "9ship";
        c = objmaker_text(m, lib, &o, err, sizeof err);
        CHECK(!c, "9ship accepted");
        free(c);
    }
    irisgl_model_free(m);
    irisgl_matlib_free(lib);
}

/* '#' text that is not one clean C comment is wrapped so it cannot end
 * the comment early, nest one, or form a trigraph. */
static void objmaker_comments_are_always_safe(void)
{
    irisgl_model *m = NULL;
    char err[256], *c;

    parse(OBJ, "#/* ok */\n#!/* scan */ junk */ x\n#what?\?/\n#plain text\n",
          &m, NULL, err, sizeof err);
    if (!m)
        return;
    c = objmaker_text(m, NULL, NULL, err, sizeof err);
    CHECK(c && strstr(c, "\n/* ok */\n"), "verbatim comment");
    CHECK(c && strstr(c, "\n/* !/ * scan * / junk * / x */\n"),
          "wrapped comment:\n%s", c ? c : err);
    CHECK(c && strstr(c, "\n/* what? ?/ */\n"), "trigraph broken up");
    CHECK(c && strstr(c, "\n/* plain text */\n"), "plain text");
    free(c);
    irisgl_model_free(m);
}

static void objmaker_output_is_deterministic(void)
{
    char *text = cylinder(1), *a, *b, err[256];
    irisgl_model *m = ship(text, 1e-4, 180);

    if (m) {
        a = objmaker_text(m, NULL, NULL, err, sizeof err);
        b = objmaker_text(m, NULL, NULL, err, sizeof err);
        CHECK(a && b && strcmp(a, b) == 0, "two runs differ");
        free(a);
        free(b);
        irisgl_model_free(m);
    }
    free(text);
}

/* A program that setlocale()s to a comma locale still reads and writes
 * '.' decimals. */
static void numbers_ignore_the_locale(void)
{
    static const char *const names[] = {"de_DE.UTF-8", "de_DE.utf8",
                                        "fr_FR.UTF-8", "C.UTF-8"};
    const char *got = NULL;
    irisgl_model *m;
    size_t i;

    for (i = 0; i < sizeof names / sizeof names[0] && !got; i++)
        got = setlocale(LC_NUMERIC, names[i]);
    test_note("locale: %s", got ? got : "(none available)");
    m = ship("Inside-pt\n0.5 0.5 -1.5\nsnorm\n3\n0.5 0 0\n1.5 0 0\n0 1.5 0\n",
             1e-4, 180);
    if (m) {
        char *out = objdata_text(m);
        CHECK(m->vertices[1].pos[0] == 1.5f, "1.5 read as %g",
              m->vertices[1].pos[0]);
        CHECK(strstr(out, "1.50") != NULL, "written:\n%s", out);
        free(out);
        irisgl_model_free(m);
    }
    setlocale(LC_NUMERIC, "C");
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
    TEST_RUN(keywords_are_whole_words_any_case);
    TEST_RUN(h_words_do_not_halt);
    TEST_RUN(halt_ends_input);
    TEST_RUN(unknown_words_are_not_keywords);
    TEST_RUN(comments_pass_through_unchanged);
    TEST_RUN(material_lines_are_preserved);
    TEST_RUN(objdata_round_trip);
    TEST_RUN(malformed_inputs_report_file_and_line);
    TEST_RUN(fuzzed_inputs_never_crash);
    TEST_RUN(matlib_reads_and_finds_case_insensitively);
    TEST_RUN(bind_materials_reports_unknown_names);
    TEST_RUN(objmaker_thesis_order_reproduces_figure_4_4);
    TEST_RUN(objmaker_puts_surface_normal_first_by_default);
    TEST_RUN(objmaker_binds_and_defines_used_materials);
    TEST_RUN(objmaker_rejects_unknown_material_and_bad_names);
    TEST_RUN(objmaker_comments_are_always_safe);
    TEST_RUN(objmaker_output_is_deterministic);
    TEST_RUN(numbers_ignore_the_locale);
    return test_finish();
}
