/* test-impact-expo.c - the exponential Cash-Karp stepper ("expo",
 * impact-expo.c) against Cash-Karp at a tight tolerance: on the passive
 * orifice's worst case, where it is used (the orifice tuning's runs), its
 * metrics as close to an rtol 1e-10 run as Cash-Karp's at the same rtol, in
 * a third of the steps; at a tight tolerance the two methods agree; on the
 * MR valve (the plug: lambda 0 there) too; a run that bottoms fails alike. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "i23.h"
#include "orifice.h"

static struct mrlg_strut st;
static struct mrlg_impact_params ip;
static struct mrlg_impact_ws *ws;
static struct mrlg_control orifice;

/* The built-in case's worst case on the preliminary valve at the worst
 * case's gap, and the orifice of the area the tuning finds (27.945 mm²). */
static void
load(void)
{
	struct mrlg_case c;
	char *cause = NULL;

	i23_load(&st, &ip, 0.57e-3, NULL);
	if (mrlg_case_builtin(&c, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	mrlg_orifice_control(&orifice, c.rho, c.Cd, 27.945e-6);
	ws = mrlg_impact_ws_new();
}

/* The run of p with method at rtol into *r; the test stops if it fails. */
static void
run(const struct mrlg_strut *s, const struct mrlg_impact_params *p, const char *method,
    double rtol, struct mrlg_impact_result *r)
{
	struct mrlg_impact_opts o;
	char *cause = NULL;

	mrlg_impact_opts_default(&o);
	o.method = method;
	o.rtol = rtol;
	mrlg_impact_result_init(r);
	if (mrlg_impact_run(ws, s, p, &o, r, &cause) != 0) {
		printf("Bail out! %s at rtol %g: %s\n", method, rtol, cause);
		exit(1);
	}
}

/* |got - want| / |want|. */
static double
rel(double got, double want)
{
	return fabs(got - want) / fabs(want);
}

/* The metrics of e within tol of ref, relative (the energy residual
 * against the impact's energy). */
static void
check_metrics(const struct mrlg_impact_result *e, const struct mrlg_impact_result *ref,
    double tol, const char *what)
{
	char buf[160];

	snprintf(buf, sizeof buf, "%s: peak strut force, N", what);
	check_rel(e->Fs_max, ref->Fs_max, tol, buf);
	snprintf(buf, sizeof buf, "%s: maximum stroke, m", what);
	check_rel(e->s_max, ref->s_max, tol, buf);
	snprintf(buf, sizeof buf, "%s: efficiency", what);
	check_rel(e->eta, ref->eta, tol, buf);
	snprintf(buf, sizeof buf, "%s: energy residual within %g of the impact's energy (%.3g J)",
	    what, tol, e->E_residual);
	check_true(fabs(e->E_residual) < tol * ref->E_impact, buf);
}

/* The passive worst case to the first rebound: at rtol 1e-6 as close to
 * an rtol 1e-10 Cash-Karp run as Cash-Karp at 1e-6 is (the peak force and
 * efficiency: 3.0e-7 and 2.6e-7 against 3.4e-7 and 3.5e-7; the stroke and
 * the end of the stroke, which Cash-Karp gets to 5e-10 and 4e-9, to 1.2e-7
 * and 2.4e-6), in a third of the steps (892 against 2667); at rtol 1e-9
 * the two agree to 1e-8. */
static void
test_passive(void)
{
	struct mrlg_impact_params p = ip;
	struct mrlg_impact_result ref, ck, ex;
	char buf[160];

	p.tau_y = 0.0;
	p.control = &orifice;
	run(&st, &p, "rkck", 1e-10, &ref);
	run(&st, &p, "rkck", 1e-6, &ck);
	run(&st, &p, "expo", 1e-6, &ex);
	check_metrics(&ck, &ref, 1e-6, "passive, Cash-Karp at rtol 1e-6");
	check_metrics(&ex, &ref, 1e-6, "passive, expo at rtol 1e-6");
	snprintf(buf, sizeof buf, "passive, expo at rtol 1e-6: peak force as close as "
	    "Cash-Karp's (%.2g, %.2g)", rel(ex.Fs_max, ref.Fs_max), rel(ck.Fs_max, ref.Fs_max));
	check_true(rel(ex.Fs_max, ref.Fs_max) <= 1.2 * rel(ck.Fs_max, ref.Fs_max), buf);
	snprintf(buf, sizeof buf, "passive, expo at rtol 1e-6: the end of the stroke within "
	    "1e-5 (%.2g)", rel(ex.t_s_max, ref.t_s_max));
	check_true(rel(ex.t_s_max, ref.t_s_max) < 1e-5, buf);
	snprintf(buf, sizeof buf, "passive, rtol 1e-6: expo takes at most 40 %% of Cash-Karp's "
	    "steps (%lu, %lu) and RHS (%lu, %lu)", ex.nsteps, ck.nsteps, ex.nrhs, ck.nrhs);
	check_true(ex.nsteps < 0.4 * ck.nsteps && ex.nrhs < 0.4 * ck.nrhs, buf);
	mrlg_impact_result_free(&ex);
	run(&st, &p, "expo", 1e-9, &ex);
	check_metrics(&ex, &ref, 1e-8, "passive, expo at rtol 1e-9");
	mrlg_impact_result_free(&ex);
	mrlg_impact_result_free(&ck);
	mrlg_impact_result_free(&ref);
}

/* The MR valve at tau_y,max, where w sits in the plug (lambda 0) or
 * relaxes at h lambda near Cash-Karp's limit: at rtol 1e-9 the two agree
 * to 1e-8. */
static void
test_mr(void)
{
	struct mrlg_impact_result ref, ex;

	run(&st, &ip, "rkck", 1e-10, &ref);
	run(&st, &ip, "expo", 1e-9, &ex);
	check_metrics(&ex, &ref, 1e-8, "MR valve, expo at rtol 1e-9");
	mrlg_impact_result_free(&ex);
	mrlg_impact_result_free(&ref);
}

/* A 1 mm stroke bottoms: the run fails as Cash-Karp's does. */
static void
test_bottoms(void)
{
	struct mrlg_strut s = st;
	struct mrlg_impact_params p = ip;
	struct mrlg_impact_opts o;
	struct mrlg_impact_result r;
	char *cause = NULL;
	int k, rc[2], bottomed[2];

	s.stroke = 1e-3;
	p.tau_y = 0.0;
	p.control = &orifice;
	for (k = 0; k < 2; k++) {
		mrlg_impact_opts_default(&o);
		o.method = k ? "expo" : "rkck";
		mrlg_impact_result_init(&r);
		rc[k] = mrlg_impact_run(ws, &s, &p, &o, &r, &cause);
		bottomed[k] = r.bottomed;
		free(cause);
		cause = NULL;
		mrlg_impact_result_free(&r);
	}
	check_true(rc[0] != 0 && rc[1] != 0 && bottomed[0] && bottomed[1],
	    "a 1 mm stroke: both methods fail the run, bottomed");
}

int
main(void)
{
	load();
	test_passive();
	test_mr();
	test_bottoms();
	mrlg_impact_ws_free(ws);
	return check_done();
}
