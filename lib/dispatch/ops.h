/* SPDX-License-Identifier: MIT */
/*
 * ops.h - recordable calls as data: the opcode enum generated from
 * ops.def, the packed op every entry point builds, and the one funnel
 * (igl_submit) that either executes an op or appends it to the object
 * being recorded.
 */
#ifndef IGL_OPS_H
#define IGL_OPS_H

#include "context.h"

enum igl_opcode {
#define OP(name, sig, fn) IGL_OP_##name,
#include "ops.def"
#undef OP
    IGL_OP_COUNT
};

#define IGL_OP_MAXARGS 7

union igl_arg {
    float f;
    long i;
};

struct igl_op {
    enum igl_opcode code;
    int nargs;
    union igl_arg a[IGL_OP_MAXARGS];
    const float *data;          /* variable-length payload, or NULL */
    long ndata;                 /* floats in data */
};

/* Whether an op submitted now would be executed at once (no object is
 * open): the hot entry points then call their handler directly. */
static inline int igl_immediate(const struct igl_context *c)
{
    return !c->recording;
}

/* Executes op now, or records it when an object is open. */
void igl_submit(struct igl_context *c, const struct igl_op *op);

/* Executes op now (used by igl_submit and by callobj's replay). */
void igl_execute(struct igl_context *c, const struct igl_op *op);

/* Packs and submits an op from the current context: nargs integer
 * arguments (or floats) and an optional payload. */
void igl_submit_ints(enum igl_opcode code, int nargs, const long *args,
                     const float *data, long ndata);
void igl_submit_floats(enum igl_opcode code, int nargs, const float *args);

#endif
