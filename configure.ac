# configure.ac for mrlg, the magnetorheological landing-gear workbench.
AC_PREREQ([2.69])
AC_INIT([mrlg], [0.1.0], [maintainers@users.noreply.mrlg.example], [mrlg])
AC_CONFIG_SRCDIR([src/valve.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Wno-portability])
AM_SILENT_RULES([yes])

AC_PROG_CC
AC_USE_SYSTEM_EXTENSIONS
AM_PROG_AR
AC_PROG_RANLIB
AC_PROG_AWK
AC_REQUIRE_AUX_FILE([tap-driver.sh])
PKG_PROG_PKG_CONFIG

# The engine needs GSL, inih and udunits2; the report and the TUI are optional
# parts (--without-report, --without-tui), so the library can be built and
# installed alone.  Each dependency names the Debian package that provides it
# (MRLG_NEED, m4/mrlg.m4).
AC_ARG_WITH([report], [AS_HELP_STRING([--without-report],
  [do not build mrlg-report (no cairo, pango or libxlsxwriter needed)])],
  [], [with_report=yes])
AC_ARG_WITH([tui], [AS_HELP_STRING([--without-tui],
  [do not build mrlg-tui (no ncurses needed)])], [], [with_tui=yes])

MRLG_NEED([GSL], [gsl >= 2.5], [libgsl-dev])
MRLG_NEED([INIH], [inih], [libinih-dev])
AS_IF([test "x$with_report" != xno], [
  MRLG_NEED([CAIRO], [cairo >= 1.16 cairo-pdf cairo-png pangocairo >= 1.44 fontconfig],
    [libcairo2-dev libpango1.0-dev libfontconfig-dev])
  MRLG_NEED([XLSX], [xlsxwriter >= 1.0], [libxlsxwriter-dev])])
AS_IF([test "x$with_tui" != xno], [MRLG_NEED([NCURSES], [ncursesw >= 6], [libncurses-dev])])
AM_CONDITIONAL([MRLG_REPORT], [test "x$with_report" != xno])
AM_CONDITIONAL([MRLG_TUI], [test "x$with_tui" != xno])
AC_SUBST([with_report])
AC_SUBST([with_tui])

# udunits2 ships a .pc file on Debian but not everywhere; fall back to a search.
PKG_CHECK_MODULES([UDUNITS], [udunits >= 2.2], [], [
  AC_CHECK_HEADER([udunits2.h], [], [AC_MSG_ERROR([udunits2.h not found: install libudunits2-dev])])
  AC_SEARCH_LIBS([ut_read_xml], [udunits2], [UDUNITS_LIBS="-ludunits2"],
    [AC_MSG_ERROR([libudunits2 not found: install libudunits2-dev])])])
AC_SEARCH_LIBS([sqrt], [m])
# mrlg-report's zip level (render/zip-level.c) finds zlib's deflateInit2_ by dlsym.
AC_SEARCH_LIBS([dlsym], [dl])
MRLG_PTHREAD

AC_ARG_ENABLE([werror], [AS_HELP_STRING([--enable-werror], [treat warnings as errors])])
AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with AddressSanitizer and UndefinedBehaviorSanitizer])])

MRLG_WARN="-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wformat=2 -Wvla"
AS_IF([test "x$enable_werror" = xyes], [MRLG_WARN="$MRLG_WARN -Werror"])
AS_IF([test "x$enable_sanitizers" = xyes],
  [MRLG_SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"],
  [MRLG_SAN=""])
AC_SUBST([MRLG_WARN])
AC_SUBST([MRLG_SAN])

# The man pages carry the version and date of the build.
MRLG_DATE=`date -u -d "@${SOURCE_DATE_EPOCH:-$(date +%s)}" +%Y-%m-%d 2>/dev/null || date -u +%Y-%m-%d`
AC_SUBST([MRLG_DATE])

AC_CONFIG_FILES([Makefile mrlg.pc])
AC_OUTPUT
