/* SPDX-License-Identifier: MIT */
/*
 * config.c - a window's display configuration and what follows from
 * it: RGBmode, cmode, doublebuffer, singlebuffer and gconfig with their
 * inquiries (getdisplaymode, getplanes, getbuffer, getgconfig), the
 * calls that end frames (swapbuffers, gflush, finish), the machine's
 * description (getgdesc, gversion), glcompat, and the framebuffer
 * extension irisgl_get_framebuffer.  Entry points only; the windows
 * themselves are window.c's.
 *
 * Like IRIS GL, a new window is in colour-map, single-buffer mode until
 * RGBmode/doublebuffer and gconfig say otherwise.
 */
#include <stdio.h>

#include "context.h"
#include "fragment.h"
#include "frame.h"
#include "output.h"
#include "planes.h"
#include "state.h"

/* ---- configuration --------------------------------------------------- */

static struct igl_window *config_window(const char *call)
{
    return igl_window_for(igl_context(), call);
}

void RGBmode(void)
{
    struct igl_window *w = config_window("RGBmode");
    if (w)
        w->pending.rgb = 1;
}

void cmode(void)
{
    struct igl_window *w = config_window("cmode");
    if (w)
        w->pending.rgb = 0;
}

void doublebuffer(void)
{
    struct igl_window *w = config_window("doublebuffer");
    if (w)
        w->pending.doublebuffer = 1;
}

void singlebuffer(void)
{
    struct igl_window *w = config_window("singlebuffer");
    if (w)
        w->pending.doublebuffer = 0;
}

void gconfig(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "gconfig");
    if (!w || igl_refused_in_handler(c, "gconfig"))
        return;
    igl_frame_settle(c);          /* buffers may be freed */
    if (w->pending.doublebuffer != w->config.doublebuffer &&
        igl_frame_alloc(&w->fb, w->fb.width, w->fb.height,
                        w->pending.doublebuffer) < 0) {
        igl_warn(c, "gconfig", "out of memory; configuration unchanged");
        return;
    }
    w->config = w->pending;
    igl_state_mode_changed(&w->st);     /* RGB or colour map, planes */
    igl_state_default_buffers(&w->st, w->config.doublebuffer);
    /* cpack(3G): gconfig sets all RGB components to zero; the colour map
     * is not changed (gconfig(3G)). */
    w->st.color[0] = w->st.color[1] = w->st.color[2] = 0.0f;
    w->st.color[3] = 1.0f;
    w->st.color_index = 0;
    igl_planes_gconfig(c, w);
}

long getdisplaymode(void)
{
    struct igl_window *w = config_window("getdisplaymode");
    if (!w)
        return 0;
    if (w->config.rgb)
        return w->config.doublebuffer ? 5 : 0;     /* DMRGBDOUBLE, DMRGB */
    return w->config.doublebuffer ? 2 : 1;         /* DMDOUBLE, DMSINGLE */
}

long getplanes(void)
{
    struct igl_window *w = config_window("getplanes");
    return w ? igl_planes_count(igl_context(), w, w->st.drawmode)
             : IGL_CMAP_PLANES;
}

void swapbuffers(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "swapbuffers");
    /* swapbuffers(3G): ignored in single-buffer mode. */
    if (!w || !w->config.doublebuffer)
        return;
    igl_frame_swap(c, w);
    igl_output_swapped(c, w);
    igl_pace_swapped(c, w);     /* IRISGL_FRAMES, IRISGL_SECONDS */
}

long getbuffer(void)
{
    struct igl_window *w = config_window("getbuffer");
    long b = 0;
    /* getbuffer(3G): 0 "if the system is not in double buffer mode". */
    if (!w || !w->config.doublebuffer)
        return 0;
    if (w->st.draw_back)
        b |= 1;                                     /* BCKBUFFER */
    if (w->st.draw_front)
        b |= 2;                                     /* FRNTBUFFER */
    return b;
}

long getgdesc(long inquiry)
{
    switch (inquiry) {
    case GD_XPMAX: return IGL_SCREEN_WIDTH;
    case GD_YPMAX: return IGL_SCREEN_HEIGHT;
    case GD_XMMAX: return 360;                      /* 19-inch monitor, mm */
    case GD_YMMAX: return 290;
    case GD_ZMIN: return IGL_ZMIN;
    case GD_ZMAX: return IGL_ZMAX;
    case GD_BITS_NORM_SNG_RED: case GD_BITS_NORM_SNG_GREEN:
    case GD_BITS_NORM_SNG_BLUE: case GD_BITS_NORM_DBL_RED:
    case GD_BITS_NORM_DBL_GREEN: case GD_BITS_NORM_DBL_BLUE:
    case GD_BITS_NORM_SNG_ALPHA: case GD_BITS_NORM_DBL_ALPHA:
        return 8;
    case GD_BITS_NORM_SNG_CMODE: case GD_BITS_NORM_DBL_CMODE: return 12;
    case GD_BITS_NORM_ZBUFFER: return 24;
    case GD_BLEND: return 1;
    case GD_NVERTEX_POLY: return GD_NOLIMIT;
    case GD_LIGHTING_TWOSIDE: return 1;
    default: return igl_fragment_gdesc(inquiry);
    }
}

long getgconfig(long buffer)
{
    struct igl_window *w = config_window("getgconfig");
    if (!w)
        return 0;
    switch (buffer) {
    case GC_BITS_CMODE: return w->config.rgb ? 0 : 12;
    case GC_BITS_RED: case GC_BITS_GREEN: case GC_BITS_BLUE:
    case GC_BITS_ALPHA:
        return w->config.rgb ? 8 : 0;
    case GC_BITS_ZBUFFER: return 24;
    case GC_ZMIN: return IGL_ZMIN;
    case GC_ZMAX: return IGL_ZMAX;
    case GC_DOUBLE: return w->config.doublebuffer;
    default: return 0;
    }
}

long gversion(char v[12])
{
    if (v)
        snprintf(v, 12, "GL4DG-irisg");
    return 0;
}

/* A program that never swaps shows its frame when it flushes. */
void gflush(void)
{
    struct igl_context *c = igl_context();
    igl_frame_settle(c);
    igl_pace_boundary(c, NULL, "gflush");
    igl_pace_poll(c);           /* IRISGL_SECONDS, when no frame ended */
}

void finish(void)
{
    struct igl_context *c = igl_context();
    igl_frame_settle(c);
    igl_pace_boundary(c, NULL, "finish");
    igl_pace_poll(c);
}

void glcompat(long mode, long value)
{
    struct igl_context *c = igl_context();
    struct igl_window *w;
    if (mode == GLC_OLDPOLYGON) {
        w = igl_window_for(c, "glcompat");
        if (w)
            w->st.oldpolygon = value != 0;
    } else if (mode == GLC_ZRANGEMAP && value != 0) {
        igl_warn(c, "glcompat", "GLC_ZRANGEMAP is not supported; lsetdepth "
                 "takes GD_ZMIN..GD_ZMAX values (ignored)");
    }
}

/* Subpixel vertex positions are always used; concave polygons are always
 * filled correctly (even-odd). */
void subpixel(Boolean b) { (void)b; }

void concave(Boolean b) { (void)b; }

/* ---- framebuffer access ---------------------------------------------- */

int irisgl_get_framebuffer(irisgl_framebuffer *fb)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "irisgl_get_framebuffer");
    if (!w || !fb)
        return -1;
    igl_frame_settle(c);
    fb->width = w->fb.width;
    fb->height = w->fb.height;
    fb->front = igl_frame_visible(w);
    fb->back = w->fb.color[1] ? w->fb.color[1 - w->fb.front] : fb->front;
    fb->z = w->fb.z;
    fb->zmin = IGL_ZMIN;
    fb->zmax = IGL_ZMAX;
    return 0;
}
