/* SPDX-License-Identifier: MIT */
/*
 * objmaker.c - OBJMAKER (thesis IV.E, Appendix B, Figure 4.4):
 * turns a model into C source that draws it with IRIS GL calls.
 *
 * The drawing function follows Figure 4.4: each vertex-normal polygon is
 * xyznormal()/pmv() then xyznormal()/pdr() per vertex and pclos(); a
 * surface-normal polygon gets its one xyznormal() before the first vertex
 * (correct under every shade model), or with thesis_order just before
 * pclos() as Figure 4.4 prints it.  The xyznormal() helper OBJMAKER
 * appends is emitted static, so several generated files link together.
 * Each Material line becomes lmbind(MATERIAL, k), k the material's
 * 1-based position in materials.lib, so every ship generated against one
 * library agrees on the indices; <function>_materials() lmdef's exactly
 * the materials used.
 *
 * The output compiles warning-free as C89 (K&R definitions, explicit
 * return types, declarations before statements) and, with prototypes,
 * as C11 with -Wall -Wextra.  It depends on nothing but the model, the
 * library and the options, so it is the same bytes on every run.
 */
#include "model.h"

#include <stdlib.h>
#include <string.h>

/* lmdef and lmbind take a short index. */
#define MAX_LMDEF_INDEX 32767

struct omaker {
    FILE *fp;
    const irisgl_model *m;
    const irisgl_matlib *lib;
    const irisgl_objmaker_options *opt;
    const char *fn;
    long *libindex;         /* per item: library entry of a Material */
    unsigned char *used;    /* per library entry: bound somewhere */
    size_t nused;
};

/* --- checks made before a byte is written --------------------------------- */

static int c_keyword(const char *s)
{
    static const char *const words[] = {
        "auto", "break", "case", "char", "const", "continue", "default",
        "do", "double", "else", "enum", "extern", "float", "for", "goto",
        "if", "inline", "int", "long", "register", "restrict", "return",
        "short", "signed", "sizeof", "static", "struct", "switch",
        "typedef", "union", "unsigned", "void", "volatile", "while",
        "_Alignas", "_Alignof", "_Atomic", "_Bool", "_Complex",
        "_Generic", "_Imaginary", "_Noreturn", "_Static_assert",
        "_Thread_local", "xyznormal",
    };
    size_t i;

    for (i = 0; i < sizeof words / sizeof words[0]; i++)
        if (strcmp(s, words[i]) == 0)
            return 1;
    return 0;
}

IRISGL_API int irisgl_objmaker_valid_function(const char *s)
{
    const char *p;

    if (!s)
        return 0;
    if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || *s == '_'))
        return 0;
    for (p = s; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
              (*p >= '0' && *p <= '9') || *p == '_'))
            return 0;
    return !c_keyword(s);
}

static int resolve_materials(struct omaker *om, struct igl_errbuf *e)
{
    const irisgl_model *m = om->m;
    char q[80];
    size_t i;

    for (i = 0; i < m->nitems; i++) {
        const irisgl_item *it = &m->items[i];
        long k;
        if (it->type != IRISGL_ITEM_MATERIAL)
            continue;
        k = irisgl_matlib_find(om->lib, it->text);
        if (k == 0) {
            igl_error_at(e, m->name, it->line, "unknown material '%s'%s",
                         igl_quote(q, sizeof q, it->text),
                         om->lib ? "" : " (no material library given)");
            return -1;
        }
        if (k > MAX_LMDEF_INDEX) {
            igl_error_at(e, m->name, it->line, "material '%s' is entry %ld "
                         "of %s; lmdef indices end at %d",
                         igl_quote(q, sizeof q, it->text), k,
                         om->lib->name, MAX_LMDEF_INDEX);
            return -1;
        }
        om->libindex[i] = k;
        if (!om->used[k - 1]) {
            om->used[k - 1] = 1;
            om->nused++;
        }
    }
    return 0;
}

/* --- comments ------------------------------------------------------------- */

/* Text that goes inside a generated comment: nothing in it may end the
 * comment, open a nested one (-Wcomment) or form a trigraph. */
static void put_comment_text(FILE *fp, const char *s)
{
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if ((c == '*' && s[1] == '/') || (c == '/' && s[1] == '*') ||
            (c == '?' && s[1] == '?')) {
            fputc(c, fp);
            fputc(' ', fp);
        } else if (c < 0x20 || c == 0x7f) {
            fputc('?', fp);
        } else {
            fputc(c, fp);
        }
    }
}

/* A '#' line's text is a complete C comment already (Appendix C writes
 * "#/ * HULL * /"); OBJMAKER copied such text as it stood. */
static int single_c_comment(const char *s, size_t len)
{
    char *end;

    if (len < 4 || strncmp(s, "/*", 2) != 0)
        return 0;
    end = strstr(s + 2, "*/");
    if (!end || (size_t)(end - s) != len - 2 || strstr(s + 1, "/*"))
        return 0;
    for (; *s; s++)
        if ((unsigned char)*s < 0x20 || (s[0] == '?' && s[1] == '?'))
            return 0;
    return 1;
}

/* The text of a '#' line without the '#' and the blanks around it. */
static char *comment_text(const char *line)
{
    const char *hash = strchr(line, '#');
    const char *s = hash ? hash + 1 : line;
    size_t len;
    char *t;

    while (*s == ' ' || *s == '\t')
        s++;
    len = strlen(s);
    while (len && (s[len - 1] == ' ' || s[len - 1] == '\t'))
        len--;
    t = malloc(len + 1);
    if (t) {
        memcpy(t, s, len);
        t[len] = '\0';
    }
    return t;
}

static void put_model_comment(FILE *fp, const char *line)
{
    char *t = comment_text(line);

    if (!t) {
        fputs("/* (comment dropped: out of memory) */\n", fp);
    } else if (!*t) {
        fputc('\n', fp);
    } else if (single_c_comment(t, strlen(t))) {
        fprintf(fp, "%s\n", t);
    } else {
        fputs("/* ", fp);
        put_comment_text(fp, t);
        fputs(" */\n", fp);
    }
    free(t);
}

/* --- the drawing function --------------------------------------------------- */

static void put_xyznormal(FILE *fp, const float n[3])
{
    char s[3][64];

    igl_format_fixed3(s, n, 4);
    fprintf(fp, "xyznormal(%s,%s,%s);\n", s[0], s[1], s[2]);
}

/* Figure 4.4 prints vertex-normal coordinates without spaces and
 * surface-normal ones with ", "; both are kept.  A float's %.2f needs
 * at most 39 digits, the point and 2 decimals: 32 bytes would not do. */
static void put_move(FILE *fp, int first, const float p[3], const char *sep)
{
    char a[64], b[64], c[64];

    igl_format_fixed(a, sizeof a, p[0], 2);
    igl_format_fixed(b, sizeof b, p[1], 2);
    igl_format_fixed(c, sizeof c, p[2], 2);
    fprintf(fp, "%s(%s%s%s%s%s);\n", first ? "pmv" : "pdr", a, sep, b, sep,
            c);
}

static void put_polygon(struct omaker *om, const irisgl_polygon *p)
{
    FILE *fp = om->fp;
    size_t i;

    if (p->kind == IRISGL_SNORM && !om->opt->thesis_order)
        put_xyznormal(fp, p->normal);
    for (i = 0; i < p->count; i++) {
        const irisgl_vertex *v = &om->m->vertices[p->first + i];
        if (p->kind == IRISGL_VNORM)
            put_xyznormal(fp, v->normal);
        put_move(fp, i == 0, v->pos, p->kind == IRISGL_VNORM ? "," : ", ");
    }
    if (p->kind == IRISGL_SNORM && om->opt->thesis_order)
        put_xyznormal(fp, p->normal);
    fputs("pclos();\n\n", fp);
}

static const char *params(const struct omaker *om)
{
    return om->opt->prototypes ? "void" : "";
}

static void put_draw_function(struct omaker *om)
{
    const irisgl_model *m = om->m;
    size_t i;

    fprintf(om->fp, "void %s(%s)\n{\n", om->fn, params(om));
    for (i = 0; i < m->nitems; i++) {
        const irisgl_item *it = &m->items[i];
        if (it->type == IRISGL_ITEM_COMMENT)
            put_model_comment(om->fp, it->text);
        else if (it->type == IRISGL_ITEM_MATERIAL)
            fprintf(om->fp, "lmbind(MATERIAL, %ld);\n", om->libindex[i]);
        else
            put_polygon(om, &m->polygons[it->polygon]);
    }
    fputs("}\n", om->fp);
}

/* --- the materials function ------------------------------------------------- */

static void put_material_array(FILE *fp, const irisgl_material *mat,
                               size_t k)
{
    static const char *const names[] = {"EMISSION", "AMBIENT", "DIFFUSE",
                                        "SPECULAR"};
    float props[IRISGL_MATERIAL_NPROPS];
    char v[64];
    int i, j;

    irisgl_material_props(mat, props);
    fprintf(fp, "    static float m%zu[] = { /* ", k);
    put_comment_text(fp, mat->name);
    fputs(" */\n", fp);
    for (i = 0; i < 4; i++) {
        fprintf(fp, "        %s,", names[i]);
        for (j = 1; j <= 3; j++) {
            igl_format_coord(v, sizeof v, props[4 * i + j]);
            fprintf(fp, " %s%s", v, j < 3 ? "," : ",\n");
        }
    }
    igl_format_coord(v, sizeof v, props[17]);
    fprintf(fp, "        SHININESS, %s,\n", v);
    igl_format_coord(v, sizeof v, props[19]);
    fprintf(fp, "        ALPHA, %s,\n        LMNULL\n    };\n", v);
}

static void put_materials_function(struct omaker *om)
{
    size_t k, n = om->lib ? om->lib->count : 0;

    fprintf(om->fp, "void %s_materials(%s)\n{\n", om->fn, params(om));
    for (k = 0; k < n; k++)
        if (om->used[k])
            put_material_array(om->fp, &om->lib->materials[k], k + 1);
    for (k = 0; k < n; k++)
        if (om->used[k])
            fprintf(om->fp, "    lmdef(DEFMATERIAL, %zu, %d, m%zu);\n", k + 1,
                    IRISGL_MATERIAL_NPROPS, k + 1);
    fputs("}\n\n", om->fp);
}

/* --- the file ---------------------------------------------------------------- */

static void put_header(struct omaker *om)
{
    const char *src = om->opt->source ? om->opt->source : om->m->name;
    FILE *fp = om->fp;

    fputs("/*\n * ", fp);
    put_comment_text(fp, om->fn);
    fputs("(), generated by objmaker (libirisgl) from\n * ", fp);
    put_comment_text(fp, src);
    fprintf(fp, ": %zu polygons, %zu materials.\n"
            " * Do not edit; regenerate it.\n *\n", om->m->npolygons,
            om->nused);
    fputs(" * Call ", fp);
    put_comment_text(fp, om->fn);
    fputs("_materials() once after winopen() to lmdef the\n"
          " * materials (index = position in ", fp);
    put_comment_text(fp, om->lib ? om->lib->name : "materials.lib");
    fputs("), then ", fp);
    put_comment_text(fp, om->fn);
    fputs("() to draw.\n */\n#include <gl/gl.h>\n\n", fp);
}

static void put_xyznormal_definition(struct omaker *om)
{
    FILE *fp = om->fp;

    fputs("\n/* OBJMAKER's helper: normal() with three arguments. */\n", fp);
    if (om->opt->prototypes)
        fputs("static void xyznormal(float x, float y, float z)\n", fp);
    else
        fputs("static void xyznormal(x, y, z)\nfloat x, y, z;\n", fp);
    fputs("{\n    float tmp[3];\n\n    tmp[0] = x;\n    tmp[1] = y;\n"
          "    tmp[2] = z;\n    normal(tmp);\n}\n", fp);
}

static void put_source(struct omaker *om)
{
    /* xyznormal is static: emitted only when called, or -Wall warns. */
    int need_helper = om->m->npolygons > 0;

    put_header(om);
    if (need_helper)
        fputs(om->opt->prototypes
                  ? "static void xyznormal(float x, float y, float z);\n\n"
                  : "static void xyznormal();\n\n",
              om->fp);
    put_materials_function(om);
    put_draw_function(om);
    if (need_helper)
        put_xyznormal_definition(om);
}

IRISGL_API int irisgl_objmaker_write(FILE *fp, const irisgl_model *m,
                                     const irisgl_matlib *lib,
                                     const irisgl_objmaker_options *opt,
                                     char *err, size_t errlen)
{
    static const irisgl_objmaker_options defaults;
    struct igl_errbuf e = {err, errlen};
    struct igl_c_locale loc;
    struct omaker om;
    char q[80];
    int rc = -1;

    if (err && errlen)
        err[0] = '\0';
    memset(&om, 0, sizeof om);
    om.fp = fp;
    om.m = m;
    om.lib = lib;
    om.opt = opt ? opt : &defaults;
    om.fn = om.opt->function ? om.opt->function : "buildship";
    if (!irisgl_objmaker_valid_function(om.fn)) {
        igl_error_plain(&e, "'%s' is not a usable C function name",
                        igl_quote(q, sizeof q, om.fn));
        return -1;
    }
    om.libindex = calloc(m->nitems ? m->nitems : 1, sizeof *om.libindex);
    om.used = calloc(lib && lib->count ? lib->count : 1, 1);
    if (!om.libindex || !om.used) {
        igl_error_at(&e, m->name, 0, "out of memory");
        goto done;
    }
    if (resolve_materials(&om, &e) < 0)
        goto done;
    igl_c_locale_begin(&loc);
    put_source(&om);
    igl_c_locale_end(&loc);
    rc = igl_check_written(fp, &e);
done:
    free(om.libindex);
    free(om.used);
    return rc;
}
