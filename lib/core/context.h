/* SPDX-License-Identifier: MIT */
/*
 * context.h - the one context struct that holds all of libirisgl's state,
 * and the plain types that flow between pipeline stages.
 *
 * Global to the process: the windows, the lighting definitions (lmdef
 * tables), the colour map, the display-list objects, the event queue and
 * the warning bookkeeping, each stage's in a type its own header
 * declares.  Per window: the framebuffer and the whole
 * drawing state, as IRIS GL keeps a graphics state per window.
 */
#ifndef IGL_CONTEXT_H
#define IGL_CONTEXT_H

#include <stddef.h>
#include <stdint.h>

#include "assembly.h"
#include "base.h"
#include "clip.h"
#include "cmap.h"
#include "fragment_tables.h"
#include "pixmode.h"
#include "input.h"
#include "irisgl.h"
#include "light_state.h"
#include "menu.h"
#include "object.h"
#include "output.h"
#include "raster.h"
#include "route.h"
#include "setup.h"
#include "warn.h"
#include "window.h"

/* The IRIS-4D/70G screen, the size of a window nobody asked to size. */
#define IGL_SCREEN_WIDTH 1280
#define IGL_SCREEN_HEIGHT 1024

/* Windows larger than this in either direction are refused: Screencoord
 * is a short, so nothing beyond it can be addressed anyway. */
#define IGL_MAX_WINDOW_SIZE 32767


typedef float igl_mat4[4][4];

/* clipplane(3G): the IRIS-4D's user clip planes, 0..5. */
#define IGL_USER_CLIP_PLANES 6

/* ---- the drawing state of one window ------------------------------- */

#define IGL_MATRIX_STACK_DEPTH MATRIXSTACKDEPTH
#define IGL_VIEWPORT_STACK_DEPTH VPSTACKDEPTH

struct igl_matrices {
    int mode;                           /* MSINGLE, MVIEWING, MPROJECTION */
    igl_mat4 stack[IGL_MATRIX_STACK_DEPTH]; /* single or ModelView stack */
    int depth;                          /* entries in use, >= 1 */
    igl_mat4 projection;                /* MVIEWING / MPROJECTION only */
    igl_mat4 last_projection;           /* last perspective/ortho/window */
    double last_far;                    /* its far plane's eye distance */
    int have_projection;
    /* Derived on demand (dirty is set by every change). */
    int dirty;
    unsigned long updates;              /* derivations so far */
    igl_mat4 object_to_clip;
    float normal_matrix[3][3];          /* inverse transpose of MV's 3x3 */
};

enum igl_last_attribute { IGL_LAST_NORMAL, IGL_LAST_COLOR };

/* The current character position: window pixel coordinates after cmov's
 * transformation, and the z its characters are drawn at.  undefined is
 * set when cmov's point fell outside the viewport (cmov(3G)). */
struct igl_charpos {
    long x, y;
    double z;
    int undefined;
};

/* What pushattributes saves: the state pushattributes(3G) lists that
 * the library keeps (attrib.c). */
struct igl_attributes {
    float color[4];
    long color_index;
    int draw_front, draw_back;
    int linewidth;
    int font;
    uint32_t writemask;                 /* writemask, RGB writemask */
    long linestyle;
    int lsrepeat;
    long pattern;
};

struct igl_state {
    struct igl_matrices m;
    struct igl_rect viewport;
    struct igl_rect viewport_stack[IGL_VIEWPORT_STACK_DEPTH];
    int viewport_depth;
    struct igl_rect scrmask;

    float color[4];                     /* current colour, 0..1 */
    long color_index;
    float normal[3];                    /* current normal, object space */
    enum igl_last_attribute last_attribute;
    int normalize_mode;                 /* NAUTO / NNORMALIZE (both renormalise) */

    int shademodel;
    int zbuffer;
    int zfunction;
    int zwrite;
    long znear, zfar;                   /* lsetdepth */
    int backface, frontface;
    int blend_src, blend_dst;
    int draw_front, draw_back;          /* frontbuffer / backbuffer */
    int readsource;
    int oldpolygon;                     /* glcompat(GLC_OLDPOLYGON) */
    int linewidth;

    struct igl_lighting light;

    /* ---- write masks, logic ops, line styles, patterns, colour-map
     * shading and drawing modes (frame.c builds the raster mode) ---- */
    uint32_t writemask;                 /* normal planes: index or 0xAABBGGRR */
    int logicop;                        /* LO_*, LO_SRC = plain write */
    long linestyle;                     /* setlinestyle index */
    int lsrepeat;                       /* 1..256 */
    long pattern;                       /* setpattern index, 0 = solid */
    int drawmode;                       /* NORMALDRAW, OVERDRAW, ... */
    /* drawmode(3G): each drawing mode keeps its own current colour and
     * write mask; the inactive modes' are saved here. */
    struct igl_mode_save {
        long color_index;
        float color[4];
        uint32_t writemask;
    } mode_save[IGL_PLANE_KINDS + 1];   /* IGL_PLANE_KINDS = normal */
    int depthcue;                       /* depthcue(TRUE) */
    long shade_lo, shade_hi;            /* lshaderange indices */
    long shade_z1, shade_z2;            /* ... and their z range */
    short rgb_lo[3], rgb_hi[3];         /* lRGBrange colours */
    long rgb_z1, rgb_z2;                /* ... and their z range */
    int linesmooth, pntsmooth, polysmooth;
    int resetls;                        /* resetls(TRUE): restart per segment */
    int lsbackup;                       /* lsbackup(TRUE): last 2 pixels on */
    int64_t ls_phase;                   /* line style pixels used so far */
    int pntsize;                        /* pntsize: points n x n pixels */

    float cpos[3];                      /* current graphics position */
    struct igl_charpos charpos;         /* current character position */
    int font;                           /* current raster font */
    struct igl_attributes attr_stack[ATTRIBSTACKDEPTH];
    int attr_depth;                     /* pushattributes entries in use */
    struct igl_pixmode pix;             /* pixmode, rectzoom, zdraw */
    struct igl_assembly as;

    /* curves and patches (curve.c) */
    long curve_basis, patch_basis[2];   /* defbasis ids, 0 = none yet */
    long curve_precision;
    long patch_precision[2], patch_curves[2];
    /* ---- alpha test, polygon mode, screen box, user clip planes ---- */
    int afunc, aref;                    /* afunction; AF_ALWAYS: off */
    int polymode;                       /* PYM_*; 0 is PYM_FILL */
    int scrbox_mode;                    /* SB_TRACK or not (0: SB_RESET) */
    long scrbox[4];                     /* left, right, bottom, top */
    int scrbox_set;                     /* a box tracked since SB_RESET */
    struct igl_user_clip {
        int defined, on;
        double plane[4];                /* eye space, as clipplane got it */
    } clipplanes[IGL_USER_CLIP_PLANES];

    /* ---- the raster mode chosen once ---- */
    /* The raster mode igl_fragment_mode (fragment.c) built from the
     * fields it reads, kept until one of them changes: each of their
     * setters calls igl_state_mode_changed, and the context-wide inputs
     * (the line style and pattern tables, multimap) bump
     * c->fragment.generation.  Zeroed (stale) by igl_state_init. */
    struct igl_mode_cache {
        int valid;
        unsigned long tables;           /* c->fragment.generation then */
        struct igl_raster_mode mode;    /* as for a polygon, exclusive */
        unsigned long builds;           /* how often it was built */
    } mode_cache;
    /* The polygon set-up state the drawing threads read, built from the
     * raster mode above and a few fields (primitive/setup.h). */
    struct igl_setup_cache setup_cache;
    /* ... and with a copy of the lighting setups (the same header). */
    struct igl_lit_cache lit_cache;
    /* ---- end of the raster mode chosen once ---- */
};

/* A field the raster mode is built from changed: build it anew. */
static inline void igl_state_mode_changed(struct igl_state *st)
{
    st->mode_cache.valid = 0;
}

/* ---- windows and the framebuffer ----------------------------------- */

struct igl_framebuffer {
    int width, height;
    /* RGB windows: 0xAABBGGRR; colour-map windows: the colour index
     * (low 12 bits).  Row 0 at the bottom.  igl_frame_rgba resolves. */
    uint32_t *color[2];
    int32_t *z;
    int front;                  /* index of the visible buffer */
    /* System planes, NULL until first drawn into: one index per pixel. */
    uint32_t *plane[IGL_PLANE_KINDS];
};

struct igl_config {
    int rgb;                    /* RGBmode, else colour-map mode */
    int doublebuffer;
    int overlay_planes, underlay_planes;    /* overlay(), underlay() */
    int multimap;                           /* multimap(), else onemap() */
};

struct igl_shown;

struct igl_window {
    long gid;
    char *title;
    int x, y;                   /* origin on the screen */
    struct igl_config config;   /* in effect */
    struct igl_config pending;  /* takes effect at gconfig */
    struct igl_framebuffer fb;
    struct igl_state st;
    long frames_written;
    int dirty;                  /* drawn into since the last write */
    long opened_by;             /* pid of the process that opened it: a
                                 * forked child never writes its frames */

    /* window-manager state (window.c) */
    long parent;                /* swinopen: the parent's gid, else 0 */
    char *icon_title;
    long icon_w, icon_h;        /* iconsize */
    long stack;                 /* stacking order: larger is nearer */
    int noport;                 /* noport: never shown nor written */
    int background;             /* imakebackground */
    int fullscreen;             /* between fullscrn and endfullscrn */
    int saved_x, saved_y, saved_w, saved_h;     /* geometry before it */
    struct igl_shown *shown;    /* its desktop window (display_sdl.c) */
};

struct igl_select;
struct igl_fonts;
struct igl_curve_bases;
struct igl_nurbs;

/* ---- the context --------------------------------------------------- */

struct igl_context {
    /* ---- the core-window stages: the current window (everything uses
     * it), the window manager (window.h), input and its queue, cursors,
     * the event script, pacing (input.h), menus (menu.h), output and
     * the live display (output.h), the textport (window.h), the
     * warnings (warn.h) ---- */
    struct igl_window *cur;
    struct igl_windows wm;
    struct igl_input input;
    struct igl_cursors cursors;
    struct igl_menus menus;
    struct igl_script script;
    struct igl_pace pace;
    struct igl_output output;
    struct igl_textport textport;
    struct igl_warnings warn;
    /* ---- end of the core-window stages ---- */

    /* ---- drawing-state stages: the lmdef tables (light_state.h), the
     * fonts (font.h), the colour map (cmap.h), the defbasis matrices
     * (curve.h) and the NURBS being defined (nurbs_int.h) ---- */
    struct igl_lmdefs lmdefs;
    struct igl_fonts *fonts;            /* NULL until a font is looked up */
    struct igl_cmap cmap;
    struct igl_curve_bases *bases;      /* NULL until defbasis */
    struct igl_nurbs *nurbs;            /* NULL until a NURBS call */

    struct igl_objects objects;         /* display lists (object.h) */

    /* where primitives go, picking, selection and feedback, the name
     * stack, hit codes (route.h) */
    struct igl_route route;

    /* the pipeline's reused work areas and the bands (route.h) */
    struct igl_route_work work;
    /* the line style and pattern tables (fragment_tables.h) */
    struct igl_fragment_tables fragment;

    /* the 4D's pixel-transfer operations (pixel_xfer.c); NULL until set */
    struct igl_xfer *xfer;
};

/* The process's context, created on first use. */
struct igl_context *igl_context(void);

/* The current window, or NULL after one warning naming call. */
static inline struct igl_window *igl_window_for(struct igl_context *c,
                                                const char *call)
{
    if (!c->cur)
        igl_warn(c, call, "no window is open (call winopen first); ignored");
    return c->cur;
}

/* Scratch buffer slot i of at least size bytes, kept between calls;
 * NULL when memory runs out (the slot keeps its old buffer).  Inline, so
 * a request the buffer already holds costs igl_grow's one test. */
static inline void *igl_scratch(struct igl_context *c, int slot, size_t size)
{
    void *p = igl_grow(c->work.scratch[slot], &c->work.scratch_size[slot],
                       size, 1);

    if (p)
        c->work.scratch[slot] = p;
    return p;
}

/* Resets a window's drawing state to IRIS GL's defaults for its size. */
void igl_state_init(struct igl_state *st, int width, int height);

#endif
