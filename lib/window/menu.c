/* SPDX-License-Identifier: MIT */
/*
 * menu.c - popup menus: newpup, defpup, addtopup, setpup, dopup, freepup.
 *
 * A menu is a title and a list of items built from defpup(3G)'s item
 * syntax: "label %t" is the title, %F names a function applied to every
 * choice, %f an item's own function, %m the submenu an item rolls into,
 * %x# the number an item returns, %n an item whose value bypasses %F,
 * %l a line under the item; items are separated by '|', and each %F,
 * %f and %m takes the next argument.  The choice dopup returns is the
 * next "menu" line of the event script; without one, in a window shown
 * live, what the user picks with the mouse (display_sdl.c, popup.c);
 * headless, -1 (no selection).
 */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"
#include "display.h"
#include "fortran.h"

/* Functions are passed through the variable arguments as the program's
 * own function pointers; this is the type they are read back as. */
typedef void (*any_fn)(void);

/* Where the arguments of %F, %f and %m come from: C's variable arguments
 * (defpup, addtopup), or the one INTEGER FORTRAN's addtop passes
 * (addtopup(3G): "args is a single argument").  That INTEGER can be a
 * submenu but never a function the library could call, and there is no
 * second one; what cannot be honoured is counted and warned about once
 * the item is in place. */
struct item_args {
    va_list *ap;                /* NULL: FORTRAN's one INTEGER */
    long fortran_arg;
    int fortran_taken;          /* the INTEGER went to an earlier %m */
    int refused_fn;             /* %f or %F given to FORTRAN's addtop */
    int missing;                /* a directive after the one INTEGER */
};

static any_fn take_fn(struct item_args *a)
{
    if (a->ap)
        return va_arg(*a->ap, any_fn);
    a->refused_fn = 1;
    a->fortran_taken = 1;       /* consumed, so a later %m does not get it */
    return NULL;
}

static long take_long(struct item_args *a)
{
    if (a->ap)
        return va_arg(*a->ap, long);
    if (a->fortran_taken) {
        a->missing = 1;
        return 0;
    }
    a->fortran_taken = 1;
    return a->fortran_arg;
}

static struct igl_pup *pup_for(struct igl_context *c, long id,
                               const char *call)
{
    struct igl_pup *p = igl_menu_find(c, id);
    if (!p)
        igl_warn(c, call, "no menu %ld (ignored)", id);
    return p;
}

long newpup(void)
{
    struct igl_context *c = igl_context();
    struct igl_menus *m = &c->menus;
    long i;
    /* A freed menu's number is given out again, as window ids are. */
    for (i = 0; i < m->npups && m->pups[i].in_use; i++)
        ;
    if (i == m->npups) {
        void *grown = igl_grow(m->pups, &m->pups_cap, (size_t)i + 1,
                               sizeof *m->pups);
        if (!grown) {
            igl_warn(c, "newpup", "out of memory");
            return -1;
        }
        m->pups = grown;
        m->npups++;
    }
    memset(&m->pups[i], 0, sizeof m->pups[i]);
    m->pups[i].in_use = 1;
    return i + 1;
}

/* The label of one item: its text without the %-directives, trimmed. */
static char *label_of(const char *s, size_t n)
{
    char *out = malloc(n + 1), *o = out;
    if (!out)
        return NULL;
    for (size_t i = 0; i < n; i++) {
        if (s[i] == '%' && i + 1 < n) {
            i++;
            if (s[i] == 'x')
                while (i + 1 < n && (s[i + 1] == '-' ||
                                     (s[i + 1] >= '0' && s[i + 1] <= '9')))
                    i++;
            continue;
        }
        *o++ = s[i];
    }
    *o = 0;
    while (o > out && (o[-1] == ' ' || o[-1] == '\t'))
        *--o = 0;
    o = out;
    while (*o == ' ' || *o == '\t')
        o++;
    memmove(out, o, strlen(o) + 1);
    return out;
}

/* Parses one item s[0..n) of menu p, taking its arguments from ap; an
 * item with bad syntax is skipped with a warning (its arguments are still
 * taken, so the items after it get theirs). */
static void add_item(struct igl_context *c, const char *call,
                     struct igl_pup *p, const char *s, size_t n,
                     struct item_args *ap)
{
    struct igl_pup_item it, *items;
    int title = 0, bad = 0, has_x = 0;
    char what = 0;
    memset(&it, 0, sizeof it);
    for (size_t i = 0; i < n; i++) {
        if (s[i] != '%')
            continue;
        if (++i >= n) {
            bad = bad ? bad : '%';
            what = bad == '%' ? ' ' : what;
            break;
        }
        switch (s[i]) {
        case 't': title = 1; break;
        case 'F': {
            any_fn fn = take_fn(ap);
            if (fn || ap->ap)
                p->menu_fn = (igl_pup_fn)fn;
            break;
        }
        case 'f': it.fn = (igl_pup_fn)take_fn(ap); break;
        case 'm':
            /* GL2 code keeps menu ids in ints: only the low 32 bits of
             * the argument's slot are the id then. */
            it.submenu = (int)take_long(ap);
            break;
        case 'n': it.bypass_menu_fn = 1; break;
        case 'l': it.line_after = 1; break;
        case 'x': {
            char *end;
            it.value = strtol(s + i + 1, &end, 10);
            if (end == s + i + 1)
                bad = bad ? bad : 'x';
            has_x = 1;
            break;
        }
        default: bad = bad ? bad : s[i]; what = s[i]; break;
        }
    }
    if (bad) {
        if (bad == 'x')
            igl_warn(c, call, "menu item '%.*s': %%x needs a number (item "
                     "skipped)", (int)n, s);
        else
            igl_warn(c, call, "menu item '%.*s': unknown %%%c (item skipped)",
                     (int)n, s, what ? what : ' ');
        return;
    }
    if (title) {
        free(p->title);
        p->title = label_of(s, n);
        return;
    }
    if (!(it.label = label_of(s, n)) ||
        !(items = igl_grow(p->items, &p->items_cap, (size_t)p->nitems + 1,
                           sizeof *items))) {
        free(it.label);
        igl_warn(c, call, "out of memory (item skipped)");
        return;
    }
    p->items = items;
    if (!it.label[0] && !it.fn && !it.submenu && !has_x) {
        /* Nothing to show or choose: "|" twice, or a piece that only
         * names the menu function (%F). */
        if (!memchr(s, '%', n))
            igl_warn(c, call, "empty menu item (skipped)");
        free(it.label);
        return;
    }
    /* defpup(3G): an item without %x returns its position. */
    if (!has_x)
        it.value = p->nitems + 1;
    p->items[p->nitems++] = it;
}

/* Adds the items of str to menu id.  A warning about one item may run a
 * handler that frees or makes menus, moving the table (the re-entry rule,
 * docs/design.md): the menu is looked up again before each item, and the
 * adding stops if it is gone. */
static void add_items(struct igl_context *c, const char *call, long id,
                      const char *str, struct item_args *ap)
{
    if (!pup_for(c, id, call))
        return;
    if (!str) {
        igl_warn(c, call, "no menu string (ignored)");
        return;
    }
    for (const char *s = str;;) {
        const char *bar = strchr(s, '|');
        size_t n = bar ? (size_t)(bar - s) : strlen(s);
        struct igl_pup *p = igl_menu_find(c, id);
        if (!p)
            return;
        add_item(c, call, p, s, n, ap);
        if (!bar)
            break;
        s = bar + 1;
    }
}

long defpup(String str, ...)
{
    struct igl_context *c = igl_context();
    long id = newpup();
    va_list ap;
    if (id < 0)
        return -1;
    struct item_args args = {.ap = &ap};
    va_start(ap, str);
    add_items(c, "defpup", id, str, &args);
    va_end(ap);
    return id;
}

void addtopup(long pup, String str, ...)
{
    va_list ap;
    struct item_args args = {.ap = &ap};
    va_start(ap, str);
    add_items(igl_context(), "addtopup", pup, str, &args);
    va_end(ap);
}

void igl_fortran_addtopup(long pup, const char *str, long arg)
{
    struct igl_context *c = igl_context();
    struct item_args args = {.fortran_arg = arg};
    add_items(c, "addtop", pup, str, &args);
    if (args.refused_fn)
        igl_warn(c, "addtop", "%%f and %%F need a C function, which "
                 "FORTRAN's INTEGER argument cannot pass (the item has no "
                 "function)");
    if (args.missing)
        igl_warn(c, "addtop", "more than one %%m or %%f: addtop passes one "
                 "argument (the others are ignored)");
}

void setpup(long pup, long entry, unsigned long mode)
{
    struct igl_context *c = igl_context();
    struct igl_pup *p = pup_for(c, pup, "setpup");
    if (!p)
        return;
    if (entry < 1 || entry > p->nitems) {
        igl_warn(c, "setpup", "menu %ld has no entry %ld (ignored)", pup,
                 entry);
        return;
    }
    p->items[entry - 1].mode = mode;
}

static void free_items(struct igl_pup *p)
{
    for (long i = 0; i < p->nitems; i++)
        free(p->items[i].label);
    free(p->items);
    free(p->title);
}

void freepup(long pup)
{
    struct igl_context *c = igl_context();
    struct igl_pup *p = pup_for(c, pup, "freepup");
    if (!p)
        return;
    free_items(p);
    memset(p, 0, sizeof *p);
}

/* What choosing path[0..n) in menu id returns (defpup(3G)): a submenu's
 * choice, an item function's result or the item's value, then passed
 * through the menu function; -1 when nothing selectable was chosen. */
static long choose(struct igl_context *c, long id, const long *path, long n)
{
    struct igl_pup *p = pup_for(c, id, "dopup");
    struct igl_pup_item it;
    igl_pup_fn menu_fn;
    long v;
    if (!p || n < 1)
        return -1;
    if (path[0] > p->nitems) {
        igl_warn(c, "dopup", "the script chose item %ld of menu %ld, which "
                 "has %ld (no selection)", path[0], id, p->nitems);
        return -1;
    }
    /* A copy: functions may redefine menus, moving p and its items. */
    it = p->items[path[0] - 1];
    if (it.mode & PUP_GREY)
        return -1;                      /* a greyed item cannot be chosen */
    menu_fn = p->menu_fn;
    if (it.submenu) {
        if (c->menus.depth > 64) {
            igl_warn(c, "dopup", "submenus nested too deeply (no selection)");
            return -1;
        }
        c->menus.depth++;
        v = choose(c, it.submenu, path + 1, n - 1);
        c->menus.depth--;
        if (v == -1)
            return -1;
    } else if (it.fn) {
        v = it.fn(it.value);
    } else {
        v = it.value;
    }
    if (menu_fn && !it.bypass_menu_fn)
        v = menu_fn(v);
    return v;
}

long dopup(long pup)
{
    struct igl_context *c = igl_context();
    const struct igl_script_event *ev;
    long *path, n, v;
    if (!pup_for(c, pup, "dopup"))
        return -1;
    /* The script decides when it has a choice left, so a scripted run
     * is repeatable with the window shown too. */
    if ((ev = igl_events_next_menu(c)))
        return choose(c, pup, ev->path, ev->npath);
    n = igl_display_menu(c, pup, &path);
    v = n > 0 ? choose(c, pup, path, n) : -1;
    free(path);
    return v;
}
