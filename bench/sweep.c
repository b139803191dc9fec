/* SPDX-License-Identifier: MIT */
/*
 * sweep.c - the scaling sweep: how libirisgl's frame time grows with the
 * polygon count (1,000 to 1,000,000 lit Gouraud z-buffered 20-pixel
 * triangles at 1280x1024), the image size (the bridge scene from 320x256
 * to 3840x2160) and the thread count (the bridge scene at 1280x1024 on 1
 * to N threads, through irisgl_set_threads when the library has it).
 * With OSMesa the polygon and image axes are drawn by llvmpipe as well
 * (LP_NUM_THREADS fixed for the process, so not the thread axis), the
 * same geometry (sbs.h).  Each axis's points are timed interleaved (run
 * i of every point and engine before run i + 1 of any), wall time per
 * frame, median [min - max].
 */
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "sbs.h"
#include "sbs_chart.h"
#include "scene.h"

#define MAX_RUNS 64
#define MAX_POINTS 32

struct options {
    int runs, max_threads, quick, mesa;
    double min_run_s;
    const char *outdir, *scene;
};

struct point {
    struct sbs_point p[2];      /* libirisgl, llvmpipe */
    struct sbs_scene *sc;       /* shared by the thread points */
    int threads, frames, mesa;
    double secs[2][MAX_RUNS];
};

static const long poly_counts[] = { 1000, 3000, 10000, 30000, 100000,
                                    300000, 1000000 };
static const int sizes[][2] = { { 320, 256 }, { 640, 512 }, { 1280, 1024 },
                                { 1920, 1080 }, { 2560, 1440 },
                                { 3840, 2160 } };

static const char usage[] =
    "usage: sweep [--quick] [--runs N] [--max-threads N] [--no-mesa]\n"
    "             [-o DIR] [--scene FILE]\n"
    "How libirisgl's frame time grows with polygons (1k to 1M 20-pixel lit\n"
    "triangles), image size (the bridge scene, 320x256 to 3840x2160) and\n"
    "threads (1 to N, default the cores); llvmpipe beside it when built\n"
    "with OSMesa (not with --no-mesa).  Table on stdout, sweep.csv and the\n"
    "chart sweep.png in DIR (default bench/results).  See bench/README.md.\n";

static void parse_args(int argc, char **argv, struct options *o)
{
    o->runs = 5;
    o->quick = 0;
    o->mesa = 1;
    o->min_run_s = 0.2;
    o->max_threads = bench_cpu_count();
    o->outdir = "bench/results";
    o->scene = "scenes/bridge.scene";
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--quick") == 0) {
            o->quick = 1;
            o->runs = 5;
            o->min_run_s = 0.02;
        } else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            o->runs = atoi(argv[++i]);
        else if (strcmp(argv[i], "--no-mesa") == 0)
            o->mesa = 0;
        else if (strcmp(argv[i], "--max-threads") == 0 && i + 1 < argc)
            o->max_threads = atoi(argv[++i]);
        else if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            o->outdir = argv[++i];
        else if (strcmp(argv[i], "--scene") == 0 && i + 1 < argc)
            o->scene = argv[++i];
        else
            bench_help_or_bad_option("sweep", argv[i], usage);
    }
    if (o->runs < 5 || o->runs > MAX_RUNS)
        bench_fail("--runs must be 5..64 (a median of at least 5)");
    if (o->max_threads < 1)
        o->max_threads = 1;
    if (o->max_threads > MAX_POINTS)
        o->max_threads = MAX_POINTS;
}

static struct sbs_scene *new_scene(void)
{
    struct sbs_scene *sc = calloc(1, sizeof *sc);
    if (!sc)
        bench_fail("out of memory");
    return sc;
}

static struct sbs_scene *tris_scene(long n)
{
    struct sbs_scene *sc = new_scene();
    sc->kind = SBS_MESH;
    sc->width = 1280;
    sc->height = 1024;
    sbs_mesh_small_tris(&sc->mesh, sc->width, sc->height, n, 20.0);
    sbs_iris_setup(sc);
    return sc;
}

static struct sbs_scene *ship_scene(const struct options *o, int w, int h)
{
    struct sbs_scene *sc = new_scene();
    sbs_load_ships(sc, o->scene);
    sc->ships->width = sc->width = w;
    sc->ships->height = sc->height = h;
    sbs_iris_setup(sc);
    return sc;
}

/* One run of point q on engine m (1: llvmpipe): seconds per frame. */
static double frame_secs(struct point *q, int m, int frames)
{
    double t0;
    if (m) {
        sbs_mesa_bind(q->sc);
        t0 = bench_now();
        sbs_mesa_frames(q->sc, 0, frames);
    } else {
        bench_set_threads(q->threads);
        q->p[0].threads = bench_threads();
        t0 = bench_now();
        sbs_iris_frames(q->sc, 0, frames);
    }
    return (bench_now() - t0) / frames;
}

static void summarise(struct sbs_point *p, double *secs, int runs)
{
    p->ms_med = 1e3 * bench_median(secs, runs);
    p->ms_min = 1e3 * secs[0];
    p->ms_max = 1e3 * secs[runs - 1];
}

/* Times the points of one axis, interleaved, after a warm-up frame and a
 * calibration of each point's frames per run (on libirisgl; the same
 * frames for llvmpipe). */
static void time_axis(const struct options *o, struct point *pts, int n,
                      FILE *runs)
{
    for (int k = 0; k < n; k++) {
        double t;
        frame_secs(&pts[k], 0, 1);
        t = frame_secs(&pts[k], 0, 1);
        pts[k].frames = t >= o->min_run_s ? 1 : (int)(o->min_run_s / t) + 1;
        if (pts[k].mesa)
            frame_secs(&pts[k], 1, 1);
    }
    for (int i = 0; i < o->runs; i++)
        for (int k = 0; k < n; k++)
            for (int m = 0; m <= pts[k].mesa; m++) {
                const struct sbs_point *p = &pts[k].p[m];
                pts[k].secs[m][i] = frame_secs(&pts[k], m, pts[k].frames);
                fprintf(runs, "%d,%s,%.0f,%d,%d,%d,%d,%.6f\n", p->axis,
                        m ? "llvmpipe" : "libirisgl", p->x, p->width,
                        p->height, p->threads, i, pts[k].secs[m][i]);
            }
    for (int k = 0; k < n; k++)
        for (int m = 0; m <= pts[k].mesa; m++)
            summarise(&pts[k].p[m], pts[k].secs[m], o->runs);
}

static void report(FILE *csv, const struct point *pts, int n)
{
    static const char *axis[SWEEP_N_AXES] = { "polygons", "image size",
                                              "threads" };
    for (int k = 0; k < n; k++)
        for (int m = 0; m <= pts[k].mesa; m++) {
            const struct sbs_point *p = &pts[k].p[m];
            char range[48], grow[24] = "";
            snprintf(range, sizeof range, "[%.3f - %.3f]", p->ms_min,
                     p->ms_max);
            if (k > 0)
                snprintf(grow, sizeof grow, "%.2fx for %.2fx",
                         p->ms_med / pts[k - 1].p[m].ms_med,
                         p->x / pts[k - 1].p[m].x);
            printf("%-10s %-9s %9.0f %5dx%-5d %3d %10.3f %24s  %s\n",
                   axis[p->axis], m ? "llvmpipe" : "libirisgl", p->x,
                   p->width, p->height, p->threads, p->ms_med, range, grow);
            fprintf(csv, "%s,%s,%.0f,%d,%d,%d,%.4f,%.4f,%.4f,\"%s\"\n",
                    axis[p->axis], m ? "llvmpipe" : "libirisgl", p->x,
                    p->width, p->height, p->threads, p->ms_med, p->ms_min,
                    p->ms_max, bench_cpu_model());
        }
    fflush(stdout);
}

static void release(struct point *pts, int n)
{
    for (int k = 0; k < n; k++)
        if (pts[k].sc && (k == n - 1 || pts[k + 1].sc != pts[k].sc)) {
            sbs_scene_free(pts[k].sc);
            free(pts[k].sc);
        }
}

/* One axis: its points made, timed, reported and released; their
 * results kept in out for the chart. */
static int sweep_axis(const struct options *o, int axis, FILE *csv,
                      FILE *runs, struct sbs_point *out)
{
    static struct point pts[MAX_POINTS];
    int n = 0, count = 0, threads = o->max_threads;
    struct sbs_scene *shared = NULL;
    memset(pts, 0, sizeof pts);
    if (axis == SWEEP_POLYGONS)
        for (; n < (int)(sizeof poly_counts / sizeof *poly_counts); n++) {
            pts[n].sc = tris_scene(poly_counts[n]);
            pts[n].p[0].x = (double)poly_counts[n];
        }
    else if (axis == SWEEP_PIXELS)
        for (; n < (int)(sizeof sizes / sizeof *sizes); n++) {
            pts[n].sc = ship_scene(o, sizes[n][0], sizes[n][1]);
            pts[n].p[0].x = (double)sizes[n][0] * sizes[n][1];
        }
    else {
        shared = ship_scene(o, 1280, 1024);
        for (; n < o->max_threads; n++) {
            pts[n].sc = shared;
            pts[n].p[0].x = n + 1;
        }
    }
    for (int k = 0; k < n; k++) {
        pts[k].p[0].axis = axis;
        pts[k].p[0].width = pts[k].sc->width;
        pts[k].p[0].height = pts[k].sc->height;
        pts[k].threads = axis == SWEEP_THREADS ? k + 1 : threads;
        pts[k].mesa = o->mesa && axis != SWEEP_THREADS;
        pts[k].p[1] = pts[k].p[0];
        pts[k].p[1].mesa = 1;
        pts[k].p[1].threads = sbs_mesa_threads();
        if (pts[k].mesa)
            sbs_mesa_setup(pts[k].sc);
    }
    time_axis(o, pts, n, runs);
    report(csv, pts, n);
    for (int k = 0, m; k < n; k++)
        for (m = 0; m <= pts[k].mesa; m++)
            out[count++] = pts[k].p[m];
    release(pts, n);
    return count;
}

int main(int argc, char **argv)
{
    struct options o;
    static struct sbs_point all[2 * SWEEP_N_AXES * MAX_POINTS];
    int n = 0;
    FILE *csv, *runs;
    char path[4096];

    parse_args(argc, argv, &o);
    irisgl_set_output(NULL);
    o.mesa = o.mesa && sbs_mesa_available() &&
             sbs_mesa_init(o.max_threads) == 0;
    printf("# sweep: libirisgl frame time against polygons, image size and "
           "threads; wall ms per frame, median of %d runs [min - max], "
           "points of an axis interleaved; %s\n", o.runs,
           o.quick ? "quick" : "full");
    bench_print_machine(stdout);
    printf("# threads: 1 to %d%s\n", o.max_threads, bench_can_thread()
           ? " (irisgl_set_threads)"
           : ": this library draws on one thread, so every thread count "
             "runs on one");
    printf("# llvmpipe: %s%s\n", o.mesa ? sbs_mesa_renderer() : "not drawn",
           o.mesa ? ", the polygon and image axes" : (sbs_mesa_available()
           ? " (--no-mesa)" : " (built without OSMesa: make bench-mesa)"));
    printf("%-10s %-9s %9s %11s %3s %10s %24s  %s\n", "axis", "engine",
           "value", "image", "thr", "ms/frame", "[min - max]",
           "growth from the point before");
    csv = bench_open_result(o.outdir, o.quick ? "sweep-quick.csv"
                                              : "sweep.csv");
    runs = bench_open_result(o.outdir, o.quick ? "sweep-quick-runs.csv"
                                               : "sweep-runs.csv");
    fputs("axis,engine,value,width,height,threads,ms_median,ms_min,ms_max,"
          "cpu\n", csv);
    fputs("axis,engine,value,width,height,threads,run,"
          "wall_seconds_per_frame\n", runs);
    for (int a = 0; a < SWEEP_N_AXES; a++)
        n += sweep_axis(&o, a, csv, runs, all + n);
    fclose(csv);
    fclose(runs);
    snprintf(path, sizeof path, "%s/%s", o.outdir,
             o.quick ? "sweep-quick.png" : "sweep.png");
    if (sbs_chart_sweep(all, n, "HOW FRAME TIME GROWS: LIBIRISGL AND "
                        "LLVMPIPE", path))
        bench_fail("cannot write %s", path);
    printf("# chart: %s\n", path);
    sbs_mesa_done();
    return 0;
}
