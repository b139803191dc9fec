/* SPDX-License-Identifier: MIT */
/*
 * cmap.c - the colour map (struct igl_cmap: its start-up contents,
 * greset, the system planes' maps and gamma) and its tools.
 *
 * Depth cueing (depthcue(3G), lshaderange(3G), lRGBrange(3G)): each
 * vertex's window z is mapped linearly from [znear, zfar] onto
 * [highindex, lowindex] (or the RGB range), clamped outside it; the
 * rasterizer then interpolates the cued indices like any Gouraud colour,
 * which is the same linear map at every pixel.  setshade is color in
 * IRIS-4D GL.  multimap/onemap organise the 4096-entry map as 16 maps of
 * 256 (taking effect at gconfig), setmap chooses the one shown.  blink and
 * cyclemap change the map over vertical retraces, which a headless frame
 * does not have: they are accepted and change nothing.  gammaramp changes
 * the colours every frame shows (applied in planes.c's resolve).
 *
 * The colour map a program finds at start is the one the login session
 * loaded: SGI's makemap (mextools) ran at login and most period programs
 * draw with its entries without calling mapcolor (login_map).
 * The immediate calls (setmap, gammaramp, ...) are in cmap_calls.c.
 */
#include "cmap.h"

#include "context.h"
#include "planes.h"

/* ---- the map the login session loaded ------------------------------------ */

/* The C library's rand() of the period (the portable generator the C
 * standard and System V give: seed 1, x = x * 1103515245 + 12345, the
 * value bits 16..30), so the "random" entries are the ones a login
 * without srand got, the same on every run. */
static unsigned period_rand(unsigned long *seed)
{
    *seed = (*seed * 1103515245ul + 12345ul) & 0xfffffffful;
    return (unsigned)((*seed >> 16) & 0x7fff);
}

static void set_entry(short (*map)[3], long entries, long i, int r, int g,
                      int b)
{
    if (i < 0 || i >= entries)
        return;
    map[i][0] = (short)r;
    map[i][1] = (short)g;
    map[i][2] = (short)b;
}

/* What makemap (mextools/tools/makemap.c, Paul Haeberli 1984) writes, in
 * its order, with the gamma of 1 a login without ~/.gamma has and no
 * ~/.desktop (its desktop colours 8..15 stay as they were: black):
 *   0..7      the eight named colours, bit 0 red, bit 1 green, bit 2 blue;
 *   16..31    a grey scale of 16 steps, entry 16 + i = 16 i (port.h's
 *             GREY(i));
 *   32..63    an ordered map: red 2 bits, green 2 bits, blue 1 bit of
 *             i - 32, each scaled to 0..255 (255 c / 3, 255 b);
 * and, when the planes are more than 8:
 *   64..127   random colours (rand() & 0xff for red, green, blue);
 *   128..255  a grey ramp, entry 128 + i = 2 i;
 *   256..511  an ordered map: red 3 bits, green 3 bits, blue 2 bits of
 *             i - 256 (255 c / 7, 255 b / 3);
 *   512..1023 red (200, 0, 0).
 * Entries makemap does not write (1024 up) are black. */
static void login_map(short (*map)[3], long entries, int planes)
{
    unsigned long seed = 1;
    for (long i = 0; i < entries; i++)
        map[i][0] = map[i][1] = map[i][2] = 0;
    for (int i = 0; i < 8; i++)
        set_entry(map, entries, i, 255 * (i & 1), 255 * ((i >> 1) & 1),
                  255 * ((i >> 2) & 1));
    for (int i = 0; i < 16; i++)
        set_entry(map, entries, 16 + i, 16 * i, 16 * i, 16 * i);
    for (int i = 0; i < 32; i++)
        set_entry(map, entries, 32 + i, 255 * (i & 3) / 3,
                  255 * ((i >> 2) & 3) / 3, 255 * ((i >> 4) & 1));
    if (planes <= 8)
        return;
    for (int i = 64; i < 128; i++) {
        /* C leaves the order of evaluation of arguments open; makemap's
         * compilers took them left to right, red first. */
        int r = (int)(period_rand(&seed) & 0xff);
        int g = (int)(period_rand(&seed) & 0xff);
        int b = (int)(period_rand(&seed) & 0xff);
        set_entry(map, entries, i, r, g, b);
    }
    for (int i = 0; i < 128; i++)
        set_entry(map, entries, 128 + i, 2 * i, 2 * i, 2 * i);
    for (int i = 0; i < 256; i++)
        set_entry(map, entries, 256 + i, 255 * (i & 7) / 7,
                  255 * ((i >> 3) & 7) / 7, 255 * ((i >> 6) & 3) / 3);
    for (int i = 512; i < 1024; i++)
        set_entry(map, entries, i, 200, 0, 0);
}

/* ---- gamma ------------------------------------------------------------------ */

static void gamma_init(struct igl_context *c)
{
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 256; i++)
            c->cmap.gamma[k][i] = (unsigned char)i;
    c->cmap.gamma_set = 0;
}

/* ---- start-up and greset ------------------------------------------------ */

void igl_cmap_init(struct igl_context *c)
{
    /* The map the login session had loaded (login_map): entries 0..7 as
     * SGI's gl.h names them (BLACK RED GREEN YELLOW BLUE MAGENTA CYAN
     * WHITE), then makemap's grey scales, ordered maps and ramps for the
     * screen's colour-map planes. */
    login_map(c->cmap.map, IGL_COLORMAP_SIZE, IGL_CMAP_PLANES);
    igl_planes_map_init(c);
    gamma_init(c);
}

void igl_cmap_reset(struct igl_context *c)
{
    /* greset(3G) "defines certain entries in the color map": 0..7, the
     * named colours; "all others ... undefined", so they keep what the
     * map held. */
    for (int i = 0; i < 8; i++)
        for (int k = 0; k < 3; k++)
            c->cmap.map[i][k] = (short)(((i >> k) & 1) * 255);
    igl_planes_map_init(c);
    gamma_init(c);
}

/* ---- depth cueing ------------------------------------------------------ */

void igl_cmap_shaderange(struct igl_context *c, long lo, long hi, long z1,
                         long z2)
{
    struct igl_window *w = igl_window_for(c, "lshaderange");
    if (!w)
        return;
    if (lo < 0 || hi < 0 || lo >= IGL_COLORMAP_SIZE ||
        hi >= IGL_COLORMAP_SIZE) {
        igl_warn(c, "lshaderange", "index outside the colour map (ignored)");
        return;
    }
    w->st.shade_lo = lo;
    w->st.shade_hi = hi;
    w->st.shade_z1 = z1;
    w->st.shade_z2 = z2;
}

static void unpack_rgb(long packed, short out[3])
{
    for (int k = 0; k < 3; k++)
        out[k] = (short)((packed >> (8 * k)) & 0xff);
}

void igl_cmap_rgbrange(struct igl_context *c, long lo, long hi, long z1,
                       long z2)
{
    struct igl_window *w = igl_window_for(c, "lRGBrange");
    if (!w)
        return;
    unpack_rgb(lo, w->st.rgb_lo);
    unpack_rgb(hi, w->st.rgb_hi);
    w->st.rgb_z1 = z1;
    w->st.rgb_z2 = z2;
}

void igl_cmap_depthcue(struct igl_context *c, long on)
{
    struct igl_window *w = igl_window_for(c, "depthcue");
    if (w)
        w->st.depthcue = on != 0;
}

/* Where z lies from znear (0) to zfar (1), clamped. */
static double cue_fraction(double z, long znear, long zfar)
{
    double t;
    if (znear == zfar)
        return z < (double)znear ? 0.0 : 1.0;
    t = (z - (double)znear) / ((double)zfar - (double)znear);
    return t > 0.0 ? (t < 1.0 ? t : 1.0) : 0.0;
}

void igl_cmap_cue(const struct igl_state *st, int index, double z,
                  float out[4])
{
    if (index) {
        double t = cue_fraction(z, st->shade_z1, st->shade_z2);
        out[0] = (float)(st->shade_hi + t * (double)(st->shade_lo -
                                                     st->shade_hi));
        out[1] = out[2] = 0.0f;
    } else {
        double t = cue_fraction(z, st->rgb_z1, st->rgb_z2);
        for (int k = 0; k < 3; k++)
            out[k] = (float)((st->rgb_hi[k] + t * (st->rgb_lo[k] -
                                                  st->rgb_hi[k])) / 255.0);
    }
    out[3] = 1.0f;
}

void igl_cmap_state_init(struct igl_state *st)
{
    st->depthcue = 0;
    st->shade_lo = 0;
    st->shade_hi = 7;
    st->shade_z1 = st->rgb_z1 = IGL_ZMIN;
    st->shade_z2 = st->rgb_z2 = IGL_ZMAX;
    for (int k = 0; k < 3; k++) {
        st->rgb_lo[k] = 0;
        st->rgb_hi[k] = 255;
    }
}
