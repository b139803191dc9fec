/* SPDX-License-Identifier: MIT */
/*
 * bands.c - recording primitives into batches (band_draw.c draws a
 * batch band by band, band_pool.c hands batches to the threads).
 *
 * A batch is an arena of copied primitives (their target, mode and
 * vertices) and, for each horizontal band of BAND_ROWS framebuffer rows,
 * the list of primitives whose rows reach it, in the order the program
 * drew them.  A band is drawn by one thread through the raster stage's
 * tile window (raster.h), which writes only the band's pixels and gives
 * each of them the value it gets untiled: so pixels do not depend on how
 * many threads draw, and a band's colour and z stay in cache while all
 * of the batch's work on it is done, clears included.
 *
 * The main thread hands a batch to the pool (band_pool.c) as soon as it
 * holds enough work and the pool is idle, and goes on transforming the
 * next primitives into the other batch meanwhile; a batch that grows
 * past a bound while the pool is busy waits for it, so queued memory
 * stays bounded.  docs/design.md, "Parallel rasterization", says why.
 */
#include "bands.h"

#include <stdlib.h>
#include <string.h>

#include "base.h"
#include "bands_int.h"

/* The bounds past which a batch waits for a busy pool rather than
 * growing, and the fixed cost counted a primitive (SUBMIT_WORK:
 * bands_int.h). */
#define PRIMITIVE_WORK 64.0
#define BATCH_BYTES ((size_t)8 << 20)
#define BATCH_COMMANDS ((size_t)1 << 16)
/* Primitives whose per-band cost grows with their size rather than with
 * the band's pixels: polygons of more vertices, and lines reaching more
 * rows, are drawn whole (see their callers). */
#define MANY_VERTICES 64
#define LONG_LINE_ROWS (3.0 * BAND_ROWS)
/* How far ahead of its writes the recording asks for the arena's lines
 * and a band list's (prefetch_write, bands_int.h): some four polygons. */
#define ARENA_AHEAD ((size_t)8 * CACHE_LINE)
#define LIST_AHEAD ((size_t)4 * CACHE_LINE / sizeof(struct igl_cmd))


/* Room for size bytes in the arena: the offset, or 0 when memory runs
 * out. */
static size_t arena_take(struct igl_batch *b, size_t size)
{
    size_t at = (b->used + ALIGN - 1) & ~(size_t)(ALIGN - 1);
    if (at < ALIGN)
        at = ALIGN;
    if (at + size < at || at + size > UINT32_MAX)
        return 0;
    char *a = igl_grow(b->arena, &b->arena_cap, at + size, 1);
    if (!a)
        return 0;
    b->arena = a;
    /* each line from the old end's to the new end's, ARENA_AHEAD on */
    for (size_t line = (b->used + ARENA_AHEAD) & ~(size_t)(CACHE_LINE - 1);
         line < at + size + ARENA_AHEAD && line < b->arena_cap;
         line += CACHE_LINE)
        prefetch_write(a + line);
    b->used = at + size;
    return at;
}

/* m less its primitive's own fields (struct prim_fields) and pattern
 * pointer: what a state keeps. */
static void state_mode(const struct igl_raster_mode *m,
                       struct igl_raster_mode *out)
{
    *out = *m;
    out->pattern = NULL;
    memset(out->flat_color, 0, sizeof out->flat_color);
    out->ls_origin_set = 0;
    out->ls_origin[0] = out->ls_origin[1] = 0.0;
    out->ls_phase = 0;
}

/* The batch's state for t and m: the last one when they are the same
 * but for the primitive's own fields. */
static size_t state_for(struct igl_batch *b, const struct igl_raster_target *t,
                        const struct igl_raster_mode *m)
{
    size_t bytes = m->pattern
        ? (size_t)m->pattern_size * (size_t)(m->pattern_size / 16) *
          sizeof *m->pattern : 0;
    size_t at, pat = 0;
    struct cmd_state *s;
    struct igl_raster_mode key;
    state_mode(m, &key);
    if (b->last_state) {
        s = (struct cmd_state *)(b->arena + b->last_state);
        if (memcmp(&s->m, &key, sizeof key) == 0 &&
            memcmp(&s->t, t, sizeof *t) == 0 &&
            s->pattern_bytes == bytes &&
            (!bytes || memcmp(b->arena + s->pattern, m->pattern, bytes) == 0))
            return b->last_state;
    }
    if (!(at = arena_take(b, sizeof *s)))
        return 0;
    if (bytes && !(pat = arena_take(b, bytes)))
        return 0;
    s = (struct cmd_state *)(b->arena + at);
    memset(s, 0, sizeof *s);
    s->t = *t;
    s->m = key;
    s->pattern = pat;
    s->pattern_bytes = bytes;
    if (bytes)
        memcpy(b->arena + pat, m->pattern, bytes);
    b->last_state = at;
    return at;
}

/* Rows lo..hi (window pixels, any doubles) as bands of the batch, cut
 * to the clip rectangle; 0 when they miss it. */
static int band_range(const struct igl_raster_target *t, double lo, double hi,
                      size_t *b0, size_t *b1)
{
    double bottom = t->clip.bottom, top = t->clip.top;
    if (!(lo >= bottom))
        lo = bottom;
    if (!(hi <= top))
        hi = top;
    if (lo > hi)
        return 0;
    *b0 = (size_t)lo / BAND_ROWS;
    *b1 = (size_t)hi / BAND_ROWS;
    return 1;
}

/* The batch's bands cover t's framebuffer: 0, or -1 when the batch must
 * first be drawn (a larger framebuffer than its bands) or memory runs
 * out. */
static int bands_cover(struct igl_batch *b, const struct igl_raster_target *t)
{
    size_t need = ((size_t)t->height + BAND_ROWS - 1) / BAND_ROWS;
    if (b->ncmds && (t->height > b->height || t->width > b->width))
        return -1;
    if (need <= b->nbands && b->ncmds)
        return 0;
    if (need > b->bands_cap) {
        size_t old = b->bands_cap;
        struct igl_band *bd = igl_grow(b->bands, &b->bands_cap, need,
                                       sizeof *bd);
        if (!bd)
            return -1;
        b->bands = bd;
        memset(bd + old, 0, (b->bands_cap - old) * sizeof *bd);
    }
    if (need > b->nbands)
        b->nbands = need;
    if (t->width > b->width)
        b->width = t->width;
    if (t->height > b->height)
        b->height = t->height;
    return 0;
}

/* Records one command reaching bands b0..b1: 0, or -1 (nothing recorded)
 * when memory runs out. */
static int add_cmd(struct igl_batch *b, int kind, size_t state, size_t data,
                   size_t b0, size_t b1, double work)
{
    struct igl_cmd cm = { (uint32_t)kind, (uint32_t)state, (uint32_t)data };
    for (size_t i = b0; i <= b1; i++) {
        struct igl_band *bd = &b->bands[i];
        struct igl_cmd *list = igl_grow(bd->cmd, &bd->cap, bd->n + 1,
                                        sizeof *list);
        if (!list)
            return -1;
        bd->cmd = list;
    }
    for (size_t i = b0; i <= b1; i++) {
        struct igl_band *bd = &b->bands[i];
        if (bd->n + LIST_AHEAD < bd->cap)
            prefetch_write(&bd->cmd[bd->n + LIST_AHEAD]);
        bd->cmd[bd->n++] = cm;
    }
    b->ncmds++;
    b->work += work;
    return 0;
}

/* After a command: hands the batch to an idle pool once it holds enough
 * work, or to a busy one (waiting for it) once it is large. */
static void after_record(struct igl_context *c, struct igl_bands *tl)
{
    struct igl_batch *b = tl->rec;
    if (b->work >= SUBMIT_WORK && !igl_pool_busy(tl))
        igl_bands_submit(c, tl);
    else if (b->used >= BATCH_BYTES || b->ncmds >= BATCH_COMMANDS)
        igl_bands_submit(c, tl);
    tl->inside = 0;
}

static void leave(struct igl_context *c)
{
    c->work.bands->inside = 0;
}

/* The recording batch, ready for a command on t; NULL when threads are
 * off (draw at once).  The band state is marked in use until leave(): a
 * signal handler that writes a frame (pace.c) must not sync then. */
static struct igl_batch *recording(struct igl_context *c,
                                   const struct igl_raster_target *t)
{
    struct igl_bands *tl = igl_bands_get(c);
    if (!tl || tl->threads <= 1 || tl->inside)
        return NULL;
    if (bands_cover(tl->rec, t) < 0) {
        igl_bands_submit(c, tl);
        if (bands_cover(tl->rec, t) < 0)
            return NULL;
    }
    tl->inside = 1;
    return tl->rec;
}

/* When recording failed (memory): everything recorded is drawn, then
 * the caller draws this primitive at once. */
static void record_failed(struct igl_context *c, struct igl_batch *b,
                          size_t used)
{
    b->used = used;
    b->last_state = 0;
    b->last_job_state = 0;
    b->last_target_state = 0;
    leave(c);
    igl_bands_sync(c);
}

void igl_bands_polygon(struct igl_context *c,
                       const struct igl_raster_target *t,
                       const struct igl_raster_mode *m,
                       const struct igl_raster_polygon *p)
{
    struct igl_batch *b;
    size_t used, state, data, b0, b1, n = (size_t)p->n;
    int32_t ymin, ymax, xmin, xmax;
    char *d;
    /* Each band sets up all of a polygon's edges: one of many vertices
     * is drawn whole, after what came before it. */
    if (p->n > MANY_VERTICES)
        igl_bands_sync(c);
    if (p->n <= 0 || p->n > MANY_VERTICES || !(b = recording(c, t))) {
        igl_raster_fill_polygon(t, m, p);
        return;
    }
    ymin = ymax = p->Y[0];
    xmin = xmax = p->X[0];
    for (int i = 1; i < p->n; i++) {
        if (p->Y[i] < ymin) ymin = p->Y[i];
        if (p->Y[i] > ymax) ymax = p->Y[i];
        if (p->X[i] < xmin) xmin = p->X[i];
        if (p->X[i] > xmax) xmax = p->X[i];
    }
    /* a row more each way than the rows whose centres it spans */
    if (!band_range(t, (double)ymin / IGL_SUBPIXEL_ONE - 1.0,
                    (double)ymax / IGL_SUBPIXEL_ONE + 1.0, &b0, &b1)) {
        leave(c);
        return;
    }
    used = b->used;
    if (!(state = state_for(b, t, m)) ||
        !(data = arena_take(b, POLYGON_HEADER +
                               n * (sizeof *p->z + sizeof *p->color +
                                    2 * sizeof *p->X))))
        goto failed;
    d = b->arena + data;
    ((struct polygon_data *)d)->n = p->n;
    memcpy(((struct polygon_data *)d)->flat_color, m->flat_color,
           sizeof m->flat_color);
    d += POLYGON_HEADER;
    memcpy(d, p->z, n * sizeof *p->z);
    d += n * sizeof *p->z;
    memcpy(d, p->color, n * sizeof *p->color);
    d += n * sizeof *p->color;
    memcpy(d, p->X, n * sizeof *p->X);
    d += n * sizeof *p->X;
    memcpy(d, p->Y, n * sizeof *p->Y);
    if (add_cmd(b, CMD_POLYGON, state, data, b0, b1,
                PRIMITIVE_WORK + ((double)xmax - xmin) *
                ((double)ymax - ymin) / (IGL_SUBPIXEL_ONE * IGL_SUBPIXEL_ONE)) < 0)
        goto failed;
    after_record(c, c->work.bands);
    return;
failed:
    record_failed(c, b, used);
    igl_raster_fill_polygon(t, m, p);
}

void igl_bands_line(struct igl_context *c, const struct igl_raster_target *t,
                    const struct igl_raster_mode *m,
                    const float p0[2], double z0, const float c0[4],
                    const float p1[2], double z1, const float c1[4],
                    int width)
{
    struct igl_batch *b;
    size_t used, state, data, b0, b1;
    struct line_data *l;
    double lo = p0[1] < p1[1] ? p0[1] : p1[1];
    double hi = p0[1] < p1[1] ? p1[1] : p0[1];
    double margin = (double)(width > 1 ? width : 1) + 2.0;
    /* Each band walks a line from its start: a long one reaching many
     * bands is drawn whole, after what came before it. */
    int whole = !(hi - lo <= LONG_LINE_ROWS);
    if (whole)
        igl_bands_sync(c);
    if (whole || !(b = recording(c, t))) {
        igl_raster_line(t, m, p0, z0, c0, p1, z1, c1, width);
        return;
    }
    if (!band_range(t, lo - margin, hi + margin, &b0, &b1)) {
        leave(c);
        return;
    }
    used = b->used;
    if (!(state = state_for(b, t, m)) ||
        !(data = arena_take(b, sizeof *l)))
        goto failed;
    l = (struct line_data *)(b->arena + data);
    memcpy(l->p0, p0, sizeof l->p0);
    memcpy(l->p1, p1, sizeof l->p1);
    memcpy(l->c0, c0, sizeof l->c0);
    memcpy(l->c1, c1, sizeof l->c1);
    l->z0 = z0;
    l->z1 = z1;
    l->width = width;
    memcpy(l->own.flat_color, m->flat_color, sizeof m->flat_color);
    l->own.ls_origin_set = m->ls_origin_set;
    l->own.ls_origin[0] = m->ls_origin[0];
    l->own.ls_origin[1] = m->ls_origin[1];
    l->own.ls_phase = m->ls_phase;
    if (add_cmd(b, CMD_LINE, state, data, b0, b1,
                PRIMITIVE_WORK + (hi - lo) * margin) < 0)
        goto failed;
    after_record(c, c->work.bands);
    return;
failed:
    record_failed(c, b, used);
    igl_raster_line(t, m, p0, z0, c0, p1, z1, c1, width);
}

void igl_bands_point(struct igl_context *c, const struct igl_raster_target *t,
                     const struct igl_raster_mode *m, const float p[2],
                     double z, const float col[4])
{
    struct igl_batch *b = recording(c, t);
    size_t used, state, data, b0, b1;
    struct point_data *pt;
    if (!b) {
        igl_raster_point(t, m, p, z, col);
        return;
    }
    if (!band_range(t, (double)p[1] - 2.0, (double)p[1] + 2.0, &b0, &b1)) {
        leave(c);
        return;
    }
    used = b->used;
    if (!(state = state_for(b, t, m)) ||
        !(data = arena_take(b, sizeof *pt)))
        goto failed;
    pt = (struct point_data *)(b->arena + data);
    memcpy(pt->p, p, sizeof pt->p);
    memcpy(pt->c, col, sizeof pt->c);
    pt->z = z;
    memcpy(pt->flat_color, m->flat_color, sizeof m->flat_color);
    if (add_cmd(b, CMD_POINT, state, data, b0, b1, PRIMITIVE_WORK) < 0)
        goto failed;
    after_record(c, c->work.bands);
    return;
failed:
    record_failed(c, b, used);
    igl_raster_point(t, m, p, z, col);
}

void igl_bands_fill(struct igl_context *c, const struct igl_raster_target *t,
                    const struct igl_band_fill *f)
{
    struct igl_batch *b = recording(c, t);
    size_t used, state, data, b0, b1;
    struct fill_data *fd;
    if (!b) {
        igl_band_fill_rect(t, &t->clip, f);
        return;
    }
    if (!band_range(t, t->clip.bottom, t->clip.top, &b0, &b1)) {
        leave(c);
        return;
    }
    used = b->used;
    if (!(state = state_for(b, t, &f->m)) ||
        !(data = arena_take(b, sizeof *fd)))
        goto failed;
    fd = (struct fill_data *)(b->arena + data);
    fd->f = *f;
    fd->f.m.pattern = NULL;
    /* Clears cost little once a band is in cache: a primitive's worth
     * each band, so a clear alone does not send a batch off. */
    if (add_cmd(b, CMD_FILL, state, data, b0, b1,
                PRIMITIVE_WORK * (double)(b1 - b0 + 1)) < 0)
        goto failed;
    after_record(c, c->work.bands);
    return;
failed:
    record_failed(c, b, used);
    igl_band_fill_rect(t, &t->clip, f);
}


/* ---- set-up jobs -------------------------------------------------------- */

int igl_bands_defer_open(struct igl_context *c)
{
    struct igl_bands *tl = c->work.bands;
    return tl && tl->threads > 1 && !tl->inside;
}

/* The batch's job state for fn and state (named *name): the last one
 * when the same. */
static size_t job_state_for(struct igl_bands *tl, struct igl_batch *b,
                            igl_band_setup_fn *fn, const void *state,
                            size_t bytes, unsigned long *name)
{
    struct job_state *js;
    size_t at;
    if (b->last_job_state) {
        js = (struct job_state *)(b->arena + b->last_job_state);
        if (*name && *name == b->last_job_name && js->fn == fn)
            return b->last_job_state;
        if (js->fn == fn && js->bytes == bytes &&
            memcmp((char *)js + JOB_STATE_HEADER, state, bytes) == 0) {
            if (!*name)
                *name = ++tl->job_names;
            b->last_job_name = *name;
            return b->last_job_state;
        }
    }
    if (!(at = arena_take(b, JOB_STATE_HEADER + bytes)))
        return 0;
    js = (struct job_state *)(b->arena + at);
    js->fn = fn;
    js->bytes = bytes;
    memcpy((char *)js + JOB_STATE_HEADER, state, bytes);
    if (!*name)
        *name = ++tl->job_names;
    b->last_job_state = at;
    b->last_job_name = *name;
    return at;
}

/* A job's rows: like a recorded polygon's, a row more each way than
 * the rows whose centres it spans, and a little for snapping. */
static int job_bands(const struct igl_raster_target *t, const double box[4],
                     size_t *b0, size_t *b1)
{
    return band_range(t, box[2] - 1.25, box[3] + 1.25, b0, b1);
}

int igl_bands_job_reach(const struct igl_raster_target *t,
                        const double box[4])
{
    size_t b0, b1;
    if (!(box[2] <= box[3]) || !(box[3] - box[2] < 1e9) ||
        !job_bands(t, box, &b0, &b1))
        return 0;
    return (int)(b1 - b0 + 1);
}

int igl_bands_defer_polygon(struct igl_context *c,
                            const struct igl_raster_target *t,
                            const double box[4], igl_band_setup_fn *fn,
                            const void *state, size_t state_bytes,
                            unsigned long *name, const void *job,
                            size_t job_bytes)
{
    static const struct igl_raster_mode no_mode;
    struct igl_batch *b;
    size_t used, st, js, data, b0, b1;
    if (!(box[0] <= box[1]) || !(box[2] <= box[3]) ||
        !(box[1] - box[0] < 1e9) || !(box[3] - box[2] < 1e9) ||
        !(b = recording(c, t)))
        return 0;
    if (!job_bands(t, box, &b0, &b1)) {
        leave(c);
        return 1;               /* it reaches none of the clip's rows */
    }
    used = b->used;
    /* the jobs' commands share a state of their target alone (the mode
     * is the job's own), so only the target need be compared */
    st = b->last_target_state;
    if (!st || memcmp(&((struct cmd_state *)(b->arena + st))->t, t,
                      sizeof *t) != 0)
        b->last_target_state = st = state_for(b, t, &no_mode);
    if (!st ||
        !(js = job_state_for(c->work.bands, b, fn, state, state_bytes,
                             name)) ||
        !(data = arena_take(b, JOB_HEADER + job_bytes)))
        goto failed;
    ((struct job_data *)(b->arena + data))->state = js;
    memcpy(b->arena + data + JOB_HEADER, job, job_bytes);
    if (add_cmd(b, CMD_JOB, st, data, b0, b1,
                PRIMITIVE_WORK + (box[1] - box[0]) * (box[3] - box[2])) < 0)
        goto failed;
    after_record(c, c->work.bands);
    return 1;
failed:
    record_failed(c, b, used);
    return 0;
}
