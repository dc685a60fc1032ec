/* dist.h - the distributions of a survey's varied inputs, parsed from text
 * with units ("normal(2.0 m/s, 0.4 m/s)") and drawn by inverse transform, so
 * that one uniform number in (0, 1) gives one value.
 *
 *	uniform(a, b)			a < b
 *	normal(mean, sd)		sd > 0
 *	lognormal(median, factor)	median > 0, factor > 1 (pure number): the
 *					geometric standard deviation exp(σ), so
 *					68 % of draws lie in [median/factor, median·factor]
 *	truncnormal(mean, sd, lo, hi)	the normal restricted to [lo, hi], lo < hi
 *	list(v1, v2, ...)		each value equally likely (Monte Carlo)
 *	grid(from, to, n)		n >= 2 equally spaced values, ends included;
 *					not drawn: a survey runs every grid point
 *
 * A value written without a unit takes the first unit written among the
 * distribution's values ("uniform(800, 900 kg)"); with none at all, the values
 * are in the key's SI unit.  That first unit is the distribution's unit, the
 * one its values are shown in.  SI values inside. */
#ifndef MRLG_DIST_H
#define MRLG_DIST_H

#include <stddef.h>

#define MRLG_DIST_LIST_MAX 32	/* most values of a list() */
#define MRLG_DIST_GRID_MAX 1000000	/* most points of one grid() */

enum mrlg_dist_kind {
	MRLG_DIST_UNIFORM, MRLG_DIST_NORMAL, MRLG_DIST_LOGNORMAL, MRLG_DIST_TRUNCNORMAL,
	MRLG_DIST_LIST, MRLG_DIST_GRID,
};

struct mrlg_dist {
	enum mrlg_dist_kind kind;
	double a, b;	/* uniform a, b; normal mean, sd; lognormal ln median, ln factor;
			 * truncnormal mean, sd; grid from, to (SI) */
	double lo, hi;	/* truncnormal bounds (SI) */
	double plo, phi;	/* truncnormal: the normal CDF (or, in the upper tail,
				 * its complement) at lo and hi */
	int upper;	/* truncnormal: 1 when lo is above the mean (complement used) */
	int n;		/* list: values; grid: points */
	double v[MRLG_DIST_LIST_MAX];	/* list values (SI) */
	char unit[32];	/* the unit the values were written in; "" when none was */
};

/* Parse text as a distribution of a quantity stored in si_unit, checking
 * every value against [min, max] (min excluded when min_open).  Returns 0, or
 * -1 with *cause saying what was wrong (unknown distribution, wrong number of
 * values, bad unit, sd <= 0, bounds inverted, a value out of range). */
int mrlg_dist_parse(struct mrlg_dist *d, const char *text, const char *si_unit, double min,
    double max, int min_open, char **cause);

/* 1 for a Monte Carlo distribution (drawn), 0 for a grid (enumerated). */
int mrlg_dist_is_random(const struct mrlg_dist *d);

/* The value (SI) at probability u in (0, 1) of a random distribution. */
double mrlg_dist_quantile(const struct mrlg_dist *d, double u);

/* Point k (0 <= k < d->n) of a grid (SI). */
double mrlg_dist_grid_point(const struct mrlg_dist *d, int k);

#endif
