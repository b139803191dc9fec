/* SPDX-License-Identifier: MIT */
/*
 * context.c - the process's one context: creation, the warning funnel
 * and the parser of whole-number environment variables.
 */
#include "context.h"

#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmap.h"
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
        igl_cmap_init(the_context);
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

struct igl_window *igl_window_for(struct igl_context *c, const char *call)
{
    if (!c->cur)
        igl_warn(c, call, "no window is open (call winopen first); ignored");
    return c->cur;
}

/* Whether this kind of warning was printed before; remembers it if not.
 * A kind is (call, format) or, for igl_warn_text, (call, text). */
static int seen_before(struct igl_context *c, const char *call,
                       const char *fmt, const char *text)
{
    struct igl_warning_seen *w;
    for (long i = 0; i < c->nwarnings_seen; i++) {
        w = &c->warnings_seen[i];
        if (strcmp(w->call, call) != 0)
            continue;
        if (fmt ? w->what == fmt : (w->text && strcmp(w->text, text) == 0))
            return 1;
    }
    w = igl_grow(c->warnings_seen, &c->warnings_cap,
                 (size_t)c->nwarnings_seen + 1, sizeof *c->warnings_seen);
    if (w) {
        c->warnings_seen = w;
        w = &c->warnings_seen[c->nwarnings_seen];
        w->call = call;
        w->what = fmt;
        w->text = text ? igl_strdup(text) : NULL;
        if (fmt || w->text)
            c->nwarnings_seen++;
    }
    return 0;
}

void igl_warnings_forget(struct igl_context *c)
{
    for (long i = 0; i < c->nwarnings_seen; i++)
        free(c->warnings_seen[i].text);
    c->nwarnings_seen = 0;
}

static void emit(struct igl_context *c, const char *msg)
{
    if (c->warning_fn) {
        c->warning_depth++;
        c->warning_fn(msg, c->warning_user);
        c->warning_depth--;
    } else {
        fprintf(stderr, "%s\n", msg);
    }
}

int igl_refused_in_handler(struct igl_context *c, const char *call)
{
    if (c->warning_depth == 0)
        return 0;
    igl_warn(c, call, "called from a warning handler, while the call that "
             "warned may still be using the window's memory (ignored)");
    return 1;
}

void igl_warn(struct igl_context *c, const char *call, const char *fmt, ...)
{
    char msg[512];
    int n;
    va_list ap;
    c->warning_count++;
    /* One line per kind of problem: a loop must not flood stderr. */
    if (seen_before(c, call, fmt, NULL))
        return;
    n = snprintf(msg, sizeof msg, "irisgl: %s: ", call);
    va_start(ap, fmt);
    if (n > 0 && (size_t)n < sizeof msg)
        vsnprintf(msg + n, sizeof msg - (size_t)n, fmt, ap);
    va_end(ap);
    emit(c, msg);
}

void igl_warn_text(struct igl_context *c, const char *call, const char *text)
{
    char msg[1024];
    c->warning_count++;
    if (seen_before(c, call, NULL, text))
        return;
    snprintf(msg, sizeof msg, "irisgl: %s: %s", call, text);
    emit(c, msg);
}

int igl_env_long(struct igl_context *c, const char *name, long min, long max,
                 long *out)
{
    const char *v = getenv(name);
    char *end;
    long n;

    if (!v || !*v)
        return 0;
    errno = 0;
    n = strtol(v, &end, 10);
    if (errno || end == v || *end || n < min || n > max) {
        igl_warn(c, name, "'%s' is not a whole number from %ld to %ld "
                 "(ignored)", v, min, max);
        return -1;
    }
    *out = n;
    return 1;
}

/* ---- extensions ------------------------------------------------------ */

void irisgl_set_warning_handler(irisgl_warning_fn fn, void *user)
{
    struct igl_context *c = igl_context();
    c->warning_fn = fn;
    c->warning_user = user;
}

long irisgl_warning_count(void)
{
    return igl_context()->warning_count;
}

/* The release the library was built as (the header it was compiled with). */
const char *irisgl_version(void)
{
    return IRISGL_VERSION_STRING;
}
