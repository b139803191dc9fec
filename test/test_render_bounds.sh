#!/bin/sh
# SPDX-License-Identifier: MIT
# test_render_bounds.sh - irisrender refuses what it cannot do before it
# does any work: a scene line longer than the readers' cap (1 MiB, base.h)
# or holding a NUL byte is an error at its line (exit 1, no file), an
# image larger than the writers take is refused before drawing (exit 1,
# quickly, no file), and -o frame-number widths follow IRISGL_OUTPUT's
# rule (at most 63) instead of being cut down in silence (exit 2).
BINDIR=${BINDIR:-bin}
. test/tap.sh
R="$BINDIR/irisrender -q"

# A scene whose second line is 1,100,000 bytes long.
head -n 1 scenes/bridge.scene >"$T/long.scene"
head -c 1100000 /dev/zero | tr '\0' 'a' >>"$T/long.scene"
echo >>"$T/long.scene"
$R -s 16x12 "$T/long.scene" -o "$T/long.png" 2>"$T/err"
rc=$?
check "an over-long scene line is exit 1" [ "$rc" -eq 1 ]
check "... named by file and line, with the cap" \
    grep -q "long.scene:2: line longer than 1048576 bytes" "$T/err"
check "... with no output file (over-long line)" [ ! -e "$T/long.png" ]
check "... and a message of one short line" \
    [ "$(wc -c <"$T/err")" -lt 400 ]

# The scene with a NUL byte in its first line.
printf 'camera\000 ship\n' >"$T/nul.scene"
cat scenes/bridge.scene >>"$T/nul.scene"
$R -s 16x12 "$T/nul.scene" -o "$T/nul.png" 2>"$T/err"
rc=$?
check "a NUL byte in a scene is exit 1 at its line" \
    [ "$rc" -eq 1 ] && grep -q "nul.scene:1: NUL byte" "$T/err"
check "... with no output file (NUL byte)" [ ! -e "$T/nul.png" ]

# 20000 x 20000 is 4e8 pixels, beyond the writers' 2^28: refused before
# the window is opened (drawing it took 15 s and 4.7 GB).
start=$(date +%s)
$R -s 20000x20000 scenes/bridge.scene -o "$T/huge.png" 2>"$T/err"
rc=$?
took=$(($(date +%s) - start))
check "-s 20000x20000 is exit 1" [ "$rc" -eq 1 ]
check "... saying the image is too large" grep -q "too large" "$T/err"
check "... before drawing (under 5 s here, $took s)" [ "$took" -lt 5 ]
check "... with no output file (20000 x 20000)" [ ! -e "$T/huge.png" ]

for pat in '%999999999d' '%0300d' '%64d'; do
    $R -s 16x12 scenes/bridge.scene -o "$T/w$pat.png" 2>"$T/err"
    rc=$?
    check "-o $pat.png is a usage error (exit 2)" [ "$rc" -eq 2 ]
    check "... that says the width limit ($pat)" grep -q "at most 63" "$T/err"
done
$R -s 16x12 --frames 2 scenes/bridge.scene -o "$T/w%063d.png" 2>"$T/err"
check "-o %063d.png is accepted, padded to 63 digits" \
    [ -e "$T/w$(printf '%063d' 1).png" ]
