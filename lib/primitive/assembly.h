/* SPDX-License-Identifier: MIT */
/*
 * assembly.h - the primitive stage's vertices and the assembly of the
 * open primitive, as each window's state (struct igl_state, context.h)
 * embeds them; primitive.c fills them.
 */
#ifndef IGL_ASSEMBLY_H
#define IGL_ASSEMBLY_H

#include <stddef.h>

/* How far a vertex's colours are: lit, or (polygon vertices) waiting
 * for the normal given after them, or lit only when their polygon is
 * drawn, from normal (lighting left for later, light.h; primitive.c). */
enum igl_vertex_light {
    IGL_VERTEX_LIT,
    IGL_VERTEX_PENDING,
    IGL_VERTEX_UNLIT
};

/* A vertex after the vertex stage: clip position, its colours and the
 * eye-space position lighting needs.  front/back are lit colours (back
 * only matters with two-sided lighting). */
struct igl_vertex {
    float clip[4];
    union {
        float front[4];
        float normal[3];        /* an unlit vertex's, as given, where its
                                   colour goes once it is lit */
    };
    float back[4];
    float eye[3];
    enum igl_vertex_light light;
};

enum igl_primitive {
    IGL_PRIM_NONE,
    IGL_PRIM_POLYGON,           /* bgnpolygon */
    IGL_PRIM_OLDPOLYGON,        /* pmv .. pclos */
    IGL_PRIM_TMESH,
    IGL_PRIM_QSTRIP,
    IGL_PRIM_LINE,
    IGL_PRIM_CLOSEDLINE,
    IGL_PRIM_POINT
};

/* Vertices being assembled into the current primitive. */
struct igl_assembly {
    enum igl_primitive prim;
    const char *begun_by;       /* the call that opened it, for warnings */
    struct igl_vertex *verts;   /* polygon vertices, or strip registers */
    long count;
    size_t cap;
    long emitted;               /* strips: vertices seen so far */
    int tmesh_parity;           /* orientation of the next mesh triangle */
    int normal_since_vertex;    /* a normal came after the last vertex */
    long pending_from;          /* vertices before this one aren't pending */
    int light_later;            /* polygon vertices may be left unlit */
    long unlit;                 /* how many of verts are */
    float unlit_nm[3][3];       /* the normal matrix they go with, */
    unsigned long unlit_nm_updates; /* ... copied after this derivation */
    struct igl_vertex line_first, line_prev;
};

#endif
