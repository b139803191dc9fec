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
 * and only here.
 */
#include "planes.h"

#include <stdlib.h>

#include "fragment.h"
#include "frame.h"
#include "bands.h"

/* Planes of each system kind on the IRIS-4D/70G: the 4 system planes
 * beside the 24 colour planes, 2 for the pop-up menus (shared with the
 * overlay or the underlay) and 2 for the cursor. */
#define PLANES_PER_KIND 2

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
    /* Planes given to the other kind lose what was drawn in them. */
    igl_bands_sync(c);
    if (!w->config.overlay_planes) {
        free(w->fb.plane[IGL_PLANE_OVER]);
        w->fb.plane[IGL_PLANE_OVER] = NULL;
    }
    if (!w->config.underlay_planes) {
        free(w->fb.plane[IGL_PLANE_UNDER]);
        w->fb.plane[IGL_PLANE_UNDER] = NULL;
    }
    if (c->cmap.multimap != w->config.multimap)
        c->cmap.current_map = 0;
    c->cmap.multimap = w->config.multimap;
    igl_fragment_gconfig(&w->st);
}

/* ---- drawmode --------------------------------------------------------- */

static int slot_of(int drawmode)
{
    int kind = igl_planes_kind(drawmode);
    return kind < 0 ? IGL_PLANE_KINDS : kind;
}

/* drawmode(3G) (IRIS-4D, 1987): "available only in immediate mode", so
 * it is not recorded into objects. */
void drawmode(long mode)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "drawmode");
    struct igl_mode_save *from, *to;
    if (!w)
        return;
    if (mode != NORMALDRAW && igl_planes_kind((int)mode) < 0) {
        igl_warn(c, "drawmode", "unknown mode %ld (ignored)", mode);
        return;
    }
    /* drawmode(3G): each mode keeps its own colour and write mask. */
    from = &w->st.mode_save[slot_of(w->st.drawmode)];
    to = &w->st.mode_save[slot_of((int)mode)];
    from->color_index = w->st.color_index;
    for (int k = 0; k < 4; k++)
        from->color[k] = w->st.color[k];
    from->writemask = w->st.writemask;
    w->st.drawmode = (int)mode;
    w->st.color_index = to->color_index;
    for (int k = 0; k < 4; k++)
        w->st.color[k] = to->color[k];
    w->st.writemask = to->writemask;
}

/* pupmode(3G): "enables the two highest-order bitplanes", the pop-up
 * menu planes, for writing; endpupmode(3G) disables them.  The 4D's
 * drawmode(PUPDRAW) and drawmode(NORMALDRAW) are the same switch. */
void pupmode(void) { drawmode(PUPDRAW); }
void endpupmode(void) { drawmode(NORMALDRAW); }
long getdrawmode(void)
{
    struct igl_window *w = igl_window_for(igl_context(), "getdrawmode");
    return w ? w->st.drawmode : NORMALDRAW;
}

/* overlay(3G), underlay(3G): how many of the shared planes each gets,
 * taking effect at gconfig; on the 70G they share PLANES_PER_KIND planes,
 * so giving one kind planes takes them from the other. */
static void share_planes(const char *call, long planes, int is_overlay)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, call);
    if (!w)
        return;
    if (planes < 0 || planes > PLANES_PER_KIND) {
        igl_warn(c, call, "%ld planes asked for; the IRIS-4D/70G has 0..%d "
                 "(ignored)", planes, PLANES_PER_KIND);
        return;
    }
    if (is_overlay) {
        w->pending.overlay_planes = (int)planes;
        if (planes)
            w->pending.underlay_planes = 0;
    } else {
        w->pending.underlay_planes = (int)planes;
        if (planes)
            w->pending.overlay_planes = 0;
    }
}

void overlay(long planes) { share_planes("overlay", planes, 1); }
void underlay(long planes) { share_planes("underlay", planes, 0); }

/* ---- the public resolve ----------------------------------------------- */

unsigned int irisgl_rgba(const unsigned int *buffer, long x, long y)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "irisgl_rgba");
    if (!w || !buffer || x < 0 || y < 0 || x >= w->fb.width ||
        y >= w->fb.height)
        return 0;
    igl_bands_sync(c);
    if ((const uint32_t *)buffer != w->fb.color[0] &&
        (const uint32_t *)buffer != w->fb.color[1]) {
        igl_warn(c, "irisgl_rgba", "not a colour buffer of the current "
                 "window");
        return 0;
    }
    return igl_frame_rgba(c, w, (const uint32_t *)buffer,
                          (size_t)y * (size_t)w->fb.width + (size_t)x);
}
