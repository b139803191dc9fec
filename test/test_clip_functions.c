/* SPDX-License-Identifier: MIT */
/*
 * test_clip_functions.c - homogeneous clipping (docs/design.md, "Clipping"):
 * the near plane with colour and z interpolated at the clip points, polygons
 * fully outside each plane, w <= 0, the thesis's one-polygon ocean seen from
 * a bridge, shared edges that cross clip planes, and the clipper's own
 * functions igl_clip_polygon, igl_clip_line and igl_clip_outcode.
 *
 * Expected values are worked out from the projection by hand (in the
 * comments) or in double precision in the test, never read back from
 * the library.
 *
 * This program: the clipper's own functions igl_clip_polygon,
 * igl_clip_line and igl_clip_outcode.
 */
#include "clip.h"
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

/* ---- the clipper's functions ------------------------------------------------- */

static struct igl_clip_vertex cv(double x, double y, double z, double w,
                                 double a0)
{
    struct igl_clip_vertex v;
    memset(&v, 0, sizeof v);
    v.p[0] = (float)x;
    v.p[1] = (float)y;
    v.p[2] = (float)z;
    v.p[3] = (float)w;
    v.a[0] = (float)a0;
    v.a[1] = (float)(1 - a0);
    return v;
}

static int inside_volume(const struct igl_clip_vertex *v)
{
    double w = v->p[3], tol = 1e-5 * (fabs(w) + 1);
    for (int k = 0; k < 3; k++)
        if (v->p[k] > w + tol || v->p[k] < -w - tol)
            return 0;
    return w > 0;
}

static void clip_polygon_unit(void)
{
    struct igl_clip_work work;
    long n;
    const struct igl_clip_vertex *out;
    memset(&work, 0, sizeof work);
    {
        /* inside: returned as it is */
        struct igl_clip_vertex in[3] = { cv(0, 0, 0, 1, 0), cv(0.5, 0, 0, 1, 1),
                                         cv(0, 0.5, 0, 1, 0.5) };
        out = igl_clip_polygon(&work, in, 3, 2, &n);
        CHECK(out == in && n == 3, "an inside triangle is passed through");
    }
    {
        /* A(0,0) B(2,0) C(0,1), w = 1: x <= w cuts A-B at (1,0), attribute
         * 0.5, and B-C at (1,0.5), attribute 1 + 0.5 (0.25 - 1) = 0.625;
         * the order A, (1,0), (1,0.5), C is kept (up to rotation). */
        struct igl_clip_vertex in[3] = { cv(0, 0, 0, 1, 0), cv(2, 0, 0, 1, 1),
                                         cv(0, 1, 0, 1, 0.25) };
        const double want[4][3] = { { 0, 0, 0 }, { 1, 0, 0.5 },
                                    { 1, 0.5, 0.625 }, { 0, 1, 0.25 } };
        int start = -1, ok = 1;
        out = igl_clip_polygon(&work, in, 3, 2, &n);
        CHECK(out && n == 4, "one vertex beyond x = w: 4 vertices, got %ld",
              n);
        for (long i = 0; out && n == 4 && i < 4; i++)
            if (fabs(out[i].p[0]) < 1e-6 && fabs(out[i].p[1]) < 1e-6)
                start = (int)i;
        CHECK(start >= 0, "vertex A must survive");
        for (int k = 0; start >= 0 && k < 4; k++) {
            const struct igl_clip_vertex *v = &out[(start + k) % 4];
            ok &= fabs(v->p[0] - want[k][0]) < 1e-6 &&
                  fabs(v->p[1] - want[k][1]) < 1e-6 &&
                  fabs(v->p[3] - 1) < 1e-6 &&
                  fabs(v->a[0] - want[k][2]) < 1e-6 &&
                  fabs(v->a[1] - (1 - want[k][2])) < 1e-6;
        }
        CHECK(ok, "clipped vertices and attributes: A, (1,0) 0.5, (1,0.5) "
              "0.625, C");
    }
    {
        /* outside each of the seven planes */
        struct igl_clip_vertex in[7][3] = {
            { cv(-2, 0, 0, 1, 0), cv(-3, 0.5, 0, 1, 0), cv(-2, 0.7, 0, 1, 0) },
            { cv(2, 0, 0, 1, 0), cv(3, 0.5, 0, 1, 0), cv(2, 0.7, 0, 1, 0) },
            { cv(0, -2, 0, 1, 0), cv(0.5, -3, 0, 1, 0), cv(0.7, -2, 0, 1, 0) },
            { cv(0, 2, 0, 1, 0), cv(0.5, 3, 0, 1, 0), cv(0.7, 2, 0, 1, 0) },
            { cv(0, 0, -2, 1, 0), cv(0.5, 0, -3, 1, 0), cv(0.7, 0, -2, 1, 0) },
            { cv(0, 0, 2, 1, 0), cv(0.5, 0, 3, 1, 0), cv(0.7, 0, 2, 1, 0) },
            { cv(0, 0, 0, -1, 0), cv(0, 0, 0, 0, 0), cv(0, 0, 0, 1e-7, 0) },
        };
        for (int p = 0; p < 7; p++) {
            out = igl_clip_polygon(&work, in[p], 3, 2, &n);
            CHECK(n == 0, "outside plane %d: %ld vertices left", p, n);
        }
    }
    {
        /* NaN or infinity anywhere drops the polygon */
        struct igl_clip_vertex in[3] = { cv(0, 0, 0, 1, 0), cv(0.5, 0, 0, 1, 1),
                                         cv(0, 0.5, 0, 1, 0.5) };
        in[1].p[1] = NAN;
        out = igl_clip_polygon(&work, in, 3, 2, &n);
        CHECK(!out && n == 0, "NaN: dropped");
        in[1].p[1] = 0;
        in[2].p[3] = INFINITY;
        out = igl_clip_polygon(&work, in, 3, 2, &n);
        CHECK(!out && n == 0, "infinite w: dropped");
    }
    {
        /* crossing the eye plane: every result vertex has w > 0 and lies
         * inside the volume */
        struct igl_clip_vertex in[3] = { cv(0, 0, 0, 1, 0), cv(0.3, 0, 0, -1, 1),
                                         cv(0, 0.3, 0.2, 0.5, 0.5) };
        int ok = 1;
        out = igl_clip_polygon(&work, in, 3, 2, &n);
        CHECK(out && n >= 3, "crossing w = 0 leaves a polygon (%ld)", n);
        for (long i = 0; out && i < n; i++)
            ok &= inside_volume(&out[i]);
        CHECK(ok, "crossing w = 0: all vertices inside the volume");
    }
    igl_clip_free(&work);
}

/* Area of a 2-D polygon (x/w, y/w). */
static double ndc_area(const struct igl_clip_vertex *v, long n)
{
    double s = 0;
    for (long i = 0; i < n; i++) {
        long j = (i + 1) % n;
        double xi = v[i].p[0] / v[i].p[3], yi = v[i].p[1] / v[i].p[3];
        double xj = v[j].p[0] / v[j].p[3], yj = v[j].p[1] / v[j].p[3];
        s += xi * yj - xj * yi;
    }
    return s / 2;
}

static void clip_polygon_random(void)
{
    /* Random convex polygons (random points on an ellipse) clipped to
     * the square |x|, |y| <= w: every vertex inside, orientation kept,
     * and the area equal to that of polygon and square counted on a
     * 100 x 100 grid of sample points. */
    struct igl_clip_work work;
    fx_rng r;
    long outside = 0, area_bad = 0, flipped = 0;
    memset(&work, 0, sizeof work);
    fx_seed(&r, 22);
    for (int k = 0; k < 100; k++) {
        enum { MAXN = 12 };
        struct igl_clip_vertex in[MAXN];
        double ang[MAXN], px[MAXN], py[MAXN];
        int n = 3 + (int)fx_below(&r, MAXN - 3);
        double cx = fx_uniform(&r, -1.5, 1.5), cy = fx_uniform(&r, -1.5, 1.5);
        double rx = fx_uniform(&r, 0.2, 2), ry = fx_uniform(&r, 0.2, 2);
        double w = fx_uniform(&r, 0.5, 4);
        long m, hits = 0;
        const struct igl_clip_vertex *out;
        double a_ref, a_got;
        for (int i = 0; i < n; i++)
            ang[i] = fx_uniform(&r, 0, 2 * PI);
        for (int i = 1; i < n; i++)
            for (int j = i; j > 0 && ang[j - 1] > ang[j]; j--) {
                double t = ang[j];
                ang[j] = ang[j - 1];
                ang[j - 1] = t;
            }
        for (int i = 0; i < n; i++) {
            px[i] = cx + rx * cos(ang[i]);
            py[i] = cy + ry * sin(ang[i]);
            in[i] = cv(px[i] * w, py[i] * w, 0, w, 0);
        }
        out = igl_clip_polygon(&work, in, n, 2, &m);
        for (long i = 0; out && i < m; i++)
            outside += !inside_volume(&out[i]);
        for (int sy = 0; sy < 100; sy++)
            for (int sx = 0; sx < 100; sx++) {
                double x = -1 + (sx + 0.5) / 50, y = -1 + (sy + 0.5) / 50;
                int in_poly = 1;
                for (int i = 0; i < n && in_poly; i++) {
                    int j = (i + 1) % n;
                    in_poly = (px[j] - px[i]) * (y - py[i]) -
                                  (py[j] - py[i]) * (x - px[i]) >= 0;
                }
                hits += in_poly;
            }
        a_ref = hits * (2.0 / 100) * (2.0 / 100);
        a_got = out && m >= 3 ? ndc_area(out, m) : 0;
        if (a_got < -1e-9)
            flipped++;
        if (fabs(a_got - a_ref) > 0.05 + 0.02 * a_ref) {
            if (area_bad < 3)
                test_note("polygon %d: clipped area %.4f, sampled %.4f", k,
                          a_got, a_ref);
            area_bad++;
        }
    }
    CHECK(outside == 0, "%ld clipped vertices outside the volume", outside);
    CHECK(flipped == 0, "%ld clipped polygons changed orientation", flipped);
    CHECK(area_bad == 0, "%ld clipped polygons with the wrong area",
          area_bad);
    igl_clip_free(&work);
}

static void clip_shared_edge_bit_identical(void)
{
    /* Triangles (a, b, c) and (b, a, d) share a-b, which crosses x = w
     * and z = w; the clip points on it must be the same bits in both. */
    struct igl_clip_work w1, w2;
    fx_rng r;
    long bad = 0;
    memset(&w1, 0, sizeof w1);
    memset(&w2, 0, sizeof w2);
    fx_seed(&r, 23);
    for (int k = 0; k < 500; k++) {
        struct igl_clip_vertex a = cv(fx_uniform(&r, -0.9, 0.9),
                                      fx_uniform(&r, -0.9, 0.9),
                                      fx_uniform(&r, -0.9, 0.9), 1.0 + 1e-3 * k,
                                      fx_uniform(&r, 0, 1));
        /* b is outside x = w; in every other case far outside, where a
         * clip point computed from the outside end would be garbage */
        double far = k & 1 ? pow(10, fx_uniform(&r, 3, 25)) : 1;
        struct igl_clip_vertex b = cv(fx_uniform(&r, 1.3, 7.7) * far,
                                      fx_uniform(&r, -3, 3) * far,
                                      fx_uniform(&r, 1.1, 5.3) * far,
                                      fx_uniform(&r, 0.3, 1.9) * far,
                                      fx_uniform(&r, 0, 1));
        struct igl_clip_vertex c = cv(-0.3, 0.8, 0.1, 1, 0.3);
        struct igl_clip_vertex d = cv(0.2, -0.8, -0.2, 1, 0.7);
        struct igl_clip_vertex t1[3] = { a, b, c }, t2[3] = { b, a, d };
        long n1, n2, shared = 0;
        const struct igl_clip_vertex *o1 = igl_clip_polygon(&w1, t1, 3, 2, &n1);
        const struct igl_clip_vertex *o2 = igl_clip_polygon(&w2, t2, 3, 2, &n2);
        /* the new vertices of o1 on line a-b, found again in o2 */
        for (long i = 0; o1 && o2 && i < n1; i++) {
            const struct igl_clip_vertex *v = &o1[i];
            double ab[4], av[4], cr = 0, len = 0, avl = 0;
            if (!memcmp(v->p, a.p, sizeof a.p))
                continue;
            for (int q = 0; q < 4; q++) {
                ab[q] = (double)b.p[q] - a.p[q];
                av[q] = (double)v->p[q] - a.p[q];
            }
            /* distance of v from the line a-b (4-D) */
            {
                double t = 0, ll = 0;
                for (int q = 0; q < 4; q++) {
                    t += av[q] * ab[q];
                    ll += ab[q] * ab[q];
                }
                t /= ll;
                for (int q = 0; q < 4; q++) {
                    double e = av[q] - t * ab[q];
                    cr += e * e;
                    avl += av[q] * av[q];
                }
                len = ll;
            }
            /* on the line a-b: distance small against |v - a| (b may be
             * 1e25 away, so not against |b - a|), and between them */
            if (cr > 1e-10 * avl || avl > len)
                continue;
            shared++;
            if (!inside_volume(v)) {
                if (bad < 3)
                    test_note("case %d: clip point (%.9g %.9g %.9g %.9g) "
                              "outside the volume", k, v->p[0], v->p[1],
                              v->p[2], v->p[3]);
                bad++;
            }
            {
                int found = 0;
                for (long j = 0; j < n2 && !found; j++)
                    found = !memcmp(o2[j].p, v->p, sizeof v->p) &&
                            !memcmp(o2[j].a, v->a, 2 * sizeof v->a[0]);
                if (!found) {
                    if (bad < 3)
                        test_note("case %d: clip point (%.9g %.9g %.9g %.9g) "
                                  "of a-b not in the neighbour", k, v->p[0],
                                  v->p[1], v->p[2], v->p[3]);
                    bad++;
                }
            }
        }
        if (o1 && shared == 0) {
            test_note("case %d: no clip point on the shared edge", k);
            bad++;
        }
    }
    CHECK(bad == 0, "%ld shared-edge clip points differ", bad);
    igl_clip_free(&w1);
    igl_clip_free(&w2);
}

static void clip_big_polygon(void)
{
    /* a 10,000-vertex circle of radius 1.2 clipped to the square: inside,
     * and the area of circle and square: 4 - 4 * (corner pieces) */
    enum { N = 10000 };
    static struct igl_clip_vertex in[N];
    struct igl_clip_work work;
    const struct igl_clip_vertex *out;
    long m, outside = 0;
    double a, want;
    memset(&work, 0, sizeof work);
    for (int i = 0; i < N; i++) {
        double t = 2 * PI * i / N;
        in[i] = cv(1.2 * cos(t), 1.2 * sin(t), 0, 1, 0);
    }
    out = igl_clip_polygon(&work, in, N, 2, &m);
    for (long i = 0; out && i < m; i++)
        outside += !inside_volume(&out[i]);
    a = out ? ndc_area(out, m) : 0;
    /* square [-1,1]^2 minus the four corners outside the circle: each
     * corner piece is the part of [x0,1]^2 beyond r = 1.2, with
     * x0 = sqrt(1.2^2 - 1); integrate 1 - sqrt(r^2 - x^2) over [x0, 1]. */
    {
        double r = 1.2, x0 = sqrt(r * r - 1), s = 0;
        int steps = 100000;
        for (int i = 0; i < steps; i++) {
            double x = x0 + (1 - x0) * (i + 0.5) / steps;
            s += (1 - sqrt(r * r - x * x)) * (1 - x0) / steps;
        }
        want = 4 - 4 * s;
    }
    CHECK(out && m > 100, "clipped circle: %ld vertices", m);
    CHECK(outside == 0, "%ld vertices outside", outside);
    CHECK(fabs(a - want) < 1e-3, "clipped circle area %.6f, want %.6f", a,
          want);
    igl_clip_free(&work);
}

static void clip_line_unit(void)
{
    struct igl_clip_vertex a, b;
    /* inside: unchanged */
    a = cv(-0.5, 0.2, 0, 1, 0);
    b = cv(0.5, -0.2, 0.3, 1, 1);
    CHECK(igl_clip_line(&a, &b, 2) == 1 && a.p[0] == -0.5f && b.p[0] == 0.5f &&
              a.a[0] == 0 && b.a[0] == 1, "inside line unchanged");
    /* (0,0) -> (3,0): cut at x = 1, a third of the way: attribute 1/3 */
    a = cv(0, 0, 0, 1, 0);
    b = cv(3, 0, 0, 1, 1);
    CHECK(igl_clip_line(&a, &b, 2) == 1, "crossing x = w: kept");
    CHECK(fabs(b.p[0] - 1) < 1e-6 && fabs(b.a[0] - 1.0 / 3) < 1e-6 &&
              a.p[0] == 0 && a.a[0] == 0,
          "crossing x = w: end at (1,0) with 1/3, got (%g, %g)", b.p[0],
          b.a[0]);
    /* both ends cut: (-3,0) -> (3,0) keeps (-1,0) .. (1,0) */
    a = cv(-3, 0, 0, 1, 0);
    b = cv(3, 0, 0, 1, 1);
    CHECK(igl_clip_line(&a, &b, 2) == 1 && fabs(a.p[0] + 1) < 1e-6 &&
              fabs(b.p[0] - 1) < 1e-6 && fabs(a.a[0] - 1.0 / 3) < 1e-6 &&
              fabs(b.a[0] - 2.0 / 3) < 1e-6, "both ends cut");
    /* outside */
    a = cv(2, 0, 0, 1, 0);
    b = cv(3, 1, 0, 1, 1);
    CHECK(igl_clip_line(&a, &b, 2) == 0, "outside x = w: dropped");
    /* passing outside the corner (-1, 1): no single plane rejects it */
    a = cv(-2, 0.5, 0, 1, 0);
    b = cv(0.5, 3, 0, 1, 1);
    CHECK(igl_clip_line(&a, &b, 2) == 0, "past the corner: dropped");
    /* one end behind the eye */
    a = cv(0, 0, 0, 1, 0);
    b = cv(0, 0, 0, -1, 1);
    CHECK(igl_clip_line(&a, &b, 2) == 1 && b.p[3] > 0 && inside_volume(&b),
          "crossing w = 0: the new end is in front (w %g)", b.p[3]);
    a = cv(0, 0, 0, -1, 0);
    b = cv(0.1, 0, 0, -2, 1);
    CHECK(igl_clip_line(&a, &b, 2) == 0, "both ends behind the eye: dropped");
    a = cv(0, 0, 0, 1, 0);
    b = cv(NAN, 0, 0, 1, 1);
    CHECK(igl_clip_line(&a, &b, 2) == 0, "NaN: dropped");
    a = cv(0, 0, 0, 1, 0);
    b = cv(INFINITY, 0, 0, 1, 1);
    CHECK(igl_clip_line(&a, &b, 2) == 0, "infinity: dropped");
}

/* A vertex with a huge w next to one behind the eye: the clip point
 * must still satisfy w >= epsilon and |x|, |y|, |z| <= w.  (The line
 * case feeds emit_line a w of 0; the division gives NaN window
 * coordinates and igl_raster_line then never returns - see the
 * report.)  The exact cut is at w = 1e-5, x = y = z = 0. */
static void clip_huge_w(void)
{
    struct igl_clip_work work;
    struct igl_clip_vertex a, b;
    const struct igl_clip_vertex *out;
    long n, outside = 0;
    const double ws[] = { 1e10, 1e16, 1e17, 1e25, 1e30 };
    memset(&work, 0, sizeof work);
    for (int k = 0; k < 5; k++) {
        a = cv(0, 0, 0, ws[k], 0);
        b = cv(0, 0, 0, -1, 1);
        CHECK(igl_clip_line(&a, &b, 2) == 1, "w %g: the line keeps its front "
              "part", ws[k]);
        CHECK(inside_volume(&a) && inside_volume(&b) && b.p[3] < 1,
              "line from w = %g to w = -1: cut end (%g %g %g %g) must lie "
              "at w ~ 1e-5", ws[k], b.p[0], b.p[1], b.p[2], b.p[3]);
    }
    for (int k = 0; k < 5; k++) {
        struct igl_clip_vertex in[3] = { cv(0, 0, 0, ws[k], 0),
                                         cv(0.5, 0, 0, -1, 1),
                                         cv(0, 0.5, 0, -1, 1) };
        out = igl_clip_polygon(&work, in, 3, 2, &n);
        for (long i = 0; out && i < n; i++)
            if (!inside_volume(&out[i])) {
                if (outside < 3)
                    test_note("w %g: clipped vertex (%g %g %g %g) outside "
                              "the volume", ws[k], out[i].p[0], out[i].p[1],
                              out[i].p[2], out[i].p[3]);
                outside++;
            }
    }
    CHECK(outside == 0, "%ld polygon clip vertices outside the volume",
          outside);
    igl_clip_free(&work);
}

/* Lines and triangles between extreme points, through the default
 * ortho2 of a 64 x 48 window: whatever is kept must lie inside the view
 * volume (a kept end far outside it makes the line rasterizer walk up
 * to 2e9 steps - a hang - and a polygon vertex outside it is drawn in
 * the wrong place). */
static void clip_extreme_inside(void)
{
    const float vals[] = { 0, 10, -10, 63, 1e30f, -1e30f, 1e9f, -1e9f,
                           1e-30f, 47.5f, 3e38f, -3e38f };
    enum { NV = sizeof vals / sizeof vals[0] };
    struct igl_clip_work work;
    long bad = 0, kept = 0;
    memset(&work, 0, sizeof work);
    for (int i = 0; i < NV * NV * NV * NV; i++) {
        float x0 = vals[i % NV], y0 = vals[i / NV % NV];
        float x1 = vals[i / NV / NV % NV], y1 = vals[i / NV / NV / NV];
        /* ortho2(-0.5, 63.5, -0.5, 47.5) in float, as the library has it */
        struct igl_clip_vertex a = cv(x0 * (2.0f / 64) - 63.0f / 64,
                                      y0 * (2.0f / 48) - 47.0f / 48, 0, 1, 0);
        struct igl_clip_vertex b = cv(x1 * (2.0f / 64) - 63.0f / 64,
                                      y1 * (2.0f / 48) - 47.0f / 48, 0, 1, 1);
        struct igl_clip_vertex c = cv(0.1, -0.2, 0, 1, 0.5);
        struct igl_clip_vertex tri[3] = { a, b, c };
        const struct igl_clip_vertex *out;
        long n;
        if (igl_clip_line(&a, &b, 2)) {
            kept++;
            if (!inside_volume(&a) || !inside_volume(&b)) {
                if (bad < 4)
                    test_note("line (%g,%g)-(%g,%g) kept (%g %g %g)-(%g %g "
                              "%g), outside the volume", x0, y0, x1, y1,
                              a.p[0], a.p[1], a.p[3], b.p[0], b.p[1], b.p[3]);
                bad++;
            }
        }
        out = igl_clip_polygon(&work, tri, 3, 2, &n);
        for (long k = 0; out && k < n; k++)
            if (!inside_volume(&out[k])) {
                if (bad < 4)
                    test_note("triangle (%g,%g) (%g,%g) (0.1,-0.2): vertex "
                              "(%g %g %g) outside the volume", x0, y0, x1, y1,
                              out[k].p[0], out[k].p[1], out[k].p[3]);
                bad++;
                break;
            }
    }
    CHECK(kept > 100, "test setup: %ld lines kept", kept);
    CHECK(bad == 0, "%ld clipped lines or triangles reach outside the view "
          "volume", bad);
    igl_clip_free(&work);
}

static void clip_outcodes(void)
{
    const float inside[4] = { 0.5f, -0.5f, 0.9f, 1 };
    const float left[4] = { -2, 0, 0, 1 };
    const float right_top[4] = { 2, 2, 0, 1 };
    const float behind[4] = { 0, 0, 0, -1 };
    const float nan[4] = { NAN, 0, 0, 1 };
    unsigned cr = igl_clip_outcode(right_top);
    CHECK(igl_clip_outcode(inside) == 0, "inside: no bits");
    CHECK(igl_clip_outcode(left) != 0 &&
              (igl_clip_outcode(left) & igl_clip_outcode(right_top)) == 0,
          "left and right-top share no plane");
    CHECK(cr != 0 && (cr & (cr - 1)) != 0, "right-top: two bits (%#x)", cr);
    CHECK(igl_clip_outcode(behind) != 0, "w < 0: outside");
    CHECK(igl_clip_outcode(nan) == 0x7f, "NaN: outside every plane (%#x)",
          igl_clip_outcode(nan));
}

/* Every outcode bit against the plane distances worked out here in
 * double (w + x < 0 for -x, ..., w < 1e-5 for the eye plane; anything
 * non-finite outside all), and the inside test against "no bit", over
 * every combination of edge values: exact plane hits, signed zeros,
 * subnormals, the eye epsilon and its neighbours, the float range's
 * ends, infinities and NaN. */
static void clip_outcode_edges(void)
{
    const float vals[] = { 0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.75f, 1e-5f,
                           nextafterf(1e-5f, 0), nextafterf(1e-5f, 1),
                           1e-45f, -1e-45f, 3e38f, -FLT_MAX, INFINITY,
                           -INFINITY, NAN };
    const int nv = (int)(sizeof vals / sizeof vals[0]);
    long wrong = 0, wrong_inside = 0, inside = 0;
    for (int a = 0; a < nv; a++)
        for (int b = 0; b < nv; b++)
            for (int c = 0; c < nv; c++)
                for (int d = 0; d < nv; d++) {
                    float p[4] = { vals[a], vals[b], vals[c], vals[d] };
                    double x = p[0], y = p[1], z = p[2], w = p[3];
                    unsigned want = 0;
                    if (!isfinite(x) || !isfinite(y) || !isfinite(z) ||
                        !isfinite(w))
                        want = 0x7f;
                    else
                        want = (w + x < 0) | (w - x < 0) << 1 |
                               (w + y < 0) << 2 | (w - y < 0) << 3 |
                               (w + z < 0) << 4 | (w - z < 0) << 5 |
                               (w - 1e-5 < 0) << 6;
                    wrong += igl_clip_outcode(p) != want;
                    wrong_inside += igl_clip_inside(p) != (want == 0);
                    inside += want == 0;
                }
    CHECK(wrong == 0, "%ld outcodes differ from the double planes", wrong);
    CHECK(wrong_inside == 0, "%ld inside tests differ from no outcode bit",
          wrong_inside);
    CHECK(inside > 100, "test setup: only %ld points inside", inside);
}

int main(void)
{
    TEST_RUN(clip_polygon_unit);
    TEST_RUN(clip_polygon_random);
    TEST_RUN(clip_shared_edge_bit_identical);
    TEST_RUN(clip_big_polygon);
    TEST_RUN(clip_line_unit);
    TEST_RUN(clip_huge_w);
    TEST_RUN(clip_extreme_inside);
    TEST_RUN(clip_outcodes);
    TEST_RUN(clip_outcode_edges);
    return test_finish();
}
