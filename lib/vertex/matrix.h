/* SPDX-License-Identifier: MIT */
/*
 * matrix.h - the transformation stage: matrix stacks, mmode, the viewing
 * and projection calls, the viewport, and the derived object-to-clip and
 * normal matrices the vertex stage uses.
 */
#ifndef IGL_MATRIX_H
#define IGL_MATRIX_H

#include "context.h"

/* ops (see ops.def) */
void igl_matrix_mode(struct igl_context *c, long mode);
void igl_matrix_load(struct igl_context *c, const float *m16);
void igl_matrix_mult(struct igl_context *c, const float *m16);
void igl_matrix_push(struct igl_context *c);
void igl_matrix_pop(struct igl_context *c);
void igl_matrix_translate(struct igl_context *c, float x, float y, float z);
void igl_matrix_rotate(struct igl_context *c, float degrees, long axis);
void igl_matrix_scale(struct igl_context *c, float x, float y, float z);
void igl_matrix_perspective(struct igl_context *c, float fovy_tenths,
                            float aspect, float near, float far);
void igl_matrix_ortho(struct igl_context *c, float l, float r, float b,
                      float t, float n, float f);
void igl_matrix_ortho2(struct igl_context *c, float l, float r, float b,
                       float t);
void igl_matrix_window(struct igl_context *c, float l, float r, float b,
                       float t, float n, float f);
void igl_matrix_lookat(struct igl_context *c, float vx, float vy, float vz,
                       float px, float py, float pz, float twist_tenths);
void igl_matrix_polarview(struct igl_context *c, float dist,
                          float azim_tenths, float inc_tenths,
                          float twist_tenths);
void igl_viewport_set(struct igl_context *c, long l, long r, long b, long t);
void igl_viewport_push(struct igl_context *c);
void igl_viewport_pop(struct igl_context *c);
void igl_viewport_reshape(struct igl_context *c);
void igl_scrmask_set(struct igl_context *c, long l, long r, long b, long t);

/* queries */
void igl_matrix_get(const struct igl_state *st, float out[4][4]);

/* Matrix state for a new window of the given size (IRIS GL's defaults). */
void igl_matrix_init(struct igl_state *st, int width, int height);

/* Recomputes the derived matrices if anything changed. */
void igl_matrix_update(struct igl_matrices *m);

/* Normal n to eye space with normal matrix nm (struct igl_matrices'),
 * made a unit vector again in double unless its length is 0 or not
 * finite: the one way, on every thread. */
void igl_normal_to_eye(const float nm[3][3], const float n[3], float out[3]);

/* The ModelView in MVIEWING/MPROJECTION, the single matrix in MSINGLE. */
const float (*igl_matrix_modelview(const struct igl_matrices *m))[4];

/* out = a * b (row-vector convention: apply a, then b). */
void igl_mat4_mul(float out[4][4], const float a[4][4], const float b[4][4]);
void igl_mat4_identity(float m[4][4]);

/* p' = p M for a point (x, y, z, w).  Written out column by column so
 * that compilers do the four columns at once; each column's sum is still
 * taken in the order x, y, z, w.  The point comes as four values: a
 * point just stored as four floats and loaded as one vector cannot be
 * forwarded from the stores, and the load then waits for every store
 * before it to reach the cache (with the bands' on another core, most of
 * a small triangle's time on two threads). */
static inline void igl_mat4_apply_xyzw(const float m[4][4], float x, float y,
                                       float z, float w, float out[4])
{
    float o0 = x * m[0][0] + y * m[1][0] + z * m[2][0] + w * m[3][0];
    float o1 = x * m[0][1] + y * m[1][1] + z * m[2][1] + w * m[3][1];
    float o2 = x * m[0][2] + y * m[1][2] + z * m[2][2] + w * m[3][2];
    float o3 = x * m[0][3] + y * m[1][3] + z * m[2][3] + w * m[3][3];
    out[0] = o0;
    out[1] = o1;
    out[2] = o2;
    out[3] = o3;
}

static inline void igl_mat4_apply(const float m[4][4], const float p[4],
                                  float out[4])
{
    igl_mat4_apply_xyzw(m, p[0], p[1], p[2], p[3], out);
}

/* out = m^-1 in double; -1 when m is singular. */
int igl_mat4_invert(double out[4][4], const float m[4][4]);

#endif
