/* gaptune.c - gap tuning (Fig. 3, steps A-E) and the best constant yield
 * stress for a milder impact, each where the early peak force meets the
 * late: the gap by the kink search of kink.h, the yield stress by regula
 * falsi on the difference of the peaks, and GSL's Brent minimiser where the
 * late peak has a least of its own before the crossing. */
#include <config.h>

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include "error.h"
#include "gaptune.h"
#include "kink.h"

#define GAP_STEPS	16	/* the gap's first bracketing step: the bracket / GAP_STEPS */
#define GAP_EVALS	60	/* the gap search's runs at most; it takes about ten */
#define TAU_STEPS	16	/* the yield stress's first step from 0: the range / TAU_STEPS */
#define WARM_STEPS	64	/* and from a neighbour's answer */
#define RUNS		60	/* its runs at most, before Brent's */
#define MAX_ITER	100	/* Brent iterations */
#define EXPECT		20	/* runs a search usually takes, for progress */
#define PENALTY		1e15	/* the objective of a run that fails (bottoms), N */

/* One search: what a run needs and what the runs have found. */
struct search {
	struct mrlg_impact_ws *ws;
	struct mrlg_strut st;		/* the strut being varied */
	struct mrlg_impact_params ip;	/* the impact being varied */
	const struct mrlg_gaptune_spec *spec;	/* gap search; NULL: τy search */
	mrlg_progress_fn progress;
	void *arg;
	unsigned evals;
	struct mrlg_kink_point pt;	/* the last run's peaks (kink.h) */
	double top, F_top;		/* τy search: the top of the range, the peak there
					   (NAN: not run) */
	double x[RUNS], f[RUNS];	/* its runs (the first RUNS) */
	int nrun;
	struct mrlg_impact_result run;	/* the runs, with their series */
	double x_best;			/* the finished run of least peak (NAN: none yet) */
	struct mrlg_impact_result best;	/* its metrics */
	char *first_cause;		/* why the first failed run failed */
};

#define SEARCH(w, s, i, sp, pr, a) { .ws = (w), .st = *(s), .ip = *(i), .spec = (sp), \
	.progress = (pr), .arg = (a), .top = NAN, .F_top = NAN, \
	.x_best = NAN }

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

/* The early peak less the late of the last run for the yield stress's
 * search, PENALTY where the run tells no late peak (the valve held the strut
 * closed: all early) and -PENALTY where no early one, or where it failed. */
static double
peaks_apart(const struct mrlg_kink_point *p)
{
	if (!p->ok)
		return -PENALTY;
	if (isnan(p->g))
		return p->side < 0 ? PENALTY : -PENALTY;
	return p->g;
}

/* The peak force of the run at x, the gap (m) or the yield stress (Pa).  A
 * run that fails, typically by bottoming the strut, scores PENALTY, so that
 * a search moves away from it (GSL's minimiser must see finite values).
 * sr->pt tells whether the peak came early, at the flow's peak (the other
 * peak is the gas spring's, late in the stroke), or the valve held the
 * strut closed (as too narrow a gap or too high a stress does), and how far
 * apart the two peaks are. */
static double
objective(double x, void *arg)
{
	struct search *sr = arg;
	const struct mrlg_gaptune_spec *spec = sr->spec;
	struct mrlg_impact_result *r = &sr->run;
	struct mrlg_impact_opts opts;
	char *cause = NULL;

	if (spec != NULL)
		mrlg_strut_valve_set(&sr->st.valve, spec->l, spec->d, spec->alpha, x,
		    sr->st.valve.mu);
	else
		sr->ip.tau_y = x;
	sr->evals++;
	sr->pt = (struct mrlg_kink_point){ x, PENALTY, NAN, 1, 0 };
	mrlg_impact_opts_default(&opts);
	opts.end = MRLG_IMPACT_END_STROKE;
	opts.series = 1;
	if (mrlg_impact_run(sr->ws, &sr->st, &sr->ip, &opts, r, &cause) == 0) {
		sr->pt = mrlg_kink_run_point(x, r);
		/* The gap search's best run, its metrics without the series. */
		if (spec != NULL && (isnan(sr->x_best) || r->Fs_max < sr->best.Fs_max)) {
			sr->best = *r;
			sr->best.series = NULL;
			sr->best.n = sr->best.alloc = 0;
			sr->x_best = x;
		}
	} else if (sr->first_cause == NULL) {
		sr->first_cause = cause;
		cause = NULL;
	}
	if (x == sr->top)
		sr->F_top = sr->pt.F;
	if (sr->nrun < RUNS) {
		sr->x[sr->nrun] = x;
		sr->f[sr->nrun++] = sr->pt.F;
	}
	free(cause);
	if (sr->progress != NULL)
		sr->progress(sr->arg, fmin(0.99, (double)sr->evals / EXPECT));
	return sr->pt.F;
}

/* A bracketed minimum: a < m < b with fm below fa and fb, or, when an
 * end of the range is the best found, that end and its neighbour. */
struct bracket {
	double a, m, b, fa, fm, fb;
};

/* Refine the bracket to tol with Brent into *xbest, *fbest (which hold the
 * best run so far).  An end of the range best found (m at a or b) is tried
 * against a point a quarter of the way into the interval next to it, and
 * kept unless that point brackets a minimum. */
static int
refine(struct search *sr, struct bracket *k, double tol, double *xbest, double *fbest,
    char **cause)
{
	gsl_function F = { objective, sr };
	gsl_min_fminimizer *mn;
	int iter;

	if (k->m == k->a || k->m == k->b) {
		k->m = k->m == k->a ? k->a + 0.25 * (k->b - k->a) : k->b - 0.25 * (k->b - k->a);
		k->fm = objective(k->m, sr);
		if (k->fm < *fbest) {
			*xbest = k->m;
			*fbest = k->fm;
		}
	}
	/* A flat objective (a locked strut feels no yield stress) has no
	 * bracket: the best run is then as good as any. */
	if (!(k->fm < k->fa && k->fm < k->fb))
		return 0;
	mn = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
	if (mn == NULL)
		return mrlg_error(cause, "gaptune: out of memory");
	if (gsl_min_fminimizer_set_with_values(mn, &F, k->m, k->fm, k->a, k->fa, k->b,
	    k->fb) != GSL_SUCCESS) {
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
	return 0;
}

/* The bracket about the least of the runs so far: it and its nearest
 * neighbours, stepping on downhill past the runs' ends while the range goes
 * on (itself at an end of the range, when it is there). */
static void
bracket_least(struct search *sr, double lo, double hi, struct bracket *k)
{
	double x, f;
	int i, b = 0;

	for (i = 1; i < sr->nrun; i++)
		if (sr->f[i] < sr->f[b])
			b = i;
	*k = (struct bracket){ sr->x[b], sr->x[b], sr->x[b], sr->f[b], sr->f[b], sr->f[b] };
	for (i = 0; i < sr->nrun; i++) {
		if (sr->x[i] < k->m && (k->a == k->m || sr->x[i] > k->a)) {
			k->a = sr->x[i];
			k->fa = sr->f[i];
		}
		if (sr->x[i] > k->m && (k->b == k->m || sr->x[i] < k->b)) {
			k->b = sr->x[i];
			k->fb = sr->f[i];
		}
	}
	while (k->a == k->m && k->m > lo && k->b > k->m) {
		x = fmax(lo, k->m - 2.0 * (k->b - k->m));
		f = objective(x, sr);
		*k = f > k->fm ? (struct bracket){ x, k->m, k->b, f, k->fm, k->fb } :
		    (struct bracket){ x, x, k->m, f, f, k->fm };
	}
	while (k->b == k->m && k->m < hi && k->a < k->m) {
		x = fmin(hi, k->m + 2.0 * (k->m - k->a));
		f = objective(x, sr);
		*k = f > k->fm ? (struct bracket){ k->a, k->m, x, k->fa, k->fm, f } :
		    (struct bracket){ k->m, x, x, k->fm, f, f };
	}
}

/* The gap search's run at h: an early peak is on the falling branch (too
 * narrow a gap), a late one or a failed run on the rising one. */
static struct mrlg_kink_point
gap_at(void *arg, double h)
{
	struct search *sr = arg;

	objective(h, sr);
	return sr->pt;
}

static int
all_failed(struct search *sr, char **cause)
{
	return mrlg_error(cause, "gaptune: every run failed; the first: %s",
	    sr->first_cause != NULL ? sr->first_cause : "?");
}

int
mrlg_gaptune_run(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, const struct mrlg_gaptune_spec *spec,
    mrlg_progress_fn progress, void *arg, struct mrlg_gaptune_result *res, char **cause)
{
	struct search sr = SEARCH(ws, st, ip, spec, progress, arg);
	struct mrlg_kink_spec ks = {
		.lo = spec->h_lo, .hi = spec->h_hi, .x0 = 0.5 * (spec->h_lo + spec->h_hi),
		.step = (spec->h_hi - spec->h_lo) / GAP_STEPS, .tol = spec->h_tol,
		.max_evals = GAP_EVALS, .v_only = 1,
	};
	struct bracket k;
	struct mrlg_impact_result *out = &sr.best;
	struct mrlg_kink_point best;
	unsigned n;
	double F;
	int rc;

	if (!(spec->l > 0.0 && spec->d > 0.0 && spec->alpha > 0.0 && spec->alpha <= 1.0))
		return mrlg_error(cause, "gaptune: need l, d > 0 and 0 < alpha <= 1 "
		    "(got l %g m, d %g m, alpha %g)", spec->l, spec->d, spec->alpha);
	if (!(spec->h_lo > 0.0 && spec->h_hi > spec->h_lo && spec->h_tol > 0.0))
		return mrlg_error(cause, "gaptune: need 0 < h_lo < h_hi and h_tol > 0 "
		    "(got %g, %g, %g m)", spec->h_lo, spec->h_hi, spec->h_tol);
	mrlg_impact_result_init(&sr.best);
	mrlg_impact_result_init(&sr.run);
	/* A severe impact can peak late at every gap and still peak lower
	 * the wider the gap: no V, and Brent from the least run. */
	rc = mrlg_kink_search(&ks, gap_at, &sr, &best, &n);
	if (rc == 1) {
		bracket_least(&sr, spec->h_lo, spec->h_hi, &k);
		best.x = k.m;
		best.F = k.fm;
		rc = refine(&sr, &k, spec->h_tol, &best.x, &best.F, cause);
	} else if (rc != 0) {
		rc = all_failed(&sr, cause);
	}
	if (rc == 0 && best.F >= PENALTY)
		rc = all_failed(&sr, cause);
	free(sr.first_cause);
	/* The optimum's own run, for the valve requirement: the least peak of
	 * the search, which it nearly always is. */
	if (rc == 0 && sr.x_best != best.x) {
		mrlg_impact_result_free(&sr.best);
		mrlg_strut_valve_set(&sr.st.valve, spec->l, spec->d, spec->alpha, best.x,
		    st->valve.mu);
		rc = mrlg_gaptune_peak(ws, &sr.st, ip, &F, out, cause);
		sr.evals++;
	}
	res->h = best.x;
	res->Fs_max = out->Fs_max;
	res->t_Fs_max = out->t_Fs_max;
	res->s_max = out->s_max;
	res->Q_max = out->Q_max;
	res->dP_Qmax = out->dP_Qmax;
	res->evals = sr.evals;
	mrlg_impact_result_free(&sr.best);
	mrlg_impact_result_free(&sr.run);
	if (rc != 0)
		return -1;
	if (progress != NULL)
		progress(arg, 1.0);
	return 0;
}

/* g is a sentinel, not a difference of peaks. */
#define SENTINEL(g)	(fabs(g) >= 0.5 * PENALTY)

/* The yield stress where the early peak meets the late (where g, the
 * runs' peaks_apart, crosses 0) over [lo, hi], from x0: out in doubling
 * steps (or past the secant's root of the last two, once it has them)
 * until g changes sign, then regula falsi, Illinois' way, to a bracket tol wide; into *x, *F the bracket's
 * end of least peak.  0, or 1 when the least is not there but on the late
 * peak's own: when g stays below 0 up to hi, when the late peak is higher
 * at the bracket's early end than at its late one, or when a run 20 tol
 * further on the late side peaks lower. */
static int
crossing(struct search *sr, double lo, double hi, double x0, double step, double tol,
    double *x, double *F)
{
	double a = fmin(hi, fmax(lo, x0)), fa, ga, p = a, gp = NAN, b, fb, gb, xs, m;
	double xl, fl, gl, xr, fr, gr, Lr;
	int dir, last = 0;

	fa = objective(a, sr);
	ga = peaks_apart(&sr->pt);
	dir = ga > 0.0 ? -1 : 1;
	for (;;) {
		if ((dir < 0 && a <= lo) || (dir > 0 && a >= hi)) {
			*x = a;
			*F = fa;
			return dir > 0;
		}
		b = a + dir * step;
		if (!isnan(gp) && !SENTINEL(ga) && !SENTINEL(gp) && ga != gp) {
			xs = a - ga * (a - p) / (ga - gp);
			if ((xs - a) * dir > 0.0)
				b = a + fmin(1.5 * fabs(xs - a), 4.0 * step) * dir;
		}
		b = fmin(hi, fmax(lo, b));
		fb = objective(b, sr);
		gb = peaks_apart(&sr->pt);
		if ((gb > 0.0) != (ga > 0.0))
			break;
		p = a;
		gp = ga;
		a = b;
		fa = fb;
		ga = gb;
		step *= 2.0;
	}
	xl = ga > 0.0 ? b : a;	/* the late side, g <= 0 */
	fl = ga > 0.0 ? fb : fa;
	gl = ga > 0.0 ? gb : ga;
	xr = ga > 0.0 ? a : b;
	fr = ga > 0.0 ? fa : fb;
	gr = ga > 0.0 ? ga : gb;
	Lr = fr - gr;
	while (fabs(xr - xl) > tol && sr->evals < RUNS) {
		/* The late peak higher at the early end than at the late: it
		 * rises into the crossing, its least is before it. */
		if (!SENTINEL(gr) && Lr > fl)
			return 1;
		m = SENTINEL(gl) || SENTINEL(gr) ? 0.5 * (xl + xr) : xl - gl * (xr - xl) / (gr - gl);
		/* At least nearly tol/2 inside, so that the bracket closes. */
		if (fabs(xr - xl) > tol)
			m = fmin(fmax(xl, xr) - 0.45 * tol, fmax(fmin(xl, xr) + 0.45 * tol, m));
		fb = objective(m, sr);
		if (peaks_apart(&sr->pt) > 0.0) {
			xr = m;
			fr = fb;
			gr = peaks_apart(&sr->pt);
			Lr = fr - gr;
			if (last > 0)
				gl *= 0.5;
			last = 1;
		} else {
			xl = m;
			fl = fb;
			gl = peaks_apart(&sr->pt);
			if (last < 0)
				gr *= 0.5;
			last = -1;
		}
	}
	*x = fl < fr ? xl : xr;
	*F = fmin(fl, fr);
	/* The late peak falling into the crossing, or a least of its own? */
	m = fmin(hi, fmax(lo, xl + (xl < xr ? -20.0 : 20.0) * tol));
	return m != xl && objective(m, sr) < fl;
}

int
mrlg_gaptune_best_tau_from(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double tau_max, double tau_tol, double tau0,
    mrlg_progress_fn progress, void *arg, struct mrlg_tau_result *res, char **cause)
{
	struct search sr = SEARCH(ws, st, ip, NULL, progress, arg);
	struct bracket k;
	int rc = 0;

	if (!(tau_max > 0.0 && isfinite(tau_max) && tau_tol > 0.0))
		return mrlg_error(cause, "gaptune: need tau_max > 0 and tau_tol > 0 "
		    "(got %g, %g Pa)", tau_max, tau_tol);
	mrlg_impact_result_init(&sr.best);
	mrlg_impact_result_init(&sr.run);
	sr.top = tau_max;
	/* Mostly where the early peak meets the late; but the late peak may
	 * have a least of its own before that (a soft landing): then Brent,
	 * from the least run of the search and its neighbours. */
	if (crossing(&sr, 0.0, tau_max, tau0, tau_max / (tau0 < 0.0 ? TAU_STEPS : WARM_STEPS),
	    tau_tol, &res->tau_y, &res->Fs_max) != 0) {
		bracket_least(&sr, 0.0, tau_max, &k);
		res->tau_y = k.m;
		res->Fs_max = k.fm;
		rc = refine(&sr, &k, tau_tol, &res->tau_y, &res->Fs_max, cause);
	}
	/* A second least: a yield stress that holds the strut closed (a slow,
	 * light landing), the peak then the same up to the top. */
	if (rc == 0 && isnan(sr.F_top))
		objective(tau_max, &sr);
	if (rc == 0 && sr.F_top < res->Fs_max) {
		res->tau_y = tau_max;
		res->Fs_max = sr.F_top;
	}
	if (rc == 0 && res->Fs_max >= PENALTY)
		rc = all_failed(&sr, cause);
	res->Fs_zero = sr.nrun > 0 && sr.x[0] == 0.0 ? sr.f[0] : NAN;
	res->Fs_top = sr.F_top;
	free(sr.first_cause);
	mrlg_impact_result_free(&sr.best);
	mrlg_impact_result_free(&sr.run);
	if (rc != 0)
		return -1;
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
	return mrlg_gaptune_best_tau_from(ws, st, ip, tau_max, tau_tol, -1.0, progress, arg, res,
	    cause);
}
