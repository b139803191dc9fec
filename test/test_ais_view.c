/* SPDX-License-Identifier: MIT */
/*
 * test_ais_view.c - the drawing of irisrender --ais (cmd/irisrender/
 * ais_draw.c) called directly, with targets put in place by hand: a
 * target is as wide on the screen as its reported length (broadside) or
 * beam (bow on) makes it at its range, a target fading out is drawn
 * through sparser patterns, and IRIS GL picking at a target's
 * predicted screen position names that target, in the bridge view and in
 * the plan view, and nothing in the empty sky.
 */
#include "glfix.h"
#include "harness.h"
#include "irisrender/ais_parts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 320
#define H 240
#define LAT0 51.98
#define LON0 4.08

static struct ais_tracks tracks;
static struct ais_options opts;

/* A target range metres from own ship on true bearing b (the plane's
 * own conversion back, so the placement itself is ais_track.c's and
 * test_ais.c's business), heading h, length x beam. */
static void add(double range, double b, double h, double length,
                double beam)
{
    struct ais_target *v;
    double e = range * sin(b * AIS_DEG), n = range * cos(b * AIS_DEG);
    double lat = LAT0, lon = LON0;
    int k;

    tracks.v = realloc(tracks.v, (tracks.n + 1) * sizeof *tracks.v);
    v = &tracks.v[tracks.n++];
    memset(v, 0, sizeof *v);
    v->mmsi = 244000000UL + tracks.n;
    v->shiptype = 80;
    v->length = length;
    v->beam = beam;
    v->has_pos = 1;
    v->speed = v->course = AIS_NA;
    v->heading = h;
    /* Newton steps on ais_enu, so the target lands at (e, n) exactly */
    for (k = 0; k < 6; k++) {
        double ge, gn;
        ais_enu(LAT0, LON0, lat, lon, &ge, &gn, NULL);
        lat += (n - gn) / 111250.0;
        lon += (e - ge) / (111250.0 * cos(LAT0 * AIS_DEG));
    }
    v->lat = lat;
    v->lon = lon;
}

static char ship_dir[512];
static const char *const ship_dirs[] = {ship_dir};

static struct ais_view *open_view(int view, int labels)
{
    memset(&opts, 0, sizeof opts);
    opts.width = W;
    opts.height = H;
    opts.labels = labels;
    opts.view = view;
    opts.own_at_given = 1;
    opts.own_lat = LAT0;
    opts.own_lon = LON0;
    opts.own_heading = 0;
    snprintf(ship_dir, sizeof ship_dir, "%s/ships",
             test_env_or("BUILD", "build"));
    opts.ship_dirs = ship_dirs;
    opts.nship_dirs = 1;
    opts.materials = "materials.lib";
    return ais_view_open(&opts, "bin/irisrender");
}

static int background(unsigned p, unsigned sky, unsigned sea)
{
    p &= 0xffffff;
    return p == sky || p == sea;
}

/* Columns holding anything but sky and sea within rows of the horizon. */
static int columns_drawn(const unsigned *px, int x0, int x1)
{
    unsigned sky = px[(size_t)(H - 1) * W] & 0xffffff, sea = px[0] & 0xffffff;
    int x, y, n = 0;

    for (x = x0; x <= x1; x++)
        for (y = H / 2 - 15; y < H / 2 + 15; y++)
            if (!background(px[(size_t)y * W + (size_t)x], sky, sea)) {
                n++;
                break;
            }
    return n;
}

/* Pixels of the selection colour (1, 0.3, 0.3) in rows y0..y1-1. */
static int red_pixels(const unsigned *px, int y0, int y1)
{
    int x, y, n = 0;

    for (y = y0; y < y1; y++)
        for (x = 0; x < W; x++) {
            unsigned p = px[(size_t)y * W + (size_t)x];
            if ((p & 0xff) == 0xff && (p >> 8 & 0xff) == 77)
                n++;
        }
    return n;
}

/* 300 m broadside at 2 km subtends 2 atan(75/2000) and a 50 m beam bow
 * on 2 atan(25/2000); with fov 40 over 240 rows a radian is
 * 120 / tan(20) pixels. */
static void scaled_to_length_and_beam(void)
{
    struct ais_view *v;
    const double ppr = (H / 2.0) / tan(20 * AIS_DEG);
    double want_len = 2 * atan(150.0 / 2000) * ppr;
    double want_beam = 2 * atan(25.0 / 2000) * ppr;
    double x_beam = W / 2.0 + ppr * tan(25 * AIS_DEG);
    int got;

    tracks.n = 0;
    add(2000, 0, 90, 300, 50);          /* broadside, dead ahead */
    add(2000, 25, 25, 300, 50);         /* bow on, 25 degrees to starboard */
    v = open_view(AIS_VIEW_BRIDGE, 0);
    CHECK(v, "the view");
    if (!v)
        return;
    ais_view_draw(v, &tracks, &opts, 0);
    got = columns_drawn(fx_draw_pixels(), W / 2 - 60, W / 2 + 60);
    CHECK(fabs(got - want_len) <= 4, "broadside: %d columns, want %.1f",
          got, want_len);
    got = columns_drawn(fx_draw_pixels(), (int)x_beam - 20, (int)x_beam + 20);
    /* the tanker's deckhouse and its perspective add a little */
    CHECK(fabs(got - want_beam) <= 3, "bow on: %d columns, want %.1f", got,
          want_beam);
    ais_view_close(v);
}

/* Pixels other than sky and sea within rows of the horizon. */
static int ship_pixels(const unsigned *px)
{
    unsigned sky = px[(size_t)(H - 1) * W] & 0xffffff, sea = px[0] & 0xffffff;
    int x, y, n = 0;

    for (y = H / 2 - 15; y < H / 2 + 15; y++)
        for (x = 0; x < W; x++)
            n += !background(px[(size_t)y * W + (size_t)x], sky, sea);
    return n;
}

/* --fade 90: heard at time 0, a target is whole until 60 s, drawn
 * through the quarter pattern at 85 s (the last of the four steps of
 * the last third), and gone after 90 s. */
static void fades_by_screen_door(void)
{
    struct ais_view *v;
    int whole, faded, gone;

    tracks.n = 0;
    add(1500, 0, 90, 300, 50);
    v = open_view(AIS_VIEW_BRIDGE, 0);
    CHECK(v, "the view");
    if (!v)
        return;
    opts.fade = 90;
    ais_view_draw(v, &tracks, &opts, 0);
    whole = ship_pixels(fx_draw_pixels());
    ais_view_draw(v, &tracks, &opts, 85);
    faded = ship_pixels(fx_draw_pixels());
    ais_view_draw(v, &tracks, &opts, 95);
    gone = ship_pixels(fx_draw_pixels());
    CHECK(whole > 100, "the whole ship: %d pixels", whole);
    CHECK(faded > whole / 8 && faded < whole * 3 / 8,
          "at 85 s: %d pixels of %d, want about a quarter", faded, whole);
    CHECK(gone == 0, "after 90 s: %d pixels", gone);
    ais_view_close(v);
}

/* The reported position is the antenna: a 300 m ship broadside (heading
 * 090) dead ahead at 2 km with its antenna 250 m from the bow and 50 m
 * from the stern has its hull centred 100 m east of it, (120 / tan 20)
 * x 100 / 2000 pixels right of the centre column. */
static void placed_from_its_antenna(void)
{
    struct ais_view *v;
    const double ppr = (H / 2.0) / tan(20 * AIS_DEG);
    unsigned sky, sea;
    double want = W / 2.0 + ppr * 100.0 / 2000.0, sum = 0;
    int x, y, n = 0;

    tracks.n = 0;
    add(2000, 0, 90, 300, 50);
    tracks.v[0].off_bow = (250.0 - 50.0) / 2;
    v = open_view(AIS_VIEW_BRIDGE, 0);
    CHECK(v, "the view");
    if (!v)
        return;
    ais_view_draw(v, &tracks, &opts, 0);
    sky = fx_draw_pixels()[(size_t)(H - 1) * W] & 0xffffff;
    sea = fx_draw_pixels()[0] & 0xffffff;
    for (x = 0; x < W; x++)
        for (y = H / 2 - 15; y < H / 2 + 15; y++)
            if (!background(fx_draw_pixels()[(size_t)y * W + (size_t)x], sky,
                            sea)) {
                sum += x;
                n++;
                break;
            }
    CHECK(n > 0 && fabs(sum / n - want) <= 3,
          "hull centred at column %.1f, want %.1f", n ? sum / n : -1.0,
          want);
    ais_view_close(v);
}

static void pick_bridge_and_plan(void)
{
    struct ais_view *v;
    const double ppr = (H / 2.0) / tan(20 * AIS_DEG);
    double range;
    long got;

    tracks.n = 0;
    add(2000, 0, 90, 300, 50);
    add(2000, 20, 90, 300, 50);
    v = open_view(AIS_VIEW_BRIDGE, 1);
    CHECK(v, "the view");
    if (!v)
        return;
    picksize(4, 4);
    setvaluator(MOUSEX, W / 2, 0, W);
    setvaluator(MOUSEY, H / 2 - 2, 0, H);
    got = ais_view_pick(v, &tracks, &opts, 0);
    CHECK(got == 0, "dead ahead: picked %ld, want 0", got);
    setvaluator(MOUSEX, (short)lround(W / 2.0 + ppr * tan(20 * AIS_DEG)), 0,
                W);
    got = ais_view_pick(v, &tracks, &opts, 0);
    CHECK(got == 1, "at 020: picked %ld, want 1", got);
    /* the selected ship's details are written along the top, in red */
    ais_view_draw(v, &tracks, &opts, 0);
    CHECK(red_pixels(fx_draw_pixels(), H - 25, H) > 20,
          "no details of the selected ship at the top (%d red pixels)",
          red_pixels(fx_draw_pixels(), H - 25, H));
    setvaluator(MOUSEX, W / 4, 0, W);
    setvaluator(MOUSEY, H * 3 / 4, 0, H);
    got = ais_view_pick(v, &tracks, &opts, 0);
    CHECK(got == -1, "the sky: picked %ld, want none", got);
    ais_view_draw(v, &tracks, &opts, 0);
    CHECK(red_pixels(fx_draw_pixels(), H - 25, H) == 0,
          "details shown with nothing selected");
    ais_view_close(v);

    /* the plan: own ship at the centre, range to the edge 2000 x 1.15,
     * north up; the marker of target 1 at east 684, north 1879 */
    v = open_view(AIS_VIEW_TOP, 0);
    CHECK(v, "the plan view");
    if (!v)
        return;
    range = 2000 * 1.15;
    setvaluator(MOUSEX, (short)lround(W / 2.0 + 2000 * sin(20 * AIS_DEG) /
                                      range * (H / 2.0)), 0, W);
    setvaluator(MOUSEY, (short)lround(H / 2.0 + 2000 * cos(20 * AIS_DEG) /
                                      range * (H / 2.0)), 0, H);
    got = ais_view_pick(v, &tracks, &opts, 0);
    CHECK(got == 1, "plan: picked %ld, want 1", got);
    ais_view_close(v);
}

int main(void)
{
    TEST_RUN(scaled_to_length_and_beam);
    TEST_RUN(fades_by_screen_door);
    TEST_RUN(placed_from_its_antenna);
    TEST_RUN(pick_bridge_and_plan);
    free(tracks.v);
    return test_finish();
}
