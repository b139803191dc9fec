/* SPDX-License-Identifier: MIT */
/*
 * raster_help.h - helpers shared by the test_raster_* programs: polygons
 * drawn in user coordinates, counts of drawn pixels, the mixed triangle
 * grids of the watertightness cases.
 */
#ifndef TEST_RASTER_HELP_H
#define TEST_RASTER_HELP_H

#include <stdint.h>

#include "glfix.h"

/* ---- helpers ------------------------------------------------------------ */

/* A bgnpolygon in user coordinates (xy pairs). */
void rt_polygon_user(const double *xy, int n);

void rt_user_to_fixed(const double *xy, int n, int32_t *X, int32_t *Y);

/* Is exactly the rectangle x0..x1, y0..y1 (inclusive) drawn once? */
long rt_only_rect(int x0, int x1, int y0, int y1, const char *what);

unsigned rt_pixel(int x, int y);

#endif
