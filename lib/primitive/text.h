/* SPDX-License-Identifier: MIT */
/*
 * text.h - the text stage: the current character position and raster
 * characters drawn from the font table (font.h) through the raster
 * stage.
 */
#ifndef IGL_TEXT_H
#define IGL_TEXT_H

#include "context.h"

/* ops (see ops.def).  charstr's payload is two floats per character,
 * the high and the low 16 bits of its code, so any 32-bit code records
 * exactly. */
void igl_text_cmov(struct igl_context *c, float x, float y, float z);
void igl_text_charstr(struct igl_context *c, const float *codes, long n);
void igl_text_font(struct igl_context *c, long n);

/* The character codes of a string of the given type (lcharstr(3G)):
 * the count and a malloc'd array in *out, or -1 after a warning naming
 * call.  charstr, lcharstr and strwidth read their strings with it. */
long igl_text_decode(struct igl_context *c, const char *call, long type,
                     const void *str, unsigned long **out);

#endif
