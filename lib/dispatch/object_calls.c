/* SPDX-License-Identifier: MIT */
/*
 * object_calls.c - the IRIS GL calls that make, close, delete, name and
 * size display lists: makeobj, closeobj, delobj, genobj, isobj,
 * getopenobj, chunksize, compactify (makeobj(3G) and its neighbours).
 * They are executed at once, even inside makeobj, and reach the objects
 * through object.c's storage; callobj is recorded, so it is packed in
 * api.c and replayed in ops.c.
 */
#include "object.h"

#include <stdlib.h>

#include "context.h"

void makeobj(Object id)
{
    struct igl_context *c = igl_context();
    struct igl_objects *ob = &c->objects;
    struct igl_object *o;
    if (ob->recording) {
        /* Closed before the warning: a handler that opens or deletes
         * objects must find the library in its final state. */
        Object open_id = ob->recording->id;
        ob->recording = NULL;
        igl_warn(c, "makeobj", "object %ld is still open; closing it first",
                 open_id);
    }
    o = igl_object_find(c, id);
    if (o && o->calling) {
        igl_warn(c, "makeobj", "object %ld is being called (ignored)", id);
        return;
    }
    if (!o && !(o = igl_object_add(c, id))) {
        igl_warn(c, "makeobj", "out of memory (ignored)");
        return;
    }
    /* makeobj(3G): an existing object is emptied and recorded anew. */
    igl_object_free_records(o, 0, o->n);
    o->n = 0;
    o->at = 0;
    o->replacing = 0;
    ob->recording = o;
}

void closeobj(void)
{
    struct igl_context *c = igl_context();
    struct igl_object *o = c->objects.recording;
    if (!o) {
        igl_warn(c, "closeobj", "no object is open (ignored)");
        return;
    }
    o->at = o->n;
    o->replacing = 0;
    c->objects.recording = NULL;
}

void delobj(Object id)
{
    struct igl_context *c = igl_context();
    struct igl_object *o = igl_object_find(c, id);
    int deleted_open;
    if (!o) {
        igl_warn(c, "delobj", "object %ld does not exist (ignored)", id);
        return;
    }
    if (o->calling) {
        igl_warn(c, "delobj", "object %ld is being called (ignored)", id);
        return;
    }
    deleted_open = c->objects.recording == o;
    if (deleted_open)
        c->objects.recording = NULL;
    igl_object_remove(c, o);
    /* Warned only once the object is gone: a handler that deletes it
     * again finds nothing to free (the re-entry rule). */
    if (deleted_open)
        igl_warn(c, "delobj", "object %ld is open; closed and deleted", id);
}

Object genobj(void)
{
    struct igl_objects *ob = &igl_context()->objects;
    /* genobj(3G): unique numbers, whether or not they name an object yet;
     * a running counter that skips names already in use. */
    do {
        if (ob->next_genobj <= 0 || ob->next_genobj >= 0x7fffffffL)
            ob->next_genobj = 1;
        else
            ob->next_genobj++;
    } while (igl_object_find(igl_context(), ob->next_genobj));
    return ob->next_genobj;
}

Boolean isobj(Object id)
{
    return igl_object_find(igl_context(), id) != NULL;
}

Object getopenobj(void)
{
    struct igl_context *c = igl_context();
    return c->objects.recording ? c->objects.recording->id : -1;
}

void chunksize(long chunk)
{
    struct igl_context *c = igl_context();
    /* chunksize(3G) sizes the memory objects grow by; records grow as
     * they need, so only the argument is checked. */
    if (chunk <= 0)
        igl_warn(c, "chunksize", "chunk size %ld is not positive (ignored)",
                 chunk);
    else if (c->objects.n > 0)
        igl_warn(c, "chunksize", "called after objects exist (no effect)");
}

void compactify(Object id)
{
    struct igl_context *c = igl_context();
    struct igl_object *o = igl_object_find(c, id);
    struct igl_record *r;
    if (!o) {
        igl_warn(c, "compactify", "object %ld does not exist (ignored)", id);
        return;
    }
    if (o->calling) {
        /* A replay walks o->recs; realloc would move them under it. */
        igl_warn(c, "compactify", "object %ld is being called (ignored)", id);
        return;
    }
    /* compactify(3G): give back the slack left by editing. */
    if (o->n == 0 || o->cap == (size_t)o->n)
        return;
    r = realloc(o->recs, sizeof *o->recs * (size_t)o->n);
    if (r) {
        o->recs = r;
        o->cap = (size_t)o->n;
    }
}
