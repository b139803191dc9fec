/* SPDX-License-Identifier: MIT */
/*
 * warn.c - the warning funnel and the environment-number parser (see
 * warn.h).  Owns struct igl_warnings: which kinds of problem were
 * printed, the count, the program's handler.  Calls only lib/base.
 */
#include "warn.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"

/* Whether this kind of warning was printed before; remembers it if not.
 * A kind is (call, format) or, for igl_warn_text, (call, text). */
static int seen_before(struct igl_warnings *ws, const char *call,
                       const char *fmt, const char *text)
{
    struct igl_warning_seen *w;
    for (long i = 0; i < ws->nseen; i++) {
        w = &ws->seen[i];
        if (strcmp(w->call, call) != 0)
            continue;
        if (fmt ? w->what == fmt : (w->text && strcmp(w->text, text) == 0))
            return 1;
    }
    w = igl_grow(ws->seen, &ws->seen_cap, (size_t)ws->nseen + 1,
                 sizeof *ws->seen);
    if (w) {
        ws->seen = w;
        w = &ws->seen[ws->nseen];
        w->call = call;
        w->what = fmt;
        w->text = text ? igl_strdup(text) : NULL;
        if (fmt || w->text)
            ws->nseen++;
    }
    return 0;
}

void igl_warnings_forget(struct igl_context *c)
{
    struct igl_warnings *ws = &c->warn;
    for (long i = 0; i < ws->nseen; i++)
        free(ws->seen[i].text);
    ws->nseen = 0;
}

static void emit(struct igl_warnings *ws, const char *msg)
{
    if (ws->fn) {
        ws->depth++;
        ws->fn(msg, ws->user);
        ws->depth--;
    } else {
        fprintf(stderr, "%s\n", msg);
    }
}

int igl_refused_in_handler(struct igl_context *c, const char *call)
{
    if (c->warn.depth == 0)
        return 0;
    igl_warn(c, call, "called from a warning handler, while the call that "
             "warned may still be using the window's memory (ignored)");
    return 1;
}

void igl_warn(struct igl_context *c, const char *call, const char *fmt, ...)
{
    struct igl_warnings *ws = &c->warn;
    char msg[512];
    int n;
    va_list ap;
    ws->count++;
    /* One line per kind of problem: a loop must not flood stderr. */
    if (seen_before(ws, call, fmt, NULL))
        return;
    n = snprintf(msg, sizeof msg, "irisgl: %s: ", call);
    va_start(ap, fmt);
    if (n > 0 && (size_t)n < sizeof msg)
        vsnprintf(msg + n, sizeof msg - (size_t)n, fmt, ap);
    va_end(ap);
    emit(ws, msg);
}

void igl_warn_text(struct igl_context *c, const char *call, const char *text)
{
    struct igl_warnings *ws = &c->warn;
    char msg[1024];
    ws->count++;
    if (seen_before(ws, call, NULL, text))
        return;
    snprintf(msg, sizeof msg, "irisgl: %s: %s", call, text);
    emit(ws, msg);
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

void igl_warnings_set_handler(struct igl_context *c, irisgl_warning_fn fn,
                              void *user)
{
    c->warn.fn = fn;
    c->warn.user = user;
}

long igl_warnings_count(const struct igl_context *c)
{
    return c->warn.count;
}
