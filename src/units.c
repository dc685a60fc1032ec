/* units.c - the udunits2 wrapper: split the number off with strtod, parse only
 * the unit, check it against the key's SI unit, convert. */
#include <config.h>

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <udunits2.h>

#include "error.h"
#include "units.h"

static ut_system *units_system;
static pthread_once_t units_once = PTHREAD_ONCE_INIT;

static void
units_load(void)
{
	/* udunits2 reports problems on stderr by default; the engine never prints. */
	ut_set_error_message_handler(ut_ignore);
	units_system = ut_read_xml(NULL);
}

static ut_system *
units_get(char **cause)
{
	pthread_once(&units_once, units_load);
	if (units_system == NULL)
		mrlg_error(cause, "cannot load the udunits2 unit database");
	return units_system;
}

/* The unit named by text, or NULL; the caller frees it with ut_free. */
static ut_unit *
units_parse(ut_system *sys, const char *text)
{
	if (strcmp(text, "1") == 0 || *text == '\0')
		return ut_get_dimensionless_unit_one(sys);
	return ut_parse(sys, text, UT_UTF8);
}

static int
units_convert(ut_system *sys, double value, const char *from, const char *to, double *out,
    char **cause)
{
	ut_unit *u_from, *u_to;
	cv_converter *cv;
	int rc = -1;

	u_from = units_parse(sys, from);
	if (u_from == NULL)
		return mrlg_error(cause, "unknown unit '%s'", from);
	u_to = units_parse(sys, to);
	if (u_to == NULL) {
		ut_free(u_from);
		return mrlg_error(cause, "unknown unit '%s'", to);
	}
	if (!ut_are_convertible(u_from, u_to)) {
		mrlg_error(cause, "unit '%s' cannot be converted to %s", from,
		    strcmp(to, "1") == 0 ? "a pure number" : to);
	} else if ((cv = ut_get_converter(u_from, u_to)) == NULL) {
		mrlg_error(cause, "cannot convert '%s' to '%s'", from, to);
	} else {
		*out = cv_convert_double(cv, value);
		cv_free(cv);
		rc = 0;
	}
	ut_free(u_from);
	ut_free(u_to);
	return rc;
}

int
mrlg_units_to_si(const char *text, const char *si_unit, double *value, char **cause)
{
	ut_system *sys = units_get(cause);
	const char *p = text, *unit, *end;
	char *num_end, *copy;
	double v;
	int rc;

	if (sys == NULL)
		return -1;
	while (isspace((unsigned char)*p))
		p++;
	if (*p == '\0')
		return mrlg_error(cause, "missing value");
	/* strtod would accept "nan", "inf" and hexadecimal; an engineer's
	 * number starts with a digit, a sign or a decimal point. */
	if (!isdigit((unsigned char)*p) && *p != '.' && *p != '-' && *p != '+')
		return mrlg_error(cause, "'%s' is not a number", text);
	errno = 0;
	v = strtod(p, &num_end);
	if (num_end == p || (p[0] != '\0' && (p[1] == 'x' || p[1] == 'X')))
		return mrlg_error(cause, "'%s' is not a number", text);
	/* Overflow is an error; underflow (a subnormal or 0, which the key's
	 * range then judges) is not: the writer can give "1e-309 GPa". */
	if ((errno == ERANGE && fabs(v) > 1.0) || !isfinite(v))
		return mrlg_error(cause, "'%s' is out of range", text);
	unit = num_end;
	while (isspace((unsigned char)*unit))
		unit++;
	end = unit + strlen(unit);
	while (end > unit && isspace((unsigned char)end[-1]))
		end--;
	if (end == unit) {
		*value = v;
		return 0;
	}
	if (num_end == unit && isalpha((unsigned char)*unit) == 0 && *unit != '%')
		return mrlg_error(cause, "'%s' is not a number", text);
	copy = strndup(unit, (size_t)(end - unit));
	if (copy == NULL)
		return mrlg_error(cause, "out of memory");
	rc = units_convert(sys, v, copy, si_unit, value, cause);
	free(copy);
	if (rc == 0 && !isfinite(*value))
		return mrlg_error(cause, "'%s' is out of range", text);
	return rc;
}

int
mrlg_units_from_si(double value, const char *si_unit, const char *to, double *out,
    char **cause)
{
	ut_system *sys = units_get(cause);

	if (sys == NULL)
		return -1;
	return units_convert(sys, value, si_unit, to, out, cause);
}
