/* SPDX-License-Identifier: MIT */
/*
 * glfix.c - the fixture kit shared by the drawing tests (see glfix.h).
 */
#include "glfix.h"

#include "base.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- PRNG --------------------------------------------------------------- */

void fx_seed(fx_rng *r, uint64_t seed)
{
    r->s = seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull;
    if (!r->s)
        r->s = 1;
}

uint64_t fx_next(fx_rng *r)
{
    uint64_t x = r->s;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    r->s = x;
    return x * 0x2545F4914F6CDD1Dull;
}

long fx_below(fx_rng *r, long n)
{
    return n > 0 ? (long)(fx_next(r) % (uint64_t)n) : 0;
}

double fx_uniform(fx_rng *r, double lo, double hi)
{
    double u = (double)(fx_next(r) >> 11) / 9007199254740992.0;
    return lo + (hi - lo) * u;
}

/* ---- windows and pixels ---------------------------------------------- */

long fx_window(int w, int h, int dbl)
{
    long gid;
    prefsize(w, h);
    gid = winopen("glfix");
    RGBmode();
    if (dbl)
        doublebuffer();
    else
        singlebuffer();
    gconfig();
    return gid;
}

/* fx_window's RGB window, with its buffers cleared to opaque black. */
long fx_open(int w, int h, int dbl)
{
    long gid = fx_window(w, h, dbl);
    if (dbl) {
        /* clear both buffers */
        frontbuffer(TRUE);
        czclear(0xff000000UL, getgdesc(GD_ZMAX));
        frontbuffer(FALSE);
    } else {
        czclear(0xff000000UL, getgdesc(GD_ZMAX));
    }
    return gid;
}

unsigned fx_pixel(int x, int y)
{
    irisgl_framebuffer fb;
    if (irisgl_get_framebuffer(&fb) != 0 || x < 0 || y < 0 ||
        x >= fb.width || y >= fb.height)
        return 0xdeadbeefu;
    return fb.front[(size_t)y * (size_t)fb.width + (size_t)x];
}

int fx_chan(unsigned px, int k)
{
    return (int)((px >> (8 * k)) & 0xffu);
}

void fx_check_rgb(const char *file, int line, unsigned px, double r, double g,
                  double b)
{
    double want[3] = { r, g, b };
    for (int k = 0; k < 3; k++) {
        double w = want[k] * 255.0;
        int got = fx_chan(px, k);
        if (!(want[k] >= 0.0 && want[k] <= 1.0) || fabs(got - w) > 1.5) {
            test_fail(file, line, "pixel 0x%08x: got rgb (%d %d %d), want "
                      "(%.2f %.2f %.2f) = 255 * (%.4f %.4f %.4f)", px,
                      fx_chan(px, 0), fx_chan(px, 1), fx_chan(px, 2),
                      r * 255, g * 255, b * 255, r, g, b);
            return;
        }
    }
}

int fx_distinct(int x0, int y0, int x1, int y1, unsigned *first)
{
    unsigned seen[256];
    int n = 0;
    if (first)
        *first = fx_pixel(x0, y0);
    for (int y = y0; y <= y1; y++) {
        for (int x = x0; x <= x1; x++) {
            unsigned p = fx_pixel(x, y);
            int k = 0;
            while (k < n && seen[k] != p)
                k++;
            if (k == n && n < 256)
                seen[n++] = p;
        }
    }
    return n;
}

long fx_count_not(unsigned value)
{
    irisgl_framebuffer fb;
    long n = 0;
    if (irisgl_get_framebuffer(&fb) != 0)
        return -1;
    for (long i = 0; i < (long)fb.width * fb.height; i++)
        n += fb.front[i] != value;
    return n;
}

/* ---- vertices ---------------------------------------------------------- */

void fx_vtx2(double x, double y)
{
    float v[2] = { (float)x, (float)y };
    v2f(v);
}

void fx_vtx3(double x, double y, double z)
{
    float v[3] = { (float)x, (float)y, (float)z };
    v3f(v);
}

void fx_vtx4(double x, double y, double z, double w)
{
    float v[4] = { (float)x, (float)y, (float)z, (float)w };
    v4f(v);
}

void fx_box(int x0, int y0, int x1, int y1, unsigned long rgba)
{
    float v[4][2] = { { x0 - 0.5f, y0 - 0.5f }, { x1 + 0.5f, y0 - 0.5f },
                      { x1 + 0.5f, y1 + 0.5f }, { x0 - 0.5f, y1 + 0.5f } };
    cpack(rgba);
    bgnpolygon();
    for (int i = 0; i < 4; i++)
        v2f(v[i]);
    endpolygon();
}

/* ---- the draw buffer ---------------------------------------------------- */

static irisgl_framebuffer current_fb(void)
{
    irisgl_framebuffer fb;
    memset(&fb, 0, sizeof fb);
    irisgl_get_framebuffer(&fb);
    return fb;
}

unsigned *fx_draw_pixels(void)
{
    irisgl_framebuffer fb = current_fb();
    /* Drawing goes to the back buffer of a double-buffered window unless
     * frontbuffer(TRUE) was asked for; these tests read what they drew. */
    if (getgconfig(GC_DOUBLE) && (getbuffer() & 1))
        return fb.back;
    return fb.front;
}

int *fx_zbuf(void)
{
    return current_fb().z;
}

void fx_size(int *w, int *h)
{
    irisgl_framebuffer fb = current_fb();
    *w = fb.width;
    *h = fb.height;
}

long fx_drawn(void)
{
    int w, h;
    long n = 0;
    const unsigned *p = fx_draw_pixels();
    fx_size(&w, &h);
    for (long i = 0; i < (long)w * h; i++)
        n += p[i] != 0;
    return n;
}

static void *copy_of(const void *p, size_t size)
{
    void *c = malloc(size);
    if (!c) {
        fprintf(stderr, "glfix: out of memory\n");
        exit(2);
    }
    return memcpy(c, p, size);
}

unsigned *fx_copy_pixels(void)
{
    int w, h;
    fx_size(&w, &h);
    return copy_of(fx_draw_pixels(), sizeof(unsigned) * w * h);
}

int *fx_copy_z(void)
{
    int w, h;
    fx_size(&w, &h);
    return copy_of(fx_zbuf(), sizeof(int) * w * h);
}

void fx_line2(double x0, double y0, double x1, double y1)
{
    float a[2] = { (float)x0, (float)y0 }, b[2] = { (float)x1, (float)y1 };
    bgnline();
    v2f(a);
    v2f(b);
    endline();
}

void fx_count_overlaps_begin(void)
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
void fx_count_begin(void)
{
    const char *plain = getenv("PT_COUNT_PLAIN");

    fx_count_overlaps_begin();
    if (plain && strcmp(plain, "1") == 0)
        blendfunction(BF_ONE, BF_ZERO);
}

void fx_count_end(void)
{
    blendfunction(BF_ONE, BF_ZERO);
}

int fx_red(int x, int y)
{
    int w, h;
    fx_size(&w, &h);
    if (x < 0 || y < 0 || x >= w || y >= h)
        return -1;
    return (int)(fx_draw_pixels()[(size_t)y * w + x] & 0xff);
}

unsigned fx_rgba(int x, int y)
{
    return irisgl_rgba(fx_draw_pixels(), x, y);
}

/* ---- counting target ------------------------------------------------------ */

void fx_target_init(fx_target *pt, int w, int h)
{
    memset(pt, 0, sizeof *pt);
    pt->w = w;
    pt->h = h;
    pt->color = calloc((size_t)w * h, sizeof *pt->color);
    pt->z = calloc((size_t)w * h, sizeof *pt->z);
    if (!pt->color || !pt->z) {
        fprintf(stderr, "glfix: out of memory\n");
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

void fx_target_clear(fx_target *pt)
{
    memset(pt->color, 0, (size_t)pt->w * pt->h * sizeof *pt->color);
}

void fx_target_free(fx_target *pt)
{
    free(pt->color);
    free(pt->z);
    free(pt->work.buf);
    memset(pt, 0, sizeof *pt);
}

void fx_fill(fx_target *pt, const int32_t *X, const int32_t *Y, int n,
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

int fx_ref_inside(const int32_t *X, const int32_t *Y, int n, int64_t xc,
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

int fx_ref_inclusive(const int32_t *X, const int32_t *Y, int n, int64_t xc,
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

long fx_compare_ref(const fx_target *pt, const int32_t *X, const int32_t *Y,
                    int n, int inclusive, const char *what)
{
    long bad = 0;
    for (int y = 0; y < pt->h; y++) {
        for (int x = 0; x < pt->w; x++) {
            int want = inclusive
                ? fx_ref_inclusive(X, Y, n, fx_centre(x), fx_centre(y))
                : fx_ref_inside(X, Y, n, fx_centre(x), fx_centre(y));
            int got = fx_count(pt, x, y);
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

long fx_window_vs_ref(const int32_t *X, const int32_t *Y, int n,
                      int inclusive, const char *what)
{
    fx_target pt;
    long bad;
    const unsigned *p = fx_draw_pixels();
    int w, h;
    fx_size(&w, &h);
    fx_target_init(&pt, w, h);
    for (long i = 0; i < (long)w * h; i++)
        pt.color[i] = p[i] & 0xff;
    bad = fx_compare_ref(&pt, X, Y, n, inclusive, what);
    fx_target_free(&pt);
    return bad;
}

/* ---- warnings ------------------------------------------------------- */

/* Each message is kept whole (no limit on count or length) and also
 * appended, newline-ended, to one text for the checks that read them
 * all at once. */
static char **warn_msgs;
static size_t warn_msgs_cap;
static int warn_n;
static char *warn_text;
static size_t warn_len, warn_cap;

static void collect_warning(const char *msg, void *user)
{
    size_t n = strlen(msg);
    char **msgs = igl_grow(warn_msgs, &warn_msgs_cap, (size_t)warn_n + 1,
                           sizeof *warn_msgs);
    char *text = igl_grow(warn_text, &warn_cap, warn_len + n + 2, 1);
    (void)user;
    if (msgs)
        warn_msgs = msgs;
    if (text)
        warn_text = text;
    if (!msgs || !text)
        return;
    warn_msgs[warn_n] = igl_strdup(msg);
    if (!warn_msgs[warn_n])
        return;
    warn_n++;
    memcpy(warn_text + warn_len, msg, n);
    warn_len += n;
    warn_text[warn_len++] = '\n';
    warn_text[warn_len] = 0;
}

void fx_warn_begin(void)
{
    for (int i = 0; i < warn_n; i++)
        free(warn_msgs[i]);
    warn_n = 0;
    warn_len = 0;
    if (warn_text)
        warn_text[0] = 0;
    irisgl_set_warning_handler(collect_warning, NULL);
}

void fx_warn_end(void)
{
    irisgl_set_warning_handler(NULL, NULL);
}

int fx_warn_lines(void)
{
    return warn_n;
}

const char *fx_warn_msg(int i)
{
    return i >= 0 && i < warn_n ? warn_msgs[i] : "";
}

int fx_warn_find(const char *substr)
{
    int n = 0;
    for (int i = 0; i < warn_n; i++)
        n += strstr(warn_msgs[i], substr) != NULL;
    return n;
}

const char *fx_warn_text(void)
{
    return warn_text ? warn_text : "";
}

/* ---- the test-side matrix toolkit ------------------------------------ */

static const double FX_PI = 3.14159265358979323846;

void fx_identity(fx_mat m)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            m[i][j] = i == j;
}

void fx_mul(fx_mat out, const fx_mat a, const fx_mat b)
{
    fx_mat r;
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += a[i][k] * b[k][j];
            r[i][j] = s;
        }
    }
    memcpy(out, r, sizeof r);
}

void fx_translation(fx_mat m, double x, double y, double z)
{
    fx_identity(m);
    m[3][0] = x;
    m[3][1] = y;
    m[3][2] = z;
}

void fx_scaling(fx_mat m, double x, double y, double z)
{
    fx_identity(m);
    m[0][0] = x;
    m[1][1] = y;
    m[2][2] = z;
}

void fx_rotation(fx_mat m, double deg, char axis)
{
    /* Rows are the images of the unit axes.  Right-handed: about z, x
     * turns towards y; about x, y towards z; about y, z towards x. */
    double c = cos(deg * FX_PI / 180.0), s = sin(deg * FX_PI / 180.0);
    int a = axis == 'x' ? 1 : axis == 'y' ? 2 : 0;   /* turns ... */
    int b = axis == 'x' ? 2 : axis == 'y' ? 0 : 1;   /* ... towards */
    fx_identity(m);
    m[a][a] = c;
    m[a][b] = s;
    m[b][a] = -s;
    m[b][b] = c;
}

void fx_apply(const fx_mat m, const double p[4], double out[4])
{
    double r[4];
    for (int j = 0; j < 4; j++)
        r[j] = p[0] * m[0][j] + p[1] * m[1][j] + p[2] * m[2][j] +
               p[3] * m[3][j];
    memcpy(out, r, sizeof r);
}

void fx_lookat(fx_mat m, const double eye[3], const double ref[3],
               double twist_tenths)
{
    /* Eye axes in world coordinates: back = from the reference point to
     * the eye, right = forward x world up, up = back x right.  Looking
     * straight down (or up) the y axis there is no horizontal forward;
     * the library's documented choice is world -z at the top of the
     * screen looking down (+z looking up), i.e. right = world +x. */
    double back[3], right[3], up[3], wup[3] = { 0, 1, 0 }, fwd[3];
    fx_mat r, t, tw;
    for (int k = 0; k < 3; k++)
        back[k] = eye[k] - ref[k];
    igl_normalize3(back);
    for (int k = 0; k < 3; k++)
        fwd[k] = -back[k];
    igl_cross3(fwd, wup, right);
    if (igl_dot3(right, right) < 1e-24) {
        right[0] = 1;
        right[1] = right[2] = 0;
    }
    igl_normalize3(right);
    igl_cross3(back, right, up);
    igl_normalize3(up);
    /* eye = (p - eye) . [right up back] */
    fx_identity(r);
    for (int k = 0; k < 3; k++) {
        r[k][0] = right[k];
        r[k][1] = up[k];
        r[k][2] = back[k];
    }
    fx_translation(t, -eye[0], -eye[1], -eye[2]);
    fx_mul(m, t, r);
    /* Twisting the viewer by +twist turns the scene by -twist. */
    fx_rotation(tw, -twist_tenths / 10.0, 'z');
    fx_mul(m, m, tw);
}

void fx_perspective(fx_mat m, double fovy_deg, double aspect, double n,
                    double f)
{
    double c = 1.0 / tan(fovy_deg * FX_PI / 360.0);
    memset(m, 0, sizeof(fx_mat));
    m[0][0] = c / aspect;
    m[1][1] = c;
    m[2][2] = (f + n) / (n - f);
    m[2][3] = -1;
    m[3][2] = 2 * f * n / (n - f);
}

void fx_project(const fx_mat mv, const fx_mat pr, int w, int h,
                const double p[3], double win[3])
{
    double obj[4] = { p[0], p[1], p[2], 1 }, e[4], c[4];
    fx_apply(mv, obj, e);
    fx_apply(pr, e, c);
    win[0] = (c[0] / c[3] + 1) * 0.5 * w;
    win[1] = (c[1] / c[3] + 1) * 0.5 * h;
    win[2] = c[2] / c[3];
}

void fx_check_mat(const char *file, int line, const Matrix got,
                  const fx_mat want, double tol, const char *what)
{
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            if (!(fabs(got[i][j] - want[i][j]) <= tol)) {
                test_fail(file, line, "%s: m[%d][%d] = %.6g, want %.6g "
                          "(rows: %.4g %.4g %.4g %.4g / %.4g %.4g %.4g %.4g /"
                          " %.4g %.4g %.4g %.4g / %.4g %.4g %.4g %.4g)",
                          what, i, j, got[i][j], want[i][j],
                          got[0][0], got[0][1], got[0][2], got[0][3],
                          got[1][0], got[1][1], got[1][2], got[1][3],
                          got[2][0], got[2][1], got[2][2], got[2][3],
                          got[3][0], got[3][1], got[3][2], got[3][3]);
                return;
            }
        }
    }
}

int fx_zpasses(long func, long in, long stored)
{
    switch (func) {
    case ZF_NEVER: return 0;
    case ZF_LESS: return in < stored;
    case ZF_EQUAL: return in == stored;
    case ZF_LEQUAL: return in <= stored;
    case ZF_GREATER: return in > stored;
    case ZF_NOTEQUAL: return in != stored;
    case ZF_GEQUAL: return in >= stored;
    default: return 1;
    }
}
