# SPDX-License-Identifier: MIT
# mk/fortran.mk - the FORTRAN binding (docs/fortran.md).
# tools/fortran/genbind.py reads include/irisgl.h and two small tables and
# writes the gfortran entry points (compiled into both libraries, so
# FORTRAN programs link with -lirisgl) and include/fgl.h and
# include/fdevice.h, replaced only when what they say changes.
# test/test_fortran*.sh check them and run FORTRAN programs.
# FORTRAN_DEPS are the generator's inputs (not compile dependencies).

.PHONY: fortran-coverage

PYTHON       ?= python3
FORTRAN_GEN  := tools/fortran/genbind.py
FORTRAN_DEPS := include/irisgl.h $(FORTRAN_GEN) tools/fortran/cheader.py \
                tools/fortran/calls.tab tools/fortran/names.tab
FORTRAN_DIR  := $(BUILD)/fortran
FORTRAN_C    := $(FORTRAN_DIR)/fortran_calls.c
DEB_PACKAGES += gfortran python3

$(FORTRAN_C): $(FORTRAN_DEPS)
	@mkdir -p $(@D)
	$(PYTHON) $(FORTRAN_GEN) include/irisgl.h --c $@

$(FORTRAN_DIR)/fortran_calls.o: $(FORTRAN_C)
	$(CC) $(ALL_CPPFLAGS) $(LIB_INC) $(ALL_CFLAGS) -fvisibility=hidden -c $< -o $@

$(FORTRAN_DIR)/fortran_calls.pic.o: $(FORTRAN_C)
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
fortran-coverage:
	$(PYTHON) $(FORTRAN_GEN) include/irisgl.h --coverage docs/api-coverage.md
