/* SPDX-License-Identifier: MIT */
/*
 * zbuffer_help.c - see zbuffer_help.h.
 */
#include "zbuffer_help.h"

#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

long zb_read_z(int x, int y)
{
    unsigned long v = 0;
    long src = SRC_ZBUFFER;
    readsource(src);
    lrectread((Screencoord)x, (Screencoord)y, (Screencoord)x, (Screencoord)y,
              &v);
    readsource(SRC_AUTO);
    return (long)(int32_t)(uint32_t)v;
}

unsigned zb_read_rgba(int x, int y)
{
    unsigned long v = 0;
    lrectread((Screencoord)x, (Screencoord)y, (Screencoord)x, (Screencoord)y,
              &v);
    return (unsigned)(v & 0xffffffffUL);
}

void zb_clear_all(unsigned rgba)
{
    cpack(rgba);
    clear();
    zclear();
}
