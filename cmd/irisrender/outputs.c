/* SPDX-License-Identifier: MIT */
/*
 * outputs.c - irisrender's output files (see outputs.h): the frame
 * paths made from the -o patterns, and the run's set of staged frames.
 *
 * Every frame of every output goes to a temporary in the library's
 * registry (irisgl_save_frame_temp), so a fatal signal removes it; only
 * when the whole run has succeeded are they renamed into place, with a
 * hard-link backup of each file they replace, so that a failed rename
 * rolls the set back and a failed or interrupted run leaves every file
 * that was there before as it was.
 */
#include "outputs.h"

#include "base.h"
#include "irisgl.h"
#include "util.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

/* ====================================================================== */
/* Output paths                                                           */
/* ====================================================================== */

/* The widest frame number a pattern may ask for: the library's limit
 * for IRISGL_OUTPUT (lib/output/output.c), so -o and the variable accept the
 * same patterns; a wider one is refused, never cut down in silence. */
enum { FRAME_WIDTH_MAX = 63 };

/* Counts the frame-number conversions of pattern (the library's rule:
 * %d with an optional 0 flag and a width of at most FRAME_WIDTH_MAX; %%
 * is a percent sign); -1 for any other conversion. */
static int count_conversions(const char *pattern)
{
    const char *p;
    int n = 0;

    for (p = pattern; *p; p++) {
        long width = 0;
        if (*p != '%')
            continue;
        if (p[1] == '%') {
            p++;
            continue;
        }
        p++;
        if (*p == '0')
            p++;
        for (; *p >= '0' && *p <= '9'; p++)
            if ((width = width * 10 + (*p - '0')) > FRAME_WIDTH_MAX)
                return -1;
        if (*p != 'd')
            return -1;
        n++;
    }
    return n;
}

/* pattern with its conversion replaced by frame; malloc'd. */
static char *frame_path(const char *pattern, long frame)
{
    size_t cap = strlen(pattern) + FRAME_WIDTH_MAX + 32, o = 0;
    char *out = malloc(cap);
    const char *p;

    if (!out)
        return NULL;
    for (p = pattern; *p; p++) {
        if (*p == '%' && p[1] == '%') {
            out[o++] = '%';
            p++;
        } else if (*p == '%') {
            int zero = p[1] == '0', width = 0;
            /* count_conversions has held width to FRAME_WIDTH_MAX */
            for (p += 1 + zero; *p >= '0' && *p <= '9'; p++)
                width = width * 10 + (*p - '0');
            o += (size_t)snprintf(out + o, cap - o, zero ? "%0*ld" : "%*ld",
                                  width, frame);
        } else {
            out[o++] = *p;
        }
    }
    out[o] = '\0';
    return out;
}

static const char *extension(const char *path)
{
    const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');

    return dot && (!slash || dot > slash) ? dot : path + strlen(path);
}

/* An animation written to a path without a frame number gets "_%04d"
 * before the extension, so frames never overwrite each other. */
static char *numbered_pattern(const char *path)
{
    const char *ext = extension(path);
    size_t n = strlen(path) + 8;
    char *p = malloc(n);

    if (p)
        snprintf(p, n, "%.*s_%%04d%s", (int)(ext - path), path, ext);
    return p;
}

/* Refuses what cannot be written before any rendering is done: an
 * unknown extension, a bad frame number, a directory that is not there
 * or not writable. */
static int check_output(const char *pattern, const char *given)
{
    char *first = frame_path(pattern, 0);
    const char *ext, *slash;
    char dir[4096];
    int rc = TOOL_EXIT_OK;

    if (!first) {
        tool_error("out of memory");
        return TOOL_EXIT_FAIL;
    }
    ext = extension(first);
    slash = strrchr(first, '/');
    if (strcasecmp(ext, ".png") != 0 && strcasecmp(ext, ".exr") != 0) {
        rc = tool_usage_error("output '%s' must end in .png or .exr", given);
    } else if (slash && (size_t)(slash - first) + 1 >= sizeof dir) {
        tool_error("%s: path too long", given);
        rc = TOOL_EXIT_FAIL;
    } else {
        snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - first) : 1,
                 slash ? (slash == first ? "/" : first) : ".");
        if (access(dir, W_OK | X_OK) < 0) {
            tool_error("%s: cannot write in '%s': %s", given, dir,
                       strerror(errno));
            rc = TOOL_EXIT_FAIL;
        }
    }
    free(first);
    return rc;
}

int outputs_make_patterns(const char *const *given, size_t count,
                          long frames, char ***out)
{
    char **pats = calloc(count, sizeof *pats);
    size_t i;
    int conv, rc = TOOL_EXIT_OK;

    if (!pats) {
        tool_error("out of memory");
        return TOOL_EXIT_FAIL;
    }
    *out = pats;
    for (i = 0; i < count && rc == TOOL_EXIT_OK; i++) {
        conv = count_conversions(given[i]);
        if (conv < 0 || conv > 1)
            return tool_usage_error("output '%s': only one %%d-style frame "
                                    "number of width at most %d is allowed "
                                    "(%%%% for a percent sign)", given[i],
                                    FRAME_WIDTH_MAX);
        if (strcmp(given[i], "-") == 0) {
            if (isatty(STDOUT_FILENO))
                return tool_usage_error("-o -: standard output is a "
                                        "terminal; redirect it to a file "
                                        "or a pipe");
            pats[i] = igl_strdup("-");
            /* A reader that goes away must be a write error we clean up
             * after, not a SIGPIPE that leaves the temporaries. */
            signal(SIGPIPE, SIG_IGN);
        } else {
            pats[i] = conv == 0 && frames > 1 ?
                numbered_pattern(given[i]) : igl_strdup(given[i]);
        }
        if (!pats[i]) {
            tool_error("out of memory");
            return TOOL_EXIT_FAIL;
        }
        if (strcmp(pats[i], "-") != 0)
            rc = check_output(pats[i], given[i]);
    }
    return rc;
}

void outputs_free_patterns(char **pats, size_t n)
{
    size_t i;

    if (!pats)
        return;
    for (i = 0; i < n; i++)
        free(pats[i]);
    free(pats);
}

/* ====================================================================== */
/* Staged frames                                                          */
/* ====================================================================== */

/* Where a frame for standard output waits, as a PNG temporary, until
 * the run has succeeded. */
static const char *stdout_staging(void)
{
    static char path[4096];
    const char *dir = getenv("TMPDIR");

    if (!path[0])
        snprintf(path, sizeof path, "%s/irisrender-stdout.png",
                 dir && *dir ? dir : "/tmp");
    return path;
}

/* Copies the file tmp to standard output; -1 after reporting. */
static int copy_to_stdout(const char *tmp)
{
    char buf[65536];
    FILE *in = fopen(tmp, "rb");
    size_t n;
    int rc = 0;

    if (!in) {
        tool_error("%s: %s", tmp, strerror(errno));
        return -1;
    }
    while (rc == 0 && (n = fread(buf, 1, sizeof buf, in)) > 0)
        if (fwrite(buf, 1, n, stdout) != n)
            rc = -1;
    if (ferror(in) || fflush(stdout) != 0)
        rc = -1;
    if (rc < 0)
        tool_error("standard output: %s", strerror(errno ? errno : EIO));
    fclose(in);
    return rc;
}

/* Writes the visible frame to a temporary for every output; -1 after
 * reporting. */
int outputs_save_frame(struct run *r, long k)
{
    size_t i;

    for (i = 0; i < r->npatterns; i++) {
        struct staged *f = igl_grow(r->files, &r->capfiles, r->nfiles + 1,
                                    sizeof *f);
        if (!f) {
            tool_error("out of memory");
            return -1;
        }
        r->files = f;
        f = &r->files[r->nfiles];
        memset(f, 0, sizeof *f);
        if (!(f->path = frame_path(r->patterns[i], k))) {
            tool_error("out of memory");
            return -1;
        }
        r->nfiles++;
        f->to_stdout = strcmp(f->path, "-") == 0;
        /* The library reports why on stderr and leaves no file. */
        if (irisgl_save_frame_temp(f->to_stdout ? stdout_staging() : f->path,
                                   &f->tmp) < 0) {
            tool_error("%s: cannot write frame %ld", f->path, k);
            return -1;
        }
    }
    return 0;
}

/* Keeps a hard link to the file f replaces, so that a later failure can
 * put it back; a file system without hard links just has no way back. */
static void keep_backup(struct staged *f)
{
    size_t n = strlen(f->tmp) + 5;
    struct stat st;

    f->existed = lstat(f->path, &st) == 0;
    if (!f->existed || !(f->backup = malloc(n)))
        return;
    snprintf(f->backup, n, "%s.old", f->tmp);
    if (irisgl_tempfile_register(f->backup) < 0 ||
        link(f->path, f->backup) < 0) {
        irisgl_tempfile_forget(f->backup);
        free(f->backup);
        f->backup = NULL;
    }
}

/* Undoes the renames of files[0..n): each old file comes back from its
 * backup, each new one is removed. */
static void roll_back(struct run *r, size_t n)
{
    while (n-- > 0) {
        struct staged *f = &r->files[n];
        if (f->backup && irisgl_tempfile_commit(f->backup, f->path) == 0) {
            free(f->backup);
            f->backup = NULL;
        } else if (!f->existed) {
            unlink(f->path);
        }
    }
}

/* Drops every temporary and backup still on disk. */
void outputs_discard_all(struct run *r)
{
    size_t i;

    for (i = 0; i < r->nfiles; i++) {
        struct staged *f = &r->files[i];
        if (f->tmp)
            irisgl_tempfile_discard(f->tmp);
        if (f->backup)
            irisgl_tempfile_discard(f->backup);
        free(f->tmp);
        free(f->backup);
        f->tmp = f->backup = NULL;
    }
}

/* Renames every frame into place, with the fatal signals held back so
 * that the set is renamed whole or (after a failed rename, rolled back)
 * not at all. */
int outputs_commit_all(struct run *r)
{
    sigset_t block, saved;
    size_t i;
    int rc = 0;

    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    sigaddset(&block, SIGHUP);
    sigprocmask(SIG_BLOCK, &block, &saved);
    /* Standard output first: it cannot be taken back, so a failure there
     * must come before any file is renamed. */
    for (i = 0; i < r->nfiles && rc == 0; i++)
        if (r->files[i].to_stdout && copy_to_stdout(r->files[i].tmp) < 0)
            rc = -1;
    for (i = 0; i < r->nfiles && rc == 0; i++) {
        struct staged *f = &r->files[i];
        if (f->to_stdout)
            continue;
        keep_backup(f);
        if (irisgl_tempfile_commit(f->tmp, f->path) < 0) {
            tool_error("%s: %s", f->path, strerror(errno));
            roll_back(r, i);
            rc = -1;
            break;
        }
        free(f->tmp);
        f->tmp = NULL;
    }
    outputs_discard_all(r);
    sigprocmask(SIG_SETMASK, &saved, NULL);
    return rc;
}

void outputs_free_run(struct run *r)
{
    size_t i;

    outputs_discard_all(r);
    for (i = 0; i < r->nfiles; i++)
        free(r->files[i].path);
    free(r->files);
}
