/* SPDX-License-Identifier: MIT */
/*
 * events.c - the event script: IRISGL_EVENTS=FILE drives an interactive
 * program headless, repeatably.
 *
 * Owns reading the script (docs/events.md) and delivering its events
 * when their frame or time comes: keys, buttons, pointer and valuator
 * moves, REDRAW, INPUTCHANGE, WINQUIT, raw queue entries, and the menu
 * choices dopup takes.  Delivery goes through queue.c, so a scripted
 * event behaves as a real one: device state always changes, and only
 * queued devices put entries in the queue.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"

enum event_kind {
    EV_KEY, EV_PRESS, EV_RELEASE, EV_CLICK, EV_MOVE, EV_VALUATOR,
    EV_REDRAW, EV_INPUTCHANGE, EV_WINQUIT, EV_MENU, EV_RAW
};

static const struct { const char *name; Device dev; } device_names[] = {
#define DEV(name) { #name, name },
#include "devices.def"
#undef DEV
};

/* Named keys: the ASCII code KEYBD reports and the key's own button. */
static const struct { const char *name; int ascii; Device dev; } key_names[] = {
    { "SPACE", ' ', SPACEKEY }, { "ESC", 27, ESCKEY },
    { "RET", '\r', RETKEY }, { "RETURN", '\r', RETKEY },
    { "ENTER", '\r', RETKEY }, { "TAB", '\t', TABKEY },
    { "BACKSPACE", 8, BACKSPACEKEY }, { "DEL", 127, DELKEY },
    { "LINEFEED", '\n', LINEFEEDKEY },
};

/* ---- reading --------------------------------------------------------- */

struct reader {
    const char *file;
    long line;
    char **tok;
    int ntok;
};

/* Reports "irisgl: file:line: " and fmt (one %s, arg) and ends the
 * program: before any drawing, nothing is written, nothing half done. */
static void fail(const struct reader *r, const char *fmt, const char *arg)
{
    /* A bad token is quoted up to 64 bytes (a 1 MiB token is not worth
     * echoing); room for the whole message, whatever the file name. */
    enum { QUOTED_MAX = 64 };
    char quoted[QUOTED_MAX + 4];
    size_t len;
    char *msg;

    if (strlen(arg) > QUOTED_MAX) {
        memcpy(quoted, arg, QUOTED_MAX);
        memcpy(quoted + QUOTED_MAX, "...", 4);
        arg = quoted;
    }
    len = strlen(r->file) + strlen(fmt) + strlen(arg) + 32;
    msg = malloc(len);
    if (msg)
        igl_format_at(msg, len, r->file, r->line, fmt, arg);
    fprintf(stderr, "irisgl: %s\n",
            msg ? msg : "IRISGL_EVENTS: out of memory");
    exit(2);
}

static long number(const struct reader *r, const char *s, long lo, long hi,
                   const char *what)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (*s == 0 || *end != 0 || errno || v < lo || v > hi) {
        char msg[128];
        snprintf(msg, sizeof msg, "%s must be an integer in %ld..%ld, not "
                 "'%%s'", what, lo, hi);
        fail(r, msg, s);
    }
    return v;
}

static Device device(const struct reader *r, const char *s)
{
    for (size_t i = 0; i < sizeof device_names / sizeof *device_names; i++)
        if (strcmp(device_names[i].name, s) == 0)
            return device_names[i].dev;
    if (*s >= '0' && *s <= '9')
        return (Device)number(r, s, 0, 65535, "a device number");
    fail(r, "unknown device '%s'", s);
    return 0;
}

static void want_args(const struct reader *r, int lo, int hi)
{
    int n = r->ntok - 1;
    if (n < lo)
        fail(r, "'%s' needs more arguments", r->tok[0]);
    if (n > hi)
        fail(r, "too many arguments to '%s'", r->tok[0]);
}

static void parse_key(const struct reader *r, struct igl_script_event *ev)
{
    const char *k = r->tok[1];
    want_args(r, 1, 1);
    ev->a = -1;
    if (k[1] == 0 && k[0] > ' ' && k[0] < 127) {
        ev->a = k[0];
        ev->dev = igl_input_key_for_char(k[0]);
        return;
    }
    for (size_t i = 0; i < sizeof key_names / sizeof *key_names; i++)
        if (strcmp(key_names[i].name, k) == 0) {
            ev->a = key_names[i].ascii;
            ev->dev = key_names[i].dev;
            return;
        }
    ev->dev = device(r, k);
    if (!ISBUTTON(ev->dev))
        fail(r, "'%s' is not a key", k);
}

static long window_arg(const struct reader *r)
{
    want_args(r, 0, 1);
    return r->ntok > 1 ? number(r, r->tok[1], 0, 32767, "a window id") : -1;
}

static void parse_event(const struct reader *r, struct igl_script_event *ev)
{
    const char *what = r->tok[0];
    if (strcmp(what, "key") == 0) {
        ev->kind = EV_KEY;
        parse_key(r, ev);
    } else if (!strcmp(what, "press") || !strcmp(what, "release") ||
               !strcmp(what, "click")) {
        ev->kind = what[0] == 'p' ? EV_PRESS : what[0] == 'r' ? EV_RELEASE
                                                              : EV_CLICK;
        want_args(r, 1, 1);
        ev->dev = device(r, r->tok[1]);
        if (!ISBUTTON(ev->dev))
            fail(r, "'%s' is not a button", r->tok[1]);
    } else if (strcmp(what, "move") == 0) {
        ev->kind = EV_MOVE;
        want_args(r, 2, 2);
        ev->a = number(r, r->tok[1], -32768, 32767, "x");
        ev->b = number(r, r->tok[2], -32768, 32767, "y");
    } else if (strcmp(what, "valuator") == 0) {
        ev->kind = EV_VALUATOR;
        want_args(r, 2, 2);
        ev->dev = device(r, r->tok[1]);
        if (!ISVALUATOR(ev->dev))
            fail(r, "'%s' is not a valuator", r->tok[1]);
        ev->a = number(r, r->tok[2], -32768, 32767, "the value");
    } else if (strcmp(what, "redraw") == 0) {
        ev->kind = EV_REDRAW;
        ev->a = window_arg(r);
    } else if (strcmp(what, "inputchange") == 0) {
        ev->kind = EV_INPUTCHANGE;
        ev->a = window_arg(r);
    } else if (strcmp(what, "winquit") == 0) {
        ev->kind = EV_WINQUIT;
        ev->a = window_arg(r);
    } else if (strcmp(what, "event") == 0) {
        ev->kind = EV_RAW;
        want_args(r, 2, 2);
        ev->dev = device(r, r->tok[1]);
        ev->a = number(r, r->tok[2], -32768, 32767, "the value");
    } else if (strcmp(what, "menu") == 0) {
        ev->kind = EV_MENU;
        want_args(r, 1, 1000000);
        if (strcmp(r->tok[1], "none") == 0) {
            want_args(r, 1, 1);
            return;
        }
        ev->npath = r->ntok - 1;
        if (!(ev->path = malloc((size_t)ev->npath * sizeof *ev->path)))
            fail(r, "out of memory%s", "");
        for (long i = 0; i < ev->npath; i++)
            ev->path[i] = number(r, r->tok[i + 1], 1, 1000000000,
                                 "a menu item number");
    } else {
        fail(r, "unknown event '%s'", what);
    }
}

/* Splits line into whitespace-separated tokens, dropping a '#' comment. */
static int split(char *line, char ***tok, size_t *cap)
{
    int n = 0;
    char *save = NULL, *hash = strchr(line, '#');
    if (hash)
        *hash = 0;
    for (char *t = strtok_r(line, " \t\r\n", &save); t;
         t = strtok_r(NULL, " \t\r\n", &save)) {
        char **grown = igl_grow(*tok, cap, (size_t)n + 1, sizeof **tok);
        if (!grown)
            return -1;
        *tok = grown;
        (*tok)[n++] = t;
    }
    return n;
}

static void read_script(struct igl_context *c, FILE *fp, const char *file)
{
    struct igl_script *s = &c->script;
    struct reader r = { file, 0, NULL, 0 };
    char *line = NULL;
    size_t len = 0, cap = 0, line_cap = 0;
    int at_time = 0, got;
    long frame = 0;
    double time = 0;
    /* A line of at most IGL_LINE_MAX bytes (base.h); a NUL byte, a
     * longer line or a failed read stops the program like any other
     * error, never as the end of the script. */
    while ((got = igl_line_read(fp, &line, &line_cap, &len)) != IGL_LINE_EOF) {
        struct igl_script_event ev;
        char **all;
        r.line++;
        if (got == IGL_LINE_ERROR)
            fail(&r, "read error: %s", strerror(errno));
        if (got < 0)
            fail(&r, "%s", igl_line_problem(got));
        if ((r.ntok = split(line, &r.tok, &cap)) < 0)
            fail(&r, "out of memory%s", "");
        all = r.tok;
        if (r.ntok == 0)
            continue;
        if (strcmp(r.tok[0], "frame") == 0 || strcmp(r.tok[0], "time") == 0) {
            if (r.ntok < 3)
                fail(&r, "'%s' needs a moment and an event", r.tok[0]);
            if (r.tok[0][0] == 'f') {
                long f = number(&r, r.tok[1], 0, 1000000000, "the frame");
                if (f < frame)
                    fail(&r, "frame %s is before the frame of an earlier "
                         "line", r.tok[1]);
                frame = f;
                at_time = 0;
            } else {
                char *end;
                double t = strtod(r.tok[1], &end);
                if (*end == 's')
                    end++;
                if (end == r.tok[1] || *end || !(t >= 0 && t < 1e9))
                    fail(&r, "the time must be seconds >= 0, not '%s'",
                         r.tok[1]);
                if (t < time)
                    fail(&r, "time %s is before the time of an earlier line",
                         r.tok[1]);
                time = t;
                at_time = 1;
            }
            r.tok += 2;
            r.ntok -= 2;
        }
        memset(&ev, 0, sizeof ev);
        ev.line = r.line;
        ev.at_time = at_time;
        ev.frame = frame;
        ev.time = time;
        parse_event(&r, &ev);
        r.tok = all;
        void *grown = igl_grow(s->events, &s->events_cap,
                               (size_t)s->nevents + 1, sizeof *s->events);
        if (!grown)
            fail(&r, "out of memory%s", "");
        s->events = grown;
        s->events[s->nevents++] = ev;
    }
    free(line);
    free(r.tok);
}

void igl_events_init(struct igl_context *c)
{
    const char *path = getenv("IRISGL_EVENTS");
    FILE *fp;
    if (!path || !*path)
        return;
    if (!(fp = fopen(path, "r"))) {
        fprintf(stderr, "irisgl: IRISGL_EVENTS: cannot open '%s': %s\n", path,
                strerror(errno));
        exit(2);
    }
    c->script.name = igl_strdup(path);
    read_script(c, fp, path);
    fclose(fp);
}

/* ---- delivering ------------------------------------------------------ */

static int due(struct igl_context *c, const struct igl_script_event *ev)
{
    const struct igl_script *s = &c->script;
    if (ev->at_time)
        return ev->time <= s->time_floor || ev->time <= igl_pace_now(c);
    return ev->frame <= s->frame_floor || ev->frame <= c->pace.frames;
}

static long window_of(struct igl_context *c, long gid)
{
    return gid >= 0 ? gid : c->cur ? c->cur->gid : 0;
}

static void deliver(struct igl_context *c, const struct igl_script_event *ev)
{
    switch (ev->kind) {
    case EV_KEY:
        if (ev->dev)
            igl_input_button(c, ev->dev, 1);
        if (ev->a >= 0)
            igl_input_event(c, KEYBD, (short)ev->a);
        if (ev->dev)
            igl_input_button(c, ev->dev, 0);
        break;
    case EV_PRESS: igl_input_button(c, ev->dev, 1); break;
    case EV_RELEASE: igl_input_button(c, ev->dev, 0); break;
    case EV_CLICK:
        igl_input_button(c, ev->dev, 1);
        igl_input_button(c, ev->dev, 0);
        break;
    case EV_MOVE: igl_input_move(c, ev->a, ev->b); break;
    case EV_VALUATOR: igl_input_valuator(c, ev->dev, ev->a); break;
    case EV_REDRAW:
        igl_input_event(c, REDRAW, (short)window_of(c, ev->a));
        break;
    case EV_INPUTCHANGE:
        igl_input_focus(c, window_of(c, ev->a));
        break;
    case EV_WINQUIT:
        if (igl_input_winquit(c, window_of(c, ev->a)))
            break;
        /* A program that does not queue WINQUIT is ended by the window
         * manager when its window is quit; its frames are written. */
        igl_warn(c, "IRISGL_EVENTS", "%s:%ld: winquit: WINQUIT is not "
                 "queued, so the window manager ends the program",
                 c->script.name, ev->line);
        exit(0);
    case EV_RAW: igl_input_event(c, ev->dev, (short)ev->a); break;
    default: break;
    }
}

int igl_events_pump(struct igl_context *c, int block)
{
    struct igl_script *s = &c->script;
    int delivered = 0;
    while (s->next < s->nevents) {
        const struct igl_script_event *ev = &s->events[s->next];
        if (ev->kind == EV_MENU) {          /* dopup's, not the queue's */
            s->next++;
            continue;
        }
        if (!due(c, ev)) {
            if (!block)
                break;
            /* The wait lasts until this event: the script moves on. */
            if (ev->at_time)
                s->time_floor = ev->time;
            else
                s->frame_floor = ev->frame;
        }
        block = 0;
        s->next++;
        deliver(c, ev);
        delivered++;
    }
    return delivered;
}

/* The frame the script has reached: a wait moves it past the program's. */
static long script_frame(const struct igl_context *c)
{
    return c->script.frame_floor > c->pace.frames ? c->script.frame_floor
                                                  : c->pace.frames;
}

long igl_events_frames_ahead(struct igl_context *c)
{
    const struct igl_script *s = &c->script;
    for (long i = s->next; i < s->nevents; i++) {
        const struct igl_script_event *ev = &s->events[i];
        if (ev->kind == EV_MENU)
            continue;
        if (ev->at_time || due(c, ev))
            return 0;
        return ev->frame - script_frame(c);
    }
    return -1;
}

void igl_events_skip_frames(struct igl_context *c, long n)
{
    c->script.frame_floor = script_frame(c) + n;
}

const struct igl_script_event *igl_events_next_menu(struct igl_context *c)
{
    struct igl_script *s = &c->script;
    while (s->next_menu < s->nevents) {
        const struct igl_script_event *ev = &s->events[s->next_menu++];
        if (ev->kind == EV_MENU)
            return ev;
    }
    return NULL;
}
