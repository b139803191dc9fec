/* SPDX-License-Identifier: MIT */
/*
 * scene.h - ship scenes: the scene format of docs/scene-format.md, and
 * drawing a scene through the IRIS GL API.
 *
 * Shared by irisrender, its tests and the benchmarks; implemented by
 * cmd/scene.c and its parts in cmd/scene/ (parse.c, models.c, draw.c).
 * The life of a scene:
 *
 *     struct scene *s;
 *     if (scene_load("scenes/bridge.scene", &s, err, sizeof err) < 0) ...
 *     s->shade = SCENE_FLAT;                 (overrides, if any)
 *     scene_open_window(s);                  (or open your own window)
 *     if (scene_setup_models(s, err, sizeof err) < 0) ...
 *     for (each frame) { scene_draw_frame(s, t); swapbuffers(); ... }
 *     scene_free(s);
 *
 * World axes (docs/scene-format.md): x east, y up, z south, so north is
 * -z; metres; the sea surface is y = 0.  Headings, bearings and the sun's
 * azimuth are compass angles in degrees (0 north, 90 east).
 *
 * Functions that can fail return 0, or -1 with one line in err (errlen
 * bytes, always NUL-terminated): "file:line: what is wrong" for anything a
 * scene statement caused.
 */
#ifndef SCENE_H
#define SCENE_H

#include <stdio.h>

#include "irisgl.h"

#define SCENE_KNOT (1852.0 / 3600.0)    /* metres per second in a knot */

enum scene_shade { SCENE_FLAT, SCENE_GOURAUD };
enum scene_hidden { SCENE_ZBUFFER, SCENE_BACKFACE, SCENE_BOTH, SCENE_NONE };
enum scene_camera_kind { SCENE_CAMERA_EYE, SCENE_CAMERA_BRIDGE };

struct scene_camera {
    enum scene_camera_kind kind;
    long line;              /* its statement, 0 for the default camera */
    /* SCENE_CAMERA_BRIDGE: on ship `ship`, `height` metres above the
     * waterline and `forward` metres ahead of the ship's origin, looking
     * `bearing` degrees right of the bow and `elevation` degrees up. */
    size_t ship;
    double height, forward, bearing, elevation;
    /* SCENE_CAMERA_EYE: fixed in the world. */
    double eye[3], target[3], up[3];
};

/* One model file, shared by every ship that names it. */
struct scene_model {
    char *name;             /* as the scene wrote it: "ddg51" */
    long line;              /* the first ship statement naming it */
    /* filled by scene_setup_models: */
    char *path;             /* the file it was read from */
    irisgl_model *data;
    Object obj;             /* its display list, 0 before setup */
    float lo[3], hi[3];     /* bounding box in model coordinates */
};

struct scene_ship {
    char *name;             /* the label other statements use */
    long line;
    size_t model;           /* index into scene.models */
    double x, z;            /* position at time 0, metres */
    double heading;         /* degrees, compass, in [0, 360) */
    double speed;           /* knots, along the heading */
};

struct scene {
    char *name;             /* the file name messages use */
    char *dir;              /* its directory, for model paths */
    int width, height;      /* pixels */
    double fov;             /* vertical field of view, degrees */
    double znear, zfar;     /* clipping distances, metres */
    struct scene_camera camera;
    double sun_azimuth, sun_elevation;  /* degrees */
    float sky[3];           /* clear colour, 0..1 */
    float ambient[3];       /* the scene ambient light (lmodel AMBIENT) */
    char *ocean;            /* its material, or NULL: no ocean */
    long ocean_line;
    enum scene_shade shade;
    enum scene_hidden hidden;
    int lighting;           /* 0 or 1 */
    int backlit;            /* use the NAME_lit materials (thesis II.F.3) */

    struct scene_ship *ships;       /* drawn in this order */
    size_t nships;
    struct scene_model *models;
    size_t nmodels;

    /* Where scene_setup_models looks (scene_add_model_dir and
     * scene_set_materials; defaults build/ships then ships, and
     * materials.lib, all relative to the current directory). */
    char **model_dirs;
    size_t nmodel_dirs;
    char *materials_path;

    /* filled by scene_setup_models: */
    irisgl_matlib *matlib;
    long ocean_material;    /* lmdef index of the ocean's material */
    float ocean_colour[3];  /* its colour with lighting off */
    size_t npolygons;       /* polygons drawn per frame, ocean included */
};

/* Reads a scene from fp (name is used in messages); *out is the caller's,
 * released with scene_free. */
int scene_read(FILE *fp, const char *name, struct scene **out, char *err,
               size_t errlen);
/* Opens path ("-": standard input) and reads it. */
int scene_load(const char *path, struct scene **out, char *err,
               size_t errlen);
void scene_free(struct scene *s);

/* The model search path, in order (replaces the default path). */
int scene_add_model_dir(struct scene *s, const char *dir);
int scene_set_materials(struct scene *s, const char *path);

/* The keywords of the mode statements, shared with command-line options:
 * 0 and *out set, or -1 for an unknown word. */
int scene_parse_shade(const char *word, enum scene_shade *out);
int scene_parse_hidden(const char *word, enum scene_hidden *out);
int scene_parse_onoff(const char *word, int *out);

/* prefsize(width, height), winopen, RGBmode, doublebuffer, gconfig.
 * Returns the window's gid, or -1. */
long scene_open_window(const struct scene *s);

/* Reads materials.lib and every model, lmdefs the materials they use and
 * makes one display list per model.  Needs the current window.  Reads
 * s->backlit; the other modes may change between frames. */
int scene_setup_models(struct scene *s, char *err, size_t errlen);

/* Draws the frame at time t seconds into the current window's drawing
 * buffer (no swapbuffers, no output): projection, view, sun, modes, the
 * sky (czclear), the ocean, then the ships in scene order. */
void scene_draw_frame(struct scene *s, double t);

/* Where ship i is at time t: pos (y = 0) and heading in degrees. */
void scene_ship_pose(const struct scene *s, size_t i, double t,
                     double pos[3], double *heading);

/* The camera at time t: eye position, unit view direction, up vector. */
void scene_camera_at(const struct scene *s, double t, double eye[3],
                     double dir[3], double up[3]);

/* The viewing matrix at time t (world to eye, IRIS GL row vectors: the
 * matrix scene_draw_frame loads). */
void scene_view_matrix(const struct scene *s, double t, Matrix m);

#endif
