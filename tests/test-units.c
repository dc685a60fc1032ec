/* test-units.c - the units converted without udunits2 against udunits2's
 * own converters, bit for bit, over values of every size and sign; and
 * that reading the built-in case needs no udunits2 database while any
 * other unit still goes to udunits2. */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <udunits2.h>

#include "case.h"
#include "check.h"
#include "units.h"

/* A database path that does not exist: the engine's udunits2 cannot load. */
#define UNITS_NO_DATABASE "no-such-udunits2-database.xml"

/* Values to convert: case values, powers of ten, awkward mantissas. */
static double
units_value(int k)
{
	static const double some[] = { 0, 1, -1, 0.59, 9.5, 170, 10.18, 1.7, 55, 236, 2.43,
		473, 0.1, 1e-300, 1e300, 5e-324, 0.1 + 0.2, 1.0 / 3.0 };
	int n = (int)(sizeof some / sizeof some[0]);

	if (k < n)
		return some[k];
	return (k % 2 ? -1 : 1) * (1.0 + (k * 0.6180339887498949 - floor(k * 0.6180339887498949))) *
	    pow(10.0, k % 61 - 30);
}

/* Every entry of the table, both ways, against udunits2 read from path. */
static void
test_fast(const char *path)
{
	ut_system *sys = ut_read_xml(path);
	const struct mrlg_units_fast *u;
	cv_converter *to, *from;
	ut_unit *a, *b;
	char text[96], what[160];
	double x, got, back, want;
	size_t i;
	int k, bad, rc;

	check_true(sys != NULL, "udunits2's database reads from its own path");
	if (sys == NULL)
		return;
	for (i = 0; (u = mrlg_units_fast(i)) != NULL; i++) {
		a = strcmp(u->unit, "1") == 0 ? ut_get_dimensionless_unit_one(sys) :
		    ut_parse(sys, u->unit, UT_UTF8);
		b = strcmp(u->si, "1") == 0 ? ut_get_dimensionless_unit_one(sys) :
		    ut_parse(sys, u->si, UT_UTF8);
		to = a && b ? ut_get_converter(a, b) : NULL;
		from = a && b ? ut_get_converter(b, a) : NULL;
		bad = to == NULL || from == NULL || cv_convert_double(to, 1.0) != u->to_si ||
		    cv_convert_double(from, 1.0) != u->from_si;
		for (k = 0; !bad && k < 2000; k++) {
			x = units_value(k);
			/* "1" is no unit of a text: a bare number is in SI already.
			 * A value out of range in SI (1e300 GPa) is refused. */
			if (strcmp(u->unit, "1") != 0) {
				snprintf(text, sizeof text, "%.17g %s", x, u->unit);
				want = cv_convert_double(to, x);
				rc = mrlg_units_to_si(text, u->si, &got, NULL);
				bad |= isfinite(want) ? rc != 0 || memcmp(&got, &want, sizeof got) != 0 :
				    rc == 0;
			}
			bad |= mrlg_units_from_si(x, u->si, u->unit, &back, NULL) != 0 ||
			    memcmp(&back, &(double){ cv_convert_double(from, x) }, sizeof back) != 0;
		}
		snprintf(what, sizeof what, "%s -> %s by %.17g and back by %.17g: udunits2's "
		    "factors, and 2000 values each way bit for bit udunits2's", u->unit, u->si,
		    u->to_si, u->from_si);
		check_true(!bad, what);
		cv_free(to);
		cv_free(from);
		ut_free(a);
		ut_free(b);
	}
	check_true(i >= 30, "the table holds the case files' units");
	ut_free_system(sys);
}

int
main(void)
{
	ut_status status;
	const char *def;
	char *path, *cause = NULL;
	struct mrlg_case c;
	double v;
	int rc;

	ut_set_error_message_handler(ut_ignore);
	def = ut_get_path_xml(NULL, &status);
	path = strdup(def);
	/* From here the engine's udunits2 finds no database. */
	setenv("UDUNITS2_XML_PATH", UNITS_NO_DATABASE, 1);
	rc = mrlg_case_builtin(&c, &cause);
	check_true(rc == 0, "the built-in case reads without udunits2's database");
	free(cause);
	cause = NULL;
	test_fast(path);
	rc = mrlg_units_to_si("3 in", "m", &v, &cause);
	check_true(rc != 0 && cause != NULL && strstr(cause, "udunits2") != NULL,
	    "any other unit goes to udunits2 (here without its database: refused)");
	printf("# %s\n", cause ? cause : "(no cause)");
	free(cause);
	free(path);
	return check_done();
}
