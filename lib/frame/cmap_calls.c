/* SPDX-License-Identifier: MIT */
/*
 * cmap_calls.c - the colour map's immediate calls: getdcm, getmcolors,
 * multimap, onemap, getcmmode, setmap, getmap, cyclemap, blink and
 * gammaramp.  They are never recorded; cmap.c keeps the depth-cue
 * handlers the display-list replay calls and the map's start-up state.
 */
#include "cmap.h"
#include "context.h"
#include "planes.h"

/* ---- depth cueing ------------------------------------------------------ */

Boolean getdcm(void)
{
    struct igl_window *w = igl_window_for(igl_context(), "getdcm");
    return w ? w->st.depthcue : 0;
}

/* ---- reading the map ------------------------------------------------------ */

void getmcolors(Colorindex m1, Colorindex m2, short red[], short green[],
                short blue[])
{
    struct igl_context *c = igl_context();
    struct igl_window *w = c->cur;
    if (m2 < m1 || !red || !green || !blue) {
        igl_warn(c, "getmcolors", "empty range or no arrays given (nothing "
                 "read)");
        return;
    }
    for (long i = m1; i <= m2; i++) {
        const short *e = igl_planes_map_entry(c, w, i);
        red[i - m1] = e[0];
        green[i - m1] = e[1];
        blue[i - m1] = e[2];
    }
}

/* ---- map organisation ----------------------------------------------------- */

static void map_mode(const char *call, int multi)
{
    struct igl_window *w = igl_window_for(igl_context(), call);
    /* multimap(3G), onemap(3G): take effect at gconfig. */
    if (w)
        w->pending.multimap = multi;
}

void multimap(void) { map_mode("multimap", 1); }
void onemap(void) { map_mode("onemap", 0); }

Boolean getcmmode(void)
{
    /* getcmmode(3G): TRUE in onemap mode, FALSE in multimap mode. */
    return !igl_context()->cmap.multimap;
}

void setmap(short mapnum)
{
    struct igl_context *c = igl_context();
    if (!c->cmap.multimap) {
        igl_warn(c, "setmap", "only in multimap mode (ignored)");
        return;
    }
    if (mapnum < 0 || mapnum > 15) {
        igl_warn(c, "setmap", "map %d is outside 0..15 (ignored)", mapnum);
        return;
    }
    c->cmap.current_map = mapnum;
}

long getmap(void)
{
    struct igl_context *c = igl_context();
    return c->cmap.multimap ? c->cmap.current_map : 0;
}

/* ---- changes over time: no retraces headless ------------------------------ */

void cyclemap(short duration, short map, short nextmap)
{
    struct igl_context *c = igl_context();
    if (!c->cmap.multimap || map < 0 || map > 15 || nextmap < 0 || nextmap > 15) {
        igl_warn(c, "cyclemap", "needs multimap mode and maps 0..15 (ignored)");
        return;
    }
    (void)duration;
}

void blink(short rate, Colorindex i, short red, short green, short blue)
{
    (void)rate;
    (void)i;
    (void)red;
    (void)green;
    (void)blue;
}

/* ---- gamma ------------------------------------------------------------------ */

void gammaramp(const short red[256], const short green[256],
               const short blue[256])
{
    struct igl_context *c = igl_context();
    const short *ramp[3] = { red, green, blue };
    int identity = 1;
    if (!red || !green || !blue) {
        igl_warn(c, "gammaramp", "three 256-entry ramps are needed (ignored)");
        return;
    }
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 256; i++) {
            short v = ramp[k][i];
            c->cmap.gamma[k][i] = (unsigned char)(v < 0 ? 0 : v > 255 ? 255 : v);
            identity &= c->cmap.gamma[k][i] == i;
        }
    c->cmap.gamma_set = !identity;
}
