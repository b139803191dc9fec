/* SPDX-License-Identifier: MIT */
/*
 * api_vertex.c - the hot entry points: begin and end of the primitives
 * (bgnpolygon ... endpoint, swaptmesh), the vertex calls (v2d ... v4s),
 * the normals (n3f, normal) and the colour calls (cpack, c3f ... c4s,
 * RGBcolor), which a program makes a million times a frame.
 *
 * With no object open their op would be executed at once, so they call
 * the handler directly with the arguments the op would carry: no
 * packing, no igl_submit, no dispatch table (docs/design.md, "Display
 * lists compiled, and the cost of a call").  With an object open they
 * record exactly the op they always recorded.  Every other recorded
 * call is api.c's.
 */
#include "color.h"
#include "ops.h"
#include "primitive.h"

/* With an object open the hot calls pack and submit their op as every
 * other call does, in these functions, which keep the op off the direct
 * path. */
static void submit_int(struct igl_context *c, enum igl_opcode code, long a)
{
    struct igl_op op = { .code = code, .nargs = 1 };
    op.a[0].i = a;
    igl_submit(c, &op);
}

static void submit_floats(struct igl_context *c, enum igl_opcode code,
                          float x, float y, float z, float w, int nargs)
{
    struct igl_op op = { .code = code, .nargs = nargs };
    op.a[0].f = x;
    op.a[1].f = y;
    op.a[2].f = z;
    if (nargs > 3)
        op.a[3].f = w;
    igl_submit(c, &op);
}

static void begin(enum igl_primitive p)
{
    struct igl_context *c = igl_context();
    if (igl_immediate(c))
        igl_prim_begin(c, p);
    else
        submit_int(c, IGL_OP_BEGIN, p);
}

static void end(enum igl_primitive p)
{
    struct igl_context *c = igl_context();
    if (igl_immediate(c))
        igl_prim_end(c, p);
    else
        submit_int(c, IGL_OP_END, p);
}

void bgnpolygon(void) { begin(IGL_PRIM_POLYGON); }
void endpolygon(void) { end(IGL_PRIM_POLYGON); }
void bgntmesh(void) { begin(IGL_PRIM_TMESH); }
void endtmesh(void) { end(IGL_PRIM_TMESH); }
void swaptmesh(void)
{
    struct igl_context *c = igl_context();
    struct igl_op op = { .code = IGL_OP_SWAPTMESH };
    if (igl_immediate(c))
        igl_prim_swaptmesh(c);
    else
        igl_submit(c, &op);
}
void bgnqstrip(void) { begin(IGL_PRIM_QSTRIP); }
void endqstrip(void) { end(IGL_PRIM_QSTRIP); }
void bgnline(void) { begin(IGL_PRIM_LINE); }
void endline(void) { end(IGL_PRIM_LINE); }
void bgnclosedline(void) { begin(IGL_PRIM_CLOSEDLINE); }
void endclosedline(void) { end(IGL_PRIM_CLOSEDLINE); }
void bgnpoint(void) { begin(IGL_PRIM_POINT); }
void endpoint(void) { end(IGL_PRIM_POINT); }

/* The float forms take the context before they read their array, so
 * only the array's address, not its floats, waits across igl_context. */
static void vertex_in(struct igl_context *c, float x, float y, float z,
                      float w)
{
    if (igl_immediate(c))
        igl_prim_vertex(c, x, y, z, w);
    else
        submit_floats(c, IGL_OP_VERTEX, x, y, z, w, 4);
}

/* The float forms inside a bgnpolygon polygon with no object open go
 * straight to the polygon: the handler's checks (a window, a primitive
 * open, which kind) are the ones igl_prim_open_polygon just passed, so
 * only their repetition is saved; everything else takes vertex_in. */
static inline void vertex_fast(struct igl_context *c, const float *v,
                               float z, float w)
{
    struct igl_state *st = igl_prim_open_polygon(c);
    if (st && igl_immediate(c)) {
        igl_prim_polygon_vertex(c, st, v[0], v[1], z, w);
    } else {
        vertex_in(c, v[0], v[1], z, w);
    }
}

/* The double, long and short forms go through double, as they always
 * have: a long beyond 2^24 rounds once, to the float nearest its double. */
static void vertex(double x, double y, double z, double w)
{
    vertex_in(igl_context(), (float)x, (float)y, (float)z, (float)w);
}

void v2d(const double v[2]) { vertex(v[0], v[1], 0, 1); }
void v2f(const float v[2])
{
    struct igl_context *c = igl_context();
    vertex_fast(c, v, 0, 1);
}
void v2i(const long v[2]) { vertex((double)v[0], (double)v[1], 0, 1); }
void v2s(const short v[2]) { vertex(v[0], v[1], 0, 1); }
void v3d(const double v[3]) { vertex(v[0], v[1], v[2], 1); }
void v3f(const float v[3])
{
    struct igl_context *c = igl_context();
    vertex_fast(c, v, v[2], 1);
}
void v3i(const long v[3])
{
    vertex((double)v[0], (double)v[1], (double)v[2], 1);
}
void v3s(const short v[3]) { vertex(v[0], v[1], v[2], 1); }
void v4d(const double v[4]) { vertex(v[0], v[1], v[2], v[3]); }
void v4f(const float v[4])
{
    struct igl_context *c = igl_context();
    vertex_fast(c, v, v[2], v[3]);
}
void v4i(const long v[4])
{
    vertex((double)v[0], (double)v[1], (double)v[2], (double)v[3]);
}
void v4s(const short v[4]) { vertex(v[0], v[1], v[2], v[3]); }

static void normal_in(struct igl_context *c, const float n[3])
{
    if (igl_immediate(c))
        igl_prim_normal(c, n[0], n[1], n[2]);
    else
        submit_floats(c, IGL_OP_NORMAL, n[0], n[1], n[2], 0, 3);
}

void n3f(const float n[3]) { normal_in(igl_context(), n); }
void normal(const Coord n[3]) { normal_in(igl_context(), n); }

/* ---- colour ------------------------------------------------------------ */

static void submit_rgba(struct igl_context *c, float r, float g, float b,
                        float a, enum igl_color_call call)
{
    struct igl_op op = { .code = IGL_OP_COLOR, .nargs = 5 };
    op.a[0].f = r;
    op.a[1].f = g;
    op.a[2].f = b;
    op.a[3].f = a;
    op.a[4].i = call;
    igl_submit(c, &op);
}

static void rgba_in(struct igl_context *c, float r, float g, float b,
                    float a, enum igl_color_call call)
{
    if (igl_immediate(c))
        igl_color_rgba(c, r, g, b, a, call);
    else
        submit_rgba(c, r, g, b, a, call);
}

static void rgba(float r, float g, float b, float a, enum igl_color_call call)
{
    rgba_in(igl_context(), r, g, b, a, call);
}

void cpack(unsigned long abgr)
{
    /* cpack(3G): red in the low byte, then green, blue and alpha. */
    rgba((float)(abgr & 0xff) / 255.0f, (float)((abgr >> 8) & 0xff) / 255.0f,
         (float)((abgr >> 16) & 0xff) / 255.0f,
         (float)((abgr >> 24) & 0xff) / 255.0f, IGL_CPACK);
}

void c3f(const float c[3])
{
    struct igl_context *ctx = igl_context();
    rgba_in(ctx, c[0], c[1], c[2], 1.0f, IGL_C3F);
}
void c4f(const float c[4])
{
    struct igl_context *ctx = igl_context();
    rgba_in(ctx, c[0], c[1], c[2], c[3], IGL_C4F);
}
/* The integer forms take 0..255 per component. */
void c3i(const long c[3])
{
    rgba((float)c[0] / 255.0f, (float)c[1] / 255.0f, (float)c[2] / 255.0f, 1,
         IGL_C3I);
}
void c4i(const long c[4])
{
    rgba((float)c[0] / 255.0f, (float)c[1] / 255.0f, (float)c[2] / 255.0f,
         (float)c[3] / 255.0f, IGL_C4I);
}
void c3s(const short c[3])
{
    rgba(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f, IGL_C3S);
}
void c4s(const short c[4])
{
    rgba(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, c[3] / 255.0f,
         IGL_C4S);
}
void RGBcolor(short r, short g, short b)
{
    rgba(r / 255.0f, g / 255.0f, b / 255.0f, 1.0f, IGL_RGBCOLOR);
}
