/* SPDX-License-Identifier: MIT */
/*
 * test_machine.c - the machine as a period program found it, and the
 * behaviour the manual pages state: the colour map the login session
 * loaded (SGI's makemap), ginit's screen without a window manager, the
 * TIMER0..TIMER3 devices (qdevice(3G), noise(3G)), setpattern of an
 * undefined pattern, getbutton of a non-button, getbuffer in single
 * buffer mode, pixmode(PM_ZDATA) writes that hide what is behind, and
 * shaderange in setdepth's units.
 *
 * Expected colours are makemap's formulas written out here; expected
 * timer events are counted from the ticks (one per frame headless).
 */
#include "glfix.h"
#include "harness.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static long cmap_window(int w, int h)
{
    prefsize(w, h);
    return winopen("machine");      /* a new window is in colour-map mode */
}

static void entry(long i, short rgb[3])
{
    getmcolor((Colorindex)i, &rgb[0], &rgb[1], &rgb[2]);
}

static int entry_is(long i, int r, int g, int b)
{
    short e[3];
    entry(i, e);
    return e[0] == r && e[1] == g && e[2] == b;
}

/* ---- the colour map at start ----------------------------------------- */

/* ginit(3G) must be the first call of a process, so these run before
 * any window is opened. */
static void ginit_queues_nothing(void)
{
    /* GL2 has no window manager: nobody queues REDRAW or INPUTCHANGE,
     * and no REDRAW says the screen is to be drawn. */
    ginit();
    CHECK(!isqueued(REDRAW) && !isqueued(INPUTCHANGE),
          "REDRAW queued %ld, INPUTCHANGE queued %ld", isqueued(REDRAW),
          isqueued(INPUTCHANGE));
    CHECK(qtest() == 0, "the queue holds device %ld", qtest());
    gexit();
    /* winopen(3G) still queues both and asks for a redraw. */
    long gid = cmap_window(8, 8);
    short val = 0;
    CHECK(isqueued(REDRAW) && isqueued(INPUTCHANGE), "winopen queues them");
    CHECK(qtest() != 0, "winopen's events are queued");
    while (qtest()) {
        if (qread(&val) == REDRAW)
            break;
    }
    CHECK(val == gid, "REDRAW for window %ld, got %d", gid, val);
    winclose(gid);
    qreset();
}

/* The period C library's rand(), written from the C standard's example
 * generator, to check makemap's random block with. */
static unsigned long rand_state = 1;
static int period_rand(void)
{
    rand_state = (rand_state * 1103515245ul + 12345ul) & 0xfffffffful;
    return (int)((rand_state >> 16) & 0x7fff);
}

static void login_map_is_makemaps(void)
{
    long gid = cmap_window(8, 8);
    int bad = 0;
    /* makemap(mextools): the eight named colours. */
    for (int i = 0; i < 8; i++)
        bad += !entry_is(i, 255 * (i & 1), 255 * (i >> 1 & 1),
                         255 * (i >> 2 & 1));
    CHECK(bad == 0, "%d named colours wrong", bad);
    /* Desktop colours 8..15 come from ~/.desktop: none, so black. */
    CHECK(entry_is(8, 0, 0, 0) && entry_is(15, 0, 0, 0), "8..15 not black");
    /* GREY(i) = 16 + i holds 16 i. */
    bad = 0;
    for (int i = 0; i < 16; i++)
        bad += !entry_is(16 + i, 16 * i, 16 * i, 16 * i);
    CHECK(bad == 0, "%d grey-scale entries wrong", bad);
    /* 32..63: red in bits 0-1, green in bits 2-3, blue in bit 4. */
    CHECK(entry_is(32, 0, 0, 0) && entry_is(33, 85, 0, 0) &&
              entry_is(35, 255, 0, 0) && entry_is(32 + 8, 0, 170, 0) &&
              entry_is(32 + 16, 0, 0, 255) && entry_is(63, 255, 255, 255),
          "the first ordered map is wrong");
    /* More than 8 planes (12 on the 70G): random 64..127 from rand(). */
    CHECK(getplanes() > 8, "getplanes %ld", getplanes());
    bad = 0;
    rand_state = 1;
    for (int i = 64; i < 128; i++) {
        int r = period_rand() & 0xff, g = period_rand() & 0xff,
            b = period_rand() & 0xff;
        bad += !entry_is(i, r, g, b);
    }
    CHECK(bad == 0, "%d random entries differ from rand()'s", bad);
    /* 128..255 a ramp of 2 i; 256..511 red 3 bits, green 3, blue 2. */
    CHECK(entry_is(128, 0, 0, 0) && entry_is(129, 2, 2, 2) &&
              entry_is(255, 254, 254, 254),
          "the grey ramp is wrong");
    CHECK(entry_is(256 + 1, 36, 0, 0) && entry_is(256 + 7, 255, 0, 0) &&
              entry_is(256 + 8, 0, 36, 0) && entry_is(256 + 64, 0, 0, 85) &&
              entry_is(511, 255, 255, 255),
          "the second ordered map is wrong");
    /* 512..1023 red (200, 0, 0); makemap writes nothing above. */
    CHECK(entry_is(512, 200, 0, 0) && entry_is(1023, 200, 0, 0),
          "512..1023 not (200, 0, 0)");
    CHECK(entry_is(1024, 0, 0, 0) && entry_is(4095, 0, 0, 0),
          "1024 and up not black");
    winclose(gid);
}

static void programs_draw_with_the_map_unchanged(void)
{
    /* A period program that draws with the grey scale without calling
     * mapcolor shows grey, not black. */
    long gid = cmap_window(8, 8);
    color(BLACK);
    clear();
    color(16 + 8);
    rectfi(0, 0, 3, 3);
    CHECK(fx_rgba(1, 1) == 0xff808080u, "index 24 shows %08x, want 128 grey",
          fx_rgba(1, 1));
    CHECK(fx_rgba(6, 6) == 0xff000000u, "index 0 shows %08x", fx_rgba(6, 6));
    winclose(gid);
}

static void greset_redefines_only_the_named_colours(void)
{
    long gid = cmap_window(8, 8);
    mapcolor(RED, 1, 2, 3);
    mapcolor(40, 7, 8, 9);
    greset();
    /* greset(3G): entries 0..7 are the named colours again, "all others
     * ... undefined": they keep what they held. */
    CHECK(entry_is(RED, 255, 0, 0), "RED not restored");
    CHECK(entry_is(40, 7, 8, 9), "entry 40 changed by greset");
    CHECK(entry_is(16 + 4, 64, 64, 64), "the grey scale changed by greset");
    winclose(gid);
}

/* ---- timers ----------------------------------------------------------- */

static int count_events(Device dev)
{
    int n = 0;
    short val;
    while (qtest()) {
        if (qread(&val) == dev)
            n++;
    }
    return n;
}

static void timers_tick_once_a_frame_headless(void)
{
    long gid = fx_open(8, 8, 1);
    qreset();
    /* noise(3G) on a timer: an event every n ticks; headless a tick is a
     * frame (a swapbuffers here). */
    qdevice(TIMER0);
    noise(TIMER0, 3);
    qdevice(TIMER2);
    noise(TIMER2, 2);
    CHECK(qtest() == 0, "a timer event before any tick");
    for (int f = 1; f <= 7; f++)
        swapbuffers();
    int t0 = 0, t2 = 0, other = 0;
    short val;
    while (qtest()) {
        long dev = qread(&val);
        if (dev == TIMER0)
            t0++;
        else if (dev == TIMER2)
            t2++;
        else
            other++;
    }
    CHECK(t0 == 2, "TIMER0 every 3 of 7 frames: %d events", t0);
    CHECK(t2 == 3, "TIMER2 every 2 of 7 frames: %d events", t2);
    CHECK(other == 0, "%d other events", other);
    /* Unqueued, a timer makes no events. */
    unqdevice(TIMER0);
    unqdevice(TIMER2);
    for (int f = 0; f < 6; f++)
        swapbuffers();
    CHECK(count_events(TIMER0) + count_events(TIMER2) == 0,
          "events from unqueued timers");
    winclose(gid);
    qreset();
}

static void noise_on_a_non_timer_warns(void)
{
    long gid = fx_open(8, 8, 1);
    qreset();
    fx_warn_begin();
    noise(LEFTMOUSE, 4);            /* neither a valuator nor a timer */
    noise(TIMER3, -1);              /* a negative delta: ignored */
    fx_warn_end();
    CHECK(fx_warn_find("noise:") == 1, "%d noise warnings",
          fx_warn_find("noise:"));
    /* The refused delta left TIMER3 ticking every tick. */
    qdevice(TIMER3);
    swapbuffers();
    swapbuffers();
    CHECK(count_events(TIMER3) == 2, "TIMER3 without noise: not every tick");
    unqdevice(TIMER3);
    winclose(gid);
    qreset();
}

/* Child: a program that waits in qread with TIMER0 every 3 ticks and a
 * scripted button press at frame 4, drawing nothing: the waits pass the
 * ticks, so the timer's events and the script's come in time order. */
static int child_waits(void)
{
    long gid = fx_open(8, 8, 1);
    short val;
    qreset();
    qdevice(LEFTMOUSE);
    qdevice(TIMER0);
    noise(TIMER0, 3);
    for (int i = 0; i < 4; i++) {
        long dev = qread(&val);
        printf("event %ld %d\n", dev, val);
    }
    winclose(gid);
    return 0;
}

static void qread_waits_for_the_timer(void)
{
    const char *dir = test_case_dir("machine", "timer_wait");
    char script[512], envs[600], *out = NULL;
    FILE *f;
    snprintf(script, sizeof script, "%s/events.txt", dir);
    f = fopen(script, "w");
    CHECK(f != NULL, "cannot write %s", script);
    if (!f)
        return;
    fputs("frame 4 press LEFTMOUSE\n", f);
    fclose(f);
    snprintf(envs, sizeof envs, "IRISGL_EVENTS=%s", script);
    const char *env[] = { envs, "IRISGL_QUIET=1", NULL };
    int st = test_run_self("waits", "", env, &out);
    char want[200];
    snprintf(want, sizeof want, "event %d 0\nevent %d 1\nevent %d 0\n"
             "event %d 0\n", TIMER0, LEFTMOUSE, TIMER0, TIMER0);
    CHECK(st == 0, "child status %d: %s", st, out ? out : "");
    CHECK(out && strstr(out, want), "events in time order, got:\n%s",
          out ? out : "");
    free(out);
}

/* ---- what the pages state --------------------------------------------- */

static void undefined_pattern_selects_pattern_0(void)
{
    unsigned short bits[16];
    long gid = fx_open(16, 16, 0);
    for (int i = 0; i < 16; i++)
        bits[i] = 0x5555;
    defpattern(1, 16, bits);
    setpattern(1);
    CHECK(getpattern() == 1, "pattern 1 selected: %ld", getpattern());
    /* setpattern(3G): "If you specify an undefined pattern, the default
     * pattern is selected." */
    fx_warn_begin();
    setpattern(99);
    fx_warn_end();
    CHECK(getpattern() == 0, "setpattern(99) left pattern %ld", getpattern());
    CHECK(fx_warn_find("setpattern:") == 1, "%d setpattern warnings",
          fx_warn_find("setpattern:"));
    cpack(0xffffffffu);
    rectfi(0, 0, 15, 15);
    CHECK(fx_count_not(0xffffffffu) == 0, "%ld pixels not filled solid",
          fx_count_not(0xffffffffu));
    winclose(gid);
}

static void getbutton_of_a_non_button_is_minus_1(void)
{
    long gid = fx_open(8, 8, 0);
    /* getbutton(3G): "If num is invalid, -1 is returned." */
    fx_warn_begin();
    long v = getbutton(MOUSEX), k = getbutton(LEFTMOUSE);
    fx_warn_end();
    CHECK(v == -1, "getbutton(MOUSEX) = %ld", v);
    CHECK(k == 0, "getbutton(LEFTMOUSE) = %ld", k);
    winclose(gid);
}

static void getbuffer_is_0_in_single_buffer_mode(void)
{
    long gid = fx_open(8, 8, 0);
    /* getbuffer(3G): 0 "if the system is not in double buffer mode". */
    CHECK(getbuffer() == 0, "single buffer: getbuffer %ld", getbuffer());
    frontbuffer(TRUE);
    CHECK(getbuffer() == 0, "single buffer, frontbuffer: %ld", getbuffer());
    doublebuffer();
    gconfig();
    CHECK(getbuffer() == 1, "double buffer (BCKBUFFER 1): getbuffer %ld",
          getbuffer());
    frontbuffer(TRUE);
    CHECK(getbuffer() == 3, "both (BOTHBUFFERS 3): %ld", getbuffer());
    winclose(gid);
}

static void zdata_writes_hide_what_is_behind(void)
{
    enum { W = 16 };
    unsigned long z[8 * 8];
    long gid = fx_open(W, W, 0);
    long zmin = getgdesc(GD_ZMIN), zmax = getgdesc(GD_ZMAX);
    ortho(-0.5f, W - 0.5f, -0.5f, W - 0.5f, -1.0f, 1.0f);
    zbuffer(TRUE);
    czclear(0xff000000u, zmax);
    /* pixmode(3G), PM_ZDATA: lrectwrite's values go to the z-buffer; a
     * near depth there hides geometry drawn behind it afterwards. */
    for (int i = 0; i < 8 * 8; i++)
        z[i] = (unsigned long)(zmin + (zmax - zmin) / 4) & 0xffffffffUL;
    pixmode(PM_ZDATA, 1);
    lrectwrite(0, 0, 7, 7, z);
    pixmode(PM_ZDATA, 0);
    CHECK(fx_pixel(3, 3) == 0xff000000u, "the z write drew colour %08x",
          fx_pixel(3, 3));
    /* A square at eye z 0 (window z half way): behind the written z. */
    cpack(0xff00ff00u);
    bgnpolygon();
    {
        float v[4][3] = { { 0, 0, 0 }, { W - 1, 0, 0 }, { W - 1, W - 1, 0 },
                          { 0, W - 1, 0 } };
        for (int i = 0; i < 4; i++)
            v3f(v[i]);
    }
    endpolygon();
    CHECK(fx_pixel(3, 3) == 0xff000000u, "behind the z write: %08x",
          fx_pixel(3, 3));
    CHECK(fx_pixel(12, 12) == 0xff00ff00u, "elsewhere: %08x",
          fx_pixel(12, 12));
    winclose(gid);
}

static void shaderange_is_in_setdepth_units(void)
{
    long gid = cmap_window(16, 4);
    unsigned *px;
    int w, h;
    /* A GL2 depth-cued program: setdepth and shaderange in the same
     * 16-bit units; shaderange(3G) maps [z1, z2] linearly onto
     * highindex .. lowindex. */
    ortho(-0.5f, 15.5f, -0.5f, 3.5f, -1.0f, 1.0f);
    setdepth(0, 1023);
    shaderange(32, 63, 0, 1023);
    depthcue(TRUE);
    color(BLACK);
    clear();
    /* Eye z 1, 0, -1 are window z 0 (near), half way, 1023 (far). */
    float near[3] = { 2, 1, 1 }, mid[3] = { 7, 1, 0 }, far[3] = { 12, 1, -1 };
    bgnpoint();
    v3f(near);
    v3f(mid);
    v3f(far);
    endpoint();
    depthcue(FALSE);
    fx_size(&w, &h);
    px = fx_draw_pixels();
    unsigned a = px[w + 2], b = px[w + 7], c = px[w + 12];
    CHECK(a == 63, "near point: index %u, want highindex 63", a);
    CHECK(b == 47 || b == 48, "middle point: index %u, want 47.5", b);
    CHECK(c == 32, "far point: index %u, want lowindex 32", c);
    winclose(gid);
}

int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "waits") == 0)
        return child_waits();
    TEST_RUN(ginit_queues_nothing);
    TEST_RUN(login_map_is_makemaps);
    TEST_RUN(programs_draw_with_the_map_unchanged);
    TEST_RUN(greset_redefines_only_the_named_colours);
    TEST_RUN(timers_tick_once_a_frame_headless);
    TEST_RUN(noise_on_a_non_timer_warns);
    TEST_RUN(qread_waits_for_the_timer);
    TEST_RUN(undefined_pattern_selects_pattern_0);
    TEST_RUN(getbutton_of_a_non_button_is_minus_1);
    TEST_RUN(getbuffer_is_0_in_single_buffer_mode);
    TEST_RUN(zdata_writes_hide_what_is_behind);
    TEST_RUN(shaderange_is_in_setdepth_units);
    return test_finish();
}
