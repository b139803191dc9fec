/* SPDX-License-Identifier: MIT */
/*
 * harness.h - the small test harness every test program shares.
 *
 * A test program calls TEST_RUN(fn) for each case and returns
 * test_finish().  Each case prints "ok - name" or "not ok - name" (the
 * format test/run.sh counts), with "#" lines explaining each failed check.
 */
#ifndef TEST_HARNESS_H
#define TEST_HARNESS_H

#include <stddef.h>

typedef void (*test_fn)(void);

void test_run(const char *name, test_fn fn);
int test_finish(void);
void test_fail(const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void test_note(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

#define TEST_RUN(fn) test_run(#fn, fn)

#define CHECK(cond, ...)                                                   \
    do {                                                                   \
        if (!(cond))                                                       \
            test_fail(__FILE__, __LINE__, __VA_ARGS__);                    \
    } while (0)

#define CHECK_NEAR(got, want, tol, what)                                   \
    do {                                                                   \
        double got_ = (got), want_ = (want);                               \
        if (!(got_ - want_ <= (tol) && want_ - got_ <= (tol)))             \
            test_fail(__FILE__, __LINE__, "%s: got %.6g, want %.6g (+-%g)", \
                      (what), got_, want_, (double)(tol));                 \
    } while (0)

/* Images: pixels are 0xAABBGGRR, row 0 at the bottom (the framebuffer's
 * layout).  Paths are relative to the top of the tree. */
int test_write_png(const char *path, const unsigned *pixels, int w, int h);
unsigned *test_read_png(const char *path, int *w, int *h);

/* Compares pixels with the golden PNG: passes when no channel differs by
 * more than tol.  On failure writes <out>.png and <out>-diff.png under
 * build/test/out/ and reports the count and largest difference.  With the
 * environment variable IRISGL_UPDATE_GOLDEN=1 it rewrites the golden. */
int test_compare_golden(const char *golden, const unsigned *pixels, int w,
                        int h, int tol);

/* Runs a shell command, capturing stdout+stderr into a malloc'd string;
 * returns the exit status (or -1). */
int test_capture(const char *cmd, char **output);

/* Seconds on a monotonic wall clock, for cases that bound how long
 * something may take. */
double test_seconds(void);

/* Reads a whole file (malloc'd, NUL terminated); NULL if missing. */
char *test_slurp(const char *path, size_t *len);

/* The environment variable's value, or def when it is unset or empty
 * (BINDIR and BUILD as test/run.sh passes them). */
const char *test_env_or(const char *name, const char *def);

/* ---- child processes and directories --------------------------------- */

/* Runs this test program again as "<self> mode arg" with the environment
 * changed by env ("NAME=value" entries, "NAME=" unsets; NULL-terminated)
 * and stdout+stderr captured into *out (malloc'd).  Returns the exit
 * status, 128 + signal, or -1. */
int test_run_self(const char *mode, const char *arg, const char *const *env,
                char **out);

/* Number of lines of text containing substr. */
int test_count_lines(const char *text, const char *substr);

/* A fresh empty directory $BUILD/test/<area>/<name>; returns its path
 * (static storage, one per area call). */
const char *test_case_dir(const char *area, const char *name);

/* Runs $BINDIR/irisrender --ships $BUILD/ships ARGS (through the
 * shell): the exit status, stdout and stderr in *out (malloc'd, never
 * NULL). */
int test_irisrender(const char *args, char **out);

/* Entries of dir, sorted and space separated ("" when empty). */
const char *test_listing(const char *dir);

#endif
