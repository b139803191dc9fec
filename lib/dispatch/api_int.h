/* SPDX-License-Identifier: MIT */
/*
 * api_int.h - the packing helpers of the recorded entry points (api.c,
 * api_shapes.c): each builds one op in its canonical form and hands it
 * to igl_submit, which executes it now or records it into the open
 * object.  Only the api files include this header: no other file packs
 * ops (docs/design.md, "Where does my call go", rule 1).
 */
#ifndef IGL_API_INT_H
#define IGL_API_INT_H

#include "ops.h"

static inline void submit(struct igl_op *op)
{
    igl_submit(igl_context(), op);
}

static inline void op0(enum igl_opcode code)
{
    struct igl_op op = { .code = code };
    submit(&op);
}

static inline void opi(enum igl_opcode code, long a, long b, long c, long d,
                       int nargs)
{
    struct igl_op op = { .code = code, .nargs = nargs };
    op.a[0].i = a;
    op.a[1].i = b;
    op.a[2].i = c;
    op.a[3].i = d;
    submit(&op);
}

static inline void opf(enum igl_opcode code, const float *v, int nargs)
{
    struct igl_op op = { .code = code, .nargs = nargs };
    for (int k = 0; k < nargs; k++)
        op.a[k].f = v[k];
    submit(&op);
}

/* nargs integer arguments (up to IGL_OP_MAXARGS) and a payload of ndata
 * floats (data may be NULL). */
static inline void opdata_n(enum igl_opcode code, const long *args,
                            int nargs, const float *data, long ndata)
{
    struct igl_op op = { .code = code, .nargs = nargs, .data = data,
                         .ndata = data ? ndata : 0 };
    for (int k = 0; k < nargs && k < IGL_OP_MAXARGS; k++)
        op.a[k].i = args[k];
    submit(&op);
}

static inline void opdata(enum igl_opcode code, long a0, long a1, int nargs,
                          const float *data, long ndata)
{
    const long args[2] = { a0, a1 };
    opdata_n(code, args, nargs, data, ndata);
}

#endif
