/* SPDX-License-Identifier: MIT */
/*
 * threads.c - the library's own entry points for the rasterizing
 * threads (irisgl_set_threads, irisgl_get_threads; include/irisgl.h),
 * kept apart from band_pool.c so that the pool, which the drawing
 * stages call, calls nothing above it.
 */
#include "bands.h"

void irisgl_set_threads(int n)
{
    igl_bands_set_threads(igl_context(), n);
}

int irisgl_get_threads(void)
{
    return igl_bands_threads(igl_context());
}
