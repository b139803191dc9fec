# SPDX-License-Identifier: MIT
# mk/display.mk - the optional live display: IRISGL_DISPLAY=window shows
# windows on the desktop through SDL2 when pkg-config finds it (Debian
# libsdl2-dev); without it lib/output/display_sdl.c builds as a stub and
# the library is headless only.  Adds to LIB_LIBS, so every link of the
# library (and print-libs, irisgl.pc, the CMake config) names SDL2 too.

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

# the live window (SDL2) and its test under Xvfb, driven by xdotool, read
# back with xwd
DEB_PACKAGES += libsdl2-dev xvfb xdotool x11-apps
