/* SPDX-License-Identifier: MIT */
/*
 * sbs.h - the side-by-side scenes: geometry built once and drawn the same
 * way (same vertices, normals, material, light and projection) through
 * libirisgl and, when the bench is built with OSMesa, through Mesa's
 * llvmpipe, so the two frame times measure the same work.  Shared by
 * sidebyside.c (the comparison and the targets), sweep.c (the scaling
 * sweep) and their charts (sbs_chart.c).
 */
#ifndef SBS_H
#define SBS_H

#include <stddef.h>

struct scene;

/* What a synthetic scene is made of: polygons of `verts` vertices with a
 * unit normal per vertex, in window pixels (x right, y up) and depth -1..1
 * (an ortho projection of the window), lit Gouraud and z-buffered. */
struct sbs_mesh {
    int verts;              /* 3 or 4 */
    long npolys;
    int passes;             /* drawn this many times a frame (0: once) */
    int from_object;        /* recorded once into a display list (libirisgl:
                               makeobj/callobj; OpenGL: glNewList/glCallList)
                               and called each frame, else immediate mode */
    float *pos;             /* npolys * verts * 3 */
    float *nrm;             /* npolys * verts * 3 */
};

/* The one material and light of the synthetic scenes (polyrate's): an
 * infinite white light, ambient 0.2, a specular material. */
struct sbs_lighting {
    float ambient[3], diffuse[3], specular[3], shininess;
    float light_dir[3];     /* towards the light, eye coordinates */
    float model_ambient[3];
};
extern const struct sbs_lighting sbs_light;

enum sbs_kind { SBS_SHIPS, SBS_MESH };

struct sbs_scene {
    const char *key;        /* "ships", "small-tris", ... */
    const char *title;      /* for tables and charts */
    enum sbs_kind kind;
    int width, height;
    long polys;             /* polygons submitted per frame */
    struct sbs_mesh mesh;   /* SBS_MESH */
    struct scene *ships;    /* SBS_SHIPS: the bridge scene, z + backface */
    /* the engines' own handles */
    long iris_gid;
    long iris_object;       /* from_object: the object callobj draws */
    unsigned int mesa_list; /* display list or vertex buffer */
    unsigned int *mesa_px;  /* the RGBA buffer OSMesa draws it into */
};

/* Geometry of the synthetic scenes (fixed seed: the same every run). */
void sbs_mesh_small_tris(struct sbs_mesh *m, int w, int h, long n,
                         double area);
void sbs_mesh_big_quads(struct sbs_mesh *m, int w, int h, long n,
                        double area);
void sbs_mesh_quad_grid(struct sbs_mesh *m, int w, int h, double area);
void sbs_mesh_free(struct sbs_mesh *m);

/* The bridge scene (scenes/bridge.scene with z-buffer and backface
 * removal both on), loaded through cmd/scene.h. */
void sbs_load_ships(struct sbs_scene *sc, const char *path);
void sbs_scene_free(struct sbs_scene *sc);

/* Ship scene frame f is drawn at time f / 30 s. */
#define SBS_FRAME_DT (1.0 / 30.0)

/* ---- libirisgl ---- */
void sbs_iris_setup(struct sbs_scene *sc);
/* Draws `frames` frames (each complete: finish()) */
void sbs_iris_frames(struct sbs_scene *sc, int first, int frames);
/* The visible frame as packed 0xAABBGGRR, bottom row first (w*h). */
const unsigned int *sbs_iris_pixels(struct sbs_scene *sc);

/* ---- OSMesa (llvmpipe) ---- */
/* 1 if built with OSMesa.  sbs_mesa_init sets LP_NUM_THREADS (unless
 * the environment has it) before the context is made; returns 0 or -1. */
int sbs_mesa_available(void);
int sbs_mesa_init(int threads);
const char *sbs_mesa_renderer(void);
int sbs_mesa_threads(void);
void sbs_mesa_setup(struct sbs_scene *sc);
/* Makes sc's buffer current (untimed: sbs_mesa_frames does it too). */
void sbs_mesa_bind(struct sbs_scene *sc);
/* Frees what sbs_mesa_setup made (sbs_scene_free calls it). */
void sbs_mesa_release(struct sbs_scene *sc);
void sbs_mesa_frames(struct sbs_scene *sc, int first, int frames);
/* Same layout as sbs_iris_pixels. */
const unsigned int *sbs_mesa_pixels(struct sbs_scene *sc);
void sbs_mesa_done(void);

/* Peak signal-to-noise ratio over R, G and B (dB; 99 when identical) and
 * the share of pixels whose largest channel difference exceeds tol. */
double sbs_psnr(const unsigned int *a, const unsigned int *b, long n,
                int tol, double *share_off);

#endif
