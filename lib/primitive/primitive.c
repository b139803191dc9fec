/* SPDX-License-Identifier: MIT */
/*
 * primitive.c - the vertex and primitive stage.
 *
 * Each vertex is transformed to clip space and coloured: lit from the
 * current normal when lighting is on and a normal (not a colour) was the
 * last attribute sent (lmcolor(3G)), else given the current colour.
 * Vertices are assembled into IRIS GL's primitives: polygons (new and old
 * style), triangle meshes with swaptmesh, quadrilateral strips, lines,
 * closed lines and points.  Finished primitives go through clipping, the
 * viewport, snapping and facing to the rasterizer.
 *
 * Surface normals given after the vertices (thesis Figure 4.4, "AFT OF
 * HULL"): inside a polygon, a vertex without a normal of its own - no
 * normal since the previous vertex or the start of the polygon - is lit
 * with the next normal given before the polygon closes, or the current
 * normal if none follows.
 */
#include "primitive.h"
#include "primitive_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "clip.h"
#include "cmap.h"
#include "fragment.h"
#include "frame.h"
#include "light.h"
#include "matrix.h"
#include "raster.h"
#include "select.h"
#include "bands.h"

/* ---- vertices -------------------------------------------------------- */

static void eye_normal(struct igl_state *st, const float n[3], float out[3])
{
    const float (*nm)[3] = (const float (*)[3])st->m.normal_matrix;
    float x = n[0], y = n[1], z = n[2];
    double len;
    out[0] = x * nm[0][0] + y * nm[1][0] + z * nm[2][0];
    out[1] = x * nm[0][1] + y * nm[1][1] + z * nm[2][1];
    out[2] = x * nm[0][2] + y * nm[1][2] + z * nm[2][2];
    /* Normals are renormalised after transformation (scale, NAUTO). */
    len = sqrt((double)out[0] * out[0] + (double)out[1] * out[1] +
               (double)out[2] * out[2]);
    if (len > 0 && isfinite(len))
        for (int j = 0; j < 3; j++)
            out[j] = (float)(out[j] / len);
}

static void light_with(struct igl_context *c, struct igl_state *st,
                       struct igl_vertex *v, const float normal[3])
{
    float n[3];
    eye_normal(st, normal, n);
    igl_light_vertex(c, st, v->eye, n, v->front, v->back);
    v->pending_normal = 0;
}

static int in_polygon(const struct igl_assembly *as)
{
    return as->prim == IGL_PRIM_POLYGON || as->prim == IGL_PRIM_OLDPOLYGON;
}

/* Colour-map lighting (the material's COLORINDEXES) is not provided: in
 * colour-index planes a vertex keeps the current index (design notes). */
static int lit_in_rgb(struct igl_context *c, const struct igl_state *st)
{
    if (c->cur && (!c->cur->config.rgb || st->drawmode != NORMALDRAW)) {
        igl_warn(c, "lmbind", "lighting in colour-map mode is not provided; "
                 "vertices take the current colour index");
        return 0;
    }
    return 1;
}

/* The vertex's eye-space position, for local lights and viewers. */
static void eye_point(const struct igl_state *st, const float obj[4],
                      float eye[3])
{
    float e[4];
    igl_mat4_apply(igl_matrix_modelview(&st->m), obj, e);
    for (int k = 0; k < 3; k++)
        eye[k] = e[3] != 0.0f && e[3] != 1.0f ? e[k] / e[3] : e[k];
}

/* Transforms and colours one vertex.  A polygon vertex without a normal of
 * its own is left pending until its normal is known (and keeps its eye
 * point for then, whatever lighting is bound by that time). */
static void make_vertex(struct igl_context *c, struct igl_state *st,
                        const float obj[4], struct igl_vertex *v)
{
    if (st->m.dirty)
        igl_matrix_update(&st->m);
    igl_mat4_apply((const float (*)[4])st->m.object_to_clip, obj, v->clip);
    v->pending_normal = 0;
    if (st->last_attribute == IGL_LAST_NORMAL && igl_light_enabled(st) &&
        lit_in_rgb(c, st)) {
        int pending = in_polygon(&st->as) && !st->as.normal_since_vertex;
        if (pending || igl_light_needs_eye(c, st))
            eye_point(st, obj, v->eye);
        if (pending)
            v->pending_normal = 1;
        else
            light_with(c, st, v, st->normal);
    } else {
        memcpy(v->front, st->color, sizeof v->front);
        memcpy(v->back, st->color, sizeof v->back);
    }
    st->as.normal_since_vertex = 0;
}

/* Lights the polygon's pending vertices with normal n.  They all came
 * after the last normal, so only vertices from pending_from on can be
 * pending: each vertex is looked at once.  When lighting reads no eye
 * points, a vertex's colour depends only on n and the state, so the
 * first one lit gives the colour of the others (one surface normal
 * before a polygon's vertices). */
static void light_pending(struct igl_context *c, struct igl_state *st,
                          const float n[3])
{
    struct igl_vertex *first = NULL;
    int alike = !igl_light_needs_eye(c, st);
    for (long i = st->as.pending_from; i < st->as.count; i++) {
        struct igl_vertex *v = &st->as.verts[i];
        if (!v->pending_normal)
            continue;
        if (first && alike) {
            memcpy(v->front, first->front, sizeof v->front);
            memcpy(v->back, first->back, sizeof v->back);
            v->pending_normal = 0;
        } else {
            light_with(c, st, v, n);
            first = v;
        }
    }
    st->as.pending_from = st->as.count;
}

/* A polygon whose normals come before its vertices (the usual order)
 * has nothing pending. */
static inline void resolve_pending(struct igl_context *c,
                                   struct igl_state *st, const float n[3])
{
    if (st->as.pending_from < st->as.count)
        light_pending(c, st, n);
}

/* Makes a polygon's next vertex in place at the end of its list. */
static void polygon_vertex(struct igl_context *c, struct igl_state *st,
                           const float obj[4])
{
    struct igl_assembly *as = &st->as;
    struct igl_vertex made, *v;
    /* Made before the list grows: lighting may warn, and a warning
     * handler that adds vertices would move the list under a vertex made
     * in place (the re-entry rule, docs/design.md). */
    make_vertex(c, st, obj, &made);
    v = as->verts;
    if ((size_t)as->count >= as->cap)
        v = igl_grow(as->verts, &as->cap, (size_t)as->count + 1, sizeof *v);
    if (!v) {
        igl_warn(c, as->begun_by ? as->begun_by : "v3f",
                 "out of memory for the polygon's vertices");
        return;
    }
    as->verts = v;
    v += as->count;
    *v = made;
    /* keeps pending_from at the first vertex that may be pending */
    if (!v->pending_normal && as->pending_from == as->count)
        as->pending_from++;
    as->count++;
}

/* ---- from clip space to the rasterizer -------------------------------- */

void igl_viewport_map(const struct igl_state *st, struct igl_window_map *m)
{
    const struct igl_rect *v = &st->viewport;
    /* NDC -1..1 covers the pixel edges left .. right+1 (and reflected
     * when right < left, as the Personal Iris allowed). */
    m->cx = (v->left + v->right + 1) * 0.5;
    m->hx = (v->right - v->left + (v->right >= v->left ? 1 : -1)) * 0.5;
    m->cy = (v->bottom + v->top + 1) * 0.5;
    m->hy = (v->top - v->bottom + (v->top >= v->bottom ? 1 : -1)) * 0.5;
    m->zn = (double)st->znear;
    m->zspan = (double)st->zfar - (double)st->znear;
}

/* depthcue(3G): a cued primitive takes its colours from its depth, so
 * it is drawn Gouraud from the cued vertex colours. */
static void cue(const struct igl_state *st, struct igl_raster_mode *m,
                double z, float c[4])
{
    if (st->depthcue) {
        igl_cmap_cue(st, m->index, z, c);
        m->flat = 0;
    }
}

/* Scratch slots for one polygon on its way to the rasterizer. */
enum { SLOT_CLIP, SLOT_WINDOW };

/* Clips polygon v[0..n-1] with its front (and, two-sided, back) colours;
 * returns the clipped vertices and their count in *m, or NULL. */
static const struct igl_clip_vertex *clip_vertices(struct igl_context *c,
                                                   const struct igl_vertex *v,
                                                   long n, int twoside,
                                                   long *m)
{
    struct igl_clip_vertex *cv = igl_scratch(c, SLOT_CLIP,
                                             (size_t)n * sizeof *cv);
    if (!cv)
        return NULL;
    for (long i = 0; i < n; i++) {
        memcpy(cv[i].p, v[i].clip, sizeof cv[i].p);
        memcpy(cv[i].a, v[i].front, sizeof v[i].front);
        if (twoside)
            memcpy(cv[i].a + 4, v[i].back, sizeof v[i].back);
    }
    return igl_clip_polygon(&c->clip_work, cv, n, twoside ? 8 : 4, m);
}

/* Window position of clip-space point p: snapped x, y and depth z. */
static void window_point(const struct igl_window_map *map, const float p[4],
                         int32_t *x, int32_t *y, double *z)
{
    double iw = 1.0 / p[3];
    *x = igl_raster_snap((float)(map->cx + p[0] * iw * map->hx));
    *y = igl_raster_snap((float)(map->cy + p[1] * iw * map->hy));
    *z = map->zn + (p[2] * iw + 1.0) * 0.5 * map->zspan;
}

/* Clips, projects, snaps, culls and fills one polygon.  flat is the index
 * of the vertex whose colour a flat-shaded polygon takes.  A polygon
 * inside the view volume (most of them) goes straight from its vertices
 * to the window, with no copy through the clipper. */
static void emit_polygon(struct igl_context *c, struct igl_window *w,
                         const struct igl_vertex *v, long n, long flat,
                         int oldstyle)
{
    struct igl_state *st = &w->st;
    int twoside = igl_light_enabled(st) && igl_light_twoside(c, st);
    int inclusive = oldstyle && st->oldpolygon;
    long m = n, least = inclusive ? 1 : 3;
    int inside = 1;
    const struct igl_clip_vertex *out = NULL;
    struct igl_raster_target t;
    struct igl_raster_mode mode;
    struct igl_raster_polygon poly;
    struct igl_window_map map;
    int32_t *X, *Y;
    double *Z, area, planes[IGL_USER_CLIP_PLANES][4];
    float (*col)[4];
    int back, np = igl_prim_user_planes(st, planes);

    if (n < least || np < 0)
        return;
    for (long i = 0; i < n; i++)
        inside &= igl_clip_inside(v[i].clip);
    if (!inside && igl_select_active(c))
        for (long i = 0; i < n; i++)
            igl_select_note_clip(c, v[i].clip);
    if (!inside || np) {
        out = clip_vertices(c, v, n, twoside, &m);
        if (out && np)
            out = igl_prim_user_clip_polygon(c, planes, np, out, m,
                                             twoside ? 8 : 4, &m);
        if (!out)
            return;
    }
    if (m < least || m > 0x7fffffffL / 2)
        return;
    /* one block: colours, then depths, then x and y (each aligned) */
    col = igl_scratch(c, SLOT_WINDOW,
                      (size_t)m * (sizeof *col + sizeof *Z + 2 * sizeof *X));
    if (!col)
        return;
    Z = (double *)(col + m);
    X = (int32_t *)(Z + m);
    Y = X + m;
    igl_viewport_map(st, &map);
    for (long i = 0; i < m; i++)
        window_point(&map, out ? out[i].p : v[i].clip, &X[i], &Y[i], &Z[i]);
    /* Facing is decided on the snapped coordinates the fill uses:
     * counter-clockwise on the y-up screen is front (backface(3G)). */
    area = igl_raster_area2(X, Y, (int)m);
    if ((st->backface && area < 0) || (st->frontface && area > 0))
        return;
    back = twoside && area < 0;
    for (long i = 0; i < m; i++)
        memcpy(col[i], out ? out[i].a + (back ? 4 : 0)
                           : back ? v[i].back : v[i].front, sizeof col[i]);
    igl_fragment_mode(c, w, &mode, 1, inclusive);
    memcpy(mode.flat_color, back ? v[flat].back : v[flat].front,
           sizeof mode.flat_color);
    if (st->depthcue)
        for (long i = 0; i < m; i++)
            cue(st, &mode, Z[i], col[i]);
    poly.n = (int)m;
    poly.X = X;
    poly.Y = Y;
    poly.z = Z;
    poly.color = (const float (*)[4])col;
    if (igl_select_active(c)) {
        igl_select_primitive(c, w, IGL_SEL_POLYGON, &poly);
        return;
    }
    if (!igl_frame_target(c, w, &t))
        return;
    w->dirty = 1;
    if (st->scrbox_mode) {
        int32_t x0 = X[0], x1 = X[0], y0 = Y[0], y1 = Y[0];
        for (long i = 1; i < m; i++) {
            x0 = X[i] < x0 ? X[i] : x0;
            x1 = X[i] > x1 ? X[i] : x1;
            y0 = Y[i] < y0 ? Y[i] : y0;
            y1 = Y[i] > y1 ? Y[i] : y1;
        }
        igl_prim_scrbox_note(w, x0 / 256.0, x1 / 256.0, y0 / 256.0,
                             y1 / 256.0);
    }
    if (!igl_prim_polymode_fills(st)) {
        igl_prim_outline(c, w, &t, &mode, &poly);
        return;
    }
    igl_bands_polygon(c, &t, &mode, &poly);
}

/* The line style's phase for a segment from clip position a to b: it
 * starts where the segment does, even when clipping moved its first end,
 * and with resetls(FALSE) continues from the previous segment
 * (resetls(3G)), which then counts this segment's pixels. */
static void style_phase(struct igl_state *st, struct igl_raster_mode *m,
                        const struct igl_window_map *map, const float a[4],
                        const float b[4])
{
    double pa[2], pb[2], n;
    if (!(a[3] > 0) || !(b[3] > 0)) {
        st->ls_phase = 0;
        return;
    }
    pa[0] = map->cx + a[0] / a[3] * map->hx;
    pa[1] = map->cy + a[1] / a[3] * map->hy;
    pb[0] = map->cx + b[0] / b[3] * map->hx;
    pb[1] = map->cy + b[1] / b[3] * map->hy;
    m->ls_origin_set = 1;
    m->ls_origin[0] = pa[0];
    m->ls_origin[1] = pa[1];
    m->lsbackup = st->lsbackup;
    if (st->resetls)
        return;
    m->ls_phase = st->ls_phase;
    /* the segment's pixels, both ends included, the count of its walk */
    n = fmax(fabs(floor(pb[0]) - floor(pa[0])),
             fabs(floor(pb[1]) - floor(pa[1]))) + 1.0;
    st->ls_phase = isfinite(n) && n < 1e15
        ? (st->ls_phase + (int64_t)n) % (16 * (int64_t)m->lsrepeat) : 0;
}

/* Hands a clipped point or line in window coordinates to the selection
 * stage, snapped as the rasterizer would snap it. */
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
    igl_select_primitive(c, w, kind, &poly);
}

static void emit_line(struct igl_context *c, struct igl_window *w,
                      const struct igl_vertex *a, const struct igl_vertex *b)
{
    struct igl_state *st = &w->st;
    struct igl_clip_vertex ca, cb;
    struct igl_raster_target t;
    struct igl_raster_mode mode;
    struct igl_window_map map;
    float p0[2], p1[2];
    double ia, ib, z0, z1;
    memcpy(ca.p, a->clip, sizeof ca.p);
    memcpy(ca.a, a->front, sizeof a->front);
    memcpy(cb.p, b->clip, sizeof cb.p);
    memcpy(cb.a, b->front, sizeof b->front);
    if (igl_select_active(c)) {
        igl_select_note_clip(c, a->clip);
        igl_select_note_clip(c, b->clip);
    }
    if (!igl_clip_line(&ca, &cb, 4))
        return;
    {
        double planes[IGL_USER_CLIP_PLANES][4];
        int np = igl_prim_user_planes(st, planes);
        if (np < 0 || (np && !igl_prim_user_clip_line(planes, np, &ca, &cb, 4)))
            return;
    }
    igl_viewport_map(st, &map);
    ia = 1.0 / ca.p[3];
    ib = 1.0 / cb.p[3];
    p0[0] = (float)(map.cx + ca.p[0] * ia * map.hx);
    p0[1] = (float)(map.cy + ca.p[1] * ia * map.hy);
    p1[0] = (float)(map.cx + cb.p[0] * ib * map.hx);
    p1[1] = (float)(map.cy + cb.p[1] * ib * map.hy);
    igl_fragment_mode(c, w, &mode, 0, 0);
    if (mode.lsrepeat > 0)
        style_phase(st, &mode, &map, a->clip, b->clip);
    /* shademodel(3G): a flat line segment takes its second vertex's
     * colour. */
    memcpy(mode.flat_color, b->front, sizeof mode.flat_color);
    z0 = map.zn + (ca.p[2] * ia + 1) * 0.5 * map.zspan;
    z1 = map.zn + (cb.p[2] * ib + 1) * 0.5 * map.zspan;
    cue(st, &mode, z0, ca.a);
    cue(st, &mode, z1, cb.a);
    if (igl_select_active(c)) {
        const float p[2][2] = { { p0[0], p0[1] }, { p1[0], p1[1] } };
        const double z[2] = { z0, z1 };
        const float *col[2] = { ca.a, cb.a };
        select_vertices(c, w, IGL_SEL_LINE, p, z, col, 2);
        return;
    }
    if (!igl_frame_target(c, w, &t))
        return;
    w->dirty = 1;
    if (st->scrbox_mode) {
        double half = (st->linewidth - 1) / 2.0;  /* wide lines' reach */
        igl_prim_scrbox_note(w, fmin(p0[0], p1[0]) - half,
                             fmax(p0[0], p1[0]) + half,
                             fmin(p0[1], p1[1]) - half,
                             fmax(p0[1], p1[1]) + half);
    }
    igl_bands_line(c, &t, &mode, p0, z0, ca.a, p1, z1, cb.a, st->linewidth);
}

static void emit_point(struct igl_context *c, struct igl_window *w,
                       const struct igl_vertex *v)
{
    struct igl_state *st = &w->st;
    struct igl_raster_target t;
    struct igl_raster_mode mode;
    struct igl_window_map map;
    float p[2], col[4];
    double iw, z;
    if (igl_select_active(c))
        igl_select_note_clip(c, v->clip);
    if (igl_clip_outcode(v->clip))
        return;
    {
        double planes[IGL_USER_CLIP_PLANES][4];
        int np = igl_prim_user_planes(st, planes);
        if (np < 0 || (np && !igl_prim_user_point_kept(planes, np, v->clip)))
            return;
    }
    igl_viewport_map(st, &map);
    iw = 1.0 / v->clip[3];
    p[0] = (float)(map.cx + v->clip[0] * iw * map.hx);
    p[1] = (float)(map.cy + v->clip[1] * iw * map.hy);
    igl_fragment_mode(c, w, &mode, 0, 0);
    memcpy(mode.flat_color, v->front, sizeof mode.flat_color);
    memcpy(col, v->front, sizeof col);
    z = map.zn + (v->clip[2] * iw + 1) * 0.5 * map.zspan;
    cue(st, &mode, z, col);
    if (igl_select_active(c)) {
        const float q[1][2] = { { p[0], p[1] } };
        const float *cols[1] = { col };
        select_vertices(c, w, IGL_SEL_POINT, q, &z, cols, 1);
        return;
    }
    if (!igl_frame_target(c, w, &t))
        return;
    w->dirty = 1;
    igl_prim_scrbox_note(w, p[0] - (st->pntsize - 1) / 2,
                         p[0] + st->pntsize / 2, p[1] - (st->pntsize - 1) / 2,
                         p[1] + st->pntsize / 2);
    /* pntsize(3G): an n x n square, centred as a wide line is. */
    for (int j = 0; j < st->pntsize; j++)
        for (int i = 0; i < st->pntsize; i++) {
            float q[2] = { p[0] + (float)(i - (st->pntsize - 1) / 2),
                           p[1] + (float)(j - (st->pntsize - 1) / 2) };
            igl_bands_point(c, &t, &mode, q, z, col);
        }
}

/* ---- for the stages that draw pixels of their own (text) -------------- */

void igl_prim_window_coords(const struct igl_state *st, const float clip[4],
                            double out[3])
{
    struct igl_window_map map;
    double iw = 1.0 / clip[3];
    igl_viewport_map(st, &map);
    out[0] = map.cx + clip[0] * iw * map.hx;
    out[1] = map.cy + clip[1] * iw * map.hy;
    out[2] = map.zn + (clip[2] * iw + 1.0) * 0.5 * map.zspan;
}

/* ---- assembly -------------------------------------------------------- */

static const char *const begin_names[] = {
    [IGL_PRIM_NONE] = "vertex", [IGL_PRIM_POLYGON] = "bgnpolygon",
    [IGL_PRIM_OLDPOLYGON] = "pmv", [IGL_PRIM_TMESH] = "bgntmesh",
    [IGL_PRIM_QSTRIP] = "bgnqstrip", [IGL_PRIM_LINE] = "bgnline",
    [IGL_PRIM_CLOSEDLINE] = "bgnclosedline", [IGL_PRIM_POINT] = "bgnpoint",
};
static const char *const end_names[] = {
    [IGL_PRIM_NONE] = "end", [IGL_PRIM_POLYGON] = "endpolygon",
    [IGL_PRIM_OLDPOLYGON] = "pclos", [IGL_PRIM_TMESH] = "endtmesh",
    [IGL_PRIM_QSTRIP] = "endqstrip", [IGL_PRIM_LINE] = "endline",
    [IGL_PRIM_CLOSEDLINE] = "endclosedline", [IGL_PRIM_POINT] = "endpoint",
};

static const char *begin_name(long prim)
{
    return prim > IGL_PRIM_NONE && prim <= IGL_PRIM_POINT ? begin_names[prim]
                                                           : "bgn";
}

static const char *end_name(long prim)
{
    return prim > IGL_PRIM_NONE && prim <= IGL_PRIM_POINT ? end_names[prim]
                                                           : "end";
}

static void start(struct igl_state *st, enum igl_primitive prim)
{
    st->as.prim = prim;
    st->as.begun_by = begin_names[prim];
    st->as.count = 0;
    st->as.pending_from = 0;
    st->as.emitted = 0;
    st->as.tmesh_parity = 0;
}

/* Ends the open primitive, drawing what it still holds. */
static void finish_primitive(struct igl_context *c, struct igl_window *w)
{
    struct igl_state *st = &w->st;
    struct igl_assembly *as = &st->as;
    if (in_polygon(as)) {
        struct igl_vertex *verts;
        size_t cap;
        long count;
        int old_style = as->prim == IGL_PRIM_OLDPOLYGON;
        resolve_pending(c, st, st->normal);
        /* The list is taken from the assembly while it is drawn: a warning
         * handler that starts another primitive gets a list of its own
         * instead of moving this one under the drawing (the re-entry
         * rule, docs/design.md). */
        verts = as->verts;
        cap = as->cap;
        count = as->count;
        as->verts = NULL;
        as->cap = 0;
        as->prim = IGL_PRIM_NONE;
        as->count = 0;
        as->pending_from = 0;
        /* A trailing normal belonged to this polygon (Figure 4.4). */
        as->normal_since_vertex = 0;
        if (count > 0)
            emit_polygon(c, w, verts, count, count - 1, old_style);
        if (!as->verts) {
            as->verts = verts;
            as->cap = cap;
        } else {
            free(verts);
        }
        return;
    }
    if (as->prim == IGL_PRIM_CLOSEDLINE && as->emitted > 1)
        emit_line(c, w, &as->line_prev, &as->line_first);
    as->prim = IGL_PRIM_NONE;
    as->count = 0;
    as->pending_from = 0;
}

void igl_prim_begin(struct igl_context *c, long prim)
{
    struct igl_window *w;
    const char *name = begin_name(prim);
    if (prim <= IGL_PRIM_NONE || prim > IGL_PRIM_POINT ||
        prim == IGL_PRIM_OLDPOLYGON)
        return;
    w = igl_window_for(c, name);
    if (!w)
        return;
    if (w->st.as.prim != IGL_PRIM_NONE) {
        igl_warn(c, name, "%s was not ended; ended it first",
                 w->st.as.begun_by);
        finish_primitive(c, w);
    }
    start(&w->st, (enum igl_primitive)prim);
}

void igl_prim_end(struct igl_context *c, long prim)
{
    const char *name = end_name(prim);
    struct igl_window *w = igl_window_for(c, name);
    if (!w)
        return;
    if (w->st.as.prim != prim) {
        igl_warn(c, name, "does not match an open %s (ignored)",
                 begin_name(prim));
        return;
    }
    finish_primitive(c, w);
}

void igl_prim_swaptmesh(struct igl_context *c)
{
    struct igl_window *w = igl_window_for(c, "swaptmesh");
    struct igl_assembly *as;
    if (!w)
        return;
    as = &w->st.as;
    if (as->prim != IGL_PRIM_TMESH) {
        igl_warn(c, "swaptmesh", "outside bgntmesh/endtmesh (ignored)");
        return;
    }
    if (as->emitted >= 2) {
        struct igl_vertex tmp = as->verts[0];
        as->verts[0] = as->verts[1];
        as->verts[1] = tmp;
        as->tmesh_parity ^= 1;
    }
}

/* Room for the four vertex registers of a mesh or strip; 0 or -1. */
static int hold_four(struct igl_assembly *as)
{
    struct igl_vertex *verts;

    if (as->cap >= 4)
        return 0;
    if (!(verts = igl_grow(as->verts, &as->cap, 4, sizeof *verts)))
        return -1;
    as->verts = verts;
    return 0;
}

/* bgntmesh(3G): two vertex registers; each new vertex makes a triangle
 * with them and replaces the older one (swaptmesh: the newer).  Every
 * triangle keeps the first one's rotation, and flat shading takes the
 * new vertex's colour. */
static void tmesh_vertex(struct igl_context *c, struct igl_window *w,
                         const struct igl_vertex *v)
{
    struct igl_assembly *as = &w->st.as;
    if (as->emitted < 2) {
        if (hold_four(as) < 0)
            return;
        as->verts[as->emitted++] = *v;
        return;
    }
    struct igl_vertex tri[3];
    if (as->tmesh_parity) {
        tri[0] = *v;
        tri[1] = as->verts[1];
        tri[2] = as->verts[0];
    } else {
        tri[0] = as->verts[0];
        tri[1] = as->verts[1];
        tri[2] = *v;
    }
    emit_polygon(c, w, tri, 3, as->tmesh_parity ? 0 : 2, 0);
    as->verts[0] = as->verts[1];
    as->verts[1] = *v;
    as->tmesh_parity ^= 1;
    as->emitted++;
}

/* bgnqstrip: vertices 2k, 2k+1, 2k+3, 2k+2 make quadrilateral k. */
static void qstrip_vertex(struct igl_context *c, struct igl_window *w,
                          const struct igl_vertex *v)
{
    struct igl_assembly *as = &w->st.as;
    long slot = as->emitted < 4 ? as->emitted : 2 + (as->emitted & 1);
    if (hold_four(as) < 0)
        return;
    as->verts[slot] = *v;
    as->emitted++;
    if (as->emitted >= 4 && (as->emitted & 1) == 0) {
        struct igl_vertex q[4] = { as->verts[0], as->verts[1], as->verts[3],
                                   as->verts[2] };
        emit_polygon(c, w, q, 4, 2, 0);
        as->verts[0] = as->verts[2];
        as->verts[1] = as->verts[3];
    }
}

static void line_vertex(struct igl_context *c, struct igl_window *w,
                        const struct igl_vertex *v)
{
    struct igl_assembly *as = &w->st.as;
    if (as->emitted == 0)
        as->line_first = *v;
    else
        emit_line(c, w, &as->line_prev, v);
    as->line_prev = *v;
    as->emitted++;
}

void igl_prim_vertex(struct igl_context *c, float x, float y, float z,
                     float wc)
{
    struct igl_window *w = igl_window_for(c, "v3f");
    float obj[4] = { x, y, z, wc };
    struct igl_vertex v;
    if (!w)
        return;
    if (w->st.as.prim == IGL_PRIM_NONE) {
        igl_warn(c, "v3f", "vertex outside bgnpolygon, bgntmesh, bgnqstrip, "
                 "bgnline, bgnclosedline or bgnpoint (ignored)");
        return;
    }
    if (in_polygon(&w->st.as)) {
        polygon_vertex(c, &w->st, obj);
        return;
    }
    make_vertex(c, &w->st, obj, &v);
    switch (w->st.as.prim) {
    case IGL_PRIM_TMESH:
        tmesh_vertex(c, w, &v);
        break;
    case IGL_PRIM_QSTRIP:
        qstrip_vertex(c, w, &v);
        break;
    case IGL_PRIM_LINE:
    case IGL_PRIM_CLOSEDLINE:
        line_vertex(c, w, &v);
        break;
    case IGL_PRIM_POINT:
        emit_point(c, w, &v);
        break;
    default:
        break;
    }
}

void igl_prim_normal(struct igl_context *c, float x, float y, float z)
{
    struct igl_window *w = igl_window_for(c, "n3f");
    struct igl_state *st;
    if (!w)
        return;
    st = &w->st;
    st->normal[0] = x;
    st->normal[1] = y;
    st->normal[2] = z;
    st->last_attribute = IGL_LAST_NORMAL;
    st->as.normal_since_vertex = 1;
    if (in_polygon(&st->as))
        resolve_pending(c, st, st->normal);
}

/* ---- for the shapes of primitive_shapes.c ---------------------------- */

/* The assembly's steps, for the old-style polygons, rectangles, circles
 * and move/draw calls; the hot paths above call the static ones, which
 * the compiler inlines there. */
void igl_prim_start(struct igl_state *st, enum igl_primitive prim)
{
    start(st, prim);
}

void igl_prim_finish(struct igl_context *c, struct igl_window *w)
{
    finish_primitive(c, w);
}

void igl_prim_make_vertex(struct igl_context *c, struct igl_state *st,
                          const float obj[4], struct igl_vertex *v)
{
    make_vertex(c, st, obj, v);
}

void igl_prim_polygon_vertex(struct igl_context *c, struct igl_state *st,
                             const float obj[4])
{
    polygon_vertex(c, st, obj);
}

void igl_prim_emit_line(struct igl_context *c, struct igl_window *w,
                        const struct igl_vertex *a,
                        const struct igl_vertex *b)
{
    emit_line(c, w, a, b);
}

void igl_prim_emit_point(struct igl_context *c, struct igl_window *w,
                         const struct igl_vertex *v)
{
    emit_point(c, w, v);
}
