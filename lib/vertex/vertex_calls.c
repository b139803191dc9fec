/* SPDX-License-Identifier: MIT */
/*
 * vertex_calls.c - the vertex stage's immediate calls: the matrix
 * inversion utilities (gl_invertmat, gl_invert4d), the depth-range
 * queries (lgetdepth, getdepth) and zbsize.  They read or set
 * one window's drawing state now and are never recorded; they live
 * apart from matrix.c, state.c and color.c, whose handlers the
 * display-list replay calls.
 */
#include "color.h"
#include "matrix.h"

/* ---- matrix utilities ------------------------------------------------- */

/* out = m^-1; a singular m leaves out as it was, with a warning. */
static void invert_into(const char *call, const Matrix m, Matrix out)
{
    double inv[4][4];
    if (!m || !out) {
        igl_warn(igl_context(), call, "NULL matrix (ignored)");
        return;
    }
    if (igl_mat4_invert(inv, m) < 0) {
        igl_warn(igl_context(), call, "the matrix is singular (result "
                 "left unchanged)");
        return;
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            out[i][j] = (float)inv[i][j];
}

/* The GL2 order: source first, result second. */
void gl_invertmat(const Matrix m, Matrix out)
{
    invert_into("gl_invertmat", m, out);
}

/* The 4D order: result first, source second (SGI's demos switch between
 * the two with #ifdef IRIS_4D). */
void gl_invert4d(Matrix out, const Matrix m)
{
    invert_into("gl_invert4d", m, out);
}

/* ---- depth range ------------------------------------------------------ */

/* lgetdepth (SGI's libgl, the long form of getdepth): the z range
 * lsetdepth set, as lsetdepth took it. */
void (lgetdepth)(long *near, long *far)
{
    struct igl_window *w = igl_window_for(igl_context(), "lgetdepth");
    if (near)
        *near = w ? w->st.znear : 0;
    if (far)
        *far = w ? w->st.zfar : 0;
}

/* getdepth(3G), GL2: "returns the near and far parameters of setdepth".
 * setdepth's 16-bit values are kept scaled to the 24-bit range (times
 * 256), so they come back divided by 256, rounded down (a range set with
 * lsetdepth reads as the setdepth range holding it). */
static Screencoord setdepth_units(long z)
{
    return (Screencoord)(z >= 0 ? z / 256 : -((-z + 255) / 256));
}

void getdepth(Screencoord *near, Screencoord *far)
{
    struct igl_window *w = igl_window_for(igl_context(), "getdepth");
    const struct igl_state *st = w ? &w->st : NULL;
    if (near)
        *near = st ? setdepth_units(st->znear) : 0;
    if (far)
        *far = st ? setdepth_units(st->zfar) : 0;
}

/* zbsize(3G) (IRIS-4D): the z-buffer planes of the next gconfig.  The
 * 70G's z-buffer is 24 bits deep and nothing else: 24 is accepted, any
 * other size warns and the z-buffer stays 24 bits (getgdesc, getgconfig
 * keep saying 24). */
void zbsize(long planes)
{
    if (planes != 24)
        igl_warn(igl_context(), "zbsize", "the IRIS-4D/70G z-buffer has 24 "
                 "bits, not %ld (kept 24)", planes);
}
