/* SPDX-License-Identifier: MIT */
/*
 * window.c - windows, display configuration, device inquiries and the
 * event queue, headless.
 *
 * A window is a framebuffer plus a graphics state.  Without a size from
 * prefsize or prefposition it is the IRIS-4D/70G's whole 1280x1024
 * screen.  Like IRIS GL, a new window is in colour-map, single-buffer
 * mode until RGBmode/doublebuffer and gconfig say otherwise.  The window
 * manager's calls keep their state here too: origin, size constraints,
 * stacking, titles, subwindows, full-screen mode; the event queue is
 * input.c's.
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

/* ---- windows --------------------------------------------------------- */

static struct igl_window *find_window(struct igl_context *c, long gid,
                                      long *index)
{
    for (long i = 0; i < c->nwindows; i++) {
        if (c->windows[i]->gid == gid) {
            if (index)
                *index = i;
            return c->windows[i];
        }
    }
    return NULL;
}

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
    if (c->next_noport) {
        width = height = 1;
    } else if (c->next_background) {
        /* imakebackground: the whole screen, behind everything */
    } else if (c->have_prefposition) {
        long x1 = c->pref_x1, x2 = c->pref_x2, y1 = c->pref_y1, y2 = c->pref_y2;
        width = pixels_between(x1, x2);
        height = pixels_between(y1, y2);
        *x = clamp_to_int(x1 < x2 ? x1 : x2);
        *y = clamp_to_int(y1 < y2 ? y1 : y2);
    } else if (c->have_prefsize) {
        width = c->pref_w;
        height = c->pref_h;
    } else {
        constrained_size(&c->constraints, &width, &height);
    }
    if (check_size(c, call, width, height) < 0)
        return -1;
    /* Said before anything is drawn, not at the first frame's write. */
    if (c->output_path && width * height > IRISGL_IMAGE_MAX_PIXELS)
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
    void *windows = igl_grow(c->windows, &c->windows_cap,
                             (size_t)c->nwindows + 1, sizeof *c->windows);
    if (windows)
        c->windows = windows;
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
    w->gid = c->next_gid++;
    w->title = igl_strdup(name ? name : "");
    w->x = x;
    w->y = y;
    w->parent = parent;
    w->noport = c->next_noport;
    w->background = c->next_background;
    w->icon_w = c->pref_icon_w;
    w->icon_h = c->pref_icon_h;
    w->stack = w->background ? --c->stack_bottom : ++c->stack_top;
    w->config.rgb = 0;
    w->config.doublebuffer = 0;
    igl_planes_config_init(&w->config);
    w->pending = w->config;
    igl_state_init(&w->st, width, height);
    c->windows[c->nwindows++] = w;
    c->cur = w;
    /* The constraints were for this window (winopen(3G)). */
    c->have_prefposition = c->have_prefsize = 0;
    memset(&c->constraints, 0, sizeof c->constraints);
    c->next_noport = c->next_background = 0;
    c->pref_icon_w = c->pref_icon_h = 0;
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
    struct igl_window *p = find_window(c, parent, NULL), *w;
    if (!p) {
        igl_warn(c, "swinopen", "no parent window %ld (ignored)", parent);
        return -1;
    }
    /* A subwindow fills its parent unless prefposition (relative to the
     * parent's origin) or prefsize says otherwise. */
    if (!c->have_prefposition && !c->have_prefsize) {
        c->pref_w = p->fb.width;
        c->pref_h = p->fb.height;
        c->have_prefsize = 1;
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
    if (igl_refused_in_handler(c, c->closing_by ? c->closing_by
                                                : "winclose"))
        return;
    w = find_window(c, gid, &i);
    if (!w) {
        igl_warn(c, "winclose", "no window %ld (ignored)", gid);
        return;
    }
    /* Its subwindows go with it. */
    for (;;) {
        long k = 0;
        while (k < c->nwindows && c->windows[k]->parent != gid)
            k++;
        if (k == c->nwindows)
            break;
        winclose(c->windows[k]->gid);
    }
    find_window(c, gid, &i);
    igl_output_flush(c, w, c->closing_by ? c->closing_by : "winclose");
    memmove(&c->windows[i], &c->windows[i + 1],
            (size_t)(c->nwindows - i - 1) * sizeof *c->windows);
    c->nwindows--;
    if (c->cur == w)
        c->cur = c->nwindows ? c->windows[c->nwindows - 1] : NULL;
    if (c->input.focus == gid)
        igl_input_focus(c, c->cur ? c->cur->gid : 0);
    igl_display_close(c, w);
    igl_frame_settle(c);          /* its buffers are freed */
    free_window(w);
}

void winset(long gid)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = find_window(c, gid, NULL);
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

/* gl_winat and winat (SGI's libgl, not in gl.h; mex and 4Sight programs
 * use them to find the window under the cursor): the gid of the nearest
 * window in the stacking order whose screen rectangle holds the point,
 * 0 over the bare screen.  noport windows are never on the screen. */
struct igl_window *igl_window_at(struct igl_context *c, long x, long y)
{
    struct igl_window *best = NULL;
    for (long i = 0; i < c->nwindows; i++) {
        struct igl_window *w = c->windows[i];
        if (w->noport || x < w->x || y < w->y || x - w->x >= w->fb.width ||
            y - w->y >= w->fb.height)
            continue;
        if (!best || w->stack > best->stack)
            best = w;
    }
    return best;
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
        w->stack = ++c->stack_top;
}

void winpush(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "winpush");
    if (w)
        w->stack = --c->stack_bottom;
}

/* windepth(3G): a window's place in the stack, for ordering windows
 * from front to back: 1 is the frontmost window, 2 the one behind it,
 * and so on; 0 for a window that does not exist. */
long windepth(long gid)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = find_window(c, gid, NULL);
    long depth = 1;
    if (!w) {
        igl_warn(c, "windepth", "no window %ld", gid);
        return 0;
    }
    for (long i = 0; i < c->nwindows; i++)
        depth += c->windows[i]->stack > w->stack;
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
void noport(void) { igl_context()->next_noport = 1; }
void imakebackground(void) { igl_context()->next_background = 1; }

void iconsize(long x, long y)
{
    struct igl_context *c = igl_context();
    if (x < 1 || y < 1) {
        igl_warn(c, "iconsize", "size %ldx%ld is not positive (ignored)", x,
                 y);
        return;
    }
    c->pref_icon_w = x;
    c->pref_icon_h = y;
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
    constrain("minsize", igl_context()->constraints.min, x, y);
}

void maxsize(long x, long y)
{
    constrain("maxsize", igl_context()->constraints.max, x, y);
}

void keepaspect(long x, long y)
{
    constrain("keepaspect", igl_context()->constraints.aspect, x, y);
}

void stepunit(long x, long y)
{
    constrain("stepunit", igl_context()->constraints.step, x, y);
}

void fudge(long x, long y)
{
    constrain("fudge", igl_context()->constraints.fudge, x, y);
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
    if (c->have_prefposition) {
        winposition(c->pref_x1, c->pref_x2, c->pref_y1, c->pref_y2);
    } else {
        width = c->have_prefsize ? c->pref_w : w->fb.width;
        height = c->have_prefsize ? c->pref_h : w->fb.height;
        if (!c->have_prefsize)
            constrained_size(&c->constraints, &width, &height);
        reshape(c, w, "winconstraints", w->x, w->y, width, height);
    }
    c->have_prefposition = c->have_prefsize = 0;
    memset(&c->constraints, 0, sizeof c->constraints);
}

void prefsize(long x, long y)
{
    struct igl_context *c = igl_context();
    c->pref_w = x;
    c->pref_h = y;
    c->have_prefsize = 1;
    c->have_prefposition = 0;
}

void prefposition(long x1, long x2, long y1, long y2)
{
    struct igl_context *c = igl_context();
    c->pref_x1 = x1;
    c->pref_x2 = x2;
    c->pref_y1 = y1;
    c->pref_y2 = y2;
    c->have_prefposition = 1;
    c->have_prefsize = 0;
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
long getmonitor(void) { return igl_context()->monitor; }

long getothermonitor(void)
{
    /* the format not shown: 60 Hz and NTSC are the IRIS's pair */
    return igl_context()->monitor == HZ60 ? NTSC : HZ60;
}

void setmonitor(short type)
{
    struct igl_context *c = igl_context();
    if (type != HZ30 && type != HZ60 && type != NTSC && type != PAL &&
        type != HZ50 && type != HDTV) {
        igl_warn(c, "setmonitor", "unknown monitor type %d (ignored)", type);
        return;
    }
    c->monitor = type;
}

/* ---- configuration --------------------------------------------------- */

static struct igl_window *config_window(const char *call)
{
    return igl_window_for(igl_context(), call);
}

void RGBmode(void)
{
    struct igl_window *w = config_window("RGBmode");
    if (w)
        w->pending.rgb = 1;
}

void cmode(void)
{
    struct igl_window *w = config_window("cmode");
    if (w)
        w->pending.rgb = 0;
}

void doublebuffer(void)
{
    struct igl_window *w = config_window("doublebuffer");
    if (w)
        w->pending.doublebuffer = 1;
}

void singlebuffer(void)
{
    struct igl_window *w = config_window("singlebuffer");
    if (w)
        w->pending.doublebuffer = 0;
}

void gconfig(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "gconfig");
    if (!w || igl_refused_in_handler(c, "gconfig"))
        return;
    igl_frame_settle(c);          /* buffers may be freed */
    if (w->pending.doublebuffer != w->config.doublebuffer &&
        igl_frame_alloc(&w->fb, w->fb.width, w->fb.height,
                        w->pending.doublebuffer) < 0) {
        igl_warn(c, "gconfig", "out of memory; configuration unchanged");
        return;
    }
    w->config = w->pending;
    igl_state_default_buffers(&w->st, w->config.doublebuffer);
    /* cpack(3G): gconfig sets all RGB components to zero; the colour map
     * is not changed (gconfig(3G)). */
    w->st.color[0] = w->st.color[1] = w->st.color[2] = 0.0f;
    w->st.color[3] = 1.0f;
    w->st.color_index = 0;
    igl_planes_gconfig(c, w);
}

long getdisplaymode(void)
{
    struct igl_window *w = config_window("getdisplaymode");
    if (!w)
        return 0;
    if (w->config.rgb)
        return w->config.doublebuffer ? 5 : 0;     /* DMRGBDOUBLE, DMRGB */
    return w->config.doublebuffer ? 2 : 1;         /* DMDOUBLE, DMSINGLE */
}

long getplanes(void)
{
    struct igl_window *w = config_window("getplanes");
    return w ? igl_planes_count(igl_context(), w, w->st.drawmode)
             : IGL_CMAP_PLANES;
}

void swapbuffers(void)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "swapbuffers");
    /* swapbuffers(3G): ignored in single-buffer mode. */
    if (!w || !w->config.doublebuffer)
        return;
    igl_frame_swap(c, w);
    igl_output_swapped(c, w);
}

long getbuffer(void)
{
    struct igl_window *w = config_window("getbuffer");
    long b = 0;
    /* getbuffer(3G): 0 "if the system is not in double buffer mode". */
    if (!w || !w->config.doublebuffer)
        return 0;
    if (w->st.draw_back)
        b |= 1;                                     /* BCKBUFFER */
    if (w->st.draw_front)
        b |= 2;                                     /* FRNTBUFFER */
    return b;
}

long getgdesc(long inquiry)
{
    switch (inquiry) {
    case GD_XPMAX: return IGL_SCREEN_WIDTH;
    case GD_YPMAX: return IGL_SCREEN_HEIGHT;
    case GD_XMMAX: return 360;                      /* 19-inch monitor, mm */
    case GD_YMMAX: return 290;
    case GD_ZMIN: return IGL_ZMIN;
    case GD_ZMAX: return IGL_ZMAX;
    case GD_BITS_NORM_SNG_RED: case GD_BITS_NORM_SNG_GREEN:
    case GD_BITS_NORM_SNG_BLUE: case GD_BITS_NORM_DBL_RED:
    case GD_BITS_NORM_DBL_GREEN: case GD_BITS_NORM_DBL_BLUE:
    case GD_BITS_NORM_SNG_ALPHA: case GD_BITS_NORM_DBL_ALPHA:
        return 8;
    case GD_BITS_NORM_SNG_CMODE: case GD_BITS_NORM_DBL_CMODE: return 12;
    case GD_BITS_NORM_ZBUFFER: return 24;
    case GD_BLEND: return 1;
    case GD_NVERTEX_POLY: return GD_NOLIMIT;
    case GD_LIGHTING_TWOSIDE: return 1;
    default: return igl_fragment_gdesc(inquiry);
    }
}

long getgconfig(long buffer)
{
    struct igl_window *w = config_window("getgconfig");
    if (!w)
        return 0;
    switch (buffer) {
    case GC_BITS_CMODE: return w->config.rgb ? 0 : 12;
    case GC_BITS_RED: case GC_BITS_GREEN: case GC_BITS_BLUE:
    case GC_BITS_ALPHA:
        return w->config.rgb ? 8 : 0;
    case GC_BITS_ZBUFFER: return 24;
    case GC_ZMIN: return IGL_ZMIN;
    case GC_ZMAX: return IGL_ZMAX;
    case GC_DOUBLE: return w->config.doublebuffer;
    default: return 0;
    }
}

long gversion(char v[12])
{
    if (v)
        snprintf(v, 12, "GL4DG-irisg");
    return 0;
}

/* A program that never swaps shows its frame when it flushes. */
void gflush(void)
{
    igl_frame_settle(igl_context());
    igl_pace_boundary(igl_context(), NULL, "gflush");
}

void finish(void)
{
    igl_frame_settle(igl_context());
    igl_pace_boundary(igl_context(), NULL, "finish");
}

void gexit(void)
{
    struct igl_context *c = igl_context();
    if (igl_refused_in_handler(c, "gexit"))
        return;
    c->closing_by = "gexit";
    while (c->nwindows > 0)
        winclose(c->windows[c->nwindows - 1]->gid);
    c->closing_by = NULL;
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
        igl_color_map_reset(c);
    reset_state(c, call);
}

void ginit(void) { begin("ginit", 1); }
void gbegin(void) { begin("gbegin", 0); }

void greset(void)
{
    struct igl_context *c = igl_context();
    igl_color_map_reset(c);
    reset_state(c, "greset");
}

void glcompat(long mode, long value)
{
    struct igl_context *c = igl_context();
    struct igl_window *w;
    if (mode == GLC_OLDPOLYGON) {
        w = igl_window_for(c, "glcompat");
        if (w)
            w->st.oldpolygon = value != 0;
    } else if (mode == GLC_ZRANGEMAP && value != 0) {
        igl_warn(c, "glcompat", "GLC_ZRANGEMAP is not supported; lsetdepth "
                 "takes GD_ZMIN..GD_ZMAX values (ignored)");
    }
}

/* Subpixel vertex positions are always used; concave polygons are always
 * filled correctly (even-odd). */
void subpixel(Boolean b) { (void)b; }
void concave(Boolean b) { (void)b; }

/* ---- framebuffer access ---------------------------------------------- */

int irisgl_get_framebuffer(irisgl_framebuffer *fb)
{
    struct igl_context *c = igl_context();
    struct igl_window *w = igl_window_for(c, "irisgl_get_framebuffer");
    if (!w || !fb)
        return -1;
    igl_frame_settle(c);
    fb->width = w->fb.width;
    fb->height = w->fb.height;
    fb->front = igl_frame_visible(w);
    fb->back = w->fb.color[1] ? w->fb.color[1 - w->fb.front] : fb->front;
    fb->z = w->fb.z;
    fb->zmin = IGL_ZMIN;
    fb->zmax = IGL_ZMAX;
    return 0;
}
