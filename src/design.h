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

#include <stdatomic.h>
#include <stddef.h>

#include "case.h"
#include "control-study.h"
#include "fit.h"
#include "certification.h"
#include "gaptune.h"
#include "impact.h"
#include "material.h"
#include "quantity.h"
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
	/* Non-zero: also run the coil-speed study and land the [envelope]
	 * grid under every strategy (control-study.h; a few hundred
	 * milliseconds), for envelope.* results. */
	int envelope;
	/* NULL, or a flag another thread may raise to stop the envelope at
	 * its next point, the flow then failing (envelope.h; the TUI's
	 * superseded runs). */
	const atomic_int *cancel;
	/* Non-zero: fit measurement.fit to the measured tests when the case
	 * asks for it (the report); zero leaves the fit out (the TUI's edits). */
	int fit;
	/* Non-zero: the design alone, steps A-E and F-I (the preliminary gap,
	 * the sweep, the chosen and tuned design), as mrlg-survey needs it,
	 * whose samples are its landings: neither the preliminary nor the
	 * chosen design's worst case is landed (prelim_run and final_run
	 * empty), and where the case gives the target (sizing.Q_max and
	 * dP_target) the preliminary gap is not searched (done lacks
	 * MRLG_FLOW_PRELIM; prelim empty); the case's own valve is evaluated (Table 2) but not landed
	 * (no worst, soft, very soft, fail-safe or certification runs), the
	 * measured tests are left out and nothing is judged (n_req 0); done
	 * lacks MRLG_FLOW_IMPACTS.  Of the control
	 * study only what the case's strategy needs is run (done lacks
	 * MRLG_FLOW_CONTROL): for the passive strategy the worst case
	 * (worst_run) and the tuned orifice (control.orifice and
	 * control.passive, bit for bit the full study's); nothing for the
	 * others. */
	int design_only;
	/* Non-zero: leave out the semi-active control study (control-study.h:
	 * three plateau runs and the tuned passive strut, tens of
	 * milliseconds), as the TUI's edits do, whose views show none of it;
	 * done then lacks MRLG_FLOW_CONTROL and no control.* result is given. */
	int no_control;
};

/* The steps of the flow, as bits of mrlg_flow.done once each has finished. */
enum mrlg_flow_step {
	MRLG_FLOW_PRELIM = 1 << 0,	/* steps A-E: prelim_valve, prelim, prelim_run (not
					 * design_only), target */
	MRLG_FLOW_VALVE = 1 << 1,	/* the case's valve evaluated: valve (Table 2) */
	MRLG_FLOW_IMPACTS = 1 << 2,	/* its impacts: worst_run, soft, vsoft, failsafe_run */
	MRLG_FLOW_SWEEP = 1 << 3,	/* the Figure 8 sweep: sweep */
	MRLG_FLOW_SELECTED = 1 << 4,	/* steps F-I chose and tuned a design: selected,
					 * final_run (not design_only) */
	MRLG_FLOW_CONTROL = 1 << 5,	/* the semi-active control study: control */
};

struct mrlg_flow {
	unsigned done;			/* enum mrlg_flow_step bits: what holds results */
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
	struct mrlg_valve sel_valve;	/* its valve, as impacted */
	struct mrlg_impact_result final_run;	/* the worst case with it */
	/* the case's own valve */
	struct mrlg_design valve;	/* Table 2, at Q_max */
	struct mrlg_valve case_valve;	/* its valve, as impacted (Figures 9-11) */
	struct mrlg_impact_result worst_run;	/* the worst case at tau_y_max */
	int worst_bottoms;		/* 1: the worst case bottoms the strut (a finding) */
	char worst_cause[256];		/* then why */
	struct mrlg_flow_soft soft, vsoft;	/* Figure 11 */
	struct mrlg_impact_result failsafe_run;	/* the worst case at zero field */
	int failsafe_bottoms;		/* 1: the fail-safe run bottoms the strut */
	char failsafe_cause[256];	/* then why */
	struct mrlg_control_study control;	/* issue 10: strategies, coil speed, envelope */
	/* [measurement]: NULL when the case has none (validate.h, fit.h) */
	struct mrlg_validation *val;	/* the case's valve against the tests */
	struct mrlg_validation *fitval;	/* the same with the fitted values (--fit) */
	struct mrlg_fit *fit;		/* the fit, NULL unless it ran */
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
	const char *of;		/* what it is of, in words ("case valve, worst case"), or NULL */
	const struct mrlg_qty *q;	/* how it is shown, or NULL: in SI */
};

/* Fill out[] with at most max results of f; returns how many there are. */
size_t mrlg_flow_quantities(const struct mrlg_flow *f, struct mrlg_quantity *out, size_t max);

/* When case key k holds a placeholder that leaves the value to the flow
 * (strut.stroke 0, sizing.Q_max and dP_target 0, soft.L and vsoft.L -1):
 * 1, with the value used in *si (SI) and where it came from in *from ("the
 * preliminary impact", "impact.L"); 0 when the case's own value was used. */
int mrlg_flow_input_used(const struct mrlg_flow *f, const struct mrlg_key *k, double *si,
    const char **from);

/* Where the closed loop stops paying off: the coil time constant L/R, s,
 * at which the plateau law's worst-case peak force in the coil-speed study
 * first reaches the constant strategy's (tau_y,max throughout), linear
 * between the study's runs; NAN without the study, when a run before it
 * failed, or when it stays below over the whole study. */
double mrlg_flow_coil_breakeven(const struct mrlg_flow *f);

/* The limits f's designs are judged against (quantity.h). */
void mrlg_flow_limits(const struct mrlg_flow *f, struct mrlg_limits *lim);

#endif
