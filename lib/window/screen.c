/* SPDX-License-Identifier: MIT */
/*
 * screen.c - the one screen and the window-system calls of the GL2 era
 * and of the later IRIS-4D releases that come down to calls window.c
 * already has: getport(3G), ismex, scrnselect, scrnattach, mswapbuffers
 * and RGBsize.
 */
#include "context.h"

/* getport(3G), GL2: "does a graphics initialization and creates a
 * graphics window according to the constraints" of minsize, prefsize and
 * the rest, which are then reset, and queues INPUTCHANGE and REDRAW:
 * what winopen does.  "arg has no function at this time", so the window
 * gets no title. */
long getport(String name)
{
    (void)name;
    return winopen("");
}

/* ismex: whether the window manager is running.  The library plays the
 * window manager's part (winopen queues REDRAW and INPUTCHANGE, windows
 * stack, move and take the input focus), so it answers TRUE, and the
 * period programs that refuse to start without mex start. */
Boolean ismex(void) { return TRUE; }

/* One screen (getwscrn answers 0): selecting or attaching to screen 0
 * succeeds and returns it; any other screen does not exist. */
static long one_screen(const char *call, long screen)
{
    if (screen != 0) {
        igl_warn(igl_context(), call, "screen %ld does not exist: the "
                 "IRIS-4D/70G has one screen, 0 (ignored)", screen);
        return -1;
    }
    return 0;
}

long scrnselect(long screen) { return one_screen("scrnselect", screen); }
long scrnattach(long screen) { return one_screen("scrnattach", screen); }

/* mswapbuffers(3G): swaps the buffers of each group of planes named in
 * fbuf.  Only the normal planes are double-buffered on the 70G; the
 * overlay, underlay and pop-up planes have one buffer, so naming them
 * swaps nothing. */
void mswapbuffers(long fbuf)
{
    long known = NORMALDRAW | OVERDRAW | UNDERDRAW | PUPDRAW;
    if (fbuf & ~known)
        igl_warn(igl_context(), "mswapbuffers", "unknown planes 0x%lx "
                 "(ignored)", fbuf & ~known);
    if (fbuf & NORMALDRAW)
        swapbuffers();
}

/* RGBsize(3G): the bits of each RGB component for the next gconfig.  The
 * 70G's RGB planes are 8 bits a component; no other size exists. */
void RGBsize(long planes)
{
    if (planes != 8)
        igl_warn(igl_context(), "RGBsize", "the IRIS-4D/70G has 8 bits per "
                 "component, not %ld (kept 8)", planes);
}
