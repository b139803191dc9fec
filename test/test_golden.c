/* SPDX-License-Identifier: MIT */
/*
 * test_golden.c - whole pictures compared with golden images in
 * test/golden/ (tolerance 2/255 per channel): a lit Gouraud sphere made
 * of quads, flat against Gouraud shading, an intersecting pair under the
 * z-buffer, concave polygons and lines.  A failure writes the picture
 * and a diff image under build/test/out/; IRISGL_UPDATE_GOLDEN=1 rewrites
 * the goldens (look at them before committing).  Each is drawn at 1, 2
 * and 3 threads, bit-identical.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

static void nrm3(double x, double y, double z)
{
    float n[3] = { (float)x, (float)y, (float)z };
    n3f(n);
}

/* Each picture as the first thread count drew it (colour and z), for
 * the others to match exactly. */
static struct first_drawn {
    const char *name;
    unsigned *px;
    int *z;
} firsts[8];
static int threads_now;

static void same_at_every_thread_count(const char *name, int w, int h)
{
    size_t n = (size_t)w * (size_t)h, i = 0;
    while (i < sizeof firsts / sizeof *firsts && firsts[i].name &&
           strcmp(firsts[i].name, name) != 0)
        i++;
    if (i == sizeof firsts / sizeof *firsts)
        return;
    if (!firsts[i].name) {
        firsts[i].name = name;
        firsts[i].px = fx_copy_pixels();
        firsts[i].z = fx_copy_z();
        return;
    }
    CHECK(firsts[i].px && memcmp(firsts[i].px, fx_draw_pixels(),
                                 n * sizeof *firsts[i].px) == 0,
          "%s: colour at %d threads differs from 1 thread", name, threads_now);
    CHECK(firsts[i].z && memcmp(firsts[i].z, fx_zbuf(),
                                n * sizeof *firsts[i].z) == 0,
          "%s: z at %d threads differs from 1 thread", name, threads_now);
}

static void golden(const char *name, int tol)
{
    int w, h;
    char path[256];
    long drawn = 0;
    fx_size(&w, &h);
    same_at_every_thread_count(name, w, h);
    for (long i = 0; i < (long)w * h; i++)
        drawn += (fx_draw_pixels()[i] & 0xffffff) != 0;
    CHECK(drawn > (long)w * h / 20, "%s: the picture is nearly empty (%ld)",
          name, drawn);
    snprintf(path, sizeof path, "test/golden/%s.png", name);
    CHECK(test_compare_golden(path, fx_draw_pixels(), w, h, tol),
          "%s differs from its golden image", name);
}

/* Lighting: one white light up-left-front, a material, an ambient
 * lmodel; MVIEWING so it is on. */
static void lights(float r, float g, float b, float shininess)
{
    const float mat[] = { AMBIENT, 0.15f, 0.15f, 0.15f, DIFFUSE, r, g, b,
                          SPECULAR, 0.6f, 0.6f, 0.6f, SHININESS, shininess,
                          LMNULL };
    const float light[] = { LCOLOR, 1, 1, 1, POSITION, -1, 1, 1.5f, 0,
                            LMNULL };
    const float model[] = { AMBIENT, 0.3f, 0.3f, 0.3f, LMNULL };
    lmdef(DEFMATERIAL, 1, sizeof mat / sizeof mat[0], mat);
    lmdef(DEFLIGHT, 1, sizeof light / sizeof light[0], light);
    lmdef(DEFLMODEL, 1, sizeof model / sizeof model[0], model);
    lmbind(MATERIAL, 1);
    lmbind(LIGHT0, 1);
    lmbind(LMODEL, 1);
}

/* A unit sphere of nlat x nlon quads, a normal before each vertex. */
static void sphere(double cx, double cy, double cz, double r, int nlat,
                   int nlon)
{
    for (int i = 0; i < nlat; i++) {
        double t0 = PI * i / nlat - PI / 2, t1 = PI * (i + 1) / nlat - PI / 2;
        for (int j = 0; j < nlon; j++) {
            double p0 = 2 * PI * j / nlon, p1 = 2 * PI * (j + 1) / nlon;
            double t[4] = { t0, t0, t1, t1 }, p[4] = { p0, p1, p1, p0 };
            bgnpolygon();
            for (int k = 0; k < 4; k++) {
                double nx = cos(t[k]) * cos(p[k]), ny = sin(t[k]);
                double nz = -cos(t[k]) * sin(p[k]);
                nrm3(nx, ny, nz);
                fx_vtx3(cx + r * nx, cy + r * ny, cz + r * nz);
            }
            endpolygon();
        }
    }
}

/* MVIEWING (leaving MSINGLE starts the ModelView at the identity). */
static void view(int w, int h)
{
    mmode(MVIEWING);
    perspective(400, (float)w / h, 1.0f, 50.0f);
    lookat(0, 0, 8, 0, 0, 0, 0);
}

/* A w x h window cleared to background, z-buffered, backfaces removed,
 * viewed by view(). */
static long lit_scene(int w, int h, unsigned long background)
{
    long gid = fx_window(w, h, 0);
    cpack(background);
    clear();
    zbuffer(TRUE);
    zclear();
    backface(TRUE);
    view(w, h);
    return gid;
}

static void lit_sphere(void)
{
    long gid = lit_scene(128, 128, 0xff201010);
    shademodel(GOURAUD);
    lights(0.8f, 0.3f, 0.2f, 30);
    sphere(0, 0, 0, 2.2, 16, 24);
    golden("sphere", 2);
    winclose(gid);
}

static void flat_vs_gouraud(void)
{
    long gid = lit_scene(192, 96, 0xff000000);
    lights(0.3f, 0.5f, 0.85f, 0);
    shademodel(FLAT);
    sphere(-2.3, 0, 0, 1.9, 8, 12);
    shademodel(GOURAUD);
    sphere(2.3, 0, 0, 1.9, 8, 12);
    golden("flat_gouraud", 2);
    winclose(gid);
}

static void intersecting_pair(void)
{
    long gid = fx_window(128, 128, 0);
    cpack(0xff302020);
    clear();
    zbuffer(TRUE);
    zclear();
    shademodel(GOURAUD);
    perspective(450, 1, 1, 30);
    translate(0, 0, -11);
    rotate(-250, 'x');
    rotate(300, 'y');
    /* two squares through each other at right angles, and a triangle
     * cutting both */
    bgnpolygon();
    cpack(0xff2020e0);
    fx_vtx3(-3, -2, 0);
    cpack(0xff20e0e0);
    fx_vtx3(3, -2, 0);
    cpack(0xff2080e0);
    fx_vtx3(3, 2, 0);
    cpack(0xff2020a0);
    fx_vtx3(-3, 2, 0);
    endpolygon();
    bgnpolygon();
    cpack(0xffe02020);
    fx_vtx3(0, -2.5, -3);
    cpack(0xffe0e020);
    fx_vtx3(0, -2.5, 3);
    cpack(0xffe08020);
    fx_vtx3(0, 2.5, 3);
    cpack(0xffa02020);
    fx_vtx3(0, 2.5, -3);
    endpolygon();
    bgnpolygon();
    cpack(0xff20e020);
    fx_vtx3(-3, 0.5, -2);
    cpack(0xff80ff80);
    fx_vtx3(3, -1.5, 1.5);
    cpack(0xff108010);
    fx_vtx3(-1, 1.5, 3);
    endpolygon();
    golden("zbuffer_pair", 2);
    winclose(gid);
}

static void concave_polygons(void)
{
    long gid = fx_window(128, 128, 0);
    const double L[6][2] = { { 8, 8 }, { 56, 8 }, { 56, 22 }, { 22, 22 },
                             { 22, 56 }, { 8, 56 } };
    cpack(0xff000000);
    clear();
    shademodel(GOURAUD);
    /* an L with a colour per vertex */
    bgnpolygon();
    for (int i = 0; i < 6; i++) {
        cpack(0xff000000u | (i & 1 ? 0xff : 0x30) | (i & 2 ? 0xff00 : 0x3000) |
              (i & 4 ? 0xff0000 : 0x300000));
        fx_vtx3(L[i][0], L[i][1], 0);
    }
    endpolygon();
    /* a seven-pointed star {7/3}: even-odd leaves holes */
    bgnpolygon();
    for (int i = 0; i < 7; i++) {
        double a = PI / 2 + 2 * PI * 3 * i / 7;
        cpack(i & 1 ? 0xff40c0ff : 0xff2040ff);
        fx_vtx3(92 + 30 * cos(a), 92 + 30 * sin(a), 0);
    }
    endpolygon();
    /* a U, old style, flat */
    shademodel(FLAT);
    cpack(0xffc0c040);
    pmv2i(70, 8);
    pdr2i(120, 8);
    pdr2i(120, 50);
    pdr2i(108, 50);
    pdr2i(108, 20);
    pdr2i(82, 20);
    pdr2i(82, 50);
    pdr2i(70, 50);
    pclos();
    /* a comb with many teeth */
    cpack(0xff8080ff);
    bgnpolygon();
    fx_vtx3(8, 70, 0);
    fx_vtx3(56, 70, 0);
    for (int t = 0; t < 6; t++) {
        fx_vtx3(56 - t * 8, 120, 0);
        fx_vtx3(52 - t * 8, 80, 0);
    }
    fx_vtx3(8, 120, 0);
    endpolygon();
    golden("concave", 2);
    winclose(gid);
}

static void lines(void)
{
    long gid = fx_window(128, 128, 0);
    cpack(0xff101010);
    clear();
    shademodel(GOURAUD);
    /* a fan of Gouraud lines from the centre */
    for (int i = 0; i < 24; i++) {
        double a = 2 * PI * i / 24;
        bgnline();
        cpack(0xffffffff);
        fx_vtx3(64, 64, 0);
        cpack(0xff000000u | (unsigned)(i * 10) | (255u - i * 10) << 16 | 0x8000);
        fx_vtx3(64 + 58 * cos(a), 64 + 58 * sin(a), 0);
        endline();
    }
    /* a closed square and wide lines */
    cpack(0xff00ffff);
    bgnclosedline();
    fx_vtx3(4, 4, 0);
    fx_vtx3(123, 4, 0);
    fx_vtx3(123, 123, 0);
    fx_vtx3(4, 123, 0);
    endclosedline();
    linewidth(3);
    cpack(0xffff00ff);
    move2i(10, 20);
    draw2i(40, 10);
    draw2i(10, 40);
    linewidth(1);
    /* points along a diagonal */
    cpack(0xff00ff00);
    bgnpoint();
    for (int k = 0; k < 20; k++)
        fx_vtx3(90 + k, 10 + k / 2.0, 0);
    endpoint();
    golden("lines", 2);
    winclose(gid);
}

/* Each case once per thread count, named with it, so that every case
 * name of the suite is unique. */
static void run_at_threads(const char *name, test_fn fn)
{
    char full[128];
    snprintf(full, sizeof full, "%s at %d thread%s", name, threads_now,
             threads_now > 1 ? "s" : "");
    test_run(full, fn);
}
#define GOLDEN_RUN(fn) run_at_threads(#fn, fn)

/* Every picture at 1, 2 and 3 drawing threads: each matches its golden
 * image, and 2 and 3 threads match 1 bit for bit. */
int main(void)
{
    for (threads_now = 1; threads_now <= 3; threads_now++) {
        irisgl_set_threads(threads_now);
        test_note("%d drawing thread%s", threads_now,
                  threads_now > 1 ? "s" : "");
        GOLDEN_RUN(lit_sphere);
        GOLDEN_RUN(flat_vs_gouraud);
        GOLDEN_RUN(intersecting_pair);
        GOLDEN_RUN(concave_polygons);
        GOLDEN_RUN(lines);
    }
    return test_finish();
}
