/* SPDX-License-Identifier: MIT */
/*
 * menu.h - popup menus (menu.c): the menus defpup, newpup and addtopup
 * build, as the context holds them.
 */
#ifndef IGL_MENU_H
#define IGL_MENU_H

#include <stddef.h>
#include <stdint.h>

/* A menu or item function (%F, %f): called with the item's value, its
 * result is what dopup returns.  Period code declares these returning
 * int or long; they are called as returning int (the low 32 bits a long
 * function leaves are the same value) and given a long, which an int
 * parameter reads correctly. */
typedef int (*igl_pup_fn)(long value);

struct igl_pup_item {
    char *label;
    long value;                 /* %x number, else the item's position */
    long submenu;               /* %m: the menu it rolls into, else 0 */
    igl_pup_fn fn;              /* %f */
    int bypass_menu_fn;         /* %n: the %F function is not applied */
    int line_after;             /* %l */
    unsigned long mode;         /* setpup: PUP_GREY, PUP_BOX, PUP_CHECK */
};

struct igl_pup {
    int in_use;
    char *title;                /* %t */
    igl_pup_fn menu_fn;         /* %F */
    struct igl_pup_item *items;
    long nitems;
    size_t items_cap;
};

struct igl_menus {
    struct igl_pup *pups;       /* menu id n is pups[n - 1] */
    long npups;
    size_t pups_cap;
    int depth;                  /* dopup nesting (submenus, callbacks) */
};

/* ---- a menu shown in the live window (popup.c) --------------------- */

/* Pixels of one row of a shown menu (font 0 is 15 high). */
#define IGL_POPUP_ROW 20

/* One open menu: the menu and each submenu rolled into. */
struct igl_popup_level {
    long menu;                  /* its id */
    int x, y, w, h;             /* in window pixels, y up, (x, y) lower left */
    long item;                  /* under the pointer: 0 title, -1 none */
};

struct igl_popup {
    struct igl_popup_level *levels;     /* outermost first */
    long nlevels;
    size_t levels_cap;
    int win_w, win_h;           /* the window the menus lie in */
};

struct igl_context;

/* Menu id, or NULL when there is none by that id (never made, or freed
 * by freepup): the one lookup of menu.c's calls, the shown menus' and
 * the tests'. */
struct igl_pup *igl_menu_find(struct igl_context *c, long id);

/* Opens menu pup with the pointer (px, py) in the middle of its top row,
 * inside a win_w x win_h window; 0 when it has nothing to show. */
int igl_popup_open(struct igl_context *c, struct igl_popup *p, long pup,
                   int px, int py, int win_w, int win_h);

/* The pointer moved to (x, y): highlights the item under it, opens the
 * submenu of the item it rolled off the side of, closes the submenus
 * it left; returns whether what is shown changed. */
int igl_popup_track(struct igl_context *c, struct igl_popup *p, int x, int y);

/* The item path chosen by releasing the button now, outermost first, in
 * path[0 .. nlevels); its length, or 0 when nothing is chosen. */
long igl_popup_path(struct igl_context *c, const struct igl_popup *p,
                    long *path);

/* Draws the open menus over rgba (w x h, rows bottom first, 0xAABBGGRR). */
void igl_popup_draw(struct igl_context *c, const struct igl_popup *p,
                    uint32_t *rgba, int w, int h);

void igl_popup_free(struct igl_popup *p);

#endif
