/* SPDX-License-Identifier: MIT */
/*
 * zbuffer_help.h - helpers shared by the test_zbuffer_* programs.
 */
#ifndef TEST_ZBUFFER_HELP_H
#define TEST_ZBUFFER_HELP_H

#include "glfix.h"

long zb_read_z(int x, int y);

unsigned zb_read_rgba(int x, int y);

void zb_clear_all(unsigned rgba);

#endif
