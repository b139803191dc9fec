/* SPDX-License-Identifier: MIT */
/*
 * tempfile.h - the one registry of temporary files (see tempfile.c).
 *
 * Every file the library or a tool writes goes first to a hidden
 * temporary name next to its target and is renamed into place when
 * complete.  While it exists the temporary is registered here, and
 * SIGINT, SIGTERM and SIGHUP remove every registered temporary before
 * the process dies of the signal (exit status 128 + signal number).
 *
 * The public side is the irisgl_tempfile_* section of irisgl.h; this
 * header adds what only the library itself uses.
 */
#ifndef IGL_TEMPFILE_H
#define IGL_TEMPFILE_H

/* Creates a new empty file "<dir>/.<base>.XXXXXX" next to path (mode 0666
 * minus the umask, O_EXCL), registers it and returns its descriptor, with
 * its malloc'd name in *name; -1 with errno set (nothing registered). */
int igl_tempfile_create(const char *path, char **name);

/* rename(name, path), then unregisters name; 0, or -1 with errno set and
 * name still registered (the caller then discards it). */
int igl_tempfile_commit(const char *name, const char *path);

/* Removes the file name (if it is there) and unregisters it. */
void igl_tempfile_discard(const char *name);

/* Registers / unregisters a name without touching the file (for a file
 * that was made some other way, e.g. a hard-link backup).  register
 * returns 0, or -1 when out of memory. */
int igl_tempfile_register(const char *name);
void igl_tempfile_forget(const char *name);

/* Unlinks every registered file.  Async-signal-safe: a program that
 * handles the signals itself calls it from its handler. */
void igl_tempfile_cleanup(void);

/*
 * The library's hook, run when SIGINT, SIGTERM or SIGHUP arrives (after
 * the program's own irisgl_tempfile_on_signal function), before the
 * temporaries are removed and the signal is re-raised: e.g. to write the
 * last frame of a single-buffered program.  It runs in the signal
 * handler, at most once (a second signal during it re-enters the handler,
 * which skips the hooks, cleans up and ends the process), and may write
 * files through igl_image_write: the temporaries it creates are committed
 * or removed like any other.  Setting it also installs the handlers (only
 * where the disposition is the default).  NULL removes it.
 */
typedef void (*igl_signal_hook)(int sig);
void igl_tempfile_set_signal_hook(igl_signal_hook hook);

#endif
