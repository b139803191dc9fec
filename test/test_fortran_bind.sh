#!/bin/sh
# SPDX-License-Identifier: MIT
# test_fortran_bind.sh - the FORTRAN binding against the header it is
# generated from: every IRIS GL call has a FORTRAN entry (or a recorded
# reason it has none), the libraries export exactly those entries,
# include/fgl.h and include/fdevice.h are current and give every constant
# the C value in fixed and free form, the names are SGI's, and a
# declaration the generator cannot bind fails here by name instead of
# breaking the build.  Run from the top of the tree as test/run.sh does.
BUILD=${BUILD:-build}
CC=${CC:-cc}
FC=${FC:-gfortran}
PYTHON=${PYTHON:-python3}
. test/tap.sh
GEN="$PYTHON tools/fortran/genbind.py"

# --- every call bound or excused -----------------------------------------
if $GEN include/irisgl.h --check >"$T/check" 2>&1; then
    ok "every IRIS GL call of irisgl.h has a FORTRAN entry or a reason"
else
    while IFS= read -r line; do
        notok "FORTRAN binding: $line"
    done <"$T/check"
fi
$GEN include/irisgl.h --list "$T/list" || notok "genbind.py --list runs"

# --- what the libraries export ---------------------------------------------
grep -v '^#' "$T/list" | awk -F'\t' '$2 != "-" { print $2 "_" }' |
    sort >"$T/want"
nm -D --defined-only "$BUILD/libirisgl.so" | awk '$3 ~ /_$/ { print $3 }' |
    sort >"$T/so"
nm "$BUILD/libirisgl.a" 2>/dev/null | awk '$2 == "T" && $3 ~ /_$/ { print $3 }' |
    sort >"$T/a"
if cmp -s "$T/want" "$T/so" && [ -s "$T/want" ]; then
    ok "libirisgl.so exports the $(wc -l <"$T/want") FORTRAN entries, no other"
else
    notok "libirisgl.so exports the FORTRAN entries, no other" \
        "$(diff "$T/want" "$T/so" | sed -n '1,12p')"
fi
check "libirisgl.a holds the same FORTRAN entries" cmp -s "$T/want" "$T/a"

# --- include/fgl.h and include/fdevice.h are current --------------------
$GEN include/irisgl.h --fgl "$T/fgl.h" --fdevice "$T/fdevice.h"
for f in fgl fdevice; do
    if cmp -s "$T/$f.h" "include/$f.h"; then
        ok "include/$f.h is current with include/irisgl.h"
    else
        notok "include/$f.h is current with include/irisgl.h" \
            "run make to regenerate it:" \
            "$(diff "include/$f.h" "$T/$f.h" | sed -n '1,8p')"
    fi
done

# --- every constant has its C value, in fixed and in free form ----------
grep '^#const' "$T/list" | cut -f2,3 >"$T/consts"
{
    echo '#include <stdio.h>'
    echo '#include "irisgl.h"'
    echo 'int main(void) {'
    while IFS='	' read -r c f; do
        printf '    printf("%s %%.6g\\n", (double)(%s));\n' "$f" "$c"
    done <"$T/consts"
    echo '    return 0; }'
} >"$T/cvals.c"
{
    echo '      program fvals'
    echo "      include 'fgl.h'"
    echo "      include 'fdevice.h'"
    while IFS='	' read -r c f; do
        echo "      call show('$f', real($f, 8))"
    done <"$T/consts"
    echo '      end'
    echo '      subroutine show(n, v)'
    echo '      character*(*) n'
    echo '      real*8 v'
    echo "      write(*, '(A,1X,G0)') n, v"
    echo '      end'
} >"$T/fvals.f"
# shellcheck disable=SC2086
if $CC -Iinclude -o "$T/cvals" "$T/cvals.c" 2>"$T/fvals.err" &&
    "$T/cvals" >"$T/c.out" &&
    $FC -Iinclude -o "$T/fvals" "$T/fvals.f" 2>"$T/fvals.err" &&
    "$T/fvals" >"$T/f.raw"; then
    # G0 writes 1100.0000000000000 or -2.0000000000000000: as %g
    awk '{ printf "%s %.6g\n", $1, $2 }' "$T/f.raw" >"$T/f.out"
    if cmp -s "$T/c.out" "$T/f.out"; then
        ok "all $(wc -l <"$T/consts") FORTRAN PARAMETERs have the C values"
    else
        notok "the FORTRAN PARAMETERs have the C values" \
            "$(diff "$T/c.out" "$T/f.out" | sed -n '1,10p')"
    fi
else
    notok "fixed-form program with fgl.h and fdevice.h builds and runs" \
        "$(sed -n '1,10p' "$T/fvals.err")"
fi
printf '%s\n' 'program free' "  include 'fgl.h'" "  include 'fdevice.h'" \
    '  print *, LEFTMO, GDBNSR, LMNULL' 'end program free' >"$T/free.f90"
check "fgl.h and fdevice.h compile in free form too" \
    $FC -ffree-form -Iinclude -c "$T/free.f90" -o "$T/free.o"

# --- the names are SGI's ------------------------------------------------
# from the FORTRAN sections of the manual pages and SGI's fgl.h/fdevice.h,
# as real FORTRAN callers use them
while read -r c f; do
    got=$(awk -F'\t' -v c="$c" '$1 == c { print $2 }' "$T/list")
    [ -n "$got" ] || continue          # not declared (yet)
    if [ "$got" = "$f" ]; then
        ok "FORTRAN name of $c is $f"
    else
        notok "FORTRAN name of $c is $f" "generated: $got"
    fi
done <<'EOF_NAMES'
winopen winope
wintitle wintit
qdevice qdevic
unqdevice unqdev
qread qread
qtest qtest
qenter qenter
getsize getsiz
getorigin getori
prefsize prefsi
prefposition prefpo
keepaspect keepas
winconstraints wincon
doublebuffer double
singlebuffer single
RGBmode rgbmod
gconfig gconfi
swapbuffers swapbu
shademodel shadem
zbuffer zbuffe
mmode mmode
loadmatrix loadma
pushmatrix pushma
popmatrix popmat
translate transl
perspective perspe
lookat lookat
reshapeviewport reshap
getviewport getvie
mapcolor mapcol
cmov2 cmov2
charstr charst
strwidth strwid
deflinestyle deflin
setlinestyle setlin
rectwrite rectwr
lrectread lrectr
addtopup addtop
newpup newpup
logicop logico
closeobj closeo
makeobj makeob
getgdesc getgde
isqueued isqueu
getbutton getbut
EOF_NAMES
while read -r c f; do
    got=$(awk -F'\t' -v c="$c" '$1 == "#const" && $2 == c { print $3 }' \
        "$T/list")
    [ -n "$got" ] || continue
    if [ "$got" = "$f" ]; then
        ok "FORTRAN constant $c is $f"
    else
        notok "FORTRAN constant $c is $f" "generated: $got"
    fi
done <<'EOF_CONSTS'
LEFTMOUSE LEFTMO
RIGHTMOUSE RIGHTM
MIDDLEMOUSE MIDDLE
WINQUIT WINQUI
INPUTCHANGE INPTCH
WINCLOSE WINCLS
SPACEKEY SPACEK
RIGHTALTKEY RGHTAL
RIGHTARROWKEY RIGHTA
CURSORX CURSRX
NORMALDRAW NORMDR
MAGENTA MAGENT
GD_XPMAX GDXPMA
GD_BITS_NORM_SNG_RED GDBNSR
GD_BITS_NORM_DBL_CMODE GDBNDC
GD_BITS_CURSOR GDBCUR
GD_NVERTEX_POLY GDNVPO
MVIEWING MVIEWI
DEFMATERIAL DEFMAT
DEFLMODEL DEFLMO
ATTENUATION2 ATTEN2
LMC_COLOR LMCCOL
LO_XOR LOXOR
ZF_LEQUAL ZFLEQU
SRC_FRONT SRCFRO
EOF_CONSTS

# --- docs/api-coverage.md names each call's FORTRAN routine -------------
if [ -f docs/api-coverage.md ]; then
    if $GEN include/irisgl.h --check-coverage docs/api-coverage.md \
        >"$T/cov" 2>&1; then
        ok "docs/api-coverage.md's fortran column is the binding's names"
    else
        notok "docs/api-coverage.md's fortran column is the binding's names" \
            "$(sed -n '1,8p' "$T/cov")" "(make fortran-coverage fills it)"
    fi
fi

# --- a declaration the generator cannot bind fails here, by name --------
mkdir -p "$T/inc"
sed '/^#endif \/\* IRISGL_H \*\//d' include/irisgl.h >"$T/inc/irisgl.h"
cat >>"$T/inc/irisgl.h" <<'EOF_H'
IRISGL_API void fakecallback(void (*fn)(void));
IRISGL_API void fakelongs(long n, long *v);
IRISGL_API void fakevarargs(long n, ...);
IRISGL_API irisgl_framebuffer *fakestruct(void);
IRISGL_API void fakeout(char *buf);
IRISGL_API long fakebound(Scoord x, const float v[3], String s, Boolean b);
typedef unsigned short Fakeindex;
typedef Fakeindex Fakepair[2];
IRISGL_API void fakealias(Fakeindex i, const Fakepair p);
#define FAKE_FAMILY_ONE 1
#define FAKE_FAMILY_TWO 2  // a C++ comment
#define FAKE_FAMILY_TWO 2
#endif
EOF_H
$GEN "$T/inc/irisgl.h" --check >"$T/fake.check"
rc=$?
if [ $rc -eq 1 ] &&
    grep -q 'fakecallback: a function pointer argument; add a line for fakecallback to tools/fortran/calls.tab' "$T/fake.check" &&
    grep -q 'fakelongs: v is an array or pointer of C long of unknown length: give its element count as size2=' "$T/fake.check" &&
    grep -q 'fakevarargs: variable arguments' "$T/fake.check" &&
    grep -q 'fakestruct: returns irisgl_framebuffer \*' "$T/fake.check" &&
    grep -q 'fakeout: buf is a char \* the call may write: give string=1 (a string it reads) or outstr1=N' "$T/fake.check" &&
    ! grep -q fakebound "$T/fake.check"; then
    ok "unbindable declarations fail the check, each named with the fix"
else
    notok "unbindable declarations fail the check, each named with the fix" \
        "rc=$rc" "$(cat "$T/fake.check")"
fi
$GEN "$T/inc/irisgl.h" --c "$T/fake.c" --list "$T/fake.list"
# lib/ is one folder per stage; the binding finds their headers by name
lib_inc=$(for d in lib/*/; do printf -- '-I%s ' "${d%/}"; done)
# shellcheck disable=SC2086
check "the build still generates the binding (without them)" \
    $CC -std=c11 -Wall -Wextra -Werror -I"$T/inc" $lib_inc -c "$T/fake.c" \
    -o "$T/fake.o"
want='integer*4 function fakebo(x, v, s, length, b); integer*2 x; real v(3); character*(*) s; integer*4 length; logical b'
if grep -qF "$want" "$T/fake.list"; then
    ok "a new declaration is bound by the rules: $want"
else
    notok "a new declaration is bound by the rules" \
        "$(grep fakebound "$T/fake.list")"
fi
want='subroutine fakeal(i, p); integer*4 i; integer*2 p(2)'
if grep -qF "$want" "$T/fake.list"; then
    ok "typedefs of the header are followed: $want"
else
    notok "typedefs of the header are followed" \
        "$(grep fakealias "$T/fake.list")"
fi
cp tools/fortran/calls.tab "$T/calls.tab"
echo 'fakebound fakebd size9=1' >>"$T/calls.tab"
$GEN "$T/inc/irisgl.h" --calls "$T/calls.tab" --check >"$T/fake2.check"
if grep -q 'fakebound: calls.tab line [0-9]* names argument 9, which it does not have' \
    "$T/fake2.check"; then
    ok "a calls.tab line naming a missing argument fails the check"
else
    notok "a calls.tab line naming a missing argument fails the check" \
        "$(cat "$T/fake2.check")"
fi
if [ "$(grep -c 'FAKE_FAMILY_TWO' "$T/fake.list")" -ne 1 ] ||
    grep -q 'FAKEF1' "$T/fake.list" || ! grep -q 'FAKE_FAMILY_ONE.FAKEFO' \
    "$T/fake.list" || ! grep -q 'FAKE_FAMILY_TWO.FAKEFT' "$T/fake.list"; then
    notok "constants that clash when cut get SGI-style names" \
        "$(grep FAKE "$T/fake.list")"
else
    ok "constants that clash when cut get SGI-style names (FAKEFO, FAKEFT)"
fi
