/* test-valve.c - Buckingham valve: analytic limits, round trips, monotonicity. */
#include <config.h>

#include "check.h"
#include <stdlib.h>

#include "figures.h"
#include "valve.h"

/* The seed's preliminary valve (§4.2): d 30 mm, α 0.5 of l = 45 mm, h 0.57 mm. */
static const struct mrlg_valve prelim = {
	.b = M_PI * 0.030, .h = 0.57e-3, .la = 0.0225, .li = 0.0225, .mu = 0.1,
};

static void
test_newtonian(void)
{
	const struct mrlg_valve *v = &prelim;
	double q = 2e-3, law = 12.0 * v->mu * (v->la + v->li) * q / (v->b * pow(v->h, 3));

	check_rel(mrlg_valve_dp(v, q, 0.0), law, 1e-14, "tau_y = 0 gives the Newtonian slot law");
	check_rel(mrlg_valve_q(v, law, 0.0), q, 1e-14, "Newtonian inverse");
}

static void
test_round_trip(void)
{
	static const double taus[] = { 0.0, 1e3, 6e3, 55e3, 200e3 };
	double worst = 0.0, q, dp, back;
	size_t i;
	int k;

	for (i = 0; i < sizeof taus / sizeof taus[0]; i++) {
		for (k = -60; k <= 60; k++) {
			q = copysign(pow(10.0, -9.0 + 0.1 * abs(k)), k);
			if (k == 0)
				continue;
			dp = mrlg_valve_dp(&prelim, q, taus[i]);
			back = mrlg_valve_q(&prelim, dp, taus[i]);
			worst = fmax(worst, fabs(back - q) / fabs(q));
		}
	}
	check_abs(worst, 0.0, 1e-10, "Q(dP(Q)) round trip, worst relative error over 1e-9..1e-3 m3/s");
}

static void
test_yield(void)
{
	double y = mrlg_valve_yield_dp(&prelim, 55e3), prev = 0.0, q;
	int monotone = 1, k;

	check_rel(y, 2.0 * 55e3 * 0.0225 / 0.57e-3, 1e-15, "yield pressure 2 tau_y la / h");
	check_abs(mrlg_valve_q(&prelim, y, 55e3), 0.0, 0.0, "no flow at the yield pressure");
	check_abs(mrlg_valve_q(&prelim, 0.5 * y, 55e3), 0.0, 0.0, "no flow inside the plug");
	for (k = 1; k <= 2000; k++) {
		q = mrlg_valve_q(&prelim, y * (1.0 + (k - 1000) * 1e-6), 55e3);
		monotone &= q >= prev;
		prev = q;
	}
	check_true(monotone, "Q(dP) monotone through the yield pressure (2000 points within 0.1 %)");
	q = mrlg_valve_q(&prelim, y * (1.0 + 1e-9), 55e3);
	check_true(q >= 0.0 && q < 1e-12, "Q(dP) continuous at the yield pressure");
	check_rel(mrlg_valve_q(&prelim, -2e7, 55e3), -mrlg_valve_q(&prelim, 2e7, 55e3), 1e-15,
	    "rebound flow mirrors compression flow");
}

static void
test_preliminary(void)
{
	/* §4.2: the preliminary valve gives 12.2 MPa at 2e-3 m3/s and 55 kPa. */
	check_rel(mrlg_valve_dp(&prelim, 2e-3, 55e3), 12.2e6, 0.01, "preliminary dP_max at Q_max (seed 12.2 MPa)");
	check_rel(mrlg_valve_reynolds(&prelim, 2e-3, 3290), 3290 * 2e-3 / (0.1 * M_PI * 0.030), 1e-15, "Reynolds number Eq. 8");
}

/* Figure 9's curves: a Bingham valve jumps at Q = 0 to its yield pressure
 * 2 τy la / h = 2 × 55e3 × 0.0225 / 0.57e-3 = 4.342 MPa, straight up. */
static void
test_pq_curve(void)
{
	double q[11], dp[11], y = 2.0 * 55e3 * 0.0225 / 0.57e-3;
	int even = 1, i;

	mrlg_pq_curve(&prelim, 55e3, 2.5e-3, 11, q, dp);
	check_true(q[0] == 0 && dp[0] == 0 && q[1] == 0,
	    "P-Q at 55 kPa: two points at Q = 0, the first at 0 Pa");
	check_rel(dp[1], y, 1e-15, "P-Q at 55 kPa: the second at the yield pressure 4.342 MPa");
	for (i = 2; i < 11; i++)
		even &= fabs(q[i] - 2.5e-3 * (i - 1) / 9) < 1e-18 &&
		    fabs(dp[i] - mrlg_valve_dp(&prelim, q[i], 55e3)) <= 1e-9 * dp[i];
	check_true(even && dp[2] > y, "P-Q at 55 kPa: then 9 flowing points to Q_max, above it");
	mrlg_pq_curve(&prelim, 0, 2.5e-3, 11, q, dp);
	check_true(q[0] == 0 && dp[0] == 0 && q[1] > 0 && fabs(q[10] - 2.5e-3) < 1e-18,
	    "P-Q at 0 kPa: no jump, 11 points from 0 to Q_max");
}

/* fig7_case: mrlg_fig7_gaps(tuned) gives the n gaps want (mm, exactly the
 * nearest doubles of the decimals) with the tuned one at index at. */
static void
fig7_case(double tuned, size_t n, const double *want, size_t at, const char *what)
{
	double h[MRLG_FIG7_GAPS_MAX];
	size_t i, got_at, got_n = mrlg_fig7_gaps(tuned, h, &got_at);
	int same = got_n == n && got_at == at;

	for (i = 0; same && i < n; i++)
		same = h[i] == want[i] / 1e3;
	check_true(same, what);
	if (!same)
		for (i = 0; i < got_n; i++)
			printf("#   gap %zu: %.17g m%s\n", i, h[i], i == got_at ? " (tuned)" : "");
}

/* Figure 7's gaps, worked by hand: about a tuned 0.5653 mm the middle round
 * gap is 0.57 mm, the outer 0.57 x 0.88 = 0.5016 -> 0.50 and 0.57 x 1.14 =
 * 0.6498 -> 0.65 mm (the paper's three); about 1.234 mm: 1.2, 1.056 -> 1.1,
 * 1.368 -> 1.4 mm. */
static void
test_fig7_gaps(void)
{
	static const double seed[] = { 0.50, 0.5653, 0.57, 0.65 };
	static const double exact[] = { 0.50, 0.57, 0.65 };
	static const double other[] = { 1.1, 1.2, 1.234, 1.4 };
	double h[MRLG_FIG7_GAPS_MAX];
	size_t at;

	fig7_case(0.5653e-3, 4, seed, 1, "Figure 7 gaps about 0.5653 mm: 0.50, 0.5653 (tuned), "
	    "0.57, 0.65 mm");
	fig7_case(0.57e-3, 3, exact, 1, "Figure 7 gaps about a round 0.57 mm: not repeated, "
	    "0.50, 0.57 (tuned), 0.65 mm");
	fig7_case(1.234e-3, 4, other, 2, "Figure 7 gaps about 1.234 mm: 1.1, 1.2, 1.234 (tuned), "
	    "1.4 mm");
	check_true(mrlg_fig7_gaps(0, h, &at) == 1 && at == 0 && h[0] == 0,
	    "Figure 7 gaps about no gap: the tuned one alone");
}

int
main(void)
{
	test_newtonian();
	test_round_trip();
	test_yield();
	test_preliminary();
	test_pq_curve();
	test_fig7_gaps();
	return check_done();
}
