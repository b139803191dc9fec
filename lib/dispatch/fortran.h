/* SPDX-License-Identifier: MIT */
/*
 * fortran.h - what the generated FORTRAN entry points share: argument
 * conversion with the library's one-warning rule.
 *
 * The entry points themselves are generated from include/irisgl.h by
 * tools/fortran/genbind.py (docs/fortran.md); gfortran passes every
 * argument by reference and appends one hidden length (size_t) per
 * CHARACTER argument.  IRIS GL's FORTRAN pages give each string an
 * explicit length argument as well (charstr(3G): charst(str, length)).
 */
#ifndef IGL_FORTRAN_H
#define IGL_FORTRAN_H

#include <stddef.h>
#include <stdint.h>

#define IGL_FORTRAN_API __attribute__((visibility("default")))

/* A FORTRAN string made a C string.  Short strings live in buf. */
struct igl_fstr {
    char *s;
    char buf[96];
};

/* Makes s->s the first *length characters of str (hidden: the actual
 * argument's declared length).  A length below 1 gives "" and one above
 * hidden gives the hidden length, each with one warning naming call.
 * trim drops trailing blanks (file names, as FORTRAN OPEN does). */
void igl_fstr_in(struct igl_fstr *s, const char *call, const char *str,
                 const int32_t *length, size_t hidden, int trim);
void igl_fstr_done(struct igl_fstr *s);

/* Copies the C string src into a blank-padded CHARACTER argument. */
void igl_fstr_out(char *dst, size_t hidden, const char *src);

/* A CHARACTER*1 argument (rotate's axis): sets *out to its first
 * character and returns 0, or -1 after a warning when it is empty. */
int igl_fchar(const char *call, const char *c, size_t hidden, char *out);

/* An INTEGER*4 for a C short/unsigned short/unsigned char argument:
 * values outside the C type are clamped with one warning. */
short igl_fshort(const char *call, int32_t v);
unsigned short igl_fushort(const char *call, int32_t v);
unsigned char igl_fuchar(const char *call, int32_t v);

/* INTEGER*4 arrays for C long / unsigned long arrays (LP64: 8 bytes).
 * igl_flongs_in returns n longs (a copy of src, sign- or zero-extended)
 * or NULL after a warning when n is negative or memory runs out;
 * igl_flongs_out stores them back (low 32 bits) and frees them. */
long *igl_flongs_in(const char *call, const int32_t *src, long n,
                    int is_unsigned);
void igl_flongs_out(int32_t *dst, long *tmp, long n);
void igl_flongs_free(long *tmp);

/* Element count of a pixel rectangle x1..x2, y1..y2 (either order), the
 * size lrectread/lrectwrite arrays have. */
long igl_frect_count(long x1, long y1, long x2, long y2);

/* Element count of gethgram's array: 4 x the bins hgram enabled, 0
 * before (pixel_xfer.c). */
long igl_fhgram_count(void);

/* addtopup(3G)'s FORTRAN form addtop: str's %F, %f and %m take the one
 * INTEGER arg, never a second one, and never as a function (menu.c). */
void igl_fortran_addtopup(long pup, const char *str, long arg);

#endif
