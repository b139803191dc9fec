# SPDX-License-Identifier: MIT
# mk/debian.mk - the Debian side: `make deps` installs the packages every
# mk/*.mk named in DEB_PACKAGES (each file adds its own with +=; the list
# is read only when deps runs, so where a file sits does not matter), and
# the packaging targets (debian/, debian/README.source):
#   make debian-symbols   rewrites debian/libirisgl0.symbols from the built
#                         library (tools/pkg/symbols.sh)
#   make debs             the .debs from a fresh clone of the committed tree,
#                         built in a temporary directory, then lintian; the
#                         packages and lintian's report in $(BUILD)/debs

.PHONY: deps debian-symbols debs debs-run print-tools

DEB_PACKAGES += debhelper lintian cmake dpkg-dev fakeroot

deps:
	@missing=""; for p in $(DEB_PACKAGES); do \
	    dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' \
	        || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	    echo "installing Debian packages:$$missing"; \
	    if [ "$$(id -u)" = 0 ]; then sudo=; else sudo=sudo; fi; \
	    $$sudo apt-get update -qq && \
	    DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y -qq \
	        --no-install-recommends $$missing; \
	fi

debian-symbols: $(LIB_SO)
	sh tools/pkg/symbols.sh $(LIB_SO) debian/libirisgl0.symbols

# the programs `make install` puts in BINDIR (test/test_debian.sh)
print-tools:
	@echo $(notdir $(INST_BIN))

debs: deps
	@$(MAKE) --no-print-directory debs-run
debs-run:
	sh tools/pkg/debs.sh $(BUILD)/debs
