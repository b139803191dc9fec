/* SPDX-License-Identifier: MIT */
/*
 * chart.c - the polygon-rate chart, drawn with libirisgl itself: one panel
 * per polygon size, bars (rectf) per mode on a log scale, min-max as a
 * line through each bar, the pmv/pdr/pclos rate as a white tick, the
 * thesis's 5,500 polys/s and the 2,000,000 target as horizontal lines,
 * and every label in the stroke font.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bench.h"
#include "chartkit.h"
#include "polyrate.h"
#include "strokefont.h"

#define CHART_W 1600
#define CHART_H 1000

static const struct ck_rgb hsr_colour[N_HSR] = {
    { 120, 144, 176 }, { 232, 150, 60 }, { 90, 180, 110 }, { 170, 110, 200 },
};

static const struct pr_result *find(const struct pr_result *res, int n,
                                    int api, int shade, int lit, int hsr,
                                    int verts, int size)
{
    for (int i = 0; i < n; i++) {
        const struct pr_config *c = &res[i].cfg;
        if (c->api == api && c->shade == shade && c->lit == lit &&
            c->hsr == hsr && c->verts == verts && c->size == size)
            return &res[i];
    }
    return NULL;
}

static void axes(const struct ck_panel *p, int size)
{
    static const char *const labels[] = { "1K", "10K", "100K", "1M", "10M" };
    char title[64];
    snprintf(title, sizeof title, "%d-PIXEL POLYGONS", pr_sizes[size]);
    ck_log_axes(p, labels, title);
}

static void reference_lines(const struct ck_panel *p, int size)
{
    static const char iris[] = "IRIS-4D/70G: 5,500";
    static const struct ck_rgb red = { 230, 70, 70 }, gold = { 240, 210, 80 };
    ck_reference_line(p, THESIS_POLYS_PER_S,
                      p->x1 - font_width(11, iris) - 6, red, iris);
    if (pr_sizes[size] == 100)
        ck_reference_line(p, 2e6, p->x0 + 6, gold,
                          "TARGET 2M: LIT GOURAUD Z QUADS");
}

/* One bar: the median as a filled rectangle, min-max as a dark line, the
 * pmv rate (if measured) as a white tick across the bar. */
static void bar(const struct ck_panel *p, float x, float w, struct ck_rgb c,
                const struct pr_result *r, const struct pr_result *old)
{
    float xm = x + 0.5f * w;
    if (!r)
        return;
    ck_colour(c);
    rectf(x, p->y0, x + w - 1, ck_y(p, r->rate_med));
    RGBcolor(20, 22, 28);
    linewidth(2);
    move2(xm, ck_y(p, r->rate_min));
    draw2(xm, ck_y(p, r->rate_max));
    if (old) {
        RGBcolor(255, 255, 255);
        ck_hline(x, x + w - 1, ck_y(p, old->rate_med));
    }
    linewidth(1);
}

static void panel_bars(const struct ck_panel *p, const struct pr_result *res,
                       int n, int size)
{
    static const char *groups[] = { "FLAT", "FLAT LIT", "GOURAUD",
                                    "GOURAUD LIT" };
    float gw = (p->x1 - p->x0) / 4.0f, bw = gw / 9.5f;
    for (int g = 0; g < 4; g++) {
        int shade = g < 2 ? FLAT : GOURAUD, lit = g % 2;
        float x = p->x0 + g * gw + 0.75f * bw;
        for (int h = 0; h < N_HSR; h++) {
            for (int v = 3; v <= 4; v++, x += bw) {
                struct ck_rgb c = v == 4 ? ck_lighter(hsr_colour[h])
                                         : hsr_colour[h];
                bar(p, x, bw, c,
                    find(res, n, API_BGNPOLYGON, shade, lit, h, v, size),
                    find(res, n, API_PMV, shade, lit, h, v, size));
            }
        }
        RGBcolor(200, 204, 214);
        font_text_centred(p->x0 + (g + 0.5f) * gw, p->y0 - 20, 12, groups[g]);
    }
}

static void legend(float x, float y)
{
    static const char *names[N_HSR] = { "NO HIDDEN-SURFACE REMOVAL",
                                        "BACKFACE", "Z-BUFFER",
                                        "BACKFACE + Z-BUFFER" };
    for (int h = 0; h < N_HSR; h++) {
        ck_colour(hsr_colour[h]);
        rectf(x, y, x + 13, y + 13);
        ck_colour(ck_lighter(hsr_colour[h]));
        rectf(x + 15, y, x + 28, y + 13);
        RGBcolor(220, 224, 232);
        font_text(x + 36, y + 1, 12, names[h]);
        x += 60 + font_width(12, names[h]);
    }
    RGBcolor(200, 204, 214);
    font_text(x, y + 1, 12, "DARK: TRIANGLES  LIGHT: QUADS");
    font_text(40, y - 24, 12,
              "BAR: BGNPOLYGON MEDIAN   BLACK LINE: MIN-MAX   WHITE TICK: "
              "PMV/PDR/PCLOS MEDIAN   RED: THE IRIS'S 5,500 POLYS/S");
}

int pr_chart(const struct pr_result *res, int n, const char *title,
             const char *path)
{
    long gid, saved = winget();
    char machine[300];
    gid = ck_open(CHART_W, CHART_H, "polyrate chart");
    if (gid < 0)
        return -1;
    for (int s = 0; s < N_SIZES; s++) {
        float px = 90 + (s % 2) * 770, py = 560 - (s / 2) * 430;
        struct ck_panel p = { px, py, px + 690, py + 320, 3.0, 7.0 };
        axes(&p, s);
        panel_bars(&p, res, n, s);
        reference_lines(&p, s);
    }
    legend(40, 60);
    snprintf(machine, sizeof machine, "%s, ONE CORE, POLYGONS SUBMITTED/S, "
             "LOG SCALE", bench_cpu_model());
    ck_titles(CHART_H, title, machine);
    return ck_save(gid, saved, path);
}
