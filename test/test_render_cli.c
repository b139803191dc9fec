/* SPDX-License-Identifier: MIT */
/*
 * test_render_cli.c - the irisrender program ($BINDIR/irisrender), run as
 * a user runs it: --help and --version, a PNG and an EXR of the same
 * frame that agree (the EXR read back as half) with a Z channel that
 * grows with distance, the command-line overrides, the animation's
 * numbered frames and ships that move by speed x time, the progress and
 * summary lines, and every error kind with its exit status and no output
 * file left behind.
 *
 * Each case works in its own directory under $BUILD/test/render-cli/.
 * Images are small; the whole program takes a few seconds.
 */
#include "exr_read.h"
#include "glfix.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

/* A fresh empty directory for one case. */
static const char *case_dir(const char *name)
{
    return test_case_dir("render-cli", name);
}

static const char *join(const char *dir, const char *name)
{
    static char buf[4][800];
    static int next;
    char *b = buf[next++ & 3];

    snprintf(b, sizeof buf[0], "%s/%s", dir, name);
    return b;
}

static void write_text(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");

    if (!fp) {
        test_fail(__FILE__, __LINE__, "cannot write %s", path);
        return;
    }
    fputs(text, fp);
    fclose(fp);
}

/* Runs irisrender with args (the build's ships); the exit status, the
 * output (stdout and stderr) in *out, malloc'd. */
static int run(const char *args, char **out)
{
    return test_irisrender(args, out);
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static unsigned px(const unsigned *img, int w, int x, int y)
{
    return img[(size_t)y * (size_t)w + (size_t)x] & 0xffffffu;
}

/* ==================================================================== */

static void test_help_and_version(void)
{
    char *out = NULL;
    int rc = run("--version", &out);

    CHECK(rc == 0, "--version exit %d", rc);
    CHECK(strncmp(out, "irisrender (libirisgl) " IRISGL_VERSION_STRING "\n",
                  24 + strlen(IRISGL_VERSION_STRING)) == 0 &&
              strstr(out, "\nCopyright (C) ") && strstr(out, "\nLicense MIT"),
          "--version said '%s'", out);
    free(out);
    out = NULL;
    rc = run("--help", &out);
    CHECK(rc == 0, "--help exit %d", rc);
    CHECK(strncmp(out, "Usage: irisrender", 17) == 0, "--help said '%.60s'",
          out);
    CHECK(strstr(out, "ffmpeg -framerate") != NULL, "--help has no ffmpeg "
          "line");
    free(out);
}

/* A destroyer broadside at 500 m, the camera 15 m up looking north. */
static const char broadside[] =
    "size 160 120\nfov 40\n"
    "camera eye 0 15 0 target 0 15 -1000\n"
    "sun 180 40\n"
    "ship d ddg51 at 0 -500 heading 90\n";

/* The PNG and the EXR of one run hold the same picture; the EXR's Z is
 * the eye-space depth: along the ocean it grows towards the horizon as
 * the camera height over the tangent of the depression, the ship is at
 * its range, the sky is farther than everything. */
static void test_png_and_exr_agree(void)
{
    const char *dir = case_dir("exr");
    char args[1024], err[256], *out = NULL;
    struct test_exr exr;
    unsigned *png;
    int w = 0, h = 0, rc, x, y;
    double worst = 0, last = 0;
    long rising = 0, ship = 0, ship_ok = 0;

    write_text(join(dir, "s.scene"), broadside);
    snprintf(args, sizeof args, "-q %s -o %s -o %s", join(dir, "s.scene"),
             join(dir, "a.png"), join(dir, "a.exr"));
    rc = run(args, &out);
    CHECK(rc == 0, "exit %d: %s", rc, out);
    free(out);
    png = test_read_png(join(dir, "a.png"), &w, &h);
    memset(&exr, 0, sizeof exr);
    if (!png || test_read_exr(join(dir, "a.exr"), &exr, err, sizeof err) < 0)
    {
        test_fail(__FILE__, __LINE__, "cannot read the images: %s", err);
        free(png);
        return;
    }
    CHECK(w == 160 && h == 120 && exr.width == w && exr.height == h,
          "sizes %dx%d and %dx%d", w, h, exr.width, exr.height);
    CHECK(strstr(exr.channels, "R:half") && exr.z, "channels %s",
          exr.channels);
    for (y = 0; y < h && exr.width == w; y++)
        for (x = 0; x < w; x++) {
            unsigned p = px(png, w, x, y);
            int k;
            for (k = 0; k < 3; k++) {
                double d = fabs(exr.rgba[((size_t)y * w + x) * 4 + k] -
                                test_srgb_linear((p >> (8 * k)) & 255));
                worst = d > worst ? d : worst;
            }
        }
    CHECK(worst <= 1.0 / 2048, "EXR and the PNG's sRGB decode differ by %g",
          worst);
    if (!exr.z)
        goto done;
    /* the ocean down the left edge, bottom to just below the horizon */
    for (y = 0; y < h / 2 - 2; y++) {
        double z = exr.z[(size_t)y * w + 2];
        double t = (1 - (y + 0.5) / (h / 2.0)) * tan(20 * DEG);
        CHECK(fabs(z - 15 / t) <= 0.02 * (15 / t), "ocean row %d: Z %g, "
              "want %g", y, z, 15 / t);
        rising += z > last;
        last = z;
    }
    CHECK(rising == h / 2 - 2, "Z rises on %ld of %d ocean rows", rising,
          h / 2 - 2);
    CHECK(exr.z[(size_t)(h - 1) * w] >= last, "sky Z %g is nearer than the "
          "ocean (%g)", exr.z[(size_t)(h - 1) * w], last);
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            unsigned p = px(png, w, x, y);
            double z = exr.z[(size_t)y * w + x];
            if (p == px(png, w, 0, h - 1) || p == px(png, w, 2, 2))
                continue;
            ship++;
            ship_ok += z > 480 && z < 520;
        }
    CHECK(ship > 100 && ship_ok == ship, "%ld of %ld ship pixels at 480..520"
          " m", ship_ok, ship);
done:
    free(png);
    test_exr_free(&exr);
}

/* Renders scene text with extra arguments into NAME.png; the pixels. */
static unsigned *render_png(const char *dir, const char *name,
                            const char *scene, const char *extra, int *w,
                            int *h)
{
    char args[1024], file[64], *out = NULL;
    int rc;

    snprintf(file, sizeof file, "%s.scene", name);
    write_text(join(dir, file), scene);
    snprintf(args, sizeof args, "-q %s %s -o %s/%s.png", extra,
             join(dir, file), dir, name);
    rc = run(args, &out);
    CHECK(rc == 0, "%s: exit %d: %s", name, rc, out);
    free(out);
    snprintf(file, sizeof file, "%s.png", name);
    return test_read_png(join(dir, file), w, h);
}

static long differing(const unsigned *a, const unsigned *b, int w, int h)
{
    long n = 0;
    int i;

    for (i = 0; i < w * h; i++)
        n += (a[i] & 0xffffffu) != (b[i] & 0xffffffu);
    return n;
}

/* Each override does what the statement would: the picture with the
 * option equals the picture with the statement, and differs from the
 * scene's own. */
static void override_matches(const char *dir, const char *option,
                             const char *statement, const unsigned *plain)
{
    char scene[1024], name[64];
    unsigned *opt, *st;
    int w = 0, h = 0, w2 = 0, h2 = 0;

    snprintf(name, sizeof name, "option_%s", statement);
    for (char *p = name; *p; p++)
        *p = *p == ' ' ? '_' : *p;
    opt = render_png(dir, name, broadside, option, &w, &h);
    snprintf(scene, sizeof scene, "%s%s\n", broadside, statement);
    memcpy(name, "inline", 6);      /* "inline_shade_flat" */
    st = render_png(dir, name, scene, "", &w2, &h2);
    if (opt && st && w == w2 && h == h2) {
        CHECK(differing(opt, st, w, h) == 0, "%s is not '%s'", option,
              statement);
        CHECK(differing(opt, plain, w, h) > 50, "%s changed %ld pixels",
              option, differing(opt, plain, w, h));
    } else {
        test_fail(__FILE__, __LINE__, "%s: no image", option);
    }
    free(opt);
    free(st);
}

static void test_overrides(void)
{
    const char *dir = case_dir("overrides");
    int w = 0, h = 0;
    unsigned *plain = render_png(dir, "plain", broadside, "", &w, &h);
    unsigned *small;

    if (!plain)
        return;
    override_matches(dir, "--shade flat", "shade flat", plain);
    override_matches(dir, "--hidden=backface", "hidden backface", plain);
    override_matches(dir, "--lighting off", "lighting off", plain);
    override_matches(dir, "--backlit on", "backlit on", plain);
    small = render_png(dir, "small", broadside, "--size 80x60", &w, &h);
    CHECK(small && w == 80 && h == 60, "--size 80x60 gave %dx%d", w, h);
    free(small);
    free(plain);
}

/* The centre column of the pixels that are not the ocean (seen from
 * above, there is no sky). */
static double centroid_x(const unsigned *img, int w, int h, long *n)
{
    unsigned ocean = px(img, w, w - 1, 0);
    double sx = 0;
    int x, y;

    *n = 0;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++)
            if (px(img, w, x, y) != ocean) {
                sx += x + 0.5;
                (*n)++;
            }
    return *n ? sx / (double)*n : 0;
}

/* --frames 3 --fps 2: frames 0..2 at t = 0, 0.5, 1 s; a ship at 200 kn
 * heading east, seen from 1000 m straight above, moves 51.4 m a frame. */
static void test_animation(void)
{
    const char *dir = case_dir("anim");
    const double fov = 40, height = 1000, v = 200 * 1852.0 / 3600.0;
    char args[1024], name[64], *out = NULL;
    double cx[3];
    int k, rc;

    write_text(join(dir, "a.scene"),
               "size 200 200\nfov 40\nlighting off\n"
               "camera eye 0 1000 0 target 0 0 0 up 0 0 -1\n"
               "ship d ddg51 at -150 0 heading 90 speed 200\n");
    snprintf(args, sizeof args, "--frames 3 --fps 2 %s -o %s/f_%%03d.png",
             join(dir, "a.scene"), dir);
    rc = run(args, &out);
    CHECK(rc == 0, "exit %d: %s", rc, out);
    CHECK(strstr(out, "3 frames of") && strstr(out, "frames/s"),
          "no summary: '%s'", out);
    CHECK(strstr(out, "f_000.png .. ") != NULL, "summary '%s'", out);
    CHECK(!strchr(out, '\r'), "a progress line without a terminal");
    free(out);
    CHECK(strcmp(test_listing(dir), "a.scene f_000.png f_001.png f_002.png") == 0,
          "files: %s", test_listing(dir));
    for (k = 0; k < 3; k++) {
        int w = 0, h = 0;
        long n = 0;
        unsigned *img;
        snprintf(name, sizeof name, "f_%03d.png", k);
        img = test_read_png(join(dir, name), &w, &h);
        cx[k] = img ? centroid_x(img, w, h, &n) : 0;
        CHECK(img && n > 50, "frame %d: %ld ship pixels", k, n);
        free(img);
    }
    /* the decks are 6-40 m up: 1000 m less that, within 2 % */
    for (k = 1; k < 3; k++) {
        double want = v * 0.5 * 100 / ((height - 10) * tan(fov / 2 * DEG));
        CHECK(fabs(cx[k] - cx[k - 1] - want) < 0.03 * want + 0.3,
              "frame %d moved %.2f px, want %.2f", k, cx[k] - cx[k - 1],
              want);
    }
}

/* Without a frame number an animation gets _%04d before the extension. */
static void test_animation_numbers_frames_itself(void)
{
    const char *dir = case_dir("autonum");
    char args[1024], *out = NULL;
    int rc;

    write_text(join(dir, "a.scene"), "size 32 24\n");
    snprintf(args, sizeof args, "-q -n 2 %s -o %s", join(dir, "a.scene"),
             join(dir, "anim.exr"));
    rc = run(args, &out);
    CHECK(rc == 0, "exit %d: %s", rc, out);
    CHECK(strcmp(test_listing(dir), "a.scene anim_0000.exr anim_0001.exr") == 0,
          "files: %s", test_listing(dir));
    free(out);
}

/* On a terminal the progress line counts the frames. */
static void test_progress_on_a_terminal(void)
{
    const char *dir = case_dir("progress");
    char cmd[2048], *out = NULL;
    int rc;

    if (test_capture("command -v script >/dev/null", NULL) != 0) {
        test_note("no script(1): progress line not checked");
        return;
    }
    write_text(join(dir, "a.scene"), "size 16 16\n");
    snprintf(cmd, sizeof cmd, "script -qec \"%s/irisrender -n 4 %s -o "
             "%s/p_%%d.png\" /dev/null", test_env_or("BINDIR", "bin"),
             join(dir, "a.scene"), dir);
    rc = test_capture(cmd, &out);
    CHECK(rc == 0, "exit %d: %s", rc, out ? out : "");
    CHECK(out && strstr(out, "\rframe 1/4") && strstr(out, "\rframe 4/4"),
          "no progress line in '%s'", out ? out : "");
    free(out);
}

/* ==================================================================== */
/* Errors                                                                */
/* ==================================================================== */

struct error_case {
    const char *name;
    const char *scene;          /* written to DIR/s.scene */
    const char *args;           /* %s: DIR */
    int status;
    const char *message;
};

static const struct error_case error_cases[] = {
    {"bad_scene", "size 64 48\nfov 40\nshade phong\n", "%s/s.scene -o %s/o.png",
     1, "s.scene:3: shade: unknown mode 'phong'"},
    {"missing_model", "size 64 48\nship a nosuch at 0 0\n",
     "%s/s.scene -o %s/o.png", 1, "s.scene:2: model 'nosuch' not found"},
    {"not_a_model", "size 8 8\nship a /etc/passwd at 0 0\n",
     "%s/s.scene -o %s/o.png", 1,
     "s.scene:2: model '/etc/passwd': a model file's name ends in .obj or "
     ".ship"},
    {"missing_scene", NULL, "%s/none.scene -o %s/o.png", 1,
     "none.scene: No such file or directory"},
    {"unwritable", "size 8 8\n", "%s/s.scene -o %s/s.scene/o.png", 1,
     "cannot write in"},
    {"no_directory", "size 8 8\n", "%s/s.scene -o %s/nowhere/o.exr", 1,
     "cannot write in"},
    {"bad_flag", "size 8 8\n", "--frobnicate %s/s.scene -o %s/o.png", 2,
     "unknown option '--frobnicate'"},
    {"bad_frames", "size 8 8\n", "--frames 0 %s/s.scene -o %s/o.png", 2,
     "invalid frame count '0'"},
    {"bad_fps", "size 8 8\n", "--fps -1 %s/s.scene -o %s/o.png", 2,
     "invalid frame rate"},
    {"bad_size", "size 8 8\n", "--size 0x10 %s/s.scene -o %s/o.png", 2,
     "invalid size '0x10'"},
    {"bad_shade", "size 8 8\n", "--shade=phong %s/s.scene -o %s/o.png", 2,
     "invalid --shade 'phong'"},
    {"bad_hidden", "size 8 8\n", "--hidden painter %s/s.scene -o %s/o.png",
     2, "invalid --hidden 'painter'"},
    {"bad_lighting", "size 8 8\n", "--lighting dim %s/s.scene -o %s/o.png",
     2, "invalid --lighting 'dim'"},
    {"bad_extension", "size 8 8\n", "%s/s.scene -o %s/o.jpg", 2,
     "must end in .png or .exr"},
    {"bad_pattern", "size 8 8\n", "-n 2 %s/s.scene -o %s/o_%%s.png", 2,
     "only one %d-style frame number"},
    {"no_output", "size 8 8\n", "%s/s.scene", 2, "no output given"},
    {"two_scenes", "size 8 8\n", "%s/s.scene %s/s.scene -o o.png", 2,
     "one scene file only"},
};

static void test_errors_leave_nothing(void)
{
    size_t i;

    for (i = 0; i < sizeof error_cases / sizeof error_cases[0]; i++) {
        const struct error_case *c = &error_cases[i];
        const char *dir = case_dir(c->name);
        char args[1024], *out = NULL;
        const char *want = c->scene ? "s.scene" : "";
        int rc;

        if (c->scene)
            write_text(join(dir, "s.scene"), c->scene);
        snprintf(args, sizeof args, c->args, dir, dir);
        rc = run(args, &out);
        CHECK(rc == c->status, "%s: exit %d, want %d: %s", c->name, rc,
              c->status, out);
        CHECK(strstr(out, c->message) != NULL, "%s: '%s' lacks '%s'",
              c->name, out, c->message);
        CHECK(strcmp(test_listing(dir), want) == 0, "%s: left '%s'", c->name,
              test_listing(dir));
        free(out);
    }
}

/* An animation that fails part-way writes no frame at all: frame 0
 * goes to f0/ (there), frame 1 to f1/ (missing). */
static void test_failed_animation_writes_nothing(void)
{
    const char *dir = case_dir("partial");
    char args[1024], sub[600], *out = NULL;
    int rc;

    write_text(join(dir, "s.scene"), "size 16 16\n");
    snprintf(sub, sizeof sub, "mkdir '%s'", join(dir, "f0"));
    test_capture(sub, NULL);
    snprintf(args, sizeof args, "-n 3 %s -o %s/f%%d/x.png",
             join(dir, "s.scene"), dir);
    rc = run(args, &out);
    CHECK(rc == 1, "exit %d: %s", rc, out);
    CHECK(strstr(out, "f1/x.png: cannot write frame 1") != NULL,
          "no message: '%s'", out);
    CHECK(strstr(out, "1 of 3 frames rendered; no file written, existing "
                      "files unchanged") != NULL,
          "no summary of the failure: '%s'", out);
    CHECK(strcmp(test_listing(join(dir, "f0")), "") == 0, "f0 holds '%s'",
          test_listing(join(dir, "f0")));
    CHECK(!exists(join(dir, "f1")), "f1 created");
    free(out);
}

/* The polygons a scene draws per frame, counted from the scene text and
 * the object data files themselves: every "ship NAME MODEL" line adds
 * MODEL's polygons, an "ocean" line one more.  0 on any error. */
static size_t scene_polygons(const char *path)
{
    FILE *fp = fopen(path, "r");
    char line[1024], name[256], model[256], file[1024], err[256];
    size_t total = 0;

    if (!fp)
        return 0;
    while (fgets(line, sizeof line, fp)) {
        irisgl_model *m = NULL;
        if (strncmp(line, "ocean", 5) == 0 && (line[5] == ' ' || line[5] == '\t'))
            total++;
        if (sscanf(line, "ship %255s %255s", name, model) != 2)
            continue;
        snprintf(file, sizeof file, "%s/ships/%s.obj",
                 test_env_or("BUILD", "build"), model);
        if (irisgl_objdata_load(file, &m, err, sizeof err) != 0) {
            test_note("%s", err);
            fclose(fp);
            return 0;
        }
        total += m->npolygons;
        irisgl_model_free(m);
    }
    fclose(fp);
    return total;
}

/* The default scene renders (small), sky at the top, our own forecastle
 * at the bottom, drawing every polygon of its ships and the ocean. */
static void test_default_scene_renders(void)
{
    const char *dir = case_dir("default");
    char args[1024], *out = NULL;
    unsigned *img;
    int w = 0, h = 0, rc;

    snprintf(args, sizeof args, "--size 320x256 scenes/bridge.scene -o %s",
             join(dir, "b.png"));
    rc = run(args, &out);
    CHECK(rc == 0, "exit %d: %s", rc, out);
    {
        char want[64];
        snprintf(want, sizeof want, "1 frame of %zu polygons at 320x256",
                 scene_polygons("scenes/bridge.scene"));
        CHECK(strstr(out, want) != NULL, "summary '%s' lacks '%s'", out, want);
    }
    free(out);
    img = test_read_png(join(dir, "b.png"), &w, &h);
    if (!img) {
        test_fail(__FILE__, __LINE__, "no image");
        return;
    }
    CHECK(w == 320 && h == 256, "%dx%d", w, h);
    CHECK(px(img, w, 0, h - 1) == (158u | 189u << 8 | 219u << 16),
          "top left %06x is not the sky", px(img, w, 0, h - 1));
    CHECK(px(img, w, w / 3, 0) != px(img, w, w - 1, h / 3),
          "no forecastle in front of the ocean");
    free(img);
}

int main(void)
{
    TEST_RUN(test_help_and_version);
    TEST_RUN(test_png_and_exr_agree);
    TEST_RUN(test_overrides);
    TEST_RUN(test_animation);
    TEST_RUN(test_animation_numbers_frames_itself);
    TEST_RUN(test_progress_on_a_terminal);
    TEST_RUN(test_errors_leave_nothing);
    TEST_RUN(test_failed_animation_writes_nothing);
    TEST_RUN(test_default_scene_renders);
    return test_finish();
}
