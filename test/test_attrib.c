/* SPDX-License-Identifier: MIT */
/*
 * test_attrib.c - pushattributes(3G)/popattributes: every attribute the
 * page lists that the library keeps (colour index, RGB colour,
 * frontbuffer, backbuffer, linewidth, raster font, writemask, RGB
 * writemask, line style, lsrepeat and pattern) comes back after a pop; state the page
 * does not list (shade model, z-buffer, matrices) is not saved; the
 * stack is ATTRIBSTACKDEPTH (10) deep, a push on a full stack is ignored
 * and an unbalanced pop changes nothing, each with one warning naming
 * the call; pushes and pops are recorded in objects.
 */
#include "glfix.h"
#include "harness.h"

#include <string.h>

static long cmap_window(void)
{
    long gid;
    prefsize(16, 16);
    gid = winopen("attrib");
    cmode();
    gconfig();
    return gid;
}

static void listed_attributes_come_back(void)
{
    static const Fontchar chars[2] = { { 0, 0, 0, 0, 0, 0 },
                                       { 0, 0, 0, 0, 0, 5 } };
    static const unsigned short raster[1] = { 0 };
    short r, g, b;
    long gid = fx_open(16, 16, 1);
    defrasterfont(2, 8, 2, chars, 1, raster);
    RGBcolor(10, 20, 30);
    linewidth(3);
    frontbuffer(TRUE);
    backbuffer(FALSE);
    font(2);
    shademodel(GOURAUD);
    pushattributes();
    RGBcolor(200, 100, 50);
    linewidth(1);
    frontbuffer(FALSE);
    backbuffer(TRUE);
    font(0);
    shademodel(FLAT);
    popattributes();
    gRGBcolor(&r, &g, &b);
    CHECK(r == 10 && g == 20 && b == 30, "RGB colour %d %d %d", r, g, b);
    CHECK(getlwidth() == 3, "linewidth %ld", getlwidth());
    CHECK(getbuffer() == 2, "getbuffer %ld, want FRNTBUFFER only", getbuffer());
    CHECK(getfont() == 2, "font %ld", getfont());
    /* Not in the page's list: stays as set after the push. */
    CHECK(getsm() == FLAT, "shademodel restored (%ld), it is not listed",
          getsm());
    {
        short mr, mg, mb;
        static const unsigned short pat[16] = { 0xaaaa };
        deflinestyle(3, 0xf0f0);
        defpattern(4, 16, pat);
        RGBwritemask(0xf0, 0x0f, 0xff);
        setlinestyle(3);
        lsrepeat(2);
        setpattern(4);
        pushattributes();
        RGBwritemask(0xff, 0xff, 0xff);
        setlinestyle(0);
        lsrepeat(1);
        setpattern(0);
        popattributes();
        gRGBmask(&mr, &mg, &mb);
        CHECK(mr == 0xf0 && mg == 0x0f && mb == 0xff, "RGB writemask %x %x %x",
              mr, mg, mb);
        CHECK(getlstyle() == 3, "linestyle %ld", getlstyle());
        CHECK(getlsrepeat() == 2, "lsrepeat %ld", getlsrepeat());
        CHECK(getpattern() == 4, "pattern %ld", getpattern());
    }
    winclose(gid);
    gid = cmap_window();
    color(5);
    writemask(0x0f0);
    pushattributes();
    color(9);
    writemask(0xfff);
    popattributes();
    CHECK(getcolor() == 5, "colour index %ld", getcolor());
    CHECK(getwritemask() == 0x0f0, "writemask %lx", getwritemask());
    winclose(gid);
}

static void stack_depth_and_unbalanced_pops(void)
{
    long gid = fx_open(8, 8, 0);
    fx_warn_begin();
    for (int i = 1; i <= ATTRIBSTACKDEPTH + 1; i++) {
        linewidth((short)i);
        pushattributes();
    }
    CHECK(fx_warn_find("pushattributes: attribute stack full") == 1,
          "overflow warned %d times", fx_warn_find("pushattributes"));
    linewidth(99);
    /* Ten levels hold linewidths 1..10; the 11th push was ignored. */
    for (int i = ATTRIBSTACKDEPTH; i >= 1; i--) {
        popattributes();
        CHECK(getlwidth() == i, "pop %d: linewidth %ld", i, getlwidth());
    }
    popattributes();
    CHECK(getlwidth() == 1, "unbalanced pop changed linewidth to %ld",
          getlwidth());
    CHECK(fx_warn_find("popattributes: attribute stack empty") == 1,
          "unbalanced pop did not warn");
    fx_warn_end();
    winclose(gid);
}

static void attributes_recorded_in_objects(void)
{
    long gid = fx_open(8, 8, 0);
    linewidth(2);
    makeobj(12);
    pushattributes();
    linewidth(5);
    popattributes();
    closeobj();
    CHECK(getlwidth() == 2, "makeobj executed linewidth");
    linewidth(4);
    callobj(12);
    CHECK(getlwidth() == 4, "callobj: push/pop did not restore (%ld)",
          getlwidth());
    delobj(12);
    winclose(gid);
}

int main(void)
{
    TEST_RUN(listed_attributes_come_back);
    TEST_RUN(stack_depth_and_unbalanced_pops);
    TEST_RUN(attributes_recorded_in_objects);
    return test_finish();
}
