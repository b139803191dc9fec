# SPDX-License-Identifier: MIT
# mk/lib.mk - the library: every lib/*/*.c into $(BUILD)/libirisgl.a
# and libirisgl.so (hidden visibility: only the IRIS GL names are
# exported), the base kit's own archive, and `make print-libs`.
# Sources are found by wildcard: a new lib/<stage>/x.c is built, and a
# new lib/<stage>/ folder is on the include path, with no edit here.

.PHONY: lib print-libs

# lib/ is one folder per pipeline stage (lib/README.md); its headers are
# found by name, so a stage includes another's door as "raster.h".
LIB_DIRS := $(sort $(patsubst %/,%,$(dir $(wildcard lib/*/*.[ch]))))
LIB_INC  := $(addprefix -I,$(LIB_DIRS))
LIB_SRC := $(wildcard lib/*/*.c)
LIB_OBJ := $(LIB_SRC:lib/%.c=$(BUILD)/lib/%.o)
LIB_PIC := $(LIB_SRC:lib/%.c=$(BUILD)/pic/%.o)
LIB_A   := $(BUILD)/libirisgl.a
LIB_SO  := $(BUILD)/libirisgl.so.$(VERSION)

lib: $(LIB_A) $(LIB_SO) $(BUILD)/libirisgl.so

$(BUILD)/lib/%.o: lib/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(LIB_INC) $(PNG_CFLAGS) $(EXR_CFLAGS) $(ALL_CFLAGS) \
	    -fvisibility=hidden -c $< -o $@

$(BUILD)/pic/%.o: lib/%.c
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
