/* SPDX-License-Identifier: MIT */
/*
 * light_setup.c - each window's lighting setups, the terms of the
 * thesis's lighting equation (chapter II) with the bound material and
 * lights folded in (rebuilt when first needed after light.c marked them
 * stale), and the equation evaluated for one vertex from them, or from a
 * copy of them on a drawing thread:
 *
 *   C = Cme + Csa*Cma + sum over lights of
 *       atten * spot * [Cla*Cma + Cl*Cmd*max(N.L, 0)
 *                       + Cl*Cms*max(N.H, 0)^Emss]
 *
 * with H the normalised halfway vector of L and the eye direction V
 * (V = (0,0,1) for IRIS GL's default infinite viewer), specular only
 * where N.L > 0 and SHININESS 0 meaning no specular.  Attenuation and
 * spot factors apply to local lights only.  Each channel is clamped.
 * The evaluation reads nothing but a setup: the same bits on every
 * thread.
 */
#include "light.h"
#include "light_int.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

/* ---- the equation ------------------------------------------------------ */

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
        memcpy(l, t->direction, sizeof l);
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
        igl_light_normalize3(h);
    } else {
        memcpy(h, t->halfway, sizeof h);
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
        igl_light_normalize3(v);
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

/* ---- the setups ------------------------------------------------------- */

static void build_setup(struct igl_context *c, struct igl_state *st,
                        const struct igl_material *mat,
                        struct igl_light_setup *s)
{
    struct igl_lmodel room;
    const struct igl_lmodel *lm = igl_light_bound_lmodel(c, st, &room);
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
        const struct igl_light *def = igl_light_bound_light(c, st, slot);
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
            memcpy(t->direction, p, sizeof t->direction);
            igl_light_normalize3(t->direction);
            memcpy(t->halfway, t->direction, sizeof t->halfway);
            t->halfway[2] += 1.0f;
            igl_light_normalize3(t->halfway);
        }
        s->needs_eye |= t->local;
        memcpy(t->spot_direction, st->light.light_eye_spot[slot],
               sizeof t->spot_direction);
        t->spot_exponent = def->spot_exponent;
        t->spot_cos_cutoff = def->spot_cutoff >= 180.0f || !t->local
            ? -2.0f
            : (float)cos(def->spot_cutoff * 3.14159265358979323846 / 180.0);
        s->nterms++;
    }
    s->valid = 1;
    st->light.builds++;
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

/* Builds the back setup if it is stale: BACKMATERIAL when one is bound,
 * else the front material. */
static const struct igl_light_setup *back_setup(struct igl_context *c,
                                                struct igl_state *st)
{
    struct igl_lighting *l = &st->light;
    if (!l->back_setup.valid)
        build_setup(c, st, l->backmaterial ? &l->back : &l->front,
                    &l->back_setup);
    return &l->back_setup;
}

int igl_light_needs_eye(struct igl_context *c, struct igl_state *st)
{
    return front_setup(c, st)->needs_eye;
}

/* A vertex lit from built setups fs and bs: the front colour, and the
 * back one when back is not NULL. */
static void light_from(const struct igl_light_setup *fs,
                       const struct igl_light_setup *bs, const float eye[3],
                       const float normal[3], float front[4], float back[4])
{
    /* one-sided: the back colour is the front's */
    evaluate(fs, eye, normal, front, back && !fs->twoside ? back : NULL);
    if (back && fs->twoside) {
        /* Two-sided lighting lights back faces with the reversed normal
         * and BACKMATERIAL when one is bound. */
        float rn[3] = { -normal[0], -normal[1], -normal[2] };
        evaluate(bs, eye, rn, back, NULL);
    }
}

void igl_light_vertex(struct igl_context *c, struct igl_state *st,
                      const float eye[3], const float normal[3],
                      float front[4], float back[4])
{
    const struct igl_light_setup *fs = front_setup(c, st);
    light_from(fs, back && fs->twoside ? back_setup(c, st) : NULL, eye,
               normal, front, back);
}

/* ---- lighting left for later ------------------------------------------ */

void igl_light_build(struct igl_context *c, struct igl_state *st)
{
    if (front_setup(c, st)->twoside)
        back_setup(c, st);
}

void igl_light_vertex_as_built(const struct igl_state *st, const float eye[3],
                               const float normal[3], float front[4],
                               float back[4])
{
    light_from(&st->light.front_setup, &st->light.back_setup, eye, normal,
               front, back);
}

/* ---- copies for the drawing threads ------------------------------------ */

/* A copy: where its back setup starts (0: one-sided), then the front
 * setup and the back one, each only through its last light's term. */
struct light_copy {
    uint32_t back_at;
    uint32_t unused[3];
};

static size_t setup_bytes(const struct igl_light_setup *s)
{
    size_t n = offsetof(struct igl_light_setup, term) +
               (size_t)s->nterms * sizeof s->term[0];
    return (n + 15) & ~(size_t)15;
}

size_t igl_light_copy(const struct igl_state *st, void *copy)
{
    const struct igl_light_setup *fs = &st->light.front_setup;
    struct light_copy *h = copy;
    char *at = (char *)copy + sizeof *h;
    size_t n = setup_bytes(fs);
    memset(h, 0, sizeof *h);
    memcpy(at, fs, n);
    at += n;
    if (fs->twoside) {
        const struct igl_light_setup *bs = &st->light.back_setup;
        h->back_at = (uint32_t)(at - (char *)copy);
        n = setup_bytes(bs);
        memcpy(at, bs, n);
        at += n;
    }
    return (size_t)(at - (char *)copy);
}

static const struct igl_light_setup *copied_front(const void *copy)
{
    return (const struct igl_light_setup *)((const char *)copy +
                                            sizeof(struct light_copy));
}

int igl_light_copy_needs_eye(const void *copy)
{
    return copied_front(copy)->needs_eye;
}

void igl_light_copy_vertex(const void *copy, const float eye[3],
                           const float normal[3], int back_shown,
                           float out[4])
{
    const struct light_copy *h = copy;
    if (back_shown && h->back_at) {
        float rn[3] = { -normal[0], -normal[1], -normal[2] };
        evaluate((const struct igl_light_setup *)((const char *)copy +
                                                  h->back_at),
                 eye, rn, out, NULL);
    } else {
        evaluate(copied_front(copy), eye, normal, out, NULL);
    }
}
