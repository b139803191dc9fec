/* SPDX-License-Identifier: MIT */
/*
 * cursor.c - the cursor: its glyph table (defcursor, curstype,
 * curorigin), the glyph in use with its colour and writemask
 * (setcursor, getcursor), whether it is shown (curson, cursoff) and the
 * valuators it follows (attachcursor) and RGBcursor's colour; its
 * defaults and its drawing for the live display are cursor_look.c's.
 *
 * The cursor planes are never part of a written frame (as on the IRIS,
 * where the cursor is not in the bitplanes lrectread reads): headless
 * this is state only, kept as the man pages describe it.
 */
#include <string.h>

#include "context.h"

static struct igl_cursor_glyph *find_glyph(struct igl_context *c, short n)
{
    for (long i = 0; i < c->cursors.nglyphs; i++)
        if (c->cursors.glyphs[i].index == n)
            return &c->cursors.glyphs[i];
    return NULL;
}

/* Shorts in a glyph of each curstype: 16x16 or 32x32 bits, one or two
 * planes; the cross-hair has no bitmap. */
static int glyph_shorts(long type)
{
    switch (type) {
    case C16X1: return 16;
    case C16X2: return 32;
    case C32X1: return 64;
    case C32X2: return 128;
    default: return 0;
    }
}

void curstype(long type)
{
    struct igl_context *c = igl_context();
    if (type < C16X1 || type > CCROSS) {
        igl_warn(c, "curstype", "unknown cursor type %ld (ignored)", type);
        return;
    }
    c->cursors.type = type;
}

void defcursor(short n, const unsigned short curs[])
{
    struct igl_context *c = igl_context();
    struct igl_cursor_glyph *g;
    int shorts = glyph_shorts(c->cursors.type);
    if (n == 0) {
        /* defcursor(3G): the arrow, cursor 0, cannot be redefined. */
        igl_warn(c, "defcursor", "cursor 0 is the arrow and cannot be "
                 "redefined (ignored)");
        return;
    }
    if (shorts > 0 && !curs) {
        igl_warn(c, "defcursor", "no bitmap given (ignored)");
        return;
    }
    if (!(g = find_glyph(c, n))) {
        g = igl_grow(c->cursors.glyphs, &c->cursors.glyphs_cap,
                     (size_t)c->cursors.nglyphs + 1, sizeof *g);
        if (!g) {
            igl_warn(c, "defcursor", "out of memory (ignored)");
            return;
        }
        c->cursors.glyphs = g;
        g = &c->cursors.glyphs[c->cursors.nglyphs++];
    }
    memset(g, 0, sizeof *g);
    g->index = n;
    g->type = c->cursors.type;
    if (shorts > 0)
        memcpy(g->bits, curs, (size_t)shorts * sizeof *curs);
    /* curorigin(3G): a user glyph's origin is its lower-left corner. */
    g->xorigin = g->yorigin = 0;
    c->cursors.changes++;
}

void curorigin(short n, short xorigin, short yorigin)
{
    struct igl_context *c = igl_context();
    struct igl_cursor_glyph *g = find_glyph(c, n);
    if (!g) {
        igl_warn(c, "curorigin", "cursor %d is not defined (ignored)", n);
        return;
    }
    g->xorigin = xorigin;
    g->yorigin = yorigin;
    c->cursors.changes++;
}

void setcursor(short index, Colorindex color, Colorindex wtm)
{
    struct igl_context *c = igl_context();
    if (index != 0 && !find_glyph(c, index)) {
        igl_warn(c, "setcursor", "cursor %d is not defined (ignored)", index);
        return;
    }
    c->cursors.current = index;
    c->cursors.color = color;
    c->cursors.wtm = wtm;
    c->cursors.rgb_set = 0;
    c->cursors.changes++;
}

/* RGBcursor (4D GL): the glyph, as setcursor, and the RGB colour and
 * writemasks of an RGB-mode cursor.  The live display draws a one-plane
 * glyph (and the cross-hair) in that colour until the next setcursor;
 * two-plane glyphs keep the cursor map's colours 1..3. */
void RGBcursor(short index, short red, short green, short blue, short redm,
               short greenm, short bluem)
{
    struct igl_context *c = igl_context();
    const short rgb[3] = { red, green, blue }, mask[3] = { redm, greenm,
                                                            bluem };
    if (index != 0 && !find_glyph(c, index)) {
        igl_warn(c, "RGBcursor", "cursor %d is not defined (ignored)", index);
        return;
    }
    c->cursors.current = index;
    c->cursors.rgb_set = 1;
    /* Components are 0..255, as RGBcolor's. */
    for (int i = 0; i < 3; i++) {
        c->cursors.rgb[i] = rgb[i] < 0 ? 0 : rgb[i] > 255 ? 255 : rgb[i];
        c->cursors.rgb_mask[i] = mask[i] & 0xff;
    }
    c->cursors.changes++;
}

void gRGBcursor(short *index, short *red, short *green, short *blue,
                short *redm, short *greenm, short *bluem, Boolean *b)
{
    const struct igl_cursors *cur = &igl_context()->cursors;
    short *out[6] = { red, green, blue, redm, greenm, bluem };
    if (index)
        *index = cur->current;
    for (int i = 0; i < 6; i++)
        if (out[i])
            *out[i] = i < 3 ? cur->rgb[i] : cur->rgb_mask[i - 3];
    if (b)
        *b = cur->on;
}

/* (getcursor): the real function; the header's sized macro calls it. */
void (getcursor)(short *index, Colorindex *color, Colorindex *wtm, Boolean *b)
{
    struct igl_context *c = igl_context();
    if (index)
        *index = c->cursors.current;
    if (color)
        *color = c->cursors.color;
    if (wtm)
        *wtm = c->cursors.wtm;
    if (b)
        *b = c->cursors.on;
}

void curson(void)
{
    struct igl_cursors *cur = &igl_context()->cursors;
    cur->on = 1;
    cur->changes++;
}

void cursoff(void)
{
    struct igl_cursors *cur = &igl_context()->cursors;
    cur->on = 0;
    cur->changes++;
}

void attachcursor(Device vx, Device vy)
{
    struct igl_context *c = igl_context();
    if (!ISVALUATOR(vx) || !ISVALUATOR(vy)) {
        igl_warn(c, "attachcursor", "devices %u and %u are not both "
                 "valuators (ignored)", (unsigned)vx, (unsigned)vy);
        return;
    }
    c->cursors.vx = vx;
    c->cursors.vy = vy;
}

