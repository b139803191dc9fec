/* SPDX-License-Identifier: MIT */
/*
 * matlib.c - the material property library, materials.lib
 * (docs/format-materials.md): reading it, finding a material by name
 * case-insensitively, and turning an entry into lmdef properties.
 *
 * The thesis asks for exactly this: "the material name is not case
 * sensitive ... If there is no match, then an error message will occur"
 * (IV.B.1), each material giving emitted, ambient, diffuse and specular
 * coefficients in 0.0..1.0 and a shininess exponent; chapter V names the
 * library as future work.
 */
#include "model.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

/* Properties, as bits, so an entry knows what it has been given. */
enum {
    P_EMISSION = 1, P_AMBIENT = 2, P_DIFFUSE = 4, P_SPECULAR = 8,
    P_SHININESS = 16, P_ALPHA = 32,
    P_REQUIRED = P_EMISSION | P_AMBIENT | P_DIFFUSE | P_SPECULAR | P_SHININESS
};

static const struct {
    const char *word;
    int bit;
    int nvalues;
    float max;
} props[] = {
    {"emission", P_EMISSION, 3, 1},
    {"ambient", P_AMBIENT, 3, 1},
    {"diffuse", P_DIFFUSE, 3, 1},
    {"specular", P_SPECULAR, 3, 1},
    {"shininess", P_SHININESS, 1, 128},
    {"alpha", P_ALPHA, 1, 1},
};
#define NPROPS (sizeof props / sizeof props[0])

struct mparser {
    struct igl_reader r;
    irisgl_matlib *lib;
    size_t cap;
    int open;               /* inside material .. end */
    int given;              /* P_* bits of the open entry */
};

static irisgl_material *current(struct mparser *mp)
{
    return &mp->lib->materials[mp->lib->count - 1];
}

static float *prop_values(irisgl_material *m, int bit)
{
    switch (bit) {
    case P_EMISSION: return m->emission;
    case P_AMBIENT: return m->ambient;
    case P_DIFFUSE: return m->diffuse;
    case P_SPECULAR: return m->specular;
    case P_SHININESS: return &m->shininess;
    default: return &m->alpha;
    }
}

static int begin_entry(struct mparser *mp, char **tok, size_t n)
{
    char q[64];
    irisgl_material *m;

    if (mp->open)
        return igl_fail(&mp->r, "material '%s' (line %ld) has no 'end' "
                        "before this one", current(mp)->name,
                        current(mp)->line);
    if (n != 2)
        return igl_fail(&mp->r, "expected 'material NAME'");
    if (!igl_valid_material_name(tok[1]))
        return igl_fail(&mp->r, "invalid material name '%s' (letters, "
                        "digits, '_', '.' and '-' only)",
                        igl_quote(q, sizeof q, tok[1]));
    m = igl_grow(mp->lib->materials, &mp->cap, mp->lib->count + 1, sizeof *m);
    if (!m)
        return igl_fail(&mp->r, "out of memory");
    mp->lib->materials = m;
    m = &mp->lib->materials[mp->lib->count];
    memset(m, 0, sizeof *m);
    m->name = igl_strdup(tok[1]);
    if (!m->name)
        return igl_fail(&mp->r, "out of memory");
    m->line = mp->r.line;
    m->alpha = 1;
    mp->lib->count++;
    mp->open = 1;
    mp->given = 0;
    return 0;
}

static int end_entry(struct mparser *mp, size_t n)
{
    size_t i;

    if (!mp->open)
        return igl_fail(&mp->r, "'end' outside a material");
    if (n != 1)
        return igl_fail(&mp->r, "unexpected text after 'end'");
    for (i = 0; i < NPROPS; i++)
        if ((P_REQUIRED & props[i].bit) && !(mp->given & props[i].bit))
            return igl_fail(&mp->r, "material '%s' (line %ld) has no %s",
                            current(mp)->name, current(mp)->line,
                            props[i].word);
    mp->open = 0;
    return 0;
}

static int set_property(struct mparser *mp, size_t which, char **tok,
                        size_t n)
{
    char q[64];
    float *dst, v;
    const char *why;
    size_t i;

    if (!mp->open)
        return igl_fail(&mp->r, "'%s' outside a material", props[which].word);
    if (mp->given & props[which].bit)
        return igl_fail(&mp->r, "%s given twice in material '%s'",
                        props[which].word, current(mp)->name);
    if (n != 1 + (size_t)props[which].nvalues)
        return igl_fail(&mp->r, "%s takes %d number%s", props[which].word,
                        props[which].nvalues,
                        props[which].nvalues > 1 ? "s" : "");
    dst = prop_values(current(mp), props[which].bit);
    for (i = 0; i < (size_t)props[which].nvalues; i++) {
        if (igl_parse_float(tok[1 + i], &v, &why) < 0)
            return igl_fail(&mp->r, "'%s' is %s",
                            igl_quote(q, sizeof q, tok[1 + i]), why);
        if (v < 0 || v > props[which].max)
            return igl_fail(&mp->r, "%s %s is outside 0..%g",
                            props[which].word,
                            igl_quote(q, sizeof q, tok[1 + i]),
                            (double)props[which].max);
        dst[i] = v;
    }
    mp->given |= props[which].bit;
    return 0;
}

static int parse_line(struct mparser *mp)
{
    char *hash = strchr(mp->r.buf, '#');
    char *tok[5];
    char q[64];
    size_t n, i;

    if (hash)
        *hash = '\0';               /* comments run to the end of line */
    n = igl_split(mp->r.buf, tok, 5);
    if (n == 0)
        return 0;
    if (igl_casecmp(tok[0], "material") == 0)
        return begin_entry(mp, tok, n);
    if (igl_casecmp(tok[0], "end") == 0)
        return end_entry(mp, n);
    for (i = 0; i < NPROPS; i++)
        if (igl_casecmp(tok[0], props[i].word) == 0)
            return set_property(mp, i, tok, n);
    return igl_fail(&mp->r, "unknown keyword '%s'",
                    igl_quote(q, sizeof q, tok[0]));
}

/* --- duplicate names, found by sorting so that big files stay fast ------- */

static int by_name_then_line(const void *a, const void *b)
{
    const irisgl_material *x = *(const irisgl_material *const *)a;
    const irisgl_material *y = *(const irisgl_material *const *)b;
    int c = igl_casecmp(x->name, y->name);

    if (c)
        return c;
    return (x->line > y->line) - (x->line < y->line);
}

/* Reports the earliest line that repeats an earlier name. */
static int check_duplicates(irisgl_matlib *lib, struct igl_errbuf *e)
{
    const irisgl_material **by, *dup = NULL, *first = NULL;
    size_t i;

    if (lib->count < 2)
        return 0;
    by = malloc(lib->count * sizeof *by);
    if (!by) {
        igl_error_at(e, lib->name, 0, "out of memory");
        return -1;
    }
    for (i = 0; i < lib->count; i++)
        by[i] = &lib->materials[i];
    qsort(by, lib->count, sizeof *by, by_name_then_line);
    for (i = 1; i < lib->count; i++)
        if (igl_casecmp(by[i - 1]->name, by[i]->name) == 0 &&
            (!dup || by[i]->line < dup->line)) {
            dup = by[i];
            first = by[i - 1];
        }
    free(by);
    if (!dup)
        return 0;
    igl_error_at(e, lib->name, dup->line, "duplicate material '%s' (already "
                 "defined at line %ld)", dup->name, first->line);
    return -1;
}

IRISGL_API int irisgl_matlib_read(FILE *fp, const char *name,
                                  irisgl_matlib **out, char *err,
                                  size_t errlen)
{
    struct igl_errbuf e = {err, errlen};
    struct mparser mp;
    int got, rc = 0;

    *out = NULL;
    if (!name)
        name = "(materials)";
    memset(&mp, 0, sizeof mp);
    igl_reader_init(&mp.r, fp, name, &e);
    mp.lib = calloc(1, sizeof *mp.lib);
    if (!mp.lib || !(mp.lib->name = igl_strdup(name))) {
        free(mp.lib);
        igl_reader_done(&mp.r);
        igl_error_at(&e, name, 0, "out of memory");
        return -1;
    }
    while ((got = igl_read_line(&mp.r)) == 1)
        if ((rc = parse_line(&mp)) < 0)
            break;
    if (got == 0 && rc == 0 && mp.open)
        rc = igl_fail(&mp.r, "unexpected end of file: material '%s' "
                      "(line %ld) has no 'end'", current(&mp)->name,
                      current(&mp)->line);
    igl_reader_done(&mp.r);
    if (got < 0 || rc < 0 || check_duplicates(mp.lib, &e) < 0) {
        irisgl_matlib_free(mp.lib);
        return -1;
    }
    *out = mp.lib;
    return 0;
}

IRISGL_API int irisgl_matlib_load(const char *path, irisgl_matlib **out,
                                  char *err, size_t errlen)
{
    struct igl_errbuf e = {err, errlen};
    FILE *fp = igl_open(path, &e);
    int rc;

    *out = NULL;
    if (!fp)
        return -1;
    rc = irisgl_matlib_read(fp, path, out, err, errlen);
    fclose(fp);
    return rc;
}

IRISGL_API void irisgl_matlib_free(irisgl_matlib *lib)
{
    size_t i;

    if (!lib)
        return;
    for (i = 0; i < lib->count; i++)
        free(lib->materials[i].name);
    free(lib->materials);
    free(lib->name);
    free(lib);
}

IRISGL_API long irisgl_matlib_find(const irisgl_matlib *lib,
                                   const char *name)
{
    size_t i;

    if (!lib || !name)
        return 0;
    for (i = 0; i < lib->count && i < (size_t)LONG_MAX; i++)
        if (igl_casecmp(lib->materials[i].name, name) == 0)
            return (long)i + 1;
    return 0;
}

static int put3(float *props, int token, const float v[3])
{
    props[0] = (float)token;
    props[1] = v[0];
    props[2] = v[1];
    props[3] = v[2];
    return 4;
}

IRISGL_API int irisgl_material_props(const irisgl_material *mat,
                                     float props[IRISGL_MATERIAL_NPROPS])
{
    int n = 0;

    n += put3(props + n, EMISSION, mat->emission);
    n += put3(props + n, AMBIENT, mat->ambient);
    n += put3(props + n, DIFFUSE, mat->diffuse);
    n += put3(props + n, SPECULAR, mat->specular);
    props[n++] = SHININESS;
    props[n++] = mat->shininess;
    props[n++] = ALPHA;
    props[n++] = mat->alpha;
    props[n++] = LMNULL;
    return n;
}
