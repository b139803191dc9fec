/* SPDX-License-Identifier: MIT */
/*
 * ais_help.h - what the test_ais_* programs share: the ITU-R M.1371 bit
 * writer, NMEA 0183 armouring and the message encoders, the geodesy of
 * the independent calculation, and running irisrender --ais --list.
 */
#ifndef TEST_AIS_HELP_H
#define TEST_AIS_HELP_H

#include <stddef.h>

#include "glfix.h"
#include "harness.h"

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
void at_put(struct bits *w, long long value, int width);

/* M.1371 6-bit text: '@' (0) .. '_' (31), ' ' (32) .. '?' (63). */
void at_put_text(struct bits *w, const char *s, int chars);

/* Longitude and latitude in 1/10000 minute, two's complement. */
void at_put_lonlat(struct bits *w, double lon, double lat);

void at_armour(const struct bits *w, char *out, int *fill);

unsigned at_checksum(const char *body);

/* Appends to a growing text buffer. */
struct text {
    char *s;
    size_t n, cap;
};

void at_addf(struct text *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* One NMEA sentence from its body (between '$'/'!' and '*'). */
void at_sentence(struct text *t, char start, const char *body);

extern int at_next_seq;

void at_emit(struct text *t, const struct bits *w, const char *talker);

/* ---- the messages ----------------------------------------------------- */

struct vessel {
    unsigned long mmsi;
    const char *name;
    int shiptype;
    int bow, stern, port, starboard;
    double lat, lon;
    double sog, cog, heading;   /* knots, degrees; heading < 0: 511 */
};

int at_heading_field(double h);

/* Every message starts with its type, the repeat indicator and the MMSI. */
void at_put_header(struct bits *w, int type, unsigned long mmsi);

/* The run of fields types 1-3, 18 and 19 share: speed over ground
 * (0.1 kn), position accuracy, longitude, latitude, course over ground
 * (0.1 degree), true heading (511: not available), UTC second. */
void at_put_motion(struct bits *w, const struct vessel *v, int accuracy,
                   int second);

/* Metres from the position's reference point to bow, stern, port and
 * starboard (types 5, 19 and 24 B). */
void at_put_dimensions(struct bits *w, const struct vessel *v);

/* Types 1, 2, 3: the class A position report (M.1371 table 45). */
void at_msg_position(struct text *t, int type, const struct vessel *v,
                     int second, const char *talker);

/* Type 5: static and voyage data, two fragments (table 49). */
void at_msg_static(struct text *t, const struct vessel *v);

/* NMEA ddmm.mmmm,N / dddmm.mmmm,E */
void at_fmt_lat(char *buf, size_t n, double lat);

void at_fmt_lon(char *buf, size_t n, double lon);

/* $GPRMC, $GPGGA and $HEHDT for the receiver at second tod of the day. */
void at_gps(struct text *t, double tod, double lat, double lon,
            double heading);

/* ====================================================================== */
/* The independent calculation                                            */
/* ====================================================================== */

/* Great-circle distance (haversine) and initial true bearing on a sphere
 * of the mean earth radius. */
void at_great_circle(double lat1, double lon1, double lat2, double lon2,
                     double *range, double *bearing);

/* A point range metres from (lat, lon) on bearing b (sphere). */
void at_destination(double lat, double lon, double range, double b,
                    double *lat2, double *lon2);

/* ====================================================================== */
/* Running irisrender                                                     */
/* ====================================================================== */

const char *at_case_dir(const char *name);

const char *at_write_log(const char *dir, const char *name,
                         const struct text *t);

int at_run(const char *args, char **out);

struct listed {
    unsigned long mmsi;
    char name[32], type[16];
    double range, bearing;
};

/* The --list lines of out (the lines with four tabs). */
int at_parse_list(const char *out, struct listed *l, int max);

const struct listed *at_find(const struct listed *l, int n,
                             unsigned long mmsi);

double at_angle_diff(double a, double b);

/* Checks one vessel's --list line against the great circle from own. */
void at_check_placed(const struct listed *l, int n,
                     const struct vessel *v, double lat0, double lon0);

/* Own ship for most cases: off Hoek van Holland. */
#define OWN_LAT 51.9800

#define OWN_LON 4.0800

/* The sentences are decoded by gpsdecode, a Debian package of its own
 * (make deps): without it the program prints one skip line for what and
 * runs no case.  Also ignores SIGPIPE (a renderer that ends early). */
int at_have_gpsdecode(const char *what);

#endif
