/* units.h - engineering quantities ("0.59 mm", "9.5 bar") to SI, through udunits2.
 *
 * The only module that knows udunits2.  The units the engine and its case
 * files use convert from a table of udunits2's own factors, without loading
 * its database; any other through udunits2.  Thread-safe: every call into
 * udunits2 (whose parser is not reentrant) holds one lock, and the
 * converters of the unit pairs met are kept, so a unit is parsed once a
 * process. */
#ifndef MRLG_UNITS_H
#define MRLG_UNITS_H

#include <stddef.h>

/* A unit converted without udunits2: x unit is x * to_si si, x si is
 * x * from_si unit, bit for bit as udunits2 converts them. */
struct mrlg_units_fast {
	const char *unit, *si;	/* udunits2 spellings, "1" for a pure number */
	double to_si, from_si;
};

/* Entry i of that table, or NULL past its end. */
const struct mrlg_units_fast *mrlg_units_fast(size_t i);

/* Parse text as a finite number with an optional unit and store its value in
 * si_unit (a udunits2 spelling such as "m", "Pa", "m3", "A/m"; "1" for a pure
 * number).  A bare number is taken as already in si_unit.  Returns 0, or -1
 * with *cause saying what was wrong (malformed number, NaN or infinity,
 * unknown unit, unit of the wrong kind). */
int mrlg_units_to_si(const char *text, const char *si_unit, double *value, char **cause);

/* Convert value from SI unit si_unit to the unit named by to (e.g. "mm");
 * returns 0, or -1 with *cause if the units are unknown or not convertible. */
int mrlg_units_from_si(double value, const char *si_unit, const char *to, double *out,
    char **cause);

#endif
