/* SPDX-License-Identifier: MIT */
/*
 * test_ais_feeds.c - irisrender --ais (docs/ais.md), run as a user runs it, on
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
 * This program: replay and fading, bad input, garbage, an unopenable
 * source, a UDP feed and the picture.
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
    const char *dir = at_case_dir("replay"), *log;
    char args[1400], png[800], *out = NULL;
    int rc, n0, n1, n_end;

    at_destination(OWN_LAT, OWN_LON, 1500, 0, &late.lat, &late.lon);
    at_destination(OWN_LAT, OWN_LON, 1500, 10, &early.lat, &early.lon);
    at_gps(&t, 43200, OWN_LAT, OWN_LON, 0);
    at_msg_position(&t, 1, &early, 10, "AIVDM");
    at_gps(&t, 43260, OWN_LAT, OWN_LON, 0);
    at_gps(&t, 43290, OWN_LAT, OWN_LON, 0);
    at_msg_position(&t, 1, &late, 30, "AIVDM");
    at_gps(&t, 43320, OWN_LAT, OWN_LON, 0);
    log = at_write_log(dir, "replay.nmea", &t);
    snprintf(png, sizeof png, "%s/f_%%d.png", dir);
    snprintf(args, sizeof args, "--ais %s -s 320x240 -n 2 --fps 1 "
             "--speed 60 -o %s", log, png);
    rc = at_run(args, &out);
    CHECK(rc == 0, "status %d: %s", rc, out);
    free(out);
    snprintf(png, sizeof png, "%s/f_0.png", dir);
    n0 = label_pixels(png);
    snprintf(png, sizeof png, "%s/f_1.png", dir);
    n1 = label_pixels(png);
    snprintf(png, sizeof png, "%s/end.png", dir);
    snprintf(args, sizeof args, "--ais %s -s 320x240 -o %s", log, png);
    rc = at_run(args, &out);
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
    rc = at_run(args, &out);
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

    at_destination(OWN_LAT, OWN_LON, 2000, 45, &good.lat, &good.lon);
    at_destination(OWN_LAT, OWN_LON, 2500, 45, &huge.lat, &huge.lon);
    at_destination(OWN_LAT, OWN_LON, 2600, 45, &wide.lat, &wide.lon);
    at_msg_position(&t, 1, &good, 1, "AIVDM");
    /* a bad checksum: a good sentence with its checksum changed */
    at_msg_position(&f, 1, &good, 2, "AIVDM");
    p = strchr(f.s, '*');
    p[2] = p[2] == '0' ? '1' : '0';
    at_addf(&t, "%s", f.s);
    /* truncated: the first fragment of a type 5 alone */
    f.n = 0;
    at_msg_static(&f, &huge);
    *strchr(f.s, '\n') = '\0';
    at_addf(&t, "%s\n", f.s);
    /* out of order: its two fragments the wrong way round */
    f.n = 0;
    at_msg_static(&f, &huge);
    p = strchr(f.s, '\n') + 1;
    at_addf(&t, "%s", p);
    *p = '\0';
    at_addf(&t, "%s", f.s);
    /* an unknown type (4, a base station), position not available,
     * absurd dimensions (1022 m long; wider than long) */
    at_put(&w, 4, 6);
    at_put(&w, 0, 2);
    at_put(&w, 2440005, 30);
    for (n = 0; n < 5; n++)             /* the rest of its 168 bits */
        at_put(&w, 0, 26);
    at_emit(&t, &w, "AIVDM");
    at_msg_position(&t, 1, &nopos, 3, "AIVDM");
    at_msg_position(&t, 1, &huge, 3, "AIVDM");
    at_msg_static(&t, &huge);
    at_msg_position(&t, 1, &wide, 3, "AIVDM");
    at_msg_static(&t, &wide);
    /* junk */
    at_addf(&t, "hello world\n!AIVDM,1,1,,A,1,0\n$GPRMC,,*\n\n");
    log = at_write_log(at_case_dir("bad"), "bad.nmea", &t);
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f --list", log,
             OWN_LAT, OWN_LON);
    rc = at_run(args, &out);
    CHECK(rc == 0, "status %d: %s", rc, out);
    n = at_parse_list(out, l, 8);
    CHECK(n == 3 && at_find(l, n, good.mmsi) && !at_find(l, n, nopos.mmsi),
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
    const char *dir = at_case_dir("garbage"), *log;
    unsigned long long r = 88172645463325252ULL;
    int i, k, rc;

    for (i = 0; i < 3000; i++) {
        r ^= r << 13;
        r ^= r >> 7;
        r ^= r << 17;
        if (i % 3 == 0) {               /* a line of random bytes */
            for (k = 0; k < (int)(r % 90); k++) {
                unsigned char c = (unsigned char)(r >> (k % 56));
                at_addf(&t, "%c", c == '\n' || c == 0 ? '!' : c);
            }
            at_addf(&t, "\n");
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
            at_sentence(&t, '!', body);
        }
    }
    log = at_write_log(dir, "garbage.nmea", &t);
    snprintf(png, sizeof png, "%s/g.png", dir);
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f -s 160x120 "
             "--view both --list -o %s", log, OWN_LAT, OWN_LON, png);
    rc = at_run(args, &out);
    CHECK(rc == 0, "status %d: %.2000s", rc, out);
    CHECK(test_count_lines(out, "warning") == 1, "one summary: %.2000s", out);
    free(out);
    free(t.s);
}

static void bad_source(void)
{
    char *out = NULL;
    int rc = at_run("--ais /nonexistent/feed.nmea --own-at 0,0 --list", &out);

    CHECK(rc == 1 && strstr(out, "cannot open"),
          "missing file: status %d: %s", rc, out);
    free(out);
    rc = at_run("--ais udp:notaport --list -n 1", &out);
    CHECK(rc == 1 && strstr(out, "bad UDP source"),
          "bad port: status %d: %s", rc, out);
    free(out);
    rc = at_run("--ais - --own-at 95,0 --list", &out);
    CHECK(rc == 2, "--own-at latitude 95: status %d: %s", rc, out);
    free(out);
    {   /* no decoder: a clear error naming it and its package, no list */
        struct text t = {0};
        struct vessel v = {244000901UL, "", 70, 0, 0, 0, 0, 52, 4, 0, 0, 0};
        char cmd[1400];
        const char *log;
        at_msg_position(&t, 1, &v, 5, "AIVDM");
        log = at_write_log(at_case_dir("nodecoder"), "one.nmea", &t);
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

    at_destination(OWN_LAT, OWN_LON, 4000, 135, &tg.lat, &tg.lon);
    at_msg_static(&t, &tg);
    at_msg_position(&t, 1, &tg, 20, "AIVDM");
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
    n = out ? at_parse_list(out, l, 4) : 0;
    CHECK(n == 1 && !strcmp(l[0].name, "UDP TEST"),
          "%d listed from the UDP feed: %s", n, out ? out : "");
    at_check_placed(l, n, &tg, OWN_LAT, OWN_LON);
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
    const char *dir = at_case_dir("picture"), *log;
    unsigned *img, sky, sea;
    int w, h, rc, x, y, col15, horizon, hits_ahead = 0, hits15 = 0, other = 0;

    at_destination(OWN_LAT, OWN_LON, 3000, 0, &ahead.lat, &ahead.lon);
    at_destination(OWN_LAT, OWN_LON, 3000, 90, &abeam.lat, &abeam.lon);
    at_destination(OWN_LAT, OWN_LON, 3000, 15, &bow15.lat, &bow15.lon);
    at_msg_static(&t, &ahead);
    at_msg_static(&t, &abeam);
    at_msg_static(&t, &bow15);
    at_msg_position(&t, 1, &ahead, 0, "AIVDM");
    at_msg_position(&t, 1, &abeam, 0, "AIVDM");
    at_msg_position(&t, 1, &bow15, 0, "AIVDM");
    log = at_write_log(dir, "picture.nmea", &t);
    snprintf(png, sizeof png, "%s/view.png", dir);
    snprintf(args, sizeof args, "--ais %s --own-at %.6f,%.6f,0 -s 320x240 "
             "--labels off -o %s", log, OWN_LAT, OWN_LON, png);
    rc = at_run(args, &out);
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
    rc = at_run(args, &out);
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
int main(void)
{
    if (!at_have_gpsdecode("irisrender --ais feeds"))
        return 0;
    TEST_RUN(replay_and_fade);
    TEST_RUN(bad_input);
    TEST_RUN(garbage);
    TEST_RUN(bad_source);
    TEST_RUN(udp_feed);
    TEST_RUN(picture);
    return test_finish();
}
