# SPDX-License-Identifier: MIT
# mk/tools.mk - the tools (cmd/): each cmd/NAME.c is a program in
# $(TOOLBIN) (bin/ by default), linked with the code every tool shares
# and the static library; the tools with parts of their own (irisrender,
# irismat, mesh2obj) and their optional libraries; the irisgl-cc driver.
# mk/install.mk builds the installed copies of the same programs.

.PHONY: tools

# cmd/util.c, cmd/scene.c (with its parts in cmd/scene/) and cmd/datadir.c
# are shared by every tool (and the benches); each other cmd/NAME.c is a
# program.  SCENE_OBJ is the scene code alone, for the tests and fuzzers.
CMD_COMMON := $(wildcard cmd/util.c cmd/scene.c cmd/datadir.c)
CMD_SRC    := $(filter-out $(CMD_COMMON),$(wildcard cmd/*.c))
CMD_BIN    := $(CMD_SRC:cmd/%.c=$(TOOLBIN)/%)
SCENE_PARTS := $(wildcard cmd/scene/*.c)
CMD_COMMON_OBJ := $(patsubst cmd/%.c,$(BUILD)/cmd/%.o,$(CMD_COMMON) $(SCENE_PARTS))
SCENE_OBJ  := $(patsubst cmd/%.c,$(BUILD)/cmd/%.o,cmd/scene.c $(SCENE_PARTS))

tools: $(CMD_BIN)

$(BUILD)/cmd/%.o: cmd/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -c $< -o $@

# A tool with parts of its own adds them as prerequisites of both its
# built and its installed program, and its libraries as TOOL_LIBS.
$(TOOLBIN)/%: $(BUILD)/cmd/%.o $(CMD_COMMON_OBJ) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(TOOL_LIBS) \
	    $(LIB_LIBS)

# the tools say which version they are
$(BUILD)/cmd/%.o: ALL_CPPFLAGS += -DTOOL_VERSION='"$(VERSION)"'

# --- irisrender (docs/irisrender.md) ----------------------------------------
# irisrender (cmd/irisrender.c) writes its output files with
# cmd/irisrender/outputs.c
IRISRENDER_OBJ := $(patsubst cmd/%.c,$(BUILD)/cmd/%.o,\
                      $(wildcard cmd/irisrender/*.c))
$(IRISRENDER_OBJ): ALL_CPPFLAGS += -Icmd
$(TOOLBIN)/irisrender $(INST_DIR)/bin/irisrender: $(IRISRENDER_OBJ)

# the AIS track source (docs/ais.md): irisrender --ais decodes AIS through
# gpsd's gpsdecode (gpsd-clients, run as a child process) and reads its
# JSON with json-c; without json-c it still builds and --ais says what is
# missing.
DEB_PACKAGES += gpsd-clients libjson-c-dev
JSONC_LIBS := $(shell $(PKG_CONFIG) --libs json-c 2>/dev/null)
ifneq ($(JSONC_LIBS),)
$(BUILD)/cmd/irisrender/ais_decode.o: ALL_CPPFLAGS += -DIRISRENDER_HAVE_JSONC \
    $(shell $(PKG_CONFIG) --cflags json-c)
$(TOOLBIN)/irisrender $(INST_DIR)/bin/irisrender: TOOL_LIBS += $(JSONC_LIBS)
endif
# --- end of irisrender --------------------------------------------------------

# --- material tools and digitized models (docs/irismat.md, docs/mesh2obj.md)
#
# irismat (cmd/irismat.c with its parts in cmd/irismat/) draws through the
# library and reads reference pictures with libpng.  mesh2obj (cmd/mesh2obj.c
# with cmd/mesh/) imports meshes with assimp and simplifies them with
# meshoptimizer; both are required packages, but a machine without them
# still builds: mesh2obj then only says it was built without them
# (mk/ships.mk turns ships/digitized/ into ships with it when it can).

IRISMAT_OBJ := $(patsubst cmd/%.c,$(BUILD)/cmd/%.o,$(wildcard cmd/irismat/*.c))
$(IRISMAT_OBJ): ALL_CPPFLAGS += -Icmd $(PNG_CFLAGS)
$(TOOLBIN)/irismat $(INST_DIR)/bin/irismat: $(IRISMAT_OBJ)

DEB_PACKAGES += libassimp-dev libmeshoptimizer-dev
# meshoptimizer has no pkg-config file: its header says it is there
MESH_OK := $(and $(shell $(PKG_CONFIG) --exists assimp && echo y),\
                 $(wildcard /usr/include/meshoptimizer.h))
ifneq ($(MESH_OK),)
MESH_OBJ := $(patsubst cmd/%.c,$(BUILD)/cmd/%.o,$(wildcard cmd/mesh/*.c))
$(MESH_OBJ): ALL_CPPFLAGS += -Icmd $(shell $(PKG_CONFIG) --cflags assimp)
$(BUILD)/cmd/mesh2obj.o: ALL_CPPFLAGS += -DMESH2OBJ_HAVE_LIBS
$(TOOLBIN)/mesh2obj $(INST_DIR)/bin/mesh2obj: $(MESH_OBJ)
$(TOOLBIN)/mesh2obj $(INST_DIR)/bin/mesh2obj: \
    TOOL_LIBS := $(shell $(PKG_CONFIG) --libs assimp) -lmeshoptimizer
endif
# --- end of material tools and digitized models ------------------------------

# --- irisgl-cc: the period compiler driver (man/irisgl-cc.1) --------------
# cmd/irisgl-cc.sh with the directories filled in: $(TOOLBIN)/irisgl-cc
# finds the source tree's headers and $(BUILD)'s library, the installed
# one INCLUDEDIR/irisgl and LIBDIR (and, run from under a DESTDIR, the
# staged ones beside it; mk/install.mk writes and installs it).
# test/test_irisgl_cc.sh runs it.  include/irisgl.h is a prerequisite for
# the version the driver states.
IRISGL_CC_SRC := cmd/irisgl-cc.sh
irisgl_cc_fill = sed -e 's|@INCDIR@|$(1)|' -e 's|@LIBDIR@|$(2)|' \
    -e 's|@BINDIR@|$(3)|' -e 's|@VERSION@|$(VERSION)|' $(IRISGL_CC_SRC)

tools: $(TOOLBIN)/irisgl-cc
$(TOOLBIN)/irisgl-cc: $(IRISGL_CC_SRC) include/irisgl.h
	@mkdir -p $(@D)
	$(call irisgl_cc_fill,$(CURDIR)/include,$(CURDIR)/$(BUILD),) > $@.tmp
	chmod 755 $@.tmp && mv $@.tmp $@
# --- end of irisgl-cc ---------------------------------------------------------
