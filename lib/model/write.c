/* SPDX-License-Identifier: MIT */
/*
 * write.c - writes a model as object data (Appendix C,
 * docs/format-objdata.md): ADDNORM's output.
 *
 * Comments and Material lines come out where they were read (the seed's
 * ADDNORM dropped Material lines).  Coordinates keep every digit the
 * float holds, with at least the two decimals of Appendix C; normals have
 * Appendix C's four decimals.  The output is the same bytes for the same
 * model on every run and in every locale.
 */
#include "model.h"

#include <string.h>


static void put_xyz(FILE *fp, const float p[3])
{
    char a[64], b[64], c[64];

    igl_format_coord(a, sizeof a, p[0]);
    igl_format_coord(b, sizeof b, p[1]);
    igl_format_coord(c, sizeof c, p[2]);
    fprintf(fp, "%7s %7s %7s", a, b, c);
}

static void put_normal(FILE *fp, const float n[3])
{
    char s[3][64];

    igl_format_fixed3(s, n, 4);
    fprintf(fp, "%8s %8s %8s", s[0], s[1], s[2]);
}

static void put_polygon(FILE *fp, const irisgl_model *m,
                        const irisgl_polygon *p)
{
    size_t i;

    fprintf(fp, "%s\n%zu\n", p->kind == IRISGL_VNORM ? "vnorm" : "snorm",
            p->count);
    for (i = 0; i < p->count; i++) {
        const irisgl_vertex *v = &m->vertices[p->first + i];
        put_xyz(fp, v->pos);
        if (p->kind == IRISGL_VNORM) {
            fputc(' ', fp);
            put_normal(fp, v->normal);
        }
        fputc('\n', fp);
    }
    if (p->kind == IRISGL_SNORM) {
        put_normal(fp, p->normal);
        fputc('\n', fp);
    }
    fputc('\n', fp);
}

/* A comment line as read.  The reader drops one CR before the newline
 * (CRLF files), so a comment that itself ends in CR is written with one
 * more: reading it back gives the same text. */
static void put_comment(FILE *fp, const char *text)
{
    size_t n = strlen(text);

    fprintf(fp, "%s%s\n", text, n && text[n - 1] == '\r' ? "\r" : "");
}

IRISGL_API int irisgl_objdata_write(FILE *fp, const irisgl_model *m,
                                    char *err, size_t errlen)
{
    struct igl_errbuf e = {err, errlen};
    struct igl_c_locale loc;
    size_t i;

    if (err && errlen)
        err[0] = '\0';
    igl_c_locale_begin(&loc);
    for (i = 0; i < m->nitems && !ferror(fp); i++) {
        const irisgl_item *it = &m->items[i];
        if (it->type == IRISGL_ITEM_COMMENT)
            put_comment(fp, it->text);
        else if (it->type == IRISGL_ITEM_MATERIAL)
            fprintf(fp, "Material\n%s\n", it->text);
        else
            put_polygon(fp, m, &m->polygons[it->polygon]);
    }
    igl_c_locale_end(&loc);
    return igl_check_written(fp, &e);
}
