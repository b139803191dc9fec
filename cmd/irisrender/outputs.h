/* SPDX-License-Identifier: MIT */
/*
 * outputs.h - irisrender's output files: the -o patterns and the run's
 * staged frames, written all or nothing (see outputs.c).
 */
#ifndef IRISRENDER_OUTPUTS_H
#define IRISRENDER_OUTPUTS_H

#include <stddef.h>

/* Every output file of the run, in the order written: its final name and
 * the registered temporary holding it until the run has succeeded. */
struct staged {
    char *path;
    char *tmp;
    char *backup;               /* a hard link to the file it replaces */
    int existed;                /* path was there before the run */
    int to_stdout;              /* -o -: copied to standard output */
};

/* A run's outputs: its -o patterns, and every frame written so far. */
struct run {
    char **patterns;
    size_t npatterns;
    struct staged *files;
    size_t nfiles, capfiles;
};

/* The patterns frames are written to, one per -o given (count of them,
 * for an animation of frames frames), each checked before anything is
 * rendered: a tool exit status, after reporting any problem.  What is
 * put in *out is freed with outputs_free_patterns, whatever the result. */
int outputs_make_patterns(const char *const *given, size_t count,
                          long frames, char ***out);
void outputs_free_patterns(char **pats, size_t n);

/* Writes the visible frame k to a registered temporary for every
 * pattern; -1 after reporting. */
int outputs_save_frame(struct run *r, long k);

/* Puts every frame of the run in place, all or nothing; -1 after
 * reporting (no file then changed). */
int outputs_commit_all(struct run *r);

/* Drops every temporary and backup of the run still on disk. */
void outputs_discard_all(struct run *r);

/* outputs_discard_all, and frees r's files (not its patterns). */
void outputs_free_run(struct run *r);

#endif
