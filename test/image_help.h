/* SPDX-License-Identifier: MIT */
/*
 * image_help.h - helpers shared by the test_image_* programs: each
 * case's directory and the pictures it writes.
 */
#ifndef TEST_IMAGE_HELP_H
#define TEST_IMAGE_HELP_H

#include "glfix.h"
#include "harness.h"
#include "image.h"

/* Makes $BUILD/test/image, under which every case works; call first. */
void im_setup(void);

/* A fresh, empty directory for one case: $BUILD/test/image/<name>. */
const char *im_case_dir(const char *name);

const char *im_join(const char *dir, const char *name);

/* The case's directory holds exactly want (sorted, space separated). */
#define CHECK_DIR_HOLDS(dir, want)                                         \
    CHECK(strcmp(test_listing(dir), (want)) == 0, "directory holds: %s",     \
          test_listing(dir))

/* A deterministic test pattern: every channel varies with x and y, so a
 * flip, a transpose or a channel swap all show.  Alpha is set too. */
uint32_t *im_pattern(int w, int h, uint32_t seed);

float *im_depth_pattern(int w, int h);

/* The PNG's IHDR fields, straight from the bytes. */
int im_png_header(const char *path, unsigned *w, unsigned *h, int *depth,
                  int *ctype);

/* The PNG's first row as stored (the top of the picture), as 0xAABBGGRR:
 * independent of the harness's flip, to pin the orientation. */
int im_png_top_row(const char *path, uint32_t *row, int w);

/* The R channel of the EXR's line 0 (the top by the EXR spec), decoded
 * here rather than through test_read_exr so that the writer's and the
 * reader's flips cannot cancel out unnoticed. */
int im_exr_top_red(const char *path, float *out, int w);

/* Writes, reads back with the harness and compares exactly (alpha forced
 * opaque for RGB files). */
void im_png_roundtrip(const char *path, int w, int h, int has_alpha);

/* Writes an EXR and checks it: channel list and types, ZIP, colour within
 * half quantisation of the sRGB decode of value/255 (scene-linear) and
 * equal to the nearest half, alpha (value/255),
 * Z bit-exact, orientation.  Returns the largest colour error seen. */
double im_exr_roundtrip(const char *path, int w, int h, int has_alpha,
                        int with_z);

#endif
