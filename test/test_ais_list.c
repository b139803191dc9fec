/* SPDX-License-Identifier: MIT */
/*
 * test_ais_list.c - irisrender --ais (docs/ais.md), run as a user runs it, on
 * sentences this file encodes itself: an ITU-R M.1371 bit writer, the
 * 6-bit armouring of NMEA 0183 (with checksums and multi-part splitting)
 * and one encoder per message type used (1, 2, 3, 5, 18, 19, 24 A and
 * B), plus $GPRMC/$GPGGA/$HEHDT for the receiver.
 *
 * --list is checked against an independent calculation: great-circle
 * distance (haversine) and initial bearing on a sphere, against which the
 * renderer's WGS 84 tangent plane must agree within the 1 % and 0.5
 * degree of the acceptance test (in practice far closer).  Also: static
 * data (names, types) through every static message, own ship from GPS,
 * --own and !AIVDO, dead reckoning, bad input counted and skipped, an
 * unopenable source, a UDP feed to a local port, and a picture of a known
 * arrangement.
 *
 *   test_ais --write-harbour FILE   writes the synthetic harbour log of
 *                                   test/data/ais/ (see harbour below)
 *
 * This program: --list (positions, static data, own ship, dead
 * reckoning, the harbour log); `test_ais_list --write-harbour FILE`.
 */
#define _POSIX_C_SOURCE 200809L
#include "base.h"
#include "glfix.h"
#include "harness.h"

#include <arpa/inet.h>
#include <math.h>
#include <netinet/in.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "ais_help.h"

/* Type 18: the class B position report (table 61). */
static void msg_class_b(struct text *t, const struct vessel *v, int second)
{
    struct bits w = {.n = 0};

    at_put_header(&w, 18, v->mmsi);
    at_put(&w, 0, 8);
    at_put_motion(&w, v, 0, second);
    at_put(&w, 0, 2);
    at_put(&w, 1, 1);
    at_put(&w, 0, 6);
    at_put(&w, 0, 20);
    at_emit(t, &w, "AIVDM");
}

/* Type 19: the extended class B report (table 62). */
static void msg_class_b_ext(struct text *t, const struct vessel *v,
                            int second)
{
    struct bits w = {.n = 0};

    at_put_header(&w, 19, v->mmsi);
    at_put(&w, 0, 8);
    at_put_motion(&w, v, 0, second);
    at_put(&w, 0, 4);
    at_put_text(&w, v->name, 20);
    at_put(&w, v->shiptype, 8);
    at_put_dimensions(&w, v);
    at_put(&w, 1, 4);
    at_put(&w, 0, 1);
    at_put(&w, 1, 1);
    at_put(&w, 0, 1);
    at_put(&w, 0, 4);
    at_emit(t, &w, "AIVDM");
}

/* Type 24: class B static data, part A (name) and part B (type, size;
 * table 76). */
static void msg_24(struct text *t, const struct vessel *v, int part)
{
    struct bits w = {.n = 0};

    at_put_header(&w, 24, v->mmsi);
    at_put(&w, part, 2);
    if (part == 0) {
        at_put_text(&w, v->name, 20);
    } else {
        at_put(&w, v->shiptype, 8);
        at_put(&w, 0, 18 + 4 + 20);
        at_put_text(&w, "PB9876", 7);
        at_put_dimensions(&w, v);
        at_put(&w, 0, 6);
    }
    at_emit(t, &w, "AIVDM");
}

/* ====================================================================== */
/* The cases                                                              */
/* ====================================================================== */

/* Every position report type placed as the great circle says, at ranges
 * from 500 m to 30 km on bearings all round. */
static void every_position_type(void)
{
    static const int types[] = {1, 2, 3, 18, 19};
    struct text t = {0};
    struct vessel v[10];
    struct listed l[16];
    char args[1200], *out = NULL;
    const char *dir = at_case_dir("types"), *log;
    int i, n, rc;

    for (i = 0; i < 10; i++) {
        memset(&v[i], 0, sizeof v[i]);
        v[i].mmsi = 244000100UL + (unsigned long)i;
        v[i].name = "";
        v[i].shiptype = 70;
        v[i].heading = 90;
        at_destination(OWN_LAT, OWN_LON, 500.0 * pow(1.45, i), 37.0 * i + 5,
                       &v[i].lat, &v[i].lon);
        if (types[i % 5] == 19)
            msg_class_b_ext(&t, &v[i], 10);
        else if (types[i % 5] == 18)
            msg_class_b(&t, &v[i], 10);
        else
            at_msg_position(&t, types[i % 5], &v[i], 10, "AIVDM");
    }
    log = at_write_log(dir, "types.nmea", &t);
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f --list", log,
             OWN_LAT, OWN_LON);
    rc = at_run(args, &out);
    CHECK(rc == 0, "exit status %d: %s", rc, out);
    n = at_parse_list(out, l, 16);
    CHECK(n == 10, "%d lines listed, want 10:\n%s", n, out);
    for (i = 0; i < 10; i++)
        at_check_placed(l, n, &v[i], OWN_LAT, OWN_LON);
    for (i = 1; i < n; i++)
        CHECK(l[i].range >= l[i - 1].range, "not sorted by range");
    CHECK(!strstr(out, "warning"), "a warning on good input: %s", out);
    free(out);
    free(t.s);
}

/* Names and types from type 5 (two fragments), 19 and 24 A + B. */
static void static_data(void)
{
    struct vessel a = {244000201UL, "NORDIC STAR", 80, 200, 50, 20, 20,
                       0, 0, 0, 0, 45};
    struct vessel b = {244000202UL, "WATERLELIE", 37, 8, 4, 2, 2,
                       0, 0, 0, 0, -1};
    struct vessel c = {244000203UL, "SMIT TAK", 52, 20, 12, 6, 6,
                       0, 0, 0, 0, 180};
    struct vessel d = {244000204UL, "ZEEMEEUW", 30, 15, 10, 4, 4,
                       0, 0, 0, 0, 270};
    struct text t = {0};
    struct listed l[8];
    char args[1200], *out = NULL;
    const char *log;
    const struct listed *g;
    int n, rc;

    at_destination(OWN_LAT, OWN_LON, 1500, 10, &a.lat, &a.lon);
    at_destination(OWN_LAT, OWN_LON, 2500, 100, &b.lat, &b.lon);
    at_destination(OWN_LAT, OWN_LON, 3500, 200, &c.lat, &c.lon);
    at_destination(OWN_LAT, OWN_LON, 4500, 300, &d.lat, &d.lon);
    at_msg_static(&t, &a);
    at_msg_position(&t, 1, &a, 5, "AIVDM");
    msg_class_b_ext(&t, &b, 5);
    msg_class_b(&t, &c, 5);
    msg_24(&t, &c, 0);
    msg_24(&t, &c, 1);
    at_msg_position(&t, 3, &d, 5, "AIVDM");
    at_msg_static(&t, &d);
    log = at_write_log(at_case_dir("static"), "static.nmea", &t);
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f --list", log,
             OWN_LAT, OWN_LON);
    rc = at_run(args, &out);
    CHECK(rc == 0, "exit status %d: %s", rc, out);
    n = at_parse_list(out, l, 8);
    CHECK(n == 4, "%d listed, want 4:\n%s", n, out);
    CHECK((g = at_find(l, n, a.mmsi)) && !strcmp(g->name, "NORDIC STAR") &&
          !strcmp(g->type, "tanker"), "type 5 (multi-part): %s", out);
    CHECK((g = at_find(l, n, b.mmsi)) && !strcmp(g->name, "WATERLELIE") &&
          !strcmp(g->type, "pleasure"), "type 19: %s", out);
    CHECK((g = at_find(l, n, c.mmsi)) && !strcmp(g->name, "SMIT TAK") &&
          !strcmp(g->type, "tug"), "type 24 A and B: %s", out);
    CHECK((g = at_find(l, n, d.mmsi)) && !strcmp(g->name, "ZEEMEEUW") &&
          !strcmp(g->type, "fishing"), "type 5 after the position: %s", out);
    at_check_placed(l, n, &a, OWN_LAT, OWN_LON);
    at_check_placed(l, n, &d, OWN_LAT, OWN_LON);
    free(out);
    free(t.s);
}

/* Own ship from the GPS sentences, from --own MMSI, and from !AIVDO. */
static void own_ship_sources(void)
{
    struct vessel own = {244000300UL, "OWN", 60, 100, 50, 15, 15,
                         51.9700, 4.1000, 0, 0, 30};
    struct vessel tg = {244000301UL, "", 70, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    struct text t = {0}, u = {0};
    struct listed l[8];
    char args[1200], *out = NULL;
    const char *log;
    int n, rc;

    at_destination(own.lat, own.lon, 5000, 250, &tg.lat, &tg.lon);
    /* GPS: the receiver at own's position, 12:00:05 */
    at_gps(&t, 43205, own.lat, own.lon, 30);
    at_msg_position(&t, 1, &tg, 5, "AIVDM");
    log = at_write_log(at_case_dir("own"), "gps.nmea", &t);
    snprintf(args, sizeof args, "--ais %s --list", log);
    rc = at_run(args, &out);
    n = at_parse_list(out, l, 8);
    CHECK(rc == 0 && n == 1, "GPS own ship: status %d, %d listed: %s", rc,
          n, out);
    at_check_placed(l, n, &tg, own.lat, own.lon);
    free(out);

    /* --own: a vessel of the feed, which is then not listed */
    at_msg_position(&u, 1, &own, 5, "AIVDM");
    at_msg_position(&u, 1, &tg, 5, "AIVDM");
    log = at_write_log(at_case_dir("own"), "own.nmea", &u);
    snprintf(args, sizeof args, "--ais %s --own %lu --list", log, own.mmsi);
    rc = at_run(args, &out);
    n = at_parse_list(out, l, 8);
    CHECK(rc == 0 && n == 1, "--own: status %d, %d listed: %s", rc, n, out);
    at_check_placed(l, n, &tg, own.lat, own.lon);
    free(out);

    /* !AIVDO: own ship's transponder */
    u.n = 0;
    at_msg_position(&u, 1, &own, 5, "AIVDO");
    at_msg_position(&u, 1, &tg, 5, "AIVDM");
    log = at_write_log(at_case_dir("own"), "vdo.nmea", &u);
    snprintf(args, sizeof args, "--ais %s --list", log);
    rc = at_run(args, &out);
    n = at_parse_list(out, l, 8);
    CHECK(rc == 0 && n == 1, "!AIVDO: status %d, %d listed: %s", rc, n, out);
    at_check_placed(l, n, &tg, own.lat, own.lon);
    free(out);

    /* no own ship at all is an error */
    u.n = 0;
    at_msg_position(&u, 1, &tg, 5, "AIVDM");
    log = at_write_log(at_case_dir("own"), "none.nmea", &u);
    snprintf(args, sizeof args, "--ais %s --list", log);
    rc = at_run(args, &out);
    CHECK(rc == 1 && strstr(out, "--own-at"), "no own ship: status %d: %s",
          rc, out);
    free(out);
    free(t.s);
    free(u.s);
}

/* A target reported at 12:00:10 doing 10 knots due east, the GPS clock
 * running on to 12:01:10: --list shows it 60 s x 10 kn further east. */
static void dead_reckoning(void)
{
    struct vessel tg = {244000401UL, "", 70, 0, 0, 0, 0, 0, 0, 10, 90, 90};
    struct text t = {0};
    struct listed l[4];
    char args[1200], *out = NULL;
    const char *log;
    double lat2, lon2, range, bearing;
    int n, rc;

    at_destination(OWN_LAT, OWN_LON, 3000, 0, &tg.lat, &tg.lon);
    at_gps(&t, 43200, OWN_LAT, OWN_LON, 0);
    at_msg_position(&t, 1, &tg, 10, "AIVDM");
    at_gps(&t, 43270, OWN_LAT, OWN_LON, 0);
    log = at_write_log(at_case_dir("dr"), "dr.nmea", &t);
    snprintf(args, sizeof args, "--ais %s --list", log);
    rc = at_run(args, &out);
    n = at_parse_list(out, l, 4);
    CHECK(rc == 0 && n == 1, "status %d, %d listed: %s", rc, n, out);
    at_destination(tg.lat, tg.lon, 60 * 10 * 1852.0 / 3600, 90, &lat2, &lon2);
    at_great_circle(OWN_LAT, OWN_LON, lat2, lon2, &range, &bearing);
    if (n == 1) {
        CHECK(fabs(l[0].range - range) < 0.01 * range,
              "range %.1f, want %.1f", l[0].range, range);
        CHECK(at_angle_diff(l[0].bearing, bearing) < 0.5,
              "bearing %.2f, want %.2f", l[0].bearing, bearing);
    }
    free(out);
    free(t.s);
}

/* ====================================================================== */
/* The synthetic harbour log                                              */
/* ====================================================================== */

/* A dozen vessels around the entrance of the Nieuwe Waterweg at Hoek van
 * Holland (the port of Rotterdam), seen by a shore receiver on the north
 * mole at 51.9823 N 4.1144 E (heading 270: looking out to sea), over
 * five minutes from 12:00:00 UTC.  Positions are the truth at the last
 * report; every vessel reports then, at 12:05:00. */
static const struct vessel harbour[] = {
    {244660001UL, "MAASSLUIS PILOT", 50, 12, 8, 3, 3, 0, 0, 12, 250, 250},
    {219018000UL, "NORDIC ACE", 70, 140, 40, 14, 14, 0, 0, 11, 110, 112},
    {636019825UL, "PACIFIC CROWN", 80, 230, 44, 24, 24, 0, 0, 0, 0, 200},
    {244750123UL, "SMIT ROTTERDAM", 52, 20, 12, 6, 6, 0, 0, 8, 95, 95},
    {245123000UL, "STENA HOLLANDICA", 69, 180, 60, 16, 16, 0, 0, 16, 290,
     290},
    {244030444UL, "SCH 24 ZEEBRIES", 30, 24, 10, 4, 4, 0, 0, 5, 320, -1},
    {244180555UL, "FLEUR DE LYS", 37, 9, 3, 2, 2, 0, 0, 6, 40, -1},
    {245660777UL, "WILLEM VAN ORANJE", 35, 60, 20, 6, 6, 0, 0, 0, 0, 0},
    {538006123UL, "MSC AMSTERDAM", 71, 300, 66, 25, 26, 0, 0, 14, 75, 76},
    {244700888UL, "RIJNDELTA", 79, 90, 20, 6, 6, 0, 0, 7, 100, 101},
    {211555000UL, "ELBE EXPRESS", 70, 120, 30, 11, 11, 0, 0, 12, 280, 281},
    {244999001UL, "", 90, 0, 0, 0, 0, 0, 0, 0, 0, -1},
};
static const double harbour_range[] = {
    650, 2400, 6200, 1200, 9800, 3300, 800, 1800, 15500, 4100, 12300, 450,
};
static const double harbour_bearing[] = {
    275, 290, 305, 120, 318, 250, 35, 95, 300, 105, 265, 180,
};
#define HB_LAT 51.9823
#define HB_LON 4.1144
#define HB_N (sizeof harbour / sizeof harbour[0])

/* The log: GPS every 10 s, class A every 10 s, class B every 30 s,
 * static data every minute (type 5 in two fragments, 24 A and B),
 * vessels moving along their courses to their final positions. */
static void harbour_log(struct text *t)
{
    double tod;
    size_t i;

    at_next_seq = 0;
    for (tod = 43200; tod <= 43500; tod += 10) {
        int second = (int)fmod(tod, 60);
        at_gps(t, tod, HB_LAT, HB_LON, 270);
        for (i = 0; i < HB_N; i++) {
            struct vessel v = harbour[i];
            double back = v.sog * 1852.0 / 3600 * (43500 - tod), lat, lon;
            int class_b = v.shiptype == 37 || v.shiptype == 30 ||
                          v.shiptype == 90;
            at_destination(HB_LAT, HB_LON, harbour_range[i], harbour_bearing[i],
                           &lat, &lon);
            /* where it was at tod: back along its course */
            at_destination(lat, lon, back, v.cog + 180, &v.lat, &v.lon);
            if (class_b && fmod(tod - 43200, 30) != 0 && tod != 43500)
                continue;
            if (fmod(tod - 43200, 60) == 0) {
                if (!class_b)
                    at_msg_static(t, &v);
                else if (v.name[0]) {
                    msg_24(t, &v, 0);
                    msg_24(t, &v, 1);
                }
            }
            if (!class_b)
                at_msg_position(t, i % 3 + 1, &v, second, "AIVDM");
            else if (v.shiptype == 37)
                msg_class_b_ext(t, &v, second);
            else
                msg_class_b(t, &v, second);
        }
    }
}

static void harbour_truth(size_t i, double *lat, double *lon)
{
    at_destination(HB_LAT, HB_LON, harbour_range[i], harbour_bearing[i], lat,
                   lon);
}

/* The acceptance test on the committed log: every vessel that reported
 * a position within 1 % of its true range and 0.5 degree of its
 * bearing, and the log is what this file writes. */
static void harbour_accepted(void)
{
    struct text t = {0};
    struct listed l[32];
    char args[1200], *out = NULL, *committed;
    size_t i, len = 0;
    int n, rc;
    const char *path = "test/data/ais/hoek_van_holland.nmea";

    harbour_log(&t);
    committed = test_slurp(path, &len);
    CHECK(committed && len == t.n && memcmp(committed, t.s, len) == 0,
          "%s is not what --write-harbour writes", path);
    free(committed);
    snprintf(args, sizeof args, "--ais %s --list", path);
    rc = at_run(args, &out);
    CHECK(rc == 0, "status %d: %s", rc, out);
    n = at_parse_list(out, l, 32);
    CHECK(n == (int)HB_N, "%d listed, want %d:\n%s", n, (int)HB_N, out);
    for (i = 0; i < HB_N; i++) {
        struct vessel v = harbour[i];
        harbour_truth(i, &v.lat, &v.lon);
        at_check_placed(l, n, &v, HB_LAT, HB_LON);
    }
    CHECK(!strstr(out, "warning"), "warnings on the harbour log: %s", out);
    free(out);
    free(t.s);
}
int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "--write-harbour") == 0) {
        struct text t = {0};
        FILE *fp = fopen(argv[2], "wb");
        harbour_log(&t);
        if (!fp || fwrite(t.s, 1, t.n, fp) != t.n || fclose(fp) != 0) {
            perror(argv[2]);
            return 1;
        }
        free(t.s);
        return 0;
    }
    if (!at_have_gpsdecode("irisrender --ais"))
        return 0;
    TEST_RUN(every_position_type);
    TEST_RUN(static_data);
    TEST_RUN(own_ship_sources);
    TEST_RUN(dead_reckoning);
    TEST_RUN(harbour_accepted);
    return test_finish();
}
