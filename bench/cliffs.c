/* SPDX-License-Identifier: MIT */
/*
 * cliffs.c - the scaling bench: the work that once grew quadratically
 * where the docs promise no limits, at doubling sizes, with the growth
 * factor per doubling (2 is linear, 4 quadratic).
 *
 *   star   one polygon of N vertices alternating between two radii (every
 *          row crosses thousands of edges: the active edge list)
 *   fan    ADDNORM's vertex smoothing of N triangles sharing one apex
 *          (every polygon's first vertex sits at one position)
 *
 * Times are thread CPU seconds (bench.h), best of three runs.  The star's
 * coverage is checked against its area, so a wrong fill fails the bench.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

#define PI 3.14159265358979323846
#define SIZE 512

static void open_window(void)
{
    irisgl_set_output(NULL);
    prefsize(SIZE, SIZE);
    if (winopen("cliffs") < 0)
        bench_fail("winopen");
    RGBmode();
    singlebuffer();
    gconfig();
    ortho2(-0.5f, SIZE - 0.5f, -0.5f, SIZE - 0.5f);
}

static double star(int n)
{
    const double R = 250, r = 100, c = SIZE / 2;
    double t0 = bench_cpu_now(), dt, area = n * 0.5 * R * r * sin(2 * PI / n);
    long covered;

    cpack(0);
    clear();
    cpack(0xffffffu);
    bgnpolygon();
    for (int i = 0; i < n; i++) {
        double a = 2 * PI * i / n, rad = i % 2 ? r : R;
        float v[2] = {(float)(c + rad * cos(a)), (float)(c + rad * sin(a))};
        v2f(v);
    }
    endpolygon();
    dt = bench_cpu_now() - t0;
    covered = bench_covered_pixels(0);
    if (fabs((double)covered - area) > 0.02 * area)
        bench_fail("star of %d vertices covers %ld pixels, area %.0f", n,
                   covered, area);
    return dt;
}

static double fan(int n)
{
    size_t cap = (size_t)n * 96 + 128, o = 0;
    char *t = malloc(cap), err[256];
    irisgl_model *m = NULL;
    double t0, dt;
    FILE *fp;

    if (!t)
        bench_fail("out of memory");
    o += (size_t)snprintf(t, cap, "Inside-pt\n0 0 -1\nMaterial\nx\nArea\n");
    for (int i = 0; i < n; i++) {
        double a0 = 2 * PI * i / n, a1 = 2 * PI * (i + 1) / n;
        o += (size_t)snprintf(t + o, cap - o,
                              "vnorm\n3\n0 0 0\n%.6f %.6f 0\n%.6f %.6f 0\n",
                              10 * cos(a0), 10 * sin(a0), 10 * cos(a1),
                              10 * sin(a1));
    }
    fp = fmemopen(t, o, "r");
    if (!fp || irisgl_shipcoord_read(fp, "fan", &m, err, sizeof err) < 0)
        bench_fail("fan: %s", err);
    fclose(fp);
    t0 = bench_cpu_now();
    if (irisgl_model_compute_normals(m, 1e-5, IRISGL_NO_CREASE, err,
                                     sizeof err) < 0)
        bench_fail("fan: %s", err);
    dt = bench_cpu_now() - t0;
    irisgl_model_free(m);
    free(t);
    return dt;
}

static void row(const char *what, double (*fn)(int), const int *sizes,
                int nsizes)
{
    double prev = 0;

    for (int i = 0; i < nsizes; i++) {
        double best = 1e30;
        for (int run = 0; run < 3; run++) {
            double t = fn(sizes[i]);
            if (t < best)
                best = t;
        }
        if (prev > 0)
            printf("%-6s %8d %9.3f s   x%.2f\n", what, sizes[i], best,
                   best / prev);
        else
            printf("%-6s %8d %9.3f s\n", what, sizes[i], best);
        prev = best;
    }
}

int main(int argc, char **argv)
{
    static const int stars[] = {25000, 50000, 100000, 200000};
    static const int fans[] = {10000, 20000, 40000, 80000};
    int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;

    bench_set_threads(1);       /* timed in this thread's CPU time */
    bench_print_machine(stdout);
    open_window();
    printf("%-6s %8s %11s   growth from N/2 (2 linear, 4 quadratic)\n",
           "case", "N", "cpu time");
    row("star", star, stars, quick ? 3 : 4);
    row("fan", fan, fans, quick ? 3 : 4);
    return 0;
}
