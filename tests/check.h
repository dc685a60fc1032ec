/* check.h - tolerance checks that print what they compared, as TAP.
 *
 * Each check prints "ok N - what: got G, want W" or "not ok ...";
 * check_done() prints the plan and gives the exit status. */
#ifndef MRLG_CHECK_H
#define MRLG_CHECK_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int check_count, check_failures;

static void __attribute__((format(printf, 2, 3)))
check_report(int ok, const char *fmt, ...)
{
	va_list ap;

	check_count++;
	if (!ok)
		check_failures++;
	printf("%s %d - ", ok ? "ok" : "not ok", check_count);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	putchar('\n');
	fflush(stdout);
}

/* |got - want| <= tol |want|. */
static inline void
check_rel(double got, double want, double tol, const char *what)
{
	int ok = isfinite(got) && fabs(got - want) <= tol * fabs(want);

	check_report(ok, "%s: got %.10g, want %.10g (rel tol %g)", what, got, want, tol);
}

/* |got - want| <= tol. */
static inline void
check_abs(double got, double want, double tol, const char *what)
{
	int ok = isfinite(got) && fabs(got - want) <= tol;

	check_report(ok, "%s: got %.10g, want %.10g (abs tol %g)", what, got, want, tol);
}

static inline void
check_true(int cond, const char *what)
{
	check_report(cond, "%s", what);
}

static inline int
check_done(void)
{
	printf("1..%d\n", check_count);
	return check_failures ? 1 : 0;
}

#endif
