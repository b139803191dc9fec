/* SPDX-License-Identifier: MIT */
/*
 * test_base.c - the shared helper kit of lib/base: igl_grow keeps what it
 * held and grows by doubling, and on failure returns NULL leaving the
 * array and its capacity as they were; igl_strdup copies; igl_format_at
 * writes "file:line: message", truncates inside its buffer and always
 * ends it with a NUL; vec.h against hand-worked vectors.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"
#include "harness.h"
#include "vec.h"

static void grow_keeps_contents_and_doubles(void)
{
    int *a = NULL;
    size_t cap = 0;

    for (int i = 0; i < 1000; i++) {
        int *g = igl_grow(a, &cap, (size_t)i + 1, sizeof *a);
        CHECK(g, "grow to %d failed", i + 1);
        if (!g)
            break;
        a = g;
        a[i] = 3 * i;
    }
    /* 16 doubled until it holds 1000: 1024 */
    CHECK(cap == 1024, "capacity %zu, want 1024", cap);
    for (int i = 0; i < 1000; i++)
        if (a[i] != 3 * i) {
            CHECK(0, "element %d is %d, want %d", i, a[i], 3 * i);
            break;
        }
    free(a);
}

static void grow_with_room_returns_same_pointer(void)
{
    size_t cap = 0;
    char *a = igl_grow(NULL, &cap, 1, 1);
    CHECK(a && cap == 16, "first allocation: %p cap %zu", (void *)a, cap);
    CHECK(igl_grow(a, &cap, 16, 1) == a && cap == 16,
          "a request within the capacity moved the array");
    free(a);
}

static void grow_failure_leaves_array_alone(void)
{
    size_t cap = 0;
    double *a = igl_grow(NULL, &cap, 4, sizeof *a);
    CHECK(a != NULL, "first allocation failed");
    if (!a)
        return;
    a[0] = 1.5;
    /* an element count whose byte size overflows size_t */
    CHECK(igl_grow(a, &cap, SIZE_MAX / 4, sizeof *a) == NULL,
          "an overflowing size did not fail");
    CHECK(cap == 16, "capacity changed to %zu on failure", cap);
    CHECK(igl_grow(a, &cap, SIZE_MAX, 1) == NULL,
          "SIZE_MAX elements did not fail");
    CHECK(cap == 16 && a[0] == 1.5, "array changed on failure");
    free(a);
}

static void strdup_copies(void)
{
    const char *s = "Inside-pt 1.5";
    char *d = igl_strdup(s);
    CHECK(d && d != s && strcmp(d, s) == 0, "copy is '%s'", d ? d : "(null)");
    free(d);
    d = igl_strdup("");
    CHECK(d && d[0] == '\0', "empty string not copied");
    free(d);
}

static void format_at_forms(void)
{
    char err[64];

    CHECK(igl_format_at(err, sizeof err, "ship.obj", 12, "bad %s", "x") == -1,
          "did not return -1");
    CHECK(strcmp(err, "ship.obj:12: bad x") == 0, "got '%s'", err);
    igl_format_at(err, sizeof err, "ship.obj", 0, "cannot open");
    CHECK(strcmp(err, "ship.obj: cannot open") == 0, "got '%s'", err);
    igl_format_at(err, sizeof err, NULL, 5, "write error: %d", 28);
    CHECK(strcmp(err, "write error: 28") == 0, "got '%s'", err);
}

static void format_at_truncates_inside_buffer(void)
{
    char err[16];

    memset(err, 'z', sizeof err);
    igl_format_at(err, 10, "averylongfilename.obj", 123456, "message");
    CHECK(memcmp(err, "averylong", 9) == 0 && err[9] == '\0',
          "name truncated as '%.10s'", err);
    CHECK(err[10] == 'z', "wrote past errlen");
    memset(err, 'z', sizeof err);
    igl_format_at(err, 12, "a", 7, "0123456789");
    CHECK(strcmp(err, "a:7: 012345") == 0 && err[12] == 'z',
          "message truncated as '%s'", err);
    memset(err, 'z', sizeof err);
    igl_format_at(err, 1, "a", 7, "x");
    CHECK(err[0] == '\0' && err[1] == 'z', "one-byte buffer not just a NUL");
    igl_format_at(NULL, 10, "a", 1, "x");      /* must not crash */
    memset(err, 'z', sizeof err);
    igl_format_at(err, 0, "a", 1, "x");
    CHECK(err[0] == 'z', "wrote into a zero-length buffer");
}

static void vectors(void)
{
    double x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3];
    double a[3] = {3, 4, 12}, b[3] = {1, 2, 3}, d[3];

    igl_cross3(x, y, z);
    CHECK(z[0] == 0 && z[1] == 0 && z[2] == 1, "x cross y = %g %g %g",
          z[0], z[1], z[2]);
    igl_cross3(a, b, d);     /* (4*3-12*2, 12*1-3*3, 3*2-4*1) */
    CHECK(d[0] == -12 && d[1] == 3 && d[2] == 2, "cross = %g %g %g",
          d[0], d[1], d[2]);
    CHECK(igl_dot3(a, b) == 3 + 8 + 36, "dot = %g", igl_dot3(a, b));
    CHECK(igl_length3(a) == 13, "|(3,4,12)| = %g", igl_length3(a));
    igl_sub3(a, b, d);
    CHECK(d[0] == 2 && d[1] == 2 && d[2] == 9, "sub = %g %g %g",
          d[0], d[1], d[2]);
    igl_add3(a, b, d);
    CHECK(d[0] == 4 && d[1] == 6 && d[2] == 15, "add = %g %g %g",
          d[0], d[1], d[2]);
    igl_scale3(d, 0.5);
    CHECK(d[0] == 2 && d[1] == 3 && d[2] == 7.5, "scale = %g %g %g",
          d[0], d[1], d[2]);
    CHECK(igl_normalize3(a) == 13, "normalize returned the wrong length");
    CHECK_NEAR(a[0], 3.0 / 13, 1e-15, "x / 13");
    CHECK_NEAR(a[2], 12.0 / 13, 1e-15, "z / 13");
    double zero[3] = {0, 0, 0};
    CHECK(igl_normalize3(zero) == 0 && zero[0] == 0 && zero[1] == 0 &&
          zero[2] == 0, "a zero vector did not stay zero");
}

int main(void)
{
    TEST_RUN(grow_keeps_contents_and_doubles);
    TEST_RUN(grow_with_room_returns_same_pointer);
    TEST_RUN(grow_failure_leaves_array_alone);
    TEST_RUN(strdup_copies);
    TEST_RUN(format_at_forms);
    TEST_RUN(format_at_truncates_inside_buffer);
    TEST_RUN(vectors);
    return test_finish();
}
