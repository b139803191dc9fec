/* SPDX-License-Identifier: MIT */
/*
 * ops.h - carrying recordable calls out: the one funnel (igl_submit)
 * that either executes an op or appends it to the object being
 * recorded, the executor, and callobj's replay of an object (ops.c).
 * The op itself is op.h's.
 */
#ifndef IGL_OPS_H
#define IGL_OPS_H

#include "context.h"
#include "op.h"

/* Whether an op submitted now would be executed at once (no object is
 * open): the hot entry points then call their handler directly. */
static inline int igl_immediate(const struct igl_context *c)
{
    return !c->objects.recording;
}

/* Executes op now, or records it when an object is open. */
void igl_submit(struct igl_context *c, const struct igl_op *op);

/* Executes op now (used by igl_submit and by callobj's replay). */
void igl_execute(struct igl_context *c, const struct igl_op *op);

/* op CALLOBJ: replays object id's calls (its compiled form when it has
 * one, object.h). */
void igl_object_call(struct igl_context *c, long id);

/* op TAG: a tag marks a place in an object and does nothing when the
 * object is called. */
void igl_object_tag(struct igl_context *c, long tag);

/* The most arguments callfunc passes on. */
#define CALLFUNC_MAX_ARGS 10

/* op CALLFUNC: calls the C function whose pointer starts data with nargs
 * and the nargs longs that follow it there (callfunc(3G)). */
void igl_object_callfunc(struct igl_context *c, long nargs,
                         const float *data, long ndata);

#endif
