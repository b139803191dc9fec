/* SPDX-License-Identifier: MIT */
/*
 * planes.c - drawing modes and the system planes, and the resolve from
 * stored pixels to the colour a frame shows.
 *
 * drawmode(3G) sends drawing to the normal planes or to one of the
 * system planes: overlay, underlay, pop-up (menus) and cursor.  Each
 * system plane kind is a separate array of colour indices with a small
 * colour map of its own; index 0 is transparent.  When a frame is written
 * or read as RGB, a non-zero cursor, pop-up or overlay index wins over the
 * normal planes, and a non-zero underlay index shows where the normal
 * planes hold 0 (the design notes give the IRIS-4D/70G's plane counts).
 * Colour-map windows store indices: the normal planes' index goes through
 * the colour map (or the small map setmap chose, in multimap mode) here,
 * and only here.  The calls that set the modes and planes are in
 * planes_calls.c; this file is what the other stages call.
 */
#include "planes.h"

#include <stdlib.h>
#include <string.h>


int igl_planes_kind(int drawmode)
{
    switch (drawmode) {
    case OVERDRAW: return IGL_PLANE_OVER;
    case UNDERDRAW: return IGL_PLANE_UNDER;
    case PUPDRAW: return IGL_PLANE_PUP;
    case CURSORDRAW: return IGL_PLANE_CURSOR;
    default: return -1;
    }
}

int igl_planes_index(const struct igl_window *w)
{
    return !w->config.rgb || igl_planes_kind(w->st.drawmode) >= 0;
}

int igl_planes_count(const struct igl_context *c, const struct igl_window *w,
                     int drawmode)
{
    switch (drawmode) {
    case OVERDRAW: return w->config.overlay_planes;
    case UNDERDRAW: return w->config.underlay_planes;
    case PUPDRAW: case CURSORDRAW: return PLANES_PER_KIND;
    default:
        if (w->config.rgb)
            return 24;
        return c->cmap.multimap ? 8 : IGL_CMAP_PLANES;
    }
}

uint32_t *igl_planes_buffer(struct igl_window *w, int kind)
{
    struct igl_framebuffer *fb = &w->fb;
    if (!fb->plane[kind])
        fb->plane[kind] = calloc((size_t)fb->width * (size_t)fb->height,
                                 sizeof *fb->plane[kind]);
    return fb->plane[kind];
}

void igl_planes_map_init(struct igl_context *c)
{
    /* Pop-up planes: PUP_CLEAR, PUP_COLOR (red, as menus' highlight),
     * PUP_BLACK, PUP_WHITE (gl.h's names).  The other kinds start with the
     * normal map's first entries: transparent, red, green, yellow. */
    static const short pup[4][3] = {
        { 0, 0, 0 }, { 255, 0, 0 }, { 0, 0, 0 }, { 255, 255, 255 } };
    for (int k = 0; k < IGL_PLANE_KINDS; k++)
        for (int i = 0; i < IGL_PLANE_MAP_SIZE; i++)
            for (int j = 0; j < 3; j++)
                c->cmap.plane_map[k][i][j] =
                    k == IGL_PLANE_PUP ? (i < 4 ? pup[i][j] : 0)
                                       : (short)(i < 8 && ((i >> j) & 1) ? 255
                                                                         : 0);
}

/* The colour-map entry a normal-plane index names: in multimap mode,
 * entry v % 256 of the map setmap chose. */
static size_t normal_slot(const struct igl_context *c, uint32_t v)
{
    if (c->cmap.multimap)
        return (size_t)(c->cmap.current_map & 15) * 256 + (v & 255);
    return v & (IGL_COLORMAP_SIZE - 1);
}

short *igl_planes_map_entry(struct igl_context *c, const struct igl_window *w,
                            long index)
{
    int kind = w ? igl_planes_kind(w->st.drawmode) : -1;
    if (kind >= 0)
        return c->cmap.plane_map[kind][index & (IGL_PLANE_MAP_SIZE - 1)];
    return c->cmap.map[normal_slot(c, (uint32_t)index)];
}

static uint32_t pack_entry(const short rgb[3])
{
    return (uint32_t)rgb[0] | (uint32_t)rgb[1] << 8 | (uint32_t)rgb[2] << 16 |
           0xff000000u;
}

static uint32_t gamma_applied(const struct igl_context *c, uint32_t v)
{
    return (uint32_t)c->cmap.gamma[0][v & 0xff] |
           (uint32_t)c->cmap.gamma[1][(v >> 8) & 0xff] << 8 |
           (uint32_t)c->cmap.gamma[2][(v >> 16) & 0xff] << 16 | (v & 0xff000000u);
}

/* A system plane's index at pixel i, 0 when the plane was never drawn. */
static uint32_t plane_at(const struct igl_window *w, int kind, size_t i)
{
    const uint32_t *p = w->fb.plane[kind];
    return p ? p[i] & (IGL_PLANE_MAP_SIZE - 1) : 0;
}

uint32_t igl_frame_rgba(const struct igl_context *c,
                        const struct igl_window *w, const uint32_t *buf,
                        size_t i)
{
    static const int over[] = { IGL_PLANE_CURSOR, IGL_PLANE_PUP,
                                IGL_PLANE_OVER };
    uint32_t v = buf[i], p;
    int shown = 0;
    for (int k = 0; k < 3 && !shown; k++) {
        if ((p = plane_at(w, over[k], i)) != 0) {
            v = pack_entry(c->cmap.plane_map[over[k]][p]);
            shown = 1;
        }
    }
    if (!shown && buf[i] == 0 && (p = plane_at(w, IGL_PLANE_UNDER, i)) != 0)
        v = pack_entry(c->cmap.plane_map[IGL_PLANE_UNDER][p]);
    else if (!shown && !w->config.rgb)
        v = pack_entry(c->cmap.map[normal_slot(c, buf[i])]);
    return c->cmap.gamma_set ? gamma_applied(c, v) : v;
}

int igl_frame_needs_resolve(const struct igl_context *c,
                            const struct igl_window *w)
{
    if (!w->config.rgb || c->cmap.gamma_set)
        return 1;
    for (int k = 0; k < IGL_PLANE_KINDS; k++)
        if (w->fb.plane[k])
            return 1;
    return 0;
}

void igl_frame_resolve(const struct igl_context *c, const struct igl_window *w,
                       const uint32_t *buf, uint32_t *out)
{
    size_t n = (size_t)w->fb.width * (size_t)w->fb.height;
    for (size_t i = 0; i < n; i++)
        out[i] = igl_frame_rgba(c, w, buf, i);
}

void igl_planes_config_init(struct igl_config *cfg)
{
    cfg->overlay_planes = PLANES_PER_KIND;
    cfg->underlay_planes = 0;
    cfg->multimap = 0;
}

void igl_planes_gconfig(struct igl_context *c, struct igl_window *w)
{
    /* Planes given to the other kind lose what was drawn in them (gconfig
     * has settled the framebuffer before, frame.h's door). */
    if (!w->config.overlay_planes) {
        free(w->fb.plane[IGL_PLANE_OVER]);
        w->fb.plane[IGL_PLANE_OVER] = NULL;
    }
    if (!w->config.underlay_planes) {
        free(w->fb.plane[IGL_PLANE_UNDER]);
        w->fb.plane[IGL_PLANE_UNDER] = NULL;
    }
    if (c->cmap.multimap != w->config.multimap) {
        c->cmap.current_map = 0;
        c->fragment.generation++;       /* every window's planes changed */
    }
    c->cmap.multimap = w->config.multimap;
    igl_planes_mode_reset(&w->st);
}

void igl_planes_mode_reset(struct igl_state *st)
{
    /* gconfig(3G): every plane writable; drawing in the normal planes. */
    st->writemask = 0xffffffffu;
    st->drawmode = NORMALDRAW;
    for (int k = 0; k <= IGL_PLANE_KINDS; k++) {
        memset(&st->mode_save[k], 0, sizeof st->mode_save[k]);
        st->mode_save[k].color[3] = 1.0f;
        st->mode_save[k].writemask = 0xffffffffu;
    }
    igl_state_mode_changed(st);
}
