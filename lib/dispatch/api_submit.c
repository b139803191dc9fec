/* SPDX-License-Identifier: MIT */
/*
 * api_submit.c - packing for the stage files that still pack calls of
 * their own (arcs, curves, NURBS, text, names, the attribute stack):
 * an op from arguments in an array, submitted from the current context.
 * Packing belongs to the entry points (docs/design.md, "Where does my
 * call go"): these call igl_context(), so they sit here with api.c, not
 * in ops.c, which stage internals reach from below.
 */
#include "ops.h"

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
