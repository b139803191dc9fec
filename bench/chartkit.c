/* SPDX-License-Identifier: MIT */
/*
 * chartkit.c - the chart helpers of the benches (chartkit.h): window,
 * log-scale panels, reference lines and labels, drawn with libirisgl.
 */
#include <math.h>

#include "bench.h"
#include "chartkit.h"
#include "strokefont.h"

void ck_colour(struct ck_rgb c)
{
    RGBcolor(c.r, c.g, c.b);
}

struct ck_rgb ck_lighter(struct ck_rgb c)
{
    struct ck_rgb l = { (short)(c.r + (255 - c.r) / 2),
                        (short)(c.g + (255 - c.g) / 2),
                        (short)(c.b + (255 - c.b) / 2) };
    return l;
}

long ck_open(int w, int h, char *name)
{
    long gid;
    prefsize(w, h);
    gid = winopen(name);
    if (gid < 0)
        return -1;
    RGBmode();
    singlebuffer();
    gconfig();
    RGBcolor(18, 20, 26);
    clear();
    return gid;
}

int ck_save(long gid, long saved, const char *path)
{
    int rc = irisgl_save_frame(path);
    winclose(gid);
    if (saved > 0)
        winset(saved);
    return rc;
}

float ck_y(const struct ck_panel *p, double v)
{
    double l = v > 0 ? log10(v) : p->lo;
    if (l < p->lo)
        l = p->lo;
    if (l > p->hi)
        l = p->hi;
    return p->y0 + (float)((l - p->lo) / (p->hi - p->lo)) * (p->y1 - p->y0);
}

void ck_hline(float x0, float x1, float y)
{
    move2(x0, y);
    draw2(x1, y);
}

void ck_log_axes(const struct ck_panel *p, const char *const *labels,
                 const char *title)
{
    RGBcolor(34, 38, 50);
    rectf(p->x0, p->y0, p->x1, p->y1);
    linewidth(1);
    for (int d = 0; d <= (int)lround(p->hi - p->lo); d++) {
        float y = ck_y(p, pow(10.0, p->lo + d));
        RGBcolor(70, 76, 92);
        ck_hline(p->x0, p->x1, y);
        RGBcolor(200, 204, 214);
        font_text(p->x0 - 8 - font_width(12, labels[d]), y - 6, 12,
                  labels[d]);
    }
    RGBcolor(235, 238, 245);
    linewidth(2);
    font_text(p->x0, p->y1 + 12, 16, title);
    linewidth(1);
}

void ck_boxed_label(float x, float y, struct ck_rgb c, const char *s)
{
    RGBcolor(18, 20, 26);
    rectf(x - 3, y - 3, x + font_width(11, s) + 3, y + 14);
    ck_colour(c);
    font_text(x, y, 11, s);
}

void ck_reference_line(const struct ck_panel *p, double v, float lx,
                       struct ck_rgb c, const char *label)
{
    float y = ck_y(p, v);
    ck_colour(c);
    linewidth(2);
    ck_hline(p->x0, p->x1, y);
    ck_boxed_label(lx, y + 6, c, label);
    linewidth(1);
}

void ck_titles(int h, const char *title, const char *subtitle)
{
    RGBcolor(245, 245, 250);
    linewidth(2);
    font_text(40, (float)h - 40, 22, title);
    linewidth(1);
    RGBcolor(180, 184, 196);
    font_text(40, (float)h - 66, 12, subtitle);
}
