/* SPDX-License-Identifier: MIT */
/*
 * user_clip.c - clipping by the user clip planes (clipplane(3G),
 * defined in primitive_modes.c): the enabled planes taken from eye space
 * to clip space through the projection's inverse, and polygons, segments
 * and points clipped by them after the view volume.  primitive_emit.c
 * calls it for every primitive while a plane is on.
 */
#include "primitive.h"
#include "primitive_int.h"

#include <string.h>

#include "matrix.h"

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
