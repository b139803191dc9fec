/* SPDX-License-Identifier: MIT */
/*
 * op.h - a recordable call as data: the opcode enum generated from
 * ops.def and the packed op every recording entry point builds.  Kept
 * apart from ops.h (which executes and submits ops, and needs the
 * context) so that the display lists' types (object.h), which hold ops,
 * can sit inside the context without a circle of headers.
 */
#ifndef IGL_OP_H
#define IGL_OP_H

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

#endif
