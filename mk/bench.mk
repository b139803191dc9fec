# SPDX-License-Identifier: MIT
# mk/bench.mk - bench and figures (bench/README.md).
#
#   make bench        polygon-rate, thesis-scene and side-by-side benches,
#                     tables on stdout, CSV and charts under bench/results/
#                     (a few minutes)
#   make bench-quick  the same programs, fewer repetitions (under a minute)
#   make figures      the thesis's comparisons as PNGs in out/figures/, and
#                     the bridge scene in every mode in out/figures/gallery/
#   make bench-mesa, bench-sweep, bench-cliffs, bench-ais   (below)
#
# Timing lives here only, never in `make test`; the tests run the bench
# programs' --help, so `make test` builds them (TEST_EXTRA).

.PHONY: bench bench-quick figures bench-build speed-table

BENCH_DIR     := $(BUILD)/bench
# bench_util.c refers to irisgl_set_threads and irisgl_get_threads weakly
# (so the bench also runs against a library without them); a weak
# reference pulls no member out of a static archive, so the link asks
# for them by name.
BENCH_LDFLAGS := -Wl,-u,irisgl_set_threads -Wl,-u,irisgl_get_threads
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
TEST_EXTRA  += $(BENCH_BIN) $(BENCH_DIR)/figures

bench-build: $(BENCH_BIN)

$(BENCH_DIR)/%.o: bench/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) -Icmd $(BENCH_DEFS) $(ALL_CFLAGS) -c $< -o $@

$(BENCH_DIR)/polyrate: $(BENCH_DIR)/polyrate.o $(BENCH_DIR)/chart.o \
        $(BENCH_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) $(BENCH_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

$(BENCH_DIR)/scenerate: $(BENCH_DIR)/scenerate.o $(BENCH_COMMON_OBJ) \
        $(CMD_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) $(BENCH_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

$(BENCH_DIR)/figures: $(BENCH_DIR)/figures.o \
        $(FIGURE_SRC:bench/%.c=$(BENCH_DIR)/%.o) $(BENCH_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) $(BENCH_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

BENCH_NO_SCENE := echo "bench: no cmd/scene.c yet: thesis-scene bench skipped"

bench: $(BENCH_BIN)
	$(BENCH_DIR)/polyrate -o $(BENCH_RESULTS)
	$(if $(BENCH_SCENE),$(BENCH_SCENE) -o $(BENCH_RESULTS),@$(BENCH_NO_SCENE))
	$(if $(BENCH_SBS),$(BENCH_DIR)/sidebyside -o $(BENCH_RESULTS),@$(BENCH_NO_SCENE))
	sh bench/speed_table.sh --update README.md docs/irisrender.md

# the speed figures of README.md and docs/irisrender.md, from the results
speed-table:
	sh bench/speed_table.sh --update README.md docs/irisrender.md

bench-quick: $(BENCH_BIN)
	$(BENCH_DIR)/polyrate --quick -o $(BENCH_RESULTS)
	$(if $(BENCH_SCENE),$(BENCH_SCENE) --quick -o $(BENCH_RESULTS),@$(BENCH_NO_SCENE))
	$(if $(BENCH_SBS),$(BENCH_DIR)/sidebyside --quick -o $(BENCH_RESULTS),@$(BENCH_NO_SCENE))

figures: $(BENCH_DIR)/figures $(TOOLBIN)/irisrender ships
	$(BENCH_DIR)/figures $(FIGURES_DIR)
	sh bench/gallery.sh $(TOOLBIN)/irisrender $(FIGURES_DIR)/gallery

# `make figures` includes the swatch sheet of materials.lib (irismat)
.PHONY: figures-materials
figures: figures-materials
figures-materials: $(TOOLBIN)/irismat
	@mkdir -p $(FIGURES_DIR)
	$(TOOLBIN)/irismat sheet --materials materials.lib \
	    -o $(FIGURES_DIR)/materials.png
	@echo "Every entry of materials.lib as a sphere under the standard" \
	    "light (irismat sheet)" > $(FIGURES_DIR)/materials.txt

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

$(BENCH_DIR)/sbs_mesa_osmesa.o: bench/sbs_mesa.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) -Icmd -DBENCH_HAVE_OSMESA \
	    $(shell $(PKG_CONFIG) --cflags osmesa 2>/dev/null) $(BENCH_DEFS) \
	    $(ALL_CFLAGS) -c $< -o $@

$(BENCH_DIR)/sidebyside $(BENCH_DIR)/sweep: $(BENCH_DIR)/%: $(BENCH_DIR)/%.o \
        $(SBS_OBJ) $(BENCH_COMMON_OBJ) $(CMD_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) $(BENCH_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS) \
	    $(OSMESA_LIBS)

.PHONY: bench-mesa bench-mesa-run bench-sweep
bench-mesa:
	@$(MAKE) --no-print-directory deps DEB_PACKAGES=libosmesa6-dev
	@$(MAKE) --no-print-directory bench-mesa-run

bench-mesa-run: $(BENCH_DIR)/sidebyside
	$(if $(OSMESA_LIBS),,$(error no OSMesa found by pkg-config after installing libosmesa6-dev))
	@mkdir -p out
	$(BENCH_DIR)/sidebyside -o $(BENCH_RESULTS) --images out/sidebyside
	sh bench/speed_table.sh --update README.md docs/irisrender.md

bench-sweep: $(BENCH_DIR)/sweep
	$(BENCH_DIR)/sweep -o $(BENCH_RESULTS)
# --- end of the side-by-side bench

# --- scaling bench: no quadratic cliffs (bench/cliffs.c) -------------------
#
#   make bench-cliffs   star-polygon fill and fan smoothing at doubling sizes

.PHONY: bench-cliffs
$(BENCH_DIR)/cliffs: $(BENCH_DIR)/cliffs.o $(BENCH_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) $(BENCH_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(LIB_LIBS)

bench-cliffs: $(BENCH_DIR)/cliffs
	$(BENCH_DIR)/cliffs
# --- end of the scaling bench ------------------------------------------------

# --- the AIS bench (docs/ais.md) ---------------------------------------------
# the 1,000-target bench draws through the track source's own code
# (IRISRENDER_OBJ and JSONC_LIBS, mk/tools.mk); `make bench-ais` runs it
.PHONY: bench-ais
$(BENCH_DIR)/aisrate: $(BENCH_DIR)/aisrate.o \
        $(IRISRENDER_OBJ) \
        $(BENCH_COMMON_OBJ) $(CMD_COMMON_OBJ) $(LIB_A)
	$(CC) $(ALL_LDFLAGS) $(BENCH_LDFLAGS) -o $@ $(filter %.o,$^) $(LIB_A) $(JSONC_LIBS) \
	    $(LIB_LIBS)
bench-build: $(BENCH_DIR)/aisrate
TEST_EXTRA += $(BENCH_DIR)/aisrate
bench-ais: $(BENCH_DIR)/aisrate ships
	$(BENCH_DIR)/aisrate -n 1000 -o $(BENCH_RESULTS)
# --- end of the AIS bench ----------------------------------------------------
