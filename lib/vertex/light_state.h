/* SPDX-License-Identifier: MIT */
/*
 * light_state.h - the lighting stage's state types: the lmdef tables
 * (materials, lights, lighting models; the process's, in struct
 * igl_lmdefs) and one window's bindings with the lighting equation's
 * terms rebuilt from them (struct igl_lighting, in struct igl_state).
 * Only light.c reads inside them; context.h includes this header to
 * embed the two structs, light.h declares the functions.
 */
#ifndef IGL_LIGHT_STATE_H
#define IGL_LIGHT_STATE_H

#include <stddef.h>

#include "irisgl.h"

struct igl_material {
    float emission[3];
    float ambient[3];
    float diffuse[3];
    float specular[3];
    float shininess;
    float alpha;
    float colorindexes[3];
};

struct igl_light {
    float lcolor[3];
    float ambient[3];
    float position[4];          /* as given; w == 0 is a directional light */
    float spotdirection[3];
    float spot_exponent;
    float spot_cutoff;          /* degrees; 180 means no spot */
};

struct igl_lmodel {
    float ambient[3];
    int localviewer;
    float attenuation[2];       /* constant, linear */
    float attenuation2;         /* quadratic */
    int twoside;
};

/* A table of definitions indexed by the user's index; index 0 is the
 * predefined null definition and cannot be changed. */
struct igl_deftable {
    void *defs;                 /* array of elem_size entries */
    unsigned char *defined;
    long count;
    size_t elem_size;
};

/* The process's lmdef tables (lmdef(3G): definitions are global, the
 * bindings are each window's). */
struct igl_lmdefs {
    struct igl_deftable materials, lights, lmodels;
};

/* The lighting equation's per-light terms with the material folded in,
 * rebuilt whenever a definition, a binding or the material changes. */
struct igl_light_term {
    int local;                  /* w != 0: position, attenuation, spot */
    float position[3];          /* eye space (local lights) */
    float direction[3];         /* unit vector towards an infinite light */
    float halfway[3];           /* infinite light, infinite viewer */
    /* the three products in channels 0..2 and 0 in channel 3, so that
     * lighting adds them four channels at a time (light.c) */
    _Alignas(16) float ambient[4];      /* Cla * Cma */
    _Alignas(16) float diffuse[4];      /* Cl * Cmd */
    _Alignas(16) float specular[4];     /* Cl * Cms */
    float spot_direction[3];    /* unit, eye space */
    float spot_cos_cutoff;      /* -1 when the light is no spotlight */
    float spot_exponent;
};

struct igl_light_setup {
    int valid;
    _Alignas(16) float base[4]; /* Cme + Csa * Cma; channel 3 is 0 */
    float shininess;
    float alpha;
    int localviewer;
    int needs_eye;              /* a local light or viewer reads eye points */
    int twoside;                /* the bound lighting model's TWOSIDE */
    float attenuation[3];       /* constant, linear, quadratic */
    int nterms;
    struct igl_light_term term[MAXLIGHTS];
};

struct igl_lighting {
    struct igl_light_setup front_setup, back_setup;
    int material, backmaterial, lmodel;
    int light[MAXLIGHTS];               /* bound definition, 0 = off */
    float light_eye_position[MAXLIGHTS][4];
    float light_eye_spot[MAXLIGHTS][3];
    struct igl_material front;          /* in-use copies (lmcolor edits) */
    struct igl_material back;
    int lmcolor_mode;
    unsigned long builds;               /* setups built so far */
};

/* The most bytes igl_light_copy writes (light.h): both setups. */
#define IGL_LIGHT_COPY_MOST (16 + 2 * sizeof(struct igl_light_setup))

#endif
