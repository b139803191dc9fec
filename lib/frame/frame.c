/* SPDX-License-Identifier: MIT */
/*
 * frame.c - the framebuffer stage.
 *
 * Each window owns 32-bit colour buffers (one, or front and back when
 * double-buffered) with row 0 at the bottom - the layout of lrectread,
 * so pixels cross the API without reordering - and a signed 32-bit z
 * buffer holding the IRIS-4D's 24-bit range.  An RGB window stores
 * packed 0xAABBGGRR; a colour-map window stores the colour index, looked
 * up only when a frame is shown (planes.c: igl_frame_rgba).  The system
 * planes (overlay, underlay, pop-up, cursor) are separate index arrays,
 * drawn into in their drawing modes.
 */
#include "frame.h"


#include <stdlib.h>
#include <string.h>

#include "fragment.h"
#include "planes.h"
#include "bands.h"

int igl_frame_alloc(struct igl_framebuffer *fb, int width, int height,
                    int doublebuffer)
{
    size_t n = (size_t)width * (size_t)height;
    uint32_t *c0 = malloc(n * sizeof *c0);
    uint32_t *c1 = doublebuffer ? malloc(n * sizeof *c1) : NULL;
    int32_t *z = malloc(n * sizeof *z);
    if (!c0 || !z || (doublebuffer && !c1)) {
        free(c0);
        free(c1);
        free(z);
        return -1;
    }
    memset(c0, 0, n * sizeof *c0);
    if (c1)
        memset(c1, 0, n * sizeof *c1);
    for (size_t i = 0; i < n; i++)
        z[i] = (int32_t)IGL_ZMAX;
    igl_frame_release(fb);
    fb->width = width;
    fb->height = height;
    fb->color[0] = c0;
    fb->color[1] = c1;
    fb->z = z;
    fb->front = 0;
    return 0;
}

void igl_frame_release(struct igl_framebuffer *fb)
{
    free(fb->color[0]);
    free(fb->color[1]);
    free(fb->z);
    for (int k = 0; k < IGL_PLANE_KINDS; k++)
        free(fb->plane[k]);
    memset(fb, 0, sizeof *fb);
}

uint32_t *igl_frame_visible(const struct igl_window *w)
{
    return w->fb.color[w->fb.front];
}

static uint32_t *back_buffer(const struct igl_window *w)
{
    return w->fb.color[1] ? w->fb.color[1 - w->fb.front] : NULL;
}

/* The screen mask clipped to the window: where anything may be drawn. */
static int clip_rect(const struct igl_window *w, struct igl_rect *r)
{
    const struct igl_rect *m = &w->st.scrmask;
    int l = m->left < m->right ? m->left : m->right;
    int rt = m->left < m->right ? m->right : m->left;
    int b = m->bottom < m->top ? m->bottom : m->top;
    int t = m->bottom < m->top ? m->top : m->bottom;
    r->left = l < 0 ? 0 : l;
    r->bottom = b < 0 ? 0 : b;
    r->right = rt >= w->fb.width ? w->fb.width - 1 : rt;
    r->top = t >= w->fb.height ? w->fb.height - 1 : t;
    return r->left <= r->right && r->bottom <= r->top;
}

/* The clip rectangle, and a tile window that is all of it: the whole
 * primitive is drawn. */
static int untiled(struct igl_window *w, struct igl_raster_target *t)
{
    if (!clip_rect(w, &t->clip))
        return 0;
    t->tile = t->clip;
    return 1;
}

int igl_frame_target(struct igl_context *c, struct igl_window *w,
                     struct igl_raster_target *t)
{
    int k = 0;
    int kind = igl_planes_kind(w->st.drawmode);
    memset(t, 0, sizeof *t);
    /* pick, gselect and feedback draw nothing: while one is on, the
     * route's sink is not the draw sink (route.h), and clears, pixel
     * writes and text, which do not go through a sink, stop here. */
    if (c->route.sink)
        return 0;
    t->work = &c->work.raster;
    if (kind >= 0) {
        /* A system plane: one buffer, no z; nothing when it has no planes
         * (overlay(0), underlay(0)), nor in CURSORDRAW, where "only
         * mapcolor and getmcolor perform a function" (drawmode(3G)). */
        if (kind == IGL_PLANE_CURSOR ||
            igl_planes_count(c, w, w->st.drawmode) == 0 ||
            !(t->color[0] = igl_planes_buffer(w, kind)))
            return 0;
        t->z = w->fb.z;
        t->width = w->fb.width;
        t->height = w->fb.height;
        return untiled(w, t);
    }
    if (w->st.draw_back && back_buffer(w))
        t->color[k++] = back_buffer(w);
    if (w->st.draw_front || !w->config.doublebuffer)
        t->color[k++] = w->fb.color[w->fb.front];
    if (k == 2 && t->color[0] == t->color[1])
        t->color[1] = NULL;
    t->z = w->fb.z;
    t->width = w->fb.width;
    t->height = w->fb.height;
    return k > 0 && untiled(w, t);
}

/* ---- the framebuffer door ---------------------------------------------- */

void igl_frame_settle(struct igl_context *c)
{
    igl_bands_sync(c);
}

/* A rectangle with its corners in order (a viewport may be given with
 * right < left or top < bottom). */
static struct igl_rect ordered(const struct igl_rect *r)
{
    struct igl_rect o;
    o.left = r->left < r->right ? r->left : r->right;
    o.right = r->left < r->right ? r->right : r->left;
    o.bottom = r->bottom < r->top ? r->bottom : r->top;
    o.top = r->bottom < r->top ? r->top : r->bottom;
    return o;
}

int igl_frame_direct(struct igl_context *c, struct igl_window *w,
                     struct igl_raster_target *t)
{
    struct igl_rect v = ordered(&w->st.viewport);
    /* pixel writes and text draw straight into the framebuffer */
    igl_frame_settle(c);
    if (!igl_frame_target(c, w, t))
        return 0;
    if (t->clip.left < v.left) t->clip.left = v.left;
    if (t->clip.right > v.right) t->clip.right = v.right;
    if (t->clip.bottom < v.bottom) t->clip.bottom = v.bottom;
    if (t->clip.top > v.top) t->clip.top = v.top;
    return t->clip.left <= t->clip.right && t->clip.bottom <= t->clip.top;
}

/* Fills the clip rectangle of the draw buffers with rgba (through the
 * write mask and pattern of m, when given) and/or the z buffer with z;
 * the raster threads do it band by band (bands.c). */
static void fill_rect(struct igl_context *c, struct igl_window *w,
                      int do_color, uint32_t rgba, int do_z, int32_t z,
                      const struct igl_raster_mode *m)
{
    struct igl_raster_target t;
    struct igl_band_fill f;
    if (!igl_frame_target(c, w, &t))
        return;
    w->dirty = 1;
    memset(&f, 0, sizeof f);
    f.do_color = do_color;
    f.do_z = do_z;
    f.rgba = rgba;
    f.z = z;
    f.masked = m && (m->keepmask || m->pattern);
    if (f.masked)
        f.m = *m;
    igl_bands_fill(c, &t, &f);
}

/* The current colour as stored: packed RGBA, or the index. */
static uint32_t current_packed(const struct igl_window *w)
{
    const struct igl_state *st = &w->st;
    uint32_t v = 0;
    if (igl_planes_index(w))
        return (uint32_t)st->color_index;
    for (int k = 0; k < 4; k++) {
        float f = st->color[k];
        /* clamped as a float: converting 1e30 or NaN is undefined */
        int b = !(f > 0.0f) ? 0 : f >= 1.0f ? 255 : (int)(f * 255.0f + 0.5f);
        v |= (uint32_t)b << (8 * k);
    }
    return v;
}

void igl_frame_clear(struct igl_context *c)
{
    struct igl_window *w = igl_window_for(c, "clear");
    struct igl_raster_mode m;
    uint32_t v;
    if (!w)
        return;
    /* clear(3G): the screen mask area takes the current colour "using
     * the current writemask and pattern". */
    igl_fragment_mode(c, w, &m, 1, 0);
    v = current_packed(w);
    fill_rect(c, w, 1, m.index ? v & m.planes : v, 0, 0, &m);
}

void igl_frame_zclear(struct igl_context *c)
{
    struct igl_window *w = igl_window_for(c, "zclear");
    /* zclear loads the largest value, the far end of the default range. */
    if (w)
        fill_rect(c, w, 0, 0, 1, (int32_t)IGL_ZMAX, NULL);
}

void igl_frame_czclear(struct igl_context *c, long cval, long zval)
{
    struct igl_window *w = igl_window_for(c, "czclear");
    uint32_t rgba;
    if (!w)
        return;
    if (w->config.rgb) {
        /* czclear(3G): packed 0xaabbggrr as in cpack. */
        rgba = (uint32_t)((unsigned long)cval & 0xffffffffUL);
    } else {
        rgba = (uint32_t)(cval & (IGL_COLORMAP_SIZE - 1));
    }
    if (zval < IGL_ZMIN || zval > IGL_ZMAX) {
        igl_warn(c, "czclear", "z value outside GD_ZMIN..GD_ZMAX is clamped");
        zval = zval < IGL_ZMIN ? IGL_ZMIN : IGL_ZMAX;
    }
    /* czclear(3G): the write mask does not apply. */
    fill_rect(c, w, 1, rgba, 1, (int32_t)zval, NULL);
}

void igl_frame_swap(struct igl_context *c, struct igl_window *w)
{
    igl_frame_settle(c);
    if (w->config.doublebuffer && w->fb.color[1])
        w->fb.front ^= 1;
}

/* The buffer readsource names; NULL for a system plane never drawn
 * into, which reads as 0. */
static const uint32_t *read_buffer(const struct igl_window *w)
{
    int kind = igl_planes_kind(w->st.drawmode);
    switch (w->st.readsource) {
    case SRC_FRONT: return w->fb.color[w->fb.front];
    case SRC_BACK: return back_buffer(w) ? back_buffer(w)
                                         : w->fb.color[w->fb.front];
    case SRC_PUP: return w->fb.plane[IGL_PLANE_PUP];
    case SRC_OVER: return w->fb.plane[IGL_PLANE_OVER];
    case SRC_UNDER: return w->fb.plane[IGL_PLANE_UNDER];
    default:
        /* SRC_AUTO reads the buffer being drawn: in a system plane's
         * drawing mode, that plane. */
        if (kind >= 0)
            return w->fb.plane[kind];
        if (w->config.doublebuffer && back_buffer(w) && !w->st.draw_front)
            return back_buffer(w);
        return w->fb.color[w->fb.front];
    }
}

long igl_frame_read(struct igl_window *w, long x1, long y1, long x2, long y2,
                    unsigned long *out)
{
    const uint32_t *src = read_buffer(w);
    long n = 0;
    int zsrc = w->st.readsource == SRC_ZBUFFER;
    /* Rows run from y1 up to y2, each from x1 to x2 (bottom row first);
     * pixels outside the window read as 0. */
    for (long y = y1; y <= y2; y++) {
        for (long x = x1; x <= x2; x++) {
            unsigned long v = 0;
            if (x >= 0 && y >= 0 && x < w->fb.width && y < w->fb.height) {
                size_t i = (size_t)y * (size_t)w->fb.width + (size_t)x;
                v = zsrc ? (unsigned long)(uint32_t)w->fb.z[i]
                    : src ? src[i] : 0;
            }
            out[n++] = v;
        }
    }
    return n;
}

void igl_frame_write(struct igl_context *c, struct igl_window *w, long x1,
                     long y1, long x2, long y2, const unsigned long *in)
{
    struct igl_raster_target t;
    long n = 0;
    igl_frame_settle(c);
    if (!igl_frame_target(c, w, &t))
        return;
    w->dirty = 1;
    for (long y = y1; y <= y2; y++) {
        for (long x = x1; x <= x2; x++, n++) {
            size_t i;
            if (x < t.clip.left || x > t.clip.right || y < t.clip.bottom ||
                y > t.clip.top)
                continue;
            i = (size_t)y * (size_t)t.width + (size_t)x;
            for (int b = 0; b < 2; b++)
                if (t.color[b])
                    t.color[b][i] = (uint32_t)(in[n] & 0xffffffffUL);
        }
    }
}
