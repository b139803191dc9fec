/* SPDX-License-Identifier: MIT */
/*
 * band_draw.c - the drawing side of parallel rasterization: a recorded
 * batch drawn one band at a time through the raster stage's tile window
 * (raster.h), on whichever thread the pool (band_pool.c) gives the band;
 * emptying batches; and the clear, the one command drawn
 * here rather than by the raster stage.  bands.c records what is drawn.
 */
#include "bands.h"

#include <stdlib.h>
#include <string.h>

#include "bands_int.h"

/* ---- batches ---------------------------------------------------------- */

void igl_batch_clear(struct igl_batch *b)
{
    b->used = ALIGN;            /* offset 0 means "none" */
    b->ncmds = 0;
    b->last_state = 0;
    b->last_job_state = 0;
    b->last_target_state = 0;
    b->work = 0.0;
    for (size_t i = 0; i < b->nbands; i++)
        b->bands[i].n = 0;
    b->nbands = 0;
    b->width = b->height = 0;
}

/* ---- clears ----------------------------------------------------------- */

/* Fills the rectangle [x0, x0+n) x [y0, y1] of a w-wide buffer with one
 * 32-bit value: the first row from its first few values by copies of
 * what is filled so far, doubling, the others copied from it, since
 * memcpy moves memory faster than any loop here (clears are a large part
 * of a frame: 1280x1024 colour and z, and each band's clear fills a
 * first row of its own: a loop a value at a time was most of a band
 * clear's instructions). */
static void fill_block(uint32_t *buf, int w, int x0, int n, int y0, int y1,
                       uint32_t v)
{
    uint32_t *first = buf + (size_t)y0 * (size_t)w + (size_t)x0;
    int filled = n < 8 ? n : 8;
    for (int i = 0; i < filled; i++)
        first[i] = v;
    while (filled < n) {
        int more = filled < n - filled ? filled : n - filled;
        memcpy(first + filled, first, (size_t)more * sizeof *first);
        filled += more;
    }
    for (int y = y0 + 1; y <= y1; y++)
        memcpy(buf + (size_t)y * (size_t)w + (size_t)x0, first,
               (size_t)n * sizeof *first);
}

/* The same through a write mask (bits in m->keepmask stay as they are)
 * and a pattern (clear(3G)). */
static void fill_block_masked(uint32_t *buf, int w, int x0, int n, int y0,
                              int y1, uint32_t v,
                              const struct igl_raster_mode *m)
{
    uint32_t keep = m->keepmask;
    for (int y = y0; y <= y1; y++) {
        uint32_t *row = buf + (size_t)y * (size_t)w + (size_t)x0;
        for (int i = 0; i < n; i++)
            if (!m->pattern || igl_raster_pattern_on(m, x0 + i, y))
                row[i] = (v & ~keep) | (row[i] & keep);
    }
}

void igl_band_fill_rect(const struct igl_raster_target *t,
                        const struct igl_rect *r,
                        const struct igl_band_fill *f)
{
    int n = r->right - r->left + 1;
    for (int b = 0; b < 2 && f->do_color; b++) {
        if (!t->color[b])
            continue;
        if (f->masked)
            fill_block_masked(t->color[b], t->width, r->left, n, r->bottom,
                              r->top, f->rgba, &f->m);
        else
            fill_block(t->color[b], t->width, r->left, n, r->bottom, r->top,
                       f->rgba);
    }
    if (f->do_z)
        fill_block((uint32_t *)t->z, t->width, r->left, n, r->bottom, r->top,
                   (uint32_t)f->z);
}

/* ---- drawing one band ------------------------------------------------- */

/* Where a set-up job's polygon goes (bands.h): the band's target, its
 * tile window set to the band. */
struct igl_band_out {
    const struct igl_raster_target *t;
};

/* Limits t to band's rows: the tile window (raster.h); 0 when the band
 * misses t's clip rectangle. */
static int band_target(struct igl_raster_target *t, size_t band)
{
    long bottom = (long)band * BAND_ROWS, top = bottom + BAND_ROWS - 1;
    t->tile = t->clip;
    if (t->tile.bottom < bottom)
        t->tile.bottom = (int)bottom;
    if (t->tile.top > top)
        t->tile.top = (int)top;
    return t->tile.bottom <= t->tile.top;
}

/* A band's thread's copy of the state its commands draw with, taken
 * again only when a command's state differs from the last one's. */
struct band_state {
    size_t state;               /* arena offset, 0 before the first */
    int drawable;               /* the band meets the state's clip */
    struct igl_raster_target t;
    struct igl_raster_mode m;
};

static void take_state(const struct igl_batch *b, size_t state, size_t band,
                       struct igl_raster_work *work, struct band_state *bs)
{
    const struct cmd_state *s = (const struct cmd_state *)(b->arena + state);
    bs->state = state;
    bs->t = s->t;
    bs->m = s->m;
    if (s->pattern)
        bs->m.pattern = (const unsigned short *)(b->arena + s->pattern);
    bs->t.work = work;
    bs->drawable = band_target(&bs->t, band);
}

/* Draws one command, its own fields (struct prim_fields) put into the
 * band's copy of its state's mode first. */
static void draw_cmd(const struct igl_batch *b, const struct igl_cmd *cm,
                     struct band_state *bs)
{
    const char *d = b->arena + cm->data;
    const struct igl_raster_target *t = &bs->t;
    struct igl_raster_mode *m = &bs->m;
    switch (cm->kind) {
    case CMD_POLYGON: {
        const struct polygon_data *pd = (const struct polygon_data *)d;
        struct igl_raster_polygon p;
        size_t n = (size_t)pd->n;
        if (m->flat)
            memcpy(m->flat_color, pd->flat_color, sizeof m->flat_color);
        d += POLYGON_HEADER;
        p.n = (int)n;
        p.z = (const double *)d;
        d += n * sizeof *p.z;
        p.color = (const float (*)[4])d;
        d += n * sizeof *p.color;
        p.X = (const int32_t *)d;
        d += n * sizeof *p.X;
        p.Y = (const int32_t *)d;
        igl_raster_fill_polygon(t, m, &p);
        break;
    }
    case CMD_LINE: {
        const struct line_data *l = (const struct line_data *)d;
        memcpy(m->flat_color, l->own.flat_color, sizeof m->flat_color);
        m->ls_origin_set = l->own.ls_origin_set;
        m->ls_origin[0] = l->own.ls_origin[0];
        m->ls_origin[1] = l->own.ls_origin[1];
        m->ls_phase = l->own.ls_phase;
        igl_raster_line(t, m, l->p0, l->z0, l->c0, l->p1, l->z1, l->c1,
                        l->width);
        break;
    }
    case CMD_POINT: {
        const struct point_data *pt = (const struct point_data *)d;
        memcpy(m->flat_color, pt->flat_color, sizeof m->flat_color);
        igl_raster_point(t, m, pt->p, pt->z, pt->c);
        break;
    }
    case CMD_JOB: {
        const struct job_state *js = (const struct job_state *)
            (b->arena + ((const struct job_data *)d)->state);
        struct igl_band_out out = { t };
        js->fn((const char *)js + JOB_STATE_HEADER, d + JOB_HEADER, &out);
        break;
    }
    default: {
        struct igl_band_fill f = ((const struct fill_data *)d)->f;
        f.m = *m;
        igl_band_fill_rect(t, &t->tile, &f);
        break;
    }
    }
}

void igl_band_out_polygon(struct igl_band_out *out,
                          const struct igl_raster_mode *m,
                          const struct igl_raster_polygon *p)
{
    igl_raster_fill_polygon(out->t, m, p);
}

/* How far ahead a band's commands' data is fetched. */
#define PREFETCH_DATA 8

void igl_batch_draw_band(const struct igl_batch *b, size_t band,
                         struct igl_raster_work *work)
{
    const struct igl_band *bd = &b->bands[band];
    struct band_state bs;
    bs.state = 0;
    for (size_t i = 0; i < bd->n; i++) {
        const struct igl_cmd *cm = &bd->cmd[i];
        /* The batch was written on the program's thread, so its lines
         * sit in another core's cache: the data of the commands a few
         * ahead is fetched now (the band's wait was most of its time
         * without). */
        if (i + PREFETCH_DATA < bd->n) {
            const char *ahead = b->arena + bd->cmd[i + PREFETCH_DATA].data;
            __builtin_prefetch(ahead);
            __builtin_prefetch(ahead + 64);
            __builtin_prefetch(ahead + 128);
        }
        if (cm->state != bs.state)
            take_state(b, cm->state, band, work, &bs);
        if (bs.drawable)
            draw_cmd(b, cm, &bs);
    }
}

int igl_batch_small(const struct igl_batch *b)
{
    return b->work < SUBMIT_WORK / 8;
}
