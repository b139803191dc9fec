/* SPDX-License-Identifier: MIT */
/*
 * test_render_scene_shading.c - the renderer's scene code (cmd/scene.c),
 * linked in: every statement of the scene format parsed (a table), every
 * kind of bad scene rejected with its line number (a table), model and
 * material errors at setup, and rendered scenes checked against geometry the
 * test works out itself from docs/scene-format.md: the horizon row, where
 * each ship's bounding box lands, the compass and the handedness of a
 * heading, the bridge camera riding its ship, flat against Gouraud, the
 * drawing order errors of backface removal alone (thesis III.B) that the
 * z-buffer removes, and lighting off.
 *
 * Images are small (at most 320x240) so the whole program runs in a
 * second or two, sanitizers included.  The ship models are the build's
 * ($BUILD/ships), the materials the tree's materials.lib.
 *
 * This program: flat against Gouraud, lighting off, backface removal
 * alone, the default scene, 1, 2 and 3 threads.
 */
#include "harness.h"
#include "vec.h"

#include "../cmd/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "render_scene_help.h"

/* ==================================================================== */
/* Rendering: the modes                                                  */
/* ==================================================================== */

static const char broadside[] =
    "size 320 160\nfov 40\nsun 180 40\n"
    "camera eye 0 10 0 target 0 5 -300\n"
    "ship near ddg51 at 0 -300 heading 90\n";

static size_t distinct(const struct frame *f, const struct rect *r)
{
    unsigned *seen = malloc((size_t)f->w * (size_t)f->h * sizeof *seen);
    size_t n = 0, i;
    int x, y;

    if (!seen)
        return 0;
    for (y = 0; y < f->h; y++)
        for (x = 0; x < f->w; x++) {
            unsigned p = rs_pixel(f, x, y);
            if (!rs_in_rect(r, x, y, 0))
                continue;
            for (i = 0; i < n && seen[i] != p; i++)
                ;
            if (i == n)
                seen[n++] = p;
        }
    free(seen);
    return n;
}

/* Flat paints each polygon with one colour (its last vertex's); Gouraud
 * interpolates the vertex colours (thesis II.E): on the hull they differ,
 * everywhere else the pictures are the same. */
static void test_flat_and_gouraud_differ_on_the_hull(void)
{
    static const double eye[3] = {0, 10, 0}, target[3] = {0, 5, -300},
                        up[3] = {0, 1, 0};
    char text[1024];
    struct frame g, fl;
    struct scene *s;
    struct rect r;
    struct cam c;
    size_t differ = 0, outside = 0, ship = 0, ng, nf;
    int x, y;

    snprintf(text, sizeof text, "%sshade gouraud\n", broadside);
    s = rs_good(text);
    if (!s || rs_render(s, 0, &g) < 0) {
        scene_free(s);
        return;
    }
    s->shade = SCENE_FLAT;      /* what --shade flat does */
    if (rs_render(s, 0, &fl) < 0) {
        free(g.px);
        scene_free(s);
        return;
    }
    c = rs_make_cam(eye, target, up, 40, g.w, g.h);
    r = rs_ship_rect(&c, &s->models[0], 0, -300, 90, -1e9);
    for (y = 0; y < g.h; y++)
        for (x = 0; x < g.w; x++) {
            int d = rs_pixel(&g, x, y) != rs_pixel(&fl, x, y);
            if (rs_in_rect(&r, x, y, 1.5)) {
                differ += d;
                ship += rs_pixel(&g, x, y) != rs_pixel(&g, 0, 0) &&
                        rs_pixel(&g, x, y) != rs_pixel(&g, 0, g.h - 1);
            }
            else
                outside += d;
        }
    CHECK(differ * 10 > ship, "only %zu of the %zu ship pixels differ",
          differ, ship);
    CHECK(outside == 0, "%zu pixels off the ship differ", outside);
    ng = distinct(&g, &r);
    nf = distinct(&fl, &r);
    CHECK(ng > 2 * nf, "Gouraud shows %zu colours on the ship, flat %zu", ng,
          nf);
    free(g.px);
    free(fl.px);
    scene_free(s);
}

/* Lighting off: every ship pixel is the plain colour of a material. */
static void test_lighting_off_shows_material_colours(void)
{
    char text[1024];
    struct scene *s;
    struct frame f;
    size_t bad = 0, ship = 0, i, k;
    unsigned sky, ocean;

    snprintf(text, sizeof text, "%slighting off\n", broadside);
    s = rs_good(text);
    if (!s || rs_render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    sky = rs_pack(s->sky);
    ocean = rs_pack(s->ocean_colour);
    for (i = 0; i < (size_t)f.w * (size_t)f.h; i++) {
        unsigned p = rs_rgb(f.px[i]);
        int found = 0;
        if (rs_channel_diff(p, sky) == 0 || rs_channel_diff(p, ocean) <= 1)
            continue;
        ship++;
        for (k = 0; k < s->matlib->count && !found; k++)
            found = rs_channel_diff(p, rs_pack(s->matlib->materials[k].diffuse))
                    <= 1;
        bad += !found;
    }
    CHECK(ship > 500, "the ship drew %zu pixels", ship);
    CHECK(bad == 0, "%zu of %zu ship pixels are not a material's colour",
          bad, ship);
    free(f.px);
    scene_free(s);
}

/* A near destroyer drawn before a far carrier behind it.  With the
 * z-buffer (alone or with backface removal) the destroyer's pixels are
 * what they are without the carrier; with backface removal alone the
 * carrier, drawn later, paints over it (thesis III.B, Figure 3.3b). */
static void test_backface_alone_shows_drawing_order(void)
{
    static const char near_only[] =
        "size 320 160\nfov 30\nsun 180 40\n"
        "camera eye 0 10 0 target 0 10 -1000\n"
        "ship near ddg51 at 0 -400 heading 90\n";
    static const char *const modes[] = {"zbuffer", "both", "backface"};
    char text[1024];
    int m;

    for (m = 0; m < 3; m++) {
        struct frame alone, both;
        size_t i, n, mine = 0, changed = 0;
        unsigned sky, ocean;

        snprintf(text, sizeof text, "%shidden %s\n", near_only, modes[m]);
        if (rs_render_text(text, 0, &alone) < 0)
            return;
        snprintf(text, sizeof text, "%shidden %s\n"
                 "ship far cvn68 at 0 -1500 heading 270\n", near_only,
                 modes[m]);
        if (rs_render_text(text, 0, &both) < 0) {
            free(alone.px);
            return;
        }
        sky = rs_pixel(&alone, 0, alone.h - 1);
        ocean = rs_pixel(&alone, 0, 0);
        n = (size_t)alone.w * (size_t)alone.h;
        for (i = 0; i < n; i++) {
            unsigned p = rs_rgb(alone.px[i]);
            if (p == sky || p == ocean)
                continue;
            mine++;
            changed += p != rs_rgb(both.px[i]);
        }
        CHECK(mine > 500, "%s: the destroyer drew %zu pixels", modes[m],
              mine);
        if (m < 2)
            CHECK(changed == 0, "%s: the far carrier changed %zu of the "
                  "destroyer's %zu pixels", modes[m], changed, mine);
        else
            CHECK(changed * 20 > mine, "backface: the far carrier, drawn "
                  "later, changed only %zu of the destroyer's %zu pixels",
                  changed, mine);
        free(alone.px);
        free(both.px);
    }
}

/* The polygon count of the default scene: the thesis's ~1000. */
static void test_default_scene(void)
{
    char err[1024];
    struct scene *s;
    long gid;
    size_t i;

    if (scene_load("scenes/bridge.scene", &s, err, sizeof err) < 0) {
        test_fail(__FILE__, __LINE__, "%s", err);
        return;
    }
    scene_add_model_dir(s, rs_ships_dir());
    gid = scene_open_window(s);
    CHECK(scene_setup_models(s, err, sizeof err) == 0, "%s", err);
    CHECK(s->npolygons >= 900 && s->npolygons <= 1100,
          "%zu polygons, want about 1000", s->npolygons);
    CHECK(s->nships == 5, "%zu ships: own and four in view", s->nships);
    CHECK(s->camera.kind == SCENE_CAMERA_BRIDGE, "not a bridge camera");
    for (i = 1; i < s->nships; i++) {
        double dx = s->ships[i].x - s->ships[0].x;
        double dz = s->ships[i].z - s->ships[0].z;
        double range = sqrt(dx * dx + dz * dz);
        CHECK(range >= 500 && range <= 5000, "%s at %.0f m",
              s->ships[i].name, range);
    }
    winclose(gid);
    scene_free(s);
}

/* The ship scene (scenes/bridge.scene, 1280x1024) drawn at 1, 2 and 3
 * drawing threads: colour and z bit for bit the same, and a real
 * picture (the ocean, the sky and ships: many colours). */
static void test_ship_scene_same_at_1_2_3_threads(void)
{
    char err[1024];
    struct scene *s;
    unsigned *px1 = NULL;
    int *z1 = NULL;
    int saved = irisgl_get_threads();

    if (scene_load("scenes/bridge.scene", &s, err, sizeof err) < 0) {
        test_fail(__FILE__, __LINE__, "%s", err);
        return;
    }
    scene_add_model_dir(s, rs_ships_dir());
    for (int n = 1; n <= 3; n++) {
        irisgl_framebuffer fb;
        long gid;
        size_t np;

        irisgl_set_threads(n);
        gid = scene_open_window(s);
        if (scene_setup_models(s, err, sizeof err) < 0) {
            test_fail(__FILE__, __LINE__, "setup: %s", err);
            winclose(gid);
            break;
        }
        scene_draw_frame(s, 0);
        swapbuffers();
        irisgl_get_framebuffer(&fb);
        np = (size_t)fb.width * (size_t)fb.height;
        if (n == 1) {
            size_t distinct = 0;
            px1 = malloc(np * sizeof *px1);
            z1 = malloc(np * sizeof *z1);
            if (px1 && z1) {
                memcpy(px1, fb.front, np * sizeof *px1);
                memcpy(z1, fb.z, np * sizeof *z1);
            }
            for (size_t i = 1; px1 && i < np; i++)
                distinct += px1[i] != px1[i - 1];
            CHECK(fb.width == 1280 && fb.height == 1024, "%dx%d", fb.width,
                  fb.height);
            CHECK(distinct > 2000, "only %zu colour changes along rows",
                  distinct);
        } else if (px1 && z1) {
            CHECK(memcmp(px1, fb.front, np * sizeof *px1) == 0,
                  "colour at %d threads differs from 1 thread", n);
            CHECK(memcmp(z1, fb.z, np * sizeof *z1) == 0,
                  "z at %d threads differs from 1 thread", n);
        }
        winclose(gid);
    }
    irisgl_set_threads(saved);
    free(px1);
    free(z1);
    scene_free(s);
}

int main(void)
{
    TEST_RUN(test_flat_and_gouraud_differ_on_the_hull);
    TEST_RUN(test_lighting_off_shows_material_colours);
    TEST_RUN(test_backface_alone_shows_drawing_order);
    TEST_RUN(test_default_scene);
    TEST_RUN(test_ship_scene_same_at_1_2_3_threads);
    return test_finish();
}
