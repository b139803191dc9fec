/* SPDX-License-Identifier: MIT */
/*
 * pace.c - frame pacing: which moments of a program are frames.
 *
 * A double-buffered window completes a frame at each swapbuffers.  A
 * single-buffered one never says so; it completes a frame at the points
 * a program that never swaps does reach (docs/design.md, "Frames from
 * programs that never swap"): gflush and finish, a clear of the whole
 * window after drawing (the picture just drawn is about to be wiped), and
 * a qread or blkqread that has to wait (the program now shows its picture
 * until input comes).  At each such boundary the single-buffered windows
 * drawn into since their last frame are written, and together count as
 * one frame.  IRISGL_FRAMES=N ends the program after N frames of either
 * kind; IRISGL_SECONDS=S after S seconds of wall-clock time, at the next
 * frame boundary (or, for a program that reaches none, at the next
 * gflush, finish or look at the queue: igl_pace_poll).
 * On SIGINT and SIGTERM the last complete frames are what is left on disk
 * (igl_pace_signal_frame, run by the temporary-file registry's handler).
 */
#include <signal.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"
#include "display.h"
#include "output.h"
#include "tempfile.h"

/* Runs in the fatal-signal handler of tempfile.c, before the temporaries
 * are removed and the process dies of the signal.  Every frame boundary
 * has already written its frame, so a half-drawn picture must not
 * replace it; only a single-buffered window that never reached a
 * boundary (a program that drew its picture and sleeps) is written as it
 * stands.  Not while a frame is being written: that write's temporary is
 * removed and the frame before it stays. */
static struct igl_context *signalled;  /* all a handler can reach */

static void signal_frame(int sig)
{
    struct igl_context *c = signalled;
    (void)sig;
    if (c->pace.writing)
        return;
    c->pace.writing = 1;
    for (long i = 0; i < c->wm.nwindows; i++) {
        struct igl_window *w = c->wm.windows[i];
        if (!w->config.doublebuffer && w->dirty && !w->noport &&
            w->frames_written == 0)
            igl_output_flush(c, w, "signal");
    }
}

void igl_pace_init(struct igl_context *c)
{
    const char *s = getenv("IRISGL_SECONDS");
    c->pace.start = igl_pace_clock();
    if (s && *s) {
        char *end;
        double v = strtod(s, &end);
        if (*end == 0 && v > 0 && v < 1e9)
            c->pace.seconds = v;
        else
            igl_warn(c, "IRISGL_SECONDS", "'%s' is not a positive number of "
                     "seconds (ignored)", s);
    }
    signalled = c;
    igl_tempfile_set_signal_hook(signal_frame);
}

static int out_of_time(struct igl_context *c)
{
    return c->pace.seconds > 0 && igl_pace_now(c) >= c->pace.seconds;
}

/* A frame ended: IRISGL_FRAMES and IRISGL_SECONDS end the program here,
 * where every window's last frame is complete. */
static void frame_done(struct igl_context *c)
{
    c->pace.frames++;
    igl_input_frame_ticks(c);
    if ((c->output.frame_limit > 0 &&
         c->pace.frames >= c->output.frame_limit) ||
        out_of_time(c))
        exit(0);
    igl_display_poll(c, 0);
    igl_events_pump(c, 0);
}

void igl_pace_swapped(struct igl_context *c, struct igl_window *w)
{
    igl_display_show(c, w);
    frame_done(c);
}

static int ends_frame(const struct igl_window *w)
{
    return !w->config.doublebuffer && w->dirty && !w->noport;
}

/* dirty is 1 once anything but a clear has drawn (primitive.c, frame.c
 * set it so); 2 after a clear, with nothing on the background yet. */
#define ONLY_CLEARED 2

void igl_pace_boundary(struct igl_context *c, struct igl_window *w,
                       const char *call)
{
    int any = 0;
    for (long i = 0; i < c->wm.nwindows; i++) {
        struct igl_window *win = c->wm.windows[i];
        if ((w && win != w) || !ends_frame(win))
            continue;
        c->pace.writing = 1;
        igl_output_flush(c, win, call);
        c->pace.writing = 0;
        igl_display_show(c, win);
        /* Written or not (no IRISGL_OUTPUT), this frame is over. */
        win->dirty = 0;
        any = 1;
    }
    if (any)
        frame_done(c);
}

static int covers(const struct igl_rect *r, const struct igl_window *w)
{
    return r->left <= 0 && r->bottom <= 0 && r->right >= w->fb.width - 1 &&
           r->top >= w->fb.height - 1;
}

static int whole_window(const struct igl_window *w)
{
    return covers(&w->st.viewport, w) && covers(&w->st.scrmask, w);
}

void igl_pace_before_clear(struct igl_context *c)
{
    struct igl_window *w = c->cur;
    /* Only a clear of the whole window: a program that clears one
     * viewport after another is still drawing the same frame. */
    if (!w)
        return;
    c->pace.dirty_before_clear = w->dirty;
    if (ends_frame(w) && w->dirty != ONLY_CLEARED && whole_window(w))
        igl_pace_boundary(c, w, "clear");
}

void igl_pace_after_clear(struct igl_context *c)
{
    struct igl_window *w = c->cur;
    /* A clear over a clear is no frame: nothing was drawn on it.  A
     * clear of part of the window changes nothing of that. */
    if (w && w->dirty &&
        (whole_window(w) || c->pace.dirty_before_clear == ONLY_CLEARED))
        w->dirty = ONLY_CLEARED;
}

void igl_pace_poll(struct igl_context *c)
{
    /* A program that reaches frame boundaries stops at one of them. */
    if (c->pace.frames == 0 && out_of_time(c))
        exit(0);
}
