#!/bin/sh
# SPDX-License-Identifier: MIT
# test_fastloops.sh - the reference-coverage checks of the test_raster_*
# and test_clip_* programs once more with the polygons drawn plainly
# (PT_COUNT_PLAIN=1: no additive blending), so they run through the fast
# span loops as well as the general one.  Each case is reported with a "plain: " prefix.
BUILD=${BUILD:-build}
for t in test_raster_watertight test_raster_fill_rule test_raster_polygons \
         test_raster_shading test_clip_scenes test_clip_functions; do
    if [ ! -x "$BUILD/test/$t" ]; then
        echo "not ok - plain: $t is not built"
        continue
    fi
    PT_COUNT_PLAIN=1 "$BUILD/test/$t" >"${TMPDIR:-/tmp}/fastloops.$$" 2>&1
    rc=$?
    sed -e 's/^ok - /ok - plain: /' -e 's/^not ok - /not ok - plain: /' \
        "${TMPDIR:-/tmp}/fastloops.$$"
    if [ $rc -ne 0 ] && ! grep -q '^not ok' "${TMPDIR:-/tmp}/fastloops.$$"; then
        echo "not ok - plain: $t exited with status $rc"
    fi
    rm -f "${TMPDIR:-/tmp}/fastloops.$$"
done
