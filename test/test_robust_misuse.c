/* SPDX-License-Identifier: MIT */
/*
 * test_robust_misuse.c - never crash, never write out of bounds, whatever
 * the program does (docs/design.md, "Errors"): calls before winopen, misused
 * calls and unknown tokens (one warning each, naming the call, then
 * ignored), NaN, infinities, 1e30, w <= 0, huge viewports, huge and
 * degenerate polygons, lines and points, and a fixed-seed fuzz loop of
 * random primitives and state changes.  Run it under `make test SANITIZE=1`
 * for the out-of-bounds half; without the sanitizer a canary window checks
 * that nothing else was written.
 *
 * The library reports each kind of warning once per process; every case
 * runs in its own child process (forked from a parent that opened no
 * window), so each starts with no kind reported yet, and a case that
 * crashes or hangs fails on its own instead of taking the rest along.
 *
 * This program: calls before winopen, misused calls and unknown tokens,
 * the matrix stack.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include "robust_help.h"

/* "irisgl: <name>: " appears in exactly one collected warning. */
static int named_once(const char *name)
{
    char key[96];
    snprintf(key, sizeof key, "irisgl: %s: ", name);
    return fx_warn_find(key) == 1;
}

/* ---- before winopen ----------------------------------------------------------- */

static void before_winopen(void)
{
    static const char *const names[] = {
        "bgnpolygon", "v3f", "endpolygon", "pmv", "pdr", "pclos", "rectf",
        "polf", "clear", "zclear", "czclear", "cpack", "c3f", "RGBcolor",
        "color", "zbuffer", "shademodel", "zfunction", "backface",
        "frontface", "perspective", "ortho2", "translate", "rotate",
        "pushmatrix", "popmatrix", "loadmatrix", "mmode", "lmbind",
        "swapbuffers", "gconfig", "RGBmode", "doublebuffer", "lrectread",
        "lrectwrite", "readsource", "viewport", "scrmask", "getsize",
        "bgnline", "bgntmesh", "n3f", "draw", "pnt", "lsetdepth",
        "blendfunction", "frontbuffer",
    };
    enum { NNAMES = sizeof names / sizeof names[0] };
    const float v[3] = { 1, 2, 3 }, col[3] = { 1, 0, 0 };
    const float polyv[3][3] = { { 0, 0, 0 }, { 5, 0, 0 }, { 0, 5, 0 } };
    Matrix m = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 },
                 { 0, 0, 0, 1 } };
    unsigned long px[4] = { 0 };
    long before = irisgl_warning_count(), x = -1, y = -1;
    char missing[1024] = "";
    fx_warn_begin();
    CHECK(winget() == 0, "no window yet");
    for (int rep = 0; rep < 2; rep++) {
        bgnpolygon();
        v3f(v);
        endpolygon();
        pmv(0, 0, 0);
        pdr(1, 0, 0);
        pclos();
        rectf(0, 0, 5, 5);
        polf(3, polyv);
        clear();
        zclear();
        czclear(0, 0);
        cpack(0xffffffff);
        c3f(col);
        RGBcolor(1, 2, 3);
        color(3);
        zbuffer(TRUE);
        shademodel(FLAT);
        zfunction(ZF_LESS);
        backface(TRUE);
        frontface(TRUE);
        perspective(450, 1, 1, 10);
        ortho2(0, 1, 0, 1);
        translate(1, 2, 3);
        rotate(900, 'x');
        pushmatrix();
        popmatrix();
        loadmatrix(m);
        mmode(MVIEWING);
        lmbind(MATERIAL, 1);
        swapbuffers();
        gconfig();
        RGBmode();
        doublebuffer();
        lrectread(0, 0, 1, 1, px);
        lrectwrite(0, 0, 1, 1, px);
        readsource(SRC_FRONT);
        viewport(0, 10, 0, 10);
        scrmask(0, 10, 0, 10);
        getsize(&x, &y);
        bgnline();
        bgntmesh();
        n3f(v);
        draw(1, 1, 1);
        pnt(1, 1, 1);
        lsetdepth(0, 100);
        blendfunction(BF_ONE, BF_ZERO);
        frontbuffer(TRUE);
    }
    fx_warn_end();
    for (int i = 0; i < NNAMES; i++)
        if (!named_once(names[i]) && strlen(missing) + 40 < sizeof missing) {
            strcat(missing, " ");
            strcat(missing, names[i]);
        }
    CHECK(missing[0] == 0, "before winopen, no single warning naming:%s",
          missing);
    CHECK(x == 0 && y == 0, "getsize without a window gives 0 0 (%ld %ld)", x,
          y);
    CHECK(lrectread(0, 0, 1, 1, px) == 0, "lrectread without a window reads "
          "nothing");
    CHECK(irisgl_warning_count() - before >= 2 * NNAMES,
          "repeats are still counted (%ld for %d calls)",
          irisgl_warning_count() - before, 2 * NNAMES);
    /* one line per kind: no message twice */
    {
        const char *p = fx_warn_text();
        int dup = 0;
        while (*p) {
            const char *e = strchr(p, '\n');
            char line[512];
            size_t n = e ? (size_t)(e - p) : strlen(p);
            if (n >= sizeof line)
                n = sizeof line - 1;
            memcpy(line, p, n);
            line[n] = 0;
            if (fx_warn_find(line) != 1)
                dup++;
            p += n + (e ? 1 : 0);
        }
        CHECK(dup == 0, "%d warnings printed more than once", dup);
    }
    if (missing[0])
        test_note("warnings seen:\n%s", fx_warn_text());
}

/* ---- misuse: one warning naming the call, then ignored ------------------------ */

struct misuse_result {
    int messages;
    long counted;
};

/* Runs f three times, collecting warnings. */
static struct misuse_result thrice(void (*f)(void))
{
    struct misuse_result r;
    long before = irisgl_warning_count();
    fx_warn_begin();
    f();
    f();
    f();
    fx_warn_end();
    r.messages = fx_warn_lines();
    r.counted = irisgl_warning_count() - before;
    return r;
}

#define EXPECT_ONE(fn, name)                                                \
    do {                                                                    \
        struct misuse_result r_ = thrice(fn);                               \
        CHECK(r_.messages == 1 && named_once(name),                         \
              "%s: want one warning naming %s, got %d:\n%s", #fn, name,     \
              r_.messages, fx_warn_text());                                  \
        CHECK(r_.counted == 3, "%s: three calls must count three warnings " \
              "(%ld)", #fn, r_.counted);                                    \
    } while (0)

static void m_vertex_outside(void) { fx_vtx4(5, 5, 0, 1); }
static void m_pdr_no_pmv(void) { pdr(10, 10, 0); }
static void m_pclos_no_pmv(void) { pclos(); }
static void m_endpolygon_alone(void) { endpolygon(); }
static void m_popmatrix_empty(void) { popmatrix(); }
static void m_lmbind_undefined(void) { lmbind(MATERIAL, 42); }
static void m_mmode_bad(void) { mmode(99); }
static void m_shademodel_bad(void) { shademodel(7); }
static void m_zfunction_bad(void) { zfunction(42); }
static void m_blend_bad(void) { blendfunction(99, BF_ZERO); }
static void m_readsource_bad(void) { readsource(99); }
static void m_lmbind_target_bad(void) { lmbind(9999, 1); }
static void m_lmcolor_bad(void) { lmcolor(99); }
static void m_rotate_bad(void) { rotate(100, 'q'); }
static void m_perspective_bad(void) { perspective(0, 1, 1, 10); }
static void m_callobj_missing(void) { callobj(123456); }
static void m_closeobj_alone(void) { closeobj(); }
static void m_popviewport_empty(void) { popviewport(); }
static void m_swaptmesh_outside(void) { swaptmesh(); }
static void m_winset_missing(void) { winset(9999); }
static void m_linewidth_bad(void) { linewidth(0); }
static void m_lmdef_bad(void)
{
    const float p[] = { 0 };
    lmdef(77, 1, 1, p);
}

static void misuse_one_warning_each(void)
{
    long gid = fx_window(32, 32, 0);
    Matrix before, after;
    EXPECT_ONE(m_vertex_outside, "v3f");
    EXPECT_ONE(m_pdr_no_pmv, "pdr");
    EXPECT_ONE(m_pclos_no_pmv, "pclos");
    EXPECT_ONE(m_endpolygon_alone, "endpolygon");
    CHECK(fx_drawn() == 0, "the misused calls drew nothing (%ld)", fx_drawn());
    getmatrix(before);
    EXPECT_ONE(m_popmatrix_empty, "popmatrix");
    getmatrix(after);
    CHECK(!memcmp(before, after, sizeof before), "popmatrix on an empty "
          "stack leaves the matrix");
    EXPECT_ONE(m_lmbind_undefined, "lmbind");
    EXPECT_ONE(m_mmode_bad, "mmode");
    CHECK(getmmode() == MSINGLE, "mmode(99) ignored");
    EXPECT_ONE(m_shademodel_bad, "shademodel");
    CHECK(getsm() == GOURAUD, "shademodel(7) ignored");
    EXPECT_ONE(m_zfunction_bad, "zfunction");
    EXPECT_ONE(m_blend_bad, "blendfunction");
    EXPECT_ONE(m_readsource_bad, "readsource");
    EXPECT_ONE(m_lmbind_target_bad, "lmbind");
    EXPECT_ONE(m_lmcolor_bad, "lmcolor");
    EXPECT_ONE(m_lmdef_bad, "lmdef");
    EXPECT_ONE(m_rotate_bad, "rotate");
    EXPECT_ONE(m_perspective_bad, "perspective");
    EXPECT_ONE(m_callobj_missing, "callobj");
    EXPECT_ONE(m_closeobj_alone, "closeobj");
    EXPECT_ONE(m_popviewport_empty, "popviewport");
    EXPECT_ONE(m_swaptmesh_outside, "swaptmesh");
    EXPECT_ONE(m_winset_missing, "winset");
    CHECK(winget() == gid, "winset(9999) keeps the current window");
    EXPECT_ONE(m_linewidth_bad, "linewidth");
    CHECK(getlwidth() == 1, "linewidth(0) ignored");
    /* The ignored calls left a working state: this still draws. */
    rb_blank();
    rectfi(2, 2, 5, 5);
    CHECK(fx_drawn() == 16, "after the misuse rectfi still draws 4x4 (%ld)",
          fx_drawn());
    winclose(gid);
}

static void matrix_stack_overflow(void)
{
    long gid = fx_window(16, 16, 0);
    Matrix m0, m1;
    long before = irisgl_warning_count();
    int msgs;
    translate(1, 2, 3);
    getmatrix(m0);
    fx_warn_begin();
    /* MATRIXSTACKDEPTH 32: 31 pushes fit on top of the first entry */
    for (int i = 0; i < MATRIXSTACKDEPTH + 3; i++) {
        pushmatrix();
        translate(1, 0, 0);
    }
    msgs = fx_warn_lines();
    CHECK(msgs == 1 && named_once("pushmatrix"), "overflow: one warning "
          "naming pushmatrix (%d):\n%s", msgs, fx_warn_text());
    CHECK(irisgl_warning_count() - before == 4, "four pushes too many "
          "counted (%ld)", irisgl_warning_count() - before);
    for (int i = 0; i < MATRIXSTACKDEPTH - 1; i++)
        popmatrix();
    fx_warn_end();
    getmatrix(m1);
    CHECK(!memcmp(m0, m1, sizeof m0), "after the overflow the 31 pops are "
          "back at the first matrix");
    CHECK(fx_warn_lines() == 1, "the 31 pops that fit do not warn");
    /* and the viewport stack (VPSTACKDEPTH 8) */
    fx_warn_begin();
    for (int i = 0; i < VPSTACKDEPTH + 2; i++)
        pushviewport();
    fx_warn_end();
    CHECK(fx_warn_lines() == 1 && named_once("pushviewport"), "viewport "
          "stack overflow: one warning (%d)", fx_warn_lines());
    winclose(gid);
}

int main(void)
{
    CHILD_RUN(before_winopen);
    CHILD_RUN(misuse_one_warning_each);
    CHILD_RUN(matrix_stack_overflow);
    return test_finish() || rb_any_child_failed;
}
