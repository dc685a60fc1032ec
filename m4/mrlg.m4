# m4/mrlg.m4 - mrlg's own configure macros.

# MRLG_NEED(VAR, MODULES, DEBIAN-PACKAGES)
# PKG_CHECK_MODULES, failing with the Debian package to install, so a missing
# dependency tells the user exactly what to do (see ./bootstrap).
AC_DEFUN([MRLG_NEED], [PKG_CHECK_MODULES([$1], [$2], [],
  [AC_MSG_ERROR([$2 not found: install the Debian package $3 (see ./bootstrap)])])])

# MRLG_PTHREAD
# Set PTHREAD_CFLAGS and PTHREAD_LIBS for the threaded sweeps: the compiler's
# -pthread where it links pthread_create, otherwise a search for the library.
AC_DEFUN([MRLG_PTHREAD], [
  AC_CACHE_CHECK([whether $CC accepts -pthread], [mrlg_cv_pthread_flag], [
    mrlg_save_CFLAGS=$CFLAGS mrlg_save_LIBS=$LIBS
    CFLAGS="$CFLAGS -pthread" LIBS="$LIBS -pthread"
    AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <pthread.h>
static void *f(void *a) { return a; }]],
      [[pthread_t t; return pthread_create(&t, 0, f, 0);]])],
      [mrlg_cv_pthread_flag=yes], [mrlg_cv_pthread_flag=no])
    CFLAGS=$mrlg_save_CFLAGS LIBS=$mrlg_save_LIBS])
  AS_IF([test "x$mrlg_cv_pthread_flag" = xyes],
    [PTHREAD_CFLAGS=-pthread PTHREAD_LIBS=-pthread],
    [PTHREAD_CFLAGS= PTHREAD_LIBS=
     mrlg_save_LIBS=$LIBS
     AC_SEARCH_LIBS([pthread_create], [pthread],
       [AS_IF([test "x$ac_cv_search_pthread_create" != "xnone required"],
         [PTHREAD_LIBS=$ac_cv_search_pthread_create])],
       [AC_MSG_ERROR([no POSIX threads: install the C library's development files])])
     LIBS=$mrlg_save_LIBS])
  AC_SUBST([PTHREAD_CFLAGS])
  AC_SUBST([PTHREAD_LIBS])])
