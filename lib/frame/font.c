/* SPDX-License-Identifier: MIT */
/*
 * font.c - the raster font table.
 *
 * Every font, font 0 included, is kept in one form: glyphs sorted by
 * character code, each pointing into the font's own copy of its raster
 * words.  defrasterfont(3G) fonts come from Fontchar arrays (the code is
 * the array index), deflfont fonts from Lfontchar arrays (the code is the
 * value field).  A glyph whose bitmap would run past the raster array
 * given is dropped with a warning, so drawing never reads outside it.
 */
#include "font.h"

#include <stdlib.h>
#include <string.h>

static struct igl_font *find_slot(struct igl_context *c, long n)
{
    struct igl_fonts *t = c->fonts;
    for (long i = 0; t && i < t->n; i++)
        if (t->list[i].number == n)
            return &t->list[i];
    return NULL;
}

static void release(struct igl_font *f)
{
    free(f->glyphs);
    free(f->raster);
    f->glyphs = NULL;
    f->raster = NULL;
    f->nglyphs = 0;
    f->nraster = 0;
}

static int by_code(const void *a, const void *b)
{
    const struct igl_glyph *x = a, *y = b;
    return x->code < y->code ? -1 : x->code > y->code;
}

/* A glyph is usable when its rows lie inside the raster array. */
static int fits(const struct igl_glyph *g, long nraster)
{
    unsigned long need;
    if (g->w < 0 || g->h < 0)
        return 0;
    need = (unsigned long)g->h * (unsigned long)igl_glyph_row_words(g->w);
    return need == 0 || (g->offset <= (unsigned long)nraster &&
                         need <= (unsigned long)nraster - g->offset);
}

/* Builds font n from glyphs (taken over) and a copy of raster; replaces
 * an older font n.  height < 0: the glyphs' own extent. */
static void install(struct igl_context *c, const char *call, long n,
                    int height, struct igl_glyph *glyphs, long nglyphs,
                    const unsigned short *raster, long nraster)
{
    struct igl_font f = { .number = (int)n,
                          .lfont = strcmp(call, "deflfont") == 0 };
    long kept = 0;
    int top = 0, bottom = 0;
    if (nraster > 0) {
        f.raster = malloc((size_t)nraster * sizeof *f.raster);
        if (!f.raster) {
            igl_warn(c, call, "out of memory for the font (ignored)");
            free(glyphs);
            return;
        }
        memcpy(f.raster, raster, (size_t)nraster * sizeof *f.raster);
    }
    for (long i = 0; i < nglyphs; i++) {
        if (!fits(&glyphs[i], nraster)) {
            igl_warn(c, call, "a character's bitmap runs past the raster "
                     "array or has a negative size (character ignored)");
            continue;
        }
        glyphs[kept++] = glyphs[i];
        if (glyphs[i].h > 0) {
            if (glyphs[i].yoff < bottom)
                bottom = glyphs[i].yoff;
            if (glyphs[i].yoff + glyphs[i].h > top)
                top = glyphs[i].yoff + glyphs[i].h;
        }
    }
    qsort(glyphs, (size_t)kept, sizeof *glyphs, by_code);
    f.glyphs = glyphs;
    f.nglyphs = kept;
    f.nraster = nraster;
    f.height = height >= 0 ? height : top - bottom;
    f.descender = -bottom;
    struct igl_font *old = find_slot(c, n);
    if (old) {
        release(old);
        *old = f;
        return;
    }
    if (!c->fonts)
        c->fonts = calloc(1, sizeof *c->fonts);
    struct igl_fonts *t = c->fonts;
    struct igl_font *list = t ? igl_grow(t->list, &t->cap, (size_t)t->n + 1,
                                         sizeof *list) : NULL;
    if (!list) {
        igl_warn(c, call, "out of memory for the font (ignored)");
        release(&f);
        return;
    }
    t->list = list;
    t->list[t->n++] = f;
}

/* Fontchar array to glyphs; an all-zero entry is no character. */
static struct igl_glyph *from_fontchars(const Fontchar *chars, long nc,
                                        long *nglyphs)
{
    struct igl_glyph *g = malloc((size_t)(nc > 0 ? nc : 1) * sizeof *g);
    long k = 0;
    if (!g)
        return NULL;
    for (long i = 0; i < nc; i++) {
        const Fontchar *fc = &chars[i];
        if (!fc->w && !fc->h && !fc->width && !fc->offset && !fc->xoff &&
            !fc->yoff)
            continue;
        g[k].code = (unsigned long)i;
        g[k].offset = fc->offset;
        g[k].w = fc->w;
        g[k].h = fc->h;
        g[k].xoff = fc->xoff;
        g[k].yoff = fc->yoff;
        g[k].xmove = fc->width;
        g[k].ymove = 0;
        k++;
    }
    *nglyphs = k;
    return g;
}

const struct igl_font *igl_font_find(struct igl_context *c, long n)
{
    if (!find_slot(c, 0)) {
        const struct igl_font_source *s = &igl_font_fixed;
        long ng;
        struct igl_glyph *g = from_fontchars(s->chars, s->nchars, &ng);
        if (g)
            install(c, "font", 0, s->height, g, ng, s->raster, s->nraster);
    }
    return find_slot(c, n);
}

const struct igl_font *igl_font_current(struct igl_context *c,
                                        const struct igl_state *st)
{
    const struct igl_font *f = igl_font_find(c, st->font);
    return f ? f : igl_font_find(c, 0);
}

const struct igl_glyph *igl_font_glyph(const struct igl_font *f,
                                       unsigned long code)
{
    long lo = 0, hi = f ? f->nglyphs - 1 : -1;
    while (lo <= hi) {
        long mid = lo + (hi - lo) / 2;
        if (f->glyphs[mid].code == code)
            return &f->glyphs[mid];
        if (f->glyphs[mid].code < code)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return NULL;
}

/* Checks the number and the counts shared by both definers; deletes font
 * n when there are no characters (defrasterfont(3G)).  1: go on. */
static int check_definition(struct igl_context *c, const char *call, long n,
                            long nc, const void *chars, long nr,
                            const void *raster)
{
    struct igl_font *old;
    igl_font_find(c, 0);
    if (n == 0) {
        igl_warn(c, call, "font 0 cannot be redefined (ignored)");
        return 0;
    }
    if (n < 0) {
        igl_warn(c, call, "font number %ld is negative (ignored)", n);
        return 0;
    }
    if (nc < 0 || nr < 0 || (nc > 0 && !chars) || (nr > 0 && !raster)) {
        igl_warn(c, call, "negative count or missing array (ignored)");
        return 0;
    }
    if (nc == 0) {
        if ((old = find_slot(c, n)) != NULL) {
            release(old);
            *old = c->fonts->list[--c->fonts->n];
        }
        return 0;
    }
    return 1;
}

void igl_font_defrasterfont(struct igl_context *c, long n, long ht, long nc,
                            const Fontchar chars[], long nr,
                            const unsigned short raster[])
{
    struct igl_glyph *g;
    long ng;
    if (!check_definition(c, "defrasterfont", n, nc, chars, nr, raster))
        return;
    if (ht < 0) {
        igl_warn(c, "defrasterfont", "negative height %ld (ignored)", ht);
        return;
    }
    if (!(g = from_fontchars(chars, nc, &ng))) {
        igl_warn(c, "defrasterfont", "out of memory for the font (ignored)");
        return;
    }
    install(c, "defrasterfont", n, (int)ht, g, ng, raster, nr);
}

void igl_font_deflfont(struct igl_context *c, long n, long nc,
                       const Lfontchar chars[], long nr,
                       const unsigned short raster[])
{
    struct igl_glyph *g;
    if (!check_definition(c, "deflfont", n, nc, chars, nr, raster))
        return;
    if (!(g = malloc((size_t)nc * sizeof *g))) {
        igl_warn(c, "deflfont", "out of memory for the font (ignored)");
        return;
    }
    for (long i = 0; i < nc; i++) {
        g[i].code = chars[i].value & 0xffffffffUL;
        g[i].offset = chars[i].offset & 0xffffffffUL;
        g[i].w = chars[i].w;
        g[i].h = chars[i].h;
        g[i].xoff = chars[i].xoff;
        g[i].yoff = chars[i].yoff;
        g[i].xmove = chars[i].xmove;
        g[i].ymove = chars[i].ymove;
    }
    /* deflfont has no height argument: the glyphs' extent is it. */
    install(c, "deflfont", n, -1, g, nc, raster, nr);
}
