#!/bin/sh
# SPDX-License-Identifier: MIT
# test_speed_table.sh - the speed figures of README.md and
# docs/irisrender.md are the ones bench/speed_table.sh makes from the
# bench results in bench/results (make bench rewrites them): a figure
# typed by hand, or results committed without the docs, fails here.
. test/tap.sh
if sh bench/speed_table.sh --check README.md docs/irisrender.md >"$T/out"; then
    ok "README and docs/irisrender.md quote the latest bench results"
else
    notok "README and docs/irisrender.md quote the latest bench results" \
        "$(head -8 "$T/out")" "run: make speed-table"
fi
# and the check can fail: a changed figure is caught
sed 's/million polygons\/s/million polygons\/s (typed)/' README.md > "$T/README.md"
if sh bench/speed_table.sh --check "$T/README.md" >/dev/null; then
    notok "a hand-edited figure is caught"
else
    ok "a hand-edited figure is caught"
fi
check "the README has the generated table" \
    grep -q '^<!-- speed:table ' README.md
check "docs/irisrender.md has the generated sentence" \
    grep -q '^<!-- speed:scene ' docs/irisrender.md
check "the README has the generated two-core sentence" \
    grep -q '^<!-- speed:twocores ' README.md
