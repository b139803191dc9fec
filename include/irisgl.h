/* SPDX-License-Identifier: MIT */
/*
 * irisgl.h - the public interface of libirisgl.
 *
 * libirisgl is a software emulation of the SGI IRIS-4D/70G graphics
 * pipeline behind the IRIS GL C API.  This header is the only door into
 * the library: it declares the IRIS GL types, tokens and calls with the
 * names, types and token values of SGI's <gl/gl.h> and <gl/device.h>, and
 * the few extensions the library adds (all prefixed irisgl_, a prefix no
 * IRIS GL name uses).
 *
 * `long` is kept wherever SGI used it, so period code that declares pixel
 * buffers as unsigned long[] still compiles; on LP64 machines each such
 * element holds one 32-bit pixel in its low 32 bits.
 */
#ifndef IRISGL_H
#define IRISGL_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__) && !defined(IRISGL_STATIC_ONLY)
#define IRISGL_API __attribute__((visibility("default")))
#else
#define IRISGL_API
#endif

/* ------------------------------------------------------------------ */
/* Version and name clashes                                            */
/* ------------------------------------------------------------------ */

/* The release this header belongs to; irisgl_version() (declared with
 * the extensions) says which release the linked library is. */
#define IRISGL_VERSION_MAJOR 0
#define IRISGL_VERSION_MINOR 1
#define IRISGL_VERSION_PATCH 0
#define IRISGL_VERSION_STRING "0.1.0"

/* SGI's generic type names Boolean, Object and String are also X
 * Toolkit types (<X11/Intrinsic.h>).  A program that includes both
 * defines IRISGL_NO_GENERIC_TYPES first: this header then declares them
 * as irisgl_Boolean, irisgl_Object and irisgl_String (same types) and
 * leaves the plain names to X. */
#ifdef IRISGL_NO_GENERIC_TYPES
#define Boolean irisgl_Boolean
#define Object irisgl_Object
#define String irisgl_String
#endif

/* ------------------------------------------------------------------ */
/* Types (SGI gltypes)                                                 */
/* ------------------------------------------------------------------ */

typedef unsigned char Byte;
typedef long Boolean;
typedef char *String;
typedef void *Lstring;

typedef short Angle;            /* tenths of degrees */
typedef short Screencoord;
typedef short Scoord;
typedef long Icoord;
typedef float Coord;
typedef float Matrix[4][4];

typedef unsigned short Colorindex;
typedef unsigned char RGBvalue;
typedef unsigned short Device;
typedef unsigned short Linestyle;

typedef long Object;
typedef long Tag;
typedef long Offset;

/* AIX-style sized names, accepted by some period code. */
typedef short Int16;
typedef int Int32;
typedef float Float32;
typedef double Float64;

#ifndef NULL
#define NULL 0
#endif
#ifndef FALSE
#define FALSE 0
#endif
#ifndef TRUE
#define TRUE 1
#endif

/* ------------------------------------------------------------------ */
/* Limits and colour names                                             */
/* ------------------------------------------------------------------ */

#define ATTRIBSTACKDEPTH 10
#define VPSTACKDEPTH 8
#define MATRIXSTACKDEPTH 32
#define NAMESTACKDEPTH 1025

#define STARTTAG -2
#define ENDTAG -3

/* colour map entries loaded by greset and winopen */
#define BLACK 0
#define RED 1
#define GREEN 2
#define YELLOW 3
#define BLUE 4
#define MAGENTA 5
#define CYAN 6
#define WHITE 7

/* obsolete screen sizes, still used by period programs */
#define XMAXSCREEN 1279
#define YMAXSCREEN 1023
#define XMAXMEDIUM 1023
#define YMAXMEDIUM 767
#define XMAX170 645
#define YMAX170 484
#define XMAXPAL 779
#define YMAXPAL 574

/* ------------------------------------------------------------------ */
/* Tokens                                                              */
/* ------------------------------------------------------------------ */

/* drawmode */
#define NORMALDRAW 0x010
#define PUPDRAW 0x020
#define OVERDRAW 0x040
#define UNDERDRAW 0x080
#define CURSORDRAW 0x100

/* readsource */
#define SRC_AUTO 0
#define SRC_FRONT 1
#define SRC_BACK 2
#define SRC_ZBUFFER 3
#define SRC_PUP 4
#define SRC_OVER 5
#define SRC_UNDER 6

/* blendfunction */
#define BF_ZERO 0
#define BF_ONE 1
#define BF_DC 2
#define BF_SC 2
#define BF_MDC 3
#define BF_MSC 3
#define BF_SA 4
#define BF_MSA 5
#define BF_DA 6
#define BF_MDA 7

/* zfunction */
#define ZF_NEVER 0
#define ZF_LESS 1
#define ZF_EQUAL 2
#define ZF_LEQUAL 3
#define ZF_GREATER 4
#define ZF_NOTEQUAL 5
#define ZF_GEQUAL 6
#define ZF_ALWAYS 7

/* glcompat */
#define GLC_OLDPOLYGON 0
#define GLC_ZRANGEMAP 1

/* shademodel */
#define FLAT 0
#define GOURAUD 1

/* nmode */
#define NAUTO 0
#define NNORMALIZE 1

/* getgconfig */
#define GC_BITS_CMODE 0
#define GC_BITS_RED 1
#define GC_BITS_GREEN 2
#define GC_BITS_BLUE 3
#define GC_BITS_ALPHA 4
#define GC_BITS_ZBUFFER 5
#define GC_ZMIN 6
#define GC_ZMAX 7
#define GC_DOUBLE 16

/* getgdesc */
#define GD_XPMAX 0
#define GD_YPMAX 1
#define GD_XMMAX 2
#define GD_YMMAX 3
#define GD_ZMIN 4
#define GD_ZMAX 5
#define GD_BITS_NORM_SNG_RED 6
#define GD_BITS_NORM_SNG_GREEN 7
#define GD_BITS_NORM_SNG_BLUE 8
#define GD_BITS_NORM_DBL_RED 9
#define GD_BITS_NORM_DBL_GREEN 10
#define GD_BITS_NORM_DBL_BLUE 11
#define GD_BITS_NORM_SNG_CMODE 12
#define GD_BITS_NORM_DBL_CMODE 13
#define GD_BITS_NORM_SNG_MMAP 14
#define GD_BITS_NORM_DBL_MMAP 15
#define GD_BITS_NORM_ZBUFFER 16
#define GD_BITS_OVER_SNG_CMODE 17
#define GD_BITS_UNDR_SNG_CMODE 18
#define GD_BITS_PUP_SNG_CMODE 19
#define GD_BITS_NORM_SNG_ALPHA 21
#define GD_BITS_NORM_DBL_ALPHA 22
#define GD_BITS_CURSOR 23
#define GD_BLEND 25
#define GD_NVERTEX_POLY 39
#define GD_LIGHTING_TWOSIDE 76
#define GD_NOLIMIT -2

/* matrix modes */
#define MSINGLE 0
#define MPROJECTION 1
#define MVIEWING 2
#define MTEXTURE 3

/* lighting */
#define LMNULL 0.0
#define MAXLIGHTS 8
#define MAXRESTRICTIONS 4

#define DEFMATERIAL 0
#define EMISSION 1
#define AMBIENT 2
#define DIFFUSE 3
#define SPECULAR 4
#define SHININESS 5
#define COLORINDEXES 6
#define ALPHA 7

#define DEFLIGHT 100
#define LCOLOR 101
#define POSITION 102
#define SPOTDIRECTION 103
#define SPOTLIGHT 104

#define DEFLMODEL 200
#define LOCALVIEWER 201
#define ATTENUATION 202
#define ATTENUATION2 203
#define TWOSIDE 204

#define MATERIAL 1000
#define BACKMATERIAL 1001
#define LIGHT0 1100
#define LIGHT1 1101
#define LIGHT2 1102
#define LIGHT3 1103
#define LIGHT4 1104
#define LIGHT5 1105
#define LIGHT6 1106
#define LIGHT7 1107
#define LMODEL 1200

#define LMC_COLOR 0
#define LMC_EMISSION 1
#define LMC_AMBIENT 2
#define LMC_DIFFUSE 3
#define LMC_SPECULAR 4
#define LMC_AD 5
#define LMC_NULL 6

/* ------------------------------------------------------------------ */
/* Devices (SGI device.h)                                              */
/* ------------------------------------------------------------------ */

#define NULLDEV 0
#define BUTOFFSET 1
#define VALOFFSET 256
#define PSEUDOFFSET 512
#define BUT2OFFSET 3840
#define TIMOFFSET 515
#define XKBDOFFSET 143
#define BUTCOUNT 255
#define VALCOUNT 256
#define TIMCOUNT 4
#define XKBDCOUNT 28
#define USERBUTOFFSET 4096
#define USERVALOFFSET 12288
#define USERPSEUDOFFSET 16384

#define ISBUTTON(b) ((((b) >= BUTOFFSET) && ((b) < VALOFFSET)) || \
                     (((b) >= BUT2OFFSET) && ((b) < USERVALOFFSET)))
#define ISVALUATOR(b) ((((b) >= VALOFFSET) && ((b) < PSEUDOFFSET)) || \
                       (((b) >= USERVALOFFSET) && ((b) < USERPSEUDOFFSET)))
#define ISTIMER(t) (((t) >= TIMOFFSET) && ((t) < (TIMCOUNT + TIMOFFSET)))
#define ISKEYBD(t) ((((t) >= BUT0) && ((t) <= MAXKBDBUT)) || \
                    (((t) >= XKBDOFFSET) && ((t) < (XKBDCOUNT + XKBDOFFSET))))

#define BUT0 1
#define MAXKBDBUT 83

#define BREAKKEY 1
#define SETUPKEY 2
#define CTRLKEY 3
#define LEFTCTRLKEY CTRLKEY
#define CAPSLOCKKEY 4
#define RIGHTSHIFTKEY 5
#define LEFTSHIFTKEY 6
#define ESCKEY 7
#define ONEKEY 8
#define TABKEY 9
#define QKEY 10
#define AKEY 11
#define SKEY 12
#define NOSCRLKEY 13
#define TWOKEY 14
#define THREEKEY 15
#define WKEY 16
#define EKEY 17
#define DKEY 18
#define FKEY 19
#define ZKEY 20
#define XKEY 21
#define FOURKEY 22
#define FIVEKEY 23
#define RKEY 24
#define TKEY 25
#define GKEY 26
#define HKEY 27
#define CKEY 28
#define VKEY 29
#define SIXKEY 30
#define SEVENKEY 31
#define YKEY 32
#define UKEY 33
#define JKEY 34
#define KKEY 35
#define BKEY 36
#define NKEY 37
#define EIGHTKEY 38
#define NINEKEY 39
#define IKEY 40
#define OKEY 41
#define LKEY 42
#define SEMICOLONKEY 43
#define MKEY 44
#define COMMAKEY 45
#define ZEROKEY 46
#define MINUSKEY 47
#define PKEY 48
#define LEFTBRACKETKEY 49
#define QUOTEKEY 50
#define RETKEY 51
#define PERIODKEY 52
#define VIRGULEKEY 53
#define EQUALKEY 54
#define ACCENTGRAVEKEY 55
#define RIGHTBRACKETKEY 56
#define BACKSLASHKEY 57
#define PAD1 58
#define PAD0 59
#define LINEFEEDKEY 60
#define BACKSPACEKEY 61
#define DELKEY 62
#define PAD4 63
#define PAD2 64
#define PAD3 65
#define PADPERIOD 66
#define PAD7 67
#define PAD8 68
#define PAD5 69
#define PAD6 70
#define PADPF2 71
#define PADPF1 72
#define LEFTARROWKEY 73
#define DOWNARROWKEY 74
#define PAD9 75
#define PADMINUS 76
#define PADCOMMA 77
#define PADPF4 78
#define PADPF3 79
#define RIGHTARROWKEY 80
#define UPARROWKEY 81
#define PADENTER 82
#define SPACEKEY 83

#define MOUSE1 101
#define MOUSE2 102
#define MOUSE3 103
#define LEFTMOUSE 103
#define MIDDLEMOUSE 102
#define RIGHTMOUSE 101
#define MENUBUTTON RIGHTMOUSE

#define LEFTALTKEY 143
#define RIGHTALTKEY 144
#define RIGHTCTRLKEY 145
#define F1KEY 146
#define F2KEY 147
#define F3KEY 148
#define F4KEY 149
#define F5KEY 150
#define F6KEY 151
#define F7KEY 152
#define F8KEY 153
#define F9KEY 154
#define F10KEY 155
#define F11KEY 156
#define F12KEY 157
#define PRINTSCREENKEY 158
#define SCROLLLOCKKEY 159
#define PAUSEKEY 160
#define INSERTKEY 161
#define HOMEKEY 162
#define PAGEUPKEY 163
#define ENDKEY 164
#define PAGEDOWNKEY 165
#define NUMLOCKKEY 166
#define PADVIRGULEKEY 167
#define PADASTERKEY 168
#define PADPLUSKEY 169

#define SGIRESERVED 256
#define DIAL0 257
#define DIAL1 258
#define DIAL2 259
#define DIAL3 260
#define DIAL4 261
#define DIAL5 262
#define DIAL6 263
#define DIAL7 264
#define DIAL8 265
#define MOUSEX 266
#define MOUSEY 267
#define LPENX 268
#define LPENY 269
#define BPADX 270
#define BPADY 271
#define CURSORX 272
#define CURSORY 273
#define GHOSTX 274
#define GHOSTY 275

#define TIMER0 515
#define TIMER1 516
#define TIMER2 517
#define TIMER3 518

#define KEYBD 513
#define RAWKEYBD 514
#define VALMARK 523
#define REDRAW 528
#define INPUTCHANGE 534
#define QFULL 535
#define WINCLOSE 537
#define QREADERROR 538
#define WINFREEZE 539
#define WINTHAW 540
#define REDRAWICONIC 541
#define WINQUIT 542
#define DEPTHCHANGE 543
#define WINSHUT 546

/* --- GL2 device.h names the 4D device.h dropped --- */
/* IRIS GL2 (release 2.3) device.h lists these; the 4D kept their numbers
 * free, so GL2 programs that name them compile unchanged.  Buttons BUT1-
 * BUT169 are BUTOFFSET + n; the bit pad, light pen and switch buttons are
 * queued like any button (no such hardware is attached headless); INPUT7
 * is 1032 in GL2's header (1031 is unused), kept so. */
#define INOFFSET 1024
#define OUTOFFSET 1033
#define INCOUNT 8
#define OUTCOUNT 8
#define ISDIAL(t) (((t) >= DIAL0) && ((t) <= DIAL8))
#define ISLPEN(t) (((t) == LPENX) || ((t) == LPENY))
#define ISLPENBUT(t) ((t) == LPENBUT)
#define ISBPADBUT(t) (((t) >= BPAD0) && ((t) <= BPAD3))
#define ISSW(t) (((t) >= SW0) && ((t) <= SW31))
#define ISINPUT(t) (((t) >= INOFFSET) && ((t) < (INCOUNT + INOFFSET)))
#define ISOUTPUT(t) (((t) >= OUTOFFSET) && ((t) < (OUTCOUNT + OUTOFFSET)))
#define ISXKEYBD(t) (((t) >= XKBDOFFSET) && ((t) < (XKBDCOUNT + XKBDOFFSET)))
#define BUT1 2
#define BUT2 3
#define BUT3 4
#define BUT4 5
#define BUT5 6
#define BUT6 7
#define BUT7 8
#define BUT8 9
#define BUT9 10
#define BUT10 11
#define BUT11 12
#define BUT12 13
#define BUT13 14
#define BUT14 15
#define BUT15 16
#define BUT16 17
#define BUT17 18
#define BUT18 19
#define BUT19 20
#define BUT20 21
#define BUT21 22
#define BUT22 23
#define BUT23 24
#define BUT24 25
#define BUT25 26
#define BUT26 27
#define BUT27 28
#define BUT28 29
#define BUT29 30
#define BUT30 31
#define BUT31 32
#define BUT32 33
#define BUT33 34
#define BUT34 35
#define BUT35 36
#define BUT36 37
#define BUT37 38
#define BUT38 39
#define BUT39 40
#define BUT40 41
#define BUT41 42
#define BUT42 43
#define BUT43 44
#define BUT44 45
#define BUT45 46
#define BUT46 47
#define BUT47 48
#define BUT48 49
#define BUT49 50
#define BUT50 51
#define BUT51 52
#define BUT52 53
#define BUT53 54
#define BUT54 55
#define BUT55 56
#define BUT56 57
#define BUT57 58
#define BUT58 59
#define BUT59 60
#define BUT60 61
#define BUT61 62
#define BUT62 63
#define BUT63 64
#define BUT64 65
#define BUT65 66
#define BUT66 67
#define BUT67 68
#define BUT68 69
#define BUT69 70
#define BUT70 71
#define BUT71 72
#define BUT72 73
#define BUT73 74
#define BUT74 75
#define BUT75 76
#define BUT76 77
#define BUT77 78
#define BUT78 79
#define BUT79 80
#define BUT80 81
#define BUT81 82
#define BUT82 83
#define BUT100 101
#define BUT101 102
#define BUT102 103
#define BUT110 111
#define BUT111 112
#define BUT112 113
#define BUT113 114
#define BUT114 115
#define BUT115 116
#define BUT116 117
#define BUT117 118
#define BUT118 119
#define BUT119 120
#define BUT120 121
#define BUT121 122
#define BUT122 123
#define BUT123 124
#define BUT124 125
#define BUT125 126
#define BUT126 127
#define BUT127 128
#define BUT128 129
#define BUT129 130
#define BUT130 131
#define BUT131 132
#define BUT132 133
#define BUT133 134
#define BUT134 135
#define BUT135 136
#define BUT136 137
#define BUT137 138
#define BUT138 139
#define BUT139 140
#define BUT140 141
#define BUT141 142
#define BUT142 143
#define BUT143 144
#define BUT144 145
#define BUT145 146
#define BUT146 147
#define BUT147 148
#define BUT148 149
#define BUT149 150
#define BUT150 151
#define BUT151 152
#define BUT152 153
#define BUT153 154
#define BUT154 155
#define BUT155 156
#define BUT156 157
#define BUT157 158
#define BUT158 159
#define BUT159 160
#define BUT160 161
#define BUT161 162
#define BUT162 163
#define BUT163 164
#define BUT164 165
#define BUT165 166
#define BUT166 167
#define BUT167 168
#define BUT168 169
#define BUT169 170
#define LPENBUT 104
#define BPAD0 105
#define BPAD1 106
#define BPAD2 107
#define BPAD3 108
#define LPENVALID 109
#define SWBASE 111
#define SW0 111
#define SW1 112
#define SW2 113
#define SW3 114
#define SW4 115
#define SW5 116
#define SW6 117
#define SW7 118
#define SW8 119
#define SW9 120
#define SW10 121
#define SW11 122
#define SW12 123
#define SW13 124
#define SW14 125
#define SW15 126
#define SW16 127
#define SW17 128
#define SW18 129
#define SW19 130
#define SW20 131
#define SW21 132
#define SW22 133
#define SW23 134
#define SW24 135
#define SW25 136
#define SW26 137
#define SW27 138
#define SW28 139
#define SW29 140
#define SW30 141
#define SW31 142
#define GERROR 524
#define WMSEND 529
#define WMREPLY 530
#define WMGFCLOSE 531
#define WMTXCLOSE 532
#define MODECHANGE 533
#define PIECECHANGE 536
#define INPUT0 1024
#define INPUT1 1025
#define INPUT2 1026
#define INPUT3 1027
#define INPUT4 1028
#define INPUT5 1029
#define INPUT6 1030
#define INPUT7 1032
#define OUTPUT0 1033
#define OUTPUT1 1034
#define OUTPUT2 1035
#define OUTPUT3 1036
#define OUTPUT4 1037
#define OUTPUT5 1038
#define OUTPUT6 1039
#define OUTPUT7 1040
/* --- end of GL2 device.h names --- */

/* ------------------------------------------------------------------ */
/* Windows, configuration and the event queue                          */
/* ------------------------------------------------------------------ */

IRISGL_API long winopen(String name);
IRISGL_API void winclose(long gid);
IRISGL_API void winset(long gid);
IRISGL_API long winget(void);
IRISGL_API void wintitle(String name);
IRISGL_API void winpop(void);
IRISGL_API void winpush(void);
IRISGL_API void winconstraints(void);
IRISGL_API void prefsize(long x, long y);
IRISGL_API void prefposition(long x1, long x2, long y1, long y2);
IRISGL_API void minsize(long x, long y);
IRISGL_API void maxsize(long x, long y);
IRISGL_API void keepaspect(long x, long y);
IRISGL_API void stepunit(long x, long y);
IRISGL_API void fudge(long x, long y);
IRISGL_API void foreground(void);
IRISGL_API void noborder(void);
IRISGL_API void getsize(long *x, long *y);
IRISGL_API void getorigin(long *x, long *y);

IRISGL_API void RGBmode(void);
IRISGL_API void cmode(void);
IRISGL_API void doublebuffer(void);
IRISGL_API void singlebuffer(void);
IRISGL_API void gconfig(void);
IRISGL_API long getdisplaymode(void);
IRISGL_API long getplanes(void);
IRISGL_API void swapbuffers(void);
IRISGL_API void frontbuffer(Boolean b);
IRISGL_API void backbuffer(Boolean b);
IRISGL_API long getbuffer(void);
IRISGL_API long getgdesc(long inquiry);
IRISGL_API long getgconfig(long buffer);
IRISGL_API long gversion(char v[12]);
IRISGL_API void gflush(void);
IRISGL_API void finish(void);
IRISGL_API void gexit(void);
IRISGL_API void ginit(void);
IRISGL_API void gbegin(void);
IRISGL_API void greset(void);
IRISGL_API void glcompat(long mode, long value);
IRISGL_API void subpixel(Boolean b);
IRISGL_API void concave(Boolean b);

IRISGL_API void qdevice(Device dev);
IRISGL_API void unqdevice(Device dev);
IRISGL_API Boolean isqueued(Device dev);
IRISGL_API long qread(short *data);
IRISGL_API long qtest(void);
IRISGL_API void qreset(void);
IRISGL_API void qenter(Device dev, short val);
IRISGL_API Boolean getbutton(Device dev);
IRISGL_API long getvaluator(Device dev);
IRISGL_API void setvaluator(Device dev, short init, short vmin, short vmax);

/* the window manager: placing, stacking and naming windows */
IRISGL_API void winmove(long orgx, long orgy);
IRISGL_API void winposition(long x1, long x2, long y1, long y2);
IRISGL_API long winattach(void);
IRISGL_API long swinopen(long parent);
IRISGL_API void noport(void);
IRISGL_API void iconsize(long x, long y);
IRISGL_API void icontitle(String name);
IRISGL_API void imakebackground(void);
IRISGL_API void fullscrn(void);
IRISGL_API void endfullscrn(void);
IRISGL_API long getwscrn(void);

/* getmonitor, getothermonitor, setmonitor (SGI get.h) */
#define HZ30 0
#define HZ60 1
#define NTSC 2
#define HDTV 3
#define PAL 9
#define HZ50 24
IRISGL_API long getmonitor(void);
IRISGL_API long getothermonitor(void);
IRISGL_API void setmonitor(short type);

/* Extension: with IRISGL_DISPLAY=window every window is also shown on the
 * desktop (through SDL2, when libirisgl was built with it); 1 if the
 * current window is, else 0 (headless). */
IRISGL_API int irisgl_window_shown(void);

/* ---- the textport, GL2-era windows and the one screen ------------- */
/* The textport is the terminal a program's standard output and error go
 * to; headless that is the process's own standard streams (text written
 * "to the textport" goes to standard error).  These calls keep and
 * report its rectangle, colours, write masks and whether it is shown
 * (docs/design.md, "The textport and the names of the GL2 era ..."). */
IRISGL_API void textport(Screencoord left, Screencoord right,
                         Screencoord bottom, Screencoord top);
IRISGL_API void gettp(Screencoord *left, Screencoord *right,
                      Screencoord *bottom, Screencoord *top);
IRISGL_API void tpon(void);
IRISGL_API void tpoff(void);
IRISGL_API void textcolor(Colorindex tcolor);
IRISGL_API void pagecolor(Colorindex pcolor);
IRISGL_API void textwritemask(Colorindex tmask);
IRISGL_API void pagewritemask(Colorindex pmask);
IRISGL_API void textinit(void);
/* Extension: whether the textport is on (tpon), 1 or 0. */
IRISGL_API int irisgl_textport_shown(void);
/* Extension: the textport's colours: text, page, then the text and page
 * write masks (textcolor, pagecolor, textwritemask, pagewritemask). */
IRISGL_API void irisgl_textport_colors(Colorindex out[4]);

/* getport(3G), GL2: winopen's predecessor; the name is ignored. */
IRISGL_API long getport(String name);
IRISGL_API Boolean ismex(void);
IRISGL_API long windepth(long gid);
IRISGL_API long scrnselect(long screen);
IRISGL_API long scrnattach(long screen);
IRISGL_API void mswapbuffers(long fbuf);
IRISGL_API void RGBsize(long planes);
IRISGL_API void pupmode(void);
IRISGL_API void endpupmode(void);
IRISGL_API long qcontrol(long cmd, long icount, short idata[], long ocount,
                         short odata[]);
/* ---- end of the textport, GL2-era windows and the one screen ------ */

/* ------------------------------------------------------------------ */
/* Cursors and input devices                                           */
/* ------------------------------------------------------------------ */

/* A C16X1 cursor glyph.  X11's <X11/X.h> (which defines X_H) has its own
 * Cursor type; like SGI's gl.h, this one gives way to it. */
#ifndef X_H
typedef unsigned short Cursor[16];
#endif

/* curstype */
#define C16X1 0
#define C16X2 1
#define C32X1 2
#define C32X2 3
#define CCROSS 4

IRISGL_API void curson(void);
IRISGL_API void cursoff(void);
IRISGL_API void setcursor(short index, Colorindex color, Colorindex wtm);
IRISGL_API void defcursor(short n, const unsigned short curs[]);
IRISGL_API void curstype(long type);
IRISGL_API void curorigin(short n, short xorigin, short yorigin);
IRISGL_API void attachcursor(Device vx, Device vy);
IRISGL_API void getcursor(short *index, Colorindex *color, Colorindex *wtm,
                          Boolean *b);
/* --- RGB cursor colour (4D GL) --- */
IRISGL_API void RGBcursor(short index, short red, short green, short blue,
                          short redm, short greenm, short bluem);
IRISGL_API void gRGBcursor(short *index, short *red, short *green,
                           short *blue, short *redm, short *greenm,
                           short *bluem, Boolean *b);
/* --- end of RGB cursor colour --- */

IRISGL_API void tie(Device b, Device v1, Device v2);
IRISGL_API void noise(Device v, short delta);
IRISGL_API void getdev(long n, const Device devs[], short vals[]);
IRISGL_API long blkqread(short data[], short n);
IRISGL_API long qgetfd(void);

/* hardware with no counterpart headless: accepted, no effect */
IRISGL_API void ringbell(void);
IRISGL_API void setbell(Byte mode);
IRISGL_API void lampon(Byte lamps);
IRISGL_API void lampoff(Byte lamps);
IRISGL_API void clkon(void);
IRISGL_API void clkoff(void);
IRISGL_API void dbtext(char str[8]);
IRISGL_API void setdblights(unsigned long mask);
IRISGL_API void blankscreen(Boolean b);
IRISGL_API void blanktime(long nframes);
IRISGL_API void gsync(void);
IRISGL_API void swapinterval(short frames);

/* ------------------------------------------------------------------ */
/* Popup menus                                                         */
/* ------------------------------------------------------------------ */

/* setpup */
#define PUP_NONE 0
#define PUP_GREY 0x1
#define PUP_BOX 0x2
#define PUP_CHECK 0x4

IRISGL_API long newpup(void);
IRISGL_API long defpup(String str, ...);
IRISGL_API void addtopup(long pup, String str, ...);
IRISGL_API void setpup(long pup, long entry, unsigned long mode);
IRISGL_API long dopup(long pup);
IRISGL_API void freepup(long pup);

/* ------------------------------------------------------------------ */
/* Matrices and viewing                                                */
/* ------------------------------------------------------------------ */

IRISGL_API void mmode(short mode);
IRISGL_API long getmmode(void);
IRISGL_API void loadmatrix(const Matrix m);
IRISGL_API void multmatrix(const Matrix m);
IRISGL_API void getmatrix(Matrix m);
IRISGL_API void pushmatrix(void);
IRISGL_API void popmatrix(void);
IRISGL_API void translate(Coord x, Coord y, Coord z);
IRISGL_API void rotate(Angle a, char axis);
IRISGL_API void rot(float a, char axis);
IRISGL_API void scale(float x, float y, float z);
IRISGL_API void perspective(Angle fovy, float aspect, Coord near, Coord far);
IRISGL_API void ortho(Coord left, Coord right, Coord bottom, Coord top,
                      Coord near, Coord far);
IRISGL_API void ortho2(Coord left, Coord right, Coord bottom, Coord top);
IRISGL_API void window(Coord left, Coord right, Coord bottom, Coord top,
                       Coord near, Coord far);
IRISGL_API void lookat(Coord vx, Coord vy, Coord vz, Coord px, Coord py,
                       Coord pz, Angle twist);
IRISGL_API void polarview(Coord dist, Angle azim, Angle inc, Angle twist);

IRISGL_API void viewport(Screencoord left, Screencoord right,
                         Screencoord bottom, Screencoord top);
IRISGL_API void getviewport(Screencoord *left, Screencoord *right,
                            Screencoord *bottom, Screencoord *top);
IRISGL_API void reshapeviewport(void);
IRISGL_API void pushviewport(void);
IRISGL_API void popviewport(void);
IRISGL_API void scrmask(Screencoord left, Screencoord right,
                        Screencoord bottom, Screencoord top);
IRISGL_API void getscrmask(Screencoord *left, Screencoord *right,
                           Screencoord *bottom, Screencoord *top);

/* ------------------------------------------------------------------ */
/* Primitives                                                          */
/* ------------------------------------------------------------------ */

IRISGL_API void bgnpolygon(void);
IRISGL_API void endpolygon(void);
IRISGL_API void bgntmesh(void);
IRISGL_API void swaptmesh(void);
IRISGL_API void endtmesh(void);
IRISGL_API void bgnqstrip(void);
IRISGL_API void endqstrip(void);
IRISGL_API void bgnline(void);
IRISGL_API void endline(void);
IRISGL_API void bgnclosedline(void);
IRISGL_API void endclosedline(void);
IRISGL_API void bgnpoint(void);
IRISGL_API void endpoint(void);

IRISGL_API void v2d(const double v[2]);
IRISGL_API void v2f(const float v[2]);
IRISGL_API void v2i(const long v[2]);
IRISGL_API void v2s(const short v[2]);
IRISGL_API void v3d(const double v[3]);
IRISGL_API void v3f(const float v[3]);
IRISGL_API void v3i(const long v[3]);
IRISGL_API void v3s(const short v[3]);
IRISGL_API void v4d(const double v[4]);
IRISGL_API void v4f(const float v[4]);
IRISGL_API void v4i(const long v[4]);
IRISGL_API void v4s(const short v[4]);
IRISGL_API void n3f(const float n[3]);
IRISGL_API void normal(const Coord n[3]);
IRISGL_API void nmode(long mode);

/* old-style filled polygons: pmv starts, pdr adds, pclos closes */
IRISGL_API void pmv(Coord x, Coord y, Coord z);
IRISGL_API void pmvi(Icoord x, Icoord y, Icoord z);
IRISGL_API void pmvs(Scoord x, Scoord y, Scoord z);
IRISGL_API void pmv2(Coord x, Coord y);
IRISGL_API void pmv2i(Icoord x, Icoord y);
IRISGL_API void pmv2s(Scoord x, Scoord y);
IRISGL_API void pdr(Coord x, Coord y, Coord z);
IRISGL_API void pdri(Icoord x, Icoord y, Icoord z);
IRISGL_API void pdrs(Scoord x, Scoord y, Scoord z);
IRISGL_API void pdr2(Coord x, Coord y);
IRISGL_API void pdr2i(Icoord x, Icoord y);
IRISGL_API void pdr2s(Scoord x, Scoord y);
IRISGL_API void rpmv(Coord dx, Coord dy, Coord dz);
IRISGL_API void rpmvi(Icoord dx, Icoord dy, Icoord dz);
IRISGL_API void rpmvs(Scoord dx, Scoord dy, Scoord dz);
IRISGL_API void rpmv2(Coord dx, Coord dy);
IRISGL_API void rpmv2i(Icoord dx, Icoord dy);
IRISGL_API void rpmv2s(Scoord dx, Scoord dy);
IRISGL_API void rpdr(Coord dx, Coord dy, Coord dz);
IRISGL_API void rpdri(Icoord dx, Icoord dy, Icoord dz);
IRISGL_API void rpdrs(Scoord dx, Scoord dy, Scoord dz);
IRISGL_API void rpdr2(Coord dx, Coord dy);
IRISGL_API void rpdr2i(Icoord dx, Icoord dy);
IRISGL_API void rpdr2s(Scoord dx, Scoord dy);
IRISGL_API void pclos(void);
IRISGL_API void spclos(void);

IRISGL_API void polf(long n, const Coord p[][3]);
IRISGL_API void polfi(long n, const Icoord p[][3]);
IRISGL_API void polfs(long n, const Scoord p[][3]);
IRISGL_API void polf2(long n, const Coord p[][2]);
IRISGL_API void polf2i(long n, const Icoord p[][2]);
IRISGL_API void polf2s(long n, const Scoord p[][2]);
IRISGL_API void poly(long n, const Coord p[][3]);
IRISGL_API void polyi(long n, const Icoord p[][3]);
IRISGL_API void polys(long n, const Scoord p[][3]);
IRISGL_API void poly2(long n, const Coord p[][2]);
IRISGL_API void poly2i(long n, const Icoord p[][2]);
IRISGL_API void poly2s(long n, const Scoord p[][2]);

IRISGL_API void rect(Coord x1, Coord y1, Coord x2, Coord y2);
IRISGL_API void recti(Icoord x1, Icoord y1, Icoord x2, Icoord y2);
IRISGL_API void rects(Scoord x1, Scoord y1, Scoord x2, Scoord y2);
IRISGL_API void rectf(Coord x1, Coord y1, Coord x2, Coord y2);
IRISGL_API void rectfi(Icoord x1, Icoord y1, Icoord x2, Icoord y2);
IRISGL_API void rectfs(Scoord x1, Scoord y1, Scoord x2, Scoord y2);

IRISGL_API void circ(Coord x, Coord y, Coord r);
IRISGL_API void circi(Icoord x, Icoord y, Icoord r);
IRISGL_API void circs(Scoord x, Scoord y, Scoord r);
IRISGL_API void circf(Coord x, Coord y, Coord r);
IRISGL_API void circfi(Icoord x, Icoord y, Icoord r);
IRISGL_API void circfs(Scoord x, Scoord y, Scoord r);

IRISGL_API void move(Coord x, Coord y, Coord z);
IRISGL_API void movei(Icoord x, Icoord y, Icoord z);
IRISGL_API void moves(Scoord x, Scoord y, Scoord z);
IRISGL_API void move2(Coord x, Coord y);
IRISGL_API void move2i(Icoord x, Icoord y);
IRISGL_API void move2s(Scoord x, Scoord y);
IRISGL_API void draw(Coord x, Coord y, Coord z);
IRISGL_API void drawi(Icoord x, Icoord y, Icoord z);
IRISGL_API void draws(Scoord x, Scoord y, Scoord z);
IRISGL_API void draw2(Coord x, Coord y);
IRISGL_API void draw2i(Icoord x, Icoord y);
IRISGL_API void draw2s(Scoord x, Scoord y);
IRISGL_API void rmv(Coord dx, Coord dy, Coord dz);
IRISGL_API void rmvi(Icoord dx, Icoord dy, Icoord dz);
IRISGL_API void rmvs(Scoord dx, Scoord dy, Scoord dz);
IRISGL_API void rmv2(Coord dx, Coord dy);
IRISGL_API void rmv2i(Icoord dx, Icoord dy);
IRISGL_API void rmv2s(Scoord dx, Scoord dy);
IRISGL_API void rdr(Coord dx, Coord dy, Coord dz);
IRISGL_API void rdri(Icoord dx, Icoord dy, Icoord dz);
IRISGL_API void rdrs(Scoord dx, Scoord dy, Scoord dz);
IRISGL_API void rdr2(Coord dx, Coord dy);
IRISGL_API void rdr2i(Icoord dx, Icoord dy);
IRISGL_API void rdr2s(Scoord dx, Scoord dy);
IRISGL_API void pnt(Coord x, Coord y, Coord z);
IRISGL_API void pnti(Icoord x, Icoord y, Icoord z);
IRISGL_API void pnts(Scoord x, Scoord y, Scoord z);
IRISGL_API void pnt2(Coord x, Coord y);
IRISGL_API void pnt2i(Icoord x, Icoord y);
IRISGL_API void pnt2s(Scoord x, Scoord y);
IRISGL_API void linewidth(short w);
IRISGL_API long getlwidth(void);

/* ------------------------------------------------------------------ */
/* Colour                                                              */
/* ------------------------------------------------------------------ */

IRISGL_API void cpack(unsigned long abgr);
IRISGL_API void c3f(const float c[3]);
IRISGL_API void c4f(const float c[4]);
IRISGL_API void c3i(const long c[3]);
IRISGL_API void c4i(const long c[4]);
IRISGL_API void c3s(const short c[3]);
IRISGL_API void c4s(const short c[4]);
IRISGL_API void RGBcolor(short r, short g, short b);
IRISGL_API void gRGBcolor(short *r, short *g, short *b);
IRISGL_API void color(Colorindex i);
IRISGL_API void colorf(float i);
IRISGL_API long getcolor(void);
IRISGL_API void mapcolor(Colorindex i, short r, short g, short b);
IRISGL_API void getmcolor(Colorindex i, short *r, short *g, short *b);

/* ------------------------------------------------------------------ */
/* Write masks and logic operations                                    */
/* ------------------------------------------------------------------ */

/* logicop */
#define LO_ZERO 0x0
#define LO_AND 0x1
#define LO_ANDR 0x2
#define LO_SRC 0x3
#define LO_ANDI 0x4
#define LO_DST 0x5
#define LO_XOR 0x6
#define LO_OR 0x7
#define LO_NOR 0x8
#define LO_XNOR 0x9
#define LO_NDST 0xa
#define LO_ORR 0xb
#define LO_NSRC 0xc
#define LO_ORI 0xd
#define LO_NAND 0xe
#define LO_ONE 0xf

IRISGL_API void writemask(Colorindex wtm);
IRISGL_API void wmpack(unsigned long mask);
IRISGL_API void RGBwritemask(short red, short green, short blue);
IRISGL_API void gRGBmask(short *red, short *green, short *blue);
IRISGL_API long getwritemask(void);
IRISGL_API void logicop(long opcode);

/* ------------------------------------------------------------------ */
/* Line styles and patterns                                            */
/* ------------------------------------------------------------------ */

/* defpattern */
#define PATTERN_16 16
#define PATTERN_32 32
#define PATTERN_64 64
#define PATTERN_16_SIZE 16
#define PATTERN_32_SIZE 64
#define PATTERN_64_SIZE 256

typedef unsigned short Pattern16[PATTERN_16_SIZE];
typedef unsigned short Pattern32[PATTERN_32_SIZE];
typedef unsigned short Pattern64[PATTERN_64_SIZE];

/* pntsmooth, linesmooth, polysmooth */
#define SMP_OFF 0x0
#define SMP_ON 0x1
#define SMP_SMOOTHER 0x2
#define SML_OFF 0x0
#define SML_ON 0x1
#define SML_SMOOTHER 0x2
#define SML_END_CORRECT 0x4
#define PYSM_OFF 0
#define PYSM_ON 1
#define PYSM_SHRINK 2

/* getgdesc inquiries for these calls */
#define GD_OVERUNDER_SHARED 24
#define GD_LINESMOOTH_CMODE 30
#define GD_LINESMOOTH_RGB 31
#define GD_LOGICOP 33
#define GD_NBLINKS 37
#define GD_PATSIZE_64 40
#define GD_PNTSMOOTH_CMODE 41
#define GD_PNTSMOOTH_RGB 42
#define GD_PUP_TO_OVERUNDER 43
#define GD_NMMAPS 63
#define GD_POLYSMOOTH 78

IRISGL_API void deflinestyle(short n, Linestyle ls);
IRISGL_API void setlinestyle(short n);
IRISGL_API long getlstyle(void);
IRISGL_API void lsrepeat(long factor);
IRISGL_API long getlsrepeat(void);
IRISGL_API void resetls(Boolean b);
IRISGL_API Boolean getresetls(void);
IRISGL_API void lsbackup(Boolean b);
IRISGL_API Boolean getlsbackup(void);
IRISGL_API void pntsize(short n);
IRISGL_API void pntsizef(float n);
IRISGL_API void linewidthf(float width);
IRISGL_API void defpattern(short n, short size, const unsigned short mask[]);
IRISGL_API void setpattern(short n);
IRISGL_API long getpattern(void);
IRISGL_API void linesmooth(unsigned long mode);
IRISGL_API void pntsmooth(unsigned long mode);
IRISGL_API void polysmooth(long mode);

/* ------------------------------------------------------------------ */
/* Colour-map tools                                                    */
/* ------------------------------------------------------------------ */

IRISGL_API void setshade(Colorindex shade);
IRISGL_API long getshade(void);
IRISGL_API void shaderange(Colorindex lowindex, Colorindex highindex,
                           Screencoord z1, Screencoord z2);
IRISGL_API void lshaderange(Colorindex lowindex, Colorindex highindex,
                            long znear, long zfar);
IRISGL_API void depthcue(Boolean mode);
IRISGL_API Boolean getdcm(void);
IRISGL_API void lRGBrange(short rmin, short gmin, short bmin, short rmax,
                          short gmax, short bmax, long znear, long zfar);
IRISGL_API void RGBrange(short rmin, short gmin, short bmin, short rmax,
                         short gmax, short bmax, Screencoord znear,
                         Screencoord zfar);
IRISGL_API void getmcolors(Colorindex m1, Colorindex m2, short red[],
                           short green[], short blue[]);
IRISGL_API void cyclemap(short duration, short map, short nextmap);
IRISGL_API void blink(short rate, Colorindex i, short red, short green,
                      short blue);
IRISGL_API void multimap(void);
IRISGL_API void onemap(void);
IRISGL_API void setmap(short mapnum);
IRISGL_API long getmap(void);
IRISGL_API Boolean getcmmode(void);
IRISGL_API void gammaramp(const short red[256], const short green[256],
                          const short blue[256]);

/* ------------------------------------------------------------------ */
/* Drawing modes and planes                                            */
/* ------------------------------------------------------------------ */

/* drawmode tokens (NORMALDRAW ...) are with the other tokens above */

/* pop-up plane colours */
#define PUP_CLEAR 0
#define PUP_COLOR 1
#define PUP_BLACK 2
#define PUP_WHITE 3

IRISGL_API void drawmode(long mode);
IRISGL_API long getdrawmode(void);
IRISGL_API void overlay(long planes);
IRISGL_API void underlay(long planes);

/* Extension: the colour pixel (x, y) of buffer (fb.front or fb.back from
 * irisgl_get_framebuffer, for the current window) shows, packed
 * 0xAABBGGRR: a colour-map window's index looked up in the colour map,
 * overlay and pop-up planes composed over it, underlay planes under it,
 * the gamma ramp applied.  0 outside the window. */
IRISGL_API unsigned int irisgl_rgba(const unsigned int *buffer, long x,
                                    long y);

/* ------------------------------------------------------------------ */
/* Hidden surfaces, clearing and pixels                                */
/* ------------------------------------------------------------------ */

IRISGL_API void zbuffer(Boolean b);
IRISGL_API Boolean getzbuffer(void);
IRISGL_API void lsetdepth(long near, long far);
IRISGL_API void setdepth(Screencoord near, Screencoord far);
IRISGL_API void zfunction(long func);
IRISGL_API void zwritemask(unsigned long mask);
IRISGL_API void czclear(unsigned long cval, long zval);
IRISGL_API void zclear(void);
IRISGL_API void clear(void);
IRISGL_API void backface(Boolean b);
IRISGL_API long getbackface(void);
IRISGL_API void frontface(Boolean b);
IRISGL_API void shademodel(long model);
IRISGL_API long getsm(void);
IRISGL_API void blendfunction(long sfactor, long dfactor);
IRISGL_API void readsource(long src);
IRISGL_API long lrectread(Screencoord x1, Screencoord y1, Screencoord x2,
                          Screencoord y2, unsigned long parray[]);
IRISGL_API void lrectwrite(Screencoord x1, Screencoord y1, Screencoord x2,
                           Screencoord y2, const unsigned long parray[]);

/* ---- depth range, z size, screen box, polygon mode, alpha test and
 *      user clip planes --------------------------------------------- */
IRISGL_API void getdepth(Screencoord *near, Screencoord *far);
IRISGL_API void zbsize(long planes);
IRISGL_API void getgpos(Coord *fx, Coord *fy, Coord *fz, Coord *fw);
/* scrbox */
#define SB_RESET 0
#define SB_TRACK 1
#define SB_HOLD 2
IRISGL_API void scrbox(long arg);
IRISGL_API void getscrbox(long *left, long *right, long *bottom, long *top);
/* polymode */
#define PYM_FILL 1
#define PYM_POINT 2
#define PYM_LINE 3
#define PYM_HOLLOW 4
#define PYM_LINE_FAST 5
IRISGL_API void polymode(long mode);
/* afunction */
#define AF_NEVER 0
#define AF_LESS 1
#define AF_EQUAL 2
#define AF_LEQUAL 3
#define AF_GREATER 4
#define AF_NOTEQUAL 5
#define AF_GEQUAL 6
#define AF_ALWAYS 7
IRISGL_API void afunction(long ref, long func);
/* clipplane */
#define CP_OFF 0
#define CP_ON 1
#define CP_DEFINE 2
IRISGL_API void clipplane(long index, long mode, const float params[]);
/* ---- end of depth range ... user clip planes ---------------------- */

/* ------------------------------------------------------------------ */
/* Text and fonts                                                      */
/* ------------------------------------------------------------------ */

/* One character of a defrasterfont font: its bitmap's first word in the
 * raster array, its box (w x h pixels, lower-left corner at xoff, yoff
 * from the character position) and the advance in x. */
typedef struct {
    unsigned short offset;
    Byte w, h;
    signed char xoff, yoff;
    short width;
} Fontchar;

/* One character of a deflfont font: its code (value), bitmap offset,
 * box, and the advance in x and y. */
typedef struct {
    unsigned long value;
    unsigned long offset;
    short w, h;
    short xoff, yoff;
    short xmove, ymove;
} Lfontchar;

/* lcharstr and lstrwidth string types */
#define STR_B 0x000
#define STR_2B 0x001
#define STR_3B 0x010
#define STR_4B 0x011
#define STR_16 0x100
#define STR_32 0x101

IRISGL_API void cmov(Coord x, Coord y, Coord z);
IRISGL_API void cmovi(Icoord x, Icoord y, Icoord z);
IRISGL_API void cmovs(Scoord x, Scoord y, Scoord z);
IRISGL_API void cmov2(Coord x, Coord y);
IRISGL_API void cmov2i(Icoord x, Icoord y);
IRISGL_API void cmov2s(Scoord x, Scoord y);
IRISGL_API void getcpos(Screencoord *ix, Screencoord *iy);
IRISGL_API void charstr(String str);
IRISGL_API void lcharstr(long type, Lstring str);
IRISGL_API long strwidth(String str);
IRISGL_API long lstrwidth(long type, Lstring str);
IRISGL_API long getheight(void);
IRISGL_API long getdescender(void);
IRISGL_API void font(short fntnum);
IRISGL_API long getfont(void);
IRISGL_API void defrasterfont(short n, short ht, short nc,
                              const Fontchar chars[], short nr,
                              const unsigned short raster[]);
IRISGL_API void deflfont(short n, short nc, const Lfontchar chars[],
                         long nr, const unsigned short raster[]);
/* AIX GL (not in SGI's gl.h): the current font's XLFD registry and
 * encoding into enc (at least 24 bytes); "" for user-defined fonts. */
IRISGL_API void getfontencoding(char *enc);

/* ------------------------------------------------------------------ */
/* Pixel rectangles                                                    */
/* ------------------------------------------------------------------ */

/* pixmode */
#define PM_SHIFT 0
#define PM_EXPAND 1
#define PM_C0 2
#define PM_C1 3
#define PM_ADD24 4
#define PM_SIZE 5
#define PM_OFFSET 6
#define PM_STRIDE 7
#define PM_TTOB 8
#define PM_RTOL 9
#define PM_ZDATA 10

/* zsource */
#define ZSRC_DEPTH 0
#define ZSRC_COLOR 1

IRISGL_API void pixmode(long mode, long value);
IRISGL_API void rectzoom(float xfactor, float yfactor);
IRISGL_API void rectcopy(Screencoord x1, Screencoord y1, Screencoord x2,
                         Screencoord y2, Screencoord newx, Screencoord newy);
IRISGL_API long rectread(Screencoord x1, Screencoord y1, Screencoord x2,
                         Screencoord y2, Colorindex parray[]);
IRISGL_API void rectwrite(Screencoord x1, Screencoord y1, Screencoord x2,
                          Screencoord y2, const Colorindex parray[]);
IRISGL_API long crectread(Screencoord x1, Screencoord y1, Screencoord x2,
                          Screencoord y2, unsigned char parray[]);
IRISGL_API void crectwrite(Screencoord x1, Screencoord y1, Screencoord x2,
                           Screencoord y2, const unsigned char parray[]);
IRISGL_API long readpixels(short n, Colorindex colors[]);
IRISGL_API void writepixels(short n, const Colorindex colors[]);
IRISGL_API long readRGB(short n, RGBvalue red[], RGBvalue green[],
                        RGBvalue blue[]);
IRISGL_API void writeRGB(short n, const RGBvalue red[],
                         const RGBvalue green[], const RGBvalue blue[]);
IRISGL_API void zdraw(Boolean b);
IRISGL_API void zsource(long src);

/* --- 4D pixel transfer: readcomponent, readdisplay, pixmodef, hgram,
 * minmax, convolve, pixelmap, pixeltransfer --- */
/* They act on RGB windows (docs/design.md, "Pixel transfer"); the token
 * values are this library's. */

/* readcomponent */
#define RC_ABGR 0
#define RC_RED 1
#define RC_GREEN 2
#define RC_BLUE 3
#define RC_ALPHA 4

/* readdisplay hints (bits) */
#define RD_FREEZE 0x00000001
#define RD_ALPHAONE 0x00000002
#define RD_IGNORE_UNDERLAY 0x00000004
#define RD_IGNORE_OVERLAY 0x00000008
#define RD_IGNORE_PUP 0x00000010
#define RD_OFFSCREEN 0x00000020

/* hgram */
#define HIST_ENABLE 0
#define HIST_DISABLE 1
#define HIST_CLEAR 2

/* minmax */
#define MINMAX_ENABLE 0
#define MINMAX_DISABLE 1
#define MINMAX_INIT 2

/* convolve: operations and borders */
#define CV_OFF 0
#define CV_GENERAL 1
#define CV_SEPARABLE 2
#define CV_REDUCE 0
#define CV_ZERO 1
#define CV_REPLICATE 2

/* pixelmap */
#define MAP_R_TO_R 0
#define MAP_G_TO_G 1
#define MAP_B_TO_B 2
#define MAP_A_TO_A 3

/* pixeltransfer */
#define PT_MAP_COLOR 0
#define PT_RED_SCALE 1
#define PT_GREEN_SCALE 2
#define PT_BLUE_SCALE 3
#define PT_ALPHA_SCALE 4
#define PT_RED_BIAS 5
#define PT_GREEN_BIAS 6
#define PT_BLUE_BIAS 7
#define PT_ALPHA_BIAS 8

IRISGL_API void readcomponent(long mode);
/* readdisplay(3G) prints hints as a pointer; its example and SGI's
 * callers pass the bits by value, as here. */
IRISGL_API long readdisplay(Screencoord x1, Screencoord y1, Screencoord x2,
                            Screencoord y2, unsigned long parray[],
                            unsigned long hints);
IRISGL_API void pixmodef(long mode, float value);
IRISGL_API void hgram(unsigned long op, unsigned long value);
/* 4 x bins counts: red's bins, then green's, blue's, alpha's */
IRISGL_API void gethgram(unsigned long hist[]);
IRISGL_API void minmax(unsigned long op, unsigned long value);
/* min red, green, blue, alpha, then the maxima, in [0, 1] */
IRISGL_API void getminmax(float values[8]);
IRISGL_API void convolve(long convop, long border, long xksize,
                         long yksize, const float kernel[], float bias);
IRISGL_API void pixelmap(long map, long size, const unsigned short values[]);
IRISGL_API void pixeltransfer(long mode, float value);
/* --- end of 4D pixel transfer --- */

/* ------------------------------------------------------------------ */
/* Attribute stack                                                     */
/* ------------------------------------------------------------------ */

IRISGL_API void pushattributes(void);
IRISGL_API void popattributes(void);

/* ------------------------------------------------------------------ */
/* Lighting                                                            */
/* ------------------------------------------------------------------ */

IRISGL_API void lmdef(short deftype, short index, short np,
                      const float props[]);
IRISGL_API void lmbind(short target, short index);
IRISGL_API void lmcolor(long mode);

/* ------------------------------------------------------------------ */
/* Display lists                                                       */
/* ------------------------------------------------------------------ */

IRISGL_API void makeobj(Object obj);
IRISGL_API void closeobj(void);
IRISGL_API void callobj(Object obj);
IRISGL_API void delobj(Object obj);
IRISGL_API Object genobj(void);
IRISGL_API Boolean isobj(Object obj);
IRISGL_API Object getopenobj(void);

/* ------------------------------------------------------------------ */
/* Arcs, circles and boxes                                             */
/* ------------------------------------------------------------------ */

IRISGL_API void arc(Coord x, Coord y, Coord radius, Angle startang,
                    Angle endang);
IRISGL_API void arci(Icoord x, Icoord y, Icoord radius, Angle startang,
                     Angle endang);
IRISGL_API void arcs(Scoord x, Scoord y, Scoord radius, Angle startang,
                     Angle endang);
IRISGL_API void arcf(Coord x, Coord y, Coord radius, Angle startang,
                     Angle endang);
IRISGL_API void arcfi(Icoord x, Icoord y, Icoord radius, Angle startang,
                      Angle endang);
IRISGL_API void arcfs(Scoord x, Scoord y, Scoord radius, Angle startang,
                      Angle endang);
IRISGL_API void sbox(Coord x1, Coord y1, Coord x2, Coord y2);
IRISGL_API void sboxi(Icoord x1, Icoord y1, Icoord x2, Icoord y2);
IRISGL_API void sboxs(Scoord x1, Scoord y1, Scoord x2, Scoord y2);
IRISGL_API void sboxf(Coord x1, Coord y1, Coord x2, Coord y2);
IRISGL_API void sboxfi(Icoord x1, Icoord y1, Icoord x2, Icoord y2);
IRISGL_API void sboxfs(Scoord x1, Scoord y1, Scoord x2, Scoord y2);
IRISGL_API void splf(long n, const Coord parray[][3],
                     const Colorindex iarray[]);
IRISGL_API void splfi(long n, const Icoord parray[][3],
                      const Colorindex iarray[]);
IRISGL_API void splfs(long n, const Scoord parray[][3],
                      const Colorindex iarray[]);
IRISGL_API void splf2(long n, const Coord parray[][2],
                      const Colorindex iarray[]);
IRISGL_API void splf2i(long n, const Icoord parray[][2],
                       const Colorindex iarray[]);
IRISGL_API void splf2s(long n, const Scoord parray[][2],
                       const Colorindex iarray[]);
IRISGL_API void bbox2(Screencoord xmin, Screencoord ymin, Coord x1, Coord y1,
                      Coord x2, Coord y2);
IRISGL_API void bbox2i(Screencoord xmin, Screencoord ymin, Icoord x1,
                       Icoord y1, Icoord x2, Icoord y2);
IRISGL_API void bbox2s(Screencoord xmin, Screencoord ymin, Scoord x1,
                       Scoord y1, Scoord x2, Scoord y2);
IRISGL_API void screenspace(void);
IRISGL_API void mapw(Object vobj, Screencoord sx, Screencoord sy, Coord *wx1,
                     Coord *wy1, Coord *wz1, Coord *wx2, Coord *wy2,
                     Coord *wz2);
IRISGL_API void mapw2(Object vobj, Screencoord sx, Screencoord sy, Coord *wx,
                      Coord *wy);

/* ------------------------------------------------------------------ */
/* Curves and patches                                                  */
/* ------------------------------------------------------------------ */

IRISGL_API void defbasis(long id, const Matrix mat);
IRISGL_API void curvebasis(short basisid);
IRISGL_API void curveprecision(short nsegments);
IRISGL_API void crv(const Coord geom[4][3]);
IRISGL_API void crvn(long n, const Coord geom[][3]);
IRISGL_API void rcrv(const Coord geom[4][4]);
IRISGL_API void rcrvn(long n, const Coord geom[][4]);
IRISGL_API void curveit(short iterationcount);
IRISGL_API void patchbasis(long uid, long vid);
IRISGL_API void patchprecision(long usegments, long vsegments);
IRISGL_API void patchcurves(long ucurves, long vcurves);
IRISGL_API void patch(const Matrix geomx, const Matrix geomy,
                      const Matrix geomz);
IRISGL_API void rpatch(const Matrix geomx, const Matrix geomy,
                       const Matrix geomz, const Matrix geomw);

/* ------------------------------------------------------------------ */
/* NURBS (IRIS-4D GL)                                                  */
/* ------------------------------------------------------------------ */

/* setnurbsproperty / getnurbsproperty */
#define N_PIXEL_TOLERANCE 1
#define N_CULLING 2
#define N_DISPLAY 3
#define N_ERRORCHECKING 4
#define N_SUBDIVISIONS 5
#define N_S_STEPS 6
#define N_T_STEPS 7
#define N_TILES 8
#define N_TMP1 9
#define N_TMP2 10
#define N_TMP3 11
#define N_TMP4 12
#define N_TMP5 13
#define N_TMP6 14

/* values of N_DISPLAY */
#define N_FILL 1.0
#define N_OUTLINE_POLY 2.0
#define N_OUTLINE_PATCH 5.0
#define N_ISOLINE_S 12.0

/* control point types: (kind << 6) | (coordinates << 2) | rational */
#define N_ST 0x8
#define N_STW 0xd
#define N_XYZ 0x4c
#define N_XYZW 0x51
#define N_TEX 0x88
#define N_TEXW 0x8d
#define N_RGBA 0xd0
#define N_RGBAW 0xd5
#define N_P2D 0x8
#define N_P2DR 0xd
#define N_V3D 0x4c
#define N_V3DR 0x51
#define N_T2D 0x88
#define N_T2DR 0x8d
#define N_C4D 0xd0
#define N_C4DR 0xd5

IRISGL_API void bgnsurface(void);
IRISGL_API void endsurface(void);
IRISGL_API void nurbssurface(long scount, const double sknot[], long tcount,
                             const double tknot[], long soffset,
                             long toffset, const double ctlarray[],
                             long sorder, long torder, long type);
IRISGL_API void bgntrim(void);
IRISGL_API void endtrim(void);
IRISGL_API void pwlcurve(long n, const double data[], long offset,
                         long type);
IRISGL_API void nurbscurve(long knot_count, const double knots[],
                           long offset, const double ctlarray[], long order,
                           long type);
IRISGL_API void bgncurve(void);
IRISGL_API void endcurve(void);
IRISGL_API void setnurbsproperty(long property, float value);
IRISGL_API void getnurbsproperty(long property, float *value);

/* ------------------------------------------------------------------ */
/* Object editing                                                      */
/* ------------------------------------------------------------------ */

IRISGL_API void editobj(Object obj);
IRISGL_API void maketag(Tag t);
IRISGL_API Tag gentag(void);
IRISGL_API Boolean istag(Tag t);
IRISGL_API void deltag(Tag t);
IRISGL_API void objinsert(Tag t);
IRISGL_API void objdelete(Tag tag1, Tag tag2);
IRISGL_API void objreplace(Tag t);
IRISGL_API void chunksize(long chunk);
IRISGL_API void compactify(Object obj);

/* ---- newtag and callfunc ------------------------------------------ */
IRISGL_API void newtag(Tag newtag, Tag oldtag, Offset offset);
/* callfunc(3G), GL2: fctn(nargs, arg1, ..., argn) when the object runs
 * (in immediate mode: now).  The arguments are longs, as the page
 * declares them (pass 5L, not 5, where long is 64 bits); at most 10.
 * C only. */
IRISGL_API void callfunc(int (*fctn)(), long nargs, ...);
/* ---- end of newtag and callfunc ----------------------------------- */

/* ------------------------------------------------------------------ */
/* Picking, selection and feedback                                     */
/* ------------------------------------------------------------------ */

IRISGL_API void pick(short buffer[], long numnames);
IRISGL_API long endpick(short buffer[]);
IRISGL_API void picksize(short deltax, short deltay);
IRISGL_API void gselect(short buffer[], long numnames);
IRISGL_API long endselect(short buffer[]);
IRISGL_API void initnames(void);
IRISGL_API void loadname(short name);
IRISGL_API void pushname(short name);
IRISGL_API void popname(void);

/* The feedback buffer holds 16-bit values, as on the IRIS-4D G models
 * (docs/design.md): items start with one of these tokens (the library's
 * own values; SGI's are not known).  A point or line is its token and
 * its vertices; a polygon is its token, the vertex count and the
 * vertices; a passthrough is its token and the value.  Each vertex is
 * IRISGL_FB_VERTEX_SIZE values: window x, y (pixels), z (the z-buffer
 * value's top 16 bits), then red, green, blue, alpha 0..255 (colour-map
 * windows: the colour index, 0, 0, 0). */
#define IRISGL_FB_POINT 0x7f01
#define IRISGL_FB_LINE 0x7f02
#define IRISGL_FB_POLYGON 0x7f03
#define IRISGL_FB_PASSTHROUGH 0x7f04
#define IRISGL_FB_VERTEX_SIZE 7

IRISGL_API void feedback(void *buffer, long size);
IRISGL_API long endfeedback(void *buffer);
IRISGL_API void passthrough(short token);

/* ---- transformed points and hit codes ----------------------------- */
/* xfpt(3G), GL2: in feedback mode the point times the current matrix is
 * saved, unclipped: IRISGL_FB_XFPT, then x, y, z, w of the 4-D result,
 * each a 32-bit float taking two shorts of the buffer in the host's
 * memory order (so *(float *)&buffer[i] reads it).  Elsewhere xfpt does
 * nothing.  The IRIS-4D dropped xfpt; this follows the GL2 page. */
#define IRISGL_FB_XFPT 0x7f05
IRISGL_API void xfpt(Coord x, Coord y, Coord z);
IRISGL_API void xfpti(Icoord x, Icoord y, Icoord z);
IRISGL_API void xfpts(Scoord x, Scoord y, Scoord z);
IRISGL_API void xfpt2(Coord x, Coord y);
IRISGL_API void xfpt2i(Icoord x, Icoord y);
IRISGL_API void xfpt2s(Scoord x, Scoord y);
IRISGL_API void xfpt4(Coord x, Coord y, Coord z, Coord w);
IRISGL_API void xfpt4i(Icoord x, Icoord y, Icoord z, Icoord w);
IRISGL_API void xfpt4s(Scoord x, Scoord y, Scoord z, Scoord w);
/* gethitcode(3G): one bit per clipping plane a primitive crossed while
 * picking or selecting. */
#define IRISGL_HIT_LEFT 0x01
#define IRISGL_HIT_RIGHT 0x02
#define IRISGL_HIT_BOTTOM 0x04
#define IRISGL_HIT_TOP 0x08
#define IRISGL_HIT_NEAR 0x10
#define IRISGL_HIT_FAR 0x20
IRISGL_API long gethitcode(void);
IRISGL_API void clearhitcode(void);
/* ---- end of transformed points and hit codes ---------------------- */

/* ------------------------------------------------------------------ */
/* Not on the IRIS-4D/70G: each warns once and does nothing; getgdesc  */
/* answers 0 for GD_BITS_STENCIL, GD_BITS_ACBUF and GD_TEXTURE          */
/* ------------------------------------------------------------------ */

#define GD_BITS_ACBUF 70
#define GD_BITS_ACBUF_HW 71
#define GD_BITS_STENCIL 72
#define GD_TEXTURE 80

/* stencil */
#define ST_KEEP 0
#define ST_ZERO 1
#define ST_REPLACE 2
#define ST_INCR 3
#define ST_DECR 4
#define ST_INVERT 5
#define SF_NEVER 0
#define SF_LESS 1
#define SF_EQUAL 2
#define SF_LEQUAL 3
#define SF_GREATER 4
#define SF_NOTEQUAL 5
#define SF_GEQUAL 6
#define SF_ALWAYS 7

/* acbuf */
#define AC_CLEAR 0
#define AC_ACCUMULATE 1
#define AC_CLEAR_ACCUMULATE 2
#define AC_RETURN 3
#define AC_MULT 4
#define AC_ADD 5

/* texture definitions and environments */
#define TX_MINFILTER 0x100
#define TX_MAGFILTER 0x200
#define TX_WRAP 0x300
#define TX_WRAP_S 0x310
#define TX_WRAP_T 0x320
#define TX_POINT 0x110
#define TX_BILINEAR 0x220
#define TX_MIPMAP 0x120
#define TX_REPEAT 0x301
#define TX_CLAMP 0x302
#define TX_NULL 0x000
#define TX_TEXTURE_0 0
#define TV_MODULATE 0x101
#define TV_BLEND 0x102
#define TV_DECAL 0x103
#define TV_COLOR 0x200
#define TV_NULL 0x000
#define TV_ENV0 0
#define TX_S 0
#define TX_T 1
#define TG_OFF 0
#define TG_ON 1
#define TG_CONTOUR 2
#define TG_LINEAR 3
#define TG_SPHEREMAP 4

IRISGL_API void stensize(long planes);
IRISGL_API void stencil(long enable, unsigned long ref, long func,
                        unsigned long mask, long fail, long pass,
                        long zpass);
IRISGL_API void sclear(unsigned long sval);
IRISGL_API void swritemask(unsigned long mask);
IRISGL_API void acsize(long planes);
IRISGL_API void acbuf(long op, float value);
IRISGL_API void texdef2d(long index, long nc, long width, long height,
                         const unsigned long image[], long np,
                         const float props[]);
IRISGL_API void tevdef(long index, long np, const float props[]);
IRISGL_API void texbind(long target, long index);
IRISGL_API void tevbind(long target, long index);
IRISGL_API void texgen(long coord, long mode, const float params[]);
IRISGL_API void t2d(const double v[2]);
IRISGL_API void t2f(const float v[2]);
IRISGL_API void t2i(const long v[2]);
IRISGL_API void t2s(const short v[2]);
IRISGL_API void t3d(const double v[3]);
IRISGL_API void t3f(const float v[3]);
IRISGL_API void t3i(const long v[3]);
IRISGL_API void t3s(const short v[3]);
IRISGL_API void t4d(const double v[4]);
IRISGL_API void t4f(const float v[4]);
IRISGL_API void t4i(const long v[4]);
IRISGL_API void t4s(const short v[4]);

/* ---- later IRIS-4D drawing features: smooth lines, polygon offset,
 *      the blend colour and dithering ------------------------------- */
#define DT_OFF 0
#define DT_ON 1
IRISGL_API void smoothline(long mode);
IRISGL_API void displacepolygon(float scalefactor);
IRISGL_API void blendcolor(float red, float green, float blue, float alpha);
IRISGL_API void dither(long mode);
/* ---- end of later IRIS-4D drawing features ------------------------ */
/* --- not on the 70G: multisample, stereo, video, GLX, DGL, sub-loads --- */
/* Each warns once and does nothing; queries answer "none" (dglopen and
 * getvideo -1, GLXgetconfig NULL, GLXlink/GLXunlink/GLXwinset -1,
 * getmultisample and istexloaded 0). */

/* SGI's <gl/glws.h> mixed-mode configuration record; struct _XDisplay is
 * Xlib's Display, so no X header is needed here. */
typedef struct {
    int buffer;
    int mode;
    int arg;
} GLXconfig;
struct _XDisplay;

IRISGL_API long dglopen(String svname, long type);
IRISGL_API void dglclose(long serverid);
IRISGL_API long getvideo(long reg);
IRISGL_API void setvideo(long reg, long value);
IRISGL_API void videocmd(long cmd);
IRISGL_API GLXconfig *GLXgetconfig(struct _XDisplay *dpy, int screen,
                                   GLXconfig *desc);
IRISGL_API int GLXlink(struct _XDisplay *dpy, GLXconfig *conf);
IRISGL_API int GLXunlink(struct _XDisplay *dpy, unsigned long window);
IRISGL_API int GLXwinset(struct _XDisplay *dpy, unsigned long window);
IRISGL_API void subtexload(long target, long id, float s0, float s1,
                           float t0, float t1, long numwords,
                           const unsigned long texture[],
                           unsigned long flags);
IRISGL_API void fbsubtexload(long x, long y, long target, long id,
                             float s0, float s1, float t0, float t1,
                             unsigned long flags);
IRISGL_API long istexloaded(long target, long id);
IRISGL_API void texdef3d(long index, long nc, long width, long height,
                         long depth, const unsigned long image[], long np,
                         const float props[]);
IRISGL_API void tlutdef(long index, long nc, long len,
                        const unsigned long table[], long np,
                        const float props[]);
IRISGL_API void tlutbind(long target, long index);
IRISGL_API void fogvertex(long mode, const float params[]);
IRISGL_API void scrsubdivide(long mode, const float params[]);
IRISGL_API long getmultisample(void);
IRISGL_API void multisample(Boolean enable);
IRISGL_API void msalpha(long mode);
IRISGL_API void msmask(float mask, Boolean inverse);
IRISGL_API void mspattern(long pattern);
IRISGL_API void mssize(long samples, long zsize, long ssize);
IRISGL_API void mssample(long sample);
IRISGL_API void leftbuffer(Boolean b);
IRISGL_API void rightbuffer(Boolean b);
IRISGL_API void monobuffer(void);
IRISGL_API void stereobuffer(void);
IRISGL_API void ilbuffer(unsigned long count);
IRISGL_API void ildraw(unsigned long buffer);
/* --- end of not on the 70G: multisample, stereo, video, GLX, DGL --- */

/* ------------------------------------------------------------------ */
/* Names outside SGI's 4D gl.h: GL2 calls and SGI libgl helpers        */
/* ------------------------------------------------------------------ */
/* Period programs call these although the 4D gl.h does not declare
 * them (GL2's gl.h did, or SGI's libgl exported them undocumented);
 * docs/api-coverage.md, "Names outside SGI's 4D gl.h", says what each
 * does here. */

/* getfonttype */
#define FT_RASTER 0
#define FT_LFONT 1

/* GL2's gl.h name for pop-up colour 1 (the 4D's PUP_COLOR), which GL2
 * programs pass to pupcolor */
#define PUP_CURSOR 1

/* matrices: tenths of degrees; the inverse of a singular matrix warns
 * and leaves the result as it was */
IRISGL_API void gl_sincos(Angle angle, float *sine, float *cosine);
IRISGL_API void gl_invertmat(const Matrix m, Matrix out);
IRISGL_API void gl_invert4d(Matrix out, const Matrix m);
/* windows: the gid of the topmost window at a screen point, 0 if none */
IRISGL_API long gl_winat(Screencoord x, Screencoord y);
IRISGL_API long winat(void);
/* input and host line (no effect headless) */
IRISGL_API void devport(Device dev, long portno);
IRISGL_API Boolean setfastcom(void);
IRISGL_API Boolean setslowcom(void);
IRISGL_API void set_dither(long mode);
/* fonts, depth, colour */
IRISGL_API long getfonttype(void);
IRISGL_API void lgetdepth(long *near, long *far);
IRISGL_API void mapcolors(Colorindex first, Colorindex last,
                          const short r[], const short g[],
                          const short b[]);
IRISGL_API void pupcolor(long c);
/* shapes: npolys shapes of nverts[k] vertices each, one after another */
IRISGL_API void polygonlist(long npolys, const long nverts[],
                            const Coord p[][3]);
IRISGL_API void polylinelist(long nlines, const long nverts[],
                             const Coord p[][3]);
/* elliptical arcs: radii along x and y, angles as arc's */
IRISGL_API void arcx(Coord x, Coord y, Coord xradius, Coord yradius,
                     Angle startang, Angle endang);
IRISGL_API void arcxi(Icoord x, Icoord y, Icoord xradius, Icoord yradius,
                      Angle startang, Angle endang);
IRISGL_API void arcxs(Scoord x, Scoord y, Scoord xradius, Scoord yradius,
                      Angle startang, Angle endang);
IRISGL_API void arcxf(Coord x, Coord y, Coord xradius, Coord yradius,
                      Angle startang, Angle endang);
IRISGL_API void arcxfi(Icoord x, Icoord y, Icoord xradius, Icoord yradius,
                       Angle startang, Angle endang);
IRISGL_API void arcxfs(Scoord x, Scoord y, Scoord xradius, Scoord yradius,
                       Angle startang, Angle endang);
/* --- end of names outside SGI's 4D gl.h --- */

/* ------------------------------------------------------------------ */
/* Extensions (irisgl_*): headless output and framebuffer access       */
/* ------------------------------------------------------------------ */

/* Writes the current window's visible frame to path (.png or .exr, chosen
 * by the extension).  The file appears complete or not at all.  Returns 0
 * on success, -1 on failure with a message on stderr. */
IRISGL_API int irisgl_save_frame(const char *path);

/* Sets the output path used by swapbuffers/gflush/gexit (overrides the
 * IRISGL_OUTPUT environment variable); NULL turns output off. */
IRISGL_API void irisgl_set_output(const char *path);

/* A view of the current window's framebuffer.  color holds width*height
 * pixels packed 0xAABBGGRR (red in the low byte) in an RGB window, colour
 * indices in a colour-map window (irisgl_rgba gives the colour shown),
 * row 0 at the bottom, the row stride being width; z holds the z-buffer
 * values (signed, in
 * [zmin, zmax]).  The pointers stay valid until the window is closed or
 * reconfigured. */
typedef struct irisgl_framebuffer {
    int width;
    int height;
    unsigned int *front;        /* the visible buffer */
    unsigned int *back;         /* equals front in single-buffer mode */
    int *z;
    long zmin;
    long zmax;
} irisgl_framebuffer;

/* Fills fb for the current window; returns 0, or -1 without a window. */
IRISGL_API int irisgl_get_framebuffer(irisgl_framebuffer *fb);

/* Routes warnings (one per kind, see the README) to fn instead of stderr;
 * fn == NULL restores stderr.  msg has no trailing newline. */
typedef void (*irisgl_warning_fn)(const char *msg, void *user);
IRISGL_API void irisgl_set_warning_handler(irisgl_warning_fn fn, void *user);

/* How many warnings have been reported (or suppressed as repeats). */
IRISGL_API long irisgl_warning_count(void);

/* ------------------------------------------------------------------ */
/* Extensions: model formats (lib/model/)                             */
/* ------------------------------------------------------------------ */

/*
 * Model formats (docs/format-shipcoord.md, docs/format-objdata.md,
 * docs/format-materials.md): the thesis's ship coordinate files (ADDNORM's
 * input), object data files (Appendix C: ADDNORM's output, OBJMAKER's
 * input) and the material library materials.lib.  addnorm and objmaker
 * are thin tools over these calls; a renderer reads models through them.
 *
 * Readers take a stdio stream and the name to use in messages.  They
 * return 0, or -1 with one line "name:line: what is wrong" in err (errlen
 * bytes, always NUL-terminated; err may be NULL).  What they return
 * belongs to the caller and is released with the matching _free call.
 * Models and libraries are plain data: read the fields, change the
 * numbers if you like, but do not resize the arrays.
 */
#include <stdio.h>

#define IRISGL_SNORM 0          /* polygon with one surface normal */
#define IRISGL_VNORM 1          /* polygon with a normal at each vertex */
#define IRISGL_NONE ((size_t)-1)

#define IRISGL_ITEM_COMMENT 0   /* a '#' line, kept verbatim */
#define IRISGL_ITEM_MATERIAL 1  /* a Material line and its name */
#define IRISGL_ITEM_POLYGON 2   /* a vnorm or snorm polygon */

/* ADDNORM's defaults: vertices within 1e-4 m are shared; no crease. */
#define IRISGL_DEFAULT_TOLERANCE 1e-4
#define IRISGL_NO_CREASE 180.0

typedef struct irisgl_vertex {
    float pos[3];
    float normal[3];    /* unit vertex normal; IRISGL_SNORM: the surface
                           normal; before normals are computed: 0 0 0 */
} irisgl_vertex;

typedef struct irisgl_polygon {
    int kind;           /* IRISGL_SNORM or IRISGL_VNORM */
    long line;          /* line of its vnorm/snorm keyword */
    size_t first;       /* its first vertex in irisgl_model.vertices */
    size_t count;       /* its vertex count, >= 3 */
    float normal[3];    /* unit surface normal (object data: the one
                           given, or the mean of the vertex normals) */
    size_t area;        /* smoothing group (ship coordinates only) */
    size_t inside;      /* its inside point in irisgl_model.inside, or
                           IRISGL_NONE (object data) */
    size_t material;    /* the Material item in force, an index into
                           irisgl_model.items, or IRISGL_NONE */
} irisgl_polygon;

/* One element of the file, in file order, so that comments and Material
 * lines are written back where they were. */
typedef struct irisgl_item {
    int type;           /* IRISGL_ITEM_* */
    long line;          /* where it starts */
    char *text;         /* COMMENT: the whole line; MATERIAL: the name as
                           written; POLYGON: NULL */
    size_t polygon;     /* POLYGON: index into irisgl_model.polygons */
    long libindex;      /* MATERIAL: 1-based entry in the material library
                           after irisgl_model_bind_materials, else 0 */
} irisgl_item;

typedef struct irisgl_model {
    char *name;                 /* the name messages use */
    irisgl_item *items;
    size_t nitems;
    irisgl_polygon *polygons;
    size_t npolygons;
    irisgl_vertex *vertices;
    size_t nvertices;
    float *inside;              /* ninside points, x y z each */
    size_t ninside;
} irisgl_model;

/* Reads a ship coordinate file (no normals yet). */
IRISGL_API int irisgl_shipcoord_read(FILE *fp, const char *name,
                                     irisgl_model **out, char *err,
                                     size_t errlen);
/* Opens path and reads it as a ship coordinate file. */
IRISGL_API int irisgl_shipcoord_load(const char *path, irisgl_model **out,
                                     char *err, size_t errlen);

/* ADDNORM: unit surface normals (Newell's method) facing away from each
 * polygon's inside point (right-hand rule without one), then vertex
 * normals averaged over the polygons of the same Area with a vertex
 * within tolerance metres, only those whose surface normal is within
 * crease_deg degrees of the polygon's own (IRISGL_NO_CREASE: all).  A
 * degenerate polygon is an error.  docs/format-shipcoord.md. */
IRISGL_API int irisgl_model_compute_normals(irisgl_model *m,
                                            double tolerance,
                                            double crease_deg, char *err,
                                            size_t errlen);

/* Reads an object data file (Appendix C). */
IRISGL_API int irisgl_objdata_read(FILE *fp, const char *name,
                                   irisgl_model **out, char *err,
                                   size_t errlen);
/* Opens path and reads it as an object data file. */
IRISGL_API int irisgl_objdata_load(const char *path, irisgl_model **out,
                                   char *err, size_t errlen);

/* Writes m as object data (comments, Material lines, vnorm and snorm
 * polygons with their normals).  Returns 0, or -1 on a write error. */
IRISGL_API int irisgl_objdata_write(FILE *fp, const irisgl_model *m,
                                    char *err, size_t errlen);

IRISGL_API void irisgl_model_free(irisgl_model *m);

/* A material of materials.lib: the properties lmdef(DEFMATERIAL) takes. */
typedef struct irisgl_material {
    char *name;
    long line;          /* line of its "material" keyword */
    float emission[3];
    float ambient[3];
    float diffuse[3];
    float specular[3];
    float shininess;    /* 0..128 */
    float alpha;        /* 0..1, default 1 */
} irisgl_material;

typedef struct irisgl_matlib {
    char *name;
    irisgl_material *materials; /* in file order */
    size_t count;
} irisgl_matlib;

IRISGL_API int irisgl_matlib_read(FILE *fp, const char *name,
                                  irisgl_matlib **out, char *err,
                                  size_t errlen);
IRISGL_API int irisgl_matlib_load(const char *path, irisgl_matlib **out,
                                  char *err, size_t errlen);
IRISGL_API void irisgl_matlib_free(irisgl_matlib *lib);

/* The 1-based position of the material called name (case-insensitive),
 * or 0.  This position is the lmdef index objmaker uses. */
IRISGL_API long irisgl_matlib_find(const irisgl_matlib *lib,
                                   const char *name);

/* Fills props with EMISSION r g b AMBIENT .. DIFFUSE .. SPECULAR ..
 * SHININESS s ALPHA a LMNULL, ready for lmdef(DEFMATERIAL, k, n, props);
 * returns n (IRISGL_MATERIAL_NPROPS). */
#define IRISGL_MATERIAL_NPROPS 21
IRISGL_API int irisgl_material_props(const irisgl_material *mat,
                                     float props[IRISGL_MATERIAL_NPROPS]);

/* Looks every Material item of m up in lib, setting its libindex; an
 * unknown name is "name:line: unknown material 'x'". */
IRISGL_API int irisgl_model_bind_materials(irisgl_model *m,
                                           const irisgl_matlib *lib,
                                           char *err, size_t errlen);

/* OBJMAKER's options; all-zero gives the defaults. */
typedef struct irisgl_objmaker_options {
    const char *function;   /* drawing function, default "buildship"; the
                               materials function is <function>_materials */
    const char *source;     /* named in the header comment; NULL: m->name */
    int prototypes;         /* ANSI prototypes instead of K&R (for C99+) */
    int thesis_order;       /* surface normal just before pclos(), as in
                               Figure 4.4, instead of before the first
                               vertex */
} irisgl_objmaker_options;

/* 1 if name can be objmaker's function name: a C identifier that is
 * neither a C keyword nor "xyznormal"; else 0. */
IRISGL_API int irisgl_objmaker_valid_function(const char *name);

/* OBJMAKER: writes C source drawing m with the thesis's calls.  lib may
 * be NULL when m has no Material lines.  Fails (writing nothing) on an
 * unknown material or a bad function name; -1 also on a write error. */
IRISGL_API int irisgl_objmaker_write(FILE *fp, const irisgl_model *m,
                                     const irisgl_matlib *lib,
                                     const irisgl_objmaker_options *opt,
                                     char *err, size_t errlen);

/* ------------------------------------------------------------------ */
/* Extensions: the library's version                                  */
/* ------------------------------------------------------------------ */

/* The library's release, "MAJOR.MINOR.PATCH"; compare it with
 * IRISGL_VERSION_STRING to catch a header/library mismatch. */
IRISGL_API const char *irisgl_version(void);

/* ------------------------------------------------------------------ */
/* Extensions: temporary files (lib/output/tempfile.c)                */
/* ------------------------------------------------------------------ */

/*
 * Temporary files: the one registry the library's frame writer and the
 * tools share.  A file is written under a hidden temporary name next to
 * its target ("dir/.name.XXXXXX") and renamed into place when complete.
 * While a temporary exists it is registered, and SIGINT, SIGTERM and
 * SIGHUP remove every registered file before the process dies of the
 * signal (status 128 + signal).  The handler is installed, the first
 * time a temporary is made, only for a signal whose disposition is still
 * the default; a program with its own handler calls
 * irisgl_tempfile_cleanup from it.  Names are malloc'd: free() them.
 */

/* Creates the empty temporary for path (mode 0666 minus the umask) and
 * returns its descriptor, with its name in *name; -1 with errno set. */
IRISGL_API int irisgl_tempfile_create(const char *path, char **name);

/* Renames the temporary name over path and unregisters it; 0, or -1 with
 * errno set and name still registered. */
IRISGL_API int irisgl_tempfile_commit(const char *name, const char *path);

/* Removes the file name and unregisters it. */
IRISGL_API void irisgl_tempfile_discard(const char *name);

/* Registers (0, or -1 out of memory) / unregisters a file made some
 * other way (e.g. a hard-link backup), without touching it. */
IRISGL_API int irisgl_tempfile_register(const char *name);
IRISGL_API void irisgl_tempfile_forget(const char *name);

/* Removes every registered file; async-signal-safe. */
IRISGL_API void irisgl_tempfile_cleanup(void);

/* Like irisgl_save_frame, but leaves the complete frame in a registered
 * temporary next to path, its name in *name, for the caller to rename
 * into place with irisgl_tempfile_commit (or discard): a set of files can
 * then be written all or nothing.  0, or -1 with a message on stderr. */
IRISGL_API int irisgl_save_frame_temp(const char *path, char **name);

/* --- frame size limit ------------------------------------------------ */
/* The largest frame the image writers take (PNG and EXR): at most
 * IRISGL_IMAGE_MAX_PIXELS pixels (1 GiB of RGBA).  A larger window still
 * draws, but its frames cannot be written: the library warns at winopen
 * when output is on, and a tool checks its size before drawing. */
#define IRISGL_IMAGE_MAX_PIXELS (1L << 28)
/* --- end of frame size limit --- */

/* Sets a function run first when SIGINT, SIGTERM or SIGHUP reaches the
 * registry's handler, before the temporaries are removed (e.g. to say
 * how far a run got, with write(2)); it must be async-signal-safe.
 * NULL removes it.  Also installs the handlers. */
typedef void (*irisgl_signal_fn)(int sig);
IRISGL_API void irisgl_tempfile_on_signal(irisgl_signal_fn fn);

/* Installs the signal handlers now (as making a temporary does). */
IRISGL_API void irisgl_tempfile_watch_signals(void);

/* ------------------------------------------------------------------ */
/* Extensions: drawing threads (lib/bands/threads.c)                  */
/* ------------------------------------------------------------------ */

/*
 * Parallel rasterization: polygons, lines, points and clears are drawn by
 * n threads, each owning bands of the framebuffer, with pixels exactly
 * those drawn by one thread.  Every readback, frame written, gflush,
 * finish, swapbuffers and irisgl_get_framebuffer waits for the drawing
 * before it; framebuffer pointers show drawing up to the last such call.
 */

/* Sets how many threads draw (1 draws on the calling thread), after the
 * drawing already done; the default is IRISGL_THREADS, or else the cores
 * the process may use.  n outside 1..1024 is one warning, ignored. */
IRISGL_API void irisgl_set_threads(int n);

/* How many threads draw. */
IRISGL_API int irisgl_get_threads(void);

/* ------------------------------------------------------------------ */
/* 64-bit out-parameters                                               */
/* ------------------------------------------------------------------ */

/* On the IRIS `long` was 32 bits, the size of an int, and period code
 * passes the address of an int (or of a long) to the calls whose
 * out-parameters SGI typed long *: on LP64 a store through a long *
 * would write 8 bytes into a 4-byte int.  Each such call is therefore a
 * function-like macro that hands the library the size of every variable
 * the caller passed, and the library stores 2, 4 or 8 bytes as that
 * variable needs.  The exported functions keep SGI's signatures: a call
 * through a function pointer, `(getsize)(&x, &y)`, or from FORTRAN
 * reaches them directly.  IRISGL_NO_SIZED_OUT, defined before the
 * include, turns the macros off.  The macros use neither # nor ##, so
 * they work under a traditional preprocessor and in C++.
 * docs/porting.md, "64-bit", explains the design and how to add a call:
 * a call whose out-parameters are all long * is one line below. */
typedef void (*irisgl_out2_fn)(long *a, long *b);
typedef void (*irisgl_out4_fn)(long *a, long *b, long *c, long *d);
typedef void (*irisgl_outn_fn)(long *array);

/* Calls call with two longs and stores each into the caller's variable
 * of a_size (b_size) bytes; a NULL pointer is skipped. */
IRISGL_API void irisgl_sized_out2(irisgl_out2_fn call, void *a,
                                  size_t a_size, void *b, size_t b_size);

/* The same with four longs. */
IRISGL_API void irisgl_sized_out4(irisgl_out4_fn call, void *a,
                                  size_t a_size, void *b, size_t b_size,
                                  void *c, size_t c_size, void *d,
                                  size_t d_size);

/* Calls call with an array of n longs and stores them into the caller's
 * array of n elements of element_size bytes each. */
IRISGL_API void irisgl_sized_outn(irisgl_outn_fn call, size_t n,
                                  void *array, size_t element_size);

/* getcursor, whose Boolean (long) is stored in b_size bytes. */
IRISGL_API void irisgl_sized_getcursor(short *index, Colorindex *color,
                                       Colorindex *wtm, void *b,
                                       size_t b_size);

/* lrectread and lrectwrite with the size of the array's elements: a
 * 4-byte element holds one 32-bit pixel, as an unsigned long did on the
 * IRIS; any other size is taken as unsigned long, as by the plain calls
 * (so an unsigned long array, or a two-dimensional one, is unchanged). */
IRISGL_API long irisgl_sized_lrectread(Screencoord x1, Screencoord y1,
                                       Screencoord x2, Screencoord y2,
                                       void *parray, size_t element_size);
IRISGL_API void irisgl_sized_lrectwrite(Screencoord x1, Screencoord y1,
                                        Screencoord x2, Screencoord y2,
                                        const void *parray,
                                        size_t element_size);
/* readdisplay and gethgram by the same rule for their unsigned long
 * arrays. */
IRISGL_API long irisgl_sized_readdisplay(Screencoord x1, Screencoord y1,
                                         Screencoord x2, Screencoord y2,
                                         void *parray, size_t element_size,
                                         unsigned long hints);
IRISGL_API void irisgl_sized_gethgram(void *hist, size_t element_size);

/* The shapes: call is the real function, a, b, ... the caller's
 * pointers, n the length of an array out-parameter. */
#define IRISGL_SIZED_OUT2(call, a, b) \
    irisgl_sized_out2((call), (a), sizeof *(a), (b), sizeof *(b))
#define IRISGL_SIZED_OUT4(call, a, b, c, d) \
    irisgl_sized_out4((call), (a), sizeof *(a), (b), sizeof *(b), \
                      (c), sizeof *(c), (d), sizeof *(d))
#define IRISGL_SIZED_OUTN(call, n, array) \
    irisgl_sized_outn((call), (n), (array), sizeof *(array))

#ifndef IRISGL_NO_SIZED_OUT

/* The calls with long-typed out-parameters. */
#define getsize(x, y)           IRISGL_SIZED_OUT2(getsize, x, y)
#define getorigin(x, y)         IRISGL_SIZED_OUT2(getorigin, x, y)
#define lgetdepth(n, f)         IRISGL_SIZED_OUT2(lgetdepth, n, f)
#define getscrbox(l, r, b, t)   IRISGL_SIZED_OUT4(getscrbox, l, r, b, t)
#define getcursor(index, color, wtm, b) \
    irisgl_sized_getcursor((index), (color), (wtm), (b), sizeof *(b))

/* The calls with pixel arrays SGI typed unsigned long. */
#define lrectread(x1, y1, x2, y2, parray) \
    irisgl_sized_lrectread((x1), (y1), (x2), (y2), (parray), sizeof *(parray))
#define lrectwrite(x1, y1, x2, y2, parray) \
    irisgl_sized_lrectwrite((x1), (y1), (x2), (y2), (parray), \
                            sizeof *(parray))
#define readdisplay(x1, y1, x2, y2, parray, hints) \
    irisgl_sized_readdisplay((x1), (y1), (x2), (y2), (parray), \
                             sizeof *(parray), (hints))
#define gethgram(hist) irisgl_sized_gethgram((hist), sizeof *(hist))
#endif /* IRISGL_NO_SIZED_OUT */

#ifdef IRISGL_NO_GENERIC_TYPES
#undef Boolean
#undef Object
#undef String
#endif

#ifdef __cplusplus
}
#endif

#endif /* IRISGL_H */
