/* SPDX-License-Identifier: MIT */
/*
 * pace_clock.c - the library's clock: seconds on the monotonic clock
 * since start-up.  Beneath pacing (pace.c), the event script (events.c)
 * and the timers (queue.c), which all read it, so none of them calls
 * another's file for the time.
 */
#include <time.h>

#include "context.h"

double igl_pace_clock(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

double igl_pace_now(struct igl_context *c)
{
    return igl_pace_clock() - c->pace.start;
}
