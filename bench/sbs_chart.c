/* SPDX-License-Identifier: MIT */
/*
 * sbs_chart.c - the charts of the side-by-side bench (polygons/s of
 * libirisgl and llvmpipe per scene, the ratio over each bar, the IRIS's
 * 5,500 polys/s as a line) and of the scaling sweep (frame time against
 * polygons, pixels and threads, with the line of proportional growth).
 */
#include <math.h>
#include <stdio.h>

#include "bench.h"
#include "chartkit.h"
#include "sbs_chart.h"
#include "strokefont.h"

#define SBS_CHART_W_PX 1600
#define SBS_CHART_H_PX 900

static const struct ck_rgb engine_colour[SBS_N_ENGINES] = {
    { 120, 144, 176 }, { 90, 180, 110 }, { 232, 150, 60 },
};
static const struct ck_rgb red = { 230, 70, 70 }, text = { 220, 224, 232 };

const char *sbs_engine_name(int e)
{
    static const char *names[SBS_N_ENGINES] = { "libirisgl", "libirisgl",
                                               "llvmpipe" };
    return names[e];
}

static void engine_bar(const struct ck_panel *p, float x, float w, int e,
                       const struct sbs_result *r)
{
    ck_colour(engine_colour[e]);
    rectf(x, p->y0, x + w - 1, ck_y(p, r->polys_s));
    /* min-max: the fastest frame is the highest rate */
    RGBcolor(20, 22, 28);
    linewidth(2);
    move2(x + 0.5f * w, ck_y(p, r->polys_s * r->ms_med / r->ms_max));
    draw2(x + 0.5f * w, ck_y(p, r->polys_s * r->ms_med / r->ms_min));
    linewidth(1);
}

static void scene_group(const struct ck_panel *p, float x, float gw,
                        const struct sbs_scene *sc,
                        const struct sbs_result *res)
{
    float bw = gw / 4.0f, bx = x + 0.5f * bw;
    const struct sbs_result *mesa = &res[SBS_MESA];
    for (int e = 0; e < SBS_N_ENGINES; e++, bx += bw) {
        const struct sbs_result *r = &res[e];
        char label[32];
        if (!r->measured)
            continue;
        engine_bar(p, bx, bw, e, r);
        snprintf(label, sizeof label, "%dT", r->threads);
        ck_colour(text);
        font_text_centred(bx + 0.5f * bw, p->y0 + 6, 11, label);
        if (e != SBS_MESA && mesa->measured) {
            snprintf(label, sizeof label, "%.2fX (CPU %.2fX)",
                     mesa->ms_med / r->ms_med,
                     mesa->cpu_ms_med / r->cpu_ms_med);
            ck_boxed_label(bx + 2, ck_y(p, r->polys_s) + 8, text, label);
        }
    }
    ck_colour(text);
    font_text_centred(x + 0.5f * gw, p->y0 - 22, 12, sc->key);
}

int sbs_chart_sidebyside(const struct sbs_scene *scenes,
                         const struct sbs_result res[][SBS_N_ENGINES],
                         const char *path)
{
    static const char *const labels[] = { "100", "1K", "10K", "100K", "1M",
                                          "10M", "100M" };
    static const char *legend[SBS_N_ENGINES] = {
        "LIBIRISGL, ONE THREAD", "LIBIRISGL, N THREADS",
        "LLVMPIPE (OSMESA), N THREADS" };
    static const char iris[] = "IRIS-4D/70G: 5,500 POLYS/S";
    struct ck_panel p = { 110, 150, SBS_CHART_W_PX - 60,
                          SBS_CHART_H_PX - 150, 2.0, 8.0 };
    long gid, saved = winget();
    float gw = (p.x1 - p.x0) / SBS_N_SCENES, lx = 40;
    char sub[300];
    gid = ck_open(SBS_CHART_W_PX, SBS_CHART_H_PX, "sidebyside chart");
    if (gid < 0)
        return -1;
    ck_log_axes(&p, labels, "POLYGONS/S (LINE: MIN-MAX); OVER A BAR: "
                "TIMES FASTER THAN LLVMPIPE (CPU: ITS WORK)");
    for (int s = 0; s < SBS_N_SCENES; s++)
        scene_group(&p, p.x0 + s * gw, gw, &scenes[s], res[s]);
    ck_reference_line(&p, THESIS_POLYS_PER_S,
                      p.x1 - font_width(11, iris) - 6, red, iris);
    for (int e = 0; e < SBS_N_ENGINES; e++) {
        ck_colour(engine_colour[e]);
        rectf(lx, 60, lx + 13, 73);
        ck_colour(text);
        font_text(lx + 20, 61, 12, legend[e]);
        lx += 60 + font_width(12, legend[e]);
    }
    snprintf(sub, sizeof sub, "%s, %d LOGICAL CORES; SAME GEOMETRY, LIGHT "
             "AND PROJECTION THROUGH BOTH APIS, INTERLEAVED RUNS, WALL TIME",
             bench_cpu_model(), bench_cpu_count());
    ck_titles(SBS_CHART_H_PX, "LIBIRISGL AGAINST MESA LLVMPIPE, SAME SCENES",
              sub);
    return ck_save(gid, saved, path);
}

/* ---- the sweep ------------------------------------------------------- */

#define SW_W 1800
#define SW_H 700

struct xscale {
    double lo, hi;              /* log10 for polygons and pixels, else n */
    int log;
};

static float sweep_x(const struct ck_panel *p, const struct xscale *xs,
                     double x)
{
    double v = xs->log ? log10(x) : x;
    return p->x0 + 20 + (float)((v - xs->lo) / (xs->hi - xs->lo)) *
           (p->x1 - p->x0 - 40);
}

static void point_label(const struct ck_panel *p, const struct sbs_point *q,
                        float x, int k)
{
    char label[32];
    if (q->axis == SWEEP_POLYGONS)
        snprintf(label, sizeof label, q->x >= 1e6 ? "%.0fM" : "%.0fK",
                 q->x >= 1e6 ? q->x / 1e6 : q->x / 1e3);
    else if (q->axis == SWEEP_PIXELS)
        snprintf(label, sizeof label, "%dX%d", q->width, q->height);
    else
        snprintf(label, sizeof label, "%.0f", q->x);
    ck_colour(text);
    font_text_centred(x, p->y0 - 18 - 14 * (k % 2) *
                      (q->axis == SWEEP_PIXELS), 10, label);
}

/* One engine's line: median points joined, min-max through each, and
 * (libirisgl) the proportional growth from its first point. */
static void sweep_line(const struct ck_panel *p, const struct xscale *xs,
                       const struct sbs_point *pts, int n, int axis, int mesa)
{
    static const struct ck_rgb line[2] = { { 90, 180, 110 },
                                           { 232, 150, 60 } },
                               ideal = { 240, 210, 80 };
    const struct sbs_point *first = NULL;
    float px = 0, py = 0;
    for (int i = 0, k = 0; i < n; i++) {
        const struct sbs_point *q = &pts[i];
        float x, y;
        if (q->axis != axis || q->mesa != mesa)
            continue;
        if (!first)
            first = q;
        x = sweep_x(p, xs, q->x);
        y = ck_y(p, q->ms_med);
        if (!mesa) {
            double grow = axis == SWEEP_THREADS ? first->x / q->x
                                                : q->x / first->x;
            float yi = ck_y(p, first->ms_med * grow);
            ck_colour(ideal);
            rectf(x - 4, yi - 1, x + 4, yi + 1);
            point_label(p, q, x, k);
        }
        ck_colour(line[mesa]);
        linewidth(2);
        if (k++ > 0) {
            move2(px, py);
            draw2(x, y);
        }
        move2(x, ck_y(p, q->ms_min));
        draw2(x, ck_y(p, q->ms_max));
        rectf(x - 3, y - 3, x + 3, y + 3);
        linewidth(1);
        px = x;
        py = y;
    }
}

static void sweep_panel(const struct ck_panel *p, const struct sbs_point *pts,
                        int n, int axis, const char *title)
{
    static const char *const labels[] = { "0.1MS", "1MS", "10MS", "100MS",
                                          "1S", "10S" };
    struct xscale xs = { 1e300, -1e300, axis != SWEEP_THREADS };
    ck_log_axes(p, labels, title);
    for (int i = 0; i < n; i++)
        if (pts[i].axis == axis) {
            double v = xs.log ? log10(pts[i].x) : pts[i].x;
            xs.lo = v < xs.lo ? v : xs.lo;
            xs.hi = v > xs.hi ? v : xs.hi;
        }
    if (xs.hi < xs.lo)
        return;
    if (xs.hi == xs.lo)
        xs.hi = xs.lo + 1;
    sweep_line(p, &xs, pts, n, axis, 1);
    sweep_line(p, &xs, pts, n, axis, 0);
}

int sbs_chart_sweep(const struct sbs_point *pts, int n, const char *title,
                    const char *path)
{
    static const char *titles[SWEEP_N_AXES] = {
        "POLYGONS (20-PX LIT TRIANGLES)", "IMAGE SIZE (SHIP SCENE)",
        "THREADS (SHIP SCENE)" };
    long gid, saved = winget();
    char sub[300];
    gid = ck_open(SW_W, SW_H, "sweep chart");
    if (gid < 0)
        return -1;
    for (int a = 0; a < SWEEP_N_AXES; a++) {
        float x0 = 110 + a * 580.0f;
        /* frame times in ms, from 0.1 ms to 10 s */
        struct ck_panel p = { x0, 110, x0 + 500, SW_H - 130, -1.0, 4.0 };
        sweep_panel(&p, pts, n, a, titles[a]);
    }
    RGBcolor(240, 210, 80);
    rectf(40, 40, 46, 42);
    ck_colour(text);
    font_text(56, 36, 12, "YELLOW: PROPORTIONAL TO LIBIRISGL'S FIRST POINT "
              "(1/N FOR THREADS)   GREEN: LIBIRISGL   ORANGE: LLVMPIPE   "
              "BARS: MIN-MAX");
    snprintf(sub, sizeof sub, "%s, %d LOGICAL CORES; LIT GOURAUD "
             "Z-BUFFERED, WALL TIME PER FRAME, LOG SCALE",
             bench_cpu_model(), bench_cpu_count());
    ck_titles(SW_H, title, sub);
    return ck_save(gid, saved, path);
}
