/* SPDX-License-Identifier: MIT */
/*
 * test_robust_fuzz.c - never crash, never write out of bounds, whatever the
 * program does (docs/design.md, "Errors"): calls before winopen, misused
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
 * This program: the fixed-seed fuzz loop.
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
    rb_blank();
    rectfi(0, 0, 9, 9);
    CHECK(fx_drawn() == 100, "after the fuzz rectfi(0,0,9,9) draws 100 pixels "
          "(%ld)", fx_drawn());
    winclose(gid);
}

int main(void)
{
    CHILD_RUN(fuzz_loop);
    return test_finish() || rb_any_child_failed;
}
