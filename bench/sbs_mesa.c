/* SPDX-License-Identifier: MIT */
/*
 * sbs_mesa.c - the side-by-side scenes drawn through OpenGL 1.x on Mesa's
 * OSMesa (llvmpipe), the software rasterizer a user would pick instead.
 * The same vertices, normals, material, light and matrices as the
 * libirisgl side (sbs_scenes.c), each drawn the fastest plain way OpenGL
 * offers: the synthetic meshes from a vertex buffer (glDrawArrays), the
 * ship scene from display lists as irisrender draws it from objects.
 * Without BENCH_HAVE_OSMESA (make bench-mesa) this file only says so.
 */
#include "sbs.h"

#ifndef BENCH_HAVE_OSMESA

int sbs_mesa_available(void) { return 0; }
int sbs_mesa_init(int threads)
{
    (void)threads;
    return -1;
}
const char *sbs_mesa_renderer(void) { return "none (built without OSMesa)"; }
int sbs_mesa_threads(void) { return 0; }
void sbs_mesa_setup(struct sbs_scene *sc) { (void)sc; }
void sbs_mesa_bind(struct sbs_scene *sc) { (void)sc; }
void sbs_mesa_release(struct sbs_scene *sc) { (void)sc; }
void sbs_mesa_frames(struct sbs_scene *sc, int first, int frames)
{
    (void)sc, (void)first, (void)frames;
}
const unsigned int *sbs_mesa_pixels(struct sbs_scene *sc)
{
    (void)sc;
    return NULL;
}
void sbs_mesa_done(void) {}

#else

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "scene.h"

#define PI 3.14159265358979323846

static OSMesaContext ctx;
static unsigned int first_buffer[16];  /* until a scene binds its own */
static const struct sbs_scene *bound;  /* whose buffer is current */
static int lp_threads;
static char renderer[160];

int sbs_mesa_available(void)
{
    return 1;
}

/* LP_NUM_THREADS and GALLIUM_DRIVER are read when the first context is
 * made: set them first, unless the user already did. */
int sbs_mesa_init(int threads)
{
    char n[16];
    const char *env;
    snprintf(n, sizeof n, "%d", threads);
    setenv("LP_NUM_THREADS", n, 0);
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    env = getenv("LP_NUM_THREADS");
    lp_threads = env ? atoi(env) : threads;
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx)
        return -1;
    if (!OSMesaMakeCurrent(ctx, first_buffer, GL_UNSIGNED_BYTE, 4, 4))
        return -1;
    snprintf(renderer, sizeof renderer, "%s",
             (const char *)glGetString(GL_RENDERER));
    return 0;
}

const char *sbs_mesa_renderer(void)
{
    return renderer;
}

int sbs_mesa_threads(void)
{
    return lp_threads;
}

void sbs_mesa_done(void)
{
    if (ctx)
        OSMesaDestroyContext(ctx);
    ctx = NULL;
    bound = NULL;
}

/* Each scene draws into its own RGBA buffer; a cleared and finished
 * frame after making it current sets its framebuffer (and depth buffer)
 * up before anything is timed. */
void sbs_mesa_bind(struct sbs_scene *sc)
{
    if (bound == sc)
        return;
    OSMesaMakeCurrent(ctx, sc->mesa_px, GL_UNSIGNED_BYTE, sc->width,
                      sc->height);
    glViewport(0, 0, sc->width, sc->height);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
    bound = sc;
}

void sbs_mesa_release(struct sbs_scene *sc)
{
    if (!sc->mesa_px)
        return;
    if (bound == sc) {
        OSMesaMakeCurrent(ctx, first_buffer, GL_UNSIGNED_BYTE, 4, 4);
        bound = NULL;
    }
    if (sc->kind == SBS_SHIPS)
        glDeleteLists(sc->mesa_list, (GLsizei)sc->ships->nmodels);
    else if (sc->mesh.from_object)
        glDeleteLists(sc->mesa_list, 1);
    else
        glDeleteBuffers(1, &sc->mesa_list);
    free(sc->mesa_px);
    sc->mesa_px = NULL;
}

/* ---- the ship scene ---------------------------------------------------- */

/* cmd/scene.c's choice of material for a polygon: its Material line's
 * library entry (the NAME_lit variant with backlit on), else lmdef's
 * default material. */
static const irisgl_material *ship_material(const struct scene *s,
                                            const irisgl_model *m,
                                            const irisgl_polygon *p)
{
    long k;
    if (p->material == IRISGL_NONE || m->items[p->material].libindex <= 0)
        return NULL;
    k = m->items[p->material].libindex;
    if (s->backlit) {
        char name[256];
        long lit;
        snprintf(name, sizeof name, "%s_lit",
                 s->matlib->materials[k - 1].name);
        lit = irisgl_matlib_find(s->matlib, name);
        if (lit)
            k = lit;
    }
    return &s->matlib->materials[k - 1];
}

/* One material colour, both faces, alpha a. */
static void material_rgb(GLenum what, const float rgb[3], float a)
{
    float c[4] = { rgb[0], rgb[1], rgb[2], a };
    glMaterialfv(GL_FRONT_AND_BACK, what, c);
}

/* lmdef(DEFMATERIAL)'s properties as OpenGL materials; NULL is lmdef's
 * default material (ambient 0.2, diffuse 0.8). */
static void gl_material(const irisgl_material *mat)
{
    static const irisgl_material none = {
        NULL, 0, { 0, 0, 0 }, { 0.2f, 0.2f, 0.2f }, { 0.8f, 0.8f, 0.8f },
        { 0, 0, 0 }, 0, 1 };
    if (!mat)
        mat = &none;
    material_rgb(GL_EMISSION, mat->emission, mat->alpha);
    material_rgb(GL_AMBIENT, mat->ambient, mat->alpha);
    material_rgb(GL_DIFFUSE, mat->diffuse, mat->alpha);
    material_rgb(GL_SPECULAR, mat->specular, mat->alpha);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, mat->shininess);
}

/* One list per ship, as scene.c records one object per model. */
static void record_ship_lists(struct sbs_scene *sc)
{
    struct scene *s = sc->ships;
    sc->mesa_list = glGenLists((GLsizei)s->nmodels);
    for (size_t i = 0; i < s->nmodels; i++) {
        const irisgl_model *m = s->models[i].data;
        const irisgl_material *current = NULL;
        glNewList(sc->mesa_list + (unsigned)i, GL_COMPILE);
        for (size_t j = 0; j < m->npolygons; j++) {
            const irisgl_polygon *p = &m->polygons[j];
            const irisgl_material *mat = ship_material(s, m, p);
            const irisgl_vertex *v = &m->vertices[p->first];
            if (j == 0 || mat != current)
                gl_material(mat);
            current = mat;
            glBegin(GL_POLYGON);
            if (p->kind == IRISGL_SNORM)
                glNormal3fv(p->normal);
            for (size_t k = 0; k < p->count; k++) {
                if (p->kind == IRISGL_VNORM)
                    glNormal3fv(v[k].normal);
                glVertex3fv(v[k].pos);
            }
            glEnd();
        }
        glEndList();
    }
}

/* perspective(3G): gluPerspective's matrix, the angle in tenths of a
 * degree as scene_draw_frame passes it. */
static void load_perspective(const struct scene *s)
{
    double fovy = (double)lround(s->fov * 10) / 10.0 * PI / 180.0;
    double f = 1.0 / tan(fovy / 2.0), n = s->znear, fa = s->zfar;
    double aspect = (double)(float)((float)s->width / (float)s->height);
    GLfloat m[16] = { 0 };
    m[0] = (GLfloat)(f / aspect);
    m[5] = (GLfloat)f;
    m[10] = (GLfloat)((fa + n) / (n - fa));
    m[11] = -1;
    m[14] = (GLfloat)(2.0 * fa * n / (n - fa));
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(m);
    glMatrixMode(GL_MODELVIEW);
}

static void ships_frame(struct sbs_scene *sc, double t)
{
    struct scene *s = sc->ships;
    const double deg = PI / 180.0;
    Matrix view;
    double eye[3], dir[3], up[3];
    float sun[4], amb[4] = { s->ambient[0], s->ambient[1], s->ambient[2], 1 };
    float r = (float)s->zfar;
    static const int corner[4][2] = { { -1, 1 }, { 1, 1 }, { 1, -1 },
                                      { -1, -1 } };

    load_perspective(s);
    scene_view_matrix(s, t, view);
    glLoadMatrixf(&view[0][0]);     /* row vectors: OpenGL's layout */
    sun[0] = (float)(sin(s->sun_azimuth * deg) * cos(s->sun_elevation * deg));
    sun[1] = (float)sin(s->sun_elevation * deg);
    sun[2] = (float)(-cos(s->sun_azimuth * deg) * cos(s->sun_elevation * deg));
    sun[3] = 0;
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glClearColor(s->sky[0], s->sky[1], s->sky[2], 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene_camera_at(s, t, eye, dir, up);
    if (s->ocean) {
        gl_material(&s->matlib->materials[s->ocean_material - 1]);
        glBegin(GL_POLYGON);
        glNormal3f(0, 1, 0);
        for (int i = 0; i < 4; i++)
            glVertex3f((float)eye[0] + r * (float)corner[i][0], 0,
                       (float)eye[2] + r * (float)corner[i][1]);
        glEnd();
    }
    for (size_t i = 0; i < s->nships; i++) {
        double pos[3], heading;
        scene_ship_pose(s, i, t, pos, &heading);
        glPushMatrix();
        glTranslatef((float)pos[0], 0, (float)pos[2]);
        glRotatef((float)(90.0 - heading), 0, 1, 0);
        glCallList(sc->mesa_list + (unsigned)s->ships[i].model);
        glPopMatrix();
    }
}

/* ---- the synthetic meshes ---------------------------------------------- */

static void mesh_state(const struct sbs_scene *sc)
{
    const struct sbs_lighting *l = &sbs_light;
    static const float black[3] = { 0, 0, 0 };
    float dir[4] = { l->light_dir[0], l->light_dir[1], l->light_dir[2], 0 };
    float amb[4] = { l->model_ambient[0], l->model_ambient[1],
                     l->model_ambient[2], 1 };
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-0.5, sc->width - 0.5, -0.5, sc->height - 0.5, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    material_rgb(GL_EMISSION, black, 1);
    material_rgb(GL_AMBIENT, l->ambient, 1);
    material_rgb(GL_DIFFUSE, l->diffuse, 1);
    material_rgb(GL_SPECULAR, l->specular, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, l->shininess);
    glClearColor(0, 0, 0, 0);
    glDisable(GL_CULL_FACE);
}

/* tris-obj: the same glBegin/glNormal/glVertex calls as libirisgl's
 * bgnpolygon/n3f/v3f, compiled once into a display list. */
static void record_mesh_list(struct sbs_scene *sc)
{
    const struct sbs_mesh *m = &sc->mesh;
    const float *v = m->pos, *n = m->nrm;
    sc->mesa_list = glGenLists(1);
    glNewList(sc->mesa_list, GL_COMPILE);
    for (long i = 0; i < m->npolys; i++) {
        glBegin(GL_POLYGON);
        for (int k = 0; k < m->verts; k++, v += 3, n += 3) {
            glNormal3fv(n);
            glVertex3fv(v);
        }
        glEnd();
    }
    glEndList();
}

static void upload_mesh(struct sbs_scene *sc)
{
    const struct sbs_mesh *m = &sc->mesh;
    size_t bytes = (size_t)m->npolys * (size_t)m->verts * 3 * sizeof(float);
    glGenBuffers(1, &sc->mesa_list);
    glBindBuffer(GL_ARRAY_BUFFER, sc->mesa_list);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(2 * bytes), NULL,
                 GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)bytes, m->pos);
    glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)bytes, (GLsizeiptr)bytes,
                    m->nrm);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

__attribute__((noinline))
static void mesa_mesh_frame(const struct sbs_scene *sc)
{
    const struct sbs_mesh *m = &sc->mesh;
    size_t bytes = (size_t)m->npolys * (size_t)m->verts * 3 * sizeof(float);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (m->from_object) {
        glCallList(sc->mesa_list);
        glFinish();
        return;
    }
    glBindBuffer(GL_ARRAY_BUFFER, sc->mesa_list);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, (const void *)0);
    glNormalPointer(GL_FLOAT, 0, (const void *)bytes);
    for (int p = 0; p < (m->passes > 1 ? m->passes : 1); p++)
        glDrawArrays(m->verts == 3 ? GL_TRIANGLES : GL_QUADS, 0,
                     (GLsizei)(m->npolys * m->verts));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glFinish();
}

/* ---- both --------------------------------------------------------------- */

static void common_state(struct sbs_scene *sc)
{
    sbs_mesa_bind(sc);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glShadeModel(GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    if (sc->kind == SBS_SHIPS) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    }
}

void sbs_mesa_setup(struct sbs_scene *sc)
{
    sc->mesa_px = malloc((size_t)sc->width * (size_t)sc->height *
                         sizeof *sc->mesa_px);
    if (!sc->mesa_px)
        bench_fail("out of memory for a %dx%d frame", sc->width, sc->height);
    sbs_mesa_bind(sc);
    if (sc->kind == SBS_SHIPS)
        record_ship_lists(sc);
    else if (sc->mesh.from_object)
        record_mesh_list(sc);
    else
        upload_mesh(sc);
}

void sbs_mesa_frames(struct sbs_scene *sc, int first, int frames)
{
    common_state(sc);
    if (sc->kind == SBS_SHIPS) {
        for (int f = first; f < first + frames; f++) {
            ships_frame(sc, f * SBS_FRAME_DT);
            glFinish();
        }
        return;
    }
    mesh_state(sc);
    for (int f = 0; f < frames; f++)
        mesa_mesh_frame(sc);
}

const unsigned int *sbs_mesa_pixels(struct sbs_scene *sc)
{
    if (bound == sc)
        glFinish();
    return sc->mesa_px; /* RGBA bytes = 0xAABBGGRR, bottom row first */
}

#endif
