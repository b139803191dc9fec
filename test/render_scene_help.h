/* SPDX-License-Identifier: MIT */
/*
 * render_scene_help.h - helpers shared by the test_render_scene_*
 * programs: scenes parsed and rendered into small frames, and the
 * camera geometry the expected pictures are worked out from.
 */
#ifndef TEST_RENDER_SCENE_HELP_H
#define TEST_RENDER_SCENE_HELP_H

#include <stddef.h>

#include "harness.h"
#include "vec.h"

#include "../cmd/scene.h"

#define PI 3.14159265358979323846

#define DEG (PI / 180.0)

/* ==================================================================== */
/* Helpers                                                               */
/* ==================================================================== */

const char *rs_build_dir(void);

const char *rs_ships_dir(void);

/* Parses text as a scene named "t.scene"; NULL with the message in err. */
struct scene *rs_parse(const char *text, char *err, size_t errlen);

/* A scene the case expects to be good, with the build's ships. */
struct scene *rs_good(const char *text);

struct frame {
    int w, h;
    unsigned *px;               /* 0xAABBGGRR, row 0 at the bottom */
};

unsigned rs_rgb(unsigned p);

unsigned rs_pixel(const struct frame *f, int x, int y);

unsigned rs_pack(const float c[3]);

int rs_channel_diff(unsigned a, unsigned b);

/* Opens the scene's window, sets up its models, draws time t and keeps a
 * copy of the visible frame.  0, or -1 after reporting. */
int rs_render(struct scene *s, double t, struct frame *f);

/* Parses text and renders it at time t. */
int rs_render_text(const char *text, double t, struct frame *f);

/* --- the test's own camera model (docs/scene-format.md) -------------- */

struct cam {
    double eye[3], f[3], s[3], u[3];
    double tanhalf, aspect;
    int w, h;
};

/* The compass: north -z, east +x, up +y. */
void rs_compass(double bearing, double elev, double out[3]);

struct cam rs_make_cam(const double eye[3], const double target[3],
                           const double up[3], double fov, int w, int h);

/* World point to window coordinates (pixel edges 0..w, y up); -1 if it
 * is behind the eye. */
int rs_project(const struct cam *c, const double p[3], double *x,
               double *y);

/* A model point (bow +x, up +y, starboard +z) of a ship at (x, z) with a
 * compass heading, in world coordinates. */
void rs_ship_point(double x, double z, double heading,
                   const double local[3], double out[3]);

struct rect {
    double x0, y0, x1, y1;
};

/* The window rectangle holding a ship's bounding box, the part under
 * ymin cut off (ymin -1e9: the whole box). */
struct rect rs_ship_rect(const struct cam *c, const struct scene_model *m,
                             double x, double z, double heading, double ymin);

int rs_in_rect(const struct rect *r, int x, int y, double grow);

const char *rs_write_file(const char *name, const char *text);

extern const char rs_box_ship[];

#endif
