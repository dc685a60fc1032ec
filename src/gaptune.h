/* gaptune.h - the impact-based steps of the design flow (seed §2, Fig. 3).
 *
 * Steps A-E: from the valve's length l, mean diameter d and active fraction
 * α, find the gap h that minimises the worst-case peak strut force at
 * τy,max, and read off the valve requirement (ΔPmax at Qmax) from that
 * impact (§4.2).  And, for a less severe impact, the constant yield stress
 * in [0, τy,max] that minimises the peak force (§4.4, Fig. 11).
 *
 * The peak force of either is the larger of two peaks: one at the flow's
 * peak, falling with the gap and rising with the yield stress, and the gas
 * spring's late in the stroke, the other way round.  The optimum is where
 * they cross, a kink, where the early peak less the late, which each run
 * gives from its time series, is 0: the gap's by the kink search of kink.h
 * (a bracket, then false position on that difference), the yield stress's
 * by regula falsi on it.  An optimum at a bound (τy = 0 for a
 * very soft impact) is found as such, in a run or two.  The late peak of a
 * soft landing can have a least of its own below the crossing's yield
 * stress: Brent's minimiser then takes over.  Each run goes
 * to the end of the compression stroke (the peak force of a landing falls in
 * the compression stroke). */
#ifndef MRLG_GAPTUNE_H
#define MRLG_GAPTUNE_H

#include "impact.h"

/* Called now and then with the fraction of the work done, in [0, 1]. */
typedef void (*mrlg_progress_fn)(void *arg, double fraction);

struct mrlg_gaptune_spec {
	double l;	/* total valve length, m */
	double d;	/* mean valve diameter, m */
	double alpha;	/* active fraction la / l, - */
	double h_lo;	/* lower end of the gap bracket, m (0.3 mm) */
	double h_hi;	/* upper end of the gap bracket, m (1.0 mm) */
	double h_tol;	/* tolerance on the gap, m (1e-7) */
};

struct mrlg_gaptune_result {
	double h;		/* the gap minimising the peak strut force, m */
	double Fs_max;		/* that peak force, N */
	double t_Fs_max;	/* when it occurs, s */
	double s_max;		/* maximum stroke, m */
	double Q_max;		/* peak valve flow: the valve requirement Qmax, m³/s */
	double dP_Qmax;		/* valve drop at Qmax: the requirement ΔPmax, Pa */
	unsigned evals;		/* impact runs used */
};

struct mrlg_tau_result {
	double tau_y;		/* the constant yield stress minimising the peak force, Pa */
	double Fs_max;		/* that peak force, N */
	double Fs_zero;		/* peak force at τy = 0, N (NAN: not run, by a
				   search from elsewhere) */
	double Fs_top;		/* peak force at the top of the range, N */
	unsigned evals;		/* impact runs used */
};

/* Tune the gap of st's valve (its viscosity is kept, its geometry replaced by
 * spec) for the impact ip (at ip->tau_y, normally τy,max).  ws is the
 * caller's workspace; progress may be NULL.  0, or -1 and *cause. */
int mrlg_gaptune_run(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, const struct mrlg_gaptune_spec *spec,
    mrlg_progress_fn progress, void *arg, struct mrlg_gaptune_result *res, char **cause);

/* The constant yield stress in [0, tau_max] (Pa) that minimises the peak
 * strut force of impact ip (its tau_y is ignored), to within tau_tol (Pa),
 * searched from 0.  0, or -1 and *cause. */
int mrlg_gaptune_best_tau(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double tau_max, double tau_tol,
    mrlg_progress_fn progress, void *arg, struct mrlg_tau_result *res, char **cause);

/* The same search from tau0, the answer of a like impact (a neighbour of
 * the landing envelope), with a finer first step; tau0 < 0 searches from 0
 * as mrlg_gaptune_best_tau does, to the same answer.  Fs_zero is NAN when
 * the search did not start at 0. */
int mrlg_gaptune_best_tau_from(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double tau_max, double tau_tol, double tau0,
    mrlg_progress_fn progress, void *arg, struct mrlg_tau_result *res, char **cause);

/* The peak strut force of one impact run to the end of the compression
 * stroke (the objective both searches minimise), N; -1 and *cause on failure.
 * If out is not NULL it receives the run's metrics. */
int mrlg_gaptune_peak(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double *Fs_max,
    struct mrlg_impact_result *out, char **cause);

#endif
