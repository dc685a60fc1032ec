/* test-impact-tyre.c - the power tables of src/powtab.h (the tyre law zw^r
 * of the impact, the plateau law's gas and tyre exponents) against libm's
 * pow: x^r over the deflections a landing sees and far beyond (the
 * exponents outside the tables take the exp2/log2 path), for the schema's
 * tyre exponents, for fractional and negative ones, and above
 * MRLG_POWTAB_R_MAX (no tables); the entries made as needed and all at
 * once give the same bits; the tables made again when r changes. */
#include <config.h>

#include <math.h>
#include <stdio.h>

#include "check.h"
#include "powtab.h"

/* The largest relative difference from pow over x = 2^e (1 + k/997),
 * e = e0 .. e1, k = 0 .. 996 (every mantissa slot of the tables), with the
 * entries made as needed; *same is cleared where a table made at once
 * gives other bits. */
static double
worst(struct mrlg_powtab *t, double r, int e0, int e1, int *same)
{
	static struct mrlg_powtab made;
	double d = 0.0, x, want, got;
	int e, k;

	mrlg_powtab_clear(t, r);
	mrlg_powtab_make(&made, r);
	for (e = e0; e <= e1; e++)
		for (k = 0; k < 997; k++) {
			x = ldexp(1.0 + k / 997.0, e);
			want = pow(x, r);
			got = mrlg_powtab_pow_lazy(t, x);
			d = fmax(d, fabs(got - want) / want);
			if (got != mrlg_powtab_pow(&made, x))
				*same = 0;
		}
	return d;
}

int
main(void)
{
	/* Tyre exponents (schema 1 .. 5 and beyond); 1/m and 1/r of the
	 * plateau law's gas and tyre; a negative one. */
	static const double rs[] = { 1.0, 1.5, 2.26, 3.7, 5.0, 7.3, 10.0, 1.0 / 1.1,
		1.0 / 2.26, -1.1 };
	static struct mrlg_powtab t;
	char what[160];
	size_t i;
	int same = 1;

	for (i = 0; i < sizeof rs / sizeof rs[0]; i++) {
		snprintf(what, sizeof what, "r %.4f: x^r within 4 units in the last place "
		    "of pow over 2^-64 .. 2^8", rs[i]);
		check_true(worst(&t, rs[i], -64, 7, &same) <= 8.9e-16, what);
		snprintf(what, sizeof what, "r %.4f: outside the tables (2^-80 .. 2^-65, "
		    "2^8 .. 2^12) the exp2/log2 path is within 1e-13", rs[i]);
		check_true(fmax(worst(&t, rs[i], -80, -65, &same), worst(&t, rs[i], 8, 12, &same)) <=
		    1e-13, what);
	}
	check_true(same, "tables made at once and entries made as needed: the same bits");
	check_true(worst(&t, 12.5, -20, 0, &same) <= 1e-13, "r 12.5 (above MRLG_POWTAB_R_MAX): exp2/log2");
	/* Hand value: 0.01^2.26 = 10^-4.52 = 3.01995172e-5. */
	mrlg_powtab_clear(&t, 3.0);
	(void)mrlg_powtab_pow_lazy(&t, 0.01);
	mrlg_powtab_clear(&t, 2.26);
	check_rel(mrlg_powtab_pow_lazy(&t, 0.01), 3.0199517204020192e-5, 1e-15,
	    "0.01^2.26 = 10^-4.52 after the tables were for r = 3");
	mrlg_powtab_clear(&t, 3.0);
	check_rel(mrlg_powtab_pow_lazy(&t, 0.01), 1e-6, 1e-15, "0.01^3 = 1e-6 (tables redone)");
	/* Hand value: 4^(1/1.1) = 2^(20/11) = 3.5264... */
	mrlg_powtab_make(&t, 1.0 / 1.1);
	check_rel(mrlg_powtab_pow(&t, 4.0), exp2(20.0 / 11.0), 2e-16, "4^(1/1.1) = 2^(20/11)");
	return check_done();
}
