/* SPDX-License-Identifier: MIT */
/*
 * test_scaling.c - no quadratic cliffs where the docs promise no limits:
 * one polygon of 400,000 vertices fills (a star: every row crosses
 * thousands of edges) and addnorm's smoothing of 80,000 polygons sharing
 * one vertex (a fan) finishes, each well inside a budget that a
 * quadratic algorithm misses by far (about 48 s and 65 s here before the
 * fix, against well under a second each now; the budgets leave room for
 * a sanitizer build on a busy machine).  bench/cliffs.c measures the
 * times themselves.  The results are checked too: the star covers its
 * area, the fan's shared apex gets the fan's normal.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#define PI 3.14159265358979323846
#define BUDGET_S 15.0

/* The budget: ThreadSanitizer (SANFLAGS, from test/run.sh) slows this
 * work about tenfold, still far from a quadratic algorithm's minutes. */
static double budget(void)
{
    const char *san = getenv("SANFLAGS");
    return san && strstr(san, "sanitize=thread") ? 4 * BUDGET_S : BUDGET_S;
}

/* CPU seconds: the budget is about work, not about a busy machine. */
static double seconds(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void star_fill_has_no_cliff(void)
{
    const int n = getenv("STAR_N") ? atoi(getenv("STAR_N")) : 400000, size = 512;
    const double R = 250, r = 100, cx = 256, cy = 256;
    double area = 0, t0, dt;
    long drawn;

    fx_window(size, size, 0);
    cpack(0);
    clear();
    cpack(0xffffffu);
    t0 = seconds();
    bgnpolygon();
    for (int i = 0; i < n; i++) {
        double a = 2 * PI * i / n, rad = i % 2 ? r : R;
        float v[2] = {(float)(cx + rad * cos(a)), (float)(cy + rad * sin(a))};
        v2f(v);
    }
    endpolygon();
    dt = seconds() - t0;
    /* n triangles centre - outer - inner, each of area R r sin(2 pi/n)/2 */
    area = n * 0.5 * R * r * sin(2 * PI / n);
    drawn = fx_drawn();
    CHECK(dt < budget(), "a %d-vertex star took %.2f s", n, dt);
    CHECK(fabs(drawn - area) < 0.02 * area,
          "the star covers %ld pixels, its area is %.0f", drawn, area);
    test_note("%d-vertex star filled in %.3f s", n, dt);
}

/* A fan of n triangles in the z = 0 plane around the origin, its inside
 * point below, in the ship coordinate format. */
static char *fan_text(int n, size_t *len)
{
    size_t cap = (size_t)n * 96 + 128, o = 0;
    char *t = malloc(cap);

    if (!t)
        return NULL;
    o += (size_t)snprintf(t, cap, "Inside-pt\n0 0 -1\nMaterial\nhaze_grey\n"
                                  "Area\n");
    for (int i = 0; i < n; i++) {
        double a0 = 2 * PI * i / n, a1 = 2 * PI * (i + 1) / n;
        o += (size_t)snprintf(t + o, cap - o,
                              "vnorm\n3\n0 0 0\n%.6f %.6f 0\n%.6f %.6f 0\n",
                              10 * cos(a0), 10 * sin(a0), 10 * cos(a1),
                              10 * sin(a1));
    }
    *len = o;
    return t;
}

static void fan_smoothing_has_no_cliff(void)
{
    const int n = 80000;
    size_t len = 0;
    char *text = fan_text(n, &len), err[256];
    irisgl_model *m = NULL;
    FILE *fp;
    double t0, dt;

    if (!text) {
        CHECK(0, "out of memory");
        return;
    }
    fp = fmemopen(text, len, "r");
    CHECK(fp && irisgl_shipcoord_read(fp, "fan", &m, err, sizeof err) == 0,
          "read: %s", err);
    if (fp)
        fclose(fp);
    if (!m) {
        free(text);
        return;
    }
    t0 = seconds();
    CHECK(irisgl_model_compute_normals(m, 1e-5, IRISGL_NO_CREASE, err,
                                       sizeof err) == 0, "%s", err);
    dt = seconds() - t0;
    CHECK(dt < budget(), "smoothing a %d-polygon fan took %.2f s", n, dt);
    test_note("%d-polygon fan smoothed in %.3f s", n, dt);
    /* The apex (every polygon's first vertex) faces away from the inside
     * point: +z, the fan being flat. */
    for (size_t i = 0; i < m->npolygons; i += m->npolygons / 7) {
        const float *nv = m->vertices[m->polygons[i].first].normal;
        CHECK(fabs(nv[0]) < 1e-6 && fabs(nv[1]) < 1e-6 &&
              fabs(nv[2] - 1) < 1e-6, "apex normal of polygon %zu is "
              "(%g %g %g)", i, nv[0], nv[1], nv[2]);
    }
    irisgl_model_free(m);
    free(text);
}

int main(void)
{
    TEST_RUN(star_fill_has_no_cliff);
    TEST_RUN(fan_smoothing_has_no_cliff);
    return test_finish();
}
