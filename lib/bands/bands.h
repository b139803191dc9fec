/* SPDX-License-Identifier: MIT */
/*
 * bands.h - parallel rasterization.  Primitives that reach the raster
 * stage are recorded into a batch, binned into horizontal bands of the
 * framebuffer and drawn band by band by a pool of worker threads, each
 * band by one thread in the order the program drew, so every pixel gets
 * exactly the value it gets when drawn at once.  With one thread
 * everything is drawn at once, as before.
 *
 * Whatever touches the framebuffer other than through these calls (reads,
 * pixel writes, text, frame output, swapping, freeing buffers) goes
 * through the framebuffer door (frame.h), which calls igl_bands_sync
 * first; nothing else calls it.
 */
#ifndef IGL_TILES_H
#define IGL_TILES_H

#include "context.h"
#include "raster.h"

/* The rasterizing threads in use (IRISGL_THREADS, or the cores this
 * process may run on), and setting them: 1 draws on the calling thread.
 * Setting waits for the work already recorded. */
int igl_bands_threads(struct igl_context *c);
void igl_bands_set_threads(struct igl_context *c, int n);

/* The raster stage's calls (raster.h) and clears, recorded when threads
 * draw, else drawn at once.  Everything they point to is copied. */
void igl_bands_polygon(struct igl_context *c,
                       const struct igl_raster_target *t,
                       const struct igl_raster_mode *m,
                       const struct igl_raster_polygon *p);
void igl_bands_line(struct igl_context *c, const struct igl_raster_target *t,
                    const struct igl_raster_mode *m,
                    const float p0[2], double z0, const float c0[4],
                    const float p1[2], double z1, const float c1[4],
                    int width);
void igl_bands_point(struct igl_context *c, const struct igl_raster_target *t,
                     const struct igl_raster_mode *m, const float p[2],
                     double z, const float col[4]);
/* A clear: the draw buffers take rgba and/or the z buffer z; through
 * m's write mask and pattern when masked (clear(3G)). */
struct igl_band_fill {
    int do_color, do_z, masked;
    uint32_t rgba;
    int32_t z;
    struct igl_raster_mode m;
};

/* A clear of t's clip rectangle. */
void igl_bands_fill(struct igl_context *c, const struct igl_raster_target *t,
                    const struct igl_band_fill *f);

/* ---- set-up on the drawing threads ----
 * A polygon's last steps before the rasterizer (the window mapping,
 * snapping, facing, its colours and mode) may be left to the drawing
 * threads: the caller records a job and its state (both copied) with
 * the function that sets it up, and each band the polygon may reach
 * runs the function when it comes to the job, in drawing order, and
 * draws what it makes.  The function sees only what was recorded, so the
 * program may change any state meanwhile; it must give the bits the
 * caller's own steps give (docs/design.md, "Set-up on the drawing
 * threads"). */

/* Where a set-up function's polygon goes. */
struct igl_band_out;

/* Sets up one job (state and job as recorded) and hands its polygon, if
 * one is left to draw, to igl_band_out_polygon.  Runs on any thread, as
 * often as the polygon's bands: it may read nothing but its arguments. */
typedef void igl_band_setup_fn(const void *state, const void *job,
                               struct igl_band_out *out);

/* Whether polygons may be left to the threads now: the threads draw and
 * the program's thread is not inside the bands (a signal handler's
 * drawing).  A cheap test, made before building a job. */
int igl_bands_defer_open(struct igl_context *c);

/* Records a job drawing into t whose polygon lies inside the window
 * pixels box (x0, x1, y0, y1; within a pixel of its snapped vertices):
 * 1, or 0 when it cannot (no threads, memory), and the caller then takes
 * the polygon its own way.  *name is where the caller keeps the name the
 * bands give state's bytes: 0 for bytes not named yet (the bands then
 * compare them with the last job's and name them), and while it stays,
 * the bands take the bytes for the ones they named, uncompared.  So the
 * caller zeroes it whenever it changes the bytes. */
int igl_bands_defer_polygon(struct igl_context *c,
                            const struct igl_raster_target *t,
                            const double box[4], igl_band_setup_fn *fn,
                            const void *state, size_t state_bytes,
                            unsigned long *name, const void *job,
                            size_t job_bytes);

/* How many bands would run a job drawing into t whose polygon lies
 * inside box (as igl_bands_defer_polygon takes them): 0 when none.  A
 * caller may do once what each of them would do again. */
int igl_bands_job_reach(const struct igl_raster_target *t,
                        const double box[4]);

/* From a set-up function: its polygon, drawn with mode m. */
void igl_band_out_polygon(struct igl_band_out *out,
                          const struct igl_raster_mode *m,
                          const struct igl_raster_polygon *p);

/* Returns when everything recorded so far is in the framebuffer. */
void igl_bands_sync(struct igl_context *c);

#endif
