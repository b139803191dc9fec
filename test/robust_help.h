/* SPDX-License-Identifier: MIT */
/*
 * robust_help.h - helpers shared by the test_robust_* programs: vertices,
 * the canary window check, and running each case in its own child.
 */
#ifndef TEST_ROBUST_HELP_H
#define TEST_ROBUST_HELP_H

#include "glfix.h"
#include "harness.h"

void rb_blank(void);

/* Every case runs in a child process with a watchdog, so a case that
 * crashes or never returns (a hang is a failure too) is reported as
 * "not ok" and the rest still run.  The child prints the case's own
 * line; exit status 0 = passed, 10 = failed. */
enum { WATCHDOG_SECONDS = 10 };

extern int rb_any_child_failed;

void rb_run_in_child(const char *name, test_fn fn);

#define CHILD_RUN(fn) rb_run_in_child(#fn, fn)

#endif
