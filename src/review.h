/* review.h - the landing impacts a design review shows, laid out for the
 * figures: the preliminary valve at its tuned gap and at round gaps about it
 * (Figure 7, mrlg_fig7_gaps, run here), and, taken from the design flow (design.h), the worst case with the
 * preliminary and the final valve (Figure 10), the soft and very soft impacts
 * at each yield-stress level (Figure 11) and the fail-safe case.
 *
 * Every run has its time series.  A Figure 7 run that fails (the strut
 * bottoms) is kept with ok = 0 and its reason, as is a fail-safe run that
 * bottoms: a review shows a failed case, it does not stop. */
#ifndef MRLG_REVIEW_H
#define MRLG_REVIEW_H

#include <stddef.h>

#include "case.h"
#include "design.h"
#include "figures.h"
#include "gaptune.h"
#include "impact.h"
#include "valve.h"

enum mrlg_review_kind {
	MRLG_REVIEW_GAP,		/* Figure 7: the preliminary valve at one gap */
	MRLG_REVIEW_WORST_PRE,		/* Figure 10: worst case, preliminary valve */
	MRLG_REVIEW_WORST_FINAL,	/* Figure 10: worst case, final valve */
	MRLG_REVIEW_SOFT,		/* Figure 11: soft impact at one τy */
	MRLG_REVIEW_VSOFT,		/* Figure 11: very soft impact at one τy */
	MRLG_REVIEW_FAILSAFE,		/* worst case, final valve, τy = 0 */
};

struct mrlg_review_run {
	enum mrlg_review_kind kind;
	char name[64];			/* e.g. "soft, tau_y = 6 kPa" (plain text) */
	struct mrlg_impact_params ip;	/* the impact as run */
	struct mrlg_valve valve;	/* the valve as run */
	int ok;				/* 0: failed, see why */
	char why[256];
	const struct mrlg_impact_result *res;	/* metrics and time series */
	struct mrlg_impact_result own;	/* where res points for the runs made here */
};

/* The most Figure 7 runs of a review. */
#define MRLG_REVIEW_N_GAPS MRLG_FIG7_GAPS_MAX

struct mrlg_review {
	const struct mrlg_flow *f;	/* the flow the runs come from */
	size_t n;
	struct mrlg_review_run *runs;	/* Figure 7, 10, 11 and the fail-safe, in that order */
	size_t gap0, n_gaps;		/* the Figure 7 runs, in ascending gap */
	size_t gap_tuned;		/* of them, the tuned gap's (§4.2, the thick line) */
	size_t worst_pre, worst_final, failsafe;
	size_t soft0, vsoft0, n_tau;	/* Figure 11: one run per τy level each */
	size_t soft_best, vsoft_best;	/* lowest peak strut force of the levels */
};

/* Lay out the review of flow f (run with series kept), running the Figure 7
 * gaps when gaps is set.  The review points into f, which must outlive it.
 * Returns 0, or -1 with *cause when out of memory.  Free with
 * mrlg_review_free, also after a failure. */
int mrlg_review_run(struct mrlg_review *rv, const struct mrlg_flow *f, int gaps,
    char **cause);

void mrlg_review_free(struct mrlg_review *rv);

#endif
