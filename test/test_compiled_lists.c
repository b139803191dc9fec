/* SPDX-License-Identifier: MIT */
/*
 * test_compiled_lists.c - callobj replays an object from its compiled
 * form (runs of bgn/end, vertex, normal and colour calls decoded once
 * into packed arrays): what it draws is what the same calls draw in
 * immediate mode (callobj(3G): the object's calls are executed), and
 * every edit after a callobj (objreplace, objinsert, objdelete, deltag,
 * makeobj anew) changes what the next callobj draws.  A bbox2 ahead of a
 * run still skips it, and nested objects keep their order.
 */
#include "glfix.h"
#include "harness.h"

#include <stdlib.h>
#include <string.h>

#define W 48
#define H 48
#define PX_RED 0xff0000ffu
#define PX_GREEN 0xff00ff00u
#define PX_BLUE 0xffff0000u
#define BLACK_PX 0xff000000u

static const float red[3] = { 1, 0, 0 }, green[3] = { 0, 1, 0 },
                   blue[3] = { 0, 0, 1 };

static long open_scene(void)
{
    long gid = fx_open(W, H, 0);
    ortho2(-0.5f, W - 0.5f, -0.5f, H - 0.5f);
    return gid;
}

static void blank(void)
{
    cpack(BLACK_PX);
    clear();
}

/* A copy of the window's pixels (W * H). */
static unsigned *snapshot(void)
{
    unsigned *px = malloc(sizeof *px * W * H);
    if (!px)
        abort();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            px[y * W + x] = fx_pixel(x, y);
    return px;
}

/* Enough callobjs that the last ones replay the compiled form (the
 * first few after a change replay the records, object.c); a compiled
 * form left over from before an edit would draw the old calls. */
#define CALLS_TO_COMPILE 6

static void call_often(Object id)
{
    for (int i = 0; i < CALLS_TO_COMPILE; i++)
        callobj(id);
}

/* A flat triangle of colour col with its corners at (x0, y0) and
 * (x0 + size, y0), (x0, y0 + size). */
static void triangle(const float col[3], float x0, float y0, float size)
{
    float a[2] = { x0, y0 }, b[2] = { x0 + size, y0 },
          c[2] = { x0, y0 + size };
    bgnpolygon();
    c3f(col);
    v2f(a);
    v2f(b);
    v2f(c);
    endpolygon();
}

/* A lit Gouraud fan of triangles, a normal per vertex, then a change of
 * material, then more: enough calls of every packed kind, and a record
 * that is not packed (lmbind) between two runs. */
static void lit_scene(void)
{
    for (int i = 0; i < 40; i++) {
        float x = (float)(4 + (i % 8) * 5), y = (float)(4 + (i / 8) * 8);
        float n1[3] = { 0, 0.6f, 0.8f }, n2[3] = { 0.6f, 0, 0.8f },
              n3[3] = { 0, 0, 1 };
        float v1[3] = { x, y, 0 }, v2[3] = { x + 5, y, 0 },
              v3[3] = { x, y + 6, 0 };
        if (i == 20)
            lmbind(MATERIAL, 2);
        bgnpolygon();
        n3f(n1);
        v3f(v1);
        n3f(n2);
        v3f(v2);
        n3f(n3);
        v3f(v3);
        endpolygon();
    }
}

static void define_lighting(void)
{
    float m1[] = { DIFFUSE, 0.8f, 0.4f, 0.2f, SPECULAR, 0.5f, 0.5f, 0.5f,
                   SHININESS, 20, LMNULL };
    float m2[] = { DIFFUSE, 0.2f, 0.5f, 0.9f, LMNULL };
    float light[] = { LCOLOR, 1, 1, 1, POSITION, 0.3f, 0.4f, 1, 0, LMNULL };
    float model[] = { AMBIENT, 0.2f, 0.2f, 0.2f, LMNULL };
    lmdef(DEFMATERIAL, 1, 0, m1);
    lmdef(DEFMATERIAL, 2, 0, m2);
    lmdef(DEFLIGHT, 1, 0, light);
    lmdef(DEFLMODEL, 1, 0, model);
}

static void lighting_on(void)
{
    shademodel(GOURAUD);
    lmbind(LMODEL, 1);
    lmbind(LIGHT0, 1);
    lmbind(MATERIAL, 1);
}

static void callobj_draws_what_immediate_mode_draws(void)
{
    long gid = open_scene();
    unsigned *immediate, *first, *again;
    long lit, differ_first = 0, differ_again = 0;
    /* lmbind(3G): lighting is computed in MVIEWING mode */
    mmode(MVIEWING);
    ortho(-0.5f, W - 0.5f, -0.5f, H - 0.5f, -1, 1);
    define_lighting();
    lighting_on();
    blank();
    lit_scene();
    immediate = snapshot();
    lit = fx_count_not(BLACK_PX);
    makeobj(1);
    lighting_on();
    lit_scene();
    closeobj();
    CHECK(fx_count_not(BLACK_PX) == lit, "drawn while recording");
    blank();
    callobj(1);                 /* the records */
    first = snapshot();
    blank();
    call_often(1);              /* compiles, and replays that */
    blank();
    callobj(1);                 /* the compiled form again */
    again = snapshot();
    for (long i = 0; i < W * H; i++) {
        differ_first += first[i] != immediate[i];
        differ_again += again[i] != immediate[i];
    }
    CHECK(lit > 300, "the scene covers %ld pixels", lit);
    CHECK(fx_distinct(0, 0, W - 1, H - 1, NULL) > 10,
          "the lit scene is not shaded (%d colours)",
          fx_distinct(0, 0, W - 1, H - 1, NULL));
    CHECK(differ_first == 0, "callobj of the records: %ld pixels differ from "
          "immediate mode", differ_first);
    CHECK(differ_again == 0, "compiled callobj: %ld pixels differ from "
          "immediate mode", differ_again);
    free(immediate);
    free(first);
    free(again);
    delobj(1);
    winclose(gid);
}

/* Object 2: [tag 10] red triangle at (4,4) [tag 11] green at (24,4)
 * [tag 12] */
static void make_tagged(void)
{
    makeobj(2);
    maketag(10);
    triangle(red, 4, 4, 12);
    maketag(11);
    triangle(green, 24, 4, 12);
    maketag(12);
    closeobj();
}

static void redraw(void)
{
    blank();
    call_often(2);
}

static void objreplace_after_callobj_changes_the_drawing(void)
{
    long gid = open_scene();
    make_tagged();
    redraw();
    CHECK(fx_pixel(6, 6) == PX_RED, "red before: %08x", fx_pixel(6, 6));
    CHECK(fx_pixel(26, 6) == PX_GREEN, "green before: %08x",
          fx_pixel(26, 6));
    /* objreplace(3G): the calls after tag 11 are overwritten, here the
     * bgnpolygon and colour of the green triangle's run */
    editobj(2);
    objreplace(11);
    bgnpolygon();
    c3f(blue);
    closeobj();
    redraw();
    CHECK(fx_pixel(26, 6) == PX_BLUE, "after objreplace: %08x",
          fx_pixel(26, 6));
    CHECK(fx_pixel(6, 6) == PX_RED, "red after objreplace: %08x",
          fx_pixel(6, 6));
    delobj(2);
    winclose(gid);
}

static void objdelete_and_objinsert_after_callobj(void)
{
    long gid = open_scene();
    float far_corner[2] = { 40, 40 };
    make_tagged();
    redraw();
    CHECK(fx_count_not(BLACK_PX) > 100, "%ld pixels before",
          fx_count_not(BLACK_PX));
    editobj(2);
    objdelete(10, 11);          /* the red triangle goes */
    closeobj();
    redraw();
    CHECK(fx_pixel(6, 6) == BLACK_PX, "red still drawn: %08x",
          fx_pixel(6, 6));
    CHECK(fx_pixel(26, 6) == PX_GREEN, "green lost: %08x", fx_pixel(26, 6));
    editobj(2);
    objinsert(10);
    triangle(blue, 4, 28, 12);
    closeobj();
    redraw();
    CHECK(fx_pixel(6, 30) == PX_BLUE, "inserted triangle: %08x",
          fx_pixel(6, 30));
    CHECK(fx_pixel(26, 6) == PX_GREEN, "green after objinsert: %08x",
          fx_pixel(26, 6));
    /* editobj at the end: a vertex appended after the run ends is a call
     * outside any primitive, which warns when replayed */
    editobj(2);
    deltag(12);
    v2f(far_corner);
    closeobj();
    fx_warn_begin();
    redraw();
    fx_warn_end();
    CHECK(fx_warn_find("v3f") == 1, "%d warnings naming v3f",
          fx_warn_find("v3f"));
    CHECK(fx_pixel(26, 6) == PX_GREEN, "green after deltag: %08x",
          fx_pixel(26, 6));
    delobj(2);
    winclose(gid);
}

static void makeobj_anew_after_callobj(void)
{
    long gid = open_scene();
    makeobj(3);
    triangle(red, 4, 4, 12);
    closeobj();
    blank();
    call_often(3);
    CHECK(fx_pixel(6, 6) == PX_RED, "first: %08x", fx_pixel(6, 6));
    makeobj(3);                 /* makeobj(3G): emptied, recorded anew */
    triangle(green, 24, 24, 12);
    closeobj();
    blank();
    call_often(3);
    CHECK(fx_pixel(6, 6) == BLACK_PX, "old calls replayed: %08x",
          fx_pixel(6, 6));
    CHECK(fx_pixel(26, 26) == PX_GREEN, "new calls: %08x", fx_pixel(26, 26));
    delobj(3);
    winclose(gid);
}

static void bbox2_ahead_of_a_run_skips_it(void)
{
    long gid = open_scene();
    makeobj(4);
    triangle(red, 4, 4, 12);
    bbox2(0, 0, 1000, 1000, 1100, 1100);    /* outside the viewport */
    triangle(green, 24, 24, 12);
    closeobj();
    blank();
    call_often(4);
    CHECK(fx_pixel(6, 6) == PX_RED, "before the box: %08x", fx_pixel(6, 6));
    CHECK(fx_pixel(26, 26) == BLACK_PX, "culled run drawn: %08x",
          fx_pixel(26, 26));
    delobj(4);
    winclose(gid);
}

static void nested_objects_keep_their_order(void)
{
    long gid = open_scene();
    makeobj(5);
    triangle(green, 4, 4, 20);
    closeobj();
    makeobj(6);
    triangle(red, 4, 4, 20);
    callobj(5);                 /* covers the red triangle */
    triangle(blue, 30, 30, 12);
    closeobj();
    blank();
    call_often(6);
    CHECK(fx_pixel(6, 6) == PX_GREEN, "nested object not last: %08x",
          fx_pixel(6, 6));
    CHECK(fx_pixel(32, 32) == PX_BLUE, "run after the nested call: %08x",
          fx_pixel(32, 32));
    /* editing the inner object changes the outer one's drawing */
    makeobj(5);
    closeobj();
    blank();
    call_often(6);
    CHECK(fx_pixel(6, 6) == PX_RED, "emptied inner object still drawn: "
          "%08x", fx_pixel(6, 6));
    delobj(6);
    delobj(5);
    winclose(gid);
}

int main(void)
{
    irisgl_set_output(NULL);
    TEST_RUN(callobj_draws_what_immediate_mode_draws);
    TEST_RUN(objreplace_after_callobj_changes_the_drawing);
    TEST_RUN(objdelete_and_objinsert_after_callobj);
    TEST_RUN(makeobj_anew_after_callobj);
    TEST_RUN(bbox2_ahead_of_a_run_skips_it);
    TEST_RUN(nested_objects_keep_their_order);
    return test_finish();
}
