/* SPDX-License-Identifier: MIT */
/*
 * state.c - plain drawing-state settings and a window's initial state.
 *
 * Defaults are IRIS GL's: Gouraud shading, z-buffer off with ZF_LEQUAL
 * over the full depth range, no facing removal, no blending, old-style
 * polygon compatibility on (glcompat(3G): "By default, old-style polygon
 * mode is 1").
 */
#include "state.h"

#include <string.h>

#include "cmap.h"
#include "fragment.h"
#include "light.h"
#include "matrix.h"

void igl_state_init(struct igl_state *st, int width, int height)
{
    struct igl_assembly as = st->as;    /* keep the vertex buffer */
    memset(st, 0, sizeof *st);
    as.prim = IGL_PRIM_NONE;
    as.count = 0;
    as.pending_from = 0;
    as.light_later = 0;
    as.unlit = 0;
    st->as = as;
    igl_matrix_init(st, width, height);
    st->color[3] = 1.0f;
    st->normal[2] = 1.0f;
    st->last_attribute = IGL_LAST_NORMAL;
    st->shademodel = GOURAUD;
    st->zfunction = ZF_LEQUAL;
    st->zwrite = 1;
    st->znear = IGL_ZMIN;
    st->zfar = IGL_ZMAX;
    st->blend_src = BF_ONE;
    st->blend_dst = BF_ZERO;
    st->readsource = SRC_AUTO;
    st->oldpolygon = 1;
    st->linewidth = 1;
    igl_light_state_init(&st->light);
    igl_fragment_state_init(st);
    igl_cmap_state_init(st);
    igl_state_default_buffers(st, 0);
}

void igl_state_default_buffers(struct igl_state *st, int doublebuffer)
{
    /* doublebuffer(3G): gconfig draws into the back buffer only. */
    st->draw_front = !doublebuffer;
    st->draw_back = doublebuffer;
}

static struct igl_state *state_for(struct igl_context *c, const char *call)
{
    struct igl_window *w = igl_window_for(c, call);
    return w ? &w->st : NULL;
}

void igl_state_shademodel(struct igl_context *c, long model)
{
    struct igl_state *st = state_for(c, "shademodel");
    if (!st)
        return;
    if (model != FLAT && model != GOURAUD) {
        igl_warn(c, "shademodel", "unknown shade model %ld (ignored)", model);
        return;
    }
    st->shademodel = (int)model;
    igl_state_mode_changed(st);
}

void igl_state_zbuffer(struct igl_context *c, long on)
{
    struct igl_state *st = state_for(c, "zbuffer");
    if (!st)
        return;
    st->zbuffer = on != 0;
    igl_state_mode_changed(st);
}

void igl_state_zfunction(struct igl_context *c, long func)
{
    struct igl_state *st = state_for(c, "zfunction");
    if (!st)
        return;
    if (func < ZF_NEVER || func > ZF_ALWAYS) {
        igl_warn(c, "zfunction", "unknown function %ld (ignored)", func);
        return;
    }
    st->zfunction = (int)func;
    igl_state_mode_changed(st);
}

void igl_state_zwritemask(struct igl_context *c, long mask)
{
    struct igl_state *st = state_for(c, "zwritemask");
    /* All z bitplanes or none: a partial mask is treated as all. */
    if (!st)
        return;
    st->zwrite = (mask & 0xffffff) != 0;
    igl_state_mode_changed(st);
}

static long clamp_depth(long z)
{
    return z < IGL_ZMIN ? IGL_ZMIN : z > IGL_ZMAX ? IGL_ZMAX : z;
}

void igl_state_lsetdepth(struct igl_context *c, long near, long far)
{
    struct igl_state *st = state_for(c, "lsetdepth");
    if (!st)
        return;
    if (near != clamp_depth(near) || far != clamp_depth(far))
        igl_warn(c, "lsetdepth", "values outside GD_ZMIN..GD_ZMAX are "
                 "clamped");
    st->znear = clamp_depth(near);
    st->zfar = clamp_depth(far);
}

void igl_state_backface(struct igl_context *c, long on)
{
    struct igl_state *st = state_for(c, "backface");
    if (st)
        st->backface = on != 0;
}

void igl_state_frontface(struct igl_context *c, long on)
{
    struct igl_state *st = state_for(c, "frontface");
    if (st)
        st->frontface = on != 0;
}

void igl_state_blendfunction(struct igl_context *c, long sfactor,
                             long dfactor)
{
    struct igl_state *st = state_for(c, "blendfunction");
    if (!st)
        return;
    if (sfactor < BF_ZERO || sfactor > BF_MDA || dfactor < BF_ZERO ||
        dfactor > BF_MDA) {
        igl_warn(c, "blendfunction", "unsupported factor (ignored)");
        return;
    }
    st->blend_src = (int)sfactor;
    st->blend_dst = (int)dfactor;
    /* logicop(3G): blending and logic operations exclude each other. */
    if (sfactor != BF_ONE || dfactor != BF_ZERO)
        st->logicop = LO_SRC;
    igl_state_mode_changed(st);
}

void igl_state_frontbuffer(struct igl_context *c, long on)
{
    struct igl_state *st = state_for(c, "frontbuffer");
    if (st)
        st->draw_front = on != 0;
}

void igl_state_backbuffer(struct igl_context *c, long on)
{
    struct igl_window *w = igl_window_for(c, "backbuffer");
    if (!w)
        return;
    if (on && !w->config.doublebuffer) {
        igl_warn(c, "backbuffer", "the window is single-buffered (ignored)");
        return;
    }
    w->st.draw_back = on != 0;
}

void igl_state_linewidth(struct igl_context *c, long width)
{
    struct igl_state *st = state_for(c, "linewidth");
    if (!st)
        return;
    if (width < 1) {
        igl_warn(c, "linewidth", "width must be at least 1 (ignored)");
        return;
    }
    st->linewidth = width > 255 ? 255 : (int)width;
}

void igl_state_nmode(struct igl_context *c, long mode)
{
    struct igl_state *st = state_for(c, "nmode");
    /* Normals are always renormalised after transformation, so NAUTO and
     * NNORMALIZE draw alike; the mode is kept for completeness. */
    if (st)
        st->normalize_mode = mode == NNORMALIZE;
}
