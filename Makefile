# SPDX-License-Identifier: MIT
# libirisgl - GNU make build.  This file says what the targets are and
# reads the build's parts, one concept each, from mk/ (mk/README.md).
#
#   make            library, tools, ship objects (installs nothing)
#   make demo       install missing Debian packages, build, render out/
#   make test       build and run every test; ends with
#                   "N passed, N failed, N skipped"
#   make test SANITIZE=1   the same under AddressSanitizer + UBSan (build-san/)
#   make test SANITIZE=clang   the same with clang's sanitizers (build-clang/)
#   make test SANITIZE=thread  the same under ThreadSanitizer (build-tsan/)
#   make fuzz T=scene SECONDS=60   a libFuzzer campaign (test/fuzz/)
#   make install / uninstall / deps / debs / bench / figures   (mk/*.mk)
#
# `make demo` and `make test` build in parallel (one job per core) unless
# the command line gives -j.  CC, CFLAGS, CPPFLAGS and LDFLAGS from the
# environment or the command line are honoured; the flags the project
# needs are added to them.

.PHONY: all clean distclean
all: lib tools ships

# The order matters only where a file reads another's variables as it is
# read (object lists, TEST_EXTRA): each file comes after those it reads.
# DEB_PACKAGES, INSTALLED and the prerequisites of all, lib, tools, ships
# and install are added to from anywhere.
include mk/config.mk
include mk/lib.mk
include mk/display.mk
include mk/fortran.mk
include mk/tools.mk
include mk/tests.mk
include mk/ships.mk
include mk/fuzz.mk
include mk/bench.mk
include mk/man.mk
include mk/install.mk
include mk/debian.mk
include mk/check.mk

# Removes what make made, and only that: a user's own renders in out/ stay.
clean:
	rm -rf build build-san build-clang build-tsan build-fuzz build-novec bin \
	    $(FIGURES_DIR)
	rm -f out/bridge.png out/bridge.exr
	-rmdir out 2>/dev/null || true

distclean: clean

# header dependencies written by -MMD (mk/config.mk's DEPFLAGS): every
# .d file of the build tree, whichever rule compiled it
-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
