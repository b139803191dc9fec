/* SPDX-License-Identifier: MIT */
/*
 * test_band_jobs.c - the bands' set-up jobs (bands.h) through their door
 * alone: a job's function runs once for each band its box reaches, in
 * drawing order with the commands recorded around it, on the state and
 * job as they were when recorded, a state named once taken by its name
 * (not compared again); a job whose box misses the window
 * runs nowhere; with one thread nothing is recorded and the caller is
 * told to draw the polygon its own way.
 */
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "bands.h"
#include "context.h"
#include "frame.h"

enum { W = 64, H = 200, BAND = 32 };

/* A job's state: a counter of the function's runs and a colour. */
struct rect_state {
    atomic_int *runs;
    uint32_t rgba;
};

/* A job: the pixels x0..x1, y0..y1 filled. */
struct rect_job {
    int x0, y0, x1, y1;
};

static float channel(uint32_t rgba, int k)
{
    return (float)((rgba >> (8 * k)) & 0xffu) / 255.0f;
}

static void rect_setup(const void *state, const void *job,
                       struct igl_band_out *out)
{
    const struct rect_state *s = state;
    const struct rect_job *j = job;
    /* pixel i spans [256 i, 256 (i + 1)) in 1/256 pixel (raster.h) */
    int32_t X[4] = { j->x0 * 256, (j->x1 + 1) * 256, (j->x1 + 1) * 256,
                     j->x0 * 256 };
    int32_t Y[4] = { j->y0 * 256, j->y0 * 256, (j->y1 + 1) * 256,
                     (j->y1 + 1) * 256 };
    double Z[4] = { 0, 0, 0, 0 };
    float col[4][4];
    struct igl_raster_mode m;
    struct igl_raster_polygon p = { 4, X, Y, Z, (const float (*)[4])col };
    atomic_fetch_add(s->runs, 1);
    memset(&m, 0, sizeof m);
    m.flat = 1;
    m.blend_src = BF_ONE;       /* no blending */
    m.blend_dst = BF_ZERO;
    for (int k = 0; k < 4; k++)
        m.flat_color[k] = channel(s->rgba, k);
    for (int i = 0; i < 4; i++)
        memcpy(col[i], m.flat_color, sizeof col[i]);
    igl_band_out_polygon(out, &m, &p);
}

/* Records the job for the pixels x0..x1, y0..y1 in colour rgba, then
 * spoils the caller's copies of state and job: what was recorded must
 * be what is drawn. */
static int record(atomic_int *runs, uint32_t rgba, int x0, int y0, int x1,
                  int y1)
{
    struct igl_context *c = igl_context();
    struct igl_raster_target t;
    struct rect_state s = { runs, rgba };
    struct rect_job j = { x0, y0, x1, y1 };
    double box[4] = { x0, x1 + 1.0, y0, y1 + 1.0 };
    unsigned long name = 0;     /* new bytes each time */
    int kept;
    if (!igl_frame_target(c, c->cur, &t))
        return -1;
    kept = igl_bands_defer_polygon(c, &t, box, rect_setup, &s, sizeof s,
                                   &name, &j, sizeof j);
    s.rgba = 0xffffffffu;
    j.x0 = j.y0 = 0;
    j.x1 = W - 1;
    j.y1 = H - 1;
    return kept;
}

/* The bands a box of rows y0..y1 reaches (bands.c pads it by 1.25 rows
 * and cuts it to the window). */
static int bands_reached(int y0, int y1)
{
    double lo = y0 - 1.25, hi = y1 + 1.0 + 1.25;
    if (lo < 0)
        lo = 0;
    if (hi > H - 1)
        hi = H - 1;
    return (int)(hi / BAND) - (int)(lo / BAND) + 1;
}

static int inside(int x, int y, int x0, int y0, int x1, int y1)
{
    return x >= x0 && x <= x1 && y >= y0 && y <= y1;
}

static void jobs_run_once_a_band_in_order(void)
{
    atomic_int runs;
    long gid, wrong = 0;
    unsigned long *px = calloc((size_t)W * H, sizeof *px);
    atomic_init(&runs, 0);
    irisgl_set_threads(2);
    gid = fx_window(W, H, 0);
    cpack(0xff000000);
    clear();
    CHECK(igl_bands_defer_open(igl_context()),
          "two threads do not take set-up jobs");
    /* red rows 20..100 (bands 0..3), then blue drawn over part of it */
    CHECK(record(&runs, 0xff0000ffu, 10, 20, 40, 100) == 1,
          "the job was not recorded");
    fx_box(30, 60, 50, 70, 0xffff0000);
    /* green at rows 150..160, then a clear of the window's right half
     * (viewport and scrmask) over part of it */
    CHECK(record(&runs, 0xff00ff00u, 5, 150, 60, 160) == 1,
          "the second job was not recorded");
    scrmask(40, W - 1, 0, H - 1);
    cpack(0xff808080);
    clear();
    scrmask(0, W - 1, 0, H - 1);
    /* a job wholly above the window: recorded as drawn, run nowhere */
    CHECK(record(&runs, 0xffffffffu, 0, H + 40, 10, H + 60) == 1,
          "a job off the window was not taken");
    if (px)
        lrectread(0, 0, W - 1, H - 1, px);
    CHECK(atomic_load(&runs) == bands_reached(20, 100) + bands_reached(150, 160),
          "the jobs ran %d times, not once a band reached (%d)",
          atomic_load(&runs), bands_reached(20, 100) + bands_reached(150, 160));
    for (int y = 0; px && y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned long want = 0xff000000;
            if (inside(x, y, 10, 20, 40, 100))
                want = 0xff0000ff;
            if (inside(x, y, 30, 60, 50, 70))
                want = 0xffff0000;
            if (inside(x, y, 5, 150, 60, 160))
                want = 0xff00ff00;
            if (x >= 40)
                want = 0xff808080;
            wrong += (px[(size_t)y * W + (size_t)x] & 0xffffffffUL) != want;
        }
    CHECK(wrong == 0, "%ld pixels are not what the jobs, the box and the "
          "clear drawn in that order make", wrong);
    winclose(gid);
    free(px);
}

/* Records the job for x0..x1, y0..y1 with state s named *name. */
static int record_named(struct rect_state *s, unsigned long *name, int x0,
                        int y0, int x1, int y1)
{
    struct igl_context *c = igl_context();
    struct igl_raster_target t;
    struct rect_job j = { x0, y0, x1, y1 };
    double box[4] = { x0, x1 + 1.0, y0, y1 + 1.0 };
    if (!igl_frame_target(c, c->cur, &t))
        return -1;
    return igl_bands_defer_polygon(c, &t, box, rect_setup, s, sizeof *s,
                                   name, &j, sizeof j);
}

/* The contract of a state's name: bytes not named yet are named; while
 * the name stays, the bands take the state they named under it without
 * looking at the caller's bytes; a name zeroed makes them look again. */
static void named_state_taken_uncompared(void)
{
    atomic_int runs;
    long gid;
    unsigned long name = 0, first;
    struct rect_state s;
    atomic_init(&runs, 0);
    s.runs = &runs;
    irisgl_set_threads(2);
    gid = fx_window(W, H, 0);
    cpack(0xff000000);
    clear();
    s.rgba = 0xff0000ffu;
    CHECK(record_named(&s, &name, 0, 0, 9, 9) == 1 && name != 0,
          "the first job's state was not named (%lu)", name);
    first = name;
    /* changed without zeroing the name: the named state (red) is drawn */
    s.rgba = 0xff00ff00u;
    CHECK(record_named(&s, &name, 20, 0, 29, 9) == 1 && name == first,
          "the name changed from %lu to %lu", first, name);
    /* zeroed: the bytes are compared, found new, and named anew */
    name = 0;
    CHECK(record_named(&s, &name, 40, 0, 49, 9) == 1 && name != 0 &&
              name != first,
          "new bytes were not named anew (%lu after %lu)", name, first);
    /* zeroed again with the same bytes: found equal to the last, the name
     * is new but the state is the green one */
    name = 0;
    CHECK(record_named(&s, &name, 40, 20, 49, 29) == 1 && name != 0,
          "equal bytes were not named");
    CHECK(fx_pixel(5, 5) == 0xff0000ffu && fx_pixel(25, 5) == 0xff0000ffu,
          "a named state was not taken as named: %08x %08x", fx_pixel(5, 5),
          fx_pixel(25, 5));
    CHECK(fx_pixel(45, 5) == 0xff00ff00u && fx_pixel(45, 25) == 0xff00ff00u,
          "a zeroed name did not make the new bytes count: %08x %08x",
          fx_pixel(45, 5), fx_pixel(45, 25));
    winclose(gid);
}

static void one_thread_takes_no_jobs(void)
{
    atomic_int runs;
    long gid;
    atomic_init(&runs, 0);
    irisgl_set_threads(1);
    gid = fx_window(W, H, 0);
    cpack(0xff000000);
    clear();
    CHECK(!igl_bands_defer_open(igl_context()),
          "one thread says it takes set-up jobs");
    CHECK(record(&runs, 0xff0000ffu, 10, 20, 40, 100) == 0,
          "one thread recorded a job");
    CHECK(fx_pixel(20, 50) == 0xff000000u && atomic_load(&runs) == 0,
          "a job refused was drawn anyway (pixel %08x, %d runs)",
          fx_pixel(20, 50), atomic_load(&runs));
    winclose(gid);
    irisgl_set_threads(2);
}

int main(void)
{
    setenv("IRISGL_QUIET", "1", 1);
    TEST_RUN(jobs_run_once_a_band_in_order);
    TEST_RUN(named_state_taken_uncompared);
    TEST_RUN(one_thread_takes_no_jobs);
    return test_finish();
}
