/* SPDX-License-Identifier: MIT */
/*
 * noop.c - IRIS GL calls with no headless counterpart: each steers a
 * display, a terminal or a window border that a headless emulation does
 * not have, so it does nothing and does not warn (period programs call
 * these in normal use).  Calls for hardware the IRIS-4D/70G lacked are
 * in unsupported.c instead; design.md, "Where does my call go".
 */
#include "irisgl.h"

/* No controlling terminal to stay attached to: the program never forks
 * into the background, with or without foreground(). */
void foreground(void) {}

/* A headless window has no border to leave off. */
void noborder(void) {}

/* qcontrol: commands to the event queue's driver of later IRIX releases.
 * The emulated queue has no driver to command, so none is carried out:
 * -1, and nothing is written to odata. */
long qcontrol(long cmd, long icount, short idata[], long ocount,
              short odata[])
{
    (void)cmd; (void)icount; (void)idata; (void)ocount; (void)odata;
    return -1;
}
/* --- GL2 and libgl names outside the 4D gl.h -------------------------- */

/* devport(3G) (GL2): which serial port a dial box or bit pad is on.
 * No serial devices are attached headless; the devices stay as they
 * are (their events come from the event script). */
void devport(Device dev, long portno)
{
    (void)dev;
    (void)portno;
}

/* setfastcom/setslowcom(3G) (GL2): the byte width of an IRIS terminal's
 * host line; "no effect on a workstation", and this library is one.
 * Both report success. */
Boolean setfastcom(void) { return TRUE; }
Boolean setslowcom(void) { return TRUE; }

/* set_dither (SGI's libgl): the frame keeps 8 bits a channel, as the
 * 70G's 24-bit RGB planes did, so there is nothing to dither. */
void set_dither(long mode) { (void)mode; }
