/* SPDX-License-Identifier: MIT */
/*
 * test_render_scene_parse.c - the renderer's scene code (cmd/scene.c), linked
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
 * This program: the scene format parsed, bad scenes rejected, setup
 * errors, the ship coordinate model.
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
/* Parsing: every statement                                              */
/* ==================================================================== */

/* v to a millionth, without a minus zero: sin(180) is not quite 0. */
static double tidy(double v)
{
    return round(v * 1e6) / 1e6 + 0.0;
}

/* One line per field, so a case can look for the fields it sets. */
static void describe(const struct scene *s, char *out, size_t n)
{
    const struct scene_camera *c = &s->camera;
    size_t o, i;

    o = (size_t)snprintf(out, n,
        "size=%dx%d\nfov=%g\nclip=%g,%g\nsun=%g,%g\nsky=%g,%g,%g\n"
        "ambient=%g,%g,%g\nocean=%s\nshade=%d\nhidden=%d\nlighting=%d\n"
        "backlit=%d\n", s->width, s->height, s->fov, s->znear, s->zfar,
        s->sun_azimuth, s->sun_elevation, s->sky[0], s->sky[1], s->sky[2],
        s->ambient[0], s->ambient[1], s->ambient[2],
        s->ocean ? s->ocean : "(none)", (int)s->shade, (int)s->hidden,
        s->lighting, s->backlit);
    if (c->kind == SCENE_CAMERA_BRIDGE)
        o += (size_t)snprintf(out + o, n - o, "camera=bridge:%s:%g:%g:%g:%g\n",
                              s->ships[c->ship].name, c->height, c->forward,
                              c->bearing, c->elevation);
    else
        o += (size_t)snprintf(out + o, n - o,
                              "camera=eye:%g,%g,%g:%g,%g,%g:%g,%g,%g\n",
                              c->eye[0], c->eye[1], c->eye[2], c->target[0],
                              c->target[1], c->target[2], c->up[0],
                              c->up[1], c->up[2]);
    for (i = 0; i < s->nships && o < n; i++) {
        const struct scene_ship *sh = &s->ships[i];
        o += (size_t)snprintf(out + o, n - o, "ship=%s:%s:%.6g,%.6g:%g:%g\n",
                              sh->name, s->models[sh->model].name,
                              tidy(sh->x), tidy(sh->z), sh->heading,
                              sh->speed);
    }
}

struct parse_case {
    const char *text;
    const char *want;           /* lines describe() must contain */
};

static const struct parse_case parse_cases[] = {
    /* the defaults (an empty scene, comments, blank lines) */
    {"", "size=1280x1024\nfov=45\nclip=1,100000\nsun=135,40\n"
         "sky=0.62,0.74,0.86\nambient=0.2,0.2,0.2\nocean=ocean\nshade=1\n"
         "hidden=0\nlighting=1\nbacklit=0\ncamera=eye:0,20,0:0,20,-1000:0,1,0"},
    {"# only a comment\n\n   \t\n# another\n", "size=1280x1024\n"},
    {"size 640 480", "size=640x480\n"},
    {"SIZE 32 24   # keywords in any case, comments after", "size=32x24\n"},
    {"fov 60", "fov=60\n"},
    {"clip 0.5 20000", "clip=0.5,20000\n"},
    {"sun 200 35", "sun=200,35\n"},
    {"sun -30 -5", "sun=330,-5\n"},
    {"sun 725 90", "sun=5,90\n"},
    {"sky 0 0.5 1", "sky=0,0.5,1\n"},
    {"ambient 0.1 0.2 0.3", "ambient=0.1,0.2,0.3\n"},
    {"ocean glass", "ocean=glass\n"},
    {"ocean none", "ocean=(none)\n"},
    {"shade flat", "shade=0\n"},
    {"shade GOURAUD", "shade=1\n"},
    {"hidden backface", "hidden=1\n"},
    {"hidden both", "hidden=2\n"},
    {"hidden zbuffer", "hidden=0\n"},
    {"lighting off", "lighting=0\n"},
    {"lighting on", "lighting=1\n"},
    {"backlit on", "backlit=1\n"},
    {"backlit off", "backlit=0\n"},
    {"camera eye 1 2 3 target 4 5 6", "camera=eye:1,2,3:4,5,6:0,1,0\n"},
    {"camera target 4 5 6 eye 1 2 3 up 0 0 -1",
     "camera=eye:1,2,3:4,5,6:0,0,-1\n"},
    /* the bridge camera may name a ship defined later */
    {"camera bridge own\nship own ddg51 at 0 0",
     "camera=bridge:own:15:0:0:0\n"},
    {"camera bridge own elevation -3 bearing 25 forward 30 height 16\n"
     "ship own ddg51 at 0 0", "camera=bridge:own:16:30:25:-3\n"},
    {"ship a ddg51 at 100 -200 heading 370 speed 12",
     "ship=a:ddg51:100,-200:10:12\n"},
    {"ship a ddg51 at 0 0", "ship=a:ddg51:0,0:0:0\n"},
    {"ship a vlcc at 5 5 heading -90", "ship=a:vlcc:5,5:270:0\n"},
    /* range and true bearing from an earlier ship: north is -z */
    {"ship a ddg51 at 10 20\nship b ffg7 range 1000 bearing 90 from a",
     "ship=b:ffg7:1010,20:0:0\n"},
    {"ship a ddg51 at 0 0\nship b ffg7 range 500 bearing 180 from a",
     "ship=b:ffg7:0,500:0:0\n"},
    {"ship a ddg51 at 0 0\nship b ffg7 from a bearing 0 range 500 speed 3",
     "ship=b:ffg7:0,-500:0:3\n"},
    {"ship a ddg51 at 0 0\nship b cvn68 range 100 bearing 90 from a\n"
     "ship c vlcc range 100 bearing 0 from b",
     "ship=c:vlcc:100,-100:0:0\n"},
};

static void test_parse_every_statement(void)
{
    size_t i;
    char err[1024], got[4096];

    for (i = 0; i < sizeof parse_cases / sizeof parse_cases[0]; i++) {
        const struct parse_case *c = &parse_cases[i];
        struct scene *s = rs_parse(c->text, err, sizeof err);
        const char *w = c->want;

        if (!s) {
            test_fail(__FILE__, __LINE__, "case %zu '%s': %s", i, c->text,
                      err);
            continue;
        }
        describe(s, got, sizeof got);
        while (*w) {
            const char *nl = strchr(w, '\n');
            size_t len = nl ? (size_t)(nl - w) : strlen(w);
            char line[256];
            snprintf(line, sizeof line, "%.*s\n", (int)len, w);
            if (!strstr(got, line))
                test_fail(__FILE__, __LINE__, "case %zu '%s': no '%.*s' in\n"
                          "%s", i, c->text, (int)len, w, got);
            w += len + (nl ? 1 : 0);
        }
        scene_free(s);
    }
}

/* The mode keywords the command line shares. */
static void test_mode_keywords(void)
{
    enum scene_shade sh;
    enum scene_hidden hi;
    int on = -1;

    CHECK(scene_parse_shade("Flat", &sh) == 0 && sh == SCENE_FLAT, "flat");
    CHECK(scene_parse_shade("gouraud", &sh) == 0 && sh == SCENE_GOURAUD,
          "gouraud");
    CHECK(scene_parse_shade("phong", &sh) < 0, "phong accepted");
    CHECK(scene_parse_hidden("both", &hi) == 0 && hi == SCENE_BOTH, "both");
    CHECK(scene_parse_hidden("backface", &hi) == 0 && hi == SCENE_BACKFACE,
          "backface");
    CHECK(scene_parse_hidden("painter", &hi) < 0, "painter accepted");
    CHECK(scene_parse_onoff("off", &on) == 0 && on == 0, "off");
    CHECK(scene_parse_onoff("ON", &on) == 0 && on == 1, "on");
    CHECK(scene_parse_onoff("yes", &on) < 0, "yes accepted");
}

/* Many ships: no fixed limit. */
static void test_many_ships(void)
{
    size_t n = 2000, i, o = 0, cap = n * 48;
    char *text = malloc(cap), err[1024];
    struct scene *s;

    if (!text)
        return;
    for (i = 0; i < n; i++)
        o += (size_t)snprintf(text + o, cap - o, "ship s%zu %s at %zu 0\n", i,
                              i % 2 ? "ffg7" : "ddg51", i);
    s = rs_parse(text, err, sizeof err);
    CHECK(s != NULL, "%s", err);
    if (s) {
        CHECK(s->nships == n, "%zu ships, want %zu", s->nships, n);
        CHECK(s->nmodels == 2, "%zu models, want 2 (shared)", s->nmodels);
        CHECK(s->nships == n && s->ships[n - 1].x == (double)(n - 1),
              "last ship misplaced");
    }
    scene_free(s);
    free(text);
}

/* ==================================================================== */
/* Parsing: every kind of error, with its line                           */
/* ==================================================================== */

struct error_case {
    const char *text;
    long line;
    const char *message;        /* a part of what must be said */
};

static const struct error_case error_cases[] = {
    {"bogus 1 2", 1, "unknown statement 'bogus'"},
    {"fov 40\n\n# c\nsize 100", 4, "size: wrong number of arguments"},
    {"sky 1 1", 1, "sky: wrong number of arguments"},
    {"shade", 1, "shade: wrong number of arguments"},
    {"size 0 100", 1, "size: width 0 is out of range"},
    {"size 100 40000", 1, "size: height 40000 is out of range"},
    {"size 10.5 100", 1, "whole pixels"},
    {"fov abc", 1, "fov: field of view 'abc' is not a number"},
    {"fov 180", 1, "out of range"},
    {"fov nan", 1, "not a number"},
    {"clip 10 5", 1, "far (5) must be beyond near (10)"},
    {"clip 0 5", 1, "near 0 is out of range"},
    {"sun 0 91", 1, "sun: elevation 91 is out of range"},
    {"sun x 10", 1, "azimuth 'x' is not a number"},
    {"sky 0.5 0.5 2", 1, "sky: blue 2 is out of range"},
    {"ambient -0.1 0 0", 1, "ambient: red -0.1 is out of range"},
    {"shade phong", 1, "shade: unknown mode 'phong' (expected flat or "
                       "gouraud)"},
    {"hidden painter", 1, "expected zbuffer, backface, both or none"},
    {"lighting maybe", 1, "lighting: unknown mode 'maybe'"},
    {"backlit yes", 1, "backlit: unknown mode 'yes'"},
    {"fov 40\nfov 50", 2, "fov given twice (first on line 1)"},
    {"camera eye 0 1 0 target 1 1 0\n\ncamera bridge a\nship a m at 0 0", 3,
     "camera given twice"},
    {"camera orbit 5", 1, "camera: expected 'bridge SHIP"},
    {"camera bridge", 1, "bridge needs the name of a ship"},
    {"camera bridge nobody height 10\n# x\nship a m at 0 0", 1,
     "camera: no ship 'nobody' in the scene"},
    {"ship a m at 0 0\ncamera bridge a elevation 90", 2, "exclusive"},
    {"ship a m at 0 0\ncamera bridge a elevation 95", 2, "out of range"},
    {"ship a m at 0 0\ncamera bridge a zoom 2", 2,
     "unknown attribute 'zoom' (expected height, forward, bearing, "
     "elevation)"},
    {"ship a m at 0 0\ncamera bridge a height", 2, "height needs METRES"},
    {"camera eye 0 0 0", 1, "needs eye X Y Z and target X Y Z"},
    {"camera eye 0 0 0 target 0 0 0", 1, "the target is the eye"},
    {"camera eye 0 10 0 target 0 0 0", 1, "parallel to the view direction"},
    {"camera eye 0 1 0 target 1 1 0 up 0 0 0", 1, "parallel"},
    {"camera eye 0 1 0 target 1 1 0 up 0 1", 1, "up needs X Y Z"},
    {"camera eye 0 1 0 target 1 1 0 eye 1 1 1", 1, "eye given twice"},
    {"camera eye 0 1 0 target 1 q 0", 1, "target 'q' is not a number"},
    {"ship a", 1, "ship: wrong number of arguments"},
    {"ship a m", 1, "ship: needs a position: at X Z, or range METRES"},
    {"ship a m heading 10", 1, "ship: needs a position"},
    {"ship a m range 5 bearing 10", 1, "ship: needs a position"},
    {"ship a m at 0 0\nship b m at 0 0 range 5 bearing 0 from a", 2,
     "either at X Z or range/bearing/from"},
    {"ship b m range 5 bearing 0 from a\nship a m at 0 0", 1,
     "no ship 'a' before this line"},
    {"ship a m at 0 0\n\nship a n at 1 1", 3,
     "'a' is already defined (line 1)"},
    {"ship a m at 0 0 speed -1", 1, "speed -1 is out of range"},
    {"ship a m at 0 0 heading 10 heading 20", 1, "heading given twice"},
    {"ship a m at 0", 1, "at needs X Z"},
    {"ship a m at 0 0 colour red", 1, "unknown attribute 'colour'"},
    {"ship a m at 0 0\nship b m range 0 bearing 0 from a", 2,
     "range 0 is out of range"},
    {"ship a m at 0 0\nship b m range 10 bearing north from a", 2,
     "bearing 'north' is not a number"},
};

static void test_errors_have_line_numbers(void)
{
    size_t i;
    char err[1024], prefix[64];

    for (i = 0; i < sizeof error_cases / sizeof error_cases[0]; i++) {
        const struct error_case *c = &error_cases[i];
        struct scene *s = rs_parse(c->text, err, sizeof err);

        if (s) {
            test_fail(__FILE__, __LINE__, "case %zu '%s' accepted", i,
                      c->text);
            scene_free(s);
            continue;
        }
        snprintf(prefix, sizeof prefix, "t.scene:%ld: ", c->line);
        CHECK(strncmp(err, prefix, strlen(prefix)) == 0,
              "case %zu: '%s' does not start with '%s'", i, err, prefix);
        CHECK(strstr(err, c->message) != NULL, "case %zu: '%s' lacks '%s'", i,
              err, c->message);
        CHECK(!strchr(err, '\n'), "case %zu: more than one line: '%s'", i,
              err);
    }
}

static void test_load_missing_file(void)
{
    char err[1024];
    struct scene *s = (struct scene *)1;

    CHECK(scene_load("no/such/file.scene", &s, err, sizeof err) < 0,
          "a missing file loaded");
    CHECK(s == NULL, "*out not cleared");
    CHECK(strstr(err, "no/such/file.scene: ") == err, "message '%s'", err);
}

/* ==================================================================== */
/* Setup: models and materials                                           */
/* ==================================================================== */

/* Setup fails with "t.scene:LINE: ..." holding want. */
static void setup_fails(const char *text, long line, const char *want)
{
    struct scene *s = rs_good(text);
    char err[2048], prefix[64];
    long gid;

    if (!s)
        return;
    gid = scene_open_window(s);
    CHECK(scene_setup_models(s, err, sizeof err) < 0, "'%s' set up", text);
    snprintf(prefix, sizeof prefix, line ? "t.scene:%ld: " : "t.scene: ",
             line);
    CHECK(strncmp(err, prefix, strlen(prefix)) == 0, "'%s' lacks '%s'", err,
          prefix);
    CHECK(strstr(err, want) != NULL, "'%s' lacks '%s'", err, want);
    winclose(gid);
    scene_free(s);
}

static void test_setup_errors(void)
{
    char text[1024];
    const char *bad = rs_write_file("bad.obj",
                                    "Material\nunobtainium\nsnorm\n3\n"
                                    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");

    setup_fails("size 8 8\n\nship a nosuch at 0 0", 3,
                "model 'nosuch' not found (looked for nosuch.obj and "
                "nosuch.ship in ");
    setup_fails("size 8 8\nocean unobtainium", 2,
                "ocean: no material 'unobtainium'");
    snprintf(text, sizeof text, "size 8 8\nship a %s at 0 0", bad);
    setup_fails(text, 2, "unknown material 'unobtainium'");
    snprintf(text, sizeof text, "size 8 8\nship a %s/no.obj at 0 0",
             rs_build_dir());
    setup_fails(text, 2, "no.obj: cannot open");
}

/* A model may be a ship coordinate file: its normals are computed. */
static void test_ship_coordinate_model(void)
{
    const char *path = rs_write_file("box.ship", rs_box_ship);
    char text[1024];
    struct frame f;
    struct scene *s;
    size_t lit = 0, i;

    snprintf(text, sizeof text, "size 64 48\ncamera eye 0 5 100 target 0 5 0"
             "\nsun 0 30\nship b %s at 0 0 heading 90", path);
    s = rs_good(text);
    if (!s || rs_render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    CHECK(s->npolygons == 6, "%zu polygons, want 5 + the ocean",
          s->npolygons);
    /* the side facing the camera (model +z, south) faces the sun's
     * opposite: dim but not black, and not the sky or ocean colour */
    for (i = 0; i < (size_t)f.w * (size_t)f.h; i++)
        lit += rs_rgb(f.px[i]) != rs_pack(s->sky) &&
               rs_pixel(&f, 0, 0) != rs_rgb(f.px[i]);
    CHECK(lit > 100, "the box drew %zu pixels", lit);
    free(f.px);
    scene_free(s);
}

int main(void)
{
    TEST_RUN(test_parse_every_statement);
    TEST_RUN(test_mode_keywords);
    TEST_RUN(test_many_ships);
    TEST_RUN(test_errors_have_line_numbers);
    TEST_RUN(test_load_missing_file);
    TEST_RUN(test_setup_errors);
    TEST_RUN(test_ship_coordinate_model);
    return test_finish();
}
