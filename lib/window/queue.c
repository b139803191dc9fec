/* SPDX-License-Identifier: MIT */
/*
 * queue.c - the input stage's internals: the event queue that the
 * event script (events.c), the live display (display_sdl.c) and the
 * window manager push into, the state of every button and valuator,
 * ties, the timers' ticks and the input focus.
 *
 * As in IRIS GL, a device's state changes whether or not it is queued,
 * but only queued devices put events in the queue (qdevice(3G)).  The
 * entry points that read all this (qread, getvaluator, ...) are
 * input.c's; nothing here calls one of them or igl_context().
 */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "context.h"
#include "display.h"

/* ---- the queue ------------------------------------------------------- */

/* qgetfd's descriptor holds one byte while the queue is not empty, so
 * select or poll on it wakes when events wait. */
void igl_input_queue_changed(struct igl_context *c)
{
    struct igl_input *in = &c->input;
    char byte = 0;
    if (!in->qfd_open)
        return;
    if (in->nevents > 0 && !in->qfd_readable) {
        if (write(in->qfd[1], &byte, 1) == 1)
            in->qfd_readable = 1;
    } else if (in->nevents == 0 && in->qfd_readable) {
        if (read(in->qfd[0], &byte, 1) == 1)
            in->qfd_readable = 0;
    }
}

void igl_input_enqueue(struct igl_context *c, Device dev, short val)
{
    struct igl_input *in = &c->input;
    void *grown = igl_grow(in->events, &in->events_cap,
                           (size_t)in->nevents + 1, sizeof *in->events);
    if (!grown) {
        igl_warn(c, "qenter", "out of memory; event dropped");
        return;
    }
    in->events = grown;
    in->events[in->nevents].dev = dev;
    in->events[in->nevents].val = val;
    in->nevents++;
    igl_input_queue_changed(c);
}

void igl_input_event(struct igl_context *c, Device dev, short val)
{
    if (c->input.queued && c->input.queued[dev])
        igl_input_enqueue(c, dev, val);
}

static int timer_queued(const struct igl_context *c, int k)
{
    return c->input.queued && c->input.queued[TIMER0 + k];
}

static long timer_period(const struct igl_input *in, int k)
{
    return in->timer_period[k] > 0 ? in->timer_period[k] : 1;
}

/* ---- timers ---------------------------------------------------------- */

/* qdevice(3G): "The maximum number of queue entries is 50"; a program
 * that fell behind its timer gets no more than that many at once. */
#define TIMER_CATCH_UP 50

/* n ticks pass: each queued timer makes an event every period ticks.
 * The event's value is 0 (the manual gives a timer event no value). */
void igl_input_ticks_pass(struct igl_context *c, long n)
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
long igl_input_ticks_to_timer(const struct igl_context *c)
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
        igl_input_ticks_pass(c, 1);
}

void igl_input_clock(struct igl_context *c)
{
    long now;
    if (!igl_display_active(c))
        return;
    now = (long)(igl_pace_now(c) * 60.0);
    if (now > c->input.retraces) {
        igl_input_ticks_pass(c, now - c->input.retraces);
        c->input.retraces = now;
    }
}

/* ---- valuators ------------------------------------------------------- */

struct igl_valuator *igl_input_valuator_state(struct igl_context *c,
                                              Device dev)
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
    v = igl_input_valuator_state(c, dev);
    return v ? v->value : 0;
}

void igl_input_valuator(struct igl_context *c, Device dev, long value)
{
    struct igl_valuator *v = igl_input_valuator_state(c, dev);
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
    if (c->input.queued && c->input.queued[dev] && moved > 0 &&
        moved >= v->noise) {
        igl_input_enqueue(c, dev, (short)value);
        v->last_queued = value;
    }
}

void igl_input_move(struct igl_context *c, long x, long y)
{
    igl_input_valuator(c, MOUSEX, x);
    igl_input_valuator(c, MOUSEY, y);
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
    if (!(c->input.queued && c->input.queued[dev]))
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
    const unsigned char *queued = c->input.queued;
    if (!queued || !(queued[WINQUIT] || queued[WINSHUT]))
        return 0;
    igl_input_event(c, queued[WINQUIT] ? WINQUIT : WINSHUT, (short)gid);
    return 1;
}

void igl_input_focus(struct igl_context *c, long gid)
{
    if (c->input.focus == gid)
        return;
    c->input.focus = gid;
    igl_input_event(c, INPUTCHANGE, (short)gid);
}
