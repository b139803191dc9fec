/* SPDX-License-Identifier: MIT */
/*
 * read.c - the readers of the two polygon formats: ship coordinate
 * files (ADDNORM's input, docs/format-shipcoord.md) and object data files
 * (Appendix C, docs/format-objdata.md).  They share one parser: the
 * object data format is the ship coordinate format without Inside-pt,
 * Area and Halt, with normals written after the coordinates.
 *
 * Where the seed went wrong this parser is strict: keywords are whole
 * words (Appendix A tested first letters, so the h of haze_grey meant
 * Halt), counts are checked against the lines that follow, and every
 * number must be a finite decimal.  Memory grows only with data actually
 * read, so a declared count of 99999999999 costs nothing until the
 * vertices are there.
 */
#include "model.h"

#include <stdlib.h>
#include <string.h>

enum format { SHIPCOORD, OBJDATA };

struct parser {
    enum format fmt;
    struct igl_reader r;
    struct igl_model_builder b;
    struct igl_errbuf *err;
    size_t area;            /* current smoothing group */
    size_t inside;          /* current inside point, or IRISGL_NONE */
};

static int out_of_memory(struct parser *ps)
{
    return igl_fail(&ps->r, "out of memory");
}

/* Reads the next line that carries data for the construct begun at line
 * `from`: blank lines are skipped and comment lines are kept as items
 * (they land just before the construct).  End of file is an error that
 * names what was expected. */
static int read_data_line(struct parser *ps, long from, const char *what)
{
    int got;

    for (;;) {
        got = igl_read_nonblank(&ps->r);
        if (got < 0)
            return -1;
        if (got == 0)
            return igl_fail(&ps->r, "unexpected end of file: expected %s "
                            "(for line %ld)", what, from);
        if (!igl_is_comment_line(ps->r.buf))
            return 0;
        if (igl_add_item(&ps->b, IRISGL_ITEM_COMMENT, ps->r.line,
                         ps->r.buf) < 0)
            return out_of_memory(ps);
    }
}

/* The keyword on the current line, if any. */
static enum igl_keyword keyword_here(struct parser *ps)
{
    int extra;

    return igl_keyword_of(ps->r.buf, &extra);
}

/* A keyword where data was expected. */
static int reject_keyword(struct parser *ps, const char *expected)
{
    enum igl_keyword kw = keyword_here(ps);

    if (kw == IGL_KW_NONE)
        return 0;
    return igl_fail(&ps->r, "expected %s, found '%s'", expected,
                    igl_keyword_name(kw));
}

/* A keyword among the vertex lines means the count was too large. */
static int reject_short_polygon(struct parser *ps, long from,
                                unsigned long long declared,
                                unsigned long long got)
{
    enum igl_keyword kw = keyword_here(ps);

    if (kw == IGL_KW_NONE)
        return 0;
    return igl_fail(&ps->r, "count mismatch: the polygon at line %ld "
                    "declares %llu vertices but '%s' follows after %llu",
                    from, declared, igl_keyword_name(kw), got);
}

static int read_count(struct parser *ps, long from,
                      unsigned long long *count)
{
    char *tok[2];
    char q[64];
    const char *why;

    if (read_data_line(ps, from, "a vertex count") < 0)
        return -1;
    if (reject_keyword(ps, "a vertex count") < 0)
        return -1;
    if (igl_split(ps->r.buf, tok, 2) != 1)
        return igl_fail(&ps->r, "expected one vertex count on this line");
    if (igl_parse_count(tok[0], count, &why) < 0)
        return igl_fail(&ps->r, "vertex count '%s' is %s",
                        igl_quote(q, sizeof q, tok[0]), why);
    if (*count < 3)
        return igl_fail(&ps->r, "a polygon needs at least 3 vertices, "
                        "not %llu", *count);
    return 0;
}

static int nonzero_normal(struct parser *ps, const float n[3])
{
    if (n[0] == 0 && n[1] == 0 && n[2] == 0)
        return igl_fail(&ps->r, "zero-length normal");
    return 0;
}

/* Reads `declared` vertex lines of a polygon begun at line `from`. */
static int read_vertices(struct parser *ps, int kind, long from,
                         unsigned long long declared)
{
    int with_normal = ps->fmt == OBJDATA && kind == IRISGL_VNORM;
    size_t n = with_normal ? 6 : 3;
    const char *what = with_normal ? "x y z nx ny nz" : "x y z";
    unsigned long long i;
    float v[6];

    for (i = 0; i < declared; i++) {
        if (read_data_line(ps, from, "a vertex line") < 0 ||
            reject_short_polygon(ps, from, declared, i) < 0 ||
            igl_parse_numbers(&ps->r, v, n, what) < 0)
            return -1;
        if (with_normal && nonzero_normal(ps, v + 3) < 0)
            return -1;
        if (igl_add_vertex(&ps->b, v, with_normal ? v + 3 : NULL) < 0)
            return out_of_memory(ps);
    }
    return 0;
}

/* Object data snorm: one "nx ny nz" line after the vertices. */
static int read_surface_normal(struct parser *ps, long from, float n[3])
{
    if (read_data_line(ps, from, "the surface normal line") < 0)
        return -1;
    if (keyword_here(ps) != IGL_KW_NONE)
        return igl_fail(&ps->r, "the snorm polygon at line %ld has no "
                        "surface normal line after its vertices", from);
    if (igl_parse_numbers(&ps->r, n, 3, "nx ny nz") < 0)
        return -1;
    return nonzero_normal(ps, n);
}

/* Object data gives the normals; the polygon's own normal is the one
 * given (snorm) or the normalised mean of its vertex normals (vnorm). */
static void set_given_normals(irisgl_model *m, irisgl_polygon *p,
                              const float sn[3])
{
    double sum[3] = {0, 0, 0};
    size_t i, k;

    for (i = 0; i < p->count; i++) {
        irisgl_vertex *v = &m->vertices[p->first + i];
        if (p->kind == IRISGL_SNORM)
            memcpy(v->normal, sn, sizeof v->normal);
        for (k = 0; k < 3; k++)
            sum[k] += v->normal[k];
    }
    if (p->kind == IRISGL_SNORM) {
        /* docs/format-objdata.md: kept as given, so that writing the
         * model back gives the same file */
        memcpy(p->normal, sn, sizeof p->normal);
        return;
    }
    if (igl_normalize3(sum) == 0)
        for (k = 0; k < 3; k++)
            sum[k] = m->vertices[p->first].normal[k];
    for (k = 0; k < 3; k++)
        p->normal[k] = (float)sum[k];
}

static int read_polygon(struct parser *ps, int kind)
{
    irisgl_polygon p;
    unsigned long long declared;
    float sn[3] = {0, 0, 0};

    memset(&p, 0, sizeof p);
    p.kind = kind;
    p.line = ps->r.line;
    p.area = ps->area;
    p.inside = ps->inside;
    if (ps->fmt == SHIPCOORD && ps->inside == IRISGL_NONE)
        return igl_fail(&ps->r, "polygon before any Inside-pt (every "
                        "subobject needs an inside point)");
    if (read_count(ps, p.line, &declared) < 0)
        return -1;
    p.first = ps->b.m->nvertices;
    if (read_vertices(ps, kind, p.line, declared) < 0)
        return -1;
    p.count = ps->b.m->nvertices - p.first;
    if (ps->fmt == OBJDATA) {
        if (kind == IRISGL_SNORM && read_surface_normal(ps, p.line, sn) < 0)
            return -1;
        set_given_normals(ps->b.m, &p, sn);
    }
    if (igl_add_polygon(&ps->b, &p) < 0)
        return out_of_memory(ps);
    return 0;
}

static int read_inside(struct parser *ps)
{
    long from = ps->r.line;
    float pt[3];

    if (read_data_line(ps, from, "the inside point 'x y z'") < 0 ||
        reject_keyword(ps, "the inside point 'x y z'") < 0 ||
        igl_parse_numbers(&ps->r, pt, 3, "x y z") < 0)
        return -1;
    if (igl_add_inside(&ps->b, pt) < 0)
        return out_of_memory(ps);
    ps->inside = ps->b.m->ninside - 1;
    ps->area++;     /* a new subobject never smooths with the last one */
    return 0;
}

static int read_material(struct parser *ps)
{
    long from = ps->r.line;
    char *tok[2];
    char q[64];
    enum igl_keyword kw;

    if (read_data_line(ps, from, "a material name") < 0)
        return -1;
    kw = keyword_here(ps);
    if (kw != IGL_KW_NONE)
        return igl_fail(&ps->r, "expected a material name after Material "
                        "(line %ld), found '%s'", from,
                        igl_keyword_name(kw));
    if (igl_split(ps->r.buf, tok, 2) != 1)
        return igl_fail(&ps->r, "a material name is one word");
    if (!igl_valid_material_name(tok[0]))
        return igl_fail(&ps->r, "invalid material name '%s' (letters, "
                        "digits, '_', '.' and '-' only)",
                        igl_quote(q, sizeof q, tok[0]));
    if (igl_add_item(&ps->b, IRISGL_ITEM_MATERIAL, from, tok[0]) < 0)
        return out_of_memory(ps);
    return 0;
}

/* A line that is not a keyword: say what it most likely is. */
static int unknown_line(struct parser *ps)
{
    char *tok[1];
    char q[64];
    float f;
    const char *why;

    igl_split(ps->r.buf, tok, 1);
    if (igl_parse_float(tok[0], &f, &why) == 0)
        return igl_fail(&ps->r, "numbers where a keyword was expected "
                        "(does the last polygon's vertex count match its "
                        "vertex lines?)");
    return igl_fail(&ps->r, "unknown command '%s'",
                    igl_quote(q, sizeof q, tok[0]));
}

static int not_in_objdata(struct parser *ps, enum igl_keyword kw)
{
    return igl_fail(&ps->r, "'%s' belongs to ship coordinate files, not "
                    "object data (run addnorm first?)",
                    igl_keyword_name(kw));
}

/* One top-level line.  Returns 1 to go on, 0 at Halt, -1 on error. */
static int parse_line(struct parser *ps)
{
    int extra;
    enum igl_keyword kw;

    if (igl_is_comment_line(ps->r.buf)) {
        if (igl_add_item(&ps->b, IRISGL_ITEM_COMMENT, ps->r.line,
                         ps->r.buf) < 0)
            return out_of_memory(ps);
        return 1;
    }
    kw = igl_keyword_of(ps->r.buf, &extra);
    if (kw == IGL_KW_NONE)
        return unknown_line(ps);
    if (extra)
        return igl_fail(&ps->r, "unexpected text after '%s'%s",
                        igl_keyword_name(kw),
                        kw == IGL_KW_MATERIAL
                            ? " (the name goes on the next line)"
                            : " (one keyword per line)");
    if (ps->fmt == OBJDATA &&
        (kw == IGL_KW_INSIDE || kw == IGL_KW_AREA || kw == IGL_KW_HALT))
        return not_in_objdata(ps, kw);
    switch (kw) {
    case IGL_KW_INSIDE: return read_inside(ps) < 0 ? -1 : 1;
    case IGL_KW_AREA: ps->area++; return 1;
    case IGL_KW_MATERIAL: return read_material(ps) < 0 ? -1 : 1;
    case IGL_KW_VNORM: return read_polygon(ps, IRISGL_VNORM) < 0 ? -1 : 1;
    case IGL_KW_SNORM: return read_polygon(ps, IRISGL_SNORM) < 0 ? -1 : 1;
    case IGL_KW_HALT: return 0;
    case IGL_KW_NONE: break;
    }
    return unknown_line(ps);
}

static int parse(enum format fmt, FILE *fp, const char *name,
                 irisgl_model **out, char *err, size_t errlen)
{
    struct igl_errbuf e = {err, errlen};
    struct parser ps;
    int got, rc = 0;

    *out = NULL;
    if (!name)
        name = "(input)";
    memset(&ps, 0, sizeof ps);
    ps.fmt = fmt;
    ps.err = &e;
    ps.inside = IRISGL_NONE;
    igl_reader_init(&ps.r, fp, name, &e);
    if (igl_builder_init(&ps.b, name) < 0) {
        igl_reader_done(&ps.r);
        igl_error_at(&e, name, 0, "out of memory");
        return -1;
    }
    while ((got = igl_read_nonblank(&ps.r)) == 1)
        if ((rc = parse_line(&ps)) <= 0)
            break;
    igl_reader_done(&ps.r);
    if (got < 0 || rc < 0) {
        irisgl_model_free(ps.b.m);
        return -1;
    }
    *out = ps.b.m;
    return 0;
}

static int load(enum format fmt, const char *path, irisgl_model **out,
                char *err, size_t errlen)
{
    struct igl_errbuf e = {err, errlen};
    FILE *fp = igl_open(path, &e);
    int rc;

    *out = NULL;
    if (!fp)
        return -1;
    rc = parse(fmt, fp, path, out, err, errlen);
    fclose(fp);
    return rc;
}

IRISGL_API int irisgl_shipcoord_read(FILE *fp, const char *name,
                                     irisgl_model **out, char *err,
                                     size_t errlen)
{
    return parse(SHIPCOORD, fp, name, out, err, errlen);
}

IRISGL_API int irisgl_shipcoord_load(const char *path, irisgl_model **out,
                                     char *err, size_t errlen)
{
    return load(SHIPCOORD, path, out, err, errlen);
}

IRISGL_API int irisgl_objdata_read(FILE *fp, const char *name,
                                   irisgl_model **out, char *err,
                                   size_t errlen)
{
    return parse(OBJDATA, fp, name, out, err, errlen);
}

IRISGL_API int irisgl_objdata_load(const char *path, irisgl_model **out,
                                   char *err, size_t errlen)
{
    return load(OBJDATA, path, out, err, errlen);
}
