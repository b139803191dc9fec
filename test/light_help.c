/* SPDX-License-Identifier: MIT */
/*
 * light_help.c - see light_help.h.
 */
#include "light_help.h"

#include "glfix.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const Matrix lt_identity = {
    { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 }
};

/* The lmdef tables are global: every definition gets a fresh index. */
short lt_next_index[3] = { 1, 1, 1 };

short lt_define(short deftype, const float *props)
{
    int t = deftype == DEFMATERIAL ? 0 : deftype == DEFLIGHT ? 1 : 2;
    short k = lt_next_index[t]++;
    lmdef(deftype, k, 0, props);
    return k;
}

long lt_lit_window(void)
{
    long gid = fx_open(32, 32, 0);
    mmode(MVIEWING);
    ortho(-4, 4, -4, 4, -10, 10);
    loadmatrix(lt_identity);
    return gid;
}

void lt_bind(short mat, short lm, short light)
{
    lmbind(MATERIAL, mat);
    lmbind(LMODEL, lm);
    lmbind(LIGHT0, light);
}

void lt_nrm(double x, double y, double z)
{
    float n[3] = { (float)x, (float)y, (float)z };
    n3f(n);
}

/* The vertices of the square -2..2 at depth z (pixels 8..23 at 4 pixels
 * a unit), counter-clockwise. */
void lt_square_vertices(double z)
{
    fx_vtx3(-2, -2, z);
    fx_vtx3(2, -2, z);
    fx_vtx3(2, 2, z);
    fx_vtx3(-2, 2, z);
}

/* That square in z = 0 with one normal given before its first vertex. */
void lt_square(double nx, double ny, double nz)
{
    lt_nrm(nx, ny, nz);
    bgnpolygon();
    lt_square_vertices(0);
    endpolygon();
}

unsigned lt_centre(void)
{
    return fx_pixel(16, 16);
}
