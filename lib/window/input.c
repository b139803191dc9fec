/* SPDX-License-Identifier: MIT */
/*
 * input.c - input devices and the event queue.
 *
 * Owns the state of every button (pressed or not) and valuator (value,
 * range, noise), ties, the input focus, the timers (TIMER0..TIMER3), and
 * the queue that qread reads.
 * Input comes from the event script (events.c), from qenter, and from
 * the window manager (window.c: REDRAW, INPUTCHANGE).  As in IRIS GL, a
 * device's state changes whether or not it is queued, but only queued
 * devices put events in the queue (qdevice(3G)).
 */
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "context.h"
#include "display.h"

/* ---- the queue ------------------------------------------------------- */

static int queue_flags(struct igl_context *c)
{
    if (!c->queued)
        c->queued = calloc(65536, 1);
    return c->queued != NULL;
}

/* qgetfd's descriptor holds one byte while the queue is not empty, so
 * select or poll on it wakes when events wait. */
static void update_fd(struct igl_context *c)
{
    struct igl_input *in = &c->input;
    char byte = 0;
    if (!in->qfd_open)
        return;
    if (c->nevents > 0 && !in->qfd_readable) {
        if (write(in->qfd[1], &byte, 1) == 1)
            in->qfd_readable = 1;
    } else if (c->nevents == 0 && in->qfd_readable) {
        if (read(in->qfd[0], &byte, 1) == 1)
            in->qfd_readable = 0;
    }
}

void igl_input_enqueue(struct igl_context *c, Device dev, short val)
{
    void *grown = igl_grow(c->events, &c->events_cap, (size_t)c->nevents + 1,
                           sizeof *c->events);
    if (!grown) {
        igl_warn(c, "qenter", "out of memory; event dropped");
        return;
    }
    c->events = grown;
    c->events[c->nevents].dev = dev;
    c->events[c->nevents].val = val;
    c->nevents++;
    update_fd(c);
}

void igl_input_event(struct igl_context *c, Device dev, short val)
{
    if (c->queued && c->queued[dev])
        igl_input_enqueue(c, dev, val);
}

/* ---- timers ---------------------------------------------------------- */

/* qdevice(3G): "The maximum number of queue entries is 50"; a program
 * that fell behind its timer gets no more than that many at once. */
#define TIMER_CATCH_UP 50

static int timer_queued(const struct igl_context *c, int k)
{
    return c->queued && c->queued[TIMER0 + k];
}

static long timer_period(const struct igl_input *in, int k)
{
    return in->timer_period[k] > 0 ? in->timer_period[k] : 1;
}

/* n ticks pass: each queued timer makes an event every period ticks.
 * The event's value is 0 (the manual gives a timer event no value). */
static void ticks_pass(struct igl_context *c, long n)
{
    struct igl_input *in = &c->input;
    for (int k = 0; k < TIMCOUNT; k++) {
        long p, due;
        if (!timer_queued(c, k))
            continue;
        p = timer_period(in, k);
        in->timer_ticks[k] += n;
        due = in->timer_ticks[k] / p;
        in->timer_ticks[k] %= p;
        for (long e = 0; e < due && e < TIMER_CATCH_UP; e++)
            igl_input_enqueue(c, (Device)(TIMER0 + k), 0);
    }
}

/* Ticks until the next timer event; 0 when no timer is queued. */
static long ticks_to_next_timer(const struct igl_context *c)
{
    long best = 0;
    for (int k = 0; k < TIMCOUNT; k++) {
        long left;
        if (!timer_queued(c, k))
            continue;
        left = timer_period(&c->input, k) - c->input.timer_ticks[k];
        if (best == 0 || left < best)
            best = left;
    }
    return best;
}

void igl_input_frame_ticks(struct igl_context *c)
{
    if (igl_display_active(c))
        igl_input_clock(c);
    else
        ticks_pass(c, 1);
}

void igl_input_clock(struct igl_context *c)
{
    long now;
    if (!igl_display_active(c))
        return;
    now = (long)(igl_pace_now(c) * 60.0);
    if (now > c->input.retraces) {
        ticks_pass(c, now - c->input.retraces);
        c->input.retraces = now;
    }
}

/* A headless program waiting for input while a timer is queued: the
 * wait lasts until the timer's next event or the script's next one,
 * whichever comes first, and the ticks and the script's frames move on
 * together.  A scripted event due at a time (not a frame) comes first.
 * Returns 1 when the wait ended with the timer's event alone. */
static int wait_for_timer(struct igl_context *c)
{
    long dt, ahead;
    if (igl_display_active(c) || (dt = ticks_to_next_timer(c)) == 0)
        return 0;
    ahead = igl_events_frames_ahead(c);
    if (ahead >= 0 && ahead <= dt) {
        /* The script's event first (the pump delivers it next). */
        ticks_pass(c, ahead);
        return 0;
    }
    igl_events_skip_frames(c, dt);
    ticks_pass(c, dt);
    return 1;
}

void qdevice(Device dev)
{
    struct igl_context *c = igl_context();
    if (!queue_flags(c))
        return;
    if (ISTIMER(dev) && !c->queued[dev]) {
        /* Its ticks count from now. */
        igl_input_clock(c);
        c->input.timer_ticks[dev - TIMER0] = 0;
    }
    c->queued[dev] = 1;
}

void unqdevice(Device dev)
{
    struct igl_context *c = igl_context();
    if (queue_flags(c))
        c->queued[dev] = 0;
}

Boolean isqueued(Device dev)
{
    struct igl_context *c = igl_context();
    return c->queued ? c->queued[dev] : 0;
}

void qenter(Device dev, short val)
{
    igl_input_enqueue(igl_context(), dev, val);
}

/* The context, with the scripted events that are due delivered: the
 * start of every call that looks at input without waiting. */
static struct igl_context *polled(void)
{
    struct igl_context *c = igl_context();
    igl_display_poll(c, 0);
    igl_input_clock(c);
    igl_events_pump(c, 0);
    igl_pace_poll(c);
    return c;
}

long qtest(void)
{
    struct igl_context *c = polled();
    return c->nevents ? c->events[0].dev : 0;
}

void qreset(void)
{
    struct igl_context *c = igl_context();
    c->nevents = 0;
    update_fd(c);
}

static Device pop_event(struct igl_context *c, short *data)
{
    Device dev = c->events[0].dev;
    if (data)
        *data = c->events[0].val;
    memmove(c->events, c->events + 1,
            (size_t)(c->nevents - 1) * sizeof *c->events);
    c->nevents--;
    update_fd(c);
    return dev;
}

/* Waits for an event: the script's next events arrive at once, then the
 * desktop's when windows are shown.  Headless, with nothing left to come
 * the program would wait forever, so it ends as it would end (frames
 * written at exit). */
static void wait_for_event(struct igl_context *c, const char *call)
{
    igl_display_poll(c, 0);
    igl_input_clock(c);
    igl_events_pump(c, 0);
    igl_pace_poll(c);
    if (c->nevents > 0)
        return;
    /* The program now waits with its picture on the screen: a frame. */
    igl_pace_boundary(c, NULL, call);
    while (c->nevents == 0) {
        if (wait_for_timer(c) || igl_events_pump(c, 1) > 0)
            continue;
        if (!igl_display_active(c))
            break;
        /* A queued timer ticks at each retrace: wake for the next. */
        igl_display_poll(c, ticks_to_next_timer(c) ? 16 : 100);
        igl_input_clock(c);
    }
    if (c->nevents == 0) {
        igl_warn(c, call, "the event queue is empty and no input arrives "
                 "headless; exiting");
        exit(0);
    }
}

long qread(short *data)
{
    struct igl_context *c = igl_context();
    wait_for_event(c, "qread");
    return pop_event(c, data);
}

long blkqread(short data[], short n)
{
    struct igl_context *c = igl_context();
    long got = 0;
    if (!data || n < 2) {
        igl_warn(c, "blkqread", "needs an array of at least 2 shorts "
                 "(ignored)");
        return 0;
    }
    /* blkqread(3G): blocks like qread, then takes what is waiting, up to
     * n/2 entries of device and value. */
    wait_for_event(c, "blkqread");
    while (c->nevents > 0 && got < n / 2) {
        short val;
        data[2 * got] = (short)pop_event(c, &val);
        data[2 * got + 1] = val;
        got++;
    }
    return got;
}

long qgetfd(void)
{
    struct igl_context *c = igl_context();
    struct igl_input *in = &c->input;
    if (!in->qfd_open) {
        if (pipe(in->qfd) < 0) {
            igl_warn(c, "qgetfd", "cannot make the descriptor: %s",
                     strerror(errno));
            return -1;
        }
        for (int k = 0; k < 2; k++) {
            fcntl(in->qfd[k], F_SETFL, O_NONBLOCK);
            fcntl(in->qfd[k], F_SETFD, FD_CLOEXEC);
        }
        in->qfd_open = 1;
        igl_events_pump(c, 0);
        update_fd(c);
    }
    return in->qfd[0];
}

/* ---- valuators ------------------------------------------------------- */

static struct igl_valuator *valuator(struct igl_context *c, Device dev)
{
    struct igl_input *in = &c->input;
    struct igl_valuator *v;
    for (long i = 0; i < in->nvaluators; i++)
        if (in->valuators[i].dev == dev)
            return &in->valuators[i];
    v = igl_grow(in->valuators, &in->valuators_cap,
                 (size_t)in->nvaluators + 1, sizeof *v);
    if (!v)
        return NULL;
    in->valuators = v;
    v = &in->valuators[in->nvaluators++];
    memset(v, 0, sizeof *v);
    v->dev = dev;
    v->min = -32768;
    v->max = 32767;
    /* The pointer starts in the middle of the screen. */
    if (dev == MOUSEX || dev == CURSORX) {
        v->value = IGL_SCREEN_WIDTH / 2;
        v->min = 0;
        v->max = IGL_SCREEN_WIDTH - 1;
    } else if (dev == MOUSEY || dev == CURSORY) {
        v->value = IGL_SCREEN_HEIGHT / 2;
        v->min = 0;
        v->max = IGL_SCREEN_HEIGHT - 1;
    }
    v->last_queued = v->value;
    return v;
}

long igl_input_value(struct igl_context *c, Device dev)
{
    struct igl_valuator *v;
    /* The cursor valuators follow what the cursor is attached to. */
    if (dev == CURSORX && c->cursors.vx && c->cursors.vx != CURSORX)
        dev = c->cursors.vx;
    else if (dev == CURSORY && c->cursors.vy && c->cursors.vy != CURSORY)
        dev = c->cursors.vy;
    v = valuator(c, dev);
    return v ? v->value : 0;
}

void igl_input_valuator(struct igl_context *c, Device dev, long value)
{
    struct igl_valuator *v = valuator(c, dev);
    long moved;
    if (!v)
        return;
    if (value < v->min)
        value = v->min;
    if (value > v->max)
        value = v->max;
    v->value = value;
    moved = value - v->last_queued;
    if (moved < 0)
        moved = -moved;
    /* noise(3G): a valuator must move at least delta to be queued. */
    if (c->queued && c->queued[dev] && moved > 0 && moved >= v->noise) {
        igl_input_enqueue(c, dev, (short)value);
        v->last_queued = value;
    }
}

void igl_input_move(struct igl_context *c, long x, long y)
{
    igl_input_valuator(c, MOUSEX, x);
    igl_input_valuator(c, MOUSEY, y);
}

long getvaluator(Device dev)
{
    struct igl_context *c = polled();
    if (!ISVALUATOR(dev)) {
        igl_warn(c, "getvaluator", "device %u is not a valuator (returns 0)",
                 (unsigned)dev);
        return 0;
    }
    return igl_input_value(c, dev);
}

void setvaluator(Device dev, short init, short vmin, short vmax)
{
    struct igl_context *c = igl_context();
    struct igl_valuator *v;
    if (!ISVALUATOR(dev) || vmin > vmax) {
        igl_warn(c, "setvaluator", "device %u with range %d..%d is not a "
                 "valuator and a range (ignored)", (unsigned)dev, vmin, vmax);
        return;
    }
    if (!(v = valuator(c, dev)))
        return;
    v->min = vmin;
    v->max = vmax;
    v->value = init < vmin ? vmin : init > vmax ? vmax : init;
    v->last_queued = v->value;
}

void noise(Device v, short delta)
{
    struct igl_context *c = igl_context();
    struct igl_valuator *val;
    if ((!ISVALUATOR(v) && !ISTIMER(v)) || delta < 0) {
        igl_warn(c, "noise", "device %u, delta %d: not a valuator or timer "
                 "and a delta >= 0 (ignored)", (unsigned)v, delta);
        return;
    }
    /* A timer (TIMER0..TIMER3) makes an event every delta ticks. */
    if (ISTIMER(v)) {
        c->input.timer_period[v - TIMER0] = delta;
        return;
    }
    if ((val = valuator(c, v)))
        val->noise = delta;
}

/* ---- buttons --------------------------------------------------------- */

static int buttons(struct igl_context *c)
{
    if (!c->input.buttons)
        c->input.buttons = calloc(65536 / 8, 1);
    return c->input.buttons != NULL;
}

void igl_input_button(struct igl_context *c, Device dev, int down)
{
    unsigned char bit = (unsigned char)(1u << (dev & 7));
    if (!buttons(c))
        return;
    if (down)
        c->input.buttons[dev >> 3] |= bit;
    else
        c->input.buttons[dev >> 3] &= (unsigned char)~bit;
    if (!(c->queued && c->queued[dev]))
        return;
    igl_input_enqueue(c, dev, (short)(down != 0));
    /* tie(3G): the button's entry, then v1's, then v2's. */
    for (long i = 0; i < c->input.nties; i++) {
        const struct igl_tie *t = &c->input.ties[i];
        if (t->button != dev)
            continue;
        if (t->v1)
            igl_input_enqueue(c, t->v1, (short)igl_input_value(c, t->v1));
        if (t->v2)
            igl_input_enqueue(c, t->v2, (short)igl_input_value(c, t->v2));
    }
}

Boolean getbutton(Device dev)
{
    struct igl_context *c = polled();
    /* getbutton(3G): "If num is invalid, -1 is returned." */
    if (!ISBUTTON(dev)) {
        igl_warn(c, "getbutton", "device %u is not a button (returns -1)",
                 (unsigned)dev);
        return -1;
    }
    return c->input.buttons ? (c->input.buttons[dev >> 3] >> (dev & 7)) & 1
                            : 0;
}

void tie(Device b, Device v1, Device v2)
{
    struct igl_context *c = igl_context();
    struct igl_input *in = &c->input;
    long i;
    if (!ISBUTTON(b) || (v1 && !ISVALUATOR(v1)) || (v2 && !ISVALUATOR(v2))) {
        igl_warn(c, "tie", "needs a button and valuators (ignored)");
        return;
    }
    for (i = 0; i < in->nties && in->ties[i].button != b; i++)
        ;
    if (!v1 && !v2) {                   /* untie */
        if (i < in->nties)
            in->ties[i] = in->ties[--in->nties];
        return;
    }
    if (i == in->nties) {
        void *grown = igl_grow(in->ties, &in->ties_cap, (size_t)i + 1,
                               sizeof *in->ties);
        if (!grown)
            return;
        in->ties = grown;
        in->nties++;
    }
    in->ties[i].button = b;
    /* One valuator is tied with v2 = 0 (it may come as v1 or v2). */
    in->ties[i].v1 = v1 ? v1 : v2;
    in->ties[i].v2 = v1 ? v2 : 0;
}

void getdev(long n, const Device devs[], short vals[])
{
    struct igl_context *c = igl_context();
    if (n < 0 || (n > 0 && (!devs || !vals))) {
        igl_warn(c, "getdev", "bad device list (ignored)");
        return;
    }
    for (long i = 0; i < n; i++) {
        if (ISBUTTON(devs[i]))
            vals[i] = (short)getbutton(devs[i]);
        else if (ISVALUATOR(devs[i]))
            vals[i] = (short)getvaluator(devs[i]);
        else
            vals[i] = 0;
    }
}

/* ---- keys, focus, quitting ------------------------------------------- */

/* The key that types each character, on the IRIS keyboard. */
Device igl_input_key_for_char(int ch)
{
    static const char letters[] = "abcdefghijklmnopqrstuvwxyz";
    static const Device letter_keys[26] = {
        AKEY, BKEY, CKEY, DKEY, EKEY, FKEY, GKEY, HKEY, IKEY, JKEY, KKEY,
        LKEY, MKEY, NKEY, OKEY, PKEY, QKEY, RKEY, SKEY, TKEY, UKEY, VKEY,
        WKEY, XKEY, YKEY, ZKEY
    };
    static const Device digit_keys[10] = {
        ZEROKEY, ONEKEY, TWOKEY, THREEKEY, FOURKEY, FIVEKEY, SIXKEY,
        SEVENKEY, EIGHTKEY, NINEKEY
    };
    static const char punct[] = ";,-['./=`]\\";
    static const Device punct_keys[] = {
        SEMICOLONKEY, COMMAKEY, MINUSKEY, LEFTBRACKETKEY, QUOTEKEY,
        PERIODKEY, VIRGULEKEY, EQUALKEY, ACCENTGRAVEKEY, RIGHTBRACKETKEY,
        BACKSLASHKEY
    };
    const char *p;
    if (ch >= 'A' && ch <= 'Z')
        ch += 'a' - 'A';
    if (ch >= '0' && ch <= '9')
        return digit_keys[ch - '0'];
    if (ch && (p = strchr(letters, ch)))
        return letter_keys[p - letters];
    if (ch && (p = strchr(punct, ch)))
        return punct_keys[p - punct];
    return 0;
}

int igl_input_winquit(struct igl_context *c, long gid)
{
    if (!c->queued || !(c->queued[WINQUIT] || c->queued[WINSHUT]))
        return 0;
    igl_input_event(c, c->queued[WINQUIT] ? WINQUIT : WINSHUT, (short)gid);
    return 1;
}


void igl_input_focus(struct igl_context *c, long gid)
{
    if (c->input.focus == gid)
        return;
    c->input.focus = gid;
    igl_input_event(c, INPUTCHANGE, (short)gid);
}

/* ---- hardware with no counterpart headless --------------------------- */

/* The keyboard bell and lamps, the dial-and-button box, screen blanking
 * and the vertical retrace: accepted, with nothing to act on. */
void ringbell(void) {}
void setbell(Byte mode) { (void)mode; }
void lampon(Byte lamps) { (void)lamps; }
void lampoff(Byte lamps) { (void)lamps; }
void clkon(void) {}
void clkoff(void) {}
void dbtext(char str[8]) { (void)str; }
void setdblights(unsigned long mask) { (void)mask; }
void blankscreen(Boolean b) { (void)b; }
void blanktime(long nframes) { (void)nframes; }
void gsync(void) {}
void swapinterval(short frames) { (void)frames; }
