/* SPDX-License-Identifier: MIT */
/*
 * test_light.c - the lighting stage against colours computed here by hand
 * from the thesis's equation (chapter II) as docs/design.md "Lighting"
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
 */
#include "glfix.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const Matrix IDENTITY = {
    { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 }
};

/* The lmdef tables are global: every definition gets a fresh index. */
static short next_index[3] = { 1, 1, 1 };

static short define(short deftype, const float *props)
{
    int t = deftype == DEFMATERIAL ? 0 : deftype == DEFLIGHT ? 1 : 2;
    short k = next_index[t]++;
    lmdef(deftype, k, 0, props);
    return k;
}

#define MATERIAL_DEF(...) define(DEFMATERIAL, (const float[]){ __VA_ARGS__, LMNULL })
#define LIGHT_DEF(...) define(DEFLIGHT, (const float[]){ __VA_ARGS__, LMNULL })
#define LMODEL_DEF(...) define(DEFLMODEL, (const float[]){ __VA_ARGS__, LMNULL })

/* A material with nothing but what the case lists. */
#define BARE_MATERIAL(...)                                                 \
    MATERIAL_DEF(EMISSION, 0, 0, 0, AMBIENT, 0, 0, 0, DIFFUSE, 0, 0, 0,     \
                 SPECULAR, 0, 0, 0, SHININESS, 0, __VA_ARGS__)
#define DARK_LMODEL() LMODEL_DEF(AMBIENT, 0, 0, 0)

static long lit_window(void)
{
    long gid = fx_open(32, 32, 0);
    mmode(MVIEWING);
    ortho(-4, 4, -4, 4, -10, 10);
    loadmatrix(IDENTITY);
    return gid;
}

static void bind(short mat, short lm, short light)
{
    lmbind(MATERIAL, mat);
    lmbind(LMODEL, lm);
    lmbind(LIGHT0, light);
}

static void nrm(double x, double y, double z)
{
    float n[3] = { (float)x, (float)y, (float)z };
    n3f(n);
}

static void vtx(double x, double y, double z)
{
    float v[3] = { (float)x, (float)y, (float)z };
    v3f(v);
}

/* The vertices of the square -2..2 at depth z (pixels 8..23 at 4 pixels
 * a unit), counter-clockwise. */
static void square_vertices(double z)
{
    vtx(-2, -2, z);
    vtx(2, -2, z);
    vtx(2, 2, z);
    vtx(-2, 2, z);
}

/* That square in z = 0 with one normal given before its first vertex. */
static void square(double nx, double ny, double nz)
{
    nrm(nx, ny, nz);
    bgnpolygon();
    square_vertices(0);
    endpolygon();
}

/* The same square as an old-style polygon without normals; the caller
 * may give one before pclos(). */
static void old_square_open(void)
{
    pmv(-2, -2, 0);
    pdr(2, -2, 0);
    pdr(2, 2, 0);
    pdr(-2, 2, 0);
}

/* Sets the current normal and ends its run with a vertex (a point in
 * the corner pixel), as the previous polygon's vertices do in Figure
 * 4.4, so the next polygon's first vertex has no normal of its own. */
static void current_normal(double nx, double ny, double nz)
{
    nrm(nx, ny, nz);
    bgnpoint();
    vtx(-3.9, -3.9, 0);
    endpoint();
}

static unsigned centre(void)
{
    return fx_pixel(16, 16);
}

/* pow with the equation's convention for the specular term. */
static double spec(double ndh, double shininess)
{
    return ndh > 0 ? pow(ndh, shininess) : 0;
}

/* ---- each term alone -------------------------------------------------- */

static void emission_alone(void)
{
    long gid = lit_window();
    /* A white light is bound, but the material reflects nothing. */
    bind(BARE_MATERIAL(EMISSION, 0.3f, 0.5f, 0.7f), DARK_LMODEL(),
         LIGHT_DEF(LCOLOR, 1, 1, 1, AMBIENT, 1, 1, 1));
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.3, 0.5, 0.7);
    winclose(gid);
}

static void scene_ambient_alone(void)
{
    long gid = lit_window();
    /* Csa * Cma = (0.5, 0.4, 1.0) * (0.6, 0.5, 0.3), no light bound. */
    bind(BARE_MATERIAL(AMBIENT, 0.6f, 0.5f, 0.3f),
         LMODEL_DEF(AMBIENT, 0.5f, 0.4f, 1.0f), 0);
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.5 * 0.6, 0.4 * 0.5, 1.0 * 0.3);
    winclose(gid);
}

static void light_ambient(void)
{
    long gid = lit_window();
    short mat = BARE_MATERIAL(AMBIENT, 0.5f, 1.0f, 0.5f);
    short lm = DARK_LMODEL();
    /* Cla * Cma: (0.4, 0.2, 0.6) * (0.5, 1, 0.5); LCOLOR 0 so no diffuse. */
    short l0 = LIGHT_DEF(LCOLOR, 0, 0, 0, AMBIENT, 0.4f, 0.2f, 0.6f);
    short l1 = LIGHT_DEF(LCOLOR, 0, 0, 0, AMBIENT, 0.1f, 0.1f, 0.1f);
    bind(mat, lm, l0);
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.2, 0.2, 0.3);
    /* It does not depend on N.L: a normal facing away gets it too. */
    square(0, 0, -1);
    CHECK_RGB(centre(), 0.2, 0.2, 0.3);
    /* Lights add: a second light's ambient (0.1)*(0.5,1,0.5). */
    lmbind(LIGHT3, l1);
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.25, 0.3, 0.35);
    winclose(gid);
}

static void diffuse_known_ndotl(void)
{
    long gid = lit_window();
    /* L = (0,3,4)/5 = (0, 0.6, 0.8); Cl = (1, 0.5, 0.25);
     * Cmd = (0.5, 0.8, 1.0), so Cl*Cmd = (0.5, 0.4, 0.25). */
    bind(BARE_MATERIAL(DIFFUSE, 0.5f, 0.8f, 1.0f), DARK_LMODEL(),
         LIGHT_DEF(POSITION, 0, 3, 4, 0, LCOLOR, 1, 0.5f, 0.25f));
    square(0, 0, 1);                    /* N.L = 0.8 */
    CHECK_RGB(centre(), 0.4, 0.32, 0.2);
    square(0, 0.6, 0.8);                /* N.L = 1 */
    CHECK_RGB(centre(), 0.5, 0.4, 0.25);
    square(0.8, 0, 0.6);                /* N.L = 0.48 */
    CHECK_RGB(centre(), 0.5 * 0.48, 0.4 * 0.48, 0.25 * 0.48);
    square(0, -1, 0);                   /* N.L = -0.6: max(N.L, 0) = 0 */
    CHECK_RGB(centre(), 0, 0, 0);
    /* Normals are renormalised: (0,0,5) lights as (0,0,1). */
    square(0, 0, 5);
    CHECK_RGB(centre(), 0.4, 0.32, 0.2);
    winclose(gid);
}

static void specular_uses_the_halfway_vector(void)
{
    long gid = lit_window();
    /* L = (0, 0.6, 0.8), infinite viewer V = (0,0,1):
     * H = (L + V)/|L + V| = (0, 0.6, 1.8)/sqrt(3.6) = (0, 0.31623, 0.94868).
     * N = (0,0,1): N.H = 0.94868, ^10 = 0.5905.  (Phong's R.V would be
     * 0.8, ^10 = 0.107: a different colour.) */
    const double h[3] = { 0, 0.6 / sqrt(3.6), 1.8 / sqrt(3.6) };
    double s;
    bind(BARE_MATERIAL(SPECULAR, 1.0f, 0.5f, 0.25f, SHININESS, 10),
         DARK_LMODEL(), LIGHT_DEF(POSITION, 0, 3, 4, 0));
    square(0, 0, 1);
    s = spec(h[2], 10);
    CHECK_NEAR(s, 0.5905, 5e-4, "hand value of 0.94868^10");
    CHECK_RGB(centre(), s, 0.5 * s, 0.25 * s);
    /* N = H: the full highlight, Cl*Cms. */
    square(h[0], h[1], h[2]);
    CHECK_RGB(centre(), 1.0, 0.5, 0.25);
    winclose(gid);
}

static void shininess_zero_means_no_specular(void)
{
    long gid = lit_window();
    const double h[3] = { 0, 0.6 / sqrt(3.6), 1.8 / sqrt(3.6) };
    /* N = H would give the full highlight with any exponent > 0; with
     * SHININESS 0 only the diffuse term is left: 0.2 * N.L, N.L = L.H =
     * 0.6 * 0.31623 + 0.8 * 0.94868 = 0.94868. */
    bind(BARE_MATERIAL(SPECULAR, 1, 1, 1, SHININESS, 0, DIFFUSE, 0.2f, 0.2f,
                       0.2f),
         DARK_LMODEL(), LIGHT_DEF(POSITION, 0, 3, 4, 0));
    square(h[0], h[1], h[2]);
    CHECK_RGB(centre(), 0.2 * 0.948683, 0.2 * 0.948683, 0.2 * 0.948683);
    winclose(gid);
}

static void specular_only_where_ndotl_positive(void)
{
    long gid = lit_window();
    double n[3] = { 0, -0.85, 0.5268 }, l[3] = { 0, 0.6, 0.8 };
    double h[3] = { 0, 0.6 / sqrt(3.6), 1.8 / sqrt(3.6) };
    igl_normalize3(n);
    /* This normal faces away from the light but towards the halfway
     * vector: N.L < 0 < N.H, so a specular term would show. */
    CHECK(igl_dot3(n, l) < -0.05 && igl_dot3(n, h) > 0.2,
          "bad case: N.L %g, N.H %g", igl_dot3(n, l), igl_dot3(n, h));
    bind(BARE_MATERIAL(SPECULAR, 1, 1, 1, SHININESS, 1), DARK_LMODEL(),
         LIGHT_DEF(POSITION, 0, 3, 4, 0));
    square(n[0], n[1], n[2]);
    CHECK_RGB(centre(), 0, 0, 0);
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
    long gid = lit_window();
    const double me[3] = { 0.05, 0.02, 0 }, ma[3] = { 0.3, 0.3, 0.4 };
    const double md[3] = { 0.4, 0.35, 0.3 }, ms[3] = { 0.3, 0.3, 0.3 };
    const double sa[3] = { 0.2, 0.2, 0.2 }, n[3] = { 0, 0.2, 1 };
    const struct hand_light lt[2] = {
        { { 0, 3, 4 }, { 0.9, 0.8, 0.7 }, { 0.1, 0.05, 0 } },
        { { -1, 0, 1 }, { 0.3, 0.3, 0.6 }, { 0.05, 0.05, 0.05 } },
    };
    double want[3];
    bind(MATERIAL_DEF(EMISSION, 0.05f, 0.02f, 0, AMBIENT, 0.3f, 0.3f, 0.4f,
                      DIFFUSE, 0.4f, 0.35f, 0.3f, SPECULAR, 0.3f, 0.3f, 0.3f,
                      SHININESS, 16),
         LMODEL_DEF(AMBIENT, 0.2f, 0.2f, 0.2f),
         LIGHT_DEF(POSITION, 0, 3, 4, 0, LCOLOR, 0.9f, 0.8f, 0.7f, AMBIENT,
                   0.1f, 0.05f, 0));
    lmbind(LIGHT5, LIGHT_DEF(POSITION, -1, 0, 1, 0, LCOLOR, 0.3f, 0.3f, 0.6f,
                             AMBIENT, 0.05f, 0.05f, 0.05f));
    square(n[0], n[1], n[2]);
    hand_equation(me, ma, md, ms, 16, sa, lt, 2, n, want);
    /* Spelled out for the red channel: N = (0,0.2,1)/1.0198;
     * light 0: N.L = 0.90213, N.H = 0.99228 (^16 = 0.88335);
     * light 1: N.L = 0.69338, N.H = 0.90594 (^16 = 0.20586);
     * Cme + Csa Cma = 0.05 + 0.06; light 0: 0.03 + 0.32477 + 0.23850;
     * light 1: 0.015 + 0.08321 + 0.01853; total 0.82001. */
    CHECK_NEAR(want[0], 0.82001, 1e-4, "the hand sum for red");
    CHECK_RGB(centre(), want[0], want[1], want[2]);
    winclose(gid);
}

static void channels_clamp_to_one(void)
{
    long gid = lit_window();
    /* (0.6 + 0.7, 0 + 0.2, 0.5 + 0.9) = (1.3, 0.2, 1.4) -> (1, 0.2, 1). */
    bind(BARE_MATERIAL(EMISSION, 0.6f, 0, 0.5f, DIFFUSE, 0.7f, 0.2f, 0.9f),
         DARK_LMODEL(), LIGHT_DEF(POSITION, 0, 0, 1, 0));
    square(0, 0, 1);
    CHECK_RGB(centre(), 1.0, 0.2, 1.0);
    /* Two full lights on a white diffuse material still give 1. */
    lmbind(LIGHT1, LIGHT_DEF(POSITION, 0, 0, 1, 0));
    lmbind(MATERIAL, BARE_MATERIAL(DIFFUSE, 1, 1, 1));
    square(0, 0, 1);
    CHECK_RGB(centre(), 1.0, 1.0, 1.0);
    winclose(gid);
}

static void defaults_light_grey(void)
{
    long gid = lit_window();
    /* Defaults: material ambient 0.2, diffuse 0.8, no specular; lmodel
     * ambient 0.2; light white at (0,0,1,0):
     * C = 0.2 * 0.2 + 0.8 * 1 = 0.84. */
    short m = next_index[0]++, lm = next_index[2]++, l = next_index[1]++;
    lmdef(DEFMATERIAL, m, 0, NULL);
    lmdef(DEFLMODEL, lm, 0, NULL);
    lmdef(DEFLIGHT, l, 0, NULL);
    bind(m, lm, l);
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.84, 0.84, 0.84);
    winclose(gid);
}

/* ---- local viewer, local lights ---------------------------------------- */

static void local_viewer_changes_specular(void)
{
    long gid = lit_window();
    short mat = BARE_MATERIAL(SPECULAR, 1, 1, 1, SHININESS, 8);
    short light = LIGHT_DEF(POSITION, 0, 0, 1, 0);
    double v[3] = { 2, -2, 3 }, h[3];
    /* Flat shading: the colour is the last vertex's, lit at (-2,2,-3).
     * Infinite viewer: H = (0,0,1), N.H = 1 -> 1.
     * Local viewer: V = -P/|P| = (2,-2,3)/sqrt(17), H = (L+V)/|L+V|,
     * N.H = 0.92941, ^8 = 0.5566. */
    shademodel(FLAT);
    bind(mat, DARK_LMODEL(), light);
    nrm(0, 0, 1);
    bgnpolygon();
    square_vertices(-3);
    endpolygon();
    CHECK_RGB(centre(), 1, 1, 1);
    lmbind(LMODEL, LMODEL_DEF(AMBIENT, 0, 0, 0, LOCALVIEWER, 1));
    bgnpolygon();
    square_vertices(-3);
    endpolygon();
    igl_normalize3(v);
    h[0] = v[0];
    h[1] = v[1];
    h[2] = v[2] + 1;
    igl_normalize3(h);
    CHECK_NEAR(spec(h[2], 8), 0.5566, 1e-3, "hand value of N.H^8");
    CHECK_RGB(centre(), spec(h[2], 8), spec(h[2], 8), spec(h[2], 8));
    winclose(gid);
}

/* A flat-shaded triangle whose last vertex is (x, 0, -3), the two others
 * below it; pixel (px, 13) lies inside. */
static void triangle_to(double x)
{
    nrm(0, 0, 1);
    bgnpolygon();
    vtx(x - 1, -1, -3);
    vtx(x + 0.5, -1, -3);
    vtx(x, 0, -3);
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
    long gid = lit_window();
    short mat = BARE_MATERIAL(DIFFUSE, 1, 1, 1);
    short light = LIGHT_DEF(POSITION, 0, 0, 1, 1);
    shademodel(FLAT);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        bind(mat, LMODEL_DEF(AMBIENT, 0, 0, 0, ATTENUATION, cases[i].c,
                             cases[i].l, ATTENUATION2, cases[i].q),
             light);
        czclear(0xff000000UL, getgdesc(GD_ZMAX));
        triangle_to(0);
        CHECK_RGB(fx_pixel(triangle_pixel_x(0), 13), cases[i].want,
                  cases[i].want, cases[i].want);
    }
    /* The light's ambient is attenuated as well: 0.5 * 1/7. */
    bind(BARE_MATERIAL(AMBIENT, 1, 1, 1),
         LMODEL_DEF(AMBIENT, 0, 0, 0, ATTENUATION, 1, 0.5f, ATTENUATION2,
                    0.25f),
         LIGHT_DEF(POSITION, 0, 0, 1, 1, AMBIENT, 0.5f, 0.5f, 0.5f));
    triangle_to(0);
    CHECK_RGB(fx_pixel(triangle_pixel_x(0), 13), 0.5 / 7, 0.5 / 7, 0.5 / 7);
    /* An infinite light is not attenuated. */
    bind(mat, LMODEL_DEF(AMBIENT, 0, 0, 0, ATTENUATION, 1, 0.5f,
                         ATTENUATION2, 0.25f),
         LIGHT_DEF(POSITION, 0, 0, 1, 0));
    triangle_to(0);
    CHECK_RGB(fx_pixel(triangle_pixel_x(0), 13), 1, 1, 1);
    winclose(gid);
}

static void spotlight_cutoff_and_exponent(void)
{
    long gid = lit_window();
    short mat = BARE_MATERIAL(DIFFUSE, 1, 1, 1);
    short lm = DARK_LMODEL();
    double k = 4 / sqrt(17.0);
    shademodel(FLAT);
    /* Light at (0,0,1) pointing down -z, cutoff 30 degrees, exponent 0. */
    bind(mat, lm, LIGHT_DEF(POSITION, 0, 0, 1, 1, SPOTDIRECTION, 0, 0, -1,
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

/* ---- what the matrices do to lights and normals ------------------------- */

static void light_position_taken_at_lmbind(void)
{
    long gid = lit_window();
    short light = LIGHT_DEF(POSITION, 0, 0, 1, 0);
    bind(BARE_MATERIAL(DIFFUSE, 1, 1, 1), DARK_LMODEL(), 0);
    /* Bound under rot(90,'x'): (0,0,1,0) becomes (0,-1,0,0) in eye space
     * (about x, z turns towards -y). */
    rot(90, 'x');
    lmbind(LIGHT0, light);
    /* Moving the matrix after lmbind does not move the light. */
    loadmatrix(IDENTITY);
    square(0, -1, 0);
    CHECK_RGB(centre(), 1, 1, 1);
    square(0, 0, 1);
    CHECK_RGB(centre(), 0, 0, 0);
    /* Binding again under the identity puts it back at +z. */
    lmbind(LIGHT0, light);
    square(0, 0, 1);
    CHECK_RGB(centre(), 1, 1, 1);
    square(0, -1, 0);
    CHECK_RGB(centre(), 0, 0, 0);
    winclose(gid);
}

static void normals_by_inverse_transpose(void)
{
    long gid = lit_window();
    short mat = BARE_MATERIAL(DIFFUSE, 1, 1, 1), lm = DARK_LMODEL();
    double n[3];
    /* scale(1,1,1e-4), N = (0,0.6,0.8), L = (0,0.6,0.8):
     * inverse transpose diag(1,1,1e4): N' = (0, 0.6, 8000)/|.|, N'.L =
     * 0.80005.  (The matrix itself would give (0,1,0)-ish, N.L = 0.6; no
     * renormalisation would clamp to 1.) */
    bind(mat, lm, LIGHT_DEF(POSITION, 0, 3, 4, 0));
    scale(1, 1, 1e-4f);
    square(0, 0.6, 0.8);
    n[0] = 0;
    n[1] = 0.6;
    n[2] = 8000;
    igl_normalize3(n);
    {
        double d = 0.6 * n[1] + 0.8 * n[2];
        CHECK_RGB(centre(), d, d, d);
    }
    /* scale(2,1,1), N = (1,0,1)/sqrt2, L = (0,0,1): N' = (0.5,0,1)/|.|,
     * N'.L = 0.894427 (the matrix itself: 0.447; unnormalised: 0.707). */
    loadmatrix(IDENTITY);
    lmbind(LIGHT0, LIGHT_DEF(POSITION, 0, 0, 1, 0));
    scale(2, 1, 1);
    square(1 / sqrt(2.0), 0, 1 / sqrt(2.0));
    CHECK_RGB(centre(), 0.894427, 0.894427, 0.894427);
    /* A rotation turns the normal with the geometry: rot(90,'y') takes
     * (-1,0,0) to (0,0,1), and the square in the y-z plane to z = 0. */
    loadmatrix(IDENTITY);
    rot(90, 'y');
    nrm(-1, 0, 0);
    bgnpolygon();
    vtx(0, -2, 2);
    vtx(0, -2, -2);
    vtx(0, 2, -2);
    vtx(0, 2, 2);
    endpolygon();
    CHECK_RGB(centre(), 1, 1, 1);
    winclose(gid);
}

/* ---- when lighting is on ------------------------------------------------ */

/* The case's unlit colour: cpack 0xff3060a0 = rgb (160, 96, 48)/255. */
#define UNLIT_R (160 / 255.0)
#define UNLIT_G (96 / 255.0)
#define UNLIT_B (48 / 255.0)

static void coloured_square(void)
{
    cpack(0xff3060a0UL);
    square(0, 0, 1);                    /* the normal comes last: lit */
}

/* Draws coloured_square() and checks its centre: lit to grey level, or
 * the unlit colour for UNLIT. */
#define UNLIT (-1.0)
#define EXPECT_SQUARE(level)                                               \
    do {                                                                   \
        double level_ = (level);                                           \
        coloured_square();                                                 \
        if (level_ < 0)                                                    \
            CHECK_RGB(centre(), UNLIT_R, UNLIT_G, UNLIT_B);                \
        else                                                               \
            CHECK_RGB(centre(), level_, level_, level_);                   \
    } while (0)

static void lighting_only_in_mviewing(void)
{
    long gid = lit_window();
    bind(BARE_MATERIAL(DIFFUSE, 0.5f, 0.5f, 0.5f), DARK_LMODEL(),
         LIGHT_DEF(POSITION, 0, 0, 1, 0));
    EXPECT_SQUARE(0.5);
    /* MSINGLE with everything bound draws the unlit colour. */
    mmode(MSINGLE);
    ortho(-4, 4, -4, 4, -10, 10);
    EXPECT_SQUARE(UNLIT);
    mmode(MVIEWING);
    EXPECT_SQUARE(0.5);
    /* MPROJECTION is not MVIEWING either. */
    mmode(MPROJECTION);
    EXPECT_SQUARE(UNLIT);
    winclose(gid);
}

static void material_or_lmodel_zero_turns_it_off(void)
{
    long gid = lit_window();
    short mat = BARE_MATERIAL(DIFFUSE, 0.5f, 0.5f, 0.5f), lm = DARK_LMODEL();
    bind(mat, lm, LIGHT_DEF(POSITION, 0, 0, 1, 0));
    EXPECT_SQUARE(0.5);
    lmbind(MATERIAL, 0);
    EXPECT_SQUARE(UNLIT);
    lmbind(MATERIAL, mat);
    EXPECT_SQUARE(0.5);
    lmbind(LMODEL, 0);
    EXPECT_SQUARE(UNLIT);
    lmbind(LMODEL, lm);
    EXPECT_SQUARE(0.5);
    /* A new window has nothing bound. */
    winclose(gid);
    gid = lit_window();
    EXPECT_SQUARE(UNLIT);
    winclose(gid);
}

static void lmbind_undefined_warns_once_binds_zero(void)
{
    long gid = lit_window();
    short mat = BARE_MATERIAL(DIFFUSE, 0.25f, 0.25f, 0.25f),
          light = LIGHT_DEF(POSITION, 0, 0, 1, 0);
    long before;
    bind(mat, DARK_LMODEL(), light);
    fx_warn_begin();
    before = irisgl_warning_count();
    for (int i = 0; i < 3; i++)
        lmbind(MATERIAL, 31000);
    CHECK(fx_warn_lines() == 1, "%d warnings for 3 binds, want 1",
          fx_warn_lines());
    CHECK(strncmp(fx_warn_msg(0), "irisgl: lmbind: ", 16) == 0,
          "message '%s' does not name lmbind", fx_warn_msg(0));
    CHECK(irisgl_warning_count() - before == 3, "count grew by %ld, want 3",
          irisgl_warning_count() - before);
    /* Index 0 is bound instead: lighting is off. */
    EXPECT_SQUARE(UNLIT);
    /* An undefined light binds 0 too: two lights give 2 * 0.25, and
     * after the bad bind of LIGHT1 only LIGHT0's 0.25 is left. */
    lmbind(MATERIAL, mat);
    lmbind(LIGHT1, light);
    EXPECT_SQUARE(0.5);
    lmbind(LIGHT1, 31001);
    EXPECT_SQUARE(0.25);
    CHECK(fx_warn_find("irisgl: lmbind: ") == fx_warn_lines(),
          "a warning not naming lmbind: %s", fx_warn_msg(1));
    fx_warn_end();
    winclose(gid);
}

static void lmdef_index_zero_refused(void)
{
    long gid = lit_window();
    long before;
    fx_warn_begin();
    before = irisgl_warning_count();
    lmdef(DEFMATERIAL, 0, 0, (const float[]){ EMISSION, 1, 1, 1, LMNULL });
    CHECK(fx_warn_lines() == 1 && strncmp(fx_warn_msg(0), "irisgl: lmdef: ",
                                          15) == 0,
          "%d warnings ('%s'), want one naming lmdef", fx_warn_lines(),
          fx_warn_msg(0));
    lmdef(DEFLMODEL, 0, 0, (const float[]){ AMBIENT, 1, 1, 1, LMNULL });
    lmdef(DEFLIGHT, 0, 0, (const float[]){ LCOLOR, 1, 1, 1, LMNULL });
    CHECK(irisgl_warning_count() - before == 3, "count grew by %ld, want 3",
          irisgl_warning_count() - before);
    /* Material 0 is still the null material: lighting stays off. */
    bind(0, DARK_LMODEL(), LIGHT_DEF(POSITION, 0, 0, 1, 0));
    EXPECT_SQUARE(UNLIT);
    fx_warn_end();
    winclose(gid);
}

/* ---- lmcolor ------------------------------------------------------------ */

static void lmcolor_modes(void)
{
    long gid = lit_window();
    /* Baseline: diffuse 0.2 under a white light along N, lmodel ambient
     * 0.5 on material ambient 0, specular 0 with SHININESS 10 (N = H). */
    short mat = BARE_MATERIAL(DIFFUSE, 0.2f, 0.2f, 0.2f, SHININESS, 10);
    const double c40 = 0x40 / 255.0, c80 = 0x80 / 255.0, c30 = 0x30 / 255.0;
    bind(mat, LMODEL_DEF(AMBIENT, 0.5f, 0.5f, 0.5f),
         LIGHT_DEF(POSITION, 0, 0, 1, 0));
    cpack(0xff00ff00UL);                /* current colour: green */
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.2, 0.2, 0.2);

    /* LMC_DIFFUSE: cpack sets the diffuse, even after the normal. */
    lmcolor(LMC_DIFFUSE);
    nrm(0, 0, 1);
    cpack(0xff0080ffUL);                /* (1, 0.502, 0) */
    bgnpolygon();
    square_vertices(0);
    endpolygon();
    CHECK_RGB(centre(), 1, c80, 0);
    square(0, 0, 1);                    /* it stays in the material */
    CHECK_RGB(centre(), 1, c80, 0);
    /* Binding a material loses the change. */
    lmbind(MATERIAL, mat);
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.2, 0.2, 0.2);

    /* LMC_EMISSION, LMC_AMBIENT, LMC_SPECULAR, LMC_AD. */
    lmcolor(LMC_EMISSION);
    cpack(0xff000040UL);
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.2 + c40, 0.2, 0.2);
    lmbind(MATERIAL, mat);
    lmcolor(LMC_AMBIENT);
    cpack(0xff404040UL);                /* + 0.5 * 0.251 */
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.2 + 0.5 * c40, 0.2 + 0.5 * c40, 0.2 + 0.5 * c40);
    lmbind(MATERIAL, mat);
    lmcolor(LMC_SPECULAR);
    cpack(0xff303030UL);                /* N.H = 1: + Cms */
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.2 + c30, 0.2 + c30, 0.2 + c30);
    lmbind(MATERIAL, mat);
    lmcolor(LMC_AD);
    cpack(0xff808080UL);                /* 0.5 * 0.502 + 0.502 */
    square(0, 0, 1);
    CHECK_RGB(centre(), 1.5 * c80, 1.5 * c80, 1.5 * c80);
    lmbind(MATERIAL, mat);

    /* LMC_NULL ignores colour commands altogether. */
    lmcolor(LMC_NULL);
    cpack(0xff0000ffUL);
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.2, 0.2, 0.2);
    /* None of the colour commands since the green one changed the
     * current colour: unlit, the square is green. */
    lmbind(MATERIAL, 0);
    square(0, 0, 1);
    CHECK_RGB(centre(), 0, 1, 0);
    lmbind(MATERIAL, mat);

    /* LMC_COLOR: a colour last before a vertex means the vertex is
     * coloured, a normal last means it is lit. */
    lmcolor(LMC_COLOR);
    nrm(0, 0, 1);
    cpack(0xffff0000UL);                /* blue */
    bgnpolygon();
    square_vertices(0);
    endpolygon();
    CHECK_RGB(centre(), 0, 0, 1);
    square(0, 0, 1);
    CHECK_RGB(centre(), 0.2, 0.2, 0.2);
    winclose(gid);
}

/* ---- two-sided lighting -------------------------------------------------- */

static void clockwise_square(double nz)
{
    nrm(0, 0, nz);
    bgnpolygon();
    vtx(-2, 2, 0);
    vtx(2, 2, 0);
    vtx(2, -2, 0);
    vtx(-2, -2, 0);
    endpolygon();
}

static void twoside_backmaterial(void)
{
    long gid = lit_window();
    short front = BARE_MATERIAL(DIFFUSE, 1, 0, 0);
    short back = BARE_MATERIAL(DIFFUSE, 0, 0, 1);
    short light = LIGHT_DEF(POSITION, 0, 0, 1, 0);
    short two = LMODEL_DEF(AMBIENT, 0, 0, 0, TWOSIDE, 1);
    /* Without TWOSIDE a clockwise polygon whose normal faces away is lit
     * from the front: N.L = -1, black. */
    bind(front, DARK_LMODEL(), light);
    lmbind(BACKMATERIAL, back);
    clockwise_square(-1);
    CHECK_RGB(centre(), 0, 0, 0);
    /* TWOSIDE: the back face takes BACKMATERIAL and the reversed normal,
     * (0,0,1): N.L = 1, blue. */
    lmbind(LMODEL, two);
    clockwise_square(-1);
    CHECK_RGB(centre(), 0, 0, 1);
    /* The front face keeps the front material. */
    square(0, 0, 1);
    CHECK_RGB(centre(), 1, 0, 0);
    /* Without a BACKMATERIAL the back face uses the front material. */
    lmbind(BACKMATERIAL, 0);
    clockwise_square(-1);
    CHECK_RGB(centre(), 1, 0, 0);
    winclose(gid);
}

/* ---- the surface-normal rule ------------------------------------------- */

static void surface_normal_after_vertices(void)
{
    /* The current normal (0,0,1) would give 1; the polygon's own normal
     * (0,0.6,0.8), given after its vertices just before pclos() as in
     * thesis Figure 4.4, gives N.L = 0.8 at every vertex. */
    const long models[2] = { FLAT, GOURAUD };
    long gid = lit_window();
    bind(BARE_MATERIAL(DIFFUSE, 1, 1, 1), DARK_LMODEL(),
         LIGHT_DEF(POSITION, 0, 0, 1, 0));
    for (int m = 0; m < 2; m++) {
        unsigned v;
        int n;
        shademodel(models[m]);
        czclear(0xff000000UL, getgdesc(GD_ZMAX));
        /* First a vertex-normal polygon (left), as Figure 4.4 has. */
        nrm(0, 0, 1);
        pmv(-3.5f, -1, 0);
        nrm(0, 0, 1);
        pdr(-2.5f, -1, 0);
        nrm(0, 0, 1);
        pdr(-2.5f, 1, 0);
        nrm(0, 0, 1);
        pdr(-3.5f, 1, 0);
        pclos();
        /* Then the surface-normal polygon. */
        old_square_open();
        nrm(0, 0.6, 0.8);
        pclos();
        n = fx_distinct(9, 9, 22, 22, &v);
        CHECK(n == 1, "%s: %d colours in the pmv/pdr polygon, want 1",
              models[m] == FLAT ? "FLAT" : "GOURAUD", n);
        CHECK_RGB(v, 0.8, 0.8, 0.8);
        CHECK_RGB(fx_pixel(2, 16), 1, 1, 1);
        /* The same with bgnpolygon: v3f x 4, n3f, endpolygon. */
        current_normal(0, 0, 1);
        bgnpolygon();
        square_vertices(0);
        nrm(0.6, 0, 0.8);
        endpolygon();
        n = fx_distinct(9, 9, 22, 22, &v);
        CHECK(n == 1, "%s: %d colours in the bgnpolygon polygon, want 1",
              models[m] == FLAT ? "FLAT" : "GOURAUD", n);
        CHECK_RGB(v, 0.8, 0.8, 0.8);
        /* No normal inside the polygon: the current one, (0,0.28,0.96). */
        current_normal(0, 0.28, 0.96);
        old_square_open();
        pclos();
        n = fx_distinct(9, 9, 22, 22, &v);
        CHECK(n == 1, "%d colours with the current normal", n);
        CHECK_RGB(v, 0.96, 0.96, 0.96);
    }
    winclose(gid);
}

/* A local light reads each vertex's own eye point, so one normal after a
 * polygon's vertices still lights them differently: the light over the
 * bottom-left corner gives N.L = 1 there and 1/sqrt(33) at the far corner
 * (L = (-4, -4, 1)).  The Figure 4.4 rule gives each vertex the normal
 * that follows, so the picture equals the one with that normal before
 * every vertex. */
static void surface_normal_after_vertices_local_light(void)
{
    unsigned after[16][16];
    long gid = lit_window();
    long differ = 0;
    bind(BARE_MATERIAL(DIFFUSE, 1, 1, 1), DARK_LMODEL(),
         LIGHT_DEF(POSITION, -2, -2, 1, 1));
    shademodel(GOURAUD);
    czclear(0xff000000UL, getgdesc(GD_ZMAX));
    current_normal(0, 0.6, 0.8);
    bgnpolygon();
    square_vertices(0);
    nrm(0, 0, 1);
    endpolygon();
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            after[y][x] = fx_pixel(8 + x, 8 + y);
    CHECK((after[0][0] & 0xff) > 0.85 * 255, "near corner %#x, want about 1",
          after[0][0]);
    CHECK((after[15][15] & 0xff) < 0.35 * 255,
          "far corner %#x, want about 1/sqrt(33)", after[15][15]);
    czclear(0xff000000UL, getgdesc(GD_ZMAX));
    bgnpolygon();
    nrm(0, 0, 1);
    vtx(-2, -2, 0);
    nrm(0, 0, 1);
    vtx(2, -2, 0);
    nrm(0, 0, 1);
    vtx(2, 2, 0);
    nrm(0, 0, 1);
    vtx(-2, 2, 0);
    endpolygon();
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            differ += fx_pixel(8 + x, 8 + y) != after[y][x];
    CHECK(differ == 0, "%ld pixels differ from normals before each vertex",
          differ);
    winclose(gid);
}

/* An old-style polygon with a normal before each of its four vertices. */
static void vertex_normal_polygon(const double p[4][2], const double n[4][3])
{
    for (int i = 0; i < 4; i++) {
        nrm(n[i][0], n[i][1], n[i][2]);
        if (i == 0)
            pmv((Coord)p[i][0], (Coord)p[i][1], 0);
        else
            pdr((Coord)p[i][0], (Coord)p[i][1], 0);
    }
    pclos();
}

static void vertex_normal_polygon_unchanged(void)
{
    /* Normals with N.L = 1, 0.8, 0.6, 0.4 at the four corners of the
     * square -3.5..3.5 (pixels 2..29). */
    const double n[4][3] = { { 0, 0, 1 }, { 0.6, 0, 0.8 }, { 0.8, 0, 0.6 },
                             { 0.916515, 0, 0.4 } };
    const double p[4][2] = { { -3.5, -3.5 }, { 3.5, -3.5 }, { 3.5, 3.5 },
                             { -3.5, 3.5 } };
    const int corner[4][2] = { { 2, 2 }, { 29, 2 }, { 29, 29 }, { 2, 29 } };
    long gid = lit_window();
    unsigned v;
    int distinct;
    bind(BARE_MATERIAL(DIFFUSE, 1, 1, 1), DARK_LMODEL(),
         LIGHT_DEF(POSITION, 0, 0, 1, 0));
    shademodel(GOURAUD);
    vertex_normal_polygon(p, n);
    /* Each corner pixel (centre 1/8 unit in from the vertex) is within a
     * few levels of its vertex's colour. */
    for (int i = 0; i < 4; i++) {
        unsigned px = fx_pixel(corner[i][0], corner[i][1]);
        double want = n[i][2];
        CHECK(fabs(fx_chan(px, 0) - 255 * want) <= 8,
              "corner %d: red %d, want about %.0f", i, fx_chan(px, 0),
              255 * want);
    }
    distinct = fx_distinct(2, 2, 29, 29, &v);
    CHECK(distinct > 20, "only %d colours: not Gouraud shaded", distinct);
    /* FLAT: the whole polygon takes the last vertex's colour, 0.4. */
    shademodel(FLAT);
    czclear(0xff000000UL, getgdesc(GD_ZMAX));
    vertex_normal_polygon(p, n);
    distinct = fx_distinct(2, 2, 29, 29, &v);
    CHECK(distinct == 1, "FLAT: %d colours", distinct);
    CHECK_RGB(v, 0.4, 0.4, 0.4);
    winclose(gid);
}

/* ---- flat shading takes the last vertex ----------------------------------- */

/* bgnpolygon with vertex i coloured cols[(i + shift) % 4]. */
static void coloured_polygon(const float p[][2], int n,
                             const unsigned long cols[4], int shift)
{
    bgnpolygon();
    for (int i = 0; i < n; i++) {
        cpack(cols[(i + shift) % 4]);
        v2f(p[i]);
    }
    endpolygon();
}

static void flat_takes_last_vertex(void)
{
    /* Lighting off, default MSINGLE pixel coordinates. */
    const unsigned long cols[4] = { 0xff0000ffUL, 0xff00ff00UL, 0xffff0000UL,
                                    0xff20a0e0UL };
    const float p[4][2] = { { 4, 4 }, { 27, 4 }, { 27, 27 }, { 4, 27 } };
    long gid = fx_open(32, 32, 0);
    unsigned v;
    int n;
    shademodel(FLAT);
    coloured_polygon(p, 4, cols, 0);
    n = fx_distinct(6, 6, 25, 25, &v);
    CHECK(n == 1 && v == (0xff000000u | (unsigned)cols[3]),
          "bgnpolygon: %d colours, first 0x%08x, want all 0x%08lx", n, v,
          cols[3]);
    /* Old style, and a triangle. */
    czclear(0xff000000UL, getgdesc(GD_ZMAX));
    for (int i = 0; i < 4; i++) {
        cpack(cols[(i + 2) % 4]);
        if (i == 0)
            pmv2(p[i][0], p[i][1]);
        else
            pdr2(p[i][0], p[i][1]);
    }
    pclos();
    n = fx_distinct(6, 6, 25, 25, &v);
    CHECK(n == 1 && v == (0xff000000u | (unsigned)cols[1]),
          "pmv/pdr: %d colours, first 0x%08x, want all 0x%08lx", n, v,
          cols[1]);
    czclear(0xff000000UL, getgdesc(GD_ZMAX));
    coloured_polygon(p, 3, cols, 3);     /* colours 3, 0, 1 */
    CHECK(fx_pixel(20, 8) == (0xff000000u | (unsigned)cols[1]),
          "triangle: 0x%08x, want 0x%08lx", fx_pixel(20, 8), cols[1]);
    /* GOURAUD blends the same colours. */
    shademodel(GOURAUD);
    coloured_polygon(p, 4, cols, 0);
    n = fx_distinct(6, 6, 25, 25, &v);
    CHECK(n > 20, "GOURAUD: only %d colours", n);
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
    TEST_RUN(light_position_taken_at_lmbind);
    TEST_RUN(normals_by_inverse_transpose);
    TEST_RUN(lighting_only_in_mviewing);
    TEST_RUN(material_or_lmodel_zero_turns_it_off);
    TEST_RUN(lmbind_undefined_warns_once_binds_zero);
    TEST_RUN(lmdef_index_zero_refused);
    TEST_RUN(lmcolor_modes);
    TEST_RUN(twoside_backmaterial);
    TEST_RUN(surface_normal_after_vertices);
    TEST_RUN(surface_normal_after_vertices_local_light);
    TEST_RUN(vertex_normal_polygon_unchanged);
    TEST_RUN(flat_takes_last_vertex);
    return test_finish();
}
