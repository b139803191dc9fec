/* SPDX-License-Identifier: MIT */
/*
 * pixtest.c - see pixtest.h.
 */
#include "pixtest.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"
#include "harness.h"
#include "irisgl.h"

/* ---- PRNG --------------------------------------------------------------- */

void pt_seed(pt_rng *r, uint64_t seed)
{
    r->s = seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull;
    if (!r->s)
        r->s = 1;
}

uint64_t pt_next(pt_rng *r)
{
    uint64_t x = r->s;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    r->s = x;
    return x * 0x2545F4914F6CDD1Dull;
}

long pt_below(pt_rng *r, long n)
{
    return n > 0 ? (long)(pt_next(r) % (uint64_t)n) : 0;
}

double pt_uniform(pt_rng *r, double lo, double hi)
{
    double u = (double)(pt_next(r) >> 11) / 9007199254740992.0;
    return lo + (hi - lo) * u;
}

/* ---- windows ------------------------------------------------------------ */

long pt_window(int w, int h, int dbl)
{
    long gid;
    prefsize(w, h);
    gid = winopen("pixtest");
    RGBmode();
    if (dbl)
        doublebuffer();
    else
        singlebuffer();
    gconfig();
    return gid;
}

static irisgl_framebuffer current_fb(void)
{
    irisgl_framebuffer fb;
    memset(&fb, 0, sizeof fb);
    irisgl_get_framebuffer(&fb);
    return fb;
}

unsigned *pt_pixels(void)
{
    irisgl_framebuffer fb = current_fb();
    /* Drawing goes to the back buffer of a double-buffered window unless
     * frontbuffer(TRUE) was asked for; these tests read what they drew. */
    if (getgconfig(GC_DOUBLE) && (getbuffer() & 1))
        return fb.back;
    return fb.front;
}

int *pt_zbuf(void)
{
    return current_fb().z;
}

void pt_size(int *w, int *h)
{
    irisgl_framebuffer fb = current_fb();
    *w = fb.width;
    *h = fb.height;
}

long pt_drawn(void)
{
    int w, h;
    long n = 0;
    const unsigned *p = pt_pixels();
    pt_size(&w, &h);
    for (long i = 0; i < (long)w * h; i++)
        n += p[i] != 0;
    return n;
}

static void *copy_of(const void *p, size_t size)
{
    void *c = malloc(size);
    if (!c) {
        fprintf(stderr, "pixtest: out of memory\n");
        exit(2);
    }
    return memcpy(c, p, size);
}

unsigned *pt_copy_pixels(void)
{
    int w, h;
    pt_size(&w, &h);
    return copy_of(pt_pixels(), sizeof(unsigned) * w * h);
}

int *pt_copy_z(void)
{
    int w, h;
    pt_size(&w, &h);
    return copy_of(pt_zbuf(), sizeof(int) * w * h);
}

void pt_line2(double x0, double y0, double x1, double y1)
{
    float a[2] = { (float)x0, (float)y0 }, b[2] = { (float)x1, (float)y1 };
    bgnline();
    v2f(a);
    v2f(b);
    endline();
}

void pt_count_overlaps_begin(void)
{
    blendfunction(BF_ONE, BF_ZERO);
    cpack(0);
    clear();
    blendfunction(BF_ONE, BF_ONE);
    cpack(0x00000001);
}

/* With PT_COUNT_PLAIN=1 in the environment, counting draws plainly
 * (cpack(1), no blending) instead of adding: every pixel then reads 0 or
 * 1, and the polygons go through the fast span loops rather than the
 * general one, so the same reference checks cover both (see
 * test/test_fastloops.sh). */
void pt_count_begin(void)
{
    const char *plain = getenv("PT_COUNT_PLAIN");

    pt_count_overlaps_begin();
    if (plain && strcmp(plain, "1") == 0)
        blendfunction(BF_ONE, BF_ZERO);
}

void pt_count_end(void)
{
    blendfunction(BF_ONE, BF_ZERO);
}

int pt_red(int x, int y)
{
    int w, h;
    pt_size(&w, &h);
    if (x < 0 || y < 0 || x >= w || y >= h)
        return -1;
    return (int)(pt_pixels()[(size_t)y * w + x] & 0xff);
}

unsigned pt_rgba(int x, int y)
{
    return irisgl_rgba(pt_pixels(), x, y);
}

/* ---- counting target ------------------------------------------------------ */

void pt_target_init(pt_target *pt, int w, int h)
{
    memset(pt, 0, sizeof *pt);
    pt->w = w;
    pt->h = h;
    pt->color = calloc((size_t)w * h, sizeof *pt->color);
    pt->z = calloc((size_t)w * h, sizeof *pt->z);
    if (!pt->color || !pt->z) {
        fprintf(stderr, "pixtest: out of memory\n");
        exit(2);
    }
    pt->t.work = &pt->work;
    pt->t.color[0] = pt->color;
    pt->t.color[1] = NULL;
    pt->t.z = pt->z;
    pt->t.width = w;
    pt->t.height = h;
    pt->t.clip.left = 0;
    pt->t.clip.right = w - 1;
    pt->t.clip.bottom = 0;
    pt->t.clip.top = h - 1;
    pt->t.tile = pt->t.clip;
}

void pt_target_clear(pt_target *pt)
{
    memset(pt->color, 0, (size_t)pt->w * pt->h * sizeof *pt->color);
}

void pt_target_free(pt_target *pt)
{
    free(pt->color);
    free(pt->z);
    free(pt->work.buf);
    memset(pt, 0, sizeof *pt);
}

void pt_fill(pt_target *pt, const int32_t *X, const int32_t *Y, int n,
             int inclusive)
{
    struct igl_raster_mode m;
    struct igl_raster_polygon p;
    double *z = calloc((size_t)(n > 0 ? n : 1), sizeof *z);
    float (*c)[4] = calloc((size_t)(n > 0 ? n : 1), sizeof *c);
    memset(&m, 0, sizeof m);
    m.flat = 1;
    m.flat_color[0] = 1.0f / 255.0f;
    m.ztest = 0;
    m.zfunc = ZF_ALWAYS;
    m.zwrite = 0;
    m.blend_src = BF_ONE;
    m.blend_dst = BF_ONE;
    m.inclusive = inclusive;
    p.n = n;
    p.X = X;
    p.Y = Y;
    p.z = z;
    p.color = (const float (*)[4])c;
    igl_raster_fill_polygon(&pt->t, &m, &p);
    free(z);
    free(c);
}

/* ---- reference coverage -------------------------------------------------- */

int pt_ref_inside(const int32_t *X, const int32_t *Y, int n, int64_t xc,
                  int64_t yc)
{
    int odd = 0;
    for (int i = 0; i < n; i++) {
        int a = i, b = (i + 1) % n;
        if (Y[a] == Y[b])
            continue;
        if (Y[a] > Y[b]) {
            int t = a;
            a = b;
            b = t;
        }
        if (yc < Y[a] || yc >= Y[b])
            continue;
        /* crossing x <= xc  <=>  (xc - Xa) * dy - (yc - Ya) * dx >= 0 */
        {
            __int128 dy = (int64_t)Y[b] - Y[a], dx = (int64_t)X[b] - X[a];
            __int128 s = (__int128)(xc - X[a]) * dy -
                         (__int128)(yc - Y[a]) * dx;
            if (s >= 0)
                odd ^= 1;
        }
    }
    return odd;
}

int pt_ref_inclusive(const int32_t *X, const int32_t *Y, int n, int64_t xc,
                     int64_t yc)
{
    __int128 area = 0;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        area += (__int128)X[i] * Y[j] - (__int128)X[j] * Y[i];
    }
    if (area == 0)
        return 0;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        __int128 cr = (__int128)((int64_t)X[j] - X[i]) * (yc - Y[i]) -
                      (__int128)((int64_t)Y[j] - Y[i]) * (xc - X[i]);
        if ((area > 0 && cr < 0) || (area < 0 && cr > 0))
            return 0;
    }
    return 1;
}

long pt_compare_ref(const pt_target *pt, const int32_t *X, const int32_t *Y,
                    int n, int inclusive, const char *what)
{
    long bad = 0;
    for (int y = 0; y < pt->h; y++) {
        for (int x = 0; x < pt->w; x++) {
            int want = inclusive
                ? pt_ref_inclusive(X, Y, n, pt_centre(x), pt_centre(y))
                : pt_ref_inside(X, Y, n, pt_centre(x), pt_centre(y));
            int got = pt_count(pt, x, y);
            if (got != want) {
                if (bad < 4)
                    test_note("%s: pixel (%d,%d) drawn %d times, reference "
                              "says %d", what, x, y, got, want);
                bad++;
            }
        }
    }
    return bad;
}

long pt_window_vs_ref(const int32_t *X, const int32_t *Y, int n,
                      int inclusive, const char *what)
{
    pt_target pt;
    long bad;
    const unsigned *p = pt_pixels();
    int w, h;
    pt_size(&w, &h);
    pt_target_init(&pt, w, h);
    for (long i = 0; i < (long)w * h; i++)
        pt.color[i] = p[i] & 0xff;
    bad = pt_compare_ref(&pt, X, Y, n, inclusive, what);
    pt_target_free(&pt);
    return bad;
}

/* ---- warnings --------------------------------------------------------- */

static char *warn_buf;
static size_t warn_len, warn_cap;
static int warn_count;

static void collect(const char *msg, void *user)
{
    size_t n = strlen(msg);
    (void)user;
    char *p = igl_grow(warn_buf, &warn_cap, warn_len + n + 2, 1);
    if (!p)
        return;
    warn_buf = p;
    memcpy(warn_buf + warn_len, msg, n);
    warn_len += n;
    warn_buf[warn_len++] = '\n';
    warn_buf[warn_len] = 0;
    warn_count++;
}

void pt_warnings_start(void)
{
    warn_len = 0;
    warn_count = 0;
    if (warn_buf)
        warn_buf[0] = 0;
    irisgl_set_warning_handler(collect, NULL);
}

void pt_warnings_stop(void)
{
    irisgl_set_warning_handler(NULL, NULL);
}

const char *pt_warnings(void)
{
    return warn_buf ? warn_buf : "";
}

int pt_nwarnings(void)
{
    return warn_count;
}

int pt_warnings_with(const char *s)
{
    int k = 0;
    const char *p = pt_warnings();
    while (*p) {
        const char *e = strchr(p, '\n');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        char line[1024];
        if (len >= sizeof line)
            len = sizeof line - 1;
        memcpy(line, p, len);
        line[len] = 0;
        if (strstr(line, s))
            k++;
        p += len + (e ? 1 : 0);
    }
    return k;
}
