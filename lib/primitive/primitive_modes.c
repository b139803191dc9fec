/* SPDX-License-Identifier: MIT */
/*
 * primitive_modes.c - what the primitive stage does to a primitive
 * beside drawing it: user clip planes (clipplane(3G)), the polygon mode
 * (polymode(3G)) and the screen box (scrbox(3G), getscrbox(3G)); all
 * IRIS-4D calls the GL2 manual does not have.  user_clip.c clips by the
 * planes these calls define; the draw sink (route/draw_sink.c) outlines
 * polygons and grows the screen box, as these calls set.
 */
#include "primitive.h"
#include "primitive_int.h"

#include <math.h>

#include "matrix.h"

/* ---- user clip planes --------------------------------------------------- */

/* clipplane(3G): CP_DEFINE takes the plane (a, b, c, d) - points with
 * ax + by + cz + dw >= 0 are kept - in the coordinates of the moment and
 * keeps it in eye space: transformed by the inverse of the ModelView
 * matrix then in effect, so later matrix calls do not move it.  CP_ON and
 * CP_OFF enable and disable a defined plane.  In MSINGLE the one matrix
 * plays ModelView (the planes are then in clip space). */
void clipplane(long index, long mode, const float params[])
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "clipplane");
    struct igl_user_clip *p;
    if (!w)
        return;
    if (index < 0 || index >= IGL_USER_CLIP_PLANES) {
        igl_warn(c, "clipplane", "plane %ld does not exist (0..%d; ignored)",
                 index, IGL_USER_CLIP_PLANES - 1);
        return;
    }
    p = &w->st.clipplanes[index];
    switch (mode) {
    case CP_DEFINE: {
        double inv[4][4];
        if (!params || !(isfinite(params[0]) && isfinite(params[1]) &&
                         isfinite(params[2]) && isfinite(params[3]))) {
            igl_warn(c, "clipplane", "CP_DEFINE needs four finite "
                     "parameters (ignored)");
            return;
        }
        if (igl_mat4_invert(inv, igl_matrix_modelview(&w->st.m)) < 0) {
            igl_warn(c, "clipplane", "the ModelView matrix is singular "
                     "(ignored)");
            return;
        }
        for (int i = 0; i < 4; i++)
            p->plane[i] = inv[i][0] * params[0] + inv[i][1] * params[1] +
                          inv[i][2] * params[2] + inv[i][3] * params[3];
        p->defined = 1;
        break;
    }
    case CP_ON:
        if (!p->defined) {
            igl_warn(c, "clipplane", "plane %ld is not defined (ignored)",
                     index);
            return;
        }
        p->on = 1;
        break;
    case CP_OFF:
        p->on = 0;
        break;
    default:
        igl_warn(c, "clipplane", "unknown mode %ld (ignored)", mode);
    }
}

/* ---- polymode ------------------------------------------------------------ */

/* polymode(3G) (IRIS-4D): PYM_FILL fills polygons, PYM_LINE and
 * PYM_LINE_FAST draw their edges as lines, PYM_POINT their vertices as
 * points, with the line width and style and the point size in effect.  PYM_HOLLOW
 * (the boundary pixels of the filled area) is drawn as PYM_LINE.  Lines
 * and points themselves are not affected. */
void igl_prim_polymode(struct igl_context *c, long mode)
{
    struct igl_window *w = igl_window_for(c, "polymode");
    if (!w)
        return;
    if (mode < PYM_FILL || mode > PYM_LINE_FAST) {
        igl_warn(c, "polymode", "unknown mode %ld (ignored)", mode);
        return;
    }
    w->st.polymode = (int)mode;
}

/* ---- the screen box -------------------------------------------------------- */

/* scrbox(3G) (IRIS-4D): SB_TRACK starts tracking the bounding box of the
 * points, lines and polygons drawn (and everything built of them),
 * SB_HOLD stops it, keeping the box, and SB_RESET empties the box.  The
 * box is in window pixels, clipped to the window; characters, pixel
 * writes and clears are not tracked. */
void scrbox(long arg)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "scrbox");
    if (!w)
        return;
    switch (arg) {
    case SB_RESET: w->st.scrbox_set = 0; break;
    case SB_TRACK: w->st.scrbox_mode = 1; break;
    case SB_HOLD: w->st.scrbox_mode = 0; break;
    default: igl_warn(c, "scrbox", "unknown argument %ld (ignored)", arg);
    }
}

/* getscrbox(3G): the box's left, right, bottom and top pixels; an empty
 * box (nothing drawn since SB_RESET) reads as 0, -1, 0, -1, right of
 * left and top below bottom. */
void (getscrbox)(long *left, long *right, long *bottom, long *top)
{
    struct igl_window *w = igl_window_for(igl_context(), "getscrbox");
    static const long empty[4] = { 0, -1, 0, -1 };
    const long *box = w && w->st.scrbox_set ? w->st.scrbox : empty;
    long *out[4] = { left, right, bottom, top };
    for (int k = 0; k < 4; k++)
        if (out[k])
            *out[k] = box[k];
}
