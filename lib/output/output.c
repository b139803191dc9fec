/* SPDX-License-Identifier: MIT */
/*
 * output.c - headless output.
 *
 * With IRISGL_OUTPUT set (or irisgl_set_output called), a double-buffered
 * window writes its visible frame at every swapbuffers; a single-buffered
 * one is written when the program flushes (gflush, finish), ends (gexit,
 * winclose, exit) and has drawn since the last write.  The EXR Z channel
 * holds eye-space depth, recovered from the z buffer with the last
 * projection matrix the program loaded.
 */
#include "output.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "context.h"
#include "frame.h"
#include "image.h"
#include "planes.h"

/* A program that drew frames with nowhere to send them is told so once,
 * at exit: headless, a silent run that writes nothing looks like a
 * success.  IRISGL_QUIET=1 silences it; so does choosing the output with
 * irisgl_set_output, saving a frame by name, or a malformed IRISGL_OUTPUT
 * (already warned about). */
static void notice_unwritten(struct igl_context *c)
{
    if (c->output.frames_unwritten == 0 || c->output.frames_saved > 0 ||
        c->output.notice_off || c->output.set_by_call)
        return;
    igl_warn(c, "exit", "%ld frame%s drawn but not written: IRISGL_OUTPUT "
             "is not set (e.g. IRISGL_OUTPUT=frame%%04d.png or .exr writes "
             "them; IRISGL_QUIET=1 silences this notice)",
             c->output.frames_unwritten,
             c->output.frames_unwritten == 1 ? "" : "s");
}

/* At exit: the last frames, then, if the program asked for output and
 * not one frame could be written, a summary and exit status 1, so that a
 * script sees the failure (each failure was reported as it happened).
 * _exit after flushing stdio: exit() must not be called again here. */
void igl_output_at_exit(struct igl_context *c)
{
    int owns_a_window = 0;
    for (long i = 0; i < c->wm.nwindows; i++) {
        igl_output_flush(c, c->wm.windows[i], "exit");
        owns_a_window |= c->wm.windows[i]->opened_by == (long)getpid();
    }
    /* A forked child that opened no window of its own has no frames and
     * no exit status of the library's to report: the counts it inherited
     * are its parent's. */
    if (c->wm.nwindows > 0 && !owns_a_window)
        return;
    notice_unwritten(c);
    if (c->output.path && c->output.frames_failed > 0 &&
        c->output.frames_ok == 0) {
        char msg[96];
        snprintf(msg, sizeof msg, "no frame could be written (%ld failed); "
                 "exit status 1", c->output.frames_failed);
        igl_warn_text(c, "exit", msg);
        fflush(NULL);
        _exit(1);
    }
}

/* IRISGL_OUTPUT must name a known format and hold at most one %d-style
 * conversion; otherwise one warning now, rather than one at every frame
 * or none at all. */
static void set_output_from_env(struct igl_context *c, const char *path)
{
    char probe[4096];

    if (igl_output_path(probe, sizeof probe, path, 0, 0, 0) < 0) {
        igl_warn(c, "IRISGL_OUTPUT", "'%s' is malformed: at most one "
                 "%%d-style frame number (%%d, %%04d), %%%% for a %%; no "
                 "frames will be written", path);
    } else if (!igl_image_known_format(probe)) {
        igl_warn(c, "IRISGL_OUTPUT", "'%s' must end in .png or .exr; no "
                 "frames will be written", path);
    } else {
        c->output.path = igl_strdup(path);
        return;
    }
    c->output.notice_off = 1;
}

void igl_output_init(struct igl_context *c)
{
    const char *path = getenv("IRISGL_OUTPUT");
    long n;

    if (path && *path)
        set_output_from_env(c, path);
    if (igl_env_long(c, "IRISGL_FRAMES", 1, LONG_MAX, &n) > 0)
        c->output.frame_limit = n;
    if (igl_env_long(c, "IRISGL_QUIET", 0, 1, &n) > 0 && n)
        c->output.notice_off = 1;
}

int igl_output_path(char *out, size_t size, const char *pattern, long frame,
                    long gid, long first_gid)
{
    size_t o = 0;
    int conversions = 0;
    const char *dot, *slash;
    char tmp[64];
    for (const char *p = pattern; *p; p++) {
        if (*p == '%' && p[1] == '%') {
            tmp[0] = '%';
            tmp[1] = 0;
            p++;
        } else if (*p == '%') {
            /* Only an integer conversion is allowed: %d, %4d, %04d. */
            int zero = 0, width = 0;
            p++;
            if (*p == '0') {
                zero = 1;
                p++;
            }
            while (*p >= '0' && *p <= '9' && width < 64)
                width = width * 10 + (*p++ - '0');
            if (*p != 'd' || conversions++ || width >= 64)
                return -1;
            snprintf(tmp, sizeof tmp, zero ? "%0*ld" : "%*ld", width, frame);
        } else {
            tmp[0] = *p;
            tmp[1] = 0;
        }
        size_t n = strlen(tmp);
        if (o + n + 1 > size)
            return -1;
        memcpy(out + o, tmp, n);
        o += n;
    }
    out[o] = 0;
    if (gid != first_gid) {
        /* A second window must not overwrite the first one's frames. */
        char suffix[32];
        size_t sl, tail;
        snprintf(suffix, sizeof suffix, "-%ld", gid);
        sl = strlen(suffix);
        dot = strrchr(out, '.');
        slash = strrchr(out, '/');
        if (!dot || (slash && dot < slash))
            dot = out + o;
        tail = (size_t)(out + o - dot);
        if (o + sl + 1 > size)
            return -1;
        memmove((char *)dot + sl, dot, tail + 1);
        memcpy((char *)dot, suffix, sl);
    }
    return 0;
}

/* Eye-space distance along the view axis for each stored z: the inverse
 * of the viewport's depth mapping and of the projection's z row.  A z at
 * the far end of the depth range (where nothing was drawn, after zclear)
 * is given the far distance the projection call was made with, exactly,
 * rather than the float matrix's rounded inverse of it. */
static float *eye_depth(const struct igl_window *w)
{
    size_t n = (size_t)w->fb.width * (size_t)w->fb.height;
    const float (*p)[4] = (const float (*)[4])w->st.m.last_projection;
    double a = p[2][2], b = p[3][2], cc = p[2][3], d = p[3][3];
    double zn = (double)w->st.znear, zf = (double)w->st.zfar;
    float *out = malloc(n * sizeof *out);
    if (!out)
        return NULL;
    for (size_t i = 0; i < n; i++) {
        if (w->fb.z[i] >= zf) {
            out[i] = (float)w->st.m.last_far;
            continue;
        }
        double ndc = zf != zn ? 2.0 * (w->fb.z[i] - zn) / (zf - zn) - 1.0 : 0;
        /* ndc = (a ze + b) / (cc ze + d)  =>  ze = (b - d ndc) / (cc ndc - a) */
        double den = cc * ndc - a;
        double ze = den != 0.0 ? (b - d * ndc) / den : INFINITY;
        out[i] = isfinite(ze) ? (float)-ze : INFINITY;
    }
    return out;
}

/* Writes w's visible frame for path: renamed into place, or (tmp not
 * NULL) left in a registered temporary whose name goes to *tmp. */
int igl_output_write_temp(struct igl_context *c, struct igl_window *w,
                          const char *path, char **tmp, const char *call)
{
    struct igl_image img;
    char err[512];
    float *depth = NULL;
    uint32_t *shown = NULL;
    int rc;
    igl_frame_settle(c);
    memset(&img, 0, sizeof img);
    img.width = w->fb.width;
    img.height = w->fb.height;
    img.rgba = igl_frame_visible(w);
    if (igl_frame_needs_resolve(c, w)) {
        /* Colour indices and system planes become the colours shown. */
        shown = malloc((size_t)img.width * (size_t)img.height * sizeof *shown);
        if (!shown) {
            igl_warn(c, call, "out of memory for the frame (not written)");
            return -1;
        }
        igl_frame_resolve(c, w, img.rgba, shown);
        img.rgba = shown;
    }
    if (igl_image_stores_depth(path))
        img.depth = depth = eye_depth(w);
    rc = tmp ? igl_image_write_temp(path, &img, tmp, err, sizeof err)
             : igl_image_write(path, &img, err, sizeof err);
    free(depth);
    free(shown);
    if (rc != 0) {
        /* Each distinct failure (path, reason) is reported once. */
        igl_warn_text(c, call, err);
        return -1;
    }
    c->output.frames_saved++;
    return 0;
}

int igl_output_write(struct igl_context *c, struct igl_window *w,
                     const char *path, const char *call)
{
    return igl_output_write_temp(c, w, path, NULL, call);
}

static void write_numbered(struct igl_context *c, struct igl_window *w,
                           const char *call)
{
    /* Room for the pattern, one conversion of width < 64 and the window
     * suffix: the path is never too long for its buffer, whatever the
     * pattern's length, so -1 below only means a malformed pattern. */
    size_t size = strlen(c->output.path ? c->output.path : "") + 128;
    char *path;
    long first = c->wm.nwindows > 0 ? c->wm.windows[0]->gid : w->gid;
    /* Only the process that opened the window writes its frames: a
     * forked child (which inherited the window, drawn or not) would
     * otherwise overwrite the parent's numbered files with its own
     * picture, at its swapbuffers or at its exit. */
    if (w->opened_by != (long)getpid())
        return;
    if (!c->output.path) {
        c->output.frames_unwritten++;
        return;
    }
    if (!(path = malloc(size))) {
        igl_warn(c, call, "out of memory for the output path");
        c->output.frames_failed++;
        return;
    }
    if (igl_output_path(path, size, c->output.path, w->frames_written,
                        w->gid, first) < 0) {
        igl_warn(c, call, "output path '%s' is malformed (only one %%d-style "
                 "conversion is allowed)", c->output.path);
        c->output.frames_failed++;
        free(path);
        return;
    }
    if (igl_output_write(c, w, path, call) == 0) {
        w->frames_written++;
        c->output.frames_ok++;
    } else {
        c->output.frames_failed++;
    }
    free(path);
    w->dirty = 0;
}

void igl_output_swapped(struct igl_context *c, struct igl_window *w)
{
    c->pace.writing = 1;
    write_numbered(c, w, "swapbuffers");
    c->pace.writing = 0;
}

void igl_output_flush(struct igl_context *c, struct igl_window *w,
                      const char *call)
{
    if (!w->config.doublebuffer && w->dirty)
        write_numbered(c, w, call);
}
