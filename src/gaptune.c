/* gaptune.c - gap tuning (Fig. 3, steps A-E) and the best constant yield
 * stress for a milder impact, by repeated impact runs and GSL's Brent
 * minimiser. */
#include <config.h>

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include "error.h"
#include "gaptune.h"

#define SCAN		8	/* intervals of the coarse scan */
#define MAX_ITER	100	/* Brent iterations */
#define EXPECT		(SCAN + 1 + 25)	/* runs a search usually takes, for progress */
#define PENALTY		1e15	/* the objective of a run that fails (bottoms), N */

/* One search: what the objective needs and what it has found. */
struct search {
	struct mrlg_impact_ws *ws;
	struct mrlg_strut st;		/* the strut being varied */
	struct mrlg_impact_params ip;	/* the impact being varied */
	const struct mrlg_gaptune_spec *spec;	/* gap search; NULL: τy search */
	mrlg_progress_fn progress;
	void *arg;
	unsigned evals;
	unsigned failures;		/* runs that failed (the strut bottomed) */
	char *first_cause;		/* why the first of them failed */
};

int
mrlg_gaptune_peak(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double *Fs_max,
    struct mrlg_impact_result *out, char **cause)
{
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result res;
	int rc;

	mrlg_impact_opts_default(&opts);
	opts.end = MRLG_IMPACT_END_STROKE;
	mrlg_impact_result_init(&res);
	rc = mrlg_impact_run(ws, st, ip, &opts, &res, cause);
	*Fs_max = res.Fs_max;
	if (out != NULL)
		*out = res;
	else
		mrlg_impact_result_free(&res);
	return rc;
}

/* The objective at x: the gap (m) or the yield stress (Pa).  A run that
 * fails, typically by bottoming the strut, scores PENALTY so that the search
 * moves away from it (GSL's minimiser must see finite values). */
static double
objective(double x, void *arg)
{
	struct search *sr = arg;
	const struct mrlg_gaptune_spec *spec = sr->spec;
	char *cause = NULL;
	double F;

	if (spec != NULL)
		mrlg_strut_valve_set(&sr->st.valve, spec->l, spec->d, spec->alpha, x,
		    sr->st.valve.mu);
	else
		sr->ip.tau_y = x;
	sr->evals++;
	if (mrlg_gaptune_peak(sr->ws, &sr->st, &sr->ip, &F, NULL, &cause) != 0) {
		if (sr->failures++ == 0)
			sr->first_cause = cause;
		else
			free(cause);
		F = PENALTY;
	}
	if (sr->progress != NULL)
		sr->progress(sr->arg, fmin(0.99, (double)sr->evals / EXPECT));
	return F;
}

/* Minimise the objective over [lo, hi] to tol: a scan of SCAN intervals
 * finds the best sampled point; if it is inside, Brent refines within its
 * two neighbouring intervals; if it is an end, a point a quarter of the way
 * into the first interval decides between the end and an interior minimum
 * there.  Leaves the best point and value in *xbest, *fbest, and the values
 * at the two ends in *flo, *fhi. */
static int
minimise(struct search *sr, double lo, double hi, double tol, double *xbest,
    double *fbest, double *flo, double *fhi, char **cause)
{
	double x[SCAN + 1], f[SCAN + 1], a, b, m, fa, fb, fm;
	gsl_function F = { objective, sr };
	gsl_min_fminimizer *mn;
	int i, best = 0, iter;

	for (i = 0; i <= SCAN; i++) {
		x[i] = lo + (hi - lo) * i / SCAN;
		f[i] = objective(x[i], sr);
		if (f[i] < f[best])
			best = i;
	}
	*flo = f[0];
	*fhi = f[SCAN];
	*xbest = x[best];
	*fbest = f[best];
	if (best == 0 || best == SCAN) {
		/* The minimum is at an end or in the interval next to it. */
		a = best == 0 ? x[0] : x[SCAN - 1];
		b = best == 0 ? x[1] : x[SCAN];
		fa = best == 0 ? f[0] : f[SCAN - 1];
		fb = best == 0 ? f[1] : f[SCAN];
		m = best == 0 ? a + 0.25 * (b - a) : b - 0.25 * (b - a);
		fm = objective(m, sr);
		if (!(fm < fa && fm < fb)) {
			if (fm < *fbest) {
				*xbest = m;
				*fbest = fm;
			}
			goto out;
		}
	} else {
		a = x[best - 1];
		b = x[best + 1];
		fa = f[best - 1];
		fb = f[best + 1];
		m = x[best];
		fm = f[best];
		/* A flat objective (a locked strut feels no yield stress) has no
		 * bracket: the scan's best is then as good as any. */
		if (!(fm < fa && fm < fb))
			goto out;
	}
	mn = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
	if (mn == NULL)
		return mrlg_error(cause, "gaptune: out of memory");
	if (gsl_min_fminimizer_set_with_values(mn, &F, m, fm, a, fa, b, fb) != GSL_SUCCESS) {
		gsl_min_fminimizer_free(mn);
		return mrlg_error(cause, "gaptune: no bracket for the minimum");
	}
	for (iter = 0; iter < MAX_ITER; iter++) {
		if (gsl_min_fminimizer_iterate(mn) != GSL_SUCCESS)
			break;
		if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(mn),
		    gsl_min_fminimizer_x_upper(mn), tol, 0.0) == GSL_SUCCESS)
			break;
	}
	if (gsl_min_fminimizer_f_minimum(mn) < *fbest) {
		*xbest = gsl_min_fminimizer_x_minimum(mn);
		*fbest = gsl_min_fminimizer_f_minimum(mn);
	}
	gsl_min_fminimizer_free(mn);
out:
	if (*fbest >= PENALTY)
		return mrlg_error(cause, "gaptune: every run failed; the first: %s",
		    sr->first_cause != NULL ? sr->first_cause : "?");
	return 0;
}

int
mrlg_gaptune_run(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, const struct mrlg_gaptune_spec *spec,
    mrlg_progress_fn progress, void *arg, struct mrlg_gaptune_result *res, char **cause)
{
	struct search sr = { ws, *st, *ip, spec, progress, arg, 0, 0, NULL };
	struct mrlg_impact_result out;
	double flo, fhi, F;
	int rc;

	if (!(spec->l > 0.0 && spec->d > 0.0 && spec->alpha > 0.0 && spec->alpha <= 1.0))
		return mrlg_error(cause, "gaptune: need l, d > 0 and 0 < alpha <= 1 "
		    "(got l %g m, d %g m, alpha %g)", spec->l, spec->d, spec->alpha);
	if (!(spec->h_lo > 0.0 && spec->h_hi > spec->h_lo && spec->h_tol > 0.0))
		return mrlg_error(cause, "gaptune: need 0 < h_lo < h_hi and h_tol > 0 "
		    "(got %g, %g, %g m)", spec->h_lo, spec->h_hi, spec->h_tol);
	rc = minimise(&sr, spec->h_lo, spec->h_hi, spec->h_tol, &res->h, &res->Fs_max,
	    &flo, &fhi, cause);
	free(sr.first_cause);
	if (rc != 0)
		return -1;
	/* The optimum's own run, for the valve requirement. */
	mrlg_strut_valve_set(&sr.st.valve, spec->l, spec->d, spec->alpha, res->h, st->valve.mu);
	if (mrlg_gaptune_peak(ws, &sr.st, ip, &F, &out, cause) != 0)
		return -1;
	sr.evals++;
	res->Fs_max = out.Fs_max;
	res->t_Fs_max = out.t_Fs_max;
	res->s_max = out.s_max;
	res->Q_max = out.Q_max;
	res->dP_Qmax = out.dP_Qmax;
	res->evals = sr.evals;
	if (progress != NULL)
		progress(arg, 1.0);
	return 0;
}

int
mrlg_gaptune_best_tau(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double tau_max, double tau_tol,
    mrlg_progress_fn progress, void *arg, struct mrlg_tau_result *res, char **cause)
{
	struct search sr = { ws, *st, *ip, NULL, progress, arg, 0, 0, NULL };
	int rc;

	if (!(tau_max > 0.0 && isfinite(tau_max) && tau_tol > 0.0))
		return mrlg_error(cause, "gaptune: need tau_max > 0 and tau_tol > 0 "
		    "(got %g, %g Pa)", tau_max, tau_tol);
	rc = minimise(&sr, 0.0, tau_max, tau_tol, &res->tau_y, &res->Fs_max,
	    &res->Fs_zero, &res->Fs_top, cause);
	free(sr.first_cause);
	if (rc != 0)
		return -1;
	res->evals = sr.evals;
	if (progress != NULL)
		progress(arg, 1.0);
	return 0;
}
