/* SPDX-License-Identifier: MIT */
/*
 * test_period_names.c - the names period programs call that SGI's 4D
 * gl.h does not declare (GL2 calls, helpers of SGI's libgl) and GL2's
 * device numbers, checked against independent arithmetic: sines of
 * known angles, a matrix times its inverse, the area of an ellipse,
 * window rectangles chosen by the test, GL2 device.h's numbers.
 */
#include "glfix.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static int lit(int x, int y)
{
    return fx_pixel(x, y) != 0xff000000u;
}

static void scene(int size)
{
    fx_open(size, size, 0);
    ortho2(-0.5f, size - 0.5f, -0.5f, size - 0.5f);
    cpack(0xffffffffUL);
}

static void gl_sincos_takes_tenths_of_degrees(void)
{
    static const struct { Angle a; double s, c; } cases[] = {
        { 0, 0, 1 }, { 300, 0.5, 0.8660254037844386 }, { 900, 1, 0 },
        { -900, -1, 0 }, { 1800, 0, -1 }, { 4500, 1, 0 },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        float s = 9, c = 9;
        gl_sincos(cases[i].a, &s, &c);
        CHECK(fabs(s - cases[i].s) < 1e-6 && fabs(c - cases[i].c) < 1e-6,
              "angle %d: sin %g cos %g", cases[i].a, s, c);
    }
    gl_sincos(300, NULL, NULL);         /* either result may be left out */
}

/* a x b, row vectors (p' = p M), written out here. */
static void mul(const Matrix a, const Matrix b, double out[4][4])
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            out[i][j] = 0;
            for (int k = 0; k < 4; k++)
                out[i][j] += (double)a[i][k] * b[k][j];
        }
}

static double off_identity(double p[4][4])
{
    double worst = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            worst = fmax(worst, fabs(p[i][j] - (i == j)));
    return worst;
}

static void invert_gives_the_inverse_in_each_order(void)
{
    /* scale 2, 4, 0.5, a shear, then a translation */
    const Matrix m = { { 2, 0, 0, 0 }, { 1, 4, 0, 0 }, { 0, 0, 0.5f, 0 },
                       { 3, -5, 7, 1 } };
    Matrix inv, inv4;
    double p[4][4];
    memset(inv, 0, sizeof inv);
    gl_invertmat(m, inv);               /* GL2: source, result */
    mul(m, inv, p);
    CHECK(off_identity(p) < 1e-5, "m gl_invertmat(m) is off I by %g",
          off_identity(p));
    memset(inv4, 0, sizeof inv4);
    gl_invert4d(inv4, m);               /* 4D: result, source */
    mul(inv4, m, p);
    CHECK(off_identity(p) < 1e-5, "gl_invert4d(m) m is off I by %g",
          off_identity(p));
    /* by hand: the 3x3 part inverts to rows (0.5 0 0) (-0.125 0.25 0)
     * (0 0 2); the translation to -(3, -5, 7) times that */
    CHECK(fabs(inv[1][0] + 0.125) < 1e-6 && fabs(inv[1][1] - 0.25) < 1e-6 &&
              fabs(inv[2][2] - 2) < 1e-6 && fabs(inv[3][0] + 2.125) < 1e-5 &&
              fabs(inv[3][1] - 1.25) < 1e-5 && fabs(inv[3][2] + 14) < 1e-5,
          "inverse rows (%g %g) %g (%g %g %g)", inv[1][0], inv[1][1],
          inv[2][2], inv[3][0], inv[3][1], inv[3][2]);
}

static void singular_matrix_warns_and_leaves_result(void)
{
    const Matrix zero = { { 0 } };
    Matrix out = { { 7, 0, 0, 0 }, { 0, 7, 0, 0 }, { 0, 0, 7, 0 },
                   { 0, 0, 0, 7 } };
    fx_warn_begin();
    gl_invertmat(zero, out);
    fx_warn_end();
    CHECK(fx_warn_find("gl_invertmat") == 1, "no warning naming the call");
    CHECK(out[0][0] == 7 && out[3][3] == 7 && out[1][0] == 0,
          "the result was changed");
}

static void winat_finds_the_topmost_window_under_a_point(void)
{
    long a, b;
    prefposition(100, 299, 100, 199);   /* 200 x 100 at (100, 100) */
    a = winopen("a");
    prefposition(250, 349, 150, 249);   /* overlaps a's top-right */
    b = winopen("b");
    CHECK(gl_winat(120, 120) == a, "inside a only: %ld", gl_winat(120, 120));
    CHECK(gl_winat(260, 160) == b, "in both, b on top: %ld",
          gl_winat(260, 160));
    CHECK(gl_winat(349, 249) == b && gl_winat(350, 249) == 0,
          "b's last pixel and the one past it");
    CHECK(gl_winat(99, 120) == 0 && gl_winat(5, 5) == 0, "bare screen");
    winset(a);
    winpop();
    CHECK(gl_winat(260, 160) == a, "after winpop a is on top: %ld",
          gl_winat(260, 160));
    setvaluator(MOUSEX, 320, 0, 1279);
    setvaluator(MOUSEY, 230, 0, 1023);
    CHECK(winat() == b, "winat at the pointer (320, 230): %ld", winat());
    winclose(b);
    winclose(a);
}

static void gl2_host_line_calls_report_success_quietly(void)
{
    fx_open(8, 8, 0);
    fx_warn_begin();
    CHECK(setfastcom() == TRUE && setslowcom() == TRUE, "not TRUE");
    devport(DIAL0, 2);
    devport(BPAD0, 3);
    set_dither(1);
    fx_warn_end();
    CHECK(fx_warn_lines() == 0, "%d warnings (a period program calls these "
          "in normal use)", fx_warn_lines());
}

static void getfonttype_tells_raster_from_long_fonts(void)
{
    static const unsigned short raster[1] = { 0x8000 };
    const Lfontchar ch[1] = { { 'A', 0, 1, 1, 0, 0, 2, 0 } };
    const Fontchar fc[1] = { { 0, 1, 1, 0, 0, 2 } };
    fx_open(8, 8, 0);
    font(0);
    CHECK(getfonttype() == FT_RASTER, "font 0: %ld", getfonttype());
    deflfont(3, 1, ch, 1, raster);
    font(3);
    CHECK(getfonttype() == FT_LFONT, "deflfont font: %ld", getfonttype());
    defrasterfont(4, 1, 1, fc, 1, raster);
    font(4);
    CHECK(getfonttype() == FT_RASTER, "defrasterfont font: %ld",
          getfonttype());
}

static void lgetdepth_returns_lsetdepth_range(void)
{
    long n = -1, f = -1;
    fx_open(8, 8, 0);
    lsetdepth(100, 5000);
    lgetdepth(&n, &f);
    CHECK(n == 100 && f == 5000, "%ld %ld", n, f);
    lgetdepth(NULL, NULL);
}

static void mapcolors_loads_a_range(void)
{
    const short r[3] = { 10, 20, 30 }, g[3] = { 40, 50, 60 },
                b[3] = { 70, 80, 90 };
    short er, eg, eb;
    fx_open(8, 8, 0);
    mapcolors(40, 42, r, g, b);
    for (int k = 0; k < 3; k++) {
        getmcolor((Colorindex)(40 + k), &er, &eg, &eb);
        CHECK(er == r[k] && eg == g[k] && eb == b[k], "entry %d: %d %d %d",
              40 + k, er, eg, eb);
    }
}

static void pupcolor_sets_pupdraw_colour_and_keeps_mode(void)
{
    prefsize(8, 8);
    winopen("colour map");              /* colour-map mode, the default */
    color(5);
    pupcolor(PUP_WHITE);
    CHECK(getdrawmode() == NORMALDRAW, "mode changed to %ld", getdrawmode());
    CHECK(getcolor() == 5, "normal colour now %ld", getcolor());
    drawmode(PUPDRAW);
    CHECK(getcolor() == PUP_WHITE, "PUPDRAW colour %ld", getcolor());
    pupcolor(PUP_BLACK);
    CHECK(getcolor() == PUP_BLACK, "in PUPDRAW: %ld", getcolor());
    pupcolor(PUP_CURSOR);               /* GL2's name for colour 1 */
    CHECK(getcolor() == PUP_COLOR && PUP_CURSOR == 1, "PUP_CURSOR: %ld",
          getcolor());
    drawmode(NORMALDRAW);
}

static void polygonlist_fills_each_polygon(void)
{
    /* two squares, 4 vertices each: [4,10]^2 and [20,26]x[4,10] */
    const Coord p[8][3] = { { 4, 4, 0 }, { 10, 4, 0 }, { 10, 10, 0 },
                            { 4, 10, 0 }, { 20, 4, 0 }, { 26, 4, 0 },
                            { 26, 10, 0 }, { 20, 10, 0 } };
    const long n[2] = { 4, 4 };
    unsigned each[32 * 32];
    long differ = 0;
    /* what the list means: polf of each polygon in turn */
    scene(32);
    polf(4, p);
    polf(4, p + 4);
    for (int i = 0; i < 32 * 32; i++)
        each[i] = fx_pixel(i % 32, i / 32);
    scene(32);
    polygonlist(2, n, p);
    for (int i = 0; i < 32 * 32; i++)
        differ += fx_pixel(i % 32, i / 32) != each[i];
    CHECK(lit(7, 7) && lit(23, 7) && !lit(15, 7) && !lit(7, 14),
          "centres %d %d, gap %d, above %d", lit(7, 7), lit(23, 7),
          lit(15, 7), lit(7, 14));
    CHECK(differ == 0, "%ld pixels differ from polf of each", differ);
}

static void polylinelist_draws_open_lines(void)
{
    /* an L: (4,4) -> (20,4) -> (20,20); its closing diagonal is absent */
    const Coord p[3][3] = { { 4, 4, 0 }, { 20, 4, 0 }, { 20, 20, 0 } };
    const long n[1] = { 3 };
    scene(32);
    polylinelist(1, n, p);
    CHECK(lit(12, 4) && lit(20, 12), "the two legs: %d %d", lit(12, 4),
          lit(20, 12));
    CHECK(!lit(12, 12), "the closing diagonal was drawn");
}

static void polylists_refuse_bad_counts(void)
{
    const Coord p[1][3] = { { 1, 1, 0 } };
    const long bad[1] = { -3 };
    scene(16);
    fx_warn_begin();
    polygonlist(1, bad, p);
    polylinelist(-1, bad, p);
    polygonlist(2, NULL, p);
    fx_warn_end();
    CHECK(fx_warn_lines() == 3, "%d warnings", fx_warn_lines());
    CHECK(fx_count_not(0xff000000u) == 0, "something was drawn");
}

/* arcxf of a full turn covers pi rx ry pixels; its boundary is the
 * ellipse (x/rx)^2 + (y/ry)^2 = 1. */
static void arcxf_fills_an_ellipse(void)
{
    const int cx = 32, cy = 32, rx = 24, ry = 10;
    long count = 0, wrong = 0;
    scene(64);
    arcxf(cx, cy, rx, ry, 0, 3600);
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            double e = hypot((x - cx) / (double)rx, (y - cy) / (double)ry);
            count += lit(x, y);
            if ((e < 0.9 && !lit(x, y)) || (e > 1.1 && lit(x, y)))
                wrong++;
        }
    CHECK(fabs(count - PI * rx * ry) <= PI * (rx + ry) * 0.5,
          "%ld pixels, pi rx ry = %.1f", count, PI * rx * ry);
    CHECK(wrong == 0, "%ld pixels on the wrong side of the ellipse", wrong);
}

static void arcx_outline_passes_through_the_axes(void)
{
    scene(64);
    arcxi(32, 32, 24, 10, 0, 3600);
    CHECK(lit(56, 32) && lit(8, 32) && lit(32, 42) && lit(32, 22),
          "axis ends %d %d %d %d", lit(56, 32), lit(8, 32), lit(32, 42),
          lit(32, 22));
    CHECK(!lit(32, 32) && !lit(32, 50) && !lit(50, 40), "inside or far "
          "off the ellipse was drawn");
}

static void arcx_quarter_stays_in_its_quadrant(void)
{
    long wrong = 0, drawn = 0;
    scene(64);
    arcxs(32, 32, 24, 10, 0, 900);
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            if (!lit(x, y))
                continue;
            drawn++;
            if (x < 31 || y < 31)
                wrong++;
        }
    CHECK(drawn > 20 && wrong == 0, "%ld drawn, %ld outside +x+y", drawn,
          wrong);
}

static void arcx_is_recorded_in_objects(void)
{
    unsigned direct[64 * 64];
    long differ = 0;
    scene(64);
    arcxf(32, 32, 20, 12, 450, 2700);
    for (int i = 0; i < 64 * 64; i++)
        direct[i] = fx_pixel(i % 64, i / 64);
    scene(64);
    makeobj(7);
    arcxf(32, 32, 20, 12, 450, 2700);
    closeobj();
    CHECK(fx_count_not(0xff000000u) == 0, "drawn while recording");
    callobj(7);
    for (int i = 0; i < 64 * 64; i++)
        differ += fx_pixel(i % 64, i / 64) != direct[i];
    CHECK(differ == 0, "%ld pixels differ from the immediate call", differ);
    delobj(7);
}

static void gl2_device_numbers(void)
{
    /* GL2 (release 2.3) device.h */
    CHECK(LPENBUT == 104 && BPAD0 == 105 && BPAD3 == 108 &&
              LPENVALID == 109, "pen and pad buttons");
    CHECK(SWBASE == 111 && SW0 == 111 && SW31 == 142, "switches");
    CHECK(BUT1 == 2 && BUT82 == 83 && BUT100 == MOUSE1 &&
              BUT102 == LEFTMOUSE && BUT169 == 170, "buttons");
    CHECK(INPUT0 == 1024 && INPUT7 == 1032 && OUTPUT0 == 1033 &&
              OUTPUT7 == 1040, "channels");
    CHECK(GERROR == 524 && WMSEND == 529 && MODECHANGE == 533 &&
              PIECECHANGE == 536, "pseudo devices");
    CHECK(ISBPADBUT(BPAD2) && !ISBPADBUT(LPENVALID) && ISSW(SW7) &&
              ISDIAL(DIAL8) && ISLPEN(LPENY) && ISLPENBUT(LPENBUT) &&
              ISINPUT(INPUT3) && ISOUTPUT(OUTPUT7) && ISXKEYBD(F1KEY),
          "the GL2 test macros");
}

/* A bit-pad button is a button like any other: queued, read back. */
static void bitpad_buttons_queue(void)
{
    short val = 0;
    fx_open(8, 8, 0);
    qreset();
    qdevice(BPAD1);
    qenter(BPAD1, 1);
    CHECK(qread(&val) == BPAD1 && val == 1, "the queued event");
    unqdevice(BPAD1);
}

/* The child: a bit-pad button press from the event script, read back. */
static int child_bpad(void)
{
    short val = 0;
    long dev;
    prefsize(8, 8);
    winopen("bpad");
    qdevice(BPAD0);
    do
        dev = qread(&val);
    while (dev != BPAD0 && dev != 0);
    printf("event %ld %d\n", dev, val);
    return 0;
}

/* Event scripts name the GL2 devices as device.h does. */
static void event_script_names_gl2_devices(void)
{
    const char *dir = test_case_dir("period_names", "bpad");
    static char script[1100], env_events[1200];
    const char *env[] = { env_events, "IRISGL_OUTPUT=", "IRISGL_FRAMES=",
                          "IRISGL_QUIET=1", NULL };
    char *out = NULL;
    FILE *f;
    int rc;
    snprintf(script, sizeof script, "%s/events.txt", dir);
    snprintf(env_events, sizeof env_events, "IRISGL_EVENTS=%s", script);
    f = fopen(script, "w");
    CHECK(f != NULL, "cannot write %s", script);
    if (!f)
        return;
    fputs("press BPAD0\n", f);
    fclose(f);
    rc = test_run_self("bpad", "", env, &out);
    CHECK(rc == 0 && out && strstr(out, "event 105 1"), "status %d: %s", rc,
          out ? out : "(no output)");
    free(out);
}

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "bpad") == 0)
        return child_bpad();
    TEST_RUN(gl_sincos_takes_tenths_of_degrees);
    TEST_RUN(invert_gives_the_inverse_in_each_order);
    TEST_RUN(singular_matrix_warns_and_leaves_result);
    TEST_RUN(winat_finds_the_topmost_window_under_a_point);
    TEST_RUN(gl2_host_line_calls_report_success_quietly);
    TEST_RUN(getfonttype_tells_raster_from_long_fonts);
    TEST_RUN(lgetdepth_returns_lsetdepth_range);
    TEST_RUN(mapcolors_loads_a_range);
    TEST_RUN(pupcolor_sets_pupdraw_colour_and_keeps_mode);
    TEST_RUN(polygonlist_fills_each_polygon);
    TEST_RUN(polylinelist_draws_open_lines);
    TEST_RUN(polylists_refuse_bad_counts);
    TEST_RUN(arcxf_fills_an_ellipse);
    TEST_RUN(arcx_outline_passes_through_the_axes);
    TEST_RUN(arcx_quarter_stays_in_its_quadrant);
    TEST_RUN(arcx_is_recorded_in_objects);
    TEST_RUN(gl2_device_numbers);
    TEST_RUN(bitpad_buttons_queue);
    TEST_RUN(event_script_names_gl2_devices);
    return test_finish();
}
