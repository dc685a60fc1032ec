/* impact-tyre.c - the tyre law Ft = c zw^r (Eq. 3) for the impact's
 * right-hand side, evaluated from tables instead of a pow.
 *
 * Every RHS needs the tyre force, and exp2(r log2 zw) was a fifth of an
 * impact's time.  With zw = 2^e (1 + j/128) (1 + d), e the binary
 * exponent, j the top seven bits of the mantissa and 0 <= d < 1/128,
 *	zw^r = 2^(e r) · (1 + j/128)^r · (1 + d)^r,
 * the first two factors come from tables for the exponent r, each entry
 * worked out (pow) the first time it is needed, so that a new r
 * costs only the clearing of the tables, and the last is the binomial
 * series 1 + Σ C(r, k) d^k to k = 8, whose remainder is below 2e-18 for
 * 1 <= r <= MRLG_TYRE_R_MAX (the schema allows 1 .. 5).  The result is pow's to within a few units in the
 * last place (tests/test-impact-tyre.c compares them); a deflection outside
 * the exponents tabulated (never in a landing) or an r above
 * MRLG_TYRE_R_MAX falls back to exp2(r log2 zw), the law as it was. */
#include <config.h>

#include <math.h>
#include <string.h>

#include "impact-private.h"

void
mrlg_impact_tyre_set(struct mrlg_impact_tyre *t, double r)
{
	double b = 1.0;
	int i;

	if (t->valid && t->r == r)
		return;
	t->r = r;
	t->valid = 1;
	t->tables = r <= MRLG_TYRE_R_MAX;
	/* 0 marks an entry not yet worked out (every one is positive). */
	memset(t->e, 0, sizeof t->e);
	memset(t->m, 0, sizeof t->m);
	for (i = 0; i < MRLG_TYRE_NB; i++) {
		b *= (r - i) / (i + 1.0);	/* C(r, i + 1) */
		t->b[i] = b;
	}
}

double
mrlg_impact_tyre_fill(struct mrlg_impact_tyre *t, int e, int j)
{
	double mj = 1.0 + (double)j / MRLG_TYRE_NJ;

	if (t->e[e] == 0.0)
		t->e[e] = pow(ldexp(1.0, e + MRLG_TYRE_E_MIN), t->r);	/* exact base */
	if (t->m[j] == 0.0) {
		t->m[j] = pow(mj, t->r);
		t->inv[j] = 1.0 / mj;
	}
	return t->e[e] * t->m[j];
}
