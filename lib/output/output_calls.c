/* SPDX-License-Identifier: MIT */
/*
 * output_calls.c - the output stage's entry points, the library's own
 * extensions to IRIS GL: irisgl_save_frame, irisgl_save_frame_temp,
 * irisgl_set_output (output.c does the writing) and irisgl_window_shown
 * (the live display's, display_sdl.c).  Kept apart from output.c, which
 * the window manager, pacing and the exit handler call, so that nothing
 * below the entry points reaches igl_context().
 */
#include <stdlib.h>

#include "context.h"
#include "display.h"
#include "output.h"

int irisgl_save_frame(const char *path)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "irisgl_save_frame");
    if (!w)
        return -1;
    if (!path || !*path) {
        igl_warn(c, "irisgl_save_frame", "no path given");
        return -1;
    }
    return igl_output_write(c, w, path, "irisgl_save_frame");
}

int irisgl_save_frame_temp(const char *path, char **tmp)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "irisgl_save_frame_temp");
    if (!w)
        return -1;
    if (!path || !*path || !tmp) {
        igl_warn(c, "irisgl_save_frame_temp", "no path given");
        return -1;
    }
    return igl_output_write_temp(c, w, path, tmp, "irisgl_save_frame_temp");
}

void irisgl_set_output(const char *path)
{
    struct igl_context *c = igl_context();
    free(c->output.path);
    c->output.path = path && *path ? igl_strdup(path) : NULL;
    c->output.set_by_call = 1;
}

/* Headless (or before the desktop was found) no window has a desktop
 * window: shown stays NULL. */
int irisgl_window_shown(void)
{
    struct igl_context *c = igl_context();
    return c->cur && c->cur->shown;
}
