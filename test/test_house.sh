#!/bin/sh
# SPDX-License-Identifier: MIT
# test_house.sh - house rules a reader of the code relies on, checked over
# the sources git knows: each small helper exists once (nothing cast to
# `void **` for a growth routine, no strdup but the base kit's
# igl_strdup), comments cite documents rather than issue numbers, and the
# folders keep to their rooms (lib/base/ includes no other part of the
# library; only lib/model/ includes the model formats' header).
. test/tap.sh
if ! git rev-parse --git-dir >/dev/null 2>&1; then
    ok "house rules (not a git checkout: nothing to list) # SKIP no git"
    exit 0
fi

# report NAME HITS: ok when HITS is empty, else each hit as a diagnostic
report() {
    if [ -z "$2" ]; then
        ok "$1"
    else
        notok "$1"
        echo "$2" | sed 's/^/#   /'
    fi
}

csrc=$(git ls-files 'lib/*.[ch]' 'cmd/*.[ch]' 'bench/*.[ch]' 'test/*.[ch]' \
           'include/*.h')
allsrc="$csrc $(git ls-files 'test/*.sh' 'bench/*.sh' 'tools/*.py' Makefile 'mk/*.mk')"

# shellcheck disable=SC2086
report "no comment cites an issue number" \
    "$(grep -nE '[Ii]ssues? *(#|no\.? *)?[0-9]' $allsrc)"

# shellcheck disable=SC2086
report "no pointer is cast to void ** (igl_grow returns the array)" \
    "$(grep -nE '\(void *\*\*\)' $csrc)"

# shellcheck disable=SC2086
report "no strdup but igl_strdup (lib/base)" \
    "$(grep -nE '(^|[^_[:alnum:]])strdup *\(' $csrc)"

base_includes=$(git ls-files 'lib/base/*.[ch]' | while read -r f; do
    grep -HnE '^#include +"' "$f" | grep -vE '#include +"(base|vec)\.h"'
done)
report "lib/base/ includes only its own headers" "$base_includes"

# shellcheck disable=SC2086
report "only lib/model/ includes the model formats' model.h" \
    "$(grep -nE '^#include +"(\.\./)*(model/)?model\.h"' $csrc |
        grep -v '^lib/model/')"
