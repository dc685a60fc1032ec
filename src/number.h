/* number.h - the one grammar of a number in mrlg's input files.
 *
 * Case values, --set, --sweep and the columns of material data files all
 * read numbers through here: an optional sign, decimal digits with an
 * optional point, an optional exponent.  No hexadecimal, no "inf" or "nan",
 * no leading blanks.  Overflow is an error; underflow (a subnormal, or 0)
 * is not: the range checks of the caller judge the value. */
#ifndef MRLG_NUMBER_H
#define MRLG_NUMBER_H

enum mrlg_number_status {
	MRLG_NUMBER_OK = 0,
	MRLG_NUMBER_NONE = -1,		/* no number at s */
	MRLG_NUMBER_OVERFLOW = -2,	/* a number beyond the range of a double */
};

/* Scan the number at the start of s into *v; *end (if not NULL) is set to
 * the first character after it (s itself when there is none). */
enum mrlg_number_status mrlg_number_scan(const char *s, double *v, const char **end);

#endif
