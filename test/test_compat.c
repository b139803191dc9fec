/* SPDX-License-Identifier: MIT */
/*
 * test_compat.c - the compatibility proof (README, "Linking an IRIS GL program"): the
 * thesis's Figure 4.4 compiled verbatim and rendered, plus the shape of
 * the library a period program links against.
 *
 * test/compat/fig44.c is Figure 4.4 exactly as printed (the OBJMAKER
 * output for the aft section of the starboard hull and the transom, "AFT
 * OF HULL"), followed by the xyznormal() definition OBJMAKER appends to
 * every file, reconstructed from the fprintf calls at the end of Appendix
 * B.  The thesis's text of those calls lost its "\n" escapes (printed as
 * 0) and the two braces of the function body; they are restored, nothing
 * else.  The Makefile compiles it with -std=gnu89 -Iinclude, links it
 * with test/compat/fig44_main.c (window, perspective, lookat, one light,
 * haze grey, GOURAUD, z-buffer; numbers in fig44_view.h) against
 * libirisgl.a and against libirisgl.so, and this program runs both.
 *
 * The image is predicted here: the polygons' corners are projected with
 * glfix's matrix toolkit, and the transom's colour is the lighting
 * equation evaluated by hand for its normal (-0.8321, -0.5547, 0).
 */
#include "glfix.h"
#include "harness.h"

#include "compat/fig44_view.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *build_dir(void)
{
    const char *b = getenv("BUILD");
    return b && *b ? b : "build";
}

static const char *cc(void)
{
    const char *c = getenv("CC");
    return c && *c ? c : "cc";
}

/* ---- the rendered frames ---------------------------------------------- */

enum { W = FIG44_WIDTH, H = FIG44_HEIGHT };

static unsigned *frame[2];      /* static, shared */
static int rendered[2];
static const char *const variant[2] = { "static", "shared" };

static void render_both(void)
{
    for (int v = 0; v < 2; v++) {
        char cmd[1200], png[600];
        char *out = NULL;
        int rc, w = 0, h = 0;
        snprintf(png, sizeof png, "%s/test/compat/fig44-%s.png", build_dir(),
                 variant[v]);
        remove(png);
        snprintf(cmd, sizeof cmd, "'%s/test/compat/fig44-%s' '%s'",
                 build_dir(), variant[v], png);
        rc = test_capture(cmd, &out);
        if (rc != 0)
            test_note("fig44-%s exited %d: %s", variant[v], rc,
                      out ? out : "");
        free(out);
        frame[v] = rc == 0 ? test_read_png(png, &w, &h) : NULL;
        if (frame[v] && (w != W || h != H)) {
            test_note("fig44-%s: %dx%d frame", variant[v], w, h);
            free(frame[v]);
            frame[v] = NULL;
        }
        rendered[v] = frame[v] != NULL;
    }
}

static unsigned px(int v, int x, int y)
{
    return frame[v][(size_t)y * W + (size_t)x];
}

/* ---- the prediction ------------------------------------------------------ */

static const double poly_vnorm[4][3] = {
    { -70, 3, 7 }, { -68, 0, 4 }, { -60, 0, 6.5 }, { -60, 3, 8.5 }
};
static const double normals_vnorm[4][3] = {
    { -0.9941, 0.0426, 0.0994 }, { -0.9983, 0, 0.0587 },
    { -0.9942, 0, 0.1077 }, { -0.9889, 0.0494, 0.1401 }
};
static const double poly_snorm[4][3] = {
    { -70, 3, -7 }, { -68, 0, -4 }, { -68, 0, 4 }, { -70, 3, 7 }
};
static const double normal_snorm[3] = { -0.8321, -0.5547, 0 };

/* The four corners in window coordinates. */
static void project(const double poly[4][3], double win[4][2])
{
    const double eye[3] = { FIG44_EYE_X, FIG44_EYE_Y, FIG44_EYE_Z };
    const double ref[3] = { FIG44_REF_X, FIG44_REF_Y, FIG44_REF_Z };
    fx_mat mv, pr;
    fx_lookat(mv, eye, ref, 0);
    fx_perspective(pr, FIG44_FOVY / 10.0, (double)W / H, FIG44_NEAR,
                   FIG44_FAR);
    for (int i = 0; i < 4; i++) {
        double w[3];
        fx_project(mv, pr, W, H, poly[i], w);
        win[i][0] = w[0];
        win[i][1] = w[1];
    }
}

/* Whether pixel (x, y)'s centre lies inside the convex quad by at least
 * margin pixels. */
static int inside(const double q[4][2], int x, int y, double margin)
{
    double cx = x + 0.5, cy = y + 0.5, area = 0;
    for (int i = 0; i < 4; i++)
        area += q[i][0] * q[(i + 1) % 4][1] - q[(i + 1) % 4][0] * q[i][1];
    for (int i = 0; i < 4; i++) {
        const double *a = q[i], *b = q[(i + 1) % 4];
        double ex = b[0] - a[0], ey = b[1] - a[1];
        double d = (ex * (cy - a[1]) - ey * (cx - a[0])) / hypot(ex, ey);
        if ((area > 0 ? d : -d) < margin)
            return 0;
    }
    return 1;
}

/* The thesis's equation for this scene: C = Csa Cma + Cl Cmd max(N.L,0)
 * + Cl Cms max(N.H,0)^Emss (no emission, no light ambient, white light),
 * H the halfway vector of L and the infinite viewer's direction, which
 * in world coordinates points from the reference point to the eye. */
static void hand_colour(const double n_in[3], double out[3])
{
    const double haze[3] = { FIG44_HAZE_R, FIG44_HAZE_G, FIG44_HAZE_B };
    double n[3] = { n_in[0], n_in[1], n_in[2] };
    double l[3] = { FIG44_LIGHT_X, FIG44_LIGHT_Y, FIG44_LIGHT_Z };
    double v[3] = { FIG44_EYE_X - FIG44_REF_X, FIG44_EYE_Y - FIG44_REF_Y,
                    FIG44_EYE_Z - FIG44_REF_Z };
    double h[3], ndl, ndh;
    igl_normalize3(n);
    igl_normalize3(l);
    igl_normalize3(v);
    for (int k = 0; k < 3; k++)
        h[k] = l[k] + v[k];
    igl_normalize3(h);
    ndl = igl_dot3(n, l);
    ndh = igl_dot3(n, h);
    for (int k = 0; k < 3; k++) {
        double c = FIG44_SCENE_AMBIENT * haze[k];
        if (ndl > 0)
            c += haze[k] * ndl +
                 FIG44_SPECULAR * (ndh > 0 ? pow(ndh, FIG44_SHININESS) : 0);
        out[k] = c < 0 ? 0 : c > 1 ? 1 : c;
    }
}

/* ---- the cases ------------------------------------------------------------- */

static void fig44_builds_against_static_and_shared(void)
{
    char cmd[700];
    char *out = NULL;
    snprintf(cmd, sizeof cmd, "readelf -d '%s/test/compat/fig44-shared'",
             build_dir());
    CHECK(test_capture(cmd, &out) == 0 && out &&
              strstr(out, "Shared library: [libirisgl.so.0]"),
          "fig44-shared does not load libirisgl.so.0: %s", out ? out : "");
    free(out);
    snprintf(cmd, sizeof cmd, "readelf -d '%s/test/compat/fig44-static'",
             build_dir());
    CHECK(test_capture(cmd, &out) == 0 && out && !strstr(out, "libirisgl"),
          "fig44-static needs libirisgl dynamically: %s", out ? out : "");
    free(out);
    CHECK(rendered[0], "fig44-static did not render a %dx%d frame", W, H);
    CHECK(rendered[1], "fig44-shared did not render a %dx%d frame", W, H);
    if (rendered[0] && rendered[1]) {
        long differ = 0;
        for (long i = 0; i < (long)W * H; i++)
            differ += frame[0][i] != frame[1][i];
        CHECK(differ == 0, "the two builds differ in %ld pixels", differ);
    }
}

static void fig44_draws_both_polygons(void)
{
    const double (*polys[2])[3] = { poly_vnorm, poly_snorm };
    const char *names[2] = { "vertex-normal", "surface-normal (AFT OF HULL)" };
    for (int v = 0; v < 2; v++) {
        if (!rendered[v])
            continue;
        for (int p = 0; p < 2; p++) {
            double q[4][2];
            long in = 0, blank = 0;
            project(polys[p], q);
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++)
                    if (inside(q, x, y, 1.0)) {
                        in++;
                        blank += (px(v, x, y) & 0xffffffu) ==
                                 (FIG44_BACKGROUND & 0xffffffu);
                    }
            CHECK(in > 200, "%s: the %s polygon is only %ld pixels on "
                  "screen: choose another view", variant[v], names[p], in);
            CHECK(blank == 0, "%s: %ld of %ld pixels inside the %s polygon "
                  "are background", variant[v], blank, in, names[p]);
        }
        /* And nothing far outside them was drawn. */
        {
            double a[4][2], b[4][2];
            long stray = 0;
            project(poly_vnorm, a);
            project(poly_snorm, b);
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++)
                    if (!inside(a, x, y, -1.5) && !inside(b, x, y, -1.5))
                        stray += (px(v, x, y) & 0xffffffu) !=
                                 (FIG44_BACKGROUND & 0xffffffu);
            CHECK(stray == 0, "%s: %ld pixels drawn outside both polygons",
                  variant[v], stray);
        }
    }
}

static void fig44_vertex_normal_polygon_is_smooth(void)
{
    double q[4][2], lo[3] = { 1, 1, 1 }, hi[3] = { 0, 0, 0 };
    project(poly_vnorm, q);
    /* The range the Gouraud interpolation must stay in: the four lit
     * vertex colours. */
    for (int i = 0; i < 4; i++) {
        double c[3];
        hand_colour(normals_vnorm[i], c);
        for (int k = 0; k < 3; k++) {
            lo[k] = c[k] < lo[k] ? c[k] : lo[k];
            hi[k] = c[k] > hi[k] ? c[k] : hi[k];
        }
    }
    for (int v = 0; v < 2; v++) {
        unsigned seen[64];
        int nseen = 0;
        long outside = 0, nonmono = 0;
        if (!rendered[v])
            continue;
        for (int y = 0; y < H; y++) {
            int prev[3] = { -1, -1, -1 }, dir[3] = { 0, 0, 0 };
            for (int x = 0; x < W; x++) {
                unsigned p;
                int k = 0;
                if (!inside(q, x, y, 1.0))
                    continue;
                p = px(v, x, y);
                while (k < nseen && seen[k] != p)
                    k++;
                if (k == nseen && nseen < 64)
                    seen[nseen++] = p;
                for (k = 0; k < 3; k++) {
                    int c = fx_chan(p, k);
                    if (c < lo[k] * 255 - 1.5 || c > hi[k] * 255 + 1.5)
                        outside++;
                    /* Along a row the colour moves one way only. */
                    if (prev[k] >= 0 && c != prev[k]) {
                        int d = c > prev[k] ? 1 : -1;
                        if (dir[k] && d != dir[k])
                            nonmono++;
                        dir[k] = d;
                    }
                    prev[k] = c;
                }
            }
        }
        CHECK(nseen >= 4, "%s: %d distinct colours in the vertex-normal "
              "polygon, want a gradient of at least 4", variant[v], nseen);
        CHECK(nonmono == 0, "%s: %ld reversals along rows", variant[v],
              nonmono);
        CHECK(outside == 0, "%s: %ld channels outside the vertex colours' "
              "range (red %.1f..%.1f)", variant[v], outside, lo[0] * 255,
              hi[0] * 255);
    }
}

static void fig44_surface_normal_polygon_is_one_colour(void)
{
    double q[4][2], want[3];
    project(poly_snorm, q);
    hand_colour(normal_snorm, want);
    /* Written out: N.L = 0.55635, N.H = 0.54415 (^8 = 0.00769);
     * red = 0.2*0.52 + 0.52*0.55635 + 0.1*0.00769 = 0.39408. */
    CHECK_NEAR(want[0], 0.39408, 1e-4, "hand value of the red channel");
    for (int v = 0; v < 2; v++) {
        unsigned first = 0;
        long n = 0, other = 0;
        if (!rendered[v])
            continue;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                if (!inside(q, x, y, 1.0))
                    continue;
                if (n++ == 0)
                    first = px(v, x, y);
                other += px(v, x, y) != first;
            }
        CHECK(n > 0 && other == 0, "%s: %ld of %ld pixels of AFT OF HULL "
              "differ from the first (0x%08x)", variant[v], other, n, first);
        CHECK_RGB(first, want[0], want[1], want[2]);
    }
}

/* ---- the library's shape ----------------------------------------------- */

/* The names include/irisgl.h declares with IRISGL_API, space separated
 * with a space at each end. */
static char *declared_names(void)
{
    char *hdr = test_slurp("include/irisgl.h", NULL), *names, *p;
    size_t n = 1;
    if (!hdr)
        return NULL;
    names = calloc(strlen(hdr) + 2, 1);
    names[0] = ' ';
    for (p = strstr(hdr, "IRISGL_API "); p; p = strstr(p + 1, "IRISGL_API ")) {
        char *paren = strchr(p, '('), *end, *start;
        if (p > hdr && p[-1] != '\n')
            continue;           /* the macro's own definition */
        if (!paren)
            break;
        end = paren;
        while (end > p && end[-1] == ' ')
            end--;
        start = end;
        while (start > p && (start[-1] == '_' || (start[-1] >= 'a' &&
               start[-1] <= 'z') || (start[-1] >= 'A' && start[-1] <= 'Z') ||
               (start[-1] >= '0' && start[-1] <= '9')))
            start--;
        memcpy(names + n, start, (size_t)(end - start));
        n += (size_t)(end - start);
        names[n++] = ' ';
    }
    free(hdr);
    return names;
}

static int listed(const char *names, const char *name)
{
    char key[160];
    snprintf(key, sizeof key, " %s ", name);
    return strstr(names, key) != NULL;
}

static void shared_library_exports_only_gl_names(void)
{
    char cmd[700], *out = NULL, *names = declared_names(), *line, *save;
    long exported = 0, internal = 0, undeclared = 0, missing = 0;
    char exported_list[16384] = " ";
    snprintf(cmd, sizeof cmd, "nm -D --defined-only '%s/libirisgl.so'",
             build_dir());
    CHECK(test_capture(cmd, &out) == 0 && out, "%s failed", cmd);
    CHECK(names && strlen(names) > 1000, "no declarations read from "
          "include/irisgl.h");
    if (!out || !names) {
        free(out);
        free(names);
        return;
    }
    for (line = strtok_r(out, "\n", &save); line;
         line = strtok_r(NULL, "\n", &save)) {
        char addr[64], type[8], name[128];
        if (sscanf(line, "%63s %7s %127s", addr, type, name) != 3)
            continue;
        /* The linker's section markers: a library linked against one
         * that exports them (SDL2) exports them too; they are no code. */
        if (!strcmp(name, "_end") || !strcmp(name, "_edata") ||
            !strcmp(name, "__bss_start"))
            continue;
        /* FORTRAN entry points (name_), checked against the generated
         * binding by test/test_fortran_bind.sh */
        if (name[strlen(name) - 1] == '_')
            continue;
        exported++;
        if (strlen(exported_list) + strlen(name) + 2 < sizeof exported_list) {
            strcat(exported_list, name);
            strcat(exported_list, " ");
        }
        if (strncmp(name, "igl_", 4) == 0) {
            if (internal++ < 5)
                test_note("internal symbol exported: %s", name);
        } else if (!listed(names, name)) {
            /* Neither an IRIS GL call of the header nor an irisgl_
             * extension. */
            if (undeclared++ < 5)
                test_note("exported but not in irisgl.h: %s", name);
        }
    }
    /* And every declared call is there. */
    for (char *p = names + 1; *p; ) {
        char *sp = strchr(p, ' '), name[128];
        size_t len = (size_t)(sp - p);
        if (!sp || len == 0 || len >= sizeof name)
            break;
        memcpy(name, p, len);
        name[len] = 0;
        if (!listed(exported_list, name) && missing++ < 5)
            test_note("declared in irisgl.h but not exported: %s", name);
        p = sp + 1;
    }
    CHECK(exported > 200, "only %ld exported symbols", exported);
    CHECK(internal == 0, "%ld igl_ internals exported", internal);
    CHECK(undeclared == 0, "%ld exports that irisgl.h does not declare",
          undeclared);
    CHECK(missing == 0, "%ld declared names not exported", missing);
    free(out);
    free(names);
}

static void shared_library_soname(void)
{
    char cmd[700], *out = NULL;
    snprintf(cmd, sizeof cmd, "readelf -d '%s/libirisgl.so'", build_dir());
    CHECK(test_capture(cmd, &out) == 0 && out &&
              strstr(out, "(SONAME)") &&
              strstr(out, "Library soname: [libirisgl.so.0]"),
          "soname is not libirisgl.so.0: %s", out ? out : "");
    free(out);
}

static void headers_compile(void)
{
    const char *forms[] = { "\"gl.h\"", "<gl.h>", "<gl/gl.h>",
                            "<gl/device.h>", "<device.h>" };
    const char *stds[] = { "-std=gnu89", "-std=c11 -Wall -Wextra -Werror" };
    char dir[600], cmd[2000];
    snprintf(dir, sizeof dir, "%s/test/compat/headers", build_dir());
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
    test_capture(cmd, NULL);
    for (size_t f = 0; f < sizeof forms / sizeof forms[0]; f++) {
        char src[700];
        FILE *fp;
        snprintf(src, sizeof src, "%s/form%zu.c", dir, f);
        fp = fopen(src, "w");
        CHECK(fp != NULL, "cannot write %s", src);
        if (!fp)
            continue;
        /* Each form alone must give the whole interface: a call, a
         * drawing token and a device. */
        fprintf(fp, "#include %s\n#include %s\n"
                "int main(void)\n{\n"
                "    short val;\n"
                "    winopen(\"hdr\");\n"
                "    shademodel(GOURAUD);\n"
                "    qdevice(REDRAW);\n"
                "    return (int)qread(&val) == KEYBD;\n}\n",
                forms[f], forms[f]);
        fclose(fp);
        for (size_t s = 0; s < 2; s++) {
            char *out = NULL;
            int rc;
            snprintf(cmd, sizeof cmd, "%s %s -Iinclude -fsyntax-only '%s'",
                     cc(), stds[s], src);
            rc = test_capture(cmd, &out);
            CHECK(rc == 0, "#include %s with %s: %s", forms[f], stds[s],
                  out ? out : "");
            free(out);
        }
    }
}

int main(void)
{
    render_both();
    TEST_RUN(fig44_builds_against_static_and_shared);
    TEST_RUN(fig44_draws_both_polygons);
    TEST_RUN(fig44_vertex_normal_polygon_is_smooth);
    TEST_RUN(fig44_surface_normal_polygon_is_one_colour);
    TEST_RUN(shared_library_exports_only_gl_names);
    TEST_RUN(shared_library_soname);
    TEST_RUN(headers_compile);
    free(frame[0]);
    free(frame[1]);
    return test_finish();
}
