/* figures.c - the P-Q curves of Figure 9. */
#include <config.h>

#include "figures.h"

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
