/* SPDX-License-Identifier: MIT */
/*
 * window.h - the window manager's door: its state (struct
 * igl_windows, the textport's), and the list of windows as the other
 * stages look it up (winlist.c).  The entry points that open,
 * close and arrange windows are window.c's and config.c's.
 */
#ifndef IGL_WINDOW_H
#define IGL_WINDOW_H

#include <stddef.h>

#include "irisgl.h"

struct igl_context;
struct igl_window;

/* Size constraints for the next winopen (minsize, maxsize, keepaspect,
 * stepunit, fudge); 0 means not given. */
struct igl_constraints {
    long min[2], max[2];        /* x, y */
    long aspect[2];
    long step[2];
    long fudge[2];
};

/* The window manager: the windows, in opening order, and what the
 * calls before a winopen ask of the next window. */
struct igl_windows {
    struct igl_window **windows;
    long nwindows;
    size_t windows_cap;
    long next_gid;
    long stack_top, stack_bottom;       /* stacking: larger is nearer */
    long monitor;                       /* setmonitor */
    const char *closing_by;             /* gexit while it closes windows */
    /* for the next winopen */
    long pref_x1, pref_x2, pref_y1, pref_y2;
    long pref_w, pref_h;
    int have_prefposition, have_prefsize;
    struct igl_constraints constraints;
    long pref_icon_w, pref_icon_h;
    int next_noport, next_background;
};

/* The textport (textport.c): headless, its geometry and colours only. */
struct igl_textport {
    int set;                            /* 0: textinit's defaults apply */
    int shown;                          /* tpon / tpoff */
    Screencoord rect[4];                /* left, right, bottom, top */
    Colorindex text, page;              /* textcolor, pagecolor */
    Colorindex text_mask, page_mask;
};

/* The window manager's start-up state: gids from 1, a 60 Hz monitor. */
void igl_windows_init(struct igl_windows *wm);

/* The window gid, with its place in the list in *index when index is
 * not NULL; NULL when there is none. */
struct igl_window *igl_window_find(struct igl_context *c, long gid,
                                   long *index);

/* The window on top at screen point (x, y), or NULL. */
struct igl_window *igl_window_at(struct igl_context *c, long x, long y);

#endif
