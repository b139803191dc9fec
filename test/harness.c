/* SPDX-License-Identifier: MIT */
/*
 * harness.c - case bookkeeping, PNG helpers and golden-image comparison
 * for the test programs (see harness.h).
 */
#include "harness.h"

#include "base.h"
#include "warn.h"

#include <dirent.h>
#include <png.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static int cases_passed, cases_failed;
static int current_failed;
static const char *current_name;

void test_run(const char *name, test_fn fn)
{
    current_name = name;
    current_failed = 0;
    /* Each case sees every warning afresh, whatever ran before it. */
    igl_warnings_forget_all();
    fn();
    if (current_failed) {
        printf("not ok - %s\n", name);
        cases_failed++;
    } else {
        printf("ok - %s\n", name);
        cases_passed++;
    }
    fflush(stdout);
    current_name = NULL;
}

double test_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

int test_finish(void)
{
    fflush(stdout);
    return cases_failed ? 1 : 0;
}

void test_fail(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    /* Only the first few failed checks of a case are worth reading. */
    if (current_failed++ >= 8)
        return;
    printf("#   %s:%d: ", file, line);
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
}

void test_note(const char *fmt, ...)
{
    va_list ap;
    printf("#   ");
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
}

static void make_parent_dirs(const char *path)
{
    char buf[1024];
    size_t n = strlen(path);
    if (n >= sizeof buf)
        return;
    memcpy(buf, path, n + 1);
    for (char *p = buf + 1; *p; p++) {
        if (*p == '/') {
            *p = 0;
            mkdir(buf, 0777);
            *p = '/';
        }
    }
}

int test_write_png(const char *path, const unsigned *pixels, int w, int h)
{
    png_image img;
    size_t n = (size_t)w * (size_t)h;
    unsigned char *rgba = malloc(n * 4);
    int ok;
    if (!rgba)
        return -1;
    /* PNG rows run top to bottom; the framebuffer's run bottom to top. */
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            unsigned p = pixels[(size_t)(h - 1 - y) * w + x];
            unsigned char *d = rgba + ((size_t)y * w + x) * 4;
            d[0] = p & 0xff;
            d[1] = (p >> 8) & 0xff;
            d[2] = (p >> 16) & 0xff;
            d[3] = 0xff;
        }
    }
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    img.width = (png_uint_32)w;
    img.height = (png_uint_32)h;
    img.format = PNG_FORMAT_RGBA;
    make_parent_dirs(path);
    ok = png_image_write_to_file(&img, path, 0, rgba, 0, NULL);
    free(rgba);
    return ok ? 0 : -1;
}

unsigned *test_read_png(const char *path, int *w, int *h)
{
    png_image img;
    unsigned char *rgba;
    unsigned *pixels;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path))
        return NULL;
    img.format = PNG_FORMAT_RGBA;
    rgba = malloc(PNG_IMAGE_SIZE(img));
    if (!rgba || !png_image_finish_read(&img, NULL, rgba, 0, NULL)) {
        free(rgba);
        png_image_free(&img);
        return NULL;
    }
    *w = (int)img.width;
    *h = (int)img.height;
    pixels = malloc((size_t)*w * (size_t)*h * sizeof *pixels);
    if (pixels) {
        for (int y = 0; y < *h; y++) {
            for (int x = 0; x < *w; x++) {
                const unsigned char *s = rgba + ((size_t)y * *w + x) * 4;
                pixels[(size_t)(*h - 1 - y) * *w + x] =
                    s[0] | (unsigned)s[1] << 8 | (unsigned)s[2] << 16 |
                    (unsigned)s[3] << 24;
            }
        }
    }
    free(rgba);
    return pixels;
}

static int channel_diff(unsigned a, unsigned b, int shift)
{
    int d = (int)((a >> shift) & 0xff) - (int)((b >> shift) & 0xff);
    return d < 0 ? -d : d;
}

int test_compare_golden(const char *golden, const unsigned *pixels, int w,
                        int h, int tol)
{
    int gw, gh, worst = 0;
    long bad = 0;
    unsigned *ref;
    const char *base = strrchr(golden, '/');
    char out[1024], diff[1024];
    const char *update = getenv("IRISGL_UPDATE_GOLDEN");

    base = base ? base + 1 : golden;
    if (update && strcmp(update, "1") == 0) {
        /* Rewriting compares nothing, so the case must not pass: a run
         * that updates the goldens cannot also vouch for them. */
        if (test_write_png(golden, pixels, w, h) == 0)
            test_note("rewrote golden %s (not a pass: nothing compared)",
                      golden);
        else
            test_note("could not rewrite golden %s", golden);
        return 0;
    }
    ref = test_read_png(golden, &gw, &gh);
    if (!ref) {
        test_note("golden %s is missing or unreadable", golden);
        return 0;
    }
    if (gw != w || gh != h) {
        test_note("golden %s is %dx%d, image is %dx%d", golden, gw, gh, w, h);
        free(ref);
        return 0;
    }
    unsigned *vis = malloc((size_t)w * h * sizeof *vis);
    for (long i = 0; i < (long)w * h; i++) {
        unsigned a = pixels[i] | 0xff000000u, b = ref[i] | 0xff000000u;
        int d = channel_diff(a, b, 0);
        int dg = channel_diff(a, b, 8), db = channel_diff(a, b, 16);
        if (dg > d)
            d = dg;
        if (db > d)
            d = db;
        if (d > worst)
            worst = d;
        if (d > tol)
            bad++;
        if (vis)
            vis[i] = d > tol ? 0xff0000ffu : (d ? 0xff00a0ffu : 0xff202020u);
    }
    if (bad) {
        const char *build = getenv("BUILD");
        if (!build || !*build)
            build = "build";
        snprintf(out, sizeof out, "%s/test/out/%s", build, base);
        snprintf(diff, sizeof diff, "%s/test/out/diff-%s", build, base);
        test_write_png(out, pixels, w, h);
        if (vis)
            test_write_png(diff, vis, w, h);
        test_note("%ld pixels differ from %s by more than %d (largest %d); "
                  "wrote %s and %s", bad, golden, tol, worst, out, diff);
    }
    free(vis);
    free(ref);
    return bad == 0;
}

int test_capture(const char *cmd, char **output)
{
    char *full;
    size_t cap = 0, len = 0;
    FILE *p;
    int st;
    size_t n = strlen(cmd) + 8;
    full = malloc(n);
    if (!full)
        return -1;
    snprintf(full, n, "%s 2>&1", cmd);
    p = popen(full, "r");
    free(full);
    if (!p)
        return -1;
    char *buf = NULL;
    for (;;) {
        char *nb = igl_grow(buf, &cap, len + 4096, 1);
        size_t got;
        if (!nb)
            break;
        buf = nb;
        got = fread(buf + len, 1, cap - len - 1, p);
        len += got;
        if (got == 0)
            break;
    }
    if (buf)
        buf[len] = 0;
    st = pclose(p);
    if (output)
        *output = buf;
    else
        free(buf);
    if (st == -1)
        return -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

char *test_slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    if (buf)
        buf[n] = 0;
    if (len)
        *len = (size_t)n;
    fclose(f);
    return buf;
}

const char *test_env_or(const char *name, const char *def)
{
    const char *v = getenv(name);
    return v && *v ? v : def;
}

/* ---- child processes and directories ---------------------------------- */

int test_run_self(const char *mode, const char *arg, const char *const *env,
                char **out)
{
    int fd[2], status;
    pid_t pid;
    size_t len = 0, cap = 0;
    char *buf = NULL;
    fflush(stdout);
    fflush(stderr);
    if (pipe(fd) != 0)
        return -1;
    pid = fork();
    if (pid < 0) {
        close(fd[0]);
        close(fd[1]);
        return -1;
    }
    if (pid == 0) {
        dup2(fd[1], 1);
        dup2(fd[1], 2);
        close(fd[0]);
        close(fd[1]);
        for (int i = 0; env && env[i]; i++) {
            char name[256];
            const char *eq = strchr(env[i], '=');
            size_t n = eq ? (size_t)(eq - env[i]) : strlen(env[i]);
            if (n >= sizeof name)
                _exit(126);
            memcpy(name, env[i], n);
            name[n] = 0;
            if (eq && eq[1])
                setenv(name, eq + 1, 1);
            else
                unsetenv(name);
        }
        execl("/proc/self/exe", "child", mode, arg ? arg : "", (char *)NULL);
        _exit(127);
    }
    close(fd[1]);
    for (;;) {
        ssize_t got;
        char *nb = igl_grow(buf, &cap, len + 1024, 1);
        if (!nb)
            break;
        buf = nb;
        got = read(fd[0], buf + len, cap - len - 1);
        if (got <= 0)
            break;
        len += (size_t)got;
    }
    close(fd[0]);
    if (buf)
        buf[len] = 0;
    if (waitpid(pid, &status, 0) < 0)
        status = -1;
    if (out)
        *out = buf;
    else
        free(buf);
    if (status == -1)
        return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int test_count_lines(const char *text, const char *substr)
{
    int n = 0;
    while (text && *text) {
        const char *nl = strchr(text, '\n');
        size_t len = nl ? (size_t)(nl - text) : strlen(text);
        char line[1024];
        if (len >= sizeof line)
            len = sizeof line - 1;
        memcpy(line, text, len);
        line[len] = 0;
        n += strstr(line, substr) != NULL;
        text = nl ? nl + 1 : text + strlen(text);
    }
    return n;
}

int test_irisrender(const char *args, char **out)
{
    char cmd[4096];
    int rc;

    snprintf(cmd, sizeof cmd, "%s/irisrender --ships %s/ships %s",
             test_env_or("BINDIR", "bin"), test_env_or("BUILD", "build"),
             args);
    *out = NULL;
    rc = test_capture(cmd, out);
    if (!*out)
        *out = calloc(1, 1);
    return rc;
}

const char *test_case_dir(const char *area, const char *name)
{
    static char dir[600];
    char cmd[1400];
    snprintf(dir, sizeof dir, "%s/test/%s/%s", test_env_or("BUILD", "build"),
             area, name);
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", dir, dir);
    test_capture(cmd, NULL);
    return dir;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

const char *test_listing(const char *dir)
{
    static char out[4096];
    char *names[128];
    int n = 0;
    struct dirent *e;
    DIR *d = opendir(dir);
    out[0] = 0;
    if (!d)
        return "(no directory)";
    while ((e = readdir(d)) != NULL && n < 128) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        names[n++] = igl_strdup(e->d_name);
    }
    closedir(d);
    qsort(names, (size_t)n, sizeof names[0], by_name);
    for (int i = 0; i < n; i++) {
        size_t used = strlen(out);
        snprintf(out + used, sizeof out - used, "%s%s", i ? " " : "",
                 names[i] ? names[i] : "?");
        free(names[i]);
    }
    return out;
}
