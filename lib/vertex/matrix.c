/* SPDX-License-Identifier: MIT */
/*
 * matrix.c - the transformation stage.
 *
 * IRIS GL matrices are row-vector matrices: a point transforms as
 * p' = p M, and every transformation call pre-multiplies the current
 * matrix (M = T M), so translate(x,y,z) lands in m[3][0..2] (SGI's memory
 * layout, identical to OpenGL's column-major arrays).  In MSINGLE one
 * stack holds projection and viewing together; in MVIEWING a ModelView
 * stack and a separate Projection matrix are kept, and perspective,
 * ortho, ortho2 and window replace the Projection (IRIX mmode(3G)).
 */
#include "matrix.h"

#include <math.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

void igl_mat4_identity(float m[4][4])
{
    memset(m, 0, sizeof(float) * 16);
    m[0][0] = m[1][1] = m[2][2] = m[3][3] = 1.0f;
}

void igl_mat4_mul(float out[4][4], const float a[4][4], const float b[4][4])
{
    float r[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] +
                      a[i][2] * b[2][j] + a[i][3] * b[3][j];
    memcpy(out, r, sizeof r);
}

/* The matrix the current mode's transformations act on. */
static float (*target(struct igl_matrices *m))[4]
{
    if (m->mode == MPROJECTION)
        return m->projection;
    return m->stack[m->depth - 1];
}

const float (*igl_matrix_modelview(const struct igl_matrices *m))[4]
{
    return (const float (*)[4])m->stack[m->depth - 1];
}

/* M = T M: the new transformation applies to points first. */
static void premultiply(struct igl_state *st, const float t[4][4])
{
    float (*cur)[4] = target(&st->m);
    igl_mat4_mul(cur, t, (const float (*)[4])cur);
    st->m.dirty = 1;
}

/* Projection calls load their matrix: onto the stack top in MSINGLE,
 * into the Projection matrix otherwise.  The last one is remembered, with
 * the eye-space distance of its far plane, so the EXR writer can turn
 * stored z back into eye-space depth (and give the far plane exactly). */
static void load_projection(struct igl_state *st, const float p[4][4],
                            double far)
{
    st->m.last_far = far;
    if (st->m.mode == MSINGLE)
        memcpy(st->m.stack[st->m.depth - 1], p, sizeof(float) * 16);
    else
        memcpy(st->m.projection, p, sizeof(float) * 16);
    memcpy(st->m.last_projection, p, sizeof(float) * 16);
    st->m.have_projection = 1;
    st->m.dirty = 1;
}

static int all_finite(const float *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

static struct igl_state *state_for(struct igl_context *c, const char *call)
{
    struct igl_window *w = igl_window_for(c, call);
    return w ? &w->st : NULL;
}

static int ortho_matrix(float p[4][4], double l, double r, double b,
                        double t, double n, double f)
{
    if (l == r || b == t || n == f || !isfinite(l + r + b + t + n + f))
        return -1;
    memset(p, 0, sizeof(float) * 16);
    p[0][0] = (float)(2.0 / (r - l));
    p[1][1] = (float)(2.0 / (t - b));
    p[2][2] = (float)(-2.0 / (f - n));
    p[3][0] = (float)(-(r + l) / (r - l));
    p[3][1] = (float)(-(t + b) / (t - b));
    p[3][2] = (float)(-(f + n) / (f - n));
    p[3][3] = 1.0f;
    return 0;
}

void igl_matrix_init(struct igl_state *st, int width, int height)
{
    float p[4][4];
    memset(&st->m, 0, sizeof st->m);
    st->m.mode = MSINGLE;
    st->m.depth = 1;
    igl_mat4_identity(st->m.stack[0]);
    igl_mat4_identity(st->m.projection);
    igl_mat4_identity(st->m.last_projection);
    /* IRIS GL's window default maps integer coordinates to pixel centres,
     * as screenspace() does: ortho2(-0.5, w-0.5, -0.5, h-0.5). */
    ortho_matrix(p, -0.5, width - 0.5, -0.5, height - 0.5, -1.0, 1.0);
    load_projection(st, (const float (*)[4])p, 1.0);
    st->m.have_projection = 0;
    st->viewport.left = 0;
    st->viewport.right = width - 1;
    st->viewport.bottom = 0;
    st->viewport.top = height - 1;
    st->scrmask = st->viewport;
    st->viewport_depth = 0;
}

void igl_matrix_mode(struct igl_context *c, long mode)
{
    struct igl_state *st = state_for(c, "mmode");
    if (!st)
        return;
    if (mode != MSINGLE && mode != MVIEWING && mode != MPROJECTION) {
        igl_warn(c, "mmode", "unknown matrix mode %ld (ignored)", mode);
        return;
    }
    if (mode == st->m.mode)
        return;
    if (mode == MSINGLE) {
        /* Entering MSINGLE starts again from one identity matrix. */
        st->m.depth = 1;
        igl_mat4_identity(st->m.stack[0]);
    } else if (st->m.mode == MSINGLE) {
        /* Leaving MSINGLE: its one matrix (the window's ortho2 unless the
         * program changed it) becomes the Projection and the ModelView
         * starts as the identity, so mmode(MVIEWING); lookat(...) views
         * through the projection the program already had. */
        memcpy(st->m.projection, st->m.stack[st->m.depth - 1],
               sizeof(igl_mat4));
        st->m.depth = 1;
        igl_mat4_identity(st->m.stack[0]);
    }
    st->m.mode = (int)mode;
    st->m.dirty = 1;
}

void igl_matrix_load(struct igl_context *c, const float *m16)
{
    struct igl_state *st = state_for(c, "loadmatrix");
    if (!st)
        return;
    memcpy(target(&st->m), m16, sizeof(float) * 16);
    st->m.dirty = 1;
}

void igl_matrix_mult(struct igl_context *c, const float *m16)
{
    struct igl_state *st = state_for(c, "multmatrix");
    float t[4][4];
    if (!st)
        return;
    memcpy(t, m16, sizeof t);
    premultiply(st, (const float (*)[4])t);
}

void igl_matrix_push(struct igl_context *c)
{
    struct igl_state *st = state_for(c, "pushmatrix");
    if (!st)
        return;
    if (st->m.mode == MPROJECTION) {
        igl_warn(c, "pushmatrix", "the Projection matrix has no stack "
                 "(ignored)");
        return;
    }
    if (st->m.depth >= IGL_MATRIX_STACK_DEPTH) {
        igl_warn(c, "pushmatrix", "matrix stack overflow, MATRIXSTACKDEPTH "
                 "is %d (ignored)", IGL_MATRIX_STACK_DEPTH);
        return;
    }
    memcpy(st->m.stack[st->m.depth], st->m.stack[st->m.depth - 1],
           sizeof(igl_mat4));
    st->m.depth++;
}

void igl_matrix_pop(struct igl_context *c)
{
    struct igl_state *st = state_for(c, "popmatrix");
    if (!st)
        return;
    if (st->m.mode == MPROJECTION || st->m.depth <= 1) {
        igl_warn(c, "popmatrix", "the matrix stack is empty (ignored)");
        return;
    }
    st->m.depth--;
    st->m.dirty = 1;
}

void igl_matrix_translate(struct igl_context *c, float x, float y, float z)
{
    struct igl_state *st = state_for(c, "translate");
    float t[4][4];
    if (!st)
        return;
    igl_mat4_identity(t);
    t[3][0] = x;
    t[3][1] = y;
    t[3][2] = z;
    premultiply(st, (const float (*)[4])t);
}

/* Right-hand rotation about a coordinate axis, in row-vector form. */
static void rotation(float r[4][4], double degrees, int axis)
{
    double a = degrees * PI / 180.0;
    float s = (float)sin(a), co = (float)cos(a);
    int i = axis == 'x' ? 1 : axis == 'y' ? 2 : 0;
    int j = axis == 'x' ? 2 : axis == 'y' ? 0 : 1;
    igl_mat4_identity(r);
    r[i][i] = co;
    r[i][j] = s;
    r[j][i] = -s;
    r[j][j] = co;
}

void igl_matrix_rotate(struct igl_context *c, float degrees, long axis)
{
    struct igl_state *st = state_for(c, "rotate");
    float r[4][4];
    if (!st)
        return;
    if (axis >= 'A' && axis <= 'Z')
        axis += 'a' - 'A';
    if (axis != 'x' && axis != 'y' && axis != 'z') {
        igl_warn(c, "rotate", "axis must be 'x', 'y' or 'z' (ignored)");
        return;
    }
    rotation(r, degrees, (int)axis);
    premultiply(st, (const float (*)[4])r);
}

void igl_matrix_scale(struct igl_context *c, float x, float y, float z)
{
    struct igl_state *st = state_for(c, "scale");
    float t[4][4];
    if (!st)
        return;
    igl_mat4_identity(t);
    t[0][0] = x;
    t[1][1] = y;
    t[2][2] = z;
    premultiply(st, (const float (*)[4])t);
}

void igl_matrix_perspective(struct igl_context *c, float fovy_tenths,
                            float aspect, float near, float far)
{
    struct igl_state *st = state_for(c, "perspective");
    float p[4][4];
    float args[4] = { fovy_tenths, aspect, near, far };
    double f;
    if (!st)
        return;
    /* perspective(3G): "fovy must be >= 2 or an error results". */
    if (!all_finite(args, 4) || fovy_tenths < 2.0f || fovy_tenths >= 1800.0f
        || aspect <= 0.0f || near == far) {
        igl_warn(c, "perspective", "needs 2 <= fovy < 1800, aspect > 0 and "
                 "near != far (ignored)");
        return;
    }
    f = 1.0 / tan(fovy_tenths / 10.0 * PI / 360.0);
    memset(p, 0, sizeof p);
    p[0][0] = (float)(f / aspect);
    p[1][1] = (float)f;
    p[2][2] = (float)(((double)far + near) / ((double)near - far));
    p[2][3] = -1.0f;
    p[3][2] = (float)(2.0 * far * near / ((double)near - far));
    load_projection(st, (const float (*)[4])p, far);
}

void igl_matrix_window(struct igl_context *c, float l, float r, float b,
                       float t, float n, float f)
{
    struct igl_state *st = state_for(c, "window");
    float p[4][4];
    float args[6] = { l, r, b, t, n, f };
    if (!st)
        return;
    if (!all_finite(args, 6) || l == r || b == t || n == f) {
        igl_warn(c, "window", "needs left != right, bottom != top and "
                 "near != far (ignored)");
        return;
    }
    memset(p, 0, sizeof p);
    p[0][0] = (float)(2.0 * n / ((double)r - l));
    p[1][1] = (float)(2.0 * n / ((double)t - b));
    p[2][0] = (float)(((double)r + l) / ((double)r - l));
    p[2][1] = (float)(((double)t + b) / ((double)t - b));
    p[2][2] = (float)(-((double)f + n) / ((double)f - n));
    p[2][3] = -1.0f;
    p[3][2] = (float)(-2.0 * f * n / ((double)f - n));
    load_projection(st, (const float (*)[4])p, f);
}

void igl_matrix_ortho(struct igl_context *c, float l, float r, float b,
                      float t, float n, float f)
{
    struct igl_state *st = state_for(c, "ortho");
    float p[4][4];
    if (!st)
        return;
    /* ortho(3G): the z clipping planes are at -near and -far. */
    if (ortho_matrix(p, l, r, b, t, n, f) < 0) {
        igl_warn(c, "ortho", "needs left != right, bottom != top and "
                 "near != far (ignored)");
        return;
    }
    load_projection(st, (const float (*)[4])p, f);
}

void igl_matrix_ortho2(struct igl_context *c, float l, float r, float b,
                       float t)
{
    struct igl_state *st = state_for(c, "ortho2");
    float p[4][4];
    if (!st)
        return;
    /* ortho2 keeps z in -1..1 (IRIS GL ortho2(3G)). */
    if (ortho_matrix(p, l, r, b, t, -1.0, 1.0) < 0) {
        igl_warn(c, "ortho2", "needs left != right and bottom != top "
                 "(ignored)");
        return;
    }
    load_projection(st, (const float (*)[4])p, 1.0);
}

void igl_matrix_lookat(struct igl_context *c, float vx, float vy, float vz,
                       float px, float py, float pz, float twist_tenths)
{
    struct igl_state *st = state_for(c, "lookat");
    float args[7] = { vx, vy, vz, px, py, pz, twist_tenths };
    float t[4][4], ry[4][4], rx[4][4], rz[4][4], m[4][4];
    double dx = (double)px - vx, dy = (double)py - vy, dz = (double)pz - vz;
    double h = sqrt(dx * dx + dz * dz), len = sqrt(dx * dx + dy * dy + dz * dz);
    if (!st)
        return;
    if (!all_finite(args, 7) || len == 0.0) {
        igl_warn(c, "lookat", "the viewpoint and the reference point must "
                 "differ (ignored)");
        return;
    }
    /* Yaw about y brings the line of sight into the y-z plane, pitch about
     * x lays it along -z; world +y stays up (lookat(3G): "a twist of 0
     * corresponds to the world Y axis aligned with the screen Y axis").
     * Looking straight along y the yaw is taken as 0, so world -z is the
     * top of the screen when looking down. */
    igl_mat4_identity(ry);
    if (h > 0.0) {
        ry[0][0] = (float)(-dz / h);
        ry[0][2] = (float)(-dx / h);
        ry[2][0] = (float)(dx / h);
        ry[2][2] = (float)(-dz / h);
    }
    igl_mat4_identity(rx);
    rx[1][1] = (float)(h / len);
    rx[1][2] = (float)(-dy / len);
    rx[2][1] = (float)(dy / len);
    rx[2][2] = (float)(h / len);
    rotation(rz, -twist_tenths / 10.0, 'z');
    igl_mat4_identity(t);
    t[3][0] = -vx;
    t[3][1] = -vy;
    t[3][2] = -vz;
    igl_mat4_mul(m, (const float (*)[4])t, (const float (*)[4])ry);
    igl_mat4_mul(m, (const float (*)[4])m, (const float (*)[4])rx);
    igl_mat4_mul(m, (const float (*)[4])m, (const float (*)[4])rz);
    premultiply(st, (const float (*)[4])m);
}

void igl_matrix_polarview(struct igl_context *c, float dist,
                          float azim_tenths, float inc_tenths,
                          float twist_tenths)
{
    struct igl_state *st = state_for(c, "polarview");
    float args[4] = { dist, azim_tenths, inc_tenths, twist_tenths };
    float t[4][4], ra[4][4], ri[4][4], rt[4][4], m[4][4];
    if (!st)
        return;
    if (!all_finite(args, 4)) {
        igl_warn(c, "polarview", "arguments must be finite (ignored)");
        return;
    }
    /* The equivalence SGI's porting guide gives: translate(0,0,-dist);
     * rotate(-twist,'z'); rotate(-inc,'x'); rotate(-azim,'z'). */
    rotation(ra, -azim_tenths / 10.0, 'z');
    rotation(ri, -inc_tenths / 10.0, 'x');
    rotation(rt, -twist_tenths / 10.0, 'z');
    igl_mat4_identity(t);
    t[3][2] = -dist;
    igl_mat4_mul(m, (const float (*)[4])ra, (const float (*)[4])ri);
    igl_mat4_mul(m, (const float (*)[4])m, (const float (*)[4])rt);
    igl_mat4_mul(m, (const float (*)[4])m, (const float (*)[4])t);
    premultiply(st, (const float (*)[4])m);
}

void igl_matrix_get(const struct igl_state *st, float out[4][4])
{
    if (st->m.mode == MPROJECTION)
        memcpy(out, st->m.projection, sizeof(float) * 16);
    else
        memcpy(out, st->m.stack[st->m.depth - 1], sizeof(float) * 16);
}

/* Inverse transpose of the 3x3 part: normals transform as n' = n N. */
static void normal_matrix(const float m[4][4], float n[3][3])
{
    double c00 = (double)m[1][1] * m[2][2] - (double)m[1][2] * m[2][1];
    double c01 = (double)m[1][2] * m[2][0] - (double)m[1][0] * m[2][2];
    double c02 = (double)m[1][0] * m[2][1] - (double)m[1][1] * m[2][0];
    double c10 = (double)m[0][2] * m[2][1] - (double)m[0][1] * m[2][2];
    double c11 = (double)m[0][0] * m[2][2] - (double)m[0][2] * m[2][0];
    double c12 = (double)m[0][1] * m[2][0] - (double)m[0][0] * m[2][1];
    double c20 = (double)m[0][1] * m[1][2] - (double)m[0][2] * m[1][1];
    double c21 = (double)m[0][2] * m[1][0] - (double)m[0][0] * m[1][2];
    double c22 = (double)m[0][0] * m[1][1] - (double)m[0][1] * m[1][0];
    double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    /* The cofactor matrix is det * inverse transpose; dividing by det keeps
     * the direction right for mirroring matrices.  Normals are
     * renormalised later, so a singular matrix just keeps its cofactors. */
    double s = (det != 0.0 && isfinite(det)) ? 1.0 / det : 1.0;
    n[0][0] = (float)(c00 * s);
    n[0][1] = (float)(c01 * s);
    n[0][2] = (float)(c02 * s);
    n[1][0] = (float)(c10 * s);
    n[1][1] = (float)(c11 * s);
    n[1][2] = (float)(c12 * s);
    n[2][0] = (float)(c20 * s);
    n[2][1] = (float)(c21 * s);
    n[2][2] = (float)(c22 * s);
}

void igl_normal_to_eye(const float nm[3][3], const float n[3], float out[3])
{
    float x = n[0], y = n[1], z = n[2];
    double len;
    out[0] = x * nm[0][0] + y * nm[1][0] + z * nm[2][0];
    out[1] = x * nm[0][1] + y * nm[1][1] + z * nm[2][1];
    out[2] = x * nm[0][2] + y * nm[1][2] + z * nm[2][2];
    /* Normals are renormalised after transformation (scale, NAUTO). */
    len = sqrt((double)out[0] * out[0] + (double)out[1] * out[1] +
               (double)out[2] * out[2]);
    if (len > 0 && isfinite(len))
        for (int j = 0; j < 3; j++)
            out[j] = (float)(out[j] / len);
}

void igl_matrix_update(struct igl_matrices *m)
{
    const float (*mv)[4];
    if (!m->dirty)
        return;
    mv = (const float (*)[4])m->stack[m->depth - 1];
    if (m->mode == MSINGLE)
        memcpy(m->object_to_clip, mv, sizeof(float) * 16);
    else
        igl_mat4_mul(m->object_to_clip, mv,
                     (const float (*)[4])m->projection);
    normal_matrix(mv, m->normal_matrix);
    m->dirty = 0;
    m->updates++;
}

/* ---- viewport and screen mask --------------------------------------- */

static void set_rect(struct igl_rect *r, long l, long rt, long b, long t)
{
    r->left = (int)l;
    r->right = (int)rt;
    r->bottom = (int)b;
    r->top = (int)t;
}

void igl_viewport_set(struct igl_context *c, long l, long r, long b, long t)
{
    struct igl_state *st = state_for(c, "viewport");
    if (!st)
        return;
    set_rect(&st->viewport, l, r, b, t);
    /* viewport(3G): "viewport also loads the screenmask". */
    st->scrmask = st->viewport;
}

void igl_viewport_push(struct igl_context *c)
{
    struct igl_state *st = state_for(c, "pushviewport");
    if (!st)
        return;
    if (st->viewport_depth >= IGL_VIEWPORT_STACK_DEPTH) {
        igl_warn(c, "pushviewport", "viewport stack overflow, VPSTACKDEPTH "
                 "is %d (ignored)", IGL_VIEWPORT_STACK_DEPTH);
        return;
    }
    st->viewport_stack[st->viewport_depth] = st->viewport;
    st->viewport_depth++;
}

void igl_viewport_pop(struct igl_context *c)
{
    struct igl_state *st = state_for(c, "popviewport");
    if (!st)
        return;
    if (st->viewport_depth <= 0) {
        igl_warn(c, "popviewport", "the viewport stack is empty (ignored)");
        return;
    }
    st->viewport_depth--;
    st->viewport = st->viewport_stack[st->viewport_depth];
    st->scrmask = st->viewport;
}

void igl_viewport_reshape(struct igl_context *c)
{
    struct igl_window *w = igl_window_for(c, "reshapeviewport");
    if (!w)
        return;
    set_rect(&w->st.viewport, 0, w->fb.width - 1, 0, w->fb.height - 1);
    w->st.scrmask = w->st.viewport;
}

void igl_scrmask_set(struct igl_context *c, long l, long r, long b, long t)
{
    struct igl_state *st = state_for(c, "scrmask");
    if (!st)
        return;
    set_rect(&st->scrmask, l, r, b, t);
}

int igl_mat4_invert(double out[4][4], const float m[4][4])
{
    /* Gauss-Jordan with partial pivoting, in double. */
    double a[4][8];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 8; j++)
            a[i][j] = j < 4 ? m[i][j] : (j - 4 == i);
    for (int col = 0; col < 4; col++) {
        int piv = col;
        for (int r = col + 1; r < 4; r++)
            if (fabs(a[r][col]) > fabs(a[piv][col]))
                piv = r;
        if (!(fabs(a[piv][col]) > 1e-300))
            return -1;
        for (int j = 0; j < 8; j++) {
            double t = a[col][j];
            a[col][j] = a[piv][j];
            a[piv][j] = t;
        }
        double d = a[col][col];
        for (int j = 0; j < 8; j++)
            a[col][j] /= d;
        for (int r = 0; r < 4; r++) {
            if (r == col || a[r][col] == 0)
                continue;
            double f = a[r][col];
            for (int j = 0; j < 8; j++)
                a[r][j] -= f * a[col][j];
        }
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            out[i][j] = a[i][j + 4];
    return isfinite(out[0][0]) ? 0 : -1;
}

/* ---- helpers of SGI's libgl that period programs call ------------------ */
/* gl_sincos, gl_invertmat and gl_invert4d are exported by SGI's libgl
 * without a gl.h declaration (the GL2 library draws its circles with
 * gl_sincos; SGI's own demos invert viewing matrices with the other
 * two).  Angles are tenths of degrees, as everywhere in IRIS GL. */

void gl_sincos(Angle angle, float *sine, float *cosine)
{
    double a = (double)angle * 3.14159265358979323846 / 1800.0;
    if (sine)
        *sine = (float)sin(a);
    if (cosine)
        *cosine = (float)cos(a);
}
