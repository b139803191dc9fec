/* SPDX-License-Identifier: MIT */
/*
 * fragment_tables.h - the fragment stage's tables shared by all windows:
 * deflinestyle(3G)'s line styles and defpattern(3G)'s patterns (entry 0
 * of each is solid and never stored).  The context embeds them
 * (c->fragment); fragment.c and fragment_calls.c read and fill them.
 */
#ifndef IGL_FRAGMENT_TABLES_H
#define IGL_FRAGMENT_TABLES_H

#include <stddef.h>

struct igl_linestyle_def {
    unsigned short bits;
    int defined;
};

struct igl_pattern_def {
    unsigned short *rows;               /* size rows of size/16 shorts */
    int size;                           /* 16, 32, 64; 0 = undefined */
};

struct igl_fragment_tables {
    struct igl_linestyle_def *linestyles;
    size_t linestyles_cap;
    struct igl_pattern_def *patterns;
    size_t patterns_cap;
    /* Bumped by every change to the tables and to the colour map's
     * multimap (a colour-map window's planes): the windows' cached raster
     * modes (struct igl_mode_cache) built before it are stale. */
    unsigned long generation;
};

#endif
