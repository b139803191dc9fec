# SPDX-License-Identifier: MIT
# mk/tests.mk - the test programs: each test/test_NAME.c is a program
# $(BUILD)/test/test_NAME linked with the shared test code (every other
# test/*.c) and the static library; the tests that link a tool's own code;
# the compatibility proof of thesis Figure 4.4.  Programs built by other
# rules join TEST_EXTRA, which mk/check.mk (included after every file that
# adds to it) makes `make test-run` build before it runs the suite.

TEST_SRC := $(wildcard test/test_*.c)
TEST_BIN := $(TEST_SRC:test/%.c=$(BUILD)/test/%)
# every test/*.c that is not a test_*.c program is shared test code (but
# render_scene_help.c, which needs the scene code: see the scene tests)
TEST_COMMON := $(filter-out test/test_%.c test/render_scene_help.c,\
                            $(wildcard test/*.c))
TEST_COMMON_OBJ := $(TEST_COMMON:test/%.c=$(BUILD)/test/%.o)

$(BUILD)/test/%.o: test/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(LIB_INC) $(PNG_CFLAGS) $(EXR_CFLAGS) $(ALL_CFLAGS) \
	    -c $< -o $@

$(BUILD)/test/test_%: $(BUILD)/test/test_%.o $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $< $(TEST_COMMON_OBJ) $(LIB_A) $(LIB_LIBS)

# --- tests that link a tool's own code --------------------------------------
# the scene tests (test/test_render_scene_*.c) draw through the
# renderer's own scene code (SCENE_OBJ), with their helpers
RENDER_SCENE_TESTS := $(patsubst test/%.c,$(BUILD)/test/%,\
                          $(wildcard test/test_render_scene_*.c))
$(RENDER_SCENE_TESTS): %: %.o $(BUILD)/test/render_scene_help.o \
        $(SCENE_OBJ) $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

# the material solver's unit test links the solver itself
$(BUILD)/test/test_matfit: $(BUILD)/test/test_matfit.o \
        $(BUILD)/cmd/irismat/matfit.o $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)
$(BUILD)/test/test_matfit.o: ALL_CPPFLAGS += -Icmd/irismat

# the AIS drawing test calls the track source's own code
$(BUILD)/test/test_ais_view: $(BUILD)/test/test_ais_view.o $(IRISRENDER_OBJ) \
        $(CMD_COMMON_OBJ) $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(JSONC_LIBS) \
	    $(LIB_LIBS)
$(BUILD)/test/test_ais_view.o: ALL_CPPFLAGS += -Icmd
# --- end of the tests that link a tool's own code ---------------------------

# --- compatibility proof: thesis Figure 4.4 (run by test/test_compat.c) ---
# test/compat/fig44.c is the figure as printed plus the xyznormal() that
# OBJMAKER appends: period K&R code, compiled as such (-std=gnu89, no
# warning flags).  fig44_main.c sets up the scene.  The same objects are
# linked twice: against libirisgl.a, and against libirisgl.so through
# -lirisgl with an rpath to $(BUILD).
COMPAT_DIR := $(BUILD)/test/compat
COMPAT_BIN := $(COMPAT_DIR)/fig44-static $(COMPAT_DIR)/fig44-shared
TEST_EXTRA += $(COMPAT_BIN)

$(COMPAT_DIR)/fig44.o: test/compat/fig44.c
	@mkdir -p $(@D)
	$(CC) -std=gnu89 -Iinclude $(DEPFLAGS) $(SANFLAGS) $(CFLAGS) -c $< -o $@

$(COMPAT_DIR)/fig44_main.o: test/compat/fig44_main.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -c $< -o $@

$(COMPAT_DIR)/fig44-static: $(COMPAT_DIR)/fig44.o $(COMPAT_DIR)/fig44_main.o \
        $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

$(COMPAT_DIR)/fig44-shared: $(COMPAT_DIR)/fig44.o $(COMPAT_DIR)/fig44_main.o \
        $(BUILD)/libirisgl.so
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) -L$(BUILD) -lirisgl \
	    -Wl,-rpath,'$$ORIGIN/../..'
# --- end of the compatibility proof -----------------------------------------

# OpenEXR's tools: test/test_exrheader.sh reads the EXR files back
DEB_PACKAGES += openexr
