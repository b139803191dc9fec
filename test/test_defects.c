/* SPDX-License-Identifier: MIT */
/*
 * test_defects.c - small defects that once lost data or misreported:
 * object data read then written is a fixed point (snorm normals kept as
 * given, comments ending in carriage returns kept whole, addnorm's own
 * output unchanged), and a headless output path longer than any fixed
 * buffer is reported as the write error it is, not as malformed.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"
#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

/* text read as object data and written back; malloc'd, or NULL. */
static char *round_trip(const char *text, size_t len, size_t *outlen)
{
    FILE *in = fmemopen((void *)text, len, "r");
    char *out = NULL, err[256];
    size_t n = 0;
    FILE *fp;
    irisgl_model *m = NULL;

    if (!in)
        return NULL;
    if (irisgl_objdata_read(in, "t.obj", &m, err, sizeof err) != 0) {
        test_note("%s", err);
        fclose(in);
        return NULL;
    }
    fclose(in);
    fp = open_memstream(&out, &n);
    if (fp) {
        irisgl_objdata_write(fp, m, err, sizeof err);
        fclose(fp);
    }
    irisgl_model_free(m);
    *outlen = n;
    return out;
}

static void snorm_normal_kept_as_given(void)
{
    static const char text[] =
        "snorm\n3\n0 0 0\n1 0 0\n0 1 0\n0 0 2.5\n\n";
    size_t n1 = 0, n2 = 0;
    char *once = round_trip(text, sizeof text - 1, &n1);
    char *twice = once ? round_trip(once, n1, &n2) : NULL;

    /* the normal is not made unit length */
    CHECK(once && strstr(once, "2.5000\n"), "written as '%s'",
          once ? once : "(nothing)");
    CHECK(twice && n1 == n2 && memcmp(once, twice, n1) == 0,
          "a second pass changes '%s' into '%s'", once ? once : "",
          twice ? twice : "");
    free(once);
    free(twice);
}

static void comment_carriage_returns_survive(void)
{
    static const char text[] = "# three CRs\r\r\r\n";
    const char *want = "# three CRs\r\r";   /* the CRLF newline's CR goes */
    char *cur = igl_strdup(text);
    size_t len = sizeof text - 1;

    for (int pass = 0; pass < 3 && cur; pass++) {
        size_t n = 0;
        char *next = round_trip(cur, len, &n);
        free(cur);
        cur = next;
        len = n;
    }
    CHECK(cur && len == strlen(want) + 2 && memcmp(cur, want, strlen(want)) == 0,
          "after three passes: '%s' (%zu bytes)", cur ? cur : "", len);
    free(cur);
}

/* addnorm's output of every ship reads and writes back unchanged. */
static void addnorm_output_is_a_fixed_point(void)
{
    static const char *const ships[] = {"ddg51", "cvn68", "ffg7", "vlcc"};
    const char *build = getenv("BUILD") ? getenv("BUILD") : "build";

    for (size_t i = 0; i < sizeof ships / sizeof *ships; i++) {
        char path[512];
        size_t len = 0, n = 0;
        char *text, *out;
        snprintf(path, sizeof path, "%s/ships/%s.obj", build, ships[i]);
        text = test_slurp(path, &len);
        if (!text) {
            CHECK(0, "%s is missing", path);
            continue;
        }
        out = round_trip(text, len, &n);
        CHECK(out && n == len && memcmp(out, text, n) == 0,
              "%s changes when written back", path);
        free(text);
        free(out);
    }
}

static void long_output_path_is_a_write_error(void)
{
    size_t n = 6000;
    char *pattern = malloc(n + 32);
    long gid;

    if (!pattern)
        return;
    strcpy(pattern, "/nonexistent-igl/");
    memset(pattern + strlen(pattern), 'a', n);
    strcpy(pattern + 17 + n, "_%04d.png");
    gid = fx_window(8, 8, 1);
    fx_warn_begin();
    irisgl_set_output(pattern);
    swapbuffers();
    irisgl_set_output(NULL);
    fx_warn_end();
    CHECK(fx_warn_find("malformed") == 0 &&
          fx_warn_find("cannot write /nonexistent-igl/aaaa") == 1,
          "warnings: %.200s", fx_warn_text());
    winclose(gid);
    free(pattern);
}

int main(void)
{
    TEST_RUN(snorm_normal_kept_as_given);
    TEST_RUN(comment_carriage_returns_survive);
    TEST_RUN(addnorm_output_is_a_fixed_point);
    TEST_RUN(long_output_path_is_a_write_error);
    return test_finish();
}
