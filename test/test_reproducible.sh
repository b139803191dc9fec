#!/bin/sh
# SPDX-License-Identifier: MIT
# test_reproducible.sh - the library builds reproducibly: two builds of
# the same sources in directories of different names (and lengths), at
# different times, with the flags a Debian build passes (dpkg-buildflags'
# -ffile-prefix-map, which maps the build directory to "."), give
# byte-identical libirisgl.so and libirisgl.a, and neither names its
# build directory.  A timestamp (__DATE__, __TIME__) or a build path
# compiled in would make the packages differ from build to build.
# Run from the top of the tree with BUILD set, as test/run.sh does.
CC=${CC:-cc}
. test/tap.sh
unset MAKEFLAGS MFLAGS MAKELEVEL

# The sanitizer runs of the suite build nothing a plain build does not:
# the check (two library builds, minutes on a small machine) runs once.
if [ -n "$SANFLAGS" ]; then
    ok "the library builds reproducibly # SKIP checked in the plain run only"
    exit 0
fi
ver=$(sed -n 's/^#define IRISGL_VERSION_STRING "\(.*\)"/\1/p' include/irisgl.h)
# build DIR: a copy of what the library is made of, built in DIR
build() {
    mkdir -p "$1"
    cp -R Makefile mk include lib tools "$1"/ &&
    (cd "$1" && make -s -j2 CC="$CC" BUILD=b \
        CFLAGS="-O2 -g -ffile-prefix-map=$1=." \
        b/libirisgl.so.$ver b/libirisgl.a) >"$1.log" 2>&1
}
a=$T/first
b=$T/the-second-build-somewhere-else
if build "$a" && sleep 1 && build "$b"; then ok "the library builds twice"
else notok "the library builds twice" "$(tail -5 "$a.log" "$b.log")"; fi
for f in libirisgl.so.$ver libirisgl.a; do
    check "$f is byte-identical across the two builds" \
        cmp -s "$a/b/$f" "$b/b/$f"
    if grep -q -a -e "$a" -e "$b" "$b/b/$f"; then
        notok "$f names no build directory"
    else
        ok "$f names no build directory"
    fi
done
