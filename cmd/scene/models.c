/* SPDX-License-Identifier: MIT */
/*
 * models.c - a scene's models and materials: finding each model file on
 * the search path, reading it through the library's model API, binding
 * its materials to materials.lib, lmdef'ing those materials and recording
 * one display list per model (see scene_setup_models in scene.h).
 *
 * Materials keep their 1-based position in materials.lib as their lmdef
 * index, as objmaker does, with lmdef's default grey after them for
 * polygons that name none.
 */
#include "parts.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ====================================================================== */
/* Finding and reading a model                                            */
/* ====================================================================== */

static int is_path(const char *name)
{
    size_t n = strlen(name);

    return strchr(name, '/') || (n > 4 && (strcmp(name + n - 4, ".obj") == 0
                                           || strcmp(name + n - 5, ".ship")
                                           == 0));
}

static int readable(const char *path)
{
    FILE *fp = fopen(path, "r");

    if (!fp)
        return 0;
    fclose(fp);
    return 1;
}

/* dir + "/" + name + ext, malloc'd (no '/' after "" or a dir ending in
 * one). */
static char *join_path(const char *dir, const char *name, const char *ext)
{
    size_t n = strlen(dir) + strlen(name) + strlen(ext) + 2;
    char *p = malloc(n);

    if (p)
        snprintf(p, n, "%s%s%s%s", dir,
                 *dir && dir[strlen(dir) - 1] != '/' ? "/" : "", name, ext);
    return p;
}

/* Where model name is: a path (relative to the scene's directory), or
 * NAME.obj then NAME.ship in each directory of the search path. */
static char *find_model(const struct scene *s, const char *name)
{
    static const char *const default_dirs[] = {"build/ships", "ships"};
    static const char *const exts[] = {".obj", ".ship"};
    const char *const *dirs = (const char *const *)s->model_dirs;
    size_t ndirs = s->nmodel_dirs, i, k;
    char *path;

    if (is_path(name))
        return join_path(name[0] == '/' ? "" : s->dir, name, "");
    if (!ndirs) {
        dirs = default_dirs;
        ndirs = sizeof default_dirs / sizeof default_dirs[0];
    }
    for (i = 0; i < ndirs; i++)
        for (k = 0; k < 2; k++) {
            path = join_path(dirs[i], name, exts[k]);
            if (!path || readable(path))
                return path;
            free(path);
        }
    return NULL;
}

static void search_path_text(const struct scene *s, char *out, size_t n)
{
    size_t i;

    if (!s->nmodel_dirs) {
        snprintf(out, n, "build/ships, ships");
        return;
    }
    out[0] = '\0';
    for (i = 0; i < s->nmodel_dirs; i++) {
        strncat(out, i ? ", " : "", n - strlen(out) - 1);
        strncat(out, s->model_dirs[i], n - strlen(out) - 1);
    }
}

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);

    return n >= m && strcmp(s + n - m, tail) == 0;
}

/* Reads a model file: object data, or ship coordinates whose normals the
 * library computes as addnorm would (thesis IV.D). */
static int read_model(const char *path, irisgl_model **m, char *msg,
                      size_t n)
{
    if (!ends_with(path, ".ship"))
        return irisgl_objdata_load(path, m, msg, n);
    if (irisgl_shipcoord_load(path, m, msg, n) < 0)
        return -1;
    return irisgl_model_compute_normals(*m, IRISGL_DEFAULT_TOLERANCE,
                                        IRISGL_NO_CREASE, msg, n);
}

static void model_bounds(struct scene_model *m)
{
    size_t i, k;

    for (k = 0; k < 3; k++) {
        m->lo[k] = m->data->nvertices ? 1e30f : 0;
        m->hi[k] = m->data->nvertices ? -1e30f : 0;
    }
    for (i = 0; i < m->data->nvertices; i++)
        for (k = 0; k < 3; k++) {
            float v = m->data->vertices[i].pos[k];
            m->lo[k] = v < m->lo[k] ? v : m->lo[k];
            m->hi[k] = v > m->hi[k] ? v : m->hi[k];
        }
}

static int load_model(struct scene *s, struct scene_model *m, char *err,
                      size_t errlen)
{
    char msg[1024], dirs[512];

    /* A path must name a model file by its extension: otherwise a parse
     * error would quote the first line of whatever file it names. */
    if (strchr(m->name, '/') && !ends_with(m->name, ".obj") &&
        !ends_with(m->name, ".ship"))
        return igl_format_at(err, errlen, s->name, m->line,
                             "model '%s': a model file's name ends in .obj "
                             "or .ship", m->name);
    m->path = find_model(s, m->name);
    if (!m->path) {
        search_path_text(s, dirs, sizeof dirs);
        return igl_format_at(err, errlen, s->name, m->line,
                             "model '%s' not found (looked for %s.obj and "
                             "%s.ship in %s)", m->name, m->name, m->name,
                             dirs);
    }
    if (read_model(m->path, &m->data, msg, sizeof msg) < 0 ||
        irisgl_model_bind_materials(m->data, s->matlib, msg, sizeof msg) < 0)
        return igl_format_at(err, errlen, s->name, m->line,
                             "model '%s': %s", m->name, msg);
    model_bounds(m);
    return 0;
}

/* ====================================================================== */
/* Materials                                                              */
/* ====================================================================== */

static long default_material(const struct scene *s)
{
    return (long)s->matlib->count + 1;
}

/* Thesis II.F.3: a ship between the viewer and the sun is a black
 * silhouette; its cure is the paint at lower intensity as an emission
 * colour, which materials.lib keeps as NAME_lit. */
static long backlit_variant(const struct scene *s, long index)
{
    const char *base = s->matlib->materials[index - 1].name;
    char *name = join_path("", base, "_lit");
    long lit = name ? irisgl_matlib_find(s->matlib, name) : 0;

    free(name);
    return lit ? lit : index;
}

/* The lmdef index polygon p of model m is drawn with. */
static long polygon_material(const struct scene *s, const irisgl_model *m,
                             const irisgl_polygon *p)
{
    long k;

    if (p->material == IRISGL_NONE)
        return default_material(s);
    k = m->items[p->material].libindex;
    if (k <= 0)
        return default_material(s);
    return s->backlit ? backlit_variant(s, k) : k;
}

/* The colour a material shows with lighting off: what a face square-on to
 * the sun shows with it (emission plus diffuse, clamped). */
static void unlit_colour(const struct scene *s, long index, float out[3])
{
    const irisgl_material *mat;
    int k;

    if (index < 1 || (size_t)index > s->matlib->count) {
        out[0] = out[1] = out[2] = 0.8f;    /* lmdef's default diffuse */
        return;
    }
    mat = &s->matlib->materials[index - 1];
    for (k = 0; k < 3; k++) {
        float c = mat->emission[k] + mat->diffuse[k];
        out[k] = c > 1 ? 1 : c;
    }
}

/* Every material of the library, at its position (objmaker's indices),
 * and lmdef's default grey after them for polygons without one. */
static void define_materials(const struct scene *s)
{
    static const float none[] = {LMNULL};
    float props[IRISGL_MATERIAL_NPROPS];
    size_t i;

    for (i = 0; i < s->matlib->count; i++) {
        int n = irisgl_material_props(&s->matlib->materials[i], props);
        lmdef(DEFMATERIAL, (short)(i + 1), (short)n, props);
    }
    lmdef(DEFMATERIAL, (short)default_material(s), 1, none);
}

/* The colour command follows lmbind and precedes the polygon's normals,
 * so with lighting on the vertices are lit (a colour last before a vertex
 * would mean "not lit") and with lighting off they take this colour. */
void scene_bind_material(const struct scene *s, long index)
{
    float c[3];

    unlit_colour(s, index, c);
    lmbind(MATERIAL, (short)index);
    c3f(c);
}

/* ====================================================================== */
/* Display lists                                                          */
/* ====================================================================== */

/* One polygon of object data: a normal at each vertex (vnorm, Gouraud) or
 * one surface normal before the vertices (snorm). */
static void draw_polygon(const irisgl_model *m, const irisgl_polygon *p)
{
    const irisgl_vertex *v = &m->vertices[p->first];
    size_t i;

    bgnpolygon();
    if (p->kind == IRISGL_SNORM)
        n3f(p->normal);
    for (i = 0; i < p->count; i++) {
        if (p->kind == IRISGL_VNORM)
            n3f(v[i].normal);
        v3f(v[i].pos);
    }
    endpolygon();
}

/* One display list per model (thesis IV.C: the model "is designed like a
 * subroutine and can be called as one"). */
static void record_model(const struct scene *s, struct scene_model *m)
{
    long current = -1;
    size_t i;

    m->obj = genobj();
    makeobj(m->obj);
    for (i = 0; i < m->data->npolygons; i++) {
        const irisgl_polygon *p = &m->data->polygons[i];
        long k = polygon_material(s, m->data, p);
        if (k != current) {
            scene_bind_material(s, k);
            current = k;
        }
        draw_polygon(m->data, p);
    }
    closeobj();
}

/* ====================================================================== */
/* Setting up a scene's models                                            */
/* ====================================================================== */

static int load_materials(struct scene *s, char *err, size_t errlen)
{
    const char *path = s->materials_path ? s->materials_path : "materials.lib";
    char msg[1024];

    if (irisgl_matlib_load(path, &s->matlib, msg, sizeof msg) < 0)
        return igl_format_at(err, errlen, s->name, 0, "materials: %s",
                             msg);
    return 0;
}

static int find_ocean_material(struct scene *s, char *err, size_t errlen)
{
    if (!s->ocean)
        return 0;
    s->ocean_material = irisgl_matlib_find(s->matlib, s->ocean);
    if (!s->ocean_material)
        return igl_format_at(err, errlen, s->name, s->ocean_line,
                             "ocean: no material '%s' in %s", s->ocean,
                             s->matlib->name);
    unlit_colour(s, s->ocean_material, s->ocean_colour);
    return 0;
}

/* What scene_setup_models made for model m. */
void scene_release_model(struct scene_model *m)
{
    if (m->obj && isobj(m->obj))
        delobj(m->obj);
    irisgl_model_free(m->data);
    free(m->path);
    m->obj = 0;
    m->data = NULL;
    m->path = NULL;
}

static void release_models(struct scene *s)
{
    size_t i;

    for (i = 0; i < s->nmodels; i++)
        scene_release_model(&s->models[i]);
    irisgl_matlib_free(s->matlib);
    s->matlib = NULL;
}

int scene_setup_models(struct scene *s, char *err, size_t errlen)
{
    size_t i;

    release_models(s);      /* a second setup starts afresh */
    if (load_materials(s, err, errlen) < 0 ||
        find_ocean_material(s, err, errlen) < 0)
        return -1;
    for (i = 0; i < s->nmodels; i++)
        if (load_model(s, &s->models[i], err, errlen) < 0)
            return -1;
    define_materials(s);
    for (i = 0; i < s->nmodels; i++)
        record_model(s, &s->models[i]);
    s->npolygons = s->ocean ? 1 : 0;
    for (i = 0; i < s->nships; i++)
        s->npolygons += s->models[s->ships[i].model].data->npolygons;
    return 0;
}
