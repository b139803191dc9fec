/* SPDX-License-Identifier: MIT */
/*
 * glfix.h - the fixture kit every drawing test shares: windows opened
 * through the public API, pixel and z-buffer read-back and checks,
 * counting draws, a counting raster target that calls the internal
 * rasterizer directly with an independent reference for pixel coverage,
 * a fixed-seed PRNG, warning capture, and a test-side matrix toolkit
 * written from the definitions (row vectors, p' = p M), so that expected
 * matrices are computed independently of lib/vertex/matrix.c.  Case
 * bookkeeping, files and child processes are test/harness.h's.
 *
 * Coordinates: with a window's default ortho2(-0.5, w-0.5, -0.5, h-0.5),
 * user coordinate (i, j) is the centre of pixel (i, j).  The reference
 * works in the rasterizer's fixed point (1/256 pixel, pixel centres at
 * 256*i + 128, y up).
 */
#ifndef TEST_GLFIX_H
#define TEST_GLFIX_H

#include <stdint.h>

#include "irisgl.h"
#include "raster.h"
/* vector helpers: igl_dot3, igl_cross3, igl_normalize3 ... */
#include "vec.h"

/* ---- a fixed-seed PRNG (xorshift64*) ---------------------------------- */

typedef struct fx_rng {
    uint64_t s;
} fx_rng;

void fx_seed(fx_rng *r, uint64_t seed);
uint64_t fx_next(fx_rng *r);
/* Uniform in [0, n). */
long fx_below(fx_rng *r, long n);
/* Uniform in [lo, hi). */
double fx_uniform(fx_rng *r, double lo, double hi);

/* ---- windows and pixels ---------------------------------------------- */

/* Opens a w x h RGB window (double-buffered when dbl), makes it current
 * and returns its gid. */
long fx_window(int w, int h, int dbl);
/* fx_window, with both buffers cleared to opaque black and the z buffer
 * at its far end. */
long fx_open(int w, int h, int dbl);

/* The pixel of the visible buffer, 0xAABBGGRR, or 0xdeadbeef outside. */
unsigned fx_pixel(int x, int y);

/* Channel k (0 red, 1 green, 2 blue, 3 alpha) of a packed pixel. */
int fx_chan(unsigned px, int k);

/* Passes when every channel of px is within 1.5 of 255 * the expected
 * value (one step of 1/255 plus rounding).  Expected values outside
 * [0,1] are a test bug and fail. */
#define CHECK_RGB(px, r, g, b) fx_check_rgb(__FILE__, __LINE__, (px), (r), (g), (b))
void fx_check_rgb(const char *file, int line, unsigned px, double r, double g,
                  double b);

/* Number of distinct pixel values in the rectangle (inclusive); *first
 * receives the value at (x0, y0). */
int fx_distinct(int x0, int y0, int x1, int y1, unsigned *first);

/* Number of pixels of the visible buffer different from value. */
long fx_count_not(unsigned value);

/* ---- vertices ---------------------------------------------------------- */

/* v2f, v3f and v4f of doubles, for cases that work out their coordinates
 * in double precision. */
void fx_vtx2(double x, double y);
void fx_vtx3(double x, double y, double z);
void fx_vtx4(double x, double y, double z, double w);

/* A polygon in colour rgba (cpack) covering the pixels x0..x1, y0..y1:
 * its edges on pixel boundaries under the default ortho2, which puts
 * user x on pixel centre x. */
void fx_box(int x0, int y0, int x1, int y1, unsigned long rgba);

/* ---- the draw buffer ---------------------------------------------------- */

/* The current window's pixels: the buffer being drawn (the back buffer
 * when double-buffered and drawing to the back, else the front; compare
 * fx_pixel, which reads the visible one). */
unsigned *fx_draw_pixels(void);
int *fx_zbuf(void);
void fx_size(int *w, int *h);

/* Pixels of the current window's draw buffer that are not 0. */
long fx_drawn(void);
/* malloc'd copies of the draw buffer and of the z buffer. */
unsigned *fx_copy_pixels(void);
int *fx_copy_z(void);
/* bgnline(); two vertices; endline() in user coordinates. */
void fx_line2(double x0, double y0, double x1, double y1);

/* Clears colour to 0 and starts counting: every fragment adds 1 to red
 * (blendfunction(BF_ONE, BF_ONE) with the colour 1/255). */
void fx_count_begin(void);
/* The same, always adding: for checks that count overlaps (2 = twice). */
void fx_count_overlaps_begin(void);
/* Back to no blending. */
void fx_count_end(void);
/* Red channel of pixel (x, y) of the current window. */
int fx_red(int x, int y);
/* The colour pixel (x, y) of the draw buffer shows, 0xAABBGGRR: colour-map
 * indices and system planes resolved (irisgl_rgba). */
unsigned fx_rgba(int x, int y);

/* ---- a counting target for igl_raster_fill_polygon --------------------- */

typedef struct fx_target {
    struct igl_raster_target t;
    struct igl_raster_work work;
    uint32_t *color;
    int32_t *z;
    int w, h;
} fx_target;

void fx_target_init(fx_target *pt, int w, int h);
void fx_target_clear(fx_target *pt);
void fx_target_free(fx_target *pt);
/* Fills the fixed-point polygon X, Y (n vertices) adding 1 to every
 * covered pixel (flat, blended BF_ONE + BF_ONE). */
void fx_fill(fx_target *pt, const int32_t *X, const int32_t *Y, int n,
             int inclusive);
static inline int fx_count(const fx_target *pt, int x, int y)
{
    return (int)(pt->color[(size_t)y * pt->w + x] & 0xff);
}

/* ---- reference coverage -------------------------------------------------- */

/* Point sampling, even-odd, bottom-left rule: the centre (xc, yc) (fixed
 * point) is covered when an odd number of non-horizontal edges e, taken
 * bottom end lo to top end hi, have lo.Y <= yc < hi.Y and cross the row
 * at or left of xc.  This is the sample point moved by (eps, eps^2):
 * exact integer cross products, no stepping. */
int fx_ref_inside(const int32_t *X, const int32_t *Y, int n, int64_t xc,
                  int64_t yc);

/* Inclusive coverage of a convex polygon with non-zero area: the centre
 * lies inside or on the boundary. */
int fx_ref_inclusive(const int32_t *X, const int32_t *Y, int n, int64_t xc,
                     int64_t yc);

/* Compares the target's counts with the reference (inclusive or not)
 * over the whole target; returns the number of differing pixels and
 * reports the first few. */
long fx_compare_ref(const fx_target *pt, const int32_t *X, const int32_t *Y,
                    int n, int inclusive, const char *what);

/* The same for the current window's counts (fx_count_begin). */
long fx_window_vs_ref(const int32_t *X, const int32_t *Y, int n,
                      int inclusive, const char *what);

/* Pixel centre of pixel i in fixed point. */
static inline int64_t fx_centre(int i)
{
    return (int64_t)i * IGL_SUBPIXEL_ONE + IGL_SUBPIXEL_ONE / 2;
}

/* A user coordinate (default ortho2: pixel centre at integers) to the
 * window's fixed point: (u + 0.5) * 256. */
static inline int32_t fx_user_fixed(double u)
{
    double s = (u + 0.5) * IGL_SUBPIXEL_ONE;
    return (int32_t)(s < 0 ? s - 0.5 : s + 0.5);
}

/* Rounds a user coordinate to the 1/256 grid, so the snapped position
 * is known exactly. */
static inline double fx_grid(double u)
{
    double s = u * IGL_SUBPIXEL_ONE;
    s = s < 0 ? -(double)(long long)(-s + 0.5) : (double)(long long)(s + 0.5);
    return s / IGL_SUBPIXEL_ONE;
}

/* ---- warnings ------------------------------------------------------- */

/* Collects warnings (through irisgl_set_warning_handler) instead of
 * printing them, until fx_warn_end; fx_warn_begin forgets earlier ones. */
void fx_warn_begin(void);
void fx_warn_end(void);
int fx_warn_lines(void);                /* messages received */
const char *fx_warn_msg(int i);         /* the i-th, or "" */
int fx_warn_find(const char *substr);   /* messages containing substr */
/* Every message received, each ended by a newline ("" when none). */
const char *fx_warn_text(void);

/* ---- the test-side matrix toolkit ------------------------------------ */

typedef double fx_mat[4][4];

void fx_identity(fx_mat m);
/* out = a b (apply a first, then b, to row vectors); out may alias. */
void fx_mul(fx_mat out, const fx_mat a, const fx_mat b);
void fx_translation(fx_mat m, double x, double y, double z);
void fx_scaling(fx_mat m, double x, double y, double z);
/* Right-hand rotation by deg degrees about 'x', 'y' or 'z'. */
void fx_rotation(fx_mat m, double deg, char axis);
/* out = p M for a row vector p of 4. */
void fx_apply(const fx_mat m, const double p[4], double out[4]);
/* lookat from its definition: the viewpoint goes to the origin, the
 * reference point onto -z, world +y up, then the twist (tenths of
 * degrees, right-handed about the line of sight). */
void fx_lookat(fx_mat m, const double eye[3], const double ref[3],
               double twist_tenths);
/* gluPerspective's matrix in row-vector layout; fovy in degrees. */
void fx_perspective(fx_mat m, double fovy_deg, double aspect, double n,
                    double f);

/* Projects object point p through modelview mv and projection pr onto
 * a window of w x h pixels with the default viewport: window x, y in
 * pixels (NDC -1..1 covering the pixel edges 0..w) and NDC z. */
void fx_project(const fx_mat mv, const fx_mat pr, int w, int h,
                const double p[3], double win[3]);

/* Checks every element of a library matrix against the expected one. */
#define CHECK_MAT(got, want, tol, what)                                    \
    fx_check_mat(__FILE__, __LINE__, (got), (want), (tol), (what))
void fx_check_mat(const char *file, int line, const Matrix got,
                  const fx_mat want, double tol, const char *what);

/* Whether a fragment at depth in passes zfunction(func) over the stored
 * depth stored, as zfunction(3G) words each function (ZF_ALWAYS and
 * anything unknown pass). */
int fx_zpasses(long func, long in, long stored);

#endif
