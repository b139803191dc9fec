/* SPDX-License-Identifier: MIT */
/*
 * context.h - the one context struct that holds all of libirisgl's state,
 * and the plain types that flow between pipeline stages.
 *
 * Global to the process: the windows, the lighting definitions (lmdef
 * tables), the colour map, the display-list objects, the event queue and
 * the warning bookkeeping.  Per window: the framebuffer and the whole
 * drawing state, as IRIS GL keeps a graphics state per window.
 */
#ifndef IGL_CONTEXT_H
#define IGL_CONTEXT_H

#include <stddef.h>
#include <stdint.h>

#include "clip.h"
#include "base.h"
#include "input.h"
#include "irisgl.h"
#include "menu.h"
#include "object.h"
#include "raster.h"

/* The IRIS-4D/70G screen, the size of a window nobody asked to size. */
#define IGL_SCREEN_WIDTH 1280
#define IGL_SCREEN_HEIGHT 1024

/* Windows larger than this in either direction are refused: Screencoord
 * is a short, so nothing beyond it can be addressed anyway. */
#define IGL_MAX_WINDOW_SIZE 32767

#define IGL_COLORMAP_SIZE 4096
/* Bitplanes of a colour-map window (getplanes; 4096 map entries). */
#define IGL_CMAP_PLANES 12

/* The system planes beside the normal colour planes, each a colour-map
 * plane of its own (drawmode(3G)): overlay, underlay, pop-up, cursor. */
enum igl_plane_kind { IGL_PLANE_OVER, IGL_PLANE_UNDER, IGL_PLANE_PUP,
                      IGL_PLANE_CURSOR, IGL_PLANE_KINDS };
#define IGL_PLANE_MAP_SIZE 16           /* up to 4 planes per kind */


typedef float igl_mat4[4][4];

/* clipplane(3G): the IRIS-4D's user clip planes, 0..5. */
#define IGL_USER_CLIP_PLANES 6

/* ---- lighting definitions (lmdef tables) -------------------------- */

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
    igl_mat4 object_to_clip;
    float normal_matrix[3][3];          /* inverse transpose of MV's 3x3 */
};

/* A vertex after the vertex stage: clip position, its colours and the
 * eye-space position lighting needs.  front/back are lit colours (back
 * only matters with two-sided lighting). */
struct igl_vertex {
    float clip[4];
    float front[4];
    float back[4];
    float eye[3];
    int pending_normal;         /* polygon vertex waiting for its normal */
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
    long pending_from;          /* vertices before this one are all lit */
    struct igl_vertex line_first, line_prev;
};

/* The lighting equation's per-light terms with the material folded in,
 * rebuilt whenever a definition, a binding or the material changes. */
struct igl_light_term {
    int local;                  /* w != 0: position, attenuation, spot */
    float position[3];          /* eye space (local lights) */
    float direction[3];         /* unit vector towards an infinite light */
    float halfway[3];           /* infinite light, infinite viewer */
    float ambient[3];           /* Cla * Cma */
    float diffuse[3];           /* Cl * Cmd */
    float specular[3];          /* Cl * Cms */
    float spot_direction[3];    /* unit, eye space */
    float spot_cos_cutoff;      /* -1 when the light is no spotlight */
    float spot_exponent;
};

struct igl_light_setup {
    int valid;
    float base[3];              /* Cme + Csa * Cma */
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

/* pixmode(3G) and rectzoom(3G) state, all zero by default (pixel.c
 * reads size 0 as 32 and zoom 0 as 1). */
struct igl_pixmode {
    int shift;                  /* PM_SHIFT: left on write, right on read */
    int expand;                 /* PM_EXPAND: 1-bit data to c0/c1 */
    uint32_t c0, c1;            /* PM_C0, PM_C1 */
    int32_t add24;              /* PM_ADD24 */
    int size;                   /* PM_SIZE: bits per pixel in memory */
    long offset, stride;        /* PM_OFFSET, PM_STRIDE, in pixels */
    int ttob, rtol;             /* PM_TTOB, PM_RTOL */
    int zdata;                  /* PM_ZDATA: writes carry z values */
    float zoom_x, zoom_y;       /* rectzoom */
    int zdraw;                  /* zdraw(TRUE) */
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
};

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

/* Size constraints for the next winopen (minsize, maxsize, keepaspect,
 * stepunit, fudge); 0 means not given. */
struct igl_constraints {
    long min[2], max[2];        /* x, y */
    long aspect[2];
    long step[2];
    long fudge[2];
};

/* ---- raster fonts (font.c) ------------------------------------------- */

/* One character of a font: where its bitmap starts in the font's raster
 * (16-bit words, rows bottom to top, (w + 15) / 16 words a row, bits
 * left-justified), its box relative to the character position, and how
 * far it moves the position. */
struct igl_glyph {
    unsigned long code;
    unsigned long offset;
    int w, h, xoff, yoff;
    int xmove, ymove;
};

struct igl_font {
    int number;
    int height;                 /* defrasterfont's ht: getheight */
    int descender;              /* deepest glyph below the baseline */
    struct igl_glyph *glyphs;   /* sorted by code */
    long nglyphs;
    unsigned short *raster;
    long nraster;
    int lfont;                  /* defined by deflfont: getfonttype */
};

/* A basis matrix from defbasis. */
struct igl_basis {
    long id;
    float m[4][4];
};

struct igl_select;
struct igl_nurbs;

/* ---- the context --------------------------------------------------- */

struct igl_warning_seen {
    const char *call;
    const char *what;
    char *text;                 /* igl_warn_text: the message itself */
};

struct igl_event {
    Device dev;
    short val;
};

struct igl_context {
    /* window constraints for the next winopen */
    long pref_x1, pref_x2, pref_y1, pref_y2;
    long pref_w, pref_h;
    int have_prefposition, have_prefsize;

    struct igl_window **windows;
    long nwindows;
    size_t windows_cap;
    long next_gid;
    struct igl_window *cur;

    struct igl_deftable materials, lights, lmodels;
    struct igl_font *fonts;             /* defined fonts; font 0 first */
    long nfonts;
    size_t fonts_cap;
    short colormap[IGL_COLORMAP_SIZE][3];

    /* colour-map tools (cmap.c), line style and pattern tables
     * (fragment.c) */
    int multimap;                       /* in effect: 16 maps of 256 */
    int current_map;                    /* setmap */
    short plane_map[IGL_PLANE_KINDS][IGL_PLANE_MAP_SIZE][3];
    unsigned char gamma[3][256];        /* gammaramp, applied on output */
    int gamma_set;                      /* not the identity */
    struct igl_linestyle_def {          /* deflinestyle table */
        unsigned short bits;
        int defined;
    } *linestyles;
    size_t linestyles_cap;
    struct igl_pattern_def {            /* defpattern table */
        unsigned short *rows;           /* size rows of size/16 shorts */
        int size;                       /* 16, 32, 64; 0 = undefined */
    } *patterns;
    size_t patterns_cap;

    struct igl_objects objects;         /* display lists (object.h) */

    unsigned char *queued;              /* one flag per Device value */
    struct igl_event *events;
    long nevents;
    size_t events_cap;

    /* window manager, input, cursors, menus, the event script, frame
     * pacing (window.c, input.c, cursor.c, menu.c, events.c, pace.c) */
    struct igl_constraints constraints;
    long pref_icon_w, pref_icon_h;
    int next_noport, next_background;
    long stack_top, stack_bottom;
    long monitor;
    struct igl_input input;
    struct igl_cursors cursors;
    struct igl_menus menus;
    struct igl_script script;
    struct igl_pace pace;
    int display_state;                  /* display_sdl.c */

    char *output_path;                  /* IRISGL_OUTPUT or irisgl_set_output */
    int output_set_by_call;
    long frame_limit;                   /* IRISGL_FRAMES, 0 = none */
    long frames_unwritten;              /* drawn with nowhere to go */
    long frames_saved;                  /* written by any means */
    int output_notice_off;              /* IRISGL_QUIET, or already warned */
    const char *closing_by;             /* gexit while it closes windows */
    long frames_ok, frames_failed;      /* headless frame writes */

    struct igl_warning_seen *warnings_seen;
    long nwarnings_seen;
    size_t warnings_cap;
    long warning_count;
    irisgl_warning_fn warning_fn;
    void *warning_user;
    int warning_depth;          /* warning handlers running now (emit) */

    /* picking, selection and feedback (select.c); NULL when rendering */
    struct igl_select *select;
    struct igl_names {                  /* loadname, pushname, popname */
        short names[NAMESTACKDEPTH];
        int depth;
    } names;
    short pick_size[2];                 /* picksize; 0 = the default */
    int bbox_culled;                    /* bbox2 ended the object's replay */
    Tag next_gentag;
    /* curves and NURBS (curve.c, nurbs.c) */
    struct igl_basis *bases;
    long nbases;
    size_t bases_cap;
    struct igl_nurbs *nurbs;

    /* storage reused by the pipeline (no per-polygon malloc) */
    void *scratch[4];
    size_t scratch_size[4];
    struct igl_clip_work clip_work;
    struct igl_raster_work raster_work;
    /* parallel rasterization (bands.c, band_pool.c); NULL until used */
    struct igl_bands *bands;
    int bands_failed;

    /* ---- the textport (textport.c), hit codes (select.c) ---------- */
    struct igl_textport {
        int set;                        /* 0: textinit's defaults apply */
        int shown;                      /* tpon / tpoff */
        Screencoord rect[4];            /* left, right, bottom, top */
        Colorindex text, page;          /* textcolor, pagecolor */
        Colorindex text_mask, page_mask;
    } textport;
    long hitcode;                       /* gethitcode's clipping bits */
    /* the 4D's pixel-transfer operations (pixel_xfer.c); NULL until set */
    struct igl_xfer *xfer;
};

/* The process's context, created on first use. */
struct igl_context *igl_context(void);

/* The current window, or NULL after one warning naming call. */
struct igl_window *igl_window_for(struct igl_context *c, const char *call);
/* The window on top at screen point (x, y), or NULL (window.c). */
struct igl_window *igl_window_at(struct igl_context *c, long x, long y);

/* Prints "irisgl: call: message" once per (call, fmt) pair. */
void igl_warn(struct igl_context *c, const char *call, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* The re-entry rule (docs/design.md, "Re-entry"): whether a warning
 * handler is running, in which case call, which frees or reallocates a
 * window's memory that the call that warned may still be using, is
 * refused with one warning saying so (returns 1). */
int igl_refused_in_handler(struct igl_context *c, const char *call);

/* The same, once per distinct message text: for failures whose details
 * (a path, a reason) make them different problems. */
void igl_warn_text(struct igl_context *c, const char *call, const char *msg);

/* The environment variable name as a whole number in min..max: 1 with
 * *out set; 0 when unset or empty; -1 when malformed, after one warning
 * naming the variable and saying what it must be (never silently). */
int igl_env_long(struct igl_context *c, const char *name, long min, long max,
                 long *out);

/* Forgets which warnings were printed, so each prints once more (the
 * tests call it before every case, so no case depends on another). */
void igl_warnings_forget(struct igl_context *c);


/* Scratch buffer slot i of at least size bytes, kept between calls;
 * NULL when memory runs out (the slot keeps its old buffer).  Inline, so
 * a request the buffer already holds costs igl_grow's one test. */
static inline void *igl_scratch(struct igl_context *c, int slot, size_t size)
{
    void *p = igl_grow(c->scratch[slot], &c->scratch_size[slot], size, 1);

    if (p)
        c->scratch[slot] = p;
    return p;
}

/* Resets a window's drawing state to IRIS GL's defaults for its size. */
void igl_state_init(struct igl_state *st, int width, int height);

#endif
