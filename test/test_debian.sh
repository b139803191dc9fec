#!/bin/sh
# SPDX-License-Identifier: MIT
# test_debian.sh - what keeps the Debian packaging (debian/) true as the
# project grows: the symbols file lists exactly the names the built
# library exports (else `make debian-symbols`), debian/changelog carries
# the header's version, and every tool `make install` installs has a
# manual page that lints clean and documents each option of its --help
# (lintian's no-manual-page, and what a user of the package reads).
# The packages themselves are built by `make debs` (CI), not here.
# Run from the top of the tree with BUILD set, as test/run.sh does.
BUILD=${BUILD:-build}
BINDIR=${BINDIR:-bin}
. test/tap.sh
unset MAKEFLAGS MFLAGS MAKELEVEL

ver=$(sed -n 's/^#define IRISGL_VERSION_STRING "\(.*\)"/\1/p' include/irisgl.h)
lib=$BUILD/libirisgl.so.$ver
if sh tools/pkg/symbols.sh "$lib" debian/libirisgl0.symbols --check \
        2>"$T/symbols.err"; then
    ok "debian/libirisgl0.symbols lists every name $lib exports"
else
    notok "debian/libirisgl0.symbols lists every name $lib exports" \
        "$(head -8 "$T/symbols.err")"
fi
# each entry is " name@Base version", the version one the project had
bad=$(awk 'NR > 2 && !/^ [A-Za-z_][A-Za-z0-9_]*@Base [0-9]+\.[0-9]+\.[0-9]+$/' \
          debian/libirisgl0.symbols | head -3)
check "every symbols entry is ' name@Base MAJOR.MINOR.PATCH'" [ -z "$bad" ]
check "the symbols file names the soname libirisgl.so.${ver%%.*}" \
    [ "$(head -1 debian/libirisgl0.symbols)" = \
      "libirisgl.so.${ver%%.*} libirisgl0 #MINVER#" ]

# the first line of debian/changelog: "libirisgl (VERSION) ..."
cl=$(sed -n '1s/^libirisgl (\([^)]*\)).*/\1/p' debian/changelog)
check "debian/changelog's version ($cl) is IRISGL_VERSION_STRING ($ver)" \
    [ "$cl" = "$ver" ]

tools=$(make -s --no-print-directory print-tools)
check "make print-tools names the installed tools ($tools)" \
    sh -c "echo '$tools' | grep -q irisrender"
for tool in $tools; do
    page=man/$tool.1
    if [ ! -f "$page" ]; then
        notok "$tool has a manual page ($page)"
        continue
    fi
    if command -v mandoc >/dev/null 2>&1; then
        mandoc -T lint -W warning "$page" >"$T/lint" 2>&1
        if [ $? -eq 0 ] && [ ! -s "$T/lint" ]; then ok "$tool(1) lints clean"
        else notok "$tool(1) lints clean" "$(head -5 "$T/lint")"; fi
    fi
    missing=
    for o in $("$BINDIR/$tool" --help 2>&1 | grep -o -- '--[a-z][a-z-]*' |
               sort -u); do
        grep -q -- "Fl \\\\-${o#--}\\b" "$page" || missing="$missing $o"
    done
    what="installed $tool(1) documents every option of --help"
    if [ -z "$missing" ]; then ok "$what"
    else notok "$what" "missing:$missing"; fi
done
