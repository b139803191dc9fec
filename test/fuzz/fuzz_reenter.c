/* SPDX-License-Identifier: MIT */
/*
 * fuzz_reenter.c - the re-entry rule (docs/design.md, "Re-entry") under
 * fire: the API target's decoder (fuzz_api.c, built here a second time),
 * with a warning handler that decodes up to three more calls from the
 * same input whenever the library warns, nested up to four deep.  So a
 * call that warns halfway through an edit sees windows closed, objects
 * made, deleted, edited or compacted, and matrices and buffers changed
 * under it.  The library reports each kind of warning once; every input
 * starts with none reported, so each input can provoke every handler.
 */
#include "warn.h"

struct input;
static void reenter_setup(struct input *in);
#define FUZZ_API_SETUP(in) reenter_setup(in)

#include "fuzz_api.c"

enum { MAX_REENTRY = 4 };

static int reentry_depth;

static void call_back(const char *msg, void *user)
{
    struct input *in = user;
    int calls;

    (void)msg;
    if (reentry_depth >= MAX_REENTRY)
        return;
    reentry_depth++;
    calls = byte(in) & 3;
    for (int i = 0; i < calls; i++)
        call(in);
    reentry_depth--;
}

static void reenter_setup(struct input *in)
{
    igl_warnings_forget_all();
    irisgl_set_warning_handler(call_back, in);
}
