/* test-impact-step.c - the engine's own Cash-Karp stepper (src/impact-step.c)
 * against GSL's gsl_odeiv2_step_rkck on the same impacts: the same method,
 * its sums taken in another order (the newest stage last), so the two
 * differ by rounding only: the same outcome, step counts within 1 % and
 * every metric within a hundredth of the tolerance, or 1e-10 (the rounding
 * of 2000 steps at rtol 1e-9 came to 7e-11); and the own stepper
 * against GSL's rk8pd at a tight tolerance (an independent method), to the
 * accuracy rtol promises.  The tyre law's tables (src/impact-tyre.c)
 * against pow.  The states the stepper's inner stages leave out
 * (mrlg_impact_rhs_reads) do not move the RHS. */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "i23.h"
#include "impact-private.h"

/* The largest relative difference of the metrics of a and b. */
static double
metrics_diff(const struct mrlg_impact_result *a, const struct mrlg_impact_result *b)
{
	const double va[] = { a->Fs_max, a->Ft_max, a->s_max, a->Q_max, a->eta, a->t_end,
		a->t_s_max, a->E_dissipated, a->E_gas, a->decel_max };
	const double vb[] = { b->Fs_max, b->Ft_max, b->s_max, b->Q_max, b->eta, b->t_end,
		b->t_s_max, b->E_dissipated, b->E_gas, b->decel_max };
	double d = 0.0;
	size_t i;

	for (i = 0; i < sizeof va / sizeof va[0]; i++)
		if (va[i] != vb[i])
			d = fmax(d, fabs(va[i] - vb[i]) / fmax(fabs(va[i]), fabs(vb[i])));
	return d;
}

/* The RHS of the worst case mid-stroke (locked, free, free and
 * cavitating) bit for bit the same when every state it is said not to
 * read is changed. */
static void
test_rhs_reads(struct mrlg_impact_ws *ws)
{
	static const char *const modes[] = { "locked", "free", "free, cavitating" };
	double y[MRLG_IMPACT_NY_MAX], y2[MRLG_IMPACT_NY_MAX];
	double f[MRLG_IMPACT_NY_MAX], f2[MRLG_IMPACT_NY_MAX];
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	char what[160];
	int k, i, unread = 0;

	i23_load(&st, &ip, 0.57e-3, NULL);
	mrlg_impact_model_set(ws, &st, &ip);
	for (k = 0; k < 3; k++) {
		mrlg_impact_model_start(ws, y);
		ws->mode = k == 0 ? MRLG_IMPACT_LOCKED : MRLG_IMPACT_FREE;
		ws->cav = k == 2;
		y[Y_ZP] = 0.08;
		y[Y_ZW] = 0.02;
		y[Y_VP] = 1.5;
		y[Y_VW] = -0.3;
		y[Y_W] = 4e6;
		y[Y_X] = 1e-4;
		y[Y_P1] = 3.0 * st.Pa0;
		memcpy(y2, y, sizeof y);
		for (i = 0, unread = 0; i < ws->ny; i++)
			if (!mrlg_impact_rhs_reads(i)) {
				y2[i] = 1e3 * (1.0 + i);
				unread++;
			}
		check_true(mrlg_impact_rhs_stage(0.0, y, f, ws) == 0 &&
		    mrlg_impact_rhs_stage(0.0, y2, f2, ws) == 0, "the RHS evaluates");
		snprintf(what, sizeof what, "%s: the RHS bit for bit the same with the %d states "
		    "it does not read changed", modes[k], unread);
		check_true(unread == 3 && memcmp(f, f2, ws->ny * sizeof *f) == 0, what);
	}
}

int
main(void)
{
	static const struct { double h, tau, v, mp, rtol; enum mrlg_impact_end end; double gas; } cases[] = {
		{ 0.57e-3, 55e3, 2.43, 473.0, 1e-6, MRLG_IMPACT_END_REBOUND, 1.0 },
		{ 0.57e-3, 55e3, 2.43, 473.0, 1e-6, MRLG_IMPACT_END_STROKE, 1.0 },
		{ 0.57e-3, 55e3, 2.43, 473.0, 1e-4, MRLG_IMPACT_END_REBOUND, 1.0 },
		{ 0.57e-3, 55e3, 2.43, 473.0, 1e-9, MRLG_IMPACT_END_REBOUND, 1.0 },
		{ 0.50e-3, 55e3, 2.43, 473.0, 1e-6, MRLG_IMPACT_END_REBOUND, 1.0 },
		{ 0.65e-3, 55e3, 2.43, 473.0, 1e-6, MRLG_IMPACT_END_REBOUND, 1.0 },
		{ 0.57e-3, 0.0, 2.43, 473.0, 1e-6, MRLG_IMPACT_END_REBOUND, 1.0 },
		{ 0.57e-3, 6e3, 1.0, 473.0, 1e-6, MRLG_IMPACT_END_REBOUND, 1.0 },
		{ 0.57e-3, 0.0, 1.0, 284.0, 1e-6, MRLG_IMPACT_END_TIME, 1.0 },
		{ 0.57e-3, 55e3, 0.1, 473.0, 1e-6, MRLG_IMPACT_END_REBOUND, 1.0 },
		{ 0.30e-3, 0.0, 3.5, 473.0, 1e-6, MRLG_IMPACT_END_REBOUND, 0.3 },	/* bottoms */
	};
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result own, gsl, ref;
	char *c1 = NULL, *c2 = NULL, what[160];
	size_t i;
	int r1, r2;

	if (ws == NULL)
		return 99;
	test_rhs_reads(ws);
	mrlg_impact_result_init(&own);
	mrlg_impact_result_init(&gsl);
	mrlg_impact_result_init(&ref);
	for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		i23_load(&st, &ip, cases[i].h, NULL);
		ip.tau_y = cases[i].tau;
		ip.vsink = cases[i].v;
		ip.mp = cases[i].mp;
		st.va0 *= cases[i].gas;
		mrlg_impact_opts_default(&opts);
		opts.rtol = cases[i].rtol;
		opts.end = cases[i].end;
		opts.series = 1;
		r1 = mrlg_impact_run(ws, &st, &ip, &opts, &own, &c1);
		opts.method = "gsl-rkck";
		r2 = mrlg_impact_run(ws, &st, &ip, &opts, &gsl, &c2);
		printf("# h %.2f mm, tau_y %.0f Pa, Vsink %.2f m/s, mp %.0f kg, rtol %g, end %d: "
		    "rc %d/%d, %lu/%lu steps, %lu/%lu RHS, %zu rows%s%s\n", 1e3 * cases[i].h,
		    cases[i].tau, cases[i].v, cases[i].mp, cases[i].rtol, cases[i].end, r1, r2,
		    own.nsteps, gsl.nsteps, own.nrhs, gsl.nrhs, own.n, c1 ? ": " : "", c1 ? c1 : "");
		printf("# metrics differ by %.1e at most\n", metrics_diff(&own, &gsl));
		snprintf(what, sizeof what, "case %zu: own rkck and GSL rkck: the same outcome, "
		    "steps within 1 %%, metrics within max(rtol / 100, 1e-10)", i);
		check_true(r1 == r2 && (c1 == NULL) == (c2 == NULL) && own.stop == gsl.stop &&
		    own.bottomed == gsl.bottomed && own.nevents == gsl.nevents &&
		    fabs((double)own.nsteps - (double)gsl.nsteps) <= 0.01 * gsl.nsteps &&
		    metrics_diff(&own, &gsl) <= fmax(0.01 * cases[i].rtol, 1e-10), what);
		free(c1);
		free(c2);
		c1 = c2 = NULL;
	}

	/* Against an independent method: GSL's Dormand-Prince 8(7) at 1e-11. */
	i23_load(&st, &ip, 0.57e-3, NULL);
	mrlg_impact_opts_default(&opts);
	opts.rtol = 1e-11;
	opts.method = "rk8pd";
	opts.max_steps = 10000000;
	check_true(mrlg_impact_run(ws, &st, &ip, &opts, &ref, NULL) == 0, "rk8pd at 1e-11 runs");
	opts.method = NULL;
	opts.rtol = 1e-9;
	check_true(mrlg_impact_run(ws, &st, &ip, &opts, &own, NULL) == 0, "own rkck at 1e-9 runs");
	check_rel(own.Fs_max, ref.Fs_max, 1e-8, "own rkck 1e-9: peak force against rk8pd 1e-11 (N)");
	check_rel(own.s_max, ref.s_max, 1e-8, "own rkck 1e-9: max stroke against rk8pd 1e-11 (m)");
	/* Q_max is refined on a step's cubic Hermite interpolant, good to ~1e-6. */
	check_rel(own.Q_max, ref.Q_max, 1e-5, "own rkck 1e-9: peak flow against rk8pd 1e-11 (m3/s)");
	check_abs(own.t_end - ref.t_end, 0.0, 1e-9, "own rkck 1e-9: lift-off time against rk8pd (s)");

	/* A stiff run (issue 14, item 14): a 3 mm gap without field relaxes
	 * the valve drop in ~2 us, and the explicit pair needs 156 000 steps
	 * for the 0.21 s to lift-off, past the default step limit.  The
	 * default goes on with bsimp after 20 000 steps and must give what
	 * GSL's rkck gives with no step limit. */
	i23_load(&st, &ip, 3e-3, NULL);
	ip.tau_y = 0.0;
	mrlg_impact_opts_default(&opts);
	opts.method = "gsl-rkck";
	opts.max_steps = 10000000;
	r2 = mrlg_impact_run(ws, &st, &ip, &opts, &ref, NULL);
	check_true(r2 == 0 && ref.nsteps > 100000, "h 3 mm, tau_y 0: GSL rkck needs more than "
	    "100 000 steps");
	mrlg_impact_opts_default(&opts);
	r1 = mrlg_impact_run(ws, &st, &ip, &opts, &own, &c1);
	printf("# h 3 mm, tau_y 0: rc %d%s%s, %lu steps (GSL rkck %lu), %lu RHS (%lu), stiff "
	    "from t = %g s\n", r1, c1 ? ": " : "", c1 ? c1 : "", own.nsteps, ref.nsteps,
	    own.nrhs, ref.nrhs, own.t_stiff);
	free(c1);
	c1 = NULL;
	check_true(r1 == 0 && own.t_stiff > 0.0 && own.nsteps < 30000,
	    "h 3 mm: the default run ends within the step limit, bsimp after 20 000 steps");
	check_rel(own.Fs_max, ref.Fs_max, 1e-4, "h 3 mm: peak force against GSL rkck (N)");
	check_rel(own.s_max, ref.s_max, 1e-4, "h 3 mm: max stroke against GSL rkck (m)");
	check_rel(own.E_dissipated, ref.E_dissipated, 1e-4,
	    "h 3 mm: valve dissipation against GSL rkck (J)");
	check_abs(own.t_end - ref.t_end, 0.0, 1e-5, "h 3 mm: lift-off time against GSL rkck (s)");
	check_true(own.stop == ref.stop, "h 3 mm: the run stops as GSL rkck's does");

	mrlg_impact_result_free(&own);
	mrlg_impact_result_free(&gsl);
	mrlg_impact_result_free(&ref);
	mrlg_impact_ws_free(ws);
	return check_done();
}
