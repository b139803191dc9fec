#!/bin/sh
# SPDX-License-Identifier: MIT
# test_layers.sh - lib/ draws the pipeline: read from the built objects
# and the includes (tools/house/layers.py), no file of lib/ depends on
# itself through others (no circle), none is over 800 lines, and struct
# igl_context keeps under 25 direct fields.  The checker is first shown a
# made-up tree with each fault, so a checker that sees nothing fails here.
. test/tap.sh
BUILD=${BUILD:-build}
CC=${CC:-cc}
LAYERS="python3 tools/house/layers.py"

# a made-up lib/: a.c and b.c call each other; c.c calls a.c only
mkdir -p "$T/lib/one" "$T/lib/two" "$T/obj/one" "$T/obj/two"
printf 'int b(void);\nint a(void) { return b(); }\n' >"$T/lib/one/a.c"
printf 'int a(void);\nint b(void) { return 1; }\nint d(void) { return a(); }\n' \
    >"$T/lib/two/b.c"
printf 'int a(void);\nint c(void) { return a(); }\n' >"$T/lib/two/c.c"
printf 'struct igl_context {\n    int f0, f1;\n    struct igl_x { int in1, in2; } x;\n' \
    >"$T/context.h"
i=3
while [ $i -lt 25 ]; do printf '    long f%d;  /* a field; not a ; */\n' $i; i=$((i + 1)); done \
    >>"$T/context.h"
printf '};\n' >>"$T/context.h"
for f in one/a two/b two/c; do
    $CC -c "$T/lib/$f.c" -o "$T/obj/$f.o" || notok "compile $f.c"
done
$LAYERS "$T/obj" --root "$T/lib" --context "$T/context.h" >"$T/made.out"
rc=$?
if [ $rc -eq 1 ] &&
   grep -q '^circle of 2 files:' "$T/made.out" &&
   grep -q 'lib/one/a.c -> .*lib/two/b.c' "$T/made.out" &&
   ! grep -q 'c\.c ->' "$T/made.out" &&
   grep -q 'struct igl_context: 25 direct fields' "$T/made.out"; then
    ok "the checker finds a made-up circle and a 25-field context"
else
    notok "the checker finds a made-up circle and a 25-field context" \
        "rc=$rc" "$(cat "$T/made.out")"
fi
# the same tree with the circle cut: d() moves to c.c
printf 'int b(void) { return 1; }\n' >"$T/lib/two/b.c"
printf 'int a(void);\nint c(void) { return a(); }\nint d(void) { return a(); }\n' \
    >"$T/lib/two/c.c"
$CC -c "$T/lib/two/b.c" -o "$T/obj/two/b.o" &&
    $CC -c "$T/lib/two/c.c" -o "$T/obj/two/c.o"
if $LAYERS "$T/obj" --root "$T/lib" >"$T/cut.out"; then
    ok "the checker passes the tree once the circle is cut"
else
    notok "the checker passes the tree once the circle is cut" "$(cat "$T/cut.out")"
fi

# the library itself
if [ ! -d "$BUILD/lib" ]; then
    notok "lib/ has no circle" "no $BUILD/lib: build the library first"
    exit 0
fi
$LAYERS "$BUILD/lib" --context lib/core/context.h >"$T/lib.out"
if grep -q '^circle' "$T/lib.out"; then
    notok "lib/ has no circle" "$(sed -n '/^circle/,$p' "$T/lib.out" | head -40)"
else
    ok "lib/ has no circle"
fi
if grep -q 'lines (over' "$T/lib.out"; then
    notok "no lib/ file is over 800 lines" "$(grep 'lines (over' "$T/lib.out")"
else
    ok "no lib/ file is over 800 lines"
fi
n=$(sed -n 's/^struct igl_context: \([0-9]*\) direct fields$/\1/p' "$T/lib.out")
if [ -n "$n" ] && [ "$n" -lt 25 ]; then
    ok "struct igl_context has $n direct fields (under 25)"
else
    notok "struct igl_context has under 25 direct fields" "counted: ${n:-none}"
fi
