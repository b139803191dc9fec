#!/bin/sh
# SPDX-License-Identifier: MIT
# test_tool_polish.sh - the tools as a new user meets them: an empty
# --output is a usage error, every line a tool prints on an error starts
# with its name (library warnings and FILE:LINE reports included), the
# bench programs' --help prints usage, exits 0 and writes no file, and
# make clean keeps a user's renders in out/.
BINDIR=${BINDIR:-bin}
BUILD=${BUILD:-build}
case $BINDIR in /*) ;; *) BINDIR=$PWD/$BINDIR ;; esac
case $BUILD in /*) ;; *) BUILD=$PWD/$BUILD ;; esac
. test/tap.sh

for tool in addnorm objmaker irisrender; do
    "$BINDIR/$tool" --output= scenes/bridge.scene >"$T/out" 2>"$T/err"
    rc=$?
    if [ $rc -eq 2 ] && grep -q "^$tool: empty output name" "$T/err" &&
       [ ! -s "$T/out" ]; then
        ok "$tool --output= (empty) is a usage error"
    else
        notok "$tool --output= (empty) is a usage error" "rc=$rc" "$(cat "$T/err")"
    fi
done

# every stderr line of a failing run names the program
prefixed() {       # NAME TOOL: every line of $T/err starts "TOOL: "
    if [ -s "$T/err" ] && ! grep -v "^$2: " "$T/err" | grep -q .; then ok "$1"
    else notok "$1" "$(cat "$T/err")"; fi
}
printf 'Inside-pt\n0 0 0\nvnorm\n3\n0 0 0\n1 0 0\n' > "$T/bad.ship"
"$BINDIR/addnorm" "$T/bad.ship" >/dev/null 2>"$T/err"
prefixed "addnorm's FILE:LINE report starts 'addnorm: '" addnorm
printf 'size 40 30\nship a nosuchmodel at 0 0\n' > "$T/bad.scene"
"$BINDIR/irisrender" "$T/bad.scene" -o "$T/x.png" >/dev/null 2>"$T/err"
prefixed "irisrender's scene errors start 'irisrender: '" irisrender
printf 'size 40 30\nfov 400\n' > "$T/bad2.scene"
"$BINDIR/irisrender" "$T/bad2.scene" -o "$T/x.png" >/dev/null 2>"$T/err"
prefixed "irisrender's FILE:LINE report starts 'irisrender: '" irisrender

# the bench programs: --help is help, not a run
mkdir -p "$T/cwd"
for p in polyrate scenerate figures sidebyside sweep aisrate; do
    if [ ! -x "$BUILD/bench/$p" ]; then
        notok "$p --help: built" "no $BUILD/bench/$p (make bench-build)"
        continue
    fi
    (cd "$T/cwd" && "$BUILD/bench/$p" --help >"$T/out" 2>"$T/err")
    rc=$?
    if [ $rc -eq 0 ] && grep -q "^usage: $p" "$T/out" &&
       [ -z "$(ls -A "$T/cwd")" ]; then
        ok "$p --help: usage on stdout, exit 0, no file written"
    else
        notok "$p --help: usage on stdout, exit 0, no file written" \
            "rc=$rc files: $(ls -A "$T/cwd")" "$(head -3 "$T/err")"
    fi
    (cd "$T/cwd" && "$BUILD/bench/$p" --bogus >/dev/null 2>"$T/err")
    rc=$?
    check "$p --bogus is exit 2 with '$p: '" \
        sh -c "[ $rc -eq 2 ] && grep -q '^$p: ' '$T/err'"
done

# the benches set the drawing threads themselves: the library's
# irisgl_set_threads is linked into them although they refer to it only
# weakly (mk/bench.mk), so a thread count is a real one
for p in sidebyside sweep; do
    if [ "$(nm "$BUILD/bench/$p" 2>/dev/null |
            grep -cE ' T irisgl_(set|get)_threads$')" -eq 2 ]; then
        ok "$p has the library's thread calls linked in"
    else
        notok "$p has the library's thread calls linked in" \
            "nm $BUILD/bench/$p shows no irisgl_set_threads/irisgl_get_threads"
    fi
done

# make clean removes what make made and leaves the user's out/ renders
mkdir -p "$T/tree/out/figures"
cp -R Makefile mk "$T/tree/"
: > "$T/tree/out/mine.png"; : > "$T/tree/out/bridge.png"
: > "$T/tree/out/figures/f.png"
env -u BINDIR make -s -C "$T/tree" clean >/dev/null 2>&1
check "make clean keeps out/mine.png" [ -e "$T/tree/out/mine.png" ]
check "make clean removes the demo's out/bridge.png and out/figures" \
    [ ! -e "$T/tree/out/bridge.png" ] && [ ! -e "$T/tree/out/figures" ]
