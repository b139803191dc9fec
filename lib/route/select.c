/* SPDX-License-Identifier: MIT */
/*
 * select.c - the selection stage: pick, gselect and feedback, and the
 * name stack (pick(3G), gselect(3G), endpick(3G), feedback(3G),
 * passthrough(3G); GL2 manual, with the IRIS-4D's 16-bit feedback).
 *
 * Each mode's begin sets the route's sink (route.h) to this file's
 * selection sink, and its end back to the draw sink: the primitive stage
 * hands every clipped primitive, in window coordinates, to the sink and
 * nothing reaches the framebuffer meanwhile.
 *
 *   gselect: the selecting region is the view volume of the matrices in
 *            effect, so a primitive that survives clipping is a hit.
 *   pick:    the picking region is a picksize() rectangle centred on the
 *            cursor; a clipped primitive that touches it is a hit.  This
 *            equals the pick matrix SGI put in front of the projection,
 *            computed in window coordinates instead.
 *   feedback: the clipped, transformed primitives are written to the
 *            user's buffer (format in include/irisgl.h).
 *
 * A hit is recorded once per name-stack state: when the name stack
 * changes (loadname, pushname, popname, initnames) or picking ends after
 * a hit, the stack is appended to the buffer as its depth and its names
 * (endpick(3G): stack 5, 9, 17 gives 3, 5, 9, 17).
 */
#include "select.h"

#include "route.h"

#include "matrix.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum select_mode { MODE_PICK = 1, MODE_SELECT, MODE_FEEDBACK };

enum igl_select_kind { IGL_SEL_POINT, IGL_SEL_LINE, IGL_SEL_POLYGON };

struct igl_select {
    enum select_mode mode;
    struct igl_window *window;
    short *buffer;
    long size, used;            /* in shorts */
    long hits;
    int overflow;
    int hit_pending;            /* a hit since the names last changed */
    double pick_box[4];         /* left, right, bottom, top (pixels) */
};

/* The picking region when picksize was not called (picksize(3G) leaves
 * it open), in pixels. */
#define DEFAULT_PICK_SIZE 10


/* ---- hits -------------------------------------------------------------- */

/* Appends the name stack as one hit, or notes the overflow. */
static void flush_hit(struct igl_context *c)
{
    struct igl_select *s = c->route.select;
    struct igl_names *ns = &c->route.names;
    if (!s || s->mode == MODE_FEEDBACK || !s->hit_pending)
        return;
    s->hit_pending = 0;
    if (s->overflow || s->used + 1 + ns->depth > s->size) {
        s->overflow = 1;
        return;
    }
    s->buffer[s->used++] = (short)ns->depth;
    memcpy(s->buffer + s->used, ns->names, sizeof(short) * (size_t)ns->depth);
    s->used += ns->depth;
    s->hits++;
}

/* Liang-Barsky: whether segment a-b meets the box. */
static int segment_meets_box(const double box[4], double ax, double ay,
                             double bx, double by)
{
    double t0 = 0, t1 = 1, d[2] = { bx - ax, by - ay };
    double p[4] = { -d[0], d[0], -d[1], d[1] };
    double q[4] = { ax - box[0], box[1] - ax, ay - box[2], box[3] - ay };
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return 0;
            continue;
        }
        double t = q[i] / p[i];
        if (p[i] < 0) {
            if (t > t1)
                return 0;
            if (t > t0)
                t0 = t;
        } else {
            if (t < t0)
                return 0;
            if (t < t1)
                t1 = t;
        }
    }
    return t0 <= t1;
}

/* Window pixel coordinates of a snapped vertex (pixel i's centre is i). */
static double px(int32_t v)
{
    return v / (double)IGL_SUBPIXEL_ONE - 0.5;
}

/* Even-odd test of point (x, y) against polygon p. */
static int point_in_polygon(const struct igl_raster_polygon *p, double x,
                            double y)
{
    int in = 0;
    for (int i = 0, j = p->n - 1; i < p->n; j = i++) {
        double xi = px(p->X[i]), yi = px(p->Y[i]);
        double xj = px(p->X[j]), yj = px(p->Y[j]);
        if ((yi > y) != (yj > y) && x < xj + (y - yj) * (xi - xj) / (yi - yj))
            in = !in;
    }
    return in;
}

static int meets_pick_box(const struct igl_select *s,
                          enum igl_select_kind kind,
                          const struct igl_raster_polygon *p)
{
    const double *b = s->pick_box;
    int n = p->n, closed = kind == IGL_SEL_POLYGON;
    if (n == 1)
        return px(p->X[0]) >= b[0] && px(p->X[0]) <= b[1] &&
               px(p->Y[0]) >= b[2] && px(p->Y[0]) <= b[3];
    for (int i = 0; i < (closed ? n : n - 1); i++) {
        int j = (i + 1) % n;
        if (segment_meets_box(b, px(p->X[i]), px(p->Y[i]), px(p->X[j]),
                              px(p->Y[j])))
            return 1;
    }
    return closed && point_in_polygon(p, (b[0] + b[1]) / 2,
                                      (b[2] + b[3]) / 2);
}

/* ---- feedback ---------------------------------------------------------- */

static void put(struct igl_select *s, long value)
{
    if (s->used < s->size)
        s->buffer[s->used++] = (short)value;
    else
        s->overflow = 1;
}

static long clamp_short(double v)
{
    if (!(v > -32768.0))
        return -32768;
    if (v > 32767.0)
        return 32767;
    return lround(v);
}

static void put_vertex(struct igl_select *s, const struct igl_window *w,
                       const struct igl_raster_polygon *p, int i)
{
    put(s, clamp_short(px(p->X[i])));
    put(s, clamp_short(px(p->Y[i])));
    put(s, clamp_short(floor(p->z[i] / 256.0)));
    if (w->config.rgb) {
        for (int k = 0; k < 4; k++)
            put(s, lround(fmin(fmax(p->color[i][k], 0.0f), 1.0f) * 255.0));
    } else {
        /* Colour-map windows carry the index in channel 0. */
        put(s, clamp_short(p->color[i][0]));
        put(s, 0);
        put(s, 0);
        put(s, 0);
    }
}

static void feed(struct igl_select *s, const struct igl_window *w,
                 enum igl_select_kind kind, const struct igl_raster_polygon *p)
{
    static const long token[] = { IRISGL_FB_POINT, IRISGL_FB_LINE,
                                  IRISGL_FB_POLYGON };
    put(s, token[kind]);
    if (kind == IGL_SEL_POLYGON)
        put(s, p->n > 32767 ? 32767 : p->n);
    for (int i = 0; i < p->n && !s->overflow; i++)
        put_vertex(s, w, p, i);
}

static void select_primitive(struct igl_context *c, struct igl_window *w,
                          enum igl_select_kind kind,
                          const struct igl_raster_polygon *p)
{
    struct igl_select *s = c->route.select;
    if (!s || p->n < 1 || w != s->window)
        return;
    switch (s->mode) {
    case MODE_SELECT:
        s->hit_pending = 1;
        break;
    case MODE_PICK:
        if (meets_pick_box(s, kind, p))
            s->hit_pending = 1;
        break;
    case MODE_FEEDBACK:
        feed(s, w, kind, p);
        break;
    }
}

/* ---- the selection sink ------------------------------------------------ */

/* Lines and points reach the sink as floating window positions; they are
 * snapped here as the rasterizer would snap them, so picking and feedback
 * see the pixels drawing would touch. */
static void select_vertices(struct igl_context *c, struct igl_window *w,
                            enum igl_select_kind kind, const float p[][2],
                            const double *z, const float *const *col, int n)
{
    int32_t X[2], Y[2];
    float color[2][4];
    struct igl_raster_polygon poly = { n, X, Y, z,
                                       (const float (*)[4])color };
    for (int i = 0; i < n; i++) {
        X[i] = igl_raster_snap(p[i][0]);
        Y[i] = igl_raster_snap(p[i][1]);
        memcpy(color[i], col[i], sizeof color[i]);
    }
    select_primitive(c, w, kind, &poly);
}

static void sink_polygon(struct igl_context *c, struct igl_window *w,
                         const struct igl_raster_mode *m,
                         const struct igl_raster_polygon *p)
{
    (void)m;
    select_primitive(c, w, IGL_SEL_POLYGON, p);
}

static void sink_line(struct igl_context *c, struct igl_window *w,
                      const struct igl_raster_mode *m, const float p[2][2],
                      const double z[2], const float *const col[2])
{
    (void)m;
    select_vertices(c, w, IGL_SEL_LINE, p, z, col, 2);
}

static void sink_point(struct igl_context *c, struct igl_window *w,
                       const struct igl_raster_mode *m, const float p[2],
                       double z, const float col[4])
{
    const float q[1][2] = { { p[0], p[1] } };
    const float *const cols[1] = { col };
    (void)m;
    select_vertices(c, w, IGL_SEL_POINT, q, &z, cols, 1);
}

/* ---- hit codes --------------------------------------------------------- */

/* gethitcode(3G): "a cumulative record of clipping plane hits", bit 0
 * left, 1 right, 2 bottom, 3 top, 4 near, 5 far: the clipper's own
 * outcode bits (clip.h), ORed over every vertex the clipper sees while
 * picking or selecting (clearhitcode(3G): "in picking and selecting
 * modes").  The planes are the view volume's: picking's narrow region is
 * tested in window coordinates here, not by the clippers.  No other
 * file reads the bits, so this file keeps them, for the process as the
 * context is; they outlast the modes until clearhitcode. */
static long hit_bits;

static void note_clip(struct igl_context *c, const float clip[4])
{
    if (c->route.select && c->route.select->mode != MODE_FEEDBACK)
        hit_bits |= (long)(igl_clip_outcode(clip) & 0x3fu);
}

/* Pick, gselect and feedback all take this sink: nothing is drawn. */
static const struct igl_sink select_sink = {
    .note_clip = note_clip,
    .polygon = sink_polygon,
    .line = sink_line,
    .point = sink_point,
};

/* ---- entering and leaving the modes ------------------------------------ */

static void begin_mode(struct igl_context *c, const char *call,
                       enum select_mode mode, short *buffer, long size)
{
    struct igl_window *w = igl_window_for(c, call);
    struct igl_select *s;
    if (!w)
        return;
    if (c->objects.recording) {
        /* pick(3G) and its kin: available only in immediate mode. */
        igl_warn(c, call, "not allowed inside makeobj (ignored)");
        return;
    }
    if (c->route.select) {
        igl_warn(c, call, "picking, selecting or feedback is already on "
                 "(ignored)");
        return;
    }
    if (!buffer || size <= 0)
        igl_warn(c, call, "the buffer holds nothing (size %ld); every hit "
                 "overflows", size);
    s = calloc(1, sizeof *s);
    if (!s) {
        igl_warn(c, call, "out of memory (ignored)");
        return;
    }
    s->mode = mode;
    s->window = w;
    s->buffer = buffer;
    s->size = buffer && size > 0 ? size : 0;
    if (mode == MODE_PICK) {
        long mx = getvaluator(MOUSEX), my = getvaluator(MOUSEY), ox, oy;
        const short *size = c->route.pick_size;
        double dx = size[0] ? size[0] : DEFAULT_PICK_SIZE;
        double dy = size[1] ? size[1] : DEFAULT_PICK_SIZE;
        getorigin(&ox, &oy);
        /* picksize(3G): centred on the cursor, in window pixels. */
        s->pick_box[0] = (double)(mx - ox) - dx / 2;
        s->pick_box[1] = (double)(mx - ox) + dx / 2;
        s->pick_box[2] = (double)(my - oy) - dy / 2;
        s->pick_box[3] = (double)(my - oy) + dy / 2;
    }
    c->route.select = s;
    c->route.sink = &select_sink;
}

static long end_mode(struct igl_context *c, const char *call,
                     enum select_mode mode)
{
    struct igl_select *s = c->route.select;
    long result, size;
    int first_hit_lost;
    if (!s || s->mode != mode) {
        igl_warn(c, call, "the matching mode is not on (ignored)");
        return 0;
    }
    flush_hit(c);
    if (mode == MODE_FEEDBACK)
        result = s->used;
    else
        result = s->overflow ? -s->hits : s->hits;
    /* endpick(3G): an overflow is a negative count of the hits that fit;
     * when not even the first one fit that count is -0, which reads as
     * "no hits", so it gets a warning of its own. */
    first_hit_lost = mode != MODE_FEEDBACK && s->overflow && s->hits == 0;
    size = s->size;
    free(s);
    c->route.select = NULL;
    c->route.sink = NULL;               /* the draw sink */
    /* Warned once the mode is over: a handler may start another. */
    if (first_hit_lost)
        igl_warn(c, call, "the buffer of %ld shorts is too small for the "
                 "first hit; 0 returned, as for no hits", size);
    return result;
}

void pick(short buffer[], long numnames)
{
    begin_mode(igl_context(), "pick", MODE_PICK, buffer, numnames);
}

long endpick(short buffer[])
{
    (void)buffer;               /* the one given to pick */
    return end_mode(igl_context(), "endpick", MODE_PICK);
}

void gselect(short buffer[], long numnames)
{
    begin_mode(igl_context(), "gselect", MODE_SELECT, buffer, numnames);
}

long endselect(short buffer[])
{
    (void)buffer;
    return end_mode(igl_context(), "endselect", MODE_SELECT);
}

void picksize(short deltax, short deltay)
{
    struct igl_context *c = igl_context();
    if (deltax <= 0 || deltay <= 0) {
        igl_warn(c, "picksize", "sizes must be positive (ignored)");
        return;
    }
    c->route.pick_size[0] = deltax;
    c->route.pick_size[1] = deltay;
}

void feedback(void *buffer, long size)
{
    begin_mode(igl_context(), "feedback", MODE_FEEDBACK, buffer, size);
}

long endfeedback(void *buffer)
{
    (void)buffer;
    return end_mode(igl_context(), "endfeedback", MODE_FEEDBACK);
}

/* ---- transformed points (xfpt) ----------------------------------------- */

/* xfpt(3G), GL2: "multiplies the specified point by the top matrix on the
 * matrix stack and turns off the clippers and scalers": in feedback mode
 * the 4-D product goes to the buffer as it is, neither clipped nor mapped
 * to the viewport; "in nonfeedback mode, the routine is ignored".  Each
 * coordinate is a float stored in two shorts (include/irisgl.h).  Only in
 * immediate mode, so it is not recorded. */
static void transform_point(const char *call, float x, float y, float z,
                            float w)
{
    struct igl_context *c = igl_context();
    struct igl_select *s = c->route.select;
    struct igl_window *win;
    if (c->objects.recording) {
        igl_warn(c, call, "available only in immediate mode (ignored)");
        return;
    }
    if (!s || s->mode != MODE_FEEDBACK || !(win = igl_window_for(c, call)))
        return;
    igl_matrix_update(&win->st.m);
    put(s, IRISGL_FB_XFPT);
    for (int j = 0; j < 4; j++) {
        const igl_mat4 *m = &win->st.m.object_to_clip;
        float r = (float)((double)x * (*m)[0][j] + (double)y * (*m)[1][j] +
                          (double)z * (*m)[2][j] + (double)w * (*m)[3][j]);
        short half[2];
        memcpy(half, &r, sizeof half);
        put(s, half[0]);
        put(s, half[1]);
    }
}

void xfpt(Coord x, Coord y, Coord z) { transform_point("xfpt", x, y, z, 1); }
void xfpti(Icoord x, Icoord y, Icoord z)
{
    transform_point("xfpti", (float)x, (float)y, (float)z, 1);
}
void xfpts(Scoord x, Scoord y, Scoord z) { transform_point("xfpts", x, y, z, 1); }
void xfpt2(Coord x, Coord y) { transform_point("xfpt2", x, y, 0, 1); }
void xfpt2i(Icoord x, Icoord y)
{
    transform_point("xfpt2i", (float)x, (float)y, 0, 1);
}
void xfpt2s(Scoord x, Scoord y) { transform_point("xfpt2s", x, y, 0, 1); }
void xfpt4(Coord x, Coord y, Coord z, Coord w)
{
    transform_point("xfpt4", x, y, z, w);
}
void xfpt4i(Icoord x, Icoord y, Icoord z, Icoord w)
{
    transform_point("xfpt4i", (float)x, (float)y, (float)z, (float)w);
}
void xfpt4s(Scoord x, Scoord y, Scoord z, Scoord w)
{
    transform_point("xfpt4s", x, y, z, w);
}

/* ---- hit codes --------------------------------------------------------- */

/* gethitcode(3G), clearhitcode(3G): the bits note_clip gathers. */
long gethitcode(void) { return hit_bits; }
void clearhitcode(void) { hit_bits = 0; }

/* ---- the name stack ---------------------------------------------------- */

/* The name stack (c->names) outlives the modes, as the calls that
 * change it are recorded in objects and may run at any time. */

void igl_select_initnames(struct igl_context *c)
{
    flush_hit(c);
    c->route.names.depth = 0;
}

void igl_select_loadname(struct igl_context *c, long name)
{
    struct igl_names *ns = &c->route.names;
    flush_hit(c);
    /* loadname(3G): replaces the top name (an empty stack gains one). */
    if (ns->depth == 0)
        ns->depth = 1;
    ns->names[ns->depth - 1] = (short)name;
}

void igl_select_pushname(struct igl_context *c, long name)
{
    struct igl_names *ns = &c->route.names;
    if (ns->depth >= NAMESTACKDEPTH) {
        igl_warn(c, "pushname", "name stack full (%d names; ignored)",
                 NAMESTACKDEPTH);
        return;
    }
    flush_hit(c);
    ns->names[ns->depth++] = (short)name;
}

void igl_select_popname(struct igl_context *c)
{
    struct igl_names *ns = &c->route.names;
    if (ns->depth == 0) {
        igl_warn(c, "popname", "name stack empty (ignored)");
        return;
    }
    flush_hit(c);
    ns->depth--;
}

void igl_select_passthrough(struct igl_context *c, long token)
{
    struct igl_select *s = c->route.select;
    if (!s || s->mode != MODE_FEEDBACK) {
        /* passthrough(3G): available only in feedback mode. */
        igl_warn(c, "passthrough", "not in feedback mode (ignored)");
        return;
    }
    put(s, IRISGL_FB_PASSTHROUGH);
    put(s, token);
}
