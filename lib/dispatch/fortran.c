/* SPDX-License-Identifier: MIT */
/*
 * fortran.c - the FORTRAN binding's argument conversions (fortran.h).
 *
 * The entry points are generated (tools/fortran/genbind.py); what they
 * have in common lives here once: FORTRAN strings with their explicit
 * and hidden lengths, INTEGER*4 values for narrower C types, and
 * INTEGER*4 arrays for the C long arrays of an LP64 machine.  Anything
 * that cannot be honoured gives one warning naming the FORTRAN call
 * (igl_warn) and a harmless value, never a crash.
 */
#include "fortran.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"

void igl_fstr_in(struct igl_fstr *s, const char *call, const char *str,
                 const int32_t *length, size_t hidden, int trim)
{
    struct igl_context *c = igl_context();
    size_t n = 0;
    s->s = s->buf;
    s->buf[0] = 0;
    if (!str || !length) {
        igl_warn(c, call, "string argument missing; taken as empty");
        return;
    }
    if (*length < 0) {
        igl_warn(c, call, "string length %ld is negative; taken as empty",
                 (long)*length);
    } else if (*length == 0) {
        igl_warn(c, call, "string length is 0; taken as empty");
    } else if ((size_t)*length > hidden) {
        igl_warn(c, call, "string length %ld is longer than the string "
                 "(%zu characters); %zu used", (long)*length, hidden, hidden);
        n = hidden;
    } else {
        n = (size_t)*length;
    }
    /* FORTRAN strings are not NUL terminated, but a C caller's may be. */
    const char *nul = memchr(str, 0, n);
    if (nul)
        n = (size_t)(nul - str);
    while (trim && n > 0 && str[n - 1] == ' ')
        n--;
    if (n >= sizeof s->buf && !(s->s = malloc(n + 1))) {
        igl_warn(c, call, "out of memory for a %zu-character string; "
                 "taken as empty", n);
        s->s = s->buf;
        n = 0;
    }
    memcpy(s->s, str, n);
    s->s[n] = 0;
}

void igl_fstr_done(struct igl_fstr *s)
{
    if (s->s != s->buf)
        free(s->s);
    s->s = s->buf;
}

void igl_fstr_out(char *dst, size_t hidden, const char *src)
{
    size_t n = strlen(src);
    if (n > hidden)
        n = hidden;
    memcpy(dst, src, n);
    memset(dst + n, ' ', hidden - n);
}

int igl_fchar(const char *call, const char *ch, size_t hidden, char *out)
{
    *out = 0;
    if (!ch || hidden == 0) {
        igl_warn(igl_context(), call, "empty CHARACTER argument; call "
                 "ignored");
        return -1;
    }
    *out = ch[0];
    return 0;
}

static long clamp(const char *call, const char *type, int32_t v, long lo,
                  long hi)
{
    if (v >= lo && v <= hi)
        return v;
    igl_warn(igl_context(), call, "value %ld does not fit the call's %s "
             "argument; clamped to %ld", (long)v, type, v < lo ? lo : hi);
    return v < lo ? lo : hi;
}

short igl_fshort(const char *call, int32_t v)
{
    return (short)clamp(call, "short", v, SHRT_MIN, SHRT_MAX);
}

unsigned short igl_fushort(const char *call, int32_t v)
{
    return (unsigned short)clamp(call, "unsigned short", v, 0, USHRT_MAX);
}

unsigned char igl_fuchar(const char *call, int32_t v)
{
    return (unsigned char)clamp(call, "unsigned char", v, 0, UCHAR_MAX);
}

long *igl_flongs_in(const char *call, const int32_t *src, long n,
                    int is_unsigned)
{
    long *tmp;
    if (n < 0 || !src) {
        igl_warn(igl_context(), call, "negative array size; call ignored");
        return NULL;
    }
    /* One element more, so that n == 0 still gives a pointer. */
    if ((unsigned long)n >= SIZE_MAX / sizeof *tmp ||
        !(tmp = malloc(((size_t)n + 1) * sizeof *tmp))) {
        igl_warn(igl_context(), call, "out of memory for an array of %ld "
                 "elements; call ignored", n);
        return NULL;
    }
    for (long i = 0; i < n; i++)
        tmp[i] = is_unsigned ? (long)(uint32_t)src[i] : (long)src[i];
    return tmp;
}

void igl_flongs_out(int32_t *dst, long *tmp, long n)
{
    for (long i = 0; i < n; i++)
        dst[i] = (int32_t)(uint32_t)(unsigned long)tmp[i];
    free(tmp);
}

void igl_flongs_free(long *tmp)
{
    free(tmp);
}

long igl_frect_count(long x1, long y1, long x2, long y2)
{
    long w = (x2 > x1 ? x2 - x1 : x1 - x2) + 1;
    long h = (y2 > y1 ? y2 - y1 : y1 - y2) + 1;
    return w * h;
}
