/* SPDX-License-Identifier: MIT */
/*
 * parts.h - what the parts of the scene code share with one another and
 * no user of scene.h needs:
 *
 *   cmd/scene.c          the struct scene's life: defaults, free, paths
 *   cmd/scene/parse.c    the scene format, read into a struct scene
 *   cmd/scene/models.c   finding and loading models and materials, and
 *                        recording one display list per model
 *   cmd/scene/draw.c     poses, the view, and drawing a frame
 */
#ifndef SCENE_PARTS_H
#define SCENE_PARTS_H

#include <math.h>

#include "../scene.h"
#include "base.h"
#include "vec.h"

#define SCENE_PI 3.14159265358979323846
#define SCENE_DEG (SCENE_PI / 180.0)

/* A new scene with the format's defaults, its messages naming name and
 * its model paths relative to path's directory (path NULL: the current
 * one); NULL when out of memory. */
struct scene *scene_new(const char *name, const char *path);

/* Releases what scene_setup_models made for model m (models.c). */
void scene_release_model(struct scene_model *m);

/* lmbind(MATERIAL, index) and the colour it shows unlit (models.c). */
void scene_bind_material(const struct scene *s, long index);

/* The unit vector of compass bearing b (degrees) at elevation e: north is
 * -z, east +x, up +y. */
static inline void scene_compass_vector(double b, double e, double out[3])
{
    out[0] = sin(b * SCENE_DEG) * cos(e * SCENE_DEG);
    out[1] = sin(e * SCENE_DEG);
    out[2] = -cos(b * SCENE_DEG) * cos(e * SCENE_DEG);
}

#endif
