/* SPDX-License-Identifier: MIT */
/*
 * attrib.c - the attribute stack (the handlers; pushattributes and
 * popattributes are packed in api.c).
 *
 * pushattributes(3G) saves "the global state attributes" its page lists
 * (backbuffer, frontbuffer, color, RGB color, linewidth, raster font,
 * writemask and RGB writemask, linestyle, lsrepeat and pattern), up to
 * ATTRIBSTACKDEPTH (10) levels per window.  A push on a full stack is
 * ignored (as the page says) and an unbalanced pop changes nothing, each
 * with one warning.  Nothing else - matrices, viewport, z-buffer,
 * lighting - is saved.  lsbackup and resetls, also listed, are not
 * provided.
 */
#include "attrib.h"

static void save(const struct igl_state *st, struct igl_attributes *a)
{
    for (int k = 0; k < 4; k++)
        a->color[k] = st->color[k];
    a->color_index = st->color_index;
    a->draw_front = st->draw_front;
    a->draw_back = st->draw_back;
    a->linewidth = st->linewidth;
    a->font = st->font;
    a->writemask = st->writemask;
    a->linestyle = st->linestyle;
    a->lsrepeat = st->lsrepeat;
    a->pattern = st->pattern;
}

static void restore(struct igl_state *st, const struct igl_attributes *a)
{
    for (int k = 0; k < 4; k++)
        st->color[k] = a->color[k];
    st->color_index = a->color_index;
    st->draw_front = a->draw_front;
    st->draw_back = a->draw_back;
    st->linewidth = a->linewidth;
    st->font = a->font;
    st->writemask = a->writemask;
    st->linestyle = a->linestyle;
    st->lsrepeat = a->lsrepeat;
    st->pattern = a->pattern;
    igl_state_mode_changed(st);
}

void igl_attrib_push(struct igl_context *c)
{
    struct igl_window *w = igl_window_for(c, "pushattributes");
    if (!w)
        return;
    if (w->st.attr_depth >= ATTRIBSTACKDEPTH) {
        igl_warn(c, "pushattributes", "attribute stack full, "
                 "ATTRIBSTACKDEPTH is %d (ignored)", ATTRIBSTACKDEPTH);
        return;
    }
    save(&w->st, &w->st.attr_stack[w->st.attr_depth++]);
}

void igl_attrib_pop(struct igl_context *c)
{
    struct igl_window *w = igl_window_for(c, "popattributes");
    if (!w)
        return;
    if (w->st.attr_depth <= 0) {
        igl_warn(c, "popattributes", "attribute stack empty (ignored)");
        return;
    }
    restore(&w->st, &w->st.attr_stack[--w->st.attr_depth]);
}
