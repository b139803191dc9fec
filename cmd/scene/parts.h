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
#include <stdarg.h>

#include "../scene.h"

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

/* "name:line: message" (just "name: message" when line is 0) in err;
 * returns -1. */
int scene_vfail(char *err, size_t errlen, const char *name, long line,
                const char *fmt, va_list ap);
int scene_fail(char *err, size_t errlen, const char *name, long line,
               const char *fmt, ...) __attribute__((format(printf, 5, 6)));

char *scene_strdup(const char *s);

/* The unit vector of compass bearing b (degrees) at elevation e: north is
 * -z, east +x, up +y. */
static inline void scene_compass_vector(double b, double e, double out[3])
{
    out[0] = sin(b * SCENE_DEG) * cos(e * SCENE_DEG);
    out[1] = sin(e * SCENE_DEG);
    out[2] = -cos(b * SCENE_DEG) * cos(e * SCENE_DEG);
}

static inline double scene_dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void scene_cross3(const double a[3], const double b[3],
                                double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static inline double scene_normalise3(double v[3])
{
    double n = sqrt(scene_dot3(v, v));

    if (n > 0) {
        v[0] /= n;
        v[1] /= n;
        v[2] /= n;
    }
    return n;
}

#endif
