/* number.c - decimal numbers by one grammar, checked before strtod reads them. */
#include <config.h>

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include "number.h"

/* The number of decimal digits at s. */
static size_t
digits(const char *s)
{
	size_t n = 0;

	while (isdigit((unsigned char)s[n]))
		n++;
	return n;
}

enum mrlg_number_status
mrlg_number_scan(const char *s, double *v, const char **end)
{
	const char *p = s;
	size_t whole, frac = 0, exp;
	char *stop;

	if (end != NULL)
		*end = s;
	if (*p == '+' || *p == '-')
		p++;
	whole = digits(p);
	p += whole;
	if (*p == '.') {
		frac = digits(p + 1);
		if (whole + frac == 0)
			return MRLG_NUMBER_NONE;
		p += 1 + frac;
	}
	if (whole + frac == 0)
		return MRLG_NUMBER_NONE;
	/* An exponent only when digits follow: "3 e" is 3 and a unit. */
	if (*p == 'e' || *p == 'E') {
		const char *q = p + 1;

		if (*q == '+' || *q == '-')
			q++;
		if ((exp = digits(q)) > 0)
			p = q + exp;
	}
	/* strtod reads exactly the span checked above (its grammar is wider). */
	errno = 0;
	*v = strtod(s, &stop);
	if (stop != p)
		return MRLG_NUMBER_NONE;
	if ((errno == ERANGE && fabs(*v) > 1.0) || !isfinite(*v))
		return MRLG_NUMBER_OVERFLOW;
	if (end != NULL)
		*end = p;
	return MRLG_NUMBER_OK;
}
