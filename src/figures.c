/* figures.c - the gaps of Figure 7 and the P-Q curves of Figure 9. */
#include <config.h>

#include <math.h>
#include <stdlib.h>

#include "figures.h"

/* x > 0 to two significant digits, the double nearest the decimal (a
 * division by an exact power of ten: 57 / 1e5, not 57 * 1e-5). */
static double
two_digits(double x)
{
	int e = (int)floor(log10(x)) - 1;
	double p = pow(10, abs(e));

	return e < 0 ? round(x * p) / p : round(x / p) * p;
}

/* The paper's text (§4.2) names three gaps of Figure 7's "range of valve gap
 * sizes": h = 0.5 mm (large early forces), 0.65 mm (too little damping,
 * large forces at the end) and the optimum 0.57 mm.  It does not say whether
 * the figure draws others, nor how the gaps were chosen; mrlg draws those
 * three, made from the case's tuned gap so that another case gets round gaps
 * about its own optimum (the ratios 0.50/0.57 = 0.88 and 0.65/0.57 = 1.14
 * are the paper's), and the tuned gap itself, which the paper's search found
 * at a round 0.57 mm and mrlg's (to a tolerance) need not. */
size_t
mrlg_fig7_gaps(double h_tuned, double *h, size_t *tuned)
{
	static const double ratio[] = { 0.88, 1, 1.14 };
	double mid;
	size_t i, k, n = 0;

	*tuned = 0;
	h[n++] = h_tuned;
	if (!(h_tuned > 0) || !isfinite(h_tuned))
		return n;
	mid = two_digits(h_tuned);
	for (i = 0; i < sizeof ratio / sizeof ratio[0]; i++) {
		double g = i == 1 ? mid : two_digits(mid * ratio[i]);

		if (g == h_tuned)
			continue;
		/* Insert g in order; the tuned gap's index moves with it. */
		for (k = n; k > 0 && h[k - 1] > g; k--)
			h[k] = h[k - 1];
		h[k] = g;
		if (k <= *tuned)
			(*tuned)++;
		n++;
	}
	return n;
}

void
mrlg_pq_curve(const struct mrlg_valve *v, double tau_y, double q_max, size_t n,
    double *q, double *dp)
{
	size_t i, k = 0;

	/* A Bingham valve holds its yield pressure without flowing: at
	 * q = 0 the curve rises straight from 0 to it, not on a slant to the
	 * first flowing point. */
	if (tau_y != 0 && n >= 3) {
		q[0] = 0;
		dp[0] = 0;
		k = 1;
	}
	for (i = k; i < n; i++) {
		q[i] = q_max * (double)(i - k) / (double)(n - 1 - k);
		dp[i] = i == k && k == 1 ? mrlg_valve_yield_dp(v, tau_y) :
		    mrlg_valve_dp(v, q[i], tau_y);
	}
}

double
mrlg_pq_q_range(const struct mrlg_flow *f)
{
	return 1.25 * f->Q_max;
}
