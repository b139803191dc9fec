/* SPDX-License-Identifier: MIT */
/*
 * color.c - the current colour.
 *
 * RGB colour commands (cpack, c3f, RGBcolor, ...) set the current colour,
 * or, while lighting is on and lmcolor is not LMC_COLOR, a property of
 * the bound material (light.c decides).  In colour-map mode (and in the
 * overlay, underlay, pop-up and cursor planes) color(i) makes the index
 * itself the current colour, carried in channel 0 to the framebuffer,
 * which stores indices; the colour map is looked up only when a frame is
 * shown (planes.c), so a later mapcolor recolours what was drawn.
 */
#include "color.h"

#include "light.h"
#include "planes.h"

static void set_current(struct igl_state *st, const float rgba[4])
{
    for (int k = 0; k < 4; k++)
        st->color[k] = rgba[k];
    /* lmcolor(3G): a colour last before a vertex means it is coloured,
     * not lit. */
    st->last_attribute = IGL_LAST_COLOR;
}

static const char *const color_call_names[] = {
    [IGL_CPACK] = "cpack", [IGL_C3F] = "c3f", [IGL_C4F] = "c4f",
    [IGL_C3I] = "c3i", [IGL_C4I] = "c4i", [IGL_C3S] = "c3s",
    [IGL_C4S] = "c4s", [IGL_RGBCOLOR] = "RGBcolor",
};

void igl_color_rgba(struct igl_context *c, float r, float g, float b, float a,
                    long call)
{
    const char *name = call >= IGL_CPACK && call <= IGL_RGBCOLOR
                           ? color_call_names[call] : "RGBcolor";
    struct igl_window *w = igl_window_for(c, name);
    float rgba[4] = { r, g, b, a };
    if (!w)
        return;
    if (igl_planes_index(w)) {
        igl_warn(c, name, "RGB colour in colour-map mode (ignored)");
        return;
    }
    for (int k = 0; k < 4; k++)
        rgba[k] = rgba[k] != rgba[k] ? 0.0f : rgba[k];  /* NaN -> 0 */
    if (igl_light_color_command(c, &w->st, rgba))
        return;
    set_current(&w->st, rgba);
}

void igl_color_index(struct igl_context *c, long index)
{
    struct igl_window *w = igl_window_for(c, "color");
    float rgba[4] = { 0.0f, 0.0f, 0.0f, 1.0f };
    long i;
    if (!w)
        return;
    if (!igl_planes_index(w)) {
        igl_warn(c, "color", "colour index in RGB mode (ignored)");
        return;
    }
    i = index & (IGL_COLORMAP_SIZE - 1);
    rgba[0] = (float)i;
    w->st.color_index = i;
    set_current(&w->st, rgba);
}

static short clamp255(long v)
{
    return (short)(v < 0 ? 0 : v > 255 ? 255 : v);
}

void igl_color_mapcolor(struct igl_context *c, long index, long r, long g,
                        long b)
{
    const struct igl_window *w = c->cur;
    int kind = w ? igl_planes_kind(w->st.drawmode) : -1;
    long size = kind >= 0 ? IGL_PLANE_MAP_SIZE
                : c->cmap.multimap ? 256 : IGL_COLORMAP_SIZE;
    short *e;
    if (index < 0 || index >= size) {
        igl_warn(c, "mapcolor", "index %ld is outside the colour map "
                 "(ignored)", index);
        return;
    }
    /* The map of the current drawing mode's planes (drawmode(3G)); in
     * multimap mode, entry index of the map setmap chose. */
    e = igl_planes_map_entry(c, w, index);
    e[0] = clamp255(r);
    e[1] = clamp255(g);
    e[2] = clamp255(b);
}
