#!/bin/sh
# SPDX-License-Identifier: MIT
# test_spdx.sh - every source file of the tree says its licence in an SPDX
# line (LICENSE is MIT).  Left out: the thesis's own Figure 4.4, the
# generated FORTRAN include files and the generated public-domain font.
. test/tap.sh
missing=$(git ls-files 2>/dev/null | grep -E '\.(c|h|def|f|py|sh)$|^Makefile$|^mk/.*\.mk$|^\.ci/run$' |
    grep -vxE 'test/compat/fig44\.c|include/f(gl|device)\.h|lib/frame/font_fixed\.c' |
    while read -r f; do grep -q 'SPDX-License-Identifier' "$f" || echo "$f"; done)
if ! git rev-parse --git-dir >/dev/null 2>&1; then
    ok "SPDX lines (not a git checkout: nothing to list) # SKIP no git"
elif [ -z "$missing" ]; then
    ok "every source file has an SPDX-License-Identifier line"
else
    notok "every source file has an SPDX-License-Identifier line"
    echo "$missing" | sed 's/^/#   missing: /'
fi
