/* figures.c - the P-Q curves of Figure 9. */
#include <config.h>

#include "figures.h"

void
mrlg_pq_curve(const struct mrlg_valve *v, double tau_y, double q_max, size_t n,
    double *q, double *dp)
{
	size_t i;

	for (i = 0; i < n; i++) {
		q[i] = q_max * (double)i / (double)(n - 1);
		dp[i] = mrlg_valve_dp(v, q[i], tau_y);
	}
}

double
mrlg_pq_q_range(const struct mrlg_flow *f)
{
	return 1.25 * f->Q_max;
}
