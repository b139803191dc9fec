/* SPDX-License-Identifier: MIT */
/*
 * bands_int.h - what the recording side (bands.c), the drawing side
 * (band_draw.c) and the worker pool (band_pool.c) of parallel
 * rasterization share: the batch and the layout of its commands.
 */
#ifndef IGL_TILES_INT_H
#define IGL_TILES_INT_H

#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/types.h>

#include "bands.h"

/* Rows a band holds: a 1280-pixel band is 320 KB of colour and z. */
#define BAND_ROWS 32
/* Estimated work (pixels touched, plus a fixed cost a primitive) that
 * makes a batch worth handing to an idle pool. */
#define SUBMIT_WORK (128.0 * 1024.0)

/* ---- a batch's commands, as bands.c records and band_draw.c reads them */

enum cmd_kind { CMD_POLYGON, CMD_LINE, CMD_POINT, CMD_FILL, CMD_JOB };

/* Where and how a run of primitives draws: the target and mode as given,
 * less what belongs to one primitive (struct prim_fields), the pattern
 * copied into the arena (its offset; 0 for none).  So a run of Gouraud
 * or flat polygons shares one state, and a band's thread takes it once
 * rather than once a polygon. */
struct cmd_state {
    struct igl_raster_target t;
    struct igl_raster_mode m;
    size_t pattern;
    size_t pattern_bytes;
};

/* The mode's fields that differ from one primitive to the next: a flat
 * primitive's colour and a styled segment's phase (raster.h).  Each
 * command records those it uses (a line all of them, polygons and points
 * the colour); its state keeps them zero. */
struct prim_fields {
    float flat_color[4];
    int ls_origin_set;
    double ls_origin[2];
    int64_t ls_phase;
};

/* n and its own fields, then (at POLYGON_HEADER, aligned for them) z[n],
 * color[n][4], X[n], Y[n] */
struct polygon_data {
    int n;
    float flat_color[4];
};
#define POLYGON_HEADER 32
_Static_assert(sizeof(struct polygon_data) <= POLYGON_HEADER,
               "a polygon's header fits before its arrays");

struct line_data {
    float p0[2], p1[2];
    double z0, z1;
    float c0[4], c1[4];
    int width;
    struct prim_fields own;
};

struct point_data {
    float p[2];
    double z;
    float c[4];
    float flat_color[4];
};

struct fill_data {
    struct igl_band_fill f;    /* f.m is the state's mode */
};

/* A set-up job (bands.h): where its run's state lies, then (at
 * JOB_HEADER) the job's own bytes. */
struct job_data {
    size_t state;               /* arena offset of its struct job_state */
};
#define JOB_HEADER 8

/* The state a run of set-up jobs shares: the function and, at
 * JOB_STATE_HEADER, its state's bytes. */
struct job_state {
    igl_band_setup_fn *fn;
    size_t bytes;
};
#define JOB_STATE_HEADER 16

#define ALIGN 16

/* One recorded primitive: its kind and where its state and data lie in
 * the batch's arena (offsets: an arena stays far below 4 GB, since a
 * batch is handed over past BATCH_BYTES and arena_take refuses more). */
struct igl_cmd {
    uint32_t kind;
    uint32_t state, data;
};

/* The commands reaching one band, in drawing order, each a copy: a
 * band's thread reads one list straight through (which the hardware
 * prefetches) instead of looking each command up, a miss on a line the
 * program's core wrote. */
struct igl_band {
    struct igl_cmd *cmd;
    size_t n, cap;
};

/* Each batch on cache lines of its own (CACHE_LINE), and the band
 * state's fields that the program's thread writes for every primitive
 * on others than those the drawing threads write: a line both write
 * moves between their cores at every primitive (false sharing), and a
 * 2-core machine drew small triangles slower with two threads than with
 * one. */
#define CACHE_LINE 64

/* Asks for line p in this core's cache, ready to be written, and goes on
 * (a hint: it never faults).  The program's thread writes a batch's
 * arena and lists again two batches after a drawing thread read them, so
 * their lines sit shared in that thread's core.  A store to such a line
 * waits for the other core to give it up, a round trip (385-500 ns on
 * the 2-core machine of docs/design.md) during which the stores behind it
 * wait too: asked for ahead, the round trips overlap.  PREFETCHW is
 * written out because compilers emit it for __builtin_prefetch(p, 1)
 * only when told the CPU has it; x86-64 processors without it run it as
 * a no-op. */
static inline void prefetch_write(const void *p)
{
#if defined(__x86_64__) || defined(__i386__)
    __asm__ volatile("prefetchw %0" : : "m"(*(const char *)p));
#else
    __builtin_prefetch(p, 1);
#endif
}

struct igl_batch {
    _Alignas(CACHE_LINE) char *arena;
    size_t used, arena_cap;
    size_t ncmds;               /* commands recorded */
    struct igl_band *bands;
    size_t nbands, bands_cap;
    int width, height;          /* the largest framebuffer drawn into */
    size_t last_state;          /* arena offset, for reuse */
    size_t last_job_state;      /* the same for set-up jobs */
    size_t last_target_state;   /* and for their commands (no mode) */
    unsigned long last_job_name; /* what its bytes are called */
    double work;                /* estimated pixels touched */
};

struct igl_bands {
    struct igl_context *c;
    int threads;                /* rasterizing threads; 1 draws at once */
    struct igl_batch batch[2];
    /* the program's thread's */
    _Alignas(CACHE_LINE) struct igl_batch *rec; /* the one being recorded */
    unsigned long job_names;    /* the last name given a job state */
    /* The program's thread is recording or syncing (its signal handlers
     * may run meanwhile; the workers take no signals). */
    volatile sig_atomic_t inside;

    /* the pool: lock guards everything below but busy, a hint read
     * without it */
    _Alignas(CACHE_LINE) pthread_mutex_t lock;
    pthread_cond_t wake;        /* a batch for the workers, or quit */
    pthread_cond_t done;        /* the running batch is drawn */
    pthread_t *workers;
    int nworkers;
    int quit;
    struct igl_batch *running;  /* NULL when idle */
    size_t next_band, top_band;  /* the bands not yet claimed */
    size_t bands_left;
    atomic_int busy;
};

/* The context's band state, created on first use (NULL when memory runs
 * out: then everything is drawn at once). */
struct igl_bands *igl_bands_get(struct igl_context *c);

/* Whether a batch is being drawn (a hint: it may end any moment). */
int igl_pool_busy(struct igl_bands *tl);

/* Hands the recording batch to the pool, after waiting for the one it
 * draws; recording goes on in the other batch. */
void igl_bands_submit(struct igl_context *c, struct igl_bands *tl);

/* ---- band_draw.c ------------------------------------------------------ */

/* Does the clear f on the rectangle r (inside t's clip) of t. */
void igl_band_fill_rect(const struct igl_raster_target *t,
                        const struct igl_rect *r,
                        const struct igl_band_fill *f);

/* Whether the batch holds so little work that waiting for threads to
 * draw it would cost more than drawing it. */
int igl_batch_small(const struct igl_batch *b);
void igl_batch_draw_band(const struct igl_batch *b, size_t band,
                         struct igl_raster_work *work);
void igl_batch_clear(struct igl_batch *b);

#endif
