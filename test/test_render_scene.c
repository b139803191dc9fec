/* SPDX-License-Identifier: MIT */
/*
 * test_render_scene.c - the renderer's scene code (cmd/scene.c), linked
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
 */
#include "harness.h"
#include "vec.h"

#include "../cmd/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

/* ==================================================================== */
/* Helpers                                                               */
/* ==================================================================== */

static const char *build_dir(void)
{
    const char *b = getenv("BUILD");
    return b && *b ? b : "build";
}

static const char *ships_dir(void)
{
    static char dir[512];
    snprintf(dir, sizeof dir, "%s/ships", build_dir());
    return dir;
}

/* Parses text as a scene named "t.scene"; NULL with the message in err. */
static struct scene *parse(const char *text, char *err, size_t errlen)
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
static struct scene *good(const char *text)
{
    char err[1024];
    struct scene *s = parse(text, err, sizeof err);

    if (!s) {
        test_fail(__FILE__, __LINE__, "scene rejected: %s", err);
        return NULL;
    }
    scene_add_model_dir(s, ships_dir());
    return s;
}

struct frame {
    int w, h;
    unsigned *px;               /* 0xAABBGGRR, row 0 at the bottom */
};

static unsigned rgb(unsigned p)
{
    return p & 0xffffffu;
}

static unsigned pixel(const struct frame *f, int x, int y)
{
    return rgb(f->px[(size_t)y * (size_t)f->w + (size_t)x]);
}

static unsigned pack(const float c[3])
{
    return (unsigned)lround(c[0] * 255.0) |
           (unsigned)lround(c[1] * 255.0) << 8 |
           (unsigned)lround(c[2] * 255.0) << 16;
}

static int channel_diff(unsigned a, unsigned b)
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
static int render(struct scene *s, double t, struct frame *f)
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
static int render_text(const char *text, double t, struct frame *f)
{
    struct scene *s = good(text);
    int rc;

    if (!s)
        return -1;
    rc = render(s, t, f);
    scene_free(s);
    return rc;
}

/* --- the test's own camera model (docs/scene-format.md) -------------- */

struct cam {
    double eye[3], f[3], s[3], u[3];
    double tanhalf, aspect;
    int w, h;
};

/* The compass: north -z, east +x, up +y. */
static void compass(double bearing, double elev, double out[3])
{
    out[0] = sin(bearing * DEG) * cos(elev * DEG);
    out[1] = sin(elev * DEG);
    out[2] = -cos(bearing * DEG) * cos(elev * DEG);
}

static struct cam make_cam(const double eye[3], const double target[3],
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
static int project(const struct cam *c, const double p[3], double *x,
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
static void ship_point(double x, double z, double heading,
                       const double local[3], double out[3])
{
    double bow[3], stbd[3];

    compass(heading, 0, bow);
    compass(heading + 90, 0, stbd);
    out[0] = x + local[0] * bow[0] + local[2] * stbd[0];
    out[1] = local[1];
    out[2] = z + local[0] * bow[2] + local[2] * stbd[2];
}

struct rect {
    double x0, y0, x1, y1;
};

/* The window rectangle holding a ship's bounding box, the part under
 * ymin cut off (ymin -1e9: the whole box). */
static struct rect ship_rect(const struct cam *c, const struct scene_model *m,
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
        ship_point(x, z, heading, local, world);
        if (project(c, world, &px, &py) < 0)
            continue;
        r.x0 = px < r.x0 ? px : r.x0;
        r.x1 = px > r.x1 ? px : r.x1;
        r.y0 = py < r.y0 ? py : r.y0;
        r.y1 = py > r.y1 ? py : r.y1;
    }
    return r;
}

static int in_rect(const struct rect *r, int x, int y, double grow)
{
    double cx = x + 0.5, cy = y + 0.5;
    return cx >= r->x0 - grow && cx <= r->x1 + grow && cy >= r->y0 - grow &&
           cy <= r->y1 + grow;
}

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
        struct scene *s = parse(c->text, err, sizeof err);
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
    s = parse(text, err, sizeof err);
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
        struct scene *s = parse(c->text, err, sizeof err);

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
    struct scene *s = good(text);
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

static const char *write_file(const char *name, const char *text)
{
    static char path[512];
    char cmd[600];
    FILE *fp;

    snprintf(cmd, sizeof cmd, "mkdir -p %s/test/render", build_dir());
    test_capture(cmd, NULL);
    snprintf(path, sizeof path, "%s/test/render/%s", build_dir(), name);
    fp = fopen(path, "w");
    if (!fp)
        return path;
    fputs(text, fp);
    fclose(fp);
    return path;
}

/* A 40 x 10 x 20 m white box in ship coordinates (no bottom). */
static const char box_ship[] =
    "Inside-pt\n0 5 0\nMaterial\nwhite\n"
    "snorm\n4\n-20 0 10\n20 0 10\n20 10 10\n-20 10 10\n"
    "snorm\n4\n-20 0 -10\n-20 10 -10\n20 10 -10\n20 0 -10\n"
    "snorm\n4\n-20 10 -10\n-20 10 10\n20 10 10\n20 10 -10\n"
    "snorm\n4\n20 0 -10\n20 10 -10\n20 10 10\n20 0 10\n"
    "snorm\n4\n-20 0 -10\n-20 0 10\n-20 10 10\n-20 10 -10\n";

static void test_setup_errors(void)
{
    char text[1024];
    const char *bad = write_file("bad.obj", "Material\nunobtainium\nsnorm\n3\n"
                                 "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");

    setup_fails("size 8 8\n\nship a nosuch at 0 0", 3,
                "model 'nosuch' not found (looked for nosuch.obj and "
                "nosuch.ship in ");
    setup_fails("size 8 8\nocean unobtainium", 2,
                "ocean: no material 'unobtainium'");
    snprintf(text, sizeof text, "size 8 8\nship a %s at 0 0", bad);
    setup_fails(text, 2, "unknown material 'unobtainium'");
    snprintf(text, sizeof text, "size 8 8\nship a %s/no.obj at 0 0",
             build_dir());
    setup_fails(text, 2, "no.obj: cannot open");
}

/* A model may be a ship coordinate file: its normals are computed. */
static void test_ship_coordinate_model(void)
{
    const char *path = write_file("box.ship", box_ship);
    char text[1024];
    struct frame f;
    struct scene *s;
    size_t lit = 0, i;

    snprintf(text, sizeof text, "size 64 48\ncamera eye 0 5 100 target 0 5 0"
             "\nsun 0 30\nship b %s at 0 0 heading 90", path);
    s = good(text);
    if (!s || render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    CHECK(s->npolygons == 6, "%zu polygons, want 5 + the ocean",
          s->npolygons);
    /* the side facing the camera (model +z, south) faces the sun's
     * opposite: dim but not black, and not the sky or ocean colour */
    for (i = 0; i < (size_t)f.w * (size_t)f.h; i++)
        lit += rgb(f.px[i]) != pack(s->sky) && pixel(&f, 0, 0) != rgb(f.px[i]);
    CHECK(lit > 100, "the box drew %zu pixels", lit);
    free(f.px);
    scene_free(s);
}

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
             write_file("box.ship", box_ship));
    if (render_text(text, 0, &f) < 0)
        return 0;
    p = pixel(&f, f.w / 2, f.h / 2);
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
    struct scene *s = good("ship e ddg51 at 10 20 heading 90 speed 36\n"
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
    struct scene *s = good("ship own ddg51 at 100 50 heading 90 speed 20\n"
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
    struct scene *s = good(text);
    struct frame f;
    double yh;
    unsigned sky, ocean;
    long bad = 0, sky_rows = 0, ocean_rows = 0;
    int x, y;

    if (!s || render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    yh = (1 - tan(pitch * DEG) / tan(fov / 2 * DEG)) / 2 * f.h;
    sky = pack(s->sky);
    ocean = pixel(&f, f.w / 2, 0);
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
            bad += pixel(&f, x, y) != (c > yh ? sky : ocean);
    }
    CHECK(bad == 0, "%s: %ld pixels on the wrong side of the horizon at "
          "row %.2f", what, bad, yh);
    CHECK(sky_rows > 5 && ocean_rows > 5, "%s: horizon at %.1f is not in "
          "the picture", what, yh);
    if (!s->lighting)
        CHECK(channel_diff(ocean, pack(s->ocean_colour)) <= 1,
              "%s: unlit ocean %06x, want %06x", what, ocean,
              pack(s->ocean_colour));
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
    struct scene *s = good("size 40 30\nocean none\nsky 0.2 0.4 0.6");

    if (!s || render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    n = (size_t)f.w * (size_t)f.h;
    for (i = 0; i < n; i++)
        bad += rgb(f.px[i]) != pack(s->sky);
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
        compass(placed[i].bearing, 0, d);
        pos[i][0] = placed[i].range * d[0];
        pos[i][1] = placed[i].range * d[2];
        o += (size_t)snprintf(text + o, sizeof text - o,
                              "ship s%zu %s at %.4f %.4f heading %g\n", i,
                              placed[i].model, pos[i][0], pos[i][1],
                              placed[i].heading);
    }
    s = good(text);
    if (!s || render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    c = make_cam(eye, target, up, 40, f.w, f.h);
    sky = pack(s->sky);
    ocean = pixel(&f, f.w / 2, 0);
    for (i = 0; i < NPLACED; i++) {
        const struct scene_model *m = &s->models[s->ships[i].model];
        full[i] = ship_rect(&c, m, pos[i][0], pos[i][1], placed[i].heading,
                            -1e9);
        above[i] = ship_rect(&c, m, pos[i][0], pos[i][1], placed[i].heading,
                             0);
    }
    /* inside each box (above the water) the ship covers a good part */
    for (i = 0; i < NPLACED; i++) {
        long in = 0, ship = 0;
        for (y = 0; y < f.h; y++)
            for (x = 0; x < f.w; x++) {
                unsigned p = pixel(&f, x, y);
                if (!in_rect(&above[i], x, y, 0))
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
            unsigned p = pixel(&f, x, y);
            int inside = 0;
            for (i = 0; i < NPLACED; i++)
                inside |= in_rect(&full[i], x, y, 1.5);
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
    s = good(text);
    if (!s || render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    {
        long k = irisgl_matlib_find(s->matlib, "dark_grey");
        float c[3];
        int j;
        for (j = 0; j < 3; j++)
            c[j] = s->matlib->materials[k - 1].diffuse[j];
        grey = pack(c);
    }
    for (y = 0; y < f.h; y++)
        for (x = 0; x < f.w; x++)
            if (channel_diff(pixel(&f, x, y), grey) <= 1) {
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

    if (render_text("size 200 150\nfov 45\n"
                    "ship own ddg51 at 100 200 heading 60 speed 30\n"
                    "camera bridge own height 20 forward 200 bearing 30 "
                    "elevation -2\n"
                    "ship other ffg7 range 900 bearing 90 from own "
                    "heading 10\n", t, &a) < 0)
        return;
    compass(60, 0, bow);
    compass(90, -2, dir);
    for (k = 0; k < 3; k++)
        eye[k] = (k == 0 ? 100 : k == 2 ? 200 : 0) + (run + 200) * bow[k];
    eye[1] = 20;
    snprintf(text, sizeof text, "size 200 150\nfov 45\n"
             "camera eye %.9f %.9f %.9f target %.9f %.9f %.9f\n"
             "ship other ffg7 at %.9f 200 heading 10\n", eye[0], eye[1],
             eye[2], eye[0] + 1000 * dir[0], eye[1] + 1000 * dir[1],
             eye[2] + 1000 * dir[2], 100 + 900.0);
    if (render_text(text, 0, &b) < 0) {
        free(a.px);
        return;
    }
    sky = pixel(&a, 0, a.h - 1);
    n = (size_t)a.w * (size_t)a.h;
    for (i = 0; i < n; i++) {
        differ += channel_diff(a.px[i], b.px[i]) > 2;
        drawn += rgb(a.px[i]) != sky && rgb(a.px[i]) != pixel(&a, 0, 0);
    }
    CHECK(drawn > 100, "the other ship drew %zu pixels", drawn);
    CHECK(differ * 500 <= n, "%zu of %zu pixels differ from the explicit "
          "camera", differ, n);
    free(a.px);
    free(b.px);
}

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
            unsigned p = pixel(f, x, y);
            if (!in_rect(r, x, y, 0))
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
    s = good(text);
    if (!s || render(s, 0, &g) < 0) {
        scene_free(s);
        return;
    }
    s->shade = SCENE_FLAT;      /* what --shade flat does */
    if (render(s, 0, &fl) < 0) {
        free(g.px);
        scene_free(s);
        return;
    }
    c = make_cam(eye, target, up, 40, g.w, g.h);
    r = ship_rect(&c, &s->models[0], 0, -300, 90, -1e9);
    for (y = 0; y < g.h; y++)
        for (x = 0; x < g.w; x++) {
            int d = pixel(&g, x, y) != pixel(&fl, x, y);
            if (in_rect(&r, x, y, 1.5)) {
                differ += d;
                ship += pixel(&g, x, y) != pixel(&g, 0, 0) &&
                        pixel(&g, x, y) != pixel(&g, 0, g.h - 1);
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
    s = good(text);
    if (!s || render(s, 0, &f) < 0) {
        scene_free(s);
        return;
    }
    sky = pack(s->sky);
    ocean = pack(s->ocean_colour);
    for (i = 0; i < (size_t)f.w * (size_t)f.h; i++) {
        unsigned p = rgb(f.px[i]);
        int found = 0;
        if (channel_diff(p, sky) == 0 || channel_diff(p, ocean) <= 1)
            continue;
        ship++;
        for (k = 0; k < s->matlib->count && !found; k++)
            found = channel_diff(p, pack(s->matlib->materials[k].diffuse))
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
        if (render_text(text, 0, &alone) < 0)
            return;
        snprintf(text, sizeof text, "%shidden %s\n"
                 "ship far cvn68 at 0 -1500 heading 270\n", near_only,
                 modes[m]);
        if (render_text(text, 0, &both) < 0) {
            free(alone.px);
            return;
        }
        sky = pixel(&alone, 0, alone.h - 1);
        ocean = pixel(&alone, 0, 0);
        n = (size_t)alone.w * (size_t)alone.h;
        for (i = 0; i < n; i++) {
            unsigned p = rgb(alone.px[i]);
            if (p == sky || p == ocean)
                continue;
            mine++;
            changed += p != rgb(both.px[i]);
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
    scene_add_model_dir(s, ships_dir());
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

int main(void)
{
    TEST_RUN(test_parse_every_statement);
    TEST_RUN(test_mode_keywords);
    TEST_RUN(test_many_ships);
    TEST_RUN(test_errors_have_line_numbers);
    TEST_RUN(test_load_missing_file);
    TEST_RUN(test_setup_errors);
    TEST_RUN(test_ship_coordinate_model);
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
    TEST_RUN(test_flat_and_gouraud_differ_on_the_hull);
    TEST_RUN(test_lighting_off_shows_material_colours);
    TEST_RUN(test_backface_alone_shows_drawing_order);
    TEST_RUN(test_default_scene);
    return test_finish();
}
