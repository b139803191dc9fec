/* SPDX-License-Identifier: MIT */
/*
 * test_ais.c - irisrender --ais (docs/ais.md), run as a user runs it, on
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

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

/* ====================================================================== */
/* An encoder: bits, armouring, sentences                                 */
/* ====================================================================== */

struct bits {
    unsigned char v[512];       /* one bit per byte is simplest */
    int n;
};

/* The low width bits of value (width <= 64), most significant first. */
static void put(struct bits *w, long long value, int width)
{
    int i;

    for (i = width - 1; i >= 0; i--)
        w->v[w->n++] = (unsigned char)((unsigned long long)value >> i & 1);
}

/* M.1371 6-bit text: '@' (0) .. '_' (31), ' ' (32) .. '?' (63). */
static void put_text(struct bits *w, const char *s, int chars)
{
    int i;

    for (i = 0; i < chars; i++) {
        int c = i < (int)strlen(s) ? (unsigned char)s[i] : '@';
        put(w, c >= 64 ? c - 64 : c, 6);
    }
}

/* Longitude and latitude in 1/10000 minute, two's complement. */
static void put_lonlat(struct bits *w, double lon, double lat)
{
    put(w, (long long)llround(lon * 600000) & 0xfffffff, 28);
    put(w, (long long)llround(lat * 600000) & 0x7ffffff, 27);
}

static void armour(const struct bits *w, char *out, int *fill)
{
    int i, k = 0, nchars = (w->n + 5) / 6;

    for (i = 0; i < nchars; i++) {
        int v = 0, j;
        for (j = 0; j < 6; j++) {
            int bit = i * 6 + j < w->n ? w->v[i * 6 + j] : 0;
            v = v << 1 | bit;
        }
        v += 48;
        if (v > 87)
            v += 8;
        out[k++] = (char)v;
    }
    out[k] = '\0';
    *fill = nchars * 6 - w->n;
}

static unsigned checksum(const char *body)
{
    unsigned x = 0;

    while (*body)
        x ^= (unsigned char)*body++;
    return x;
}

/* Appends to a growing text buffer. */
struct text {
    char *s;
    size_t n, cap;
};

static void addf(struct text *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void addf(struct text *t, const char *fmt, ...)
{
    va_list ap;
    int need;

    va_start(ap, fmt);
    need = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (t->n + (size_t)need + 1 > t->cap) {
        t->cap = (t->n + (size_t)need + 1) * 2;
        t->s = realloc(t->s, t->cap);
        if (!t->s)
            abort();
    }
    va_start(ap, fmt);
    vsnprintf(t->s + t->n, (size_t)need + 1, fmt, ap);
    va_end(ap);
    t->n += (size_t)need;
}

/* One NMEA sentence from its body (between '$'/'!' and '*'). */
static void sentence(struct text *t, char start, const char *body)
{
    addf(t, "%c%s*%02X\r\n", start, body, checksum(body));
}

/* The message in as many !AIVDM (or !AIVDO) fragments as 60 payload
 * characters each need; seq is the multi-part sequential id. */
static int next_seq;
static void emit(struct text *t, const struct bits *w, const char *talker)
{
    char pay[100], body[160];
    int fill, len, parts, i, seq = next_seq++ % 10;

    armour(w, pay, &fill);
    len = (int)strlen(pay);
    parts = (len + 59) / 60;
    for (i = 0; i < parts; i++) {
        int n = len - i * 60 < 60 ? len - i * 60 : 60;
        char seqs[4] = "";
        if (parts > 1)
            snprintf(seqs, sizeof seqs, "%d", seq);
        snprintf(body, sizeof body, "%s,%d,%d,%s,A,%.*s,%d", talker, parts,
                 i + 1, seqs, n, pay + i * 60, i == parts - 1 ? fill : 0);
        sentence(t, '!', body);
    }
}

/* ---- the messages ----------------------------------------------------- */

struct vessel {
    unsigned long mmsi;
    const char *name;
    int shiptype;
    int bow, stern, port, starboard;
    double lat, lon;
    double sog, cog, heading;   /* knots, degrees; heading < 0: 511 */
};

static int heading_field(double h)
{
    return h < 0 ? 511 : (int)lround(h) % 360;
}

/* Every message starts with its type, the repeat indicator and the MMSI. */
static void put_header(struct bits *w, int type, unsigned long mmsi)
{
    put(w, type, 6);
    put(w, 0, 2);
    put(w, (long long)mmsi, 30);
}

/* The run of fields types 1-3, 18 and 19 share: speed over ground
 * (0.1 kn), position accuracy, longitude, latitude, course over ground
 * (0.1 degree), true heading (511: not available), UTC second. */
static void put_motion(struct bits *w, const struct vessel *v, int accuracy,
                       int second)
{
    put(w, (long long)lround(v->sog * 10), 10);
    put(w, accuracy, 1);
    put_lonlat(w, v->lon, v->lat);
    put(w, (long long)lround(v->cog * 10) % 3600, 12);
    put(w, heading_field(v->heading), 9);
    put(w, second, 6);
}

/* Metres from the position's reference point to bow, stern, port and
 * starboard (types 5, 19 and 24 B). */
static void put_dimensions(struct bits *w, const struct vessel *v)
{
    put(w, v->bow, 9);
    put(w, v->stern, 9);
    put(w, v->port, 6);
    put(w, v->starboard, 6);
}

/* Types 1, 2, 3: the class A position report (M.1371 table 45). */
static void msg_position(struct text *t, int type, const struct vessel *v,
                         int second, const char *talker)
{
    struct bits w = {.n = 0};

    put_header(&w, type, v->mmsi);
    put(&w, 0, 4);                      /* under way using engine */
    put(&w, -128, 8);                   /* rate of turn: not available */
    put_motion(&w, v, 1, second);
    put(&w, 0, 2);
    put(&w, 0, 3);
    put(&w, 0, 1);
    put(&w, 0, 19);
    emit(t, &w, talker);
}

/* Type 5: static and voyage data, two fragments (table 49). */
static void msg_static(struct text *t, const struct vessel *v)
{
    struct bits w = {.n = 0};

    put_header(&w, 5, v->mmsi);
    put(&w, 0, 2);
    put(&w, 9000000 + (long long)(v->mmsi % 999999), 30);   /* IMO */
    put_text(&w, "PA1234", 7);
    put_text(&w, v->name, 20);
    put(&w, v->shiptype, 8);
    put_dimensions(&w, v);
    put(&w, 1, 4);
    put(&w, 12, 4);
    put(&w, 22, 5);
    put(&w, 12, 5);
    put(&w, 30, 6);
    put(&w, 85, 8);
    put_text(&w, "ROTTERDAM", 20);
    put(&w, 0, 1);
    put(&w, 0, 1);
    emit(t, &w, "AIVDM");
}

/* Type 18: the class B position report (table 61). */
static void msg_class_b(struct text *t, const struct vessel *v, int second)
{
    struct bits w = {.n = 0};

    put_header(&w, 18, v->mmsi);
    put(&w, 0, 8);
    put_motion(&w, v, 0, second);
    put(&w, 0, 2);
    put(&w, 1, 1);
    put(&w, 0, 6);
    put(&w, 0, 20);
    emit(t, &w, "AIVDM");
}

/* Type 19: the extended class B report (table 62). */
static void msg_class_b_ext(struct text *t, const struct vessel *v,
                            int second)
{
    struct bits w = {.n = 0};

    put_header(&w, 19, v->mmsi);
    put(&w, 0, 8);
    put_motion(&w, v, 0, second);
    put(&w, 0, 4);
    put_text(&w, v->name, 20);
    put(&w, v->shiptype, 8);
    put_dimensions(&w, v);
    put(&w, 1, 4);
    put(&w, 0, 1);
    put(&w, 1, 1);
    put(&w, 0, 1);
    put(&w, 0, 4);
    emit(t, &w, "AIVDM");
}

/* Type 24: class B static data, part A (name) and part B (type, size;
 * table 76). */
static void msg_24(struct text *t, const struct vessel *v, int part)
{
    struct bits w = {.n = 0};

    put_header(&w, 24, v->mmsi);
    put(&w, part, 2);
    if (part == 0) {
        put_text(&w, v->name, 20);
    } else {
        put(&w, v->shiptype, 8);
        put(&w, 0, 18 + 4 + 20);
        put_text(&w, "PB9876", 7);
        put_dimensions(&w, v);
        put(&w, 0, 6);
    }
    emit(t, &w, "AIVDM");
}

/* NMEA ddmm.mmmm,N / dddmm.mmmm,E */
static void fmt_lat(char *buf, size_t n, double lat)
{
    double a = fabs(lat), d = floor(a);
    snprintf(buf, n, "%02.0f%07.4f,%c", d, (a - d) * 60, lat < 0 ? 'S' : 'N');
}

static void fmt_lon(char *buf, size_t n, double lon)
{
    double a = fabs(lon), d = floor(a);
    snprintf(buf, n, "%03.0f%07.4f,%c", d, (a - d) * 60, lon < 0 ? 'W' : 'E');
}

/* $GPRMC, $GPGGA and $HEHDT for the receiver at second tod of the day. */
static void gps(struct text *t, double tod, double lat, double lon,
                double heading)
{
    char body[200], la[32], lo[32], hms[16];
    int h = (int)(tod / 3600), m = (int)fmod(tod / 60, 60);
    double s = fmod(tod, 60);

    snprintf(hms, sizeof hms, "%02d%02d%05.2f", h, m, s);
    fmt_lat(la, sizeof la, lat);
    fmt_lon(lo, sizeof lo, lon);
    snprintf(body, sizeof body, "GPRMC,%s,A,%s,%s,0.0,%.1f,221226,,,A", hms,
             la, lo, heading);
    sentence(t, '$', body);
    snprintf(body, sizeof body, "GPGGA,%s,%s,%s,1,09,0.9,5.0,M,47.0,M,,",
             hms, la, lo);
    sentence(t, '$', body);
    snprintf(body, sizeof body, "HEHDT,%.1f,T", heading);
    sentence(t, '$', body);
}

/* ====================================================================== */
/* The independent calculation                                            */
/* ====================================================================== */

/* Great-circle distance (haversine) and initial true bearing on a sphere
 * of the mean earth radius. */
static void great_circle(double lat1, double lon1, double lat2, double lon2,
                         double *range, double *bearing)
{
    const double r = 6371008.8;
    double p1 = lat1 * DEG, p2 = lat2 * DEG, dl = (lon2 - lon1) * DEG;
    double a = sin((p2 - p1) / 2) * sin((p2 - p1) / 2) +
               cos(p1) * cos(p2) * sin(dl / 2) * sin(dl / 2);

    *range = 2 * r * asin(sqrt(a));
    *bearing = fmod(atan2(sin(dl) * cos(p2),
                          cos(p1) * sin(p2) - sin(p1) * cos(p2) * cos(dl)) /
                    DEG + 360, 360);
}

/* A point range metres from (lat, lon) on bearing b (sphere). */
static void destination(double lat, double lon, double range, double b,
                        double *lat2, double *lon2)
{
    const double r = 6371008.8;
    double d = range / r, p1 = lat * DEG, br = b * DEG;
    double p2 = asin(sin(p1) * cos(d) + cos(p1) * sin(d) * cos(br));

    *lat2 = p2 / DEG;
    *lon2 = lon + atan2(sin(br) * sin(d) * cos(p1),
                        cos(d) - sin(p1) * sin(p2)) / DEG;
}

/* ====================================================================== */
/* Running irisrender                                                     */
/* ====================================================================== */

static const char *case_dir(const char *name)
{
    return test_case_dir("ais", name);
}

static const char *write_log(const char *dir, const char *name,
                             const struct text *t)
{
    static char path[4][800];
    static int k;
    char *p = path[k++ & 3];
    FILE *fp;

    snprintf(p, sizeof path[0], "%s/%s", dir, name);
    fp = fopen(p, "wb");
    if (fp) {
        fwrite(t->s ? t->s : "", 1, t->n, fp);
        fclose(fp);
    }
    return p;
}

static int run(const char *args, char **out)
{
    return test_irisrender(args, out);
}

struct listed {
    unsigned long mmsi;
    char name[32], type[16];
    double range, bearing;
};

/* The --list lines of out (the lines with four tabs). */
static int parse_list(const char *out, struct listed *l, int max)
{
    int n = 0;
    const char *line = out;

    while (line && *line && n < max) {
        const char *end = strchr(line, '\n');
        char buf[256];
        size_t len = end ? (size_t)(end - line) : strlen(line);
        if (len < sizeof buf) {
            memcpy(buf, line, len);
            buf[len] = '\0';
            if (sscanf(buf, "%lu\t%31[^\t]\t%15[^\t]\t%lf\t%lf", &l[n].mmsi,
                       l[n].name, l[n].type, &l[n].range,
                       &l[n].bearing) == 5)
                n++;
        }
        line = end ? end + 1 : NULL;
    }
    return n;
}

static const struct listed *find(const struct listed *l, int n,
                                 unsigned long mmsi)
{
    int i;

    for (i = 0; i < n; i++)
        if (l[i].mmsi == mmsi)
            return &l[i];
    return NULL;
}

static double angle_diff(double a, double b)
{
    double d = fmod(a - b + 540, 360) - 180;
    return fabs(d);
}

/* Checks one vessel's --list line against the great circle from own. */
static void check_placed(const struct listed *l, int n,
                         const struct vessel *v, double lat0, double lon0)
{
    const struct listed *got = find(l, n, v->mmsi);
    double range, bearing;

    great_circle(lat0, lon0, v->lat, v->lon, &range, &bearing);
    CHECK(got, "%09lu not listed", v->mmsi);
    if (!got)
        return;
    CHECK(fabs(got->range - range) <= 0.01 * range,
          "%09lu: range %.1f, great circle %.1f (over 1%%)", v->mmsi,
          got->range, range);
    CHECK(angle_diff(got->bearing, bearing) <= 0.5,
          "%09lu: bearing %.2f, great circle %.2f (over 0.5 deg)", v->mmsi,
          got->bearing, bearing);
}

/* Own ship for most cases: off Hoek van Holland. */
#define OWN_LAT 51.9800
#define OWN_LON 4.0800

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
    const char *dir = case_dir("types"), *log;
    int i, n, rc;

    for (i = 0; i < 10; i++) {
        memset(&v[i], 0, sizeof v[i]);
        v[i].mmsi = 244000100UL + (unsigned long)i;
        v[i].name = "";
        v[i].shiptype = 70;
        v[i].heading = 90;
        destination(OWN_LAT, OWN_LON, 500.0 * pow(1.45, i), 37.0 * i + 5,
                    &v[i].lat, &v[i].lon);
        if (types[i % 5] == 19)
            msg_class_b_ext(&t, &v[i], 10);
        else if (types[i % 5] == 18)
            msg_class_b(&t, &v[i], 10);
        else
            msg_position(&t, types[i % 5], &v[i], 10, "AIVDM");
    }
    log = write_log(dir, "types.nmea", &t);
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f --list", log,
             OWN_LAT, OWN_LON);
    rc = run(args, &out);
    CHECK(rc == 0, "exit status %d: %s", rc, out);
    n = parse_list(out, l, 16);
    CHECK(n == 10, "%d lines listed, want 10:\n%s", n, out);
    for (i = 0; i < 10; i++)
        check_placed(l, n, &v[i], OWN_LAT, OWN_LON);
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

    destination(OWN_LAT, OWN_LON, 1500, 10, &a.lat, &a.lon);
    destination(OWN_LAT, OWN_LON, 2500, 100, &b.lat, &b.lon);
    destination(OWN_LAT, OWN_LON, 3500, 200, &c.lat, &c.lon);
    destination(OWN_LAT, OWN_LON, 4500, 300, &d.lat, &d.lon);
    msg_static(&t, &a);
    msg_position(&t, 1, &a, 5, "AIVDM");
    msg_class_b_ext(&t, &b, 5);
    msg_class_b(&t, &c, 5);
    msg_24(&t, &c, 0);
    msg_24(&t, &c, 1);
    msg_position(&t, 3, &d, 5, "AIVDM");
    msg_static(&t, &d);
    log = write_log(case_dir("static"), "static.nmea", &t);
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f --list", log,
             OWN_LAT, OWN_LON);
    rc = run(args, &out);
    CHECK(rc == 0, "exit status %d: %s", rc, out);
    n = parse_list(out, l, 8);
    CHECK(n == 4, "%d listed, want 4:\n%s", n, out);
    CHECK((g = find(l, n, a.mmsi)) && !strcmp(g->name, "NORDIC STAR") &&
          !strcmp(g->type, "tanker"), "type 5 (multi-part): %s", out);
    CHECK((g = find(l, n, b.mmsi)) && !strcmp(g->name, "WATERLELIE") &&
          !strcmp(g->type, "pleasure"), "type 19: %s", out);
    CHECK((g = find(l, n, c.mmsi)) && !strcmp(g->name, "SMIT TAK") &&
          !strcmp(g->type, "tug"), "type 24 A and B: %s", out);
    CHECK((g = find(l, n, d.mmsi)) && !strcmp(g->name, "ZEEMEEUW") &&
          !strcmp(g->type, "fishing"), "type 5 after the position: %s", out);
    check_placed(l, n, &a, OWN_LAT, OWN_LON);
    check_placed(l, n, &d, OWN_LAT, OWN_LON);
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

    destination(own.lat, own.lon, 5000, 250, &tg.lat, &tg.lon);
    /* GPS: the receiver at own's position, 12:00:05 */
    gps(&t, 43205, own.lat, own.lon, 30);
    msg_position(&t, 1, &tg, 5, "AIVDM");
    log = write_log(case_dir("own"), "gps.nmea", &t);
    snprintf(args, sizeof args, "--ais %s --list", log);
    rc = run(args, &out);
    n = parse_list(out, l, 8);
    CHECK(rc == 0 && n == 1, "GPS own ship: status %d, %d listed: %s", rc,
          n, out);
    check_placed(l, n, &tg, own.lat, own.lon);
    free(out);

    /* --own: a vessel of the feed, which is then not listed */
    msg_position(&u, 1, &own, 5, "AIVDM");
    msg_position(&u, 1, &tg, 5, "AIVDM");
    log = write_log(case_dir("own"), "own.nmea", &u);
    snprintf(args, sizeof args, "--ais %s --own %lu --list", log, own.mmsi);
    rc = run(args, &out);
    n = parse_list(out, l, 8);
    CHECK(rc == 0 && n == 1, "--own: status %d, %d listed: %s", rc, n, out);
    check_placed(l, n, &tg, own.lat, own.lon);
    free(out);

    /* !AIVDO: own ship's transponder */
    u.n = 0;
    msg_position(&u, 1, &own, 5, "AIVDO");
    msg_position(&u, 1, &tg, 5, "AIVDM");
    log = write_log(case_dir("own"), "vdo.nmea", &u);
    snprintf(args, sizeof args, "--ais %s --list", log);
    rc = run(args, &out);
    n = parse_list(out, l, 8);
    CHECK(rc == 0 && n == 1, "!AIVDO: status %d, %d listed: %s", rc, n, out);
    check_placed(l, n, &tg, own.lat, own.lon);
    free(out);

    /* no own ship at all is an error */
    u.n = 0;
    msg_position(&u, 1, &tg, 5, "AIVDM");
    log = write_log(case_dir("own"), "none.nmea", &u);
    snprintf(args, sizeof args, "--ais %s --list", log);
    rc = run(args, &out);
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

    destination(OWN_LAT, OWN_LON, 3000, 0, &tg.lat, &tg.lon);
    gps(&t, 43200, OWN_LAT, OWN_LON, 0);
    msg_position(&t, 1, &tg, 10, "AIVDM");
    gps(&t, 43270, OWN_LAT, OWN_LON, 0);
    log = write_log(case_dir("dr"), "dr.nmea", &t);
    snprintf(args, sizeof args, "--ais %s --list", log);
    rc = run(args, &out);
    n = parse_list(out, l, 4);
    CHECK(rc == 0 && n == 1, "status %d, %d listed: %s", rc, n, out);
    destination(tg.lat, tg.lon, 60 * 10 * 1852.0 / 3600, 90, &lat2, &lon2);
    great_circle(OWN_LAT, OWN_LON, lat2, lon2, &range, &bearing);
    if (n == 1) {
        CHECK(fabs(l[0].range - range) < 0.01 * range,
              "range %.1f, want %.1f", l[0].range, range);
        CHECK(angle_diff(l[0].bearing, bearing) < 0.5,
              "bearing %.2f, want %.2f", l[0].bearing, bearing);
    }
    free(out);
    free(t.s);
}

/* Label pixels (the label colour, 1 1 0.6) of a PNG; -1 if unreadable. */
static int label_pixels(const char *png)
{
    int w, h, n = 0;
    unsigned *img = test_read_png(png, &w, &h);
    size_t i;

    if (!img)
        return -1;
    for (i = 0; i < (size_t)w * (size_t)h; i++)
        if ((img[i] & 0xffff) == 0xffff && (img[i] >> 16 & 0xff) > 140 &&
            (img[i] >> 16 & 0xff) < 160)
            n++;
    free(img);
    return n;
}

/* Time: the GPS clock runs 12:00:00 to 12:02:00; EARLY is heard at
 * 12:00:10, LATE at 12:01:30.  Frame 0 of -n (12:00:00) shows neither,
 * frame 1 of --fps 1 --speed 60 (12:01:00) EARLY alone, the one frame
 * of the end both; with --fade 60 EARLY (110 s unheard at the end) has
 * gone and LATE (30 s) stays, and both are still listed. */
static void replay_and_fade(void)
{
    struct vessel late = {244000801UL, "LATE", 70, 0, 0, 0, 0, 0, 0, 0, 0,
                          0};
    struct vessel early = {244000802UL, "EARLY", 70, 0, 0, 0, 0, 0, 0, 0, 0,
                           0};
    struct text t = {0};
    const char *dir = case_dir("replay"), *log;
    char args[1400], png[800], *out = NULL;
    int rc, n0, n1, n_end;

    destination(OWN_LAT, OWN_LON, 1500, 0, &late.lat, &late.lon);
    destination(OWN_LAT, OWN_LON, 1500, 10, &early.lat, &early.lon);
    gps(&t, 43200, OWN_LAT, OWN_LON, 0);
    msg_position(&t, 1, &early, 10, "AIVDM");
    gps(&t, 43260, OWN_LAT, OWN_LON, 0);
    gps(&t, 43290, OWN_LAT, OWN_LON, 0);
    msg_position(&t, 1, &late, 30, "AIVDM");
    gps(&t, 43320, OWN_LAT, OWN_LON, 0);
    log = write_log(dir, "replay.nmea", &t);
    snprintf(png, sizeof png, "%s/f_%%d.png", dir);
    snprintf(args, sizeof args, "--ais %s -s 320x240 -n 2 --fps 1 "
             "--speed 60 -o %s", log, png);
    rc = run(args, &out);
    CHECK(rc == 0, "status %d: %s", rc, out);
    free(out);
    snprintf(png, sizeof png, "%s/f_0.png", dir);
    n0 = label_pixels(png);
    snprintf(png, sizeof png, "%s/f_1.png", dir);
    n1 = label_pixels(png);
    snprintf(png, sizeof png, "%s/end.png", dir);
    snprintf(args, sizeof args, "--ais %s -s 320x240 -o %s", log, png);
    rc = run(args, &out);
    CHECK(rc == 0, "status %d: %s", rc, out);
    free(out);
    n_end = label_pixels(png);
    /* frame 0: EARLY is not heard yet either (its report is at 12:00:10) */
    CHECK(n0 == 0, "frame 0 (12:00:00) has %d label pixels", n0);
    CHECK(n1 > 30 && n_end > n1 * 3 / 2 && n_end < n1 * 5 / 2,
          "frame 1 (12:01:00: one label) %d, the end (two) %d label pixels",
          n1, n_end);

    snprintf(args, sizeof args, "--ais %s -s 320x240 --fade 60 --list "
             "-o %s", log, png);
    rc = run(args, &out);
    CHECK(rc == 0 && strstr(out, "244000801\t") &&
          strstr(out, "244000802\t"), "--fade: both listed: %s", out);
    free(out);
    {
        int faded = label_pixels(png);
        CHECK(faded > n_end / 4 && faded < n_end * 3 / 4,
              "--fade 60: %d label pixels, %d without", faded, n_end);
    }
    free(t.s);
}

/* Bad input of every kind is counted in one summary warning and
 * skipped; the good reports around it still count. */
static void bad_input(void)
{
    struct vessel good = {244000501UL, "", 70, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    struct vessel nopos = {244000502UL, "", 70, 0, 0, 0, 0, 91, 181, 0, 0,
                           0};
    struct vessel huge = {244000503UL, "GIANT", 70, 511, 511, 63, 63,
                          0, 0, 0, 0, 0};
    struct vessel wide = {244000504UL, "WIDE", 70, 10, 10, 60, 60,
                          0, 0, 0, 0, 0};
    struct text t = {0}, f = {0};
    struct bits w = {.n = 0};
    struct listed l[8];
    char args[1200], *out = NULL, *p;
    const char *log;
    int n, rc;

    destination(OWN_LAT, OWN_LON, 2000, 45, &good.lat, &good.lon);
    destination(OWN_LAT, OWN_LON, 2500, 45, &huge.lat, &huge.lon);
    destination(OWN_LAT, OWN_LON, 2600, 45, &wide.lat, &wide.lon);
    msg_position(&t, 1, &good, 1, "AIVDM");
    /* a bad checksum: a good sentence with its checksum changed */
    msg_position(&f, 1, &good, 2, "AIVDM");
    p = strchr(f.s, '*');
    p[2] = p[2] == '0' ? '1' : '0';
    addf(&t, "%s", f.s);
    /* truncated: the first fragment of a type 5 alone */
    f.n = 0;
    msg_static(&f, &huge);
    *strchr(f.s, '\n') = '\0';
    addf(&t, "%s\n", f.s);
    /* out of order: its two fragments the wrong way round */
    f.n = 0;
    msg_static(&f, &huge);
    p = strchr(f.s, '\n') + 1;
    addf(&t, "%s", p);
    *p = '\0';
    addf(&t, "%s", f.s);
    /* an unknown type (4, a base station), position not available,
     * absurd dimensions (1022 m long; wider than long) */
    put(&w, 4, 6);
    put(&w, 0, 2);
    put(&w, 2440005, 30);
    for (n = 0; n < 5; n++)             /* the rest of its 168 bits */
        put(&w, 0, 26);
    emit(&t, &w, "AIVDM");
    msg_position(&t, 1, &nopos, 3, "AIVDM");
    msg_position(&t, 1, &huge, 3, "AIVDM");
    msg_static(&t, &huge);
    msg_position(&t, 1, &wide, 3, "AIVDM");
    msg_static(&t, &wide);
    /* junk */
    addf(&t, "hello world\n!AIVDM,1,1,,A,1,0\n$GPRMC,,*\n\n");
    log = write_log(case_dir("bad"), "bad.nmea", &t);
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f --list", log,
             OWN_LAT, OWN_LON);
    rc = run(args, &out);
    CHECK(rc == 0, "status %d: %s", rc, out);
    n = parse_list(out, l, 8);
    CHECK(n == 3 && find(l, n, good.mmsi) && !find(l, n, nopos.mmsi),
          "%d listed (good, huge, wide): %s", n, out);
    CHECK(strstr(out, "1 bad checksums"), "checksum not counted: %s", out);
    /* the lone first fragment (1), and the reversed pair: its second
     * fragment first (1), then a first fragment never completed (1) */
    CHECK(strstr(out, "3 truncated or out-of-order"),
          "fragments not counted: %s", out);
    CHECK(strstr(out, "1 message types not drawn"), "type 4: %s", out);
    CHECK(strstr(out, "1 positions not available"), "lat 91: %s", out);
    CHECK(strstr(out, "2 absurd dimensions"), "dimensions: %s", out);
    CHECK(strstr(out, "malformed"), "junk not counted: %s", out);
    {   /* one summary warning, not one per line */
        int warnings = 0;
        for (p = out; (p = strstr(p, "warning")); p++)
            warnings++;
        CHECK(warnings == 1, "%d warnings, want one summary", warnings);
    }
    free(out);
    free(t.s);
    free(f.s);
}

/* Garbage: random bytes, and sentences with good checksums around random
 * armoured payloads of every type and length (decoded by gpsd into any
 * values its fields can hold), multi-part or not.  irisrender must read
 * it all, draw a frame and list what it placed, with one summary. */
static void garbage(void)
{
    struct text t = {0};
    char args[1400], *out = NULL, png[800], body[200];
    const char *dir = case_dir("garbage"), *log;
    unsigned long long r = 88172645463325252ULL;
    int i, k, rc;

    for (i = 0; i < 3000; i++) {
        r ^= r << 13;
        r ^= r >> 7;
        r ^= r << 17;
        if (i % 3 == 0) {               /* a line of random bytes */
            for (k = 0; k < (int)(r % 90); k++) {
                unsigned char c = (unsigned char)(r >> (k % 56));
                addf(&t, "%c", c == '\n' || c == 0 ? '!' : c);
            }
            addf(&t, "\n");
        } else {                        /* a well-formed random sentence */
            char pay[100];
            int len = 1 + (int)(r % 80), parts = 1 + (int)((r >> 20) % 3);
            pay[0] = "123579BCDH"[(r >> 8) % 10];
            for (k = 1; k < len; k++) {
                int v = (int)((r >> (k % 50)) & 63) + 48;
                pay[k] = (char)(v > 87 ? v + 8 : v);
            }
            pay[len] = '\0';
            snprintf(body, sizeof body, "AIVDM,%d,%d,%d,A,%s,%d", parts,
                     1 + (int)((r >> 30) % (unsigned)parts),
                     (int)((r >> 40) % 10), pay, (int)((r >> 50) % 6));
            sentence(&t, '!', body);
        }
    }
    log = write_log(dir, "garbage.nmea", &t);
    snprintf(png, sizeof png, "%s/g.png", dir);
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f -s 160x120 "
             "--view both --list -o %s", log, OWN_LAT, OWN_LON, png);
    rc = run(args, &out);
    CHECK(rc == 0, "status %d: %.2000s", rc, out);
    CHECK(test_count_lines(out, "warning") == 1, "one summary: %.2000s", out);
    free(out);
    free(t.s);
}

static void bad_source(void)
{
    char *out = NULL;
    int rc = run("--ais /nonexistent/feed.nmea --own-at 0,0 --list", &out);

    CHECK(rc == 1 && strstr(out, "cannot open"),
          "missing file: status %d: %s", rc, out);
    free(out);
    rc = run("--ais udp:notaport --list -n 1", &out);
    CHECK(rc == 1 && strstr(out, "bad UDP source"),
          "bad port: status %d: %s", rc, out);
    free(out);
    rc = run("--ais - --own-at 95,0 --list", &out);
    CHECK(rc == 2, "--own-at latitude 95: status %d: %s", rc, out);
    free(out);
    {   /* no decoder: a clear error naming it and its package, no list */
        struct text t = {0};
        struct vessel v = {244000901UL, "", 70, 0, 0, 0, 0, 52, 4, 0, 0, 0};
        char cmd[1400];
        const char *log;
        msg_position(&t, 1, &v, 5, "AIVDM");
        log = write_log(case_dir("nodecoder"), "one.nmea", &t);
        snprintf(cmd, sizeof cmd, "IRISRENDER_GPSDECODE=/nonexistent/"
                 "gpsdecode %s/irisrender --ais %s --own-at 52,4 --list",
                 test_env_or("BINDIR", "bin"), log);
        out = NULL;
        rc = test_capture(cmd, &out);
        CHECK(rc == 1 && out && strstr(out, "gpsd-clients") &&
              !strstr(out, "244000901"), "no decoder: status %d: %s", rc,
              out ? out : "");
        free(out);
        free(t.s);
    }
}

/* A UDP feed: irisrender listens on a free local port for 3 s of
 * frames while this sends it the sentences every 100 ms (bounded: the
 * child is killed after 20 s whatever happens). */
static void udp_feed(void)
{
    struct vessel tg = {244000601UL, "UDP TEST", 70, 100, 20, 10, 10,
                        0, 0, 0, 0, 90};
    struct sockaddr_in a;
    socklen_t alen = sizeof a;
    struct text t = {0};
    struct listed l[4];
    int s = socket(AF_INET, SOCK_DGRAM, 0), port, pipefd[2], status = 0, n;
    char portarg[64], own[64], *out = NULL;
    size_t len = 0, cap = 0;
    pid_t pid;
    double start;
    struct timespec ts = {0, 100000000L};

    destination(OWN_LAT, OWN_LON, 4000, 135, &tg.lat, &tg.lon);
    msg_static(&t, &tg);
    msg_position(&t, 1, &tg, 20, "AIVDM");
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    CHECK(s >= 0 && bind(s, (struct sockaddr *)&a, sizeof a) == 0 &&
          getsockname(s, (struct sockaddr *)&a, &alen) == 0, "a free port");
    port = ntohs(a.sin_port);
    close(s);
    snprintf(portarg, sizeof portarg, "udp:127.0.0.1:%d", port);
    snprintf(own, sizeof own, "%.6f,%.6f", OWN_LAT, OWN_LON);
    if (pipe(pipefd) < 0)
        return;
    fflush(NULL);
    if ((pid = fork()) == 0) {
        char prog[600], ships[600];
        dup2(pipefd[1], 1);
        dup2(pipefd[1], 2);
        close(pipefd[0]);
        snprintf(prog, sizeof prog, "%s/irisrender",
                 test_env_or("BINDIR", "bin"));
        snprintf(ships, sizeof ships, "%s/ships",
                 test_env_or("BUILD", "build"));
        execl(prog, prog, "--ships", ships, "--ais", portarg, "--own-at",
              own, "-n", "30", "--fps", "10", "--list", (char *)NULL);
        _exit(127);
    }
    close(pipefd[1]);
    s = socket(AF_INET, SOCK_DGRAM, 0);
    a.sin_port = htons((unsigned short)port);
    start = (double)time(NULL);
    /* one sentence per datagram, as AIS-catcher sends them */
    while (waitpid(pid, &status, WNOHANG) == 0) {
        char *line = t.s, *end;
        while (line && *line) {
            end = strchr(line, '\n');
            sendto(s, line, end ? (size_t)(end - line + 1) : strlen(line), 0,
                   (struct sockaddr *)&a, sizeof a);
            line = end ? end + 1 : NULL;
        }
        nanosleep(&ts, NULL);
        if ((double)time(NULL) - start > 20) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            break;
        }
    }
    close(s);
    for (;;) {
        char *g = igl_grow(out, &cap, len + 4096, 1);
        ssize_t got;
        if (!g)
            break;
        out = g;
        got = read(pipefd[0], out + len, cap - len - 1);
        if (got <= 0)
            break;
        len += (size_t)got;
    }
    close(pipefd[0]);
    if (out)
        out[len] = '\0';
    CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0,
          "irisrender on udp: status %d: %s", status, out ? out : "");
    n = out ? parse_list(out, l, 4) : 0;
    CHECK(n == 1 && !strcmp(l[0].name, "UDP TEST"),
          "%d listed from the UDP feed: %s", n, out ? out : "");
    check_placed(l, n, &tg, OWN_LAT, OWN_LON);
    free(out);
    free(t.s);
}

/* A known arrangement: own ship heading 000; a 300 m tanker dead ahead
 * at 3 km and another on the starboard beam (090) at 3 km, both broadside
 * on; nothing else.  The screen column of each follows from the
 * perspective (fov 40, the eye 20 m up): the centre for the first, off
 * the picture for the one abeam; the column of a third at relative
 * bearing 15 is W/2 + (H/2) tan 15 / tan 20. */
static void picture(void)
{
    struct vessel ahead = {244000701UL, "AHEAD", 80, 150, 150, 25, 25,
                           0, 0, 0, 0, 90};
    struct vessel abeam = {244000702UL, "ABEAM", 80, 150, 150, 25, 25,
                           0, 0, 0, 0, 0};
    struct vessel bow15 = {244000703UL, "BOW15", 80, 150, 150, 25, 25,
                           0, 0, 0, 0, 90};
    struct text t = {0};
    char args[1400], *out = NULL, png[800];
    const char *dir = case_dir("picture"), *log;
    unsigned *img, sky, sea;
    int w, h, rc, x, y, col15, horizon, hits_ahead = 0, hits15 = 0, other = 0;

    destination(OWN_LAT, OWN_LON, 3000, 0, &ahead.lat, &ahead.lon);
    destination(OWN_LAT, OWN_LON, 3000, 90, &abeam.lat, &abeam.lon);
    destination(OWN_LAT, OWN_LON, 3000, 15, &bow15.lat, &bow15.lon);
    msg_static(&t, &ahead);
    msg_static(&t, &abeam);
    msg_static(&t, &bow15);
    msg_position(&t, 1, &ahead, 0, "AIVDM");
    msg_position(&t, 1, &abeam, 0, "AIVDM");
    msg_position(&t, 1, &bow15, 0, "AIVDM");
    log = write_log(dir, "picture.nmea", &t);
    snprintf(png, sizeof png, "%s/view.png", dir);
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f,0 -s 320x240 "
             "--labels off -o %s", log, OWN_LAT, OWN_LON, png);
    rc = run(args, &out);
    CHECK(rc == 0, "status %d: %s", rc, out);
    img = test_read_png(png, &w, &h);
    CHECK(img && w == 320 && h == 240, "the picture");
    if (!img) {
        free(out);
        return;
    }
    /* the sky: the top row; the sea: the bottom row's corner.  The
     * horizon is (nearly) the middle row, the eye's 20 m putting the
     * 100 km sea edge 0.01 degree lower; a ship 3 km off stands a few
     * rows either side of it. */
    sky = img[(size_t)(h - 1) * (size_t)w] & 0xffffff;
    sea = img[0] & 0xffffff;
    horizon = h / 2;
    col15 = (int)lround(w / 2.0 + (h / 2.0) * tan(15 * DEG) /
                        tan(20 * DEG));
    for (y = horizon - 12; y < horizon + 12; y++)
        for (x = 0; x < w; x++) {
            unsigned p = img[(size_t)y * (size_t)w + (size_t)x] & 0xffffff;
            if (p == sky || p == sea)
                continue;
            if (abs(x - w / 2) <= 25)
                hits_ahead++;
            else if (abs(x - col15) <= 25)
                hits15++;
            else
                other++;
        }
    CHECK(hits_ahead > 20, "nothing drawn dead ahead (%d pixels)",
          hits_ahead);
    CHECK(hits15 > 20, "nothing at relative bearing 15, column %d (%d)",
          col15, hits15);
    CHECK(other == 0, "%d pixels at the horizon elsewhere", other);
    free(img);
    free(out);

    /* with labels: the name's pixels in the label colour above the ship */
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f,0 -s 320x240 "
             "-o %s", log, OWN_LAT, OWN_LON, png);
    rc = run(args, &out);
    img = test_read_png(png, &w, &h);
    CHECK(rc == 0 && img, "labelled picture: %s", out);
    if (img) {
        int yellow = 0;
        for (y = horizon; y < h; y++)
            for (x = 0; x < w; x++) {
                unsigned p = img[(size_t)y * (size_t)w + (size_t)x];
                if ((p & 0xff) == 0xff && (p >> 8 & 0xff) == 0xff)
                    yellow++;
            }
        CHECK(yellow > 30, "no label text (%d pixels)", yellow);
    }
    free(img);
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

    next_seq = 0;
    for (tod = 43200; tod <= 43500; tod += 10) {
        int second = (int)fmod(tod, 60);
        gps(t, tod, HB_LAT, HB_LON, 270);
        for (i = 0; i < HB_N; i++) {
            struct vessel v = harbour[i];
            double back = v.sog * 1852.0 / 3600 * (43500 - tod), lat, lon;
            int class_b = v.shiptype == 37 || v.shiptype == 30 ||
                          v.shiptype == 90;
            destination(HB_LAT, HB_LON, harbour_range[i], harbour_bearing[i],
                        &lat, &lon);
            /* where it was at tod: back along its course */
            destination(lat, lon, back, v.cog + 180, &v.lat, &v.lon);
            if (class_b && fmod(tod - 43200, 30) != 0 && tod != 43500)
                continue;
            if (fmod(tod - 43200, 60) == 0) {
                if (!class_b)
                    msg_static(t, &v);
                else if (v.name[0]) {
                    msg_24(t, &v, 0);
                    msg_24(t, &v, 1);
                }
            }
            if (!class_b)
                msg_position(t, i % 3 + 1, &v, second, "AIVDM");
            else if (v.shiptype == 37)
                msg_class_b_ext(t, &v, second);
            else
                msg_class_b(t, &v, second);
        }
    }
}

static void harbour_truth(size_t i, double *lat, double *lon)
{
    destination(HB_LAT, HB_LON, harbour_range[i], harbour_bearing[i], lat,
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
    rc = run(args, &out);
    CHECK(rc == 0, "status %d: %s", rc, out);
    n = parse_list(out, l, 32);
    CHECK(n == (int)HB_N, "%d listed, want %d:\n%s", n, (int)HB_N, out);
    for (i = 0; i < HB_N; i++) {
        struct vessel v = harbour[i];
        harbour_truth(i, &v.lat, &v.lon);
        check_placed(l, n, &v, HB_LAT, HB_LON);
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
    signal(SIGPIPE, SIG_IGN);
    if (system("command -v gpsdecode >/dev/null 2>&1") != 0) {
        /* the decoder is a Debian package of its own (make deps) */
        puts("ok - irisrender --ais # SKIP no gpsdecode (gpsd-clients)");
        return 0;
    }
    TEST_RUN(every_position_type);
    TEST_RUN(static_data);
    TEST_RUN(own_ship_sources);
    TEST_RUN(dead_reckoning);
    TEST_RUN(replay_and_fade);
    TEST_RUN(bad_input);
    TEST_RUN(garbage);
    TEST_RUN(bad_source);
    TEST_RUN(udp_feed);
    TEST_RUN(picture);
    TEST_RUN(harbour_accepted);
    return test_finish();
}
