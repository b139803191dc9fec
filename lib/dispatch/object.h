/* SPDX-License-Identifier: MIT */
/*
 * object.h - display lists: the objects' storage (object.c), the one
 * member of the context that holds them (struct igl_objects), and the
 * compiled form callobj replays (ops.c).  Recording appends ops between
 * makeobj (or editobj) and closeobj; editing (object_edit.c) inserts and
 * removes records at tags.
 *
 * This header includes nothing of the library but op.h, so the context
 * can embed struct igl_objects.
 */
#ifndef IGL_OBJECT_H
#define IGL_OBJECT_H

#include <stddef.h>

#include "irisgl.h"
#include "op.h"

struct igl_context;

/* A recorded op and the payload it owns. */
struct igl_record {
    struct igl_op op;
};

/* One call of a run of a compiled object (below), decoded: the calls
 * the vertex path makes most, packed small (32 bytes against an op's
 * 88) and replayed by a switch calling the handler directly. */
enum igl_packed_kind { IGL_PACKED_BEGIN, IGL_PACKED_END, IGL_PACKED_VERTEX,
                       IGL_PACKED_NORMAL, IGL_PACKED_COLOR };

struct igl_packed_call {
    float v[4];                 /* VERTEX x y z w, NORMAL x y z, COLOR rgba */
    int kind;                   /* enum igl_packed_kind */
    long arg;                   /* BEGIN/END: the primitive; COLOR: the call */
};

/* A step of a compiled object: record rec executed as it was recorded
 * (ncalls == 0), or ncalls packed calls from calls[first]. */
struct igl_compiled_step {
    long rec;
    long first, ncalls;
};

/* What callobj replays: the records in order, their runs of begin, end,
 * vertex, normal and colour calls packed.  Built once the object has
 * been called a few times since it last changed (until then callobj
 * replays the records); any change to its records frees it. */
struct igl_compiled {
    struct igl_compiled_step *steps;
    long nsteps;
    struct igl_packed_call *calls;
    long ncalls;
};

struct igl_object {
    Object id;
    struct igl_record *recs;    /* recorded calls, in order */
    long n;
    size_t cap;
    long at;                    /* editing: records go in before this one */
    int replacing;              /* objreplace: new records overwrite */
    int calling;                /* being replayed by callobj */
    struct igl_compiled *compiled;      /* or NULL (see below) */
    int called_since_change;    /* callobjs since the records changed, up
                                   to the count that compiles (object.c) */
};

/* Every object of the process (IRIS GL's objects are not per window). */
struct igl_objects {
    struct igl_object *list;
    long n;
    size_t cap;
    struct igl_object *recording;       /* object open in makeobj */
    Object next_genobj;                 /* genobj's running counter */
    int replay_depth;                   /* callobj nesting */
    int replay_abandoned;               /* unwinding a runaway callobj */
};

/* Appends op to the object being recorded, at its editing point. */
void igl_object_record(struct igl_context *c, const struct igl_op *op);

/* The object named id, or NULL. */
struct igl_object *igl_object_find(struct igl_context *c, Object id);

/* A new, empty object named id at the end of the table (which may move:
 * the open object's pointer follows it), or NULL without memory. */
struct igl_object *igl_object_add(struct igl_context *c, Object id);

/* Frees o and takes it out of the table (the open object's pointer
 * follows the objects that move down). */
void igl_object_remove(struct igl_context *c, struct igl_object *o);

/* Frees the payloads of records [from, to) of o (and o's compiled form:
 * the records are about to change). */
void igl_object_free_records(struct igl_object *o, long from, long to);

/* Index of tag t's record in o (STARTTAG: -1, ENDTAG: o->n), or -2 when
 * o has no such tag. */
long igl_object_tag_index(const struct igl_object *o, Tag t);

/* o's compiled form for this callobj, built now when o has been called
 * often enough since it last changed; NULL before that, or when there
 * was no memory for it: the records are replayed instead. */
const struct igl_compiled *igl_object_compiled(struct igl_object *o);

#endif
