/* SPDX-License-Identifier: MIT */
/*
 * test_light_terms.c - the lighting stage against colours computed here by
 * hand from the thesis's equation (chapter II) as docs/design.md "Lighting"
 * states it:
 *
 *   C = Cme + Csa*Cma + sum over lights of atten*spot*[Cla*Cma
 *       + Cl*Cmd*max(N.L,0) + Cl*Cms*max(N.H,0)^Emss]
 *
 * H the normalised halfway vector of L and V (V = (0,0,1) unless
 * LOCALVIEWER), specular only where N.L > 0, SHININESS 0 meaning no
 * specular, atten = min(1, 1/(c + l d + q d^2)) and spot for local lights,
 * each channel clamped to [0,1]; lighting on only in MVIEWING with a
 * material and an lmodel bound; lmcolor's modes; two-sided lighting; the
 * surface-normal-after-vertices rule; flat shading's last vertex.
 *
 * Every case draws into a 32x32 window with ortho(-4,4,-4,4,-10,10) and
 * (unless it says otherwise) an identity ModelView, so eye coordinates
 * are object coordinates, 4 pixels per unit and pixel (16,16) sits just
 * above and right of the origin.  Pixels are compared with CHECK_RGB:
 * within 1/255 plus rounding of 255 * the expected value.
 *
 * This program: the terms of the equation (emission, ambient,
 * diffuse, specular, clamping, defaults, local viewer, attenuation, spot).
 */
#include "glfix.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include "light_help.h"

/* pow with the equation's convention for the specular term. */
static double spec(double ndh, double shininess)
{
    return ndh > 0 ? pow(ndh, shininess) : 0;
}

/* ---- each term alone -------------------------------------------------- */

static void emission_alone(void)
{
    long gid = lt_lit_window();
    /* A white light is bound, but the material reflects nothing. */
    lt_bind(BARE_MATERIAL(EMISSION, 0.3f, 0.5f, 0.7f), DARK_LMODEL(),
            LIGHT_DEF(LCOLOR, 1, 1, 1, AMBIENT, 1, 1, 1));
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.3, 0.5, 0.7);
    winclose(gid);
}

static void scene_ambient_alone(void)
{
    long gid = lt_lit_window();
    /* Csa * Cma = (0.5, 0.4, 1.0) * (0.6, 0.5, 0.3), no light bound. */
    lt_bind(BARE_MATERIAL(AMBIENT, 0.6f, 0.5f, 0.3f),
            LMODEL_DEF(AMBIENT, 0.5f, 0.4f, 1.0f), 0);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.5 * 0.6, 0.4 * 0.5, 1.0 * 0.3);
    winclose(gid);
}

static void light_ambient(void)
{
    long gid = lt_lit_window();
    short mat = BARE_MATERIAL(AMBIENT, 0.5f, 1.0f, 0.5f);
    short lm = DARK_LMODEL();
    /* Cla * Cma: (0.4, 0.2, 0.6) * (0.5, 1, 0.5); LCOLOR 0 so no diffuse. */
    short l0 = LIGHT_DEF(LCOLOR, 0, 0, 0, AMBIENT, 0.4f, 0.2f, 0.6f);
    short l1 = LIGHT_DEF(LCOLOR, 0, 0, 0, AMBIENT, 0.1f, 0.1f, 0.1f);
    lt_bind(mat, lm, l0);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.2, 0.2, 0.3);
    /* It does not depend on N.L: a normal facing away gets it too. */
    lt_square(0, 0, -1);
    CHECK_RGB(lt_centre(), 0.2, 0.2, 0.3);
    /* Lights add: a second light's ambient (0.1)*(0.5,1,0.5). */
    lmbind(LIGHT3, l1);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.25, 0.3, 0.35);
    winclose(gid);
}

static void diffuse_known_ndotl(void)
{
    long gid = lt_lit_window();
    /* L = (0,3,4)/5 = (0, 0.6, 0.8); Cl = (1, 0.5, 0.25);
     * Cmd = (0.5, 0.8, 1.0), so Cl*Cmd = (0.5, 0.4, 0.25). */
    lt_bind(BARE_MATERIAL(DIFFUSE, 0.5f, 0.8f, 1.0f), DARK_LMODEL(),
            LIGHT_DEF(POSITION, 0, 3, 4, 0, LCOLOR, 1, 0.5f, 0.25f));
    lt_square(0, 0, 1);                    /* N.L = 0.8 */
    CHECK_RGB(lt_centre(), 0.4, 0.32, 0.2);
    lt_square(0, 0.6, 0.8);                /* N.L = 1 */
    CHECK_RGB(lt_centre(), 0.5, 0.4, 0.25);
    lt_square(0.8, 0, 0.6);                /* N.L = 0.48 */
    CHECK_RGB(lt_centre(), 0.5 * 0.48, 0.4 * 0.48, 0.25 * 0.48);
    lt_square(0, -1, 0);                   /* N.L = -0.6: max(N.L, 0) = 0 */
    CHECK_RGB(lt_centre(), 0, 0, 0);
    /* Normals are renormalised: (0,0,5) lights as (0,0,1). */
    lt_square(0, 0, 5);
    CHECK_RGB(lt_centre(), 0.4, 0.32, 0.2);
    winclose(gid);
}

static void specular_uses_the_halfway_vector(void)
{
    long gid = lt_lit_window();
    /* L = (0, 0.6, 0.8), infinite viewer V = (0,0,1):
     * H = (L + V)/|L + V| = (0, 0.6, 1.8)/sqrt(3.6) = (0, 0.31623, 0.94868).
     * N = (0,0,1): N.H = 0.94868, ^10 = 0.5905.  (Phong's R.V would be
     * 0.8, ^10 = 0.107: a different colour.) */
    const double h[3] = { 0, 0.6 / sqrt(3.6), 1.8 / sqrt(3.6) };
    double s;
    lt_bind(BARE_MATERIAL(SPECULAR, 1.0f, 0.5f, 0.25f, SHININESS, 10),
            DARK_LMODEL(), LIGHT_DEF(POSITION, 0, 3, 4, 0));
    lt_square(0, 0, 1);
    s = spec(h[2], 10);
    CHECK_NEAR(s, 0.5905, 5e-4, "hand value of 0.94868^10");
    CHECK_RGB(lt_centre(), s, 0.5 * s, 0.25 * s);
    /* N = H: the full highlight, Cl*Cms. */
    lt_square(h[0], h[1], h[2]);
    CHECK_RGB(lt_centre(), 1.0, 0.5, 0.25);
    winclose(gid);
}

static void shininess_zero_means_no_specular(void)
{
    long gid = lt_lit_window();
    const double h[3] = { 0, 0.6 / sqrt(3.6), 1.8 / sqrt(3.6) };
    /* N = H would give the full highlight with any exponent > 0; with
     * SHININESS 0 only the diffuse term is left: 0.2 * N.L, N.L = L.H =
     * 0.6 * 0.31623 + 0.8 * 0.94868 = 0.94868. */
    lt_bind(BARE_MATERIAL(SPECULAR, 1, 1, 1, SHININESS, 0, DIFFUSE, 0.2f, 0.2f,
                          0.2f),
            DARK_LMODEL(), LIGHT_DEF(POSITION, 0, 3, 4, 0));
    lt_square(h[0], h[1], h[2]);
    CHECK_RGB(lt_centre(), 0.2 * 0.948683, 0.2 * 0.948683, 0.2 * 0.948683);
    winclose(gid);
}

static void specular_only_where_ndotl_positive(void)
{
    long gid = lt_lit_window();
    double n[3] = { 0, -0.85, 0.5268 }, l[3] = { 0, 0.6, 0.8 };
    double h[3] = { 0, 0.6 / sqrt(3.6), 1.8 / sqrt(3.6) };
    igl_normalize3(n);
    /* This normal faces away from the light but towards the halfway
     * vector: N.L < 0 < N.H, so a specular term would show. */
    CHECK(igl_dot3(n, l) < -0.05 && igl_dot3(n, h) > 0.2,
          "bad case: N.L %g, N.H %g", igl_dot3(n, l), igl_dot3(n, h));
    lt_bind(BARE_MATERIAL(SPECULAR, 1, 1, 1, SHININESS, 1), DARK_LMODEL(),
            LIGHT_DEF(POSITION, 0, 3, 4, 0));
    lt_square(n[0], n[1], n[2]);
    CHECK_RGB(lt_centre(), 0, 0, 0);
    winclose(gid);
}

/* ---- all together, clamping ------------------------------------------ */

struct hand_light {
    double dir[3];      /* towards the light (infinite) */
    double color[3], ambient[3];
};

/* The equation for infinite lights and the infinite viewer, written out
 * for the all-terms case. */
static void hand_equation(const double me[3], const double ma[3],
                          const double md[3], const double ms[3],
                          double shin, const double sa[3],
                          const struct hand_light *lt, int nl,
                          const double n_in[3], double out[3])
{
    double n[3] = { n_in[0], n_in[1], n_in[2] };
    igl_normalize3(n);
    for (int k = 0; k < 3; k++)
        out[k] = me[k] + sa[k] * ma[k];
    for (int i = 0; i < nl; i++) {
        double l[3] = { lt[i].dir[0], lt[i].dir[1], lt[i].dir[2] }, h[3];
        double ndl, ndh;
        igl_normalize3(l);
        h[0] = l[0];
        h[1] = l[1];
        h[2] = l[2] + 1;
        igl_normalize3(h);
        ndl = igl_dot3(n, l);
        ndh = igl_dot3(n, h);
        for (int k = 0; k < 3; k++) {
            out[k] += lt[i].ambient[k] * ma[k];
            if (ndl > 0)
                out[k] += lt[i].color[k] * md[k] * ndl +
                          (shin > 0 ? lt[i].color[k] * ms[k] * spec(ndh, shin)
                                    : 0);
        }
    }
    for (int k = 0; k < 3; k++)
        out[k] = out[k] < 0 ? 0 : out[k] > 1 ? 1 : out[k];
}

static void all_terms_together(void)
{
    long gid = lt_lit_window();
    const double me[3] = { 0.05, 0.02, 0 }, ma[3] = { 0.3, 0.3, 0.4 };
    const double md[3] = { 0.4, 0.35, 0.3 }, ms[3] = { 0.3, 0.3, 0.3 };
    const double sa[3] = { 0.2, 0.2, 0.2 }, n[3] = { 0, 0.2, 1 };
    const struct hand_light lt[2] = {
        { { 0, 3, 4 }, { 0.9, 0.8, 0.7 }, { 0.1, 0.05, 0 } },
        { { -1, 0, 1 }, { 0.3, 0.3, 0.6 }, { 0.05, 0.05, 0.05 } },
    };
    double want[3];
    lt_bind(MATERIAL_DEF(EMISSION, 0.05f, 0.02f, 0, AMBIENT, 0.3f, 0.3f, 0.4f,
                         DIFFUSE, 0.4f, 0.35f, 0.3f, SPECULAR, 0.3f, 0.3f, 0.3f,
                         SHININESS, 16),
            LMODEL_DEF(AMBIENT, 0.2f, 0.2f, 0.2f),
            LIGHT_DEF(POSITION, 0, 3, 4, 0, LCOLOR, 0.9f, 0.8f, 0.7f, AMBIENT,
                      0.1f, 0.05f, 0));
    lmbind(LIGHT5, LIGHT_DEF(POSITION, -1, 0, 1, 0, LCOLOR, 0.3f, 0.3f, 0.6f,
                             AMBIENT, 0.05f, 0.05f, 0.05f));
    lt_square(n[0], n[1], n[2]);
    hand_equation(me, ma, md, ms, 16, sa, lt, 2, n, want);
    /* Spelled out for the red channel: N = (0,0.2,1)/1.0198;
     * light 0: N.L = 0.90213, N.H = 0.99228 (^16 = 0.88335);
     * light 1: N.L = 0.69338, N.H = 0.90594 (^16 = 0.20586);
     * Cme + Csa Cma = 0.05 + 0.06; light 0: 0.03 + 0.32477 + 0.23850;
     * light 1: 0.015 + 0.08321 + 0.01853; total 0.82001. */
    CHECK_NEAR(want[0], 0.82001, 1e-4, "the hand sum for red");
    CHECK_RGB(lt_centre(), want[0], want[1], want[2]);
    winclose(gid);
}

static void channels_clamp_to_one(void)
{
    long gid = lt_lit_window();
    /* (0.6 + 0.7, 0 + 0.2, 0.5 + 0.9) = (1.3, 0.2, 1.4) -> (1, 0.2, 1). */
    lt_bind(BARE_MATERIAL(EMISSION, 0.6f, 0, 0.5f, DIFFUSE, 0.7f, 0.2f, 0.9f),
            DARK_LMODEL(), LIGHT_DEF(POSITION, 0, 0, 1, 0));
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 1.0, 0.2, 1.0);
    /* Two full lights on a white diffuse material still give 1. */
    lmbind(LIGHT1, LIGHT_DEF(POSITION, 0, 0, 1, 0));
    lmbind(MATERIAL, BARE_MATERIAL(DIFFUSE, 1, 1, 1));
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 1.0, 1.0, 1.0);
    winclose(gid);
}

static void defaults_light_grey(void)
{
    long gid = lt_lit_window();
    /* Defaults: material ambient 0.2, diffuse 0.8, no specular; lmodel
     * ambient 0.2; light white at (0,0,1,0):
     * C = 0.2 * 0.2 + 0.8 * 1 = 0.84. */
    short m = lt_next_index[0]++, lm = lt_next_index[2]++,
          l = lt_next_index[1]++;
    lmdef(DEFMATERIAL, m, 0, NULL);
    lmdef(DEFLMODEL, lm, 0, NULL);
    lmdef(DEFLIGHT, l, 0, NULL);
    lt_bind(m, lm, l);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.84, 0.84, 0.84);
    winclose(gid);
}

/* ---- local viewer, local lights ---------------------------------------- */

static void local_viewer_changes_specular(void)
{
    long gid = lt_lit_window();
    short mat = BARE_MATERIAL(SPECULAR, 1, 1, 1, SHININESS, 8);
    short light = LIGHT_DEF(POSITION, 0, 0, 1, 0);
    double v[3] = { 2, -2, 3 }, h[3];
    /* Flat shading: the colour is the last vertex's, lit at (-2,2,-3).
     * Infinite viewer: H = (0,0,1), N.H = 1 -> 1.
     * Local viewer: V = -P/|P| = (2,-2,3)/sqrt(17), H = (L+V)/|L+V|,
     * N.H = 0.92941, ^8 = 0.5566. */
    shademodel(FLAT);
    lt_bind(mat, DARK_LMODEL(), light);
    lt_nrm(0, 0, 1);
    bgnpolygon();
    lt_square_vertices(-3);
    endpolygon();
    CHECK_RGB(lt_centre(), 1, 1, 1);
    lmbind(LMODEL, LMODEL_DEF(AMBIENT, 0, 0, 0, LOCALVIEWER, 1));
    bgnpolygon();
    lt_square_vertices(-3);
    endpolygon();
    igl_normalize3(v);
    h[0] = v[0];
    h[1] = v[1];
    h[2] = v[2] + 1;
    igl_normalize3(h);
    CHECK_NEAR(spec(h[2], 8), 0.5566, 1e-3, "hand value of N.H^8");
    CHECK_RGB(lt_centre(), spec(h[2], 8), spec(h[2], 8), spec(h[2], 8));
    winclose(gid);
}

/* A flat-shaded triangle whose last vertex is (x, 0, -3), the two others
 * below it; pixel (px, 13) lies inside. */
static void triangle_to(double x)
{
    lt_nrm(0, 0, 1);
    bgnpolygon();
    fx_vtx3(x - 1, -1, -3);
    fx_vtx3(x + 0.5, -1, -3);
    fx_vtx3(x, 0, -3);
    endpolygon();
}

static int triangle_pixel_x(double x)
{
    /* The triangle spans x - 0.625 .. x + 0.3125 at y = -0.625 (row 13). */
    return (int)floor((x - 0.125 + 4) * 4);
}

static void attenuation_of_a_local_light(void)
{
    /* The light at (0,0,1,1), the last vertex at (0,0,-3): d = 4, N.L = 1,
     * Cl*Cmd = 1; the colour is min(1, 1/(c + l d + q d^2)). */
    const struct { float c, l, q; double want; } cases[] = {
        { 1, 0, 0, 1.0 },               /* the default: no attenuation */
        { 1, 0.5f, 0.25f, 1.0 / 7 },    /* 1 + 2 + 4 */
        { 0.5f, 0.25f, 0, 1.0 / 1.5 },  /* 0.5 + 1 */
        { 0, 0, 0.125f, 0.5 },          /* 2 */
        { 0.5f, 0, 0, 1.0 },            /* 1/0.5 = 2, at most 1 */
    };
    long gid = lt_lit_window();
    short mat = BARE_MATERIAL(DIFFUSE, 1, 1, 1);
    short light = LIGHT_DEF(POSITION, 0, 0, 1, 1);
    shademodel(FLAT);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        lt_bind(mat, LMODEL_DEF(AMBIENT, 0, 0, 0, ATTENUATION, cases[i].c,
                                cases[i].l, ATTENUATION2, cases[i].q),
                light);
        czclear(0xff000000UL, getgdesc(GD_ZMAX));
        triangle_to(0);
        CHECK_RGB(fx_pixel(triangle_pixel_x(0), 13), cases[i].want,
                  cases[i].want, cases[i].want);
    }
    /* The light's ambient is attenuated as well: 0.5 * 1/7. */
    lt_bind(BARE_MATERIAL(AMBIENT, 1, 1, 1),
            LMODEL_DEF(AMBIENT, 0, 0, 0, ATTENUATION, 1, 0.5f, ATTENUATION2,
                       0.25f),
            LIGHT_DEF(POSITION, 0, 0, 1, 1, AMBIENT, 0.5f, 0.5f, 0.5f));
    triangle_to(0);
    CHECK_RGB(fx_pixel(triangle_pixel_x(0), 13), 0.5 / 7, 0.5 / 7, 0.5 / 7);
    /* An infinite light is not attenuated. */
    lt_bind(mat, LMODEL_DEF(AMBIENT, 0, 0, 0, ATTENUATION, 1, 0.5f,
                            ATTENUATION2, 0.25f),
            LIGHT_DEF(POSITION, 0, 0, 1, 0));
    triangle_to(0);
    CHECK_RGB(fx_pixel(triangle_pixel_x(0), 13), 1, 1, 1);
    winclose(gid);
}

static void spotlight_cutoff_and_exponent(void)
{
    long gid = lt_lit_window();
    short mat = BARE_MATERIAL(DIFFUSE, 1, 1, 1);
    short lm = DARK_LMODEL();
    double k = 4 / sqrt(17.0);
    shademodel(FLAT);
    /* Light at (0,0,1) pointing down -z, cutoff 30 degrees, exponent 0. */
    lt_bind(mat, lm, LIGHT_DEF(POSITION, 0, 0, 1, 1, SPOTDIRECTION, 0, 0, -1,
                               SPOTLIGHT, 0, 30));
    triangle_to(0);                     /* on the axis: lit, N.L = 1 */
    CHECK_RGB(fx_pixel(triangle_pixel_x(0), 13), 1, 1, 1);
    triangle_to(3);                     /* (3,0,-4)/5: 36.9 deg, outside */
    CHECK_RGB(fx_pixel(triangle_pixel_x(3), 13), 0, 0, 0);
    /* Exponent 2 at (1,0,-3): cos = 4/sqrt(17) = 0.97014, inside 30 deg;
     * spot = cos^2 = 0.94118, N.L = 0.97014: 0.91308. */
    lmbind(LIGHT0, LIGHT_DEF(POSITION, 0, 0, 1, 1, SPOTDIRECTION, 0, 0, -1,
                             SPOTLIGHT, 2, 30));
    triangle_to(1);
    CHECK_RGB(fx_pixel(triangle_pixel_x(1), 13), k * k * k, k * k * k,
              k * k * k);
    /* Without the spot the same light gives N.L alone. */
    lmbind(LIGHT0, LIGHT_DEF(POSITION, 0, 0, 1, 1));
    triangle_to(1);
    CHECK_RGB(fx_pixel(triangle_pixel_x(1), 13), k, k, k);
    triangle_to(3);                     /* N.L = 0.8 */
    CHECK_RGB(fx_pixel(triangle_pixel_x(3), 13), 0.8, 0.8, 0.8);
    winclose(gid);
}

int main(void)
{
    TEST_RUN(emission_alone);
    TEST_RUN(scene_ambient_alone);
    TEST_RUN(light_ambient);
    TEST_RUN(diffuse_known_ndotl);
    TEST_RUN(specular_uses_the_halfway_vector);
    TEST_RUN(shininess_zero_means_no_specular);
    TEST_RUN(specular_only_where_ndotl_positive);
    TEST_RUN(all_terms_together);
    TEST_RUN(channels_clamp_to_one);
    TEST_RUN(defaults_light_grey);
    TEST_RUN(local_viewer_changes_specular);
    TEST_RUN(attenuation_of_a_local_light);
    TEST_RUN(spotlight_cutoff_and_exponent);
    return test_finish();
}
