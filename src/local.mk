# src/local.mk - libmrlg, the engine: physics and case files, no terminal or drawing.
lib_LIBRARIES += src/libmrlg.a
src_libmrlg_a_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(INIH_CFLAGS) $(UDUNITS_CFLAGS) -pthread
src_libmrlg_a_SOURCES = \
	src/error.c src/error.h \
	src/valve.c src/valve.h \
	src/strut.c src/strut.h \
	src/impact.c src/impact.h \
	src/gaptune.c src/gaptune.h \
	src/sweep.c src/sweep.h
pkginclude_HEADERS += src/error.h src/valve.h src/strut.h src/impact.h \
	src/gaptune.h src/sweep.h

# What a program linking libmrlg needs besides it.
MRLG_LIBS = src/libmrlg.a $(GSL_LIBS) $(INIH_LIBS) $(UDUNITS_LIBS) $(LIBS) -lpthread
