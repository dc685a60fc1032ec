/* design.c - Figure 3: the valve evaluated, the Figure 8 sweep, the choice of
 * design and its gap tuned to the (ΔPmax, Qmax) target. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "design.h"
#include "error.h"

#define FLOW_MAX_QUANTITIES 256

/* A getter of a --summary row read from the flow itself. */
#define F(name, expr)							\
	static double							\
	flow_##name(const struct mrlg_flow *f)				\
	{								\
		return (expr);						\
	}

/* Every result must be a finite number: values the schema allows can still
 * overflow together (a resistivity of 1e300 ohm m gives an infinite power). */
static int
flow_finite(const struct mrlg_flow *f, char **cause)
{
	struct mrlg_quantity q[FLOW_MAX_QUANTITIES];
	size_t n = mrlg_flow_quantities(f, q, FLOW_MAX_QUANTITIES), i;

	for (i = 0; i < n && i < FLOW_MAX_QUANTITIES; i++)
		if (!isfinite(q[i].value))
			return mrlg_error(cause, "%s (%s%s%s) is out of range: the case's "
			    "values are too extreme for it", q[i].key, q[i].of ? q[i].of : "",
			    q[i].of && q[i].of[0] ? ": " : "", q[i].label);
	return 0;
}

/* Progress of one step of the flow, mapped into [lo, hi] of the whole. */
struct flow_progress {
	const struct mrlg_flow_opts *o;
	double lo, hi;
};

static void
flow_progress_cb(void *arg, double x)
{
	const struct flow_progress *p = arg;

	if (p->o != NULL && p->o->progress != NULL)
		p->o->progress(p->o->arg, p->lo + (p->hi - p->lo) * x);
}

static void
flow_progress(struct flow_progress *p, double lo, double hi)
{
	p->lo = lo;
	p->hi = hi;
	flow_progress_cb(p, 0.0);
}

/* One impact of case kind with valve v at tau_y, into res. */
static int
flow_impact(struct mrlg_impact_ws *ws, const struct mrlg_flow *f, const struct mrlg_valve *v,
    enum mrlg_case_impact_kind kind, double tau_y, struct mrlg_impact_result *res, char **cause)
{
	struct mrlg_impact_params ip;
	struct mrlg_strut st;

	mrlg_case_strut(&f->c, v, &st);
	mrlg_case_impact(&f->c, kind, tau_y, &ip);
	return mrlg_impact_run(ws, &st, &ip, &f->opts, res, cause);
}

/* The preliminary worst case moved no fluid through the valve, so there is
 * no (ΔPmax, Qmax) target to design for: say why, physically. */
static int
flow_no_flow(const struct mrlg_strut *st, const struct mrlg_impact_params *ip, char **cause)
{
	double weight = ip->mp * ip->g, preload = mrlg_strut_preload(st);

	if (ip->lift >= weight)
		return mrlg_error(cause, "the lift, %.4g N, exceeds the weight mp g = %.4g N and "
		    "the strut never breaks out, so no fluid flows through the valve: there is "
		    "no flow to design for", ip->lift, weight);
	return mrlg_error(cause, "the strut never breaks out: the weight less the lift, "
	    "%.4g N, and the sink velocity do not overcome the gas preload of %.4g N, so no "
	    "fluid flows through the valve: there is no flow to design for",
	    weight - ip->lift, preload);
}

/* Steps A-E: the preliminary gap and the (ΔPmax, Qmax) target.  full
 * non-zero: the review's, which repeats the worst case at the gap found
 * (prelim_run) and searches the gap even when the case gives the target;
 * the design alone then needs no preliminary at all. */
static int
flow_preliminary(struct mrlg_flow *f, struct mrlg_impact_ws *ws, struct flow_progress *p,
    const struct mrlg_flow *reuse, int full, char **cause)
{
	const struct mrlg_case *c = &f->c;
	struct mrlg_gaptune_spec spec;
	struct mrlg_impact_params ip;
	struct mrlg_strut st;

	if (!full && c->Q_max > 0) {
		f->target_given = 1;
		f->Q_max = c->Q_max;
		f->dP_target = c->dP_target;
		return 0;
	}
	mrlg_strut_valve_set(&f->prelim_valve, c->l, c->d_pre, c->alpha_pre, c->h_min, c->mu);
	mrlg_case_strut(c, &f->prelim_valve, &st);
	mrlg_case_impact(c, MRLG_WORST, c->tau_y_max, &ip);
	mrlg_case_gaptune_spec(c, &spec);
	if (reuse != NULL && reuse->prelim.h > 0)
		f->prelim = reuse->prelim;
	else if (mrlg_gaptune_run(ws, &st, &ip, &spec, flow_progress_cb, p, &f->prelim, cause) != 0)
		return -1;
	f->prelim_valve.h = f->prelim.h;
	if (full && flow_impact(ws, f, &f->prelim_valve, MRLG_WORST, c->tau_y_max,
	    &f->prelim_run, cause) != 0)
		return -1;
	f->target_given = c->Q_max > 0;
	f->Q_max = f->target_given ? c->Q_max : f->prelim.Q_max;
	f->dP_target = f->target_given ? c->dP_target : f->prelim.dP_Qmax;
	if (!(f->Q_max > 0))
		return flow_no_flow(&st, &ip, cause);
	f->done |= MRLG_FLOW_PRELIM;
	return 0;
}

/* Steps F-I: sweep, choose, tune the gap, repeat the worst case (land
 * non-zero: final_run).  No admissible design, or none that reaches the
 * target, is recorded in sel_why. */
static int
flow_optimal(struct mrlg_flow *f, struct mrlg_impact_ws *ws, int land, char **cause)
{
	const struct mrlg_case *c = &f->c;
	char *why = NULL;

	if (mrlg_sweep_run(&f->sweep, c, &f->mat, f->Q_max, cause) != 0)
		return -1;
	f->done |= MRLG_FLOW_SWEEP;
	if (mrlg_sweep_select(&f->sweep, &f->sel_stages, &f->sel_wraps, &why) != 0 ||
	    mrlg_sizing_tune_gap(c, f->sel_stages, f->sel_wraps, f->Q_max, f->dP_target,
	    &f->sel_h, &why) != 0) {
		snprintf(f->sel_why, sizeof f->sel_why, "%s", why ? why : "no design");
		free(why);
		return 0;
	}
	f->sel_ok = 1;
	mrlg_design_eval(&f->selected, c, &f->mat, f->sel_stages, f->sel_wraps, f->sel_h,
	    f->Q_max);
	f->sel_valve = mrlg_geometry_valve(&f->selected.geo, c->mu);
	if (land && flow_impact(ws, f, &f->sel_valve, MRLG_WORST, c->tau_y_max, &f->final_run,
	    cause) != 0)
		return -1;
	f->done |= MRLG_FLOW_SELECTED;
	return 0;
}

/* Figure 11: a less severe impact at each level and at its best yield stress. */
static int
flow_soft(struct mrlg_flow *f, struct mrlg_impact_ws *ws, const struct mrlg_valve *v,
    enum mrlg_case_impact_kind kind, struct mrlg_flow_soft *out, struct flow_progress *p,
    char **cause)
{
	const struct mrlg_case *c = &f->c;
	struct mrlg_strut st;
	int i;

	mrlg_case_strut(c, v, &st);
	mrlg_case_impact(c, kind, 0.0, &out->ip);
	out->n = c->tau_levels.n;
	for (i = 0; i < out->n; i++) {
		out->tau[i] = c->tau_levels.v[i];
		if (flow_impact(ws, f, v, kind, out->tau[i], &out->level[i], cause) != 0)
			return -1;
	}
	/* 1 Pa is far below what a current driver can resolve. */
	if (mrlg_gaptune_best_tau(ws, &st, &out->ip, c->tau_y_max, 1.0, flow_progress_cb, p,
	    &out->best, cause) != 0)
		return -1;
	out->ip.tau_y = out->best.tau_y;
	out->best_current = mrlg_magnet_current_for(&f->valve.geo, &f->mat, out->best.tau_y);
	return flow_impact(ws, f, v, kind, out->best.tau_y, &out->best_run, cause);
}

/* The worst case with the case's valve at tau_y into res: a strut that
 * bottoms is a finding (*bottoms = 1, why in buf), any other failure of the
 * run (named what) fails the flow. */
static int
flow_landing(struct mrlg_impact_ws *ws, const struct mrlg_flow *f, double tau_y,
    const char *what, struct mrlg_impact_result *res, int *bottoms, char *buf, size_t size,
    char **cause)
{
	char *why = NULL;

	if (flow_impact(ws, f, &f->case_valve, MRLG_WORST, tau_y, res, &why) != 0) {
		if (!res->bottomed) {
			mrlg_error(cause, "%s: %s", what, why ? why : "failed");
			free(why);
			return -1;
		}
		*bottoms = 1;
		snprintf(buf, size, "%s", why ? why : "");
	}
	free(why);
	return 0;
}

/* The case's own valve: Table 2, the worst case, Figure 11, the fail-safe case. */
static int
flow_case_valve(struct mrlg_flow *f, struct mrlg_impact_ws *ws, struct flow_progress *p,
    char **cause)
{
	const struct mrlg_case *c = &f->c;
	const struct mrlg_valve *v = &f->case_valve;
	struct mrlg_strut st;

	mrlg_case_strut(c, v, &st);
	/* A valve that lets the worst case bottom is a bad design, judged as
	 * such (worst.stroke not met), not a review refused. */
	if (flow_landing(ws, f, c->tau_y_max, "worst case", &f->worst_run, &f->worst_bottoms,
	    f->worst_cause, sizeof f->worst_cause, cause) != 0)
		return -1;
	flow_progress(p, 0.55, 0.75);
	if (flow_soft(f, ws, v, MRLG_SOFT, &f->soft, p, cause) != 0)
		return -1;
	flow_progress(p, 0.75, 0.9);
	if (flow_soft(f, ws, v, MRLG_VSOFT, &f->vsoft, p, cause) != 0)
		return -1;
	/* Power lost: a strut that bottoms is a finding here, not a failure. */
	if (flow_landing(ws, f, 0.0, "fail-safe case", &f->failsafe_run, &f->failsafe_bottoms,
	    f->failsafe_cause, sizeof f->failsafe_cause, cause) != 0)
		return -1;
	flow_progress(p, 0.9, 0.92);
	if (mrlg_cert_run(&f->cert, c, &st, ws, &f->opts, cause) != 0)
		return -1;
	f->done |= MRLG_FLOW_IMPACTS;
	return 0;
}

/* What a design-only flow lands of the control study: only what the case's
 * strategy needs for its law, the passive strut's orifice (tuned from the
 * worst case's peak flow, as the full study tunes it); the plateau law and
 * constant yield stress need nothing of it. */
static int
flow_strategy(struct mrlg_flow *f, struct mrlg_impact_ws *ws, char **cause)
{
	const struct mrlg_case *c = &f->c;

	if (mrlg_control_strategy_parse(c->strategy) != MRLG_CONTROL_PASSIVE)
		return 0;
	if (flow_landing(ws, f, c->tau_y_max, "worst case", &f->worst_run, &f->worst_bottoms,
	    f->worst_cause, sizeof f->worst_cause, cause) != 0)
		return -1;
	return mrlg_control_study_orifice(&f->control, ws, c, &f->valve.geo, &f->worst_run,
	    cause);
}

/* [measurement]: the case's valve against the measured tests, and the fit. */
static int
flow_measured(struct mrlg_flow *f, const struct mrlg_flow_opts *opts, char **cause)
{
	const struct mrlg_case *c = &f->c;

	if (mrlg_case_item(c->meas_file, 0, NULL, 0) == 0)
		return 0;
	if ((f->val = calloc(1, sizeof *f->val)) == NULL)
		return mrlg_error(cause, "out of memory");
	if (mrlg_validate_run(f->val, c, &f->valve.geo, &f->mat, cause) != 0)
		return -1;
	if (opts == NULL || !opts->fit || mrlg_case_item(c->meas_fit, 0, NULL, 0) == 0)
		return 0;
	if ((f->fitval = calloc(1, sizeof *f->fitval)) == NULL ||
	    (f->fit = calloc(1, sizeof *f->fit)) == NULL)
		return mrlg_error(cause, "out of memory");
	if (mrlg_validate_run(f->fitval, c, &f->valve.geo, &f->mat, cause) != 0)
		return -1;
	return mrlg_fit_run(f->fit, f->fitval, c, cause);
}

/* Apply fn to every impact result the flow holds. */
static void
flow_each_result(struct mrlg_flow *f, void (*fn)(struct mrlg_impact_result *))
{
	struct mrlg_impact_result *one[] = {
		&f->prelim_run, &f->final_run, &f->worst_run, &f->failsafe_run,
		&f->soft.best_run, &f->vsoft.best_run,
	};
	size_t i;

	for (i = 0; i < sizeof one / sizeof one[0]; i++)
		fn(one[i]);
	for (i = 0; i < MRLG_LIST_MAX; i++) {
		fn(&f->soft.level[i]);
		fn(&f->vsoft.level[i]);
	}
}

int
mrlg_flow_run(struct mrlg_flow *f, const struct mrlg_case *c,
    const struct mrlg_flow_opts *opts, char **cause)
{
	struct flow_progress p = { opts, 0.0, 0.0 };
	struct mrlg_impact_ws *ws;
	const char *step = "";
	int design_only = opts != NULL && opts->design_only, rc = -1;

	memset(f, 0, sizeof *f);
	f->c = *c;
	flow_each_result(f, mrlg_impact_result_init);
	mrlg_cert_init(&f->cert);
	mrlg_case_impact_opts(c, opts != NULL && opts->series, &f->opts);
	if (mrlg_materials_load(&f->mat, c, cause) != 0)
		return -1;
	if ((ws = mrlg_impact_ws_new()) == NULL)
		return mrlg_error(cause, "out of memory");
	step = "preliminary design (steps A-E)";
	flow_progress(&p, 0.0, 0.5);
	if (flow_preliminary(f, ws, &p, opts ? opts->reuse : NULL, !design_only, cause) != 0)
		goto done;
	mrlg_design_eval(&f->valve, c, &f->mat, c->stages, c->wraps, c->h, f->Q_max);
	f->case_valve = mrlg_geometry_valve(&f->valve.geo, c->mu);
	f->done |= MRLG_FLOW_VALVE;
	step = "the case's valve";
	flow_progress(&p, 0.5, 0.55);
	if (!design_only && flow_case_valve(f, ws, &p, cause) != 0)
		goto done;
	step = "semi-active control";
	if (design_only) {
		if (flow_strategy(f, ws, cause) != 0)
			goto done;
	} else if (opts == NULL || !opts->no_control) {
		if (mrlg_control_study_run(&f->control, c, &f->valve.geo, &f->mat, &f->worst_run,
		    opts != NULL && opts->series, opts != NULL && opts->envelope,
		    opts != NULL ? opts->cancel : NULL, cause) != 0)
			goto done;
		f->done |= MRLG_FLOW_CONTROL;
	}
	step = "optimal design (steps F-I)";
	flow_progress(&p, 0.92, 1.0);
	if (flow_optimal(f, ws, !design_only, cause) != 0)
		goto done;
	if (design_only) {
		rc = 0;
		goto done;
	}
	step = "measured drop tests";
	if (flow_measured(f, opts, cause) != 0)
		goto done;
	step = "results";
	if (flow_finite(f, cause) != 0)
		goto done;
	f->n_req = mrlg_requirements_judge(f, f->req, MRLG_REQUIREMENTS_MAX);
	flow_progress(&p, 1.0, 1.0);
	rc = 0;
done:
	/* Say which step of which case failed. */
	if (rc != 0 && cause != NULL && *cause != NULL) {
		char *inner = *cause;

		*cause = NULL;
		mrlg_error(cause, "%s: %s: %s", c->file, step, inner);
		free(inner);
	}
	mrlg_impact_ws_free(ws);
	return rc;
}

void
mrlg_flow_free(struct mrlg_flow *f)
{
	mrlg_materials_free(&f->mat);
	mrlg_sweep_free(&f->sweep);
	flow_each_result(f, mrlg_impact_result_free);
	mrlg_control_study_free(&f->control);
	if (f->val != NULL)
		mrlg_validate_free(f->val);
	if (f->fitval != NULL)
		mrlg_validate_free(f->fitval);
	free(f->val);
	free(f->fitval);
	free(f->fit);
	f->val = f->fitval = NULL;
	f->fit = NULL;
	mrlg_cert_free(&f->cert);
}

/* What a --summary row is read from. */
enum flow_of {
	OF_FLOW,	/* the flow itself: get */
	OF_VALVE,	/* the case's valve: a design quantity */
	OF_SELECTED,	/* the sweep's chosen design */
	OF_WORST,	/* the case's valve, worst case: an impact metric */
	OF_FINAL,	/* the chosen design, worst case */
	OF_FAILSAFE,	/* the case's valve, worst case at zero field */
	OF_CONTROL,	/* the control study: get, when it ran */
	OF_ENVELOPE,	/* the landing envelope: get, when it ran and is a number */
};

/* Words before the label of a quantity of each kind of row. */
static const char *const flow_of_words[] = {
	"", "", "chosen design", "case valve, worst case", "final valve, worst case",
	"fail-safe (zero field) worst case", "", "landing envelope",
};

F(prelim_h, f->prelim.h)
F(prelim_Fs, f->prelim.Fs_max)
F(prelim_Q, f->prelim.Q_max)
F(prelim_dP, f->prelim.dP_Qmax)
F(prelim_s, f->prelim.s_max)
F(target_Q, f->Q_max)
F(target_dP, f->dP_target)
F(target_given, f->target_given)
F(soft_tau, f->soft.best.tau_y)
F(soft_I, f->soft.best_current)
F(soft_Fs, f->soft.best.Fs_max)
F(soft_Fs0, f->soft.best.Fs_zero)
F(soft_Fs1, f->soft.best.Fs_top)
F(vsoft_tau, f->vsoft.best.tau_y)
F(vsoft_I, f->vsoft.best_current)
F(vsoft_Fs, f->vsoft.best.Fs_max)
F(failsafe_bottoms, f->failsafe_bottoms)
F(re_worst, f->control.re_worst)
F(ctl_bound, f->control.bound)
F(ctl_pl_Fs, f->control.plateau_run.Fs_max)
F(ctl_pl_eta, f->control.plateau_run.eta)
F(ctl_pl_I, f->control.plateau_run.I_max)
F(ctl_pl_P, f->control.plateau_run.P_coil_max)
F(ctl_v6_Fs, f->control.volt_run.Fs_max)
F(ctl_c28_Fs, f->control.curr_run.Fs_max)
F(ctl_const_Fs, f->worst_run.Fs_max)
F(ctl_pas_Fs, f->control.passive_run.Fs_max)
F(ctl_pas_A, f->control.orifice.A)
F(ctl_failed, f->control.n_failed)

/* What strategy k (MRLG_CONTROL_NSTRATEGIES: the better MR one of each
 * point) did over the envelope. */
static struct mrlg_envelope_stats
flow_env(const struct mrlg_flow *f, int k)
{
	struct mrlg_envelope_stats s;

	mrlg_envelope_stats(&f->control.env, k, &s);
	return s;
}

double
mrlg_flow_coil_breakeven(const struct mrlg_flow *f)
{
	const struct mrlg_control_study *cs = &f->control;
	double F = f->worst_run.Fs_max;
	int i;

	for (i = 0; cs->have_envelope && i < MRLG_STUDY_N_L; i++) {
		if (!cs->L_ok[i])
			return NAN;
		if (cs->L_peak[i] >= F)
			return i == 0 ? cs->L_tau[0] : cs->L_tau[i - 1] + (F - cs->L_peak[i - 1]) *
			    (cs->L_tau[i] - cs->L_tau[i - 1]) / (cs->L_peak[i] - cs->L_peak[i - 1]);
	}
	return NAN;
}

#define ENV_BEST MRLG_CONTROL_NSTRATEGIES
F(env_breakeven, mrlg_flow_coil_breakeven(f))
F(env_points, (double)f->control.env.n_v * f->control.env.n_m)
F(env_compared, f->control.env.n_gain)
F(env_bottomed, f->control.env.n_bottomed)
F(env_gain_mean, flow_env(f, ENV_BEST).gain_mean)
F(env_gain_worst, flow_env(f, ENV_BEST).gain_worst)
F(env_worst_v, flow_env(f, ENV_BEST).n_gain ?
    f->control.env.vsink[flow_env(f, ENV_BEST).worst_v] : NAN)
F(env_worst_m, flow_env(f, ENV_BEST).n_gain ?
    f->control.env.mp[flow_env(f, ENV_BEST).worst_m] : NAN)
F(env_c_mean, flow_env(f, MRLG_CONTROL_CONSTANT).gain_mean)
F(env_c_worst, flow_env(f, MRLG_CONTROL_CONSTANT).gain_worst)
F(env_c_Fs, flow_env(f, MRLG_CONTROL_CONSTANT).Fs_max)
F(env_p_mean, flow_env(f, MRLG_CONTROL_PLATEAU).gain_mean)
F(env_p_worst, flow_env(f, MRLG_CONTROL_PLATEAU).gain_worst)
F(env_p_Fs, flow_env(f, MRLG_CONTROL_PLATEAU).Fs_max)
F(env_o_Fs, flow_env(f, MRLG_CONTROL_PASSIVE).Fs_max)

#define ROW(k, o) { .key = (k), .of = (o) }
#define FLOW(k, l, u, g) { .key = (k), .of = OF_FLOW, .label = (l), .unit = (u), .get = (g) }
#define CONTROL(k, l, u, g) { .key = (k), .of = OF_CONTROL, .label = (l), .unit = (u), .get = (g) }
#define ENVELOPE(k, l, u, g) { .key = (k), .of = OF_ENVELOPE, .label = (l), .unit = (u), .get = (g) }

/* Every --summary row in order.  A row of a design or an impact names its
 * quantity by the part of the key after the dot; a row of the flow itself
 * has its own label, unit and getter. */
static const struct flow_row {
	const char *key;
	enum flow_of of;
	const char *label, *unit;
	double (*get)(const struct mrlg_flow *);
} flow_rows[] = {
	ROW("valve.stages", OF_VALVE), ROW("valve.wraps", OF_VALVE), ROW("valve.gap", OF_VALVE),
	ROW("valve.l", OF_VALVE), ROW("valve.stage_length", OF_VALVE), ROW("valve.D", OF_VALVE),
	ROW("valve.ta", OF_VALVE), ROW("valve.tb", OF_VALVE), ROW("valve.wc", OF_VALVE),
	ROW("valve.hc", OF_VALVE), ROW("valve.d", OF_VALVE), ROW("valve.turns", OF_VALVE),
	ROW("valve.alpha", OF_VALVE), ROW("valve.Bs", OF_VALVE), ROW("valve.Hs", OF_VALVE),
	ROW("valve.current", OF_VALVE), ROW("valve.power", OF_VALVE),
	ROW("valve.resistance", OF_VALVE), ROW("valve.voltage_series", OF_VALVE),
	ROW("valve.voltage_parallel", OF_VALVE), ROW("valve.inductance", OF_VALVE),
	ROW("valve.time_constant", OF_VALVE), ROW("valve.q_max", OF_VALVE),
	ROW("valve.dp_max", OF_VALVE), ROW("valve.dp0", OF_VALVE),
	ROW("valve.control_ratio", OF_VALVE), ROW("valve.reynolds", OF_VALVE),
	FLOW("prelim.gap", "preliminary gap of least worst-case peak force", "m", flow_prelim_h),
	FLOW("prelim.peak_force", "preliminary worst-case peak strut force", "N", flow_prelim_Fs),
	FLOW("prelim.q_max", "preliminary peak valve flow Q_max", "m3/s", flow_prelim_Q),
	FLOW("prelim.dp_at_q_max", "preliminary valve drop at Q_max", "Pa", flow_prelim_dP),
	FLOW("prelim.max_stroke", "preliminary maximum stroke", "m", flow_prelim_s),
	FLOW("target.q_max", "design flow Q_max of steps F-I", "m3/s", flow_target_Q),
	FLOW("target.dp_max", "design pressure drop at Q_max", "Pa", flow_target_dP),
	ROW("sizing.stages", OF_SELECTED), ROW("sizing.wraps", OF_SELECTED),
	ROW("sizing.gap", OF_SELECTED), ROW("sizing.current", OF_SELECTED),
	ROW("sizing.control_ratio", OF_SELECTED), ROW("sizing.dp_max", OF_SELECTED),
	FLOW("target.given", "1: target from the case, 0: from the preliminary", "1",
	  flow_target_given),
	ROW("final.peak_force", OF_FINAL), ROW("final.max_stroke", OF_FINAL),
	ROW("final.efficiency", OF_FINAL), ROW("final.q_max", OF_FINAL),
	ROW("final.dp_at_q_max", OF_FINAL),
	ROW("worst.peak_force", OF_WORST), ROW("worst.peak_force_time", OF_WORST),
	ROW("worst.peak_tyre_force", OF_WORST), ROW("worst.max_stroke", OF_WORST),
	ROW("worst.peak_decel", OF_WORST), ROW("worst.q_max", OF_WORST),
	ROW("worst.dp_at_q_max", OF_WORST), ROW("worst.breakout_time", OF_WORST),
	ROW("worst.efficiency", OF_WORST), ROW("worst.energy_absorbed", OF_WORST),
	ROW("worst.energy_dissipated", OF_WORST),
	FLOW("soft.best_yield_stress", "soft impact: best constant yield stress", "Pa", flow_soft_tau),
	FLOW("soft.best_current", "soft impact: current for it", "A", flow_soft_I),
	FLOW("soft.best_peak_force", "soft impact: peak force at it", "N", flow_soft_Fs),
	FLOW("soft.peak_force_zero_field", "soft impact: peak force at zero field", "N", flow_soft_Fs0),
	FLOW("soft.peak_force_max_field", "soft impact: peak force at tau_y_max", "N", flow_soft_Fs1),
	FLOW("vsoft.best_yield_stress", "very soft impact: best constant yield stress", "Pa", flow_vsoft_tau),
	FLOW("vsoft.best_current", "very soft impact: current for it", "A", flow_vsoft_I),
	FLOW("vsoft.best_peak_force", "very soft impact: peak force at it", "N", flow_vsoft_Fs),
	ROW("failsafe.peak_force", OF_FAILSAFE), ROW("failsafe.max_stroke", OF_FAILSAFE),
	FLOW("failsafe.bottoms", "fail-safe worst case: 1 if the strut bottoms", "1",
	  flow_failsafe_bottoms),
	CONTROL("worst.reynolds_max", "case valve, worst case: peak Reynolds number of the gap flow", "1", flow_re_worst),
	CONTROL("control.bound", "ideal bound: least peak strut force that stops the worst case", "N", flow_ctl_bound),
	CONTROL("control.plateau.peak_force", "plateau law, worst case: peak strut force", "N", flow_ctl_pl_Fs),
	CONTROL("control.plateau.efficiency", "plateau law, worst case: shock-strut efficiency", "1", flow_ctl_pl_eta),
	CONTROL("control.plateau.peak_current", "plateau law, worst case: peak coil current", "A", flow_ctl_pl_I),
	CONTROL("control.plateau.coil_power", "plateau law, worst case: peak coil power", "W", flow_ctl_pl_P),
	CONTROL("control.voltage_6v3.peak_force", "plateau law, 6.3 V voltage drive: peak strut force", "N", flow_ctl_v6_Fs),
	CONTROL("control.current_28v.peak_force", "plateau law, 28 V current driver: peak strut force", "N", flow_ctl_c28_Fs),
	CONTROL("control.constant.peak_force", "constant tau_y,max, worst case: peak strut force", "N", flow_ctl_const_Fs),
	CONTROL("control.passive.peak_force", "passive orifice strut, worst case: peak strut force", "N", flow_ctl_pas_Fs),
	CONTROL("control.passive.orifice_area", "passive strut: orifice area of least worst-case peak force", "m2", flow_ctl_pas_A),
	CONTROL("control.runs_failed", "control study: worst-case runs that failed", "1", flow_ctl_failed),
	ENVELOPE("envelope.points", "points of the envelope grid (sink speed x drop mass)", "1", flow_env_points),
	ENVELOPE("envelope.points_compared", "points where every strategy ran to the end of the stroke", "1", flow_env_compared),
	ENVELOPE("envelope.runs_bottomed", "envelope runs (points x strategies) that bottomed the strut", "1", flow_env_bottomed),
	ENVELOPE("envelope.gain_mean", "mean over the envelope of the better MR strategy's peak force saved over the passive strut", "%", flow_env_gain_mean),
	ENVELOPE("envelope.gain_worst", "least over the envelope of the better MR strategy's peak force saved over the passive strut", "%", flow_env_gain_worst),
	ENVELOPE("envelope.gain_worst_sink_speed", "sink speed of the envelope point of least gain", "m/s", flow_env_worst_v),
	ENVELOPE("envelope.gain_worst_drop_mass", "drop mass of the envelope point of least gain", "kg", flow_env_worst_m),
	ENVELOPE("envelope.constant.gain_mean", "constant best tau_y: mean gain over the passive strut over the envelope", "%", flow_env_c_mean),
	ENVELOPE("envelope.constant.gain_worst", "constant best tau_y: least gain over the passive strut over the envelope", "%", flow_env_c_worst),
	ENVELOPE("envelope.constant.peak_force_max", "constant best tau_y: largest peak strut force over the envelope", "N", flow_env_c_Fs),
	ENVELOPE("envelope.plateau.gain_mean", "plateau law: mean gain over the passive strut over the envelope", "%", flow_env_p_mean),
	ENVELOPE("envelope.plateau.gain_worst", "plateau law: least gain over the passive strut over the envelope", "%", flow_env_p_worst),
	ENVELOPE("envelope.plateau.peak_force_max", "plateau law: largest peak strut force over the envelope", "N", flow_env_p_Fs),
	ENVELOPE("envelope.coil_breakeven_time_constant", "coil-speed study: coil time constant at which the plateau law's worst-case peak force reaches the constant strategy's", "s", flow_env_breakeven),
	ENVELOPE("envelope.passive.peak_force_max", "passive orifice strut: largest peak strut force over the envelope", "N", flow_env_o_Fs),
};

/* Row r of f as a named quantity; 0 if f has no such result (no chosen design). */
static int
flow_row_get(const struct mrlg_flow *f, const struct flow_row *r, struct mrlg_quantity *out)
{
	const char *sub = strchr(r->key, '.') + 1;
	const void *obj = NULL;
	const struct mrlg_qty *t;
	size_t n;

	memset(out, 0, sizeof *out);
	out->key = r->key;
	out->of = flow_of_words[r->of];
	if (r->of == OF_CONTROL && !(f->done & MRLG_FLOW_CONTROL))
		return 0;
	if (r->of == OF_ENVELOPE && (!(f->done & MRLG_FLOW_CONTROL) ||
	    !f->control.have_envelope || isnan(r->get(f))))
		return 0;
	if (r->of == OF_FLOW || r->of == OF_CONTROL || r->of == OF_ENVELOPE) {
		out->value = r->get(f);
		out->unit = r->unit;
		out->label = r->label;
		return 1;
	}
	/* Without an admissible design there is no choice to report. */
	if ((r->of == OF_SELECTED || r->of == OF_FINAL) && !f->sel_ok)
		return 0;
	switch (r->of) {
	case OF_VALVE:
		obj = &f->valve;
		break;
	case OF_SELECTED:
		obj = &f->selected;
		break;
	case OF_WORST:
		obj = &f->worst_run;
		break;
	case OF_FINAL:
		obj = &f->final_run;
		break;
	default:
		obj = &f->failsafe_run;
		break;
	}
	if (r->of == OF_VALVE || r->of == OF_SELECTED)
		t = mrlg_qty_design(&n);
	else
		t = mrlg_qty_impact(&n);
	out->q = mrlg_qty_find(t, n, sub);
	out->value = mrlg_qty_si(out->q, obj);
	out->unit = out->q->unit;
	out->label = out->q->label;
	return 1;
}

size_t
mrlg_flow_quantities(const struct mrlg_flow *f, struct mrlg_quantity *out, size_t max)
{
	struct mrlg_quantity one;
	size_t i, n = 0;

	for (i = 0; i < sizeof flow_rows / sizeof flow_rows[0]; i++) {
		if (!flow_row_get(f, &flow_rows[i], &one))
			continue;
		if (n < max)
			out[n] = one;
		n++;
	}
	n += mrlg_cert_quantities(&f->cert, n < max ? out + n : NULL, n < max ? max - n : 0);
	if (f->val != NULL)
		n += mrlg_validate_quantities(f->val, n < max ? out + n : NULL, n < max ? max - n : 0);
	if (f->fit != NULL)
		n += mrlg_fit_quantities(f->fit, n < max ? out + n : NULL, n < max ? max - n : 0);
	return n;
}

void
mrlg_flow_limits(const struct mrlg_flow *f, struct mrlg_limits *lim)
{
	lim->Bs_max = f->c.Bs_max;
	lim->I_rating = f->c.I_rating;
	lim->I_short = f->c.I_short;
	lim->Re_max = f->c.Re_max;
	lim->dP_target = f->dP_target;
}

/* Placeholders of the case that the flow fills in. */
static int
input_stroke_left(const struct mrlg_flow *f)
{
	return f->c.stroke == 0;
}

static double
input_stroke(const struct mrlg_flow *f)
{
	struct mrlg_strut st;

	mrlg_case_strut(&f->c, &f->case_valve, &st);
	return mrlg_strut_stroke_limit(&st);
}

static int
input_target_left(const struct mrlg_flow *f)
{
	return !f->target_given;
}

static int
input_soft_left(const struct mrlg_flow *f)
{
	return f->c.soft.L < 0;
}

static int
input_vsoft_left(const struct mrlg_flow *f)
{
	return f->c.vsoft.L < 0;
}

F(input_lift, f->c.L)

static const struct {
	const char *key, *from;
	int (*left)(const struct mrlg_flow *);
	double (*used)(const struct mrlg_flow *);
} flow_inputs[] = {
	{ "strut.stroke", "the gas and chamber-2 volumes", input_stroke_left, input_stroke },
	{ "sizing.Q_max", "the preliminary impact", input_target_left, flow_target_Q },
	{ "sizing.dP_target", "the preliminary impact", input_target_left, flow_target_dP },
	{ "soft.L", "impact.L", input_soft_left, flow_input_lift },
	{ "vsoft.L", "impact.L", input_vsoft_left, flow_input_lift },
};

int
mrlg_flow_input_used(const struct mrlg_flow *f, const struct mrlg_key *k, double *si,
    const char **from)
{
	char dotted[64];
	size_t i;

	snprintf(dotted, sizeof dotted, "%s.%s", k->section, k->name);
	for (i = 0; i < sizeof flow_inputs / sizeof flow_inputs[0]; i++) {
		if (strcmp(flow_inputs[i].key, dotted) != 0 || !(f->done & MRLG_FLOW_PRELIM) ||
		    !flow_inputs[i].left(f))
			continue;
		*si = flow_inputs[i].used(f);
		*from = flow_inputs[i].from;
		return 1;
	}
	return 0;
}
