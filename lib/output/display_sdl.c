/* SPDX-License-Identifier: MIT */
/*
 * display_sdl.c - the live display through SDL2 (see display.h).
 *
 * Owns the desktop windows that show IRIS GL windows and the translation
 * of the desktop's events into IRIS GL devices: keys (their buttons and
 * KEYBD's ASCII), the mouse (MOUSEX/MOUSEY in screen coordinates, y up,
 * and the three buttons), exposure (REDRAW), focus (INPUTCHANGE) and
 * closing (WINQUIT).  A desktop window shows the framebuffer as it is at
 * each frame, copied row by row into the window's surface (the library's
 * rows run bottom to top), with the IRIS cursor (cursor.c) and, while
 * dopup runs, its menu (popup.c) drawn over the copy: they are in the
 * cursor and pop-up planes, which lrectread never reads.  SDL2 is
 * optional at build time: without it (IGL_HAVE_SDL2 undefined) this file
 * only tells a program that asks for a window that it runs headless.
 */
/* Xlib before the IRIS GL header: its Cursor type then takes the name,
 * as SGI's gl.h arranged (nothing here uses IRIS GL's Cursor). */
#if defined(IGL_HAVE_SDL2) && defined(IGL_HAVE_X11)
#include <X11/Xlib.h>
#endif

#include "display.h"

#include <stdlib.h>
#include <string.h>

#include "context.h"
#include "frame.h"
#include "planes.h"

/* IRISGL_DISPLAY=window asks for the live display; unset, empty or
 * "headless" is headless, and any other value is one warning, then
 * headless too (a misspelt setting is never silently ignored). */
static int wanted(struct igl_context *c)
{
    const char *d = getenv("IRISGL_DISPLAY");
    if (!d || !*d || strcmp(d, "headless") == 0)
        return 0;
    if (strcmp(d, "window") == 0)
        return 1;
    igl_warn(c, "IRISGL_DISPLAY", "'%s' is not 'window' or 'headless'; "
             "running headless", d);
    return 0;
}

#ifndef IGL_HAVE_SDL2

void igl_display_open(struct igl_context *c, struct igl_window *w)
{
    (void)w;
    if (wanted(c))
        igl_warn(c, "IRISGL_DISPLAY", "this libirisgl was built without "
                 "SDL2: running headless");
}

void igl_display_reshape(struct igl_context *c, struct igl_window *w)
{
    (void)c;
    (void)w;
}

void igl_display_title(struct igl_context *c, struct igl_window *w)
{
    (void)c;
    (void)w;
}

void igl_display_close(struct igl_context *c, struct igl_window *w)
{
    (void)c;
    (void)w;
}

void igl_display_show(struct igl_context *c, struct igl_window *w)
{
    (void)c;
    (void)w;
}

int igl_display_poll(struct igl_context *c, int wait_ms)
{
    (void)c;
    (void)wait_ms;
    return 0;
}

long igl_display_menu(struct igl_context *c, long pup, long **path)
{
    (void)c;
    (void)pup;
    *path = NULL;
    return -1;
}

#else

#include <SDL.h>
#include <setjmp.h>

struct igl_shown {
    SDL_Window *win;
    Uint32 id;
    uint32_t *rgba;             /* the frame resolved to what is shown */
    size_t rgba_size;
    uint32_t *composed;         /* that with the cursor and a menu over it */
    size_t composed_size;
    int pointer_in;             /* the pointer is in the window */
    int stale;                  /* the cursor moved: show it again */
    /* How the cursor looked when last shown (its changes and the cursor
     * planes' colours): the IRIS updates it at every retrace, so a
     * change shows at the next poll without a move. */
    unsigned long cursor_changes;
    short cursor_map[4][3];
    struct igl_popup *popup;    /* the menu dopup shows, or NULL */
};


/* Stops showing anything after one warning naming what failed; the
 * program goes on headless, its frames still written. */
static void lose_display(struct igl_context *c, const char *what)
{
    igl_warn(c, "IRISGL_DISPLAY", "%s: %s; continuing headless", what,
             SDL_GetError());
    for (long i = 0; i < c->wm.nwindows; i++) {
        struct igl_window *w = c->wm.windows[i];
        if (w->shown) {
            if (w->shown->win)
                SDL_DestroyWindow(w->shown->win);
            free(w->shown->rgba);
            free(w->shown->composed);
            free(w->shown);
            w->shown = NULL;
        }
    }
    c->output.display_state = IGL_DISPLAY_OFF;
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

/* Forgets every shown window without asking SDL, whose connection to the
 * desktop is gone (any call into it would end the process). */
static void desktop_gone(struct igl_context *c)
{
    igl_warn(c, "IRISGL_DISPLAY", "the desktop went away; continuing "
             "headless");
    for (long i = 0; i < c->wm.nwindows; i++) {
        struct igl_window *w = c->wm.windows[i];
        if (w->shown) {
            free(w->shown->rgba);
            free(w->shown->composed);
            free(w->shown);
            w->shown = NULL;
        }
    }
    c->output.display_state = IGL_DISPLAY_OFF;
}

/* Xlib ends the process when the X server goes away: its I/O error
 * handler may not return.  Every call into SDL runs inside guarded(),
 * and the handler jumps back there instead, so a lost display leaves the
 * program running headless with its frames still written.  Static, not
 * in the context, because Xlib's handler is process-wide. */
static sigjmp_buf *desktop_escape;

#ifdef IGL_HAVE_X11
static int x_connection_lost(Display *d)
{
    (void)d;
    if (desktop_escape)
        siglongjmp(*desktop_escape, 1);
    return 0;                   /* outside a guard: Xlib exits */
}
#endif

typedef void (*desktop_call)(struct igl_context *c, struct igl_window *w,
                             int *arg);

/* Runs fn with the desktop's loss caught: 0, or -1 once it is gone. */
static int guarded(struct igl_context *c, desktop_call fn,
                   struct igl_window *w, int *arg)
{
    sigjmp_buf here;
    sigjmp_buf *outer = desktop_escape;
    if (sigsetjmp(here, 1)) {
        desktop_escape = outer;
        desktop_gone(c);
        return -1;
    }
    desktop_escape = &here;
    fn(c, w, arg);
    desktop_escape = outer;
    return 0;
}

/* The desktop to show windows on: Wayland or X11, as the environment
 * names it (SDL's own fallbacks, such as its offscreen driver, show
 * nothing to anybody); NULL when there is none.  SDL_VIDEODRIVER, when
 * set, is the user's choice and is left alone. */
static const char *desktop_driver(void)
{
    const char *v = getenv("SDL_VIDEODRIVER");
    if (v && *v)
        return v;
    v = getenv("WAYLAND_DISPLAY");
    if (v && *v)
        return "wayland,x11";
    v = getenv("DISPLAY");
    return v && *v ? "x11" : NULL;
}

static int display_on(struct igl_context *c)
{
    const char *driver;
    if (c->output.display_state == IGL_DISPLAY_UNKNOWN) {
        c->output.display_state = IGL_DISPLAY_OFF;
        if (!wanted(c))
            return 0;
        if (!(driver = desktop_driver())) {
            igl_warn(c, "IRISGL_DISPLAY", "no desktop to show windows on "
                     "(DISPLAY and WAYLAND_DISPLAY are unset); running "
                     "headless");
            return 0;
        }
        SDL_SetHint(SDL_HINT_VIDEODRIVER, driver);
        if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
            igl_warn(c, "IRISGL_DISPLAY", "no desktop to show windows on "
                     "(%s); running headless", SDL_GetError());
            return 0;
        }
        SDL_StartTextInput();
        /* The IRIS cursor is drawn in the window instead (cursor.c). */
        SDL_ShowCursor(SDL_DISABLE);
#ifdef IGL_HAVE_X11
        XSetIOErrorHandler(x_connection_lost);
#endif
        c->output.display_state = IGL_DISPLAY_ON;
    }
    return c->output.display_state == IGL_DISPLAY_ON;
}

/* The desktop's y runs down from the top of the IRIS screen. */
static int desktop_y(const struct igl_window *w)
{
    return IGL_SCREEN_HEIGHT - (w->y + w->fb.height);
}

static void open_shown(struct igl_context *c, struct igl_window *w,
                       int *unused)
{
    struct igl_shown *s;
    (void)unused;
    if (w->noport || !display_on(c))
        return;
    if (!(s = calloc(1, sizeof *s))) {
        igl_warn(c, "IRISGL_DISPLAY", "out of memory; window not shown");
        return;
    }
    s->win = SDL_CreateWindow(w->title && *w->title ? w->title : "IRIS GL",
                              w->x, desktop_y(w), w->fb.width, w->fb.height,
                              SDL_WINDOW_SHOWN);
    if (!s->win) {
        free(s);
        lose_display(c, "cannot open a window");
        return;
    }
    s->id = SDL_GetWindowID(s->win);
    w->shown = s;
}

static void reshape_shown(struct igl_context *c, struct igl_window *w,
                          int *unused)
{
    (void)unused;
    (void)c;
    if (!w->shown)
        return;
    SDL_SetWindowSize(w->shown->win, w->fb.width, w->fb.height);
    SDL_SetWindowPosition(w->shown->win, w->x, desktop_y(w));
}

static void title_shown(struct igl_context *c, struct igl_window *w,
                        int *unused)
{
    (void)unused;
    (void)c;
    if (w->shown)
        SDL_SetWindowTitle(w->shown->win, w->title ? w->title : "");
}

static void close_shown(struct igl_context *c, struct igl_window *w,
                        int *unused)
{
    (void)unused;
    (void)c;
    if (!w->shown)
        return;
    SDL_DestroyWindow(w->shown->win);
    free(w->shown->rgba);
    free(w->shown->composed);
    free(w->shown);
    w->shown = NULL;
}

/* The visible buffer as RGB: colour-map indices and the system planes
 * resolved (planes.c), as frames are written. */
static const uint32_t *shown_pixels(struct igl_context *c,
                                    struct igl_window *w)
{
    size_t n = (size_t)w->fb.width * (size_t)w->fb.height;
    struct igl_shown *s = w->shown;
    igl_frame_settle(c);
    if (!igl_frame_needs_resolve(c, w))
        return igl_frame_visible(w);
    uint32_t *p = igl_grow(s->rgba, &s->rgba_size, n, sizeof *p);
    if (!p) {
        igl_warn(c, "IRISGL_DISPLAY", "out of memory; frame not shown");
        return NULL;
    }
    s->rgba = p;
    igl_frame_resolve(c, w, igl_frame_visible(w), s->rgba);
    return s->rgba;
}

/* What is shown with the cursor (where the pointer is in the window)
 * and the open menu drawn over a copy of it; px itself when neither is. */
static const uint32_t *composed_pixels(struct igl_context *c,
                                       struct igl_window *w,
                                       const uint32_t *px)
{
    size_t n = (size_t)w->fb.width * (size_t)w->fb.height;
    struct igl_shown *s = w->shown;
    uint32_t *out;
    if (!s->popup && (!s->pointer_in || !c->cursors.on))
        return px;
    if (!(out = igl_grow(s->composed, &s->composed_size, n, sizeof *out)))
        return px;
    s->composed = out;
    memcpy(out, px, n * sizeof *out);
    if (s->popup)
        igl_popup_draw(c, s->popup, out, w->fb.width, w->fb.height);
    if (s->pointer_in)
        igl_cursor_draw(c, out, w->fb.width, w->fb.height,
                        (int)(igl_input_value(c, c->cursors.vx) - w->x),
                        (int)(igl_input_value(c, c->cursors.vy) - w->y));
    return out;
}

static void show_shown(struct igl_context *c, struct igl_window *w,
                       int *unused)
{
    SDL_Surface *surf;
    const uint32_t *px;
    int rows;
    (void)unused;
    if (!w->shown)
        return;
    w->shown->stale = 0;
    w->shown->cursor_changes = c->cursors.changes;
    memcpy(w->shown->cursor_map, c->cmap.plane_map[IGL_PLANE_CURSOR],
           sizeof w->shown->cursor_map);
    if (!(surf = SDL_GetWindowSurface(w->shown->win))) {
        lose_display(c, "cannot draw into a window");
        return;
    }
    if (!(px = shown_pixels(c, w)))
        return;
    px = composed_pixels(c, w, px);
    rows = surf->h < w->fb.height ? surf->h : w->fb.height;
    if (SDL_LockSurface(surf) != 0) {
        lose_display(c, "cannot draw into a window");
        return;
    }
    /* 0xAABBGGRR in memory is R, G, B, A: SDL's RGBA32. */
    for (int y = 0; y < rows; y++)
        SDL_ConvertPixels(surf->w < w->fb.width ? surf->w : w->fb.width, 1,
                          SDL_PIXELFORMAT_RGBA32,
                          px + (size_t)(w->fb.height - 1 - y) * w->fb.width,
                          w->fb.width * 4, surf->format->format,
                          (Uint8 *)surf->pixels + (size_t)y * surf->pitch,
                          surf->pitch);
    SDL_UnlockSurface(surf);
    if (SDL_UpdateWindowSurface(w->shown->win) != 0)
        lose_display(c, "cannot show a window");
}

static struct igl_window *window_of(struct igl_context *c, Uint32 id)
{
    for (long i = 0; i < c->wm.nwindows; i++)
        if (c->wm.windows[i]->shown && c->wm.windows[i]->shown->id == id)
            return c->wm.windows[i];
    return NULL;
}

/* The IRIS key for an SDL key, or 0; *ascii gets what KEYBD reports for
 * keys that type no text (the others come as SDL_TEXTINPUT). */
static Device key_device(SDL_Keycode k, int *ascii)
{
    static const struct { SDL_Keycode sdl; Device dev; int ascii; } keys[] = {
        { SDLK_ESCAPE, ESCKEY, 27 }, { SDLK_RETURN, RETKEY, '\r' },
        { SDLK_TAB, TABKEY, '\t' }, { SDLK_BACKSPACE, BACKSPACEKEY, 8 },
        { SDLK_DELETE, DELKEY, 127 }, { SDLK_SPACE, SPACEKEY, -1 },
        { SDLK_LEFT, LEFTARROWKEY, -1 }, { SDLK_RIGHT, RIGHTARROWKEY, -1 },
        { SDLK_UP, UPARROWKEY, -1 }, { SDLK_DOWN, DOWNARROWKEY, -1 },
        { SDLK_LSHIFT, LEFTSHIFTKEY, -1 }, { SDLK_RSHIFT, RIGHTSHIFTKEY, -1 },
        { SDLK_LCTRL, LEFTCTRLKEY, -1 }, { SDLK_RCTRL, RIGHTCTRLKEY, -1 },
        { SDLK_LALT, LEFTALTKEY, -1 }, { SDLK_RALT, RIGHTALTKEY, -1 },
        { SDLK_CAPSLOCK, CAPSLOCKKEY, -1 }, { SDLK_HOME, HOMEKEY, -1 },
        { SDLK_END, ENDKEY, -1 }, { SDLK_PAGEUP, PAGEUPKEY, -1 },
        { SDLK_PAGEDOWN, PAGEDOWNKEY, -1 }, { SDLK_INSERT, INSERTKEY, -1 },
    };
    *ascii = -1;
    if (k >= SDLK_F1 && k <= SDLK_F12)
        return (Device)(F1KEY + (k - SDLK_F1));
    for (size_t i = 0; i < sizeof keys / sizeof *keys; i++)
        if (keys[i].sdl == k) {
            *ascii = keys[i].ascii;
            return keys[i].dev;
        }
    return k < 128 ? igl_input_key_for_char((int)k) : 0;
}

static Device mouse_button(Uint8 b)
{
    return b == SDL_BUTTON_LEFT ? LEFTMOUSE : b == SDL_BUTTON_MIDDLE
           ? MIDDLEMOUSE : b == SDL_BUTTON_RIGHT ? RIGHTMOUSE : 0;
}

/* The pointer at (x, y) in w's desktop window, y down. */
static void pointer_at(struct igl_context *c, struct igl_window *w, int x,
                       int y)
{
    if (w) {
        igl_input_move(c, w->x + x, w->y + (w->fb.height - 1 - y));
        w->shown->stale = 1;
        /* Every move counts: rolling off an item's side opens its
         * submenu even when the pointer moves on in the same poll. */
        if (w->shown->popup)
            igl_popup_track(c, w->shown->popup, x, w->fb.height - 1 - y);
    }
}

/* The pointer entered (1) or left (0) w: the cursor shows or goes. */
static void pointer_inside(struct igl_window *w, int in)
{
    w->shown->pointer_in = in;
    w->shown->stale = 1;
}

static void window_event(struct igl_context *c, const SDL_WindowEvent *e)
{
    struct igl_window *w = window_of(c, e->windowID);
    if (!w)
        return;
    switch (e->event) {
    case SDL_WINDOWEVENT_EXPOSED:
        igl_display_show(c, w);
        igl_input_event(c, REDRAW, (short)w->gid);
        break;
    case SDL_WINDOWEVENT_FOCUS_GAINED: igl_input_focus(c, w->gid); break;
    case SDL_WINDOWEVENT_FOCUS_LOST: igl_input_focus(c, 0); break;
    case SDL_WINDOWEVENT_ENTER: pointer_inside(w, 1); break;
    case SDL_WINDOWEVENT_LEAVE: pointer_inside(w, 0); break;
    case SDL_WINDOWEVENT_CLOSE:
        if (!igl_input_winquit(c, w->gid)) {
            /* Quitting a window of a program that does not queue
             * WINQUIT ends the program, as the window manager does. */
            exit(0);
        }
        break;
    default: break;
    }
}

static void handle(struct igl_context *c, const SDL_Event *e)
{
    struct igl_window *w;
    int ascii;
    Device dev;
    switch (e->type) {
    case SDL_KEYDOWN:
    case SDL_KEYUP:
        if (e->key.repeat)
            break;
        dev = key_device(e->key.keysym.sym, &ascii);
        if (dev)
            igl_input_button(c, dev, e->type == SDL_KEYDOWN);
        if (e->type == SDL_KEYDOWN && ascii >= 0)
            igl_input_event(c, KEYBD, (short)ascii);
        break;
    case SDL_TEXTINPUT:
        for (const unsigned char *t = (const unsigned char *)e->text.text;
             *t; t++)
            if (*t < 128)
                igl_input_event(c, KEYBD, (short)*t);
        break;
    case SDL_MOUSEMOTION:
        w = window_of(c, e->motion.windowID);
        pointer_at(c, w, e->motion.x, e->motion.y);
        if (w && !w->shown->pointer_in && e->motion.x >= 0 &&
            e->motion.y >= 0 && e->motion.x < w->fb.width &&
            e->motion.y < w->fb.height)
            pointer_inside(w, 1);
        break;
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP:
        pointer_at(c, window_of(c, e->button.windowID), e->button.x,
                   e->button.y);
        if ((dev = mouse_button(e->button.button)))
            igl_input_button(c, dev, e->type == SDL_MOUSEBUTTONDOWN);
        break;
    case SDL_WINDOWEVENT:
        window_event(c, &e->window);
        break;
    default:
        break;
    }
}

/* Whether the cursor looks different from when s was last shown. */
static int cursor_changed(const struct igl_context *c,
                          const struct igl_shown *s)
{
    return s->cursor_changes != c->cursors.changes ||
           memcmp(s->cursor_map, c->cmap.plane_map[IGL_PLANE_CURSOR],
                  sizeof s->cursor_map) != 0;
}

/* *io: the wait in milliseconds in, the events handled out. */
static void poll_desktop(struct igl_context *c, struct igl_window *unused,
                         int *io)
{
    SDL_Event e;
    int n = 0, wait_ms = *io;
    (void)unused;
    if (wait_ms > 0 && SDL_WaitEventTimeout(&e, wait_ms)) {
        handle(c, &e);
        n++;
    }
    while (c->output.display_state == IGL_DISPLAY_ON && SDL_PollEvent(&e)) {
        handle(c, &e);
        n++;
    }
    /* The cursor follows the pointer, and shows its changes, between
     * frames. */
    for (long i = 0; i < c->wm.nwindows; i++) {
        struct igl_shown *s = c->wm.windows[i]->shown;
        if (s && (s->stale || (s->pointer_in && cursor_changed(c, s))))
            show_shown(c, c->wm.windows[i], NULL);
    }
    *io = n;
}

int igl_display_poll(struct igl_context *c, int wait_ms)
{
    int io = wait_ms;
    if (c->output.display_state != IGL_DISPLAY_ON ||
        guarded(c, poll_desktop, NULL, &io) < 0)
        return 0;
    return io;
}

/* The pointer in w's pixels (y up), from MOUSEX and MOUSEY. */
static void pointer_in_window(struct igl_context *c,
                              const struct igl_window *w, int *x, int *y)
{
    *x = (int)(igl_input_value(c, MOUSEX) - w->x);
    *y = (int)(igl_input_value(c, MOUSEY) - w->y);
}

long igl_display_menu(struct igl_context *c, long pup, long **path)
{
    struct igl_window *w = c->cur;
    struct igl_popup menu;
    int x, y, was_down, io;
    long n = 0;
    *path = NULL;
    if (c->output.display_state != IGL_DISPLAY_ON || !w || !w->shown)
        return -1;
    pointer_in_window(c, w, &x, &y);
    if (!igl_popup_open(c, &menu, pup, x, y, w->fb.width, w->fb.height))
        return 0;
    igl_popup_track(c, &menu, x, y);
    w->shown->popup = &menu;
    guarded(c, show_shown, w, NULL);
    /* dopup(3G) shows the menu "until the user makes a selection": the
     * release of the button that brought it up (or, when the button was
     * already up, of the next press). */
    was_down = SDL_GetMouseState(NULL, NULL) != 0;
    while (c->output.display_state == IGL_DISPLAY_ON && w->shown) {
        Uint32 buttons;
        io = 20;
        if (guarded(c, poll_desktop, NULL, &io) < 0 || !w->shown)
            break;
        buttons = SDL_GetMouseState(NULL, NULL);
        if (buttons)
            was_down = 1;
        else if (was_down)
            break;
    }
    if (w->shown && menu.nlevels > 0 &&
        (*path = malloc((size_t)menu.nlevels * sizeof **path)) &&
        !(n = igl_popup_path(c, &menu, *path))) {
        free(*path);
        *path = NULL;
    }
    if (w->shown) {
        w->shown->popup = NULL;
        guarded(c, show_shown, w, NULL);
    }
    igl_popup_free(&menu);
    return n;
}

void igl_display_open(struct igl_context *c, struct igl_window *w)
{
    guarded(c, open_shown, w, NULL);
}

void igl_display_reshape(struct igl_context *c, struct igl_window *w)
{
    if (w->shown)
        guarded(c, reshape_shown, w, NULL);
}

void igl_display_title(struct igl_context *c, struct igl_window *w)
{
    if (w->shown)
        guarded(c, title_shown, w, NULL);
}

void igl_display_close(struct igl_context *c, struct igl_window *w)
{
    if (w->shown)
        guarded(c, close_shown, w, NULL);
}

void igl_display_show(struct igl_context *c, struct igl_window *w)
{
    if (w->shown)
        guarded(c, show_shown, w, NULL);
}

#endif
