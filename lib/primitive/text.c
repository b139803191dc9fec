/* SPDX-License-Identifier: MIT */
/*
 * text.c - the character position and raster text.
 *
 * cmov transforms its point by the current matrices and the viewport
 * into a window pixel (cmov(3G)); a point outside the viewport leaves
 * the position undefined, and charstr draws nothing from an undefined
 * position.  Each character's set bits become single-pixel points in
 * the raster stage, flat in the current colour, at the z of the
 * position, so the z-buffer mode, blending and whatever else the raster
 * stage applies to points applies to text.  Pixels are clipped to the
 * viewport as well as the screen mask.  After each character the
 * position moves by its advance (charstr(3G)); undefined characters are
 * skipped and do not move it.
 */
#include "text.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "clip.h"
#include "font.h"
#include "fragment.h"
#include "frame.h"
#include "matrix.h"
#include "pixel.h"
#include "primitive.h"
#include "raster.h"

/* Positions are kept well inside what the raster stage accepts, so a
 * long string cannot overflow them. */
#define POSITION_LIMIT 0x40000000L

static long clamp_position(double v)
{
    if (!(v > -POSITION_LIMIT))
        return v != v ? 0 : -POSITION_LIMIT;
    return v < POSITION_LIMIT ? (long)floor(v) : POSITION_LIMIT;
}

void igl_text_cmov(struct igl_context *c, float x, float y, float z)
{
    struct igl_window *w = igl_window_for(c, "cmov");
    float obj[4] = { x, y, z, 1.0f }, clip[4];
    double win[3];
    struct igl_charpos *cp;
    if (!w)
        return;
    cp = &w->st.charpos;
    igl_matrix_update(&w->st.m);
    igl_mat4_apply((const float (*)[4])w->st.m.object_to_clip, obj, clip);
    cp->undefined = igl_clip_outcode(clip) != 0;
    if (!(clip[3] > 0.0f))
        return;
    igl_prim_window_coords(&w->st, clip, win);
    /* The pixel whose area holds the point; 1/512 absorbs the rounding
     * of a point meant to be exactly on a pixel's lower-left corner. */
    cp->x = clamp_position(win[0] + 1.0 / 512);
    cp->y = clamp_position(win[1] + 1.0 / 512);
    cp->z = win[2];
}

void igl_text_font(struct igl_context *c, long n)
{
    struct igl_window *w = igl_window_for(c, "font");
    if (!w)
        return;
    if (n < 0 || n > 32767 || !igl_font_find(c, n)) {
        /* font(3G): an undefined font selects font 0. */
        igl_warn(c, "font", "font %ld is not defined; font 0 is used", n);
        n = 0;
    }
    w->st.font = (int)n;
}

static void draw_glyph(const struct igl_raster_target *t,
                       const struct igl_raster_mode *m,
                       const struct igl_font *f, const struct igl_glyph *g,
                       long x, long y, double z, const float color[4])
{
    long x0 = x + g->xoff, y0 = y + g->yoff;
    if (x0 > t->clip.right || y0 > t->clip.top || x0 + g->w <= t->clip.left ||
        y0 + g->h <= t->clip.bottom)
        return;
    for (int j = 0; j < g->h; j++) {
        for (int i = 0; i < g->w; i++) {
            float p[2];
            if (!igl_glyph_bit(f, g, i, j))
                continue;
            p[0] = (float)(x0 + i) + 0.5f;
            p[1] = (float)(y0 + j) + 0.5f;
            igl_raster_point(t, m, p, z, color);
        }
    }
}

void igl_text_charstr(struct igl_context *c, const float *codes, long n)
{
    struct igl_window *w = igl_window_for(c, "charstr");
    const struct igl_font *f;
    struct igl_raster_target t;
    struct igl_raster_mode mode;
    struct igl_charpos *cp;
    int drawable;
    if (!w || !codes)
        return;
    cp = &w->st.charpos;
    f = igl_font_current(c, &w->st);
    if (!f || cp->undefined)
        return;
    drawable = igl_frame_direct(c, w, &t);
    if (drawable) {
        w->dirty = 1;
        /* The mode a point would be drawn with: the current colour (an
         * index in a colour-map window), write mask, logic op. */
        igl_fragment_mode(c, w, &mode, 0, 0);
        mode.flat = 1;
    }
    for (long i = 0; i + 1 < n; i += 2) {
        unsigned long code;
        const struct igl_glyph *g;
        if (!(codes[i] >= 0 && codes[i] < 65536 && codes[i + 1] >= 0 &&
              codes[i + 1] < 65536))
            continue;
        code = (unsigned long)codes[i] << 16 | (unsigned long)codes[i + 1];
        if (!(g = igl_font_glyph(f, code)))
            continue;
        if (drawable)
            draw_glyph(&t, &mode, f, g, cp->x, cp->y, cp->z, mode.flat_color);
        cp->x = clamp_position((double)cp->x + g->xmove);
        cp->y = clamp_position((double)cp->y + g->ymove);
    }
}

/* ---- strings ----------------------------------------------------------- */

/* The character codes of a string of the given type (lcharstr(3G)):
 * bytes, 2/3/4-byte big-endian groups, 16-bit words or 32-bit values
 * (held in unsigned long, as pixel arrays are), up to a zero character.
 * Returns the count and a malloc'd array in *out, or -1 after a
 * warning. */
long igl_text_decode(struct igl_context *c, const char *call, long type,
                     const void *str, unsigned long **out)
{
    const unsigned char *b = str;
    const unsigned short *s16 = str;
    const unsigned long *s32 = str;
    int group = type == STR_B ? 1 : type == STR_2B ? 2 : type == STR_3B ? 3
              : type == STR_4B ? 4 : 0;
    unsigned long *codes = NULL;
    size_t cap = 0;
    long n = 0;
    *out = NULL;
    if (!str) {
        igl_warn(c, call, "string is NULL (ignored)");
        return -1;
    }
    if (!group && type != STR_16 && type != STR_32) {
        igl_warn(c, call, "unknown string type %ld (ignored)", type);
        return -1;
    }
    for (;; n++) {
        unsigned long code = 0;
        if (group)
            for (int k = 0; k < group; k++)
                code = code << 8 | b[(size_t)n * (size_t)group + (size_t)k];
        else
            code = type == STR_16 ? s16[n] : s32[n] & 0xffffffffUL;
        if (code == 0)
            break;
        unsigned long *grown = igl_grow(codes, &cap, (size_t)n + 1,
                                        sizeof *codes);
        if (!grown) {
            igl_warn(c, call, "out of memory for the string (ignored)");
            free(codes);
            return -1;
        }
        codes = grown;
        codes[n] = code;
    }
    *out = codes;
    return n;
}

