/* SPDX-License-Identifier: MIT */
/*
 * refimage.c - reads the reference picture and mask of `irismat fit
 * --image` with libpng's simplified reader, and turns the masked pixels
 * of a photographed sphere into fit samples.
 *
 * The mask's pixels are taken to show a sphere seen along the view
 * direction (an orthographic picture, as a swatch photographed from a
 * distance is): its centre is the mean of the mask's pixels and its
 * radius that of a disc of the same area, which is robust to a ragged
 * mask edge.  A pixel at (x, y) from the centre, in radii, has the normal
 * x*right + y*up + sqrt(1 - x^2 - y^2)*view.
 */
#include "refimage.h"
#include "util.h"
#include "vec.h"

#include <math.h>
#include <png.h>
#include <stdlib.h>
#include <string.h>

#define MAX_PIXELS ((size_t)1 << 26)
#define RIM 0.96            /* pixels beyond this radius fraction: their
                               normal is too uncertain to use */
#define MAX_SAMPLES 40000   /* the fit's cost grows with the samples */

void ref_free(struct ref_image *im)
{
    free(im->rgb);
    im->rgb = NULL;
}

int ref_read(const char *path, struct ref_image *im)
{
    png_image png;
    unsigned char *buf;
    size_t n;

    memset(im, 0, sizeof *im);
    memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path)) {
        tool_error("%s: cannot read as PNG: %s", path, png.message);
        return -1;
    }
    n = (size_t)png.width * png.height;
    if (png.width == 0 || png.height == 0 || n > MAX_PIXELS) {
        tool_error("%s: %ux%u pixels: too large (at most %zu pixels)", path,
                   png.width, png.height, MAX_PIXELS);
        png_image_free(&png);
        return -1;
    }
    png.format = PNG_FORMAT_RGB;
    buf = malloc(n * 3);
    im->rgb = malloc(n * 3 * sizeof *im->rgb);
    if (!buf || !im->rgb ||
        !png_image_finish_read(&png, NULL, buf, 0, NULL)) {
        tool_error("%s: cannot read as PNG: %s", path,
                   buf && im->rgb ? png.message : "out of memory");
        png_image_free(&png);
        free(buf);
        ref_free(im);
        return -1;
    }
    im->width = (int)png.width;
    im->height = (int)png.height;
    /* row 0 at the bottom, as in the framebuffer */
    for (int y = 0; y < im->height; y++) {
        const unsigned char *src = buf + (size_t)(im->height - 1 - y) *
                                   (size_t)im->width * 3;
        float *dst = im->rgb + (size_t)y * (size_t)im->width * 3;
        for (int i = 0; i < im->width * 3; i++)
            dst[i] = src[i] / 255.0f;
    }
    free(buf);
    return 0;
}

static int masked(const struct ref_image *mask, size_t i)
{
    const float *p = mask->rgb + 3 * i;
    return p[0] + p[1] + p[2] > 1.5f;       /* white on black */
}

int ref_sphere(const struct ref_image *mask, struct ref_sphere *s)
{
    double sx = 0, sy = 0;
    size_t count = 0, n = (size_t)mask->width * (size_t)mask->height;

    for (size_t i = 0; i < n; i++)
        if (masked(mask, i)) {
            sx += (double)(i % (size_t)mask->width);
            sy += (double)(i / (size_t)mask->width);
            count++;
        }
    if (count < 16)
        return -1;
    s->cx = sx / (double)count;
    s->cy = sy / (double)count;
    s->r = sqrt((double)count / 3.14159265358979323846);
    return 0;
}

int ref_samples(const struct ref_image *img, const struct ref_image *mask,
                const struct ref_sphere *sph, const double light[3],
                const double view[3], struct mf_sample **out, size_t *nout)
{
    double l[3], v[3], h[3], up[3] = { 0, 1, 0 }, right[3];
    size_t n = (size_t)img->width * (size_t)img->height, count = 0, k = 0;
    size_t stride;
    struct mf_sample *s;

    memcpy(l, light, sizeof l);
    memcpy(v, view, sizeof v);
    igl_normalize3(l);
    igl_normalize3(v);
    igl_add3(l, v, h);
    if (igl_dot3(h, h) < 1e-12)
        return -1;          /* light straight behind the sphere */
    igl_normalize3(h);
    /* the picture's up is the world's y made perpendicular to the view */
    double d = igl_dot3(up, v);
    for (int i = 0; i < 3; i++)
        up[i] -= d * v[i];
    if (igl_dot3(up, up) < 1e-12) {
        up[0] = 0;
        up[1] = 0;
        up[2] = -1;
    }
    igl_normalize3(up);
    igl_cross3(up, v, right);
    for (size_t i = 0; i < n; i++)
        if (masked(mask, i))
            count++;
    stride = count / MAX_SAMPLES + 1;
    s = malloc((count / stride + 1) * sizeof *s);
    if (!s)
        return -1;
    count = 0;
    for (size_t i = 0; i < n; i++) {
        double x, y, z2, nrm[3];
        if (!masked(mask, i) || count++ % stride)
            continue;
        x = ((double)(i % (size_t)img->width) - sph->cx) / sph->r;
        y = ((double)(i / (size_t)img->width) - sph->cy) / sph->r;
        z2 = 1 - x * x - y * y;
        if (z2 < 1 - RIM * RIM)
            continue;
        for (int c = 0; c < 3; c++)
            nrm[c] = x * right[c] + y * up[c] + sqrt(z2) * v[c];
        s[k].ndl = igl_dot3(nrm, l);
        s[k].ndh = igl_dot3(nrm, h);
        for (int c = 0; c < 3; c++)
            s[k].rgb[c] = img->rgb[3 * i + (size_t)c];
        k++;
    }
    *out = s;
    *nout = k;
    return 0;
}
