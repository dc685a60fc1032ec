/* review.h - the landing impacts a design review shows (§4.2, §4.4): the
 * preliminary valve at gaps around its own (Figure 7), the worst case with
 * the preliminary and the final valve (Figure 10), the soft and very soft
 * impacts at each constant yield stress of the case (Figure 11, with the
 * best τy of each), and the fail-safe case: the worst case with the final
 * valve and no field (τy = 0), the power failure of §5.
 *
 * Every run keeps its time series.  A run that fails (the strut bottoms, the
 * integration gives up) is kept with ok = 0, its reason and the series up to
 * the failure: a review shows a failed case, it does not stop. */
#ifndef MRLG_REVIEW_H
#define MRLG_REVIEW_H

#include <stddef.h>

#include "case.h"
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
	struct mrlg_impact_result res;	/* metrics and time series */
};

/* Fixed gaps of Figure 7 around the preliminary gap: h_pre times these. */
#define MRLG_REVIEW_GAP_FACTORS { 0.88, 0.94, 1.0, 1.07, 1.14 }
#define MRLG_REVIEW_N_GAPS 5

struct mrlg_review {
	/* Steps A-E by impact (gaptune.h): the preliminary valve's gap of lowest
	 * worst-case peak force, and the (ΔPmax, Qmax) that impact asks for. */
	int tuned;			/* 0: the search failed (tune_why); the gap given is used */
	char tune_why[256];
	struct mrlg_gaptune_result tune;
	/* §4.4: the constant τy of lowest peak force of each less severe impact,
	 * searched over [0, τy,max] (the levels of Figure 11 are the case's). */
	int soft_searched, vsoft_searched;
	struct mrlg_tau_result soft_tau, vsoft_tau;
	size_t n;
	struct mrlg_review_run *runs;	/* Figure 7, 10, 11 and the fail-safe, in that order */
	size_t gap0, n_gaps;		/* the Figure 7 runs */
	size_t gap_best;		/* of them, the lowest peak strut force (§4.2) */
	size_t worst_pre, worst_final, failsafe;
	size_t soft0, vsoft0, n_tau;	/* Figure 11: one run per τy level each */
	size_t soft_best, vsoft_best;	/* lowest peak strut force of each */
};

/* The strut of case c with valve v. */
void mrlg_review_strut(struct mrlg_strut *st, const struct mrlg_case *c,
    const struct mrlg_valve *v);

/* Run every impact of the review of case c with the preliminary valve pre
 * and the final valve fin: first tune pre's gap by impact over the case's
 * [h_min, h_max] (pre->h, the quasi-steady gap, is kept if that fails), then
 * the runs above with the tuned preliminary valve.  Returns 0, or -1 with *cause when
 * out of memory or the case's impact parameters are invalid (a failed impact
 * is not an error).  progress (may be NULL) is told the fraction done.
 * Free with mrlg_review_free, also after a failure. */
int mrlg_review_run(struct mrlg_review *rv, const struct mrlg_case *c,
    const struct mrlg_valve *pre, const struct mrlg_valve *fin, mrlg_progress_fn progress,
    void *arg, char **cause);

void mrlg_review_free(struct mrlg_review *rv);

#endif
