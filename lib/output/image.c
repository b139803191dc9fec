/* SPDX-License-Identifier: MIT */
/*
 * image.c - the image-output stage's front door (see image.h).
 *
 * Owns: choosing the format from the file name (image_check.c checks the
 * image and words the errors), and the one way a frame
 * reaches a file: through a fresh temporary in the target's directory,
 * made, registered and renamed into place by tempfile.c (the registry the
 * tools write through too), so a fatal signal removes it and a reader (or
 * a crash) never sees a half-written frame under the final name.  There
 * is no writer that opens the target itself.  The format encoders are
 * image_png.c and image_exr.c; each writes an already-open temporary.
 */
#include "image.h"
#include "tempfile.h"

#include <errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

typedef int (*writer_fn)(int fd, const char *name,
                         const struct igl_image *img, char *err,
                         size_t errlen);

/* The writer for path's extension, or NULL.  Only the last component is
 * looked at, so "out.png/frame" has no extension. */
static writer_fn pick_writer(const char *path)
{
    const char *base = strrchr(path, '/');
    const char *dot;

    base = base ? base + 1 : path;
    dot = strrchr(base, '.');
    if (!dot)
        return NULL;
    if (strcasecmp(dot, ".png") == 0)
        return igl_image_write_png_fd;
    if (strcasecmp(dot, ".exr") == 0)
        return igl_image_write_exr_fd;
    return NULL;
}

int igl_image_stores_depth(const char *path)
{
    return pick_writer(path) == igl_image_write_exr_fd;
}

int igl_image_write_temp(const char *path, const struct igl_image *img,
                         char **tmp_out, char *err, size_t errlen)
{
    writer_fn writer;
    char *tmp = NULL;
    int fd;

    if (!path || !*path)
        return igl_image_fail(err, errlen, "\"\"", "no file name");
    writer = pick_writer(path);
    if (!writer)
        return igl_image_fail(err, errlen, path,
                              "unknown image format (the name must end in "
                              ".png or .exr)");
    if (igl_image_check(img, path, err, errlen))
        return -1;

    /* The temporary is registered: a fatal signal removes it. */
    fd = igl_tempfile_create(path, &tmp);
    if (fd < 0)
        return igl_image_fail(err, errlen, path, "%s", strerror(errno));

    /* From here every failure removes the temporary file; the target is
     * not touched at all. */
    if (writer(fd, path, img, err, errlen) != 0) {
        close(fd);
        igl_tempfile_discard(tmp);
        free(tmp);
        return -1;
    }
    /* close() can report a deferred write error (NFS, quota). */
    if (close(fd) != 0) {
        igl_image_fail(err, errlen, path, "%s", strerror(errno));
        igl_tempfile_discard(tmp);
        free(tmp);
        return -1;
    }
    *tmp_out = tmp;
    return 0;
}

int igl_image_write(const char *path, const struct igl_image *img,
                    char *err, size_t errlen)
{
    char *tmp;

    if (igl_image_write_temp(path, img, &tmp, err, errlen) != 0)
        return -1;
    /* The final rename replaces a symbolic link at path rather than
     * writing through it. */
    if (igl_tempfile_commit(tmp, path) != 0) {
        igl_image_fail(err, errlen, path, "%s", strerror(errno));
        igl_tempfile_discard(tmp);
        free(tmp);
        return -1;
    }
    free(tmp);
    return 0;
}

int igl_image_known_format(const char *path)
{
    return pick_writer(path) != NULL;
}
