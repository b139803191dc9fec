/* SPDX-License-Identifier: MIT */
/*
 * mapw.c - screenspace and the screen-to-world mapping (mapw, mapw2):
 * immediate calls that run the viewing object on a copy of the current
 * matrices and viewport, or set a viewport and projection covering the
 * screen.  They are entry points, kept apart from arc.c's handlers,
 * which the display-list replay calls.
 */
#include <string.h>

#include "matrix.h"
#include "object.h"
#include "ops.h"
#include "primitive.h"

void screenspace(void)
{
    struct igl_context *c = igl_context();
    long x, y;
    if (c->objects.recording) {
        igl_warn(c, "screenspace", "available only in immediate mode "
                 "(ignored)");
        return;
    }
    if (!igl_window_for(c, "screenspace"))
        return;
    /* screenspace(3G), with the IRIS-4D's 1280 x 1024 screen in place of
     * GL2's 1024 x 768. */
    getorigin(&x, &y);
    viewport((Screencoord)-x, (Screencoord)(XMAXSCREEN - x),
             (Screencoord)-y, (Screencoord)(YMAXSCREEN - y));
    ortho2(-0.5f, XMAXSCREEN + 0.5f, -0.5f, YMAXSCREEN + 0.5f);
}

/* The object-space points at NDC depths -1 and +1 under window pixel
 * (sx, sy), after running the viewing object vobj on a copy of the
 * current matrices and viewport.  0 on success. */
static int unproject(struct igl_context *c, const char *call, Object vobj,
                     Screencoord sx, Screencoord sy, double near[3],
                     double far[3])
{
    struct igl_window *w = igl_window_for(c, call);
    struct igl_matrices saved_m;
    struct igl_rect saved_vp, saved_stack[IGL_VIEWPORT_STACK_DEPTH];
    int saved_depth;
    struct igl_window_map map;
    double inv[4][4], ndc[2];
    int ok;
    if (!w)
        return -1;
    if (c->objects.recording) {
        igl_warn(c, call, "available only in immediate mode (ignored)");
        return -1;
    }
    saved_m = w->st.m;
    saved_vp = w->st.viewport;
    memcpy(saved_stack, w->st.viewport_stack, sizeof saved_stack);
    saved_depth = w->st.viewport_depth;
    if (igl_object_find(c, vobj))
        igl_object_call(c, vobj);
    else
        igl_warn(c, call, "viewing object %ld does not exist; the current "
                 "matrices are used", (long)vobj);
    igl_matrix_update(&w->st.m);
    igl_viewport_map(&w->st, &map);
    ok = igl_mat4_invert(inv, (const float (*)[4])w->st.m.object_to_clip);
    w->st.m = saved_m;
    w->st.viewport = saved_vp;
    memcpy(w->st.viewport_stack, saved_stack, sizeof saved_stack);
    w->st.viewport_depth = saved_depth;
    if (ok < 0) {
        igl_warn(c, call, "the viewing matrices are singular (no result)");
        return -1;
    }
    /* Pixel sx's centre is at window coordinate sx + 0.5. */
    ndc[0] = (sx + 0.5 - map.cx) / map.hx;
    ndc[1] = (sy + 0.5 - map.cy) / map.hy;
    for (int e = 0; e < 2; e++) {
        double p[4] = { ndc[0], ndc[1], e ? 1.0 : -1.0, 1.0 }, q[4];
        double *out = e ? far : near;
        for (int j = 0; j < 4; j++)
            q[j] = p[0] * inv[0][j] + p[1] * inv[1][j] + p[2] * inv[2][j] +
                   p[3] * inv[3][j];
        for (int k = 0; k < 3; k++)
            out[k] = q[3] != 0 ? q[k] / q[3] : q[k];
    }
    return 0;
}

void mapw(Object vobj, Screencoord sx, Screencoord sy, Coord *wx1,
          Coord *wy1, Coord *wz1, Coord *wx2, Coord *wy2, Coord *wz2)
{
    double a[3], b[3];
    if (unproject(igl_context(), "mapw", vobj, sx, sy, a, b) < 0)
        return;
    if (wx1) *wx1 = (Coord)a[0];
    if (wy1) *wy1 = (Coord)a[1];
    if (wz1) *wz1 = (Coord)a[2];
    if (wx2) *wx2 = (Coord)b[0];
    if (wy2) *wy2 = (Coord)b[1];
    if (wz2) *wz2 = (Coord)b[2];
}

/* mapw2: the world point in the plane z = 0 under the pixel (for the
 * usual ortho2 view, where the line is parallel to z, its x and y). */
void mapw2(Object vobj, Screencoord sx, Screencoord sy, Coord *wx, Coord *wy)
{
    double a[3], b[3], t = 0;
    if (unproject(igl_context(), "mapw2", vobj, sx, sy, a, b) < 0)
        return;
    if (b[2] != a[2])
        t = -a[2] / (b[2] - a[2]);
    if (wx) *wx = (Coord)(a[0] + t * (b[0] - a[0]));
    if (wy) *wy = (Coord)(a[1] + t * (b[1] - a[1]));
}
