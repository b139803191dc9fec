# SPDX-License-Identifier: MIT
# mk/man.mk - manual pages.
#
# man/NAME.[135] are written as they are; man/NAME.in are templates whose
# keyword, variable and example sections man/gen.sh fills in from docs/
# (so the pages cannot drift from the documentation), into $(BUILD)/man.
# test/test_man.sh lints them all (mandoc -T lint).  The docs are the
# generator's input, hence prerequisites.

.PHONY: man

MAN_GEN := $(patsubst man/%.in,$(BUILD)/man/%,$(wildcard man/*.in))
DEB_PACKAGES += mandoc

man: $(MAN_GEN)
all: man

$(BUILD)/man/%: man/%.in man/gen.sh $(wildcard docs/*.md)
	@mkdir -p $(@D)
	sh man/gen.sh $< > $@.tmp && mv $@.tmp $@
