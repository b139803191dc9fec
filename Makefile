# SPDX-License-Identifier: MIT
# libirisgl - GNU make build.
#
#   make            library, tools, ship objects (installs nothing)
#   make demo       install missing Debian packages, build, render out/
#   make test       build and run every test; ends with
#                   "N passed, N failed, N skipped"
#   make test SANITIZE=1   the same under AddressSanitizer + UBSan (build-san/)
#   make test SANITIZE=clang   the same with clang's sanitizers (build-clang/)
#   make fuzz T=scene SECONDS=60   a libFuzzer campaign (test/fuzz/)
#
# CC, CFLAGS, CPPFLAGS and LDFLAGS from the environment or the command line
# are honoured; the flags the project needs are added to them.

CC      ?= cc
CFLAGS  ?= -O2 -g
AR      ?= ar

ifeq ($(SANITIZE),1)
BUILD   ?= build-san
SANFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=undefined \
            -fno-omit-frame-pointer
else
BUILD   ?= build
SANFLAGS :=
endif
# where the tools are built (BINDIR is where `make install` puts them)
TOOLBIN ?= $(if $(filter 1,$(SANITIZE)),$(BUILD)/bin,bin)
# the tools as `make install` builds them (their data directory compiled in)
INST_DIR := $(BUILD)/install

# --- make test SANITIZE=clang: clang's sanitizers, including the checks gcc
# lacks (float-cast-overflow: an out-of-range float to integer).  Left
# out: implicit-conversion and unsigned-shift-base, which report defined
# behaviour the library and tests use on purpose (packing colours,
# hashing, xorshift), and float-divide-by-zero (IEEE infinities are
# relied on and checked).  Its own build tree.
ifeq ($(SANITIZE),clang)
CC      := clang
BUILD   := build-clang
TOOLBIN := $(BUILD)/bin
SANFLAGS := -fsanitize=address,undefined,float-cast-overflow \
            -fno-sanitize-recover=all -fno-omit-frame-pointer
endif
# --- end of SANITIZE=clang

# --- make test SANITIZE=thread: ThreadSanitizer over the drawing threads
# (lib/bands/band_pool.c) and everything else; its own build tree.
ifeq ($(SANITIZE),thread)
BUILD   := build-tsan
TOOLBIN := $(BUILD)/bin
SANFLAGS := -fsanitize=thread -fno-omit-frame-pointer
# report_signal_unsafe=0: the fatal-signal handler writes a sleeping
# single-buffered program's last frame on purpose (lib/output/pace.c).
export TSAN_OPTIONS ?= suppressions=$(CURDIR)/test/tsan.supp \
    report_signal_unsafe=0
endif
# --- end of SANITIZE=thread

# The version is the public header's IRISGL_VERSION_MAJOR/MINOR/PATCH.
version_part = $(shell sed -n 's/^\#define IRISGL_VERSION_$(1) *\([0-9]*\).*/\1/p' include/irisgl.h)
VERSION := $(call version_part,MAJOR).$(call version_part,MINOR).$(call version_part,PATCH)
SONAME  := libirisgl.so.$(call version_part,MAJOR)

PKG_CONFIG ?= pkg-config
PNG_CFLAGS := $(shell $(PKG_CONFIG) --cflags libpng 2>/dev/null)
PNG_LIBS   := $(shell $(PKG_CONFIG) --libs libpng 2>/dev/null || echo -lpng16)
EXR_CFLAGS := $(shell $(PKG_CONFIG) --cflags OpenEXR 2>/dev/null)
# Only the pure-C core of OpenEXR is used (see docs/design.md): its name
# (it carries the release, -lOpenEXRCore-3_1) is picked out of OpenEXR's
# pkg-config libraries, with any -L the .pc gives.
EXR_PC_LIBS := $(shell $(PKG_CONFIG) --libs OpenEXR 2>/dev/null)
EXR_LIBS   := $(or $(filter -L% -lOpenEXRCore%,$(EXR_PC_LIBS)),-lOpenEXRCore)

WARN      := -Wall -Wextra
STD       := -std=c11
# -MMD -MP: every object also gets a .d file listing the headers it
# includes (read back at the end of this file), so a changed header
# rebuilds exactly what includes it.
DEPFLAGS  := -MMD -MP
# lib/base (the shared helper kit, see its block below) is on every
# include path: the library, tools, tests and benches include "base.h".
ALL_CPPFLAGS := -Iinclude -Ilib/base -D_POSIX_C_SOURCE=200809L $(DEPFLAGS) \
                $(CPPFLAGS)
ALL_CFLAGS   := $(STD) $(WARN) $(SANFLAGS) $(CFLAGS)
ALL_LDFLAGS  := $(SANFLAGS) $(LDFLAGS)
LIB_LIBS     := $(PNG_LIBS) $(EXR_LIBS) -lm
# --- drawing threads (lib/bands/band_pool.c): POSIX threads
ALL_CFLAGS += -pthread
LIB_LIBS   += -pthread
# --- end of drawing threads

# lib/ is one folder per pipeline stage (lib/README.md); its headers are
# found by name, so a stage includes another's door as "raster.h".
LIB_DIRS := $(sort $(patsubst %/,%,$(dir $(wildcard lib/*/*.[ch]))))
LIB_INC  := $(addprefix -I,$(LIB_DIRS))
LIB_SRC := $(wildcard lib/*/*.c)
LIB_OBJ := $(LIB_SRC:lib/%.c=$(BUILD)/lib/%.o)
LIB_PIC := $(LIB_SRC:lib/%.c=$(BUILD)/pic/%.o)
LIB_A   := $(BUILD)/libirisgl.a
LIB_SO  := $(BUILD)/libirisgl.so.$(VERSION)

# cmd/util.c, cmd/scene.c (with its parts in cmd/scene/) and cmd/datadir.c
# are shared by every tool (and the benches); each other cmd/NAME.c is a
# program.  SCENE_OBJ is the scene code alone, for the tests and fuzzers.
CMD_COMMON := $(wildcard cmd/util.c cmd/scene.c cmd/datadir.c)
CMD_SRC    := $(filter-out $(CMD_COMMON),$(wildcard cmd/*.c))
CMD_BIN    := $(CMD_SRC:cmd/%.c=$(TOOLBIN)/%)
SCENE_PARTS := $(wildcard cmd/scene/*.c)
CMD_COMMON_OBJ := $(patsubst cmd/%.c,$(BUILD)/cmd/%.o,$(CMD_COMMON) $(SCENE_PARTS))
SCENE_OBJ  := $(patsubst cmd/%.c,$(BUILD)/cmd/%.o,cmd/scene.c $(SCENE_PARTS))

TEST_SRC := $(wildcard test/test_*.c)
TEST_BIN := $(TEST_SRC:test/%.c=$(BUILD)/test/%)
# every test/*.c that is not a test_*.c program is shared test code (but
# render_scene_help.c, which needs the scene code: see the scene tests)
TEST_COMMON := $(filter-out test/test_%.c test/render_scene_help.c,\
                            $(wildcard test/*.c))
TEST_COMMON_OBJ := $(TEST_COMMON:test/%.c=$(BUILD)/test/%.o)

.PHONY: all lib tools test check test-run demo deps clean distclean \
        install uninstall
# Keep intermediate objects (tools and tests are built through pattern
# chains); deleting them would only make the next build do more work.
.SECONDARY:
all: lib tools ships

lib: $(LIB_A) $(LIB_SO) $(BUILD)/libirisgl.so

tools: $(CMD_BIN)

# --- the library ----------------------------------------------------------

$(BUILD)/lib/%.o: lib/%.c $(wildcard lib/*/*.h lib/*/*.def) \
        include/irisgl.h
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(LIB_INC) $(PNG_CFLAGS) $(EXR_CFLAGS) $(ALL_CFLAGS) \
	    -fvisibility=hidden -c $< -o $@

$(BUILD)/pic/%.o: lib/%.c $(wildcard lib/*/*.h lib/*/*.def) \
        include/irisgl.h
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(LIB_INC) $(PNG_CFLAGS) $(EXR_CFLAGS) $(ALL_CFLAGS) \
	    -fvisibility=hidden -fPIC -c $< -o $@

$(LIB_A): $(LIB_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(LIB_SO): $(LIB_PIC)
	$(CC) -shared -Wl,-soname,$(SONAME) $(ALL_LDFLAGS) -o $@ $^ $(LIB_LIBS)

$(BUILD)/libirisgl.so: $(LIB_SO)
	ln -sf libirisgl.so.$(VERSION) $(BUILD)/$(SONAME)
	ln -sf $(SONAME) $@

# the libraries a static link against $(LIB_A) needs (as the build found
# them: libpng, OpenEXR's core, SDL2 when present, libm), for the README
.PHONY: print-libs
print-libs:
	@echo $(LIB_LIBS)

# --- the base kit (lib/base/) ----------------------------------------------
# igl_grow, igl_strdup, igl_format_at (base.h) and vec.h: one source for
# the library and every tool, test and bench.  Its objects are part of
# libirisgl.a and libirisgl.so (hidden there, like every igl_ name), and
# also make up $(BUILD)/libiglbase.a for a program that links the shared
# library or no library at all.
BASE_SRC := $(wildcard lib/base/*.c)
BASE_A   := $(BUILD)/libiglbase.a

$(BASE_A): $(BASE_SRC:lib/%.c=$(BUILD)/lib/%.o)
	@rm -f $@
	$(AR) rcs $@ $^

lib: $(BASE_A)
# --- end of the base kit ------------------------------------------------------

# --- tools ----------------------------------------------------------------

$(BUILD)/cmd/%.o: cmd/%.c $(wildcard cmd/*.h) include/irisgl.h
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

# --- ships: ship coordinates -> addnorm -> object data -> objmaker -> C --
#
# Each ships/NAME.ship becomes $(BUILD)/ships/NAME.obj (addnorm); object
# data written by hand (ships/NAME.obj, e.g. the thesis's Appendix C) is
# copied there as it is.  objmaker turns each into a drawing function
# build_NAME twice: $(BUILD)/ships/NAME.c in the thesis's K&R style,
# compiled -std=gnu89, and $(BUILD)/ships-c11/NAME.c with prototypes,
# compiled -std=c11.  Each set is linked into a ship test program
# (test/test_ships.c with a table from test/ship_registry.sh).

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

.PHONY: ships FORCE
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

$(SHIP_DIR)/%.o: $(SHIP_DIR)/%.c include/irisgl.h
	$(CC) -Iinclude -std=gnu89 -Wall $(SANFLAGS) $(CFLAGS) -c $< -o $@

$(SHIP_C11)/%.o: $(SHIP_C11)/%.c include/irisgl.h
	$(CC) -Iinclude -std=c11 -Wall -Wextra $(SANFLAGS) $(CFLAGS) -c $< -o $@

# Rewritten only when the list of ships changes.
$(SHIP_DIR)/registry.c: test/ship_registry.sh FORCE
	@mkdir -p $(@D)
	@sh test/ship_registry.sh $(SHIP_DIR) $(SHIP_NAMES) > $@.tmp
	@if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi

$(SHIP_DIR)/registry.o: $(SHIP_DIR)/registry.c test/ships.h
	$(CC) $(ALL_CPPFLAGS) -Itest $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/test/test_ships: $(BUILD)/test/test_ships.o $(SHIP_DIR)/registry.o \
        $(SHIP_C11_O) $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

$(BUILD)/test/test_ships_gnu89: $(BUILD)/test/test_ships.o \
        $(SHIP_DIR)/registry.o $(SHIP_GNU89_O) $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

# --- tests ----------------------------------------------------------------

$(BUILD)/test/%.o: test/%.c $(wildcard test/*.h) include/irisgl.h
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(LIB_INC) $(PNG_CFLAGS) $(EXR_CFLAGS) $(ALL_CFLAGS) \
	    -c $< -o $@

$(BUILD)/test/test_%: $(BUILD)/test/test_%.o $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $< $(TEST_COMMON_OBJ) $(LIB_A) $(LIB_LIBS)

# The public targets install missing packages first, then run a fresh make so
# that pkg-config is asked again once the packages are there.
test check: deps
	@$(MAKE) --no-print-directory test-run

test-run: all $(TEST_BIN) $(TEST_EXTRA)
	@BUILD=$(BUILD) BINDIR=$(TOOLBIN) CC="$(CC)" SANFLAGS="$(SANFLAGS)" \
	    LIB_LIBS="$(LIB_LIBS)" sh test/run.sh

# --- compatibility proof: thesis Figure 4.4 (run by test/test_compat.c) ---
# test/compat/fig44.c is the figure as printed plus the xyznormal() that
# OBJMAKER appends: period K&R code, compiled as such (-std=gnu89, no
# warning flags).  fig44_main.c sets up the scene.  The same objects are
# linked twice: against libirisgl.a, and against libirisgl.so through
# -lirisgl with an rpath to $(BUILD).
COMPAT_DIR := $(BUILD)/test/compat
COMPAT_BIN := $(COMPAT_DIR)/fig44-static $(COMPAT_DIR)/fig44-shared
TEST_EXTRA += $(COMPAT_BIN)

$(COMPAT_DIR)/fig44.o: test/compat/fig44.c include/irisgl.h include/gl.h
	@mkdir -p $(@D)
	$(CC) -std=gnu89 -Iinclude $(SANFLAGS) $(CFLAGS) -c $< -o $@

$(COMPAT_DIR)/fig44_main.o: test/compat/fig44_main.c \
        test/compat/fig44_view.h include/irisgl.h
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

# --- FORTRAN binding (docs/fortran.md) --------------------------------------
# tools/fortran/genbind.py reads include/irisgl.h and two small tables and
# writes the gfortran entry points (compiled into both libraries, so
# FORTRAN programs link with -lirisgl) and include/fgl.h and
# include/fdevice.h, replaced only when what they say changes.
# test/test_fortran*.sh check them and run FORTRAN programs.
PYTHON       ?= python3
FORTRAN_GEN  := tools/fortran/genbind.py
FORTRAN_DEPS := include/irisgl.h $(FORTRAN_GEN) tools/fortran/cheader.py \
                tools/fortran/calls.tab tools/fortran/names.tab
FORTRAN_DIR  := $(BUILD)/fortran
FORTRAN_C    := $(FORTRAN_DIR)/fortran_calls.c

$(FORTRAN_C): $(FORTRAN_DEPS)
	@mkdir -p $(@D)
	$(PYTHON) $(FORTRAN_GEN) include/irisgl.h --c $@

$(FORTRAN_DIR)/fortran_calls.o: $(FORTRAN_C) lib/dispatch/fortran.h
	$(CC) $(ALL_CPPFLAGS) $(LIB_INC) $(ALL_CFLAGS) -fvisibility=hidden -c $< -o $@

$(FORTRAN_DIR)/fortran_calls.pic.o: $(FORTRAN_C) lib/dispatch/fortran.h
	$(CC) $(ALL_CPPFLAGS) $(LIB_INC) $(ALL_CFLAGS) -fvisibility=hidden -fPIC \
	    -c $< -o $@

$(LIB_A): $(FORTRAN_DIR)/fortran_calls.o
$(LIB_SO): $(FORTRAN_DIR)/fortran_calls.pic.o

# include/fgl.h and include/fdevice.h: kept in the tree (they are installed
# beside the C headers), touched when current
include/fgl.h include/fdevice.h: include/f%.h: $(FORTRAN_DEPS)
	@mkdir -p $(FORTRAN_DIR)
	$(PYTHON) $(FORTRAN_GEN) include/irisgl.h --f$* $(FORTRAN_DIR)/f$*.h
	@if cmp -s $(FORTRAN_DIR)/f$*.h $@; then touch $@; \
	    else cp $(FORTRAN_DIR)/f$*.h $@; echo "updated $@"; fi

lib: include/fgl.h include/fdevice.h

# the fortran column of docs/api-coverage.md, from the binding
.PHONY: fortran-coverage
fortran-coverage:
	$(PYTHON) $(FORTRAN_GEN) include/irisgl.h --coverage docs/api-coverage.md
# --- end of the FORTRAN binding ---------------------------------------------

# --- irisrender: its scene tests and the demo (docs/irisrender.md) --------

# irisrender (cmd/irisrender.c) writes its output files with
# cmd/irisrender/outputs.c
IRISRENDER_OBJ := $(patsubst cmd/%.c,$(BUILD)/cmd/%.o,\
                      $(wildcard cmd/irisrender/*.c))
$(IRISRENDER_OBJ): ALL_CPPFLAGS += -Icmd
$(TOOLBIN)/irisrender $(INST_DIR)/bin/irisrender: $(IRISRENDER_OBJ)

# the scene tests (test/test_render_scene_*.c) draw through the
# renderer's own scene code (SCENE_OBJ), with their helpers
RENDER_SCENE_TESTS := $(patsubst test/%.c,$(BUILD)/test/%,\
                          $(wildcard test/test_render_scene_*.c))
$(RENDER_SCENE_TESTS): %: %.o $(BUILD)/test/render_scene_help.o \
        $(SCENE_OBJ) $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)
$(RENDER_SCENE_TESTS:=.o) $(BUILD)/test/render_scene_help.o: cmd/scene.h

.PHONY: demo-run
demo: deps
	@$(MAKE) --no-print-directory demo-run

demo-run: all
	@mkdir -p out
	$(TOOLBIN)/irisrender scenes/bridge.scene -o out/bridge.png \
	    -o out/bridge.exr
	@echo "demo: the view from the bridge is in out/bridge.png and" \
	    "out/bridge.exr"

# --- bench and figures (bench/README.md) ------------------------------------
#
#   make bench        polygon-rate, thesis-scene and side-by-side benches,
#                     tables on stdout, CSV and charts under bench/results/
#                     (a few minutes)
#   make bench-quick  the same programs, fewer repetitions (under a minute)
#   make figures      the thesis's comparisons as PNGs in out/figures/, and
#                     the bridge scene in every mode in out/figures/gallery/
#
# Timing lives here only, never in `make test`.

BENCH_DIR     := $(BUILD)/bench
BENCH_RESULTS ?= bench/results
FIGURES_DIR   ?= out/figures
BENCH_COMMON_OBJ := $(BENCH_DIR)/bench_util.o $(BENCH_DIR)/strokefont.o \
                    $(BENCH_DIR)/chartkit.o
# the banner prints how the library and the benches were compiled
BENCH_DEFS := -DBENCH_CC='"$(CC)"' -DBENCH_CFLAGS='"$(strip $(ALL_CFLAGS))"'
# the thesis-scene bench draws through the renderer's cmd/scene.h
BENCH_SCENE := $(and $(wildcard cmd/scene.h),$(wildcard cmd/scene.c),$(BENCH_DIR)/scenerate)
FIGURE_SRC  := $(wildcard bench/fig_*.c)
# the side-by-side bench and the sweep draw the bridge scene too
BENCH_SBS   := $(if $(BENCH_SCENE),$(BENCH_DIR)/sidebyside $(BENCH_DIR)/sweep)
BENCH_BIN   := $(BENCH_DIR)/polyrate $(BENCH_SCENE) $(BENCH_SBS)

.PHONY: bench bench-quick figures bench-build
bench-build: $(BENCH_BIN)

$(BENCH_DIR)/%.o: bench/%.c $(wildcard bench/*.h cmd/scene.h) include/irisgl.h
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) -Icmd $(BENCH_DEFS) $(ALL_CFLAGS) -c $< -o $@

$(BENCH_DIR)/polyrate: $(BENCH_DIR)/polyrate.o $(BENCH_DIR)/chart.o \
        $(BENCH_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

$(BENCH_DIR)/scenerate: $(BENCH_DIR)/scenerate.o $(BENCH_COMMON_OBJ) \
        $(CMD_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

$(BENCH_DIR)/figures: $(BENCH_DIR)/figures.o \
        $(FIGURE_SRC:bench/%.c=$(BENCH_DIR)/%.o) $(BENCH_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

BENCH_NO_SCENE := echo "bench: no cmd/scene.c yet: thesis-scene bench skipped"

bench: $(BENCH_BIN)
	$(BENCH_DIR)/polyrate -o $(BENCH_RESULTS)
	$(if $(BENCH_SCENE),$(BENCH_SCENE) -o $(BENCH_RESULTS),@$(BENCH_NO_SCENE))
	$(if $(BENCH_SBS),$(BENCH_DIR)/sidebyside -o $(BENCH_RESULTS),@$(BENCH_NO_SCENE))
	sh bench/speed_table.sh --update README.md docs/irisrender.md

# the speed figures of README.md and docs/irisrender.md, from the results
.PHONY: speed-table
speed-table:
	sh bench/speed_table.sh --update README.md docs/irisrender.md

bench-quick: $(BENCH_BIN)
	$(BENCH_DIR)/polyrate --quick -o $(BENCH_RESULTS)
	$(if $(BENCH_SCENE),$(BENCH_SCENE) --quick -o $(BENCH_RESULTS),@$(BENCH_NO_SCENE))
	$(if $(BENCH_SBS),$(BENCH_DIR)/sidebyside --quick -o $(BENCH_RESULTS),@$(BENCH_NO_SCENE))

figures: $(BENCH_DIR)/figures $(TOOLBIN)/irisrender ships
	$(BENCH_DIR)/figures $(FIGURES_DIR)
	sh bench/gallery.sh $(TOOLBIN)/irisrender $(FIGURES_DIR)/gallery

# the tests run the bench programs' --help, so make test builds them too
test-run: $(BENCH_BIN) $(BENCH_DIR)/figures

# --- side by side with Mesa's llvmpipe, the targets, the scaling sweep ------
#
#   make bench-mesa   installs libosmesa6-dev (as `make deps` installs
#                     packages), builds the side-by-side bench with OSMesa
#                     and runs it: the same scenes through libirisgl and
#                     llvmpipe, interleaved, and the speed targets
#   make bench-sweep  frame time against polygons, image size and threads
#
# Without OSMesa sidebyside still builds and runs libirisgl's side and the
# targets that need no llvmpipe (`make bench` runs it); the normal build
# and `make test` never need OSMesa.  bench/README.md.

OSMESA_LIBS := $(shell $(PKG_CONFIG) --libs osmesa 2>/dev/null)
# the OSMesa build is another object, so installing OSMesa rebuilds it
SBS_MESA_OBJ := $(if $(OSMESA_LIBS),$(BENCH_DIR)/sbs_mesa_osmesa.o,\
                     $(BENCH_DIR)/sbs_mesa.o)
SBS_OBJ := $(BENCH_DIR)/sbs_scenes.o $(BENCH_DIR)/sbs_chart.o $(SBS_MESA_OBJ)

$(BENCH_DIR)/sbs_mesa_osmesa.o: bench/sbs_mesa.c $(wildcard bench/*.h cmd/scene.h) \
        include/irisgl.h
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) -Icmd -DBENCH_HAVE_OSMESA \
	    $(shell $(PKG_CONFIG) --cflags osmesa 2>/dev/null) $(BENCH_DEFS) \
	    $(ALL_CFLAGS) -c $< -o $@

$(BENCH_DIR)/sidebyside $(BENCH_DIR)/sweep: $(BENCH_DIR)/%: $(BENCH_DIR)/%.o \
        $(SBS_OBJ) $(BENCH_COMMON_OBJ) $(CMD_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS) \
	    $(OSMESA_LIBS)

.PHONY: bench-mesa bench-mesa-run bench-sweep
bench-mesa:
	@$(MAKE) --no-print-directory deps DEB_PACKAGES=libosmesa6-dev
	@$(MAKE) --no-print-directory bench-mesa-run

bench-mesa-run: $(BENCH_DIR)/sidebyside
	$(if $(OSMESA_LIBS),,$(error no OSMesa found by pkg-config after installing libosmesa6-dev))
	@mkdir -p out
	$(BENCH_DIR)/sidebyside -o $(BENCH_RESULTS) --images out/sidebyside

bench-sweep: $(BENCH_DIR)/sweep
	$(BENCH_DIR)/sweep -o $(BENCH_RESULTS)
# --- end of the side-by-side bench

# --- fuzz targets (test/fuzz/) ---------------------------------------------
#
# One libFuzzer target per parser, one for the API and one for re-entry
# from warning handlers (reenter: the API's decoder, called back from
# every warning; it reads lib/core/context.h).  `make test` runs
# each as a plain program over its committed corpus (test/fuzz/corpus/T);
#   make fuzz T=scene SECONDS=60
# runs a campaign with clang (T: scene shipcoord objdata matlib api
# reenter): new
# inputs go to build-fuzz/corpus/T, a crash to build-fuzz/crash-*.

FUZZ_TARGETS := scene shipcoord objdata matlib api reenter
FUZZ_OBJ_DIR := $(BUILD)/fuzz
TEST_EXTRA   += $(FUZZ_TARGETS:%=$(BUILD)/test/test_fuzz_%)

$(FUZZ_OBJ_DIR)/%.o: test/fuzz/%.c test/fuzz/fuzz.h include/irisgl.h \
        test/fuzz/fuzz_api.c $(wildcard cmd/scene.h)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) -Icmd $(LIB_INC) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/test/test_fuzz_%: test/fuzz/runner.c $(FUZZ_OBJ_DIR)/fuzz_%.o \
        $(FUZZ_OBJ_DIR)/fuzz_util.o $(SCENE_OBJ) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -DFUZZ_NAME='"fuzz_$*"' \
	    -DFUZZ_CORPUS='"test/fuzz/corpus/$*"' $(ALL_LDFLAGS) -o $@ \
	    $(filter %.c %.o,$^) $(LIB_A) $(LIB_LIBS)

FUZZ_BUILD := build-fuzz
FUZZ_SCENE_OBJ := $(SCENE_OBJ:$(BUILD)/%=$(FUZZ_BUILD)/%)
FUZZ_SAN   := -fsanitize=address,undefined,float-cast-overflow \
              -fno-sanitize-recover=all -fno-omit-frame-pointer
T       ?= scene
SECONDS ?= 60
.PHONY: fuzz
fuzz:
	@$(MAKE) --no-print-directory CC=clang BUILD=$(FUZZ_BUILD) \
	    SANFLAGS='$(FUZZ_SAN) -fsanitize=fuzzer-no-link' \
	    $(FUZZ_BUILD)/libirisgl.a $(FUZZ_SCENE_OBJ)
	clang $(ALL_CPPFLAGS) -Icmd $(LIB_INC) -std=c11 -O1 -g $(FUZZ_SAN) -fsanitize=fuzzer \
	    -o $(FUZZ_BUILD)/fuzz_$(T) test/fuzz/fuzz_$(T).c test/fuzz/fuzz_util.c \
	    $(FUZZ_SCENE_OBJ) $(FUZZ_BUILD)/libirisgl.a $(LIB_LIBS)
	@mkdir -p $(FUZZ_BUILD)/corpus/$(T)
	$(FUZZ_BUILD)/fuzz_$(T) -max_total_time=$(SECONDS) -timeout=10 \
	    -artifact_prefix=$(FUZZ_BUILD)/ $(FUZZ_BUILD)/corpus/$(T) \
	    test/fuzz/corpus/$(T)
# --- end of the fuzz targets

# --- scaling bench: no quadratic cliffs (bench/cliffs.c) -------------------
#
#   make bench-cliffs   star-polygon fill and fan smoothing at doubling sizes

.PHONY: bench-cliffs
$(BENCH_DIR)/cliffs: $(BENCH_DIR)/cliffs.o $(BENCH_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

bench-cliffs: $(BENCH_DIR)/cliffs
	$(BENCH_DIR)/cliffs
# --- end of the scaling bench ------------------------------------------------

# --- live display (optional): SDL2 ------------------------------------------
# IRISGL_DISPLAY=window shows windows on the desktop through SDL2 when
# pkg-config finds it (Debian libsdl2-dev); without it lib/output/display_sdl.c
# builds as a stub and the library is headless only.

SDL_CFLAGS := $(shell $(PKG_CONFIG) --cflags sdl2 2>/dev/null)
SDL_LIBS   := $(shell $(PKG_CONFIG) --libs sdl2 2>/dev/null)
ifneq ($(SDL_LIBS),)
$(BUILD)/lib/output/display_sdl.o $(BUILD)/pic/output/display_sdl.o: \
    ALL_CPPFLAGS += -DIGL_HAVE_SDL2 $(SDL_CFLAGS)
LIB_LIBS += $(SDL_LIBS)
# with Xlib, a lost X server is caught (display_sdl.c) instead of ending
# the program
X11_LIBS := $(shell $(PKG_CONFIG) --libs x11 2>/dev/null)
ifneq ($(X11_LIBS),)
$(BUILD)/lib/output/display_sdl.o $(BUILD)/pic/output/display_sdl.o: \
    ALL_CPPFLAGS += -DIGL_HAVE_X11 $(shell $(PKG_CONFIG) --cflags x11)
LIB_LIBS += $(X11_LIBS)
endif
endif
# --- end of the live display ------------------------------------------------

# --- Debian packages --------------------------------------------------------
# Every block adds what it needs with += (anywhere in this file: the list is
# read when deps runs); `make deps` installs whatever is missing.

DEB_PACKAGES += build-essential pkg-config libpng-dev libopenexr-dev \
                gfortran python3 openexr mandoc
# clang: CI's `make test SANITIZE=clang` and `make fuzz`
DEB_PACKAGES += clang
# the live window (SDL2) and its test under Xvfb, driven by xdotool, read
# back with xwd
DEB_PACKAGES += libsdl2-dev xvfb xdotool x11-apps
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
# --- end of the Debian packages ---------------------------------------------

# --- material tools and digitized models (docs/irismat.md, docs/mesh2obj.md)
#
# irismat (cmd/irismat.c with its parts in cmd/irismat/) draws through the
# library and reads reference pictures with libpng.  mesh2obj (cmd/mesh2obj.c
# with cmd/mesh/) imports meshes with assimp and simplifies them with
# meshoptimizer; both are required packages, but a machine without them
# still builds: mesh2obj then only says it was built without them.

IRISMAT_OBJ := $(patsubst cmd/%.c,$(BUILD)/cmd/%.o,$(wildcard cmd/irismat/*.c))
$(IRISMAT_OBJ) $(BUILD)/cmd/irismat.o: $(wildcard cmd/irismat/*.h)
$(IRISMAT_OBJ): ALL_CPPFLAGS += -Icmd $(PNG_CFLAGS)
$(TOOLBIN)/irismat $(INST_DIR)/bin/irismat: $(IRISMAT_OBJ)

# `make figures` includes the swatch sheet of materials.lib
.PHONY: figures-materials
figures: figures-materials
figures-materials: $(TOOLBIN)/irismat
	@mkdir -p $(FIGURES_DIR)
	$(TOOLBIN)/irismat sheet --materials materials.lib \
	    -o $(FIGURES_DIR)/materials.png
	@echo "Every entry of materials.lib as a sphere under the standard" \
	    "light (irismat sheet)" > $(FIGURES_DIR)/materials.txt

# the solver's unit test links the solver itself
$(BUILD)/test/test_matfit: $(BUILD)/test/test_matfit.o \
        $(BUILD)/cmd/irismat/matfit.o $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)
$(BUILD)/test/test_matfit.o: ALL_CPPFLAGS += -Icmd/irismat

DEB_PACKAGES += libassimp-dev libmeshoptimizer-dev
# meshoptimizer has no pkg-config file: its header says it is there
MESH_OK := $(and $(shell $(PKG_CONFIG) --exists assimp && echo y),\
                 $(wildcard /usr/include/meshoptimizer.h))
ifneq ($(MESH_OK),)
MESH_OBJ := $(patsubst cmd/%.c,$(BUILD)/cmd/%.o,$(wildcard cmd/mesh/*.c))
$(MESH_OBJ) $(BUILD)/cmd/mesh2obj.o: $(wildcard cmd/mesh/*.h)
$(MESH_OBJ): ALL_CPPFLAGS += -Icmd $(shell $(PKG_CONFIG) --cflags assimp)
$(BUILD)/cmd/mesh2obj.o: ALL_CPPFLAGS += -DMESH2OBJ_HAVE_LIBS
$(TOOLBIN)/mesh2obj $(INST_DIR)/bin/mesh2obj: $(MESH_OBJ)
$(TOOLBIN)/mesh2obj $(INST_DIR)/bin/mesh2obj: \
    TOOL_LIBS := $(shell $(PKG_CONFIG) --libs assimp) -lmeshoptimizer

# digitized models: ships/digitized/NAME.ply through mesh2obj, with the
# options in NAME.opts, into the ships directory irisrender searches
DIGITIZED := $(patsubst ships/digitized/%.ply,$(SHIP_DIR)/%.obj,\
                 $(wildcard ships/digitized/*.ply))
ships: $(DIGITIZED)
$(DIGITIZED): $(SHIP_DIR)/%.obj: ships/digitized/%.ply \
        ships/digitized/%.opts $(TOOLBIN)/mesh2obj $(SHIP_MATERIALS)
	@mkdir -p $(@D)
	$(TOOLBIN)/mesh2obj $(shell cat ships/digitized/$*.opts) \
	    --materials $(SHIP_MATERIALS) -o $@ $<
endif
# --- end of material tools and digitized models ------------------------------

# --- manual pages ---------------------------------------------------------
#
# man/NAME.[135] are written as they are; man/NAME.in are templates whose
# keyword, variable and example sections man/gen.sh fills in from docs/
# (so the pages cannot drift from the documentation), into $(BUILD)/man.
# test/test_man.sh lints them all (mandoc -T lint).

MAN_GEN := $(patsubst man/%.in,$(BUILD)/man/%,$(wildcard man/*.in))

.PHONY: man
man: $(MAN_GEN)
all: man

$(BUILD)/man/%: man/%.in man/gen.sh $(wildcard docs/*.md)
	@mkdir -p $(@D)
	sh man/gen.sh $< > $@.tmp && mv $@.tmp $@

# --- install (make install / make uninstall) -----------------------------
#
#   make install [PREFIX=/usr/local] [DESTDIR=stage] [LIBDIR=...] ...
#
# GNU directory variables, upper case as Debian's rules pass them.  The
# headers get a directory of their own, INCLUDEDIR/irisgl, which irisgl.pc
# puts on the include path: <gl/gl.h>, <gl.h> and <gl/device.h> then work
# without a gl.h landing in INCLUDEDIR itself, beside (and shadowing, or
# shadowed by) other libraries' headers.  The installed tools are linked
# with DATADIR/irisgl compiled in (cmd/datadir.c), so they find their data
# from any directory; the tools in bin/ keep searching the source tree.
# Everything installed is listed in INSTALLED, which uninstall removes,
# with the directories of our own.

PREFIX      ?= /usr/local
EXEC_PREFIX ?= $(PREFIX)
BINDIR      ?= $(EXEC_PREFIX)/bin
LIBDIR      ?= $(EXEC_PREFIX)/lib
INCLUDEDIR  ?= $(PREFIX)/include
DATAROOTDIR ?= $(PREFIX)/share
DATADIR     ?= $(DATAROOTDIR)
MANDIR      ?= $(DATAROOTDIR)/man
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
INSTALL     ?= install
IGL_DATADIR := $(DATADIR)/irisgl
IGL_INCDIR  := $(INCLUDEDIR)/irisgl

INST_BIN  := $(CMD_SRC:cmd/%.c=$(INST_DIR)/bin/%)
INST_DATA_FILES := materials.lib $(wildcard scenes/*.scene)
MAN_PAGES := $(wildcard man/*.[135]) $(MAN_GEN)
HEADERS   := irisgl.h gl.h device.h gl/gl.h gl/device.h fgl.h fdevice.h

# the compiled-in data directory changes with PREFIX/DATADIR: a stamp
# holding it is rewritten (and the tools relinked) only when it does
$(INST_DIR)/datadir.stamp: FORCE
	@mkdir -p $(@D)
	@echo '$(PREFIX) $(LIBDIR) $(INCLUDEDIR) $(IGL_DATADIR)' > $@.tmp
	@if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi

$(INST_DIR)/datadir.o: cmd/datadir.c $(INST_DIR)/datadir.stamp
	$(CC) $(ALL_CPPFLAGS) -DTOOL_DATADIR='"$(IGL_DATADIR)"' $(ALL_CFLAGS) \
	    -c $< -o $@

$(INST_DIR)/bin/%: $(BUILD)/cmd/%.o $(INST_DIR)/datadir.o \
        $(filter-out %/datadir.o,$(CMD_COMMON_OBJ)) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(TOOL_LIBS) \
	    $(LIB_LIBS)

# ${prefix}-relative where the directories are under PREFIX
pc_dir = $(patsubst $(PREFIX)/%,$${prefix}/%,$(1))
$(INST_DIR)/irisgl.pc: include/irisgl.h $(INST_DIR)/datadir.stamp
	@mkdir -p $(@D)
	@{ echo 'prefix=$(PREFIX)'; \
	   echo 'libdir=$(call pc_dir,$(LIBDIR))'; \
	   echo 'includedir=$(call pc_dir,$(INCLUDEDIR))'; \
	   echo 'datadir=$(call pc_dir,$(IGL_DATADIR))'; echo; \
	   echo 'Name: irisgl'; \
	   echo 'Description: IRIS GL on a software IRIS-4D/70G, frames to PNG and EXR'; \
	   echo 'Version: $(VERSION)'; \
	   echo 'Cflags: -I$${includedir}/irisgl'; \
	   echo 'Libs: -L$${libdir} -lirisgl'; \
	   echo 'Libs.private: $(strip $(LIB_LIBS))'; } > $@

INSTALLED = $(addprefix $(BINDIR)/,$(notdir $(INST_BIN))) \
    $(LIBDIR)/libirisgl.a $(LIBDIR)/libirisgl.so.$(VERSION) \
    $(LIBDIR)/$(SONAME) $(LIBDIR)/libirisgl.so $(PKGCONFIGDIR)/irisgl.pc \
    $(HEADERS:%=$(IGL_INCDIR)/%) $(INST_DATA_FILES:%=$(IGL_DATADIR)/%) \
    $(SHIP_NAMES:%=$(IGL_DATADIR)/ships/%.obj) \
    $(foreach m,$(MAN_PAGES),$(MANDIR)/man$(subst .,,$(suffix $(m)))/$(notdir $(m)))
INSTALLED_DIRS = $(IGL_INCDIR)/gl $(IGL_INCDIR) $(IGL_DATADIR)/ships \
    $(IGL_DATADIR)/scenes $(IGL_DATADIR)

install: lib ships man $(INST_BIN) $(INST_DIR)/irisgl.pc
	$(INSTALL) -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR) \
	    $(DESTDIR)$(PKGCONFIGDIR) $(DESTDIR)$(IGL_INCDIR)/gl \
	    $(DESTDIR)$(IGL_DATADIR)/ships $(DESTDIR)$(IGL_DATADIR)/scenes
	$(INSTALL) -m 755 $(INST_BIN) $(DESTDIR)$(BINDIR)
	$(INSTALL) -m 644 $(LIB_A) $(DESTDIR)$(LIBDIR)
	$(INSTALL) -m 755 $(LIB_SO) $(DESTDIR)$(LIBDIR)
	ln -sf libirisgl.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libirisgl.so
	$(INSTALL) -m 644 $(INST_DIR)/irisgl.pc $(DESTDIR)$(PKGCONFIGDIR)
	for h in $(HEADERS); do \
	    $(INSTALL) -m 644 include/$$h $(DESTDIR)$(IGL_INCDIR)/$$h || exit 1; \
	done
	$(INSTALL) -m 644 materials.lib $(DESTDIR)$(IGL_DATADIR)
	$(INSTALL) -m 644 $(wildcard scenes/*.scene) $(DESTDIR)$(IGL_DATADIR)/scenes
	$(INSTALL) -m 644 $(SHIP_OBJDATA) $(DESTDIR)$(IGL_DATADIR)/ships
	$(if $(MAN_PAGES),for m in $(MAN_PAGES); do \
	    d=$(DESTDIR)$(MANDIR)/man$${m##*.}; \
	    $(INSTALL) -d $$d && $(INSTALL) -m 644 $$m $$d || exit 1; \
	done)

uninstall:
	rm -f $(addprefix $(DESTDIR),$(INSTALLED))
	-rmdir $(addprefix $(DESTDIR),$(INSTALLED_DIRS)) 2>/dev/null
# --- end of install -------------------------------------------------------

# Removes what make made, and only that: a user's own renders in out/ stay.
clean:
	rm -rf build build-san build-clang build-fuzz build-novec bin \
	    $(FIGURES_DIR)
	rm -f out/bridge.png out/bridge.exr
	-rmdir out 2>/dev/null || true

distclean: clean

# --- irisgl-cc: the period compiler driver (man/irisgl-cc.1) --------------
# cmd/irisgl-cc.sh with the directories filled in: $(TOOLBIN)/irisgl-cc
# finds the source tree's headers and $(BUILD)'s library, the installed
# one INCLUDEDIR/irisgl and LIBDIR (and, run from under a DESTDIR, the
# staged ones beside it); the installed one is written at every install,
# BINDIR being one of its directories.  test/test_irisgl_cc.sh runs it.
IRISGL_CC_SRC := cmd/irisgl-cc.sh
irisgl_cc_fill = sed -e 's|@INCDIR@|$(1)|' -e 's|@LIBDIR@|$(2)|' \
    -e 's|@BINDIR@|$(3)|' -e 's|@VERSION@|$(VERSION)|' $(IRISGL_CC_SRC)

tools: $(TOOLBIN)/irisgl-cc
$(TOOLBIN)/irisgl-cc: $(IRISGL_CC_SRC) include/irisgl.h
	@mkdir -p $(@D)
	$(call irisgl_cc_fill,$(CURDIR)/include,$(CURDIR)/$(BUILD),) > $@.tmp
	chmod 755 $@.tmp && mv $@.tmp $@

$(INST_DIR)/irisgl-cc: $(IRISGL_CC_SRC) include/irisgl.h FORCE
	@mkdir -p $(@D)
	$(call irisgl_cc_fill,$(IGL_INCDIR),$(LIBDIR),$(BINDIR)) > $@.tmp
	chmod 755 $@.tmp && mv $@.tmp $@

.PHONY: install-irisgl-cc
install: install-irisgl-cc
install-irisgl-cc: $(INST_DIR)/irisgl-cc
	$(INSTALL) -d $(DESTDIR)$(BINDIR)
	$(INSTALL) -m 755 $(INST_DIR)/irisgl-cc $(DESTDIR)$(BINDIR)/irisgl-cc
INSTALLED += $(BINDIR)/irisgl-cc
# --- end of irisgl-cc ---------------------------------------------------------

# --- AIS track source (docs/ais.md) -----------------------------------------
# irisrender --ais decodes AIS through gpsd's gpsdecode (gpsd-clients, run
# as a child process) and reads its JSON with json-c; without json-c it
# still builds and --ais says what is missing.
DEB_PACKAGES += gpsd-clients libjson-c-dev
JSONC_LIBS := $(shell $(PKG_CONFIG) --libs json-c 2>/dev/null)
ifneq ($(JSONC_LIBS),)
$(BUILD)/cmd/irisrender/ais_decode.o: ALL_CPPFLAGS += -DIRISRENDER_HAVE_JSONC \
    $(shell $(PKG_CONFIG) --cflags json-c)
$(TOOLBIN)/irisrender $(INST_DIR)/bin/irisrender: TOOL_LIBS += $(JSONC_LIBS)
endif
$(IRISRENDER_OBJ): $(wildcard cmd/irisrender/*.h)

# the 1,000-target bench (docs/ais.md) draws through the track source's
# own code; `make bench-ais` runs it
$(BENCH_DIR)/aisrate: $(BENCH_DIR)/aisrate.o \
        $(IRISRENDER_OBJ) \
        $(BENCH_COMMON_OBJ) $(CMD_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(JSONC_LIBS) \
	    $(LIB_LIBS)
$(BENCH_DIR)/aisrate.o: $(wildcard cmd/irisrender/*.h)

# the drawing test calls the track source's own code
$(BUILD)/test/test_ais_view: $(BUILD)/test/test_ais_view.o $(IRISRENDER_OBJ) \
        $(CMD_COMMON_OBJ) $(TEST_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(JSONC_LIBS) \
	    $(LIB_LIBS)
$(BUILD)/test/test_ais_view.o: ALL_CPPFLAGS += -Icmd
$(BUILD)/test/test_ais_view.o: $(wildcard cmd/irisrender/*.h)
bench-build: $(BENCH_DIR)/aisrate
test-run: $(BENCH_DIR)/aisrate
.PHONY: bench-ais
bench-ais: $(BENCH_DIR)/aisrate ships
	$(BENCH_DIR)/aisrate -n 1000 -o $(BENCH_RESULTS)
# --- end of AIS track source -------------------------------------------------

# --- install: the digitized models ------------------------------------------
# The models mesh2obj builds from ships/digitized/ are ships like the
# others: scenes/digitized.scene places the tug, so the installed scene
# needs DATADIR/irisgl/ships/tug.obj beside the typed-in ships.
.PHONY: install-digitized
install: install-digitized
install-digitized: $(DIGITIZED)
	$(if $(DIGITIZED),$(INSTALL) -d $(DESTDIR)$(IGL_DATADIR)/ships)
	$(if $(DIGITIZED),$(INSTALL) -m 644 $(DIGITIZED) $(DESTDIR)$(IGL_DATADIR)/ships)

INSTALLED += $(DIGITIZED:$(SHIP_DIR)/%=$(IGL_DATADIR)/ships/%)
# --- end of install: the digitized models -------------------------------------

# --- CMake package (cmake/, docs in README.md "Installing") ----------------
# make install also writes LIBDIR/cmake/irisgl/irisglConfig.cmake and
# irisglConfigVersion.cmake from cmake/*.in: find_package(irisgl) then
# gives irisgl::irisgl and irisgl::irisgl_static.  The config finds the
# library from its own directory and the headers and data through paths
# relative to it, so a staged or moved install works too.

CMAKEDIR     ?= $(LIBDIR)/cmake/irisgl
CMAKE_CONFIG := irisglConfig.cmake irisglConfigVersion.cmake
# the static link's libraries as a CMake list; the pointer size (asked of
# the compiler only when the files are written) for the version file
CMAKE_LIB_LIBS = $(subst $(eval) ,;,$(strip $(LIB_LIBS)))
SIZEOF_VOID_P = $(shell echo __SIZEOF_POINTER__ | $(CC) -E -P - 2>/dev/null | tail -n 1)
cmake_rel = $(shell realpath -m --relative-to=$(CMAKEDIR) $(1))

$(CMAKE_CONFIG:%=$(INST_DIR)/%): $(INST_DIR)/%: cmake/%.in include/irisgl.h \
        $(INST_DIR)/datadir.stamp
	@mkdir -p $(@D)
	sed -e 's|@VERSION@|$(VERSION)|g' \
	    -e 's|@MAJOR@|$(call version_part,MAJOR)|g' \
	    -e 's|@SONAME@|$(SONAME)|g' \
	    -e 's|@SIZEOF_VOID_P@|$(SIZEOF_VOID_P)|g' \
	    -e 's|@INC_REL@|$(call cmake_rel,$(IGL_INCDIR))|g' \
	    -e 's|@DATA_REL@|$(call cmake_rel,$(IGL_DATADIR))|g' \
	    -e 's|@LIB_LIBS@|$(CMAKE_LIB_LIBS)|g' $< > $@.tmp && mv $@.tmp $@

.PHONY: install-cmake
install: install-cmake
install-cmake: $(CMAKE_CONFIG:%=$(INST_DIR)/%)
	$(INSTALL) -d $(DESTDIR)$(CMAKEDIR)
	$(INSTALL) -m 644 $^ $(DESTDIR)$(CMAKEDIR)

INSTALLED += $(CMAKE_CONFIG:%=$(CMAKEDIR)/%)
INSTALLED_DIRS += $(CMAKEDIR)
# --- end of CMake package ---------------------------------------------------

# --- Debian packaging (debian/, debian/README.source) ----------------------
#   make debian-symbols   rewrites debian/libirisgl0.symbols from the built
#                         library (tools/pkg/symbols.sh)
#   make debs             the .debs from a fresh clone of the committed tree,
#                         built in a temporary directory, then lintian; the
#                         packages and lintian's report in $(BUILD)/debs
DEB_PACKAGES += debhelper lintian cmake dpkg-dev fakeroot

.PHONY: debian-symbols debs debs-run
debian-symbols: $(LIB_SO)
	sh tools/pkg/symbols.sh $(LIB_SO) debian/libirisgl0.symbols

# the programs `make install` puts in BINDIR (test/test_debian.sh)
.PHONY: print-tools
print-tools:
	@echo $(notdir $(INST_BIN))

debs: deps
	@$(MAKE) --no-print-directory debs-run
debs-run:
	sh tools/pkg/debs.sh $(BUILD)/debs
# --- end of Debian packaging ------------------------------------------------

# --- make test builds every extra test program: blocks above add to
# TEST_EXTRA after test-run is written, and make takes a rule's
# prerequisites where the rule stands, so they are named again here
test-run: $(TEST_EXTRA)
# --- end of the test extras ----------------------------------------------

# header dependencies written by -MMD (see DEPFLAGS)
-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
