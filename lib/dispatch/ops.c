/* SPDX-License-Identifier: MIT */
/*
 * ops.c - executing ops: the dispatch table generated from ops.def.
 *
 * Each signature in ops.def names how an op's packed arguments become the
 * handler's typed parameters; the executors below are generated from the
 * table, so adding a recordable call is one line in ops.def plus its
 * handler and entry point.
 */
#include "ops.h"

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
    if (c->recording)
        igl_object_record(c, op);
    else
        igl_execute(c, op);
}

void igl_submit_ints(enum igl_opcode code, int nargs, const long *args,
                     const float *data, long ndata)
{
    struct igl_op op = { .code = code, .nargs = nargs, .data = data,
                         .ndata = data ? ndata : 0 };
    for (int k = 0; k < nargs && k < IGL_OP_MAXARGS; k++)
        op.a[k].i = args[k];
    igl_submit(igl_context(), &op);
}

void igl_submit_floats(enum igl_opcode code, int nargs, const float *args)
{
    struct igl_op op = { .code = code, .nargs = nargs };
    for (int k = 0; k < nargs && k < IGL_OP_MAXARGS; k++)
        op.a[k].f = args[k];
    igl_submit(igl_context(), &op);
}
