/* SPDX-License-Identifier: MIT */
/*
 * api_shapes.c - the entry points of the drawing stages beside the
 * primitive stage: arcs, screen boxes, splf and bbox2 (arc.c), cubic
 * curves and patches (curve.c), NURBS (nurbs.c), raster text (text.c)
 * and the font definers (font.c).  The recorded ones only check and
 * convert their arguments and pack the op (api_int.h), as api.c's do;
 * the queries read the stage's state through its header.  The stage
 * files keep the handlers ops.def names.
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"
#include "font.h"
#include "nurbs.h"
#include "nurbs_eval.h"
#include "text.h"

/* ==== arcs, screen boxes, splf, bbox2 (arc.c) ============================ */

#define ARC_FORM(name, code, T)                                             \
    void name(T x, T y, T r, Angle s, Angle e)                              \
    {                                                                       \
        const float v[5] = { (float)x, (float)y, (float)r, s, e };          \
        opf(code, v, 5);                                                    \
    }
ARC_FORM(arc, IGL_OP_ARC, Coord)
ARC_FORM(arci, IGL_OP_ARC, Icoord)
ARC_FORM(arcs, IGL_OP_ARC, Scoord)
ARC_FORM(arcf, IGL_OP_ARCF, Coord)
ARC_FORM(arcfi, IGL_OP_ARCF, Icoord)
ARC_FORM(arcfs, IGL_OP_ARCF, Scoord)

#define ARCX_FORM(name, code, T)                                            \
    void name(T x, T y, T rx, T ry, Angle s, Angle e)                       \
    {                                                                       \
        const float v[6] = { (float)x, (float)y, (float)rx, (float)ry,      \
                             s, e };                                        \
        opf(code, v, 6);                                                    \
    }
ARCX_FORM(arcx, IGL_OP_ARCX, Coord)
ARCX_FORM(arcxi, IGL_OP_ARCX, Icoord)
ARCX_FORM(arcxs, IGL_OP_ARCX, Scoord)
ARCX_FORM(arcxf, IGL_OP_ARCXF, Coord)
ARCX_FORM(arcxfi, IGL_OP_ARCXF, Icoord)
ARCX_FORM(arcxfs, IGL_OP_ARCXF, Scoord)

#define BOX_FORM(name, code, T)                                             \
    void name(T x1, T y1, T x2, T y2)                                       \
    {                                                                       \
        const float v[4] = { (float)x1, (float)y1, (float)x2, (float)y2 };  \
        opf(code, v, 4);                                                    \
    }
BOX_FORM(sbox, IGL_OP_SBOX, Coord)
BOX_FORM(sboxi, IGL_OP_SBOX, Icoord)
BOX_FORM(sboxs, IGL_OP_SBOX, Scoord)
BOX_FORM(sboxf, IGL_OP_SBOXF, Coord)
BOX_FORM(sboxfi, IGL_OP_SBOXF, Icoord)
BOX_FORM(sboxfs, IGL_OP_SBOXF, Scoord)

#define BBOX_FORM(name, T)                                                  \
    void name(Screencoord xmin, Screencoord ymin, T x1, T y1, T x2, T y2)   \
    {                                                                       \
        const float v[6] = { xmin, ymin, (float)x1, (float)y1, (float)x2,   \
                             (float)y2 };                                   \
        opf(IGL_OP_BBOX2, v, 6);                                            \
    }
BBOX_FORM(bbox2, Coord)
BBOX_FORM(bbox2i, Icoord)
BBOX_FORM(bbox2s, Scoord)

/* splf's points and indices packed as x, y, z, index per vertex. */
#define SPLF_FORM(name, T, dim)                                             \
    void name(long n, const T p[][dim], const Colorindex ind[])             \
    {                                                                       \
        struct igl_context *c = igl_context();                              \
        float *v;                                                           \
        if (n <= 0 || !p || !ind) {                                         \
            igl_warn(c, #name, "no points (ignored)");                      \
            return;                                                         \
        }                                                                   \
        if ((size_t)n > (size_t)-1 / (4 * sizeof *v) ||                     \
            !(v = malloc(sizeof *v * 4 * (size_t)n))) {                     \
            igl_warn(c, #name, "out of memory (ignored)");                  \
            return;                                                         \
        }                                                                   \
        for (long i = 0; i < n; i++) {                                      \
            v[4 * i] = (float)p[i][0];                                      \
            v[4 * i + 1] = (float)p[i][1];                                  \
            v[4 * i + 2] = dim == 3 ? (float)p[i][dim - 1] : 0.0f;          \
            v[4 * i + 3] = ind[i];                                          \
        }                                                                   \
        opdata(IGL_OP_SPLF, 0, 0, 0, v, 4 * n);                             \
        free(v);                                                            \
    }
SPLF_FORM(splf, Coord, 3)
SPLF_FORM(splfi, Icoord, 3)
SPLF_FORM(splfs, Scoord, 3)
SPLF_FORM(splf2, Coord, 2)
SPLF_FORM(splf2i, Icoord, 2)
SPLF_FORM(splf2s, Scoord, 2)

/* ==== curves and patches (curve.c) ======================================= */

void defbasis(long id, const Matrix mat)
{
    if (mat)
        opdata(IGL_OP_DEFBASIS, id, 0, 1, &mat[0][0], 16);
}

void curvebasis(short id) { opi(IGL_OP_CURVEBASIS, id, 0, 0, 0, 1); }
void curveprecision(short n)
{
    opi(IGL_OP_CURVEPRECISION, n, 0, 0, 0, 1);
}
void curveit(short n) { opi(IGL_OP_CURVEIT, n, 0, 0, 0, 1); }
void patchbasis(long u, long v) { opi(IGL_OP_PATCHBASIS, u, v, 0, 0, 2); }
void patchprecision(long u, long v)
{
    opi(IGL_OP_PATCHPRECISION, u, v, 0, 0, 2);
}
void patchcurves(long u, long v) { opi(IGL_OP_PATCHCURVES, u, v, 0, 0, 2); }

void crv(const Coord geom[4][3])
{
    if (geom)
        opdata(IGL_OP_CRVN, 0, 0, 0, &geom[0][0], 12);
}

void rcrv(const Coord geom[4][4])
{
    if (geom)
        opdata(IGL_OP_RCRVN, 0, 0, 0, &geom[0][0], 16);
}

static int point_count_ok(const char *call, long n, const void *geom)
{
    if (n < 4 || !geom || n > 0x7fffffffL / 4) {
        igl_warn(igl_context(), call, "needs at least 4 control points "
                 "(ignored)");
        return 0;
    }
    return 1;
}

void crvn(long n, const Coord geom[][3])
{
    if (point_count_ok("crvn", n, geom))
        opdata(IGL_OP_CRVN, 0, 0, 0, &geom[0][0], 3 * n);
}

void rcrvn(long n, const Coord geom[][4])
{
    if (point_count_ok("rcrvn", n, geom))
        opdata(IGL_OP_RCRVN, 0, 0, 0, &geom[0][0], 4 * n);
}

static void submit_patch(enum igl_opcode code, const float *const *g, int n)
{
    float data[64];
    for (int k = 0; k < n; k++) {
        if (!g[k])
            return;
        memcpy(data + 16 * k, g[k], 16 * sizeof(float));
    }
    opdata(code, 0, 0, 0, data, 16 * n);
}

void patch(const Matrix gx, const Matrix gy, const Matrix gz)
{
    const float *g[3] = { gx ? &gx[0][0] : NULL, gy ? &gy[0][0] : NULL,
                          gz ? &gz[0][0] : NULL };
    submit_patch(IGL_OP_PATCH, g, 3);
}

void rpatch(const Matrix gx, const Matrix gy, const Matrix gz,
            const Matrix gw)
{
    const float *g[4] = { gx ? &gx[0][0] : NULL, gy ? &gy[0][0] : NULL,
                          gz ? &gz[0][0] : NULL, gw ? &gw[0][0] : NULL };
    submit_patch(IGL_OP_RPATCH, g, 4);
}

/* ==== NURBS (nurbs.c) ==================================================== */

void bgnsurface(void) { op0(IGL_OP_BGNSURFACE); }
void endsurface(void) { op0(IGL_OP_ENDSURFACE); }
void bgntrim(void) { op0(IGL_OP_BGNTRIM); }
void endtrim(void) { op0(IGL_OP_ENDTRIM); }
void bgncurve(void) { op0(IGL_OP_BGNCURVE); }
void endcurve(void) { op0(IGL_OP_ENDCURVE); }

void setnurbsproperty(long property, float value)
{
    struct igl_op op = { .code = IGL_OP_SETNURBSPROPERTY, .nargs = 2 };
    op.a[0].f = value;
    op.a[1].i = property;
    submit(&op);
}

/* Whether count points of dim doubles, offset bytes apart from ctl, can
 * be one array: the last one's byte offset is computed without overflow
 * (an offset of LONG_MAX / 2 would otherwise wrap i * offset and send the
 * reads anywhere), is no larger than any C object can be (PTRDIFF_MAX)
 * and does not run past the end of the address space.  count2/offset2: a second direction (the
 * surface's t), or 1 and 0. */
static int points_addressable(const double *ctl, long count, long offset,
                              long count2, long offset2, int dim)
{
    long last, last2, span;
    if (count < 1 || count2 < 1)
        return 1;
    if (__builtin_mul_overflow(count - 1, offset, &last) ||
        __builtin_mul_overflow(count2 - 1, offset2, &last2) ||
        __builtin_add_overflow(last, last2, &span) ||
        __builtin_add_overflow(span, (long)sizeof(double) * dim, &span))
        return 0;
    return span <= PTRDIFF_MAX &&
           (uintptr_t)span <= UINTPTR_MAX - (uintptr_t)ctl;
}

/* Whether the dim coordinates of every point in data[0..n) are finite: a
 * NaN or infinite control point makes every point of the spans it weighs
 * undefined, so the call is refused instead of drawing garbage. */
static int points_finite(const float *data, long n)
{
    for (long i = 0; i < n; i++)
        if (!isfinite(data[i]))
            return 0;
    return 1;
}

/* Reads the control point at byte offset off from ctl. */
static void read_point(const double *ctl, long off, int dim, float *out)
{
    const unsigned char *p = (const unsigned char *)ctl + off;
    for (int k = 0; k < dim; k++) {
        double v;
        memcpy(&v, p + sizeof v * (size_t)k, sizeof v);
        out[k] = (float)v;
    }
}

/* Checks a knot vector for call; 0 when it is usable. */
static int knots_ok(const char *call, long count, const double *knots,
                    long order)
{
    const char *why;
    if (!knots || count < 1 || count > 0x1000000L) {
        igl_warn(igl_context(), call, "no knots or too many (ignored)");
        return 0;
    }
    /* Checked as a long: (int) of 2^32 + 2 would pass as order 2, and
     * count - LONG_MIN overflows. */
    if (order < 2 || order > IGL_NURBS_MAX_ORDER) {
        igl_warn_text(igl_context(), call, "order out of range (ignored)");
        return 0;
    }
    why = igl_bspline_check(count, knots, (int)order, IGL_NURBS_MAX_ORDER);
    if (why) {
        /* One warning per kind of problem, not one for all of them. */
        char msg[160];
        snprintf(msg, sizeof msg, "%s (ignored)", why);
        igl_warn_text(igl_context(), call, msg);
        return 0;
    }
    return 1;
}

void nurbssurface(long scount, const double sknot[], long tcount,
                  const double tknot[], long soffset, long toffset,
                  const double ctlarray[], long sorder, long torder,
                  long type)
{
    struct igl_context *c = igl_context();
    int dim = igl_nurbs_type_dim(type, 0);
    long ns, nt, at;
    float *data;
    if (!knots_ok("nurbssurface", scount, sknot, sorder) ||
        !knots_ok("nurbssurface", tcount, tknot, torder))
        return;
    /* Both within 1..2^24 now, so neither difference overflows. */
    ns = scount - sorder;
    nt = tcount - torder;
    if (dim == 0) {
        igl_warn(c, "nurbssurface", "only N_V3D and N_V3DR surfaces are "
                 "drawn (ignored)");
        return;
    }
    if (!ctlarray || soffset <= 0 || toffset <= 0 ||
        ns > 0x1000000L / nt / dim ||
        !points_addressable(ctlarray, ns, soffset, nt, toffset, dim)) {
        igl_warn(c, "nurbssurface", "no control points, offsets not "
                 "positive or beyond the address space, or too many points "
                 "(ignored)");
        return;
    }
    data = malloc(sizeof *data * (size_t)(scount + tcount + ns * nt * dim));
    if (!data) {
        igl_warn(c, "nurbssurface", "out of memory (ignored)");
        return;
    }
    for (long i = 0; i < scount; i++)
        data[i] = (float)sknot[i];
    for (long i = 0; i < tcount; i++)
        data[scount + i] = (float)tknot[i];
    at = scount + tcount;
    /* nurbssurface: offsets are in bytes between successive points. */
    for (long i = 0; i < ns; i++)
        for (long j = 0; j < nt; j++, at += dim)
            read_point(ctlarray, i * soffset + j * toffset, dim, data + at);
    if (!points_finite(data + scount + tcount, ns * nt * dim)) {
        igl_warn(c, "nurbssurface", "a control point is not finite "
                 "(ignored)");
        free(data);
        return;
    }
    opdata_n(IGL_OP_NURBSSURFACE,
             (const long[]){ scount, tcount, sorder, torder, type }, 5, data,
             at);
    free(data);
}

void nurbscurve(long knot_count, const double knots[], long offset,
                const double ctlarray[], long order, long type)
{
    struct igl_context *c = igl_context();
    int dim = igl_nurbs_type_dim(type, 1) ? igl_nurbs_type_dim(type, 1) : igl_nurbs_type_dim(type, 0);
    long np, at;
    float *data;
    if (!knots_ok("nurbscurve", knot_count, knots, order))
        return;
    np = knot_count - order;
    if (dim == 0 || !ctlarray || offset <= 0 ||
        !points_addressable(ctlarray, np, offset, 1, 0, dim)) {
        igl_warn(c, "nurbscurve", "bad type, no control points or offset "
                 "not positive or beyond the address space (ignored)");
        return;
    }
    data = malloc(sizeof *data * (size_t)(knot_count + np * dim));
    if (!data) {
        igl_warn(c, "nurbscurve", "out of memory (ignored)");
        return;
    }
    for (long i = 0; i < knot_count; i++)
        data[i] = (float)knots[i];
    at = knot_count;
    for (long i = 0; i < np; i++, at += dim)
        read_point(ctlarray, i * offset, dim, data + at);
    if (!points_finite(data + knot_count, np * dim)) {
        igl_warn(c, "nurbscurve", "a control point is not finite (ignored)");
        free(data);
        return;
    }
    opdata_n(IGL_OP_NURBSCURVE, (const long[]){ knot_count, order, type }, 3,
             data, at);
    free(data);
}

void pwlcurve(long n, const double data[], long offset, long type)
{
    struct igl_context *c = igl_context();
    int dim = igl_nurbs_type_dim(type, 1);
    float *pts;
    if (dim == 0 || !data || n < 2 || n > 0x1000000L || offset <= 0 ||
        !points_addressable(data, n, offset, 1, 0, dim)) {
        igl_warn(c, "pwlcurve", "needs 2 or more N_P2D or N_P2DR points "
                 "and a positive offset within the address space "
                 "(ignored)");
        return;
    }
    pts = malloc(sizeof *pts * (size_t)(n * dim));
    if (!pts) {
        igl_warn(c, "pwlcurve", "out of memory (ignored)");
        return;
    }
    for (long i = 0; i < n; i++)
        read_point(data, i * offset, dim, pts + i * dim);
    if (!points_finite(pts, n * dim)) {
        igl_warn(c, "pwlcurve", "a point is not finite (ignored)");
        free(pts);
        return;
    }
    opdata(IGL_OP_PWLCURVE, n, type, 2, pts, n * dim);
    free(pts);
}

void getnurbsproperty(long property, float *value)
{
    struct igl_context *c = igl_context();
    if (value && igl_nurbs_getproperty(c, property, value) < 0)
        igl_warn(c, "getnurbsproperty", "unknown property %ld (ignored)",
                 property);
}

/* ==== raster text and fonts (text.c, font.c) ============================= */

static const struct igl_font *query_font(const char *call)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, call);
    return w ? igl_font_current(c, &w->st) : igl_font_find(c, 0);
}

static Screencoord to_screencoord(long v)
{
    return (Screencoord)(v < -32768 ? -32768 : v > 32767 ? 32767 : v);
}

void getcpos(Screencoord *ix, Screencoord *iy)
{
    struct igl_window *w = igl_window_for(igl_context(), "getcpos");
    if (ix) *ix = w ? to_screencoord(w->st.charpos.x) : 0;
    if (iy) *iy = w ? to_screencoord(w->st.charpos.y) : 0;
}

long getfont(void)
{
    struct igl_window *w = igl_window_for(igl_context(), "getfont");
    return w ? w->st.font : 0;
}

long getheight(void)
{
    const struct igl_font *f = query_font("getheight");
    return f ? f->height : 0;
}

long getdescender(void)
{
    const struct igl_font *f = query_font("getdescender");
    return f ? f->descender : 0;
}

/* getfonttype (SGI's libgl): how the current font was defined,
 * FT_RASTER (defrasterfont, and font 0) or FT_LFONT (deflfont). */
long getfonttype(void)
{
    const struct igl_font *f = query_font("getfonttype");
    return f && f->lfont ? FT_LFONT : FT_RASTER;
}

void getfontencoding(char *enc)
{
    const struct igl_font *f = query_font("getfontencoding");
    /* Font 0 holds the ASCII characters of misc-fixed: XLFD's name for
     * ASCII.  User fonts have no encoding (the AIX page). */
    static const char ascii[] = "ISO646.1991-IRV";
    if (!enc) {
        igl_warn(igl_context(), "getfontencoding", "NULL buffer (ignored)");
        return;
    }
    if (f && f->number == 0)
        memcpy(enc, ascii, sizeof ascii);
    else
        enc[0] = '\0';
}

static void submit_string(long type, const void *str, const char *call)
{
    struct igl_context *c = igl_context();
    unsigned long *codes;
    long n = igl_text_decode(c, call, type, str, &codes);
    float *packed;
    struct igl_op op = { .code = IGL_OP_CHARSTR };
    if (n <= 0) {
        free(codes);
        return;
    }
    if (!(packed = malloc((size_t)n * 2 * sizeof *packed))) {
        igl_warn(c, call, "out of memory for the string (ignored)");
        free(codes);
        return;
    }
    for (long i = 0; i < n; i++) {
        packed[2 * i] = (float)(codes[i] >> 16);
        packed[2 * i + 1] = (float)(codes[i] & 0xffff);
    }
    op.data = packed;
    op.ndata = 2 * n;
    submit(&op);
    free(packed);
    free(codes);
}

void charstr(String str) { submit_string(STR_B, str, "charstr"); }
void lcharstr(long type, Lstring str) { submit_string(type, str, "lcharstr"); }

static long string_width(long type, const void *str, const char *call)
{
    const struct igl_font *f = query_font(call);
    unsigned long *codes;
    long n = igl_text_decode(igl_context(), call, type, str, &codes), width = 0;
    for (long i = 0; f && i < n; i++) {
        const struct igl_glyph *g = igl_font_glyph(f, codes[i]);
        /* strwidth(3G): undefined characters have zero width. */
        if (g)
            width += g->xmove;
    }
    free(codes);
    return width;
}

long strwidth(String str) { return string_width(STR_B, str, "strwidth"); }
long lstrwidth(long type, Lstring str)
{
    return string_width(type, str, "lstrwidth");
}

/* cmov's six forms are api.c's COORD_FORMS. */
void font(short fntnum)
{
    struct igl_op op = { .code = IGL_OP_FONT, .nargs = 1 };
    op.a[0].i = fntnum;
    submit(&op);
}

void defrasterfont(short n, short ht, short nc, const Fontchar chars[],
                   short nr, const unsigned short raster[])
{
    igl_font_defrasterfont(igl_context(), n, ht, nc, chars, nr, raster);
}

void deflfont(short n, short nc, const Lfontchar chars[], long nr,
              const unsigned short raster[])
{
    igl_font_deflfont(igl_context(), n, nc, chars, nr, raster);
}
