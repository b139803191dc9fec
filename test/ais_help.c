/* SPDX-License-Identifier: MIT */
/*
 * ais_help.c - see ais_help.h.
 */
#include "ais_help.h"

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

/* The low width bits of value (width <= 64), most significant first. */
void at_put(struct bits *w, long long value, int width)
{
    int i;

    for (i = width - 1; i >= 0; i--)
        w->v[w->n++] = (unsigned char)((unsigned long long)value >> i & 1);
}

/* M.1371 6-bit text: '@' (0) .. '_' (31), ' ' (32) .. '?' (63). */
void at_put_text(struct bits *w, const char *s, int chars)
{
    int i;

    for (i = 0; i < chars; i++) {
        int c = i < (int)strlen(s) ? (unsigned char)s[i] : '@';
        at_put(w, c >= 64 ? c - 64 : c, 6);
    }
}

/* Longitude and latitude in 1/10000 minute, two's complement. */
void at_put_lonlat(struct bits *w, double lon, double lat)
{
    at_put(w, (long long)llround(lon * 600000) & 0xfffffff, 28);
    at_put(w, (long long)llround(lat * 600000) & 0x7ffffff, 27);
}

void at_armour(const struct bits *w, char *out, int *fill)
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

unsigned at_checksum(const char *body)
{
    unsigned x = 0;

    while (*body)
        x ^= (unsigned char)*body++;
    return x;
}
void at_addf(struct text *t, const char *fmt, ...)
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
void at_sentence(struct text *t, char start, const char *body)
{
    at_addf(t, "%c%s*%02X\r\n", start, body, at_checksum(body));
}

/* The message in as many !AIVDM (or !AIVDO) fragments as 60 payload
 * characters each need; seq is the multi-part sequential id. */
int at_next_seq;
void at_emit(struct text *t, const struct bits *w, const char *talker)
{
    char pay[100], body[160];
    int fill, len, parts, i, seq = at_next_seq++ % 10;

    at_armour(w, pay, &fill);
    len = (int)strlen(pay);
    parts = (len + 59) / 60;
    for (i = 0; i < parts; i++) {
        int n = len - i * 60 < 60 ? len - i * 60 : 60;
        char seqs[4] = "";
        if (parts > 1)
            snprintf(seqs, sizeof seqs, "%d", seq);
        snprintf(body, sizeof body, "%s,%d,%d,%s,A,%.*s,%d", talker, parts,
                 i + 1, seqs, n, pay + i * 60, i == parts - 1 ? fill : 0);
        at_sentence(t, '!', body);
    }
}

int at_heading_field(double h)
{
    return h < 0 ? 511 : (int)lround(h) % 360;
}

/* Every message starts with its type, the repeat indicator and the MMSI. */
void at_put_header(struct bits *w, int type, unsigned long mmsi)
{
    at_put(w, type, 6);
    at_put(w, 0, 2);
    at_put(w, (long long)mmsi, 30);
}

/* The run of fields types 1-3, 18 and 19 share: speed over ground
 * (0.1 kn), position accuracy, longitude, latitude, course over ground
 * (0.1 degree), true heading (511: not available), UTC second. */
void at_put_motion(struct bits *w, const struct vessel *v, int accuracy,
                   int second)
{
    at_put(w, (long long)lround(v->sog * 10), 10);
    at_put(w, accuracy, 1);
    at_put_lonlat(w, v->lon, v->lat);
    at_put(w, (long long)lround(v->cog * 10) % 3600, 12);
    at_put(w, at_heading_field(v->heading), 9);
    at_put(w, second, 6);
}

/* Metres from the position's reference point to bow, stern, port and
 * starboard (types 5, 19 and 24 B). */
void at_put_dimensions(struct bits *w, const struct vessel *v)
{
    at_put(w, v->bow, 9);
    at_put(w, v->stern, 9);
    at_put(w, v->port, 6);
    at_put(w, v->starboard, 6);
}

/* Types 1, 2, 3: the class A position report (M.1371 table 45). */
void at_msg_position(struct text *t, int type, const struct vessel *v,
                     int second, const char *talker)
{
    struct bits w = {.n = 0};

    at_put_header(&w, type, v->mmsi);
    at_put(&w, 0, 4);                      /* under way using engine */
    at_put(&w, -128, 8);                   /* rate of turn: not available */
    at_put_motion(&w, v, 1, second);
    at_put(&w, 0, 2);
    at_put(&w, 0, 3);
    at_put(&w, 0, 1);
    at_put(&w, 0, 19);
    at_emit(t, &w, talker);
}

/* Type 5: static and voyage data, two fragments (table 49). */
void at_msg_static(struct text *t, const struct vessel *v)
{
    struct bits w = {.n = 0};

    at_put_header(&w, 5, v->mmsi);
    at_put(&w, 0, 2);
    at_put(&w, 9000000 + (long long)(v->mmsi % 999999), 30);   /* IMO */
    at_put_text(&w, "PA1234", 7);
    at_put_text(&w, v->name, 20);
    at_put(&w, v->shiptype, 8);
    at_put_dimensions(&w, v);
    at_put(&w, 1, 4);
    at_put(&w, 12, 4);
    at_put(&w, 22, 5);
    at_put(&w, 12, 5);
    at_put(&w, 30, 6);
    at_put(&w, 85, 8);
    at_put_text(&w, "ROTTERDAM", 20);
    at_put(&w, 0, 1);
    at_put(&w, 0, 1);
    at_emit(t, &w, "AIVDM");
}

/* NMEA ddmm.mmmm,N / dddmm.mmmm,E */
void at_fmt_lat(char *buf, size_t n, double lat)
{
    double a = fabs(lat), d = floor(a);
    snprintf(buf, n, "%02.0f%07.4f,%c", d, (a - d) * 60, lat < 0 ? 'S' : 'N');
}

void at_fmt_lon(char *buf, size_t n, double lon)
{
    double a = fabs(lon), d = floor(a);
    snprintf(buf, n, "%03.0f%07.4f,%c", d, (a - d) * 60, lon < 0 ? 'W' : 'E');
}

/* $GPRMC, $GPGGA and $HEHDT for the receiver at second tod of the day. */
void at_gps(struct text *t, double tod, double lat, double lon,
            double heading)
{
    char body[200], la[32], lo[32], hms[16];
    int h = (int)(tod / 3600), m = (int)fmod(tod / 60, 60);
    double s = fmod(tod, 60);

    snprintf(hms, sizeof hms, "%02d%02d%05.2f", h, m, s);
    at_fmt_lat(la, sizeof la, lat);
    at_fmt_lon(lo, sizeof lo, lon);
    snprintf(body, sizeof body, "GPRMC,%s,A,%s,%s,0.0,%.1f,221226,,,A", hms,
             la, lo, heading);
    at_sentence(t, '$', body);
    snprintf(body, sizeof body, "GPGGA,%s,%s,%s,1,09,0.9,5.0,M,47.0,M,,",
             hms, la, lo);
    at_sentence(t, '$', body);
    snprintf(body, sizeof body, "HEHDT,%.1f,T", heading);
    at_sentence(t, '$', body);
}

/* ====================================================================== */
/* The independent calculation                                            */
/* ====================================================================== */

/* Great-circle distance (haversine) and initial true bearing on a sphere
 * of the mean earth radius. */
void at_great_circle(double lat1, double lon1, double lat2, double lon2,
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
void at_destination(double lat, double lon, double range, double b,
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

const char *at_case_dir(const char *name)
{
    return test_case_dir("ais", name);
}

const char *at_write_log(const char *dir, const char *name,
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

int at_run(const char *args, char **out)
{
    return test_irisrender(args, out);
}

/* The --list lines of out (the lines with four tabs). */
int at_parse_list(const char *out, struct listed *l, int max)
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

const struct listed *at_find(const struct listed *l, int n,
                             unsigned long mmsi)
{
    int i;

    for (i = 0; i < n; i++)
        if (l[i].mmsi == mmsi)
            return &l[i];
    return NULL;
}

double at_angle_diff(double a, double b)
{
    double d = fmod(a - b + 540, 360) - 180;
    return fabs(d);
}

/* Checks one vessel's --list line against the great circle from own. */
void at_check_placed(const struct listed *l, int n,
                     const struct vessel *v, double lat0, double lon0)
{
    const struct listed *got = at_find(l, n, v->mmsi);
    double range, bearing;

    at_great_circle(lat0, lon0, v->lat, v->lon, &range, &bearing);
    CHECK(got, "%09lu not listed", v->mmsi);
    if (!got)
        return;
    CHECK(fabs(got->range - range) <= 0.01 * range,
          "%09lu: range %.1f, great circle %.1f (over 1%%)", v->mmsi,
          got->range, range);
    CHECK(at_angle_diff(got->bearing, bearing) <= 0.5,
          "%09lu: bearing %.2f, great circle %.2f (over 0.5 deg)", v->mmsi,
          got->bearing, bearing);
}

/* The sentences are decoded by gpsdecode, a Debian package of its own
 * (make deps): without it the program prints one skip line for what and
 * runs no case.  Also ignores SIGPIPE (a renderer that ends early). */
int at_have_gpsdecode(const char *what)
{
    signal(SIGPIPE, SIG_IGN);
    if (system("command -v gpsdecode >/dev/null 2>&1") != 0) {
        printf("ok - %s # SKIP no gpsdecode (gpsd-clients)\n", what);
        return 0;
    }
    return 1;
}
