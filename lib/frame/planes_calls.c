/* SPDX-License-Identifier: MIT */
/*
 * planes_calls.c - the IRIS GL calls of the drawing modes and system
 * planes (drawmode(3G), pupmode, endpupmode, pupcolor, getdrawmode,
 * overlay(3G), underlay(3G)) and the library's irisgl_rgba; planes.c
 * keeps the planes themselves, which the other stages call.
 */
#include "planes.h"

#include "color.h"
#include "frame.h"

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
    igl_state_mode_changed(&w->st);
}

/* pupmode(3G): "enables the two highest-order bitplanes", the pop-up
 * menu planes, for writing; endpupmode(3G) disables them.  The 4D's
 * drawmode(PUPDRAW) and drawmode(NORMALDRAW) are the same switch. */
void pupmode(void) { drawmode(PUPDRAW); }
void endpupmode(void) { drawmode(NORMALDRAW); }
/* pupcolor(3G) (GL2): the colour drawing into the pop-up planes uses,
 * 1 to 3 (PUP_COLOR, PUP_BLACK, PUP_WHITE).  That is PUPDRAW's own
 * colour (drawmode keeps one per mode), set without leaving the current
 * mode.  Immediate only, as the page says: never recorded. */
void pupcolor(long c)
{
    struct igl_context *ctx = igl_context();
    struct igl_window *w = igl_window_for(ctx, "pupcolor");
    long mode;
    if (!w)
        return;
    mode = w->st.drawmode;
    if (mode != PUPDRAW)
        drawmode(PUPDRAW);
    igl_color_index(ctx, c);
    if (mode != PUPDRAW)
        drawmode(mode);
}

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
    igl_frame_settle(c);
    if ((const uint32_t *)buffer != w->fb.color[0] &&
        (const uint32_t *)buffer != w->fb.color[1]) {
        igl_warn(c, "irisgl_rgba", "not a colour buffer of the current "
                 "window");
        return 0;
    }
    return igl_frame_rgba(c, w, (const uint32_t *)buffer,
                          (size_t)y * (size_t)w->fb.width + (size_t)x);
}
