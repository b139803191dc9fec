/* SPDX-License-Identifier: MIT */
/*
 * grow.c - the one growable array (see base.h): every stage, tool and
 * bench that keeps a list of unknown length grows it here.
 */
#include "base.h"

#include <stdint.h>
#include <stdlib.h>

void *igl_grow(void *array, size_t *cap, size_t need, size_t elem)
{
    size_t ncap;
    void *p;

    if (array && need <= *cap)
        return array;
    ncap = *cap ? *cap : 16;
    while (ncap < need) {
        if (ncap > SIZE_MAX / 2)
            return NULL;
        ncap *= 2;
    }
    if (elem && ncap > SIZE_MAX / elem)
        return NULL;
    p = realloc(array, elem ? ncap * elem : 1);
    if (!p)
        return NULL;
    *cap = ncap;
    return p;
}
