# SPDX-License-Identifier: MIT
# mk/install.mk - make install / make uninstall, and what they install:
# the libraries, headers, irisgl.pc, the tools linked with their data
# directory compiled in, the data (materials, scenes, ships, digitized
# models), the manual pages, irisgl-cc and the CMake package.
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

.PHONY: install uninstall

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

# ${prefix}-relative where the directories are under PREFIX; the header
# is a prerequisite for the version the file states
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

# --- install: irisgl-cc (mk/tools.mk) ---------------------------------------
# the installed driver names INCLUDEDIR/irisgl, LIBDIR and BINDIR; it is
# written at every install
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
# --- end of install: irisgl-cc -----------------------------------------------

# --- install: the digitized models ------------------------------------------
# The models mesh2obj builds from ships/digitized/ (mk/ships.mk) are ships
# like the others: scenes/digitized.scene places the tug, so the installed
# scene needs DATADIR/irisgl/ships/tug.obj beside the typed-in ships.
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
