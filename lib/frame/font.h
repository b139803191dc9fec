/* SPDX-License-Identifier: MIT */
/*
 * font.h - the raster font table: font 0 (a committed bitmap table made
 * from the X11 misc-fixed 9x15 font), the fonts defrasterfont and
 * deflfont define, and looking a character up.  Fonts belong to the
 * process, not a window (defrasterfont(3G)).
 */
#ifndef IGL_FONT_H
#define IGL_FONT_H

#include "context.h"

/* One character of a font: where its bitmap starts in the font's raster
 * (16-bit words, rows bottom to top, (w + 15) / 16 words a row, bits
 * left-justified), its box relative to the character position, and how
 * far it moves the position. */
struct igl_glyph {
    unsigned long code;
    unsigned long offset;
    int w, h, xoff, yoff;
    int xmove, ymove;
};

struct igl_font {
    int number;
    int height;                 /* defrasterfont's ht: getheight */
    int descender;              /* deepest glyph below the baseline */
    struct igl_glyph *glyphs;   /* sorted by code */
    long nglyphs;
    unsigned short *raster;
    long nraster;
    int lfont;                  /* defined by deflfont: getfonttype */
};

/* The fonts defined in the process, font 0 first once it is looked up
 * (the context's fonts, allocated by font.c on first use). */
struct igl_fonts {
    struct igl_font *list;
    long n;
    size_t cap;
};

/* A font in defrasterfont's own terms (lib/frame/font_fixed.c is one). */
struct igl_font_source {
    int height;
    int nchars;
    const Fontchar *chars;
    long nraster;
    const unsigned short *raster;
};

extern const struct igl_font_source igl_font_fixed;

/* The font numbered n, or NULL when it is not defined; font 0 always
 * is (NULL only when memory runs out). */
const struct igl_font *igl_font_find(struct igl_context *c, long n);

/* The font a window draws with: its current font, or font 0. */
const struct igl_font *igl_font_current(struct igl_context *c,
                                        const struct igl_state *st);

/* The character code of font f, or NULL when f does not define it. */
const struct igl_glyph *igl_font_glyph(const struct igl_font *f,
                                       unsigned long code);

/* defrasterfont(3G) and deflfont (the 4D's long form) for the
 * entry points: define font n, or delete it when nc is 0, after checking
 * the arrays (one warning and nothing changed when they are wrong). */
void igl_font_defrasterfont(struct igl_context *c, long n, long ht, long nc,
                            const Fontchar chars[], long nr,
                            const unsigned short raster[]);
void igl_font_deflfont(struct igl_context *c, long n, long nc,
                       const Lfontchar chars[], long nr,
                       const unsigned short raster[]);

/* Words of raster one row of a w-pixel-wide glyph takes. */
static inline long igl_glyph_row_words(int w)
{
    return (w + 15) / 16;
}

/* Whether pixel (i, j) of glyph g (from its lower-left corner) is set. */
static inline int igl_glyph_bit(const struct igl_font *f,
                                const struct igl_glyph *g, int i, int j)
{
    unsigned short word = f->raster[g->offset +
                                    (unsigned long)j * igl_glyph_row_words(g->w) +
                                    (unsigned long)(i / 16)];
    return (word >> (15 - i % 16)) & 1;
}

#endif
