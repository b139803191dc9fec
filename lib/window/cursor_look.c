/* SPDX-License-Identifier: MIT */
/*
 * cursor_look.c - how the cursor looks: the defaults getcursor(3G)
 * reports (start-up and greset) and drawing it over what the live
 * window shows.  The calls that change it (defcursor, setcursor, ...)
 * are cursor.c's; this file is what start-up and the live display call,
 * and it calls nothing above the context's fields.
 *
 * The cursor planes are never part of a written frame (as on the IRIS,
 * where the cursor is not in the bitplanes lrectread reads).
 */
#include <stdint.h>

#include "context.h"

void igl_cursor_init(struct igl_cursors *cur)
{
    /* getcursor(3G): glyph 0 (the arrow), colour 1, shown. */
    cur->type = C16X1;
    cur->current = 0;
    cur->color = 1;
    cur->wtm = 0xfff;
    cur->on = 1;
    cur->vx = MOUSEX;
    cur->vy = MOUSEY;
    cur->rgb_set = 0;
    for (int i = 0; i < 3; i++) {
        cur->rgb[i] = 0;
        cur->rgb_mask[i] = 0xff;
    }
    cur->changes++;
}

/* ---- drawing (the live display) ------------------------------------- */

/* Cursor 0, the arrow (defcursor(3G): "an arrow is defined as cursor 0
 * by default"), bottom row first, pointing up and left from its origin
 * at the top-left corner. */
static const unsigned short arrow_bits[16] = {
    0x0300, 0x0300, 0x0600, 0x0600, 0x0c00, 0x8c00, 0xd800, 0xf800,
    0xff00, 0xfe00, 0xfc00, 0xf800, 0xf000, 0xe000, 0xc000, 0x8000,
};

/* Bit (i, j) from the lower left of a size x size plane: rows bottom
 * first, a 32-wide row two shorts, the leftmost pixel the high bit. */
static int plane_bit(const unsigned short *plane, int size, int i, int j)
{
    int per_row = size / 16;
    unsigned short word = plane[j * per_row + i / 16];
    return (word >> (15 - i % 16)) & 1;
}

static uint32_t packed(const short rgb[3])
{
    return 0xff000000u | (uint32_t)(rgb[2] & 0xff) << 16 |
           (uint32_t)(rgb[1] & 0xff) << 8 | (uint32_t)(rgb[0] & 0xff);
}

void igl_cursor_draw(const struct igl_context *c, uint32_t *rgba, int w,
                     int h, int x, int y)
{
    const struct igl_cursors *cur = &c->cursors;
    const struct igl_cursor_glyph *g = NULL;
    const unsigned short *bits = arrow_bits;
    long type = C16X1;
    int size, planes, ox = 0, oy = 15;
    uint32_t colour[4];
    if (!cur->on)
        return;
    for (long i = 0; i < cur->nglyphs && cur->current != 0; i++)
        if (cur->glyphs[i].index == cur->current)
            g = &cur->glyphs[i];
    if (g) {
        bits = g->bits;
        type = g->type;
        ox = g->xorigin;
        oy = g->yorigin;
    }
    /* The cursor planes' colour map (drawmode(CURSORDRAW); mapcolor)
     * gives colours 1..3; RGBcursor's colour replaces colour 1. */
    for (int k = 1; k < 4; k++)
        colour[k] = packed(c->cmap.plane_map[IGL_PLANE_CURSOR][k]);
    if (cur->rgb_set)
        colour[1] = packed(cur->rgb);
    if (type == CCROSS) {
        /* the cross-hair: a line across the window each way */
        if (y >= 0 && y < h)
            for (int i = 0; i < w; i++)
                rgba[(size_t)y * (size_t)w + (size_t)i] = colour[1];
        if (x >= 0 && x < w)
            for (int j = 0; j < h; j++)
                rgba[(size_t)j * (size_t)w + (size_t)x] = colour[1];
        return;
    }
    size = type == C32X1 || type == C32X2 ? 32 : 16;
    planes = type == C16X2 || type == C32X2 ? 2 : 1;
    for (int j = 0; j < size; j++)
        for (int i = 0; i < size; i++) {
            int px = x - ox + i, py = y - oy + j, index;
            if (px < 0 || py < 0 || px >= w || py >= h)
                continue;
            index = plane_bit(bits, size, i, j);
            if (planes == 2)
                index |= plane_bit(bits + size * size / 16, size, i, j) << 1;
            if (index)
                rgba[(size_t)py * (size_t)w + (size_t)px] = colour[index];
        }
}
