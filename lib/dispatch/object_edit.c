/* SPDX-License-Identifier: MIT */
/*
 * object_edit.c - editing display lists in place: editobj, tags and the
 * positioning calls objinsert, objdelete and objreplace (editobj(3G) and
 * its neighbours, GL2 manual; Programming Guide section 8.3).
 *
 * An object is an array of records (object.c); the open object's editing
 * point (o->at) says where the next recorded call goes.  A tag is a
 * record of its own, so inserting, deleting or replacing around it never
 * moves it off the call it marks.
 */
#include "object.h"

#include <string.h>

#include "context.h"

/* The object open for editing, or NULL after one warning naming call.
 * An open object that is also being replayed (a warning handler opened it
 * mid-callobj) is refused: editing it would free or move the records the
 * replay is walking (the re-entry rule, docs/design.md). */
static struct igl_object *open_object(struct igl_context *c, const char *call)
{
    if (!c->objects.recording) {
        igl_warn(c, call, "no object is open for editing (ignored)");
        return NULL;
    }
    if (c->objects.recording->calling) {
        igl_warn(c, call, "object %ld is being called (ignored)",
                 c->objects.recording->id);
        return NULL;
    }
    return c->objects.recording;
}

/* The index of tag t in o, or -2 after one warning naming call. */
static long tag_or_warn(struct igl_context *c, struct igl_object *o,
                        const char *call, Tag t)
{
    long i = igl_object_tag_index(o, t);
    if (i == -2)
        igl_warn(c, call, "tag %ld does not exist in object %ld (ignored)",
                 t, o->id);
    return i;
}

void editobj(Object id)
{
    struct igl_context *c = igl_context();
    struct igl_object *o = igl_object_find(c, id);
    if (!o) {
        /* editobj(3G): an undefined object is an error. */
        igl_warn(c, "editobj", "object %ld does not exist (ignored)", id);
        return;
    }
    if (o->calling) {
        igl_warn(c, "editobj", "object %ld is being called (ignored)", id);
        return;
    }
    Object closed = c->objects.recording && c->objects.recording != o ? c->objects.recording->id
                                                      : 0;
    /* The editing pointer starts at the end of the object. */
    o->at = o->n;
    o->replacing = 0;
    c->objects.recording = o;
    /* Warned after the change: o may move if the handler makes objects. */
    if (closed)
        igl_warn(c, "editobj", "object %ld is still open; closing it first",
                 closed);
}

/* Whether t may name a new tag of o; warns naming call when not. */
static int tag_is_new(struct igl_context *c, struct igl_object *o,
                      const char *call, Tag t)
{
    if (t == STARTTAG || t == ENDTAG) {
        igl_warn(c, call, "STARTTAG and ENDTAG are predefined (ignored)");
        return 0;
    }
    if (igl_object_tag_index(o, t) != -2) {
        igl_warn(c, call, "tag %ld already exists in object %ld (ignored)",
                 t, o->id);
        return 0;
    }
    return 1;
}

/* Records tag t in o before record at; the editing point keeps its call. */
static void insert_tag(struct igl_context *c, struct igl_object *o, Tag t,
                       long at)
{
    struct igl_op op;
    long editing = o->at;
    int replacing = o->replacing;
    memset(&op, 0, sizeof op);
    op.code = IGL_OP_TAG;
    op.nargs = 1;
    op.a[0].i = t;
    /* A tag is inserted, never written over another call. */
    o->replacing = 0;
    o->at = at;
    igl_object_record(c, &op);
    o->replacing = replacing;
    if (o->at == at + 1)                /* recorded */
        o->at = editing + (at <= editing);
    else
        o->at = editing;
}

void maketag(Tag t)
{
    struct igl_context *c = igl_context();
    struct igl_object *o = open_object(c, "maketag");
    if (!o)
        return;
    if (!tag_is_new(c, o, "maketag", t))
        return;
    insert_tag(c, o, t, o->at);
}

/* newtag(3G): "creates a new tag offset positions beyond oldtag", a
 * position being a call of the object (tags themselves are no calls);
 * offset 0 puts it right after oldtag.  The editing point stays on the
 * call it was on. */
void newtag(Tag newtag, Tag oldtag, Offset offset)
{
    struct igl_context *c = igl_context();
    struct igl_object *o = open_object(c, "newtag");
    long i, at;
    if (!o || !tag_is_new(c, o, "newtag", newtag))
        return;
    i = tag_or_warn(c, o, "newtag", oldtag);
    if (i == -2)
        return;
    if (offset < 0) {
        igl_warn(c, "newtag", "negative offset %ld (ignored)", offset);
        return;
    }
    at = i >= o->n ? o->n : i + 1;
    for (long left = offset; left > 0; at++) {
        if (at >= o->n) {
            igl_warn(c, "newtag", "offset %ld runs past the end of object "
                     "%ld (ignored)", offset, o->id);
            return;
        }
        left -= o->recs[at].op.code != IGL_OP_TAG;
    }
    insert_tag(c, o, newtag, at);
}

Tag gentag(void)
{
    struct igl_context *c = igl_context();
    /* gentag(3G): a tag unique within the open object. */
    do {
        if (c->route.next_gentag <= 0 || c->route.next_gentag >= 0x7fffffffL)
            c->route.next_gentag = 1;
        else
            c->route.next_gentag++;
    } while (c->objects.recording &&
             igl_object_tag_index(c->objects.recording, c->route.next_gentag) != -2);
    return c->route.next_gentag;
}

Boolean istag(Tag t)
{
    struct igl_context *c = igl_context();
    if (!c->objects.recording || t == STARTTAG || t == ENDTAG)
        return c->objects.recording != NULL && (t == STARTTAG || t == ENDTAG);
    return igl_object_tag_index(c->objects.recording, t) >= 0;
}

/* Removes records [from, to) of o, keeping the editing point on the same
 * call. */
static void remove_records(struct igl_object *o, long from, long to)
{
    if (to <= from)
        return;
    igl_object_free_records(o, from, to);
    memmove(&o->recs[from], &o->recs[to],
            sizeof *o->recs * (size_t)(o->n - to));
    o->n -= to - from;
    if (o->at >= to)
        o->at -= to - from;
    else if (o->at > from)
        o->at = from;
}

void deltag(Tag t)
{
    struct igl_context *c = igl_context();
    struct igl_object *o = open_object(c, "deltag");
    long i;
    if (!o)
        return;
    if (t == STARTTAG || t == ENDTAG) {
        igl_warn(c, "deltag", "STARTTAG and ENDTAG cannot be deleted "
                 "(ignored)");
        return;
    }
    i = tag_or_warn(c, o, "deltag", t);
    if (i >= 0)
        remove_records(o, i, i + 1);
}

void objinsert(Tag t)
{
    struct igl_context *c = igl_context();
    struct igl_object *o = open_object(c, "objinsert");
    long i;
    if (!o)
        return;
    i = tag_or_warn(c, o, "objinsert", t);
    if (i == -2)
        return;
    /* New calls go right after the tag (ENDTAG: at the end). */
    o->at = i >= o->n ? o->n : i + 1;
    o->replacing = 0;
}

void objdelete(Tag tag1, Tag tag2)
{
    struct igl_context *c = igl_context();
    struct igl_object *o = open_object(c, "objdelete");
    long i1, i2;
    if (!o)
        return;
    /* Both tags are looked up before either can warn: a warning handler
     * may make objects and move the table o points into. */
    i1 = igl_object_tag_index(o, tag1);
    i2 = igl_object_tag_index(o, tag2);
    if (i1 == -2 || i2 == -2) {
        igl_warn(c, "objdelete", "tag %ld does not exist in object %ld "
                 "(ignored)", i1 == -2 ? tag1 : tag2, o->id);
        return;
    }
    if (i2 < i1) {
        igl_warn(c, "objdelete", "tag %ld comes after tag %ld (ignored)",
                 tag1, tag2);
        return;
    }
    /* objdelete(3G): what lies between the tags goes, tags included;
     * the two tags stay, and the pointer moves to the end. */
    remove_records(o, i1 + 1, i2 > o->n ? o->n : i2);
    o->at = o->n;
    o->replacing = 0;
}

void objreplace(Tag t)
{
    struct igl_context *c = igl_context();
    struct igl_object *o = open_object(c, "objreplace");
    long i;
    if (!o)
        return;
    i = tag_or_warn(c, o, "objreplace", t);
    if (i == -2)
        return;
    o->at = i >= o->n ? o->n : i + 1;
    o->replacing = 1;
}
