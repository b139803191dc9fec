/* SPDX-License-Identifier: MIT */
/*
 * util.h - what every libirisgl tool shares: its name in messages, the
 * exit statuses, --version, input from a path or "-", and output that
 * appears complete under its name or not at all.
 */
#ifndef TOOL_UTIL_H
#define TOOL_UTIL_H

#include <stdio.h>

#ifndef TOOL_VERSION
#define TOOL_VERSION "0.1.0"    /* the Makefile passes its VERSION */
#endif

/* Exit statuses, GNU style (documented in every tool's --help). */
#define TOOL_EXIT_OK 0          /* success */
#define TOOL_EXIT_FAIL 1        /* bad input data, or a file error */
#define TOOL_EXIT_USAGE 2       /* bad command line */

/* Sets the name messages start with ("addnorm"), the library's warnings
 * included: it is an IRIS GL call, so the library reads its environment
 * variables here. */
void tool_init(const char *name);

/* "name: message" on stderr. */
void tool_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* A library message ("file:line: what") on stderr after the name. */
void tool_report(const char *msg);

/* Reports a command-line problem and returns TOOL_EXIT_USAGE. */
int tool_usage_error(const char *fmt, ...)
    __attribute__((format(printf, 1, 2)));

/* What every tool does with getopt_long's c for -h/--help, -V/--version
 * and the errors (with opterr = 0 and optstring starting ':'): prints
 * usage or version (setting *done) or reports the problem; returns the
 * exit status. */
int tool_common_option(int c, const char *usage, char **argv, int *done);

/* Prints "name (libirisgl) VERSION" and the copyright and licence lines
 * on stdout; returns TOOL_EXIT_OK. */
int tool_version(void);

/* Parses a finite decimal number; 0, or -1 if s is not one. */
int tool_parse_double(const char *s, double *out);

/* Opens path for reading, "-" meaning stdin; *shown is the name to use
 * in messages ("<stdin>" for "-").  NULL (reported) on failure. */
FILE *tool_open_input(const char *path, const char **shown);
void tool_close_input(FILE *fp);

/* Output to a path through a temporary file in the same directory,
 * renamed into place by tool_output_commit; or to stdout (path NULL or
 * "-").  On any failure, and on SIGINT/SIGTERM/SIGHUP, the temporary is
 * removed, so no partial file is left behind.  The temporary is made,
 * committed and discarded by the library's one registry
 * (irisgl_tempfile_*, lib/output/tempfile.c), the same that writes its frames:
 * this is only a stdio stream over it. */
struct tool_output {
    FILE *fp;
    char *path;
    char *tmp;
};

int tool_output_open(struct tool_output *o, const char *path);
int tool_output_commit(struct tool_output *o);      /* 0, or -1 reported */
void tool_output_abort(struct tool_output *o);

/* The directory holding the running program (malloc'd), or NULL. */
char *tool_program_dir(const char *argv0);

#endif
