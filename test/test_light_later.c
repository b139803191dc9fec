/* SPDX-License-Identifier: MIT */
/*
 * test_light_later.c - lighting left for the drawing threads (light.h,
 * "lighting left for later"; docs/design.md, "The vertex path on the
 * drawing threads").  With two threads a bgnpolygon polygon's lit
 * vertices keep their normals and are lit when the polygon is drawn;
 * with one they are lit at once.  A binding, a definition, an lmcolor
 * colour or a new ModelView between two vertices, or after the last,
 * must not reach the vertices made before it: those are lit from the
 * setups and the normal matrix they were made under.  Colours are the thesis's equation worked here by hand:
 * a white infinite light on the z axis, no ambient light, so a vertex
 * with unit normal N takes Cmd * max(N.z, 0).  The vertices are read in
 * the window's assembly (white box), the pixels in the window.
 */
#include "glfix.h"
#include "harness.h"
#include "irisgl.h"

#include <math.h>
#include <stdlib.h>

#include "context.h"
#include "light_help.h"

static const float m1[3] = { 0.8f, 0.4f, 0.2f };
static const float m2[3] = { 0.2f, 0.6f, 0.9f };

/* The open polygon's assembly in the current window. */
static const struct igl_assembly *assembly(void)
{
    return &igl_context()->cur->st.as;
}

/* A 32x32 lit window at threads threads, material k1 (Cmd m1) bound and
 * k2 (Cmd m2) defined, lit by the light above. */
static long lit_window(int threads, short *k1, short *k2)
{
    long gid;
    short light;
    irisgl_set_threads(threads);
    gid = lt_lit_window();
    *k1 = BARE_MATERIAL(DIFFUSE, m1[0], m1[1], m1[2]);
    *k2 = BARE_MATERIAL(DIFFUSE, m2[0], m2[1], m2[2]);
    light = LIGHT_DEF(LCOLOR, 1, 1, 1, AMBIENT, 0, 0, 0, POSITION, 0, 0, 1, 0);
    lt_bind(*k1, DARK_LMODEL(), light);
    return gid;
}

/* A vertex with a normal of its own (n3f before v3f), so that it is lit
 * or left unlit when it comes, not when the polygon closes. */
static void nvtx(double x, double y, double nx, double ny, double nz)
{
    lt_nrm(nx, ny, nz);
    fx_vtx3(x, y, 0);
}

/* The square -2..2 (pixels 8..23), counter-clockwise, a normal (0, ny,
 * nz) a vertex. */
static void square_with_normals(double ny, double nz)
{
    nvtx(-2, -2, 0, ny, nz);
    nvtx(2, -2, 0, ny, nz);
    nvtx(2, 2, 0, ny, nz);
    nvtx(-2, 2, 0, ny, nz);
}

static int near3(const float *a, const float *b, double scale)
{
    for (int k = 0; k < 3; k++)
        if (fabs(a[k] - b[k] * scale) > 1e-6)
            return 0;
    return 1;
}

/* Vertex i of the open polygon was lit with Cmd m times scale. */
#define CHECK_LIT(i, m, scale)                                             \
    do {                                                                  \
        const struct igl_vertex *v_ = &assembly()->verts[i];              \
        CHECK(v_->light == IGL_VERTEX_LIT &&                              \
              near3(v_->front, (m), (scale)),                             \
              "vertex %d: state %d, colour %g %g %g", (i), (int)v_->light, \
              v_->front[0], v_->front[1], v_->front[2]);                  \
    } while (0)

/* After two vertices, a change, and a third: the two were lit then with
 * Cmd m times scale, the third waits. */
static void check_lit_before_change(const float *m, double scale)
{
    CHECK_LIT(0, m, scale);
    CHECK_LIT(1, m, scale);
    CHECK(assembly()->verts[2].light == IGL_VERTEX_UNLIT,
          "vertex 2: state %d", (int)assembly()->verts[2].light);
}

/* Pixel (x, y) is colour a + (b - a) * t, each channel. */
static void check_mix(int x, int y, const float *a, const float *b,
                      double t)
{
    CHECK_RGB(fx_pixel(x, y), a[0] + (b[0] - a[0]) * t,
              a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t);
}

static void unlit_until_drawn(void)
{
    short k1, k2;
    long gid = lit_window(2, &k1, &k2);
    const struct igl_assembly *as;
    float n[3] = { 0, 0.6f, 0.8f };
    bgnpolygon();
    square_with_normals(0.6, 0.8);
    as = assembly();
    CHECK(as->light_later && as->unlit == 4, "light_later %d, unlit %ld",
          as->light_later, as->unlit);
    for (int i = 0; i < 4 && i < as->count; i++) {
        const struct igl_vertex *v = &as->verts[i];
        CHECK(v->light == IGL_VERTEX_UNLIT && near3(v->normal, n, 1.0),
              "vertex %d: state %d, normal %g %g %g", i, (int)v->light,
              v->normal[0], v->normal[1], v->normal[2]);
    }
    endpolygon();
    CHECK_RGB(lt_centre(), 0.8 * m1[0], 0.8 * m1[1], 0.8 * m1[2]);
    winclose(gid);

    /* one thread: lit as they come */
    gid = lit_window(1, &k1, &k2);
    bgnpolygon();
    square_with_normals(0.6, 0.8);
    CHECK(!assembly()->light_later && assembly()->unlit == 0,
          "one thread: light_later %d, unlit %ld", assembly()->light_later,
          assembly()->unlit);
    for (int i = 0; i < 4; i++)
        CHECK_LIT(i, m1, 0.8);
    endpolygon();
    CHECK_RGB(lt_centre(), 0.8 * m1[0], 0.8 * m1[1], 0.8 * m1[2]);
    winclose(gid);
}

/* lmbind(MATERIAL) between vertices: the two before it are lit with the
 * first material as soon as the next vertex comes, the rest wait. */
static void binding_between_vertices(void)
{
    short k1, k2;
    long gid = lit_window(2, &k1, &k2);
    bgnpolygon();
    nvtx(-2, -2, 0, 0, 1);
    nvtx(2, -2, 0, 0, 1);
    lmbind(MATERIAL, k2);
    nvtx(2, 2, 0, 0, 1);
    check_lit_before_change(m1, 1.0);
    CHECK(assembly()->unlit == 1, "unlit %ld", assembly()->unlit);
    nvtx(-2, 2, 0, 0, 1);
    endpolygon();
    /* bottom row near m1, top row near m2 (Gouraud along y) */
    check_mix(16, 8, m1, m2, 0.5 / 16);
    check_mix(16, 23, m2, m1, 0.5 / 16);
    winclose(gid);
}

/* A binding after the last vertex reaches none of them: the square is
 * the first material's, the next one the second's.  But vertices
 * without a normal of their own after the first are lit when the
 * polygon closes (primitive.c: the normal may still follow them), so
 * with the second material, at one thread as at two. */
static void binding_after_last_vertex(void)
{
    for (int threads = 1; threads <= 2; threads++) {
        short k1, k2;
        long gid = lit_window(threads, &k1, &k2);
        bgnpolygon();
        square_with_normals(0, 1);
        lmbind(MATERIAL, k2);
        endpolygon();
        CHECK_RGB(lt_centre(), m1[0], m1[1], m1[2]);
        lt_square(0, 0, 1);
        CHECK_RGB(lt_centre(), m2[0], m2[1], m2[2]);

        lmbind(MATERIAL, k1);
        lt_nrm(0, 0, 1);
        bgnpolygon();
        lt_square_vertices(0);
        lmbind(MATERIAL, k2);
        endpolygon();
        /* (2, 2) and its neighbours are the second's; (-2, -2) the
         * first's: red 0.8 against 0.2 */
        CHECK_RGB(fx_pixel(23, 23), m2[0], m2[1], m2[2]);
        CHECK((fx_pixel(8, 8) & 0xff) > 0.7 * 255, "%d threads: (8, 8) is "
              "0x%08x, not near the first material", threads,
              fx_pixel(8, 8));
        winclose(gid);
    }
}

/* lmdef of the bound material between vertices: the same. */
static void definition_between_vertices(void)
{
    short k1, k2;
    long gid = lit_window(2, &k1, &k2);
    float props[] = { DIFFUSE, m2[0], m2[1], m2[2], LMNULL };
    bgnpolygon();
    nvtx(-2, -2, 0, 0, 1);
    lmdef(DEFMATERIAL, k1, 0, props);
    nvtx(2, -2, 0, 0, 1);
    CHECK_LIT(0, m1, 1.0);
    nvtx(2, 2, 0, 0, 1);
    nvtx(-2, 2, 0, 0, 1);
    endpolygon();
    /* vertex (-2, -2) the old definition's, the others the new one's */
    CHECK_RGB(fx_pixel(23, 23), m2[0], m2[1], m2[2]);
    CHECK((fx_pixel(8, 8) & 0xff) > 0.7 * 255, "(8, 8) is 0x%08x, not near "
          "the old definition", fx_pixel(8, 8));
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), m2[0], m2[1], m2[2]);
    winclose(gid);
}

/* A ModelView that scales z by 2 between vertices: the square stays,
 * but normal (0, 0.6, 0.8) goes to (0, 0.6, 0.4) / |.| in eye space, so
 * N.z is 0.8 for the two vertices before and 0.4 / sqrt(0.52) after. */
static void matrix_between_vertices(void)
{
    short k1, k2;
    long gid = lit_window(2, &k1, &k2);
    double after = 0.4 / sqrt(0.52);
    bgnpolygon();
    nvtx(-2, -2, 0, 0.6, 0.8);
    nvtx(2, -2, 0, 0.6, 0.8);
    scale(1, 1, 2);
    nvtx(2, 2, 0, 0.6, 0.8);
    check_lit_before_change(m1, 0.8);
    nvtx(-2, 2, 0, 0.6, 0.8);
    endpolygon();
    {
        const float top[3] = { (float)(m1[0] * after),
                               (float)(m1[1] * after),
                               (float)(m1[2] * after) };
        const float bottom[3] = { 0.8f * m1[0], 0.8f * m1[1], 0.8f * m1[2] };
        check_mix(16, 23, top, bottom, 0.5 / 16);
    }
    /* the next square: all after */
    bgnpolygon();
    square_with_normals(0.6, 0.8);
    endpolygon();
    CHECK_RGB(lt_centre(), m1[0] * after, m1[1] * after, m1[2] * after);
    winclose(gid);
}

/* lmcolor(LMC_DIFFUSE): each colour between vertices is the diffuse of
 * the vertices after it (lmcolor(3G)), not of those before. */
static void lmcolor_between_vertices(void)
{
    short k1, k2;
    long gid = lit_window(2, &k1, &k2);
    lmcolor(LMC_DIFFUSE);
    bgnpolygon();
    c3f(m2);
    nvtx(-2, -2, 0, 0, 1);
    nvtx(2, -2, 0, 0, 1);
    c3f(m1);
    nvtx(2, 2, 0, 0, 1);
    check_lit_before_change(m2, 1.0);
    nvtx(-2, 2, 0, 0, 1);
    endpolygon();
    check_mix(16, 23, m1, m2, 0.5 / 16);
    lmcolor(LMC_COLOR);
    winclose(gid);
}

/* Two-sided lighting on the threads: a clockwise square shows its back,
 * lit with BACKMATERIAL and the reversed normal; a local light, whose
 * lighting reads the eye points, lights a flat square as its last
 * vertex (attenuation 1/(1 + d)). */
static void back_faces_and_local_lights(void)
{
    short k1, k2, twoside, local;
    long gid = lit_window(2, &k1, &k2);
    twoside = LMODEL_DEF(AMBIENT, 0, 0, 0, TWOSIDE, 1);
    lmbind(LMODEL, twoside);
    lmbind(BACKMATERIAL, k2);
    bgnpolygon();
    nvtx(-2, -2, 0, 0, -1);
    nvtx(-2, 2, 0, 0, -1);
    nvtx(2, 2, 0, 0, -1);
    nvtx(2, -2, 0, 0, -1);
    CHECK(assembly()->unlit == 4, "two-sided: unlit %ld", assembly()->unlit);
    endpolygon();
    CHECK_RGB(lt_centre(), m2[0], m2[1], m2[2]);

    /* a local light 3 units above the last vertex (2, -2, 0) */
    local = LIGHT_DEF(LCOLOR, 1, 1, 1, AMBIENT, 0, 0, 0, POSITION, 2, -2, 3, 1);
    lmbind(LMODEL, LMODEL_DEF(AMBIENT, 0, 0, 0, ATTENUATION, 1, 1));
    lmbind(LIGHT0, local);
    shademodel(FLAT);
    bgnpolygon();
    square_with_normals(0, 1);
    nvtx(2, -2, 0, 0, 1);
    CHECK(assembly()->unlit == 5, "local light: unlit %ld",
          assembly()->unlit);
    endpolygon();
    CHECK_RGB(lt_centre(), m1[0] / 4, m1[1] / 4, m1[2] / 4);
    shademodel(GOURAUD);
    winclose(gid);
}

int main(void)
{
    setenv("IRISGL_QUIET", "1", 1);
    TEST_RUN(unlit_until_drawn);
    TEST_RUN(binding_between_vertices);
    TEST_RUN(binding_after_last_vertex);
    TEST_RUN(definition_between_vertices);
    TEST_RUN(matrix_between_vertices);
    TEST_RUN(lmcolor_between_vertices);
    TEST_RUN(back_faces_and_local_lights);
    return test_finish();
}
