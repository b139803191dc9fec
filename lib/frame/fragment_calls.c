/* SPDX-License-Identifier: MIT */
/*
 * fragment_calls.c - the fragment stage's immediate IRIS GL calls: the
 * queries of write masks, line styles and patterns, the tables'
 * definitions (deflinestyle(3G), defpattern(3G)) and the smoothing calls
 * the IRIS-4D/70G does not have.  fragment.c keeps the state's handlers
 * and the raster mode, which the other stages call.
 */
#include "fragment.h"

#include <stdlib.h>
#include <string.h>

#include "planes.h"

/* ---- write masks ------------------------------------------------------- */

void gRGBmask(short *r, short *g, short *b)
{
    struct igl_window *w = igl_window_for(igl_context(), "gRGBmask");
    uint32_t v = w ? w->st.writemask : 0;
    if (r) *r = (short)(v & 0xff);
    if (g) *g = (short)((v >> 8) & 0xff);
    if (b) *b = (short)((v >> 16) & 0xff);
}

long getwritemask(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "getwritemask");
    if (!w)
        return 0;
    if (!igl_planes_index(w))
        return (long)(w->st.writemask & 0xffffffu);
    return (long)(w->st.writemask &
                  igl_planes_mask(igl_planes_count(c, w, w->st.drawmode)));
}

/* ---- line styles ------------------------------------------------------- */

void deflinestyle(short n, Linestyle ls)
{
    struct igl_context *c = igl_context();
    struct igl_fragment_tables *ft = &c->fragment;
    if (n <= 0) {
        igl_warn(c, "deflinestyle", "index %d: 0 is the solid style and "
                 "cannot be redefined; indices are 1..32767 (ignored)", n);
        return;
    }
    if ((size_t)n >= ft->linestyles_cap) {
        size_t old = ft->linestyles_cap;
        void *grown = igl_grow(ft->linestyles, &ft->linestyles_cap,
                               (size_t)n + 1, sizeof *ft->linestyles);
        if (!grown) {
            igl_warn(c, "deflinestyle", "out of memory (ignored)");
            return;
        }
        ft->linestyles = grown;
        memset(ft->linestyles + old, 0,
               (ft->linestyles_cap - old) * sizeof *ft->linestyles);
    }
    ft->linestyles[n].bits = ls;
    ft->linestyles[n].defined = 1;
    ft->generation++;
}

long getlstyle(void)
{
    struct igl_window *w = igl_window_for(igl_context(), "getlstyle");
    return w ? w->st.linestyle : 0;
}

Boolean getresetls(void)
{
    struct igl_window *w = igl_window_for(igl_context(), "getresetls");
    return w ? w->st.resetls : 1;
}

Boolean getlsbackup(void)
{
    struct igl_window *w = igl_window_for(igl_context(), "getlsbackup");
    return w ? w->st.lsbackup : 0;
}

long getlsrepeat(void)
{
    struct igl_window *w = igl_window_for(igl_context(), "getlsrepeat");
    return w ? w->st.lsrepeat : 1;
}

/* ---- patterns ---------------------------------------------------------- */

void defpattern(short n, short size, const unsigned short mask[])
{
    struct igl_context *c = igl_context();
    struct igl_fragment_tables *ft = &c->fragment;
    size_t words;
    unsigned short *rows;
    if (n <= 0) {
        igl_warn(c, "defpattern", "index %d: 0 is the solid pattern and "
                 "cannot be redefined; indices are 1..32767 (ignored)", n);
        return;
    }
    if (size != PATTERN_16 && size != PATTERN_32 && size != PATTERN_64) {
        igl_warn(c, "defpattern", "size %d is not 16, 32 or 64 (ignored)",
                 size);
        return;
    }
    if (!mask) {
        igl_warn(c, "defpattern", "no mask given (ignored)");
        return;
    }
    if ((size_t)n >= ft->patterns_cap) {
        size_t old = ft->patterns_cap;
        void *grown = igl_grow(ft->patterns, &ft->patterns_cap,
                               (size_t)n + 1, sizeof *ft->patterns);
        if (!grown) {
            igl_warn(c, "defpattern", "out of memory (ignored)");
            return;
        }
        ft->patterns = grown;
        memset(ft->patterns + old, 0,
               (ft->patterns_cap - old) * sizeof *ft->patterns);
    }
    words = (size_t)size * (size_t)size / 16;
    rows = malloc(words * sizeof *rows);
    if (!rows) {
        igl_warn(c, "defpattern", "out of memory (ignored)");
        return;
    }
    memcpy(rows, mask, words * sizeof *rows);
    free(ft->patterns[n].rows);
    ft->patterns[n].rows = rows;
    ft->patterns[n].size = size;
    ft->generation++;
}

long getpattern(void)
{
    struct igl_window *w = igl_window_for(igl_context(), "getpattern");
    return w ? w->st.pattern : 0;
}

/* The IRIS-4D/70G draws no antialiased points, lines or polygons (the GT
 * and later graphics did): the calls are accepted, their modes kept, one
 * warning says so, and getgdesc reports 0 for them. */
static struct igl_state *not_on_70g(const char *call, long mode)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, call);
    if (w && mode != 0)
        igl_warn(c, call, "antialiasing is not on the IRIS-4D/70G "
                 "(getgdesc reports 0; drawn unsmoothed)");
    return w ? &w->st : NULL;
}

/* ---- smoothing --------------------------------------------------------- */

void linesmooth(unsigned long mode)
{
    struct igl_state *st = not_on_70g("linesmooth", (long)(mode & 0x7));
    if (st)
        st->linesmooth = (int)(mode & 0x7);
}

void pntsmooth(unsigned long mode)
{
    struct igl_state *st = not_on_70g("pntsmooth", (long)(mode & 0x3));
    if (st)
        st->pntsmooth = (int)(mode & 0x3);
}

void polysmooth(long mode)
{
    struct igl_state *st = not_on_70g("polysmooth", mode);
    if (st)
        st->polysmooth = (int)mode;
}
