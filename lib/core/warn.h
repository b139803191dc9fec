/* SPDX-License-Identifier: MIT */
/*
 * warn.h - the warning funnel (warn.c): every call that cannot be
 * honoured says so in one line, "irisgl: call: what", once per kind of
 * problem, to stderr or to the program's handler
 * (irisgl_set_warning_handler), and every warning is counted
 * (irisgl_warning_count).  Also the parser of whole-number environment
 * variables, which warns about a malformed value.
 *
 * The state is the context's one struct igl_warnings; warn.c calls
 * nothing but lib/base, so every stage may warn.
 */
#ifndef IGL_WARN_H
#define IGL_WARN_H

#include <stddef.h>

#include "irisgl.h"

struct igl_context;

/* One kind of problem already printed: (call, format), or for
 * igl_warn_text (call, the message itself). */
struct igl_warning_seen {
    const char *call;
    const char *what;
    char *text;
};

struct igl_warnings {
    struct igl_warning_seen *seen;
    long nseen;
    size_t seen_cap;
    long count;                 /* every warning, printed or not */
    irisgl_warning_fn fn;       /* NULL: stderr */
    void *user;
    int depth;                  /* handlers running now */
};

/* Prints "irisgl: call: message" once per (call, fmt) pair. */
void igl_warn(struct igl_context *c, const char *call, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* The same, once per distinct message text: for failures whose details
 * (a path, a reason) make them different problems. */
void igl_warn_text(struct igl_context *c, const char *call, const char *msg);

/* The re-entry rule (docs/design.md, "Re-entry"): whether a warning
 * handler is running, in which case call, which frees or reallocates a
 * window's memory that the call that warned may still be using, is
 * refused with one warning saying so (returns 1). */
int igl_refused_in_handler(struct igl_context *c, const char *call);

/* The environment variable name as a whole number in min..max: 1 with
 * *out set; 0 when unset or empty; -1 when malformed, after one warning
 * naming the variable and saying what it must be (never silently). */
int igl_env_long(struct igl_context *c, const char *name, long min, long max,
                 long *out);

/* Forgets which warnings were printed, so each prints once more (the
 * tests call it before every case, so no case depends on another). */
void igl_warnings_forget(struct igl_context *c);

/* The same for the process's context, for callers that hold none (the
 * test harness and the fuzz targets); defined in context.c, which owns
 * the context. */
void igl_warnings_forget_all(void);

/* The handler that receives each printed warning (NULL: stderr), and
 * the count of warnings so far: irisgl_set_warning_handler's and
 * irisgl_warning_count's work. */
void igl_warnings_set_handler(struct igl_context *c, irisgl_warning_fn fn,
                              void *user);
long igl_warnings_count(const struct igl_context *c);

#endif
