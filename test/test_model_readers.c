/* SPDX-License-Identifier: MIT */
/*
 * test_model_readers.c - the model-format library (lib/model/) through its
 * public API: ADDNORM's normals (outward, Newell, Area, crease angle,
 * tolerance), the ship coordinate, object data and materials.lib readers
 * with their file:line errors, the object data writer and OBJMAKER's
 * generated C, plus fuzzing of every reader.
 *
 * This program: the readers and the writer, their file:line errors,
 * fuzzing, materials.lib.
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

/* --- keywords ------------------------------------------------------------- */

static void keywords_are_whole_words_any_case(void)
{
    static const char *const inside[] = {"Inside-pt", "inside", "Inside-Pt",
                                         "INSIDE-PT", "  inside  "};
    size_t i;

    for (i = 0; i < sizeof inside / sizeof inside[0]; i++) {
        struct text t = {0};
        irisgl_model *m;
        md_add(&t, "%s\n0 0 -1\nAREA\nMATERIAL\nhaze_grey\nVNorm\n3\n"
                "0 0 0\n1 0 0\n0 1 0\nSNORM\n3\n0 0 0\n0 1 0\n1 0 0\n",
               inside[i]);
        m = md_ship(t.s, 1e-4, 180);
        CHECK(m && m->npolygons == 2, "'%s' not accepted", inside[i]);
        irisgl_model_free(m);
        free(t.s);
    }
}

/* The seed stopped at any line starting with h: haze_grey, hull. */
static void h_words_do_not_halt(void)
{
    irisgl_model *m = md_ship("Inside-pt\n0 0 -1\nMaterial\nhaze_grey\n"
                              "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n"
                              "Material\nhull_red\n"
                              "snorm\n3\n0 0 0\n0 1 0\n-1 0 0\n",
                              1e-4, 180);
    char err[256];
    irisgl_model *bad = NULL;

    CHECK(m && m->npolygons == 2, "stopped early");
    irisgl_model_free(m);
    CHECK(md_parse(SHIP, "Inside-pt\n0 0 -1\nhull\n", &bad, NULL, err,
                   sizeof err) < 0 &&
              strstr(err, "t.ship:3: unknown command 'hull'"),
          "got: %s", err);
    irisgl_model_free(bad);
}

static void halt_ends_input(void)
{
    irisgl_model *m = md_ship("Inside-pt\n0 0 -1\n"
                              "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n"
                              "  HALT  \n"
                              "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n"
                              "garbage \x01\x02 nan 99999999999\n",
                              1e-4, 180);

    CHECK(m && m->npolygons == 1, "Halt did not stop the input");
    irisgl_model_free(m);
}

static void unknown_words_are_not_keywords(void)
{
    static const char *const words[] = {"Areas", "vnormal", "snorm2",
                                        "inside-ptx", "Halting", "Mat"};
    size_t i;

    for (i = 0; i < sizeof words / sizeof words[0]; i++) {
        char text[128], err[256], want[128];
        irisgl_model *m = NULL;
        snprintf(text, sizeof text, "Inside-pt\n0 0 -1\n%s\n", words[i]);
        snprintf(want, sizeof want, "t.ship:3: unknown command '%s'",
                 words[i]);
        CHECK(md_parse(SHIP, text, &m, NULL, err, sizeof err) < 0 &&
                  strcmp(err, want) == 0,
              "%s: got '%s'", words[i], err);
        irisgl_model_free(m);
    }
}

/* --- what passes through ------------------------------------------------ */

static void comments_pass_through_unchanged(void)
{
    static const char *const lines[] = {
        "#include \"gl.h\"", "#/* HULL */", "#   spaced\tand\ttabbed   ",
        "   # indented comment", "#", "#!/* scan artefact */"};
    struct text t = {0};
    irisgl_model *m;
    size_t i;

    md_add(&t, "%s\nInside-pt\n0 0 -1\n%s\nsnorm\n3\n0 0 0\n%s\n1 0 0\n"
            "0 1 0\n", lines[0], lines[1], lines[2]);
    for (i = 3; i < sizeof lines / sizeof lines[0]; i++)
        md_add(&t, "%s\n", lines[i]);
    m = md_ship(t.s, 1e-4, 180);
    if (m) {
        char *out = md_objdata_text(m), *p = out;
        for (i = 0; i < sizeof lines / sizeof lines[0]; i++) {
            char want[128];
            snprintf(want, sizeof want, "%s\n", lines[i]);
            p = strstr(p, want);
            CHECK(p != NULL, "comment '%s' missing or out of order", lines[i]);
            if (!p)
                break;
            p += strlen(want);
        }
        free(out);
        irisgl_model_free(m);
    }
    free(t.s);
}

static void material_lines_are_preserved(void)
{
    irisgl_model *m = md_ship("Inside-pt\n0 0 -1\nMaterial\nhaze_grey\n"
                              "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n"
                              "material\n  Dark_Grey  \nMaterial\nwhite\n",
                              1e-4, 180);

    if (m) {
        char *out = md_objdata_text(m);
        const char *a = strstr(out, "Material\nhaze_grey\nsnorm\n");
        const char *b = strstr(out, "Material\nDark_Grey\nMaterial\nwhite\n");
        CHECK(a && b && a < b, "got:\n%s", out);
        CHECK(m->polygons[0].material != IRISGL_NONE &&
                  strcmp(m->items[m->polygons[0].material].text,
                         "haze_grey") == 0,
              "polygon's material");
        free(out);
        irisgl_model_free(m);
    }
}

/* Object data written and read back is the same model. */
static void objdata_round_trip(void)
{
    char *text = md_cylinder(1), *out1, *out2, err[256];
    irisgl_model *m = md_ship(text, 1e-4, 180), *back = NULL;
    size_t i, k;

    if (!m) {
        free(text);
        return;
    }
    out1 = md_objdata_text(m);
    CHECK(md_parse(OBJ, out1, &back, NULL, err, sizeof err) == 0, "%s", err);
    if (back) {
        CHECK(back->npolygons == m->npolygons &&
                  back->nvertices == m->nvertices &&
                  back->nitems == m->nitems,
              "shape changed");
        for (i = 0; i < m->nvertices && i < back->nvertices; i++)
            for (k = 0; k < 3; k++) {
                CHECK(back->vertices[i].pos[k] == m->vertices[i].pos[k],
                      "vertex %zu moved", i);
                CHECK(fabs(back->vertices[i].normal[k] -
                           m->vertices[i].normal[k]) <= 5e-5,
                      "normal %zu changed", i);
            }
        out2 = md_objdata_text(back);
        CHECK(strcmp(out1, out2) == 0, "second write differs");
        free(out2);
    }
    irisgl_model_free(back);
    irisgl_model_free(m);
    free(out1);
    free(text);
}

/* --- malformed input -------------------------------------------------------- */

struct bad {
    enum fmt fmt;
    const char *text;
    const char *want;       /* the whole expected "file:line: ..." prefix */
};

static const struct bad bad_inputs[] = {
    /* truncated files */
    {SHIP, "Inside-pt\n", "t.ship:1: unexpected end of file: expected the "
                          "inside point"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n", "t.ship:3: unexpected end of file: "
                                         "expected a vertex count"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n4\n0 0 0\n1 0 0\n",
     "t.ship:6: unexpected end of file: expected a vertex line"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n3\n0 0 0\n1 0", "t.ship:6: expected 3 "
                                                      "numbers (x y z), "
                                                      "found 2"},
    {SHIP, "Inside-pt\n0 0 -1\nMaterial\n", "t.ship:3: unexpected end of "
                                            "file: expected a material name"},
    /* bad numbers */
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1 0 x\n0 1 0\n",
     "t.ship:6: 'x' is not a number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1,0 0 0\n0 1 0\n",
     "t.ship:6: '1,0' is not a number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n0x10 0 0\n0 1 0\n",
     "t.ship:6: '0x10' is not a number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1 0 0\n0 1 0 4\n",
     "t.ship:7: expected 3 numbers (x y z), found 4"},
    {SHIP, "Inside-pt\nNaN 0 0\n", "t.ship:2: 'NaN' is not a finite number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1 -inf 0\n0 1 0\n",
     "t.ship:6: '-inf' is not a finite number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1 nan(0x1) 0\n0 1 0\n",
     "t.ship:6: 'nan(0x1)' is not a finite number"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1e39 0 0\n0 1 0\n",
     "t.ship:6: '1e39' is out of range"},
    {SHIP, "Inside-pt\n0 0 -1\nsnorm\n3\n0 0 0\n1e999 0 0\n0 1 0\n",
     "t.ship:6: '1e999' is out of range"},
    /* counts */
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n99999999999\n0 0 0\n1 0 0\n",
     "t.ship:6: unexpected end of file: expected a vertex line"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n99999999999999999999999\n",
     "t.ship:4: vertex count '99999999999999999999999' is too large"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n-4\n", "t.ship:4: vertex count '-4' is "
                                             "negative"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n2\n0 0 0\n1 0 0\n",
     "t.ship:4: a polygon needs at least 3 vertices, not 2"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n3.5\n", "t.ship:4: vertex count '3.5' "
                                              "is not a whole number"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n4\n0 0 0\n1 0 0\n0 1 0\nArea\n",
     "t.ship:8: count mismatch: the polygon at line 3 declares 4 vertices "
     "but 'Area' follows after 3"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\n3\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n",
     "t.ship:8: numbers where a keyword was expected"},
    {SHIP, "Inside-pt\n0 0 -1\nvnorm\nsnorm\n", "t.ship:4: expected a vertex "
                                                "count, found 'snorm'"},
    /* structure */
    {SHIP, "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n",
     "t.ship:1: polygon before any Inside-pt"},
    {SHIP, "# no inside point here\nArea\nvnorm\n3\n0 0 0\n1 0 0\n0 1 0\n",
     "t.ship:3: polygon before any Inside-pt"},
    {SHIP, "Inside-pt\n0 0 -1\nfrobnicate\n", "t.ship:3: unknown command "
                                              "'frobnicate'"},
    {SHIP, "Inside-pt 0 0 -1\n", "t.ship:1: unexpected text after "
                                 "'Inside-pt'"},
    {SHIP, "Material haze_grey\n", "t.ship:1: unexpected text after "
                                   "'Material' (the name goes on the next "
                                   "line)"},
    {SHIP, "Material\nvnorm\n", "t.ship:2: expected a material name after "
                                "Material (line 1), found 'vnorm'"},
    {SHIP, "Material\nhaze grey\n", "t.ship:2: a material name is one word"},
    {SHIP, "Material\nhaze/grey\n", "t.ship:2: invalid material name "
                                    "'haze/grey'"},
    {SHIP, "Inside-pt\n0 0 0\nsnorm\n3\n0 0 0\n1 0 0\n2 0 0\n",
     "t.ship:3: degenerate polygon"},
    {SHIP, "Inside-pt\n0 0 0\nsnorm\n3\n0 0 0\n1 0 0\n1 0 0\n",
     "t.ship:3: degenerate polygon"},
    {SHIP, "Inside-pt\n0.2 0.2 0\nsnorm\n3\n0 0 0\n1 0 0\n0 1 0\n",
     "t.ship:3: the inside point lies in the plane of this polygon"},
    {SHIP, "Inside-pt\n0 0 -1\n\x7f" "ELF\x01\x02\x03\n",
     "t.ship:3: unknown command '\\x7fELF\\x01\\x02\\x03'"},
    {SHIP, "Inside-pt\n0 0 -1\nsn\0rm\n", "t.ship:3: NUL byte"},
    /* object data */
    {OBJ, "snorm\n3\n0 0 0\n1 0 0\n0 1 0\nvnorm\n",
     "t.obj:6: the snorm polygon at line 1 has no surface normal line"},
    {OBJ, "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n", "t.obj:5: unexpected end of "
                                             "file: expected the surface "
                                             "normal line"},
    {OBJ, "vnorm\n3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0\n",
     "t.obj:5: expected 6 numbers (x y z nx ny nz), found 3"},
    {OBJ, "vnorm\n3\n0 0 0 0 0 0\n", "t.obj:3: zero-length normal"},
    {OBJ, "vnorm\n3\n0 0 0 0 0 1\n1 0 0 0 NaN 1\n",
     "t.obj:4: 'NaN' is not a finite number"},
    {OBJ, "Area\n", "t.obj:1: 'Area' belongs to ship coordinate files"},
    {OBJ, "Inside-pt\n0 0 0\n", "t.obj:1: 'Inside-pt' belongs to ship "
                                "coordinate files"},
    {OBJ, "vnorm\n1000000000000\n", "t.obj:2: unexpected end of file: expected a "
                           "vertex line"},
    /* materials.lib */
    {MATS, "material a\nemission 0 0 0\nambient 0 0 0\ndiffuse 0 0 0\n"
           "shininess 1\nend\n",
     "t.lib:6: material 'a' (line 1) has no specular"},
    {MATS, "material a\nemission 0 0 0\nambient 0 0 0\ndiffuse 0 0 0\n"
           "specular 0 0 0\nshininess 1\ncolour 1 1 1\n",
     "t.lib:7: unknown keyword 'colour'"},
    {MATS, "material a\nemission 0 0 0\nambient 0 0 0\ndiffuse 0 0 0\n"
           "specular 0 0 0\nshininess 1\nend\n\nmaterial A\nemission 0 0 0\n"
           "ambient 0 0 0\ndiffuse 0 0 0\nspecular 0 0 0\nshininess 1\nend\n",
     "t.lib:9: duplicate material 'A' (already defined at line 1)"},
    {MATS, "material a\nemission 0 0 1.5\n", "t.lib:2: emission 1.5 is "
                                            "outside 0..1"},
    {MATS, "material a\nambient 0 -0.1 0\n", "t.lib:2: ambient -0.1 is "
                                            "outside 0..1"},
    {MATS, "material a\nshininess 129\n", "t.lib:2: shininess 129 is outside "
                                         "0..128"},
    {MATS, "material a\ndiffuse 0 0\n", "t.lib:2: diffuse takes 3 numbers"},
    {MATS, "material a\ndiffuse 0 nan 0\n", "t.lib:2: 'nan' is not a finite "
                                           "number"},
    {MATS, "material a\nalpha 1\nalpha 1\n", "t.lib:3: alpha given twice"},
    {MATS, "material a\nemission 0 0 0\n", "t.lib:2: unexpected end of file:"
                                          " material 'a' (line 1) has no "
                                          "'end'"},
    {MATS, "emission 0 0 0\n", "t.lib:1: 'emission' outside a material"},
    {MATS, "end\n", "t.lib:1: 'end' outside a material"},
    {MATS, "material a\nmaterial b\n", "t.lib:2: material 'a' (line 1) has "
                                      "no 'end'"},
    {MATS, "material\n", "t.lib:1: expected 'material NAME'"},
    {MATS, "material a b\n", "t.lib:1: expected 'material NAME'"},
    {MATS, "material bad!name\n", "t.lib:1: invalid material name"},
};

static void malformed_inputs_report_file_and_line(void)
{
    size_t i;

    for (i = 0; i < sizeof bad_inputs / sizeof bad_inputs[0]; i++) {
        const struct bad *b = &bad_inputs[i];
        char err[512] = "";
        irisgl_model *m = NULL;
        irisgl_matlib *lib = NULL;
        size_t len = strlen(b->text);
        FILE *fp;
        int rc;
        /* the NUL case needs its real length */
        if (strstr(b->want, "NUL byte"))
            len += 4;
        fp = fmemopen((void *)b->text, len, "r");
        if (b->fmt == SHIP) {
            rc = irisgl_shipcoord_read(fp, "t.ship", &m, err, sizeof err);
            if (rc == 0)
                rc = irisgl_model_compute_normals(m, 1e-4, 180, err,
                                                  sizeof err);
        } else if (b->fmt == OBJ) {
            rc = irisgl_objdata_read(fp, "t.obj", &m, err, sizeof err);
        } else {
            rc = irisgl_matlib_read(fp, "t.lib", &lib, err, sizeof err);
            CHECK(rc < 0 || lib != NULL, "no library");
        }
        fclose(fp);
        CHECK(rc < 0 && strncmp(err, b->want, strlen(b->want)) == 0,
              "case %zu: want '%s', got '%s'", i, b->want, err);
        irisgl_model_free(m);
        irisgl_matlib_free(lib);
    }
}

/* --- fuzzing ------------------------------------------------------------- */

static uint64_t rng = 88172645463325252u;

static unsigned next_rand(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (unsigned)(rng >> 11);
}

/* An error must be "name:" then a line number or a blank. */
static int well_formed_error(const char *err, const char *name)
{
    size_t n = strlen(name);
    const char *p = err + n + 1;

    if (strncmp(err, name, n) != 0 || err[n] != ':')
        return 0;
    if (*p == ' ')
        return 1;
    while (*p >= '0' && *p <= '9')
        p++;
    return p > err + n + 1 && p[0] == ':' && p[1] == ' ';
}

static int fuzz_one(enum fmt f, const char *data, size_t len)
{
    static const char *const names[] = {"t.ship", "t.obj", "t.lib"};
    char err[256] = "";
    irisgl_model *m = NULL;
    irisgl_matlib *lib = NULL;
    FILE *fp = fmemopen((void *)data, len ? len : 1, "r");
    int rc;

    if (!fp)
        return 1;
    if (!len)
        getc(fp);   /* fmemopen cannot open 0 bytes: read the one away */
    if (f == SHIP) {
        rc = irisgl_shipcoord_read(fp, names[f], &m, err, sizeof err);
        if (rc == 0)
            rc = irisgl_model_compute_normals(m, 1e-4, 40, err, sizeof err);
        if (rc == 0)
            free(md_objdata_text(m));
    } else if (f == OBJ) {
        rc = irisgl_objdata_read(fp, names[f], &m, err, sizeof err);
        if (rc == 0) {
            char *c = md_objmaker_text(m, NULL, NULL, err, sizeof err);
            free(c);
        }
    } else {
        rc = irisgl_matlib_read(fp, names[f], &lib, err, sizeof err);
    }
    fclose(fp);
    irisgl_model_free(m);
    irisgl_matlib_free(lib);
    if (rc < 0 && !well_formed_error(err, names[f])) {
        test_fail(__FILE__, __LINE__, "badly formed error '%s'", err);
        return 0;
    }
    return 1;
}

static void mutate(char *buf, size_t *len, size_t cap)
{
    static const char *const junk[] = {"\n", "vnorm\n", "99999999999\n",
                                       "nan", "1e30 ", "-", "#", "Halt\n",
                                       "\n\n", "Area\n", "inside\n", "\xff",
                                       "end\n", "material x\n", "0 0 0\n"};
    size_t at = *len ? next_rand() % *len : 0;
    const char *j;
    size_t jl;

    switch (next_rand() % 4) {
    case 0:             /* flip a byte */
        if (*len)
            buf[at] = (char)(next_rand() & 0xff);
        break;
    case 1:             /* delete a stretch */
        if (*len) {
            size_t n = next_rand() % 16;
            if (n > *len - at)
                n = *len - at;
            memmove(buf + at, buf + at + n, *len - at - n);
            *len -= n;
        }
        break;
    default:            /* insert something the parsers care about */
        j = junk[next_rand() % (sizeof junk / sizeof junk[0])];
        jl = strlen(j);
        if (*len + jl <= cap) {
            memmove(buf + at + jl, buf + at, *len - at);
            memcpy(buf + at, j, jl);
            *len += jl;
        }
    }
}

static void fuzz_text(enum fmt f, const char *seed, int rounds)
{
    size_t n = strlen(seed), cap = n + 4096, i, len;
    char *buf = malloc(cap);
    int r, k;

    if (!buf)
        abort();
    for (i = 0; i <= n; i++)        /* every truncation */
        if (!fuzz_one(f, seed, i))
            break;
    for (r = 0; r < rounds; r++) {
        memcpy(buf, seed, n);
        len = n;
        for (k = 1 + (int)(next_rand() % 8); k > 0; k--)
            mutate(buf, &len, cap);
        if (!fuzz_one(f, buf, len))
            break;
    }
    for (r = 0; r < 200; r++) {     /* pure garbage */
        for (len = 0; len < 300; len++)
            buf[len] = (char)(next_rand() & 0xff);
        if (!fuzz_one(f, buf, len))
            break;
    }
    free(buf);
}

/* IRISGL_FUZZ=N multiplies the rounds for a longer run by hand. */
static void fuzzed_inputs_never_crash(void)
{
    char *cyl = md_cylinder(1);
    irisgl_model *m = md_ship(cyl, 1e-4, 180);
    char *obj = m ? md_objdata_text(m) : NULL;
    const char *env = getenv("IRISGL_FUZZ");
    int k = env && atoi(env) > 0 ? atoi(env) : 1;

    fuzz_text(SHIP, md_cube_ship, 3000 * k);
    fuzz_text(SHIP, cyl, 1500 * k);
    if (obj)
        fuzz_text(OBJ, obj, 1500 * k);
    fuzz_text(MATS, md_sample_lib, 3000 * k);
    free(obj);
    irisgl_model_free(m);
    free(cyl);
}

/* --- materials.lib --------------------------------------------------------- */

static void matlib_reads_and_finds_case_insensitively(void)
{
    irisgl_matlib *lib = NULL;
    float props[IRISGL_MATERIAL_NPROPS];
    char err[256];
    int n;

    CHECK(md_parse(MATS, md_sample_lib, NULL, &lib, err, sizeof err) == 0, "%s",
          err);
    if (!lib)
        return;
    CHECK(lib->count == 2, "%zu entries", lib->count);
    CHECK(irisgl_matlib_find(lib, "haze_grey") == 1, "haze_grey");
    CHECK(irisgl_matlib_find(lib, "HAZE_GREY") == 1, "HAZE_GREY");
    CHECK(irisgl_matlib_find(lib, "glass") == 2, "glass");
    CHECK(irisgl_matlib_find(lib, "haze") == 0, "prefix is no match");
    CHECK(lib->materials[0].alpha == 1, "alpha defaults to 1");
    CHECK(fabs(lib->materials[1].alpha - 0.4) < 1e-7, "alpha given");
    CHECK(lib->materials[1].line == 9, "line %ld", lib->materials[1].line);
    n = irisgl_material_props(&lib->materials[1], props);
    CHECK(n == IRISGL_MATERIAL_NPROPS, "%d props", n);
    CHECK(props[0] == EMISSION && props[4] == AMBIENT && props[8] == DIFFUSE &&
              props[12] == SPECULAR && props[16] == SHININESS &&
              props[17] == 96 && props[18] == ALPHA && props[20] == LMNULL,
          "props layout");
    CHECK(fabs(props[14] - 0.9) < 1e-7, "specular g");
    irisgl_matlib_free(lib);
}

static void bind_materials_reports_unknown_names(void)
{
    irisgl_matlib *lib = NULL;
    irisgl_model *m = NULL;
    char err[256];

    md_parse(MATS, md_sample_lib, NULL, &lib, err, sizeof err);
    md_parse(OBJ, "Material\nGLASS\n# x\nMaterial\nchartreuse\n", &m, NULL, err,
             sizeof err);
    if (!lib || !m) {
        test_fail(__FILE__, __LINE__, "setup: %s", err);
    } else {
        CHECK(irisgl_model_bind_materials(m, lib, err, sizeof err) < 0 &&
                  strcmp(err, "t.obj:4: unknown material 'chartreuse'") == 0,
              "got '%s'", err);
        CHECK(m->items[0].libindex == 2, "GLASS -> %ld", m->items[0].libindex);
    }
    irisgl_model_free(m);
    irisgl_matlib_free(lib);
}

/* A program that setlocale()s to a comma locale still reads and writes
 * '.' decimals. */
static void numbers_ignore_the_locale(void)
{
    static const char *const names[] = {"de_DE.UTF-8", "de_DE.utf8",
                                        "fr_FR.UTF-8", "C.UTF-8"};
    const char *got = NULL;
    irisgl_model *m;
    size_t i;

    for (i = 0; i < sizeof names / sizeof names[0] && !got; i++)
        got = setlocale(LC_NUMERIC, names[i]);
    test_note("locale: %s", got ? got : "(none available)");
    m = md_ship("Inside-pt\n0.5 0.5 -1.5\nsnorm\n3\n0.5 0 0\n1.5 0 0\n0 1.5 0\n",
                1e-4, 180);
    if (m) {
        char *out = md_objdata_text(m);
        CHECK(m->vertices[1].pos[0] == 1.5f, "1.5 read as %g",
              m->vertices[1].pos[0]);
        CHECK(strstr(out, "1.50") != NULL, "written:\n%s", out);
        free(out);
        irisgl_model_free(m);
    }
    setlocale(LC_NUMERIC, "C");
}

int main(void)
{
    TEST_RUN(keywords_are_whole_words_any_case);
    TEST_RUN(h_words_do_not_halt);
    TEST_RUN(halt_ends_input);
    TEST_RUN(unknown_words_are_not_keywords);
    TEST_RUN(comments_pass_through_unchanged);
    TEST_RUN(material_lines_are_preserved);
    TEST_RUN(objdata_round_trip);
    TEST_RUN(malformed_inputs_report_file_and_line);
    TEST_RUN(fuzzed_inputs_never_crash);
    TEST_RUN(matlib_reads_and_finds_case_insensitively);
    TEST_RUN(bind_materials_reports_unknown_names);
    TEST_RUN(numbers_ignore_the_locale);
    return test_finish();
}
