/* SPDX-License-Identifier: MIT */
/*
 * scenerate.c - the thesis-scene bench: frames/s of the renderer's
 * default bridge scene (scenes/bridge.scene: 1280x1024, four ships and
 * the ocean, about 1000 polygons, lit, Gouraud, z-buffered) drawn through
 * cmd/scene.h, against the thesis's ~4 frames/s (IV.C.2).  The scene's
 * own modes come first; the variants after it show what each of the
 * thesis's choices costs.
 *
 * A run draws N frames (scene_draw_frame + swapbuffers, the ships moving
 * 1/30 s per frame, no file output); its final frame is checksummed,
 * must match every other run's, and must show the ships: it is compared
 * with the same frame drawn without them.
 */
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "scene.h"

#define FRAME_DT (1.0 / 30.0)
#define MIN_SHIP_PIXELS 2000    /* the four ships and our own bow */

struct variant {
    const char *name;
    int shade;              /* enum scene_shade, or -1: the scene's */
    int hidden;             /* enum scene_hidden, or -1 */
    int lighting;           /* 0, 1, or -1 */
};

static const struct variant variants[] = {
    { "scene (lit gouraud zbuffer)", -1, -1, -1 },
    { "flat", SCENE_FLAT, -1, -1 },
    { "lighting off", -1, -1, 0 },
    { "backface only", -1, SCENE_BACKFACE, -1 },
    { "backface + zbuffer", -1, SCENE_BOTH, -1 },
};

struct options {
    const char *scene;
    const char *outdir;
    int runs, frames, quick;
};

#define MAX_RUNS 64
#define N_VARIANTS (sizeof variants / sizeof variants[0])

struct scene_result {
    double secs[MAX_RUNS];      /* CPU seconds of each run */
    double fps_med, fps_min, fps_max;
    long ship_pixels;
    uint64_t checksum;
};

static void apply(struct scene *s, const struct variant *v,
                  const struct scene *orig)
{
    s->shade = v->shade >= 0 ? (enum scene_shade)v->shade : orig->shade;
    s->hidden = v->hidden >= 0 ? (enum scene_hidden)v->hidden : orig->hidden;
    s->lighting = v->lighting >= 0 ? v->lighting : orig->lighting;
}

static double total_cpu, total_wall;

/* Draws frames and returns their CPU time (see bench_cpu_now); *wall gets
 * the wall time.  Not inlined, so a profiler can collect this and only
 * this (valgrind --tool=callgrind --toggle-collect=timed_run). */
__attribute__((noinline))
static double timed_run(struct scene *s, int frames, double *wall)
{
    double w0 = bench_now(), c0 = bench_cpu_now(), c1;
    for (int f = 0; f < frames; f++) {
        scene_draw_frame(s, f * FRAME_DT);
        swapbuffers();
    }
    c1 = bench_cpu_now();
    *wall = bench_now() - w0;
    return c1 - c0;
}

/* Pixels of a run's final frame that the ships change: the same frame
 * drawn with no ships differs from it there and only there. */
static long ship_pixels(struct scene *s, int frames)
{
    irisgl_framebuffer fb;
    size_t nships = s->nships, n;
    unsigned int *with;
    long diff = 0;
    /* the variant's final frame again: other variants ran since */
    scene_draw_frame(s, (frames - 1) * FRAME_DT);
    swapbuffers();
    if (irisgl_get_framebuffer(&fb) != 0)
        bench_fail("no framebuffer");
    n = (size_t)fb.width * fb.height;
    with = malloc(n * sizeof *with);
    if (!with)
        bench_fail("out of memory");
    memcpy(with, fb.front, n * sizeof *with);
    s->nships = 0;
    scene_draw_frame(s, (frames - 1) * FRAME_DT);
    swapbuffers();
    s->nships = nships;
    irisgl_get_framebuffer(&fb);
    for (size_t i = 0; i < n; i++)
        diff += (with[i] & 0xffffffu) != (fb.front[i] & 0xffffffu);
    free(with);
    return diff;
}

/* Run i of one variant: one untimed frame to bring the variant's state
 * back into the caches, then the timed frames. */
static void run_once(struct scene *s, const struct options *o, int v,
                     int i, struct scene_result *r, FILE *runs)
{
    double dummy, wall;
    uint64_t sum;
    timed_run(s, 1, &dummy);
    r->secs[i] = timed_run(s, o->frames, &wall);
    total_cpu += r->secs[i];
    total_wall += wall;
    sum = bench_frame_checksum();
    if (i > 0 && sum != r->checksum)
        bench_fail("%s run %d: checksum %016llx differs from run 0's "
                   "%016llx", variants[v].name, i, (unsigned long long)sum,
                   (unsigned long long)r->checksum);
    r->checksum = sum;
    fprintf(runs, "\"%s\",%d,%d,%.6f,%.6f,%.2f,%016llx\n", variants[v].name,
            i, o->frames, r->secs[i], wall, o->frames / r->secs[i],
            (unsigned long long)sum);
}

static void summarise(struct scene *s, const struct options *o, int v,
                      struct scene_result *r)
{
    r->fps_med = o->frames / bench_median(r->secs, o->runs);
    r->fps_min = o->frames / r->secs[o->runs - 1];
    r->fps_max = o->frames / r->secs[0];
    r->ship_pixels = ship_pixels(s, o->frames);
    if (r->ship_pixels < MIN_SHIP_PIXELS)
        bench_fail("%s: only %ld pixels show ships (wrong or empty frame)",
                   variants[v].name, r->ship_pixels);
}

static const char usage[] =
    "usage: scenerate [--quick] [--runs N] [--frames N] [-o DIR] [scene]\n"
    "Frames per second of the thesis's bridge scene (default\n"
    "scenes/bridge.scene) in every mode; results in DIR (default\n"
    "bench/results).  See bench/README.md.\n";

static void parse_args(int argc, char **argv, struct options *o)
{
    o->scene = "scenes/bridge.scene";
    o->outdir = "bench/results";
    o->runs = 7;
    o->frames = 100;
    o->quick = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--quick") == 0) {
            o->quick = 1;
            o->runs = 5;
            o->frames = 10;
        } else if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            o->outdir = argv[++i];
        else if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc)
            o->frames = atoi(argv[++i]);
        else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            o->runs = atoi(argv[++i]);
        else if (argv[i][0] != '-')
            o->scene = argv[i];
        else
            bench_help_or_bad_option("scenerate", argv[i], usage);
    }
    if (o->runs < 5 || o->runs > MAX_RUNS || o->frames < 1)
        bench_fail("--runs must be 5..64 and --frames at least 1");
}

static struct scene *open_scene(const struct options *o)
{
    char err[512];
    struct scene *s;
    if (scene_load(o->scene, &s, err, sizeof err) != 0)
        bench_fail("%s", err);
    irisgl_set_output(NULL);
    if (scene_open_window(s) < 0)
        bench_fail("cannot open a %dx%d window", s->width, s->height);
    if (scene_setup_models(s, err, sizeof err) != 0)
        bench_fail("%s", err);
    return s;
}

static void report(FILE *csv, const struct scene *s, const char *name,
                   const struct scene_result *r)
{
    char range[48];
    snprintf(range, sizeof range, "[%.1f - %.1f]", r->fps_min, r->fps_max);
    printf("%-28s %10.1f %20s %9.1f %12.0f %10ld %016llx\n", name,
           r->fps_med, range, r->fps_med / THESIS_FRAMES_PER_S,
           r->fps_med * (double)s->npolygons, r->ship_pixels,
           (unsigned long long)r->checksum);
    fprintf(csv, "\"%s\",%d,%d,%zu,%.2f,%.2f,%.2f,%.1f,%.0f,%ld,%016llx,"
                 "\"%s\"\n",
            name, s->width, s->height, s->npolygons, r->fps_med, r->fps_min,
            r->fps_max, r->fps_med / THESIS_FRAMES_PER_S,
            r->fps_med * (double)s->npolygons, r->ship_pixels,
            (unsigned long long)r->checksum, bench_cpu_model());
    fflush(stdout);
}

int main(int argc, char **argv)
{
    struct options o;
    struct scene *s, orig;
    FILE *csv, *runs;
    double scene_fps;
    static struct scene_result res[N_VARIANTS];

    parse_args(argc, argv, &o);
    /* timed in this thread's CPU time: this thread must do all the
     * drawing (sidebyside and sweep measure threads) */
    bench_set_threads(1);
    s = open_scene(&o);
    orig = *s;
    printf("# scenerate: %s, %dx%d, %zu polygons a frame (ocean included); "
           "median of %d runs of %d frames (thread CPU time), variants "
           "interleaved, after a warm-up; %s\n",
           o.scene, s->width, s->height, s->npolygons, o.runs, o.frames,
           o.quick ? "quick" : "full");
    bench_print_machine(stdout);
    printf("%-28s %10s %20s %9s %12s %10s %16s\n", "mode", "frames/s",
           "[min - max]", "x4 fps", "polys/s", "ship px", "checksum");
    csv = bench_open_result(o.outdir, o.quick ? "scenerate-quick.csv"
                                              : "scenerate.csv");
    runs = bench_open_result(o.outdir, o.quick ? "scenerate-quick-runs.csv"
                                               : "scenerate-runs.csv");
    fputs("mode,width,height,polygons_per_frame,fps_median,fps_min,fps_max,"
          "ratio_to_4fps,polys_per_s,ship_pixels,checksum,cpu\n", csv);
    fputs("mode,run,frames,cpu_seconds,wall_seconds,fps,checksum\n", runs);
    /* warm-up, then run i of every variant before run i + 1 of any: a
     * burst of other work on a shared machine spreads over all of them */
    for (size_t v = 0; v < N_VARIANTS; v++) {
        double wall;
        apply(s, &variants[v], &orig);
        timed_run(s, o.frames, &wall);
    }
    for (int i = 0; i < o.runs; i++)
        for (size_t v = 0; v < N_VARIANTS; v++) {
            apply(s, &variants[v], &orig);
            run_once(s, &o, (int)v, i, &res[v], runs);
        }
    for (size_t v = 0; v < N_VARIANTS; v++) {
        apply(s, &variants[v], &orig);
        summarise(s, &o, (int)v, &res[v]);
        report(csv, s, variants[v].name, &res[v]);
    }
    scene_fps = res[0].fps_med;
    fclose(csv);
    fclose(runs);
    printf("# target: thesis scene at %dx%d: %.1f frames/s median = %.0fx "
           "the thesis's ~4; target 500: %s\n", s->width, s->height,
           scene_fps, scene_fps / THESIS_FRAMES_PER_S,
           scene_fps >= 500 ? "MET" : "NOT MET");
    printf("# timed runs: %.1f s of CPU in %.1f s of wall time (%.0f%% of "
           "a core: the rest went to other programs)\n", total_cpu,
           total_wall, total_wall > 0 ? 100.0 * total_cpu / total_wall : 0.0);
    scene_free(s);
    return 0;
}
