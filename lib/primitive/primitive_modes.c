/* SPDX-License-Identifier: MIT */
/*
 * primitive_modes.c - what the primitive stage does to a primitive
 * beside drawing it: user clip planes (clipplane(3G)), the polygon mode
 * (polymode(3G)) and the screen box (scrbox(3G), getscrbox(3G)); all
 * IRIS-4D calls the GL2 manual does not have.  primitive_emit.c clips
 * by the user planes; the draw sink (route/draw_sink.c) outlines
 * polygons and grows the screen box, which these calls set.
 */
#include "primitive.h"
#include "primitive_int.h"

#include <math.h>
#include <string.h>

#include "matrix.h"

/* ---- user clip planes --------------------------------------------------- */

/* clipplane(3G): CP_DEFINE takes the plane (a, b, c, d) - points with
 * ax + by + cz + dw >= 0 are kept - in the coordinates of the moment and
 * keeps it in eye space: transformed by the inverse of the ModelView
 * matrix then in effect, so later matrix calls do not move it.  CP_ON and
 * CP_OFF enable and disable a defined plane.  In MSINGLE the one matrix
 * plays ModelView (the planes are then in clip space). */
void clipplane(long index, long mode, const float params[])
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "clipplane");
    struct igl_user_clip *p;
    if (!w)
        return;
    if (index < 0 || index >= IGL_USER_CLIP_PLANES) {
        igl_warn(c, "clipplane", "plane %ld does not exist (0..%d; ignored)",
                 index, IGL_USER_CLIP_PLANES - 1);
        return;
    }
    p = &w->st.clipplanes[index];
    switch (mode) {
    case CP_DEFINE: {
        double inv[4][4];
        if (!params || !(isfinite(params[0]) && isfinite(params[1]) &&
                         isfinite(params[2]) && isfinite(params[3]))) {
            igl_warn(c, "clipplane", "CP_DEFINE needs four finite "
                     "parameters (ignored)");
            return;
        }
        if (igl_mat4_invert(inv, igl_matrix_modelview(&w->st.m)) < 0) {
            igl_warn(c, "clipplane", "the ModelView matrix is singular "
                     "(ignored)");
            return;
        }
        for (int i = 0; i < 4; i++)
            p->plane[i] = inv[i][0] * params[0] + inv[i][1] * params[1] +
                          inv[i][2] * params[2] + inv[i][3] * params[3];
        p->defined = 1;
        break;
    }
    case CP_ON:
        if (!p->defined) {
            igl_warn(c, "clipplane", "plane %ld is not defined (ignored)",
                     index);
            return;
        }
        p->on = 1;
        break;
    case CP_OFF:
        p->on = 0;
        break;
    default:
        igl_warn(c, "clipplane", "unknown mode %ld (ignored)", mode);
    }
}

/* The inverse of the projection the user planes go through, kept while
 * the projection stays as it is (a polygon's clipping then costs no
 * inversion); it is the same inverse recomputing would give, as it is
 * taken again from the same bits whenever any of them differ. */
static const double (*projection_inverse(struct igl_clip_inverse *ci,
                                         const struct igl_matrices *m))[4]
{
    if (!ci->valid || memcmp(ci->projection, m->projection,
                             sizeof ci->projection) != 0) {
        memcpy(ci->projection, m->projection, sizeof ci->projection);
        ci->invertible = igl_mat4_invert(ci->inverse,
                                         (const float (*)[4])m->projection)
                         >= 0;
        ci->valid = 1;
    }
    return ci->invertible ? (const double (*)[4])ci->inverse : NULL;
}

int igl_prim_user_planes(struct igl_context *c, const struct igl_state *st,
                         double planes[IGL_USER_CLIP_PLANES][4])
{
    static const double identity[4][4] = {
        { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 }
    };
    const double (*inv)[4];
    int n = 0;
    for (int k = 0; k < IGL_USER_CLIP_PLANES; k++)
        n += st->clipplanes[k].on;
    if (!n)
        return 0;
    /* From eye space to clip space: v_eye = v_clip P^-1, so the plane in
     * clip space is P^-1 times the eye-space plane. */
    if (st->m.mode == MSINGLE)
        inv = identity;
    else if (!(inv = projection_inverse(&c->work.clip_inverse, &st->m)))
        return -1;                      /* nothing can be drawn */
    n = 0;
    for (int k = 0; k < IGL_USER_CLIP_PLANES; k++) {
        const double *e = st->clipplanes[k].plane;
        if (!st->clipplanes[k].on)
            continue;
        for (int i = 0; i < 4; i++)
            planes[n][i] = inv[i][0] * e[0] + inv[i][1] * e[1] +
                           inv[i][2] * e[2] + inv[i][3] * e[3];
        n++;
    }
    return n;
}

static double distance(const double pl[4], const float p[4])
{
    return pl[0] * p[0] + pl[1] * p[1] + pl[2] * p[2] + pl[3] * p[3];
}

int igl_prim_user_point_kept(const double planes[][4], int np,
                             const float p[4])
{
    for (int k = 0; k < np; k++)
        if (!(distance(planes[k], p) >= 0))
            return 0;
    return 1;
}

static void lerp_vertex(struct igl_clip_vertex *out,
                        const struct igl_clip_vertex *a,
                        const struct igl_clip_vertex *b, double t, int nattr)
{
    for (int i = 0; i < 4; i++)
        out->p[i] = (float)(a->p[i] + t * (b->p[i] - a->p[i]));
    for (int i = 0; i < nattr; i++)
        out->a[i] = (float)(a->a[i] + t * (b->a[i] - a->a[i]));
}

/* Scratch slots beside primitive.c's two. */
enum { SLOT_USER_A = 2, SLOT_USER_B = 3 };

const struct igl_clip_vertex *
igl_prim_user_clip_polygon(struct igl_context *c, const double planes[][4],
                           int np, const struct igl_clip_vertex *in, long n,
                           int nattr, long *nout)
{
    for (int k = 0; k < np && n > 0; k++) {
        /* Sutherland-Hodgman: each edge adds at most two vertices. */
        struct igl_clip_vertex *out =
            igl_scratch(c, k % 2 ? SLOT_USER_B : SLOT_USER_A,
                        (size_t)(2 * n) * sizeof *out);
        long m = 0;
        if (!out)
            return NULL;
        for (long i = 0; i < n; i++) {
            const struct igl_clip_vertex *a = &in[(i + n - 1) % n], *b = &in[i];
            double da = distance(planes[k], a->p), db = distance(planes[k], b->p);
            if ((da >= 0) != (db >= 0))
                lerp_vertex(&out[m++], a, b, da / (da - db), nattr);
            if (db >= 0)
                out[m++] = *b;
        }
        in = out;
        n = m;
    }
    *nout = n;
    return in;
}

int igl_prim_user_clip_line(const double planes[][4], int np,
                            struct igl_clip_vertex *a,
                            struct igl_clip_vertex *b, int nattr)
{
    for (int k = 0; k < np; k++) {
        double da = distance(planes[k], a->p), db = distance(planes[k], b->p);
        struct igl_clip_vertex cut;
        if (!(da >= 0) && !(db >= 0))
            return 0;
        if (da >= 0 && db >= 0)
            continue;
        lerp_vertex(&cut, a, b, da / (da - db), nattr);
        if (da < 0)
            *a = cut;
        else
            *b = cut;
    }
    return 1;
}

/* ---- polymode ------------------------------------------------------------ */

/* polymode(3G) (IRIS-4D): PYM_FILL fills polygons, PYM_LINE and
 * PYM_LINE_FAST draw their edges as lines, PYM_POINT their vertices as
 * points, with the line width and style and the point size in effect.  PYM_HOLLOW
 * (the boundary pixels of the filled area) is drawn as PYM_LINE.  Lines
 * and points themselves are not affected. */
void igl_prim_polymode(struct igl_context *c, long mode)
{
    struct igl_window *w = igl_window_for(c, "polymode");
    if (!w)
        return;
    if (mode < PYM_FILL || mode > PYM_LINE_FAST) {
        igl_warn(c, "polymode", "unknown mode %ld (ignored)", mode);
        return;
    }
    w->st.polymode = (int)mode;
}

/* ---- the screen box -------------------------------------------------------- */

/* scrbox(3G) (IRIS-4D): SB_TRACK starts tracking the bounding box of the
 * points, lines and polygons drawn (and everything built of them),
 * SB_HOLD stops it, keeping the box, and SB_RESET empties the box.  The
 * box is in window pixels, clipped to the window; characters, pixel
 * writes and clears are not tracked. */
void scrbox(long arg)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "scrbox");
    if (!w)
        return;
    switch (arg) {
    case SB_RESET: w->st.scrbox_set = 0; break;
    case SB_TRACK: w->st.scrbox_mode = 1; break;
    case SB_HOLD: w->st.scrbox_mode = 0; break;
    default: igl_warn(c, "scrbox", "unknown argument %ld (ignored)", arg);
    }
}

/* getscrbox(3G): the box's left, right, bottom and top pixels; an empty
 * box (nothing drawn since SB_RESET) reads as 0, -1, 0, -1, right of
 * left and top below bottom. */
void (getscrbox)(long *left, long *right, long *bottom, long *top)
{
    struct igl_window *w = igl_window_for(igl_context(), "getscrbox");
    static const long empty[4] = { 0, -1, 0, -1 };
    const long *box = w && w->st.scrbox_set ? w->st.scrbox : empty;
    long *out[4] = { left, right, bottom, top };
    for (int k = 0; k < 4; k++)
        if (out[k])
            *out[k] = box[k];
}
