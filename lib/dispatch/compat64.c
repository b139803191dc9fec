/* SPDX-License-Identifier: MIT */
/*
 * compat64.c - the sized forms of the calls whose out-parameters SGI
 * typed long *.  On the IRIS long was 32 bits, so period programs pass
 * the address of an int as often as of a long; the header's macros
 * (irisgl.h, "64-bit out-parameters") pass the size of each variable
 * along, and these functions call the real entry point with longs of
 * their own and store each value in as many bytes as the caller's
 * variable has.  docs/porting.md, "64-bit", has the design.
 */
#define IRISGL_NO_SIZED_OUT     /* this file calls the real functions */
#include "irisgl.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"

/* Stores v in the integer of size bytes at dst.  The sizes an integer
 * variable can have are 1, 2, 4 and 8; anything larger (a caller who
 * passed a pointer to an array of longs, say) gets a long in its first
 * bytes.  No other size is written to, so no store ever goes beyond the
 * caller's variable. */
static void store_sized(void *dst, size_t size, long v)
{
    if (!dst)
        return;
    if (size == sizeof(int8_t)) {
        int8_t n = (int8_t)v;
        memcpy(dst, &n, sizeof n);
    } else if (size == sizeof(int16_t)) {
        int16_t n = (int16_t)v;
        memcpy(dst, &n, sizeof n);
    } else if (size == sizeof(int32_t)) {
        int32_t n = (int32_t)v;
        memcpy(dst, &n, sizeof n);
    } else if (size == sizeof(int64_t)) {
        int64_t n = (int64_t)v;
        memcpy(dst, &n, sizeof n);
    } else if (size >= sizeof v) {
        memcpy(dst, &v, sizeof v);
    }
}

void irisgl_sized_out2(irisgl_out2_fn call, void *a, size_t a_size,
                       void *b, size_t b_size)
{
    long va = 0, vb = 0;
    if (!call)
        return;
    /* the real call sees NULL where the caller passed NULL, so calls that
     * skip a NULL out-parameter keep doing so */
    call(a ? &va : NULL, b ? &vb : NULL);
    store_sized(a, a_size, va);
    store_sized(b, b_size, vb);
}

void irisgl_sized_out4(irisgl_out4_fn call, void *a, size_t a_size,
                       void *b, size_t b_size, void *c, size_t c_size,
                       void *d, size_t d_size)
{
    long va = 0, vb = 0, vc = 0, vd = 0;
    if (!call)
        return;
    call(a ? &va : NULL, b ? &vb : NULL, c ? &vc : NULL, d ? &vd : NULL);
    store_sized(a, a_size, va);
    store_sized(b, b_size, vb);
    store_sized(c, c_size, vc);
    store_sized(d, d_size, vd);
}

void irisgl_sized_outn(irisgl_outn_fn call, size_t n, void *array,
                       size_t element_size)
{
    unsigned char *dst = array;
    long *v;
    if (!call || !array || n == 0)
        return;
    if (!(v = calloc(n, sizeof *v))) {
        igl_warn(igl_context(), "irisgl_sized_outn",
                 "out of memory for %zu values (ignored)", n);
        return;
    }
    call(v);
    for (size_t i = 0; i < n; i++)
        store_sized(dst + i * element_size, element_size, v[i]);
    free(v);
}

void irisgl_sized_getcursor(short *index, Colorindex *color,
                            Colorindex *wtm, void *b, size_t b_size)
{
    Boolean on = 0;
    getcursor(index, color, wtm, b ? &on : NULL);
    store_sized(b, b_size, on);
}
