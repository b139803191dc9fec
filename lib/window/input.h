/* SPDX-License-Identifier: MIT */
/*
 * input.h - the input side of the library: device state and the event
 * queue (queue.c; the entry points are input.c's), cursors (cursor.c,
 * cursor_look.c), the scripted events of IRISGL_EVENTS (events.c) and
 * frame pacing (lib/output/pace.c, pace_clock.c): which moments are
 * frames, IRISGL_FRAMES, IRISGL_SECONDS and the last frame on a signal.
 *
 * The structs live in the one context (context.h embeds them); the
 * functions are what the other stages call.
 */
#ifndef IGL_INPUT_H
#define IGL_INPUT_H

#include <stddef.h>
#include <stdint.h>

#include "irisgl.h"

struct igl_context;
struct igl_window;

/* ---- device state and the queue (queue.c) -------------------------- */

struct igl_valuator {
    Device dev;
    long value, min, max;
    long noise;                 /* noise(): smallest move that is queued */
    long last_queued;           /* value of the last queued event */
};

struct igl_tie {
    Device button, v1, v2;
};

struct igl_event {
    Device dev;
    short val;
};

struct igl_input {
    unsigned char *queued;      /* one flag per Device value: qdevice */
    struct igl_event *events;   /* the queue, oldest first */
    long nevents;
    size_t events_cap;
    unsigned char *buttons;     /* one bit per Device: pressed */
    struct igl_valuator *valuators;
    long nvaluators;
    size_t valuators_cap;
    struct igl_tie *ties;
    long nties;
    size_t ties_cap;
    long focus;                 /* gid with the input focus, 0 = none */
    int qfd[2];                 /* qgetfd: readable while events wait */
    int qfd_open, qfd_readable;
    /* TIMER0..TIMER3: noise() sets how many ticks apart their events
     * come (0: every tick); ticks counts those since each one's last. */
    long timer_period[TIMCOUNT];
    long timer_ticks[TIMCOUNT];
    long retraces;              /* live display: 1/60 s ticks counted */
};

/* Puts an event in the queue if dev is queued (qdevice); IRIS GL drops
 * events of devices nobody asked for. */
void igl_input_event(struct igl_context *c, Device dev, short val);

/* Puts an event in the queue whatever the device (qenter, REDRAW of a
 * new window). */
void igl_input_enqueue(struct igl_context *c, Device dev, short val);

/* A button went down (1) or up (0): its state, its queue event and the
 * valuators tied to it. */
void igl_input_button(struct igl_context *c, Device dev, int down);

/* A valuator moved: its state (clamped to setvaluator's range) and a
 * queue event when the move is at least its noise. */
void igl_input_valuator(struct igl_context *c, Device dev, long value);

/* The pointer moved to screen position (x, y): MOUSEX/MOUSEY and the
 * valuators the cursor is attached to. */
void igl_input_move(struct igl_context *c, long x, long y);

long igl_input_value(struct igl_context *c, Device dev);

/* The input focus moves to gid (0: away from every window). */
void igl_input_focus(struct igl_context *c, long gid);

/* The queue changed: qgetfd's descriptor is made readable while events
 * wait and drained when none do. */
void igl_input_queue_changed(struct igl_context *c);

/* Valuator dev's state, made with its defaults on first use; NULL when
 * memory runs out. */
struct igl_valuator *igl_input_valuator_state(struct igl_context *c,
                                              Device dev);

/* n timer ticks pass: each queued timer makes an event every period
 * ticks; and the ticks until the next timer event, 0 with no timer
 * queued. */
void igl_input_ticks_pass(struct igl_context *c, long n);
long igl_input_ticks_to_timer(const struct igl_context *c);

/* The key (AKEY...) that types the character ch, or 0. */
Device igl_input_key_for_char(int ch);

/* Timer ticks (TIMER0..TIMER3 with noise(3G)).  A tick is a vertical
 * retrace, 1/60 s of the clock, in the live display, and one frame (as
 * IRISGL_FRAMES counts them) headless, so a headless run is the same
 * every time.  igl_input_frame_ticks runs at each frame, igl_input_clock
 * at each look at input; each counts its own kind of tick. */
void igl_input_frame_ticks(struct igl_context *c);
void igl_input_clock(struct igl_context *c);

/* The user quit window gid: WINQUIT (or WINSHUT) if the program queues
 * it, returning 1; 0 when it does not (the window manager then ends the
 * program). */
int igl_input_winquit(struct igl_context *c, long gid);

/* ---- cursors (cursor.c; init and draw in cursor_look.c) ------------- */

struct igl_cursor_glyph {
    short index;
    long type;                  /* curstype when it was defined */
    unsigned short bits[128];
    short xorigin, yorigin;
};

struct igl_cursors {
    struct igl_cursor_glyph *glyphs;
    long nglyphs;
    size_t glyphs_cap;
    long type;                  /* curstype for the next defcursor */
    short current;
    Colorindex color, wtm;
    int on;                     /* curson / cursoff */
    Device vx, vy;              /* attachcursor */
    int rgb_set;                /* RGBcursor chose the colour below */
    short rgb[3], rgb_mask[3];  /* RGBcursor's colour and writemasks */
    unsigned long changes;      /* counts changes to how it looks */
};

void igl_cursor_init(struct igl_cursors *cur);

/* Draws the cursor, when it is on, with its origin at pixel (x, y) of a
 * w x h picture (rows bottom first, 0xAABBGGRR): the live display's
 * cursor, never part of the framebuffer. */
void igl_cursor_draw(const struct igl_context *c, uint32_t *rgba, int w,
                     int h, int x, int y);

/* ---- the event script (events.c) ------------------------------------ */

struct igl_script_event {
    long line;                  /* where it is in the file */
    int at_time;                /* due at a time, else at a frame */
    long frame;
    double time;                /* seconds since the library started */
    int kind;
    Device dev;
    long a, b;                  /* the event's numbers */
    long *path;                 /* menu: item numbers, outermost first */
    long npath;
};

struct igl_script {
    char *name;
    struct igl_script_event *events;
    long nevents;
    size_t events_cap;
    long next;                  /* first queue event not yet delivered */
    long next_menu;             /* first menu choice not yet taken */
    /* A program that waited for input has lived until the event it got:
     * the moment the script has reached, at least. */
    long frame_floor;
    double time_floor;
};

/* Reads IRISGL_EVENTS; a malformed script ends the program with
 * "irisgl: file:line: what is wrong" and status 2, before any drawing. */
void igl_events_init(struct igl_context *c);

/* Delivers the scripted events that are due (their frame or time has
 * come).  With block set, a program waiting for input gets at least the
 * next scripted event, however far ahead: the wait takes that long.
 * Returns how many events it delivered. */
int igl_events_pump(struct igl_context *c, int block);

/* Frames until the script's next queue event (0 when it is due or due
 * at a time), or -1 when the script has none left. */
long igl_events_frames_ahead(struct igl_context *c);

/* A wait of n frames: the script's frame moves on by n. */
void igl_events_skip_frames(struct igl_context *c, long n);

/* The next menu choice for dopup: its item path, or NULL when the script
 * has none left (dopup then returns -1). */
const struct igl_script_event *igl_events_next_menu(struct igl_context *c);

/* ---- frame pacing (pace.c) ------------------------------------------ */

struct igl_pace {
    long frames;                /* frames completed (swaps and boundaries) */
    long limit;                 /* IRISGL_FRAMES, 0 = none */
    double seconds;             /* IRISGL_SECONDS, 0 = none */
    double start;               /* monotonic clock at start-up */
    volatile int writing;       /* a frame is being written */
    int dirty_before_clear;
};

void igl_pace_init(struct igl_context *c);

/* Seconds on the monotonic clock, and since the library started
 * (pace_clock.c). */
double igl_pace_clock(void);
double igl_pace_now(struct igl_context *c);

/* A double-buffered window swapped: one frame. */
void igl_pace_swapped(struct igl_context *c, struct igl_window *w);

/* A frame boundary of the single-buffered windows (gflush, finish, a
 * whole-window clear, a blocking qread): each one drawn since its last
 * frame is written, and together they count as one frame.  Only w when
 * w is not NULL. */
void igl_pace_boundary(struct igl_context *c, struct igl_window *w,
                       const char *call);

/* A clear is about to run in the current window: a whole-window clear of
 * a single-buffered window drawn into since its last clear ends a frame.
 * After the clear, the window holds only its background (dirty == 2). */
void igl_pace_before_clear(struct igl_context *c);
void igl_pace_after_clear(struct igl_context *c);

/* IRISGL_SECONDS for a program that has reached no frame boundary yet,
 * checked at the explicit points such a program does reach: gflush,
 * finish and every look at the queue or the devices (qtest, qread,
 * blkqread, getvaluator, getbutton).  The context getter polls nothing. */
void igl_pace_poll(struct igl_context *c);

#endif
