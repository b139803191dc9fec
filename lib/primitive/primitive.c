/* SPDX-License-Identifier: MIT */
/*
 * primitive.c - the vertex and primitive stage.
 *
 * Each vertex is transformed to clip space and coloured: lit from the
 * current normal when lighting is on and a normal (not a colour) was the
 * last attribute sent (lmcolor(3G)), else given the current colour.
 * Vertices are assembled into IRIS GL's primitives: polygons (new and old
 * style), triangle meshes with swaptmesh, quadrilateral strips, lines,
 * closed lines and points.  Finished primitives go on to
 * primitive_emit.c (clipping, the viewport, facing, the sink).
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

#include "light.h"
#include "matrix.h"

/* ---- vertices -------------------------------------------------------- */

static void light_with(struct igl_context *c, struct igl_state *st,
                       struct igl_vertex *v, const float normal[3])
{
    float n[3];
    igl_normal_to_eye((const float (*)[3])st->m.normal_matrix, normal, n);
    igl_light_vertex(c, st, v->eye, n, v->front, v->back);
    v->light = IGL_VERTEX_LIT;
}

/* Lighting left for the drawing threads (light.h): a polygon vertex
 * keeps its normal and is lit when its polygon is drawn, its normal
 * taken to eye space with the polygon's normal matrix (as->unlit_nm). */
static void leave_unlit(struct igl_vertex *v, const float normal[3])
{
    memcpy(v->normal, normal, sizeof v->normal);
    v->light = IGL_VERTEX_UNLIT;
}

/* Lights the unlit ones of vertices v[0..n-1], their normals taken to
 * eye space with nm, from the setups as they were built when they were
 * made. */
static void light_unlit(const struct igl_state *st, struct igl_vertex *v,
                        long n, const float nm[3][3])
{
    for (long i = 0; i < n; i++)
        if (v[i].light == IGL_VERTEX_UNLIT) {
            float en[3];
            igl_normal_to_eye(nm, v[i].normal, en);
            igl_light_vertex_as_built(st, v[i].eye, en, v[i].front,
                                      v[i].back);
            v[i].light = IGL_VERTEX_LIT;
        }
}

/* hold_lighting's way when the setups are stale or the normal matrix
 * changed. */
static void rebuild_lighting(struct igl_context *c, struct igl_state *st)
{
    if (st->as.unlit) {
        light_unlit(st, st->as.verts, st->as.count,
                    (const float (*)[3])st->as.unlit_nm);
        st->as.unlit = 0;
    }
    igl_light_build(c, st);
}

/* Before a vertex of a polygon whose vertices may be left unlit is lit
 * or left (its matrices up to date): the setups are built, and when a
 * binding or definition since the last vertex made them stale, or the
 * ModelView changed, the vertices left unlit are lit first, as they
 * would have been (lmbind, lmdef, an lmcolor colour or a matrix call
 * between a polygon's vertices).  The normal matrix the next ones go
 * with is then the current one. */
static inline void hold_lighting(struct igl_context *c, struct igl_state *st)
{
    struct igl_assembly *as = &st->as;
    if (!igl_light_built(st) ||
        (as->unlit && as->unlit_nm_updates != st->m.updates &&
         memcmp(as->unlit_nm, st->m.normal_matrix,
                sizeof as->unlit_nm) != 0))
        rebuild_lighting(c, st);
    if (!as->unlit || as->unlit_nm_updates != st->m.updates) {
        memcpy(as->unlit_nm, st->m.normal_matrix, sizeof as->unlit_nm);
        as->unlit_nm_updates = st->m.updates;
    }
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
static void eye_point(const struct igl_state *st, float x, float y, float z,
                      float w, float eye[3])
{
    float e[4];
    igl_mat4_apply_xyzw(igl_matrix_modelview(&st->m), x, y, z, w, e);
    for (int k = 0; k < 3; k++)
        eye[k] = e[3] != 0.0f && e[3] != 1.0f ? e[k] / e[3] : e[k];
}

/* Transforms and colours one vertex.  A polygon vertex without a normal of
 * its own is left pending until its normal is known (and keeps its eye
 * point for then, whatever lighting is bound by that time). */
static void make_vertex(struct igl_context *c, struct igl_state *st,
                        float x, float y, float z, float w,
                        struct igl_vertex *v)
{
    if (st->m.dirty)
        igl_matrix_update(&st->m);
    igl_mat4_apply_xyzw((const float (*)[4])st->m.object_to_clip, x, y, z, w,
                        v->clip);
    v->light = IGL_VERTEX_LIT;
    if (st->last_attribute == IGL_LAST_NORMAL && igl_light_enabled(st) &&
        lit_in_rgb(c, st)) {
        int pending = in_polygon(&st->as) && !st->as.normal_since_vertex;
        if (st->as.light_later) {
            hold_lighting(c, st);
            if (pending || igl_light_built_needs_eye(st))
                eye_point(st, x, y, z, w, v->eye);
            if (pending)
                v->light = IGL_VERTEX_PENDING;
            else
                leave_unlit(v, st->normal);
        } else {
            if (pending || igl_light_needs_eye(c, st))
                eye_point(st, x, y, z, w, v->eye);
            if (pending)
                v->light = IGL_VERTEX_PENDING;
            else
                light_with(c, st, v, st->normal);
        }
    } else {
        memcpy(v->front, st->color, sizeof v->front);
        memcpy(v->back, st->color, sizeof v->back);
    }
    st->as.normal_since_vertex = 0;
}

/* Lights the polygon's pending vertices with normal n, or leaves them
 * unlit with it.  They all came after the last normal, so only vertices
 * from pending_from on can be pending: each vertex is looked at once.
 * When lighting reads no eye points, a vertex's colour depends only on n
 * and the state, so the first one lit gives the colour of the others
 * (one surface normal before a polygon's vertices); on the drawing
 * threads, a vertex with the normal of the one before it does the same
 * (setup.c). */
static void light_pending(struct igl_context *c, struct igl_state *st,
                          const float n[3])
{
    struct igl_vertex *first = NULL;
    int later = st->as.light_later, alike;
    if (later)
        hold_lighting(c, st);
    alike = !later && !igl_light_needs_eye(c, st);
    for (long i = st->as.pending_from; i < st->as.count; i++) {
        struct igl_vertex *v = &st->as.verts[i];
        if (v->light != IGL_VERTEX_PENDING)
            continue;
        if (later) {
            leave_unlit(v, n);
            st->as.unlit++;
        } else if (first && alike) {
            memcpy(v->front, first->front, sizeof v->front);
            memcpy(v->back, first->back, sizeof v->back);
            v->light = IGL_VERTEX_LIT;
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
                           float x, float y, float z, float w)
{
    struct igl_assembly *as = &st->as;
    struct igl_vertex made, *v;
    /* Made before the list grows: lighting may warn, and a warning
     * handler that adds vertices would move the list under a vertex made
     * in place (the re-entry rule, docs/design.md). */
    make_vertex(c, st, x, y, z, w, &made);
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
    if (v->light != IGL_VERTEX_PENDING && as->pending_from == as->count)
        as->pending_from++;
    as->unlit += v->light == IGL_VERTEX_UNLIT;
    as->count++;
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
    st->as.light_later = 0;
    st->as.unlit = 0;
}

/* Ends the open primitive, drawing what it still holds. */
static void finish_primitive(struct igl_context *c, struct igl_window *w)
{
    struct igl_state *st = &w->st;
    struct igl_assembly *as = &st->as;
    if (in_polygon(as)) {
        struct igl_vertex *verts;
        size_t cap;
        long count, unlit;
        float nm[3][3];
        int old_style = as->prim == IGL_PRIM_OLDPOLYGON;
        resolve_pending(c, st, st->normal);
        /* The list is taken from the assembly while it is drawn: a warning
         * handler that starts another primitive gets a list of its own
         * instead of moving this one under the drawing (the re-entry
         * rule, docs/design.md). */
        verts = as->verts;
        cap = as->cap;
        count = as->count;
        unlit = as->unlit;
        if (unlit)
            memcpy(nm, as->unlit_nm, sizeof nm);
        as->verts = NULL;
        as->cap = 0;
        as->prim = IGL_PRIM_NONE;
        as->count = 0;
        as->pending_from = 0;
        as->light_later = 0;
        as->unlit = 0;
        /* A trailing normal belonged to this polygon (Figure 4.4). */
        as->normal_since_vertex = 0;
        /* Its vertices are lit on the drawing threads when all were left
         * unlit and it goes there, else here now. */
        if (count > 0 &&
            !(unlit == count &&
              igl_prim_emit_unlit_polygon(c, w, verts, count, count - 1,
                                          (const float (*)[3])nm))) {
            if (unlit)
                light_unlit(st, verts, count, (const float (*)[3])nm);
            igl_prim_emit_polygon(c, w, verts, count, count - 1, old_style);
        }
        if (!as->verts) {
            as->verts = verts;
            as->cap = cap;
        } else {
            free(verts);
        }
        return;
    }
    if (as->prim == IGL_PRIM_CLOSEDLINE && as->emitted > 1)
        igl_prim_emit_line(c, w, &as->line_prev, &as->line_first);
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
    if (prim == IGL_PRIM_POLYGON)
        w->st.as.light_later = igl_prim_threads_take_polygons(c);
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
    igl_prim_emit_polygon(c, w, tri, 3, as->tmesh_parity ? 0 : 2, 0);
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
        igl_prim_emit_polygon(c, w, q, 4, 2, 0);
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
        igl_prim_emit_line(c, w, &as->line_prev, v);
    as->line_prev = *v;
    as->emitted++;
}

void igl_prim_vertex(struct igl_context *c, float x, float y, float z,
                     float wc)
{
    struct igl_window *w = igl_window_for(c, "v3f");
    struct igl_vertex v;
    if (!w)
        return;
    if (w->st.as.prim == IGL_PRIM_NONE) {
        igl_warn(c, "v3f", "vertex outside bgnpolygon, bgntmesh, bgnqstrip, "
                 "bgnline, bgnclosedline or bgnpoint (ignored)");
        return;
    }
    if (in_polygon(&w->st.as)) {
        polygon_vertex(c, &w->st, x, y, z, wc);
        return;
    }
    make_vertex(c, &w->st, x, y, z, wc, &v);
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
        igl_prim_emit_point(c, w, &v);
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
    make_vertex(c, st, obj[0], obj[1], obj[2], obj[3], v);
}

void igl_prim_polygon_vertex(struct igl_context *c, struct igl_state *st,
                             float x, float y, float z, float w)
{
    polygon_vertex(c, st, x, y, z, w);
}
