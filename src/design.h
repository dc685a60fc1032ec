/* design.h - the design flow of Figure 3 on one case, and its results as a
 * flat list of named quantities that every front end prints the same way.
 *
 * Steps A-E tune the preliminary valve's gap by impact simulation and read
 * the (ΔPmax, Qmax) requirement off the optimum, unless the case gives it.
 * Steps F-I sweep stages and wraps (Figure 8), choose the admissible design of
 * best control ratio, tune its gap to the requirement and repeat the worst
 * case with it (the final valve, Figure 10).  Beside the flow's choice, the
 * case's own [valve] is evaluated (Table 2) and impacted: the worst case, the
 * less severe cases at each yield-stress level with the best constant yield
 * stress (Figure 11), and the fail-safe worst case at zero field.  With a
 * certification basis, the drop cases of the rules are run with the case's
 * valve (certification.h); last, every requirement is judged
 * (requirements.h). */
#ifndef MRLG_DESIGN_H
#define MRLG_DESIGN_H

#include <stddef.h>

#include "case.h"
#include "control-study.h"
#include "certification.h"
#include "gaptune.h"
#include "impact.h"
#include "material.h"
#include "requirements.h"
#include "sizing.h"

/* A less severe impact of §4.4 with the case's valve. */
struct mrlg_flow_soft {
	struct mrlg_impact_params ip;		/* at the best yield stress */
	int n;					/* yield-stress levels */
	double tau[MRLG_LIST_MAX];		/* the levels, Pa */
	struct mrlg_impact_result level[MRLG_LIST_MAX];
	struct mrlg_tau_result best;		/* the best constant yield stress */
	double best_current;			/* the current that makes it, A */
	struct mrlg_impact_result best_run;
};

struct mrlg_flow_opts {
	int series;			/* keep the time series of the figure runs */
	mrlg_progress_fn progress;	/* may be NULL */
	void *arg;
	/* Take the preliminary gap (steps A-E) from this earlier flow instead of
	 * tuning it again, as an interactive edit does; NULL tunes it. */
	const struct mrlg_flow *reuse;
	/* Non-zero: also land the [envelope] grid under every strategy
	 * (control.h; a few hundred milliseconds), for envelope.* results. */
	int envelope;
};

struct mrlg_flow {
	struct mrlg_case c;		/* the case as used */
	struct mrlg_materials mat;
	struct mrlg_impact_opts opts;
	/* steps A-E */
	struct mrlg_valve prelim_valve;	/* at the tuned gap */
	struct mrlg_gaptune_result prelim;
	struct mrlg_impact_result prelim_run;
	double Q_max, dP_target;	/* the (ΔPmax, Qmax) target of steps F-I */
	int target_given;		/* 1: from the case, 0: from the preliminary */
	/* steps F-I; sel_ok = 0 when no design is admissible (see sel_why) */
	struct mrlg_sweep sweep;	/* Figure 8 */
	int sel_ok;
	char sel_why[256];
	int sel_stages, sel_wraps;	/* the admissible design of best control ratio */
	double sel_h;			/* its gap tuned to the target */
	struct mrlg_design selected;	/* evaluated at sel_h */
	struct mrlg_impact_result final_run;	/* the worst case with it */
	/* the case's own valve */
	struct mrlg_design valve;	/* Table 2, at Q_max */
	struct mrlg_impact_result worst_run;	/* the worst case at tau_y_max */
	struct mrlg_flow_soft soft, vsoft;	/* Figure 11 */
	struct mrlg_impact_result failsafe_run;	/* the worst case at zero field */
	int failsafe_bottoms;		/* 1: the fail-safe run bottoms the strut */
	char failsafe_cause[256];	/* then why */
	struct mrlg_control_study control;	/* issue 10: strategies, coil speed, envelope */
	struct mrlg_cert cert;		/* the drop cases of [certification] */
	size_t n_req;			/* the review's verdicts */
	struct mrlg_requirement req[MRLG_REQUIREMENTS_MAX];
};

/* Run the flow on case c (opts may be NULL: no series, no progress).  Returns
 * 0, or -1 with *cause naming the step that failed; a sweep with no
 * admissible design is a finding (sel_ok = 0), not a failure.  Free with
 * mrlg_flow_free (also after a failure). */
int mrlg_flow_run(struct mrlg_flow *f, const struct mrlg_case *c,
    const struct mrlg_flow_opts *opts, char **cause);

void mrlg_flow_free(struct mrlg_flow *f);

/* One named result: "valve.current", 2.61, "A". */
struct mrlg_quantity {
	const char *key;
	double value;
	const char *unit;	/* SI unit, "1" for a pure number */
	const char *label;	/* what it is, in words */
};

/* Fill out[] with at most max results of f; returns how many there are. */
size_t mrlg_flow_quantities(const struct mrlg_flow *f, struct mrlg_quantity *out, size_t max);

#endif
