#!/bin/sh
# SPDX-License-Identifier: MIT
# test_docs.sh - the examples of README.md and docs/ run as printed: each
# fenced block is taken from the file itself (so an edit to the docs is
# what is tested) and run in a scratch directory laid out like the top of
# the tree.  Blocks that are not commands or inputs (synopses, sample
# output, the tree listing, the pipeline drawing) are not run, nor the
# README's install commands (test_install.sh runs make install); `make`
# lines are skipped (the tree is built; `make -s print-libs` runs), the ffmpeg and GNU parallel
# lines run only where those are installed, and the Slurm script runs as
# one array task would (SLURM_ARRAY_TASK_ID set).
BINDIR=${BINDIR:-bin}
BUILD=${BUILD:-build}
CC=${CC:-cc}
TOP=$PWD
case $BINDIR in /*) ;; *) BINDIR=$TOP/$BINDIR ;; esac
case $BUILD in /*) ;; *) BUILD=$TOP/$BUILD ;; esac
. test/tap.sh

# block FILE TEXT: the first ``` block of FILE with a line holding TEXT
# (found by content, not position, so docs can grow around it)
block() {
    awk -v want="$2" '
        /^```/ { if (inside) { inside = 0; if (hit) exit; buf = ""; next }
                 inside = 1; next }
        inside { buf = buf $0 "\n"; if (index($0, want)) hit = 1 }
        END { if (hit) printf "%s", buf }' "$1"
}

# A scratch copy of the tree's layout: sources by symlink, a build/ of
# its own holding links to the built libraries, an out/ as make demo
# leaves it.
W=$T/w
mkdir -p "$W/build" "$W/out"
for d in include lib cmd scenes ships materials.lib; do ln -s "$TOP/$d" "$W/$d"; done
ln -s "$BINDIR" "$W/bin"
for f in libirisgl.a libirisgl.so libirisgl.so.0 libirisgl.so.0.1.0; do
    ln -s "$BUILD/$f" "$W/build/$f"
done
ln -s "$BUILD/ships" "$W/build/ships"
# how the blocks' shell commands run: the tools on PATH, cc with the
# suite's flags (the libraries may be sanitized), make a no-op, ffmpeg
# only if present
prelude='set -e
PATH="'"$BINDIR"':$PATH"      # irisrender as an installed user runs it
make() { case "$*" in *print-libs*) env -u BINDIR make -s -C "'"$TOP"'" print-libs ;; esac; }
cc() { command '"$CC $SANFLAGS"' "$@"; }
command -v ffmpeg >/dev/null 2>&1 || ffmpeg() { :; }'
run_block() {       # NAME FILE TEXT: runs the block as a shell script in $W
    block "$2" "$3" > "$T/block.sh"
    if [ -s "$T/block.sh" ] &&
       (cd "$W" && { echo "$prelude"; cat "$T/block.sh"; } | sh) \
            >"$T/log" 2>&1; then
        ok "$1"
    else
        notok "$1" "$(tail -5 "$T/log")"
    fi
}

# --- README.md ---------------------------------------------------------------
cat > "$W/prog.c" <<'PROG'
#include <gl/gl.h>
int main(void)
{
    prefsize(64, 48);
    winopen("prog");
    RGBmode();
    doublebuffer();
    gconfig();
    cpack(0xff0000ff);
    clear();
    swapbuffers();
    gexit();
    return 0;
}
PROG
run_block "README: linking an IRIS GL program" README.md "cc prog.c -Iinclude -Lbuild"
check "README: the linked program wrote frame0000.png" [ -s "$W/frame0000.png" ]
run_block "README: addnorm and objmaker lines" README.md "bin/addnorm -o build/ddg51.obj"
check "README: ... wrote build/ddg51.obj and buildship.c" \
    [ -s "$W/build/ddg51.obj" ] && [ -s "$W/buildship.c" ]
run_block "README: irisrender lines" README.md "bin/irisrender scenes/bridge.scene -o out/bridge.png"
check "README: ... wrote out/bridge.png, out/bridge.exr, out/cmp.png and 48 frames" \
    [ -s "$W/out/bridge.png" ] && [ -s "$W/out/bridge.exr" ] && [ -s "$W/out/cmp.png" ] &&
    [ "$(ls "$W"/out/frame_*.png | wc -l)" -eq 48 ]
rm -f "$W"/out/*

# --- docs/irisrender.md ------------------------------------------------------
run_block "irisrender.md: quick start" docs/irisrender.md "make demo"
check "irisrender.md: ... wrote out/flat.png" [ -s "$W/out/flat.png" ]
rm -f "$W"/out/*
SLURM_ARRAY_TASK_ID=9 run_block "irisrender.md: the Slurm array task script" \
    docs/irisrender.md "#SBATCH --array"
check "irisrender.md: ... task 9 wrote frames 216 to 239 of the 240" \
    [ "$(cd "$W/out" && echo frame_*.png)" = "$(i=216; while [ $i -le 239 ]; do
        printf 'frame_%04d.png ' $i; i=$((i + 1)); done | sed 's/ $//')" ]
rm -f "$W"/out/*
if command -v parallel >/dev/null 2>&1; then
    run_block "irisrender.md: the GNU parallel line" docs/irisrender.md "parallel --link"
    check "irisrender.md: ... wrote 240 frames" \
        [ "$(ls "$W"/out/frame_*.png | wc -l)" -eq 240 ]
    rm -f "$W"/out/*
fi
block docs/irisrender.md "bridge_frames.c - " > "$W/bridge_frames.c"
run_block "irisrender.md: the cmd/scene.h program builds and runs as shown" \
    docs/irisrender.md "-o bridge_frames"
check "irisrender.md: ... it wrote ten frames" \
    [ "$(ls "$W"/flat*.png 2>/dev/null | wc -l)" -eq 10 ]

# --- the file formats ----------------------------------------------------------
block docs/format-shipcoord.md "# a wedge" > "$W/wedge.ship"
check "format-shipcoord.md: the wedge goes through addnorm" \
    "$BINDIR/addnorm" -o "$W/wedge.obj" "$W/wedge.ship"
block docs/format-objdata.md "# starboard side, aft" > "$W/side.obj"
check "format-objdata.md: the example goes through objmaker" \
    "$BINDIR/objmaker" -m materials.lib -o "$W/side.c" "$W/side.obj"
check "format-objdata.md: ... and its C compiles" \
    $CC -std=gnu89 -Wall -Werror -Iinclude -c "$W/side.c" -o "$W/side.o"
block docs/format-materials.md "material haze_grey" > "$W/a.lib"
check "format-materials.md: the example is a material library" \
    "$BINDIR/objmaker" -m "$W/a.lib" -o "$W/side2.c" "$W/side.obj"
block docs/materials.md "material haze_grey" > "$W/b.lib"
check "materials.md: the example is a material library" \
    "$BINDIR/objmaker" -m "$W/b.lib" -o "$W/side3.c" "$W/side.obj"
block docs/scene-format.md "camera bridge own" > "$W/s.scene"
check "scene-format.md: the example scene renders" \
    sh -c "cd '$W' && '$BINDIR/irisrender' -q s.scene -o out/s.png"
