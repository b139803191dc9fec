/* SPDX-License-Identifier: MIT */
/*
 * test_extremes.c - API calls with extreme arguments: integer arithmetic
 * on them saturates or is range-checked before it can overflow, and every
 * float reaching an integer is range-checked first.  Under
 * `make test SANITIZE=clang` (float-cast-overflow, signed overflow) these
 * cases are also the proof that no undefined behaviour is left; here
 * they check what the calls do: warn once and ignore what cannot be
 * honoured, keep what can.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

/* prefposition(3G) with corners whose difference overflows a long: the
 * size is refused, no window is made. */
static void prefposition_extremes_refused(void)
{
    static const long corners[][4] = {
        {LONG_MIN, LONG_MAX, 0, 10},
        {0, 10, LONG_MAX, LONG_MIN},
        {LONG_MAX, LONG_MIN + 1, LONG_MIN, LONG_MAX},
        {-5, 5000000000L, 0, 10},
    };

    for (size_t i = 0; i < sizeof corners / sizeof corners[0]; i++) {
        long gid, before = irisgl_warning_count();
        fx_warn_begin();
        prefposition(corners[i][0], corners[i][1], corners[i][2],
                     corners[i][3]);
        gid = winopen("extreme");
        fx_warn_end();
        CHECK(gid == -1, "case %zu: winopen gave %ld, want -1", i, gid);
        /* printed once per kind, counted every time */
        CHECK(irisgl_warning_count() - before == 1 &&
              (i > 0 || fx_warn_find("winopen: window size") == 1),
              "case %zu: warnings '%s'", i, fx_warn_text());
        if (gid > 0)
            winclose(gid);
    }
}

/* Corners far outside the screen but a sane size still open a window of
 * exactly that size. */
static void prefposition_far_corner_keeps_size(void)
{
    long gid, x = 0, y = 0;

    prefposition(LONG_MAX - 99, LONG_MAX, LONG_MIN, LONG_MIN + 49);
    gid = winopen("far");
    CHECK(gid > 0, "winopen failed");
    if (gid <= 0)
        return;
    getsize(&x, &y);
    CHECK(x == 100 && y == 50, "size %ldx%ld, want 100x50", x, y);
    winclose(gid);
}

/* colorf(3G) rounds to the nearest index; NaN, inf and values past any
 * index are ignored with one warning, negative values are index 0. */
static void colorf_out_of_range(void)
{
    static const float bad[] = {INFINITY, 1e30f, 3e9f, NAN};
    long gid = fx_window(8, 8, 0);

    cmode();
    gconfig();
    colorf(6.4f);
    CHECK(getcolor() == 6, "colorf(6.4): index %ld", getcolor());
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        fx_warn_begin();
        colorf(bad[i]);
        fx_warn_end();
        CHECK(getcolor() == 6, "colorf(%g) changed the index to %ld",
              (double)bad[i], getcolor());
        CHECK(fx_warn_find("colorf: index") <= 1,
              "colorf(%g): '%s'", (double)bad[i], fx_warn_text());
    }
    fx_warn_begin();
    colorf(INFINITY);
    fx_warn_end();
    colorf(-INFINITY);
    CHECK(getcolor() == 0, "colorf(-inf): index %ld", getcolor());
    winclose(gid);
}

/* gRGBcolor after RGBcolor-style floats beyond 0..1 (c() takes any
 * float): clamped to 0..255. */
static void rgb_query_clamps(void)
{
    long gid = fx_window(8, 8, 0);
    float huge[3] = {1e30f, -INFINITY, INFINITY};
    short r = -1, g = -1, b = -1;

    c3f(huge);
    gRGBcolor(&r, &g, &b);
    CHECK(r == 255 && g == 0 && b == 255, "gRGBcolor gave %d %d %d", r, g,
          b);
    winclose(gid);
}

/* lmdef(3G) property tokens that no integer type holds: the list is
 * refused from there with one warning naming the value. */
static void lmdef_extreme_tokens(void)
{
    static const float tokens[] = {-3.4e38f, 3.4e38f, 2147483648.0f,
                                   -2147483904.0f};
    long gid = fx_window(8, 8, 0);

    for (size_t i = 0; i < sizeof tokens / sizeof tokens[0]; i++) {
        float props[] = {DIFFUSE, 0.5f, 0.5f, 0.5f, tokens[i], 1.0f,
                         LMNULL};
        char want[64];
        long before = irisgl_warning_count();
        fx_warn_begin();
        lmdef(DEFMATERIAL, 7, 0, props);
        fx_warn_end();
        snprintf(want, sizeof want, "token %g is not a", (double)tokens[i]);
        CHECK(irisgl_warning_count() - before == 1 &&
              (i > 0 || fx_warn_find(want) == 1),
              "token %g: warnings '%s'", (double)tokens[i], fx_warn_text());
    }
    winclose(gid);
}

int main(void)
{
    TEST_RUN(prefposition_extremes_refused);
    TEST_RUN(prefposition_far_corner_keeps_size);
    TEST_RUN(colorf_out_of_range);
    TEST_RUN(rgb_query_clamps);
    TEST_RUN(lmdef_extreme_tokens);
    return test_finish();
}
