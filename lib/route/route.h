/* SPDX-License-Identifier: MIT */
/*
 * route.h - where a clipped primitive goes: the sinks.  The primitive
 * stage clips a primitive, maps it to window coordinates and hands it to
 * the current sink; which sink that is is chosen when a mode begins or
 * ends (pick, gselect and feedback take the selection sink, select.c;
 * otherwise the draw sink, draw_sink.c), not per primitive.  Also the
 * route's state as the context embeds it: the selection modes, the name
 * stack, picksize, bbox2's culling flag and gentag's
 * counter; and the work areas the pipeline reuses.
 *
 * This header does not include context.h (context.h embeds struct
 * igl_route), so it names the context and window types only.
 */
#ifndef IGL_ROUTE_H
#define IGL_ROUTE_H

#include <stddef.h>

#include "clip.h"
#include "irisgl.h"
#include "raster.h"

struct igl_context;
struct igl_window;
struct igl_select;
struct igl_bands;

/* A sink: what becomes of a primitive that survived clipping, in window
 * coordinates.  The mode m is the fragment mode the primitive is drawn
 * with (flat colour, depth cue and line style phase already in it).
 * Polygons come snapped (1/256 pixel, igl_raster_snap); lines and points
 * as floating window positions, lines with their width. */
struct igl_sink {
    /* Sees each vertex before the clipper does (clip space), or NULL. */
    void (*note_clip)(struct igl_context *c, const float clip[4]);
    void (*polygon)(struct igl_context *c, struct igl_window *w,
                    const struct igl_raster_mode *m,
                    const struct igl_raster_polygon *p);
    void (*line)(struct igl_context *c, struct igl_window *w,
                 const struct igl_raster_mode *m, const float p[2][2],
                 const double z[2], const float *const col[2]);
    void (*point)(struct igl_context *c, struct igl_window *w,
                  const struct igl_raster_mode *m, const float p[2],
                  double z, const float col[4]);
    /* Whether a polygon may skip polygon() and have its last steps done
     * on the drawing threads (bands.h), drawing into the target it fills
     * in: NULL, or 0, when the sink must see its window coordinates. */
    int (*defer_target)(struct igl_context *c, struct igl_window *w,
                        struct igl_raster_target *t);
};

/* The draw sink: the framebuffer, through the bands (draw_sink.c). */
extern const struct igl_sink igl_draw_sink;

/* The name stack (loadname, pushname, popname). */
struct igl_names {
    short names[NAMESTACKDEPTH];
    int depth;
};

/* The route's state (context.h embeds it as c->route). */
struct igl_route {
    const struct igl_sink *sink;        /* NULL: the draw sink */
    struct igl_select *select;          /* NULL when rendering */
    struct igl_names names;
    short pick_size[2];                 /* picksize; 0 = the default */
    int bbox_culled;                    /* bbox2 ended the object's replay */
    Tag next_gentag;                    /* gentag's running counter */
};

/* The projection's inverse the user clip planes were last taken through
 * (primitive_modes.c), with the projection it is the inverse of. */
struct igl_clip_inverse {
    int valid, invertible;
    float projection[4][4];
    double inverse[4][4];
};

/* The work areas the route's stages reuse from one primitive to the
 * next (no allocation per polygon), and the bands (bands.h), NULL until
 * first used (the context embeds them as c->work). */
struct igl_route_work {
    void *scratch[4];                   /* igl_scratch's slots */
    size_t scratch_size[4];
    struct igl_clip_work clip;          /* the clipper's */
    struct igl_raster_work raster;      /* the rasterizer's, this thread */
    struct igl_clip_inverse clip_inverse;
    struct igl_bands *bands;
    int bands_failed;                   /* their set-up ran out of memory */
};

/* The sink primitives go to now. */
static inline const struct igl_sink *igl_route_sink(const struct igl_route *r)
{
    return r->sink ? r->sink : &igl_draw_sink;
}

#endif
