/* SPDX-License-Identifier: MIT */
/*
 * display_help.h - helpers shared by the test_display_* programs: the
 * window child, Xvfb started and stopped, programs shown on it and
 * screenshots of it.
 */
#ifndef TEST_DISPLAY_HELP_H
#define TEST_DISPLAY_HELP_H

#include <stdint.h>
#include <stdio.h>
#include <sys/types.h>

#include "glfix.h"
#include "harness.h"

/* The window: 200x150 with its lower-left corner at screen (100, 200). */
enum { WX = 100, WY = 200, WW = 200, WH = 150 };

void dp_wait_ms(long ms);

int dp_child_window(void);

/* ---- Xvfb ----------------------------------------------------------- */

int dp_have(const char *prog);

/* Starts Xvfb on a free display; returns its pid and the display name. */
pid_t dp_start_xvfb(char *name, size_t size);

uint32_t dp_be32(const unsigned char *p);

int dp_shift_of(uint32_t mask);

/* Reads an xwd dump of the screen (ZPixmap, 3 or 4 bytes a pixel) as
 * 0xBBGGRR pixels, top row first; NULL if it is not one. */
uint32_t *dp_read_xwd(const char *path, int *w, int *h);

int dp_run(const char *cmd);

/* Reads one line from the child (up to 5 s). */
int dp_read_line(FILE *f, char *buf, int size);

/* Under AddressSanitizer: SDL's D-Bus library leaves an allocation at
 * exit (not libirisgl's), so the programs shown on the desktop run with
 * leak detection off, every other sanitizer check on. */
void dp_no_leak_check(void);

extern char dp_dpy[32];

extern pid_t dp_xvfb;

/* Why the Xvfb case cannot run here, or NULL (Xvfb then runs). */
const char *dp_xvfb_skip_reason(void);

/* Runs this program as the child `mode` on display `name`, shown live,
 * its frames going to `output` and (when err is not NULL) its stderr to
 * err; returns its pid and its stdout in *from. */
pid_t dp_spawn_shown(const char *mode, const char *name,
                     const char *output, const char *err, FILE **from);

/* Waits up to ms for prog to end (killing it after); its status, or -1. */
int dp_wait_end(pid_t prog, long ms);

void dp_xvfb_end(void);

/* Starts Xvfb for the live cases.  When they cannot run here, prints
 * the skip line for what (the first case's name) and returns 0. */
int dp_xvfb_begin(const char *what);

#endif
