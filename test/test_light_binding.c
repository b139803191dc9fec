/* SPDX-License-Identifier: MIT */
/*
 * test_light_binding.c - the lighting stage against colours computed here by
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
 * This program: when lighting applies (lmbind, MVIEWING, normals,
 * lmcolor, two-sided lighting, the surface-normal rule, flat shading).
 */
#include "glfix.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include "light_help.h"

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
    lt_nrm(nx, ny, nz);
    bgnpoint();
    fx_vtx3(-3.9, -3.9, 0);
    endpoint();
}

/* ---- what the matrices do to lights and normals ------------------------- */

static void light_position_taken_at_lmbind(void)
{
    long gid = lt_lit_window();
    short light = LIGHT_DEF(POSITION, 0, 0, 1, 0);
    lt_bind(BARE_MATERIAL(DIFFUSE, 1, 1, 1), DARK_LMODEL(), 0);
    /* Bound under rot(90,'x'): (0,0,1,0) becomes (0,-1,0,0) in eye space
     * (about x, z turns towards -y). */
    rot(90, 'x');
    lmbind(LIGHT0, light);
    /* Moving the matrix after lmbind does not move the light. */
    loadmatrix(lt_identity);
    lt_square(0, -1, 0);
    CHECK_RGB(lt_centre(), 1, 1, 1);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0, 0, 0);
    /* Binding again under the identity puts it back at +z. */
    lmbind(LIGHT0, light);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 1, 1, 1);
    lt_square(0, -1, 0);
    CHECK_RGB(lt_centre(), 0, 0, 0);
    winclose(gid);
}

static void normals_by_inverse_transpose(void)
{
    long gid = lt_lit_window();
    short mat = BARE_MATERIAL(DIFFUSE, 1, 1, 1), lm = DARK_LMODEL();
    double n[3];
    /* scale(1,1,1e-4), N = (0,0.6,0.8), L = (0,0.6,0.8):
     * inverse transpose diag(1,1,1e4): N' = (0, 0.6, 8000)/|.|, N'.L =
     * 0.80005.  (The matrix itself would give (0,1,0)-ish, N.L = 0.6; no
     * renormalisation would clamp to 1.) */
    lt_bind(mat, lm, LIGHT_DEF(POSITION, 0, 3, 4, 0));
    scale(1, 1, 1e-4f);
    lt_square(0, 0.6, 0.8);
    n[0] = 0;
    n[1] = 0.6;
    n[2] = 8000;
    igl_normalize3(n);
    {
        double d = 0.6 * n[1] + 0.8 * n[2];
        CHECK_RGB(lt_centre(), d, d, d);
    }
    /* scale(2,1,1), N = (1,0,1)/sqrt2, L = (0,0,1): N' = (0.5,0,1)/|.|,
     * N'.L = 0.894427 (the matrix itself: 0.447; unnormalised: 0.707). */
    loadmatrix(lt_identity);
    lmbind(LIGHT0, LIGHT_DEF(POSITION, 0, 0, 1, 0));
    scale(2, 1, 1);
    lt_square(1 / sqrt(2.0), 0, 1 / sqrt(2.0));
    CHECK_RGB(lt_centre(), 0.894427, 0.894427, 0.894427);
    /* A rotation turns the normal with the geometry: rot(90,'y') takes
     * (-1,0,0) to (0,0,1), and the square in the y-z plane to z = 0. */
    loadmatrix(lt_identity);
    rot(90, 'y');
    lt_nrm(-1, 0, 0);
    bgnpolygon();
    fx_vtx3(0, -2, 2);
    fx_vtx3(0, -2, -2);
    fx_vtx3(0, 2, -2);
    fx_vtx3(0, 2, 2);
    endpolygon();
    CHECK_RGB(lt_centre(), 1, 1, 1);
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
    lt_square(0, 0, 1);                    /* the normal comes last: lit */
}

/* Draws coloured_square() and checks its centre: lit to grey level, or
 * the unlit colour for UNLIT. */
#define UNLIT (-1.0)
#define EXPECT_SQUARE(level)                                               \
    do {                                                                   \
        double level_ = (level);                                           \
        coloured_square();                                                 \
        if (level_ < 0)                                                    \
            CHECK_RGB(lt_centre(), UNLIT_R, UNLIT_G, UNLIT_B);                \
        else                                                               \
            CHECK_RGB(lt_centre(), level_, level_, level_);                   \
    } while (0)

static void lighting_only_in_mviewing(void)
{
    long gid = lt_lit_window();
    lt_bind(BARE_MATERIAL(DIFFUSE, 0.5f, 0.5f, 0.5f), DARK_LMODEL(),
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
    long gid = lt_lit_window();
    short mat = BARE_MATERIAL(DIFFUSE, 0.5f, 0.5f, 0.5f), lm = DARK_LMODEL();
    lt_bind(mat, lm, LIGHT_DEF(POSITION, 0, 0, 1, 0));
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
    gid = lt_lit_window();
    EXPECT_SQUARE(UNLIT);
    winclose(gid);
}

static void lmbind_undefined_warns_once_binds_zero(void)
{
    long gid = lt_lit_window();
    short mat = BARE_MATERIAL(DIFFUSE, 0.25f, 0.25f, 0.25f),
          light = LIGHT_DEF(POSITION, 0, 0, 1, 0);
    long before;
    lt_bind(mat, DARK_LMODEL(), light);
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
    long gid = lt_lit_window();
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
    lt_bind(0, DARK_LMODEL(), LIGHT_DEF(POSITION, 0, 0, 1, 0));
    EXPECT_SQUARE(UNLIT);
    fx_warn_end();
    winclose(gid);
}

/* ---- lmcolor ------------------------------------------------------------ */

static void lmcolor_modes(void)
{
    long gid = lt_lit_window();
    /* Baseline: diffuse 0.2 under a white light along N, lmodel ambient
     * 0.5 on material ambient 0, specular 0 with SHININESS 10 (N = H). */
    short mat = BARE_MATERIAL(DIFFUSE, 0.2f, 0.2f, 0.2f, SHININESS, 10);
    const double c40 = 0x40 / 255.0, c80 = 0x80 / 255.0, c30 = 0x30 / 255.0;
    lt_bind(mat, LMODEL_DEF(AMBIENT, 0.5f, 0.5f, 0.5f),
            LIGHT_DEF(POSITION, 0, 0, 1, 0));
    cpack(0xff00ff00UL);                /* current colour: green */
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.2, 0.2, 0.2);

    /* LMC_DIFFUSE: cpack sets the diffuse, even after the normal. */
    lmcolor(LMC_DIFFUSE);
    lt_nrm(0, 0, 1);
    cpack(0xff0080ffUL);                /* (1, 0.502, 0) */
    bgnpolygon();
    lt_square_vertices(0);
    endpolygon();
    CHECK_RGB(lt_centre(), 1, c80, 0);
    lt_square(0, 0, 1);                    /* it stays in the material */
    CHECK_RGB(lt_centre(), 1, c80, 0);
    /* Binding a material loses the change. */
    lmbind(MATERIAL, mat);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.2, 0.2, 0.2);

    /* LMC_EMISSION, LMC_AMBIENT, LMC_SPECULAR, LMC_AD. */
    lmcolor(LMC_EMISSION);
    cpack(0xff000040UL);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.2 + c40, 0.2, 0.2);
    lmbind(MATERIAL, mat);
    lmcolor(LMC_AMBIENT);
    cpack(0xff404040UL);                /* + 0.5 * 0.251 */
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.2 + 0.5 * c40, 0.2 + 0.5 * c40, 0.2 + 0.5 * c40);
    lmbind(MATERIAL, mat);
    lmcolor(LMC_SPECULAR);
    cpack(0xff303030UL);                /* N.H = 1: + Cms */
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.2 + c30, 0.2 + c30, 0.2 + c30);
    lmbind(MATERIAL, mat);
    lmcolor(LMC_AD);
    cpack(0xff808080UL);                /* 0.5 * 0.502 + 0.502 */
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 1.5 * c80, 1.5 * c80, 1.5 * c80);
    lmbind(MATERIAL, mat);

    /* LMC_NULL ignores colour commands altogether. */
    lmcolor(LMC_NULL);
    cpack(0xff0000ffUL);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.2, 0.2, 0.2);
    /* None of the colour commands since the green one changed the
     * current colour: unlit, the square is green. */
    lmbind(MATERIAL, 0);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0, 1, 0);
    lmbind(MATERIAL, mat);

    /* LMC_COLOR: a colour last before a vertex means the vertex is
     * coloured, a normal last means it is lit. */
    lmcolor(LMC_COLOR);
    lt_nrm(0, 0, 1);
    cpack(0xffff0000UL);                /* blue */
    bgnpolygon();
    lt_square_vertices(0);
    endpolygon();
    CHECK_RGB(lt_centre(), 0, 0, 1);
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 0.2, 0.2, 0.2);
    winclose(gid);
}

/* ---- two-sided lighting -------------------------------------------------- */

static void clockwise_square(double nz)
{
    lt_nrm(0, 0, nz);
    bgnpolygon();
    fx_vtx3(-2, 2, 0);
    fx_vtx3(2, 2, 0);
    fx_vtx3(2, -2, 0);
    fx_vtx3(-2, -2, 0);
    endpolygon();
}

static void twoside_backmaterial(void)
{
    long gid = lt_lit_window();
    short front = BARE_MATERIAL(DIFFUSE, 1, 0, 0);
    short back = BARE_MATERIAL(DIFFUSE, 0, 0, 1);
    short light = LIGHT_DEF(POSITION, 0, 0, 1, 0);
    short two = LMODEL_DEF(AMBIENT, 0, 0, 0, TWOSIDE, 1);
    /* Without TWOSIDE a clockwise polygon whose normal faces away is lit
     * from the front: N.L = -1, black. */
    lt_bind(front, DARK_LMODEL(), light);
    lmbind(BACKMATERIAL, back);
    clockwise_square(-1);
    CHECK_RGB(lt_centre(), 0, 0, 0);
    /* TWOSIDE: the back face takes BACKMATERIAL and the reversed normal,
     * (0,0,1): N.L = 1, blue. */
    lmbind(LMODEL, two);
    clockwise_square(-1);
    CHECK_RGB(lt_centre(), 0, 0, 1);
    /* The front face keeps the front material. */
    lt_square(0, 0, 1);
    CHECK_RGB(lt_centre(), 1, 0, 0);
    /* Without a BACKMATERIAL the back face uses the front material. */
    lmbind(BACKMATERIAL, 0);
    clockwise_square(-1);
    CHECK_RGB(lt_centre(), 1, 0, 0);
    winclose(gid);
}

/* ---- the surface-normal rule ------------------------------------------- */

static void surface_normal_after_vertices(void)
{
    /* The current normal (0,0,1) would give 1; the polygon's own normal
     * (0,0.6,0.8), given after its vertices just before pclos() as in
     * thesis Figure 4.4, gives N.L = 0.8 at every vertex. */
    const long models[2] = { FLAT, GOURAUD };
    long gid = lt_lit_window();
    lt_bind(BARE_MATERIAL(DIFFUSE, 1, 1, 1), DARK_LMODEL(),
            LIGHT_DEF(POSITION, 0, 0, 1, 0));
    for (int m = 0; m < 2; m++) {
        unsigned v;
        int n;
        shademodel(models[m]);
        czclear(0xff000000UL, getgdesc(GD_ZMAX));
        /* First a vertex-normal polygon (left), as Figure 4.4 has. */
        lt_nrm(0, 0, 1);
        pmv(-3.5f, -1, 0);
        lt_nrm(0, 0, 1);
        pdr(-2.5f, -1, 0);
        lt_nrm(0, 0, 1);
        pdr(-2.5f, 1, 0);
        lt_nrm(0, 0, 1);
        pdr(-3.5f, 1, 0);
        pclos();
        /* Then the surface-normal polygon. */
        old_square_open();
        lt_nrm(0, 0.6, 0.8);
        pclos();
        n = fx_distinct(9, 9, 22, 22, &v);
        CHECK(n == 1, "%s: %d colours in the pmv/pdr polygon, want 1",
              models[m] == FLAT ? "FLAT" : "GOURAUD", n);
        CHECK_RGB(v, 0.8, 0.8, 0.8);
        CHECK_RGB(fx_pixel(2, 16), 1, 1, 1);
        /* The same with bgnpolygon: v3f x 4, n3f, endpolygon. */
        current_normal(0, 0, 1);
        bgnpolygon();
        lt_square_vertices(0);
        lt_nrm(0.6, 0, 0.8);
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
    long gid = lt_lit_window();
    long differ = 0;
    lt_bind(BARE_MATERIAL(DIFFUSE, 1, 1, 1), DARK_LMODEL(),
            LIGHT_DEF(POSITION, -2, -2, 1, 1));
    shademodel(GOURAUD);
    czclear(0xff000000UL, getgdesc(GD_ZMAX));
    current_normal(0, 0.6, 0.8);
    bgnpolygon();
    lt_square_vertices(0);
    lt_nrm(0, 0, 1);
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
    lt_nrm(0, 0, 1);
    fx_vtx3(-2, -2, 0);
    lt_nrm(0, 0, 1);
    fx_vtx3(2, -2, 0);
    lt_nrm(0, 0, 1);
    fx_vtx3(2, 2, 0);
    lt_nrm(0, 0, 1);
    fx_vtx3(-2, 2, 0);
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
        lt_nrm(n[i][0], n[i][1], n[i][2]);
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
    long gid = lt_lit_window();
    unsigned v;
    int distinct;
    lt_bind(BARE_MATERIAL(DIFFUSE, 1, 1, 1), DARK_LMODEL(),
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
