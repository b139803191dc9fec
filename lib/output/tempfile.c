/* SPDX-License-Identifier: MIT */
/*
 * tempfile.c - the one registry of temporary files (see tempfile.h), and
 * the SIGINT/SIGTERM/SIGHUP handler that removes them.
 *
 * Owns: making a temporary name next to a target, the list of names that
 * exist on disk, and the fatal-signal handler.  The image stage's frame
 * writer and every tool (through irisgl_tempfile_*) write through it, so
 * an interrupted run never leaves a hidden, truncated file behind.
 *
 * The registry lives in static storage rather than in the context: a
 * signal handler can reach nothing else, and temporaries outlive any one
 * window.  It is a singly linked list of slots that only ever grows (a
 * slot is reused once its file is gone), so the handler can walk it at
 * any moment without a lock: a slot's name is only read while its state
 * is LIVE, and only written while the slot is BUSY.
 */
#include "tempfile.h"

#include "base.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "irisgl.h"

enum { SLOT_FREE, SLOT_BUSY, SLOT_LIVE };

struct slot {
    struct slot *next;          /* fixed once the slot is on the list */
    atomic_int state;
    char *name;
    size_t cap;
};

static _Atomic(struct slot *) slots;
static _Atomic(igl_signal_hook) signal_hook;      /* the library's */
static _Atomic(irisgl_signal_fn) user_hook;       /* the program's */
static atomic_int handlers_installed;
static volatile sig_atomic_t in_fatal_signal;

static const int fatal_signals[] = {SIGINT, SIGTERM, SIGHUP};
#define NFATAL (sizeof fatal_signals / sizeof fatal_signals[0])

/* --- the signal side --------------------------------------------------- */

void igl_tempfile_cleanup(void)
{
    for (struct slot *s = atomic_load(&slots); s; s = s->next)
        if (atomic_load(&s->state) == SLOT_LIVE)
            unlink(s->name);
}

static void on_fatal_signal(int sig)
{
    sigset_t set;

    if (!in_fatal_signal) {
        igl_signal_hook hook = atomic_load(&signal_hook);
        irisgl_signal_fn user = atomic_load(&user_hook);
        in_fatal_signal = 1;
        if (user)
            user(sig);
        if (hook)
            hook(sig);
    }
    igl_tempfile_cleanup();
    /* Die of the signal itself, so the parent sees 128 + sig. */
    signal(sig, SIG_DFL);
    sigemptyset(&set);
    sigaddset(&set, sig);
    sigprocmask(SIG_UNBLOCK, &set, NULL);
    raise(sig);
}

/* Installs the handler for each fatal signal whose disposition is still
 * the default: a signal the program ignores (nohup) stays ignored, and a
 * program's own handler stays in place (it can call
 * irisgl_tempfile_cleanup itself). */
static void watch_signals(void)
{
    struct sigaction sa, old;

    if (atomic_exchange(&handlers_installed, 1))
        return;
    /* SA_NODEFER: a second signal while a hook runs re-enters the
     * handler, which then skips the hooks and ends the process. */
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_fatal_signal;
    sa.sa_flags = SA_NODEFER;
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < NFATAL; i++)
        if (sigaction(fatal_signals[i], NULL, &old) == 0 &&
            !(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_DFL)
            sigaction(fatal_signals[i], &sa, NULL);
}

void igl_tempfile_set_signal_hook(igl_signal_hook hook)
{
    atomic_store(&signal_hook, hook);
    watch_signals();
}

/* Blocks the fatal signals around a change that must not be cut in two
 * (a file created but not yet registered). */
static void block_signals(sigset_t *saved)
{
    sigset_t set;

    sigemptyset(&set);
    for (size_t i = 0; i < NFATAL; i++)
        sigaddset(&set, fatal_signals[i]);
    sigprocmask(SIG_BLOCK, &set, saved);
}

static void restore_signals(const sigset_t *saved)
{
    sigprocmask(SIG_SETMASK, saved, NULL);
}

/* --- the registry -------------------------------------------------------- */

/* Fills slot s (BUSY) with name and makes it LIVE; -1 when out of memory
 * (s is then FREE again). */
static int fill_slot(struct slot *s, const char *name)
{
    size_t n = strlen(name) + 1;
    char *grown = igl_grow(s->name, &s->cap, n, 1);

    if (!grown) {
        atomic_store(&s->state, SLOT_FREE);
        return -1;
    }
    s->name = grown;
    memcpy(s->name, name, n);
    atomic_store(&s->state, SLOT_LIVE);
    return 0;
}

int igl_tempfile_register(const char *name)
{
    struct slot *s;

    watch_signals();
    for (s = atomic_load(&slots); s; s = s->next) {
        int expected = SLOT_FREE;
        if (atomic_compare_exchange_strong(&s->state, &expected, SLOT_BUSY))
            return fill_slot(s, name);
    }
    s = calloc(1, sizeof *s);
    if (!s)
        return -1;
    atomic_init(&s->state, SLOT_BUSY);
    if (fill_slot(s, name) < 0) {
        free(s);
        return -1;
    }
    s->next = atomic_load(&slots);
    while (!atomic_compare_exchange_weak(&slots, &s->next, s))
        ;
    return 0;
}

void igl_tempfile_forget(const char *name)
{
    for (struct slot *s = atomic_load(&slots); s; s = s->next) {
        int expected = SLOT_LIVE;
        if (atomic_load(&s->state) == SLOT_LIVE && strcmp(s->name, name) == 0 &&
            atomic_compare_exchange_strong(&s->state, &expected, SLOT_FREE))
            return;
    }
}

/* --- making, keeping and removing temporaries ---------------------------- */

/* A 64-bit mixer (the splitmix64 finaliser) to spread pid, time and a
 * counter over the temporary name's characters. */
static uint64_t mix64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15u;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9u;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebu;
    return x ^ (x >> 31);
}

/* Opens a new file at a fresh name in tmp and registers it, with the
 * fatal signals blocked so that no signal falls between the two. */
static int open_registered(char *tmp)
{
    sigset_t saved;
    int fd, err;

    block_signals(&saved);
    fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 && igl_tempfile_register(tmp) < 0) {
        close(fd);
        unlink(tmp);
        fd = -1;
        errno = ENOMEM;
    }
    err = errno;
    restore_signals(&saved);
    errno = err;
    return fd;
}

/*
 * The name is "<dir>/.<base>.XXXXXX": hidden, in the same directory (so
 * rename() stays on one file system and is atomic), and not matching the
 * "*.png" a user may glob for.  When that name is too long for the file
 * system, "<dir>/.igl.XXXXXX" is tried instead.
 *
 * mkstemp() is not used because it creates the file 0600: fixing the mode
 * afterwards needs the umask, which can only be read by setting it (racy
 * in a threaded program) and would still ignore a default ACL.  Opening
 * with O_CREAT | O_EXCL and mode 0666 lets the kernel apply both exactly
 * as for any new file, and O_EXCL gives mkstemp's safety against
 * collisions and pre-planted links.
 */
int igl_tempfile_create(const char *path, char **name)
{
    static atomic_uint counter;
    const char *slash = strrchr(path, '/');
    size_t dirlen = slash ? (size_t)(slash - path) + 1 : 0;
    const char *base = path + dirlen;
    size_t cap = strlen(path) + 16;
    char *tmp = malloc(cap);
    int short_form = 0, saved;

    if (!tmp) {
        errno = ENOMEM;
        return -1;
    }
    for (int attempt = 0; attempt < 100; attempt++) {
        static const char digits[] =
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
        struct timespec ts;
        uint64_t r;
        char suffix[7];
        int fd;

        clock_gettime(CLOCK_REALTIME, &ts);
        r = mix64((uint64_t)getpid() << 32 ^ (uint64_t)ts.tv_nsec ^
                  (uint64_t)ts.tv_sec << 20 ^ atomic_fetch_add(&counter, 1));
        for (int i = 0; i < 6; i++, r /= 62)
            suffix[i] = digits[r % 62];
        suffix[6] = 0;
        snprintf(tmp, cap, "%.*s.%s.%s", (int)dirlen, path,
                 short_form ? "igl" : base, suffix);
        fd = open_registered(tmp);
        if (fd >= 0) {
            *name = tmp;
            return fd;
        }
        if (errno == ENAMETOOLONG && !short_form) {
            short_form = 1;
            continue;
        }
        if (errno != EEXIST && errno != EINTR)
            break;
    }
    saved = errno;
    free(tmp);
    errno = saved;
    return -1;
}

int igl_tempfile_commit(const char *name, const char *path)
{
    /* Renamed first, forgotten after: a signal in between only tries to
     * remove a name that is no longer there. */
    if (rename(name, path) != 0)
        return -1;
    igl_tempfile_forget(name);
    return 0;
}

void igl_tempfile_discard(const char *name)
{
    int saved = errno;

    unlink(name);
    igl_tempfile_forget(name);
    errno = saved;
}

/* --- extensions ---------------------------------------------------------- */

int irisgl_tempfile_create(const char *path, char **name)
{
    if (!path || !*path || !name) {
        errno = EINVAL;
        return -1;
    }
    return igl_tempfile_create(path, name);
}

int irisgl_tempfile_commit(const char *name, const char *path)
{
    if (!name || !path) {
        errno = EINVAL;
        return -1;
    }
    return igl_tempfile_commit(name, path);
}

void irisgl_tempfile_discard(const char *name)
{
    if (name)
        igl_tempfile_discard(name);
}

int irisgl_tempfile_register(const char *name)
{
    if (!name || !*name) {
        errno = EINVAL;
        return -1;
    }
    return igl_tempfile_register(name);
}

void irisgl_tempfile_forget(const char *name)
{
    if (name)
        igl_tempfile_forget(name);
}

void irisgl_tempfile_cleanup(void)
{
    igl_tempfile_cleanup();
}

void irisgl_tempfile_on_signal(irisgl_signal_fn fn)
{
    atomic_store(&user_hook, fn);
    watch_signals();
}

void irisgl_tempfile_watch_signals(void)
{
    watch_signals();
}
