/* SPDX-License-Identifier: MIT */
/*
 * chartkit.h - what the bench charts share, drawn with libirisgl itself:
 * a chart window saved as PNG, a plot panel with a log-scale value axis,
 * reference lines with labels on dark boxes, and colours.  Labels are in
 * the stroke font (strokefont.h).
 */
#ifndef CHARTKIT_H
#define CHARTKIT_H

struct ck_rgb {
    short r, g, b;
};

/* A plot area in window pixels, its y axis log10(value) from lo to hi. */
struct ck_panel {
    float x0, y0, x1, y1;
    double lo, hi;
};

void ck_colour(struct ck_rgb c);
struct ck_rgb ck_lighter(struct ck_rgb c);

/* Opens a w x h single-buffered RGB window cleared to the chart's
 * background; returns its gid, or -1. */
long ck_open(int w, int h, char *name);
/* Saves the window gid as path, closes it and makes `saved` current
 * again (if > 0); returns 0, or -1 when the PNG could not be written. */
int ck_save(long gid, long saved, const char *path);

/* The y of value v in the panel (clamped to the panel). */
float ck_y(const struct ck_panel *p, double v);
void ck_hline(float x0, float x1, float y);

/* The panel's background, a grid line and label at each power of ten
 * (labels[k] for 10^(lo + k)), and a title over it. */
void ck_log_axes(const struct ck_panel *p, const char *const *labels,
                 const char *title);

/* A label on a dark box, so that it reads over bars. */
void ck_boxed_label(float x, float y, struct ck_rgb c, const char *s);

/* A horizontal line at value v across the panel, labelled at x = lx. */
void ck_reference_line(const struct ck_panel *p, double v, float lx,
                       struct ck_rgb c, const char *label);

/* The chart's title and the line under it. */
void ck_titles(int h, const char *title, const char *subtitle);

#endif
