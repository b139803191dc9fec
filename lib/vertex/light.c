/* SPDX-License-Identifier: MIT */
/*
 * light.c - the lighting stage.
 *
 * Owns the three definition tables (materials, lights, lighting models)
 * that lmdef fills, the bindings lmbind makes in each window, lmcolor's
 * redirection of colour commands, and the per-vertex evaluation of the
 * thesis's lighting equation (chapter II):
 *
 *   C = Cme + Csa*Cma + sum over lights of
 *       atten * spot * [Cla*Cma + Cl*Cmd*max(N.L, 0)
 *                       + Cl*Cms*max(N.H, 0)^Emss]
 *
 * with H the normalised halfway vector of L and the eye direction V
 * (V = (0,0,1) for IRIS GL's default infinite viewer), specular only
 * where N.L > 0 and SHININESS 0 meaning no specular.  Attenuation and
 * spot factors apply to local lights only.  Each channel is clamped.
 */
#include "light.h"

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

static void normalize3(float v[3])
{
    double len = sqrt((double)v[0] * v[0] + (double)v[1] * v[1] +
                      (double)v[2] * v[2]);
    if (len > 0 && isfinite(len)) {
        v[0] = (float)(v[0] / len);
        v[1] = (float)(v[1] / len);
        v[2] = (float)(v[2] / len);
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
    normalize3(st->light.light_eye_spot[slot]);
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

/* ---- evaluation ------------------------------------------------------ */

static void build_setup(struct igl_context *c, struct igl_state *st,
                        const struct igl_material *mat,
                        struct igl_light_setup *s)
{
    const struct igl_lmodel *lm = def_get(&c->lmdefs.lmodels,
                                          st->light.lmodel);
    struct igl_lmodel lmd;
    if (!lm) {
        lmodel_defaults(&lmd);
        lm = &lmd;
    }
    for (int k = 0; k < 3; k++)
        s->base[k] = mat->emission[k] + lm->ambient[k] * mat->ambient[k];
    s->base[3] = 0.0f;
    s->shininess = mat->shininess;
    s->alpha = mat->alpha;
    s->localviewer = lm->localviewer;
    s->needs_eye = lm->localviewer;
    s->twoside = lm->twoside;
    s->attenuation[0] = lm->attenuation[0];
    s->attenuation[1] = lm->attenuation[1];
    s->attenuation[2] = lm->attenuation2;
    s->nterms = 0;
    for (int slot = 0; slot < MAXLIGHTS; slot++) {
        const struct igl_light *def = def_get(&c->lmdefs.lights,
                                              st->light.light[slot]);
        struct igl_light_term *t = &s->term[s->nterms];
        const float *p = st->light.light_eye_position[slot];
        if (!def)
            continue;
        memset(t, 0, sizeof *t);
        t->local = p[3] != 0.0f;
        for (int k = 0; k < 3; k++) {
            t->ambient[k] = def->ambient[k] * mat->ambient[k];
            t->diffuse[k] = def->lcolor[k] * mat->diffuse[k];
            t->specular[k] = def->lcolor[k] * mat->specular[k];
        }
        if (t->local) {
            for (int k = 0; k < 3; k++)
                t->position[k] = p[k] / p[3];
        } else {
            copy3(t->direction, p);
            normalize3(t->direction);
            copy3(t->halfway, t->direction);
            t->halfway[2] += 1.0f;
            normalize3(t->halfway);
        }
        s->needs_eye |= t->local;
        copy3(t->spot_direction, st->light.light_eye_spot[slot]);
        t->spot_exponent = def->spot_exponent;
        t->spot_cos_cutoff = def->spot_cutoff >= 180.0f || !t->local
            ? -2.0f
            : (float)cos(def->spot_cutoff * 3.14159265358979323846 / 180.0);
        s->nterms++;
    }
    s->valid = 1;
}

static float clamp01(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

static float dot3(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Attenuation times spot factor of a local light seen from eye point P;
 * also returns the unit vector L towards the light. */
static float local_factor(const struct igl_light_setup *s,
                          const struct igl_light_term *t, const float eye[3],
                          float l[3])
{
    double d2, d, denom;
    float f;
    for (int k = 0; k < 3; k++)
        l[k] = t->position[k] - eye[k];
    d2 = dot3(l, l);
    d = sqrt(d2);
    if (d > 0) {
        for (int k = 0; k < 3; k++)
            l[k] = (float)(l[k] / d);
    }
    denom = s->attenuation[0] + s->attenuation[1] * d + s->attenuation[2] * d2;
    f = denom > 1.0 ? (float)(1.0 / denom) : 1.0f;
    if (t->spot_cos_cutoff > -1.5f) {
        float minus_l[3] = { -l[0], -l[1], -l[2] };
        float cosang = dot3(minus_l, t->spot_direction);
        if (cosang < t->spot_cos_cutoff)
            return 0.0f;
        if (t->spot_exponent > 0)
            f *= powf(cosang > 0 ? cosang : 0, t->spot_exponent);
    }
    return f;
}

/* Adds one light's ambient, diffuse and specular terms to c, for any
 * light and viewer (v: the unit eye direction). */
static void add_term(const struct igl_light_setup *s,
                     const struct igl_light_term *t, const float eye[3],
                     const float v[3], const float n[3], float c[3])
{
    float l[3], h[3], f = 1.0f, ndl;
    if (t->local) {
        f = local_factor(s, t, eye, l);
        if (f == 0.0f)
            return;
    } else {
        copy3(l, t->direction);
    }
    ndl = dot3(n, l);
    for (int k = 0; k < 3; k++)
        c[k] += f * t->ambient[k];
    if (ndl <= 0.0f)
        return;
    for (int k = 0; k < 3; k++)
        c[k] += f * t->diffuse[k] * ndl;
    if (s->shininess <= 0.0f)
        return;
    if (t->local || s->localviewer) {
        for (int k = 0; k < 3; k++)
            h[k] = l[k] + v[k];
        normalize3(h);
    } else {
        copy3(h, t->halfway);
    }
    float ndh = dot3(n, h);
    if (ndh > 0.0f) {
        float sp = f * powf(ndh, s->shininess);
        for (int k = 0; k < 3; k++)
            c[k] += t->specular[k] * sp;
    }
}

/* Four channels at once (GCC's and clang's vector types, which the
 * library's compilers have): each channel's sum is the one the scalar
 * sums gave, product by product in the same order, so the same bits;
 * channel 3 carries zeros.  The general term (add_term) stays scalar: its
 * products by the local factor are few next to its square roots. */
typedef float rgb4 __attribute__((vector_size(16)));

static rgb4 rgb4_at(const float p[4])
{
    rgb4 v;
    memcpy(&v, p, sizeof v);
    return v;
}

/* The same for an infinite light seen by the infinite viewer: the
 * factor f of add_term is 1 there, and 1 * x is exactly x, so leaving
 * the products out gives the same bits. */
static void add_infinite_term(const struct igl_light_setup *s,
                              const struct igl_light_term *t,
                              const float n[3], rgb4 *c)
{
    float ndl = dot3(n, t->direction), ndh;
    *c += rgb4_at(t->ambient);
    if (ndl <= 0.0f)
        return;
    *c += rgb4_at(t->diffuse) * ndl;
    if (s->shininess <= 0.0f)
        return;
    ndh = dot3(n, t->halfway);
    if (ndh > 0.0f)
        *c += rgb4_at(t->specular) * powf(ndh, s->shininess);
}

/* Each channel of the colour is clamped to 0..1, into out and, when
 * not NULL, also.  Stored twice rather than copied: out was just stored
 * a float at a time, and one wide load of it would wait for every store
 * before it (igl_mat4_apply_xyzw, matrix.h). */
static inline void clamped(const float c[3], float alpha, float out[4],
                           float *also)
{
    float r = clamp01(c[0]), g = clamp01(c[1]), b = clamp01(c[2]);
    float a = clamp01(alpha);
    out[0] = r;
    out[1] = g;
    out[2] = b;
    out[3] = a;
    if (also) {
        also[0] = r;
        also[1] = g;
        also[2] = b;
        also[3] = a;
    }
}

/* The colour under infinite lights and the infinite viewer only, its
 * sums kept in registers. */
static void evaluate_infinite(const struct igl_light_setup *s,
                              const float n[3], float out[4], float *also)
{
    rgb4 c = rgb4_at(s->base);
    float sum[3];
    for (int i = 0; i < s->nterms; i++)
        add_infinite_term(s, &s->term[i], n, &c);
    sum[0] = c[0];
    sum[1] = c[1];
    sum[2] = c[2];
    clamped(sum, s->alpha, out, also);
}

static void evaluate_any(const struct igl_light_setup *s, const float eye[3],
                         const float n[3], float out[4], float *also)
{
    float c[3] = { s->base[0], s->base[1], s->base[2] };
    float v[3] = { 0, 0, 1 };
    if (s->localviewer) {
        v[0] = -eye[0];
        v[1] = -eye[1];
        v[2] = -eye[2];
        normalize3(v);
    }
    for (int i = 0; i < s->nterms; i++)
        add_term(s, &s->term[i], eye, v, n, c);
    clamped(c, s->alpha, out, also);
}

/* The colour into out (and also, when not NULL). */
static void evaluate(const struct igl_light_setup *s, const float eye[3],
                     const float n[3], float out[4], float *also)
{
    if (s->needs_eye)
        evaluate_any(s, eye, n, out, also);
    else
        evaluate_infinite(s, n, out, also);
}

/* Builds the front setup if it is stale; the back one shares its lights
 * and lighting model. */
static const struct igl_light_setup *front_setup(struct igl_context *c,
                                                 struct igl_state *st)
{
    struct igl_lighting *l = &st->light;
    if (!l->front_setup.valid)
        build_setup(c, st, &l->front, &l->front_setup);
    return &l->front_setup;
}

int igl_light_needs_eye(struct igl_context *c, struct igl_state *st)
{
    return front_setup(c, st)->needs_eye;
}

void igl_light_vertex(struct igl_context *c, struct igl_state *st,
                      const float eye[3], const float normal[3],
                      float front[4], float back[4])
{
    struct igl_lighting *l = &st->light;
    const struct igl_light_setup *fs = front_setup(c, st);
    /* one-sided: the back colour is the front's */
    evaluate(fs, eye, normal, front, back && !fs->twoside ? back : NULL);
    if (back && fs->twoside) {
        /* Two-sided lighting lights back faces with the reversed normal
         * and BACKMATERIAL when one is bound. */
        float rn[3] = { -normal[0], -normal[1], -normal[2] };
        if (!l->back_setup.valid)
            build_setup(c, st, l->backmaterial ? &l->back : &l->front,
                        &l->back_setup);
        evaluate(&l->back_setup, eye, rn, back, NULL);
    }
}
