/* SPDX-License-Identifier: MIT */
/*
 * bench_util.c - clock, statistics, frame checksum and coverage, machine
 * banner and result files for the bench programs (see bench.h).
 */
#include "bench.h"
#include "vec.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

static double clock_seconds(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

double bench_now(void)
{
    return clock_seconds(CLOCK_MONOTONIC);
}

double bench_cpu_now(void)
{
    return clock_seconds(CLOCK_THREAD_CPUTIME_ID);
}

double bench_process_cpu_now(void)
{
    return clock_seconds(CLOCK_PROCESS_CPUTIME_ID);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double bench_median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double bench_random(uint32_t *state)
{
    *state ^= *state << 13;
    *state ^= *state >> 17;
    *state ^= *state << 5;
    return (double)*state / 4294967296.0;
}

double bench_circumradius(int verts, double area)
{
    if (verts == 3)
        return sqrt(4.0 * area / sqrt(3.0)) / sqrt(3.0);
    return sqrt(area) / sqrt(2.0);
}

void bench_tilted_normal(uint32_t *state, float out[3])
{
    double n[3];
    n[0] = bench_random(state) * 1.2 - 0.6;
    n[1] = bench_random(state) * 1.2 - 0.6;
    n[2] = 1.0;
    igl_normalize3(n);
    for (int k = 0; k < 3; k++)
        out[k] = (float)n[k];
}

static const unsigned int *visible_frame(long *npixels)
{
    irisgl_framebuffer fb;
    if (irisgl_get_framebuffer(&fb) != 0 || !fb.front)
        bench_fail("no framebuffer to read");
    *npixels = (long)fb.width * fb.height;
    return fb.front;
}

uint64_t bench_frame_checksum(void)
{
    long n;
    const unsigned int *px = visible_frame(&n);
    uint64_t h = 0xcbf29ce484222325ull;
    /* a whole pixel per step: 5 MB a frame must not slow the bench */
    for (long i = 0; i < n; i++) {
        h ^= px[i];
        h *= 0x100000001b3ull;
    }
    return h;
}

long bench_covered_pixels(unsigned int background)
{
    long n, covered = 0;
    const unsigned int *px = visible_frame(&n);
    for (long i = 0; i < n; i++)
        covered += (px[i] & 0xffffffu) != (background & 0xffffffu);
    return covered;
}

static char cpu_model[256];
static int cpu_count;

static void read_cpuinfo(void)
{
    FILE *fp;
    char line[512];
    if (cpu_model[0])
        return;
    strcpy(cpu_model, "unknown");
    fp = fopen("/proc/cpuinfo", "r");
    if (!fp)
        return;
    while (fgets(line, sizeof line, fp)) {
        char *colon = strchr(line, ':');
        if (!colon)
            continue;
        if (strncmp(line, "processor", 9) == 0)
            cpu_count++;
        else if (strncmp(line, "model name", 10) == 0 && cpu_count <= 1) {
            char *s = colon + 1;
            while (*s == ' ' || *s == '\t')
                s++;
            s[strcspn(s, "\n")] = '\0';
            snprintf(cpu_model, sizeof cpu_model, "%s", s);
        }
    }
    fclose(fp);
}

const char *bench_cpu_model(void)
{
    read_cpuinfo();
    return cpu_model;
}

int bench_cpu_count(void)
{
    read_cpuinfo();
    return cpu_count;
}

/* ---- how far apart the cores are ----------------------------------------- */

#define PING_ROUNDS 20000
#define PING_BATCHES 5

static _Alignas(64) atomic_long ping_flag;

/* The other side: answers each odd value with the next even one. */
static void *ping_answer(void *arg)
{
    long rounds = *(const long *)arg;
    for (long i = 0; i < rounds; i++) {
        while (atomic_load_explicit(&ping_flag, memory_order_acquire) !=
               2 * i + 1)
            ;
        atomic_store_explicit(&ping_flag, 2 * i + 2, memory_order_release);
    }
    return NULL;
}

double bench_core_round_trip_ns(void)
{
    double ns[PING_BATCHES];
    long rounds = PING_ROUNDS;
    for (int b = 0; b < PING_BATCHES; b++) {
        pthread_t t;
        double t0;
        atomic_store(&ping_flag, 0);
        if (pthread_create(&t, NULL, ping_answer, &rounds) != 0)
            return -1;
        t0 = bench_now();
        for (long i = 0; i < rounds; i++) {
            atomic_store_explicit(&ping_flag, 2 * i + 1,
                                  memory_order_release);
            while (atomic_load_explicit(&ping_flag, memory_order_acquire) !=
                   2 * i + 2)
                ;
        }
        ns[b] = (bench_now() - t0) * 1e9 / (double)rounds;
        pthread_join(t, NULL);
    }
    return bench_median(ns, PING_BATCHES);
}

void bench_print_machine(FILE *fp)
{
    char version[12] = "";
    gversion(version);
    fprintf(fp, "# machine: %s, %d logical cores (/proc/cpuinfo); "
                "libirisgl drawing on %d thread%s\n",
            bench_cpu_model(), bench_cpu_count(), bench_threads(),
            bench_threads() == 1 ? "" : "s");
#ifdef __VERSION__
    fprintf(fp, "# compiler: %s (%s)\n", BENCH_CC, __VERSION__);
#else
    fprintf(fp, "# compiler: %s\n", BENCH_CC);
#endif
    fprintf(fp, "# flags (library and bench): %s\n", BENCH_CFLAGS);
    fprintf(fp, "# library: libirisgl %s\n", version);
    if (bench_cpu_count() > 1)
        fprintf(fp, "# cores: a cache line from one thread to another and "
                    "back takes %.0f ns (median of %d x %d round trips); "
                    "the figures on several threads move with it\n",
                bench_core_round_trip_ns(), PING_BATCHES, PING_ROUNDS);
}

/* Referenced weakly, under names of their own so that the header's
 * declarations (when the library has them) cannot clash: the bench then
 * builds and runs against a library without them. */
extern void bench_irisgl_set_threads(int n)
    __asm__("irisgl_set_threads") __attribute__((weak));
extern int bench_irisgl_get_threads(void)
    __asm__("irisgl_get_threads") __attribute__((weak));

int bench_can_thread(void)
{
    return bench_irisgl_set_threads != NULL &&
           bench_irisgl_get_threads != NULL;
}

void bench_set_threads(int n)
{
    if (bench_can_thread())
        bench_irisgl_set_threads(n);
}

int bench_threads(void)
{
    return bench_can_thread() ? bench_irisgl_get_threads() : 1;
}

FILE *bench_open_result(const char *dir, const char *name)
{
    char path[4096];
    FILE *fp;
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        bench_fail("cannot create %s: %s", dir, strerror(errno));
    snprintf(path, sizeof path, "%s/%s", dir, name);
    fp = fopen(path, "w");
    if (!fp)
        bench_fail("cannot write %s: %s", path, strerror(errno));
    return fp;
}

void bench_help_or_bad_option(const char *prog, const char *arg,
                              const char *usage)
{
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
        fputs(usage, stdout);
        exit(0);
    }
    fprintf(stderr, "%s: unknown option '%s'\n%s", prog, arg, usage);
    exit(2);
}

void bench_fail(const char *fmt, ...)
{
    va_list ap;
    fputs("bench: FAIL: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    exit(1);
}
