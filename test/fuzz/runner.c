/* SPDX-License-Identifier: MIT */
/*
 * runner.c - a fuzz target as a plain regression program: feeds the
 * target every file of the corpus directories given (default: the
 * target's committed corpus, FUZZ_CORPUS) in name order, and prints one
 * "ok - NAME: N inputs" line, the form test/run.sh counts.  A crash or a
 * sanitizer report ends the program, naming the input first.
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"
#include "fuzz.h"

#ifndef FUZZ_CORPUS
#error "FUZZ_CORPUS must name the corpus directory"
#endif
#ifndef FUZZ_NAME
#define FUZZ_NAME "fuzz"
#endif

static int by_name(const struct dirent **a, const struct dirent **b)
{
    return strcmp((*a)->d_name, (*b)->d_name);
}

static unsigned char *slurp(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    unsigned char *buf = NULL;
    size_t cap = 0, n = 0, got;

    if (!fp)
        return NULL;
    do {
        if (n == cap) {
            unsigned char *grown = igl_grow(buf, &cap, n + 4096, 1);
            if (!grown) {
                free(buf);
                fclose(fp);
                return NULL;
            }
            buf = grown;
        }
        got = fread(buf + n, 1, cap - n, fp);
        n += got;
    } while (got > 0);
    fclose(fp);
    *len = n;
    return buf;
}

static long run_dir(const char *dir)
{
    struct dirent **names;
    long count = 0;
    int n = scandir(dir, &names, NULL, by_name);

    if (n < 0) {
        printf("not ok - %s: cannot read corpus %s\n", FUZZ_NAME, dir);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        char path[4096];
        unsigned char *data;
        size_t len = 0;
        if (names[i]->d_name[0] != '.') {
            snprintf(path, sizeof path, "%s/%s", dir, names[i]->d_name);
            data = slurp(path, &len);
            if (data) {
                /* named first, so a crash says which input did it */
                fprintf(stderr, "%s: %s\n", FUZZ_NAME, path);
                LLVMFuzzerTestOneInput(data, len);
                free(data);
                count++;
            }
        }
        free(names[i]);
    }
    free(names);
    return count;
}

int main(int argc, char **argv)
{
    long total = 0;

    for (int i = 1; i < argc || (i == 1 && argc == 1); i++) {
        long n = run_dir(argc > 1 ? argv[i] : FUZZ_CORPUS);
        if (n < 0)
            return 1;
        total += n;
    }
    if (total == 0) {
        printf("not ok - %s: empty corpus\n", FUZZ_NAME);
        return 1;
    }
    printf("ok - %s: %ld inputs without a crash or a sanitizer report\n",
           FUZZ_NAME, total);
    return 0;
}
