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

#include "color.h"
#include "output.h"

static struct igl_context *the_context;

struct igl_context *igl_context(void)
{
    if (!the_context) {
        the_context = calloc(1, sizeof *the_context);
        if (!the_context) {
            fputs("irisgl: out of memory creating the context\n", stderr);
            abort();
        }
        the_context->next_gid = 1;
        the_context->monitor = HZ60;
        igl_color_map_init(the_context);
        igl_cursor_init(&the_context->cursors);
        igl_pace_init(the_context);
        igl_output_init(the_context);
        igl_events_init(the_context);
    } else if (!(++the_context->pace.calls & 0xfff)) {
        /* Now and then: IRISGL_SECONDS for a program that has no frames. */
        igl_pace_poll(the_context);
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

/* The release the library was built as (the header it was compiled with). */
const char *irisgl_version(void)
{
    return IRISGL_VERSION_STRING;
}
