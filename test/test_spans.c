/* SPDX-License-Identifier: MIT */
/*
 * test_spans.c - the per-pixel tests of every span loop against their
 * man pages' formulas, on spans short and long enough to take each code
 * path (1, 2, 3 pixels: scalar only; 4, 5, 8: the four-pixel vector
 * steps and their tails).
 *
 *  - zfunction(3G): each of the eight functions, with the stored depth
 *    below, equal to and above the incoming one along the span, through
 *    the flat and the Gouraud loops, plain (the fast loops) and blended
 *    (the general loop).
 *  - blendfunction(3G): every source x destination factor pair the 4D
 *    takes, against result = src * sfactor + dst * dfactor per channel,
 *    factors in 0..1 (BF_SA = source alpha / 255, BF_MDC = 1 - dst
 *    colour, ...), rounded to the nearest value and clamped to 255.
 *
 * The expected values are computed here from the formulas; the stored
 * colours and depths are written straight into the framebuffer.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#define W 16
#define H 4
#define ROW 1
#define X0 3
#define BG 0x00102030u

static irisgl_framebuffer fb(void)
{
    irisgl_framebuffer f;

    memset(&f, 0, sizeof f);
    irisgl_get_framebuffer(&f);
    return f;
}

static void setup(void)
{
    fx_window(W, H, 0);
    ortho(-0.5f, W - 0.5f, -0.5f, H - 0.5f, -1.0f, 1.0f);
}

/* A span of n pixels on row ROW from X0, at depth 0, red ramping from 200
 * (Gouraud) or flat red 200. */
static void draw_span(int n, int gouraud)
{
    float v[4][3] = {{X0 - 0.5f, ROW - 0.5f, 0}, {X0 + n - 0.5f, ROW - 0.5f, 0},
                     {X0 + n - 0.5f, ROW + 0.5f, 0}, {X0 - 0.5f, ROW + 0.5f, 0}};
    float c0[3] = {200 / 255.0f, 0, 0}, c1[3] = {240 / 255.0f, 0, 0};

    shademodel(gouraud ? GOURAUD : FLAT);
    bgnpolygon();
    for (int i = 0; i < 4; i++) {
        c3f(i == 1 || i == 2 ? c1 : c0);
        v3f(v[i]);
    }
    endpolygon();
}

/* The z the span's pixels get (read back from a ZF_ALWAYS draw). */
static int incoming_z(int n, int gouraud)
{
    irisgl_framebuffer f;

    zfunction(ZF_ALWAYS);
    czclear(BG, getgdesc(GD_ZMAX));
    draw_span(n, gouraud);
    f = fb();                   /* the pointers show drawing after a sync */
    return f.z[ROW * W + X0];
}

static void zfunction_on_every_span_loop(void)
{
    static const int lengths[] = {1, 2, 3, 4, 5, 8};
    int bad = 0, cases = 0;

    setup();
    zbuffer(TRUE);
    for (int path = 0; path < 2; path++)
        for (int gouraud = 0; gouraud < 2; gouraud++)
            for (size_t li = 0; li < sizeof lengths / sizeof *lengths; li++)
                for (long func = ZF_NEVER; func <= ZF_ALWAYS; func++) {
                    int n = lengths[li], zin;
                    irisgl_framebuffer f;

                    blendfunction(BF_ONE, BF_ZERO);
                    zin = incoming_z(n, gouraud);
                    f = fb();
                    for (int i = 0; i < W * H; i++) {
                        f.front[i] = BG;
                        /* below, equal, above, in turn along the row */
                        f.z[i] = zin + (i % 3) - 1;
                    }
                    /* BF_SA/BF_MSA with opaque colours is the plain
                     * result, but through the general loop. */
                    if (path)
                        blendfunction(BF_SA, BF_MSA);
                    zfunction(func);
                    draw_span(n, gouraud);
                    f = fb();   /* the pointers show drawing after a sync */
                    for (int x = 0; x < W; x++) {
                        int i = ROW * W + x, stored = zin + (i % 3) - 1;
                        int inside = x >= X0 && x < X0 + n;
                        int want = inside && fx_zpasses(func, zin, stored);
                        int drawn = f.front[i] != BG;
                        int want_z = want ? zin : stored;
                        if (drawn != want || f.z[i] != want_z) {
                            if (bad++ < 8)
                                test_note("%s %s n=%d zfunction %ld pixel "
                                          "%d: drawn %d (want %d), z %d "
                                          "(want %d)",
                                          path ? "blended" : "plain",
                                          gouraud ? "gouraud" : "flat", n,
                                          func, x, drawn, want, f.z[i],
                                          want_z);
                        }
                    }
                    cases++;
                }
    CHECK(bad == 0, "%d wrong pixels over %d spans", bad, cases);
    zfunction(ZF_LEQUAL);
    blendfunction(BF_ONE, BF_ZERO);
}

/* 0..255 factor of blendfunction(3G) for channel values s, d (0..255)
 * and alphas sa, da. */
static double factor(long f, int src_side, int s, int d, int sa, int da)
{
    switch (f) {
    case BF_ZERO: return 0;
    case BF_ONE: return 1;
    case BF_DC: return (src_side ? d : s) / 255.0;   /* BF_SC on the dst side */
    case BF_MDC: return 1 - (src_side ? d : s) / 255.0;
    case BF_SA: return sa / 255.0;
    case BF_MSA: return 1 - sa / 255.0;
    case BF_DA: return da / 255.0;
    case BF_MDA: return 1 - da / 255.0;
    }
    return -1;
}

static unsigned expected_blend(long sf, long df, unsigned src, unsigned dst)
{
    int sa = (int)(src >> 24), da = (int)(dst >> 24);
    unsigned out = 0;

    for (int shift = 0; shift < 32; shift += 8) {
        int s = (int)(src >> shift & 0xff), d = (int)(dst >> shift & 0xff);
        double v = s * factor(sf, 1, s, d, sa, da) +
                   d * factor(df, 0, s, d, sa, da);
        int iv = (int)(v + 0.5);
        out |= (unsigned)(iv > 255 ? 255 : iv) << shift;
    }
    return out;
}

/* Exact: (s sf + d df) / 255 is never within 0.5/255 of a half, so
 * rounding it to the nearest integer has one answer. */
static int close_enough(unsigned a, unsigned b)
{
    return a == b;
}

static void blend_factors_every_pair(void)
{
    static const long src_f[] = {BF_ZERO, BF_ONE, BF_DC, BF_MDC,
                                 BF_SA, BF_MSA, BF_DA, BF_MDA};
    static const long dst_f[] = {BF_ZERO, BF_ONE, BF_SC, BF_MSC,
                                 BF_SA, BF_MSA, BF_DA, BF_MDA};
    /* 0xAABBGGRR: colours and alphas all different, so that each factor
     * gives its own result */
    static const unsigned pairs[][2] = {
        {0x4d1e64c8u, 0xb4fa963cu},
        {0xe60a80f0u, 0x3378200au},
    };
    int bad = 0;

    setup();
    zbuffer(FALSE);
    shademodel(FLAT);
    for (size_t a = 0; a < 8; a++)
        for (size_t b = 0; b < 8; b++)
            for (size_t p = 0; p < 2; p++) {
                unsigned src = pairs[p][0], dst = pairs[p][1], want, got;
                irisgl_framebuffer f = fb();
                for (int i = 0; i < W * H; i++)
                    f.front[i] = dst;
                blendfunction(src_f[a], dst_f[b]);
                cpack(src);
                /* 1 pixel (the scalar path) and 8 (the vector path) */
                rectfi(X0, ROW, X0, ROW);
                rectfi(X0 + 2, ROW + 1, X0 + 9, ROW + 1);
                blendfunction(BF_ONE, BF_ZERO);
                f = fb();       /* the pointers show drawing after a sync */
                want = expected_blend(src_f[a], dst_f[b], src, dst);
                for (int k = 0; k < 9; k++) {
                    int x = k == 0 ? X0 : X0 + 1 + k, y = k == 0 ? ROW : ROW + 1;
                    got = f.front[y * W + x];
                    if (!close_enough(got, want) && bad++ < 8)
                        test_note("blendfunction(%ld, %ld) src %08x dst %08x "
                                  "pixel (%d,%d): %08x, want %08x", src_f[a],
                                  dst_f[b], src, dst, x, y, got, want);
                }
                CHECK(f.front[ROW * W + X0 + 1] == dst,
                      "a pixel beside the spans changed");
            }
    CHECK(bad == 0, "%d wrong blended pixels", bad);
}

int main(void)
{
    TEST_RUN(zfunction_on_every_span_loop);
    TEST_RUN(blend_factors_every_pair);
    return test_finish();
}
