/* SPDX-License-Identifier: MIT */
/*
 * model.c - the in-memory model (irisgl_model) that the ship coordinate
 * and object data readers build and the writers consume: growing its
 * arrays, releasing it, and binding its Material lines to a material
 * library.
 *
 * The seed kept polygons in fixed arrays (MAX_POLY 500, MAX_COORD 15,
 * 1000 vertices, Appendix A) and overflowed them silently; every array
 * here grows on demand with overflow-checked sizes.
 */
#include "model.h"

#include <stdlib.h>
#include <string.h>

int igl_builder_init(struct igl_model_builder *b, const char *name)
{
    memset(b, 0, sizeof *b);
    b->m = calloc(1, sizeof *b->m);
    if (!b->m)
        return -1;
    b->m->name = igl_strdup(name);
    if (!b->m->name) {
        free(b->m);
        b->m = NULL;
        return -1;
    }
    b->cur_material = IRISGL_NONE;
    return 0;
}

int igl_add_item(struct igl_model_builder *b, int type, long line,
                 const char *text)
{
    irisgl_model *m = b->m;
    void *p;
    irisgl_item *it;

    if (m->nitems == IRISGL_NONE ||
        !(p = igl_grow(m->items, &b->cap_items, m->nitems + 1, sizeof *it)))
        return -1;
    m->items = p;
    it = &m->items[m->nitems];
    memset(it, 0, sizeof *it);
    it->type = type;
    it->line = line;
    it->polygon = IRISGL_NONE;
    if (text) {
        it->text = igl_strdup(text);
        if (!it->text)
            return -1;
    }
    if (type == IRISGL_ITEM_MATERIAL)
        b->cur_material = m->nitems;
    m->nitems++;
    return 0;
}

int igl_add_vertex(struct igl_model_builder *b, const float pos[3],
                   const float normal[3])
{
    irisgl_model *m = b->m;
    void *p;
    irisgl_vertex *v;

    if (m->nvertices == IRISGL_NONE ||
        !(p = igl_grow(m->vertices, &b->cap_vertices, m->nvertices + 1, sizeof *v)))
        return -1;
    m->vertices = p;
    v = &m->vertices[m->nvertices++];
    memcpy(v->pos, pos, sizeof v->pos);
    if (normal)
        memcpy(v->normal, normal, sizeof v->normal);
    else
        memset(v->normal, 0, sizeof v->normal);
    return 0;
}

int igl_add_inside(struct igl_model_builder *b, const float pt[3])
{
    irisgl_model *m = b->m;
    void *p;

    if (m->ninside > IRISGL_NONE / 3 - 1 ||
        !(p = igl_grow(m->inside, &b->cap_inside, 3 * (m->ninside + 1), sizeof(float))))
        return -1;
    m->inside = p;
    memcpy(&m->inside[3 * m->ninside], pt, 3 * sizeof(float));
    m->ninside++;
    return 0;
}

int igl_add_polygon(struct igl_model_builder *b, const irisgl_polygon *poly)
{
    irisgl_model *m = b->m;
    void *p;

    if (m->npolygons == IRISGL_NONE ||
        !(p = igl_grow(m->polygons, &b->cap_polygons, m->npolygons + 1, sizeof *poly)))
        return -1;
    m->polygons = p;
    m->polygons[m->npolygons] = *poly;
    m->polygons[m->npolygons].material = b->cur_material;
    if (igl_add_item(b, IRISGL_ITEM_POLYGON, poly->line, NULL) < 0)
        return -1;
    m->items[m->nitems - 1].polygon = m->npolygons;
    m->npolygons++;
    return 0;
}

IRISGL_API void irisgl_model_free(irisgl_model *m)
{
    size_t i;

    if (!m)
        return;
    for (i = 0; i < m->nitems; i++)
        free(m->items[i].text);
    free(m->items);
    free(m->polygons);
    free(m->vertices);
    free(m->inside);
    free(m->name);
    free(m);
}

IRISGL_API int irisgl_model_bind_materials(irisgl_model *m,
                                           const irisgl_matlib *lib,
                                           char *err, size_t errlen)
{
    struct igl_errbuf e = {err, errlen};
    char q[80];
    size_t i;

    if (err && errlen)
        err[0] = '\0';
    for (i = 0; i < m->nitems; i++) {
        irisgl_item *it = &m->items[i];
        long k;
        if (it->type != IRISGL_ITEM_MATERIAL)
            continue;
        k = lib ? irisgl_matlib_find(lib, it->text) : 0;
        if (k == 0) {
            igl_error_at(&e, m->name, it->line, "unknown material '%s'%s",
                         igl_quote(q, sizeof q, it->text),
                         lib ? "" : " (no material library given)");
            return -1;
        }
        it->libindex = k;
    }
    return 0;
}
