/* SPDX-License-Identifier: MIT */
/*
 * test_mesh2obj.c - the mesh2obj program ($BINDIR/mesh2obj) on meshes
 * this test makes itself: a finely tessellated closed hull (an ellipsoid
 * of 50880 triangles with 0.2 % radial noise, like a scan) as Wavefront
 * OBJ, ASCII PLY (in other axes) and binary STL; a glTF tetrahedron; an
 * open sheet; a non-manifold tangle; and malformed, empty, degenerate and
 * line-only files.  Checked: the polygon budget, the size and orientation of the
 * result, outward normals, the reported error against a brute-force
 * distance worked out here, objmaker taking the output as it is, and for
 * every bad file exit status 1 with a message and no output file.
 */
#include "glfix.h"
#include "harness.h"
#include "irisgl.h"
#include "vec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define PI 3.14159265358979323846
#define NLAT 160
#define NLON 160
#define SEMI_X 50.0         /* the hull's semi-axes: length, height, beam */
#define SEMI_Y 6.0
#define SEMI_Z 10.0

static const char *dir;

static const char *path(const char *name)
{
    static char buf[4][700];
    static int next;
    char *b = buf[next++ & 3];
    snprintf(b, sizeof buf[0], "%s/%s", dir, name);
    return b;
}

static int run(const char *args, char **out)
{
    char cmd[4096];
    int rc;
    /* a sanitizer build reports assimp's own leaks; they are not ours */
    snprintf(cmd, sizeof cmd, "LSAN_OPTIONS=suppressions=test/data/"
             "lsan-assimp.supp:print_suppressions=0 %s/mesh2obj %s",
             test_env_or("BINDIR", "bin"), args);
    rc = test_capture(cmd, out);
    if (out && !*out)
        *out = calloc(1, 1);
    return rc;
}

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

/* ---- the hull -------------------------------------------------------- */

struct hull {
    double (*v)[3];
    int nv;
    int (*f)[3];
    int nf;
};

/* An ellipsoid from pole to pole, triangles counter-clockwise seen from
 * outside, each vertex moved radially by up to +-0.2 %. */
static void make_hull(struct hull *h)
{
    unsigned seed = 7;
    int k = 0, t = 0;
    h->nv = 2 + (NLAT - 1) * NLON;
    h->nf = 2 * NLON * (NLAT - 1);
    h->v = malloc((size_t)h->nv * sizeof *h->v);
    h->f = malloc((size_t)h->nf * sizeof *h->f);
    h->v[k][0] = SEMI_X, h->v[k][1] = 0, h->v[k][2] = 0, k++;
    for (int i = 1; i < NLAT; i++) {
        double th = PI * i / NLAT;
        for (int j = 0; j < NLON; j++, k++) {
            double ph = 2 * PI * j / NLON, r;
            seed = seed * 1103515245u + 12345u;
            r = 1 + ((seed >> 8 & 0xffff) / 65535.0 - 0.5) * 0.004;
            h->v[k][0] = SEMI_X * cos(th) * r;
            h->v[k][1] = SEMI_Y * sin(th) * cos(ph) * r;
            h->v[k][2] = SEMI_Z * sin(th) * sin(ph) * r;
        }
    }
    h->v[k][0] = -SEMI_X, h->v[k][1] = 0, h->v[k][2] = 0;
#define RING(i, j) (1 + ((i) - 1) * NLON + ((j) % NLON))
    for (int j = 0; j < NLON; j++, t++) {
        h->f[t][0] = 0;
        h->f[t][1] = RING(1, j);
        h->f[t][2] = RING(1, j + 1);
    }
    for (int i = 1; i < NLAT - 1; i++)
        for (int j = 0; j < NLON; j++, t += 2) {
            int a = RING(i, j), b = RING(i, j + 1), c = RING(i + 1, j + 1),
                d = RING(i + 1, j);
            h->f[t][0] = a, h->f[t][1] = c, h->f[t][2] = b;
            h->f[t + 1][0] = a, h->f[t + 1][1] = d, h->f[t + 1][2] = c;
        }
    for (int j = 0; j < NLON; j++, t++) {
        h->f[t][0] = h->nv - 1;
        h->f[t][1] = RING(NLAT - 1, j + 1);
        h->f[t][2] = RING(NLAT - 1, j);
    }
#undef RING
    h->nf = t;
}

/* reversed: every triangle clockwise seen from outside */
static void write_obj(const struct hull *h, const char *p, int reversed)
{
    FILE *fp = fopen(p, "w");
    fprintf(fp, "# test hull\n");
    for (int i = 0; i < h->nv; i++)
        fprintf(fp, "v %.6f %.6f %.6f\n", h->v[i][0], h->v[i][1], h->v[i][2]);
    for (int i = 0; i < h->nf; i++)
        fprintf(fp, "f %d %d %d\n", h->f[i][0] + 1,
                h->f[i][reversed ? 2 : 1] + 1, h->f[i][reversed ? 1 : 2] + 1);
    fclose(fp);
}

/* PLY in a modeller's axes: z up, the bow along -y (x = port). */
static void write_ply_zup(const struct hull *h, const char *p)
{
    FILE *fp = fopen(p, "w");
    fprintf(fp, "ply\nformat ascii 1.0\nelement vertex %d\n"
            "property float x\nproperty float y\nproperty float z\n"
            "element face %d\nproperty list uchar int vertex_indices\n"
            "end_header\n", h->nv, h->nf);
    for (int i = 0; i < h->nv; i++)
        fprintf(fp, "%.6f %.6f %.6f\n", -h->v[i][2], -h->v[i][0],
                h->v[i][1]);
    for (int i = 0; i < h->nf; i++)
        fprintf(fp, "3 %d %d %d\n", h->f[i][0], h->f[i][1], h->f[i][2]);
    fclose(fp);
}

static void put_f32(FILE *fp, double v)
{
    float f = (float)v;
    fwrite(&f, 4, 1, fp);       /* the test machines are little-endian */
}

static void write_stl(const struct hull *h, const char *p)
{
    FILE *fp = fopen(p, "wb");
    char header[80] = "binary test hull";
    unsigned n = (unsigned)h->nf;
    fwrite(header, 1, 80, fp);
    fwrite(&n, 4, 1, fp);
    for (int i = 0; i < h->nf; i++) {
        unsigned short attr = 0;
        for (int k = 0; k < 3; k++)
            put_f32(fp, 0);
        for (int c = 0; c < 3; c++)
            for (int k = 0; k < 3; k++)
                put_f32(fp, h->v[h->f[i][c]][k]);
        fwrite(&attr, 2, 1, fp);
    }
    fclose(fp);
}

static void write_text(const char *p, const char *text)
{
    FILE *fp = fopen(p, "w");
    fputs(text, fp);
    fclose(fp);
}

/* ---- independent measures ---------------------------------------------- */

/* Distance from p to triangle abc, by projecting onto the plane and
 * falling back to the three edges (a different route from the tool's
 * Voronoi-region method). */
static double seg_dist(const double p[3], const double a[3],
                       const double b[3])
{
    double ab[3], ap[3], t, d[3];
    igl_sub3(b, a, ab);
    igl_sub3(p, a, ap);
    t = igl_dot3(ab, ab) > 0 ? igl_dot3(ap, ab) / igl_dot3(ab, ab) : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    for (int k = 0; k < 3; k++)
        d[k] = p[k] - (a[k] + t * ab[k]);
    return igl_length3(d);
}

static double tri_dist(const double p[3], const double a[3],
                       const double b[3], const double c[3])
{
    double e1[3], e2[3], n[3], ap[3], s, q[3], best;
    igl_sub3(b, a, e1);
    igl_sub3(c, a, e2);
    igl_sub3(p, a, ap);
    igl_cross3(e1, e2, n);
    best = fmin(seg_dist(p, a, b), fmin(seg_dist(p, b, c), seg_dist(p, c, a)));
    if (igl_normalize3(n) == 0)
        return best;
    s = igl_dot3(ap, n);
    for (int k = 0; k < 3; k++)
        q[k] = p[k] - s * n[k];
    /* q inside abc: the same side of every edge */
    double w[3];
    const double *v[3] = { a, b, c };
    for (int i = 0; i < 3; i++) {
        double eu[3], qu[3], x[3];
        igl_sub3(v[(i + 1) % 3], v[i], eu);
        igl_sub3(q, v[i], qu);
        igl_cross3(eu, qu, x);
        w[i] = igl_dot3(x, n);
    }
    if (w[0] >= 0 && w[1] >= 0 && w[2] >= 0)
        return fmin(best, fabs(s));
    return best;
}

static irisgl_model *load(const char *p)
{
    irisgl_model *m = NULL;
    char err[512];
    CHECK(irisgl_objdata_load(p, &m, err, sizeof err) == 0, "%s", err);
    return m;
}

static void bounds(const irisgl_model *m, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; k++) {
        lo[k] = INFINITY;
        hi[k] = -INFINITY;
    }
    for (size_t v = 0; v < m->nvertices; v++)
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], m->vertices[v].pos[k]);
            hi[k] = fmax(hi[k], m->vertices[v].pos[k]);
        }
}

/* Every polygon's normal points away from the hull's centre line (the
 * hull is convex) and every normal has unit length. */
static void check_outward(const irisgl_model *m, double ymid)
{
    int bad = 0;
    for (size_t i = 0; i < m->npolygons; i++) {
        const irisgl_polygon *p = &m->polygons[i];
        double c[3] = { 0, 0, 0 }, n[3];
        for (size_t j = 0; j < p->count; j++)
            for (int k = 0; k < 3; k++)
                c[k] += m->vertices[p->first + j].pos[k] / (double)p->count;
        c[1] -= ymid;
        for (int k = 0; k < 3; k++)
            n[k] = p->normal[k];
        bad += igl_dot3(n, c) <= 0;
        for (size_t j = 0; j < p->count; j++) {
            const float *vn = m->vertices[p->first + j].normal;
            double l = sqrt((double)vn[0] * vn[0] + (double)vn[1] * vn[1] +
                            (double)vn[2] * vn[2]);
            CHECK_NEAR(l, 1.0, 1e-3, "vertex normal length");
        }
    }
    CHECK(bad == 0, "%d of %zu polygons face inwards", bad, m->npolygons);
}

static double reported(const char *out, const char *key)
{
    const char *s = strstr(out, key);
    return s ? atof(s + strlen(key)) : -1;
}

/* ==================================================================== */

static struct hull hull;

static void obj_hull_to_budget(void)
{
    char args[2048], *out = NULL;
    irisgl_model *m;
    double lo[3], hi[3], hlo[3] = { INFINITY, INFINITY, INFINITY };
    double hhi[3] = { -INFINITY, -INFINITY, -INFINITY }, worst = 0, haus;

    write_obj(&hull, path("hull.obj"), 0);
    snprintf(args, sizeof args, "--materials materials.lib -o %s %s",
             path("hull-obj.obj"), path("hull.obj"));
    CHECK(run(args, &out) == 0, "mesh2obj: %s", out);
    CHECK(strstr(out, "50880 triangles read") != NULL, "report: %s", out);
    CHECK(strstr(out, "inside out") == NULL, "wound right: %s", out);
    haus = reported(out, "Hausdorff ");
    CHECK(haus > 0 && reported(out, "mean ") > 0 &&
          reported(out, "mean ") <= haus, "error report: %s", out);
    test_note("OBJ hull: %s", out);
    m = load(path("hull-obj.obj"));
    free(out);
    if (!m)
        return;
    CHECK(m->npolygons <= 250 && m->npolygons >= 200, "%zu polygons",
          m->npolygons);
    /* placed as the spec says: centred along x and z, keel on y = 0 */
    for (int i = 0; i < hull.nv; i++)
        for (int k = 0; k < 3; k++) {
            hlo[k] = fmin(hlo[k], hull.v[i][k]);
            hhi[k] = fmax(hhi[k], hull.v[i][k]);
        }
    bounds(m, lo, hi);
    CHECK(lo[1] > -1e-3 && lo[1] < 0.3, "keel at y = %g", lo[1]);
    CHECK(hi[0] - lo[0] > 0.97 * (hhi[0] - hlo[0]), "length %g",
          hi[0] - lo[0]);
    check_outward(m, (hhi[1] - hlo[1]) / 2);
    /* brute force: input vertices (moved as the tool moves them) to the
     * output polygons; the reported Hausdorff distance bounds it */
    for (int i = 0; i < hull.nv; i += 7) {
        double p[3] = { hull.v[i][0] - (hlo[0] + hhi[0]) / 2,
                        hull.v[i][1] - hlo[1],
                        hull.v[i][2] - (hlo[2] + hhi[2]) / 2 };
        double best = INFINITY;
        for (size_t t = 0; t < m->npolygons; t++) {
            const irisgl_polygon *q = &m->polygons[t];
            double a[3], b[3], c[3];
            for (int k = 0; k < 3; k++) {
                a[k] = m->vertices[q->first].pos[k];
                b[k] = m->vertices[q->first + 1].pos[k];
                c[k] = m->vertices[q->first + 2].pos[k];
            }
            best = fmin(best, tri_dist(p, a, b, c));
        }
        worst = fmax(worst, best);
    }
    test_note("brute-force one-way distance %.4f m, reported %.4f m", worst,
              haus);
    CHECK(haus >= worst - 1e-3, "reported %g < brute force %g", haus, worst);
    CHECK(haus < 0.02 * 2 * SEMI_X, "error %g m over 2%% of the length",
          haus);
    irisgl_model_free(m);
}

static void ply_other_axes_scaled(void)
{
    char args[2048], *out = NULL;
    irisgl_model *m;
    double lo[3], hi[3], s = 120 / (2 * SEMI_X);

    write_ply_zup(&hull, path("hull.ply"));
    snprintf(args, sizeof args, "--up z --bow -y --length 120 --draft 4 "
             "--material hull_red --materials materials.lib -o %s %s",
             path("hull-ply.obj"), path("hull.ply"));
    CHECK(run(args, &out) == 0, "mesh2obj: %s", out);
    test_note("PLY hull: %s", out);
    CHECK(strstr(out, "inside out") == NULL, "wound right: %s", out);
    free(out);
    m = load(path("hull-ply.obj"));
    if (!m)
        return;
    bounds(m, lo, hi);
    CHECK(m->npolygons <= 250, "%zu polygons", m->npolygons);
    /* bow to stern along x, height along y, beam along z */
    CHECK_NEAR(hi[0] - lo[0], 120, 2.0, "length");
    CHECK_NEAR(hi[1] - lo[1], 2 * SEMI_Y * s, 0.05 * 2 * SEMI_Y * s,
               "height");
    CHECK_NEAR(hi[2] - lo[2], 2 * SEMI_Z * s, 0.05 * 2 * SEMI_Z * s, "beam");
    CHECK_NEAR(lo[1], -4, 0.3, "draft");
    CHECK(m->nitems > 0 && m->items[0].type == IRISGL_ITEM_COMMENT,
          "leading comment");
    int red = 0;
    for (size_t i = 0; i < m->nitems; i++)
        red += m->items[i].type == IRISGL_ITEM_MATERIAL &&
               !strcmp(m->items[i].text, "hull_red");
    CHECK(red == 1, "one Material hull_red line");
    check_outward(m, (hi[1] + lo[1]) / 2);
    irisgl_model_free(m);
}

static void stl_and_budgets(void)
{
    char args[2048], *out = NULL;
    irisgl_model *m;

    write_stl(&hull, path("hull.stl"));
    snprintf(args, sizeof args, "--budget 1000 -o %s %s",
             path("hull-stl.obj"), path("hull.stl"));
    CHECK(run(args, &out) == 0, "mesh2obj: %s", out);
    test_note("STL hull, budget 1000: %s", out);
    CHECK(reported(out, "Hausdorff ") < 0.01 * 2 * SEMI_X, "%s", out);
    free(out);
    m = load(path("hull-stl.obj"));
    if (m) {
        CHECK(m->npolygons <= 1000 && m->npolygons > 800, "%zu polygons",
              m->npolygons);
        irisgl_model_free(m);
    }
    snprintf(args, sizeof args, "--budget 12 -o %s %s", path("tiny.obj"),
             path("hull.stl"));
    CHECK(run(args, &out) == 0, "mesh2obj: %s", out);
    free(out);
    m = load(path("tiny.obj"));
    if (m) {
        CHECK(m->npolygons <= 12 && m->npolygons >= 4, "%zu polygons",
              m->npolygons);
        irisgl_model_free(m);
    }
}

/* Triangles wound inside out are turned round: normals still outward. */
static void inside_out_turned(void)
{
    char args[2048], *out = NULL;
    irisgl_model *m;
    double lo[3], hi[3];

    write_obj(&hull, path("inverted.obj"), 1);
    snprintf(args, sizeof args, "-o %s %s", path("inverted-out.obj"),
             path("inverted.obj"));
    CHECK(run(args, &out) == 0, "mesh2obj: %s", out);
    CHECK(strstr(out, "wound inside out and are turned round") != NULL,
          "%s", out);
    free(out);
    m = load(path("inverted-out.obj"));
    if (!m)
        return;
    bounds(m, lo, hi);
    check_outward(m, (hi[1] + lo[1]) / 2);
    irisgl_model_free(m);
}

/* glTF 2.0 with an external buffer: a tetrahedron, kept whole (under
 * budget), scaled to 10 m, every face outward. */
static void gltf_tetrahedron(void)
{
    static const float pos[12] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    static const unsigned short idx[12] = { 0, 2, 1, 0, 1, 3, 0, 3, 2,
                                            1, 2, 3 };
    char args[2048], *out = NULL;
    irisgl_model *m;
    double lo[3], hi[3], c[3] = { 0, 0, 0 };
    FILE *fp = fopen(path("tet.bin"), "wb");

    fwrite(pos, sizeof pos, 1, fp);
    fwrite(idx, sizeof idx, 1, fp);
    fclose(fp);
    write_text(path("tet.gltf"),
        "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,"
        "\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
        "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},"
        "\"indices\":1}]}],"
        "\"buffers\":[{\"uri\":\"tet.bin\",\"byteLength\":72}],"
        "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,"
        "\"byteLength\":48},{\"buffer\":0,\"byteOffset\":48,"
        "\"byteLength\":24}],"
        "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,"
        "\"count\":4,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,1,1]},"
        "{\"bufferView\":1,\"componentType\":5123,\"count\":12,"
        "\"type\":\"SCALAR\"}]}\n");
    snprintf(args, sizeof args, "--length 10 -a 0 -o %s %s",
             path("tet-out.obj"), path("tet.gltf"));
    CHECK(run(args, &out) == 0, "glTF: %s", out);
    CHECK(strstr(out, "4 triangles read, 4 polygons written") != NULL, "%s",
          out);
    free(out);
    m = load(path("tet-out.obj"));
    if (!m)
        return;
    bounds(m, lo, hi);
    CHECK_NEAR(hi[0] - lo[0], 10, 1e-4, "length");
    CHECK_NEAR(lo[1], 0, 1e-4, "keel");
    for (size_t v = 0; v < m->nvertices; v++)
        for (int k = 0; k < 3; k++)
            c[k] += m->vertices[v].pos[k] / (double)m->nvertices;
    for (size_t i = 0; i < m->npolygons; i++) {
        const irisgl_polygon *p = &m->polygons[i];
        double d = 0;
        for (int k = 0; k < 3; k++)
            d += p->normal[k] * (m->vertices[p->first].pos[k] - c[k]);
        CHECK(d > 0, "face %zu turned inwards", i);
        /* crease 0: flat faces, every vertex normal is the face's */
        for (size_t j = 0; j < p->count; j++)
            for (int k = 0; k < 3; k++)
                CHECK_NEAR(m->vertices[p->first + j].normal[k], p->normal[k],
                           1e-3, "crease 0 keeps faces flat");
    }
    irisgl_model_free(m);
}

static void objmaker_takes_output(void)
{
    char cmd[4096], *out = NULL;
    snprintf(cmd, sizeof cmd, "%s/objmaker -m materials.lib -f build_hull "
             "-o %s %s && %s -std=gnu89 -Iinclude -c -o %s %s",
             test_env_or("BINDIR", "bin"), path("hull.c"),
             path("hull-ply.obj"),
             test_env_or("CC", "cc"), path("hull.o"), path("hull.c"));
    CHECK(test_capture(cmd, &out) == 0, "objmaker or cc failed: %s",
          out ? out : "");
    free(out);
}

static void open_and_non_manifold(void)
{
    char args[2048], *out = NULL, *text;
    size_t cap = 1 << 22, len = 0;
    irisgl_model *m;

    /* an open sheet of 20000 triangles */
    text = malloc(cap);
    for (int y = 0; y <= 100; y++)
        for (int x = 0; x <= 100; x++)
            len += (size_t)snprintf(text + len, cap - len, "v %d %g %d\n", x,
                                    0.01 * sin(x * 0.7 + y), y);
    for (int y = 0; y < 100; y++)
        for (int x = 0; x < 100; x++) {
            int a = y * 101 + x + 1, b = a + 1, c = a + 102, d = a + 101;
            len += (size_t)snprintf(text + len, cap - len,
                                    "f %d %d %d\nf %d %d %d\n", a, d, c, a,
                                    c, b);
        }
    write_text(path("sheet.obj"), text);
    free(text);
    snprintf(args, sizeof args, "-o %s %s", path("sheet-out.obj"),
             path("sheet.obj"));
    CHECK(run(args, &out) == 0, "open sheet: %s", out);
    free(out);
    m = load(path("sheet-out.obj"));
    if (m) {
        CHECK(m->npolygons <= 250 && m->npolygons > 0, "%zu polygons",
              m->npolygons);
        irisgl_model_free(m);
    }
    /* three triangles on one edge, a flipped one, a loose one, a repeated
     * one: best effort */
    write_text(path("tangle.obj"),
               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 5 5 5\n"
               "v 6 5 5\nv 5 6 5\n"
               "f 1 2 3\nf 2 1 4\nf 1 2 5\nf 3 2 1\nf 6 7 8\nf 6 7 8\n");
    snprintf(args, sizeof args, "-o %s %s", path("tangle-out.obj"),
             path("tangle.obj"));
    CHECK(run(args, &out) == 0, "non-manifold: %s", out);
    free(out);
    m = load(path("tangle-out.obj"));
    if (m) {
        CHECK(m->npolygons >= 1 && m->npolygons <= 6, "%zu polygons",
              m->npolygons);
        irisgl_model_free(m);
    }
}

/* A bad file: exit 1, a message naming it, no output file, and an
 * existing output left as it was. */
static void bad_file(const char *name, const char *text, const char *want)
{
    char args[2048], *out = NULL, *kept;
    write_text(path(name), text);
    write_text(path("kept.obj"), "keep me\n");
    snprintf(args, sizeof args, "-o %s %s", path("kept.obj"), path(name));
    CHECK(run(args, &out) == 1, "%s: %s", name, out);
    CHECK(strstr(out, name) != NULL, "%s: message names no file: %s", name,
          out);
    CHECK(!want || strstr(out, want) != NULL, "%s: want '%s' in: %s", name,
          want, out);
    CHECK(strstr(out, "Sanitizer") == NULL, "%s: sanitizer report", name);
    kept = test_slurp(path("kept.obj"), NULL);
    CHECK(kept && !strcmp(kept, "keep me\n"), "%s: output replaced", name);
    free(kept);
    free(out);
    snprintf(args, sizeof args, "-o %s %s", path("never.obj"), path(name));
    CHECK(run(args, &out) == 1, "%s", name);
    CHECK(!exists(path("never.obj")), "%s: output left behind", name);
    free(out);
}

static void bad_files(void)
{
    bad_file("empty.obj", "", NULL);
    bad_file("garbage.ply", "ply\nformat nonsense 9\nelement frog 3\n",
             NULL);
    bad_file("truncated.ply", "ply\nformat binary_little_endian 1.0\n"
             "element vertex 1000\nproperty float x\nproperty float y\n"
             "property float z\nelement face 1000\n"
             "property list uchar int vertex_indices\nend_header\nabc",
             NULL);
    bad_file("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\n"
             "f 1 2 3\nf 2 3 4\nf 1 1 2\n", "degenerate");
    bad_file("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n",
             NULL);
    bad_file("binary.stl", "solid x\nfacet normal 0 0 1\nouter loop\n"
             "vertex 0 0 nan\n", NULL);
    bad_file("missing-index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n", NULL);
    char *out = NULL, args[1024];
    snprintf(args, sizeof args, "-o %s %s", path("never.obj"),
             path("no-such-file.obj"));
    CHECK(run(args, &out) == 1, "missing file: %s", out);
    CHECK(!exists(path("never.obj")), "output left behind");
    free(out);
    CHECK(run("--up y --bow y x.obj", &out) == 2, "same axes: %s", out);
    free(out);
    CHECK(run("--bow w x.obj", &out) == 2, "bad axis: %s", out);
    free(out);
    snprintf(args, sizeof args, "--materials materials.lib --material "
             "plaid -o %s %s", path("never.obj"), path("hull.obj"));
    CHECK(run(args, &out) == 1, "unknown material: %s", out);
    CHECK(strstr(out, "no material 'plaid'") != NULL, "%s", out);
    CHECK(!exists(path("never.obj")), "output left behind");
    free(out);
}

/* Files that took the importer down or read what they should not: each is
 * exit 1 with a message naming the file and the cause, and no output; the
 * importer runs in a child process with limits, so mesh2obj survives
 * its endless loop and its stack overflow. */
static void hostile_files(void)
{
    char args[2048], *out = NULL;
    char *deep = malloc(400002);
    FILE *fp;

    /* a PLY header without end_header: assimp 5 loops for ever */
    write_text(path("noend.ply"), "ply\nformat ascii 1.0\nelement vertex 3\n"
               "property float x\nproperty float y\nproperty float z\n"
               "element face 1\nproperty list uchar int vertex_indices\n"
               "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    snprintf(args, sizeof args, "--import-seconds 2 -o %s %s",
             path("never.obj"), path("noend.ply"));
    CHECK(run(args, &out) == 1, "no end_header: %s", out);
    CHECK(strstr(out, "noend.ply: the importer took longer than 2 s"),
          "no end_header: %s", out);
    CHECK(!exists(path("never.obj")), "no end_header: output left behind");
    free(out);

    /* JSON nested 200,000 deep: the importer's recursion overflows */
    if (deep) {
        memset(deep, '[', 200000);
        memset(deep + 200000, ']', 200000);
        deep[400000] = '\n';
        deep[400001] = '\0';
        write_text(path("deep.gltf"), deep);
        free(deep);
    }
    snprintf(args, sizeof args, "-o %s %s", path("never.obj"),
             path("deep.gltf"));
    CHECK(run(args, &out) == 1, "deep glTF: %s", out);
    CHECK(strstr(out, "deep.gltf: "), "deep glTF: %s", out);
    CHECK(!exists(path("never.obj")), "deep glTF: output left behind");
    free(out);

    /* a glTF whose buffer lies outside its directory: refused, unless
     * --allow-dir names that directory */
    mkdir(path("sub"), 0777);
    rename(path("tet.bin"), path("outside.bin"));
    fp = fopen(path("tet.gltf"), "r");
    if (fp) {
        char text[4096];
        size_t n = fread(text, 1, sizeof text - 1, fp);
        char *uri;
        fclose(fp);
        text[n] = '\0';
        if ((uri = strstr(text, "\"tet.bin\""))) {
            char moved[4200];
            snprintf(moved, sizeof moved, "%.*s\"../outside.bin\"%s",
                     (int)(uri - text), text, uri + strlen("\"tet.bin\""));
            write_text(path("sub/escape.gltf"), moved);
        }
    }
    snprintf(args, sizeof args, "-o %s %s", path("never.obj"),
             path("sub/escape.gltf"));
    CHECK(run(args, &out) == 1, "buffer outside: %s", out);
    CHECK(strstr(out, "refusing to read '") && strstr(out, "outside.bin"),
          "buffer outside: %s", out);
    CHECK(!exists(path("never.obj")), "buffer outside: output left behind");
    free(out);
    snprintf(args, sizeof args, "--allow-dir %s -o %s %s", dir,
             path("allowed.obj"), path("sub/escape.gltf"));
    CHECK(run(args, &out) == 0, "--allow-dir: %s", out);
    CHECK(strstr(out, "4 triangles read"), "--allow-dir: %s", out);
    free(out);
    rename(path("outside.bin"), path("tet.bin"));

    /* 80,000 copies of two triangles: merged before simplification (it
     * took 10.8 s), so the two are all that is left */
    fp = fopen(path("copies.obj"), "w");
    if (fp) {
        fputs("v 0 0 0\nv 4 0 0\nv 0 1 0\nv 0 0 2\n", fp);
        for (int i = 0; i < 80000; i++)
            fputs("f 1 2 3\nf 1 3 4\n", fp);
        fclose(fp);
    }
    double t0 = test_seconds();
    snprintf(args, sizeof args, "-o %s %s", path("copies-out.obj"),
             path("copies.obj"));
    CHECK(run(args, &out) == 0, "copies: %s", out);
    CHECK(strstr(out, "160000 triangles read, 2 polygons written"),
          "copies: %s", out);
    CHECK(test_seconds() - t0 < 5, "copies took %.1f s", test_seconds() - t0);
    free(out);
}

/* Reddish pixels (the tug is hull_red; the other ships show only a
 * little of their red below the boot-topping). */
static long red_pixels(const char *png)
{
    int w, h;
    long n = 0;
    unsigned *img = test_read_png(png, &w, &h);
    if (!img)
        return -1;
    for (long i = 0; i < (long)w * h; i++) {
        int r = img[i] & 0xff, g = img[i] >> 8 & 0xff, b = img[i] >> 16 & 0xff;
        n += r > 40 && r > 2 * g && r > 2 * b;
    }
    free(img);
    return n;
}

/* irisrender places the digitized tug of scenes/digitized.scene (built
 * by make from ships/digitized/tug.ply) like any ship: the scene renders,
 * and without its tug line almost all the red is gone. */
static void scene_places_digitized_model(void)
{
    char cmd[4096], *out = NULL, *text;
    const char *build = test_env_or("BUILD", "build");
    long with, without;
    FILE *fp;

    snprintf(cmd, sizeof cmd, "%s/irisrender --ships %s/ships "
             "scenes/digitized.scene -o %s", test_env_or("BINDIR", "bin"),
             build,
             path("with.png"));
    CHECK(test_capture(cmd, &out) == 0, "irisrender: %s", out ? out : "");
    free(out);
    text = test_slurp("scenes/digitized.scene", NULL);
    CHECK(text != NULL, "no scenes/digitized.scene");
    if (!text)
        return;
    char *tug = strstr(text, "\nship tug");
    CHECK(tug != NULL, "the scene has no tug");
    if (tug) {
        char *end = strchr(tug + 1, '\n');
        memmove(tug, end ? end : tug + strlen(tug),
                strlen(end ? end : tug + strlen(tug)) + 1);
    }
    fp = fopen(path("without.scene"), "w");
    if (fp) {
        fputs(text, fp);
        fclose(fp);
    }
    free(text);
    snprintf(cmd, sizeof cmd, "%s/irisrender --ships %s/ships %s -o %s",
             test_env_or("BINDIR", "bin"), build, path("without.scene"),
             path("without.png"));
    CHECK(test_capture(cmd, &out) == 0, "irisrender: %s", out ? out : "");
    free(out);
    with = red_pixels(path("with.png"));
    without = red_pixels(path("without.png"));
    test_note("red pixels: %ld with the tug, %ld without", with, without);
    CHECK(with > 5000 && with > 20 * without, "tug not drawn: %ld / %ld", with,
          without);
}

int main(void)
{
    dir = test_case_dir("mesh2obj", "all");
    if (run("--help", NULL) != 0) {
        /* built without the importer (make deps installs it) */
        printf("not ok - mesh2obj is built with assimp and meshoptimizer\n");
        return 1;
    }
    make_hull(&hull);
    TEST_RUN(obj_hull_to_budget);
    TEST_RUN(ply_other_axes_scaled);
    TEST_RUN(stl_and_budgets);
    TEST_RUN(inside_out_turned);
    TEST_RUN(gltf_tetrahedron);
    TEST_RUN(objmaker_takes_output);
    TEST_RUN(open_and_non_manifold);
    TEST_RUN(bad_files);
    TEST_RUN(hostile_files);
    TEST_RUN(scene_places_digitized_model);
    free(hull.v);
    free(hull.f);
    return test_finish();
}
