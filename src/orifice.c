/* orifice.c - the passive orifice strut and its area tuning by Brent's
 * method on log A after a coarse scan. */
#include <config.h>

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include "error.h"
#include "orifice.h"

#define SCAN		12	/* intervals of the coarse scan over log A */
#define MAX_ITER	100
#define PENALTY		1e15	/* the objective of a run that bottoms, N */
#define TUNE_MAX_STEPS	20000	/* a run longer than this chatters: out of the optimum */

double
mrlg_orifice_k(double rho, double Cd, double A)
{
	return rho / (2.0 * Cd * Cd * A * A);
}

void
mrlg_orifice_control(struct mrlg_control *c, double rho, double Cd, double A)
{
	*c = (struct mrlg_control){
		.strategy = MRLG_CONTROL_PASSIVE, .kor = mrlg_orifice_k(rho, Cd, A),
		.klam = mrlg_orifice_k(rho, Cd, A) * MRLG_ORIFICE_Q_LAM,
	};
}

struct tune {
	struct mrlg_impact_ws *ws;
	const struct mrlg_strut *st;
	struct mrlg_impact_params ip;
	struct mrlg_control ctl;
	double rho, Cd;
	unsigned evals;
};

/* The peak strut force at area exp(lnA), or PENALTY if the strut bottoms. */
static double
peak_at(double lnA, void *arg)
{
	struct tune *t = arg;
	struct mrlg_impact_result r;
	struct mrlg_impact_opts o;
	double F;
	int rc;

	mrlg_orifice_control(&t->ctl, t->rho, t->Cd, exp(lnA));
	t->ip.control = &t->ctl;
	t->evals++;
	/* To the first rebound, not the end of the stroke: a soft orifice lets
	 * the stroke rate dip through 0 at break-out, long before the peak. */
	mrlg_impact_opts_default(&o);
	o.max_steps = TUNE_MAX_STEPS;
	mrlg_impact_result_init(&r);
	rc = mrlg_impact_run(t->ws, t->st, &t->ip, &o, &r, NULL);
	F = r.Fs_max;
	mrlg_impact_result_free(&r);
	return rc == 0 ? F : PENALTY;
}

int
mrlg_orifice_tune(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double rho, double Cd,
    struct mrlg_orifice_result *res, char **cause)
{
	struct tune t = { ws, st, *ip, { 0 }, rho, Cd, 0 };
	gsl_function F = { peak_at, &t };
	double lo = log(MRLG_ORIFICE_A_MIN), hi = log(MRLG_ORIFICE_A_MAX);
	double x[SCAN + 1], f[SCAN + 1], a, b;
	gsl_min_fminimizer *mn;
	int i, best = 0, status;

	for (i = 0; i <= SCAN; i++) {
		x[i] = lo + (hi - lo) * i / SCAN;
		f[i] = peak_at(x[i], &t);
		if (f[i] < f[best])
			best = i;
	}
	if (!(f[best] < PENALTY))
		return mrlg_error(cause, "passive strut: every orifice area from %g to %g mm2 "
		    "bottoms the strut", MRLG_ORIFICE_A_MIN * 1e6, MRLG_ORIFICE_A_MAX * 1e6);
	res->A = exp(x[best]);
	res->Fs_max = f[best];
	if (best > 0 && best < SCAN && f[best] < f[best - 1] && f[best] < f[best + 1]) {
		a = x[best - 1];
		b = x[best + 1];
		if ((mn = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent)) == NULL)
			return mrlg_error(cause, "passive strut: out of memory");
		status = gsl_min_fminimizer_set_with_values(mn, &F, x[best], f[best], a,
		    f[best - 1], b, f[best + 1]);
		for (i = 0; status == GSL_SUCCESS && i < MAX_ITER; i++) {
			if (gsl_min_fminimizer_iterate(mn) != GSL_SUCCESS)
				break;
			if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(mn),
			    gsl_min_fminimizer_x_upper(mn), 1e-4, 0.0) == GSL_SUCCESS)
				break;
		}
		if (status == GSL_SUCCESS && gsl_min_fminimizer_f_minimum(mn) < res->Fs_max) {
			res->A = exp(gsl_min_fminimizer_x_minimum(mn));
			res->Fs_max = gsl_min_fminimizer_f_minimum(mn);
		}
		gsl_min_fminimizer_free(mn);
	}
	res->evals = t.evals;
	return 0;
}
