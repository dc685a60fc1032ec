/* powtab.h - x^r for one exponent r from tables, within a few units in the
 * last place of pow (not installed).  With x = 2^e (1 + j/128) (1 + d), e
 * the binary exponent, j the top seven bits of the mantissa and
 * 0 <= d < 1/128,
 *	x^r = 2^(e r) · (1 + j/128)^r · (1 + d)^r,
 * the first two factors come from tables for r and the last is the
 * binomial series 1 + Σ C(r, k) d^k to k = 8, whose remainder is below
 * 2e-18 for |r| <= MRLG_POWTAB_R_MAX.  An x outside the exponents
 * tabulated, or an r above MRLG_POWTAB_R_MAX, takes exp2(r log2 x).
 *
 * Two ways to fill the tables: all at once (mrlg_powtab_make: 200 pow's,
 * then the table is only read, so threads may share it), or each entry
 * the first time it is needed (mrlg_powtab_clear with
 * mrlg_powtab_pow_lazy: a new r costs only the clearing; for a table of
 * one thread's own, as the impact's tyre law in its workspace). */
#ifndef MRLG_POWTAB_H
#define MRLG_POWTAB_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#define MRLG_POWTAB_J_BITS	7			/* mantissa bits tabulated */
#define MRLG_POWTAB_NJ		(1 << MRLG_POWTAB_J_BITS)
#define MRLG_POWTAB_E_MIN	(-64)			/* lowest binary exponent tabulated */
#define MRLG_POWTAB_NE		72			/* exponents -64 .. 7 */
#define MRLG_POWTAB_NB		8			/* terms of the binomial series */
#define MRLG_POWTAB_R_MAX	10.0			/* largest |r| the series is good for */

struct mrlg_powtab {
	int valid;			/* the fields are for r */
	int tables;			/* the tables are used (|r| <= MRLG_POWTAB_R_MAX) */
	double r;			/* the exponent */
	double e[MRLG_POWTAB_NE];	/* 2^(e r), 0 until made */
	double m[MRLG_POWTAB_NJ];	/* (1 + j/128)^r, 0 until made */
	double inv[MRLG_POWTAB_NJ];	/* 1 / (1 + j/128) */
	double b[MRLG_POWTAB_NB];	/* C(r, k), k = 1 .. MRLG_POWTAB_NB */
};

/* Make every entry of t for exponent r. */
void mrlg_powtab_make(struct mrlg_powtab *t, double r);

/* Set t for exponent r with no entry made yet (nothing to do when t is
 * already for r). */
void mrlg_powtab_clear(struct mrlg_powtab *t, double r);

/* 2^(e r) (1 + j/128)^r for table entries e, j, making those not yet made. */
double mrlg_powtab_fill(struct mrlg_powtab *t, int e, int j);

/* Where x > 0 falls in the tables: *e, *j and the series' value
 * (1 + d)^r in *s.  0, or -1 when x is outside them (or t has none). */
static inline int
mrlg_powtab_split(const struct mrlg_powtab *t, double x, int *e, int *j, double *s)
{
	const double *b = t->b;
	uint64_t u;
	double m, d, d2, p;

	memcpy(&u, &x, sizeof u);
	*e = (int)(u >> 52) - 1023 - MRLG_POWTAB_E_MIN;	/* x > 0: no sign bit */
	if (*e < 0 || *e >= MRLG_POWTAB_NE || !t->tables)
		return -1;
	*j = (int)(u >> (52 - MRLG_POWTAB_J_BITS)) & (MRLG_POWTAB_NJ - 1);
	u = (u & UINT64_C(0x000fffffffffffff)) | UINT64_C(0x3ff0000000000000);
	memcpy(&m, &u, sizeof m);
	/* m - (1 + j/128) is exact: both lie in [1, 2) and share the top bits. */
	d = (m - (1.0 + (double)*j / MRLG_POWTAB_NJ)) * t->inv[*j];
	/* Estrin's scheme: three levels deep, not Horner's eight (latency). */
	d2 = d * d;
	p = (b[0] + d * b[1] + d2 * (b[2] + d * b[3])) +
	    d2 * d2 * (b[4] + d * b[5] + d2 * (b[6] + d * b[7]));
	*s = 1.0 + d * p;
	return 0;
}

/* x^r for x > 0 from a table made with mrlg_powtab_make. */
static inline double
mrlg_powtab_pow(const struct mrlg_powtab *t, double x)
{
	double s;
	int e, j;

	if (mrlg_powtab_split(t, x, &e, &j, &s) != 0)
		return exp2(t->r * log2(x));
	return t->e[e] * t->m[j] * s;
}

/* x^r for x > 0, making the entries it needs (mrlg_powtab_clear). */
static inline double
mrlg_powtab_pow_lazy(struct mrlg_powtab *t, double x)
{
	double s, em;
	int e, j;

	if (mrlg_powtab_split(t, x, &e, &j, &s) != 0)
		return exp2(t->r * log2(x));
	em = t->e[e] * t->m[j];
	if (em == 0.0)
		em = mrlg_powtab_fill(t, e, j);
	return em * s;
}

#endif
