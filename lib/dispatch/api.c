/* SPDX-License-Identifier: MIT */
/*
 * api.c - the IRIS GL entry points that display lists record.
 *
 * Each entry point only converts its arguments to the op's canonical
 * form (floats for coordinates and colours 0..1, degrees or tenths as the
 * handler expects) and submits the op; igl_submit executes it now or
 * records it into the open object.  The many typed variants of one call
 * (pmv, pmvi, pmvs, pmv2, ...) are one op.  Queries read state directly.
 * The hot calls (vertices, normals, colours, begin and end) are in
 * api_vertex.c.
 */
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"
#include "color.h"
#include "fragment.h"
#include "frame.h"
#include "light.h"
#include "matrix.h"
#include "object.h"
#include "planes.h"
#include "primitive.h"

/* ---- packing (op0, opi, opf, opdata: api_int.h) ----------------------- */

static void opf3(enum igl_opcode code, float x, float y, float z)
{
    float v[3] = { x, y, z };
    opf(code, v, 3);
}

static void opf4(enum igl_opcode code, float x, float y, float z, float w)
{
    float v[4] = { x, y, z, w };
    opf(code, v, 4);
}

static struct igl_window *query_window(const char *call)
{
    return igl_window_for(igl_context(), call);
}

/* ---- matrices and viewing -------------------------------------------- */

void mmode(short mode) { opi(IGL_OP_MMODE, mode, 0, 0, 0, 1); }

long getmmode(void)
{
    struct igl_window *w = query_window("getmmode");
    return w ? w->st.m.mode : MSINGLE;
}

void loadmatrix(const Matrix m)
{
    opdata(IGL_OP_LOADMATRIX, 0, 0, 0, &m[0][0], 16);
}

void multmatrix(const Matrix m)
{
    opdata(IGL_OP_MULTMATRIX, 0, 0, 0, &m[0][0], 16);
}

void getmatrix(Matrix m)
{
    struct igl_window *w = query_window("getmatrix");
    if (w)
        igl_matrix_get(&w->st, m);
    else
        igl_mat4_identity(m);
}

void pushmatrix(void) { op0(IGL_OP_PUSHMATRIX); }
void popmatrix(void) { op0(IGL_OP_POPMATRIX); }
void translate(Coord x, Coord y, Coord z) { opf3(IGL_OP_TRANSLATE, x, y, z); }
void scale(float x, float y, float z) { opf3(IGL_OP_SCALE, x, y, z); }

static void rotation_op(float degrees, char axis)
{
    struct igl_op op = { .code = IGL_OP_ROTATE, .nargs = 2 };
    op.a[0].f = degrees;
    op.a[1].i = axis;
    submit(&op);
}

/* rotate takes tenths of degrees, rot takes degrees. */
void rotate(Angle a, char axis) { rotation_op((float)a / 10.0f, axis); }
void rot(float a, char axis) { rotation_op(a, axis); }

void perspective(Angle fovy, float aspect, Coord near, Coord far)
{
    opf4(IGL_OP_PERSPECTIVE, (float)fovy, aspect, near, far);
}

void ortho(Coord l, Coord r, Coord b, Coord t, Coord n, Coord f)
{
    float v[6] = { l, r, b, t, n, f };
    opf(IGL_OP_ORTHO, v, 6);
}

void ortho2(Coord l, Coord r, Coord b, Coord t)
{
    opf4(IGL_OP_ORTHO2, l, r, b, t);
}

void window(Coord l, Coord r, Coord b, Coord t, Coord n, Coord f)
{
    float v[6] = { l, r, b, t, n, f };
    opf(IGL_OP_WINDOW, v, 6);
}

void lookat(Coord vx, Coord vy, Coord vz, Coord px, Coord py, Coord pz,
            Angle twist)
{
    float v[7] = { vx, vy, vz, px, py, pz, (float)twist };
    opf(IGL_OP_LOOKAT, v, 7);
}

void polarview(Coord dist, Angle azim, Angle inc, Angle twist)
{
    opf4(IGL_OP_POLARVIEW, dist, (float)azim, (float)inc, (float)twist);
}

void viewport(Screencoord l, Screencoord r, Screencoord b, Screencoord t)
{
    opi(IGL_OP_VIEWPORT, l, r, b, t, 4);
}

/* Copies a rectangle out to the caller's (possibly NULL) pointers. */
static void put_rect(const struct igl_rect *v, Screencoord *l, Screencoord *r,
                     Screencoord *b, Screencoord *t)
{
    if (l) *l = (Screencoord)v->left;
    if (r) *r = (Screencoord)v->right;
    if (b) *b = (Screencoord)v->bottom;
    if (t) *t = (Screencoord)v->top;
}

static const struct igl_rect no_rect = { 0, 0, 0, 0 };

void getviewport(Screencoord *l, Screencoord *r, Screencoord *b,
                 Screencoord *t)
{
    struct igl_window *w = query_window("getviewport");
    put_rect(w ? &w->st.viewport : &no_rect, l, r, b, t);
}

void reshapeviewport(void) { op0(IGL_OP_RESHAPEVIEWPORT); }
void pushviewport(void) { op0(IGL_OP_PUSHVIEWPORT); }
void popviewport(void) { op0(IGL_OP_POPVIEWPORT); }

void scrmask(Screencoord l, Screencoord r, Screencoord b, Screencoord t)
{
    opi(IGL_OP_SCRMASK, l, r, b, t, 4);
}

void getscrmask(Screencoord *l, Screencoord *r, Screencoord *b,
                Screencoord *t)
{
    struct igl_window *w = query_window("getscrmask");
    put_rect(w ? &w->st.scrmask : &no_rect, l, r, b, t);
}

/* ---- primitives ------------------------------------------------------- */

/* The primitives' begin and end calls, vertices and normals are
 * api_vertex.c's (the hot calls). */
void nmode(long mode) { opi(IGL_OP_NMODE, mode, 0, 0, 0, 1); }

/* The six typed forms of a coordinate call (float, long, short; 3-D and
 * 2-D with z = 0) are one op. */
#define COORD_FORMS(name, code)                                             \
    void name(Coord x, Coord y, Coord z) { opf3(code, x, y, z); }           \
    void name##i(Icoord x, Icoord y, Icoord z)                              \
    {                                                                       \
        opf3(code, (float)x, (float)y, (float)z);                           \
    }                                                                       \
    void name##s(Scoord x, Scoord y, Scoord z) { opf3(code, x, y, z); }     \
    void name##2(Coord x, Coord y) { opf3(code, x, y, 0); }                 \
    void name##2i(Icoord x, Icoord y) { opf3(code, (float)x, (float)y, 0); }\
    void name##2s(Scoord x, Scoord y) { opf3(code, x, y, 0); }

/* old-style polygons */
COORD_FORMS(pmv, IGL_OP_PMV)
COORD_FORMS(pdr, IGL_OP_PDR)
COORD_FORMS(rpmv, IGL_OP_RPMV)
COORD_FORMS(rpdr, IGL_OP_RPDR)
void pclos(void) { op0(IGL_OP_PCLOS); }
void spclos(void) { op0(IGL_OP_PCLOS); }

/* The vertex arrays of polf and poly become one float payload (x, y, z
 * per vertex, z = 0 for the 2-D forms). */
static float *point_array(const char *call, long n)
{
    float *v;
    if (n <= 0)
        return NULL;
    if ((unsigned long)n > SIZE_MAX / (3 * sizeof(float)) ||
        !(v = malloc((size_t)n * 3 * sizeof(float)))) {
        igl_warn(igl_context(), call, "cannot hold %ld vertices (ignored)", n);
        return NULL;
    }
    return v;
}

static void array_op(enum igl_opcode code, float *v, long n)
{
    if (!v)
        return;
    opdata(code, 0, 0, 0, v, n * 3);
    free(v);
}

#define POINT_ARRAY_OP(name, call, code, type, dim)                        \
    void name(long n, const type p[][dim])                                  \
    {                                                                       \
        float *v = point_array(call, n);                                    \
        for (long i = 0; v && i < n; i++) {                                 \
            v[3 * i] = (float)p[i][0];                                      \
            v[3 * i + 1] = (float)p[i][1];                                  \
            v[3 * i + 2] = dim == 3 ? (float)p[i][dim - 1] : 0.0f;          \
        }                                                                   \
        array_op(code, v, n);                                               \
    }

POINT_ARRAY_OP(polf, "polf", IGL_OP_POLF, Coord, 3)
POINT_ARRAY_OP(polfi, "polfi", IGL_OP_POLF, Icoord, 3)
POINT_ARRAY_OP(polfs, "polfs", IGL_OP_POLF, Scoord, 3)
POINT_ARRAY_OP(polf2, "polf2", IGL_OP_POLF, Coord, 2)
POINT_ARRAY_OP(polf2i, "polf2i", IGL_OP_POLF, Icoord, 2)
POINT_ARRAY_OP(polf2s, "polf2s", IGL_OP_POLF, Scoord, 2)
POINT_ARRAY_OP(poly, "poly", IGL_OP_POLY, Coord, 3)
POINT_ARRAY_OP(polyi, "polyi", IGL_OP_POLY, Icoord, 3)
POINT_ARRAY_OP(polys, "polys", IGL_OP_POLY, Scoord, 3)
POINT_ARRAY_OP(poly2, "poly2", IGL_OP_POLY, Coord, 2)
POINT_ARRAY_OP(poly2i, "poly2i", IGL_OP_POLY, Icoord, 2)
POINT_ARRAY_OP(poly2s, "poly2s", IGL_OP_POLY, Scoord, 2)

/* polygonlist and polylinelist (SGI's libgl): npolys shapes whose
 * vertex counts are nverts[0 .. npolys-1], their vertices one after the
 * other in p.  polygonlist fills each as polf does; polylinelist draws
 * each as an open line through its vertices (bgnline ... endline). */
static int list_ok(const char *call, long n, const long nverts[],
                   const void *p)
{
    if (n < 0 || (n > 0 && (!nverts || !p))) {
        igl_warn(igl_context(), call, "negative count or NULL array "
                 "(ignored)");
        return 0;
    }
    for (long k = 0; k < n; k++)
        if (nverts[k] < 0) {
            igl_warn(igl_context(), call, "shape %ld has %ld vertices "
                     "(ignored)", k, nverts[k]);
            return 0;
        }
    return 1;
}

void polygonlist(long npolys, const long nverts[], const Coord p[][3])
{
    if (!list_ok("polygonlist", npolys, nverts, p))
        return;
    for (long k = 0; k < npolys; p += nverts[k], k++)
        if (nverts[k] > 0)
            polf(nverts[k], p);
}

void polylinelist(long nlines, const long nverts[], const Coord p[][3])
{
    if (!list_ok("polylinelist", nlines, nverts, p))
        return;
    for (long k = 0; k < nlines; k++) {
        if (nverts[k] <= 0)
            continue;
        bgnline();
        for (long i = 0; i < nverts[k]; i++, p++)
            v3f(*p);
        endline();
    }
}

/* The float, long and short forms of a rectangle or circle call. */
#define RECT_FORMS(name, code)                                              \
    void name(Coord x1, Coord y1, Coord x2, Coord y2)                       \
    {                                                                       \
        opf4(code, x1, y1, x2, y2);                                         \
    }                                                                       \
    void name##i(Icoord x1, Icoord y1, Icoord x2, Icoord y2)                \
    {                                                                       \
        opf4(code, (float)x1, (float)y1, (float)x2, (float)y2);             \
    }                                                                       \
    void name##s(Scoord x1, Scoord y1, Scoord x2, Scoord y2)                \
    {                                                                       \
        opf4(code, x1, y1, x2, y2);                                         \
    }
#define CIRCLE_FORMS(name, code)                                            \
    void name(Coord x, Coord y, Coord r) { opf3(code, x, y, r); }           \
    void name##i(Icoord x, Icoord y, Icoord r)                              \
    {                                                                       \
        opf3(code, (float)x, (float)y, (float)r);                           \
    }                                                                       \
    void name##s(Scoord x, Scoord y, Scoord r) { opf3(code, x, y, r); }

RECT_FORMS(rect, IGL_OP_RECT)
RECT_FORMS(rectf, IGL_OP_RECTF)
CIRCLE_FORMS(circ, IGL_OP_CIRC)
CIRCLE_FORMS(circf, IGL_OP_CIRCF)

/* move, draw, pnt, the relative rmv and rdr, and the character position
 * cmov (text.c draws from it) have all six forms. */
COORD_FORMS(move, IGL_OP_MOVE)
COORD_FORMS(draw, IGL_OP_DRAW)
COORD_FORMS(pnt, IGL_OP_PNT)
COORD_FORMS(rmv, IGL_OP_RMV)
COORD_FORMS(rdr, IGL_OP_RDR)
COORD_FORMS(cmov, IGL_OP_CMOV)

void linewidth(short w) { opi(IGL_OP_LINEWIDTH, w, 0, 0, 0, 1); }

long getlwidth(void)
{
    struct igl_window *w = query_window("getlwidth");
    return w ? w->st.linewidth : 1;
}

/* ---- colour ------------------------------------------------------------ */

/* cpack, c3f, c4f, c3i, c4i, c3s, c4s and RGBcolor are api_vertex.c's
 * (the hot calls). */

/* Clamped before the conversion, so NaN, inf or 1e30 never reach it. */
static short to255(float v)
{
    if (!(v > 0.0f))
        return 0;
    if (v >= 1.0f)
        return 255;
    return (short)(v * 255.0f + 0.5f);
}

void gRGBcolor(short *r, short *g, short *b)
{
    struct igl_window *w = query_window("gRGBcolor");
    if (r) *r = w ? to255(w->st.color[0]) : 0;
    if (g) *g = w ? to255(w->st.color[1]) : 0;
    if (b) *b = w ? to255(w->st.color[2]) : 0;
}

void color(Colorindex i) { opi(IGL_OP_COLORINDEX, i, 0, 0, 0, 1); }
/* The index is range-checked as a float: converting one outside long's
 * range (inf, 1e30) is undefined behaviour.  Negative values are 0 as
 * before; NaN and values past 2^31 cannot name an index and are ignored. */
void colorf(float i)
{
    if (!(i < 2147483648.0f)) {
        igl_warn(igl_context(), "colorf", "index %g is not a colour index "
                 "(ignored)", (double)i);
        return;
    }
    opi(IGL_OP_COLORINDEX, i > 0 ? (long)(i + 0.5f) : 0, 0, 0, 0, 1);
}

long getcolor(void)
{
    struct igl_window *w = query_window("getcolor");
    return w ? w->st.color_index : 0;
}

void mapcolor(Colorindex i, short r, short g, short b)
{
    opi(IGL_OP_MAPCOLOR, i, r, g, b, 4);
}

/* mapcolors (SGI's libgl): mapcolor for each index from first to last,
 * entry k taking r[k], g[k], b[k]; recorded as that many mapcolors. */
void mapcolors(Colorindex first, Colorindex last, const short r[],
               const short g[], const short b[])
{
    if (last < first || !r || !g || !b) {
        igl_warn(igl_context(), "mapcolors", "empty range or NULL array "
                 "(ignored)");
        return;
    }
    for (long i = first; i <= last; i++)
        opi(IGL_OP_MAPCOLOR, i, r[i - first], g[i - first], b[i - first], 4);
}

void getmcolor(Colorindex i, short *r, short *g, short *b)
{
    struct igl_context *c = igl_context();
    /* The map of the current drawing mode's planes (drawmode(3G)). */
    const short *e = igl_planes_map_entry(c, c->cur, i);
    if (r) *r = e[0];
    if (g) *g = e[1];
    if (b) *b = e[2];
}

/* ---- write masks, logic ops, line styles, patterns, depth cueing,
 * drawing modes ---------------------------------------------------------- */

void writemask(Colorindex wtm)
{
    opi(IGL_OP_WRITEMASK, wtm, IGL_WRITEMASK, 0, 0, 2);
}

void wmpack(unsigned long mask)
{
    opi(IGL_OP_WRITEMASK, (long)(mask & 0xffffffffUL), IGL_WMPACK, 0, 0, 2);
}

void RGBwritemask(short red, short green, short blue)
{
    opi(IGL_OP_RGBWRITEMASK, red, green, blue, 0, 3);
}

void logicop(long opcode) { opi(IGL_OP_LOGICOP, opcode, 0, 0, 0, 1); }
void setlinestyle(short n) { opi(IGL_OP_SETLINESTYLE, n, 0, 0, 0, 1); }
void lsrepeat(long factor) { opi(IGL_OP_LSREPEAT, factor, 0, 0, 0, 1); }
void setpattern(short n) { opi(IGL_OP_SETPATTERN, n, 0, 0, 0, 1); }
void resetls(Boolean b) { opi(IGL_OP_RESETLS, b != 0, 0, 0, 0, 1); }
void lsbackup(Boolean b) { opi(IGL_OP_LSBACKUP, b != 0, 0, 0, 0, 1); }
void pntsize(short n) { opi(IGL_OP_PNTSIZE, n, 0, 0, 0, 1); }
void polymode(long mode) { opi(IGL_OP_POLYMODE, mode, 0, 0, 0, 1); }
void afunction(long ref, long func)
{
    opi(IGL_OP_AFUNCTION, ref, func, 0, 0, 2);
}

void pntsizef(float n)
{
    /* whole pixels on the 70G, as linewidthf */
    if (!(n >= 0.5f && n < 256.5f)) {
        igl_warn(igl_context(), "pntsizef", "size must be 1..256 (ignored)");
        return;
    }
    opi(IGL_OP_PNTSIZE, (long)(n + 0.5f), 0, 0, 0, 1);
}

void linewidthf(float width)
{
    /* The 70G draws whole-pixel widths: linewidthf rounds (design notes). */
    if (!(width >= 0.5f)) {
        igl_warn(igl_context(), "linewidthf", "width must be at least 1 "
                 "(ignored)");
        return;
    }
    opi(IGL_OP_LINEWIDTH, width < 255.0f ? (long)(width + 0.5f) : 255, 0, 0,
        0, 1);
}

/* setshade(3G): the 4D's setshade is color. */
void setshade(Colorindex shade) { color(shade); }
long getshade(void) { return getcolor(); }

void lshaderange(Colorindex lowindex, Colorindex highindex, long znear,
                 long zfar)
{
    opi(IGL_OP_SHADERANGE, lowindex, highindex, znear, zfar, 4);
}

/* The Screencoord depth forms (setdepth, shaderange, RGBrange) are GL2's
 * 16-bit depths; the 24-bit z-buffer (GD_ZMIN..GD_ZMAX) holds them times
 * 256, so one program's setdepth and shaderange ranges stay the same
 * range of stored z, as they were on the GL2 (shaderange(3G) maps
 * "the range [z1, z2]" of the depths setdepth gave). */
static long gl2_depth(Screencoord z)
{
    return (long)z * 256;
}

void shaderange(Colorindex lowindex, Colorindex highindex, Screencoord z1,
                Screencoord z2)
{
    lshaderange(lowindex, highindex, gl2_depth(z1), gl2_depth(z2));
}

static long pack_rgb(short r, short g, short b)
{
    short v[3] = { r, g, b };
    long p = 0;
    for (int k = 0; k < 3; k++)
        p |= (long)(v[k] < 0 ? 0 : v[k] > 255 ? 255 : v[k]) << (8 * k);
    return p;
}

void lRGBrange(short rmin, short gmin, short bmin, short rmax, short gmax,
               short bmax, long znear, long zfar)
{
    opi(IGL_OP_RGBRANGE, pack_rgb(rmin, gmin, bmin), pack_rgb(rmax, gmax, bmax),
        znear, zfar, 4);
}

void RGBrange(short rmin, short gmin, short bmin, short rmax, short gmax,
              short bmax, Screencoord znear, Screencoord zfar)
{
    lRGBrange(rmin, gmin, bmin, rmax, gmax, bmax, gl2_depth(znear),
              gl2_depth(zfar));
}

void depthcue(Boolean mode) { opi(IGL_OP_DEPTHCUE, mode != 0, 0, 0, 0, 1); }

/* ---- hidden surfaces, buffers and pixels ------------------------------ */

void zbuffer(Boolean b) { opi(IGL_OP_ZBUFFER, b != 0, 0, 0, 0, 1); }

Boolean getzbuffer(void)
{
    struct igl_window *w = query_window("getzbuffer");
    return w ? w->st.zbuffer : 0;
}

void lsetdepth(long near, long far)
{
    opi(IGL_OP_LSETDEPTH, near, far, 0, 0, 2);
}

/* setdepth is the 16-bit GL2 form: scaled to the 24-bit range. */
void setdepth(Screencoord near, Screencoord far)
{
    opi(IGL_OP_LSETDEPTH, gl2_depth(near), gl2_depth(far), 0, 0, 2);
}

void zfunction(long func) { opi(IGL_OP_ZFUNCTION, func, 0, 0, 0, 1); }

void zwritemask(unsigned long mask)
{
    opi(IGL_OP_ZWRITEMASK, (long)(mask & 0xffffffffUL), 0, 0, 0, 1);
}

void czclear(unsigned long cval, long zval)
{
    opi(IGL_OP_CZCLEAR, (long)(cval & 0xffffffffUL), zval, 0, 0, 2);
}

void zclear(void) { op0(IGL_OP_ZCLEAR); }
void clear(void) { op0(IGL_OP_CLEAR); }
void backface(Boolean b) { opi(IGL_OP_BACKFACE, b != 0, 0, 0, 0, 1); }

long getbackface(void)
{
    struct igl_window *w = query_window("getbackface");
    return w ? w->st.backface : 0;
}

void frontface(Boolean b) { opi(IGL_OP_FRONTFACE, b != 0, 0, 0, 0, 1); }
void shademodel(long model) { opi(IGL_OP_SHADEMODEL, model, 0, 0, 0, 1); }

long getsm(void)
{
    struct igl_window *w = query_window("getsm");
    return w ? w->st.shademodel : GOURAUD;
}

void blendfunction(long sfactor, long dfactor)
{
    opi(IGL_OP_BLENDFUNCTION, sfactor, dfactor, 0, 0, 2);
}

void frontbuffer(Boolean b) { opi(IGL_OP_FRONTBUFFER, b != 0, 0, 0, 0, 1); }
void backbuffer(Boolean b) { opi(IGL_OP_BACKBUFFER, b != 0, 0, 0, 0, 1); }

void readsource(long src)
{
    struct igl_window *w = query_window("readsource");
    if (!w)
        return;
    if (src != SRC_AUTO && src != SRC_FRONT && src != SRC_BACK &&
        src != SRC_ZBUFFER && src != SRC_PUP && src != SRC_OVER &&
        src != SRC_UNDER) {
        igl_warn(igl_context(), "readsource", "source %ld is not available "
                 "(ignored)", src);
        return;
    }
    w->st.readsource = (int)src;
}

/* ---- lighting ---------------------------------------------------------- */

void lmdef(short deftype, short index, short np, const float props[])
{
    long n = igl_light_props_length(deftype, props, np);
    opdata(IGL_OP_LMDEF, deftype, index, 2, props, n);
}

void lmbind(short target, short index)
{
    opi(IGL_OP_LMBIND, target, index, 0, 0, 2);
}

void lmcolor(long mode) { opi(IGL_OP_LMCOLOR, mode, 0, 0, 0, 1); }

/* ---- attributes (attrib.c) -------------------------------------------- */

void pushattributes(void) { op0(IGL_OP_PUSHATTRIBUTES); }
void popattributes(void) { op0(IGL_OP_POPATTRIBUTES); }

/* ---- the name stack (handlers: route/select.c) ------------------------ */

void initnames(void) { op0(IGL_OP_INITNAMES); }
void loadname(short name) { opi(IGL_OP_LOADNAME, name, 0, 0, 0, 1); }
void pushname(short name) { opi(IGL_OP_PUSHNAME, name, 0, 0, 0, 1); }
void popname(void) { op0(IGL_OP_POPNAME); }
void passthrough(short token) { opi(IGL_OP_PASSTHROUGH, token, 0, 0, 0, 1); }
/* ---- display lists: callobj (replayed in ops.c) ------------------------ */

void callobj(Object id) { opi(IGL_OP_CALLOBJ, id, 0, 0, 0, 1); }

/* ---- callfunc ---------------------------------------------------------- */

/* callfunc(3G): the function and its arguments are packed into the op's
 * payload (the function pointer, then the longs), so an object keeps
 * them and calls the function each time it runs. */
void callfunc(int (*fctn)(), long nargs, ...)
{
    struct igl_context *c = igl_context();
    float data[(sizeof fctn + sizeof(long) * CALLFUNC_MAX_ARGS) /
               sizeof(float) + 1];
    long args[CALLFUNC_MAX_ARGS];
    va_list ap;
    if (!fctn) {
        igl_warn(c, "callfunc", "no function (ignored)");
        return;
    }
    if (nargs < 0 || nargs > CALLFUNC_MAX_ARGS) {
        igl_warn(c, "callfunc", "%ld arguments; from 0 to %d are passed on "
                 "(ignored)", nargs, CALLFUNC_MAX_ARGS);
        return;
    }
    va_start(ap, nargs);
    for (long i = 0; i < nargs; i++)
        args[i] = va_arg(ap, long);
    va_end(ap);
    memcpy(data, &fctn, sizeof fctn);
    memcpy((char *)data + sizeof fctn, args, sizeof *args * (size_t)nargs);
    opdata(IGL_OP_CALLFUNC, nargs, 0, 1, data,
           (long)((sizeof fctn + sizeof *args * (size_t)nargs +
                   sizeof *data - 1) / sizeof *data));
}
