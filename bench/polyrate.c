/* SPDX-License-Identifier: MIT */
/*
 * polyrate.c - the polygon-rate bench: polygons/s and pixels/s for every
 * shade model x lighting x hidden-surface mode x polygon size x vertex
 * count x drawing call, against the IRIS-4D/70G's 5,500 polygons/s.
 *
 * Each polygon set tiles the 1280x1024 window with a grid of cells, one
 * polygon per cell at a random rotation and sub-pixel offset, so the
 * polygons never land on the same pixels and their coverage averages to
 * their nominal area.  Every other cell (a checkerboard) holds a polygon
 * wound clockwise: back-facing, culled when backface() is on, drawn
 * otherwise.  A timed run clears the frame (untimed), then draws whole
 * passes over the set through the public API; its final frame is
 * checksummed and its covered pixels compared with what the front-facing
 * (or all) polygons must cover, so a wrong or empty frame fails.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "polyrate.h"

#define PI 3.14159265358979323846
#define WIN_W 1280
#define WIN_H 1024
#define BACKGROUND 0u
/* covered pixels may differ from the nominal area by sampling only */
#define COVERAGE_TOLERANCE 0.02

#define MAX_RUNS 64
#define MAX_MODES (N_SIZES * 2 * N_API * 2 * 2 * N_HSR)

const int pr_sizes[N_SIZES] = { 10, 100, 1000, 10000 };

struct options {
    int runs;               /* timed runs per mode (median of these) */
    double min_run_s;       /* each run draws whole passes for this long */
    const char *outdir;
    const char *only;       /* measure only the mode with this key */
    int quick;
};

/* ---- the polygon sets ------------------------------------------------- */

struct poly {
    float v[4][3];
    float n[4][3];          /* unit normals, tilted up to ~30 degrees */
    float c[4][3];          /* vertex colours, never black */
};

struct polyset {
    struct poly *p;
    int n;
    int nback;              /* clockwise polygons (odd checkerboard cells) */
    double area;            /* nominal pixels per polygon */
};

static uint32_t rng_state = 0x2a387698u;

static double rnd(void)
{
    return bench_random(&rng_state);
}

static void make_poly(struct poly *p, int verts, double r, double cx,
                      double cy, int clockwise)
{
    double theta = rnd() * 2.0 * PI;
    double z = rnd() - 0.5, dz = (rnd() - 0.5) * 0.2;
    for (int k = 0; k < verts; k++) {
        int slot = clockwise ? verts - 1 - k : k;
        double a = theta + 2.0 * PI * k / verts;
        p->v[slot][0] = (float)(cx + r * cos(a));
        p->v[slot][1] = (float)(cy + r * sin(a));
        p->v[slot][2] = (float)(z + dz * cos(a));
        bench_tilted_normal(&rng_state, p->n[slot]);
        for (int j = 0; j < 3; j++)
            p->c[slot][j] = (float)(0.2 + 0.8 * rnd());
    }
}

static void build_set(struct polyset *s, int verts, double area)
{
    double r = bench_circumradius(verts, area);
    int cell = (int)ceil(2.0 * r + 2.0);
    int cols = WIN_W / cell, rows = WIN_H / cell;
    double x0 = (WIN_W - cols * cell) * 0.5, y0 = (WIN_H - rows * cell) * 0.5;
    s->n = cols * rows;
    s->nback = 0;
    s->area = area;
    s->p = calloc((size_t)s->n, sizeof *s->p);
    if (!s->p)
        bench_fail("out of memory for %d polygons", s->n);
    for (int j = 0, i = 0; j < rows; j++) {
        for (int k = 0; k < cols; k++, i++) {
            int back = (j + k) % 2;
            double cx = x0 + (k + 0.5) * cell + rnd() - 0.5;
            double cy = y0 + (j + 0.5) * cell + rnd() - 0.5;
            make_poly(&s->p[i], verts, r, cx - 0.5, cy - 0.5, back);
            s->nback += back;
        }
    }
}

/* ---- drawing ---------------------------------------------------------- */

/* The timed loops: one per drawing call and attribute, so that the loop
 * itself is the plainest use of the API. */
static void pass_bgn_lit(const struct polyset *s, int nv)
{
    for (int i = 0; i < s->n; i++) {
        const struct poly *p = &s->p[i];
        bgnpolygon();
        for (int k = 0; k < nv; k++) {
            n3f(p->n[k]);
            v3f(p->v[k]);
        }
        endpolygon();
    }
}

static void pass_bgn_colour(const struct polyset *s, int nv)
{
    for (int i = 0; i < s->n; i++) {
        const struct poly *p = &s->p[i];
        bgnpolygon();
        for (int k = 0; k < nv; k++) {
            c3f(p->c[k]);
            v3f(p->v[k]);
        }
        endpolygon();
    }
}

static void pass_pmv_lit(const struct polyset *s, int nv)
{
    for (int i = 0; i < s->n; i++) {
        const struct poly *p = &s->p[i];
        n3f(p->n[0]);
        pmv(p->v[0][0], p->v[0][1], p->v[0][2]);
        for (int k = 1; k < nv; k++) {
            n3f(p->n[k]);
            pdr(p->v[k][0], p->v[k][1], p->v[k][2]);
        }
        pclos();
    }
}

static void pass_pmv_colour(const struct polyset *s, int nv)
{
    for (int i = 0; i < s->n; i++) {
        const struct poly *p = &s->p[i];
        c3f(p->c[0]);
        pmv(p->v[0][0], p->v[0][1], p->v[0][2]);
        for (int k = 1; k < nv; k++) {
            c3f(p->c[k]);
            pdr(p->v[k][0], p->v[k][1], p->v[k][2]);
        }
        pclos();
    }
}

/* Not inlined, so a profiler can collect this and only this
 * (valgrind --tool=callgrind --toggle-collect=draw_passes). */
__attribute__((noinline))
static void draw_passes(const struct pr_config *cfg, const struct polyset *s,
                        long passes)
{
    for (long i = 0; i < passes; i++) {
        if (cfg->api == API_PMV)
            (cfg->lit ? pass_pmv_lit : pass_pmv_colour)(s, cfg->verts);
        else
            (cfg->lit ? pass_bgn_lit : pass_bgn_colour)(s, cfg->verts);
    }
}

/* ---- state ------------------------------------------------------------ */

static void define_lighting(void)
{
    static const float material[] = {
        AMBIENT, 0.3f, 0.3f, 0.3f, DIFFUSE, 0.7f, 0.5f, 0.3f,
        SPECULAR, 0.8f, 0.8f, 0.8f, SHININESS, 30.0f, LMNULL };
    static const float light[] = {
        LCOLOR, 1.0f, 1.0f, 1.0f, POSITION, 0.3f, 0.4f, 1.0f, 0.0f, LMNULL };
    static const float model[] = { AMBIENT, 0.2f, 0.2f, 0.2f, LMNULL };
    lmdef(DEFMATERIAL, 1, 0, material);
    lmdef(DEFLIGHT, 1, 0, light);
    lmdef(DEFLMODEL, 1, 0, model);
}

static void open_window(void)
{
    static const Matrix identity = {
        { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };
    irisgl_set_output(NULL);
    prefsize(WIN_W, WIN_H);
    if (winopen("polyrate") < 0)
        bench_fail("winopen");
    RGBmode();
    singlebuffer();
    gconfig();
    mmode(MVIEWING);
    /* integer coordinates on pixel centres, depth -1..1 inside */
    ortho(-0.5f, WIN_W - 0.5f, -0.5f, WIN_H - 0.5f, -1.0f, 1.0f);
    loadmatrix(identity);
    define_lighting();
    lmbind(LMODEL, 1);
    lmbind(LIGHT0, 1);
}

static void set_mode(const struct pr_config *cfg)
{
    shademodel(cfg->shade);
    lmbind(MATERIAL, cfg->lit ? 1 : 0);
    backface(cfg->hsr == HSR_BACKFACE || cfg->hsr == HSR_BOTH);
    zbuffer(cfg->hsr == HSR_ZBUFFER || cfg->hsr == HSR_BOTH);
}

static void clear_frame(const struct pr_config *cfg)
{
    if (cfg->hsr == HSR_ZBUFFER || cfg->hsr == HSR_BOTH)
        czclear(BACKGROUND, getgdesc(GD_ZMAX));
    else {
        cpack(BACKGROUND);
        clear();
    }
}

/* ---- measurement ------------------------------------------------------ */

/* Returns the run's CPU time; *wall (if not NULL) gets its wall time. */
static double timed_run(const struct pr_config *cfg, const struct polyset *s,
                        long passes, double *wall)
{
    double w0, c0, c1;
    clear_frame(cfg);
    w0 = bench_now();
    c0 = bench_cpu_now();
    draw_passes(cfg, s, passes);
    finish();
    c1 = bench_cpu_now();
    if (wall)
        *wall = bench_now() - w0;
    return c1 - c0;
}

static void check_frame(struct pr_result *r, const char *key, int run,
                        uint64_t sum, long covered)
{
    double err = fabs((double)covered - (double)r->expected) /
                 (double)r->expected;
    if (covered == 0 || err > COVERAGE_TOLERANCE)
        bench_fail("%s run %d: %ld pixels covered, %ld expected "
                   "(wrong or empty frame)", key, run, covered, r->expected);
    if (run > 0 && sum != r->checksum)
        bench_fail("%s run %d: checksum %016llx differs from run 0's "
                   "%016llx", key, run, (unsigned long long)sum,
                   (unsigned long long)r->checksum);
    r->checksum = sum;
    r->covered = covered;
}

static void config_key(const struct pr_config *c, char *buf, size_t len)
{
    snprintf(buf, len, "%s,%s,%s,%s,%s,%d", pr_api_name(c->api),
             c->shade == FLAT ? "flat" : "gouraud", c->lit ? "lit" : "unlit",
             pr_hsr_name(c->hsr), c->verts == 3 ? "tri" : "quad",
             pr_sizes[c->size]);
}

/* Passes per run so a run lasts at least min_run_s, from a one-pass
 * calibration. */
static long choose_passes(const struct pr_config *cfg,
                          const struct polyset *s, double min_run_s)
{
    double t = timed_run(cfg, s, 1, NULL);
    long passes = t > 0 ? (long)ceil(min_run_s / t) : 1;
    return passes < 1 ? 1 : passes;
}

/* One mode of the sweep, with its timings as they are taken. */
struct mode {
    struct pr_config cfg;
    const struct polyset *set;
    long passes, drawn_cells;
    double secs[MAX_RUNS];      /* CPU seconds */
};

static void prepare(struct mode *m, const struct options *o,
                    struct pr_result *r)
{
    const struct pr_config *cfg = &m->cfg;
    int culling = cfg->hsr == HSR_BACKFACE || cfg->hsr == HSR_BOTH;
    memset(r, 0, sizeof *r);
    r->cfg = *cfg;
    r->runs = o->runs;
    set_mode(cfg);
    m->passes = choose_passes(cfg, m->set, o->min_run_s);
    m->drawn_cells = culling ? m->set->n - m->set->nback : m->set->n;
    r->submitted = m->passes * m->set->n;
    r->culled = culling ? m->passes * m->set->nback : 0;
    r->drawn = r->submitted - r->culled;
    r->expected = (long)llround(m->drawn_cells * m->set->area);
}

static double total_cpu, total_wall;

/* Timed run number i of a mode, after a one-pass warm-up that brings its
 * polygons and state back into the caches. */
static void run_once(struct mode *m, struct pr_result *r, int i,
                     FILE *runs_csv)
{
    char key[128];
    double wall;
    config_key(&m->cfg, key, sizeof key);
    set_mode(&m->cfg);
    timed_run(&m->cfg, m->set, 1, NULL);
    m->secs[i] = timed_run(&m->cfg, m->set, m->passes, &wall);
    total_cpu += m->secs[i];
    total_wall += wall;
    check_frame(r, key, i, bench_frame_checksum(),
                bench_covered_pixels(BACKGROUND));
    fprintf(runs_csv, "%s,%d,%ld,%.6f,%.6f,%.1f,%016llx\n", key, i,
            r->submitted, m->secs[i], wall, r->submitted / m->secs[i],
            (unsigned long long)r->checksum);
}

static void summarise(struct mode *m, struct pr_result *r)
{
    r->rate_med = r->submitted / bench_median(m->secs, r->runs);
    r->rate_min = r->submitted / m->secs[r->runs - 1];
    r->rate_max = r->submitted / m->secs[0];
    r->px_per_polygon = (double)r->covered / m->drawn_cells;
    r->pixels_per_s = r->rate_med * ((double)r->drawn / r->submitted) *
                      r->px_per_polygon;
}

/* ---- reporting -------------------------------------------------------- */

const char *pr_api_name(int api)
{
    return api == API_PMV ? "pmv" : "bgnpolygon";
}

const char *pr_hsr_name(int hsr)
{
    static const char *names[N_HSR] = { "none", "backface", "zbuffer",
                                        "both" };
    return names[hsr];
}

static void print_header(void)
{
    printf("%-10s %-7s %-5s %-8s %-4s %6s %12s %25s %9s %9s %14s %16s\n",
           "api", "shade", "light", "hidden", "poly", "px", "polys/s",
           "[min - max]", "Mpix/s", "x5500", "drawn/culled", "checksum");
}

static void print_row(const struct pr_result *r)
{
    const struct pr_config *c = &r->cfg;
    char range[64], dc[32];
    snprintf(range, sizeof range, "[%.0f - %.0f]", r->rate_min, r->rate_max);
    snprintf(dc, sizeof dc, "%ld/%ld", r->drawn, r->culled);
    printf("%-10s %-7s %-5s %-8s %-4s %6d %12.0f %25s %9.1f %9.1f %14s "
           "%016llx\n",
           pr_api_name(c->api), c->shade == FLAT ? "flat" : "gouraud",
           c->lit ? "lit" : "unlit", pr_hsr_name(c->hsr),
           c->verts == 3 ? "tri" : "quad", pr_sizes[c->size], r->rate_med,
           range, r->pixels_per_s / 1e6, r->rate_med / THESIS_POLYS_PER_S,
           dc, (unsigned long long)r->checksum);
    fflush(stdout);
}

static void csv_row(FILE *fp, const struct pr_result *r)
{
    char key[128];
    config_key(&r->cfg, key, sizeof key);
    fprintf(fp, "%s,%ld,%ld,%ld,%d,%.1f,%.1f,%.1f,%.1f,%.3f,%.2f,%ld,%ld,"
                "%016llx,\"%s\"\n",
            key, r->submitted, r->drawn, r->culled, r->runs, r->rate_med,
            r->rate_min, r->rate_max, r->pixels_per_s, r->px_per_polygon,
            r->rate_med / THESIS_POLYS_PER_S, r->covered, r->expected,
            (unsigned long long)r->checksum, bench_cpu_model());
}

static const char CSV_HEADER[] =
    "api,shade,lighting,hidden,polygon,size_px,submitted_per_run,"
    "drawn_per_run,culled_per_run,runs,polys_per_s_median,polys_per_s_min,"
    "polys_per_s_max,pixels_per_s_median,pixels_per_polygon,"
    "ratio_to_5500,covered_pixels,expected_pixels,checksum,cpu\n";

/* ---- the sweep -------------------------------------------------------- */

/* --only KEY (e.g. "bgnpolygon,gouraud,lit,zbuffer,quad,100") narrows the
 * sweep to one mode, for profiling it; --quick leaves out pmv/pdr/pclos. */
static int selected(const struct options *o, const struct pr_config *cfg)
{
    char key[128];
    /* the smoke check keeps every mode of the main call only */
    if (o->quick && cfg->api != API_BGNPOLYGON)
        return 0;
    if (!o->only)
        return 1;
    config_key(cfg, key, sizeof key);
    return strcmp(key, o->only) == 0;
}

static int list_modes(const struct options *o, struct polyset sets[][2],
                      struct mode *modes)
{
    int n = 0;
    for (int size = 0; size < N_SIZES; size++)
        for (int v = 0; v < 2; v++)
            for (int api = 0; api < N_API; api++)
                for (int shade = FLAT; shade <= GOURAUD; shade++)
                    for (int lit = 0; lit < 2; lit++)
                        for (int hsr = 0; hsr < N_HSR; hsr++) {
                            struct pr_config cfg = { api, shade, lit, hsr,
                                                     3 + v, size };
                            if (!selected(o, &cfg))
                                continue;
                            modes[n].cfg = cfg;
                            modes[n].set = &sets[size][v];
                            n++;
                        }
    return n;
}

/* Run i of every mode, then run i + 1 of every mode, and so on: on a
 * shared machine a burst of someone else's work then spreads over all the
 * modes instead of sinking a few, and the medians stay comparable. */
static int sweep(const struct options *o, struct polyset sets[][2],
                 struct pr_result *res, FILE *csv, FILE *runs_csv)
{
    static struct mode modes[MAX_MODES];
    int n = list_modes(o, sets, modes);
    for (int k = 0; k < n; k++)
        prepare(&modes[k], o, &res[k]);     /* calibration = warm-up */
    for (int i = 0; i < o->runs; i++) {
        fprintf(stderr, "polyrate: round %d of %d\n", i + 1, o->runs);
        for (int k = 0; k < n; k++)
            run_once(&modes[k], &res[k], i, runs_csv);
    }
    print_header();
    for (int k = 0; k < n; k++) {
        summarise(&modes[k], &res[k]);
        print_row(&res[k]);
        csv_row(csv, &res[k]);
    }
    return n;
}

static void print_target(const struct pr_result *res, int n)
{
    for (int i = 0; i < n; i++) {
        const struct pr_config *c = &res[i].cfg;
        if (c->api == API_BGNPOLYGON && c->shade == GOURAUD && c->lit &&
            c->hsr == HSR_ZBUFFER && c->verts == 4 && pr_sizes[c->size] == 100)
            printf("# target: lit Gouraud z-buffered 100-pixel quads: "
                   "%.0f polys/s median [%.0f - %.0f] = %.0fx the IRIS's "
                   "5,500; target 2,000,000: %s\n",
                   res[i].rate_med, res[i].rate_min, res[i].rate_max,
                   res[i].rate_med / THESIS_POLYS_PER_S,
                   res[i].rate_med >= 2e6 ? "MET" : "NOT MET");
    }
}

static const char usage[] =
    "usage: polyrate [--quick] [--runs N] [--only MODE] [-o DIR]\n"
    "Polygons per second for every shade model, lighting, hidden-surface\n"
    "mode, polygon size and vertex count; a table on stdout, CSV and a\n"
    "chart in DIR (default bench/results).  See bench/README.md.\n";

static void parse_args(int argc, char **argv, struct options *o)
{
    o->runs = 7;
    o->min_run_s = 0.08;
    o->outdir = "bench/results";
    o->only = NULL;
    o->quick = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--quick") == 0) {
            o->quick = 1;
            o->runs = 5;
            o->min_run_s = 0.008;
        } else if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            o->outdir = argv[++i];
        else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            o->runs = atoi(argv[++i]);
        else if (strcmp(argv[i], "--only") == 0 && i + 1 < argc)
            o->only = argv[++i];
        else
            bench_help_or_bad_option("polyrate", argv[i], usage);
    }
    if (o->runs < 5 || o->runs > MAX_RUNS)
        bench_fail("--runs must be 5..64 (a median of at least 5)");
}

int main(int argc, char **argv)
{
    struct options o;
    struct polyset sets[N_SIZES][2];
    static struct pr_result res[MAX_MODES];
    FILE *csv, *runs_csv;
    int n;
    char chart[4096];

    parse_args(argc, argv, &o);
    /* timed in this thread's CPU time: this thread must do all the
     * drawing (sidebyside and sweep measure threads) */
    bench_set_threads(1);
    open_window();
    for (int s = 0; s < N_SIZES; s++)
        for (int v = 0; v < 2; v++)
            build_set(&sets[s][v], 3 + v, pr_sizes[s]);
    printf("# polyrate: polygons/s in a %dx%d window, median of %d timed "
           "runs (>= %.3f s each, thread CPU time), each after a one-pass "
           "warm-up, the runs of all modes interleaved; %s\n",
           WIN_W, WIN_H, o.runs, o.min_run_s, o.quick ? "quick" : "full");
    printf("# polygons submitted through the public API (bgnpolygon/n3f or "
           "c3f/v3f/endpolygon, and pmv/pdr/pclos); half are wound "
           "clockwise (back-facing)\n");
    bench_print_machine(stdout);
    csv = bench_open_result(o.outdir, o.quick ? "polyrate-quick.csv"
                                              : "polyrate.csv");
    runs_csv = bench_open_result(o.outdir, o.quick ? "polyrate-quick-runs.csv"
                                                   : "polyrate-runs.csv");
    fputs(CSV_HEADER, csv);
    fputs("api,shade,lighting,hidden,polygon,size_px,run,submitted,"
          "cpu_seconds,wall_seconds,polys_per_s,checksum\n", runs_csv);
    n = sweep(&o, sets, res, csv, runs_csv);
    fclose(csv);
    fclose(runs_csv);
    print_target(res, n);
    printf("# timed runs: %.1f s of CPU in %.1f s of wall time (%.0f%% of "
           "a core: the rest went to other programs)\n", total_cpu,
           total_wall, total_wall > 0 ? 100.0 * total_cpu / total_wall : 0.0);
    snprintf(chart, sizeof chart, "%s/%s", o.outdir,
             o.quick ? "polyrate-quick.png" : "polyrate.png");
    if (pr_chart(res, n, "POLYGONS/S BY MODE", chart) != 0)
        bench_fail("could not write %s", chart);
    printf("# chart: %s\n", chart);
    for (int s = 0; s < N_SIZES; s++)
        for (int v = 0; v < 2; v++)
            free(sets[s][v].p);
    return 0;
}
