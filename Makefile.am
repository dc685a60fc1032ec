# Makefile.am - one non-recursive build; each directory adds its part in local.mk.
ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -I$(top_srcdir)/src -I$(top_builddir)/src \
	-DMRLG_DATADIR='"$(pkgdatadir)"'
AM_CFLAGS = $(MRLG_WARN) $(MRLG_SAN)
AM_LDFLAGS = $(MRLG_SAN)

bin_PROGRAMS =
noinst_PROGRAMS =
lib_LIBRARIES =
noinst_LIBRARIES =
pkginclude_HEADERS =
check_PROGRAMS =
check_SCRIPTS =
TESTS =
EXTRA_DIST = COPYING README.md bootstrap .ci/run m4/mrlg.m4
CLEANFILES =
BUILT_SOURCES =
dist_pkgdata_DATA =
man_MANS =

LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
TESTS_ENVIRONMENT = top_srcdir='$(abs_top_srcdir)' top_builddir='$(abs_top_builddir)' \
	with_report='$(with_report)' with_tui='$(with_tui)'

include src/local.mk
include render/local.mk
include ui/local.mk
include tests/local.mk
include tests/fuzz/local.mk
include man/local.mk
include bench/local.mk
