/* SPDX-License-Identifier: MIT */
/*
 * model.h - internal helpers shared by the model-format files in
 * lib/model/: the line reader with its "file:line: message" errors,
 * number and keyword parsing, the C-locale guard and the building blocks
 * of irisgl_model.
 *
 * Nothing here is exported (the library is built with hidden visibility
 * and these names carry the igl_ prefix).
 */
#ifndef IGL_MODEL_H
#define IGL_MODEL_H

#include "base.h"
#include "vec.h"
#include "irisgl.h"

#include <locale.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

/* --- errors ------------------------------------------------------------ */

/* Where a reader reports its first problem. */
struct igl_errbuf {
    char *buf;
    size_t len;
};

/* Formats "name:line: message" (or "name: message" when line <= 0). */
void igl_error_at(struct igl_errbuf *e, const char *name, long line,
                  const char *fmt, ...) __attribute__((format(printf, 4, 5)));
void igl_error_vat(struct igl_errbuf *e, const char *name, long line,
                   const char *fmt, va_list ap);

/* A message without file name or line (API misuse, write errors). */
void igl_error_plain(struct igl_errbuf *e, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Copies at most max bytes of s into out (outlen bytes) for quoting in a
 * message: control bytes become \xNN, long text ends in "...". */
const char *igl_quote(char *out, size_t outlen, const char *s);

/* --- locale -------------------------------------------------------------- */

/* Numbers are read and written with '.' whatever setlocale() a program
 * made: the guard switches this thread to the C locale for a while. */
struct igl_c_locale {
    locale_t c, old;
};
void igl_c_locale_begin(struct igl_c_locale *g);
void igl_c_locale_end(struct igl_c_locale *g);

/* --- text input ---------------------------------------------------------- */

/* Reads a stream line by line, of any length, counting lines. */
struct igl_reader {
    FILE *fp;
    const char *name;       /* for messages */
    struct igl_errbuf *err;
    long line;              /* number of the line last read */
    char *buf;              /* the line, NUL-terminated, no line end */
    size_t len, cap;
    struct igl_c_locale loc;
};

/* Starts reading fp: clears the error buffer and switches to the C
 * locale until igl_reader_done. */
void igl_reader_init(struct igl_reader *r, FILE *fp, const char *name,
                     struct igl_errbuf *err);
void igl_reader_done(struct igl_reader *r);

/* fopen(path, "r"), reporting "path: cannot open: reason" on failure. */
FILE *igl_open(const char *path, struct igl_errbuf *e);

/* Reads the next line into r->buf.  Returns 1, 0 at end of file, or -1
 * after reporting an error (read error, NUL byte, out of memory). */
int igl_read_line(struct igl_reader *r);

/* Reads the next line that is not blank; same results as igl_read_line. */
int igl_read_nonblank(struct igl_reader *r);

/* Reports "name:line: message" at the reader's current line; returns -1. */
int igl_fail(struct igl_reader *r, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* --- tokens -------------------------------------------------------------- */

int igl_is_blank_line(const char *s);
int igl_is_comment_line(const char *s);      /* first non-blank is '#' */

/* Splits s in place at blanks into at most max tokens; returns how many
 * tokens the line has (which may exceed max: the extra are not stored). */
size_t igl_split(char *s, char **tok, size_t max);

/* ASCII-only case-insensitive comparison (locale independent, so the
 * Turkish dotless i cannot break "Inside-pt"). */
int igl_casecmp(const char *a, const char *b);

/* The keywords of the ship coordinate and object data formats. */
enum igl_keyword {
    IGL_KW_NONE = 0,
    IGL_KW_INSIDE,          /* Inside-pt, inside */
    IGL_KW_AREA,
    IGL_KW_MATERIAL,
    IGL_KW_VNORM,
    IGL_KW_SNORM,
    IGL_KW_HALT
};

/* The keyword a line holds: the whole first token, case-insensitively
 * (never its first letter, the seed's defect).  *extra is set when more
 * text follows the keyword on the line. */
enum igl_keyword igl_keyword_of(const char *line, int *extra);
const char *igl_keyword_name(enum igl_keyword kw);

/* A material name: one or more of [A-Za-z0-9_.-]. */
int igl_valid_material_name(const char *s);

/* Parses a decimal number (sign, digits, optional fraction and exponent;
 * no hex, no NaN, no infinity) that a float can hold.  Returns 0, or -1
 * with a reason ("not a number", ...) in *why. */
int igl_parse_float(const char *tok, float *out, const char **why);

/* Parses a count: decimal digits only.  Returns 0, or -1 with *why. */
int igl_parse_count(const char *tok, unsigned long long *out,
                    const char **why);

/* Reads the current line as exactly n numbers into out (n <= 6);
 * what names them in messages ("x y z").  Returns 0 or -1 (reported). */
int igl_parse_numbers(struct igl_reader *r, float *out, size_t n,
                      const char *what);

/* --- number output ------------------------------------------------------- */

/* Formats v with exactly decimals digits after the point, never "-0.00". */
void igl_format_fixed(char *out, size_t outlen, double v, int decimals);

/* Formats the three components of v with igl_format_fixed. */
void igl_format_fixed3(char out[3][64], const float v[3], int decimals);

/* Formats a coordinate: at least 2 decimals, as few more as reproduce the
 * float exactly, exponent form for values fixed notation cannot hold. */
void igl_format_coord(char *out, size_t outlen, float v);

/* Flushes fp; on a write error puts "write error: reason" (no file
 * name: the caller knows it) into e and returns -1. */
int igl_check_written(FILE *fp, struct igl_errbuf *e);

/* --- building a model ---------------------------------------------------- */

/* A model with its capacities, for the readers. */
struct igl_model_builder {
    irisgl_model *m;
    size_t cap_items, cap_polygons, cap_vertices, cap_inside;
    size_t cur_material;    /* the last Material item, or IRISGL_NONE */
};

int igl_builder_init(struct igl_model_builder *b, const char *name);
int igl_add_item(struct igl_model_builder *b, int type, long line,
                 const char *text);
int igl_add_vertex(struct igl_model_builder *b, const float pos[3],
                   const float normal[3]);
int igl_add_inside(struct igl_model_builder *b, const float p[3]);
/* Appends polygon p (its vertices already added, first..nvertices-1) and
 * the item that places it in the file. */
int igl_add_polygon(struct igl_model_builder *b, const irisgl_polygon *p);

#endif
