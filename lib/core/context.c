/* SPDX-License-Identifier: MIT */
/*
 * context.c - the process's one context: creation, and the core's
 * extensions (the warning handler and count, whose state warn.c owns;
 * the version).
 */
#include "context.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmap.h"
#include "output.h"
#include "window.h"

static struct igl_context *the_context;

/* At exit, once: what the stages do when the program ends (the last
 * frames, the exit-time notices and status).  Registered by start_up,
 * so it runs only for a process that made a context. */
static void shut_down(void)
{
    igl_output_at_exit(the_context);
}

/* Every stage's start-up, in the order they depend on each other: the
 * window manager and colour map first (nothing warns yet), then the
 * cursors, the pacing clock (IRISGL_SECONDS), the output
 * (IRISGL_OUTPUT, IRISGL_FRAMES) and last the event script, whose
 * frame numbers count from the pacing clock's start. */
static void start_up(struct igl_context *c)
{
    igl_windows_init(&c->wm);
    igl_cmap_init(c);
    igl_cursor_init(&c->cursors);
    igl_pace_init(c);
    igl_output_init(c);
    igl_events_init(c);
    atexit(shut_down);
}

/* A getter and nothing more: it polls nothing, so the pacing limits are
 * checked only where pace.h says (frame ends, gflush/finish, queue
 * reads), never in the middle of a call. */
struct igl_context *igl_context(void)
{
    if (!the_context) {
        the_context = calloc(1, sizeof *the_context);
        if (!the_context) {
            fputs("irisgl: out of memory creating the context\n", stderr);
            abort();
        }
        start_up(the_context);
    }
    return the_context;
}

/* ---- extensions ------------------------------------------------------ */

void irisgl_set_warning_handler(irisgl_warning_fn fn, void *user)
{
    igl_warnings_set_handler(igl_context(), fn, user);
}

long irisgl_warning_count(void)
{
    return igl_warnings_count(igl_context());
}

void igl_warnings_forget_all(void)
{
    igl_warnings_forget(igl_context());
}

/* The release the library was built as (the header it was compiled with). */
const char *irisgl_version(void)
{
    return IRISGL_VERSION_STRING;
}
