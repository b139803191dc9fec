/* SPDX-License-Identifier: MIT */
/*
 * test_objects.c - display lists (state changes and matrix calls are
 * recorded and replayed at callobj time: docs/design.md "The
 * pipeline"): makeobj/closeobj record without executing, callobj replays
 * at call time, nesting resolves at call time, delobj/isobj/genobj,
 * makeobj on an existing object empties it, an object calling itself is
 * stopped with a warning, and queries are answered at once, not recorded.
 */
#include "glfix.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const Matrix IDENTITY = {
    { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 }
};

/* A 32x32 window in MVIEWING with ortho2-like pixel coordinates and an
 * identity ModelView. */
static long object_window(void)
{
    long gid = fx_open(32, 32, 0);
    mmode(MVIEWING);
    ortho2(-0.5f, 31.5f, -0.5f, 31.5f);
    loadmatrix(IDENTITY);
    return gid;
}

static double row3(int k)
{
    Matrix m;
    getmatrix(m);
    return m[3][k];
}

#define CHECK_TRANSLATION(x, y, z, what)                                   \
    CHECK(fabs(row3(0) - (x)) < 1e-5 && fabs(row3(1) - (y)) < 1e-5 &&      \
              fabs(row3(2) - (z)) < 1e-5,                                  \
          "%s: translation (%g, %g, %g), want (%g, %g, %g)", (what),       \
          row3(0), row3(1), row3(2), (double)(x), (double)(y), (double)(z))

static void makeobj_records_without_executing(void)
{
    long gid = object_window();
    Object obj = 101;
    makeobj(obj);
    CHECK(getopenobj() == obj, "getopenobj() = %ld", getopenobj());
    translate(3, 4, 0);
    cpack(0xff0000ffUL);
    rectfi(0, 0, 3, 3);
    shademodel(FLAT);
    closeobj();
    CHECK(getopenobj() == -1, "getopenobj() after closeobj = %ld",
          getopenobj());
    /* Nothing happened yet. */
    CHECK_TRANSLATION(0, 0, 0, "before callobj");
    CHECK(fx_count_not(0xff000000u) == 0, "%ld pixels drawn during makeobj",
          fx_count_not(0xff000000u));
    CHECK(getsm() == GOURAUD, "shademodel changed during makeobj");
    /* callobj does it all: the rectangle lands translated by (3,4). */
    callobj(obj);
    CHECK_TRANSLATION(3, 4, 0, "after callobj");
    CHECK(getsm() == FLAT, "shademodel not replayed");
    CHECK(fx_count_not(0xff000000u) == 16, "%ld pixels drawn, want 16",
          fx_count_not(0xff000000u));
    CHECK(fx_pixel(3, 4) == 0xff0000ffu && fx_pixel(6, 7) == 0xff0000ffu &&
              fx_pixel(2, 4) == 0xff000000u,
          "rectangle not at (3..6, 4..7): (3,4) %08x (6,7) %08x (2,4) %08x",
          fx_pixel(3, 4), fx_pixel(6, 7), fx_pixel(2, 4));
    delobj(obj);
    winclose(gid);
}

static void callobj_replays_at_call_time(void)
{
    long gid = object_window();
    Object step = 102, blob = 103;
    makeobj(step);
    translate(1, 0, 0);
    closeobj();
    callobj(step);
    callobj(step);
    CHECK_TRANSLATION(2, 0, 0, "an object with translate called twice");
    /* The matrix in force at call time applies to what it draws, and the
     * colour at call time is used unless the object sets one. */
    makeobj(blob);
    rectfi(0, 0, 1, 1);
    closeobj();
    loadmatrix(IDENTITY);
    cpack(0xff00ff00UL);
    callobj(blob);
    translate(10, 20, 0);
    cpack(0xffff0000UL);
    callobj(blob);
    CHECK(fx_pixel(0, 0) == 0xff00ff00u && fx_pixel(11, 21) == 0xffff0000u,
          "(0,0) %08x, want green; (11,21) %08x, want blue", fx_pixel(0, 0),
          fx_pixel(11, 21));
    CHECK(fx_count_not(0xff000000u) == 8, "%ld pixels drawn, want 8",
          fx_count_not(0xff000000u));
    delobj(step);
    delobj(blob);
    winclose(gid);
}

static void nested_objects_resolve_at_call_time(void)
{
    long gid = object_window();
    Object outer = 104, inner = 105;
    /* outer calls inner before inner exists. */
    makeobj(outer);
    translate(1, 0, 0);
    callobj(inner);
    translate(0, 0, 100);
    closeobj();
    makeobj(inner);
    translate(0, 10, 0);
    closeobj();
    callobj(outer);
    CHECK_TRANSLATION(1, 10, 100, "outer calling inner");
    /* Redefining inner changes what outer does next time. */
    makeobj(inner);
    translate(0, -30, 0);
    closeobj();
    loadmatrix(IDENTITY);
    callobj(outer);
    CHECK_TRANSLATION(1, -30, 100, "outer after inner was redefined");
    /* pushmatrix/popmatrix inside an object are replayed too. */
    makeobj(inner);
    pushmatrix();
    translate(5, 5, 5);
    popmatrix();
    scale(2, 2, 2);
    closeobj();
    loadmatrix(IDENTITY);
    callobj(inner);
    {
        Matrix m;
        getmatrix(m);
        CHECK(fabs(m[0][0] - 2) < 1e-6 && fabs(m[3][0]) < 1e-6,
              "push/translate/pop/scale replayed as m[0][0] %g, m[3][0] %g",
              m[0][0], m[3][0]);
    }
    delobj(outer);
    delobj(inner);
    winclose(gid);
}

static void delobj_isobj_genobj(void)
{
    long gid = object_window();
    Object a = genobj(), b;
    long before;
    CHECK(a > 0 && !isobj(a), "genobj() = %ld, isobj %ld", a, (long)isobj(a));
    makeobj(a);
    translate(1, 0, 0);
    closeobj();
    CHECK(isobj(a), "isobj(%ld) after makeobj/closeobj is false", a);
    b = genobj();
    CHECK(b > 0 && b != a && !isobj(b), "genobj() = %ld after %ld was made",
          b, a);
    delobj(a);
    CHECK(!isobj(a), "isobj(%ld) after delobj is true", a);
    /* Calling a deleted object warns once and does nothing. */
    fx_warn_begin();
    before = irisgl_warning_count();
    callobj(a);
    callobj(a);
    CHECK_TRANSLATION(0, 0, 0, "callobj of a deleted object");
    CHECK(fx_warn_lines() == 1 && strncmp(fx_warn_msg(0),
                                          "irisgl: callobj: ", 17) == 0,
          "%d warnings ('%s'), want one naming callobj", fx_warn_lines(),
          fx_warn_msg(0));
    CHECK(irisgl_warning_count() - before == 2, "count grew by %ld, want 2",
          irisgl_warning_count() - before);
    fx_warn_end();
    /* Deleting one object leaves the others alone. */
    makeobj(200);
    translate(0, 1, 0);
    closeobj();
    makeobj(201);
    translate(0, 0, 1);
    closeobj();
    delobj(200);
    CHECK(!isobj(200) && isobj(201), "delobj(200) took 201 along");
    callobj(201);
    CHECK_TRANSLATION(0, 0, 1, "the surviving object");
    delobj(201);
    winclose(gid);
}

static void genobj_names_are_unique(void)
{
    /* genobj(3G), 1987: "genobj generates unique 31-bit integer numbers"
     * and "genobj is not required to name an object": names generated
     * before any of them is made must still differ, as in the common
     * a = genobj(); b = genobj(); makeobj(a) ... makeobj(b) ... */
    Object a = genobj(), b = genobj(), c = genobj();
    CHECK(a > 0 && b > 0 && c > 0 && a != b && b != c && a != c,
          "three genobj() calls gave %ld, %ld, %ld", a, b, c);
    CHECK(!isobj(a) && !isobj(b) && !isobj(c), "genobj gave a name in use");
}

static void makeobj_replaces_an_existing_object(void)
{
    long gid = object_window();
    makeobj(106);
    translate(1, 0, 0);
    closeobj();
    makeobj(106);
    translate(0, 1, 0);
    closeobj();
    callobj(106);
    CHECK_TRANSLATION(0, 1, 0, "the second definition alone");
    /* An empty redefinition does nothing. */
    makeobj(106);
    closeobj();
    loadmatrix(IDENTITY);
    callobj(106);
    CHECK_TRANSLATION(0, 0, 0, "an emptied object");
    CHECK(isobj(106), "an empty object still exists");
    delobj(106);
    winclose(gid);
}

static void object_calling_itself_is_stopped(void)
{
    long gid = object_window();
    double x;
    makeobj(107);
    translate(1, 0, 0);
    callobj(107);
    closeobj();
    fx_warn_begin();
    callobj(107);
    x = row3(0);
    CHECK(fx_warn_lines() == 1 && strncmp(fx_warn_msg(0),
                                          "irisgl: callobj: ", 17) == 0,
          "%d warnings ('%s'), want one naming callobj", fx_warn_lines(),
          fx_warn_msg(0));
    /* It ran a finite number of times, at least once. */
    CHECK(x >= 1 && x <= 100000 && x == floor(x), "translated by %g", x);
    /* Once more: still bounded, no further line. */
    callobj(107);
    CHECK(fx_warn_lines() == 1, "%d warnings after a second call",
          fx_warn_lines());
    CHECK(fabs(row3(0) - 2 * x) < 1e-3, "second call translated to %g, "
          "want %g", row3(0), 2 * x);
    fx_warn_end();
    delobj(107);
    winclose(gid);
}

/* An object calling itself twice would be replayed 2^256 times if only
 * the depth were limited: the runaway call must come back, translated a
 * bounded number of times (the test would otherwise never end). */
static void object_calling_itself_twice_returns(void)
{
    long gid = object_window(), before;
    double x;
    makeobj(108);
    translate(1, 0, 0);
    callobj(108);
    callobj(108);
    closeobj();
    before = irisgl_warning_count();
    callobj(108);
    x = row3(0);
    /* (the line itself was printed by the previous case: same kind) */
    CHECK(irisgl_warning_count() == before + 1, "%ld warnings counted, want "
          "one", irisgl_warning_count() - before);
    CHECK(x >= 1 && x <= 1000, "translated by %g, want at most ~256", x);
    delobj(108);
    winclose(gid);
}

static void queries_are_not_recorded(void)
{
    long gid = object_window();
    Matrix m;
    Screencoord l, r, b, t;
    translate(7, 0, 0);
    makeobj(108);
    translate(1, 0, 0);
    shademodel(FLAT);
    /* Queries answer now, from the state as it is (the recorded calls
     * have not happened). */
    getmatrix(m);
    CHECK(fabs(m[3][0] - 7) < 1e-6, "getmatrix in makeobj: x %g, want 7",
          m[3][0]);
    CHECK(getsm() == GOURAUD, "getsm in makeobj sees the recorded FLAT");
    CHECK(getmmode() == MVIEWING, "getmmode in makeobj = %ld", getmmode());
    getviewport(&l, &r, &b, &t);
    CHECK(l == 0 && r == 31 && b == 0 && t == 31, "getviewport in makeobj");
    closeobj();
    /* Replaying the object executes only the two recorded calls. */
    loadmatrix(IDENTITY);
    callobj(108);
    getmatrix(m);
    CHECK(fabs(m[3][0] - 1) < 1e-6, "replay: x %g, want 1", m[3][0]);
    CHECK(getsm() == FLAT, "replay: shademodel not FLAT");
    delobj(108);
    winclose(gid);
}

static void lighting_calls_replayed(void)
{
    long gid = object_window();
    const float mat[] = { EMISSION, 0.25f, 0.5f, 0.75f, AMBIENT, 0, 0, 0,
                          DIFFUSE, 0, 0, 0, LMNULL };
    const float lm[] = { AMBIENT, 0, 0, 0, LMNULL };
    float n[3] = { 0, 0, 1 };
    /* lmdef and lmbind inside an object take effect at callobj time. */
    makeobj(109);
    lmdef(DEFMATERIAL, 901, 0, mat);
    lmdef(DEFLMODEL, 901, 0, lm);
    lmbind(MATERIAL, 901);
    lmbind(LMODEL, 901);
    closeobj();
    cpack(0xffffffffUL);
    n3f(n);
    rectfi(0, 0, 3, 3);
    CHECK(fx_pixel(1, 1) == 0xffffffffu, "unlit before callobj: %08x",
          fx_pixel(1, 1));
    callobj(109);
    n3f(n);
    rectfi(10, 10, 13, 13);
    CHECK_RGB(fx_pixel(11, 11), 0.25, 0.5, 0.75);
    delobj(109);
    winclose(gid);
}

int main(void)
{
    TEST_RUN(makeobj_records_without_executing);
    TEST_RUN(callobj_replays_at_call_time);
    TEST_RUN(nested_objects_resolve_at_call_time);
    TEST_RUN(delobj_isobj_genobj);
    TEST_RUN(genobj_names_are_unique);
    TEST_RUN(makeobj_replaces_an_existing_object);
    TEST_RUN(object_calling_itself_is_stopped);
    TEST_RUN(object_calling_itself_twice_returns);
    TEST_RUN(queries_are_not_recorded);
    TEST_RUN(lighting_calls_replayed);
    return test_finish();
}
