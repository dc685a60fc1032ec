# src/local.mk - libmrlg, the engine: physics and case files, no terminal or drawing.
lib_LIBRARIES += src/libmrlg.a
src_libmrlg_a_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(INIH_CFLAGS) $(UDUNITS_CFLAGS) $(PTHREAD_CFLAGS)
src_libmrlg_a_SOURCES = \
	src/error.c src/error.h \
	src/axis.c src/axis.h \
	src/atomic.c src/atomic.h \
	src/file-read.c src/file-read.h \
	src/valve.c src/valve.h \
	src/number.c src/number.h \
	src/units.c src/units.h \
	src/case.c src/case-schema.c src/case.h \
	src/material.c src/material.h \
	src/geometry.c src/geometry.h \
	src/magnet.c src/magnet.h \
	src/powtab.c src/powtab.h \
	src/coil.c src/coil.h \
	src/control.c src/control.h \
	src/kink.c src/kink.h \
	src/orifice.c src/orifice.h \
	src/envelope.c src/envelope.h \
	src/control-study.c src/control-study.h \
	src/sizing.c src/sizing.h \
	src/design.c src/design.h \
	src/case-model.c src/case-model.h \
	src/quantity.c src/quantity.h \
	src/figures.c src/figures.h \
	src/review.c src/review.h \
	src/strut.c src/strut.h src/strut-rates.h \
	src/impact.c src/impact.h src/impact-private.h \
	src/impact-model.c src/impact-step.c src/impact-ck.h src/impact-expo.c src/impact-expo.h src/impact-events.c \
	src/impact-control.c src/impact-control.h \
	src/gaptune.c src/gaptune.h \
	src/impact-sweep.c src/impact-sweep.h \
	src/certification.c src/certification.h \
	src/requirements.c src/requirements.h \
	src/rng.c src/rng.h \
	src/dist.c src/dist.h \
	src/survey.c src/survey.h \
	src/stats.c src/stats.h \
	src/measure.c src/measure.h \
	src/compare.c src/compare.h \
	src/validate.c src/validate.h \
	src/fit.c src/fit.h
nodist_src_libmrlg_a_SOURCES = src/builtin-data.c
pkginclude_HEADERS += src/error.h src/axis.h src/atomic.h src/valve.h src/number.h src/units.h src/case.h src/material.h \
	src/geometry.h src/magnet.h src/coil.h src/control.h src/orifice.h src/envelope.h src/control-study.h src/sizing.h src/design.h \
	src/strut.h src/impact.h src/gaptune.h src/impact-sweep.h src/case-model.h \
	src/figures.h src/review.h src/quantity.h src/certification.h src/requirements.h \
	src/rng.h src/dist.h src/survey.h src/stats.h \
	src/measure.h src/compare.h src/validate.h src/fit.h

# The default case and its data, built into the library.
MRLG_BUILTIN_FILES = templates/i23-nose.ini templates/1018-steel.bh templates/mr-fluid.bht
dist_pkgdata_DATA += $(MRLG_BUILTIN_FILES) templates/far23-example.ini templates/survey.sbatch
# A synthetic drop test in the rig-data format of [measurement] (README, mrlg-case(5)).
dist_pkgdata_DATA += templates/i23-drop.csv
EXTRA_DIST += src/embed.sh
BUILT_SOURCES += src/builtin-data.c
CLEANFILES += src/builtin-data.c
src/builtin-data.c: $(srcdir)/src/embed.sh $(MRLG_BUILTIN_FILES:%=$(srcdir)/%)
	$(AM_V_GEN)$(MKDIR_P) src && $(SHELL) $(srcdir)/src/embed.sh \
	    $(MRLG_BUILTIN_FILES:%=$(srcdir)/%) > $@-t && mv $@-t $@

# What a program linking libmrlg needs besides it.
MRLG_LIBS = src/libmrlg.a $(GSL_LIBS) $(INIH_LIBS) $(UDUNITS_LIBS) $(LIBS) $(PTHREAD_LIBS)

# pkg-config file of the installed engine.
pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = mrlg.pc
EXTRA_DIST += mrlg.pc.in
