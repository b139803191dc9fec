# SPDX-License-Identifier: MIT
# mk/check.mk - the public targets that install missing packages, then
# run a fresh make (so that pkg-config is asked again once the packages
# are there): `make test` (`make check`) and `make demo`.  The fresh make
# builds in parallel, one job per core, unless the command line gave -j
# (a -j of the user's, -j1 included, is passed on as it is); the suite
# itself runs one test after another (test/run.sh), so its output is
# never interleaved and ends with "N passed, N failed, N skipped".
# Included after every mk/*.mk that adds to TEST_EXTRA: a rule's
# prerequisites are taken where the rule stands.

.PHONY: test check test-run demo demo-run

# -jN for the fresh make, read when the recipe runs (MAKEFLAGS holds the
# command line's -j only then)
PARALLEL = $(if $(filter -j%,$(MAKEFLAGS)),,-j$(shell nproc 2>/dev/null || echo 1))

test check: deps
	@$(MAKE) --no-print-directory $(PARALLEL) test-run

# The suite's own make calls (test/test_install.sh and others) run one
# job at a time, as from a shell: the -j and the job server are taken out
# of the MAKEFLAGS they inherit (the job server's descriptors are not
# open in a recipe that is not a make).  The shell edits its own copy, so
# any quoting in the command line's variables stays as make wrote it.
SUITE_MAKEFLAGS = MAKEFLAGS=$$(printf '%s\n' "$$MAKEFLAGS" | \
    sed -e 's/ --jobserver-[a-z]*=[^ ]*//g' -e 's/ -j[0-9]*\( \|$$\)/\1/'); \
    export MAKEFLAGS;

test-run: all $(TEST_BIN) $(TEST_EXTRA)
	@$(SUITE_MAKEFLAGS) \
	BUILD=$(BUILD) BINDIR=$(TOOLBIN) CC="$(CC)" SANFLAGS="$(SANFLAGS)" \
	    LIB_LIBS="$(LIB_LIBS)" sh test/run.sh

demo: deps
	@$(MAKE) --no-print-directory $(PARALLEL) demo-run

demo-run: all
	@mkdir -p out
	$(TOOLBIN)/irisrender scenes/bridge.scene -o out/bridge.png \
	    -o out/bridge.exr
	@echo "demo: the view from the bridge is in out/bridge.png and" \
	    "out/bridge.exr"
