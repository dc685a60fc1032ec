/* test-energy.c - regression tests for the energy-balance faults the
 * property test found: one random case per root cause, each checked for the
 * outcome an engineer expects and a closed energy balance.
 *
 *  1. Chamber 2 empties: the continuity equation stiffens as beta / v2, the
 *     steps fell to the floor and a step that missed the tolerance there was
 *     accepted (P2 1e13 Pa, 1e15 J "dissipated").  Now the strut bottoms at
 *     chamber 2's clearance with a timed cause, in few steps.
 *  2. A slow landing (0.1 m/s) bouncing on its tyre for 1 s: a fixed 1 m/s
 *     velocity scale in the error control let the books drift by 1.4e-4 of
 *     the impact energy.
 *  3. Top-out: a strut let go at the stop that locks again inside one step
 *     was locked at the end of the step, with the stroke negative.
 *  4. Cavitation: in the worst-case rebound P2 went to -1.5 MPa absolute; it
 *     now stops at the vapour pressure. */
#include <config.h>

#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "check.h"
#include "geometry.h"
#include "i23.h"

/* One random case of test-property, its values to the last digit. */
struct draw {
	double mp, mw, L, Vsink, va0, v20, Pa0, beta, mu, m, h;
	int stages, wraps;
	double tau_y;
};

static const struct draw chamber2_empties = { 238.18583421217321, 6.1241780585796315,
    126.21714409014673, 1.5646457515592931, 0.00049595615779967879, 6.159277051564394e-05,
    2166032.2962113982, 2705583621.412096, 0.48882916385284142, 1.3766270858624563,
    0.0010475608004277123, 2, 10, 25248.9625045514 };
static const struct draw slow_bounce = { 122.15290644723018, 26.702778854234698,
    1221.4293187052572, 0.10653039262509066, 6.9349514885892795e-05, 0.00014111463713250983,
    1776824.5874320855, 1664904488.7402415, 0.52825368359449609, 1.0956283613948503,
    0.00083278196782336116, 2, 4, 31920.872940889538 };
static const struct draw relock = { 885.9709561287375, 26.563513900471769,
    2606.2288903815229, 0.5103868814471817, 4.173337703406097e-05, 0.00021801130109221623,
    1237977.0875693965, 2367872416.4800754, 0.61522048943702512, 1.1615818606780826,
    0.0011312897355250887, 3, 10, 46510.281955565755 };

static int
run_draw(const struct draw *d, struct mrlg_impact_result *r, char **cause)
{
	struct mrlg_case c;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_impact_opts o;
	struct mrlg_impact_params ip;
	struct mrlg_geometry g;
	struct mrlg_strut st;
	struct mrlg_valve v;
	int rc;

	if (ws == NULL || mrlg_case_builtin(&c, cause) != 0) {
		printf("Bail out! %s\n", *cause ? *cause : "out of memory");
		exit(1);
	}
	c.mp = d->mp; c.mw = d->mw; c.L = d->L; c.Vsink = d->Vsink;
	c.va0 = d->va0; c.v20 = d->v20; c.Pa0 = d->Pa0; c.beta = d->beta;
	c.mu = d->mu; c.m = d->m; c.h = d->h; c.stages = d->stages; c.wraps = d->wraps;
	g = (struct mrlg_geometry){ .D = c.D, .l = c.l, .h = c.h, .wire_d = c.wire_d,
	    .stages = c.stages, .wraps = c.wraps };
	if (mrlg_case_check(&c, cause) != 0 || mrlg_geometry_solve(&g, cause) != 0) {
		printf("Bail out! %s\n", *cause ? *cause : "bad case");
		exit(1);
	}
	v = mrlg_geometry_valve(&g, c.mu);
	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact(&c, MRLG_WORST, d->tau_y, &ip);
	mrlg_case_impact_opts(&c, 0, &o);
	rc = mrlg_impact_run(ws, &st, &ip, &o, r, cause);
	mrlg_impact_ws_free(ws);
	return rc;
}

static double
balance(const struct mrlg_impact_result *r)
{
	return fabs(r->E_residual) / fmax(r->E_impact, fabs(r->E_strut));
}

int
main(void)
{
	struct mrlg_impact_result r;
	struct mrlg_impact_params ip;
	struct mrlg_strut st;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	char *cause = NULL;
	int rc;

	mrlg_impact_result_init(&r);

	rc = run_draw(&chamber2_empties, &r, &cause);
	printf("# chamber 2 empties: %s; Fs,max %g N, P2 min %g Pa, %lu steps\n",
	    cause ? cause : "(ended)", r.Fs_max, r.P2_min, r.nsteps);
	check_true(rc == -1 && r.bottomed && cause != NULL && strstr(cause, "bottoms at t = ") &&
	    strstr(cause, "chamber 2"), "chamber 2 empties: the strut bottoms, cause names chamber 2");
	check_true(isfinite(r.Fs_max) && r.Fs_max < 1e5 && r.P2_min >= 0.0,
	    "chamber 2 empties: no runaway state (Fs,max below 1e5 N, P2 >= 0)");
	check_true(r.nsteps < 10000, "chamber 2 empties: found in under 10000 steps");
	free(cause);
	cause = NULL;

	rc = run_draw(&slow_bounce, &r, &cause);
	printf("# slow landing: residual %g J of %g J, stop %d\n", r.E_residual, r.E_impact, r.stop);
	check_true(rc == 0 && r.td < 0.0, "slow landing: runs to t_max without breaking out");
	check_abs(balance(&r), 0.0, 1e-4, "slow landing: energy residual / impact energy");
	free(cause);
	cause = NULL;

	rc = run_draw(&relock, &r, &cause);
	printf("# top-out relock: residual %g J of strut work %g J, top-out %g J\n",
	    r.E_residual, r.E_strut, r.E_topout);
	check_true(rc == 0 && r.t_topout > 0.0, "top-out relock: ends normally after a top-out");
	check_abs(balance(&r), 0.0, 1e-4, "top-out relock: energy residual / strut work");
	free(cause);
	cause = NULL;

	i23_load(&st, &ip, 0.57e-3, NULL);
	rc = mrlg_impact_run(ws, &st, &ip, NULL, &r, &cause);
	printf("# worst case: cavitates at %.6f s, P2 min %g Pa, residual %g J\n", r.t_cav,
	    r.P2_min, r.E_residual);
	check_true(rc == 0 && r.t_cav > r.t_s_max, "worst case: chamber 2 cavitates in the rebound");
	check_true(r.P2_min > MRLG_STRUT_PV - 10.0, "worst case: P2 stays at the vapour pressure (to 10 Pa)");
	check_abs(r.E_residual / r.E_impact, 0.0, 1e-6, "worst case: energy residual / impact energy");

	free(cause);
	mrlg_impact_result_free(&r);
	mrlg_impact_ws_free(ws);
	return check_done();
}
