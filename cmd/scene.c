/* SPDX-License-Identifier: MIT */
/*
 * scene.c - the scene code's core (see scene.h for the interface): a
 * struct scene's defaults, its release, and where its models and
 * materials are looked for.
 *
 * The scene is the thesis's situational view (chapters I and IV): the
 * view from the bridge of a ship, with up to four other ships, the ocean
 * as one polygon and the sun as one infinite light.  Its parts, in
 * cmd/scene/ (parts.h lists them): parse.c reads the scene format
 * (docs/scene-format.md), models.c loads the models and materials through
 * the library's model API and records their display lists, and draw.c
 * draws a frame through the IRIS GL API.  Nothing here writes files;
 * irisrender and the benchmarks decide what to do with a frame.
 *
 * Self-contained (libc, irisgl.h and the library's base kit only), so a
 * benchmark or a test can link the scene objects without the tools'
 * util.o.
 */
#include "scene.h"
#include "scene/parts.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ====================================================================== */
/* The scene and its defaults                                             */
/* ====================================================================== */

static void set_defaults(struct scene *s)
{
    static const float sky[3] = {0.62f, 0.74f, 0.86f};
    static const float ambient[3] = {0.2f, 0.2f, 0.2f};

    s->width = 1280;                /* the IRIS-4D/70G's screen */
    s->height = 1024;
    s->fov = 45;
    s->znear = 1;
    s->zfar = 100000;
    s->camera.kind = SCENE_CAMERA_EYE;
    s->camera.eye[1] = 20;          /* 20 m up, looking north */
    s->camera.target[1] = 20;
    s->camera.target[2] = -1000;
    s->camera.up[1] = 1;
    s->sun_azimuth = 135;
    s->sun_elevation = 40;
    memcpy(s->sky, sky, sizeof sky);
    memcpy(s->ambient, ambient, sizeof ambient);
    /* Thesis III.C: the z-buffer, with Gouraud shading and lighting (the
     * ~1000-polygon, ~4 frames/s configuration of IV.C.2). */
    s->shade = SCENE_GOURAUD;
    s->hidden = SCENE_ZBUFFER;
    s->lighting = 1;
}

void scene_free(struct scene *s)
{
    size_t i;

    if (!s)
        return;
    for (i = 0; i < s->nships; i++)
        free(s->ships[i].name);
    for (i = 0; i < s->nmodels; i++) {
        scene_release_model(&s->models[i]);
        free(s->models[i].name);
    }
    for (i = 0; i < s->nmodel_dirs; i++)
        free(s->model_dirs[i]);
    free(s->ships);
    free(s->models);
    free(s->model_dirs);
    free(s->materials_path);
    irisgl_matlib_free(s->matlib);
    free(s->ocean);
    free(s->name);
    free(s->dir);
    free(s);
}

struct scene *scene_new(const char *name, const char *path)
{
    struct scene *s = calloc(1, sizeof *s);
    const char *slash = path ? strrchr(path, '/') : NULL;

    if (!s)
        return NULL;
    set_defaults(s);
    s->name = igl_strdup(name);
    s->ocean = igl_strdup("ocean");
    s->dir = malloc(slash ? (size_t)(slash - path) + 2 : 2);
    if (!s->name || !s->ocean || !s->dir) {
        scene_free(s);
        return NULL;
    }
    if (slash)
        snprintf(s->dir, (size_t)(slash - path) + 2, "%.*s",
                 (int)(slash - path + 1), path);
    else
        strcpy(s->dir, "");
    return s;
}

int scene_add_model_dir(struct scene *s, const char *dir)
{
    size_t cap = s->nmodel_dirs;
    char *d = igl_strdup(dir);
    char **grown;

    if (!d)
        return -1;
    grown = realloc(s->model_dirs, (cap + 1) * sizeof *grown);
    if (!grown) {
        free(d);
        return -1;
    }
    s->model_dirs = grown;
    s->model_dirs[s->nmodel_dirs++] = d;
    return 0;
}

int scene_set_materials(struct scene *s, const char *path)
{
    char *p = igl_strdup(path);

    if (!p)
        return -1;
    free(s->materials_path);
    s->materials_path = p;
    return 0;
}

