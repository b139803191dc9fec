# SPDX-License-Identifier: MIT
# mk/ships.mk - ships: ship coordinates -> addnorm -> object data ->
# objmaker -> C, and the digitized models through mesh2obj.
#
# Each ships/NAME.ship becomes $(BUILD)/ships/NAME.obj (addnorm); object
# data written by hand (ships/NAME.obj, e.g. the thesis's Appendix C) is
# copied there as it is.  objmaker turns each into a drawing function
# build_NAME twice: $(BUILD)/ships/NAME.c in the thesis's K&R style,
# compiled -std=gnu89, and $(BUILD)/ships-c11/NAME.c with prototypes,
# compiled -std=c11.  Each set is linked into a ship test program
# (test/test_ships.c with a table from test/ship_registry.sh).

.PHONY: ships

SHIP_NAMES := $(sort $(patsubst ships/%.ship,%,$(wildcard ships/*.ship)) \
                     $(patsubst ships/%.obj,%,$(wildcard ships/*.obj)))
SHIP_DIR   := $(BUILD)/ships
SHIP_C11   := $(BUILD)/ships-c11
# the shipped library; the test fixture until it exists
SHIP_MATERIALS := $(firstword $(wildcard materials.lib) test/data/materials.lib)
SHIP_ADDNORM_FLAGS ?=
ship_fn = build_$(subst -,_,$(subst .,_,$(1)))

SHIP_OBJDATA := $(SHIP_NAMES:%=$(SHIP_DIR)/%.obj)
SHIP_GNU89_C := $(SHIP_NAMES:%=$(SHIP_DIR)/%.c)
SHIP_GNU89_O := $(SHIP_NAMES:%=$(SHIP_DIR)/%.o)
SHIP_C11_C   := $(SHIP_NAMES:%=$(SHIP_C11)/%.c)
SHIP_C11_O   := $(SHIP_NAMES:%=$(SHIP_C11)/%.o)
SHIP_TESTS   := $(BUILD)/test/test_ships $(BUILD)/test/test_ships_gnu89
TEST_EXTRA   += $(SHIP_TESTS)

ships: $(SHIP_OBJDATA) $(SHIP_GNU89_C) $(SHIP_C11_C) $(SHIP_TESTS)

$(SHIP_DIR)/%.obj: ships/%.ship $(TOOLBIN)/addnorm
	@mkdir -p $(@D)
	$(TOOLBIN)/addnorm $(SHIP_ADDNORM_FLAGS) -o $@ $<

$(SHIP_DIR)/%.obj: ships/%.obj
	@mkdir -p $(@D)
	cp $< $@

$(SHIP_DIR)/%.c: $(SHIP_DIR)/%.obj $(TOOLBIN)/objmaker $(SHIP_MATERIALS)
	$(TOOLBIN)/objmaker -m $(SHIP_MATERIALS) -f $(call ship_fn,$*) -o $@ $<

$(SHIP_C11)/%.c: $(SHIP_DIR)/%.obj $(TOOLBIN)/objmaker $(SHIP_MATERIALS)
	@mkdir -p $(@D)
	$(TOOLBIN)/objmaker -p -m $(SHIP_MATERIALS) -f $(call ship_fn,$*) -o $@ $<

$(SHIP_DIR)/%.o: $(SHIP_DIR)/%.c
	$(CC) -Iinclude -std=gnu89 -Wall $(DEPFLAGS) $(SANFLAGS) $(CFLAGS) -c $< -o $@

$(SHIP_C11)/%.o: $(SHIP_C11)/%.c
	$(CC) -Iinclude -std=c11 -Wall -Wextra $(DEPFLAGS) $(SANFLAGS) $(CFLAGS) \
	    -c $< -o $@

# Rewritten only when the list of ships changes.
$(SHIP_DIR)/registry.c: test/ship_registry.sh FORCE
	@mkdir -p $(@D)
	@sh test/ship_registry.sh $(SHIP_DIR) $(SHIP_NAMES) > $@.tmp
	@if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi

$(SHIP_DIR)/registry.o: $(SHIP_DIR)/registry.c
	$(CC) $(ALL_CPPFLAGS) -Itest $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/test/test_ships: $(BUILD)/test/test_ships.o $(SHIP_DIR)/registry.o \
        $(SHIP_C11_O) $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

$(BUILD)/test/test_ships_gnu89: $(BUILD)/test/test_ships.o \
        $(SHIP_DIR)/registry.o $(SHIP_GNU89_O) $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

# digitized models: ships/digitized/NAME.ply through mesh2obj (with
# assimp and meshoptimizer, mk/tools.mk), with the options in NAME.opts,
# into the ships directory irisrender searches
ifneq ($(MESH_OK),)
DIGITIZED := $(patsubst ships/digitized/%.ply,$(SHIP_DIR)/%.obj,\
                 $(wildcard ships/digitized/*.ply))
ships: $(DIGITIZED)
$(DIGITIZED): $(SHIP_DIR)/%.obj: ships/digitized/%.ply \
        ships/digitized/%.opts $(TOOLBIN)/mesh2obj $(SHIP_MATERIALS)
	@mkdir -p $(@D)
	$(TOOLBIN)/mesh2obj $(shell cat ships/digitized/$*.opts) \
	    --materials $(SHIP_MATERIALS) -o $@ $<
endif
