/* SPDX-License-Identifier: MIT */
/*
 * addnorm - computes the normals of a ship coordinate file and writes
 * object data (thesis IV.D and Appendix A; docs/format-shipcoord.md).
 *
 * A thin driver: the reading, the normals and the writing are the
 * library's (lib/model/), shared with objmaker and the renderer.
 */
#include "irisgl.h"
#include "util.h"

#include <getopt.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "Usage: addnorm [OPTION]... [FILE]...\n"
    "Compute unit surface and vertex normals for ship coordinate FILEs\n"
    "(Inside-pt, Area, Material, vnorm, snorm, Halt and '#' lines) and\n"
    "write them as object data.  With no FILE, or when FILE is -, read\n"
    "standard input.  Several FILEs are written one after the other.\n"
    "\n"
    "  -o, --output=FILE        write to FILE (complete or not at all)\n"
    "                           instead of standard output\n"
    "  -t, --tolerance=METRES   vertices this close are shared when vertex\n"
    "                           normals are averaged (default 1e-4)\n"
    "  -a, --crease-angle=DEG   within one Area, average in a neighbour\n"
    "                           only if its surface normal is at most DEG\n"
    "                           degrees from this polygon's (0..180,\n"
    "                           default 180: no crease)\n"
    "  -h, --help               display this help and exit\n"
    "  -V, --version            output version information and exit\n"
    "\n"
    "Surface normals face away from the current Inside-pt (Newell's\n"
    "method).  A vnorm vertex gets the normalised mean of the surface\n"
    "normals of the polygons in its Area with a vertex within the\n"
    "tolerance.  A degenerate (zero-area) polygon is an error.\n"
    "\n"
    "Exit status: 0 on success, 1 if an input is malformed or a file\n"
    "cannot be read or written (no output file is left behind), 2 for a\n"
    "bad command line.  Data errors are reported as FILE:LINE: message.\n"
    "See docs/format-shipcoord.md and docs/format-objdata.md.\n";

struct options {
    const char *output;
    double tolerance;
    double crease;
};

static int parse_options(int argc, char **argv, struct options *opt,
                         int *done)
{
    static const struct option longopts[] = {
        {"output", required_argument, NULL, 'o'},
        {"tolerance", required_argument, NULL, 't'},
        {"crease-angle", required_argument, NULL, 'a'},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},
        {NULL, 0, NULL, 0},
    };
    int c;

    *done = 0;
    opt->output = NULL;
    opt->tolerance = IRISGL_DEFAULT_TOLERANCE;
    opt->crease = IRISGL_NO_CREASE;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":o:t:a:hV", longopts, NULL)) != -1) {
        switch (c) {
        case 'o':
            if (!*optarg)
                return tool_usage_error("empty output name (-o FILE, or "
                                        "no -o for standard output)");
            opt->output = optarg;
            break;
        case 't':
            if (tool_parse_double(optarg, &opt->tolerance) < 0 ||
                opt->tolerance < 0)
                return tool_usage_error("invalid tolerance '%s' (a number "
                                        ">= 0, in metres)", optarg);
            break;
        case 'a':
            if (tool_parse_double(optarg, &opt->crease) < 0 ||
                opt->crease < 0 || opt->crease > 180)
                return tool_usage_error("invalid crease angle '%s' (degrees,"
                                        " 0 to 180)", optarg);
            break;
        default:
            return tool_common_option(c, usage, argv, done);
        }
    }
    return TOOL_EXIT_OK;
}

/* Reads one input and computes its normals; NULL after reporting. */
static irisgl_model *process(const char *path, const struct options *opt)
{
    char err[1024];
    const char *shown;
    irisgl_model *m = NULL;
    FILE *fp = tool_open_input(path, &shown);

    if (!fp)
        return NULL;
    if (irisgl_shipcoord_read(fp, shown, &m, err, sizeof err) < 0 ||
        irisgl_model_compute_normals(m, opt->tolerance, opt->crease, err,
                                     sizeof err) < 0) {
        tool_report(err);
        irisgl_model_free(m);
        m = NULL;
    }
    tool_close_input(fp);
    return m;
}

static int write_all(irisgl_model **models, size_t n, const char *output)
{
    struct tool_output out;
    char err[1024];
    size_t i;

    if (tool_output_open(&out, output) < 0)
        return TOOL_EXIT_FAIL;
    for (i = 0; i < n; i++)
        if (irisgl_objdata_write(out.fp, models[i], err, sizeof err) < 0) {
            tool_error("%s: %s", output ? output : "<stdout>", err);
            tool_output_abort(&out);
            return TOOL_EXIT_FAIL;
        }
    return tool_output_commit(&out) < 0 ? TOOL_EXIT_FAIL : TOOL_EXIT_OK;
}

int main(int argc, char **argv)
{
    static char *stdin_only[] = {"-"};
    struct options opt;
    irisgl_model **models;
    char **inputs;
    size_t n, i;
    int rc, done;

    tool_init("addnorm");
    rc = parse_options(argc, argv, &opt, &done);
    if (rc != TOOL_EXIT_OK || done)
        return rc;
    inputs = optind < argc ? argv + optind : stdin_only;
    n = optind < argc ? (size_t)(argc - optind) : 1;
    models = calloc(n, sizeof *models);
    if (!models) {
        tool_error("out of memory");
        return TOOL_EXIT_FAIL;
    }
    /* Everything is read and checked before a byte is written. */
    for (i = 0; i < n && rc == TOOL_EXIT_OK; i++)
        if (!(models[i] = process(inputs[i], &opt)))
            rc = TOOL_EXIT_FAIL;
    if (rc == TOOL_EXIT_OK)
        rc = write_all(models, n, opt.output);
    for (i = 0; i < n; i++)
        irisgl_model_free(models[i]);
    free(models);
    return rc;
}
