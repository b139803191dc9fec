/* SPDX-License-Identifier: MIT */
/*
 * strings.c - the string helpers of the base kit (see base.h): the one
 * strdup and the one "file:line: message" formatter that every reader
 * of the library and every tool reports its problems with.
 */
#include "base.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *igl_strdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = malloc(n);

    if (p)
        memcpy(p, s, n);
    return p;
}

int igl_vformat_at(char *err, size_t errlen, const char *name, long line,
                   const char *fmt, va_list ap)
{
    int n = 0;

    if (!err || errlen == 0)
        return -1;
    err[0] = '\0';
    if (name && line > 0)
        n = snprintf(err, errlen, "%s:%ld: ", name, line);
    else if (name)
        n = snprintf(err, errlen, "%s: ", name);
    if (n < 0)
        n = 0;
    if ((size_t)n < errlen)
        vsnprintf(err + n, errlen - (size_t)n, fmt, ap);
    return -1;
}

int igl_format_at(char *err, size_t errlen, const char *name, long line,
                  const char *fmt, ...)
{
    va_list ap;

    va_start(ap, fmt);
    igl_vformat_at(err, errlen, name, line, fmt, ap);
    va_end(ap);
    return -1;
}
