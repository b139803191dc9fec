/* SPDX-License-Identifier: MIT */
/*
 * winlist.c - the window manager's list of windows as the other stages
 * look it up: a window by gid, the window on top at a screen point, and
 * the manager's start-up state.  The calls that open, close and arrange
 * windows are window.c's; this file calls nothing above the context.
 */
#include "context.h"

struct igl_window *igl_window_find(struct igl_context *c, long gid,
                                   long *index)
{
    for (long i = 0; i < c->wm.nwindows; i++) {
        if (c->wm.windows[i]->gid == gid) {
            if (index)
                *index = i;
            return c->wm.windows[i];
        }
    }
    return NULL;
}

/* The nearest window in the stacking order whose screen rectangle holds
 * the point (gl_winat, winat, and rectcopy's reads across windows);
 * noport windows are never on the screen. */
struct igl_window *igl_window_at(struct igl_context *c, long x, long y)
{
    struct igl_window *best = NULL;
    for (long i = 0; i < c->wm.nwindows; i++) {
        struct igl_window *w = c->wm.windows[i];
        if (w->noport || x < w->x || y < w->y || x - w->x >= w->fb.width ||
            y - w->y >= w->fb.height)
            continue;
        if (!best || w->stack > best->stack)
            best = w;
    }
    return best;
}

void igl_windows_init(struct igl_windows *wm)
{
    wm->next_gid = 1;
    /* getmonitor(3G): the IRIS-4D/70G's monitor runs at 60 Hz. */
    wm->monitor = HZ60;
}
