/* test-impact.c - the landing impact against the seed's results (§4.2, §4.4,
 * Figs. 7, 10, 11) and against the model's own limits: incompressible fluid,
 * Newtonian valve, energy balance, events, convergence, bottoming. */
#include <config.h>

#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>

#include "check.h"
#include "i23.h"
#include "gaptune.h"
#include "impact.h"
#include "strut.h"

static struct mrlg_impact_ws *ws;

/* One run with the given options; fails the test loudly if it fails. */
static int
run(const struct mrlg_strut *st, const struct mrlg_impact_params *ip,
    const struct mrlg_impact_opts *opts, struct mrlg_impact_result *res)
{
	char *cause = NULL;
	int rc = mrlg_impact_run(ws, st, ip, opts, res, &cause);

	if (rc != 0) {
		printf("# run failed: %s\n", cause != NULL ? cause : "?");
		free(cause);
	}
	return rc;
}

static void
setup(struct mrlg_strut *st, struct mrlg_impact_params *ip, double h)
{
	i23_load(st, ip, h, NULL);
}

/* §4.2, Fig. 7: the preliminary gap and its (ΔPmax, Qmax). */
static double
test_gap_tuning(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_gaptune_spec spec;
	struct mrlg_gaptune_result g;
	struct mrlg_impact_result lo, hi;
	char *cause = NULL;
	int rc;

	i23_load(&st, &ip, 0.57e-3, &spec);
	rc = mrlg_gaptune_run(ws, &st, &ip, &spec, NULL, NULL, &g, &cause);
	check_true(rc == 0, "gap tuning succeeds");
	if (rc != 0) {
		printf("# %s\n", cause);
		free(cause);
		return 0.0;
	}
	printf("# optimum h %.4f mm: Fs,max %.1f N at %.4f s, Qmax %.4g m3/s, dP %.4g Pa, %u runs\n",
	    1e3 * g.h, g.Fs_max, g.t_Fs_max, g.Q_max, g.dP_Qmax, g.evals);
	check_true(g.h >= 0.55e-3 && g.h <= 0.59e-3, "optimal gap in 0.55-0.59 mm (seed 0.57 mm)");
	printf("#   h = %.5f mm\n", 1e3 * g.h);
	check_rel(g.Q_max, 2.0e-3, 0.05, "Qmax at the optimum (seed 2e-3 m3/s)");
	check_rel(g.dP_Qmax, 12.2e6, 0.05, "dP at Qmax at the optimum (seed 12.2 MPa)");

	/* Fig. 7: too narrow a gap peaks early, too wide a gap near full stroke. */
	mrlg_impact_result_init(&lo);
	mrlg_impact_result_init(&hi);
	st.valve.h = 0.50e-3;
	check_true(run(&st, &ip, NULL, &lo) == 0, "h 0.50 mm runs");
	st.valve.h = 0.65e-3;
	check_true(run(&st, &ip, NULL, &hi) == 0, "h 0.65 mm runs");
	printf("# h 0.50: Fs,max %.1f N at stroke %.1f of %.1f mm; h 0.65: %.1f N at %.1f of %.1f mm\n",
	    lo.Fs_max, 1e3 * lo.s_Fs_max, 1e3 * lo.s_max, hi.Fs_max, 1e3 * hi.s_Fs_max, 1e3 * hi.s_max);
	check_true(lo.s_Fs_max < 0.5 * lo.s_max, "h 0.50 mm: peak force early in the stroke (< 50 %)");
	check_true(hi.s_Fs_max > 0.9 * hi.s_max, "h 0.65 mm: peak force near full stroke (> 90 %)");
	check_true(lo.Fs_max > g.Fs_max * 1.01, "h 0.50 mm peak force exceeds the optimum's");
	check_true(hi.Fs_max > g.Fs_max * 1.01, "h 0.65 mm peak force exceeds the optimum's");
	return g.Fs_max;
}

/* Fig. 10: the magnetically optimised 3-stage valve keeps the performance. */
static void
test_final_valve(double Fs_opt)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_result res;

	setup(&st, &ip, 0.59e-3);
	mrlg_strut_valve_set(&st.valve, 45e-3, 30.72e-3, 26.63 / 45.0, 0.59e-3, 0.1);
	mrlg_impact_result_init(&res);
	check_true(run(&st, &ip, NULL, &res) == 0, "final valve runs");
	check_rel(res.Fs_max, Fs_opt, 0.03, "final 3-stage valve peak force vs the preliminary optimum");
}

/* Fig. 11: the best constant yield stress for the milder impacts. */
static void
test_best_tau(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_tau_result t;
	char *cause = NULL;

	setup(&st, &ip, 0.59e-3);
	mrlg_strut_valve_set(&st.valve, 45e-3, 30.72e-3, 26.63 / 45.0, 0.59e-3, 0.1);
	ip.vsink = 1.0;
	check_true(mrlg_gaptune_best_tau(ws, &st, &ip, 55e3, 10.0, NULL, NULL, &t, &cause) == 0,
	    "soft impact: best tau_y search succeeds");
	printf("# soft: best tau_y %.0f Pa, Fs %.1f N (tau 0: %.1f N, 55 kPa: %.1f N), %u runs\n",
	    t.tau_y, t.Fs_max, t.Fs_zero, t.Fs_top, t.evals);
	check_true(t.tau_y >= 3e3 && t.tau_y <= 10e3, "soft impact: best tau_y in 3-10 kPa (seed 6 kPa)");
	check_true(t.Fs_max < t.Fs_zero && t.Fs_max < t.Fs_top, "soft impact: beats 0 and 55 kPa");

	ip.mp = 284.0;
	check_true(mrlg_gaptune_best_tau(ws, &st, &ip, 55e3, 10.0, NULL, NULL, &t, &cause) == 0,
	    "very soft impact: best tau_y search succeeds");
	printf("# very soft: best tau_y %.0f Pa, Fs %.1f N (tau 0: %.1f N), %u runs\n",
	    t.tau_y, t.Fs_max, t.Fs_zero, t.evals);
	check_abs(t.tau_y, 0.0, 1e3, "very soft impact: best tau_y is 0 (within 1 kPa)");
	free(cause);
}

/* The incompressible strut with a Newtonian valve, integrated here on its
 * own: the rigid fall of Eq. 4 to the engine's break-out time, then the two
 * masses with Q = a2i ds/dt and va = va0 - a2o s. */
struct incomp {
	const struct mrlg_strut *st;
	const struct mrlg_impact_params *ip;
	double k;	/* ka + ki, Pa s/m³ */
};

static double
incomp_force(const struct incomp *m, const double y[])
{
	const struct mrlg_strut *st = m->st;
	double s = y[0] - y[2], sdot = y[1] - y[3];
	double P1 = mrlg_strut_gas_pressure(st, st->va0 - st->a2o * s);

	return P1 * st->a2o + m->k * st->a2i * sdot * st->a2i;
}

static double
tyre(const struct mrlg_impact_params *ip, double z)
{
	return z > 0.0 ? ip->c * pow(z, ip->r) : 0.0;
}

static int
incomp_rhs(double t, const double y[], double f[], void *arg)
{
	const struct incomp *m = arg;
	const struct mrlg_impact_params *ip = m->ip;
	double Fs = incomp_force(m, y);

	(void)t;
	f[0] = y[1];
	f[1] = ip->g - (ip->lift + Fs) / ip->mp;
	f[2] = y[3];
	f[3] = ip->g + (Fs - tyre(ip, y[2])) / ip->mw;
	return GSL_SUCCESS;
}

static int
sdof_rhs(double t, const double y[], double f[], void *arg)
{
	const struct mrlg_impact_params *ip = arg;

	(void)t;
	f[0] = y[1];
	f[1] = ip->g - (ip->lift + tyre(ip, y[0])) / (ip->mp + ip->mw);	/* Eq. 4 */
	return GSL_SUCCESS;
}

/* The incompressible strut's peak force and stroke up to time t_end. */
static void
incomp_reference(const struct mrlg_strut *st, const struct mrlg_impact_params *ip,
    double td, double t_end, double *Fmax, double *smax)
{
	struct incomp m = { st, ip, 0.0 };
	gsl_odeiv2_system s1 = { sdof_rhs, NULL, 2, (void *)ip };
	gsl_odeiv2_system s2 = { incomp_rhs, NULL, 4, &m };
	gsl_odeiv2_driver *d;
	double b3 = st->valve.b * pow(st->valve.h, 3), z[2] = { 0.0, ip->vsink }, y[4], t = 0.0;
	int k;

	m.k = 12.0 * st->valve.mu * (st->valve.la + st->valve.li) / b3;
	d = gsl_odeiv2_driver_alloc_y_new(&s1, gsl_odeiv2_step_rk8pd, 1e-6, 1e-13, 1e-13);
	gsl_odeiv2_driver_apply(d, &t, td, z);
	gsl_odeiv2_driver_free(d);
	y[0] = y[2] = z[0];
	y[1] = y[3] = z[1];
	*Fmax = incomp_force(&m, y);
	*smax = 0.0;
	d = gsl_odeiv2_driver_alloc_y_new(&s2, gsl_odeiv2_step_rk8pd, 1e-7, 1e-12, 1e-12);
	for (k = 1; t < t_end; k++) {
		if (gsl_odeiv2_driver_apply(d, &t, td + 2e-6 * k, y) != GSL_SUCCESS)
			break;
		*Fmax = fmax(*Fmax, incomp_force(&m, y));
		*smax = fmax(*smax, y[0] - y[2]);
	}
	gsl_odeiv2_driver_free(d);
}

/* The limits of the model: τy = 0 is a Newtonian valve; β -> ∞ is the
 * incompressible strut (X = a2i s, va = va0 - a2o s). */
static void
test_limits(void)
{
	static const double betas[3] = { 1.7e9, 1.7e10, 1.7e11 };
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result res;
	double Fref, sref, dev[3] = { 0 }, worst, wva, b3, kv, va, X;
	size_t i, k;

	setup(&st, &ip, 0.57e-3);
	ip.tau_y = 0.0;
	b3 = st.valve.b * pow(st.valve.h, 3);
	kv = 12.0 * st.valve.mu * (st.valve.la + st.valve.li) / b3;
	mrlg_impact_opts_default(&opts);
	opts.end = MRLG_IMPACT_END_STROKE;
	opts.series = 1;
	opts.max_steps = 1000000;
	mrlg_impact_result_init(&res);

	check_true(run(&st, &ip, &opts, &res) == 0, "tau_y = 0 runs");
	worst = 0.0;
	for (i = 0; i < res.n; i++)
		worst = fmax(worst, fabs(res.series[i].dP - kv * res.series[i].Q));
	check_abs(worst, 0.0, 1e-3, "tau_y = 0: dP = 12 mu l Q / (b h3) at every step (Pa)");
	check_true(res.n > 2 && res.series[res.n / 2].Q > 0.0 && res.Q_max > 0.0,
	    "tau_y = 0: the valve flows as soon as the strut moves (no plug)");

	incomp_reference(&st, &ip, res.td, res.t_s_max + 0.01, &Fref, &sref);
	printf("# incompressible reference: Fs,max %.2f N, smax %.4f mm\n", Fref, 1e3 * sref);
	for (i = 0; i < 3; i++) {
		st.beta = betas[i];
		if (run(&st, &ip, &opts, &res) != 0) {
			check_true(0, "large-beta run");
			continue;
		}
		dev[i] = fabs(res.Fs_max - Fref) / Fref;
		worst = wva = 0.0;
		for (k = 0; k < res.n; k++) {
			/* X and va back from the gas pressure. */
			const struct mrlg_impact_sample *o = &res.series[k];

			va = st.va0 * pow(st.Pa0 / o->P1, 1.0 / st.m);
			X = st.va0 - (st.a2o - st.a2i) * o->s - va;
			worst = fmax(worst, fabs(X - st.a2i * o->s));
			wva = fmax(wva, fabs(va - (st.va0 - st.a2o * o->s)));
		}
		printf("# beta %.1e: Fs,max %.2f N (dev %.2e), smax %.4f mm, max|X - a2i s| %.2e of a2i smax, "
		    "%lu steps\n", betas[i], res.Fs_max, dev[i], 1e3 * res.s_max,
		    worst / (st.a2i * res.s_max), res.nsteps);
		if (i == 2) {
			check_abs(worst / (st.a2i * res.s_max), 0.0, 2e-4,
			    "beta 1.7e11: X = a2i s to 2e-4 of the stroke volume");
			check_abs(wva / st.va0, 0.0, 2e-4, "beta 1.7e11: va = va0 - a2o s to 2e-4 of va0");
			check_rel(res.s_max, sref, 1e-3, "beta 1.7e11: max stroke of the incompressible strut");
		}
	}
	check_true(dev[1] < 0.3 * dev[0] && dev[2] < 0.3 * dev[1],
	    "the peak force tends to the incompressible strut's as beta grows");
	check_abs(dev[2], 0.0, 2e-3, "beta 1.7e11: peak force within 0.2 % of the incompressible strut");
	mrlg_impact_result_free(&res);
}

/* Work of Fs = valve dissipation + gas work + fluid compression work. */
static void
test_energy(void)
{
	static const struct { double h, tau, v, mp; const char *what; } cases[] = {
		{ 0.57e-3, 55e3, 2.43, 473.0, "worst case" },
		{ 0.50e-3, 55e3, 2.43, 473.0, "h 0.50 mm" },
		{ 0.57e-3, 0.0, 2.43, 473.0, "tau_y 0" },
		{ 0.57e-3, 6e3, 1.0, 473.0, "soft" },
		{ 0.57e-3, 0.0, 1.0, 284.0, "very soft, to 1 s" },
	};
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result res;
	char what[128];
	size_t i;

	mrlg_impact_result_init(&res);
	for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		setup(&st, &ip, cases[i].h);
		ip.tau_y = cases[i].tau;
		ip.vsink = cases[i].v;
		ip.mp = cases[i].mp;
		mrlg_impact_opts_default(&opts);
		if (i == 4)
			opts.end = MRLG_IMPACT_END_TIME;
		if (run(&st, &ip, &opts, &res) != 0) {
			check_true(0, cases[i].what);
			continue;
		}
		printf("# %s: Fs work %.3f J = valve %.3f + gas %.3f + fluid %.3f (+ top-out %.3f) J, "
		    "residual %.2e J; stop %d at %.4f s\n", cases[i].what, res.E_strut,
		    res.E_dissipated, res.E_gas, res.E_fluid, res.E_topout, res.E_residual,
		    res.stop, res.t_end);
		snprintf(what, sizeof what, "%s: energy balance closes to 1e-4 of the impact energy",
		    cases[i].what);
		check_abs(res.E_residual / res.E_impact, 0.0, 1e-4, what);
	}
	setup(&st, &ip, 0.57e-3);
	check_true(run(&st, &ip, NULL, &res) == 0, "worst case runs");
	check_true(res.eta > 0.0 && res.eta < 1.0, "efficiency between 0 and 1");
	printf("# worst case: eta %.4f, absorbed %.2f J, dissipated %.2f J, decel %.3f g\n",
	    res.eta, res.E_absorbed, res.E_dissipated, res.decel_max);
	check_rel(res.decel_max, ((ip.lift + res.Fs_max) / ip.mp - ip.g) / ip.g, 1e-12,
	    "peak deceleration is the peak strut force's (Eq. 1)");
	mrlg_impact_result_free(&res);
}

/* A strut with too little gas bottoms: a clear error, no NaN. */
static void
test_bottoming(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_result res;
	char *cause = NULL;
	int rc;

	setup(&st, &ip, 0.65e-3);
	st.va0 = 20e-6;
	mrlg_impact_result_init(&res);
	rc = mrlg_impact_run(ws, &st, &ip, NULL, &res, &cause);
	printf("# %s\n", cause != NULL ? cause : "(no cause)");
	check_true(rc == -1, "20 cm3 of gas: the run fails");
	check_true(cause != NULL && strstr(cause, "bottoms") != NULL && strstr(cause, "t = ") != NULL,
	    "the cause says the strut bottoms and when");
	check_true(isfinite(res.Fs_max) && isfinite(res.s_max) && isfinite(res.E_residual) &&
	    isfinite(res.eta) && isfinite(res.Q_max), "the metrics stay finite");
	free(cause);
	cause = NULL;

	setup(&st, &ip, 0.57e-3);
	ip.mw = -1.0;
	check_true(mrlg_impact_run(ws, &st, &ip, NULL, &res, &cause) == -1 && cause != NULL,
	    "a negative mass is refused with a cause");
	free(cause);
	mrlg_impact_result_free(&res);
}

static double
breakout_integrand(double z, void *arg)
{
	const struct mrlg_impact_params *ip = arg;
	double M = ip->mp + ip->mw;

	/* Eq. 4 integrated once: the speed at deflection z. */
	return 1.0 / sqrt(ip->vsink * ip->vsink + 2.0 * (ip->g - ip->lift / M) * z -
	    2.0 * ip->c * pow(z, ip->r + 1.0) / ((ip->r + 1.0) * M));
}

/* The row of a series at time t (an event's own row), or NULL. */
static const struct mrlg_impact_sample *
row_at(const struct mrlg_impact_result *res, double t)
{
	size_t i;

	for (i = 0; i < res->n; i++)
		if (res->series[i].t == t)
			return &res->series[i];
	return NULL;
}

/* Events to 1e-9 s.  Located: at each event's row the event function is
 * within 1e-9 s (divided by its rate) of zero.  Accurate: break-out against
 * the exact SDOF solution (a quadrature of Eq. 4), the others at rtol 1e-9
 * against a run at 1e-12. */
static void
test_events(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result a, b;
	const struct mrlg_impact_sample *o;
	gsl_integration_workspace *iw = gsl_integration_workspace_alloc(200);
	gsl_function F = { breakout_integrand, &ip };
	double Ftd, zd, td, err, M, rate;

	setup(&st, &ip, 0.57e-3);
	M = ip.mp + ip.mw;
	Ftd = (ip.mw * ip.lift + M * mrlg_strut_preload(&st)) / ip.mp;
	zd = pow(Ftd / ip.c, 1.0 / ip.r);
	gsl_integration_qag(&F, 0.0, zd, 1e-15, 1e-14, 200, GSL_INTEG_GAUSS61, iw, &td, &err);
	gsl_integration_workspace_free(iw);
	mrlg_impact_result_init(&a);
	mrlg_impact_result_init(&b);
	mrlg_impact_opts_default(&opts);
	opts.series = 1;
	check_true(run(&st, &ip, &opts, &a) == 0, "default run");
	printf("# break-out: exact %.13f s, located %.13f s\n", td, a.td);
	check_abs(a.td, td, 1e-9, "break-out time (Eq. 5) at the default tolerance, to 1e-9 s");
	check_rel(mrlg_impact_breakout_acc(&st, &ip),
	    (ip.mp * ip.g - ip.lift - mrlg_strut_preload(&st)) / ip.mp, 1e-15,
	    "Eq. 5 critical acceleration");
	o = row_at(&a, a.td);
	rate = ip.mp / M * ip.c * ip.r * pow(o != NULL ? o->zw : 1.0, ip.r - 1.0) * ip.vsink;
	check_true(o != NULL && fabs(o->Ft - Ftd) / rate < 1e-9,
	    "break-out located: |Ft - Ft,td| / rate below 1e-9 s");
	o = row_at(&a, a.t_liftoff);
	check_true(o != NULL && fabs(o->zw / (o->zw - a.series[o - a.series - 1].zw) *
	    (o->t - a.series[o - a.series - 1].t)) < 1e-9, "lift-off located: zw / rate below 1e-9 s");
	o = row_at(&a, a.t_s_max);
	/* d²s/dt² is ~10 m/s² or more there: 1e-9 s is 1e-8 m/s of ds/dt. */
	check_true(o != NULL && fabs(o->sdot) < 1e-8, "end of stroke located: |ds/dt| below 1e-8 m/s");

	opts.series = 0;
	/* The rebound cavitates and tops out before lift-off: 0.12 s of large
	 * steps, after which rtol 1e-9 puts lift-off 1.1e-9 s off; 1e-10 is
	 * within 5e-11 s. */
	opts.rtol = 1e-10;
	check_true(run(&st, &ip, &opts, &a) == 0, "run at 1e-10");
	opts.rtol = 1e-12;
	opts.max_steps = 1000000;
	check_true(run(&st, &ip, &opts, &b) == 0, "run at 1e-12");
	printf("# at 1e-10 vs 1e-12: break-out %.13f / %.13f, end of stroke %.13f / %.13f, "
	    "lift-off %.13f / %.13f s\n", a.td, b.td, a.t_s_max, b.t_s_max, a.t_liftoff, b.t_liftoff);
	check_abs(b.td, td, 1e-12, "break-out at 1e-12 against the exact solution, to 1e-12 s");
	check_abs(a.t_s_max, b.t_s_max, 1e-9, "end of compression stroke to 1e-9 s");
	check_abs(a.t_liftoff, b.t_liftoff, 1e-9, "lift-off to 1e-9 s");

	/* Top-out: a very soft impact (lift above weight) extends the strut
	 * fully and locks it; it must happen at s = 0 while extending. */
	setup(&st, &ip, 0.57e-3);
	ip.mp = 284.0;
	ip.vsink = 1.0;
	ip.tau_y = 0.0;
	mrlg_impact_opts_default(&opts);
	opts.end = MRLG_IMPACT_END_TIME;
	opts.series = 1;
	check_true(run(&st, &ip, &opts, &a) == 0 && a.t_topout > 0.0, "very soft impact tops out");
	o = row_at(&a, a.t_topout);
	printf("# top-out at %.9f s: s %.3e m, ds/dt %.4f m/s\n", a.t_topout,
	    o != NULL ? o->s : NAN, o != NULL ? o->sdot : NAN);
	check_true(o != NULL && o->sdot < 0.0 && fabs(o->s / o->sdot) < 1e-9,
	    "top-out located: s / (ds/dt) below 1e-9 s");
	mrlg_impact_result_free(&a);
	mrlg_impact_result_free(&b);
}

/* Halving the tolerance changes the peak force by < 0.05 %. */
static void
test_convergence(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result a, b;

	setup(&st, &ip, 0.57e-3);
	mrlg_impact_opts_default(&opts);
	mrlg_impact_result_init(&a);
	mrlg_impact_result_init(&b);
	run(&st, &ip, &opts, &a);
	opts.rtol *= 0.5;
	run(&st, &ip, &opts, &b);
	printf("# Fs,max %.6f N at rtol %g, %.6f N at half\n", a.Fs_max, 2 * opts.rtol, b.Fs_max);
	check_rel(a.Fs_max, b.Fs_max, 5e-4, "peak force when the tolerance is halved");
	check_rel(a.Q_max, b.Q_max, 5e-4, "Qmax when the tolerance is halved");
}

/* The series' valve flow is mrlg_valve_q of its pressure drop. */
static void
test_series(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result res;
	double worst = 0.0, q;
	size_t i;
	int finite = 1;

	setup(&st, &ip, 0.57e-3);
	mrlg_impact_opts_default(&opts);
	opts.series = 1;
	mrlg_impact_result_init(&res);
	check_true(run(&st, &ip, &opts, &res) == 0 && res.n > 100, "series run");
	for (i = 0; i < res.n; i++) {
		const struct mrlg_impact_sample *o = &res.series[i];

		q = mrlg_valve_q(&st.valve, o->dP, ip.tau_y);
		worst = fmax(worst, fabs(q - o->Q));
		finite &= isfinite(o->t) && isfinite(o->Fs) && isfinite(o->P2) && isfinite(o->Q) &&
		    isfinite(o->acc) && isfinite(o->zp) && isfinite(o->zw);
	}
	check_abs(worst / 2e-3, 0.0, 1e-9, "series Q = mrlg_valve_q(dP) (relative to 2e-3 m3/s)");
	check_true(finite, "series is finite");
	check_true(res.series[0].t == 0.0 && res.series[res.n - 1].t == res.t_end,
	    "series runs from first contact to the end");
	mrlg_impact_result_free(&res);
}

/* The time limit is an end, not a failure (impact.h): a run cut at t_max
 * returns 0 with MRLG_IMPACT_STOP_TIME, its last row at t_max, and finite
 * metrics; the step limit is a failure (-1, a cause naming it). */
static void
test_time_limit(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result res;
	char *cause = NULL;
	int rc;

	setup(&st, &ip, 0.57e-3);
	mrlg_impact_opts_default(&opts);
	opts.t_max = 0.05;	/* inside the compression stroke (it ends at ~0.24 s) */
	opts.series = 1;
	mrlg_impact_result_init(&res);
	rc = mrlg_impact_run(ws, &st, &ip, &opts, &res, &cause);
	printf("# t_max 0.05 s: rc %d, stop %d, t_end %.17g s, %s\n", rc, res.stop, res.t_end,
	    cause != NULL ? cause : "no cause");
	check_true(rc == 0 && cause == NULL, "t_max inside the stroke: returns 0, no cause");
	check_true(res.stop == MRLG_IMPACT_STOP_TIME, "t_max inside the stroke: stop is STOP_TIME");
	check_rel(res.t_end, 0.05, 1e-15, "t_max inside the stroke: the run ends at t_max (s)");
	check_true(res.n > 0 && res.series[res.n - 1].t == res.t_end && res.t_s_max < 0.0 &&
	    isfinite(res.Fs_max) && isfinite(res.E_residual),
	    "t_max inside the stroke: last row at t_end, no end of stroke, finite metrics");
	free(cause);
	cause = NULL;
	opts.t_max = 1.0;
	opts.max_steps = 100;
	rc = mrlg_impact_run(ws, &st, &ip, &opts, &res, &cause);
	check_true(rc == -1 && cause != NULL && strstr(cause, "step limit (100)") != NULL &&
	    res.nsteps == 100, "max_steps 100: returns -1 naming the step limit");
	free(cause);
	mrlg_impact_result_free(&res);
}

int
main(void)
{
	double Fs_opt;

	ws = mrlg_impact_ws_new();
	if (ws == NULL)
		return 99;
	Fs_opt = test_gap_tuning();
	test_final_valve(Fs_opt);
	test_best_tau();
	test_limits();
	test_energy();
	test_bottoming();
	test_events();
	test_convergence();
	test_series();
	test_time_limit();
	mrlg_impact_ws_free(ws);
	return check_done();
}
