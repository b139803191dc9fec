/* SPDX-License-Identifier: MIT */
/*
 * bench.h - what the bench and figure programs share: a clock, the
 * median/min/max of repeated runs, a checksum and coverage count of the
 * final frame, the machine and compiler banner, and the thesis's
 * reference rates.  Only the public irisgl.h is used: the benches measure
 * the library the way an application sees it.
 */
#ifndef BENCH_H
#define BENCH_H

#include <stdint.h>
#include <stdio.h>

#include "irisgl.h"

/* IRIS-4D/70G data sheet, quoted in thesis III.A.1. */
#define THESIS_POLYS_PER_S 5500.0
/* thesis IV.C.2: ~1000 lit, z-buffered polygons at about 4 frames/s. */
#define THESIS_FRAMES_PER_S 4.0

/* Filled in by the Makefile so the banner states how the library and
 * the bench were really built. */
#ifndef BENCH_CC
#define BENCH_CC "cc"
#endif
#ifndef BENCH_CFLAGS
#define BENCH_CFLAGS "(unknown)"
#endif

/* Seconds on a monotonic clock. */
double bench_now(void);

/* Seconds of CPU time this thread has used.  The benches time with this:
 * on a shared machine it leaves out the time the scheduler gave to other
 * programs, which wall-clock time would charge to the library.  The wall
 * time of every run is recorded beside it. */
double bench_cpu_now(void);

/* Seconds of CPU time the whole process (all its threads) has used. */
double bench_process_cpu_now(void);

/* Sorts v[0..n-1] and returns its median (mean of the middle two when n
 * is even); min and max are v[0] and v[n-1] afterwards. */
double bench_median(double *v, int n);

/* The benches' geometry: a xorshift32 number in [0, 1) from *state (a
 * fixed seed gives every run and machine the same polygons), the
 * circumradius of a regular polygon (equilateral triangle or square) of
 * the given area, and a unit normal tilted up to ~30 degrees from +z, so
 * light varies across a polygon. */
double bench_random(uint32_t *state);
double bench_circumradius(int verts, double area);
void bench_tilted_normal(uint32_t *state, float out[3]);

/* FNV-1a, one 32-bit pixel per step, over the visible frame. */
uint64_t bench_frame_checksum(void);

/* Pixels of the visible frame that differ from background (packed
 * 0xAABBGGRR as irisgl_get_framebuffer gives it). */
long bench_covered_pixels(unsigned int background);

/* Prints CPU model, core count, the library's threads, compiler and
 * flags, one "# " line each, so the numbers that follow can be read
 * against their machine. */
void bench_print_machine(FILE *fp);

/* How long a cache line takes from one thread to another and back, in
 * ns (two threads passing a counter; a virtual machine's cores may sit
 * near or far apart, and what two drawing threads share costs as much).
 * -1 when no thread can be started. */
double bench_core_round_trip_ns(void);

/* CPU model name from /proc/cpuinfo, for CSV columns. */
const char *bench_cpu_model(void);
int bench_cpu_count(void);

/* The library's thread count, through irisgl_set_threads and
 * irisgl_get_threads when the library has them (bench_can_thread() 1);
 * without them the library draws on one thread, bench_set_threads does
 * nothing and bench_threads() is 1. */
int bench_can_thread(void);
void bench_set_threads(int n);
int bench_threads(void);

/* Opens the output file dir/name for writing, creating dir; exits with a
 * message on failure (a bench that cannot record its results failed). */
FILE *bench_open_result(const char *dir, const char *name);

/* The last case of every bench's option loop: --help or -h prints usage
 * on stdout and exits 0 (GNU); anything else is "prog: unknown option
 * 'arg'" and the usage on stderr, exit 2. */
void bench_help_or_bad_option(const char *prog, const char *arg,
                              const char *usage) __attribute__((noreturn));

/* Prints "bench: FAIL ..." on stderr and exits 1. */
void bench_fail(const char *fmt, ...)
    __attribute__((format(printf, 1, 2), noreturn));

#endif
