/* SPDX-License-Identifier: MIT */
/*
 * display_help.c - see display_help.h.
 */
#include "display_help.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "glfix.h"
#include "harness.h"
#include "irisgl.h"

int dp_child_window(void)
{
    short val;
    prefposition(WX, WX + WW - 1, WY, WY + WH - 1);
    winopen("live");
    RGBmode();
    doublebuffer();
    gconfig();
    qdevice(LEFTMOUSE);
    qdevice(KEYBD);
    cpack(0xff2040c0);
    clear();
    cpack(0xff10e020);
    rectfi(0, 0, WW / 2 - 1, WH - 1);
    cpack(0xffe01010);
    rectfi(20, 30, 59, 99);
    swapbuffers();
    printf("ready\n");
    fflush(stdout);
    for (;;) {
        long dev = qread(&val);
        if (dev == LEFTMOUSE && val == 1) {
            printf("press %ld %ld\n", getvaluator(MOUSEX),
                   getvaluator(MOUSEY));
            fflush(stdout);
        }
        if (dev == KEYBD && val == 'q') {
            printf("quit\n");
            return 0;
        }
    }
    return 0;
}

/* ---- Xvfb ----------------------------------------------------------- */

int dp_have(const char *prog)
{
    char cmd[256];
    snprintf(cmd, sizeof cmd, "command -v %s >/dev/null 2>&1", prog);
    return system(cmd) == 0;
}

void dp_wait_ms(long ms)
{
    struct timespec ts = { ms / 1000, (ms % 1000) * 1000000L };
    nanosleep(&ts, NULL);
}

/* Starts Xvfb on a free display; returns its pid and the display name. */
pid_t dp_start_xvfb(char *name, size_t size)
{
    int fd[2];
    char buf[32] = "";
    ssize_t n = 0;
    pid_t pid;
    if (pipe(fd) != 0)
        return -1;
    pid = fork();
    if (pid == 0) {
        char fdarg[16];
        int null = open("/dev/null", O_WRONLY);
        close(fd[0]);
        snprintf(fdarg, sizeof fdarg, "%d", fd[1]);
        dup2(null, 1);
        dup2(null, 2);
        execlp("Xvfb", "Xvfb", "-displayfd", fdarg, "-screen", "0",
               "1280x1024x24", "-nolisten", "tcp", (char *)NULL);
        _exit(127);
    }
    close(fd[1]);
    /* Xvfb writes the display number and a newline, perhaps in two
     * writes, once it accepts connections; closing the pipe before the
     * newline would kill it. */
    while (n < (ssize_t)sizeof buf - 1 && !memchr(buf, '\n', (size_t)n)) {
        ssize_t got = read(fd[0], buf + n, sizeof buf - 1 - (size_t)n);
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0)
            break;
        n += got;
    }
    close(fd[0]);
    if (n <= 0 || !memchr(buf, '\n', (size_t)n)) {
        kill(pid, SIGTERM);
        waitpid(pid, NULL, 0);
        return -1;
    }
    buf[n] = 0;
    buf[strcspn(buf, "\n")] = 0;
    snprintf(name, size, ":%s", buf);
    return pid;
}

uint32_t dp_be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 |
           p[3];
}

int dp_shift_of(uint32_t mask)
{
    int s = 0;
    while (mask && !(mask & 1)) {
        mask >>= 1;
        s++;
    }
    return s;
}

/* Reads an xwd dump of the screen (ZPixmap, 3 or 4 bytes a pixel) as
 * 0xBBGGRR pixels, top row first; NULL if it is not one. */
uint32_t *dp_read_xwd(const char *path, int *w, int *h)
{
    size_t len = 0;
    unsigned char *d = (unsigned char *)test_slurp(path, &len);
    uint32_t *px = NULL;
    if (d && len >= 100) {
        uint32_t hsize = dp_be32(d), bpl = dp_be32(d + 48),
                 bpp = dp_be32(d + 44);
        uint32_t rm = dp_be32(d + 56), gm = dp_be32(d + 60),
                 bm = dp_be32(d + 64);
        uint32_t ncolors = dp_be32(d + 76), order = dp_be32(d + 28);
        size_t off = hsize + (size_t)ncolors * 12;
        uint32_t bytes;                 /* per pixel, as stored */
        *w = (int)dp_be32(d + 16);
        *h = (int)dp_be32(d + 20);
        bytes = bpp / 8;
        if (dp_be32(d + 8) == 2 && (bpp == 24 || bpp == 32) && *w > 0 &&
            *h > 0 && (size_t)bpl >= (size_t)*w * bytes &&
            off + (size_t)bpl * (size_t)*h <= len &&
            (px = malloc((size_t)*w * (size_t)*h * sizeof *px))) {
            for (int y = 0; y < *h; y++)
                for (int x = 0; x < *w; x++) {
                    const unsigned char *p = d + off + (size_t)y * bpl +
                                             (size_t)x * bytes;
                    uint32_t v = 0;
                    for (uint32_t k = 0; k < bytes; k++)
                        v |= (uint32_t)p[order ? k : bytes - 1 - k]
                             << (8 * (bytes - 1 - k));
                    uint32_t r = (v & rm) >> dp_shift_of(rm);
                    uint32_t g = (v & gm) >> dp_shift_of(gm);
                    uint32_t b = (v & bm) >> dp_shift_of(bm);
                    px[(size_t)y * *w + x] = b << 16 | g << 8 | r;
                }
        }
    }
    free(d);
    return px;
}

int dp_run(const char *cmd)
{
    int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/* Reads one line from the child (up to 5 s). */
int dp_read_line(FILE *f, char *buf, int size)
{
    for (int i = 0; i < 500; i++) {
        if (fgets(buf, size, f))
            return 1;
        clearerr(f);
        dp_wait_ms(10);
    }
    return 0;
}

/* Under AddressSanitizer: SDL's D-Bus library leaves an allocation at
 * exit (not libirisgl's), so the programs shown on the desktop run with
 * leak detection off, every other sanitizer check on. */
void dp_no_leak_check(void)
{
    const char *old = getenv("ASAN_OPTIONS");
    char opts[512];
    snprintf(opts, sizeof opts, "%s%sdetect_leaks=0", old ? old : "",
             old && *old ? ":" : "");
    setenv("ASAN_OPTIONS", opts, 1);
}

char dp_dpy[32];
pid_t dp_xvfb = -1;

/* Why the Xvfb case cannot run here, or NULL (Xvfb then runs). */
const char *dp_xvfb_skip_reason(void)
{
    static char why[64];
    const char *need[] = { "Xvfb", "xdotool", "xwd" };
    const char *env[] = { "IRISGL_DISPLAY=window", "DISPLAY=", NULL };
    char *probe = NULL;
    int no_sdl;
    for (int i = 0; i < 3; i++)
        if (!dp_have(need[i])) {
            snprintf(why, sizeof why, "%s is not installed", need[i]);
            return why;
        }
    test_run_self("window", "", env, &probe);
    no_sdl = probe && strstr(probe, "built without SDL2");
    free(probe);
    if (no_sdl)
        return "libirisgl was built without SDL2";
    dp_xvfb = dp_start_xvfb(dp_dpy, sizeof dp_dpy);
    if (dp_xvfb < 0)
        return "Xvfb did not start";
    return NULL;
}

/* Runs this program as the child `mode` on display `name`, shown live,
 * its frames going to `output` and (when err is not NULL) its stderr to
 * err; returns its pid and its stdout in *from. */
pid_t dp_spawn_shown(const char *mode, const char *name,
                     const char *output, const char *err, FILE **from)
{
    int fd[2];
    pid_t prog;
    if (pipe(fd) != 0)
        return -1;
    fflush(stdout);
    prog = fork();
    if (prog == 0) {
        setenv("DISPLAY", name, 1);
        setenv("IRISGL_DISPLAY", "window", 1);
        setenv("IRISGL_OUTPUT", output, 1);
        setenv("SDL_VIDEODRIVER", "x11", 1);
        dp_no_leak_check();
        unsetenv("IRISGL_EVENTS");
        unsetenv("IRISGL_FRAMES");
        if (err && !freopen(err, "w", stderr))
            _exit(126);
        dup2(fd[1], 1);
        close(fd[0]);
        close(fd[1]);
        execl("/proc/self/exe", "child", mode, (char *)NULL);
        _exit(127);
    }
    close(fd[1]);
    fcntl(fd[0], F_SETFL, O_NONBLOCK);
    *from = fdopen(fd[0], "r");
    return prog;
}

/* Waits up to ms for prog to end (killing it after); its status, or -1. */
int dp_wait_end(pid_t prog, long ms)
{
    int status = 0;
    for (long i = 0; i < ms / 10 && waitpid(prog, &status, WNOHANG) == 0; i++)
        dp_wait_ms(10);
    if (waitpid(prog, &status, WNOHANG) == 0) {
        kill(prog, SIGKILL);
        waitpid(prog, &status, 0);
        return -1;
    }
    return status;
}

void dp_xvfb_end(void)
{
    kill(dp_xvfb, SIGTERM);
    waitpid(dp_xvfb, NULL, 0);
}

/* Starts Xvfb for the live cases.  When they cannot run here, prints
 * the skip line for what (the first case's name) and returns 0. */
int dp_xvfb_begin(const char *what)
{
    const char *why;
    if ((why = dp_xvfb_skip_reason())) {
        printf("ok - %s # SKIP %s\n", what, why);
        return 0;
    }
    if (getenv("SANFLAGS") && strstr(getenv("SANFLAGS"), "thread")) {
        /* SDL2 and Mesa's llvmpipe, built without ThreadSanitizer, run
         * too slowly under it for the cases' timeouts. */
        printf("ok - %s # SKIP under ThreadSanitizer\n", what);
        dp_xvfb_end();
        return 0;
    }
    return 1;
}
