/* SPDX-License-Identifier: MIT */
/*
 * object.c - display lists' storage: the objects, recording into them,
 * and their compiled form.
 *
 * Between makeobj and closeobj every recordable call (ops.def) is stored
 * instead of executed: an object is an array of records, each one op
 * with its arguments and its own copy of the payload.  An array of
 * records (rather than one byte stream) is what makes editing simple:
 * objinsert, objdelete and objreplace (object_edit.c) insert and remove
 * whole records, and a tag is a record of its own, so it keeps its place
 * whatever is edited around it.
 *
 * callobj (ops.c) replays an object from its compiled form, built here
 * from the records once it has been called a few times since they last
 * changed (igl_object_compiled): the runs of
 * bgn/end, vertex, normal and colour calls, which are nearly all of a
 * ship's calls, are decoded once into packed arrays; every other record
 * stays an op executed as immediate mode executes it.  The same handlers
 * get the same arguments in the same order, so every pixel is the same
 * (docs/design.md, "Display lists compiled, and the cost of a call").
 *
 * Nothing here executes a call: the replay is ops.c's, the IRIS GL
 * calls are object_calls.c's and object_edit.c's.
 */
#include "object.h"

#include <stdlib.h>
#include <string.h>

#include "context.h"

struct igl_object *igl_object_find(struct igl_context *c, Object id)
{
    struct igl_objects *ob = &c->objects;
    for (long i = 0; i < ob->n; i++)
        if (ob->list[i].id == id)
            return &ob->list[i];
    return NULL;
}

struct igl_object *igl_object_add(struct igl_context *c, Object id)
{
    struct igl_objects *ob = &c->objects;
    struct igl_object *list, *o;
    long open = ob->recording ? (long)(ob->recording - ob->list) : -1;
    list = igl_grow(ob->list, &ob->cap, (size_t)ob->n + 1, sizeof *list);
    if (!list)
        return NULL;
    ob->list = list;
    if (open >= 0)
        ob->recording = &list[open];
    o = &list[ob->n++];
    memset(o, 0, sizeof *o);
    o->id = id;
    return o;
}

void igl_object_remove(struct igl_context *c, struct igl_object *o)
{
    struct igl_objects *ob = &c->objects;
    long index = (long)(o - ob->list);
    Object open_id = ob->recording ? ob->recording->id : 0;
    int was_open = ob->recording != NULL;
    igl_object_free_records(o, 0, o->n);
    free(o->recs);
    memmove(&ob->list[index], &ob->list[index + 1],
            (size_t)(ob->n - index - 1) * sizeof *ob->list);
    ob->n--;
    /* The open object may have moved down a slot. */
    ob->recording = was_open ? igl_object_find(c, open_id) : NULL;
}

static void forget_compiled(struct igl_object *o)
{
    o->called_since_change = 0;
    if (!o->compiled)
        return;
    free(o->compiled->steps);
    free(o->compiled->calls);
    free(o->compiled);
    o->compiled = NULL;
}

void igl_object_free_records(struct igl_object *o, long from, long to)
{
    forget_compiled(o);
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
    struct igl_object *o = c->objects.recording;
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
    forget_compiled(o);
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

/* ---- the compiled form ------------------------------------------------ */

/* array given back its unused end: its first n elements of elem bytes
 * (array itself when realloc cannot). */
static void *trimmed(void *array, size_t elem, long n)
{
    void *smaller = realloc(array, elem * (size_t)(n > 0 ? n : 1));
    return smaller ? smaller : array;
}

/* Whether op is one of the calls a run packs. */
static int packable(const struct igl_op *op)
{
    switch (op->code) {
    case IGL_OP_BEGIN:
    case IGL_OP_END:
    case IGL_OP_VERTEX:
    case IGL_OP_NORMAL:
    case IGL_OP_COLOR:
        return 1;
    default:
        return 0;
    }
}

/* The packed form of a packable op. */
static struct igl_packed_call pack(const struct igl_op *op)
{
    struct igl_packed_call p = { .kind = IGL_PACKED_COLOR };
    switch (op->code) {
    case IGL_OP_BEGIN:
    case IGL_OP_END:
        p.kind = op->code == IGL_OP_BEGIN ? IGL_PACKED_BEGIN : IGL_PACKED_END;
        p.arg = op->a[0].i;
        return p;
    case IGL_OP_NORMAL:
        p.kind = IGL_PACKED_NORMAL;
        for (int k = 0; k < 3; k++)
            p.v[k] = op->a[k].f;
        return p;
    case IGL_OP_VERTEX:
        p.kind = IGL_PACKED_VERTEX;
        break;
    default:                    /* IGL_OP_COLOR */
        p.arg = op->a[4].i;
        break;
    }
    for (int k = 0; k < 4; k++)
        p.v[k] = op->a[k].f;
    return p;
}

/* One pass over the records into arrays of one entry per record (the
 * most there can be), trimmed afterwards. */
static struct igl_compiled *compile(const struct igl_object *o)
{
    struct igl_compiled *k = calloc(1, sizeof *k);
    size_t most = o->n > 0 ? (size_t)o->n : 1;
    int in_run = 0;
    if (!k)
        return NULL;
    k->steps = malloc(sizeof *k->steps * most);
    k->calls = malloc(sizeof *k->calls * most);
    if (!k->steps || !k->calls) {
        free(k->steps);
        free(k->calls);
        free(k);
        return NULL;
    }
    for (long i = 0; i < o->n; i++) {
        const struct igl_op *op = &o->recs[i].op;
        int packed = packable(op);
        if (packed)
            k->calls[k->ncalls] = pack(op);
        if (packed && in_run) {
            k->steps[k->nsteps - 1].ncalls++;   /* the run goes on */
        } else {
            struct igl_compiled_step *step = &k->steps[k->nsteps++];
            step->rec = i;
            step->first = k->ncalls;
            step->ncalls = packed;
        }
        k->ncalls += packed;
        in_run = packed;
    }
    k->steps = trimmed(k->steps, sizeof *k->steps, k->nsteps);
    k->calls = trimmed(k->calls, sizeof *k->calls, k->ncalls);
    return k;
}

/* Compiled at the COMPILE_AFTER + 1st callobj after a change.  The
 * compile costs about what three replays of the records save (about 34
 * instructions a record, against 11 saved a call replayed; docs/design.md,
 * "Display lists compiled, and the cost of a call"), so an object
 * called only a few times, as in a one-frame render, replays its
 * records and never pays for it. */
#define COMPILE_AFTER 3

const struct igl_compiled *igl_object_compiled(struct igl_object *o)
{
    if (!o->compiled && o->called_since_change >= COMPILE_AFTER)
        o->compiled = compile(o);
    if (o->called_since_change < COMPILE_AFTER)
        o->called_since_change++;
    return o->compiled;
}
