/* SPDX-License-Identifier: MIT */
/*
 * test_model_objmaker.c - the model-format library (lib/model/) through its
 * public API: ADDNORM's normals (outward, Newell, Area, crease angle,
 * tolerance), the ship coordinate, object data and materials.lib readers
 * with their file:line errors, the object data writer and OBJMAKER's
 * generated C, plus fuzzing of every reader.
 *
 * This program: OBJMAKER's generated C.
 */
#include "base.h"
#include "harness.h"

#include "irisgl.h"

#include <locale.h>
#include <stdarg.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "model_help.h"

#define PI 3.14159265358979323846

/* --- OBJMAKER ------------------------------------------------------------------ */

/* Figure 4.4's two polygons as object data. */
static const char figure_4_4[] =
    "#/* HULL */\n"
    "vnorm\n4\n"
    "-70.00 3.00 7.00 -0.9941 0.0426 0.0994\n"
    "-68.00 0.00 4.00 -0.9983 0.0000 0.0587\n"
    "-60.00 0.00 6.50 -0.9942 0.0000 0.1077\n"
    "-60.00 3.00 8.50 -0.9889 0.0494 0.1401\n"
    "#/* AFT OF HULL */\n"
    "snorm\n4\n"
    "-70.00 3.00 -7.00\n-68.00 0.00 -4.00\n-68.00 0.00 4.00\n"
    "-70.00 3.00 7.00\n"
    "-0.8321 -0.5547 0.0000\n";

static const char figure_4_4_body[] =
    "/* HULL */\n"
    "xyznormal(-0.9941,0.0426,0.0994);\n"
    "pmv(-70.00,3.00,7.00);\n"
    "xyznormal(-0.9983,0.0000,0.0587);\n"
    "pdr(-68.00,0.00,4.00);\n"
    "xyznormal(-0.9942,0.0000,0.1077);\n"
    "pdr(-60.00,0.00,6.50);\n"
    "xyznormal(-0.9889,0.0494,0.1401);\n"
    "pdr(-60.00,3.00,8.50);\n"
    "pclos();\n"
    "\n"
    "/* AFT OF HULL */\n"
    "pmv(-70.00, 3.00, -7.00);\n"
    "pdr(-68.00, 0.00, -4.00);\n"
    "pdr(-68.00, 0.00, 4.00);\n"
    "pdr(-70.00, 3.00, 7.00);\n"
    "xyznormal(-0.8321,-0.5547,0.0000);\n"
    "pclos();\n";

static void objmaker_thesis_order_reproduces_figure_4_4(void)
{
    irisgl_objmaker_options o = {0};
    irisgl_model *m = NULL;
    char err[256], *c;

    md_parse(OBJ, figure_4_4, &m, NULL, err, sizeof err);
    if (!m) {
        test_fail(__FILE__, __LINE__, "%s", err);
        return;
    }
    o.thesis_order = 1;
    c = md_objmaker_text(m, NULL, &o, err, sizeof err);
    CHECK(c && strstr(c, figure_4_4_body), "Figure 4.4 not reproduced:\n%s",
          c ? c : err);
    CHECK(c && strstr(c, "\nvoid buildship()\n{\n/* HULL */"),
          "K&R buildship()");
    CHECK(c && strstr(c, "static void xyznormal(x, y, z)\nfloat x, y, z;\n"),
          "the appended xyznormal");
    free(c);
    irisgl_model_free(m);
}

static void objmaker_puts_surface_normal_first_by_default(void)
{
    irisgl_objmaker_options o = {0};
    irisgl_model *m = NULL;
    char err[256], *c;

    md_parse(OBJ, figure_4_4, &m, NULL, err, sizeof err);
    if (!m)
        return;
    o.function = "build_ffg7";
    o.prototypes = 1;
    c = md_objmaker_text(m, NULL, &o, err, sizeof err);
    CHECK(c && strstr(c, "/* AFT OF HULL */\n"
                         "xyznormal(-0.8321,-0.5547,0.0000);\n"
                         "pmv(-70.00, 3.00, -7.00);\n"),
          "normal not first:\n%s", c ? c : err);
    CHECK(c && strstr(c, "void build_ffg7(void)\n") &&
              strstr(c, "void build_ffg7_materials(void)\n") &&
              strstr(c, "static void xyznormal(float x, float y, float z)\n{"),
          "prototypes");
    free(c);
    irisgl_model_free(m);
}

static void objmaker_binds_and_defines_used_materials(void)
{
    irisgl_matlib *lib = NULL;
    irisgl_model *m = NULL;
    char err[256], *c;

    md_parse(MATS, md_sample_lib, NULL, &lib, err, sizeof err);
    md_parse(OBJ, "Material\nGlass\nMaterial\nglass\n", &m, NULL, err,
             sizeof err);
    if (!lib || !m) {
        test_fail(__FILE__, __LINE__, "setup: %s", err);
    } else {
        c = md_objmaker_text(m, lib, NULL, err, sizeof err);
        CHECK(c && strstr(c, "lmbind(MATERIAL, 2);\nlmbind(MATERIAL, 2);\n"),
              "lmbind");
        CHECK(c && strstr(c, "lmdef(DEFMATERIAL, 2, 21, m2);") &&
                  !strstr(c, "lmdef(DEFMATERIAL, 1,"),
              "lmdef only what is used:\n%s", c ? c : err);
        CHECK(c && strstr(c, "SHININESS, 96.00,\n        ALPHA, 0.40,\n"
                             "        LMNULL\n"),
              "props:\n%s", c ? c : err);
        free(c);
    }
    irisgl_model_free(m);
    irisgl_matlib_free(lib);
}

static void objmaker_rejects_unknown_material_and_bad_names(void)
{
    irisgl_objmaker_options o = {0};
    irisgl_matlib *lib = NULL;
    irisgl_model *m = NULL;
    char err[256], *c;

    md_parse(MATS, md_sample_lib, NULL, &lib, err, sizeof err);
    md_parse(OBJ, "#\n\nMaterial\nunobtainium\n", &m, NULL, err, sizeof err);
    if (!lib || !m) {
        test_fail(__FILE__, __LINE__, "setup: %s", err);
    } else {
        c = md_objmaker_text(m, lib, NULL, err, sizeof err);
        CHECK(!c && strcmp(err, "t.obj:3: unknown material 'unobtainium'") ==
                        0,
              "got '%s'", err);
        free(c);
        o.function = "int";
        c = md_objmaker_text(m, lib, &o, err, sizeof err);
        CHECK(!c && strstr(err, "not a usable C function name"), "int");
        free(c);
        o.function = "9ship";
        c = md_objmaker_text(m, lib, &o, err, sizeof err);
        CHECK(!c, "9ship accepted");
        free(c);
    }
    irisgl_model_free(m);
    irisgl_matlib_free(lib);
}

/* '#' text that is not one clean C comment is wrapped so it cannot end
 * the comment early, nest one, or form a trigraph. */
static void objmaker_comments_are_always_safe(void)
{
    irisgl_model *m = NULL;
    char err[256], *c;

    md_parse(OBJ, "#/* ok */\n#!/* scan */ junk */ x\n#what?\?/\n#plain text\n",
             &m, NULL, err, sizeof err);
    if (!m)
        return;
    c = md_objmaker_text(m, NULL, NULL, err, sizeof err);
    CHECK(c && strstr(c, "\n/* ok */\n"), "verbatim comment");
    CHECK(c && strstr(c, "\n/* !/ * scan * / junk * / x */\n"),
          "wrapped comment:\n%s", c ? c : err);
    CHECK(c && strstr(c, "\n/* what? ?/ */\n"), "trigraph broken up");
    CHECK(c && strstr(c, "\n/* plain text */\n"), "plain text");
    free(c);
    irisgl_model_free(m);
}

static void objmaker_output_is_deterministic(void)
{
    char *text = md_cylinder(1), *a, *b, err[256];
    irisgl_model *m = md_ship(text, 1e-4, 180);

    if (m) {
        a = md_objmaker_text(m, NULL, NULL, err, sizeof err);
        b = md_objmaker_text(m, NULL, NULL, err, sizeof err);
        CHECK(a && b && strcmp(a, b) == 0, "two runs differ");
        free(a);
        free(b);
        irisgl_model_free(m);
    }
    free(text);
}

int main(void)
{
    TEST_RUN(objmaker_thesis_order_reproduces_figure_4_4);
    TEST_RUN(objmaker_puts_surface_normal_first_by_default);
    TEST_RUN(objmaker_binds_and_defines_used_materials);
    TEST_RUN(objmaker_rejects_unknown_material_and_bad_names);
    TEST_RUN(objmaker_comments_are_always_safe);
    TEST_RUN(objmaker_output_is_deterministic);
    return test_finish();
}
