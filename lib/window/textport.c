/* SPDX-License-Identifier: MIT */
/*
 * textport.c - the textport: the terminal area where a program's
 * standard output and error appear (textport(3G), tpon(3G), tpoff(3G),
 * textcolor(3G), pagecolor(3G), textwritemask(3G), pagewritemask(3G),
 * textinit(3G), gettp(3G); GL2 manual, Programming Guide chapter 14).
 *
 * Headless there is no screen to give an area to: what a program writes
 * to the textport goes to its own standard streams (stderr for the
 * errors, as always), untouched by the library.  The calls keep the
 * textport's state, which gettp and irisgl_textport_shown report, so a
 * program that places, colours or hides it behaves as on the IRIS.  The
 * live window (display_sdl.c) draws no text area.
 */
#include "context.h"

/* textinit(3G) restores "default size, location, textcolor, and
 * pagecolor" without naming them; the library's defaults are the whole
 * screen, shown, WHITE text on a BLACK page, every plane writable. */
static void textport_defaults(struct igl_textport *tp)
{
    tp->set = 1;
    tp->shown = 1;
    tp->rect[0] = 0;
    tp->rect[1] = IGL_SCREEN_WIDTH - 1;
    tp->rect[2] = 0;
    tp->rect[3] = IGL_SCREEN_HEIGHT - 1;
    tp->text = WHITE;
    tp->page = BLACK;
    tp->text_mask = tp->page_mask = (1u << IGL_CMAP_PLANES) - 1;
}

static struct igl_textport *the_textport(void)
{
    struct igl_textport *tp = &igl_context()->textport;
    if (!tp->set)
        textport_defaults(tp);
    return tp;
}

void textinit(void) { textport_defaults(&igl_context()->textport); }

void textport(Screencoord left, Screencoord right, Screencoord bottom,
              Screencoord top)
{
    struct igl_context *c = igl_context();
    struct igl_textport *tp = the_textport();
    /* textport(3G): "screen coordinates"; an empty or reversed area
     * cannot hold text. */
    if (left > right || bottom > top) {
        igl_warn(c, "textport", "left must not exceed right nor bottom "
                 "top (ignored)");
        return;
    }
    tp->rect[0] = left;
    tp->rect[1] = right;
    tp->rect[2] = bottom;
    tp->rect[3] = top;
}

void gettp(Screencoord *left, Screencoord *right, Screencoord *bottom,
           Screencoord *top)
{
    const struct igl_textport *tp = the_textport();
    Screencoord *out[4] = { left, right, bottom, top };
    for (int k = 0; k < 4; k++)
        if (out[k])
            *out[k] = tp->rect[k];
}

void tpon(void) { the_textport()->shown = 1; }
void tpoff(void) { the_textport()->shown = 0; }
int irisgl_textport_shown(void) { return the_textport()->shown; }

void textcolor(Colorindex tcolor) { the_textport()->text = tcolor; }
void pagecolor(Colorindex pcolor) { the_textport()->page = pcolor; }
void textwritemask(Colorindex tmask) { the_textport()->text_mask = tmask; }
void pagewritemask(Colorindex pmask) { the_textport()->page_mask = pmask; }

void irisgl_textport_colors(Colorindex out[4])
{
    const struct igl_textport *tp = the_textport();
    out[0] = tp->text;
    out[1] = tp->page;
    out[2] = tp->text_mask;
    out[3] = tp->page_mask;
}
