/* SPDX-License-Identifier: MIT */
/*
 * test_render_scene_views.c - the renderer's scene code (cmd/scene.c), linked
 * in: every statement of the scene format parsed (a table), every kind of
 * bad scene rejected with its line number (a table), model and material
 * errors at setup, and rendered scenes checked against geometry the test
 * works out itself from docs/scene-format.md: the horizon row, where each
 * ship's bounding box lands, the compass and the handedness of a heading,
 * the bridge camera riding its ship, flat against Gouraud, the drawing
 * order errors of backface removal alone (thesis III.B) that the z-buffer
 * removes, and lighting off.
 *
 * Images are small (at most 320x240) so the whole program runs in a
 * second or two, sanitizers included.  The ship models are the build's
 * ($BUILD/ships), the materials the tree's materials.lib.
 *
 * This program: the sun, ships moving, the cameras, the horizon, where
 * ships land and which way they head.
 */
#include "harness.h"
#include "vec.h"

#include "../cmd/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "render_scene_help.h"

/* The centre pixel of a white box seen from the west, the sun at the
 * given azimuth on the horizon. */
static unsigned box_face(double sun_azimuth)
{
    char text[1024];
    struct frame f;
    unsigned p;

    snprintf(text, sizeof text, "size 64 48\nfov 30\nlighting on\n"
             "camera eye -100 5 0 target 0 5 0\nsun %g 0\n"
             "ship b %s at 0 0 heading 0\n", sun_azimuth,
             rs_write_file("box.ship", rs_box_ship));
    if (rs_render_text(text, 0, &f) < 0)
        return 0;
    p = rs_pixel(&f, f.w / 2, f.h / 2);
    free(f.px);
    return p;
}

/* The sun is bound after the viewing matrix, so it stays in the world:
 * behind a camera looking east it lights the face the camera sees, in
 * front of it (behind the box) it leaves that face to the ambient. */
static void test_sun_is_fixed_in_the_world(void)
{
    unsigned behind = box_face(270), ahead = box_face(90);

    CHECK((behind & 255) > 200, "sun behind the camera: face %06x", behind);
    CHECK((ahead & 255) < 80, "sun behind the box: face %06x", ahead);
}

/* ==================================================================== */
/* Poses and cameras                                                     */
/* ==================================================================== */

static void test_ships_move_by_speed_times_time(void)
{
    struct scene *s = rs_good("ship e ddg51 at 10 20 heading 90 speed 36\n"
                              "ship n ffg7 at 0 0 heading 0 speed 10\n"
                              "ship s vlcc at 0 0 heading 180 speed 1\n"
                              "ship w cvn68 at 0 0 heading 225 speed 20\n");
    double p[3], h, v = 1852.0 / 3600.0;

    if (!s)
        return;
    scene_ship_pose(s, 0, 100, p, &h);
    CHECK_NEAR(p[0], 10 + 36 * v * 100, 1e-6, "east ship x");
    CHECK_NEAR(p[2], 20, 1e-9, "east ship z");
    CHECK_NEAR(h, 90, 1e-9, "heading");
    scene_ship_pose(s, 1, 60, p, NULL);
    CHECK_NEAR(p[2], -10 * v * 60, 1e-6, "north ship runs to -z");
    scene_ship_pose(s, 2, 3600, p, NULL);
    CHECK_NEAR(p[2], 1852, 1e-6, "1 knot for an hour is 1852 m south");
    scene_ship_pose(s, 3, 10, p, NULL);
    CHECK_NEAR(p[0], -20 * v * 10 / sqrt(2), 1e-6, "south-west ship x");
    CHECK_NEAR(p[2], 20 * v * 10 / sqrt(2), 1e-6, "south-west ship z");
    scene_free(s);
}

static void test_bridge_camera_pose(void)
{
    struct scene *s = rs_good("ship own ddg51 at 100 50 heading 90 speed 20\n"
                              "camera bridge own height 16 forward 30 "
                              "bearing -90 elevation -10\n");
    double eye[3], dir[3], up[3], run = 20 * 1852.0 / 3600.0 * 5;

    if (!s)
        return;
    scene_camera_at(s, 5, eye, dir, up);
    CHECK_NEAR(eye[0], 100 + run + 30, 1e-6, "eye x (ship, then forward)");
    CHECK_NEAR(eye[1], 16, 1e-9, "eye height");
    CHECK_NEAR(eye[2], 50, 1e-9, "eye z");
    /* heading 90 and 90 to port: looking north, 10 degrees down */
    CHECK_NEAR(dir[0], 0, 1e-9, "dir x");
    CHECK_NEAR(dir[1], -sin(10 * DEG), 1e-9, "dir y");
    CHECK_NEAR(dir[2], -cos(10 * DEG), 1e-9, "dir z");
    CHECK(up[0] == 0 && up[1] == 1 && up[2] == 0, "up is +y");
    scene_free(s);
}

/* ==================================================================== */
/* Rendering: sky, ocean, horizon                                        */
/* ==================================================================== */

/* Above the predicted horizon row every pixel is the sky colour, below it
 * one ocean colour (a single polygon with one normal and an infinite
 * viewer is uniform).  pitch: the camera's elevation in degrees. */
static void check_horizon(const char *text, double pitch, double fov,
                          const char *what)
{
    struct scene *s = rs_good(text);
    struct frame f;
    double yh;
    unsigned sky, ocean;
    long bad = 0, sky_rows = 0, ocean_rows = 0;
    int x, y;

    if (!s || rs_render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    yh = (1 - tan(pitch * DEG) / tan(fov / 2 * DEG)) / 2 * f.h;
    sky = rs_pack(s->sky);
    ocean = rs_pixel(&f, f.w / 2, 0);
    CHECK(ocean != sky, "%s: the bottom row is sky", what);
    for (y = 0; y < f.h; y++) {
        double c = y + 0.5;
        if (fabs(c - yh) < 1.0)
            continue;
        if (c > yh)
            sky_rows++;
        else
            ocean_rows++;
        for (x = 0; x < f.w; x++)
            bad += rs_pixel(&f, x, y) != (c > yh ? sky : ocean);
    }
    CHECK(bad == 0, "%s: %ld pixels on the wrong side of the horizon at "
          "row %.2f", what, bad, yh);
    CHECK(sky_rows > 5 && ocean_rows > 5, "%s: horizon at %.1f is not in "
          "the picture", what, yh);
    if (!s->lighting)
        CHECK(rs_channel_diff(ocean, rs_pack(s->ocean_colour)) <= 1,
              "%s: unlit ocean %06x, want %06x", what, ocean,
              rs_pack(s->ocean_colour));
    free(f.px);
    scene_free(s);
}

static void test_horizon_level_camera(void)
{
    check_horizon("size 160 120\nfov 40\nlighting off\n"
                  "camera eye 0 20 0 target 0 20 -100\n", 0, 40, "level");
}

static void test_horizon_camera_looking_down(void)
{
    char text[256];

    snprintf(text, sizeof text, "size 160 120\nfov 50\n"
             "camera eye 5 30 7 target 105 %.9f 7\n", 30 - 100 * tan(6 * DEG));
    check_horizon(text, -6, 50, "6 degrees down");
}

static void test_horizon_bridge_camera(void)
{
    /* forward 200: the own ship is behind the eye */
    check_horizon("size 160 120\nfov 40\nsky 0.9 0.3 0.1\n"
                  "ship own ddg51 at 0 0 heading 45\n"
                  "camera bridge own height 16 forward 200 elevation 4\n",
                  4, 40, "bridge, 4 degrees up");
}

static void test_no_ocean(void)
{
    struct frame f;
    size_t i, n, bad = 0;
    struct scene *s = rs_good("size 40 30\nocean none\nsky 0.2 0.4 0.6");

    if (!s || rs_render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    n = (size_t)f.w * (size_t)f.h;
    for (i = 0; i < n; i++)
        bad += rs_rgb(f.px[i]) != rs_pack(s->sky);
    CHECK(bad == 0, "%zu pixels are not sky without an ocean", bad);
    CHECK(s->npolygons == 0, "%zu polygons", s->npolygons);
    free(f.px);
    scene_free(s);
}

/* ==================================================================== */
/* Rendering: where the ships are                                        */
/* ==================================================================== */

struct placed {
    const char *model;
    double range, bearing, heading;
};

/* Four ships around a camera at the origin looking north. */
static const struct placed placed[] = {
    {"ddg51", 600, -14, 90},
    {"ffg7", 1200, 12, 270},
    {"cvn68", 2500, -1, 45},
    {"vlcc", 3500, 19, 120},
};
#define NPLACED (sizeof placed / sizeof placed[0])

static void test_ships_where_geometry_predicts(void)
{
    static const double eye[3] = {0, 15, 0}, target[3] = {0, 15, -1000},
                        up[3] = {0, 1, 0};
    char text[2048];
    size_t o, i, outside_bad = 0;
    struct rect full[NPLACED], above[NPLACED];
    double pos[NPLACED][2];
    struct scene *s;
    struct frame f;
    struct cam c;
    unsigned sky, ocean;
    int x, y;

    o = (size_t)snprintf(text, sizeof text, "size 320 240\nfov 40\n"
                         "camera eye 0 15 0 target 0 15 -1000\n"
                         "sun 180 40\nbacklit on\n");
    for (i = 0; i < NPLACED; i++) {
        double d[3];
        rs_compass(placed[i].bearing, 0, d);
        pos[i][0] = placed[i].range * d[0];
        pos[i][1] = placed[i].range * d[2];
        o += (size_t)snprintf(text + o, sizeof text - o,
                              "ship s%zu %s at %.4f %.4f heading %g\n", i,
                              placed[i].model, pos[i][0], pos[i][1],
                              placed[i].heading);
    }
    s = rs_good(text);
    if (!s || rs_render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    c = rs_make_cam(eye, target, up, 40, f.w, f.h);
    sky = rs_pack(s->sky);
    ocean = rs_pixel(&f, f.w / 2, 0);
    for (i = 0; i < NPLACED; i++) {
        const struct scene_model *m = &s->models[s->ships[i].model];
        full[i] = rs_ship_rect(&c, m, pos[i][0], pos[i][1], placed[i].heading,
                               -1e9);
        above[i] = rs_ship_rect(&c, m, pos[i][0], pos[i][1], placed[i].heading,
                                0);
    }
    /* inside each box (above the water) the ship covers a good part */
    for (i = 0; i < NPLACED; i++) {
        long in = 0, ship = 0;
        for (y = 0; y < f.h; y++)
            for (x = 0; x < f.w; x++) {
                unsigned p = rs_pixel(&f, x, y);
                if (!rs_in_rect(&above[i], x, y, 0))
                    continue;
                in++;
                ship += p != sky && p != ocean;
            }
        CHECK(in > 20, "%s: box %.1f..%.1f x %.1f..%.1f is %ld pixels",
              placed[i].model, above[i].x0, above[i].x1, above[i].y0,
              above[i].y1, in);
        CHECK(ship * 5 > in, "%s: only %ld of the %ld pixels in its box "
              "differ from sky and ocean", placed[i].model, ship, in);
    }
    /* and outside every box there is only sky and ocean */
    for (y = 0; y < f.h; y++)
        for (x = 0; x < f.w; x++) {
            unsigned p = rs_pixel(&f, x, y);
            int inside = 0;
            for (i = 0; i < NPLACED; i++)
                inside |= rs_in_rect(&full[i], x, y, 1.5);
            outside_bad += !inside && p != sky && p != ocean;
        }
    CHECK(outside_bad == 0, "%zu ship pixels outside every predicted box",
          outside_bad);
    free(f.px);
    scene_free(s);
}

/* Seen from above with north up, a carrier heading north has its island
 * (its top dark grey, starboard, aft of midships) right of and below its centre;
 * heading east, below and left.  Checks the compass and the handedness of
 * the heading rotation. */
static void island_side(double heading, double want_dx, double want_dy)
{
    char text[512];
    struct scene *s;
    struct frame f;
    unsigned grey;
    double sx = 0, sy = 0;
    long n = 0;
    int x, y;

    snprintf(text, sizeof text, "size 200 200\nfov 40\nlighting off\n"
             "camera eye 0 1200 0 target 0 0 0 up 0 0 -1\n"
             "ship cv cvn68 at 0 0 heading %g\n", heading);
    s = rs_good(text);
    if (!s || rs_render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    {
        long k = irisgl_matlib_find(s->matlib, "dark_grey");
        float c[3];
        int j;
        for (j = 0; j < 3; j++)
            c[j] = s->matlib->materials[k - 1].diffuse[j];
        grey = rs_pack(c);
    }
    for (y = 0; y < f.h; y++)
        for (x = 0; x < f.w; x++)
            if (rs_channel_diff(rs_pixel(&f, x, y), grey) <= 1) {
                sx += x + 0.5 - f.w / 2.0;
                sy += y + 0.5 - f.h / 2.0;
                n++;
            }
    CHECK(n > 10, "heading %g: %ld island pixels", heading, n);
    if (n > 0) {
        sx /= (double)n;
        sy /= (double)n;
        CHECK(sx * want_dx > 2 || (want_dx == 0 && fabs(sx) < 40),
              "heading %g: island %.1f px right of centre", heading, sx);
        CHECK(sy * want_dy > 2 || (want_dy == 0 && fabs(sy) < 40),
              "heading %g: island %.1f px above centre", heading, sy);
    }
    free(f.px);
    scene_free(s);
}

static void test_heading_is_a_compass_bearing(void)
{
    island_side(0, 1, -1);      /* starboard east, aft south */
    island_side(90, -1, -1);    /* starboard south, aft west */
    island_side(180, -1, 1);    /* starboard west, aft north */
}

/* The bridge camera rides its ship: the same picture as an explicit eye
 * at the documented place, at a time the ship has moved. */
static void test_bridge_camera_rides_its_ship(void)
{
    const double t = 12, run = 30 * 1852.0 / 3600.0 * t;
    char text[1024];
    double bow[3], dir[3], eye[3];
    struct frame a, b;
    size_t i, n, differ = 0, drawn = 0;
    unsigned sky;
    int k;

    if (rs_render_text("size 200 150\nfov 45\n"
                       "ship own ddg51 at 100 200 heading 60 speed 30\n"
                       "camera bridge own height 20 forward 200 bearing 30 "
                       "elevation -2\n"
                       "ship other ffg7 range 900 bearing 90 from own "
                       "heading 10\n", t, &a) < 0)
        return;
    rs_compass(60, 0, bow);
    rs_compass(90, -2, dir);
    for (k = 0; k < 3; k++)
        eye[k] = (k == 0 ? 100 : k == 2 ? 200 : 0) + (run + 200) * bow[k];
    eye[1] = 20;
    snprintf(text, sizeof text, "size 200 150\nfov 45\n"
             "camera eye %.9f %.9f %.9f target %.9f %.9f %.9f\n"
             "ship other ffg7 at %.9f 200 heading 10\n", eye[0], eye[1],
             eye[2], eye[0] + 1000 * dir[0], eye[1] + 1000 * dir[1],
             eye[2] + 1000 * dir[2], 100 + 900.0);
    if (rs_render_text(text, 0, &b) < 0) {
        free(a.px);
        return;
    }
    sky = rs_pixel(&a, 0, a.h - 1);
    n = (size_t)a.w * (size_t)a.h;
    for (i = 0; i < n; i++) {
        differ += rs_channel_diff(a.px[i], b.px[i]) > 2;
        drawn += rs_rgb(a.px[i]) != sky &&
                 rs_rgb(a.px[i]) != rs_pixel(&a, 0, 0);
    }
    CHECK(drawn > 100, "the other ship drew %zu pixels", drawn);
    CHECK(differ * 500 <= n, "%zu of %zu pixels differ from the explicit "
          "camera", differ, n);
    free(a.px);
    free(b.px);
}

int main(void)
{
    TEST_RUN(test_sun_is_fixed_in_the_world);
    TEST_RUN(test_ships_move_by_speed_times_time);
    TEST_RUN(test_bridge_camera_pose);
    TEST_RUN(test_horizon_level_camera);
    TEST_RUN(test_horizon_camera_looking_down);
    TEST_RUN(test_horizon_bridge_camera);
    TEST_RUN(test_no_ocean);
    TEST_RUN(test_ships_where_geometry_predicts);
    TEST_RUN(test_heading_is_a_compass_bearing);
    TEST_RUN(test_bridge_camera_rides_its_ship);
    return test_finish();
}
