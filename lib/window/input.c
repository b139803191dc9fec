/* SPDX-License-Identifier: MIT */
/*
 * input.c - the input entry points: qdevice, qread, qtest, getvaluator,
 * setvaluator, noise, getbutton, tie, getdev and the rest, over the
 * queue and device state that queue.c keeps.
 *
 * Input comes from the event script (events.c), from qenter, from the
 * live display and from the window manager (window.c: REDRAW,
 * INPUTCHANGE).  Every look at the queue or the devices is also where a
 * program that has no frames meets IRISGL_SECONDS (igl_pace_poll).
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
    if (!c->input.queued)
        c->input.queued = calloc(65536, 1);
    return c->input.queued != NULL;
}

/* ---- timers ---------------------------------------------------------- */

/* A headless program waiting for input while a timer is queued: the
 * wait lasts until the timer's next event or the script's next one,
 * whichever comes first, and the ticks and the script's frames move on
 * together.  A scripted event due at a time (not a frame) comes first.
 * Returns 1 when the wait ended with the timer's event alone. */
static int wait_for_timer(struct igl_context *c)
{
    long dt, ahead;
    if (igl_display_active(c) || (dt = igl_input_ticks_to_timer(c)) == 0)
        return 0;
    ahead = igl_events_frames_ahead(c);
    if (ahead >= 0 && ahead <= dt) {
        /* The script's event first (the pump delivers it next). */
        igl_input_ticks_pass(c, ahead);
        return 0;
    }
    igl_events_skip_frames(c, dt);
    igl_input_ticks_pass(c, dt);
    return 1;
}

void qdevice(Device dev)
{
    struct igl_context *c = igl_context();
    if (!queue_flags(c))
        return;
    if (ISTIMER(dev) && !c->input.queued[dev]) {
        /* Its ticks count from now. */
        igl_input_clock(c);
        c->input.timer_ticks[dev - TIMER0] = 0;
    }
    c->input.queued[dev] = 1;
}

void unqdevice(Device dev)
{
    struct igl_context *c = igl_context();
    if (queue_flags(c))
        c->input.queued[dev] = 0;
}

Boolean isqueued(Device dev)
{
    struct igl_context *c = igl_context();
    return c->input.queued ? c->input.queued[dev] : 0;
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
    return c->input.nevents ? c->input.events[0].dev : 0;
}

void qreset(void)
{
    struct igl_context *c = igl_context();
    c->input.nevents = 0;
    igl_input_queue_changed(c);
}

static Device pop_event(struct igl_context *c, short *data)
{
    Device dev = c->input.events[0].dev;
    if (data)
        *data = c->input.events[0].val;
    memmove(c->input.events, c->input.events + 1,
            (size_t)(c->input.nevents - 1) * sizeof *c->input.events);
    c->input.nevents--;
    igl_input_queue_changed(c);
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
    if (c->input.nevents > 0)
        return;
    /* The program now waits with its picture on the screen: a frame. */
    igl_pace_boundary(c, NULL, call);
    while (c->input.nevents == 0) {
        if (wait_for_timer(c) || igl_events_pump(c, 1) > 0)
            continue;
        if (!igl_display_active(c))
            break;
        /* A queued timer ticks at each retrace: wake for the next. */
        igl_display_poll(c, igl_input_ticks_to_timer(c) ? 16 : 100);
        igl_input_clock(c);
    }
    if (c->input.nevents == 0) {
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
    while (c->input.nevents > 0 && got < n / 2) {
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
        igl_input_queue_changed(c);
    }
    return in->qfd[0];
}

/* ---- valuators ------------------------------------------------------- */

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
    if (!(v = igl_input_valuator_state(c, dev)))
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
    if ((val = igl_input_valuator_state(c, v)))
        val->noise = delta;
}

/* ---- buttons --------------------------------------------------------- */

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
