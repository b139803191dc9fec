/* SPDX-License-Identifier: MIT */
/*
 * sidebyside.c - libirisgl against Mesa's llvmpipe on the same scenes,
 * in the same run, interleaved, and the speed targets that rest on them:
 *
 *   ships       the bridge scene (four ships and a near-clipped ocean,
 *               lit Gouraud, z-buffer + backface, 1280x1024)
 *   small-tris  100,000 lit Gouraud z-buffered triangles of ~20 pixels
 *   big-quads   200 large overlapping lit quads (fill-bound)
 *   quads-100   lit Gouraud z-buffered 100-pixel quads on a grid
 *   tris-obj    small-tris recorded once into a display list and called
 *               each frame (callobj; glCallList): what compiling a list
 *               saves over immediate mode
 *
 * Engines: libirisgl on one thread, libirisgl on N threads and llvmpipe
 * on N threads (LP_NUM_THREADS, N from IRISGL_THREADS or the cores).
 * Wall time per frame (several threads work on a frame), median, min and
 * max of the runs; run i of every scene and engine comes before run i + 1
 * of any.  Each scene's final frames are compared (PSNR) so the numbers
 * are known to measure the same picture.  See bench/README.md.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>

#include "bench.h"
#include "sbs.h"
#include "sbs_chart.h"
#include "scene.h"

#define MAX_RUNS 64
/* below this the two pictures are not the same scene: the bench fails */
#define MIN_PSNR_DB 20.0

struct options {
    int runs, quick, threads;
    double min_run_s;
    const char *outdir, *scene, *images;
};

static struct sbs_scene scenes[SBS_N_SCENES];
static struct sbs_result results[SBS_N_SCENES][SBS_N_ENGINES];
static double secs[SBS_N_SCENES][SBS_N_ENGINES][MAX_RUNS];
/* CPU seconds per frame of the whole process (only one engine draws at
 * a time): the work a frame costs whatever the machine's load; for
 * libirisgl on one thread the measure polyrate and scenerate use */
static double cpu[SBS_N_SCENES][SBS_N_ENGINES][MAX_RUNS];
static double cpu1_total, wall1_total;
static int frames_per_run[SBS_N_SCENES];
static int engine_on[SBS_N_ENGINES];

static const char usage[] =
    "usage: sidebyside [--quick] [--runs N] [--threads N] [-o DIR]\n"
    "                  [--images DIR] [--scene FILE]\n"
    "libirisgl against Mesa's llvmpipe (OSMesa, when built with it: make\n"
    "bench-mesa) on the bridge scene, 100,000 small triangles (immediate\n"
    "mode and from a display list), 200 large quads and 100-pixel quads,\n"
    "interleaved in one run; prints frame times\n"
    "(median [min - max]), polygons/s, the ratio between the two and the\n"
    "speed targets.  Threads: --threads, else IRISGL_THREADS, else the\n"
    "cores.  Results in DIR (default bench/results), the two pictures of\n"
    "each scene in --images DIR.  See bench/README.md.\n";

static void parse_args(int argc, char **argv, struct options *o)
{
    const char *env = getenv("IRISGL_THREADS");
    /* many short runs: on a shared machine a median of many samples
     * taken close together is what stays put */
    o->runs = 11;
    o->quick = 0;
    o->min_run_s = 0.15;
    o->outdir = "bench/results";
    o->scene = "scenes/bridge.scene";
    o->images = NULL;
    o->threads = env && atoi(env) > 0 ? atoi(env) : bench_cpu_count();
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--quick") == 0) {
            o->quick = 1;
            o->runs = 5;
            o->min_run_s = 0.04;
        } else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            o->runs = atoi(argv[++i]);
        else if (strcmp(argv[i], "--threads") == 0 && i + 1 < argc)
            o->threads = atoi(argv[++i]);
        else if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            o->outdir = argv[++i];
        else if (strcmp(argv[i], "--images") == 0 && i + 1 < argc)
            o->images = argv[++i];
        else if (strcmp(argv[i], "--scene") == 0 && i + 1 < argc)
            o->scene = argv[++i];
        else
            bench_help_or_bad_option("sidebyside", argv[i], usage);
    }
    if (o->runs < 5 || o->runs > MAX_RUNS)
        bench_fail("--runs must be 5..64 (a median of at least 5)");
    if (o->threads < 1)
        o->threads = 1;
}

static void build_scenes(const struct options *o)
{
    static const char *keys[SBS_N_SCENES] = { "ships", "small-tris",
                                             "big-quads", "quads-100",
                                             "tris-obj" };
    static const char *titles[SBS_N_SCENES] = {
        "four ships + near-clipped ocean (z + backface)",
        "100,000 lit 20-pixel triangles",
        "200 large overlapping lit quads (fill)",
        "lit Gouraud z 100-pixel quads, 8 passes a frame",
        "100,000 lit 20-pixel triangles from a display list" };
    const int w = 1280, h = 1024;
    sbs_load_ships(&scenes[0], o->scene);
    for (int s = 1; s < SBS_N_SCENES; s++) {
        scenes[s].kind = SBS_MESH;
        scenes[s].width = w;
        scenes[s].height = h;
    }
    sbs_mesh_small_tris(&scenes[1].mesh, w, h, 100000, 20.0);
    /* each a fifth of the window: 40 layers of fill a frame */
    sbs_mesh_big_quads(&scenes[2].mesh, w, h, 200, w * h / 5.0);
    sbs_mesh_quad_grid(&scenes[3].mesh, w, h, 100.0);
    /* polyrate's measure leaves the clear out: 8 passes over the grid a
     * frame make it a small part (the later passes still read and write
     * every z, LEQUAL) */
    scenes[3].mesh.passes = 8;
    /* small-tris again (the same seed, the same triangles), recorded */
    sbs_mesh_small_tris(&scenes[4].mesh, w, h, 100000, 20.0);
    scenes[4].mesh.from_object = 1;
    for (int s = 0; s < SBS_N_SCENES; s++) {
        scenes[s].key = keys[s];
        scenes[s].title = titles[s];
    }
}

/* How many times faster engine e draws scene s than llvmpipe; 0 when
 * either was not measured. */
static double sbs_ratio_to_mesa(int s, int e)
{
    const struct sbs_result *m = &results[s][SBS_MESA], *r = &results[s][e];
    if (e == SBS_MESA || !m->measured || !r->measured || r->ms_med <= 0)
        return 0;
    return m->ms_med / r->ms_med;
}

/* The same from the fastest run of each: on a busy machine the least
 * disturbed runs. */
static double best_ratio_to_mesa(int s, int e)
{
    const struct sbs_result *m = &results[s][SBS_MESA], *r = &results[s][e];
    if (sbs_ratio_to_mesa(s, e) <= 0 || r->ms_min <= 0)
        return 0;
    return m->ms_min / r->ms_min;
}

static void run_engine(int s, int e, int frames)
{
    if (e == SBS_MESA)
        sbs_mesa_frames(&scenes[s], 0, frames);
    else {
        bench_set_threads(e == SBS_IRIS_1 ? 1 : results[s][e].threads);
        sbs_iris_frames(&scenes[s], 0, frames);
    }
}

/* Frames per run: enough for min_run_s on libirisgl's one thread, the
 * same for every engine so their runs draw the same frames. */
static void calibrate(const struct options *o)
{
    for (int s = 0; s < SBS_N_SCENES; s++) {
        double t0, t;
        run_engine(s, SBS_IRIS_1, 1);
        t0 = bench_now();
        run_engine(s, SBS_IRIS_1, 2);
        t = (bench_now() - t0) / 2;
        frames_per_run[s] = (int)ceil(o->min_run_s / (t > 1e-6 ? t : 1e-6));
        if (frames_per_run[s] < 2)
            frames_per_run[s] = 2;
    }
}

static void timed_runs(const struct options *o, FILE *runs)
{
    for (int s = 0; s < SBS_N_SCENES; s++)      /* warm-up */
        for (int e = 0; e < SBS_N_ENGINES; e++)
            if (engine_on[e])
                run_engine(s, e, 1);
    for (int i = 0; i < o->runs; i++)
        for (int s = 0; s < SBS_N_SCENES; s++)
            for (int e = 0; e < SBS_N_ENGINES; e++) {
                double t0, c0;
                if (!engine_on[e])
                    continue;
                if (e == SBS_MESA)
                    sbs_mesa_bind(&scenes[s]);
                c0 = bench_process_cpu_now();
                t0 = bench_now();
                run_engine(s, e, frames_per_run[s]);
                secs[s][e][i] = (bench_now() - t0) / frames_per_run[s];
                cpu[s][e][i] = (bench_process_cpu_now() - c0) /
                               frames_per_run[s];
                if (e == SBS_IRIS_1) {
                    cpu1_total += cpu[s][e][i] * frames_per_run[s];
                    wall1_total += secs[s][e][i] * frames_per_run[s];
                }
                fprintf(runs, "%s,%s,%d,%d,%d,%.6f\n", scenes[s].key,
                        sbs_engine_name(e), results[s][e].threads, i,
                        frames_per_run[s], secs[s][e][i]);
            }
}

static void summarise(const struct options *o)
{
    for (int s = 0; s < SBS_N_SCENES; s++)
        for (int e = 0; e < SBS_N_ENGINES; e++) {
            struct sbs_result *r = &results[s][e];
            if (!engine_on[e])
                continue;
            r->ms_med = 1e3 * bench_median(secs[s][e], o->runs);
            r->ms_min = 1e3 * secs[s][e][0];
            r->ms_max = 1e3 * secs[s][e][o->runs - 1];
            r->polys_s = scenes[s].polys / (r->ms_med * 1e-3);
            r->measured = 1;
            r->cpu_ms_med = 1e3 * bench_median(cpu[s][e], o->runs);
        }
}

/* The mesa picture into a libirisgl window, saved as PNG. */
static void save_images(const struct options *o, int s,
                        const unsigned int *mesa)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s-libirisgl.png", o->images,
             scenes[s].key);
    winset(scenes[s].iris_gid);
    if (irisgl_save_frame(path) != 0)
        bench_fail("cannot write %s", path);
    if (!mesa)
        return;
    snprintf(path, sizeof path, "%s/%s-llvmpipe.png", o->images,
             scenes[s].key);
    /* lrectwrite takes one unsigned long a pixel */
    long n = (long)scenes[s].width * scenes[s].height;
    unsigned long *px = malloc((size_t)n * sizeof *px);
    if (!px)
        bench_fail("out of memory");
    for (long i = 0; i < n; i++)
        px[i] = mesa[i];
    lrectwrite(0, 0, (Screencoord)(scenes[s].width - 1),
               (Screencoord)(scenes[s].height - 1), px);
    free(px);
    if (scenes[s].kind == SBS_SHIPS)
        swapbuffers();
    if (irisgl_save_frame(path) != 0)
        bench_fail("cannot write %s", path);
}

/* The clear colour, packed as the framebuffer holds it. */
static unsigned int background(const struct sbs_scene *sc)
{
    unsigned int c = 0;
    if (sc->kind != SBS_SHIPS)
        return 0;
    for (int k = 0; k < 3; k++)
        c |= (unsigned int)lround(sc->ships->sky[k] * 255.0) << (8 * k);
    return c;
}

/* The final frames of both engines: bit-identical across thread counts,
 * close to llvmpipe's (PSNR), and not empty. */
static void compare_pictures(const struct options *o)
{
    for (int s = 0; s < SBS_N_SCENES; s++) {
        struct sbs_scene *sc = &scenes[s];
        long n = (long)sc->width * sc->height;
        const unsigned int *mesa = NULL;
        unsigned int *iris = malloc((size_t)n * sizeof *iris);
        uint64_t one;
        if (!iris)
            bench_fail("out of memory");
        run_engine(s, SBS_IRIS_1, 1);
        one = bench_frame_checksum();
        if (engine_on[SBS_IRIS_N]) {
            run_engine(s, SBS_IRIS_N, 1);
            results[s][SBS_IRIS_N].same_as_one = bench_frame_checksum() == one;
        }
        memcpy(iris, sbs_iris_pixels(sc), (size_t)n * sizeof *iris);
        if (bench_covered_pixels(background(sc)) < n / 10)
            bench_fail("%s: less than a tenth of the frame drawn", sc->key);
        if (engine_on[SBS_MESA]) {
            run_engine(s, SBS_MESA, 1);
            mesa = sbs_mesa_pixels(sc);
            results[s][SBS_MESA].psnr = sbs_psnr(iris, mesa, n, 16,
                                                 &results[s][SBS_MESA].off);
        }
        if (o->images)
            save_images(o, s, mesa);
        free(iris);
        if (mesa && results[s][SBS_MESA].psnr < MIN_PSNR_DB)
            bench_fail("%s: the llvmpipe picture differs from libirisgl's "
                       "(PSNR %.1f dB < %.0f): not the same scene",
                       sc->key, results[s][SBS_MESA].psnr, MIN_PSNR_DB);
        if (engine_on[SBS_IRIS_N] && !results[s][SBS_IRIS_N].same_as_one)
            bench_fail("%s: %d threads draw other pixels than one thread",
                       sc->key, results[s][SBS_IRIS_N].threads);
    }
}

static void print_table(FILE *csv)
{
    printf("%-10s %-9s %3s %9s %20s %8s %10s %7s %7s %6s %6s %s\n",
           "scene", "engine", "thr", "ms/frame", "[min - max]", "cpu ms",
           "polys/s", "x5,500", "vs llvm", "(best)", "(work)", "picture");
    fputs("scene,engine,threads,polys_per_frame,ms_median,ms_min,ms_max,"
          "polys_per_s,ratio_to_5500,ratio_to_llvmpipe,best_ratio,"
          "work_ratio,psnr_db,cpu_ms_median,cpu\n", csv);
    for (int s = 0; s < SBS_N_SCENES; s++)
        for (int e = 0; e < SBS_N_ENGINES; e++) {
            const struct sbs_result *r = &results[s][e];
            char range[48], vs[16] = "", best[16] = "", work[16] = "";
            char pic[48] = "";
            double ratio = sbs_ratio_to_mesa(s, e);
            double b = best_ratio_to_mesa(s, e);
            double w = ratio > 0 ? results[s][SBS_MESA].cpu_ms_med /
                                   r->cpu_ms_med : 0;
            if (!r->measured)
                continue;
            snprintf(range, sizeof range, "[%.3f - %.3f]", r->ms_min,
                     r->ms_max);
            if (ratio > 0) {
                snprintf(vs, sizeof vs, "%.2fx", ratio);
                snprintf(best, sizeof best, "%.2fx", b);
                snprintf(work, sizeof work, "%.2fx", w);
            }
            if (e == SBS_MESA)
                snprintf(pic, sizeof pic, "PSNR %.1f dB, %.2f%% px off",
                         r->psnr, 100 * r->off);
            else if (e == SBS_IRIS_N)
                snprintf(pic, sizeof pic, "%s 1 thread",
                         r->same_as_one ? "identical to" : "DIFFERS from");
            printf("%-10s %-9s %3d %9.3f %20s %8.3f %10.0f %6.3gx %7s %6s "
                   "%6s %s\n", scenes[s].key, sbs_engine_name(e), r->threads,
                   r->ms_med, range, r->cpu_ms_med, r->polys_s,
                   r->polys_s / THESIS_POLYS_PER_S, vs, best, work, pic);
            fprintf(csv, "%s,%s,%d,%ld,%.4f,%.4f,%.4f,%.0f,%.1f,%.3f,%.3f,"
                         "%.3f,%.2f,%.4f,\"%s\"\n", scenes[s].key,
                    sbs_engine_name(e), r->threads, scenes[s].polys,
                    r->ms_med, r->ms_min, r->ms_max, r->polys_s,
                    r->polys_s / THESIS_POLYS_PER_S, ratio, b, w,
                    e == SBS_MESA ? r->psnr : 0.0, r->cpu_ms_med,
                    bench_cpu_model());
        }
}

static void target_row(const char *what, double goal, double got,
                       const char *unit, const char *why_not)
{
    char g[32], m[32];
    snprintf(g, sizeof g, "%.3g%s", goal, unit);
    if (why_not) {
        printf("%-58s %9s %11s  not measured (%s)\n", what, g, "-", why_not);
        return;
    }
    snprintf(m, sizeof m, "%.3g%s", got, unit);
    printf("%-58s %9s %11s  %s (%.0f%%)\n", what, g, m,
           got >= goal ? "MET" : "NOT MET", 100 * got / goal);
}

static void print_targets(int n)
{
    static const char *what[] = { "ship scene", "100k small triangles",
                                  "fill-bound quads" };
    /* without threads in the library its one thread stands in */
    int e = engine_on[SBS_IRIS_N] ? SBS_IRIS_N : SBS_IRIS_1;
    const char *no_mesa = engine_on[SBS_MESA] ? NULL
                          : "no OSMesa: make bench-mesa";
    const char *no_n = engine_on[SBS_IRIS_N] ? NULL
                       : "the library draws on one thread";
    const struct sbs_result *q1 = &results[3][SBS_IRIS_1];
    char label[96];
    printf("\n# targets, medians (this machine)\n%-58s %9s %11s  %s\n",
           "target", "goal", "measured", "");
    for (int s = 0; s < 3; s++) {
        snprintf(label, sizeof label, "%s: libirisgl %dT vs llvmpipe %dT",
                 what[s], results[s][e].threads, results[s][SBS_MESA].threads);
        target_row(label, s == 0 ? 5 : 2, sbs_ratio_to_mesa(s, e), "x",
                   no_mesa);
    }
    target_row("lit Gouraud z 100-px quads, 1 thread (wall)", 2e6,
               q1->polys_s, "/s", NULL);
    target_row("lit Gouraud z 100-px quads, 1 thread (CPU time)", 2e6,
               scenes[3].polys / (q1->cpu_ms_med * 1e-3), "/s", NULL);
    snprintf(label, sizeof label, "lit Gouraud z 100-px quads, %d threads", n);
    target_row(label, 3.6e6, results[3][SBS_IRIS_N].polys_s, "/s", no_n);
    snprintf(label, sizeof label, "ship scene, 1 to %d threads", n);
    target_row(label, 1.8,
               engine_on[SBS_IRIS_N] ? results[0][SBS_IRIS_1].ms_med /
                                       results[0][SBS_IRIS_N].ms_med : 0,
               "x", no_n);
}

static void set_engines(const struct options *o)
{
    engine_on[SBS_IRIS_1] = 1;
    engine_on[SBS_IRIS_N] = o->threads > 1 && bench_can_thread();
    engine_on[SBS_MESA] = sbs_mesa_available() &&
        sbs_mesa_init(o->threads) == 0;
    for (int s = 0; s < SBS_N_SCENES; s++) {
        results[s][SBS_IRIS_1].threads = 1;
        results[s][SBS_IRIS_N].threads = o->threads;
        results[s][SBS_MESA].threads = sbs_mesa_threads();
    }
}

int main(int argc, char **argv)
{
    struct options o;
    FILE *csv, *runs;
    char path[4096];
    double w0, c0;

    parse_args(argc, argv, &o);
    /* before the runs: a missing directory must not waste them */
    if (o.images && mkdir(o.images, 0777) != 0 && errno != EEXIST)
        bench_fail("cannot create %s: %s", o.images, strerror(errno));
    build_scenes(&o);
    set_engines(&o);
    for (int s = 0; s < SBS_N_SCENES; s++) {
        sbs_iris_setup(&scenes[s]);
        if (engine_on[SBS_MESA])
            sbs_mesa_setup(&scenes[s]);
    }
    printf("# sidebyside: the same scenes through libirisgl and llvmpipe, "
           "interleaved; wall ms per frame, median of %d runs [min - max] "
           "after a warm-up; %s\n", o.runs, o.quick ? "quick" : "full");
    bench_print_machine(stdout);
    printf("# libirisgl threads: 1 and %d (%s); llvmpipe: %s, "
           "LP_NUM_THREADS=%d\n", o.threads,
           bench_can_thread() ? "irisgl_set_threads"
                                 : "this library draws on one thread only",
           engine_on[SBS_MESA] ? sbs_mesa_renderer() : "not built in "
           "(make bench-mesa)", sbs_mesa_threads());
    csv = bench_open_result(o.outdir, o.quick ? "sidebyside-quick.csv"
                                              : "sidebyside.csv");
    runs = bench_open_result(o.outdir, o.quick ? "sidebyside-quick-runs.csv"
                                               : "sidebyside-runs.csv");
    fputs("scene,engine,threads,run,frames,wall_seconds_per_frame\n", runs);
    calibrate(&o);
    w0 = bench_now();
    c0 = (double)clock() / CLOCKS_PER_SEC;
    timed_runs(&o, runs);
    w0 = bench_now() - w0;
    c0 = (double)clock() / CLOCKS_PER_SEC - c0;
    summarise(&o);
    compare_pictures(&o);
    print_table(csv);
    print_targets(o.threads);
    printf("# timed runs: %.1f s wall, %.1f s CPU of this process (all its "
           "threads); libirisgl's one-thread runs got %.0f%% of a core "
           "(thread CPU / wall): the rest went to other programs\n", w0, c0,
           wall1_total > 0 ? 100 * cpu1_total / wall1_total : 0.0);
    fclose(csv);
    fclose(runs);
    snprintf(path, sizeof path, "%s/%s", o.outdir,
             o.quick ? "sidebyside-quick.png" : "sidebyside.png");
    if (sbs_chart_sidebyside(scenes, results, path) != 0)
        bench_fail("cannot write %s", path);
    printf("# chart: %s\n", path);
    for (int s = 0; s < SBS_N_SCENES; s++)
        sbs_scene_free(&scenes[s]);
    sbs_mesa_done();
    return 0;
}
