/* dist.c - parsing and inverse-transform drawing of the distributions of
 * dist.h; the normal CDF and its inverse are GSL's. */
#include <config.h>

#include <ctype.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>

#include "dist.h"
#include "error.h"
#include "units.h"

#define DIST_ARGS_MAX MRLG_DIST_LIST_MAX
#define DIST_ARG_LEN 64

/* What each distribution takes: how many arguments (list: 1 or more), and
 * which of them are quantities in the key's unit (the rest pure numbers). */
struct dist_form {
	const char *name;
	enum mrlg_dist_kind kind;
	int nargs;		/* 0: one or more */
	unsigned pure;		/* bit i set: argument i is a pure number */
	const char *usage;
};

static const struct dist_form dist_forms[] = {
	{ "uniform", MRLG_DIST_UNIFORM, 2, 0, "uniform(a, b)" },
	{ "normal", MRLG_DIST_NORMAL, 2, 0, "normal(mean, sd)" },
	{ "lognormal", MRLG_DIST_LOGNORMAL, 2, 1u << 1, "lognormal(median, factor)" },
	{ "truncnormal", MRLG_DIST_TRUNCNORMAL, 4, 0, "truncnormal(mean, sd, lo, hi)" },
	{ "list", MRLG_DIST_LIST, 0, 0, "list(v1, v2, ...)" },
	{ "grid", MRLG_DIST_GRID, 3, 1u << 2, "grid(from, to, n)" },
};

struct dist_args {
	int n;
	char text[DIST_ARGS_MAX][DIST_ARG_LEN];
};

/* The text after the number of arg, blanks trimmed, into unit ("" if none). */
static void
arg_unit(const char *arg, char *unit, size_t size)
{
	char *end;
	size_t len;

	strtod(arg, &end);
	while (isspace((unsigned char)*end))
		end++;
	len = strlen(end);
	while (len > 0 && isspace((unsigned char)end[len - 1]))
		len--;
	if (len >= size)
		len = size - 1;
	memcpy(unit, end, len);
	unit[len] = '\0';
}

/* Split "name(a, b, ...)" into the form and its arguments. */
static int
dist_split(const char *text, const struct dist_form **form, struct dist_args *args,
    char **cause)
{
	const char *open = strchr(text, '('), *p, *q, *close;
	size_t len, i;

	if (open == NULL)
		return mrlg_error(cause, "'%s' is not a distribution: expected uniform(), normal(), "
		    "lognormal(), truncnormal(), list() or grid()", text);
	for (len = (size_t)(open - text); len > 0 && isspace((unsigned char)text[len - 1]); len--)
		;
	*form = NULL;
	for (i = 0; i < sizeof dist_forms / sizeof dist_forms[0]; i++)
		if (strlen(dist_forms[i].name) == len && strncmp(dist_forms[i].name, text, len) == 0)
			*form = &dist_forms[i];
	if (*form == NULL)
		return mrlg_error(cause, "unknown distribution '%.*s': expected uniform, normal, "
		    "lognormal, truncnormal, list or grid", (int)len, text);
	close = strrchr(text, ')');
	if (close == NULL || close < open)
		return mrlg_error(cause, "%s: missing ')'", (*form)->usage);
	for (p = close + 1; *p != '\0'; p++)
		if (!isspace((unsigned char)*p))
			return mrlg_error(cause, "%s: text after ')'", (*form)->usage);
	args->n = 0;
	for (p = open + 1; p <= close; p = q + 1) {
		q = p + strcspn(p, ",)");
		if (q > close)
			q = close;
		while (p < q && isspace((unsigned char)*p))
			p++;
		len = (size_t)(q - p);
		while (len > 0 && isspace((unsigned char)p[len - 1]))
			len--;
		if (len == 0)
			return mrlg_error(cause, "%s: an empty value", (*form)->usage);
		if (args->n == DIST_ARGS_MAX)
			return mrlg_error(cause, "%s: more than %d values", (*form)->usage,
			    DIST_ARGS_MAX);
		if (len >= DIST_ARG_LEN)
			return mrlg_error(cause, "%s: value '%.20s...' too long", (*form)->usage, p);
		memcpy(args->text[args->n], p, len);
		args->text[args->n++][len] = '\0';
		if (*q == ')' && q != close)
			return mrlg_error(cause, "%s: unbalanced ')'", (*form)->usage);
	}
	if ((*form)->nargs != 0 && args->n != (*form)->nargs)
		return mrlg_error(cause, "%s takes %d values, not %d", (*form)->usage,
		    (*form)->nargs, args->n);
	return 0;
}

static int
dist_in_range(double v, double min, double max, int min_open)
{
	return (min_open ? v > min : v >= min) && v <= max;
}

/* Argument i as a quantity in si_unit (a bare number taking unit), in range. */
static int
dist_value(const struct dist_form *form, const struct dist_args *args, int i,
    const char *unit, const char *si_unit, double min, double max, int min_open,
    int check, double *v, char **cause)
{
	char text[DIST_ARG_LEN + 40], own[DIST_ARG_LEN], *why = NULL, lim[64];

	arg_unit(args->text[i], own, sizeof own);
	if (own[0] == '\0' && unit[0] != '\0')
		snprintf(text, sizeof text, "%s %s", args->text[i], unit);
	else
		snprintf(text, sizeof text, "%s", args->text[i]);
	if (mrlg_units_to_si(text, si_unit, v, &why) != 0) {
		mrlg_error(cause, "%s: %s", form->usage, why ? why : "invalid");
		free(why);
		return -1;
	}
	if (check && !dist_in_range(*v, min, max, min_open)) {
		if (max == DBL_MAX)
			snprintf(lim, sizeof lim, "must be %s %g%s%s", min_open ? "greater than" :
			    "at least", min, strcmp(si_unit, "1") ? " " : "",
			    strcmp(si_unit, "1") ? si_unit : "");
		else
			snprintf(lim, sizeof lim, "must be %s %g and at most %g%s%s",
			    min_open ? "greater than" : "at least", min, max,
			    strcmp(si_unit, "1") ? " " : "", strcmp(si_unit, "1") ? si_unit : "");
		return mrlg_error(cause, "%s: %s is out of the key's range: %s", form->usage,
		    args->text[i], lim);
	}
	return 0;
}

/* Argument i as a pure number. */
static int
dist_pure(const struct dist_form *form, const struct dist_args *args, int i, double *v,
    char **cause)
{
	char *end;

	*v = strtod(args->text[i], &end);
	if (end == args->text[i] || *end != '\0' || !isfinite(*v))
		return mrlg_error(cause, "%s: '%s' must be a plain number", form->usage,
		    args->text[i]);
	return 0;
}

/* Work out the truncated normal's CDF at its bounds, in the tail where the
 * subtraction keeps its digits. */
static int
dist_truncnormal(struct mrlg_dist *d, char **cause)
{
	double alo = (d->lo - d->a) / d->b, ahi = (d->hi - d->a) / d->b;

	d->upper = alo > 0;
	if (d->upper) {
		d->plo = gsl_cdf_ugaussian_Q(alo);
		d->phi = gsl_cdf_ugaussian_Q(ahi);
	} else {
		d->plo = gsl_cdf_ugaussian_P(alo);
		d->phi = gsl_cdf_ugaussian_P(ahi);
	}
	if (!(fabs(d->plo - d->phi) > 1e-300))
		return mrlg_error(cause, "truncnormal: [lo, hi] is %g to %g standard deviations "
		    "from the mean: no probability left", alo, ahi);
	return 0;
}

/* Every draw of d, at any u in (0, 1) a double can hold, must be a number:
 * normal(0, 1e308) or lognormal(1, 1e300) would draw infinities. */
static int
dist_finite(const struct mrlg_dist *d, const struct dist_form *form, char **cause)
{
	if (!isfinite(mrlg_dist_quantile(d, DBL_TRUE_MIN)) ||
	    !isfinite(mrlg_dist_quantile(d, 1 - DBL_EPSILON / 2)))
		return mrlg_error(cause, "%s: so wide a distribution draws values beyond the "
		    "range of a double", form->usage);
	return 0;
}

int
mrlg_dist_parse(struct mrlg_dist *d, const char *text, const char *si_unit, double min,
    double max, int min_open, char **cause)
{
	const struct dist_form *form = NULL;
	struct dist_args args;
	double v[DIST_ARGS_MAX];
	int i;

	memset(d, 0, sizeof *d);
	if (dist_split(text, &form, &args, cause) != 0)
		return -1;
	d->kind = form->kind;
	for (i = 0; i < args.n && d->unit[0] == '\0'; i++)
		if (!(form->pure & 1u << i))
			arg_unit(args.text[i], d->unit, sizeof d->unit);
	for (i = 0; i < args.n; i++) {
		/* A standard deviation is a difference: any size, checked below. */
		int check = !((form->kind == MRLG_DIST_NORMAL || form->kind ==
		    MRLG_DIST_TRUNCNORMAL) && i == 1) && !(form->kind == MRLG_DIST_TRUNCNORMAL &&
		    i == 0);

		if (form->pure & 1u << i) {
			if (dist_pure(form, &args, i, &v[i], cause) != 0)
				return -1;
		} else if (dist_value(form, &args, i, d->unit, si_unit, min, max, min_open,
		    check, &v[i], cause) != 0)
			return -1;
	}
	switch (d->kind) {
	case MRLG_DIST_UNIFORM:
		if (!(v[0] < v[1]))
			return mrlg_error(cause, "uniform(a, b): a must be below b");
		d->a = v[0];
		d->b = v[1];
		return dist_finite(d, form, cause);
	case MRLG_DIST_NORMAL:
		if (!(v[1] > 0))
			return mrlg_error(cause, "normal(mean, sd): sd must be greater than 0");
		d->a = v[0];
		d->b = v[1];
		return dist_finite(d, form, cause);
	case MRLG_DIST_LOGNORMAL:
		if (!(v[0] > 0))
			return mrlg_error(cause, "lognormal(median, factor): median must be "
			    "greater than 0");
		if (!(v[1] > 1))
			return mrlg_error(cause, "lognormal(median, factor): factor must be "
			    "greater than 1 (it is the geometric standard deviation)");
		d->a = log(v[0]);
		d->b = log(v[1]);
		return dist_finite(d, form, cause);
	case MRLG_DIST_TRUNCNORMAL:
		if (!(v[1] > 0))
			return mrlg_error(cause, "truncnormal(mean, sd, lo, hi): sd must be greater "
			    "than 0");
		if (!(v[2] < v[3]))
			return mrlg_error(cause, "truncnormal(mean, sd, lo, hi): lo must be below hi");
		d->a = v[0];
		d->b = v[1];
		d->lo = v[2];
		d->hi = v[3];
		return dist_truncnormal(d, cause);
	case MRLG_DIST_LIST:
		d->n = args.n;
		memcpy(d->v, v, (size_t)args.n * sizeof v[0]);
		return 0;
	case MRLG_DIST_GRID:
		if (!(v[0] < v[1]))
			return mrlg_error(cause, "grid(from, to, n): from must be below to");
		if (v[2] != floor(v[2]) || v[2] < 2 || v[2] > MRLG_DIST_GRID_MAX)
			return mrlg_error(cause, "grid(from, to, n): n must be a whole number from 2 "
			    "to %d", MRLG_DIST_GRID_MAX);
		d->a = v[0];
		d->b = v[1];
		d->n = (int)v[2];
		return 0;
	}
	return mrlg_error(cause, "unknown distribution");
}

int
mrlg_dist_is_random(const struct mrlg_dist *d)
{
	return d->kind != MRLG_DIST_GRID;
}

double
mrlg_dist_quantile(const struct mrlg_dist *d, double u)
{
	double x;
	int k;

	switch (d->kind) {
	case MRLG_DIST_UNIFORM:
		return d->a + (d->b - d->a) * u;
	case MRLG_DIST_NORMAL:
		return d->a + d->b * gsl_cdf_ugaussian_Pinv(u);
	case MRLG_DIST_LOGNORMAL:
		return exp(d->a + d->b * gsl_cdf_ugaussian_Pinv(u));
	case MRLG_DIST_TRUNCNORMAL:
		if (d->upper)
			x = gsl_cdf_ugaussian_Qinv(d->plo - u * (d->plo - d->phi));
		else
			x = gsl_cdf_ugaussian_Pinv(d->plo + u * (d->phi - d->plo));
		x = d->a + d->b * x;
		/* Rounding may step a hair outside: the bounds are the bounds. */
		return x < d->lo ? d->lo : x > d->hi ? d->hi : x;
	case MRLG_DIST_LIST:
		k = (int)(u * d->n);
		return d->v[k < d->n ? k : d->n - 1];
	case MRLG_DIST_GRID:
		return mrlg_dist_grid_point(d, (int)(u * d->n));
	}
	return d->a;
}

double
mrlg_dist_grid_point(const struct mrlg_dist *d, int k)
{
	if (k >= d->n - 1)
		return d->b;
	return d->a + (d->b - d->a) * ((double)k / (double)(d->n - 1));
}
