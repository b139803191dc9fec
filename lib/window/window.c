/* SPDX-License-Identifier: MIT */
/*
 * window.c - the window manager's entry points: opening, closing and
 * choosing windows (winopen, swinopen, winclose, winset, ginit, gbegin,
 * greset, gexit), where they are and how they stack, their titles, the
 * size constraints for the next one, the monitor.
 *
 * A window is a framebuffer plus a graphics state.  Without a size from
 * prefsize or prefposition it is the IRIS-4D/70G's whole 1280x1024
 * screen.  The list of windows that other stages look up is winlist.c's
 * (window.h); the display configuration (RGBmode, gconfig, swapbuffers,
 * gflush) is config.c's; the event queue is queue.c's.
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "color.h"
#include "context.h"
#include "display.h"
#include "fragment.h"
#include "frame.h"
#include "light.h"
#include "matrix.h"
#include "object.h"
#include "output.h"
#include "planes.h"
#include "state.h"

/* A size the program left to the window manager (no prefsize or
 * prefposition): the whole screen, as the window manager's "sweep" would
 * give at most, fitted to maxsize, keepaspect, stepunit/fudge and
 * minsize, in that order (docs/design.md). */
static void constrained_size(const struct igl_constraints *k, long *w,
                             long *h)
{
    long *size[2] = { w, h };
    for (int i = 0; i < 2; i++)
        if (k->max[i] > 0 && *size[i] > k->max[i])
            *size[i] = k->max[i];
    if (k->aspect[0] > 0 && k->aspect[1] > 0) {
        /* the largest size of that aspect inside w x h */
        if (*w * k->aspect[1] > *h * k->aspect[0])
            *w = *h * k->aspect[0] / k->aspect[1];
        else
            *h = *w * k->aspect[1] / k->aspect[0];
    }
    for (int i = 0; i < 2; i++) {
        long f = k->fudge[i], step = k->step[i];
        if (step > 0 && *size[i] > f)
            *size[i] = f + (*size[i] - f) / step * step;
        if (*size[i] < k->min[i])
            *size[i] = k->min[i];
    }
}

/* The number of pixels from a to b inclusive, saturated at LONG_MAX: the
 * difference is taken in unsigned arithmetic, where it cannot overflow
 * whatever the two corners prefposition was given. */
static long pixels_between(long a, long b)
{
    unsigned long d = a < b ? (unsigned long)b - (unsigned long)a
                            : (unsigned long)a - (unsigned long)b;
    return d >= (unsigned long)LONG_MAX ? LONG_MAX : (long)d + 1;
}

/* A corner as an int: the window's origin only places it. */
static int clamp_to_int(long v)
{
    return v < INT_MIN ? INT_MIN : v > INT_MAX ? INT_MAX : (int)v;
}

static int check_size(struct igl_context *c, const char *call, long width,
                      long height)
{
    if (width < 1 || height < 1 || width > IGL_MAX_WINDOW_SIZE ||
        height > IGL_MAX_WINDOW_SIZE) {
        igl_warn(c, call, "window size %ldx%ld is outside 1..%d", width,
                 height, IGL_MAX_WINDOW_SIZE);
        return -1;
    }
    return 0;
}

static int window_size(struct igl_context *c, const char *call, int *w,
                       int *h, int *x, int *y)
{
    long width = IGL_SCREEN_WIDTH, height = IGL_SCREEN_HEIGHT;
    *x = *y = 0;
    if (c->wm.next_noport) {
        width = height = 1;
    } else if (c->wm.next_background) {
        /* imakebackground: the whole screen, behind everything */
    } else if (c->wm.have_prefposition) {
        long x1 = c->wm.pref_x1, x2 = c->wm.pref_x2;
        long y1 = c->wm.pref_y1, y2 = c->wm.pref_y2;
        width = pixels_between(x1, x2);
        height = pixels_between(y1, y2);
        *x = clamp_to_int(x1 < x2 ? x1 : x2);
        *y = clamp_to_int(y1 < y2 ? y1 : y2);
    } else if (c->wm.have_prefsize) {
        width = c->wm.pref_w;
        height = c->wm.pref_h;
    } else {
        constrained_size(&c->wm.constraints, &width, &height);
    }
    if (check_size(c, call, width, height) < 0)
        return -1;
    /* Said before anything is drawn, not at the first frame's write. */
    if (c->output.path && width * height > IRISGL_IMAGE_MAX_PIXELS)
        igl_warn(c, call, "a %ldx%ld window's frames are larger than an "
                 "image can be (at most %ld pixels); they will not be "
                 "written", width, height, (long)IRISGL_IMAGE_MAX_PIXELS);
    *w = (int)width;
    *h = (int)height;
    return 0;
}

static struct igl_window *open_window(struct igl_context *c, const char *call,
                                      String name, long parent)
{
    struct igl_window *w;
    int width, height, x, y;
    if (window_size(c, call, &width, &height, &x, &y) < 0)
        return NULL;
    void *windows = igl_grow(c->wm.windows, &c->wm.windows_cap,
                             (size_t)c->wm.nwindows + 1,
                             sizeof *c->wm.windows);
    if (windows)
        c->wm.windows = windows;
    if (!windows || !(w = calloc(1, sizeof *w))) {
        igl_warn(c, call, "out of memory");
        return NULL;
    }
    if (igl_frame_alloc(&w->fb, width, height, 0) < 0) {
        igl_warn(c, call, "out of memory for a %dx%d framebuffer",
                 width, height);
        free(w);
        return NULL;
    }
    w->opened_by = (long)getpid();
    w->gid = c->wm.next_gid++;
    w->title = igl_strdup(name ? name : "");
    w->x = x;
    w->y = y;
    w->parent = parent;
    w->noport = c->wm.next_noport;
    w->background = c->wm.next_background;
    w->icon_w = c->wm.pref_icon_w;
    w->icon_h = c->wm.pref_icon_h;
    w->stack = w->background ? --c->wm.stack_bottom : ++c->wm.stack_top;
    w->config.rgb = 0;
    w->config.doublebuffer = 0;
    igl_planes_config_init(&w->config);
    w->pending = w->config;
    igl_state_init(&w->st, width, height);
    c->wm.windows[c->wm.nwindows++] = w;
    c->cur = w;
    /* The constraints were for this window (winopen(3G)). */
    c->wm.have_prefposition = c->wm.have_prefsize = 0;
    memset(&c->wm.constraints, 0, sizeof c->wm.constraints);
    c->wm.next_noport = c->wm.next_background = 0;
    c->wm.pref_icon_w = c->wm.pref_icon_h = 0;
    igl_display_open(c, w);
    return w;
}

long winopen(String name)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = open_window(c, "winopen", name, 0);
    if (!w)
        return -1;
    /* winopen(3G): it queues the pseudo devices INPUTCHANGE and REDRAW;
     * the new window gets the input focus and is to be drawn. */
    qdevice(REDRAW);
    qdevice(INPUTCHANGE);
    igl_input_focus(c, w->gid);
    igl_input_event(c, REDRAW, (short)w->gid);
    return w->gid;
}

/* GL2's screen (ginit, gbegin): there is no window manager, so nothing
 * queues REDRAW or INPUTCHANGE and no event says the screen is to be
 * drawn (ginit(3G): it "initializes the hardware"; the GL2 guide's
 * programs draw at once).  The screen still has the input focus, so
 * keys typed reach the program. */
static long open_screen(struct igl_context *c, const char *call)
{
    struct igl_window *w = open_window(c, call, "", 0);
    if (!w)
        return -1;
    c->input.focus = w->gid;
    return w->gid;
}

long swinopen(long parent)
{
    struct igl_context *c = igl_context();
    struct igl_window *p = igl_window_find(c, parent, NULL), *w;
    if (!p) {
        igl_warn(c, "swinopen", "no parent window %ld (ignored)", parent);
        return -1;
    }
    /* A subwindow fills its parent unless prefposition (relative to the
     * parent's origin) or prefsize says otherwise. */
    if (!c->wm.have_prefposition && !c->wm.have_prefsize) {
        c->wm.pref_w = p->fb.width;
        c->wm.pref_h = p->fb.height;
        c->wm.have_prefsize = 1;
    }
    if (!(w = open_window(c, "swinopen", p->title, parent)))
        return -1;
    w->x += p->x;
    w->y += p->y;
    igl_input_event(c, REDRAW, (short)w->gid);
    return w->gid;
}

static void free_window(struct igl_window *w)
{
    igl_frame_release(&w->fb);
    free(w->st.as.verts);
    free(w->title);
    free(w->icon_title);
    free(w);
}

void winclose(long gid)
{
    struct igl_context *c = igl_context();
    long i;
    struct igl_window *w;
    if (igl_refused_in_handler(c, c->wm.closing_by ? c->wm.closing_by
                                                : "winclose"))
        return;
    w = igl_window_find(c, gid, &i);
    if (!w) {
        igl_warn(c, "winclose", "no window %ld (ignored)", gid);
        return;
    }
    /* Its subwindows go with it. */
    for (;;) {
        long k = 0;
        while (k < c->wm.nwindows && c->wm.windows[k]->parent != gid)
            k++;
        if (k == c->wm.nwindows)
            break;
        winclose(c->wm.windows[k]->gid);
    }
    igl_window_find(c, gid, &i);
    igl_output_flush(c, w, c->wm.closing_by ? c->wm.closing_by : "winclose");
    memmove(&c->wm.windows[i], &c->wm.windows[i + 1],
            (size_t)(c->wm.nwindows - i - 1) * sizeof *c->wm.windows);
    c->wm.nwindows--;
    if (c->cur == w)
        c->cur = c->wm.nwindows ? c->wm.windows[c->wm.nwindows - 1] : NULL;
    if (c->input.focus == gid)
        igl_input_focus(c, c->cur ? c->cur->gid : 0);
    igl_display_close(c, w);
    igl_frame_settle(c);          /* its buffers are freed */
    free_window(w);
}

void winset(long gid)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_find(c, gid, NULL);
    if (!w) {
        igl_warn(c, "winset", "no window %ld (ignored)", gid);
        return;
    }
    c->cur = w;
}

long winget(void)
{
    struct igl_context *c = igl_context();
    return c->cur ? c->cur->gid : 0;
}

long gl_winat(Screencoord x, Screencoord y)
{
    struct igl_window *w = igl_window_at(igl_context(), x, y);
    return w ? w->gid : 0;
}

/* The pointer is where the MOUSEX and MOUSEY valuators say. */
long winat(void)
{
    return gl_winat((Screencoord)getvaluator(MOUSEX),
                    (Screencoord)getvaluator(MOUSEY));
}

static void set_text(char **field, String name)
{
    char *t = igl_strdup(name ? name : "");
    if (!t)
        return;
    free(*field);
    *field = t;
}

void wintitle(String name)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "wintitle");
    if (w) {
        set_text(&w->title, name);
        igl_display_title(c, w);
    }
}

void icontitle(String name)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "icontitle");
    if (w)
        set_text(&w->icon_title, name);
}

/* Stacking: each pop puts the window above all others, each push below;
 * the order is what a live display shows (design.md). */
void winpop(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "winpop");
    if (w)
        w->stack = ++c->wm.stack_top;
}

void winpush(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "winpush");
    if (w)
        w->stack = --c->wm.stack_bottom;
}

/* windepth(3G): a window's place in the stack, for ordering windows
 * from front to back: 1 is the frontmost window, 2 the one behind it,
 * and so on; 0 for a window that does not exist. */
long windepth(long gid)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_find(c, gid, NULL);
    long depth = 1;
    if (!w) {
        igl_warn(c, "windepth", "no window %ld", gid);
        return 0;
    }
    for (long i = 0; i < c->wm.nwindows; i++)
        depth += c->wm.windows[i]->stack > w->stack;
    return depth;
}

void winmove(long orgx, long orgy)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "winmove");
    if (!w)
        return;
    w->x = (int)(orgx < -32768 ? -32768 : orgx > 32767 ? 32767 : orgx);
    w->y = (int)(orgy < -32768 ? -32768 : orgy > 32767 ? 32767 : orgy);
    igl_display_reshape(c, w);
}

/* Gives w a new size and origin; the picture is lost and the program is
 * told to redraw it, as after a reshape by the user. */
static int reshape(struct igl_context *c, struct igl_window *w,
                   const char *call, long x, long y, long width, long height)
{
    if ((width != w->fb.width || height != w->fb.height) &&
        igl_refused_in_handler(c, call))
        return -1;
    if (check_size(c, call, width, height) < 0)
        return -1;
    if (width != w->fb.width || height != w->fb.height) {
        igl_frame_settle(c);      /* the old buffers are freed */
        if (igl_frame_alloc(&w->fb, (int)width, (int)height,
                            w->config.doublebuffer) < 0) {
            igl_warn(c, call, "out of memory for a %ldx%ld framebuffer "
                     "(unchanged)", width, height);
            return -1;
        }
        w->dirty = 0;
        igl_input_event(c, REDRAW, (short)w->gid);
    }
    w->x = (int)x;
    w->y = (int)y;
    igl_display_reshape(c, w);
    return 0;
}

void winposition(long x1, long x2, long y1, long y2)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "winposition");
    if (!w)
        return;
    reshape(c, w, "winposition", x1 < x2 ? x1 : x2, y1 < y2 ? y1 : y2,
            (x2 > x1 ? x2 - x1 : x1 - x2) + 1,
            (y2 > y1 ? y2 - y1 : y1 - y2) + 1);
}

/* fullscrn(3G): the window takes the whole screen, with a viewport and
 * an ortho2 of its own size, until endfullscrn gives back its place. */
void fullscrn(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "fullscrn");
    if (!w || w->fullscreen)
        return;
    w->saved_x = w->x;
    w->saved_y = w->y;
    w->saved_w = w->fb.width;
    w->saved_h = w->fb.height;
    if (reshape(c, w, "fullscrn", 0, 0, IGL_SCREEN_WIDTH,
                IGL_SCREEN_HEIGHT) < 0)
        return;
    w->fullscreen = 1;
    igl_viewport_set(c, 0, IGL_SCREEN_WIDTH - 1, 0, IGL_SCREEN_HEIGHT - 1);
    igl_matrix_ortho2(c, -0.5f, IGL_SCREEN_WIDTH - 0.5f, -0.5f,
                      IGL_SCREEN_HEIGHT - 0.5f);
}

void endfullscrn(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "endfullscrn");
    if (!w || !w->fullscreen)
        return;
    w->fullscreen = 0;
    if (reshape(c, w, "endfullscrn", w->saved_x, w->saved_y, w->saved_w,
                w->saved_h) < 0)
        return;
    igl_viewport_set(c, 0, w->fb.width - 1, 0, w->fb.height - 1);
    igl_matrix_ortho2(c, -0.5f, w->fb.width - 0.5f, -0.5f,
                      w->fb.height - 0.5f);
}

/* winattach (obsolete): gives the current window the input focus and
 * returns the window that had it. */
long winattach(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "winattach");
    long had = c->input.focus;
    if (w)
        igl_input_focus(c, w->gid);
    return had;
}

/* For the next winopen, as prefsize is. */
void noport(void) { igl_context()->wm.next_noport = 1; }
void imakebackground(void) { igl_context()->wm.next_background = 1; }

void iconsize(long x, long y)
{
    struct igl_context *c = igl_context();
    if (x < 1 || y < 1) {
        igl_warn(c, "iconsize", "size %ldx%ld is not positive (ignored)", x,
                 y);
        return;
    }
    c->wm.pref_icon_w = x;
    c->wm.pref_icon_h = y;
}

/* Keeps x, y as one of the next window's constraints. */
static void constrain(const char *call, long pair[2], long x, long y)
{
    if (x < 0 || y < 0 || x > IGL_MAX_WINDOW_SIZE || y > IGL_MAX_WINDOW_SIZE) {
        igl_warn(igl_context(), call, "%ld, %ld is outside 0..%d (ignored)",
                 x, y, IGL_MAX_WINDOW_SIZE);
        return;
    }
    pair[0] = x;
    pair[1] = y;
}

void minsize(long x, long y)
{
    constrain("minsize", igl_context()->wm.constraints.min, x, y);
}

void maxsize(long x, long y)
{
    constrain("maxsize", igl_context()->wm.constraints.max, x, y);
}

void keepaspect(long x, long y)
{
    constrain("keepaspect", igl_context()->wm.constraints.aspect, x, y);
}

void stepunit(long x, long y)
{
    constrain("stepunit", igl_context()->wm.constraints.step, x, y);
}

void fudge(long x, long y)
{
    constrain("fudge", igl_context()->wm.constraints.fudge, x, y);
}

/* winconstraints(3G): the constraints given since winopen become the
 * current window's; a prefsize or prefposition among them reshapes it. */
void winconstraints(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "winconstraints");
    long width, height;
    if (!w)
        return;
    if (c->wm.have_prefposition) {
        winposition(c->wm.pref_x1, c->wm.pref_x2, c->wm.pref_y1,
                    c->wm.pref_y2);
    } else {
        width = c->wm.have_prefsize ? c->wm.pref_w : w->fb.width;
        height = c->wm.have_prefsize ? c->wm.pref_h : w->fb.height;
        if (!c->wm.have_prefsize)
            constrained_size(&c->wm.constraints, &width, &height);
        reshape(c, w, "winconstraints", w->x, w->y, width, height);
    }
    c->wm.have_prefposition = c->wm.have_prefsize = 0;
    memset(&c->wm.constraints, 0, sizeof c->wm.constraints);
}

void prefsize(long x, long y)
{
    struct igl_context *c = igl_context();
    c->wm.pref_w = x;
    c->wm.pref_h = y;
    c->wm.have_prefsize = 1;
    c->wm.have_prefposition = 0;
}

void prefposition(long x1, long x2, long y1, long y2)
{
    struct igl_context *c = igl_context();
    c->wm.pref_x1 = x1;
    c->wm.pref_x2 = x2;
    c->wm.pref_y1 = y1;
    c->wm.pref_y2 = y2;
    c->wm.have_prefposition = 1;
    c->wm.have_prefsize = 0;
}

/* (getsize) and (getorigin): the real functions, which the header's
 * sized macros of the same names call (irisgl.h, "64-bit out-parameters"). */
void (getsize)(long *x, long *y)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "getsize");
    if (x)
        *x = w ? w->fb.width : 0;
    if (y)
        *y = w ? w->fb.height : 0;
}

void (getorigin)(long *x, long *y)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "getorigin");
    if (x)
        *x = w ? w->x : 0;
    if (y)
        *y = w ? w->y : 0;
}

/* One screen, one monitor.  setmonitor changes what getmonitor reports,
 * nothing else (there is no video timing headless). */
long getwscrn(void) { return 0; }
long getmonitor(void) { return igl_context()->wm.monitor; }

long getothermonitor(void)
{
    /* the format not shown: 60 Hz and NTSC are the IRIS's pair */
    return igl_context()->wm.monitor == HZ60 ? NTSC : HZ60;
}

void setmonitor(short type)
{
    struct igl_context *c = igl_context();
    if (type != HZ30 && type != HZ60 && type != NTSC && type != PAL &&
        type != HZ50 && type != HDTV) {
        igl_warn(c, "setmonitor", "unknown monitor type %d (ignored)", type);
        return;
    }
    c->wm.monitor = type;
}

void gexit(void)
{
    struct igl_context *c = igl_context();
    if (igl_refused_in_handler(c, "gexit"))
        return;
    c->wm.closing_by = "gexit";
    while (c->wm.nwindows > 0)
        winclose(c->wm.windows[c->wm.nwindows - 1]->gid);
    c->wm.closing_by = NULL;
}

/* greset(3G) without the colour map: the drawing state, the cursor. */
static void reset_state(struct igl_context *c, const char *call)
{
    struct igl_window *w = igl_window_for(c, call);
    igl_cursor_init(&c->cursors);
    if (w) {
        igl_state_init(&w->st, w->fb.width, w->fb.height);
        igl_state_default_buffers(&w->st, w->config.doublebuffer);
    }
}

/* ginit(3G) and gbegin(3G), GL2's start-up: without a window manager the
 * program owns the screen, so they open a window covering all of it (the
 * 4D GL's reading: winopen "performs the same function as ginit") and
 * reset the state as greset does; gbegin keeps the colour map. */
static void begin(const char *call, int reset_colormap)
{
    struct igl_context *c = igl_context();
    if (!c->cur) {
        prefposition(0, IGL_SCREEN_WIDTH - 1, 0, IGL_SCREEN_HEIGHT - 1);
        if (open_screen(c, call) < 0)
            return;
    }
    if (reset_colormap)
        igl_cmap_reset(c);
    reset_state(c, call);
}

void ginit(void) { begin("ginit", 1); }
void gbegin(void) { begin("gbegin", 0); }

void greset(void)
{
    struct igl_context *c = igl_context();
    igl_cmap_reset(c);
    reset_state(c, "greset");
}

