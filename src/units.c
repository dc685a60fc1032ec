/* units.c - the udunits2 wrapper: split the number off with strtod, parse only
 * the unit, check it against the key's SI unit, convert.
 *
 * Loading udunits2's XML database costs some 25 million instructions, most
 * of a short process's start (mrlg-survey's), so the units the engine and
 * its case files use are converted from a table without it (units_fast),
 * and the database is loaded only for any other unit.
 *
 * udunits2's parser is not reentrant and costs some microseconds a unit, so
 * every call into udunits2 holds units_lock, and the converters of the unit
 * pairs met so far are kept in a small table (units_cache): a case file of
 * sixty values names a dozen pairs, and reading it again, or checking it
 * after a --set, parses none.  A converter is the one udunits2 made, so a
 * cached conversion is bit for bit the uncached one. */
#include <config.h>

#include <ctype.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <udunits2.h>

#include "error.h"
#include "number.h"
#include "units.h"

/* Slots of the converter table (a power of two), how many a pair may take
 * (looked for from the slot of its hash on), and the longest unit spelling
 * kept: a longer one is converted without the table. */
#define UNITS_CACHE_SLOTS 256
#define UNITS_CACHE_WAYS 4
#define UNITS_CACHE_NAME 48

/* What converting a pair gave: a converter, or why there is none. */
enum units_outcome { UNITS_FREE, UNITS_OK, UNITS_UNKNOWN_FROM, UNITS_UNKNOWN_TO,
	UNITS_INCONVERTIBLE };

struct units_pair {
	char from[UNITS_CACHE_NAME], to[UNITS_CACHE_NAME];
	enum units_outcome outcome;
	cv_converter *cv;	/* with UNITS_OK */
};

/* The SI units of the case keys and the measured tests, and the units
 * people write them in, each with udunits2's own factors to and from its
 * SI unit, as udunits2 computes them (cm3 is 0.01 cubed, 1.0000000000000002e-06,
 * not 1e-6), so that x times a factor here is bit for bit udunits2's
 * conversion of x (test-units checks every entry against udunits2).  An
 * SI unit converts to itself by 1, as udunits2's trivial converter does. */
static const struct mrlg_units_fast units_fast[] = {
	{ "1", "1", 1, 1 }, { "A", "A", 1, 1 }, { "A/m", "A/m", 1, 1 }, { "Hz", "Hz", 1, 1 },
	{ "N", "N", 1, 1 }, { "Pa", "Pa", 1, 1 }, { "Pa s", "Pa s", 1, 1 }, { "T", "T", 1, 1 },
	{ "V", "V", 1, 1 }, { "W", "W", 1, 1 }, { "kg", "kg", 1, 1 },
	{ "kg/m3", "kg/m3", 1, 1 }, { "m", "m", 1, 1 }, { "m/s", "m/s", 1, 1 },
	{ "m/s2", "m/s2", 1, 1 }, { "m2", "m2", 1, 1 }, { "m3", "m3", 1, 1 },
	{ "m3/s", "m3/s", 1, 1 }, { "ohm m", "ohm m", 1, 1 }, { "s", "s", 1, 1 },
	{ "%", "1", 0.01, 100 },
	{ "kA/m", "A/m", 1000, 0.001 },
	{ "kN", "N", 1000, 0.001 },
	{ "kPa", "Pa", 1000, 0.001 }, { "MPa", "Pa", 1e6, 1e-6 }, { "GPa", "Pa", 1e9, 1e-9 },
	{ "bar", "Pa", 1e5, 1e-5 },
	{ "mT", "T", 0.001, 1000 },
	{ "g", "kg", 0.001, 1000 },
	{ "mm", "m", 0.001, 1000 }, { "cm", "m", 0.01, 100 },
	{ "mm2", "m2", 1e-6, 1e6 }, { "cm2", "m2", 1e-4, 1e4 },
	{ "mm3", "m3", 1.0000000000000001e-09, 999999999.99999988 },
	{ "cm3", "m3", 1.0000000000000002e-06, 999999.99999999988 },
	{ "ms", "s", 0.001, 1000 },
};

static ut_system *units_system;
static pthread_once_t units_once = PTHREAD_ONCE_INIT;
static pthread_mutex_t units_lock = PTHREAD_MUTEX_INITIALIZER;
static struct units_pair units_cache[UNITS_CACHE_SLOTS];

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

/* The length of the name at s: ASCII letters, '_', '%' and any non-ASCII
 * character (µ, Ω, °, ² ...); 0 if none. */
static size_t
units_name_len(const char *s)
{
	size_t n = 0;

	while (isalpha((unsigned char)s[n]) || s[n] == '_' || s[n] == '%' ||
	    (unsigned char)s[n] >= 0x80)
		n++;
	return n;
}

/* Whether text is a plain unit expression: names, each with an optional
 * integer power ("m3", "m^-3", "s-1"), joined by blanks, '*', '.', '/' or
 * '·'.  A number of its own ("1/mm", "mm 2"), an offset ("bar @ 1",
 * "mm since 2000"), a logarithm ("lg(re mm)") or anything else udunits2
 * would also read is not a unit a case file should carry: whitelisted
 * rather than blacklisted. */
static int
units_plain(const char *text)
{
	const char *p = text;
	size_t n;

	for (;;) {
		if ((n = units_name_len(p)) == 0)
			return 0;
		p += n;
		if (*p == '^')
			p++;
		else if (p[0] == '*' && p[1] == '*')
			p += 2;
		if (*p == '-' || *p == '+')
			p++;
		if (p[-1] == '^' || p[-1] == '*' || p[-1] == '-' || p[-1] == '+') {
			if (!isdigit((unsigned char)*p))
				return 0;
		}
		while (isdigit((unsigned char)*p))
			p++;
		while (*p == ' ')
			p++;
		if (*p == '\0')
			return 1;
		if (*p == '*' || *p == '.' || *p == '/')
			p++;
		else if ((unsigned char)p[0] == 0xc2 && (unsigned char)p[1] == 0xb7)
			p += 2;
		while (*p == ' ')
			p++;
	}
}

/* Whether cv scales by a positive factor: not a reciprocal (udunits2 finds
 * s/m convertible to m/s), an offset or a logarithm. */
static int
units_proportional(const cv_converter *cv)
{
	double one = cv_convert_double(cv, 1.0), two = cv_convert_double(cv, 2.0);

	return isfinite(one) && one > 0 && cv_convert_double(cv, 0.0) == 0.0 &&
	    fabs(two - 2.0 * one) <= 1e-12 * one;
}

/* The first slot of the pair (from, to): FNV-1a over both names. */
static size_t
units_hash(const char *from, const char *to)
{
	uint32_t h = 2166136261u;
	const char *p;

	for (p = from; *p != '\0'; p++)
		h = (h ^ (unsigned char)*p) * 16777619u;
	h = (h ^ 0xff) * 16777619u;
	for (p = to; *p != '\0'; p++)
		h = (h ^ (unsigned char)*p) * 16777619u;
	return (h ^ h >> 16) & (UNITS_CACHE_SLOTS - 1);
}

/* Convert the pair (from, to) with udunits2: a converter in *cv, or why
 * there is none; units_lock held. */
static enum units_outcome
units_converter(ut_system *sys, const char *from, const char *to, cv_converter **cv)
{
	enum units_outcome outcome = UNITS_INCONVERTIBLE;
	ut_unit *u_from, *u_to;

	*cv = NULL;
	if ((u_from = units_parse(sys, from)) == NULL)
		return UNITS_UNKNOWN_FROM;
	if ((u_to = units_parse(sys, to)) == NULL) {
		ut_free(u_from);
		return UNITS_UNKNOWN_TO;
	}
	if (ut_are_convertible(u_from, u_to))
		*cv = ut_get_converter(u_from, u_to);
	if (*cv != NULL && !units_proportional(*cv)) {
		cv_free(*cv);
		*cv = NULL;
	}
	if (*cv != NULL)
		outcome = UNITS_OK;
	ut_free(u_from);
	ut_free(u_to);
	return outcome;
}

/* The slot that holds the pair, or the one to keep it in (a free one, else
 * the pair's first slot gives way), or NULL if it is not to be kept. */
static struct units_pair *
units_slot(const char *from, const char *to, int *found)
{
	size_t h, i;
	struct units_pair *p, *spare = NULL;

	*found = 0;
	if (strlen(from) >= UNITS_CACHE_NAME || strlen(to) >= UNITS_CACHE_NAME)
		return NULL;
	h = units_hash(from, to);
	for (i = 0; i < UNITS_CACHE_WAYS; i++) {
		p = &units_cache[(h + i) & (UNITS_CACHE_SLOTS - 1)];
		if (p->outcome == UNITS_FREE) {
			if (spare == NULL)
				spare = p;
		} else if (strcmp(p->from, from) == 0 && strcmp(p->to, to) == 0) {
			*found = 1;
			return p;
		}
	}
	return spare != NULL ? spare : &units_cache[h];
}

/* The factor of the pair (from, to) from units_fast into *factor; 0 if the
 * pair is not there (udunits2 converts it). */
static int
units_fast_factor(const char *from, const char *to, double *factor)
{
	const struct mrlg_units_fast *u;

	for (u = units_fast; u < units_fast + sizeof units_fast / sizeof units_fast[0]; u++) {
		if (strcmp(u->unit, from) == 0 && strcmp(u->si, to) == 0) {
			*factor = u->to_si;
			return 1;
		}
		if (strcmp(u->si, from) == 0 && strcmp(u->unit, to) == 0) {
			*factor = u->from_si;
			return 1;
		}
	}
	return 0;
}

const struct mrlg_units_fast *
mrlg_units_fast(size_t i)
{
	return i < sizeof units_fast / sizeof units_fast[0] ? &units_fast[i] : NULL;
}

/* Convert value from unit from to unit to: from units_fast, else with
 * udunits2 (its database loaded on first use). */
static int
units_convert(double value, const char *from, const char *to, double *out, char **cause)
{
	enum units_outcome outcome;
	struct units_pair *slot;
	cv_converter *cv;
	ut_system *sys;
	double factor;
	int found;

	if (units_fast_factor(from, to, &factor)) {
		*out = value * factor;
		return 0;
	}
	if ((sys = units_get(cause)) == NULL)
		return -1;
	pthread_mutex_lock(&units_lock);
	slot = units_slot(from, to, &found);
	if (found) {
		outcome = slot->outcome;
		cv = slot->cv;
	} else {
		outcome = units_converter(sys, from, to, &cv);
		if (slot != NULL) {
			if (slot->cv != NULL)
				cv_free(slot->cv);
			snprintf(slot->from, sizeof slot->from, "%s", from);
			snprintf(slot->to, sizeof slot->to, "%s", to);
			slot->outcome = outcome;
			slot->cv = cv;
		}
	}
	if (outcome == UNITS_OK)
		*out = cv_convert_double(cv, value);
	if (slot == NULL && cv != NULL)
		cv_free(cv);
	pthread_mutex_unlock(&units_lock);
	switch (outcome) {
	case UNITS_OK:
		return 0;
	case UNITS_UNKNOWN_FROM:
		return mrlg_error(cause, "unknown unit '%s'", from);
	case UNITS_UNKNOWN_TO:
		return mrlg_error(cause, "unknown unit '%s'", to);
	default:
		return mrlg_error(cause, "unit '%s' cannot be converted to %s", from,
		    strcmp(to, "1") == 0 ? "a pure number" : to);
	}
}

int
mrlg_units_to_si(const char *text, const char *si_unit, double *value, char **cause)
{
	const char *p = text, *unit, *end, *num_end;
	char *copy;
	double v;
	int rc;

	while (isspace((unsigned char)*p))
		p++;
	if (*p == '\0')
		return mrlg_error(cause, "missing value");
	/* The grammar of number.h: no "nan", "inf" or hexadecimal; underflow is
	 * no error (the writer can give "1e-309 GPa"), overflow is. */
	switch (mrlg_number_scan(p, &v, &num_end)) {
	case MRLG_NUMBER_OK:
		break;
	case MRLG_NUMBER_OVERFLOW:
		return mrlg_error(cause, "'%s' is out of range", text);
	default:
		return mrlg_error(cause, "'%s' is not a number", text);
	}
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
	if (!units_plain(copy)) {
		mrlg_error(cause, "'%s' is not a plain unit (such as mm, kg/m3 or Pa s: names "
		    "and powers, no numbers, offsets or logarithms)", copy);
		free(copy);
		return -1;
	}
	rc = units_convert(v, copy, si_unit, value, cause);
	free(copy);
	if (rc == 0 && !isfinite(*value))
		return mrlg_error(cause, "'%s' is out of range", text);
	return rc;
}

int
mrlg_units_from_si(double value, const char *si_unit, const char *to, double *out,
    char **cause)
{
	return units_convert(value, si_unit, to, out, cause);
}
