/* SPDX-License-Identifier: MIT */
/*
 * attrib.h - the attribute stack: pushattributes and popattributes.
 */
#ifndef IGL_ATTRIB_H
#define IGL_ATTRIB_H

#include "context.h"

/* ops (see ops.def) */
void igl_attrib_push(struct igl_context *c);
void igl_attrib_pop(struct igl_context *c);

#endif
