/* SPDX-License-Identifier: MIT */
/*
 * clip.c - the clipping stage.
 *
 * Clipping happens in homogeneous clip space, before the perspective
 * divide, so a polygon that crosses the eye plane - the thesis's
 * one-polygon ocean seen from a ship's bridge - keeps exactly its visible
 * part.  Sutherland-Hodgman runs plane by plane, after an outcode test
 * accepts or rejects most polygons whole.  A new vertex is always
 * computed from the inside end of an edge towards the outside end, so
 * two polygons sharing an edge get bit-identical clip points and the
 * shared edge stays watertight.  Attributes (colours) are interpolated
 * linearly in clip space, like the position.
 */
#include "clip.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"

#define NPLANES IGL_CLIP_PLANES
#define W_EPSILON IGL_CLIP_W_EPSILON

static double plane_distance(const float p[4], int plane)
{
    double w = p[3];
    switch (plane) {
    case 0: return w + p[0];
    case 1: return w - p[0];
    case 2: return w + p[1];
    case 3: return w - p[1];
    case 4: return w + p[2];
    case 5: return w - p[2];
    default: return w - W_EPSILON;
    }
}

/* Puts a new vertex exactly on the plane it was clipped to.  With huge
 * coordinates (1e30) the interpolation loses everything to cancellation;
 * the plane's own coordinate, at least, is then exact, so later planes
 * interpolate between small, accurate values. */
static void onto_plane(float p[4], int plane)
{
    switch (plane) {
    case 0: p[0] = -p[3]; break;
    case 1: p[0] = p[3]; break;
    case 2: p[1] = -p[3]; break;
    case 3: p[1] = p[3]; break;
    case 4: p[2] = -p[3]; break;
    case 5: p[2] = p[3]; break;
    default: p[3] = (float)W_EPSILON; break;
    }
}

static void interpolate(struct igl_clip_vertex *out,
                        const struct igl_clip_vertex *in,
                        const struct igl_clip_vertex *outside, double d_in,
                        double d_out, int nattr, int plane)
{
    double t = d_in / (d_in - d_out);
    for (int k = 0; k < 4; k++)
        out->p[k] = (float)(in->p[k] + t * ((double)outside->p[k] - in->p[k]));
    for (int k = 0; k < nattr; k++)
        out->a[k] = (float)(in->a[k] + t * ((double)outside->a[k] - in->a[k]));
    onto_plane(out->p, plane);
}

static int reserve(struct igl_clip_work *w, int i, long n)
{
    struct igl_clip_vertex *buf = igl_grow(w->buf[i], &w->cap[i], (size_t)n,
                                           sizeof *buf);
    if (!buf)
        return -1;
    w->buf[i] = buf;
    return 0;
}

/* One Sutherland-Hodgman pass; each input vertex yields at most two. */
static long clip_plane(const struct igl_clip_vertex *in, long n,
                       struct igl_clip_vertex *out, int plane, int nattr)
{
    long m = 0;
    const struct igl_clip_vertex *prev = &in[n - 1];
    double dprev = plane_distance(prev->p, plane);
    for (long i = 0; i < n; i++) {
        const struct igl_clip_vertex *cur = &in[i];
        double dcur = plane_distance(cur->p, plane);
        if (dcur >= 0) {
            if (dprev < 0)
                interpolate(&out[m++], cur, prev, dcur, dprev, nattr, plane);
            out[m++] = *cur;
        } else if (dprev >= 0) {
            interpolate(&out[m++], prev, cur, dprev, dcur, nattr, plane);
        }
        prev = cur;
        dprev = dcur;
    }
    return m;
}

const struct igl_clip_vertex *igl_clip_polygon(struct igl_clip_work *work,
                                               const struct igl_clip_vertex *in,
                                               long n, int nattr, long *nout)
{
    unsigned all_or = 0, all_and = ~0u;
    const struct igl_clip_vertex *src = in;
    int dst = 0;
    *nout = 0;
    for (long i = 0; i < n; i++) {
        unsigned code = igl_clip_outcode(in[i].p);
        if (code == (1u << NPLANES) - 1 &&
            !(isfinite(in[i].p[0]) && isfinite(in[i].p[1]) &&
              isfinite(in[i].p[2]) && isfinite(in[i].p[3])))
            return NULL;        /* NaN or infinity: drop the polygon */
        all_or |= code;
        all_and &= code;
    }
    if (n == 0 || all_and)
        return NULL;
    if (!all_or) {
        *nout = n;
        return in;
    }
    for (int plane = 0; plane < NPLANES && n > 0; plane++) {
        if (!(all_or & (1u << plane)))
            continue;
        if (reserve(work, dst, 2 * n) < 0)
            return NULL;
        n = clip_plane(src, n, work->buf[dst], plane, nattr);
        src = work->buf[dst];
        dst ^= 1;
    }
    *nout = n;
    return n >= 1 ? src : NULL;
}

/* The point at parameter t of segment a-b (u = 1 - t, computed on its
 * own so that neither loses precision), measured from whichever end is
 * nearer, then put exactly on the plane that cut the segment there. */
static void line_point(struct igl_clip_vertex *out,
                       const struct igl_clip_vertex *a,
                       const struct igl_clip_vertex *b, double t, double u,
                       int nattr, int plane)
{
    const struct igl_clip_vertex *from = t <= 0.5 ? a : b, *to = t <= 0.5 ? b : a;
    double f = t <= 0.5 ? t : u;
    *out = *from;
    for (int k = 0; k < 4; k++)
        out->p[k] = (float)(from->p[k] + f * ((double)to->p[k] - from->p[k]));
    for (int k = 0; k < nattr; k++)
        out->a[k] = (float)(from->a[k] + f * ((double)to->a[k] - from->a[k]));
    if (plane >= 0)
        onto_plane(out->p, plane);
}

/* Whether parameter (t, u = 1 - t) comes strictly before (t2, u2) along
 * the segment, judged by whichever of the two is accurate there. */
static int before(double t, double u, double t2, double u2)
{
    return (t <= 0.5 || t2 <= 0.5) ? t < t2 : u > u2;
}

int igl_clip_line(struct igl_clip_vertex *a, struct igl_clip_vertex *b,
                  int nattr)
{
    double t0 = 0, u0 = 1, t1 = 1, u1 = 0;
    int plane0 = -1, plane1 = -1;
    struct igl_clip_vertex na, nb;
    unsigned ca = igl_clip_outcode(a->p), cb = igl_clip_outcode(b->p);
    for (int k = 0; k < 4; k++)
        if (!isfinite(a->p[k]) || !isfinite(b->p[k]))
            return 0;
    if (ca & cb)
        return 0;
    if (!(ca | cb))
        return 1;
    /* Liang-Barsky in homogeneous coordinates.  An end outside a plane is
     * always cut to it, even when t rounds to 0 or 1 (a huge coordinate
     * at the other end). */
    for (int plane = 0; plane < NPLANES; plane++) {
        double da = plane_distance(a->p, plane), db = plane_distance(b->p, plane);
        if (da < 0 && db < 0)
            return 0;
        if (da < 0) {
            double t = da / (da - db), u = db / (db - da);
            if (!before(t, u, t0, u0) || plane0 < 0) {
                t0 = t;
                u0 = u;
                plane0 = plane;
            }
        } else if (db < 0) {
            double t = da / (da - db), u = db / (db - da);
            if (!before(t1, u1, t, u) || plane1 < 0) {
                t1 = t;
                u1 = u;
                plane1 = plane;
            }
        }
    }
    if (before(t1, u1, t0, u0))
        return 0;
    line_point(&na, a, b, t0, u0, nattr, plane0);
    line_point(&nb, a, b, t1, u1, nattr, plane1);
    *a = na;
    *b = nb;
    return 1;
}

void igl_clip_free(struct igl_clip_work *work)
{
    free(work->buf[0]);
    free(work->buf[1]);
    memset(work, 0, sizeof *work);
}
