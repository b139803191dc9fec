/* SPDX-License-Identifier: MIT */
/*
 * irismat - the material tools the thesis asks for (Abner 1988, II.F.2
 * and V.B: finding a material "is strictly by trial and error and is
 * very time consuming"):
 *
 *   irismat sheet    every entry of materials.lib as a lit sphere under
 *                    the standard light, in a labelled grid
 *   irismat render   one entry as a sphere (and its mask), e.g. as a
 *                    reference for `fit`
 *   irismat fit      the material whose lighting reproduces target
 *                    colours (cmd/irismat/fitcmd.c)
 *
 * The drawing is the library's own (cmd/irismat/studio.c); the fit's
 * maths is cmd/irismat/matfit.c.  docs/irismat.md documents the tool.
 */
#include "base.h"
#include "irismat/irismat.h"
#include "irismat/studio.h"
#include "util.h"

#include <ctype.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static const char usage[] =
    "Usage: irismat sheet [-o FILE] [--materials FILE] [--columns N]\n"
    "       irismat render NAME [-o FILE] [--mask FILE] [--size N]\n"
    "                      [--materials FILE]\n"
    "       irismat fit --lit RGB --shadow RGB --highlight RGB [OPTION]...\n"
    "       irismat fit --image FILE --mask FILE [--light X,Y,Z]\n"
    "                   [--view X,Y,Z] [OPTION]...\n"
    "Material tools for materials.lib (docs/irismat.md).\n"
    "\n"
    "sheet   draws every material of the library as a lit sphere under the\n"
    "        standard light, labelled with its name, in a grid\n"
    "        (default out/materials.png)\n"
    "render  draws material NAME as a sphere under the standard light,\n"
    "        filling the picture (default NAME.png); --mask also writes\n"
    "        the sphere's outline, white on black\n"
    "fit     finds the ambient, diffuse, specular and shininess whose\n"
    "        lighting reproduces target colours; `irismat fit --help`\n"
    "\n"
    "  -o, --output=FILE      the picture (.png or .exr)\n"
    "  -m, --materials=FILE   the material library (default materials.lib\n"
    "                         here, else beside the program)\n"
    "  -c, --columns=N        spheres per row of the sheet (default 8)\n"
    "  -s, --size=N           render: the picture's side (default 256)\n"
    "      --mask=FILE        render: also write the mask\n"
    "  -h, --help             display this help and exit\n"
    "  -V, --version          output version information and exit\n"
    "\n"
    "The standard light: one white infinite light from the upper left in\n"
    "front, no light ambient, scene ambient 0.2, infinite viewer.\n"
    "Exit status: 0 on success, 1 if a file cannot be read or written (no\n"
    "partial picture is left), 2 for a bad command line.\n";

#define SHEET_CELL_W 180
#define SHEET_CELL_H 196
#define SHEET_RADIUS 70
#define SHEET_TITLE_H 34
#define SHEET_BG 0xff302622ul
#define SHEET_TEXT 0xffe0e0e0ul

/* ---- shared parsing ---------------------------------------------------- */

static int parse_triple(const char *s, double v[3])
{
    char *copy = igl_strdup(s), *tok, *save = NULL;
    int n = 0, rc = 0;

    if (!copy)
        return -1;
    for (tok = strtok_r(copy, ",", &save); tok;
         tok = strtok_r(NULL, ",", &save)) {
        if (n == 3 || tool_parse_double(tok, &v[n]) < 0) {
            rc = -1;
            break;
        }
        n++;
    }
    free(copy);
    return rc == 0 && n == 3 ? 0 : -1;
}

int mat_parse_rgb(const char *s, double rgb[3])
{
    if (s[0] == '#') {
        unsigned v[3];
        if (strlen(s) != 7)
            return -1;
        for (int i = 1; i < 7; i++)
            if (!isxdigit((unsigned char)s[i]))
                return -1;
        if (sscanf(s + 1, "%2x%2x%2x", &v[0], &v[1], &v[2]) != 3)
            return -1;
        for (int k = 0; k < 3; k++)
            rgb[k] = v[k] / 255.0;
        return 0;
    }
    if (parse_triple(s, rgb) < 0)
        return -1;
    for (int k = 0; k < 3; k++)
        if (!(rgb[k] >= 0 && rgb[k] <= 1))
            return -1;
    return 0;
}

int mat_parse_vec(const char *s, double v[3])
{
    if (parse_triple(s, v) < 0)
        return -1;
    return v[0] == 0 && v[1] == 0 && v[2] == 0 ? -1 : 0;
}

static const char *program_path;

static char *default_library(void)
{
    char *dir, *path;
    FILE *fp = fopen("materials.lib", "r");

    if (fp) {
        fclose(fp);
        return NULL;
    }
    dir = tool_program_dir(program_path);
    if (!dir)
        return NULL;
    path = malloc(strlen(dir) + sizeof "/../materials.lib");
    if (path)
        sprintf(path, "%s/../materials.lib", dir);
    free(dir);
    return path;
}

irisgl_matlib *mat_load_library(const char *path)
{
    char err[512], *fallback = NULL;
    irisgl_matlib *lib = NULL;

    if (!path) {
        fallback = default_library();
        path = fallback ? fallback : "materials.lib";
    }
    if (irisgl_matlib_load(path, &lib, err, sizeof err) != 0) {
        tool_report(err);
        lib = NULL;
    }
    free(fallback);
    return lib;
}

/* ---- sheet ------------------------------------------------------------- */

static int draw_sheet(const irisgl_matlib *lib, int columns,
                      const char *output)
{
    int n = (int)lib->count, rows = (n + columns - 1) / columns;
    int w = columns * SHEET_CELL_W, h = rows * SHEET_CELL_H + SHEET_TITLE_H;
    char title[256];
    int rc;

    if (n == 0) {
        tool_error("%s: the library has no materials", lib->name);
        return TOOL_EXIT_FAIL;
    }
    if (studio_open(w, h) < 0)
        return TOOL_EXIT_FAIL;
    studio_clear(SHEET_BG);
    for (int i = 0; i < n; i++) {
        int col = i % columns, row = i / columns;
        int x0 = col * SHEET_CELL_W;
        int y0 = h - SHEET_TITLE_H - (row + 1) * SHEET_CELL_H;
        double cx = x0 + SHEET_CELL_W / 2.0;
        double cy = y0 + SHEET_CELL_H - 10 - SHEET_RADIUS;
        studio_sphere(&lib->materials[i], x0, y0 + 24, x0 + SHEET_CELL_W - 1,
                      y0 + SHEET_CELL_H - 1, cx, cy, SHEET_RADIUS, NULL,
                      STUDIO_AMBIENT);
        studio_label_centred(cx, x0 + 2, y0 + 22, SHEET_TEXT,
                             lib->materials[i].name);
    }
    snprintf(title, sizeof title, "%.150s: %d materials; one white sun "
             "from the upper left, scene ambient 0.2", lib->name, n);
    studio_label(8, h - SHEET_TITLE_H + 12, SHEET_TEXT, title);
    rc = studio_save(output);
    studio_close();
    return rc == 0 ? TOOL_EXIT_OK : TOOL_EXIT_FAIL;
}

/* ---- render ------------------------------------------------------------ */

static int draw_render(const irisgl_material *m, int size, const char *output,
                       const char *mask)
{
    static const irisgl_material white = {
        .emission = { 1, 1, 1 }, .alpha = 1 };
    double c = (size - 1) / 2.0, r = size * 0.45;

    if (studio_open(size, size) < 0)
        return TOOL_EXIT_FAIL;
    studio_clear(0xff000000ul);
    studio_sphere(m, 0, 0, size - 1, size - 1, c, c, r, NULL, STUDIO_AMBIENT);
    if (studio_save(output) < 0)
        goto fail;
    if (mask) {
        studio_clear(0xff000000ul);
        studio_sphere(&white, 0, 0, size - 1, size - 1, c, c, r, NULL, 0);
        if (studio_save(mask) < 0)
            goto fail;
    }
    studio_close();
    return TOOL_EXIT_OK;
fail:
    studio_close();
    return TOOL_EXIT_FAIL;
}

/* ---- main -------------------------------------------------------------- */

struct options {
    const char *output, *materials, *mask;
    int columns, size;
};

static int parse_int(const char *s, int lo, int hi, int *out)
{
    double v;

    if (tool_parse_double(s, &v) < 0 || v != floor(v) || v < lo || v > hi)
        return -1;
    *out = (int)v;
    return 0;
}

static int parse_options(int argc, char **argv, struct options *o, int *done)
{
    static const struct option longopts[] = {
        {"output", required_argument, NULL, 'o'},
        {"materials", required_argument, NULL, 'm'},
        {"columns", required_argument, NULL, 'c'},
        {"size", required_argument, NULL, 's'},
        {"mask", required_argument, NULL, 'M'},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},
        {NULL, 0, NULL, 0},
    };
    int c;

    opterr = 0;
    while ((c = getopt_long(argc, argv, ":o:m:c:s:hV", longopts, NULL)) !=
           -1) {
        switch (c) {
        case 'o': o->output = optarg; break;
        case 'm': o->materials = optarg; break;
        case 'M': o->mask = optarg; break;
        case 'c':
            if (parse_int(optarg, 1, 64, &o->columns) < 0)
                return tool_usage_error("--columns: '%s' is not a whole "
                                        "number 1..64", optarg);
            break;
        case 's':
            if (parse_int(optarg, 16, 4096, &o->size) < 0)
                return tool_usage_error("--size: '%s' is not a whole "
                                        "number 16..4096", optarg);
            break;
        default:
            return tool_common_option(c, usage, argv, done);
        }
    }
    return TOOL_EXIT_OK;
}

static int sheet_or_render(int argc, char **argv, int render)
{
    struct options o = { NULL, NULL, NULL, 8, 256 };
    irisgl_matlib *lib;
    int done = 0, rc = parse_options(argc, argv, &o, &done);
    char *defout = NULL;

    if (rc != TOOL_EXIT_OK || done)
        return rc;
    if (optind + (render ? 1 : 0) != argc)
        return tool_usage_error(render ? "render needs one material NAME"
                                       : "sheet takes no operand");
    lib = mat_load_library(o.materials);
    if (!lib)
        return TOOL_EXIT_FAIL;
    if (!render) {
        if (!o.output)
            mkdir("out", 0777);     /* the default's directory */
        rc = draw_sheet(lib, o.columns,
                        o.output ? o.output : "out/materials.png");
    } else {
        const char *name = argv[optind];
        long k = irisgl_matlib_find(lib, name);
        if (k == 0) {
            tool_error("%s: no material '%s'", lib->name, name);
            rc = TOOL_EXIT_FAIL;
        } else {
            if (!o.output) {
                defout = malloc(strlen(name) + 5);
                if (defout)
                    sprintf(defout, "%s.png", name);
            }
            rc = draw_render(&lib->materials[k - 1], o.size,
                             o.output ? o.output : defout, o.mask);
        }
    }
    free(defout);
    irisgl_matlib_free(lib);
    return rc;
}

int main(int argc, char **argv)
{
    const char *cmd = argc > 1 ? argv[1] : "";

    tool_init("irismat");
    program_path = argv[0];
    if (!strcmp(cmd, "-h") || !strcmp(cmd, "--help")) {
        fputs(usage, stdout);
        return TOOL_EXIT_OK;
    }
    if (!strcmp(cmd, "-V") || !strcmp(cmd, "--version"))
        return tool_version();
    if (!strcmp(cmd, "sheet"))
        return sheet_or_render(argc - 1, argv + 1, 0);
    if (!strcmp(cmd, "render"))
        return sheet_or_render(argc - 1, argv + 1, 1);
    if (!strcmp(cmd, "fit"))
        return mat_fit_main(argc - 1, argv + 1);
    if (!*cmd)
        return tool_usage_error("no subcommand (sheet, render or fit)");
    return tool_usage_error("unknown subcommand '%s' (sheet, render or fit)",
                            cmd);
}
