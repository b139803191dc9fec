/* SPDX-License-Identifier: MIT */
/*
 * fragment.c - what happens to each fragment besides its colour and depth:
 * write masks, logic operations, line styles and polygon patterns (the
 * recorded calls' handlers; the immediate calls are fragment_calls.c's),
 * and the raster mode every primitive is drawn with.
 *
 * Write masks and logic ops act bitwise on the stored 32-bit value in
 * both modes (writemask(3G), logicop(3G)): a colour index of up to 12
 * planes in colour-map windows and the system planes, the packed
 * 0xAABBGGRR value in RGB windows.  Line styles and patterns are tables
 * shared by all windows (deflinestyle(3G), defpattern(3G)); entry 0 of
 * each is solid and cannot be redefined.
 */
#include "fragment.h"

#include <stdlib.h>
#include <string.h>

#include "planes.h"

/* ---- the raster mode --------------------------------------------------- */

static const unsigned short *pattern_rows(const struct igl_context *c,
                                          long n, int *size)
{
    const struct igl_fragment_tables *ft = &c->fragment;
    if (n <= 0 || (size_t)n >= ft->patterns_cap || !ft->patterns[n].size)
        return NULL;
    *size = ft->patterns[n].size;
    return ft->patterns[n].rows;
}

/* The mode for a polygon (pattern included), exclusive coverage, flat
 * colour left zero: igl_fragment_mode adds the three. */
static void build_mode(const struct igl_context *c,
                       const struct igl_window *w, struct igl_raster_mode *m)
{
    const struct igl_state *st = &w->st;
    int plane = igl_planes_kind(st->drawmode) >= 0;   /* a system plane */
    memset(m, 0, sizeof *m);
    m->flat = st->shademodel == FLAT;
    /* The system planes have no z buffer and no blending of their own. */
    m->ztest = st->zbuffer && !plane;
    m->zfunc = st->zfunction;
    m->zwrite = st->zwrite;
    m->blend_src = plane || !w->config.rgb ? BF_ONE : st->blend_src;
    m->blend_dst = plane || !w->config.rgb ? BF_ZERO : st->blend_dst;
    m->index = igl_planes_index(w);
    if (m->index) {
        m->planes = igl_planes_mask(igl_planes_count(c, w, st->drawmode));
        m->keepmask = ~st->writemask & m->planes;
    } else {
        m->keepmask = ~st->writemask;
    }
    m->logicop_on = st->logicop != LO_SRC;
    m->logicop = st->logicop;
    /* afunction(3G) tests RGB alpha; AF_ALWAYS is no test. */
    m->atest = w->config.rgb && !plane && st->afunc != AF_ALWAYS;
    m->afunc = st->afunc;
    m->aref = st->aref;
    m->pattern = pattern_rows(c, st->pattern, &m->pattern_size);
    if (st->linestyle != 0 &&
        (size_t)st->linestyle < c->fragment.linestyles_cap &&
        c->fragment.linestyles[st->linestyle].defined) {
        m->linestyle = c->fragment.linestyles[st->linestyle].bits;
        m->lsrepeat = st->lsrepeat;
    }
}

/* Built once per change of its inputs, not per primitive: the window's
 * setters mark its cache stale (igl_state_mode_changed), the tables and
 * multimap bump c->fragment.generation.  The copy is the same bits a
 * fresh build gives, so nothing drawn changes. */
/* The window's raster mode, built if one of its fields changed. */
static const struct igl_mode_cache *mode_cache(const struct igl_context *c,
                                               struct igl_window *w)
{
    struct igl_mode_cache *mc = &w->st.mode_cache;
    if (!mc->valid || mc->tables != c->fragment.generation) {
        build_mode(c, w, &mc->mode);
        mc->tables = c->fragment.generation;
        mc->valid = 1;
        mc->builds++;
    }
    return mc;
}

unsigned long igl_fragment_mode_builds(const struct igl_context *c,
                                       struct igl_window *w)
{
    return mode_cache(c, w)->builds;
}

void igl_fragment_mode(const struct igl_context *c, struct igl_window *w,
                       struct igl_raster_mode *m, int polygon, int inclusive)
{
    *m = mode_cache(c, w)->mode;
    memcpy(m->flat_color, w->st.color, sizeof m->flat_color);
    m->inclusive = inclusive;
    if (!polygon) {
        m->pattern = NULL;
        m->pattern_size = 0;
    }
}

void igl_fragment_state_init(struct igl_state *st)
{
    /* logicop(3G), deflinestyle(3G), defpattern(3G): LO_SRC, the solid
     * line style (repeat 1) and the solid pattern 0. */
    st->logicop = LO_SRC;
    st->linestyle = 0;
    st->lsrepeat = 1;
    st->resetls = 1;                    /* resetls(3G), lsbackup(3G) */
    st->lsbackup = 0;
    st->ls_phase = 0;
    st->pntsize = 1;
    st->pattern = 0;
    st->afunc = AF_ALWAYS;              /* afunction: no alpha test */
    st->aref = 0;
    igl_planes_mode_reset(st);
}

/* ---- write masks, logic operations, line styles, patterns -------------- */

void igl_fragment_writemask(struct igl_context *c, long mask, long call)
{
    const char *name = call == IGL_WMPACK ? "wmpack" : "writemask";
    struct igl_window *w = igl_window_for(c, name);
    unsigned long v = (unsigned long)mask & 0xffffffffUL;
    if (!w)
        return;
    if (call == IGL_WMPACK) {
        if (igl_planes_index(w)) {
            igl_warn(c, name, "packed RGB mask in colour-map mode (ignored)");
            return;
        }
    } else {
        uint32_t planes;
        if (!igl_planes_index(w)) {
            igl_warn(c, name, "colour-index mask in RGB mode (ignored; use "
                     "RGBwritemask)");
            return;
        }
        planes = igl_planes_mask(igl_planes_count(c, w, w->st.drawmode));
        if (v & ~(unsigned long)planes)
            igl_warn(c, name, "mask 0x%lx is wider than the %d planes; the "
                     "extra bits are dropped", v,
                     igl_planes_count(c, w, w->st.drawmode));
        v &= planes;
    }
    w->st.writemask = (uint32_t)v;
    igl_state_mode_changed(&w->st);
}

void igl_fragment_rgbwritemask(struct igl_context *c, long r, long g, long b)
{
    struct igl_window *w = igl_window_for(c, "RGBwritemask");
    long in[3] = { r, g, b };
    uint32_t v;
    if (!w)
        return;
    if (igl_planes_index(w)) {
        igl_warn(c, "RGBwritemask", "RGB mask in colour-map mode (ignored)");
        return;
    }
    /* RGBwritemask(3G) sets the red, green and blue masks; the alpha
     * planes keep their mask (wmpack sets all four). */
    v = w->st.writemask & 0xff000000u;
    for (int k = 0; k < 3; k++) {
        if (in[k] & ~0xffL)
            igl_warn(c, "RGBwritemask", "mask wider than the 8 planes of a "
                     "component; the extra bits are dropped");
        v |= (uint32_t)(in[k] & 0xff) << (8 * k);
    }
    w->st.writemask = v;
    igl_state_mode_changed(&w->st);
}

void igl_fragment_logicop(struct igl_context *c, long op)
{
    struct igl_window *w = igl_window_for(c, "logicop");
    if (!w)
        return;
    if (op & ~0xfL)
        igl_warn(c, "logicop", "opcode 0x%lx: only the low 4 bits are used",
                 op);
    w->st.logicop = (int)(op & 0xf);
    /* logicop(3G): logic operations and blending are exclusive; any
     * opcode but LO_SRC forces the blend factors to BF_ONE, BF_ZERO. */
    if (w->st.logicop != LO_SRC) {
        w->st.blend_src = BF_ONE;
        w->st.blend_dst = BF_ZERO;
    }
    igl_state_mode_changed(&w->st);
}

void igl_fragment_linestyle(struct igl_context *c, long n)
{
    struct igl_window *w = igl_window_for(c, "setlinestyle");
    if (!w)
        return;
    if (n != 0 && (n < 0 || (size_t)n >= c->fragment.linestyles_cap ||
                   !c->fragment.linestyles[n].defined)) {
        igl_warn(c, "setlinestyle", "line style %ld is not defined (ignored)",
                 n);
        return;
    }
    w->st.linestyle = n;
    igl_state_mode_changed(&w->st);
}

void igl_fragment_lsrepeat(struct igl_context *c, long factor)
{
    struct igl_window *w = igl_window_for(c, "lsrepeat");
    if (!w)
        return;
    if (factor < 1 || factor > 256) {
        igl_warn(c, "lsrepeat", "factor %ld is outside 1..256 (ignored)",
                 factor);
        return;
    }
    w->st.lsrepeat = (int)factor;
    igl_state_mode_changed(&w->st);
}

void igl_fragment_resetls(struct igl_context *c, long on)
{
    struct igl_window *w = igl_window_for(c, "resetls");
    if (!w)
        return;
    /* resetls(3G): any call also starts the style afresh. */
    w->st.resetls = on != 0;
    w->st.ls_phase = 0;
}

void igl_fragment_lsbackup(struct igl_context *c, long on)
{
    struct igl_window *w = igl_window_for(c, "lsbackup");
    if (w)
        w->st.lsbackup = on != 0;
}

void igl_fragment_pntsize(struct igl_context *c, long n)
{
    struct igl_window *w = igl_window_for(c, "pntsize");
    if (!w)
        return;
    if (n < 1 || n > 256) {
        igl_warn(c, "pntsize", "size %ld is outside 1..256 (ignored)", n);
        return;
    }
    w->st.pntsize = (int)n;
}

/* afunction(3G) (IRIS-4D): fragments are kept when their alpha compares
 * with ref as func says; ref is an alpha value 0..255. */
void igl_fragment_afunction(struct igl_context *c, long ref, long func)
{
    struct igl_window *w = igl_window_for(c, "afunction");
    if (!w)
        return;
    if (func < AF_NEVER || func > AF_ALWAYS) {
        igl_warn(c, "afunction", "unknown function %ld (ignored)", func);
        return;
    }
    if (ref < 0 || ref > 255)
        igl_warn(c, "afunction", "reference %ld is outside 0..255 (clamped)",
                 ref);
    w->st.afunc = (int)func;
    w->st.aref = ref < 0 ? 0 : ref > 255 ? 255 : (int)ref;
    igl_state_mode_changed(&w->st);
}

void igl_fragment_pattern(struct igl_context *c, long n)
{
    struct igl_window *w = igl_window_for(c, "setpattern");
    if (!w)
        return;
    /* setpattern(3G): "If you specify an undefined pattern, the default
     * pattern is selected" -- pattern 0, solid.  One warning says so, as
     * the program most likely meant another pattern. */
    if (n != 0 && (n < 0 || (size_t)n >= c->fragment.patterns_cap ||
                   !c->fragment.patterns[n].size)) {
        igl_warn(c, "setpattern", "pattern %ld is not defined; pattern 0 "
                 "(solid) selected", n);
        n = 0;
    }
    w->st.pattern = n;
    igl_state_mode_changed(&w->st);
}

/* ---- what the IRIS-4D/70G had ------------------------------------------ */

long igl_fragment_gdesc(long inquiry)
{
    switch (inquiry) {
    case GD_LOGICOP: return 1;
    case GD_PATSIZE_64: return 1;
    case GD_LINESMOOTH_CMODE: case GD_LINESMOOTH_RGB:
    case GD_PNTSMOOTH_CMODE: case GD_PNTSMOOTH_RGB:
    case GD_POLYSMOOTH:
        return 0;
    case GD_BITS_NORM_SNG_MMAP: case GD_BITS_NORM_DBL_MMAP: return 8;
    case GD_NMMAPS: return 16;
    case GD_BITS_OVER_SNG_CMODE: case GD_BITS_UNDR_SNG_CMODE:
    case GD_BITS_PUP_SNG_CMODE: case GD_BITS_CURSOR:
        return 2;
    case GD_OVERUNDER_SHARED: return 1;
    case GD_PUP_TO_OVERUNDER: return 0;
    case GD_NBLINKS: return 20;
    default: return 0;
    }
}
