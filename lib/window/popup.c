/* SPDX-License-Identifier: MIT */
/*
 * popup.c - a pop-up menu as the live window shows it while dopup runs:
 * where each open menu (the menu and the submenus rolled into) lies, the
 * item under the pointer, the item path the user chose, and drawing the
 * menus over a composed frame.
 *
 * The menus are drawn in the pop-up planes' four colours (PUP_CLEAR,
 * PUP_COLOR, PUP_BLACK, PUP_WHITE of the pop-up map), over what the
 * window shows and never into its framebuffer, so what the program reads
 * back stays its own drawing.  Each menu is a column of rows of font 0:
 * the title (if any) on top in white on black, then the items in black
 * on white, the one under the pointer highlighted in PUP_COLOR.  A menu
 * opens with the pointer in the middle of its top row (a submenu: of its
 * first item) and is moved to lie inside the window, where the live
 * display draws it.  Selecting is dopup(3G)'s: release over an item, or
 * roll off the side of an item with a submenu to open it (defpup(3G):
 * "rolled off to either side"); moving back into the menu closes the
 * submenu, and selections are made from the menu again.
 */
#include <stdlib.h>
#include <string.h>

#include "context.h"
#include "font.h"

/* Margins left (room for PUP_BOX / PUP_CHECK) and right (the submenu
 * arrow) of an item's label. */
enum { MARGIN = 16 };

struct igl_pup *igl_menu_find(struct igl_context *c, long id)
{
    if (id < 1 || id > c->menus.npups || !c->menus.pups[id - 1].in_use)
        return NULL;
    return &c->menus.pups[id - 1];
}

/* Rows in menu p: its title, then its items. */
static long rows_of(const struct igl_pup *p)
{
    return p->nitems + (p->title ? 1 : 0);
}

/* The item row r of p shows (0 = the title or, without one, item 1),
 * numbered as dopup numbers items; 0 for the title. */
static long item_at_row(const struct igl_pup *p, long r)
{
    return p->title ? r : r + 1;
}

/* A label's width in pixels, at most a screen's width beyond the widest
 * window (the rest could never be seen): no label overflows an int. */
static int text_width(const struct igl_font *f, const char *s)
{
    long w = 0;
    for (; s && *s && w < 2 * IGL_SCREEN_WIDTH; s++) {
        const struct igl_glyph *g = igl_font_glyph(f, (unsigned char)*s);
        if (g && g->xmove > 0)
            w += g->xmove;
    }
    return (int)w;
}

/* Places a level of w*h pixels with the pointer (px, py) in the middle
 * of row `row`, moved to lie inside the window (its top-left corner
 * first when it is bigger). */
static void place(struct igl_popup_level *l, int px, int py, long row,
                  int win_w, int win_h)
{
    l->x = px - l->w / 2;
    l->y = py - (l->h - (int)row * IGL_POPUP_ROW - IGL_POPUP_ROW / 2);
    if (l->x + l->w > win_w)
        l->x = win_w - l->w;
    if (l->x < 0)
        l->x = 0;
    if (l->y < 0)
        l->y = 0;
    if (l->y + l->h > win_h)
        l->y = win_h - l->h;
}

/* Opens menu id as the next level, placed at the pointer; 0 when it
 * cannot (no such menu, no rows, out of memory). */
static int open_level(struct igl_context *c, struct igl_popup *p, long id,
                      int px, int py)
{
    const struct igl_font *f = igl_font_find(c, 0);
    const struct igl_pup *m;
    struct igl_popup_level *l;
    int width = 0;
    m = igl_menu_find(c, id);
    if (!m || !f || rows_of(m) == 0)
        return 0;
    l = igl_grow(p->levels, &p->levels_cap, (size_t)p->nlevels + 1,
                 sizeof *l);
    if (!l)
        return 0;
    p->levels = l;
    l = &p->levels[p->nlevels];
    memset(l, 0, sizeof *l);
    l->menu = id;
    l->item = -1;
    width = text_width(f, m->title);
    for (long i = 0; i < m->nitems; i++) {
        int tw = text_width(f, m->items[i].label);
        width = tw > width ? tw : width;
    }
    l->w = width + 2 * MARGIN;
    /* Rows beyond what an int holds cannot be shown; such a menu is
     * clamped to the window by place() anyway. */
    l->h = rows_of(m) > p->win_h / IGL_POPUP_ROW + 1
           ? (p->win_h / IGL_POPUP_ROW + 1) * IGL_POPUP_ROW
           : (int)rows_of(m) * IGL_POPUP_ROW;
    place(l, px, py, m->title && p->nlevels > 0 ? 1 : 0, p->win_w, p->win_h);
    p->nlevels++;
    return 1;
}

int igl_popup_open(struct igl_context *c, struct igl_popup *p, long pup,
                   int px, int py, int win_w, int win_h)
{
    memset(p, 0, sizeof *p);
    p->win_w = win_w;
    p->win_h = win_h;
    return open_level(c, p, pup, px, py);
}

void igl_popup_free(struct igl_popup *p)
{
    free(p->levels);
    memset(p, 0, sizeof *p);
}

static int inside(const struct igl_popup_level *l, int x, int y)
{
    return x >= l->x && x < l->x + l->w && y >= l->y && y < l->y + l->h;
}

/* The row of l at height y (0 = top). */
static long row_at(const struct igl_popup_level *l, int y)
{
    return (l->y + l->h - 1 - y) / IGL_POPUP_ROW;
}

static const struct igl_pup *menu_of(struct igl_context *c,
                                     const struct igl_popup_level *l)
{
    return igl_menu_find(c, l->menu);
}

int igl_popup_track(struct igl_context *c, struct igl_popup *p, int x, int y)
{
    struct igl_popup_level *l;
    const struct igl_pup *m;
    long before = p->nlevels ? p->levels[p->nlevels - 1].item : -1;
    long nbefore = p->nlevels;
    /* The deepest open menu under the pointer takes it; the submenus
     * below that one close (defpup(3G): "otherwise submenu disappears
     * and selections are made from menu"). */
    for (long k = p->nlevels - 1; k >= 0; k--) {
        l = &p->levels[k];
        if (!inside(l, x, y))
            continue;
        p->nlevels = k + 1;
        m = menu_of(c, l);
        l->item = m ? item_at_row(m, row_at(l, y)) : -1;
        if (m && l->item > m->nitems)
            l->item = -1;
        return p->nlevels != nbefore || l->item != before;
    }
    if (!p->nlevels)
        return 0;
    l = &p->levels[p->nlevels - 1];
    m = menu_of(c, l);
    /* Off the side of the highlighted item: a submenu item opens its
     * submenu at the pointer; anything else leaves nothing chosen. */
    if (m && l->item >= 1 && l->item <= m->nitems &&
        (x < l->x || x >= l->x + l->w)) {
        const struct igl_pup_item *it = &m->items[l->item - 1];
        int top = l->y + l->h - 1 -
                  (int)(m->title ? l->item : l->item - 1) * IGL_POPUP_ROW;
        if (it->submenu && !(it->mode & PUP_GREY) && y <= top &&
            y > top - IGL_POPUP_ROW && p->nlevels <= 64 &&
            open_level(c, p, it->submenu, x, y)) {
            struct igl_popup_level *sub = &p->levels[p->nlevels - 1];
            const struct igl_pup *sm = menu_of(c, sub);
            sub->item = inside(sub, x, y) && sm
                        ? item_at_row(sm, row_at(sub, y)) : -1;
            return 1;
        }
    }
    l->item = -1;
    return l->item != before;
}

long igl_popup_path(struct igl_context *c, const struct igl_popup *p,
                    long *path)
{
    const struct igl_pup *m;
    if (!p->nlevels)
        return 0;
    for (long k = 0; k < p->nlevels; k++) {
        if (p->levels[k].item < 1)
            return 0;
        path[k] = p->levels[k].item;
    }
    /* Releasing over an item with a submenu, without rolling into it,
     * chooses nothing: the choice is the submenu's to make.  A greyed
     * item cannot be chosen. */
    m = menu_of(c, &p->levels[p->nlevels - 1]);
    if (!m || path[p->nlevels - 1] > m->nitems ||
        m->items[path[p->nlevels - 1] - 1].submenu ||
        (m->items[path[p->nlevels - 1] - 1].mode & PUP_GREY))
        return 0;
    return p->nlevels;
}

/* ---- drawing -------------------------------------------------------- */

struct canvas {
    uint32_t *px;
    int w, h;
};

static void dot(const struct canvas *cv, int x, int y, uint32_t rgba)
{
    if (x >= 0 && y >= 0 && x < cv->w && y < cv->h)
        cv->px[(size_t)y * (size_t)cv->w + (size_t)x] = rgba;
}

static void box(const struct canvas *cv, int x0, int y0, int w, int h,
                uint32_t rgba)
{
    for (int y = y0; y < y0 + h; y++)
        for (int x = x0; x < x0 + w; x++)
            dot(cv, x, y, rgba);
}

static uint32_t pup_colour(const struct igl_context *c, int index)
{
    const short *e = c->cmap.plane_map[IGL_PLANE_PUP][index];
    return 0xff000000u | (uint32_t)(e[2] & 0xff) << 16 |
           (uint32_t)(e[1] & 0xff) << 8 | (uint32_t)(e[0] & 0xff);
}

/* A label at (x, baseline y); a greyed one shows every other pixel, as
 * a stipple in the pop-up planes' two bits can. */
static void label(const struct canvas *cv, const struct igl_font *f,
                  const char *s, int x, int y, uint32_t rgba, int grey)
{
    for (; s && *s; s++) {
        const struct igl_glyph *g = igl_font_glyph(f, (unsigned char)*s);
        if (!g)
            continue;
        for (int j = 0; j < g->h; j++)
            for (int i = 0; i < g->w; i++) {
                int gx = x + g->xoff + i, gy = y + g->yoff + j;
                if (igl_glyph_bit(f, g, i, j) && (!grey || (gx + gy) % 2))
                    dot(cv, gx, gy, rgba);
            }
        x += g->xmove;
    }
}

static void draw_level(const struct igl_context *c, const struct canvas *cv,
                       const struct igl_font *f,
                       const struct igl_popup_level *l,
                       const struct igl_pup *m)
{
    uint32_t black = pup_colour(c, PUP_BLACK);
    uint32_t white = pup_colour(c, PUP_WHITE);
    uint32_t high = pup_colour(c, PUP_COLOR);
    int pad = (IGL_POPUP_ROW - f->height) / 2 + f->descender;
    long rows = l->h / IGL_POPUP_ROW;
    box(cv, l->x, l->y, l->w, l->h, white);
    for (long r = 0; r < rows; r++) {
        long item = item_at_row(m, r);
        int top = l->y + l->h - (int)r * IGL_POPUP_ROW;   /* exclusive */
        int bottom = top - IGL_POPUP_ROW;
        if (item == 0) {
            box(cv, l->x, bottom, l->w, IGL_POPUP_ROW, black);
            label(cv, f, m->title, l->x + MARGIN, bottom + pad, white, 0);
            continue;
        }
        if (item > m->nitems)
            break;
        const struct igl_pup_item *it = &m->items[item - 1];
        int grey = (it->mode & PUP_GREY) != 0;
        uint32_t ink = black;
        if (item == l->item && !grey) {
            box(cv, l->x, bottom, l->w, IGL_POPUP_ROW, high);
            ink = white;
        }
        label(cv, f, it->label, l->x + MARGIN, bottom + pad, ink, grey);
        if (it->mode & (PUP_BOX | PUP_CHECK)) {
            int s = IGL_POPUP_ROW / 2, bx = l->x + 4, by = bottom + s / 2;
            box(cv, bx, by, s, s, ink);
            if (!(it->mode & PUP_CHECK))
                box(cv, bx + 1, by + 1, s - 2, s - 2,
                    item == l->item && !grey ? high : white);
        }
        if (it->submenu)                /* an arrow pointing right */
            for (int i = 0; i < 6; i++)
                box(cv, l->x + l->w - MARGIN + 4 + i,
                    bottom + IGL_POPUP_ROW / 2 - (5 - i), 1,
                    2 * (5 - i) + 1, ink);
        if (it->line_after)
            box(cv, l->x, bottom, l->w, 1, black);
    }
    /* the border */
    box(cv, l->x, l->y, l->w, 1, black);
    box(cv, l->x, l->y + l->h - 1, l->w, 1, black);
    box(cv, l->x, l->y, 1, l->h, black);
    box(cv, l->x + l->w - 1, l->y, 1, l->h, black);
}

void igl_popup_draw(struct igl_context *c, const struct igl_popup *p,
                    uint32_t *rgba, int w, int h)
{
    const struct igl_font *f = igl_font_find(c, 0);
    struct canvas cv = { rgba, w, h };
    if (!f)
        return;
    for (long k = 0; k < p->nlevels; k++) {
        const struct igl_pup *m = menu_of(c, &p->levels[k]);
        if (m)
            draw_level(c, &cv, f, &p->levels[k], m);
    }
}
