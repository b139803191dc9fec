/* SPDX-License-Identifier: MIT */
/*
 * ops.c - executing ops: the dispatch table generated from ops.def, the
 * funnel that executes or records, and callobj's replay of an object.
 *
 * Each signature in ops.def names how an op's packed arguments become the
 * handler's typed parameters; the executors below are generated from the
 * table, so adding a recordable call is one line in ops.def plus its
 * handler and entry point.  The replay walks an object's compiled form
 * (object.h): its packed runs call the vertex path's handlers directly,
 * its other steps go through the executors.  Nesting (callobj inside an
 * object) is allowed up to a depth that catches an object calling
 * itself.
 */
#include "ops.h"

#include <string.h>

#include "arc.h"
#include "attrib.h"
#include "cmap.h"
#include "color.h"
#include "curve.h"
#include "fragment.h"
#include "frame.h"
#include "light.h"
#include "matrix.h"
#include "nurbs.h"
#include "object.h"
#include "planes.h"
#include "primitive.h"
#include "select.h"
#include "state.h"
#include "text.h"

#define ARGS_V(fn) fn(c)
#define ARGS_I1(fn) fn(c, op->a[0].i)
#define ARGS_I2(fn) fn(c, op->a[0].i, op->a[1].i)
#define ARGS_I3(fn) fn(c, op->a[0].i, op->a[1].i, op->a[2].i)
#define ARGS_I4(fn) fn(c, op->a[0].i, op->a[1].i, op->a[2].i, op->a[3].i)
#define ARGS_F3(fn) fn(c, op->a[0].f, op->a[1].f, op->a[2].f)
#define ARGS_F4(fn) fn(c, op->a[0].f, op->a[1].f, op->a[2].f, op->a[3].f)
#define ARGS_F5(fn)                                                         \
    fn(c, op->a[0].f, op->a[1].f, op->a[2].f, op->a[3].f, op->a[4].f)
#define ARGS_F6(fn)                                                         \
    fn(c, op->a[0].f, op->a[1].f, op->a[2].f, op->a[3].f, op->a[4].f,       \
       op->a[5].f)
#define ARGS_F7(fn)                                                         \
    fn(c, op->a[0].f, op->a[1].f, op->a[2].f, op->a[3].f, op->a[4].f,       \
       op->a[5].f, op->a[6].f)
#define ARGS_F1I1(fn) fn(c, op->a[0].f, op->a[1].i)
#define ARGS_F4I1(fn)                                                       \
    fn(c, op->a[0].f, op->a[1].f, op->a[2].f, op->a[3].f, op->a[4].i)
#define ARGS_M(fn) fn(c, op->data)
#define ARGS_P(fn) fn(c, op->data, op->ndata)
#define ARGS_I2P(fn) fn(c, op->a[0].i, op->a[1].i, op->data, op->ndata)
#define ARGS_I1P(fn) fn(c, op->a[0].i, op->data, op->ndata)
#define ARGS_I3P(fn)                                                        \
    fn(c, op->a[0].i, op->a[1].i, op->a[2].i, op->data, op->ndata)
#define ARGS_I5P(fn)                                                        \
    fn(c, op->a[0].i, op->a[1].i, op->a[2].i, op->a[3].i, op->a[4].i,       \
       op->data, op->ndata)

typedef void (*igl_exec_fn)(struct igl_context *, const struct igl_op *);

#define OP(name, sig, fn)                                                   \
    static void exec_##name(struct igl_context *c, const struct igl_op *op) \
    {                                                                       \
        (void)op;                                                           \
        ARGS_##sig(fn);                                                     \
    }
#include "ops.def"
#undef OP

static const igl_exec_fn exec_table[IGL_OP_COUNT] = {
#define OP(name, sig, fn) [IGL_OP_##name] = exec_##name,
#include "ops.def"
#undef OP
};

void igl_execute(struct igl_context *c, const struct igl_op *op)
{
    /* A whole-window clear may end a single-buffered frame (pace.c). */
    if (op->code == IGL_OP_CLEAR || op->code == IGL_OP_CZCLEAR) {
        igl_pace_before_clear(c);
        exec_table[op->code](c, op);
        igl_pace_after_clear(c);
    } else if ((unsigned)op->code < IGL_OP_COUNT) {
        exec_table[op->code](c, op);
    }
}

void igl_submit(struct igl_context *c, const struct igl_op *op)
{
    if (c->objects.recording)
        igl_object_record(c, op);
    else
        igl_execute(c, op);
}

/* ---- callobj ------------------------------------------------------------ */

#define MAX_CALL_DEPTH 256

/* After each call of a replay: whether the rest of the object is given
 * up (a runaway callobj, or bbox2(3G) culled what follows). */
static int replay_ends(struct igl_context *c)
{
    if (c->objects.replay_abandoned)
        return 1;
    if (c->route.bbox_culled) {
        c->route.bbox_culled = 0;
        return 1;
    }
    return 0;
}

/* A packed run: the handlers the executors would call, called directly
 * with the arguments the records hold. */
static int replay_run(struct igl_context *c, const struct igl_packed_call *p,
                      long n)
{
    for (long i = 0; i < n; i++, p++) {
        switch (p->kind) {
        case IGL_PACKED_BEGIN:
            igl_prim_begin(c, p->arg);
            break;
        case IGL_PACKED_END:
            igl_prim_end(c, p->arg);
            break;
        case IGL_PACKED_VERTEX:
            igl_prim_vertex(c, p->v[0], p->v[1], p->v[2], p->v[3]);
            break;
        case IGL_PACKED_NORMAL:
            igl_prim_normal(c, p->v[0], p->v[1], p->v[2]);
            break;
        default:
            igl_color_rgba(c, p->v[0], p->v[1], p->v[2], p->v[3], p->arg);
            break;
        }
        if (replay_ends(c))
            return 1;
    }
    return 0;
}

/* Runs the object's calls in order.  The object cannot be edited or
 * deleted while it runs (o->calling), so its records and compiled form
 * stay put even when the object table moves. */
static void replay(struct igl_context *c, const struct igl_record *recs,
                   long n, const struct igl_compiled *k)
{
    if (!k) {
        for (long i = 0; i < n; i++) {
            igl_execute(c, &recs[i].op);
            if (replay_ends(c))
                return;
        }
        return;
    }
    for (long s = 0; s < k->nsteps; s++) {
        const struct igl_compiled_step *step = &k->steps[s];
        if (step->ncalls > 0) {
            if (replay_run(c, k->calls + step->first, step->ncalls))
                return;
        } else {
            igl_execute(c, &recs[step->rec].op);
            if (replay_ends(c))
                return;
        }
    }
}

void igl_object_call(struct igl_context *c, long id)
{
    struct igl_objects *ob = &c->objects;
    struct igl_object *o = igl_object_find(c, id);
    if (!o) {
        igl_warn(c, "callobj", "object %ld does not exist (ignored)", id);
        return;
    }
    if (ob->replay_depth >= MAX_CALL_DEPTH) {
        /* An object calling itself: the whole outermost callobj is given
         * up, since an object calling itself twice would otherwise be
         * replayed 2^depth times before any limit on depth helped. */
        igl_warn(c, "callobj", "objects nested deeper than %d (an object "
                 "calling itself?); the outermost callobj is abandoned",
                 MAX_CALL_DEPTH);
        ob->replay_abandoned = 1;
        return;
    }
    ob->replay_depth++;
    o->calling++;
    replay(c, o->recs, o->n, igl_object_compiled(o));
    /* Creating objects while replaying (from a warning handler) may have
     * moved the object table. */
    o = igl_object_find(c, id);
    if (o)
        o->calling--;
    ob->replay_depth--;
    if (ob->replay_depth == 0)
        ob->replay_abandoned = 0;
}

/* ---- the other objects' ops ------------------------------------------- */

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
