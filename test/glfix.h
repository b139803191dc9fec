/* SPDX-License-Identifier: MIT */
/*
 * glfix.h - fixtures shared by the IRIS GL behaviour tests (test_matrix,
 * test_light, test_objects, test_output, test_compat): windows, pixel
 * checks, warning capture, child processes, and a test-side matrix
 * toolkit written from the definitions (row vectors, p' = p M), so that
 * expected matrices are computed independently of lib/vertex/matrix.c.
 */
#ifndef TEST_GLFIX_H
#define TEST_GLFIX_H

#include "irisgl.h"
/* vector helpers: igl_dot3, igl_cross3, igl_normalize3 ... */
#include "vec.h"

/* ---- windows and pixels ------------------------------------------ */

/* Opens a w x h RGB window (double-buffered when dbl), cleared to black
 * with the z buffer at its far end, and returns its gid. */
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

/* ---- warnings ------------------------------------------------------ */

/* Routes warnings into a log (instead of stderr) until fx_warn_end. */
void fx_warn_begin(void);
void fx_warn_end(void);
int fx_warn_lines(void);                /* messages received */
const char *fx_warn_msg(int i);         /* the i-th, or "" */
int fx_warn_find(const char *substr);   /* messages containing substr */

/* ---- child processes ----------------------------------------------- */

/* Runs this test program again as "<self> mode arg" with the environment
 * changed by env ("NAME=value" entries, "NAME=" unsets; NULL-terminated)
 * and stdout+stderr captured into *out (malloc'd).  Returns the exit
 * status, 128 + signal, or -1. */
int fx_run_self(const char *mode, const char *arg, const char *const *env,
                char **out);

/* Number of lines of text containing substr. */
int fx_count_lines(const char *text, const char *substr);

/* A fresh empty directory $BUILD/test/<area>/<name>; returns its path
 * (static storage, one per area call). */
const char *fx_case_dir(const char *area, const char *name);

/* Runs $BINDIR/irisrender --ships $BUILD/ships ARGS (through the
 * shell): the exit status, stdout and stderr in *out (malloc'd, never
 * NULL). */
int fx_irisrender(const char *args, char **out);

/* Entries of dir, sorted and space separated ("" when empty). */
const char *fx_listing(const char *dir);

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

#endif
