# SPDX-License-Identifier: MIT
# mk/fuzz.mk - fuzz targets (test/fuzz/).
#
# One libFuzzer target per parser, one for the API and one for re-entry
# from warning handlers (reenter: the API's decoder, called back from
# every warning; it reads lib/core/context.h).  `make test` runs
# each as a plain program over its committed corpus (test/fuzz/corpus/T);
#   make fuzz T=scene SECONDS=60
# runs a campaign with clang (T: scene shipcoord objdata matlib api
# reenter): new
# inputs go to build-fuzz/corpus/T, a crash to build-fuzz/crash-*.

.PHONY: fuzz

FUZZ_TARGETS := scene shipcoord objdata matlib api reenter
FUZZ_OBJ_DIR := $(BUILD)/fuzz
TEST_EXTRA   += $(FUZZ_TARGETS:%=$(BUILD)/test/test_fuzz_%)
# clang: the campaigns (and CI's `make test SANITIZE=clang`)
DEB_PACKAGES += clang

$(FUZZ_OBJ_DIR)/%.o: test/fuzz/%.c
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
