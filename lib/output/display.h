/* SPDX-License-Identifier: MIT */
/*
 * display.h - the live display (display_sdl.c): with IRISGL_DISPLAY=window
 * every IRIS GL window is also shown on the desktop, through SDL2, and
 * the desktop's keyboard, mouse and window events feed the event queue.
 *
 * The pixels stay the library's: a window shows its framebuffer, at each
 * frame (swapbuffers, single-buffer frame ends), with the cursor and an
 * open pop-up menu drawn over it and never into it.  Without SDL2 at
 * build time, or without a desktop at run time, every call here does
 * nothing after one warning and the program runs headless.
 */
#ifndef IGL_DISPLAY_H
#define IGL_DISPLAY_H

#include "context.h"

/* Per-window state of the display (opaque). */
struct igl_shown;

/* A window was opened, reshaped, retitled, or is being closed. */
void igl_display_open(struct igl_context *c, struct igl_window *w);
void igl_display_reshape(struct igl_context *c, struct igl_window *w);
void igl_display_title(struct igl_context *c, struct igl_window *w);
void igl_display_close(struct igl_context *c, struct igl_window *w);

/* w completed a frame: show its visible buffer. */
void igl_display_show(struct igl_context *c, struct igl_window *w);

/* Feeds the desktop's pending events to the queue and the devices,
 * waiting up to wait_ms for one; returns how many it handled. */
int igl_display_poll(struct igl_context *c, int wait_ms);

/* dopup in the current window when it is shown: draws menu pup at the
 * pointer, over what the window shows, and follows the mouse until its
 * button is released (pressed first, when it was up).  The item path
 * chosen goes to *path (malloc'd, outermost first) and its length is
 * returned: 0 when nothing was chosen, -1 when no window is shown (the
 * caller then returns no selection). */
long igl_display_menu(struct igl_context *c, long pup, long **path);

/* Whether the desktop was looked for (unknown until the first window
 * opens), and found: the context's display state. */
enum igl_display_state { IGL_DISPLAY_UNKNOWN, IGL_DISPLAY_ON,
                         IGL_DISPLAY_OFF };

/* Whether windows are being shown (a program waiting for input then
 * waits for the user instead of ending).  Inline: the input stage asks
 * it at every tick and must not call back into the display, which
 * feeds the input stage. */
static inline int igl_display_active(const struct igl_context *c)
{
    return c->output.display_state == IGL_DISPLAY_ON;
}

#endif
