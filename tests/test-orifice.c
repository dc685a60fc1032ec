/* test-orifice.c - the passive orifice's first guess against worked
 * examples, and its tuning: the kink of the peak force found, to its
 * tolerance, from good and bad guesses, on the built-in case and on
 * heavier and lighter ones, against a bisection to 1e-6, and where the
 * earlier tuning put it. */
#include <config.h>

#include <math.h>
#include <stdlib.h>

#include "case-model.h"
#include "check.h"
#include "orifice.h"
#include "sizing.h"

static struct mrlg_case c;
static struct mrlg_strut st;
static struct mrlg_impact_params ip;
static struct mrlg_impact_ws *ws;

static void
load(void)
{
	struct mrlg_materials mat;
	struct mrlg_design d;
	struct mrlg_valve v;
	char *cause = NULL;

	if (mrlg_case_builtin(&c, &cause) != 0 || mrlg_materials_load(&mat, &c, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	mrlg_design_eval(&d, &c, &mat, c.stages, c.wraps, c.h, 2e-3);
	v = mrlg_geometry_valve(&d.geo, c.mu);
	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact(&c, MRLG_WORST, 0.0, &ip);
	mrlg_materials_free(&mat);
	ws = mrlg_impact_ws_new();
}

/* Worked by hand: a2i 1e-3 m², a2o 1.5e-3 m², Pa0 1 MPa, ρ 3000 kg/m³,
 * Cd 0.75, Q 2e-3 m³/s.  F = 16.5 kN: ΔP = (16500 - 1500) / 1e-3 = 15 MPa,
 * A = Q / Cd √(ρ / 2ΔP) = 2.6667e-3 × 0.01 = 2.6667e-5 m².  F = 1 kN, below
 * the preload's 1.5 kN: ΔP = F / a2i = 1 MPa, A = 2.6667e-3 × √1.5e-3 =
 * 1.03280e-4 m². */
static void
test_estimate(void)
{
	struct mrlg_strut s = { .Pa0 = 1e6, .a2i = 1e-3, .a2o = 1.5e-3 };

	check_rel(mrlg_orifice_estimate(&s, 16500.0, 2e-3, 3000.0, 0.75), 2.0e-3 / 0.75 * 0.01,
	    1e-12, "estimate: the area dropping (F - Pa0 a2o) / a2i at Q, m2");
	check_rel(mrlg_orifice_estimate(&s, 1000.0, 2e-3, 3000.0, 0.75), 1.0328e-4, 1e-4,
	    "estimate: a preload above F leaves F / a2i to the orifice, m2");
}

/* The peak force of the first rebound's run at area A, run as the tuning
 * runs it; *late 1 when it comes at the end of the compression stroke. */
static double
peak(const struct mrlg_impact_params *p, double A, int *late)
{
	struct mrlg_impact_params q = *p;
	struct mrlg_impact_result r;
	struct mrlg_control ctl;
	struct mrlg_impact_opts o;
	double F;

	mrlg_orifice_control(&ctl, c.rho, c.Cd, A);
	q.control = &ctl;
	mrlg_orifice_run_opts(&o);
	mrlg_impact_result_init(&r);
	F = mrlg_impact_run(ws, &st, &q, &o, &r, NULL) == 0 ? r.Fs_max : -1.0;
	*late = r.t_s_max - r.t_Fs_max < 0.02 * r.t_s_max;
	mrlg_impact_result_free(&r);
	return F;
}

/* A tuned area is the kink: 2e-4 smaller, the peak comes at the peak flow
 * and is larger; 2e-4 larger, at the end of the stroke and larger. */
static void
check_kink(const struct mrlg_impact_params *p, const struct mrlg_orifice_result *res,
    const char *what)
{
	int late_lo, late_hi, late;
	double F = peak(p, res->A, &late);
	double Flo = peak(p, res->A * (1.0 - 2e-4), &late_lo);
	double Fhi = peak(p, res->A * (1.0 + 2e-4), &late_hi);
	char buf[160];

	snprintf(buf, sizeof buf, "%s: the tuning's peak is the run's, N", what);
	check_rel(res->Fs_max, F, 1e-12, buf);
	snprintf(buf, sizeof buf, "%s: A (1 - 2e-4) peaks at the peak flow, higher "
	    "(%.3f > %.3f N)", what, Flo, F);
	check_true(!late_lo && Flo > F, buf);
	snprintf(buf, sizeof buf, "%s: A (1 + 2e-4) peaks at the end of the stroke, higher "
	    "(%.3f > %.3f N)", what, Fhi, F);
	check_true(late_hi && Fhi > F, buf);
}

/* The kink near area A, found by bisection on ln A of where the peak
 * changes branch, to 1e-6: a reference finer than the tuning's 1e-4. */
static double
fine_kink(const struct mrlg_impact_params *p, double A)
{
	double lo = log(A) - 1e-2, hi = log(A) + 1e-2, x;
	int late;

	while (hi - lo > 1e-6) {
		x = 0.5 * (lo + hi);
		peak(p, exp(x), &late);
		*(late ? &hi : &lo) = x;
	}
	return exp(0.5 * (lo + hi));
}

/* The built-in case: from the worst case's peak flow (2.05e-3 m³/s), from
 * a2i Vsink (Q = 0), and from guesses 5 times too large and 20 times too
 * small, the same kink; the earlier tuning (a 13-point scan of 1-300 mm²
 * and Brent's minimiser to 1e-4 on ln A, 31 runs) gave 27.9457 mm² and
 * 15100.50 N.  From the peak flow the search takes five runs: two to
 * bracket the kink, one false position near it, one nearer and one to
 * close the bracket. */
static void
test_builtin(void)
{
	static const double Q[] = { 2.05e-3, 0.0, 1e-2, 1e-4 };
	struct mrlg_orifice_result res, first = { 0 };
	char buf[160];
	double A, F;
	size_t k;
	int late;

	for (k = 0; k < sizeof Q / sizeof Q[0]; k++) {
		check_true(mrlg_orifice_tune(ws, &st, &ip, c.rho, c.Cd, Q[k], &res, NULL) == 0,
		    "built-in case: the tuning succeeds");
		if (k == 0) {
			first = res;
			check_rel(res.A, 27.9457e-6, 1e-4,
			    "built-in case: A as the earlier scan and Brent search found, m2");
			check_rel(res.Fs_max, 15100.50, 1e-4,
			    "built-in case: its peak as the earlier search's, N");
			snprintf(buf, sizeof buf, "built-in case: at most 6 runs from the worst "
			    "case's peak flow (%u)", res.evals);
			check_true(res.evals <= 6, buf);
			check_kink(&ip, &res, "built-in case");
			A = fine_kink(&ip, res.A);
			check_rel(res.A, A, 1e-4, "built-in case: A is the kink bisected to 1e-6 "
			    "on ln A, to the tuning's 1e-4, m2");
			F = peak(&ip, A, &late);
			snprintf(buf, sizeof buf, "built-in case: the peak is the least, at the kink, "
			    "to 3e-4 (%.3f, %.3f at the kink)", res.Fs_max, F);
			check_true(res.Fs_max > F * (1.0 - 1e-6) && res.Fs_max < F * (1.0 + 3e-4), buf);
			continue;
		}
		snprintf(buf, sizeof buf, "built-in case, Q hint %g m3/s (first guess %.1f mm2): "
		    "the same area to 1e-4 (%u runs)", Q[k], res.A0 * 1e6, res.evals);
		check_rel(res.A, first.A, 1e-4, buf);
	}
}

/* Other aircraft: twice the mass at 1.2 times the sink speed, 0.7 times
 * the mass, 0.7 times the gas volume, no lift. */
static void
test_variants(void)
{
	struct mrlg_impact_params p;
	struct mrlg_strut s0 = st;
	struct mrlg_orifice_result res;
	char what[64];
	int k;

	for (k = 0; k < 4; k++) {
		p = ip;
		st = s0;
		if (k == 0) {
			p.mp *= 2.0;
			p.vsink *= 1.2;
		} else if (k == 1) {
			p.mp *= 0.7;
		} else if (k == 2) {
			st.va0 *= 0.7;
		} else {
			p.lift = 0.0;
		}
		snprintf(what, sizeof what, "%s", (const char *[]){ "2 mp, 1.2 Vsink", "0.7 mp",
		    "0.7 va0", "no lift" }[k]);
		if (mrlg_orifice_tune(ws, &st, &p, c.rho, c.Cd, 0.0, &res, NULL) != 0) {
			check_true(0, what);
			continue;
		}
		check_kink(&p, &res, what);
	}
	st = s0;
}

/* A stroke of 1 mm bottoms at every area. */
static void
test_bottoms(void)
{
	struct mrlg_strut s = st;
	struct mrlg_orifice_result res;
	char *cause = NULL;

	s.stroke = 1e-3;
	check_true(mrlg_orifice_tune(ws, &s, &ip, c.rho, c.Cd, 0.0, &res, &cause) != 0 &&
	    cause != NULL, "a 1 mm stroke: every area bottoms, refused with a cause");
	free(cause);
}

int
main(void)
{
	load();
	test_estimate();
	test_builtin();
	test_variants();
	test_bottoms();
	mrlg_impact_ws_free(ws);
	return check_done();
}
