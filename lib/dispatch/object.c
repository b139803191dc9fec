/* SPDX-License-Identifier: MIT */
/*
 * object.c - display lists.
 *
 * Between makeobj and closeobj every recordable call (ops.def) is stored
 * instead of executed: an object is an array of records, each one op
 * with its arguments and its own copy of the payload.  An array of
 * records (rather than one byte stream) is what makes editing simple:
 * objinsert, objdelete and objreplace (object_edit.c) insert and remove
 * whole records, and a tag is a record of its own, so it keeps its place
 * whatever is edited around it.  callobj replays the records through the
 * same executors immediate mode uses, so a recorded state change or
 * matrix call happens at callobj time and nowhere else.  Nesting
 * (callobj inside an object) is allowed up to a depth that catches an
 * object calling itself.
 */
#include "object.h"

#include <stdlib.h>
#include <string.h>

#define MAX_CALL_DEPTH 256

struct igl_object *igl_object_find(struct igl_context *c, Object id)
{
    for (long i = 0; i < c->nobjects; i++)
        if (c->objects[i].id == id)
            return &c->objects[i];
    return NULL;
}

static long object_index(struct igl_context *c, Object id)
{
    struct igl_object *o = igl_object_find(c, id);
    return o ? (long)(o - c->objects) : -1;
}

void igl_object_free_records(struct igl_object *o, long from, long to)
{
    for (long i = from; i < to; i++) {
        free((void *)o->recs[i].op.data);
        o->recs[i].op.data = NULL;
    }
}

long igl_object_tag_index(const struct igl_object *o, Tag t)
{
    if (t == STARTTAG)
        return -1;
    if (t == ENDTAG)
        return o->n;
    for (long i = 0; i < o->n; i++)
        if (o->recs[i].op.code == IGL_OP_TAG && o->recs[i].op.a[0].i == t)
            return i;
    return -2;
}

/* A copy of op whose payload belongs to the record. */
static int copy_op(struct igl_record *r, const struct igl_op *op)
{
    r->op = *op;
    r->op.data = NULL;
    r->op.ndata = 0;
    if (op->data && op->ndata > 0) {
        float *d = malloc(sizeof *d * (size_t)op->ndata);
        if (!d)
            return -1;
        memcpy(d, op->data, sizeof *d * (size_t)op->ndata);
        r->op.data = d;
        r->op.ndata = op->ndata;
    }
    return 0;
}

/* The record objreplace overwrites next: the next one that is not a tag
 * (tags survive edits), or -1 at the end of the object. */
static long next_replaceable(const struct igl_object *o)
{
    for (long i = o->at; i < o->n; i++)
        if (o->recs[i].op.code != IGL_OP_TAG)
            return i;
    return -1;
}

void igl_object_record(struct igl_context *c, const struct igl_op *op)
{
    struct igl_object *o = c->recording;
    struct igl_record r, *recs;
    long at = o->at;
    if (o->calling) {
        /* Only reachable from a warning handler that opened an object
         * which is being replayed: adding to it would move the records
         * the replay is walking (the re-entry rule, docs/design.md). */
        igl_warn(c, "makeobj", "object %ld is being called; the call is "
                 "not recorded", o->id);
        return;
    }
    if (copy_op(&r, op) < 0)
        goto oom;
    if (o->replacing) {
        long i = next_replaceable(o);
        if (i >= 0) {
            igl_object_free_records(o, i, i + 1);
            o->recs[i] = r;
            o->at = i + 1;
            return;
        }
        at = o->n;              /* past the end: objreplace appends */
    }
    recs = igl_grow(o->recs, &o->cap, (size_t)o->n + 1, sizeof *recs);
    if (!recs) {
        free((void *)r.op.data);
        goto oom;
    }
    o->recs = recs;
    memmove(&o->recs[at + 1], &o->recs[at],
            sizeof *o->recs * (size_t)(o->n - at));
    o->recs[at] = r;
    o->n++;
    o->at = at + 1;
    return;
oom:
    igl_warn(c, "makeobj", "out of memory recording an object; the call "
             "is lost");
}

/* callfunc(3G): "the function fctn(nargs, arg1, arg2, ..., argn) is
 * called when callfunc executes in the object".  C calls a function
 * with a count of arguments fixed where it is written, so the call is
 * spelled out for each count up to CALLFUNC_MAX_ARGS (the entry point
 * refuses more). */
void igl_object_callfunc(struct igl_context *c, long nargs,
                         const float *data, long ndata)
{
    int (*f)() = NULL;
    long a[CALLFUNC_MAX_ARGS] = { 0 };
    (void)c;
    if (nargs < 0 || nargs > CALLFUNC_MAX_ARGS ||
        (size_t)ndata * sizeof *data < sizeof f + sizeof *a * (size_t)nargs)
        return;
    memcpy(&f, data, sizeof f);
    memcpy(a, (const char *)data + sizeof f, sizeof *a * (size_t)nargs);
    switch (nargs) {
    case 0: f(nargs); break;
    case 1: f(nargs, a[0]); break;
    case 2: f(nargs, a[0], a[1]); break;
    case 3: f(nargs, a[0], a[1], a[2]); break;
    case 4: f(nargs, a[0], a[1], a[2], a[3]); break;
    case 5: f(nargs, a[0], a[1], a[2], a[3], a[4]); break;
    case 6: f(nargs, a[0], a[1], a[2], a[3], a[4], a[5]); break;
    case 7: f(nargs, a[0], a[1], a[2], a[3], a[4], a[5], a[6]); break;
    case 8: f(nargs, a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]); break;
    case 9:
        f(nargs, a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]);
        break;
    default:
        f(nargs, a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8],
          a[9]);
        break;
    }
}

void igl_object_tag(struct igl_context *c, long tag)
{
    (void)c;
    (void)tag;
}

/* Runs the records in order.  The object cannot be edited or deleted
 * while it runs (o->calling), so its records stay put. */
static void replay(struct igl_context *c, const struct igl_record *recs,
                   long n)
{
    for (long i = 0; i < n; i++) {
        igl_execute(c, &recs[i].op);
        if (c->replay_abandoned)
            return;
        if (c->route.bbox_culled) {
            /* bbox2(3G): the rest of this object is skipped. */
            c->route.bbox_culled = 0;
            return;
        }
    }
}

void igl_object_call(struct igl_context *c, long id)
{
    struct igl_object *o = igl_object_find(c, id);
    if (!o) {
        igl_warn(c, "callobj", "object %ld does not exist (ignored)", id);
        return;
    }
    if (c->replay_depth >= MAX_CALL_DEPTH) {
        /* An object calling itself: the whole outermost callobj is given
         * up, since an object calling itself twice would otherwise be
         * replayed 2^depth times before any limit on depth helped. */
        igl_warn(c, "callobj", "objects nested deeper than %d (an object "
                 "calling itself?); the outermost callobj is abandoned",
                 MAX_CALL_DEPTH);
        c->replay_abandoned = 1;
        return;
    }
    c->replay_depth++;
    o->calling++;
    replay(c, o->recs, o->n);
    /* Creating objects while replaying (from a warning handler) may have
     * moved the object table. */
    o = igl_object_find(c, id);
    if (o)
        o->calling--;
    c->replay_depth--;
    if (c->replay_depth == 0)
        c->replay_abandoned = 0;
}

/* ---- the IRIS GL calls (not recorded) -------------------------------- */

void makeobj(Object id)
{
    struct igl_context *c = igl_context();
    struct igl_object *o;
    if (c->recording) {
        /* Closed before the warning: a handler that opens or deletes
         * objects must find the library in its final state. */
        Object open_id = c->recording->id;
        c->recording = NULL;
        igl_warn(c, "makeobj", "object %ld is still open; closing it first",
                 open_id);
    }
    o = igl_object_find(c, id);
    if (o && o->calling) {
        igl_warn(c, "makeobj", "object %ld is being called (ignored)", id);
        return;
    }
    if (!o) {
        void *objects = igl_grow(c->objects, &c->objects_cap,
                                 (size_t)c->nobjects + 1, sizeof *c->objects);
        if (!objects) {
            igl_warn(c, "makeobj", "out of memory (ignored)");
            return;
        }
        c->objects = objects;
        o = &c->objects[c->nobjects++];
        memset(o, 0, sizeof *o);
        o->id = id;
    }
    /* makeobj(3G): an existing object is emptied and recorded anew. */
    igl_object_free_records(o, 0, o->n);
    o->n = 0;
    o->at = 0;
    o->replacing = 0;
    c->recording = o;
}

void closeobj(void)
{
    struct igl_context *c = igl_context();
    if (!c->recording) {
        igl_warn(c, "closeobj", "no object is open (ignored)");
        return;
    }
    c->recording->at = c->recording->n;
    c->recording->replacing = 0;
    c->recording = NULL;
}

void callobj(Object id)
{
    struct igl_context *c = igl_context();
    struct igl_op op;
    memset(&op, 0, sizeof op);
    op.code = IGL_OP_CALLOBJ;
    op.nargs = 1;
    op.a[0].i = id;
    igl_submit(c, &op);
}

void delobj(Object id)
{
    struct igl_context *c = igl_context();
    long index = object_index(c, id);
    struct igl_object *o;
    Object open_id;
    int was_open, deleted_open;
    if (index < 0) {
        igl_warn(c, "delobj", "object %ld does not exist (ignored)", id);
        return;
    }
    o = &c->objects[index];
    if (o->calling) {
        igl_warn(c, "delobj", "object %ld is being called (ignored)", id);
        return;
    }
    deleted_open = c->recording == o;
    if (deleted_open)
        c->recording = NULL;
    open_id = c->recording ? c->recording->id : 0;
    was_open = c->recording != NULL;
    igl_object_free_records(o, 0, o->n);
    free(o->recs);
    memmove(&c->objects[index], &c->objects[index + 1],
            (size_t)(c->nobjects - index - 1) * sizeof *c->objects);
    c->nobjects--;
    /* The open object may have moved down a slot. */
    c->recording = was_open ? igl_object_find(c, open_id) : NULL;
    /* Warned only once the object is gone: a handler that deletes it
     * again finds nothing to free (the re-entry rule). */
    if (deleted_open)
        igl_warn(c, "delobj", "object %ld is open; closed and deleted", id);
}

Object genobj(void)
{
    struct igl_context *c = igl_context();
    /* genobj(3G): unique numbers, whether or not they name an object yet;
     * a running counter that skips names already in use. */
    do {
        if (c->next_genobj <= 0 || c->next_genobj >= 0x7fffffffL)
            c->next_genobj = 1;
        else
            c->next_genobj++;
    } while (igl_object_find(c, c->next_genobj));
    return c->next_genobj;
}

Boolean isobj(Object id)
{
    return igl_object_find(igl_context(), id) != NULL;
}

Object getopenobj(void)
{
    struct igl_context *c = igl_context();
    return c->recording ? c->recording->id : -1;
}
