/* SPDX-License-Identifier: MIT */
/*
 * test_matrix.c - the matrix and viewing calls against matrices computed
 * here from their definitions (docs/design.md "Coordinates and
 * matrices"):
 *
 *   row vectors, p' = p M, every call pre-multiplies (M = T M), so
 *   translate lands in m[3][0..2]; angles in tenths of degrees (rot:
 *   degrees); perspective/ortho/window are gluPerspective/glOrtho/
 *   glFrustum in row-vector layout; lookat puts the eye at the origin,
 *   the reference point on -z, world +y up; polarview = translate(0,0,-d)
 *   rotate(-twist,'z') rotate(-inc,'x') rotate(-azim,'z').
 *
 * The expected values come from glfix.c's small matrix toolkit or are
 * written out by hand; nothing here asks lib/vertex/matrix.c for an answer.
 */
#include "glfix.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define TOL 1e-5

static const Matrix IDENTITY = {
    { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 }
};

/* A small RGB window in MVIEWING with an identity ModelView. */
static long viewing_window(void)
{
    long gid = fx_open(64, 48, 0);
    mmode(MVIEWING);
    loadmatrix(IDENTITY);
    return gid;
}

static void current(fx_mat out)
{
    Matrix m;
    getmatrix(m);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            out[i][j] = m[i][j];
}

static void check_current(const fx_mat want, double tol, const char *what)
{
    Matrix m;
    getmatrix(m);
    CHECK_MAT(m, want, tol, what);
}

/* ---- transformations ------------------------------------------------ */

static void translate_lands_in_last_row(void)
{
    long gid = viewing_window();
    fx_mat want = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 },
                    { 1.5, -2, 3.25, 1 } };
    translate(1.5f, -2.0f, 3.25f);
    check_current(want, TOL, "translate(1.5,-2,3.25)");
    winclose(gid);
}

static void rotate_axes_and_sign(void)
{
    /* Right-hand rule, rows = images of the axes:
     * 90 deg about z: x -> y, y -> -x; about x: y -> z, z -> -y;
     * about y: z -> x, x -> -z. */
    const fx_mat rz = { { 0, 1, 0, 0 }, { -1, 0, 0, 0 }, { 0, 0, 1, 0 },
                        { 0, 0, 0, 1 } };
    const fx_mat rx = { { 1, 0, 0, 0 }, { 0, 0, 1, 0 }, { 0, -1, 0, 0 },
                        { 0, 0, 0, 1 } };
    const fx_mat ry = { { 0, 0, -1, 0 }, { 0, 1, 0, 0 }, { 1, 0, 0, 0 },
                        { 0, 0, 0, 1 } };
    const struct { char axis; const fx_mat *want; } cases[] = {
        { 'z', &rz }, { 'Z', &rz }, { 'x', &rx }, { 'X', &rx },
        { 'y', &ry }, { 'Y', &ry },
    };
    long gid = viewing_window();
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char what[64];
        loadmatrix(IDENTITY);
        rotate(900, cases[i].axis);
        snprintf(what, sizeof what, "rotate(900, '%c')", cases[i].axis);
        check_current(*cases[i].want, TOL, what);
    }
    /* A point turns the right way: (1,0,0) about z by +90 is (0,1,0). */
    {
        fx_mat m;
        double p[4] = { 1, 0, 0, 1 }, q[4];
        loadmatrix(IDENTITY);
        rotate(900, 'z');
        current(m);
        fx_apply(m, p, q);
        CHECK_NEAR(q[0], 0, TOL, "x of (1,0,0) turned 90 about z");
        CHECK_NEAR(q[1], 1, TOL, "y of (1,0,0) turned 90 about z");
    }
    winclose(gid);
}

static void rotate_takes_tenths_rot_takes_degrees(void)
{
    long gid = viewing_window();
    fx_mat want;
    double c = cos(30.0 * 3.14159265358979323846 / 180.0), s = 0.5;
    /* 30 degrees about z: row 0 = (cos, sin), row 1 = (-sin, cos). */
    fx_identity(want);
    want[0][0] = c;
    want[0][1] = s;
    want[1][0] = -s;
    want[1][1] = c;
    rotate(300, 'z');
    check_current(want, TOL, "rotate(300,'z')");
    loadmatrix(IDENTITY);
    rot(30.0f, 'z');
    check_current(want, TOL, "rot(30.0,'z')");
    loadmatrix(IDENTITY);
    rot(30.0f, 'Z');
    check_current(want, TOL, "rot(30.0,'Z')");
    /* Negative angles turn the other way; 1.5 degrees is 15 tenths. */
    loadmatrix(IDENTITY);
    rotate(-300, 'z');
    want[0][1] = -s;
    want[1][0] = s;
    check_current(want, TOL, "rotate(-300,'z')");
    loadmatrix(IDENTITY);
    rotate(15, 'x');
    fx_rotation(want, 1.5, 'x');
    check_current(want, TOL, "rotate(15,'x') is 1.5 degrees");
    winclose(gid);
}

static void scale_on_the_diagonal(void)
{
    long gid = viewing_window();
    fx_mat want = { { 2, 0, 0, 0 }, { 0, -3, 0, 0 }, { 0, 0, 0.5, 0 },
                    { 0, 0, 0, 1 } };
    scale(2, -3, 0.5f);
    check_current(want, TOL, "scale(2,-3,0.5)");
    winclose(gid);
}

static void calls_premultiply(void)
{
    long gid = viewing_window();
    /* translate then rotate: M = Rz(90) T(1,0,0), so a point is rotated
     * first and translated after: (1,0,0) -> (0,1,0) -> (1,1,0). */
    const fx_mat tr = { { 0, 1, 0, 0 }, { -1, 0, 0, 0 }, { 0, 0, 1, 0 },
                        { 1, 0, 0, 1 } };
    /* rotate then translate: M = T R, translation turned: (0,1,0). */
    const fx_mat rt = { { 0, 1, 0, 0 }, { -1, 0, 0, 0 }, { 0, 0, 1, 0 },
                        { 0, 1, 0, 1 } };
    fx_mat m;
    double p[4] = { 1, 0, 0, 1 }, q[4];
    translate(1, 0, 0);
    rotate(900, 'z');
    check_current(tr, TOL, "translate(1,0,0); rotate(900,'z')");
    current(m);
    fx_apply(m, p, q);
    CHECK(fabs(q[0] - 1) < TOL && fabs(q[1] - 1) < TOL,
          "(1,0,0) went to (%g,%g,%g), want (1,1,0)", q[0], q[1], q[2]);
    loadmatrix(IDENTITY);
    rotate(900, 'z');
    translate(1, 0, 0);
    check_current(rt, TOL, "rotate(900,'z'); translate(1,0,0)");
    current(m);
    fx_apply(m, p, q);
    CHECK(fabs(q[0]) < TOL && fabs(q[1] - 2) < TOL,
          "(1,0,0) went to (%g,%g,%g), want (0,2,0)", q[0], q[1], q[2]);
    winclose(gid);
}

/* ---- projections ------------------------------------------------------ */

static void perspective_matrix(void)
{
    long gid = fx_open(64, 48, 0);
    /* gluPerspective(60, 1.5, 1, 100) in row-vector layout:
     * f = cot(30 deg) = 1.7320508; [0][0] = f/aspect, [1][1] = f,
     * [2][2] = (far+near)/(near-far), [2][3] = -1,
     * [3][2] = 2 far near/(near-far), [3][3] = 0. */
    const fx_mat want = { { 1.7320508 / 1.5, 0, 0, 0 },
                          { 0, 1.7320508, 0, 0 },
                          { 0, 0, 101.0 / -99.0, -1 },
                          { 0, 0, 200.0 / -99.0, 0 } };
    fx_mat mine;
    /* MSINGLE: the projection replaces the single matrix. */
    translate(5, 5, 5);
    perspective(600, 1.5f, 1.0f, 100.0f);
    check_current(want, 1e-5, "perspective(600,1.5,1,100) in MSINGLE");
    fx_perspective(mine, 60, 1.5, 1, 100);
    {
        Matrix m;
        getmatrix(m);
        CHECK_MAT(m, mine, 1e-5, "perspective vs the toolkit's");
    }
    /* A point at the near plane's top edge maps to NDC y = +1, z = -1. */
    {
        double p[4] = { 0, tan(30.0 * 3.14159265358979323846 / 180.0), -1,
                        1 }, q[4];
        fx_mat m;
        current(m);
        fx_apply(m, p, q);
        CHECK_NEAR(q[1] / q[3], 1.0, 1e-5, "NDC y at the top of near");
        CHECK_NEAR(q[2] / q[3], -1.0, 1e-5, "NDC z at the near plane");
    }
    winclose(gid);
}

static void ortho_ortho2_window(void)
{
    long gid = fx_open(64, 48, 0);
    /* glOrtho(-2, 6, -1, 3, 0.5, 10): 2/(r-l), 2/(t-b), -2/(f-n) on the
     * diagonal, -(r+l)/(r-l), -(t+b)/(t-b), -(f+n)/(f-n) in row 3. */
    const fx_mat o = { { 0.25, 0, 0, 0 }, { 0, 0.5, 0, 0 },
                       { 0, 0, -2.0 / 9.5, 0 },
                       { -0.5, -0.5, -10.5 / 9.5, 1 } };
    /* ortho2(0, 10, 0, 20) = ortho(0, 10, 0, 20, -1, 1). */
    const fx_mat o2 = { { 0.2, 0, 0, 0 }, { 0, 0.1, 0, 0 }, { 0, 0, -1, 0 },
                        { -1, -1, 0, 1 } };
    /* glFrustum(-1, 2, -0.5, 1.5, 1, 11): 2n/(r-l), 2n/(t-b) on the
     * diagonal, (r+l)/(r-l), (t+b)/(t-b), -(f+n)/(f-n), -1 in row 2,
     * -2fn/(f-n) in row 3. */
    const fx_mat w = { { 2.0 / 3.0, 0, 0, 0 }, { 0, 1, 0, 0 },
                       { 1.0 / 3.0, 0.5, -1.2, -1 }, { 0, 0, -2.2, 0 } };
    ortho(-2, 6, -1, 3, 0.5f, 10);
    check_current(o, 1e-6, "ortho(-2,6,-1,3,0.5,10)");
    ortho2(0, 10, 0, 20);
    check_current(o2, 1e-6, "ortho2(0,10,0,20)");
    window(-1, 2, -0.5f, 1.5f, 1, 11);
    check_current(w, 1e-6, "window(-1,2,-0.5,1.5,1,11)");
    winclose(gid);
}

static void default_projection_addresses_pixel_centres(void)
{
    /* A new window: viewport(0, w-1, 0, h-1) and, in MSINGLE,
     * ortho2(-0.5, w-0.5, -0.5, h-0.5). */
    long gid = fx_open(64, 48, 0);
    const fx_mat want = { { 2.0 / 64, 0, 0, 0 }, { 0, 2.0 / 48, 0, 0 },
                          { 0, 0, -1, 0 },
                          { -63.0 / 64, -47.0 / 48, 0, 1 } };
    Screencoord l, r, b, t;
    check_current(want, 1e-6, "default ortho2(-0.5,63.5,-0.5,47.5)");
    getviewport(&l, &r, &b, &t);
    CHECK(l == 0 && r == 63 && b == 0 && t == 47,
          "default viewport (%d %d %d %d), want (0 63 0 47)", l, r, b, t);
    /* pnt2i(5, 7) lights exactly pixel (5, 7). */
    cpack(0xffffffffUL);
    pnt2i(5, 7);
    CHECK(fx_pixel(5, 7) == 0xffffffffu, "pixel (5,7) = 0x%08x",
          fx_pixel(5, 7));
    CHECK(fx_count_not(0xff000000u) == 1, "%ld pixels drawn, want 1",
          fx_count_not(0xff000000u));
    winclose(gid);
}

/* ---- lookat and polarview --------------------------------------------- */

static void transformed(const double p[3], double out[4])
{
    fx_mat m;
    double in[4] = { p[0], p[1], p[2], 1 };
    current(m);
    fx_apply(m, in, out);
}

static void lookat_eye_space(void)
{
    long gid = viewing_window();
    double eye[3] = { 10, 5, 0 }, ref[3] = { 0, 0, 0 }, q[4];
    double above[3] = { 10, 6, 0 };
    fx_mat want;
    /* Along -z from (1,2,3): only a translation. */
    {
        fx_mat t;
        fx_translation(t, -1, -2, -3);
        lookat(1, 2, 3, 1, 2, -7, 0);
        check_current(t, TOL, "lookat(1,2,3, 1,2,-7, 0)");
    }
    /* From (10,5,0) to the origin, worked by hand: forward
     * (-10,-5,0)/sqrt(125); right = forward x (0,1,0) = (0,0,-1);
     * up = back x right = (-5,10,0)/sqrt(125); eye = (p - v)[r u b]. */
    {
        const double k = 1.0 / sqrt(125.0);
        const fx_mat hand = {
            { 0, -5 * k, 10 * k, 0 },
            { 0, 10 * k, 5 * k, 0 },
            { -1, 0, 0, 0 },
            { 0, 0, -sqrt(125.0), 1 }
        };
        loadmatrix(IDENTITY);
        lookat(10, 5, 0, 0, 0, 0, 0);
        check_current(hand, 1e-5, "lookat(10,5,0, 0,0,0, 0) by hand");
        fx_lookat(want, eye, ref, 0);
        check_current(want, 1e-5, "lookat(10,5,0, 0,0,0, 0) by toolkit");
    }
    transformed(eye, q);
    CHECK(fabs(q[0]) < 1e-5 && fabs(q[1]) < 1e-5 && fabs(q[2]) < 1e-5,
          "the viewpoint maps to (%g,%g,%g), want the origin", q[0], q[1],
          q[2]);
    transformed(ref, q);
    CHECK(fabs(q[0]) < 1e-5 && fabs(q[1]) < 1e-5 &&
          fabs(q[2] + sqrt(125.0)) < 1e-4,
          "the reference point maps to (%g,%g,%g), want (0,0,-11.18)", q[0],
          q[1], q[2]);
    /* World +y is up on the screen: a point above the eye has x = 0 and
     * y > 0 in eye space. */
    transformed(above, q);
    CHECK(fabs(q[0]) < 1e-5 && q[1] > 0.5,
          "a point above the viewpoint maps to (%g,%g,%g)", q[0], q[1], q[2]);
    winclose(gid);
}

static void lookat_twist_sign(void)
{
    long gid = viewing_window();
    double px[3] = { 1, 0, 0 }, q[4];
    double eye[3] = { 0, 0, 5 }, ref[3] = { 0, 0, 0 };
    fx_mat want;
    /* lookat(3G): twist is a right-hand rotation of the viewer about the
     * line of sight; turning the viewer by +90 turns the scene by -90,
     * so world +x appears at eye -y. */
    lookat(0, 0, 5, 0, 0, 0, 900);
    transformed(px, q);
    CHECK(fabs(q[0]) < 1e-5 && fabs(q[1] + 1) < 1e-5 && fabs(q[2] + 5) < 1e-5,
          "twist 900: world (1,0,0) maps to (%g,%g,%g), want (0,-1,-5)",
          q[0], q[1], q[2]);
    fx_lookat(want, eye, ref, 900);
    check_current(want, 1e-5, "lookat(0,0,5, 0,0,0, 900)");
    loadmatrix(IDENTITY);
    lookat(0, 0, 5, 0, 0, 0, -450);
    fx_lookat(want, eye, ref, -450);
    check_current(want, 1e-5, "lookat(0,0,5, 0,0,0, -450)");
    winclose(gid);
}

static void lookat_straight_down(void)
{
    long gid = viewing_window();
    double eye[3] = { 0, 10, 0 }, ref[3] = { 0, 0, 0 };
    double origin[3] = { 0, 0, 0 }, north[3] = { 0, 0, -1 }, east[3] = {
        1, 0, 0 }, q[4];
    fx_mat m, want;
    lookat(0, 10, 0, 0, 0, 0, 0);
    current(m);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            CHECK(isfinite(m[i][j]), "m[%d][%d] = %g", i, j, m[i][j]);
    transformed(origin, q);
    CHECK(fabs(q[0]) < 1e-5 && fabs(q[1]) < 1e-5 && fabs(q[2] + 10) < 1e-5,
          "looking down, the reference point maps to (%g,%g,%g)", q[0], q[1],
          q[2]);
    /* design.md: world -z is the top of the screen looking down. */
    transformed(north, q);
    CHECK(fabs(q[0]) < 1e-5 && fabs(q[1] - 1) < 1e-5,
          "world (0,0,-1) maps to (%g,%g,%g), want screen up", q[0], q[1],
          q[2]);
    transformed(east, q);
    CHECK(fabs(q[0] - 1) < 1e-5 && fabs(q[1]) < 1e-5,
          "world (1,0,0) maps to (%g,%g,%g), want screen right", q[0], q[1],
          q[2]);
    fx_lookat(want, eye, ref, 0);
    check_current(want, 1e-5, "lookat straight down");
    winclose(gid);
}

static void polarview_is_its_composition(void)
{
    const struct { double d; int az, inc, tw; } cases[] = {
        { 5, 300, 450, 150 }, { 12.5, -900, 600, 0 }, { 3, 0, 0, 0 },
        { 8, 1350, -200, 700 },
    };
    long gid = viewing_window();
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fx_mat t, a, b, c, want;
        char what[96];
        /* The calls translate(0,0,-d); rotate(-tw,'z'); rotate(-inc,'x');
         * rotate(-az,'z') pre-multiply in turn, so the matrix is
         * Rz(-az) Rx(-inc) Rz(-tw) T(0,0,-d). */
        fx_translation(t, 0, 0, -cases[i].d);
        fx_rotation(a, -cases[i].az / 10.0, 'z');
        fx_rotation(b, -cases[i].inc / 10.0, 'x');
        fx_rotation(c, -cases[i].tw / 10.0, 'z');
        fx_mul(want, a, b);
        fx_mul(want, want, c);
        fx_mul(want, want, t);
        loadmatrix(IDENTITY);
        polarview((Coord)cases[i].d, (Angle)cases[i].az, (Angle)cases[i].inc,
                  (Angle)cases[i].tw);
        snprintf(what, sizeof what, "polarview(%g,%d,%d,%d)", cases[i].d,
                 cases[i].az, cases[i].inc, cases[i].tw);
        check_current(want, 1e-5, what);
        /* ... and the library's own calls agree. */
        loadmatrix(IDENTITY);
        translate(0, 0, -(Coord)cases[i].d);
        rotate((Angle)-cases[i].tw, 'z');
        rotate((Angle)-cases[i].inc, 'x');
        rotate((Angle)-cases[i].az, 'z');
        check_current(want, 1e-5, "the translate/rotate composition");
    }
    /* polarview(d, 0, 0, 0): the viewpoint is at (0,0,d) looking at the
     * origin, which lands at (0,0,-d). */
    {
        double o[3] = { 0, 0, 0 }, q[4];
        loadmatrix(IDENTITY);
        polarview(7, 0, 0, 0);
        transformed(o, q);
        CHECK(fabs(q[2] + 7) < 1e-5, "origin at eye z %g, want -7", q[2]);
    }
    winclose(gid);
}

/* ---- stacks and modes ------------------------------------------------- */

static void push_pop_and_overflow(void)
{
    long gid = viewing_window();
    long before;
    int ok = 1;
    fx_mat m;
    fx_warn_begin();
    /* MATRIXSTACKDEPTH matrices fit: the one in use and 31 pushed. */
    for (int k = 1; k < MATRIXSTACKDEPTH; k++) {
        pushmatrix();
        translate(1, 0, 0);
    }
    current(m);
    CHECK_NEAR(m[3][0], MATRIXSTACKDEPTH - 1, 1e-4, "x after 31 levels");
    CHECK(fx_warn_lines() == 0, "warnings before the stack is full: %s",
          fx_warn_msg(0));
    before = irisgl_warning_count();
    for (int k = 0; k < 5; k++)
        pushmatrix();
    CHECK(fx_warn_lines() == 1, "%d warnings for 5 overflowing pushes, want "
          "one", fx_warn_lines());
    CHECK(strncmp(fx_warn_msg(0), "irisgl: pushmatrix: ", 20) == 0,
          "overflow message '%s' does not name pushmatrix", fx_warn_msg(0));
    CHECK(irisgl_warning_count() - before == 5, "warning count grew by %ld, "
          "want 5", irisgl_warning_count() - before);
    current(m);
    CHECK_NEAR(m[3][0], MATRIXSTACKDEPTH - 1, 1e-4,
               "x after the ignored pushes");
    /* Every pop restores the level below. */
    for (int k = MATRIXSTACKDEPTH - 2; k >= 0; k--) {
        popmatrix();
        current(m);
        if (fabs(m[3][0] - k) > 1e-4 && ok) {
            CHECK(0, "after a pop x = %g, want %d", m[3][0], k);
            ok = 0;
        }
    }
    CHECK(fx_warn_lines() == 1, "pops within the stack warned: %s",
          fx_warn_msg(1));
    /* Empty: popmatrix warns once and changes nothing. */
    translate(0, 2, 0);
    popmatrix();
    popmatrix();
    current(m);
    CHECK(fx_warn_lines() == 2 && strncmp(fx_warn_msg(1),
                                          "irisgl: popmatrix: ", 19) == 0,
          "empty-stack pops gave %d warnings (last '%s'), want one naming "
          "popmatrix", fx_warn_lines() - 1, fx_warn_msg(fx_warn_lines() - 1));
    CHECK(fabs(m[3][0]) < 1e-6 && fabs(m[3][1] - 2) < 1e-6,
          "empty pop changed the matrix: row 3 = (%g,%g,%g)", m[3][0],
          m[3][1], m[3][2]);
    /* pushmatrix copies: the copy and the original are independent. */
    loadmatrix(IDENTITY);
    scale(2, 2, 2);
    pushmatrix();
    translate(4, 0, 0);
    popmatrix();
    {
        fx_mat s;
        fx_scaling(s, 2, 2, 2);
        check_current(s, TOL, "after push, translate, pop");
    }
    fx_warn_end();
    winclose(gid);
}

static void mmode_single_and_viewing(void)
{
    long gid = fx_open(64, 48, 0);
    fx_mat t, p, o;
    const fx_mat ortho2_default = { { 2.0 / 64, 0, 0, 0 },
                                    { 0, 2.0 / 48, 0, 0 }, { 0, 0, -1, 0 },
                                    { -63.0 / 64, -47.0 / 48, 0, 1 } };
    fx_mat id;
    fx_identity(id);
    CHECK(getmmode() == MSINGLE, "a new window is in mode %ld", getmmode());
    /* design.md: leaving MSINGLE makes its matrix the Projection and the
     * ModelView the identity ... */
    mmode(MVIEWING);
    check_current(id, 0, "ModelView on leaving MSINGLE");
    mmode(MPROJECTION);
    check_current(ortho2_default, 1e-6, "Projection on leaving MSINGLE");
    /* ... and entering MSINGLE from another mode loads the identity. */
    mmode(MVIEWING);
    translate(3, 0, 0);
    mmode(MSINGLE);
    CHECK(getmmode() == MSINGLE, "getmmode() = %ld", getmmode());
    check_current(id, 0, "mmode(MSINGLE) from MVIEWING loads the identity");
    translate(3, 0, 0);
    mmode(MPROJECTION);
    mmode(MSINGLE);
    check_current(id, 0, "mmode(MSINGLE) from MPROJECTION loads the identity");
    mmode(MVIEWING);
    CHECK(getmmode() == MVIEWING, "getmmode() = %ld", getmmode());
    loadmatrix(IDENTITY);
    translate(1, 2, 3);
    perspective(450, 1.0f, 2.0f, 50.0f);
    fx_translation(t, 1, 2, 3);
    fx_perspective(p, 45, 1, 2, 50);
    /* In MVIEWING getmatrix returns the ModelView; projection calls do
     * not touch it. */
    check_current(t, 1e-6, "ModelView after perspective in MVIEWING");
    mmode(MPROJECTION);
    check_current(p, 1e-5, "Projection after perspective");
    mmode(MVIEWING);
    /* A projection call replaces the Projection, it does not multiply. */
    ortho(-1, 1, -1, 1, 1, 3);
    mmode(MPROJECTION);
    {
        const fx_mat want = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 },
                              { 0, 0, -1, 0 }, { 0, 0, -2, 1 } };
        check_current(want, 1e-6, "ortho replaced the perspective");
        /* In MPROJECTION every call changes the Projection. */
        translate(0, 0, 1);
        fx_translation(o, 0, 0, 1);
        fx_mul(o, o, want);
        check_current(o, 1e-6, "translate in MPROJECTION");
    }
    mmode(MVIEWING);
    check_current(t, 1e-6, "ModelView kept through MPROJECTION");
    winclose(gid);
}

static void loadmatrix_multmatrix_getmatrix(void)
{
    long gid = viewing_window();
    const Matrix a = { { 1, 2, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 3, 0 },
                       { 4, 5, 6, 1 } };
    const Matrix b = { { 0, 1, 0, 0 }, { -1, 0, 0, 0 }, { 0, 0, 1, 0 },
                       { 0, 0, -2, 1 } };
    fx_mat fa, fb, want;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            fa[i][j] = a[i][j];
            fb[i][j] = b[i][j];
        }
    loadmatrix(a);
    check_current(fa, 0, "getmatrix after loadmatrix");
    /* multmatrix pre-multiplies: M = B A. */
    multmatrix(b);
    fx_mul(want, fb, fa);
    check_current(want, 1e-6, "multmatrix(B) after loadmatrix(A) = B A");
    {
        /* Written out: row 0 of B A is row 1 of A, (0,1,0,0); row 1 is
         * minus row 0 of A, (-1,-2,0,0); row 3 is row 3 of A minus twice
         * row 2, (4,5,0,1). */
        Matrix m;
        getmatrix(m);
        CHECK(m[0][0] == 0 && m[0][1] == 1 && m[1][0] == -1 && m[1][1] == -2
              && m[3][2] == 0,
              "B A rows: (%g %g ..) (%g %g ..) row3 z %g", m[0][0], m[0][1],
              m[1][0], m[1][1], m[3][2]);
    }
    winclose(gid);
}

static void viewports(void)
{
    long gid = fx_open(64, 48, 0);
    Screencoord l, r, b, t;
    viewport(10, 49, 20, 39);
    getviewport(&l, &r, &b, &t);
    CHECK(l == 10 && r == 49 && b == 20 && t == 39,
          "getviewport (%d %d %d %d)", l, r, b, t);
    /* The viewport maps NDC -1..1 onto the pixel edges left..right+1:
     * a polygon covering NDC fills exactly pixels 10..49 x 20..39. */
    ortho2(-1, 1, -1, 1);
    cpack(0xff0000ffUL);
    {
        float v[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
        bgnpolygon();
        for (int i = 0; i < 4; i++)
            v2f(v[i]);
        endpolygon();
    }
    CHECK(fx_count_not(0xff000000u) == 40 * 20, "%ld pixels drawn, want 800",
          fx_count_not(0xff000000u));
    CHECK(fx_pixel(10, 20) == 0xff0000ffu && fx_pixel(49, 39) == 0xff0000ffu
          && fx_pixel(9, 20) == 0xff000000u && fx_pixel(50, 39) ==
          0xff000000u && fx_pixel(10, 40) == 0xff000000u,
          "viewport edges wrong: (10,20) %08x (49,39) %08x (9,20) %08x "
          "(50,39) %08x (10,40) %08x", fx_pixel(10, 20), fx_pixel(49, 39),
          fx_pixel(9, 20), fx_pixel(50, 39), fx_pixel(10, 40));
    /* push / pop / reshape */
    fx_warn_begin();
    pushviewport();
    viewport(0, 9, 0, 9);
    getviewport(&l, &r, &b, &t);
    CHECK(l == 0 && r == 9 && b == 0 && t == 9, "second viewport");
    popviewport();
    getviewport(&l, &r, &b, &t);
    CHECK(l == 10 && r == 49 && b == 20 && t == 39,
          "popviewport restored (%d %d %d %d)", l, r, b, t);
    reshapeviewport();
    getviewport(&l, &r, &b, &t);
    CHECK(l == 0 && r == 63 && b == 0 && t == 47,
          "reshapeviewport gave (%d %d %d %d)", l, r, b, t);
    CHECK(fx_warn_lines() == 0, "unexpected warning: %s", fx_warn_msg(0));
    popviewport();
    popviewport();
    CHECK(fx_warn_lines() == 1 && strstr(fx_warn_msg(0),
                                         "irisgl: popviewport: "),
          "empty popviewport: %d warnings ('%s')", fx_warn_lines(),
          fx_warn_msg(0));
    getviewport(&l, &r, &b, &t);
    CHECK(l == 0 && r == 63 && b == 0 && t == 47,
          "an empty popviewport changed the viewport");
    fx_warn_end();
    winclose(gid);
}

/* ---- end to end --------------------------------------------------------- */

static void perspective_lookat_lands_on_predicted_pixel(void)
{
    const int W = 64, H = 48;
    const double eye[3] = { 6, 4, 9 }, ref[3] = { 0.5, 0.25, -1 };
    const double pts[][3] = { { 0.7, 0.35, -1.1 }, { 2.3, 1.7, 0.4 },
                              { -1.9, -0.6, -2.2 }, { 1.1, -1.4, 1.3 },
                              { -2.6, 1.2, 0.9 }, { 0.2, 2.9, -3.1 },
                              { 3.3, -0.8, -2.4 }, { -0.4, -2.1, 2.2 },
                              { 1.6, 0.9, 3.4 }, { -3.2, 2.4, -0.7 } };
    int checked = 0;
    long gid = fx_open(W, H, 0);
    fx_mat mv, pr;
    mmode(MVIEWING);
    perspective(500, (float)W / H, 1.0f, 100.0f);
    loadmatrix(IDENTITY);
    lookat(6, 4, 9, 0.5f, 0.25f, -1, 100);
    fx_lookat(mv, eye, ref, 100);
    fx_perspective(pr, 50, (double)W / H, 1, 100);
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        double win[3];
        unsigned long buf[64 * 48];
        long n, lit = 0, at = -1;
        float v[3] = { (float)pts[i][0], (float)pts[i][1], (float)pts[i][2] };
        fx_project(mv, pr, W, H, pts[i], win);
        /* Only predictions clear of pixel boundaries decide anything. */
        if (win[0] - floor(win[0]) < 0.05 || win[0] - floor(win[0]) > 0.95 ||
            win[1] - floor(win[1]) < 0.05 || win[1] - floor(win[1]) > 0.95)
            continue;
        CHECK(win[0] > 0 && win[0] < W && win[1] > 0 && win[1] < H,
              "point %zu predicted off the window at (%.3f, %.3f)", i,
              win[0], win[1]);
        checked++;
        czclear(0xff000000UL, getgdesc(GD_ZMAX));
        cpack(0xffffffffUL);
        bgnpoint();
        v3f(v);
        endpoint();
        n = lrectread(0, 0, (Screencoord)(W - 1), (Screencoord)(H - 1), buf);
        CHECK(n == (long)W * H, "lrectread returned %ld", n);
        for (long k = 0; k < n; k++) {
            if ((buf[k] & 0xffffffUL) != 0) {
                lit++;
                at = k;
            }
        }
        CHECK(lit == 1 && at == (long)floor(win[1]) * W + (long)floor(win[0]),
              "point %zu: %ld pixels lit, one at (%ld,%ld); predicted pixel "
              "(%d,%d) from window (%.3f,%.3f)", i, lit, at % W, at / W,
              (int)floor(win[0]), (int)floor(win[1]), win[0], win[1]);
    }
    CHECK(checked >= 4, "only %d points were clear of pixel boundaries",
          checked);
    winclose(gid);
}

int main(void)
{
    TEST_RUN(translate_lands_in_last_row);
    TEST_RUN(rotate_axes_and_sign);
    TEST_RUN(rotate_takes_tenths_rot_takes_degrees);
    TEST_RUN(scale_on_the_diagonal);
    TEST_RUN(calls_premultiply);
    TEST_RUN(perspective_matrix);
    TEST_RUN(ortho_ortho2_window);
    TEST_RUN(default_projection_addresses_pixel_centres);
    TEST_RUN(lookat_eye_space);
    TEST_RUN(lookat_twist_sign);
    TEST_RUN(lookat_straight_down);
    TEST_RUN(polarview_is_its_composition);
    TEST_RUN(push_pop_and_overflow);
    TEST_RUN(mmode_single_and_viewing);
    TEST_RUN(loadmatrix_multmatrix_getmatrix);
    TEST_RUN(viewports);
    TEST_RUN(perspective_lookat_lands_on_predicted_pixel);
    return test_finish();
}
