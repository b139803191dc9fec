/* SPDX-License-Identifier: MIT */
/*
 * datadir.c - the tools' data search path (see datadir.h).
 *
 * The compiled-in directory comes first so that an installed irisrender
 * or objmaker run from anywhere uses the data installed with it; the
 * environment and the current directory serve a tool run from the
 * source tree or data kept elsewhere.
 */
#include "datadir.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base.h"
#include "util.h"

/* Set only when building the installed tools (Makefile, install block). */
#ifndef TOOL_DATADIR
#define TOOL_DATADIR ""
#endif

char *tool_path_join(const char *dir, const char *rel)
{
    size_t n = strlen(dir) + strlen(rel) + 2;
    char *p = malloc(n);

    if (p)
        snprintf(p, n, "%s/%s", dir, rel);
    return p;
}

static int add(char **dirs, size_t *n, const char *dir, const char *rel)
{
    char *d = rel ? tool_path_join(dir, rel) : igl_strdup(dir);

    if (!d)
        return -1;
    dirs[(*n)++] = d;
    return 0;
}

size_t tool_data_dirs(const char *argv0, char ***out)
{
    const char *env = getenv("IRISGL_DATADIR");
    char **dirs = calloc(4, sizeof *dirs);
    char *progdir;
    size_t n = 0;
    int rc = 0;

    *out = NULL;
    if (!dirs)
        return 0;
    if (TOOL_DATADIR[0])
        rc |= add(dirs, &n, TOOL_DATADIR, NULL);
    if (env && *env)
        rc |= add(dirs, &n, env, NULL);
    rc |= add(dirs, &n, ".", NULL);
    progdir = tool_program_dir(argv0);
    if (progdir)
        rc |= add(dirs, &n, progdir, "..");
    free(progdir);
    if (rc) {
        tool_data_free(dirs, n);
        return 0;
    }
    *out = dirs;
    return n;
}

void tool_data_free(char **dirs, size_t n)
{
    for (size_t i = 0; i < n; i++)
        free(dirs[i]);
    free(dirs);
}

char *tool_data_find(const char *argv0, const char *rel)
{
    char **dirs, *found = NULL;
    size_t n = tool_data_dirs(argv0, &dirs);

    for (size_t i = 0; i < n && !found; i++) {
        char *p = tool_path_join(dirs[i], rel);
        if (p && access(p, R_OK) == 0)
            found = p;
        else
            free(p);
    }
    tool_data_free(dirs, n);
    return found;
}
