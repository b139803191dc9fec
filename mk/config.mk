# SPDX-License-Identifier: MIT
# mk/config.mk - the toolchain and the flags every other mk/*.mk compiles
# with: CC/CFLAGS/CPPFLAGS/LDFLAGS from the user, the sanitizer builds and
# their build trees (BUILD, TOOLBIN), the version read from the public
# header, libpng and OpenEXR through pkg-config, and the threads.
# Included first: the other files read these variables as they are read.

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
DEB_PACKAGES += build-essential pkg-config libpng-dev libopenexr-dev

WARN      := -Wall -Wextra
STD       := -std=c11
# -MMD -MP: every object also gets a .d file listing the headers it
# includes (the top-level Makefile reads them back last), so a changed
# header rebuilds exactly what includes it.  No rule names a header.
DEPFLAGS  := -MMD -MP
# lib/base (the shared helper kit, mk/lib.mk) is on every include path:
# the library, tools, tests and benches include "base.h".
ALL_CPPFLAGS := -Iinclude -Ilib/base -D_POSIX_C_SOURCE=200809L $(DEPFLAGS) \
                $(CPPFLAGS)
ALL_CFLAGS   := $(STD) $(WARN) $(SANFLAGS) $(CFLAGS)
ALL_LDFLAGS  := $(SANFLAGS) $(LDFLAGS)
LIB_LIBS     := $(PNG_LIBS) $(EXR_LIBS) -lm
# --- drawing threads (lib/bands/band_pool.c): POSIX threads
ALL_CFLAGS += -pthread
LIB_LIBS   += -pthread
# --- end of drawing threads

# Keep intermediate objects (tools and tests are built through pattern
# chains); deleting them would only make the next build do more work.
.SECONDARY:
# a prerequisite that is never up to date: its target's recipe always
# runs (and rewrites the target only when its content changes)
.PHONY: FORCE
