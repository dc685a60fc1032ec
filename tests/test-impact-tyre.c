/* test-impact-tyre.c - the tyre law's tables (src/impact-tyre.c) against
 * libm's pow: zw^r over the deflections a landing sees and far beyond (the
 * exponents outside the tables take the exp2/log2 path), for the schema's
 * exponents and above MRLG_TYRE_R_MAX (no tables), and the tables made
 * again when r changes. */
#include <config.h>

#include <math.h>

#include "check.h"
#include "impact-private.h"

/* The largest relative difference from pow over zw = 2^e (1 + k/997),
 * e = e0 .. e1, k = 0 .. 996 (every mantissa slot of the tables). */
static double
worst(struct mrlg_impact_tyre *t, double r, int e0, int e1)
{
	double d = 0.0, zw, want;
	int e, k;

	mrlg_impact_tyre_set(t, r);
	for (e = e0; e <= e1; e++)
		for (k = 0; k < 997; k++) {
			zw = ldexp(1.0 + k / 997.0, e);
			want = pow(zw, r);
			d = fmax(d, fabs(mrlg_impact_tyre_pow(t, zw) - want) / want);
		}
	return d;
}

int
main(void)
{
	static const double rs[] = { 1.0, 1.5, 2.26, 3.7, 5.0, 7.3, 10.0 };
	static struct mrlg_impact_tyre t;
	char what[120];
	size_t i;

	for (i = 0; i < sizeof rs / sizeof rs[0]; i++) {
		snprintf(what, sizeof what, "r %.2f: zw^r within 4 units in the last place "
		    "of pow over 2^-64 .. 2^8 m", rs[i]);
		check_true(worst(&t, rs[i], -64, 7) <= 8.9e-16, what);
		snprintf(what, sizeof what, "r %.2f: outside the tables (2^-80 .. 2^-65, "
		    "2^8 .. 2^12 m) the exp2/log2 path is within 1e-13", rs[i]);
		check_true(fmax(worst(&t, rs[i], -80, -65), worst(&t, rs[i], 8, 12)) <= 1e-13, what);
	}
	check_true(worst(&t, 12.5, -20, 0) <= 1e-13, "r 12.5 (above MRLG_TYRE_R_MAX): exp2/log2");
	/* Hand value: 0.01^2.26 = 10^-4.52 = 3.01995172e-5. */
	mrlg_impact_tyre_set(&t, 3.0);
	(void)mrlg_impact_tyre_pow(&t, 0.01);
	mrlg_impact_tyre_set(&t, 2.26);
	check_rel(mrlg_impact_tyre_pow(&t, 0.01), 3.0199517204020192e-5, 1e-15,
	    "0.01^2.26 = 10^-4.52 after the tables were for r = 3");
	mrlg_impact_tyre_set(&t, 3.0);
	check_rel(mrlg_impact_tyre_pow(&t, 0.01), 1e-6, 1e-15, "0.01^3 = 1e-6 (tables redone)");
	return check_done();
}
