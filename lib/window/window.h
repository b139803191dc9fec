/* SPDX-License-Identifier: MIT */
/*
 * window.h - the window manager's door: the list of windows as the
 * other stages look it up (winlist.c).  The entry points that open,
 * close and arrange windows are window.c's and config.c's.
 */
#ifndef IGL_WINDOW_H
#define IGL_WINDOW_H

struct igl_context;
struct igl_window;

/* The window gid, with its place in the list in *index when index is
 * not NULL; NULL when there is none. */
struct igl_window *igl_window_find(struct igl_context *c, long gid,
                                   long *index);

/* The window on top at screen point (x, y), or NULL. */
struct igl_window *igl_window_at(struct igl_context *c, long x, long y);

#endif
