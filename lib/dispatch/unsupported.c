/* SPDX-License-Identifier: MIT */
/*
 * unsupported.c - entry points for hardware the IRIS-4D/70G did not
 * have: stencil planes, the accumulation buffer and texture mapping came
 * with later IRIS-4D models.  Programs that use them link; each call
 * warns once and does nothing, and getgdesc answers 0 for
 * GD_BITS_STENCIL, GD_BITS_ACBUF and GD_TEXTURE, as a 70G would.
 * Multisample, stereo, video, GLX mixed mode, DGL and texture
 * sub-loads (later models again) warn the same way; their queries answer
 * "none".
 */
#include "context.h"

static void not_on_70g(const char *call)
{
    igl_warn(igl_context(), call, "not available on the IRIS-4D/70G "
             "(ignored)");
}

void stensize(long planes) { (void)planes; not_on_70g("stensize"); }

void stencil(long enable, unsigned long ref, long func, unsigned long mask,
             long fail, long pass, long zpass)
{
    (void)enable; (void)ref; (void)func; (void)mask; (void)fail;
    (void)pass; (void)zpass;
    not_on_70g("stencil");
}

void sclear(unsigned long sval) { (void)sval; not_on_70g("sclear"); }
void swritemask(unsigned long m) { (void)m; not_on_70g("swritemask"); }
void acsize(long planes) { (void)planes; not_on_70g("acsize"); }

void acbuf(long op, float value)
{
    (void)op;
    (void)value;
    not_on_70g("acbuf");
}

void texdef2d(long index, long nc, long width, long height,
              const unsigned long image[], long np, const float props[])
{
    (void)index; (void)nc; (void)width; (void)height; (void)image;
    (void)np; (void)props;
    not_on_70g("texdef2d");
}

void tevdef(long index, long np, const float props[])
{
    (void)index; (void)np; (void)props;
    not_on_70g("tevdef");
}

void texbind(long target, long index)
{
    (void)target; (void)index;
    not_on_70g("texbind");
}

void tevbind(long target, long index)
{
    (void)target; (void)index;
    not_on_70g("tevbind");
}

void texgen(long coord, long mode, const float params[])
{
    (void)coord; (void)mode; (void)params;
    not_on_70g("texgen");
}

#define TEXCOORD_FORM(name, T, n)                                           \
    void name(const T v[n])                                                 \
    {                                                                       \
        (void)v;                                                            \
        not_on_70g(#name);                                                  \
    }
TEXCOORD_FORM(t2d, double, 2)
TEXCOORD_FORM(t2f, float, 2)
TEXCOORD_FORM(t2i, long, 2)
TEXCOORD_FORM(t2s, short, 2)
TEXCOORD_FORM(t3d, double, 3)
TEXCOORD_FORM(t3f, float, 3)
TEXCOORD_FORM(t3i, long, 3)
TEXCOORD_FORM(t3s, short, 3)
TEXCOORD_FORM(t4d, double, 4)
TEXCOORD_FORM(t4f, float, 4)
TEXCOORD_FORM(t4i, long, 4)
TEXCOORD_FORM(t4s, short, 4)

/* ---- later IRIS-4D drawing features ----------------------------------
 * smoothline (anti-aliased lines in the VGX manner), displacepolygon
 * (polygon offset), blendcolor (the constant colour of BF_CA and kin)
 * came with the VGX and later graphics; dither with the 8-bit
 * machines.  The 70G's 24-bit RGB planes neither needed nor had them. */

void smoothline(long mode) { (void)mode; not_on_70g("smoothline"); }

void displacepolygon(float scalefactor)
{
    (void)scalefactor;
    not_on_70g("displacepolygon");
}

void blendcolor(float red, float green, float blue, float alpha)
{
    (void)red; (void)green; (void)blue; (void)alpha;
    not_on_70g("blendcolor");
}

void dither(long mode) { (void)mode; not_on_70g("dither"); }
/* ---- multisample, stereo, video, GLX mixed mode, DGL, sub-loads ------ */
/* Later IRIS-4D models (VGX, RealityEngine, VideoFramer) added these; the
 * 70G had one monoscopic colour buffer pair, no multisample memory, no
 * video board and no distributed GL.  Queries answer what a 70G would:
 * nothing loaded, no multisample, no connection. */

long dglopen(String svname, long type)
{
    (void)svname; (void)type;
    not_on_70g("dglopen");
    /* dglopen(3G): a negative value is the error; no DGL server exists */
    return -1;
}

void dglclose(long serverid) { (void)serverid; not_on_70g("dglclose"); }

long getvideo(long reg)
{
    (void)reg;
    not_on_70g("getvideo");
    /* getvideo(3G) answers -1 for a register that is not there */
    return -1;
}

void setvideo(long reg, long value)
{
    (void)reg; (void)value;
    not_on_70g("setvideo");
}

void videocmd(long cmd) { (void)cmd; not_on_70g("videocmd"); }

GLXconfig *GLXgetconfig(struct _XDisplay *dpy, int screen, GLXconfig *desc)
{
    (void)dpy; (void)screen; (void)desc;
    not_on_70g("GLXgetconfig");
    return NULL;        /* no mixed-mode configuration exists */
}

int GLXlink(struct _XDisplay *dpy, GLXconfig *conf)
{
    (void)dpy; (void)conf;
    not_on_70g("GLXlink");
    return -1;
}

int GLXunlink(struct _XDisplay *dpy, unsigned long window)
{
    (void)dpy; (void)window;
    not_on_70g("GLXunlink");
    return -1;
}

int GLXwinset(struct _XDisplay *dpy, unsigned long window)
{
    (void)dpy; (void)window;
    not_on_70g("GLXwinset");
    return -1;
}

void subtexload(long target, long id, float s0, float s1, float t0, float t1,
                long numwords, const unsigned long texture[],
                unsigned long flags)
{
    (void)target; (void)id; (void)s0; (void)s1; (void)t0; (void)t1;
    (void)numwords; (void)texture; (void)flags;
    not_on_70g("subtexload");
}

void fbsubtexload(long x, long y, long target, long id, float s0, float s1,
                  float t0, float t1, unsigned long flags)
{
    (void)x; (void)y; (void)target; (void)id; (void)s0; (void)s1;
    (void)t0; (void)t1; (void)flags;
    not_on_70g("fbsubtexload");
}

long istexloaded(long target, long id)
{
    (void)target; (void)id;
    not_on_70g("istexloaded");
    return 0;           /* no texture can be resident */
}

void texdef3d(long index, long nc, long width, long height, long depth,
              const unsigned long image[], long np, const float props[])
{
    (void)index; (void)nc; (void)width; (void)height; (void)depth;
    (void)image; (void)np; (void)props;
    not_on_70g("texdef3d");
}

void tlutdef(long index, long nc, long len, const unsigned long table[],
             long np, const float props[])
{
    (void)index; (void)nc; (void)len; (void)table; (void)np; (void)props;
    not_on_70g("tlutdef");
}

void tlutbind(long target, long index)
{
    (void)target; (void)index;
    not_on_70g("tlutbind");
}

/* The 70G had no fog unit: its way to fade with distance is depthcue,
 * which is implemented.  fogvertex came with the VGX. */
void fogvertex(long mode, const float params[])
{
    (void)mode; (void)params;
    not_on_70g("fogvertex");
}

/* scrsubdivide steers the subdivision texture mapping needs. */
void scrsubdivide(long mode, const float params[])
{
    (void)mode; (void)params;
    not_on_70g("scrsubdivide");
}

long getmultisample(void)
{
    not_on_70g("getmultisample");
    return 0;           /* multisampling is never on */
}

void multisample(Boolean enable) { (void)enable; not_on_70g("multisample"); }
void msalpha(long mode) { (void)mode; not_on_70g("msalpha"); }

void msmask(float mask, Boolean inverse)
{
    (void)mask; (void)inverse;
    not_on_70g("msmask");
}

void mspattern(long pattern) { (void)pattern; not_on_70g("mspattern"); }

void mssize(long samples, long zsize, long ssize)
{
    (void)samples; (void)zsize; (void)ssize;
    not_on_70g("mssize");
}

void mssample(long sample) { (void)sample; not_on_70g("mssample"); }

void leftbuffer(Boolean b) { (void)b; not_on_70g("leftbuffer"); }
void rightbuffer(Boolean b) { (void)b; not_on_70g("rightbuffer"); }
void monobuffer(void) { not_on_70g("monobuffer"); }
void stereobuffer(void) { not_on_70g("stereobuffer"); }

/* RealityEngine image buffers (ilbuffer/ildraw) held intermediate pixel
 * results for the imaging pipeline; the 70G draws only into its frame. */
void ilbuffer(unsigned long count) { (void)count; not_on_70g("ilbuffer"); }
void ildraw(unsigned long buffer) { (void)buffer; not_on_70g("ildraw"); }
