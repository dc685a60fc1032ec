/* test-impact-step.c - the engine's own Cash-Karp stepper (src/impact-step.c)
 * against GSL's gsl_odeiv2_step_rkck on the same impacts: the same method
 * with the same arithmetic, so every metric and every row of the time
 * series must agree to the last bit; and both against GSL's rk8pd at a
 * tight tolerance (an independent method), to the accuracy rtol promises. */
#include <config.h>

#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "i23.h"
#include "impact.h"

/* Every metric of a and b, and their series, equal bit for bit. */
static int
same_result(const struct mrlg_impact_result *a, const struct mrlg_impact_result *b)
{
	struct mrlg_impact_result x = *a, y = *b;

	if (a->n != b->n || (a->n > 0 && memcmp(a->series, b->series, a->n * sizeof *a->series)))
		return 0;
	x.series = y.series = NULL;
	x.alloc = y.alloc = 0;
	return memcmp(&x, &y, sizeof x) == 0;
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
		snprintf(what, sizeof what, "case %zu: own rkck and GSL rkck agree bit for bit "
		    "(metrics, counts, %zu rows, status)", i, own.n);
		check_true(r1 == r2 && (c1 == NULL) == (c2 == NULL) &&
		    (c1 == NULL || strcmp(c1, c2) == 0) && same_result(&own, &gsl), what);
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
	mrlg_impact_result_free(&own);
	mrlg_impact_result_free(&gsl);
	mrlg_impact_result_free(&ref);
	mrlg_impact_ws_free(ws);
	return check_done();
}
