#!/bin/sh
# SPDX-License-Identifier: MIT
# test_man.sh - the manual pages: every page lints clean (mandoc -T lint,
# or groff -ww without mandoc), and each is checked against what it
# documents so it cannot drift: every long option a tool's --help lists
# is in its page, every IRISGL_* variable the code reads has a row in
# docs/environment.md (which irisgl(3) is generated from), and every
# irisgl_* call the header declares is named in irisgl(3).
BUILD=${BUILD:-build}
BINDIR=${BINDIR:-bin}
. test/tap.sh

pages="man/addnorm.1 man/objmaker.1 man/irisrender.1 man/irisgl-cc.1
       $BUILD/man/irisgl.3
       $BUILD/man/irisgl-scene.5 $BUILD/man/irisgl-shipcoord.5
       $BUILD/man/irisgl-objdata.5 $BUILD/man/irisgl-materials.5"
for p in $pages; do
    name=$(basename "$p")
    if [ ! -f "$p" ]; then
        notok "$name exists"
    elif command -v mandoc >/dev/null 2>&1; then
        mandoc -T lint -W warning "$p" >"$T/lint" 2>&1
        if [ $? -eq 0 ] && [ ! -s "$T/lint" ]; then ok "$name: mandoc -T lint"
        else notok "$name: mandoc -T lint" "$(head -5 "$T/lint")"; fi
    else
        groff -ww -z -mandoc "$p" >"$T/lint" 2>&1
        if [ ! -s "$T/lint" ]; then ok "$name: groff -ww"
        else notok "$name: groff -ww" "$(head -5 "$T/lint")"; fi
    fi
done

# every --long option of TOOL --help is in man/TOOL.1 (as Fl \-long)
for tool in addnorm objmaker irisrender irisgl-cc; do
    missing=
    for o in $("$BINDIR/$tool" --help | grep -o -- '--[a-z][a-z-]*' | sort -u); do
        grep -q -- "Fl \\\\-${o#--}\\b" "man/$tool.1" || missing="$missing $o"
    done
    if [ -z "$missing" ]; then ok "$tool(1) documents every option of --help"
    else notok "$tool(1) documents every option of --help" "missing:$missing"; fi
done

# every IRISGL_* variable read in lib/ and cmd/ is in docs/environment.md
missing=
for v in $(grep -h -o -E '(getenv|igl_env_[a-z]+)\((c, )?"IRISGL_[A-Z_]+"' \
               lib/*/*.c cmd/*.c | grep -o 'IRISGL_[A-Z_]*' | sort -u); do
    grep -q "^| \`$v\`" docs/environment.md || missing="$missing $v"
done
if [ -z "$missing" ]; then ok "docs/environment.md lists every IRISGL_* variable"
else notok "docs/environment.md lists every IRISGL_* variable" \
    "missing:$missing (add a row; irisgl(3) is generated from it)"; fi
for v in IRISGL_OUTPUT IRISGL_FRAMES IRISGL_QUIET IRISGL_DATADIR IRISGL_SECONDS; do
    check "irisgl(3) ENVIRONMENT has $v" grep -q "^\.It Ev $v\$" "$BUILD/man/irisgl.3"
done

# every irisgl_* function of the header is named in irisgl(3)
missing=
for f in $(grep -o 'irisgl_[a-z_]*(' include/irisgl.h | tr -d '(' | sort -u); do
    grep -q "Fn $f\\b" man/irisgl.3.in || missing="$missing $f"
done
if [ -z "$missing" ]; then ok "irisgl(3) names every irisgl_* call"
else notok "irisgl(3) names every irisgl_* call" "missing:$missing"; fi
