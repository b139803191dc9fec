/* SPDX-License-Identifier: MIT */
/*
 * light.c - the lighting stage.
 *
 * Owns the three definition tables (materials, lights, lighting models)
 * that lmdef fills, the bindings lmbind makes in each window, lmcolor's
 * redirection of colour commands, and each window's setups: the terms
 * of the thesis's lighting equation (chapter II) with its material and
 * lights folded in, built when they are first needed after a change.
 * light_equation.c evaluates the equation from them.
 */
#include "light.h"
#include "light_int.h"

#include <math.h>
#include <string.h>

#include "matrix.h"

/* ---- definitions and their defaults -------------------------------- */

/* Defaults per lmdef(3G) (1987): grey objects lit by a white light behind
 * the viewer, a little ambient light, no specular, no attenuation. */
static void material_defaults(struct igl_material *m)
{
    static const struct igl_material d = {
        .emission = { 0, 0, 0 },
        .ambient = { 0.2f, 0.2f, 0.2f },
        .diffuse = { 0.8f, 0.8f, 0.8f },
        .specular = { 0, 0, 0 },
        .shininess = 0,
        .alpha = 1,
        .colorindexes = { 0, 127.5f, 255 },
    };
    *m = d;
}

static void light_defaults(struct igl_light *l)
{
    static const struct igl_light d = {
        .lcolor = { 1, 1, 1 },
        .ambient = { 0, 0, 0 },
        .position = { 0, 0, 1, 0 },
        .spotdirection = { 0, 0, -1 },
        .spot_exponent = 0,
        .spot_cutoff = 180,
    };
    *l = d;
}

static void lmodel_defaults(struct igl_lmodel *m)
{
    static const struct igl_lmodel d = {
        .ambient = { 0.2f, 0.2f, 0.2f },
        .localviewer = 0,
        .attenuation = { 1, 0 },
        .attenuation2 = 0,
        .twoside = 0,
    };
    *m = d;
}

static struct igl_deftable *table_for(struct igl_context *c, long deftype)
{
    switch (deftype) {
    case DEFMATERIAL: return &c->lmdefs.materials;
    case DEFLIGHT: return &c->lmdefs.lights;
    case DEFLMODEL: return &c->lmdefs.lmodels;
    default: return NULL;
    }
}

static size_t elem_size_for(long deftype)
{
    switch (deftype) {
    case DEFMATERIAL: return sizeof(struct igl_material);
    case DEFLIGHT: return sizeof(struct igl_light);
    default: return sizeof(struct igl_lmodel);
    }
}

static void *def_get(const struct igl_deftable *t, long index)
{
    if (index <= 0 || index >= t->count || !t->defined[index])
        return NULL;
    return (char *)t->defs + (size_t)index * t->elem_size;
}

/* Makes room for index (lmdef takes indices up to 65535).  Both arrays
 * grow alike from the same capacity, so they keep the same length. */
static void *def_slot(struct igl_deftable *t, long deftype, long index)
{
    if (index >= t->count) {
        size_t es = elem_size_for(deftype), ndefs = (size_t)t->count,
               nflags = (size_t)t->count;
        void *defs = igl_grow(t->defs, &ndefs, (size_t)index + 1, es);
        unsigned char *defined;
        if (!defs)
            return NULL;
        t->defs = defs;
        defined = igl_grow(t->defined, &nflags, ndefs, 1);
        if (!defined)
            return NULL;
        memset(defined + t->count, 0, nflags - (size_t)t->count);
        t->defined = defined;
        t->count = (long)ndefs;
        t->elem_size = es;
    }
    return (char *)t->defs + (size_t)index * t->elem_size;
}

static void reset_def(long deftype, void *def)
{
    if (deftype == DEFMATERIAL)
        material_defaults(def);
    else if (deftype == DEFLIGHT)
        light_defaults(def);
    else
        lmodel_defaults(def);
}

/* ---- property lists -------------------------------------------------- */

/* Floats that follow each property token (after the token itself);
 * -1 for a token the definition type does not have. */
static int token_arity(long deftype, long token)
{
    if (deftype == DEFMATERIAL) {
        switch (token) {
        case EMISSION: case AMBIENT: case DIFFUSE: case SPECULAR:
        case COLORINDEXES: return 3;
        case SHININESS: case ALPHA: return 1;
        }
    } else if (deftype == DEFLIGHT) {
        switch (token) {
        case LCOLOR: case AMBIENT: case SPOTDIRECTION: return 3;
        case POSITION: return 4;
        case SPOTLIGHT: return 2;
        }
    } else if (deftype == DEFLMODEL) {
        switch (token) {
        case AMBIENT: return 3;
        case LOCALVIEWER: case ATTENUATION2: case TWOSIDE: return 1;
        case ATTENUATION: return 2;
        }
    }
    return -1;
}

/* A property token as an integer, or -1 (no token) for a float outside
 * the range of the tokens' type: converting that would be undefined. */
static long token_of(float f)
{
    return f > -2147483648.0f && f < 2147483648.0f ? (long)f : -1;
}

/* A list without LMNULL and np == 0 is a caller bug; stop somewhere. */
#define PROPS_READ_LIMIT 4096

long igl_light_props_length(long deftype, const float *props, long np)
{
    long i = 0, limit = np > 0 ? np : PROPS_READ_LIMIT;
    if (!props)
        return 0;
    while (i < limit) {
        float tok = props[i];
        int arity;
        if (tok == (float)LMNULL || !isfinite(tok))
            return i + 1;
        arity = token_arity(deftype, token_of(tok));
        if (arity < 0 || i + 1 + arity > limit)
            return i + 1;
        i += 1 + arity;
    }
    return limit;
}

static void copy3(float *dst, const float *src)
{
    dst[0] = src[0];
    dst[1] = src[1];
    dst[2] = src[2];
}

static void apply_material(struct igl_material *m, long token, const float *v)
{
    switch (token) {
    case EMISSION: copy3(m->emission, v); break;
    case AMBIENT: copy3(m->ambient, v); break;
    case DIFFUSE: copy3(m->diffuse, v); break;
    case SPECULAR: copy3(m->specular, v); break;
    case COLORINDEXES: copy3(m->colorindexes, v); break;
    case SHININESS:
        /* 0..128 as in the IRIS-era OpenGL ancestor of this model. */
        m->shininess = v[0] < 0 ? 0 : v[0] > 128 ? 128 : v[0];
        break;
    case ALPHA: m->alpha = v[0]; break;
    }
}

static void apply_light(struct igl_light *l, long token, const float *v)
{
    switch (token) {
    case LCOLOR: copy3(l->lcolor, v); break;
    case AMBIENT: copy3(l->ambient, v); break;
    case POSITION: memcpy(l->position, v, 4 * sizeof(float)); break;
    case SPOTDIRECTION: copy3(l->spotdirection, v); break;
    case SPOTLIGHT:
        l->spot_exponent = v[0] < 0 ? 0 : v[0];
        l->spot_cutoff = v[1];
        break;
    }
}

static void apply_lmodel(struct igl_lmodel *m, long token, const float *v)
{
    switch (token) {
    case AMBIENT: copy3(m->ambient, v); break;
    case LOCALVIEWER: m->localviewer = v[0] != 0; break;
    case ATTENUATION:
        m->attenuation[0] = v[0];
        m->attenuation[1] = v[1];
        break;
    case ATTENUATION2: m->attenuation2 = v[0]; break;
    case TWOSIDE: m->twoside = v[0] != 0; break;
    }
}

static const char *deftype_name(long deftype)
{
    return deftype == DEFMATERIAL ? "DEFMATERIAL"
         : deftype == DEFLIGHT ? "DEFLIGHT" : "DEFLMODEL";
}

/* Applies a property list; returns 0, or -1 at the first bad token. */
static int apply_props(struct igl_context *c, long deftype, void *def,
                       const float *props, long n)
{
    long i = 0;
    while (i < n) {
        long tok;
        int arity;
        if (props[i] == (float)LMNULL)
            return 0;
        if (!isfinite(props[i])) {
            igl_warn(c, "lmdef", "non-finite property token (list ignored "
                     "from there)");
            return -1;
        }
        tok = token_of(props[i]);
        arity = token_arity(deftype, tok);
        if (arity < 0 || i + 1 + arity > n) {
            igl_warn(c, "lmdef", "token %g is not a %s property or lacks "
                     "its values (list ignored from there)", (double)props[i],
                     deftype_name(deftype));
            return -1;
        }
        for (int k = 1; k <= arity; k++) {
            if (!isfinite(props[i + k])) {
                igl_warn(c, "lmdef", "non-finite property value (list "
                         "ignored from there)");
                return -1;
            }
        }
        if (deftype == DEFMATERIAL)
            apply_material(def, tok, props + i + 1);
        else if (deftype == DEFLIGHT)
            apply_light(def, tok, props + i + 1);
        else
            apply_lmodel(def, tok, props + i + 1);
        i += 1 + arity;
    }
    return 0;
}

/* ---- bindings -------------------------------------------------------- */

void igl_light_state_init(struct igl_lighting *l)
{
    memset(l, 0, sizeof *l);
    material_defaults(&l->front);
    material_defaults(&l->back);
    l->lmcolor_mode = LMC_COLOR;
}

/* Marks every window's lighting setup stale (definitions changed). */
static void invalidate_setups(struct igl_context *c)
{
    for (long i = 0; i < c->wm.nwindows; i++) {
        c->wm.windows[i]->st.light.front_setup.valid = 0;
        c->wm.windows[i]->st.light.back_setup.valid = 0;
    }
}

/* Light positions and spot directions go to eye space with the ModelView
 * current when the light is bound (lmbind(3G), 1987 edition). */
static void place_light(struct igl_state *st, int slot,
                        const struct igl_light *def)
{
    const float (*mv)[4] = igl_matrix_modelview(&st->m);
    float dir[4] = { def->spotdirection[0], def->spotdirection[1],
                     def->spotdirection[2], 0 };
    float out[4];
    igl_mat4_apply(mv, def->position, st->light.light_eye_position[slot]);
    igl_mat4_apply(mv, dir, out);
    copy3(st->light.light_eye_spot[slot], out);
    igl_light_normalize3(st->light.light_eye_spot[slot]);
}

static void refresh_bound(struct igl_context *c, long deftype, long index,
                          const void *def)
{
    for (long w = 0; w < c->wm.nwindows; w++) {
        struct igl_state *st = &c->wm.windows[w]->st;
        if (deftype == DEFMATERIAL) {
            if (st->light.material == index)
                st->light.front = *(const struct igl_material *)def;
            if (st->light.backmaterial == index)
                st->light.back = *(const struct igl_material *)def;
        } else if (deftype == DEFLIGHT && c->wm.windows[w] == c->cur) {
            for (int s = 0; s < MAXLIGHTS; s++)
                if (st->light.light[s] == index)
                    place_light(st, s, def);
        }
    }
    invalidate_setups(c);
}

void igl_light_lmdef(struct igl_context *c, long deftype, long index,
                     const float *props, long np)
{
    struct igl_deftable *t = table_for(c, deftype);
    void *def;
    int was_defined;
    if (!t) {
        igl_warn(c, "lmdef", "unknown definition type %ld (ignored)", deftype);
        return;
    }
    if (index <= 0 || index > 65535) {
        igl_warn(c, "lmdef", "index %ld: index 0 is the predefined null "
                 "definition and others must be positive (ignored)", index);
        return;
    }
    def = def_slot(t, deftype, index);
    if (!def) {
        igl_warn(c, "lmdef", "out of memory (ignored)");
        return;
    }
    was_defined = t->defined[index];
    /* A new definition starts from the defaults; an empty list resets an
     * existing one; otherwise only the listed properties change. */
    if (!was_defined || !props || np <= 0 || props[0] == (float)LMNULL)
        reset_def(deftype, def);
    t->defined[index] = 1;
    if (props)
        apply_props(c, deftype, def, props, np);
    refresh_bound(c, deftype, index, def);
}

static int bind_index(struct igl_context *c, long deftype, long index,
                      const char *what)
{
    if (index == 0)
        return 0;
    if (!def_get(table_for(c, deftype), index)) {
        /* lmbind(3G): "If index is not defined, the system uses index 0". */
        igl_warn(c, "lmbind", "%s %ld is not defined; index 0 is bound",
                 what, index);
        return 0;
    }
    return (int)index;
}

void igl_light_lmbind(struct igl_context *c, long target, long index)
{
    struct igl_window *w = igl_window_for(c, "lmbind");
    struct igl_lighting *l;
    if (!w)
        return;
    l = &w->st.light;
    if (target == MATERIAL || target == BACKMATERIAL) {
        int k = bind_index(c, DEFMATERIAL, index, "material");
        struct igl_material m;
        const struct igl_material *def = def_get(&c->lmdefs.materials, k);
        if (def)
            m = *def;
        else
            material_defaults(&m);
        /* lmcolor(3G): its changes are lost when a material is bound. */
        if (target == MATERIAL) {
            l->material = k;
            l->front = m;
        } else {
            l->backmaterial = k;
            l->back = m;
        }
    } else if (target >= LIGHT0 && target < LIGHT0 + MAXLIGHTS) {
        int slot = (int)(target - LIGHT0);
        int k = bind_index(c, DEFLIGHT, index, "light");
        l->light[slot] = k;
        if (k)
            place_light(&w->st, slot, def_get(&c->lmdefs.lights, k));
    } else if (target == LMODEL) {
        l->lmodel = bind_index(c, DEFLMODEL, index, "lighting model");
    } else {
        igl_warn(c, "lmbind", "unknown target %ld (ignored)", target);
        return;
    }
    l->front_setup.valid = 0;
    l->back_setup.valid = 0;
}

void igl_light_lmcolor(struct igl_context *c, long mode)
{
    struct igl_window *w = igl_window_for(c, "lmcolor");
    if (!w)
        return;
    if (mode < LMC_COLOR || mode > LMC_NULL) {
        igl_warn(c, "lmcolor", "unknown mode %ld (ignored)", mode);
        return;
    }
    w->st.light.lmcolor_mode = (int)mode;
}

const struct igl_lmodel *igl_light_bound_lmodel(struct igl_context *c,
                                                const struct igl_state *st,
                                                struct igl_lmodel *room)
{
    const struct igl_lmodel *lm = def_get(&c->lmdefs.lmodels,
                                          st->light.lmodel);
    if (lm)
        return lm;
    lmodel_defaults(room);
    return room;
}

const struct igl_light *igl_light_bound_light(struct igl_context *c,
                                              const struct igl_state *st,
                                              int slot)
{
    return def_get(&c->lmdefs.lights, st->light.light[slot]);
}

int igl_light_twoside(struct igl_context *c, const struct igl_state *st)
{
    const struct igl_lmodel *lm = def_get(&c->lmdefs.lmodels,
                                          st->light.lmodel);
    return lm && lm->twoside;
}

int igl_light_color_command(struct igl_context *c, struct igl_state *st,
                            const float rgba[4])
{
    struct igl_material *m = &st->light.front;
    (void)c;
    if (!igl_light_enabled(st) || st->light.lmcolor_mode == LMC_COLOR)
        return 0;
    switch (st->light.lmcolor_mode) {
    case LMC_EMISSION: copy3(m->emission, rgba); break;
    case LMC_AMBIENT: copy3(m->ambient, rgba); break;
    case LMC_DIFFUSE:
        copy3(m->diffuse, rgba);
        m->alpha = rgba[3];
        break;
    case LMC_SPECULAR: copy3(m->specular, rgba); break;
    case LMC_AD:
        copy3(m->ambient, rgba);
        copy3(m->diffuse, rgba);
        m->alpha = rgba[3];
        break;
    default: /* LMC_NULL: colour commands are ignored */
        break;
    }
    st->light.front_setup.valid = 0;
    st->light.back_setup.valid = 0;
    return 1;
}
