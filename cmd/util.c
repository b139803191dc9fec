/* SPDX-License-Identifier: MIT */
/*
 * util.c - the shared plumbing of the libirisgl tools (see util.h):
 * messages, exit statuses, inputs and all-or-nothing outputs.
 *
 * The seed's tools wrote straight into a fixed file name ("objdata",
 * "newburk1.c") and left it half written on any error; here an output
 * appears under its name only once it is complete, written through the
 * library's temporary-file registry like every frame the library saves.
 */
#include "util.h"

#include "base.h"
#include "irisgl.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *tool = "tool";

/* The library's warnings ("irisgl: call: what") get the tool's name in
 * front too, so every line a tool prints says which program it is. */
static void tool_warning(const char *msg, void *user)
{
    (void)user;
    fprintf(stderr, "%s: %s\n", tool, msg);
}

void tool_init(const char *name)
{
    tool = name;
    irisgl_set_warning_handler(tool_warning, NULL);
}

static void vreport(const char *fmt, va_list ap)
{
    fprintf(stderr, "%s: ", tool);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

void tool_error(const char *fmt, ...)
{
    va_list ap;

    va_start(ap, fmt);
    vreport(fmt, ap);
    va_end(ap);
}

void tool_report(const char *msg)
{
    fprintf(stderr, "%s: %s\n", tool, msg);
}

int tool_usage_error(const char *fmt, ...)
{
    va_list ap;

    va_start(ap, fmt);
    vreport(fmt, ap);
    va_end(ap);
    fprintf(stderr, "Try '%s --help' for more information.\n", tool);
    return TOOL_EXIT_USAGE;
}

int tool_common_option(int c, const char *usage, char **argv, int *done)
{
    switch (c) {
    case 'h':
        fputs(usage, stdout);
        *done = 1;
        return TOOL_EXIT_OK;
    case 'V':
        *done = 1;
        return tool_version();
    case ':':
        return tool_usage_error("option '%s' needs an argument",
                                argv[optind - 1]);
    default:
        return tool_usage_error("unknown option '%s'", argv[optind - 1]);
    }
}

int tool_version(void)
{
    /* GNU coding standards, --version: name and version, then the
     * copyright and licence lines. */
    printf("%s (libirisgl) %s\n"
           "Copyright (C) 2026 The libirisgl authors.\n"
           "License MIT: <https://opensource.org/licenses/MIT>.\n"
           "This is free software: you are free to change and redistribute "
           "it.\n"
           "There is NO WARRANTY, to the extent permitted by law.\n",
           tool, TOOL_VERSION);
    return TOOL_EXIT_OK;
}

int tool_parse_double(const char *s, double *out)
{
    char *end;
    double d;

    if (!*s)
        return -1;
    errno = 0;
    d = strtod(s, &end);
    if (*end || errno == ERANGE || !isfinite(d))
        return -1;
    *out = d;
    return 0;
}

FILE *tool_open_input(const char *path, const char **shown)
{
    FILE *fp;

    if (strcmp(path, "-") == 0) {
        *shown = "<stdin>";
        return stdin;
    }
    *shown = path;
    fp = fopen(path, "r");
    if (!fp)
        tool_error("%s: %s", path, strerror(errno));
    return fp;
}

void tool_close_input(FILE *fp)
{
    if (fp && fp != stdin)
        fclose(fp);
}

/* --- all-or-nothing output ----------------------------------------------- */

static void forget_output(struct tool_output *o)
{
    free(o->path);
    free(o->tmp);
    o->path = o->tmp = NULL;
    o->fp = NULL;
}

int tool_output_open(struct tool_output *o, const char *path)
{
    int fd;

    memset(o, 0, sizeof *o);
    if (!path || strcmp(path, "-") == 0) {
        o->fp = stdout;
        return 0;
    }
    o->path = igl_strdup(path);
    if (!o->path) {
        tool_error("out of memory");
        return -1;
    }
    /* The library's registry: a fatal signal removes the temporary. */
    fd = irisgl_tempfile_create(path, &o->tmp);
    if (fd < 0) {
        tool_error("%s: cannot create: %s", path, strerror(errno));
        forget_output(o);
        return -1;
    }
    o->fp = fdopen(fd, "w");
    if (!o->fp) {
        tool_error("%s: %s", path, strerror(errno));
        close(fd);
        tool_output_abort(o);
        return -1;
    }
    return 0;
}

int tool_output_commit(struct tool_output *o)
{
    const char *shown = o->path ? o->path : "<stdout>";
    int failed = fflush(o->fp) == EOF || ferror(o->fp);

    if (!o->path) {
        if (failed)
            tool_error("%s: write error: %s", shown, strerror(errno));
        return failed ? -1 : 0;
    }
    if (fclose(o->fp) == EOF)
        failed = 1;
    o->fp = NULL;
    if (failed || irisgl_tempfile_commit(o->tmp, o->path) < 0) {
        tool_error("%s: %s: %s", shown, failed ? "write error" : "rename",
                   strerror(errno));
        tool_output_abort(o);
        return -1;
    }
    forget_output(o);
    return 0;
}

void tool_output_abort(struct tool_output *o)
{
    if (o->fp && o->fp != stdout)
        fclose(o->fp);
    if (o->tmp)
        irisgl_tempfile_discard(o->tmp);
    forget_output(o);
}

char *tool_program_dir(const char *argv0)
{
    char buf[4096];
    ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
    char *slash;

    if (n > 0 && (size_t)n < sizeof buf - 1) {
        buf[n] = '\0';
    } else if (argv0 && strchr(argv0, '/') && strlen(argv0) < sizeof buf) {
        strcpy(buf, argv0);
    } else {
        return NULL;
    }
    slash = strrchr(buf, '/');
    if (!slash)
        return NULL;
    *slash = '\0';
    return igl_strdup(buf);
}
