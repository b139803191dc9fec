/* SPDX-License-Identifier: MIT */
/*
 * test_threads.c - drawing threads: IRISGL_THREADS and
 * irisgl_set_threads/irisgl_get_threads, every readback and direct
 * framebuffer access seeing all the drawing before it, drawing order
 * across polygons, pixel writes and clears, a long run of primitives
 * (the queue is bounded, nothing is lost), fork, and random scenes of
 * every primitive kind and mode drawn bit-identically at 1, 2 and 3
 * threads, the set-up left to the threads included (lighting two-sided,
 * culling, viewports, depth ranges and patterns changing between
 * polygons, all at once or one at a time, so that the set-up state a
 * window keeps must follow each change alone).
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static void threads_setting(void)
{
    long warned = irisgl_warning_count();
    /* main() set IRISGL_THREADS=3 before the first call */
    CHECK(irisgl_get_threads() == 3, "IRISGL_THREADS=3 gave %d threads",
          irisgl_get_threads());
    irisgl_set_threads(1);
    CHECK(irisgl_get_threads() == 1, "set 1, got %d", irisgl_get_threads());
    irisgl_set_threads(0);
    CHECK(irisgl_get_threads() == 1, "0 threads was not ignored");
    CHECK(irisgl_warning_count() > warned, "0 threads did not warn");
    irisgl_set_threads(2);
    CHECK(irisgl_get_threads() == 2, "set 2, got %d", irisgl_get_threads());
    irisgl_set_threads(3);
}

static unsigned long read_one(int x, int y)
{
    unsigned long v = 0;
    lrectread((Screencoord)x, (Screencoord)y, (Screencoord)x,
              (Screencoord)y, &v);
    return v & 0xffffffffUL;
}

/* Whether the w x h window, read back with lrectread, shows colour in
 * the box x0..x1, y0..y1 and background elsewhere. */
static long box_errors(int w, int h, int x0, int y0, int x1, int y1,
                       unsigned long colour, unsigned long background)
{
    unsigned long *px = malloc((size_t)w * (size_t)h * sizeof *px);
    long bad = 0;
    if (!px)
        return -1;
    lrectread(0, 0, (Screencoord)(w - 1), (Screencoord)(h - 1), px);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int in = x >= x0 && x <= x1 && y >= y0 && y <= y1;
            bad += (px[(size_t)y * (size_t)w + (size_t)x] & 0xffffffffUL) !=
                   (in ? colour : background);
        }
    free(px);
    return bad;
}

/* Clears limited by scrmask to every width from 1 to 40 pixels and a
 * few wide ones, rows reaching several bands: each band fills its part
 * of the rectangle's first row and copies it to the others (band_draw.c),
 * and exactly the rectangle changes. */
static void clears_of_every_width(void)
{
    const int w = 300, h = 100;
    long gid, bad = 0;
    irisgl_set_threads(2);
    gid = fx_window(w, h, 0);
    for (int n = 1; n <= 48 && bad == 0; n++) {
        int width = n <= 40 ? n : 37 * (n - 40) + 3;
        int x0 = n % 7, y0 = 20 + n % 5, y1 = y0 + 40 + n % 3;
        scrmask(0, (Screencoord)(w - 1), 0, (Screencoord)(h - 1));
        cpack(0xff102030);
        clear();
        scrmask((Screencoord)x0, (Screencoord)(x0 + width - 1),
                (Screencoord)y0, (Screencoord)y1);
        cpack(0xff00ff00u + (unsigned long)n);
        clear();
        bad = box_errors(w, h, x0, y0, x0 + width - 1, y1,
                         0xff00ff00u + (unsigned long)n, 0xff102030);
        CHECK(bad == 0, "a clear %d wide: %ld pixels wrong", width, bad);
    }
    winclose(gid);
    irisgl_set_threads(3);
}

static void readback_sees_drawing(void)
{
    long gid = fx_window(300, 200, 0);
    cpack(0xff102030);
    clear();
    fx_box(10, 20, 109, 179, 0xff00ff00);
    /* lrectread right after drawing, with no flush between */
    CHECK(box_errors(300, 200, 10, 20, 109, 179, 0xff00ff00, 0xff102030) == 0,
          "lrectread missed drawing");
    cpack(0xff000080);
    clear();
    CHECK(read_one(50, 50) == 0xff000080, "lrectread missed a clear");
    fx_box(0, 0, 299, 199, 0xffffffff);
    CHECK(fx_draw_pixels()[199 * 300 + 299] == 0xffffffff,
          "irisgl_get_framebuffer missed drawing");
    winclose(gid);
}

/* Polygons, pixel writes, clears and z clears land in the order given. */
static void order_across_kinds(void)
{
    unsigned long patch[20 * 10];
    long gid = fx_window(200, 150, 0);
    for (int i = 0; i < 20 * 10; i++)
        patch[i] = 0xff0000ff;
    cpack(0xff000000);
    clear();
    fx_box(0, 0, 199, 149, 0xff00ff00);        /* everything green */
    lrectwrite(30, 40, 49, 49, patch);      /* a red patch on it */
    fx_box(40, 0, 59, 149, 0xffff0000);        /* a blue band over both */
    CHECK(read_one(35, 45) == 0xff0000ff, "patch lost: %#lx",
          read_one(35, 45));
    CHECK(read_one(45, 45) == 0xffff0000, "band under the patch");
    CHECK(read_one(100, 100) == 0xff00ff00, "green lost");
    /* z: a near box, a z clear, then a far box wins */
    zbuffer(TRUE);
    lsetdepth(0, 0x7fffff);
    zclear();
    ortho(-0.5, 199.5, -0.5, 149.5, -1, 1);
    cpack(0xff808080);
    bgnpolygon();
    {
        float v[4][3] = { { 9.5f, 9.5f, 0.9f }, { 69.5f, 9.5f, 0.9f },
                          { 69.5f, 69.5f, 0.9f }, { 9.5f, 69.5f, 0.9f } };
        for (int i = 0; i < 4; i++)
            v3f(v[i]);
    }
    endpolygon();
    zclear();
    cpack(0xff404040);
    bgnpolygon();
    {
        float v[4][3] = { { 9.5f, 9.5f, -0.9f }, { 69.5f, 9.5f, -0.9f },
                          { 69.5f, 69.5f, -0.9f }, { 9.5f, 69.5f, -0.9f } };
        for (int i = 0; i < 4; i++)
            v3f(v[i]);
    }
    endpolygon();
    CHECK(read_one(20, 20) == 0xff404040, "the z clear between was lost: %#lx",
          read_one(20, 20));
    zbuffer(FALSE);
    winclose(gid);
}

/* Far more primitives than a batch holds: 300,000 points over a 400 x 300
 * window, each pixel ending with the colour of the last point on it. */
static void long_run_loses_nothing(void)
{
    enum { W = 400, H = 300, N = 300000 };
    long gid = fx_window(W, H, 0);
    unsigned *want = calloc((size_t)W * H, sizeof *want);
    unsigned *got;
    long bad = 0;
    if (!want)
        return;
    cpack(0);
    clear();
    bgnpoint();
    for (long i = 0; i < N; i++) {
        long p = (i * 7919) % ((long)W * H);
        float v[2] = { (float)(p % W), (float)(p / W) };
        unsigned c = 0xff000000u | (unsigned)(i * 2654435761u >> 8);
        cpack(c);
        v2f(v);
        want[p] = c;
    }
    endpoint();
    got = fx_draw_pixels();
    for (long i = 0; i < (long)W * H; i++)
        bad += got[i] != want[i];
    CHECK(bad == 0, "%ld of %d pixels wrong after %d points", bad, W * H, N);
    free(want);
    winclose(gid);
}

/* A child forked while threads draw draws and reads on its own. */
static void fork_child_draws(void)
{
    long gid = fx_window(120, 90, 0);
    pid_t pid;
    int status = 0;
    cpack(0xff000000);
    clear();
    fx_box(0, 0, 59, 89, 0xff00ffff);
    fflush(NULL);
    pid = fork();
    if (pid == 0) {
        fx_box(60, 0, 119, 89, 0xffff00ff);
        _exit(read_one(10, 10) == 0xff00ffff && read_one(100, 10) ==
              0xffff00ff ? 0 : 1);
    }
    CHECK(pid > 0, "fork failed");
    if (pid > 0) {
        waitpid(pid, &status, 0);
        CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0,
              "the child did not see its drawing (status %d)", status);
    }
    CHECK(read_one(100, 10) == 0xff000000, "the child's drawing reached us");
    fx_box(60, 0, 119, 89, 0xffffff00);
    CHECK(read_one(100, 10) == 0xffffff00, "drawing after fork lost");
    winclose(gid);
}

/* ---- random scenes at 1, 2 and 3 threads ------------------------------ */

static float rnd(fx_rng *r, double lo, double hi)
{
    return (float)fx_uniform(r, lo, hi);
}

static void random_colour(fx_rng *r)
{
    float c[3] = { rnd(r, 0, 1), rnd(r, 0, 1), rnd(r, 0, 1) };
    c3f(c);
}

/* Every primitive kind and many modes, positions reaching past the
 * window; the same sequence for a seed. */
/* Two-sided lighting: back faces take BACKMATERIAL's colours. */
static void define_lighting(void)
{
    float front[] = { DIFFUSE, 0.8f, 0.5f, 0.2f, SPECULAR, 0.6f, 0.6f, 0.6f,
                      SHININESS, 30, LMNULL };
    float back[] = { DIFFUSE, 0.1f, 0.4f, 0.9f, LMNULL };
    float light[] = { LCOLOR, 1, 1, 1, POSITION, 0.3f, 0.4f, 1, 0, LMNULL };
    float model[] = { AMBIENT, 0.2f, 0.2f, 0.2f, TWOSIDE, 1, LMNULL };
    lmdef(DEFMATERIAL, 1, 0, front);
    lmdef(DEFMATERIAL, 2, 0, back);
    lmdef(DEFLIGHT, 1, 0, light);
    lmdef(DEFLMODEL, 1, 0, model);
}

/* define_lighting's definitions bound: material 1 in front, 2 behind,
 * light 1, the two-sided lighting model. */
static void bind_lighting(void)
{
    lmbind(MATERIAL, 1);
    lmbind(BACKMATERIAL, 2);
    lmbind(LIGHT0, 1);
    lmbind(LMODEL, 1);
}

/* A polygon lit two-sided, of either winding, with a normal a vertex. */
static void lit_polygon(fx_rng *r, double cx, double cy, double s)
{
    int n = 3 + (int)fx_below(r, 3);
    bind_lighting();
    bgnpolygon();
    for (int i = 0; i < n; i++) {
        float nv[3] = { rnd(r, -1, 1), rnd(r, -1, 1), rnd(r, 0.2, 1) };
        float v[3] = { rnd(r, cx - s, cx + s), rnd(r, cy - s, cy + s),
                       rnd(r, -1, 1) };
        n3f(nv);
        v3f(v);
    }
    endpolygon();
    lmbind(LMODEL, 0);
    lmbind(MATERIAL, 0);
}

/* An old-style polygon (pmv, pdr, pclos), drawn inclusive or not. */
static void old_polygon(fx_rng *r, double cx, double cy, double s)
{
    glcompat(GLC_OLDPOLYGON, (long)fx_below(r, 2));
    random_colour(r);
    pmv(rnd(r, cx - s, cx + s), rnd(r, cy - s, cy + s), 0);
    pdr(rnd(r, cx - s, cx + s), rnd(r, cy - s, cy + s), 0);
    pdr(rnd(r, cx - s, cx + s), rnd(r, cy - s, cy + s), 0);
    pclos();
    glcompat(GLC_OLDPOLYGON, 0);
}

/* What a polygon left to the threads is set up with changes between
 * polygons: the culling, the viewport, the depth range, the pattern's
 * rows, the outline mode and the screen box. */
static void change_setup_state(fx_rng *r, int w, int h, unsigned short *pat)
{
    switch (fx_below(r, 6)) {
    case 0:
        backface((Boolean)fx_below(r, 2));
        frontface(fx_below(r, 4) == 0);
        break;
    case 1:
        if (fx_below(r, 2))
            viewport((Screencoord)fx_below(r, (uint64_t)w / 4),
                     (Screencoord)(w - 1 - (int)fx_below(r, (uint64_t)w / 4)),
                     (Screencoord)fx_below(r, (uint64_t)h / 4),
                     (Screencoord)(h - 1 - (int)fx_below(r, (uint64_t)h / 4)));
        else
            viewport(0, (Screencoord)(w - 1), 0, (Screencoord)(h - 1));
        break;
    case 2:
        lsetdepth(getgdesc(GD_ZMIN) + (long)fx_below(r, 0x100000),
                  getgdesc(GD_ZMAX) - (long)fx_below(r, 0x100000));
        break;
    case 3:
        /* redefined while polygons drawn with it may wait for a thread */
        for (int i = 0; i < 16; i++)
            pat[i] = (unsigned short)fx_next(r);
        defpattern(1, 16, pat);
        break;
    case 4:
        /* outlined or tracked: the set-up stays on the program's thread
         * for the polygon drawn meanwhile */
        polymode(PYM_LINE);
        lit_polygon(r, w / 2.0, h / 2.0, 20);
        polymode(PYM_FILL);
        break;
    default:
        scrbox(SB_TRACK);
        lit_polygon(r, w / 2.0, h / 2.0, 20);
        scrbox(SB_RESET);
        break;
    }
}

static void random_scene(uint64_t seed, int w, int h)
{
    fx_rng r;
    unsigned short pat[16];
    fx_seed(&r, seed);
    for (int i = 0; i < 16; i++)
        pat[i] = (unsigned short)fx_next(&r);
    defpattern(1, 16, pat);
    define_lighting();
    deflinestyle(1, 0xf0f3);
    cpack(0xff203040);
    clear();
    zbuffer(TRUE);
    zclear();
    /* lighting lights only in MVIEWING (lmbind(3G)) */
    mmode(MVIEWING);
    ortho(-0.5, w - 0.5, -0.5, h - 0.5, -1, 1);
    for (int k = 0; k < 500; k++) {
        long what = fx_below(&r, 22);
        double s = fx_below(&r, 4) == 0 ? w * 1.5 : 30;
        double cx = fx_uniform(&r, -20, w + 20), cy = fx_uniform(&r, -20, h + 20);
        shademodel(fx_below(&r, 2) ? GOURAUD : FLAT);
        if (what < 8) {
            int n = 3 + (int)fx_below(&r, 4);
            setpattern(fx_below(&r, 6) == 0 ? 1 : 0);
            bgnpolygon();
            for (int i = 0; i < n; i++) {
                float v[3] = { rnd(&r, cx - s, cx + s), rnd(&r, cy - s, cy + s),
                               rnd(&r, -1, 1) };
                random_colour(&r);
                v3f(v);
            }
            endpolygon();
            setpattern(0);
        } else if (what < 12) {
            linewidth((short)(1 + fx_below(&r, 3)));
            setlinestyle(fx_below(&r, 3) == 0 ? 1 : 0);
            bgnline();
            for (int i = 0; i < 3; i++) {
                float v[3] = { rnd(&r, cx - s, cx + s), rnd(&r, cy - s, cy + s),
                               rnd(&r, -1, 1) };
                random_colour(&r);
                v3f(v);
            }
            endline();
            setlinestyle(0);
            linewidth(1);
        } else if (what < 14) {
            pntsize((short)(1 + fx_below(&r, 3)));
            bgnpoint();
            for (int i = 0; i < 20; i++) {
                float v[3] = { rnd(&r, cx - 20, cx + 20),
                               rnd(&r, cy - 20, cy + 20), rnd(&r, -1, 1) };
                random_colour(&r);
                v3f(v);
            }
            endpoint();
            pntsize(1);
        } else if (what == 14) {
            wmpack(fx_below(&r, 2) ? 0xffffffff : 0xff00ff00);
            setpattern(fx_below(&r, 2));
            random_colour(&r);
            clear();
            setpattern(0);
            wmpack(0xffffffff);
        } else if (what == 15) {
            zfunction(fx_below(&r, 2) ? ZF_LEQUAL : ZF_GREATER);
            if (fx_below(&r, 4) == 0)
                zclear();
        } else if (what < 18) {
            lit_polygon(&r, cx, cy, s);
        } else if (what == 18) {
            old_polygon(&r, cx, cy, s);
        } else {
            change_setup_state(&r, w, h, pat);
        }
    }
    zfunction(ZF_LEQUAL);
    zbuffer(FALSE);
    backface(FALSE);
    frontface(FALSE);
    viewport(0, (Screencoord)(w - 1), 0, (Screencoord)(h - 1));
    lsetdepth(getgdesc(GD_ZMIN), getgdesc(GD_ZMAX));
    mmode(MSINGLE);
}

/* Draws scene(seed, w, h) at one thread and at 2 .. threads and
 * compares every pixel and depth with one thread's; one thread must draw
 * more than min_drawn pixels off the background. */
static void same_at_thread_counts(void (*scene)(uint64_t, int, int),
                                  uint64_t seed, int w, int h, int threads,
                                  unsigned background, long min_drawn)
{
    size_t np = (size_t)w * (size_t)h;
    unsigned *px1 = NULL;
    int *z1 = NULL;
    for (int n = 1; n <= threads; n++) {
        long gid;
        irisgl_set_threads(n);
        gid = fx_window(w, h, 0);
        scene(seed, w, h);
        if (n == 1) {
            long drawn = 0;
            px1 = fx_copy_pixels();
            z1 = fx_copy_z();
            for (size_t i = 0; px1 && i < np; i++)
                drawn += px1[i] != background;
            CHECK(drawn > min_drawn, "%dx%d: only %ld pixels drawn", w, h,
                  drawn);
        } else if (px1 && z1) {
            CHECK(memcmp(px1, fx_draw_pixels(), np * sizeof *px1) == 0,
                  "%dx%d: colour at %d threads differs from 1", w, h, n);
            CHECK(memcmp(z1, fx_zbuf(), np * sizeof *z1) == 0,
                  "%dx%d: z at %d threads differs from 1", w, h, n);
        }
        winclose(gid);
    }
    free(px1);
    free(z1);
    irisgl_set_threads(3);
}

static void random_scenes_same_at_1_2_3_threads(void)
{
    const int sizes[3][2] = { { 257, 263 }, { 640, 97 }, { 33, 700 } };
    for (int s = 0; s < 3; s++) {
        int w = sizes[s][0], h = sizes[s][1];
        same_at_thread_counts(random_scene, 0x5eed + (uint64_t)s, w, h, 3,
                              0xff203040u, (long)w * h / 2);
    }
}

/* ---- the set-up left to the threads, polygon by polygon -------------- */

/* The start of a lit scene: lighting defined, the window cleared to
 * 0xff102030 and its z buffer on, in MVIEWING. */
static void lit_scene_begin(void)
{
    define_lighting();
    cpack(0xff102030);
    clear();
    zbuffer(TRUE);
    zclear();
    mmode(MVIEWING);
}

/* The start of a grid scene: that, with coordinates in pixels. */
static void grid_begin(int w, int h)
{
    lit_scene_begin();
    ortho(-0.5, w - 0.5, -0.5, h - 0.5, -1, 1);
}

/* Its end: what the grid scenes change back to the defaults. */
static void grid_end(int w, int h)
{
    setpattern(0);
    backface(FALSE);
    frontface(FALSE);
    viewport(0, (Screencoord)(w - 1), 0, (Screencoord)(h - 1));
    lsetdepth(getgdesc(GD_ZMIN), getgdesc(GD_ZMAX));
    zbuffer(FALSE);
    mmode(MSINGLE);
}

/* One polygon in each cell of a grid, none overlapping another, each
 * after a change of what its set-up reads: the pattern's rows, the
 * culling, the viewport (moved by a pixel at most), the depth range,
 * shading, two-sided lighting of either face, old-style coverage.
 * Every polygon shows, so one set up wrongly on a thread shows too. */
static void setup_grid(uint64_t seed, int w, int h)
{
    enum { CELL = 20 };
    fx_rng r;
    unsigned short pat[16];
    fx_seed(&r, seed);
    grid_begin(w, h);
    for (int cy = 0; cy + CELL <= h; cy += CELL)
        for (int cx = 0; cx + CELL <= w; cx += CELL) {
            double mx = cx + CELL / 2.0, my = cy + CELL / 2.0;
            long what = fx_below(&r, 8);
            for (int i = 0; i < 16; i++)
                pat[i] = (unsigned short)fx_next(&r);
            defpattern(1, 16, pat);
            setpattern(fx_below(&r, 3) == 0 ? 1 : 0);
            shademodel(fx_below(&r, 2) ? GOURAUD : FLAT);
            backface(fx_below(&r, 5) == 0);
            frontface(fx_below(&r, 5) == 0);
            {
                Screencoord dx = (Screencoord)fx_below(&r, 2);
                Screencoord dy = (Screencoord)fx_below(&r, 2);
                viewport(dx, (Screencoord)(w - 1 + dx), dy,
                         (Screencoord)(h - 1 + dy));
            }
            lsetdepth(getgdesc(GD_ZMIN) + (long)fx_below(&r, 0x1000),
                      getgdesc(GD_ZMAX) - (long)fx_below(&r, 0x1000));
            if (what < 3) {
                lit_polygon(&r, mx, my, CELL / 2.0 - 2);
            } else if (what == 3) {
                old_polygon(&r, mx, my, CELL / 2.0 - 2);
            } else {
                /* convex, counter-clockwise or not */
                int n = 3 + (int)fx_below(&r, 4);
                double turn = fx_below(&r, 2) ? 1 : -1;
                bgnpolygon();
                for (int i = 0; i < n; i++) {
                    double a = turn * 6.283185307179586 * (i + rnd(&r, 0, 0.5)) / n;
                    double rad = rnd(&r, 5, 8);
                    float v[3] = { (float)(mx + rad * cos(a)),
                                   (float)(my + rad * sin(a)), rnd(&r, -1, 1) };
                    random_colour(&r);
                    v3f(v);
                }
                endpolygon();
            }
        }
    grid_end(w, h);
}

static void setup_on_threads_same_as_one(void)
{
    /* 192 cells, most holding a polygon of 50 to 150 pixels (some
     * culled, some stippled) */
    same_at_thread_counts(setup_grid, 0xce11, 320, 240, 2, 0xff102030u,
                          192 * 25);
}

/* Like setup_grid, but each cell changes one thing or nothing, so the
 * set-up state a window keeps (primitive/setup.h) is reused across
 * cells and must follow each change alone: the culling, the viewport,
 * the depth range, two-sided lighting, old-style coverage, the shading
 * (a new raster mode) and the pattern's rows. */
static void setup_single_changes(uint64_t seed, int w, int h)
{
    enum { CELL = 16 };
    float one_sided[] = { AMBIENT, 0.3f, 0.1f, 0.1f, LMNULL };
    unsigned short pat[16];
    int back = 0, front = 0, inclusive = 0, twoside = 1, gouraud = 1;
    long znear = getgdesc(GD_ZMIN), zfar = getgdesc(GD_ZMAX);
    fx_rng r;
    fx_seed(&r, seed);
    grid_begin(w, h);
    lmdef(DEFLMODEL, 3, 0, one_sided);
    for (int i = 0; i < 16; i++)
        pat[i] = (unsigned short)fx_next(&r);
    defpattern(1, 16, pat);
    bind_lighting();
    for (int cy = 0; cy + CELL <= h; cy += CELL)
        for (int cx = 0; cx + CELL <= w; cx += CELL) {
            double mx = cx + CELL / 2.0, my = cy + CELL / 2.0;
            switch (fx_below(&r, 10)) {
            case 1: backface((Boolean)(back = !back)); break;
            case 2: frontface((Boolean)(front = !front)); break;
            case 3:
                viewport((Screencoord)fx_below(&r, 2),
                         (Screencoord)(w - 1 + (int)fx_below(&r, 2)),
                         (Screencoord)fx_below(&r, 2),
                         (Screencoord)(h - 1 + (int)fx_below(&r, 2)));
                break;
            case 4:             /* the near or the far end alone */
                if (fx_below(&r, 2))
                    znear = getgdesc(GD_ZMIN) + (long)fx_below(&r, 0x100000);
                else
                    zfar = getgdesc(GD_ZMAX) - (long)fx_below(&r, 0x100000);
                lsetdepth(znear, zfar);
                break;
            case 5: lmbind(LMODEL, (twoside = !twoside) ? 1 : 3); break;
            case 6: glcompat(GLC_OLDPOLYGON, inclusive = !inclusive); break;
            case 7: shademodel((gouraud = !gouraud) ? GOURAUD : FLAT); break;
            case 8:
                for (int i = 0; i < 16; i++)
                    pat[i] = (unsigned short)fx_next(&r);
                defpattern(1, 16, pat);
                break;
            case 9: setpattern(fx_below(&r, 2)); break;
            default: break;
            }
            if (fx_below(&r, 4) == 0) {
                /* on pixel centres, where inclusive edges add pixels */
                int x0 = (int)mx - 1 - (int)fx_below(&r, 5);
                int x1 = (int)mx + 1 + (int)fx_below(&r, 5);
                int y0 = (int)my - 1 - (int)fx_below(&r, 5);
                int y1 = (int)my + 1 + (int)fx_below(&r, 5);
                cpack(0xff000000u | (unsigned long)fx_below(&r, 0x1000000));
                pmvi(x0, y0, 0);
                pdri(x1, y0, 0);
                pdri(x1, y1, 0);
                pdri(x0, y1, 0);
                pclos();
            } else {
                /* lit, of either winding, a normal a vertex */
                int n = 3 + (int)fx_below(&r, 3);
                double turn = fx_below(&r, 2) ? 1 : -1;
                int on_centres = (int)fx_below(&r, 2);
                bgnpolygon();
                for (int i = 0; i < n; i++) {
                    double a = turn * 6.283185307179586 * (i + rnd(&r, 0, 0.5)) / n;
                    float nv[3] = { rnd(&r, -1, 1), rnd(&r, -1, 1), rnd(&r, 0.2, 1) };
                    float v[3] = { (float)(mx + 6 * cos(a)),
                                   (float)(my + 6 * sin(a)), rnd(&r, -1, 1) };
                    if (on_centres) {
                        v[0] = floorf(v[0] + 0.5f);
                        v[1] = floorf(v[1] + 0.5f);
                    }
                    n3f(nv);
                    v3f(v);
                }
                endpolygon();
            }
        }
    lmbind(LMODEL, 0);
    lmbind(MATERIAL, 0);
    shademodel(GOURAUD);
    glcompat(GLC_OLDPOLYGON, 1);
    grid_end(w, h);
}

static void setup_follows_single_changes(void)
{
    /* 300 cells of polygons of some 60 pixels, some culled */
    same_at_thread_counts(setup_single_changes, 0x51a6, 320, 240, 2,
                          0xff102030u, 300 * 20);
}

/* ---- lighting on the drawing threads --------------------------------- */

/* One of the changes lighting reads, between two vertices or after the
 * last: a binding, a definition of what is bound, an lmcolor colour, a
 * ModelView scaling z. */
static void lighting_change(fx_rng *r, int *local)
{
    float diffuse[] = { DIFFUSE, rnd(r, 0, 1), rnd(r, 0, 1), rnd(r, 0, 1),
                        LMNULL };
    float position[] = { POSITION, rnd(r, -1, 1), rnd(r, -1, 1), 1, 0,
                         LMNULL };
    Matrix zscale = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 },
                      { 0, 0, 0, 1 } };
    switch (fx_below(r, 8)) {
    case 0: lmbind(MATERIAL, 1 + (short)fx_below(r, 3)); break;
    case 1: lmdef(DEFMATERIAL, 3, 0, diffuse); break;
    case 2: lmbind(LIGHT1, (*local = !*local) ? 4 : 0); break;
    case 3: lmbind(LMODEL, (short)(fx_below(r, 2) ? 1 : 3 + fx_below(r, 2)));
        break;
    case 4:
        lmcolor(LMC_DIFFUSE);
        c3f(diffuse + 1);
        lmcolor(LMC_COLOR);
        break;
    case 5: lmdef(DEFLIGHT, 1, 0, position); break;
    case 6:             /* the normals' matrix, not the window's points */
        zscale[2][2] = rnd(r, 0.5, 1.5);
        loadmatrix(zscale);
        break;
    default: lmbind(BACKMATERIAL, (short)fx_below(r, 3)); break;
    }
}

/* Lit polygons of either winding, one a cell and some over the window's
 * edge (clipped), whose lighting changes between vertices now and then:
 * materials, their definitions, a local light (the eye points read),
 * one- and two-sided models and a local viewer, lmcolor, the light's
 * position.  Normals come a vertex each, once before all or after the
 * vertices; a few vertices take a colour instead; a few polygons have
 * more vertices than the threads take. */
static void lighting_between_vertices(uint64_t seed, int w, int h)
{
    enum { CELL = 16 };
    float material3[] = { DIFFUSE, 0.3f, 0.9f, 0.5f, LMNULL };
    float local_light[] = { LCOLOR, 0.9f, 0.8f, 0.7f, POSITION, 0, 0, 0.5f,
                            1, LMNULL };
    float viewer[] = { AMBIENT, 0.1f, 0.1f, 0.1f, LOCALVIEWER, 1, TWOSIDE,
                       1, LMNULL };
    float one_sided[] = { AMBIENT, 0.2f, 0.1f, 0.1f, LMNULL };
    int local = 0;
    fx_rng r;
    fx_seed(&r, seed);
    grid_begin(w, h);
    lmdef(DEFMATERIAL, 3, 0, material3);
    lmdef(DEFLIGHT, 4, 0, local_light);
    lmdef(DEFLMODEL, 3, 0, one_sided);
    lmdef(DEFLMODEL, 4, 0, viewer);
    bind_lighting();
    for (int cy = -CELL / 2; cy + CELL / 2 <= h; cy += CELL)
        for (int cx = -CELL / 2; cx + CELL / 2 <= w; cx += CELL) {
            double mx = cx + CELL / 2.0, my = cy + CELL / 2.0;
            long style = fx_below(&r, 4);
            int n = fx_below(&r, 12) ? 3 + (int)fx_below(&r, 4) : 40;
            double turn = fx_below(&r, 2) ? 1 : -1;
            if (fx_below(&r, 8) == 0)
                backface(fx_below(&r, 2));
            if (style == 1)
                n3f((float[3]){ rnd(&r, -1, 1), rnd(&r, -1, 1), 1 });
            bgnpolygon();
            for (int i = 0; i < n; i++) {
                double a = turn * 6.283185307179586 * (i + rnd(&r, 0, 0.5)) / n;
                float v[3] = { (float)(mx + 7 * cos(a)),
                               (float)(my + 7 * sin(a)), rnd(&r, -0.5, 0.5) };
                float nv[3] = { rnd(&r, -1, 1), rnd(&r, -1, 1),
                                rnd(&r, 0.2, 1) };
                if (fx_below(&r, 5) == 0)
                    lighting_change(&r, &local);
                if (style == 0)
                    n3f(nv);
                else if (style == 3 && fx_below(&r, 6) == 0)
                    random_colour(&r);
                else if (style == 3)
                    n3f(nv);
                v3f(v);
            }
            if (style == 2)
                n3f((float[3]){ rnd(&r, -1, 1), rnd(&r, -1, 1), 1 });
            if (fx_below(&r, 5) == 0)
                lighting_change(&r, &local);
            endpolygon();
        }
    lmbind(LIGHT1, 0);
    lmbind(LMODEL, 0);
    lmbind(MATERIAL, 0);
    grid_end(w, h);
}

static void lighting_between_vertices_same_as_one(void)
{
    /* some 300 cells of polygons of some 150 pixels */
    same_at_thread_counts(lighting_between_vertices, 0x11947, 320, 240, 3,
                          0xff102030u, 300 * 60);
}

/* Polygons the view volume cuts, clipped on the drawing threads: a
 * perspective view over a ground of quads, some reaching behind the eye
 * (w < 0) and out of the window's sides, lit a normal a vertex or
 * coloured, flat or Gouraud, of either winding under two-sided
 * lighting, backface culling now and then. */
static void clipped_scene(uint64_t seed, int w, int h)
{
    fx_rng r;
    fx_seed(&r, seed);
    lit_scene_begin();
    perspective(600, (float)w / (float)h, 0.5f, 60.0f);
    lookat(0, 1.5f, 4, 0, 0, -10, 0);
    bind_lighting();
    for (int i = 0; i < 160; i++) {
        float x = rnd(&r, -25, 25), z = rnd(&r, -45, 6);
        float sx = rnd(&r, 0.5, 9), sz = rnd(&r, 0.5, i % 3 ? 9 : 40);
        float y = rnd(&r, -1, 1.2f);
        int turn = (int)fx_below(&r, 2), lit = fx_below(&r, 3) != 0;
        float nv[3] = { rnd(&r, -0.5, 0.5), 1, rnd(&r, -0.5, 0.5) };
        float corner[4][3] = { { x, y, z }, { x + sx, y, z },
                               { x + sx, y + rnd(&r, -1, 1), z + sz },
                               { x, y, z + sz } };
        lmbind(LMODEL, lit ? 1 : 0);
        shademodel(fx_below(&r, 3) ? GOURAUD : FLAT);
        if (fx_below(&r, 6) == 0)
            backface(fx_below(&r, 2));
        bgnpolygon();
        for (int k = 0; k < 4; k++) {
            const float *p = corner[turn ? 3 - k : k];
            if (lit) {
                nv[0] += rnd(&r, -0.2, 0.2);
                n3f(nv);
            } else {
                random_colour(&r);
            }
            v3f(p);
        }
        endpolygon();
    }
    {
        /* A strip of ground under the eye from 40 ahead to 40 behind:
         * its four corners project to rows near the horizon (one band),
         * the far two mirrored, but what is left of it after clipping
         * reaches down to the window's bottom. */
        Matrix eye = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 },
                       { 0, 0, 0, 1 } };
        float strip[4][3] = { { -1, -1, -40 }, { 1, -1, -40 }, { 1, -1, 40 },
                              { -1, -1, 40 } };
        loadmatrix(eye);
        backface(FALSE);
        cpack(0xff40c0f0);
        bgnpolygon();
        for (int k = 0; k < 4; k++)
            v3f(strip[k]);
        endpolygon();
    }
    lmbind(LMODEL, 0);
    lmbind(MATERIAL, 0);
    backface(FALSE);
    shademodel(GOURAUD);
    zbuffer(FALSE);
    mmode(MSINGLE);
}

static void clipped_polygons_same_as_one(void)
{
    same_at_thread_counts(clipped_scene, 0xc11b, 320, 240, 3, 0xff102030u,
                          320 * 240 / 3);
}

int main(void)
{
    setenv("IRISGL_THREADS", "3", 1);
    setenv("IRISGL_QUIET", "1", 1);
    TEST_RUN(threads_setting);
    TEST_RUN(readback_sees_drawing);
    TEST_RUN(clears_of_every_width);
    TEST_RUN(order_across_kinds);
    TEST_RUN(long_run_loses_nothing);
    TEST_RUN(fork_child_draws);
    TEST_RUN(random_scenes_same_at_1_2_3_threads);
    TEST_RUN(setup_on_threads_same_as_one);
    TEST_RUN(setup_follows_single_changes);
    TEST_RUN(lighting_between_vertices_same_as_one);
    TEST_RUN(clipped_polygons_same_as_one);
    return test_finish();
}
