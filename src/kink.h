/* kink.h - the least of a peak force that is the larger of two smooth
 * branches, one falling and one rising in the variable searched: a V whose
 * kink is the optimum (the passive orifice's area, the preliminary gap).
 * The branches are an impact run's two peaks: the early one at the flow's
 * peak and the late one at the end of the stroke.  Each run says which is
 * its peak and how far apart the two are, a difference smooth through the
 * kink, where it is 0: the search is a bracket from a first guess outwards,
 * then false position (Illinois) on that difference, with bisection as the
 * safeguard. */
#ifndef MRLG_KINK_H
#define MRLG_KINK_H

#include "impact.h"

/* One run of the search. */
struct mrlg_kink_point {
	double x;	/* where */
	double F;	/* its peak force, N (when ok) */
	double g;	/* its early peak less its late, N (when ok; NAN: not
			 * known): > 0 on the falling branch, < 0 on the rising */
	int side;	/* -1: on the falling branch (the kink is above x);
			 * +1: on the rising one (the kink is below x) */
	int ok;		/* the run finished; a failed run tells its side only */
};

/* The point at x of r, a finished run with its time series: its peak is
 * early (side -1) when it comes before halfway from the flow's peak to the
 * end of the compression stroke, or when the valve held the strut closed
 * (no flow; g then NAN), late (+1) otherwise; g is the largest force
 * before halfway less the largest after. */
struct mrlg_kink_point mrlg_kink_run_point(double x, const struct mrlg_impact_result *r);

/* The run at x; it may not fail (a failed run is a point with ok 0). */
typedef struct mrlg_kink_point (*mrlg_kink_eval_fn)(void *arg, double x);

struct mrlg_kink_spec {
	double lo, hi;		/* the range of x */
	double x0;		/* the first guess (clamped to the range) */
	double step;		/* the first bracketing step, doubled at each next */
	double tol;		/* the width of the final bracket */
	unsigned max_evals;	/* runs at most */
	int v_only;		/* non-zero: give up (return 1) when a branch's two
				   runs nearest the kink slope the wrong way (the
				   runs are then no V: the least is elsewhere) */
};

/* Search for the kink of eval over spec's range.  *best gets the finished
 * run with the least peak of the two nearest the kink on either side (the
 * end of the range the kink lies beyond, when it does); *evals the runs
 * used.  0, -1 when no run finished, or 1 (spec->v_only) when the runs are
 * not a V. */
int mrlg_kink_search(const struct mrlg_kink_spec *spec, mrlg_kink_eval_fn eval, void *arg,
    struct mrlg_kink_point *best, unsigned *evals);

#endif
