/* SPDX-License-Identifier: MIT */
/*
 * band_pool.c - the worker threads that draw batches (bands.c), and the
 * waiting for them.
 *
 * One batch is drawn at a time, so batches reach the framebuffer in the
 * order they were recorded; its bands go to whichever thread asks next.
 * A thread that waits for the pool (a submit while a batch runs, a sync)
 * draws bands too instead of sleeping.  IRISGL_THREADS sets how many
 * threads draw (default: the cores the process may use), the program's
 * own thread counted: n threads are n - 1 workers and the program's
 * thread, which transforms and records and draws bands whenever it
 * waits.  (n workers beside it made n + 1 threads on n cores: the
 * program's thread was put off its core in the middle of a batch and
 * found its caches cold, and a 2-core machine drew small triangles no
 * faster with two threads than with one.)  1 draws on the calling
 * thread with no pool at all.
 */
#define _GNU_SOURCE             /* sched_getaffinity, CPU_COUNT */
#include "bands_int.h"

#include <sched.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The most threads IRISGL_THREADS or irisgl_set_threads may ask for. */
#define MAX_THREADS 1024

static int cores_available(void)
{
    cpu_set_t set;
    long n;
    if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
        return CPU_COUNT(&set);
    n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (n < MAX_THREADS ? (int)n : MAX_THREADS) : 1;
}

/* ---- fork ------------------------------------------------------------- */

/* fork() copies only the calling thread: the child must not wait for
 * workers it does not have.  The handlers take no argument, so the
 * band state they act on are kept here, set once by the first igl_bands_get. */
static struct igl_bands *fork_bands;

static void wait_idle_locked(struct igl_bands *tl,
                             struct igl_raster_work *work);

static void before_fork(void)
{
    struct igl_bands *tl = fork_bands;
    if (!tl)
        return;
    pthread_mutex_lock(&tl->lock);
    wait_idle_locked(tl, &tl->c->work.raster);
}

static void after_fork_parent(void)
{
    if (fork_bands)
        pthread_mutex_unlock(&fork_bands->lock);
}

static void after_fork_child(void)
{
    struct igl_bands *tl = fork_bands;
    if (!tl)
        return;
    free(tl->workers);
    tl->workers = NULL;
    tl->nworkers = 0;
    pthread_cond_init(&tl->wake, NULL);
    pthread_cond_init(&tl->done, NULL);
    pthread_mutex_unlock(&tl->lock);
}

/* ---- the band state ----------------------------------------------------- */

struct igl_bands *igl_bands_get(struct igl_context *c)
{
    struct igl_bands *tl = c->work.bands;
    long n;
    if (tl || c->work.bands_failed)
        return tl;
    /* aligned as its cache lines are laid out (bands_int.h) */
    if (!(tl = aligned_alloc(CACHE_LINE, sizeof *tl))) {
        c->work.bands_failed = 1;
        return NULL;
    }
    memset(tl, 0, sizeof *tl);
    tl->c = c;
    tl->rec = &tl->batch[0];
    igl_batch_clear(&tl->batch[0]);
    igl_batch_clear(&tl->batch[1]);
    pthread_mutex_init(&tl->lock, NULL);
    pthread_cond_init(&tl->wake, NULL);
    pthread_cond_init(&tl->done, NULL);
    atomic_init(&tl->busy, 0);
    tl->threads = cores_available();
    if (igl_env_long(c, "IRISGL_THREADS", 1, MAX_THREADS, &n) > 0)
        tl->threads = (int)n;
    if (!fork_bands) {
        fork_bands = tl;
        pthread_atfork(before_fork, after_fork_parent, after_fork_child);
    }
    c->work.bands = tl;
    return tl;
}

int igl_pool_busy(struct igl_bands *tl)
{
    return atomic_load_explicit(&tl->busy, memory_order_relaxed);
}

/* ---- drawing bands ---------------------------------------------------- */

/* With the lock held and a band left to claim: claims it and draws it
 * without the lock; the last band done makes the pool idle.  Workers
 * claim from the bottom band up, the program's thread (when it waits)
 * from the top down: so a band tends to be drawn by the same core batch
 * after batch and frame after frame, and its colour and z stay in that
 * core's caches instead of crossing to the other's. */
static void draw_next_band(struct igl_bands *tl, struct igl_raster_work *work,
                           int from_top)
{
    struct igl_batch *b = tl->running;
    size_t band = from_top ? --tl->top_band : tl->next_band++;
    pthread_mutex_unlock(&tl->lock);
    igl_batch_draw_band(b, band, work);
    pthread_mutex_lock(&tl->lock);
    if (--tl->bands_left == 0) {
        tl->running = NULL;
        atomic_store_explicit(&tl->busy, 0, memory_order_relaxed);
        pthread_cond_broadcast(&tl->done);
    }
}

static int band_waiting(const struct igl_bands *tl)
{
    return tl->running && tl->next_band < tl->top_band;
}

/* With the lock held, on the program's thread: returns when no batch
 * runs, drawing bands meanwhile. */
static void wait_idle_locked(struct igl_bands *tl,
                             struct igl_raster_work *work)
{
    while (tl->running) {
        if (band_waiting(tl))
            draw_next_band(tl, work, 1);
        else
            pthread_cond_wait(&tl->done, &tl->lock);
    }
}

static void *worker(void *arg)
{
    struct igl_bands *tl = arg;
    struct igl_raster_work work = { NULL, 0 };
    pthread_mutex_lock(&tl->lock);
    for (;;) {
        while (!tl->quit && !band_waiting(tl))
            pthread_cond_wait(&tl->wake, &tl->lock);
        if (tl->quit)
            break;
        draw_next_band(tl, &work, 0);
    }
    pthread_mutex_unlock(&tl->lock);
    free(work.buf);
    return NULL;
}

/* With the lock held: starts the workers still missing (threads - 1 of
 * them).  A thread that cannot be started leaves its bands to the
 * others, and to the thread that waits. */
static void start_workers(struct igl_bands *tl)
{
    sigset_t all, old;
    pthread_t *p;
    if (tl->nworkers >= tl->threads - 1)
        return;
    if (!(p = realloc(tl->workers, (size_t)tl->threads * sizeof *p)))
        return;
    tl->workers = p;
    /* Workers take no signals: a handler (tempfile.c's) runs on a thread
     * of the program's, which then draws no further. */
    sigfillset(&all);
    pthread_sigmask(SIG_SETMASK, &all, &old);
    while (tl->nworkers < tl->threads - 1) {
        if (pthread_create(&tl->workers[tl->nworkers], NULL, worker, tl)) {
            igl_warn(tl->c, "IRISGL_THREADS", "cannot start a drawing "
                     "thread; drawing with %d", tl->nworkers + 1);
            tl->threads = tl->nworkers + 1;
            break;
        }
        tl->nworkers++;
    }
    pthread_sigmask(SIG_SETMASK, &old, NULL);
}

static void stop_workers(struct igl_bands *tl)
{
    pthread_mutex_lock(&tl->lock);
    tl->quit = 1;
    pthread_cond_broadcast(&tl->wake);
    pthread_mutex_unlock(&tl->lock);
    for (int i = 0; i < tl->nworkers; i++)
        pthread_join(tl->workers[i], NULL);
    pthread_mutex_lock(&tl->lock);
    tl->quit = 0;
    tl->nworkers = 0;
    pthread_mutex_unlock(&tl->lock);
}

void igl_bands_submit(struct igl_context *c, struct igl_bands *tl)
{
    struct igl_batch *b = tl->rec;
    if (!b->ncmds)
        return;
    pthread_mutex_lock(&tl->lock);
    wait_idle_locked(tl, &c->work.raster);
    start_workers(tl);
    tl->running = b;
    tl->next_band = 0;
    tl->top_band = b->nbands;
    tl->bands_left = b->nbands;
    atomic_store_explicit(&tl->busy, 1, memory_order_relaxed);
    pthread_cond_broadcast(&tl->wake);
    pthread_mutex_unlock(&tl->lock);
    /* The other batch was drawn before this one could start. */
    tl->rec = b == &tl->batch[0] ? &tl->batch[1] : &tl->batch[0];
    igl_batch_clear(tl->rec);
}

void igl_bands_sync(struct igl_context *c)
{
    struct igl_bands *tl = c->work.bands;
    /* inside: a signal handler interrupted this thread in the middle of
     * recording; the frame it writes goes without the batch. */
    if (!tl || tl->threads <= 1 || tl->inside)
        return;
    tl->inside = 1;
    pthread_mutex_lock(&tl->lock);
    wait_idle_locked(tl, &c->work.raster);
    pthread_mutex_unlock(&tl->lock);
    /* A little work (a readback after each primitive, text) costs less
     * drawn here than handed over and waited for. */
    if (igl_batch_small(tl->rec)) {
        for (size_t band = 0; band < tl->rec->nbands; band++)
            igl_batch_draw_band(tl->rec, band, &c->work.raster);
        igl_batch_clear(tl->rec);
    } else {
        igl_bands_submit(c, tl);
        pthread_mutex_lock(&tl->lock);
        wait_idle_locked(tl, &c->work.raster);
        pthread_mutex_unlock(&tl->lock);
    }
    tl->inside = 0;
}

int igl_bands_threads(struct igl_context *c)
{
    struct igl_bands *tl = igl_bands_get(c);
    return tl ? tl->threads : 1;
}

void igl_bands_set_threads(struct igl_context *c, int n)
{
    struct igl_bands *tl = igl_bands_get(c);
    if (!tl)
        return;
    if (n < 1 || n > MAX_THREADS) {
        igl_warn(c, "irisgl_set_threads", "%d threads is not from 1 to %d "
                 "(ignored)", n, MAX_THREADS);
        return;
    }
    igl_bands_sync(c);
    if (n - 1 < tl->nworkers)
        stop_workers(tl);
    tl->threads = n;
}
