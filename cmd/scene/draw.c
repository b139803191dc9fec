/* SPDX-License-Identifier: MIT */
/*
 * draw.c - a scene's frames: where the ships and the camera are at a
 * time, the viewing matrix, and drawing one frame through the IRIS GL
 * API (projection, view, sun, modes, sky, ocean, ships; see
 * scene_draw_frame in scene.h).
 *
 * World axes (docs/scene-format.md): x east, y up, z south; compass
 * angles in degrees.
 */
#include "parts.h"

#include <string.h>

/* lmdef indices of the scene's own light and lighting model (the
 * materials' indices are models.c's). */
#define SUN_LIGHT 1
#define SCENE_LMODEL 1

/* ====================================================================== */
/* Poses and the view                                                     */
/* ====================================================================== */

/* Ships run straight along their headings at their speeds, the
 * animation of docs/scene-format.md. */
void scene_ship_pose(const struct scene *s, size_t i, double t,
                     double pos[3], double *heading)
{
    const struct scene_ship *sh = &s->ships[i];
    double run = sh->speed * SCENE_KNOT * t, d[3];

    scene_compass_vector(sh->heading, 0, d);
    pos[0] = sh->x + run * d[0];
    pos[1] = 0;
    pos[2] = sh->z + run * d[2];
    if (heading)
        *heading = sh->heading;
}

void scene_camera_at(const struct scene *s, double t, double eye[3],
                     double dir[3], double up[3])
{
    const struct scene_camera *c = &s->camera;
    double pos[3], heading, bow[3];
    int k;

    if (c->kind == SCENE_CAMERA_EYE) {
        for (k = 0; k < 3; k++) {
            eye[k] = c->eye[k];
            dir[k] = c->target[k] - c->eye[k];
            up[k] = c->up[k];
        }
        igl_normalize3(dir);
        return;
    }
    /* On the bridge: the ship carries the eye, and the view is a relative
     * bearing (right of the bow) and an elevation. */
    scene_ship_pose(s, c->ship, t, pos, &heading);
    scene_compass_vector(heading, 0, bow);
    for (k = 0; k < 3; k++)
        eye[k] = pos[k] + c->forward * bow[k];
    eye[1] += c->height;
    scene_compass_vector(heading + c->bearing, c->elevation, dir);
    up[0] = up[2] = 0;
    up[1] = 1;
}

/* The usual look-at basis, in IRIS GL's row-vector layout: v_eye = v M,
 * so the camera's side, up and backward axes are the matrix's columns. */
void scene_view_matrix(const struct scene *s, double t, Matrix m)
{
    double eye[3], f[3], up[3], side[3], u[3];
    int k;

    scene_camera_at(s, t, eye, f, up);
    igl_cross3(f, up, side);
    igl_normalize3(side);
    igl_cross3(side, f, u);
    for (k = 0; k < 3; k++) {
        m[k][0] = (float)side[k];
        m[k][1] = (float)u[k];
        m[k][2] = (float)-f[k];
        m[k][3] = 0;
    }
    m[3][0] = (float)-igl_dot3(side, eye);
    m[3][1] = (float)-igl_dot3(u, eye);
    m[3][2] = (float)igl_dot3(f, eye);
    m[3][3] = 1;
}

/* ====================================================================== */
/* Drawing                                                                */
/* ====================================================================== */

long scene_open_window(const struct scene *s)
{
    long gid;

    prefsize(s->width, s->height);
    gid = winopen("irisrender");
    if (gid < 0)
        return -1;
    RGBmode();
    doublebuffer();
    gconfig();
    return gid;
}

/* The sun as an infinite light (w = 0) and the scene ambient; redefined
 * each frame so a program may change them between frames. */
static void define_sun(const struct scene *s)
{
    double d[3];
    float light[10], model[7];

    scene_compass_vector(s->sun_azimuth, s->sun_elevation, d);
    light[0] = LCOLOR;
    light[1] = light[2] = light[3] = 1;
    light[4] = POSITION;
    light[5] = (float)d[0];
    light[6] = (float)d[1];
    light[7] = (float)d[2];
    light[8] = 0;
    light[9] = LMNULL;
    lmdef(DEFLIGHT, SUN_LIGHT, 10, light);
    model[0] = AMBIENT;
    memcpy(model + 1, s->ambient, sizeof s->ambient);
    model[4] = LOCALVIEWER;
    model[5] = 0;
    model[6] = LMNULL;
    lmdef(DEFLMODEL, SCENE_LMODEL, 7, model);
}

/* Thesis chapter III: the z-buffer, backface removal, both, or none
 * (polygons simply painted in drawing order, the thesis's baseline). */
static void set_modes(const struct scene *s)
{
    shademodel(s->shade == SCENE_FLAT ? FLAT : GOURAUD);
    zbuffer(s->hidden == SCENE_ZBUFFER || s->hidden == SCENE_BOTH);
    backface(s->hidden == SCENE_BACKFACE || s->hidden == SCENE_BOTH);
    lmbind(LMODEL, s->lighting ? SCENE_LMODEL : 0);
}

static unsigned long pack_colour(const float c[3])
{
    unsigned long r = (unsigned long)lround(c[0] * 255.0);
    unsigned long g = (unsigned long)lround(c[1] * 255.0);
    unsigned long b = (unsigned long)lround(c[2] * 255.0);

    return 0xff000000UL | b << 16 | g << 8 | r;
}

/* Thesis IV.C.2: "The water doesn't cost anything since it can be created
 * of one polygon."  A square centred under the eye reaching the far clip
 * distance, so its edge lies at the horizon; it is counter-clockwise seen
 * from above, facing up. */
static void draw_ocean(const struct scene *s, const double eye[3])
{
    static const float up[3] = {0, 1, 0};
    static const int corner[4][2] = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}};
    float r = (float)s->zfar, v[3];
    int i;

    if (!s->ocean)
        return;
    scene_bind_material(s, s->ocean_material);
    bgnpolygon();
    n3f(up);
    for (i = 0; i < 4; i++) {
        v[0] = (float)eye[0] + r * (float)corner[i][0];
        v[1] = 0;
        v[2] = (float)eye[2] + r * (float)corner[i][1];
        v3f(v);
    }
    endpolygon();
}

/* A model has its bow at +x and starboard at +z; rot(90 - heading) about
 * y turns +x to the compass heading (0: -z, 90: +x). */
static void draw_ship(const struct scene *s, size_t i, double t)
{
    double pos[3], heading;

    scene_ship_pose(s, i, t, pos, &heading);
    pushmatrix();
    translate((Coord)pos[0], 0, (Coord)pos[2]);
    rot((float)(90.0 - heading), 'y');
    callobj(s->models[s->ships[i].model].obj);
    popmatrix();
}

void scene_draw_frame(struct scene *s, double t)
{
    Matrix view;
    double eye[3], dir[3], up[3];
    long w, h;
    size_t i;

    getsize(&w, &h);
    mmode(MVIEWING);
    perspective((Angle)lround(s->fov * 10), (float)w / (float)h,
                (Coord)s->znear, (Coord)s->zfar);
    define_sun(s);
    scene_view_matrix(s, t, view);
    loadmatrix(view);
    /* Bound after the viewing matrix, so the sun's direction is taken in
     * world coordinates and stays put as the camera turns. */
    lmbind(LIGHT0, SUN_LIGHT);
    set_modes(s);
    czclear(pack_colour(s->sky), getgdesc(GD_ZMAX));
    scene_camera_at(s, t, eye, dir, up);
    draw_ocean(s, eye);
    /* In scene order: with backface removal alone a later ship paints
     * over an earlier one, nearer or not (thesis III.B, Figure 3.3). */
    for (i = 0; i < s->nships; i++)
        draw_ship(s, i, t);
}
