/* SPDX-License-Identifier: MIT */
/*
 * output.h - headless output: when and where frames are written
 * (IRISGL_OUTPUT, irisgl_save_frame), frame numbering, the eye-space
 * depth that goes into EXR files, and the exit-time flush.
 */
#ifndef IGL_OUTPUT_H
#define IGL_OUTPUT_H

#include <stddef.h>

struct igl_context;
struct igl_window;

/* Where frames go and how many went: the output stage's state, and the
 * live display's (display.h's enum igl_display_state). */
struct igl_output {
    char *path;                 /* IRISGL_OUTPUT or irisgl_set_output */
    int set_by_call;
    long frame_limit;           /* IRISGL_FRAMES, 0 = none */
    long frames_unwritten;      /* drawn with nowhere to go */
    long frames_saved;          /* written by any means */
    int notice_off;             /* IRISGL_QUIET, or already warned */
    long frames_ok, frames_failed;      /* headless frame writes */
    int display_state;          /* display_sdl.c */
};

/* Reads IRISGL_OUTPUT, IRISGL_FRAMES and IRISGL_QUIET. */
void igl_output_init(struct igl_context *c);

/* The program is ending (context.c's exit handler): every window's last
 * frame, the notice about frames with nowhere to go, and exit status 1
 * when output was asked for and not one frame could be written. */
void igl_output_at_exit(struct igl_context *c);

/* A double-buffered window just swapped: write its new visible frame
 * (the caller then tells pacing, igl_pace_swapped). */
void igl_output_swapped(struct igl_context *c, struct igl_window *w);

/* gflush, finish, gexit, winclose, exit: write a single-buffered window
 * that changed since it was last written; call names the trigger. */
void igl_output_flush(struct igl_context *c, struct igl_window *w,
                      const char *call);

/* Writes w's visible frame to path, or with tmp set to a registered
 * temporary beside path whose name goes to *tmp (irisgl_save_frame_temp);
 * 0 or -1 (after one warning). */
int igl_output_write_temp(struct igl_context *c, struct igl_window *w,
                          const char *path, char **tmp, const char *call);

/* Writes w's visible frame to path; 0 or -1 (after one warning). */
int igl_output_write(struct igl_context *c, struct igl_window *w,
                     const char *path, const char *call);

/* Expands the frame-number conversion (%d, %04d, ...) of a path and
 * adds -<gid> before the extension for windows after the first.
 * Returns 0, or -1 if the pattern is malformed. */
int igl_output_path(char *out, size_t size, const char *pattern, long frame,
                    long gid, long first_gid);

#endif
