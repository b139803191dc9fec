/* SPDX-License-Identifier: MIT */
/*
 * test_relative.c - the relative move and draw calls in all their typed
 * forms (rmv, rdr: float, Icoord and Scoord, 3-D and 2-D).  rmv(3G) and
 * rdr(3G): the new current graphics position is the old one plus the
 * offsets, and rdr draws a line from the old position to the new one.
 * In a window whose integer coordinates are pixel centres, each drawn
 * line lights exactly the pixels between its ends.
 */
#include <stdlib.h>

#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

static int lit(int x, int y)
{
    int w, h;
    fx_size(&w, &h);
    return fx_draw_pixels()[(size_t)y * w + x] != 0;
}

/* Whether (x, y) lies on one of the segments the walk below draws. */
static int on_walk(int x, int y)
{
    return (y == 2 && x >= 2 && x <= 12) ||     /* rdr2i(10, 0) */
           (x == 12 && y >= 7 && y <= 12) ||     /* rmv2s(0, 5), rdr2s(0, 5) */
           (y == 12 && x >= 5 && x <= 12) ||     /* rdri(-7, 0, 0) */
           (x == 5 && y >= 14 && y <= 20) ||     /* rmvi, rdrs */
           (y == 20 && x >= 5 && x <= 25) ||     /* rdr(20, 0, 0) */
           (x == 25 && y >= 24 && y <= 28);      /* rmv2, rdr2 */
}

static void relative_walk(void)
{
    long gid = fx_window(32, 32, 0);
    long wrong = 0;
    cpack(0xffffffff);
    move2i(2, 2);
    rdr2i(10, 0);
    rmv2s(0, 5);
    rdr2s(0, 5);
    rdri(-7, 0, 0);
    rmvi(0, 2, 0);
    rdrs(0, 6, 0);
    rdr(20.0f, 0.0f, 0.0f);
    rmv2(0.0f, 4.0f);
    rdr2(0.0f, 4.0f);
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++)
            if (lit(x, y) != on_walk(x, y) && wrong++ < 4)
                CHECK(0, "pixel (%d, %d) is %s", x, y,
                      lit(x, y) ? "lit" : "dark");
    CHECK(wrong == 0, "%ld pixels differ from the walk", wrong);
    winclose(gid);
}

/* rmv's z offset moves the position in depth: with the z-buffer on and
 * an ortho that maps z, a line drawn after rmvs(0, 0, -1) lies behind
 * one drawn at z 0 across it (the eye looks down -z), and one drawn after
 * rmvi(0, 0, 2) from there lies in front of it. */
static void relative_depth(void)
{
    long gid = fx_window(16, 16, 0);
    ortho(-0.5f, 15.5f, -0.5f, 15.5f, -10.0f, 10.0f);
    zbuffer(TRUE);
    zclear();
    cpack(0xff0000ff);
    move2i(0, 8);
    rdr2i(15, 0);                       /* red at z 0 */
    cpack(0xff00ff00);
    move(8.0f, 0.0f, 0.0f);
    rmvs(0, 0, -1);                     /* further away: z = -1 */
    rdrs(0, 15, 0);                     /* green, behind the red */
    CHECK(fx_rgba(8, 8) == 0xff0000ffu, "the red line in front: %08x",
          fx_rgba(8, 8));
    CHECK(fx_rgba(8, 3) == 0xff00ff00u, "the green line elsewhere: %08x",
          fx_rgba(8, 3));
    cpack(0xffff0000);
    move(4.0f, 0.0f, -1.0f);
    rmvi(0, 0, 2);                      /* nearer: z = +1 */
    rdri(0, 15, 0);                     /* blue, in front of the red */
    CHECK(fx_rgba(4, 8) == 0xffff0000u, "the blue line in front: %08x",
          fx_rgba(4, 8));
    winclose(gid);
}

int main(void)
{
    TEST_RUN(relative_walk);
    TEST_RUN(relative_depth);
    return test_finish();
}
