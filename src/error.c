/* error.c - heap-allocated error messages for the engine. */
#include <config.h>

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

/* Whether s starts with a control character a terminal would obey: C0, DEL,
 * or C1 as UTF-8 (C2 80-9F). */
static int
control_at(const unsigned char *s)
{
	return (*s < 0x20 && *s != '\0') || *s == 0x7f || (s[0] == 0xc2 && s[1] >= 0x80 &&
	    s[1] <= 0x9f);
}

/* msg with its control characters written as \xNN (a file name or a value
 * quoted in a message must not drive the terminal it is printed on); msg
 * itself is freed.  NULL when out of memory. */
static char *
printable(char *msg)
{
	const unsigned char *p;
	char *out, *q;
	size_t extra = 0;

	for (p = (const unsigned char *)msg; *p != '\0'; p++)
		extra += control_at(p) ? 3 + (*p == 0xc2) : 0;
	if (extra == 0)
		return msg;
	if ((out = malloc(strlen(msg) + extra + 1)) != NULL) {
		for (p = (const unsigned char *)msg, q = out; *p != '\0'; p++) {
			if (!control_at(p)) {
				*q++ = (char)*p;
				continue;
			}
			if (*p == 0xc2)
				p++;
			q += sprintf(q, "\\x%02x", *p);
		}
		*q = '\0';
	}
	free(msg);
	return out;
}

int
mrlg_error(char **cause, const char *fmt, ...)
{
	va_list ap;

	if (cause == NULL)
		return -1;
	free(*cause);
	va_start(ap, fmt);
	if (vasprintf(cause, fmt, ap) < 0)
		*cause = NULL;
	va_end(ap);
	if (*cause != NULL)
		*cause = printable(*cause);
	return -1;
}

const char *
mrlg_error_value(char *buf, double si, double scale, const char *unit, const char *si_unit)
{
	const char *u = isfinite(si * scale) ? unit : si_unit;

	if (isfinite(si * scale))
		snprintf(buf, MRLG_ERROR_VALUE, "%g", si * scale);
	else if (isfinite(si))
		snprintf(buf, MRLG_ERROR_VALUE, "%g", si);
	else
		snprintf(buf, MRLG_ERROR_VALUE, "more than %g", DBL_MAX);
	if (*u != '\0')
		snprintf(buf + strlen(buf), MRLG_ERROR_VALUE - strlen(buf), " %s", u);
	return buf;
}
