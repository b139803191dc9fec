/* SPDX-License-Identifier: MIT */
/*
 * raster_help.c - see raster_help.h.
 */
#include "raster_help.h"

#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- helpers ------------------------------------------------------------ */

/* A bgnpolygon in user coordinates (xy pairs). */
void rt_polygon_user(const double *xy, int n)
{
    bgnpolygon();
    for (int i = 0; i < n; i++)
        fx_vtx2(xy[2 * i], xy[2 * i + 1]);
    endpolygon();
}

void rt_user_to_fixed(const double *xy, int n, int32_t *X, int32_t *Y)
{
    for (int i = 0; i < n; i++) {
        X[i] = fx_user_fixed(xy[2 * i]);
        Y[i] = fx_user_fixed(xy[2 * i + 1]);
    }
}

/* Is exactly the rectangle x0..x1, y0..y1 (inclusive) drawn once? */
long rt_only_rect(int x0, int x1, int y0, int y1, const char *what)
{
    int w, h;
    long bad = 0;
    fx_size(&w, &h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int want = x >= x0 && x <= x1 && y >= y0 && y <= y1;
            int got = fx_red(x, y);
            if (got != want) {
                if (bad < 4)
                    test_note("%s: pixel (%d,%d) drawn %d times, want %d",
                              what, x, y, got, want);
                bad++;
            }
        }
    return bad;
}

unsigned rt_pixel(int x, int y)
{
    int w, h;
    fx_size(&w, &h);
    return fx_draw_pixels()[(size_t)y * w + x];
}
