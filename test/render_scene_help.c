/* SPDX-License-Identifier: MIT */
/*
 * render_scene_help.c - see render_scene_help.h.
 */
#include "render_scene_help.h"

#include "harness.h"
#include "vec.h"
#include "../cmd/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ==================================================================== */
/* Helpers                                                               */
/* ==================================================================== */

const char *rs_build_dir(void)
{
    const char *b = getenv("BUILD");
    return b && *b ? b : "build";
}

const char *rs_ships_dir(void)
{
    static char dir[512];
    snprintf(dir, sizeof dir, "%s/ships", rs_build_dir());
    return dir;
}

/* Parses text as a scene named "t.scene"; NULL with the message in err. */
struct scene *rs_parse(const char *text, char *err, size_t errlen)
{
    static char newline[] = "\n";
    struct scene *s = NULL;
    FILE *fp;

    /* fmemopen of an empty buffer is not portable: "" reads as "\n" */
    fp = *text ? fmemopen((void *)text, strlen(text), "r")
               : fmemopen(newline, 1, "r");
    if (!fp) {
        snprintf(err, errlen, "fmemopen failed");
        return NULL;
    }
    if (scene_read(fp, "t.scene", &s, err, errlen) < 0)
        s = NULL;
    fclose(fp);
    return s;
}

/* A scene the case expects to be good, with the build's ships. */
struct scene *rs_good(const char *text)
{
    char err[1024];
    struct scene *s = rs_parse(text, err, sizeof err);

    if (!s) {
        test_fail(__FILE__, __LINE__, "scene rejected: %s", err);
        return NULL;
    }
    scene_add_model_dir(s, rs_ships_dir());
    return s;
}

unsigned rs_rgb(unsigned p)
{
    return p & 0xffffffu;
}

unsigned rs_pixel(const struct frame *f, int x, int y)
{
    return rs_rgb(f->px[(size_t)y * (size_t)f->w + (size_t)x]);
}

unsigned rs_pack(const float c[3])
{
    return (unsigned)lround(c[0] * 255.0) |
           (unsigned)lround(c[1] * 255.0) << 8 |
           (unsigned)lround(c[2] * 255.0) << 16;
}

int rs_channel_diff(unsigned a, unsigned b)
{
    int d = 0, k;

    for (k = 0; k < 3; k++) {
        int x = (int)((a >> (8 * k)) & 255) - (int)((b >> (8 * k)) & 255);
        if (abs(x) > d)
            d = abs(x);
    }
    return d;
}

/* Opens the scene's window, sets up its models, draws time t and keeps a
 * copy of the visible frame.  0, or -1 after reporting. */
int rs_render(struct scene *s, double t, struct frame *f)
{
    char err[1024];
    irisgl_framebuffer fb;
    long gid = scene_open_window(s);
    size_t n;

    memset(f, 0, sizeof *f);
    if (gid < 0) {
        test_fail(__FILE__, __LINE__, "scene_open_window failed");
        return -1;
    }
    if (scene_setup_models(s, err, sizeof err) < 0) {
        test_fail(__FILE__, __LINE__, "setup: %s", err);
        winclose(gid);
        return -1;
    }
    scene_draw_frame(s, t);
    swapbuffers();
    irisgl_get_framebuffer(&fb);
    n = (size_t)fb.width * (size_t)fb.height;
    f->w = fb.width;
    f->h = fb.height;
    f->px = malloc(n * sizeof *f->px);
    if (f->px)
        memcpy(f->px, fb.front, n * sizeof *f->px);
    winclose(gid);
    return f->px ? 0 : -1;
}

/* Parses text and renders it at time t. */
int rs_render_text(const char *text, double t, struct frame *f)
{
    struct scene *s = rs_good(text);
    int rc;

    if (!s)
        return -1;
    rc = rs_render(s, t, f);
    scene_free(s);
    return rc;
}

/* The compass: north -z, east +x, up +y. */
void rs_compass(double bearing, double elev, double out[3])
{
    out[0] = sin(bearing * DEG) * cos(elev * DEG);
    out[1] = sin(elev * DEG);
    out[2] = -cos(bearing * DEG) * cos(elev * DEG);
}

struct cam rs_make_cam(const double eye[3], const double target[3],
                           const double up[3], double fov, int w, int h)
{
    struct cam c;
    int k;

    for (k = 0; k < 3; k++) {
        c.eye[k] = eye[k];
        c.f[k] = target[k] - eye[k];
    }
    igl_normalize3(c.f);
    igl_cross3(c.f, up, c.s);
    igl_normalize3(c.s);
    igl_cross3(c.s, c.f, c.u);
    c.tanhalf = tan(fov / 2 * DEG);
    c.aspect = (double)w / h;
    c.w = w;
    c.h = h;
    return c;
}

/* World point to window coordinates (pixel edges 0..w, y up); -1 if it
 * is behind the eye. */
int rs_project(const struct cam *c, const double p[3], double *x,
               double *y)
{
    double d[3] = {p[0] - c->eye[0], p[1] - c->eye[1], p[2] - c->eye[2]};
    double ze = igl_dot3(d, c->f);

    if (ze <= 0)
        return -1;
    *x = (igl_dot3(d, c->s) / (ze * c->tanhalf * c->aspect) + 1) / 2 * c->w;
    *y = (igl_dot3(d, c->u) / (ze * c->tanhalf) + 1) / 2 * c->h;
    return 0;
}

/* A model point (bow +x, up +y, starboard +z) of a ship at (x, z) with a
 * compass heading, in world coordinates. */
void rs_ship_point(double x, double z, double heading,
                   const double local[3], double out[3])
{
    double bow[3], stbd[3];

    rs_compass(heading, 0, bow);
    rs_compass(heading + 90, 0, stbd);
    out[0] = x + local[0] * bow[0] + local[2] * stbd[0];
    out[1] = local[1];
    out[2] = z + local[0] * bow[2] + local[2] * stbd[2];
}

/* The window rectangle holding a ship's bounding box, the part under
 * ymin cut off (ymin -1e9: the whole box). */
struct rect rs_ship_rect(const struct cam *c, const struct scene_model *m,
                             double x, double z, double heading, double ymin)
{
    struct rect r = {1e9, 1e9, -1e9, -1e9};
    double local[3], world[3], px, py;
    int i;

    for (i = 0; i < 8; i++) {
        local[0] = i & 1 ? m->hi[0] : m->lo[0];
        local[1] = i & 2 ? m->hi[1] : m->lo[1];
        local[2] = i & 4 ? m->hi[2] : m->lo[2];
        if (local[1] < ymin)
            local[1] = ymin;
        rs_ship_point(x, z, heading, local, world);
        if (rs_project(c, world, &px, &py) < 0)
            continue;
        r.x0 = px < r.x0 ? px : r.x0;
        r.x1 = px > r.x1 ? px : r.x1;
        r.y0 = py < r.y0 ? py : r.y0;
        r.y1 = py > r.y1 ? py : r.y1;
    }
    return r;
}

int rs_in_rect(const struct rect *r, int x, int y, double grow)
{
    double cx = x + 0.5, cy = y + 0.5;
    return cx >= r->x0 - grow && cx <= r->x1 + grow && cy >= r->y0 - grow &&
           cy <= r->y1 + grow;
}

const char *rs_write_file(const char *name, const char *text)
{
    static char path[512];
    char cmd[600];
    FILE *fp;

    snprintf(cmd, sizeof cmd, "mkdir -p %s/test/render", rs_build_dir());
    test_capture(cmd, NULL);
    snprintf(path, sizeof path, "%s/test/render/%s", rs_build_dir(), name);
    fp = fopen(path, "w");
    if (!fp)
        return path;
    fputs(text, fp);
    fclose(fp);
    return path;
}

/* A 40 x 10 x 20 m white box in ship coordinates (no bottom). */
const char rs_box_ship[] =
    "Inside-pt\n0 5 0\nMaterial\nwhite\n"
    "snorm\n4\n-20 0 10\n20 0 10\n20 10 10\n-20 10 10\n"
    "snorm\n4\n-20 0 -10\n-20 10 -10\n20 10 -10\n20 0 -10\n"
    "snorm\n4\n-20 10 -10\n-20 10 10\n20 10 10\n20 10 -10\n"
    "snorm\n4\n20 0 -10\n20 10 -10\n20 10 10\n20 0 10\n"
    "snorm\n4\n-20 0 -10\n-20 0 10\n-20 10 10\n-20 10 -10\n";
