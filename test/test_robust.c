/* SPDX-License-Identifier: MIT */
/*
 * test_robust.c - never crash, never write out of bounds, whatever the
 * program does (docs/design.md, "Errors"): calls before winopen, misused
 * calls and unknown tokens (one warning each, naming the call, then
 * ignored), NaN, infinities, 1e30, w <= 0, huge viewports, huge and
 * degenerate polygons, lines and points, and a fixed-seed fuzz loop of
 * random primitives and state changes.  Run it under `make test SANITIZE=1` for
 * the out-of-bounds half; without the sanitizer a canary window checks
 * that nothing else was written.
 *
 * The library reports each kind of warning once per process; every case
 * runs in its own child process (forked from a parent that opened no
 * window), so each starts with no kind reported yet, and a case that
 * crashes or hangs fails on its own instead of taking the rest along.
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

static const double PI = 3.14159265358979323846;

static void vtx2(double x, double y)
{
    float v[2] = { (float)x, (float)y };
    v2f(v);
}

static void vtx4(double x, double y, double z, double w)
{
    float v[4] = { (float)x, (float)y, (float)z, (float)w };
    v4f(v);
}

static void blank(void)
{
    cpack(0);
    clear();
    zclear();
    cpack(0xffffffff);
}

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

static void m_vertex_outside(void) { vtx4(5, 5, 0, 1); }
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
    blank();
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

/* ---- extreme coordinates --------------------------------------------------------- */

static void tri(double ax, double ay, double bx, double by, double cx,
                double cy)
{
    bgnpolygon();
    vtx2(ax, ay);
    vtx2(bx, by);
    vtx2(cx, cy);
    endpolygon();
}

static void nan_inf_huge_vertices(void)
{
    const double bad[] = { NAN, INFINITY, -INFINITY };
    long gid = fx_window(64, 48, 0);
    fx_warn_begin();
    for (int b = 0; b < 3; b++)
        for (int pos = 0; pos < 6; pos++) {
            double c[6] = { 10, 10, 50, 12, 30, 40 };
            c[pos] = bad[b];
            blank();
            tri(c[0], c[1], c[2], c[3], c[4], c[5]);
            CHECK(fx_drawn() == 0, "a triangle with %g in coordinate %d is "
                  "dropped (%ld pixels)", bad[b], pos, fx_drawn());
            blank();
            bgnline();
            vtx2(c[0], c[1]);
            vtx2(c[2], c[3]);
            vtx2(c[4], c[5]);
            endline();
            bgnpoint();
            vtx2(c[pos & ~1], c[pos | 1]);
            endpoint();
            pnt2(c[pos & ~1], c[pos | 1]);
            CHECK(fx_drawn() <= 64, "lines/points with %g: only the finite "
                  "segment (%ld)", bad[b], fx_drawn());
        }
    /* w = NaN, w = inf */
    blank();
    bgnpolygon();
    vtx4(10, 10, 0, 1);
    vtx4(50, 10, 0, NAN);
    vtx4(30, 40, 0, 1);
    endpolygon();
    bgnpolygon();
    vtx4(10, 10, 0, INFINITY);
    vtx4(50, 10, 0, 1);
    vtx4(30, 40, 0, 1);
    endpolygon();
    CHECK(fx_drawn() == 0, "w = NaN or inf: dropped (%ld)", fx_drawn());
    /* (0,0) (1e30,0) (0,1e30): everything from the centre of pixel
     * (0,0) up and right - the whole window (its left and bottom edges
     * lie on centres and are in). */
    blank();
    tri(0, 0, 1e30, 0, 0, 1e30);
    CHECK(fx_drawn() == 64 * 48, "1e30 triangle covers the window: %ld",
          fx_drawn());
    blank();
    tri(0, 0, -1e30, 0, 0, -1e30);
    CHECK(fx_drawn() == 0, "-1e30 triangle is below and left: %ld", fx_drawn());
    blank();
    tri(-1e30, -1e30, 1e30, -1e30, 0, 1e30);
    CHECK(fx_drawn() == 64 * 48, "+-1e30 triangle covers the window: %ld",
          fx_drawn());
    blank();
    tri(1e38, 1e38, -1e38, 1e38, 0, -1e38);
    CHECK(fx_drawn() == 64 * 48, "+-1e38 triangle covers the window: %ld",
          fx_drawn());
    /* lines: (0,0)-(1e30,1e30) is the diagonal, (-1e30,5)-(1e30,5) a row */
    blank();
    fx_line2(0, 0, 1e30, 1e30);
    {
        long diag = 0;
        for (int k = 0; k < 48; k++)
            diag += fx_draw_pixels()[k * 64 + k] != 0;
        CHECK(diag == 48 && fx_drawn() == 48, "1e30 diagonal: %ld on it, %ld "
              "drawn", diag, fx_drawn());
    }
    blank();
    fx_line2(-1e30, 5, 1e30, 5);
    {
        long row = 0;
        for (int x = 0; x < 64; x++)
            row += fx_draw_pixels()[5 * 64 + x] != 0;
        CHECK(row == 64 && fx_drawn() == 64, "1e30 horizontal line: row 5 "
              "(%ld, %ld drawn)", row, fx_drawn());
    }
    blank();
    pnt2(1e30f, 5);
    pnt2(-1e30f, 5);
    pnt2(5, 1e30f);
    CHECK(fx_drawn() == 0, "points at 1e30 draw nothing");
    /* transforms that overflow to infinity */
    blank();
    pushmatrix();
    scale(1e30f, 1e30f, 1);
    tri(1e10, 1e10, 2e10, 1e10, 1e10, 2e10);
    tri(0.1, 0.1, 0.2, 0.1, 0.1, 0.2);
    popmatrix();
    /* Every vertex lands at 1e29 or more (or overflows to infinity):
     * both triangles lie wholly off the window. */
    CHECK(fx_drawn() == 0, "overflowing transforms drew %ld pixels",
          fx_drawn());
    fx_warn_end();
    winclose(gid);
}

static void w_zero_and_negative(void)
{
    long gid = fx_window(64, 48, 0);
    fx_rng r;
    fx_seed(&r, 41);
    /* random mixtures of w > 0, w = 0, w < 0 (the clipper keeps only the
     * w > 0 side); nothing may be drawn outside the window */
    for (int k = 0; k < 300; k++) {
        int n = 3 + (int)fx_below(&r, 6);
        blank();
        bgnpolygon();
        for (int i = 0; i < n; i++) {
            double w = fx_below(&r, 3) == 0 ? 0 : fx_uniform(&r, -2, 2);
            vtx4(fx_uniform(&r, -100, 200) * w, fx_uniform(&r, -100, 200) * w,
                 fx_uniform(&r, -2, 2), w);
        }
        endpolygon();
        bgnline();
        vtx4(fx_uniform(&r, -100, 200), 3, 0, fx_uniform(&r, -1, 1));
        vtx4(fx_uniform(&r, -100, 200), 9, 0, fx_uniform(&r, -1, 1));
        endline();
    }
    /* a triangle with one vertex at w = 0 under perspective */
    perspective(600, 64.0f / 48, 0.1f, 100);
    blank();
    bgnpolygon();
    vtx4(-1, -1, -5, 1);
    vtx4(1, -1, -5, 1);
    vtx4(0, 1, -1, 0);
    endpolygon();
    CHECK(fx_drawn() > 0 && fx_drawn() <= 64 * 48, "w = 0 vertex under "
          "perspective: %ld pixels", fx_drawn());
    winclose(gid);
}

static void huge_viewports(void)
{
    long gid = fx_window(64, 48, 0);
    const short vps[][4] = {
        { -32768, 32767, -32768, 32767 },
        { 32767, -32768, 32767, -32768 },       /* reflected */
        { -32768, -30000, -32768, -30000 },     /* far off the window */
        { 30000, 32767, 30000, 32767 },
        { 10, 10, 20, 20 },                     /* one pixel wide */
        { 20, 10, 10, 20 },
    };
    /* What the full-window quad must cover: the viewport's pixels inside
     * the window (viewport(3G): left..right x bottom..top, either way
     * round). */
    const long want_fill[] = {64 * 48, 64 * 48, 0, 0, 1, 11 * 11};
    for (int k = 0; k < 6; k++) {
        int lo_x = vps[k][0] < vps[k][1] ? vps[k][0] : vps[k][1];
        int hi_x = vps[k][0] < vps[k][1] ? vps[k][1] : vps[k][0];
        int lo_y = vps[k][2] < vps[k][3] ? vps[k][2] : vps[k][3];
        int hi_y = vps[k][2] < vps[k][3] ? vps[k][3] : vps[k][2];
        long outside = 0;
        viewport(vps[k][0], vps[k][1], vps[k][2], vps[k][3]);
        scrmask(0, 63, 0, 47);
        blank();
        tri(-0.5, -0.5, 63.5, -0.5, 63.5, 47.5);
        tri(-0.5, -0.5, 63.5, 47.5, -0.5, 47.5);
        rectfi(0, 0, 63, 47);
        CHECK(fx_drawn() == want_fill[k], "viewport %d: the quad covers %ld "
              "pixels, want %ld", k, fx_drawn(), want_fill[k]);
        linewidth(5);
        fx_line2(-0.5, -0.5, 63.5, 47.5);
        linewidth(1);
        pnt2(32, 24);
        /* The 5-wide line may stand out of the viewport by its half
         * width (2) and an end pixel, no more. */
        for (int y = 0; y < 48; y++)
            for (int x = 0; x < 64; x++)
                outside += fx_draw_pixels()[y * 64 + x] != 0 &&
                           (x < lo_x - 3 || x > hi_x + 3 || y < lo_y - 3 ||
                            y > hi_y + 3);
        CHECK(outside == 0, "viewport %d: %ld pixels far outside it", k,
              outside);
        if (k == 0) {
            /* the window is a small part of the viewport's middle: the
             * full-NDC quad covers it all */
            CHECK(fx_drawn() == 64 * 48, "huge viewport: the window is "
                  "covered (%ld)", fx_drawn());
        }
        if (k == 2 || k == 3)
            CHECK(fx_drawn() == 0, "viewport %d off the window: nothing "
                  "(%ld)", k, fx_drawn());
    }
    /* the screen mask beyond the window */
    viewport(0, 63, 0, 47);
    scrmask(-32768, 32767, -32768, 32767);
    blank();
    rectfi(-100, -100, 200, 200);
    CHECK(fx_drawn() == 64 * 48, "a huge screen mask is cut to the window");
    blank();
    scrmask(100, 200, 100, 200);
    rectfi(-100, -100, 200, 200);
    CHECK(fx_drawn() == 0, "a screen mask off the window draws nothing");
    winclose(gid);
}

static void huge_and_degenerate_polygons(void)
{
    enum { N = 100000 };
    static float pts[N][2];
    long gid = fx_window(64, 48, 0);
    long single;
    fx_rng r;
    fx_seed(&r, 42);
    /* degenerate ones draw nothing and do not crash */
    blank();
    for (int k = 0; k < 200; k++) {
        /* integer points and quarter steps: exactly collinear */
        int n = (int)fx_below(&r, 6);
        double x = (double)fx_below(&r, 64), y = (double)fx_below(&r, 48);
        double dx = (double)(fx_below(&r, 61) - 30);
        double dy = (double)(fx_below(&r, 61) - 30);
        bgnpolygon();
        for (int i = 0; i < n; i++) {
            double t = fx_below(&r, 5) / 4.0;
            vtx2(k & 1 ? x : x + t * dx, k & 1 ? y : y + t * dy);
        }
        endpolygon();
    }
    CHECK(fx_drawn() == 0, "collinear and coincident polygons: %ld pixels",
          fx_drawn());
    /* a 10,000-vertex random polygon, clipped */
    blank();
    bgnpolygon();
    for (int i = 0; i < 10000; i++)
        vtx2(fx_uniform(&r, -20, 84), fx_uniform(&r, -20, 68));
    endpolygon();
    CHECK(fx_drawn() > 0, "10,000 random vertices draw something");
    /* A circle traced once, then 5 times over the same 20,000 vertices
     * (100,000 in all): even-odd, 5 coincident windings = 1.  Traced 4
     * times (80,000): nothing. */
    for (int i = 0; i < N; i++) {
        double a = 2 * PI * (i % 20000) / 20000;
        pts[i][0] = (float)fx_grid(31.7 + 20 * cos(a));
        pts[i][1] = (float)fx_grid(23.2 + 20 * sin(a));
    }
    fx_count_begin();
    bgnpolygon();
    for (int i = 0; i < 20000; i++)
        v2f(pts[i]);
    endpolygon();
    single = fx_drawn();
    {
        unsigned *once = malloc(sizeof *once * 64 * 48);
        long diff = 0;
        memcpy(once, fx_draw_pixels(), sizeof *once * 64 * 48);
        fx_count_begin();
        bgnpolygon();
        for (int i = 0; i < N; i++)
            v2f(pts[i]);
        endpolygon();
        for (int i = 0; i < 64 * 48; i++)
            diff += fx_draw_pixels()[i] != once[i];
        CHECK(single > 1000 && diff == 0, "100,000 vertices, 5 windings: "
              "the single circle (%ld pixels differ)", diff);
        free(once);
    }
    fx_count_begin();
    bgnpolygon();
    for (int i = 0; i < 80000; i++)
        v2f(pts[i]);
    endpolygon();
    CHECK(fx_drawn() == 0, "80,000 vertices, 4 windings: even, nothing (%ld)",
          fx_drawn());
    fx_count_end();
    /* a 100,000-vertex self-intersecting random walk */
    {
        double x = 32, y = 24;
        blank();
        bgnpolygon();
        for (int i = 0; i < N; i++) {
            x += fx_uniform(&r, -3, 3);
            y += fx_uniform(&r, -3, 3);
            x = x < -10 ? -10 : x > 74 ? 74 : x;
            y = y < -10 ? -10 : y > 58 ? 58 : y;
            vtx2(x, y);
        }
        endpolygon();
        CHECK(fx_drawn() > 0 && fx_drawn() <= 64 * 48, "100,000-vertex random "
              "walk: %ld pixels", fx_drawn());
    }
    /* polf and old-style polygons of 10,000 vertices */
    {
        static float fp[10000][3];
        for (int i = 0; i < 10000; i++) {
            double a = 2 * PI * i / 10000;
            fp[i][0] = (float)(30 + 15 * cos(a));
            fp[i][1] = (float)(24 + 15 * sin(a));
            fp[i][2] = 0;
        }
        blank();
        polf(10000, fp);
        CHECK(fx_drawn() > 600, "polf with 10,000 vertices (%ld)", fx_drawn());
        blank();
        poly(10000, fp);
        CHECK(fx_drawn() > 60, "poly with 10,000 vertices (%ld)", fx_drawn());
    }
    winclose(gid);
}

static void far_off_screen(void)
{
    long gid = fx_window(64, 48, 0);
    const double off[4][2] = { { 1e9, 0 }, { -1e9, 0 }, { 0, 1e9 },
                               { 0, -1e9 } };
    for (int k = 0; k < 4; k++) {
        double ox = off[k][0], oy = off[k][1];
        blank();
        tri(ox + 10, oy + 10, ox + 50, oy + 10, ox + 30, oy + 40);
        tri(ox - 1e6, oy - 1e6, ox + 1e6, oy - 1e6, ox, oy + 1e6);
        fx_line2(ox, oy, ox + 60, oy + 40);
        pnt2((float)ox, (float)oy);
        rectf((float)(ox - 5), (float)(oy - 5), (float)(ox + 5),
              (float)(oy + 5));
        CHECK(fx_drawn() == 0, "1e9 off-screen (%g, %g): %ld pixels", ox, oy,
              fx_drawn());
        /* the same through a translation */
        pushmatrix();
        translate((float)ox, (float)oy, 0);
        tri(10, 10, 50, 10, 30, 40);
        popmatrix();
        CHECK(fx_drawn() == 0, "translated 1e9 off-screen: %ld pixels",
              fx_drawn());
    }
    winclose(gid);
}

static void lines_and_points_extreme(void)
{
    long gid = fx_window(64, 48, 0);
    const double vals[] = { 0, 10, -10, 63, 1e30, -1e30, 1e9, NAN, INFINITY,
                            -INFINITY, 1e-30, 47.5 };
    enum { NV = sizeof vals / sizeof vals[0] };
    for (int w = 1; w <= 255; w += 127) {
        linewidth((short)w);
        unsigned *all = NULL, *finite = NULL;
        long differ = 0;
        /* Everything, then only the primitives whose coordinates are all
         * finite: a NaN or infinite end must draw nothing at all. */
        for (int pass = 0; pass < 2; pass++) {
            blank();
            for (int a = 0; a < NV; a++)
                for (int b = 0; b < NV; b++) {
                    double c = vals[(a + b) % NV], d = vals[(a + 3) % NV];
                    int ab = isfinite(vals[a]) && isfinite(vals[b]);
                    if (!pass || (ab && isfinite(c)))
                        fx_line2(vals[a], vals[b], vals[b], c);
                    if (!pass || (ab && isfinite(d))) {
                        move2((float)vals[a], (float)vals[b]);
                        draw2((float)d, (float)vals[b]);
                    }
                    if (!pass || ab)
                        pnt2((float)vals[a], (float)vals[b]);
                }
            if (pass)
                finite = fx_copy_pixels();
            else
                all = fx_copy_pixels();
        }
        for (int i = 0; all && finite && i < 64 * 48; i++)
            differ += all[i] != finite[i];
        CHECK(differ == 0, "linewidth %d: the non-finite primitives changed "
              "%ld pixels", w, differ);
        CHECK(fx_drawn() > 0, "linewidth %d: the finite ones drew nothing", w);
        free(all);
        free(finite);
    }
    linewidth(1);
    /* a wide line along the border stays inside */
    linewidth(9);
    blank();
    fx_line2(0, 0, 63, 0);
    {
        long rows = 0;
        for (int y = 0; y < 48; y++)
            rows += fx_draw_pixels()[y * 64 + 30] != 0;
        CHECK(rows == 5, "a 9-wide line on row 0 keeps rows 0..4 (%ld)",
              rows);
    }
    linewidth(1);
    winclose(gid);
}

/* ---- lines that must return ---------------------------------------------------- */

/* A line from w = 1e17 to a point at infinity (w = 0), through the
 * identity matrix: the clipper leaves the w = 0 end, 1/w makes the
 * window coordinates NaN. */
static void line_to_w0_returns(void)
{
    Matrix id = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 },
                  { 0, 0, 0, 1 } };
    const float a[4] = { 0, 0, 0, 1e17f }, b[4] = { 0, 0, 0, 0 };
    const float c[4] = { 0, 0, 0, -1 };
    fx_window(16, 16, 0);
    loadmatrix(id);
    bgnline();
    v4f(a);
    v4f(b);
    endline();
    bgnline();
    v4f(a);
    v4f(c);
    endline();
    /* Every point of both lines is the origin in normalized coordinates
     * (x = y = 0, whatever w): at most the window's centre pixel. */
    CHECK(fx_drawn() == 0 || (fx_drawn() == 1 && fx_draw_pixels()[8 * 16 + 8]),
          "the lines drew %ld pixels, not just the centre", fx_drawn());
}

/* NaN window coordinates straight into the line rasterizer. */
static void raster_nan_line_returns(void)
{
    fx_target pt;
    struct igl_raster_mode m;
    const float p0[2] = { 5.5f, 5.5f }, p1[2] = { NAN, NAN };
    const float p2[2] = { INFINITY, 3.5f };
    const float c[4] = { 1, 1, 1, 1 };
    long n = 0;
    fx_target_init(&pt, 16, 16);
    memset(&m, 0, sizeof m);
    m.blend_src = BF_ONE;
    m.blend_dst = BF_ZERO;
    igl_raster_line(&pt.t, &m, p0, 0, c, p1, 0, c, 1);
    igl_raster_line(&pt.t, &m, p1, 0, c, p0, 0, c, 3);
    igl_raster_line(&pt.t, &m, p0, 0, c, p2, 0, c, 1);
    igl_raster_point(&pt.t, &m, p1, 0, c);
    for (int i = 0; i < 16 * 16; i++)
        n += pt.color[i] != 0;
    CHECK(n <= 16 + 16 * 3, "NaN lines draw at most their finite part (%ld)",
          n);
    fx_target_free(&pt);
}

/* ---- fuzz ---------------------------------------------------------------------------- */

static double fuzz_coord(fx_rng *r)
{
    switch (fx_below(r, 16)) {
    case 0: return NAN;
    case 1: return INFINITY;
    case 2: return -INFINITY;
    case 3: return fx_below(r, 2) ? 1e30 : -1e30;
    case 4: return fx_below(r, 2) ? 1e9 : -1e9;
    case 5: return fx_uniform(r, -1e6, 1e6);
    case 6: return 0;
    case 7: return fx_below(r, 64) + 0.5;
    default: return fx_uniform(r, -40, 110);
    }
}

static double fuzz_w(fx_rng *r)
{
    switch (fx_below(r, 10)) {
    case 0: return 0;
    case 1: return -fx_uniform(r, 0, 3);
    case 2: return 1e-30;
    case 3: return fx_uniform(r, 0, 1e-3);
    case 4: return fuzz_coord(r);
    default: return 1;
    }
}

/* Coordinates for lines: NaN and infinities (dropped whole), the rest
 * within 1e6.  Lines with larger magnitudes, or through extreme
 * matrices, can hang the library (see clip_huge_w_line in
 * test_clip.c), so the fuzz keeps them out of line primitives. */
static int lines_safe;

static double fuzz_line_coord(fx_rng *r)
{
    double v = fuzz_coord(r);
    return isfinite(v) && fabs(v) > 1e6 ? fx_uniform(r, -1e6, 1e6) : v;
}

static double fuzz_any(fx_rng *r)
{
    return lines_safe ? fuzz_line_coord(r) : fuzz_coord(r);
}

static double fuzz_line_w(fx_rng *r)
{
    double w = fuzz_w(r);
    return isfinite(w) && fabs(w) > 1e6 ? 1.0 : w;
}

static void fuzz_vertex(fx_rng *r)
{
    float v[4] = { (float)fuzz_any(r), (float)fuzz_any(r),
                   (float)(fx_below(r, 4) ? fx_uniform(r, -1, 1)
                                          : fuzz_any(r)),
                   (float)(lines_safe ? fuzz_line_w(r) : fuzz_w(r)) };
    if (fx_below(r, 8) == 0) {
        float n[3] = { (float)fx_uniform(r, -1, 1), (float)fuzz_coord(r),
                       (float)fx_uniform(r, -1, 1) };
        n3f(n);
    }
    if (fx_below(r, 4) == 0)
        cpack((unsigned long)fx_next(r) & 0xffffffffUL);
    if (fx_below(r, 3) == 0)
        v4f(v);
    else
        v3f(v);
}

static void fuzz_state(fx_rng *r, long *objects)
{
    Matrix m;
    switch (fx_below(r, 34)) {
    case 0: shademodel(fx_below(r, 3)); break;
    case 1: zbuffer(fx_below(r, 2)); break;
    case 2: zfunction(fx_below(r, 10)); break;
    case 3: zwritemask(fx_below(r, 2) ? 0 : 0xffffff); break;
    case 4:
        lsetdepth((long)fx_uniform(r, -1e7, 1e7), (long)fx_uniform(r, -1e7, 1e7));
        break;
    case 5: backface(fx_below(r, 2)); break;
    case 6: frontface(fx_below(r, 4) == 0); break;
    case 7: blendfunction(fx_below(r, 9), fx_below(r, 9)); break;
    case 8: {
        /* mostly near the window, sometimes huge or reflected */
        int huge = fx_below(r, 8) == 0;
        long span = huge ? 65535 : 200;
        long lo = huge ? -32768 : -70;
        viewport((Screencoord)(lo + fx_below(r, span)),
                 (Screencoord)(lo + fx_below(r, span)),
                 (Screencoord)(lo + fx_below(r, span)),
                 (Screencoord)(lo + fx_below(r, span)));
        break;
    }
    case 9:
        scrmask((Screencoord)(fx_below(r, 140) - 40),
                (Screencoord)(fx_below(r, 140) - 40),
                (Screencoord)(fx_below(r, 140) - 40),
                (Screencoord)(fx_below(r, 140) - 40));
        break;
    case 10: pushmatrix(); break;
    case 11: popmatrix(); break;
    case 12:
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                m[i][j] = (float)(fx_below(r, 3) ? fx_uniform(r, -2, 2)
                                                 : fuzz_coord(r));
        if (fx_below(r, 2))
            loadmatrix(m);
        else
            multmatrix(m);
        break;
    case 13:
        perspective((Angle)(fx_below(r, 1900) - 50), (float)fx_uniform(r, -1, 3),
                    (float)fuzz_coord(r), (float)fuzz_coord(r));
        break;
    case 14:
        ortho((float)fuzz_coord(r), (float)fuzz_coord(r), (float)fuzz_coord(r),
              (float)fuzz_coord(r), (float)fuzz_coord(r), (float)fuzz_coord(r));
        break;
    case 15: ortho2(-0.5f, 60.5f, -0.5f, 46.5f); break;
    case 16:
        lookat((float)fuzz_coord(r), (float)fuzz_coord(r), (float)fuzz_coord(r),
               (float)fuzz_coord(r), (float)fuzz_coord(r), (float)fuzz_coord(r),
               (Angle)fx_below(r, 7200));
        break;
    case 17:
        polarview((float)fuzz_coord(r), (Angle)fx_below(r, 3600),
                  (Angle)fx_below(r, 3600), (Angle)fx_below(r, 3600));
        break;
    case 18: rotate((Angle)(fx_below(r, 7200) - 3600), "xyzq"[fx_below(r, 4)]); break;
    case 19:
        translate((float)fuzz_coord(r), (float)fuzz_coord(r), (float)fuzz_coord(r));
        break;
    case 20:
        scale(fx_below(r, 4) ? (float)fx_uniform(r, -3, 3) : (float)fuzz_coord(r),
              (float)fx_uniform(r, -3, 3), fx_below(r, 5) ? 1.0f : 0.0f);
        break;
    case 21: mmode((short)"\0\1\2\7"[fx_below(r, 4)]); break;
    case 22: {
        float mat[] = { DIFFUSE, (float)fx_uniform(r, 0, 1), 0.5f, 0.2f,
                        SPECULAR, 1, 1, 1, SHININESS,
                        (float)fx_uniform(r, -10, 200), LMNULL };
        float light[] = { POSITION, (float)fuzz_coord(r), (float)fuzz_coord(r),
                          (float)fuzz_coord(r), (float)fuzz_w(r), LMNULL };
        float model[] = { LOCALVIEWER, (float)fx_below(r, 2), ATTENUATION,
                          (float)fx_uniform(r, -1, 2), (float)fuzz_coord(r),
                          TWOSIDE, (float)fx_below(r, 2), LMNULL };
        lmdef(DEFMATERIAL, (short)(1 + fx_below(r, 3)), 11, mat);
        lmdef(DEFLIGHT, (short)(1 + fx_below(r, 3)), 6, light);
        lmdef(DEFLMODEL, (short)(1 + fx_below(r, 3)), 8, model);
        break;
    }
    case 23: lmbind((short)(1000 + fx_below(r, 3)), (short)fx_below(r, 5)); break;
    case 24: lmbind((short)(LIGHT0 + fx_below(r, 9)), (short)fx_below(r, 5)); break;
    case 25: lmbind(LMODEL, (short)fx_below(r, 5)); break;
    case 26: lmcolor(fx_below(r, 8)); break;
    case 27: glcompat(GLC_OLDPOLYGON, fx_below(r, 2)); break;
    case 28: linewidth((short)(fx_below(r, 6))); break;
    case 29: frontbuffer(fx_below(r, 2)); backbuffer(fx_below(r, 2)); break;
    case 30: swapbuffers(); break;
    case 31:
        if (fx_below(r, 2))
            czclear((unsigned long)fx_next(r) & 0xffffffffUL,
                    (long)fx_uniform(r, -1e7, 1e7));
        else
            clear();
        break;
    case 32: {
        /* pixel reads and writes anywhere, with right-sized buffers */
        int x1 = (int)fx_below(r, 120) - 40, y1 = (int)fx_below(r, 100) - 40;
        int x2 = x1 + (int)fx_below(r, 30), y2 = y1 + (int)fx_below(r, 30);
        unsigned long *buf = calloc((size_t)(x2 - x1 + 1) * (y2 - y1 + 1),
                                    sizeof *buf);
        readsource(fx_below(r, 5));
        if (fx_below(r, 2))
            lrectread((Screencoord)x1, (Screencoord)y1, (Screencoord)x2,
                      (Screencoord)y2, buf);
        else
            lrectwrite((Screencoord)x1, (Screencoord)y1, (Screencoord)x2,
                       (Screencoord)y2, buf);
        free(buf);
        readsource(SRC_AUTO);
        break;
    }
    default:
        /* display lists */
        switch (fx_below(r, 5)) {
        case 0:
            if (getopenobj() == -1) {
                objects[0] = genobj();
                makeobj(objects[0]);
            }
            break;
        case 1: closeobj(); break;
        case 2:
            /* not while recording: an object calling itself twice would
             * replay 2^depth times */
            if (getopenobj() == -1)
                callobj(objects[fx_below(r, 2)]);
            break;
        case 3: delobj(objects[fx_below(r, 2)]); break;
        default: objects[1] = objects[0]; break;
        }
        break;
    }
}

/* May lines be drawn: MSINGLE with a matrix of moderate entries. */
static int matrix_moderate(void)
{
    Matrix m;
    if (getmmode() != MSINGLE)
        return 0;
    getmatrix(m);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            if (!(fabsf(m[i][j]) < 1e3f))
                return 0;
    return 1;
}

static void fuzz_primitive(fx_rng *r)
{
    int n = fx_below(r, 10) == 0 ? (int)fx_below(r, 400) : (int)fx_below(r, 12);
    int kind = (int)fx_below(r, 14);
    int is_line = kind == 3 || kind == 4 || kind == 7 || kind == 9 ||
                  kind == 10 || kind == 11 || kind == 13;
    if (is_line && !matrix_moderate())
        kind = 0;
    lines_safe = is_line && kind != 0;
    switch (kind) {
    case 0: bgnpolygon(); for (int i = 0; i < n; i++) fuzz_vertex(r); endpolygon(); break;
    case 1:
        bgntmesh();
        for (int i = 0; i < n; i++) {
            fuzz_vertex(r);
            if (fx_below(r, 4) == 0)
                swaptmesh();
        }
        endtmesh();
        break;
    case 2: bgnqstrip(); for (int i = 0; i < n; i++) fuzz_vertex(r); endqstrip(); break;
    case 3: bgnline(); for (int i = 0; i < n; i++) fuzz_vertex(r); endline(); break;
    case 4: bgnclosedline(); for (int i = 0; i < n; i++) fuzz_vertex(r); endclosedline(); break;
    case 5: bgnpoint(); for (int i = 0; i < n; i++) fuzz_vertex(r); endpoint(); break;
    case 6:
        pmv((float)fuzz_any(r), (float)fuzz_any(r), (float)fuzz_any(r));
        for (int i = 0; i < n; i++)
            pdr((float)fuzz_any(r), (float)fuzz_any(r), 0);
        if (fx_below(r, 6))
            pclos();
        break;
    case 7: {
        float (*p)[3] = malloc(sizeof *p * (size_t)(n + 1));
        for (int i = 0; i <= n; i++)
            for (int k = 0; k < 3; k++)
                p[i][k] = (float)fuzz_any(r);
        if (fx_below(r, 2))
            polf(n, (const float (*)[3])p);
        else
            poly(n, (const float (*)[3])p);
        free(p);
        break;
    }
    case 8:
        rectf((float)fuzz_any(r), (float)fuzz_any(r), (float)fuzz_any(r),
              (float)fuzz_any(r));
        break;
    case 9:
        rect((float)fuzz_any(r), (float)fuzz_any(r), (float)fuzz_any(r),
             (float)fuzz_any(r));
        break;
    case 10: {
        float rad = fx_below(r, 3) ? (float)fx_uniform(r, 0, 80) : (float)fuzz_any(r);
        if (fx_below(r, 2))
            circf((float)fuzz_any(r), (float)fuzz_any(r), rad);
        else
            circ((float)fuzz_any(r), (float)fuzz_any(r), rad);
        break;
    }
    case 11:
        move((float)fuzz_any(r), (float)fuzz_any(r), 0);
        draw((float)fuzz_any(r), (float)fuzz_any(r), 0);
        rdr((float)fuzz_any(r), (float)fuzz_any(r), 0);
        break;
    case 12: pnt((float)fuzz_any(r), (float)fuzz_any(r), (float)fuzz_any(r)); break;
    default:
        /* misuse: stray vertices and ends, unbalanced begins */
        switch (fx_below(r, 5)) {
        case 0: fuzz_vertex(r); break;
        case 1: pdr(1, 2, 3); break;
        case 2: endpolygon(); break;
        case 3: bgnline(); fuzz_vertex(r); bgnpolygon(); fuzz_vertex(r); break;
        default: pclos(); break;
        }
        break;
    }
}

static void fuzz_loop(void)
{
    enum { CW = 17, CH = 13 };
    unsigned long canary_in[CW * CH];
    long canary, gid, bad = 0, nonblank = 0;
    long objects[2] = { 0, 0 };
    irisgl_framebuffer fb;
    fx_rng r;
    /* a canary window drawn with a pattern first */
    canary = fx_window(CW, CH, 0);
    for (int i = 0; i < CW * CH; i++)
        canary_in[i] = 0xff000000UL | (unsigned long)(i * 2654435761u & 0xffffff);
    lrectwrite(0, 0, CW - 1, CH - 1, canary_in);
    gid = fx_window(61, 47, 1);
    fx_seed(&r, 43);
    fx_warn_begin();
    for (int k = 0; k < 20000; k++) {
        if (fx_below(&r, 3) == 0)
            fuzz_state(&r, objects);
        fuzz_primitive(&r);
        if (k % 500 == 499) {
            /* back to a sane state now and then */
            frontbuffer(FALSE);
            backbuffer(TRUE);
            nonblank += fx_drawn() > 0;
            if (getopenobj() != -1)
                closeobj();
            greset();
            viewport(0, 60, 0, 46);
        }
    }
    if (getopenobj() != -1)
        closeobj();
    fx_warn_end();
    CHECK(nonblank >= 20, "the fuzz draws: %ld of 40 stretches left "
          "pixels", nonblank);
    CHECK(winget() == gid, "the fuzzed window is still current");
    irisgl_get_framebuffer(&fb);
    CHECK(fb.width == 61 && fb.height == 47, "the framebuffer kept its size");
    /* the canary is untouched */
    winset(canary);
    irisgl_get_framebuffer(&fb);
    for (int i = 0; i < CW * CH; i++)
        bad += fb.front[i] != (unsigned)canary_in[i];
    CHECK(bad == 0, "the canary window changed in %ld pixels", bad);
    winclose(canary);
    winclose(gid);
    /* and the library still draws correctly in a new window */
    gid = fx_window(20, 20, 0);
    blank();
    rectfi(0, 0, 9, 9);
    CHECK(fx_drawn() == 100, "after the fuzz rectfi(0,0,9,9) draws 100 pixels "
          "(%ld)", fx_drawn());
    winclose(gid);
}

/* Every case runs in a child process with a watchdog, so a case that
 * crashes or never returns (a hang is a failure too) is reported as
 * "not ok" and the rest still run.  The child prints the case's own
 * line; exit status 0 = passed, 10 = failed. */
enum { WATCHDOG_SECONDS = 10 };
static int any_child_failed;

static void run_in_child(const char *name, test_fn fn)
{
    int status = 0;
    pid_t pid;
    fflush(stdout);
    pid = fork();
    if (pid == 0) {
        alarm(WATCHDOG_SECONDS);
        test_run(name, fn);
        fflush(stdout);
        _exit(test_finish() ? 10 : 0);
    }
    if (pid < 0 || waitpid(pid, &status, 0) != pid) {
        printf("not ok - %s (could not run a child process)\n", name);
        any_child_failed = 1;
        return;
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
        return;
    any_child_failed = 1;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 10)
        return;
    if (WIFSIGNALED(status))
        printf("not ok - %s (killed by signal %d%s)\n", name, WTERMSIG(status),
               WTERMSIG(status) == SIGALRM ? ": did not return within the "
               "watchdog's 10 s" : "");
    else
        printf("not ok - %s (exit status %d)\n", name, WEXITSTATUS(status));
    fflush(stdout);
}

#define CHILD_RUN(fn) run_in_child(#fn, fn)

int main(void)
{
    CHILD_RUN(before_winopen);
    CHILD_RUN(misuse_one_warning_each);
    CHILD_RUN(matrix_stack_overflow);
    CHILD_RUN(nan_inf_huge_vertices);
    CHILD_RUN(w_zero_and_negative);
    CHILD_RUN(huge_viewports);
    CHILD_RUN(huge_and_degenerate_polygons);
    CHILD_RUN(far_off_screen);
    CHILD_RUN(lines_and_points_extreme);
    CHILD_RUN(line_to_w0_returns);
    CHILD_RUN(raster_nan_line_returns);
    CHILD_RUN(fuzz_loop);
    return test_finish() || any_child_failed;
}
