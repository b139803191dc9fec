/* SPDX-License-Identifier: MIT */
/*
 * test_env.c - honest defaults: a program that drew frames with no
 * IRISGL_OUTPUT is told so, once, at exit, unless IRISGL_QUIET=1 or it
 * chose its output itself; a malformed IRISGL_* value is one warning
 * naming the variable, never silently ignored (docs/design.md
 * "Environment").  Each case is a fresh child process (the environment
 * is read at start-up): "test_env <mode> <dir>".
 */
#include "glfix.h"
#include "harness.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Draws n double-buffered frames. */
static void frames(int n)
{
    fx_open(4, 4, 1);
    for (int i = 0; i < n; i++) {
        cpack(0xff0000ff);
        clear();
        swapbuffers();
    }
}

static int child_main(const char *mode, const char *dir)
{
    if (strcmp(mode, "draw3") == 0)
        frames(3);
    else if (strcmp(mode, "saved") == 0) {
        char path[900];
        snprintf(path, sizeof path, "%s/s.png", dir);
        frames(2);
        return irisgl_save_frame(path) == 0 ? 0 : 4;
    } else if (strcmp(mode, "nothing") == 0)
        return 0;
    return 0;
}

/* Runs a child; its exit status, output in *out. */
static int child(const char *mode, const char *const *env, char **out)
{
    const char *dir = test_case_dir("env", mode);
    return test_run_self(mode, dir, env, out);
}

static const char notice[] = "irisgl: exit: 3 frames drawn but not written";

static void drawing_without_output_gets_one_notice(void)
{
    const char *env[] = {"IRISGL_OUTPUT=", "IRISGL_QUIET=", NULL};
    char *out = NULL;
    int rc = child("draw3", env, &out);
    CHECK(rc == 0, "exit %d", rc);
    CHECK(test_count_lines(out, notice) == 1, "want one '%s' line, got: %s",
          notice, out);
    CHECK(strstr(out, "IRISGL_OUTPUT=frame%04d.png") != NULL &&
              strstr(out, "IRISGL_QUIET=1") != NULL,
          "the notice says how to get the frames and how to silence it: %s",
          out);
    free(out);
}

static void notice_is_silenceable_and_only_when_due(void)
{
    const char *quiet[] = {"IRISGL_OUTPUT=", "IRISGL_QUIET=1", NULL};
    const char *plain[] = {"IRISGL_OUTPUT=", "IRISGL_QUIET=", NULL};
    char *out = NULL;

    child("draw3", quiet, &out);
    CHECK(strstr(out, "irisgl:") == NULL, "IRISGL_QUIET=1 printed: %s", out);
    free(out);
    child("saved", plain, &out);
    CHECK(strstr(out, "irisgl:") == NULL,
          "a program that saved its frame got: %s", out);
    free(out);
    child("nothing", plain, &out);
    CHECK(strstr(out, "irisgl:") == NULL, "a program that drew nothing got: %s",
          out);
    free(out);
}

/* name=value must give exactly one warning line naming name. */
static void one_warning(const char *setting, const char *want)
{
    const char *env[] = {setting, "IRISGL_QUIET=", NULL};
    char *out = NULL;
    char name[64];

    if (strncmp(setting, "IRISGL_QUIET=", 13) == 0)
        env[1] = NULL;
    size_t n = strcspn(setting, "=");

    snprintf(name, sizeof name, "irisgl: %.*s: ", (int)n, setting);
    child("draw3", env, &out);
    CHECK(test_count_lines(out, name) == 1 && strstr(out, want) != NULL,
          "%s: want one '%s...%s' line, got: %s", setting, name, want, out);
    free(out);
}

static void malformed_values_warn_once(void)
{
    one_warning("IRISGL_FRAMES=abc", "'abc' is not a whole number from 1");
    one_warning("IRISGL_FRAMES=0", "'0' is not a whole number from 1");
    one_warning("IRISGL_FRAMES=3x", "'3x' is not a whole number");
    one_warning("IRISGL_QUIET=yes", "'yes' is not a whole number from 0 to 1");
    one_warning("IRISGL_OUTPUT=f%d%d.png", "is malformed");
    one_warning("IRISGL_OUTPUT=frame.jpg", "must end in .png or .exr");
}

static void malformed_output_is_not_also_a_notice(void)
{
    const char *env[] = {"IRISGL_OUTPUT=frame.jpg", "IRISGL_QUIET=", NULL};
    char *out = NULL;
    child("draw3", env, &out);
    CHECK(test_count_lines(out, "irisgl:") == 1, "want only the warning: %s",
          out);
    free(out);
}

int main(int argc, char **argv)
{
    if (argc == 3)
        return child_main(argv[1], argv[2]);
    TEST_RUN(drawing_without_output_gets_one_notice);
    TEST_RUN(notice_is_silenceable_and_only_when_due);
    TEST_RUN(malformed_values_warn_once);
    TEST_RUN(malformed_output_is_not_also_a_notice);
    return test_finish();
}
