/* SPDX-License-Identifier: MIT */
/*
 * object.h - display lists: recording ops between makeobj (or editobj)
 * and closeobj, editing them at tags, and replaying them at callobj time.
 */
#ifndef IGL_OBJECT_H
#define IGL_OBJECT_H

#include "ops.h"

/* A recorded op and the payload it owns. */
struct igl_record {
    struct igl_op op;
};

/* Appends op to the object being recorded, at its editing point. */
void igl_object_record(struct igl_context *c, const struct igl_op *op);

/* op CALLOBJ: replays an object's ops. */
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

/* The object named id, or NULL. */
struct igl_object *igl_object_find(struct igl_context *c, Object id);

/* Frees the payloads of records [from, to) of o. */
void igl_object_free_records(struct igl_object *o, long from, long to);

/* Index of tag t's record in o (STARTTAG: -1, ENDTAG: o->n), or -2 when
 * o has no such tag. */
long igl_object_tag_index(const struct igl_object *o, Tag t);

#endif
