/* SPDX-License-Identifier: MIT */
/*
 * sbs_scenes.c - the side-by-side scenes (sbs.h): their geometry, built
 * once with a fixed seed, and how libirisgl draws them.  The synthetic
 * scenes are drawn in immediate mode (bgnpolygon / n3f / v3f), the way
 * polyrate measures polygons/s, or (tris-obj) the same calls recorded
 * once into an object and called each frame; the ship scene exactly as
 * irisrender draws it (scene_draw_frame, display lists).
 */
#include <math.h>
#include <stdlib.h>

#include "bench.h"
#include "sbs.h"
#include "scene.h"

#define PI 3.14159265358979323846

const struct sbs_lighting sbs_light = {
    { 0.3f, 0.3f, 0.3f }, { 0.7f, 0.5f, 0.3f }, { 0.8f, 0.8f, 0.8f }, 30.0f,
    { 0.3f, 0.4f, 1.0f }, { 0.2f, 0.2f, 0.2f },
};

/* lmdef indices of the synthetic scenes' definitions, clear of the ship
 * scene's (its materials are 1..library size + 1, its light and model 1) */
#define SBS_MATERIAL 900
#define SBS_LIGHT 2
#define SBS_LMODEL 2

/* ---- geometry ---------------------------------------------------------- */

static uint32_t rng_state;

static double rnd(void)
{
    return bench_random(&rng_state);
}

static void mesh_alloc(struct sbs_mesh *m, int verts, long n)
{
    size_t floats = (size_t)n * (size_t)verts * 3;
    m->verts = verts;
    m->npolys = n;
    m->pos = malloc(floats * sizeof *m->pos);
    m->nrm = malloc(floats * sizeof *m->nrm);
    if (!m->pos || !m->nrm)
        bench_fail("out of memory for %ld polygons", n);
    rng_state = 0x2a387698u;
}

/* Polygon i: regular, counter-clockwise (front-facing), circumradius r
 * around (cx, cy) at a random rotation, its depth sloping across it. */
static void regular_polygon(struct sbs_mesh *m, long i, double r, double cx,
                            double cy)
{
    double theta = rnd() * 2.0 * PI;
    double z = (rnd() - 0.5) * 1.6, dz = (rnd() - 0.5) * 0.1;
    for (int k = 0; k < m->verts; k++) {
        double a = theta + 2.0 * PI * k / m->verts;
        float *v = m->pos + ((size_t)i * (size_t)m->verts + (size_t)k) * 3;
        v[0] = (float)(cx + r * cos(a));
        v[1] = (float)(cy + r * sin(a));
        v[2] = (float)(z + dz * cos(a));
        bench_tilted_normal(&rng_state, m->nrm + (v - m->pos));
    }
}

/* Scattered polygons, centres anywhere a whole polygon fits. */
static void scatter(struct sbs_mesh *m, int verts, int w, int h, long n,
                    double area)
{
    double r = bench_circumradius(verts, area);
    mesh_alloc(m, verts, n);
    for (long i = 0; i < n; i++) {
        double cx = r + rnd() * (w - 2 * r), cy = r + rnd() * (h - 2 * r);
        regular_polygon(m, i, r, cx, cy);
    }
}

void sbs_mesh_small_tris(struct sbs_mesh *m, int w, int h, long n,
                         double area)
{
    scatter(m, 3, w, h, n, area);
}

void sbs_mesh_big_quads(struct sbs_mesh *m, int w, int h, long n,
                        double area)
{
    /* a large quad near the middle would not fit rotated: allow overhang */
    double r = bench_circumradius(4, area);
    mesh_alloc(m, 4, n);
    for (long i = 0; i < n; i++)
        regular_polygon(m, i, r, rnd() * w, rnd() * h);
}

/* One square per cell of a grid over the window (polyrate's sets, all
 * front-facing): they never share a pixel. */
void sbs_mesh_quad_grid(struct sbs_mesh *m, int w, int h, double area)
{
    double r = bench_circumradius(4, area);
    int cell = (int)ceil(2.0 * r + 2.0);
    int cols = w / cell, rows = h / cell;
    long i = 0;
    mesh_alloc(m, 4, (long)cols * rows);
    for (int j = 0; j < rows; j++)
        for (int k = 0; k < cols; k++, i++)
            regular_polygon(m, i, r, (k + 0.5) * cell + rnd() - 1.0,
                            (j + 0.5) * cell + rnd() - 1.0);
}

void sbs_mesh_free(struct sbs_mesh *m)
{
    free(m->pos);
    free(m->nrm);
    m->pos = m->nrm = NULL;
    m->npolys = 0;
}

void sbs_load_ships(struct sbs_scene *sc, const char *path)
{
    char err[512];
    if (scene_load(path, &sc->ships, err, sizeof err) != 0)
        bench_fail("%s", err);
    sc->ships->hidden = SCENE_BOTH;
    sc->kind = SBS_SHIPS;
    sc->width = sc->ships->width;
    sc->height = sc->ships->height;
}

void sbs_scene_free(struct sbs_scene *sc)
{
    sbs_mesa_release(sc);
    if (sc->iris_object > 0)
        delobj(sc->iris_object);
    sc->iris_object = 0;
    if (sc->iris_gid > 0)
        winclose(sc->iris_gid);
    sc->iris_gid = 0;
    if (sc->ships)
        scene_free(sc->ships);
    sc->ships = NULL;
    sbs_mesh_free(&sc->mesh);
}

/* ---- libirisgl --------------------------------------------------------- */

static void define_lighting(void)
{
    const struct sbs_lighting *l = &sbs_light;
    float material[] = {
        AMBIENT, l->ambient[0], l->ambient[1], l->ambient[2],
        DIFFUSE, l->diffuse[0], l->diffuse[1], l->diffuse[2],
        SPECULAR, l->specular[0], l->specular[1], l->specular[2],
        SHININESS, l->shininess, LMNULL };
    float light[] = { LCOLOR, 1, 1, 1, POSITION, l->light_dir[0],
                      l->light_dir[1], l->light_dir[2], 0, LMNULL };
    float model[] = { AMBIENT, l->model_ambient[0], l->model_ambient[1],
                      l->model_ambient[2], LMNULL };
    lmdef(DEFMATERIAL, SBS_MATERIAL, 0, material);
    lmdef(DEFLIGHT, SBS_LIGHT, 0, light);
    lmdef(DEFLMODEL, SBS_LMODEL, 0, model);
}

/* One pass over the mesh's polygons: immediate mode, or recorded. */
static void mesh_calls(const struct sbs_mesh *m)
{
    const float *v = m->pos, *n = m->nrm;
    for (long i = 0; i < m->npolys; i++) {
        bgnpolygon();
        for (int k = 0; k < m->verts; k++, v += 3, n += 3) {
            n3f(n);
            v3f(v);
        }
        endpolygon();
    }
}

void sbs_iris_setup(struct sbs_scene *sc)
{
    char err[512];
    irisgl_set_output(NULL);
    if (sc->kind == SBS_SHIPS) {
        sc->iris_gid = scene_open_window(sc->ships);
        if (sc->iris_gid < 0)
            bench_fail("cannot open a %dx%d window", sc->width, sc->height);
        if (scene_setup_models(sc->ships, err, sizeof err) != 0)
            bench_fail("%s", err);
        sc->polys = (long)sc->ships->npolygons;
        return;
    }
    prefsize(sc->width, sc->height);
    sc->iris_gid = winopen("sidebyside");
    if (sc->iris_gid < 0)
        bench_fail("cannot open a %dx%d window", sc->width, sc->height);
    RGBmode();
    singlebuffer();
    gconfig();
    define_lighting();
    if (sc->mesh.from_object) {
        sc->iris_object = genobj();
        makeobj(sc->iris_object);
        mesh_calls(&sc->mesh);
        closeobj();
    }
    sc->polys = sc->mesh.npolys * (sc->mesh.passes > 1 ? sc->mesh.passes : 1);
}

/* The state of a synthetic frame, set every frame: the ship scene's
 * window may have run in between. */
static void mesh_state(const struct sbs_scene *sc)
{
    static const Matrix identity = {
        { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };
    mmode(MVIEWING);
    /* integer coordinates on pixel centres, depth -1..1 inside */
    ortho(-0.5f, (float)sc->width - 0.5f, -0.5f, (float)sc->height - 0.5f,
          -1.0f, 1.0f);
    loadmatrix(identity);
    lmbind(LMODEL, SBS_LMODEL);
    lmbind(LIGHT0, SBS_LIGHT);
    lmbind(MATERIAL, SBS_MATERIAL);
    shademodel(GOURAUD);
    zbuffer(1);
    backface(0);
}

__attribute__((noinline))
static void iris_mesh_frame(const struct sbs_scene *sc)
{
    const struct sbs_mesh *m = &sc->mesh;
    czclear(0, getgdesc(GD_ZMAX));
    for (int p = 0; p < (m->passes > 1 ? m->passes : 1); p++) {
        if (m->from_object)
            callobj(sc->iris_object);
        else
            mesh_calls(m);
    }
    finish();
}

void sbs_iris_frames(struct sbs_scene *sc, int first, int frames)
{
    winset(sc->iris_gid);
    if (sc->kind == SBS_SHIPS) {
        for (int f = first; f < first + frames; f++) {
            scene_draw_frame(sc->ships, f * SBS_FRAME_DT);
            swapbuffers();
        }
        return;
    }
    mesh_state(sc);
    for (int f = 0; f < frames; f++)
        iris_mesh_frame(sc);
}

const unsigned int *sbs_iris_pixels(struct sbs_scene *sc)
{
    irisgl_framebuffer fb;
    winset(sc->iris_gid);
    if (irisgl_get_framebuffer(&fb) != 0 || !fb.front)
        bench_fail("no framebuffer to read");
    return fb.front;
}

double sbs_psnr(const unsigned int *a, const unsigned int *b, long n,
                int tol, double *share_off)
{
    double se = 0;
    long off = 0;
    for (long i = 0; i < n; i++) {
        int worst = 0;
        for (int s = 0; s < 24; s += 8) {
            int d = (int)((a[i] >> s) & 255u) - (int)((b[i] >> s) & 255u);
            se += (double)d * d;
            if (abs(d) > worst)
                worst = abs(d);
        }
        off += worst > tol;
    }
    *share_off = n > 0 ? (double)off / (double)n : 0;
    if (se == 0)
        return 99.0;
    return 10.0 * log10(255.0 * 255.0 / (se / (3.0 * (double)n)));
}
