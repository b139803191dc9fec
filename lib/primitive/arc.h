/* SPDX-License-Identifier: MIT */
/*
 * arc.h - arcs, screen boxes, shaded polygons and bounding boxes
 * (arc.c).
 */
#ifndef IGL_ARC_H
#define IGL_ARC_H

#include "context.h"

/* ops (see ops.def); angles in tenths of degrees */
void igl_arc_arc(struct igl_context *c, float x, float y, float r,
                 float start, float end);
void igl_arc_arcf(struct igl_context *c, float x, float y, float r,
                  float start, float end);
/* elliptical arcs: centre, x and y radii, angles */
void igl_arc_arcx(struct igl_context *c, float x, float y, float rx,
                  float ry, float start, float end);
void igl_arc_arcxf(struct igl_context *c, float x, float y, float rx,
                   float ry, float start, float end);
void igl_arc_sbox(struct igl_context *c, float x1, float y1, float x2,
                  float y2);
void igl_arc_sboxf(struct igl_context *c, float x1, float y1, float x2,
                   float y2);
/* xyzi: n vertices of x, y, z and colour index */
void igl_arc_splf(struct igl_context *c, const float *xyzi, long nfloats);
void igl_arc_bbox2(struct igl_context *c, float xmin, float ymin, float x1,
                   float y1, float x2, float y2);

/* Segments an arc or circle is drawn with per full turn. */
#define IGL_ARC_SEGMENTS 96

#endif
