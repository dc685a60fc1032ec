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

/* Every result must be a finite number: values the schema allows can still
 * overflow together (a resistivity of 1e300 ohm m gives an infinite power). */
static int
flow_finite(const struct mrlg_flow *f, char **cause)
{
	struct mrlg_quantity q[FLOW_MAX_QUANTITIES];
	size_t n = mrlg_flow_quantities(f, q, FLOW_MAX_QUANTITIES), i;

	for (i = 0; i < n && i < FLOW_MAX_QUANTITIES; i++)
		if (!isfinite(q[i].value))
			return mrlg_error(cause, "%s (%s) is out of range: the case's values "
			    "are too extreme for it", q[i].key, q[i].label);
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

/* Steps A-E: the preliminary gap and the (ΔPmax, Qmax) target. */
static int
flow_preliminary(struct mrlg_flow *f, struct mrlg_impact_ws *ws, struct flow_progress *p,
    const struct mrlg_flow *reuse, char **cause)
{
	const struct mrlg_case *c = &f->c;
	struct mrlg_gaptune_spec spec;
	struct mrlg_impact_params ip;
	struct mrlg_strut st;

	mrlg_strut_valve_set(&f->prelim_valve, c->l, c->d_pre, c->alpha_pre, c->h_min, c->mu);
	mrlg_case_strut(c, &f->prelim_valve, &st);
	mrlg_case_impact(c, MRLG_WORST, c->tau_y_max, &ip);
	mrlg_case_gaptune_spec(c, &spec);
	if (reuse != NULL && reuse->prelim.h > 0)
		f->prelim = reuse->prelim;
	else if (mrlg_gaptune_run(ws, &st, &ip, &spec, flow_progress_cb, p, &f->prelim, cause) != 0)
		return -1;
	f->prelim_valve.h = f->prelim.h;
	if (flow_impact(ws, f, &f->prelim_valve, MRLG_WORST, c->tau_y_max, &f->prelim_run,
	    cause) != 0)
		return -1;
	f->target_given = c->Q_max > 0;
	f->Q_max = f->target_given ? c->Q_max : f->prelim.Q_max;
	f->dP_target = f->target_given ? c->dP_target : f->prelim.dP_Qmax;
	if (!(f->Q_max > 0))
		return flow_no_flow(&st, &ip, cause);
	return 0;
}

/* Steps F-I: sweep, choose, tune the gap, repeat the worst case.  No
 * admissible design, or none that reaches the target, is recorded in sel_why. */
static int
flow_optimal(struct mrlg_flow *f, struct mrlg_impact_ws *ws, char **cause)
{
	const struct mrlg_case *c = &f->c;
	struct mrlg_valve v;
	char *why = NULL;

	if (mrlg_sweep_run(&f->sweep, c, &f->mat, f->Q_max, cause) != 0)
		return -1;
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
	v = mrlg_geometry_valve(&f->selected.geo, c->mu);
	return flow_impact(ws, f, &v, MRLG_WORST, c->tau_y_max, &f->final_run, cause);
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

/* The case's own valve: Table 2, the worst case, Figure 11, the fail-safe case. */
static int
flow_case_valve(struct mrlg_flow *f, struct mrlg_impact_ws *ws, struct flow_progress *p,
    char **cause)
{
	const struct mrlg_case *c = &f->c;
	struct mrlg_valve v;
	struct mrlg_strut st;
	char *why = NULL;

	v = mrlg_geometry_valve(&f->valve.geo, c->mu);
	mrlg_case_strut(c, &v, &st);
	if (flow_impact(ws, f, &v, MRLG_WORST, c->tau_y_max, &f->worst_run, cause) != 0)
		return -1;
	flow_progress(p, 0.55, 0.75);
	if (flow_soft(f, ws, &v, MRLG_SOFT, &f->soft, p, cause) != 0)
		return -1;
	flow_progress(p, 0.75, 0.9);
	if (flow_soft(f, ws, &v, MRLG_VSOFT, &f->vsoft, p, cause) != 0)
		return -1;
	/* Power lost: a strut that bottoms is a finding here, not a failure. */
	if (flow_impact(ws, f, &v, MRLG_WORST, 0.0, &f->failsafe_run, &why) != 0) {
		if (!f->failsafe_run.bottomed) {
			mrlg_error(cause, "fail-safe case: %s", why ? why : "failed");
			free(why);
			return -1;
		}
		f->failsafe_bottoms = 1;
		snprintf(f->failsafe_cause, sizeof f->failsafe_cause, "%s", why ? why : "");
	}
	free(why);
	flow_progress(p, 0.9, 0.92);
	if (mrlg_cert_run(&f->cert, c, &st, ws, &f->opts, cause) != 0)
		return -1;
	return 0;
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
	int rc = -1;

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
	if (flow_preliminary(f, ws, &p, opts ? opts->reuse : NULL, cause) != 0)
		goto done;
	mrlg_design_eval(&f->valve, c, &f->mat, c->stages, c->wraps, c->h, f->Q_max);
	step = "the case's valve";
	flow_progress(&p, 0.5, 0.55);
	if (flow_case_valve(f, ws, &p, cause) != 0)
		goto done;
	step = "semi-active control";
	if (mrlg_control_study_run(&f->control, c, &f->valve.geo, &f->mat, &f->worst_run,
	    opts != NULL && opts->series, opts != NULL && opts->envelope, cause) != 0)
		goto done;
	step = "optimal design (steps F-I)";
	flow_progress(&p, 0.92, 1.0);
	if (flow_optimal(f, ws, cause) != 0)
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
	mrlg_cert_free(&f->cert);
}

/* The drop cases of [certification], after the n results out already holds. */
static size_t
flow_cert_quantities(const struct mrlg_cert *ct, struct mrlg_quantity *out, size_t n,
    size_t max)
{
	const struct mrlg_cert_case *l = mrlg_cert_find(ct, MRLG_CERT_LIMIT, 0);
	const struct mrlg_cert_case *r = mrlg_cert_find(ct, MRLG_CERT_RESERVE, 0);
	const struct mrlg_cert_case *t = mrlg_cert_find(ct, MRLG_CERT_TAKEOFF, 0);
	const struct mrlg_cert_case *fl = mrlg_cert_find(ct, MRLG_CERT_LIMIT, 1);
	const struct mrlg_cert_case *fr = mrlg_cert_find(ct, MRLG_CERT_RESERVE, 1);
	size_t i;

	if (ct->basis == MRLG_CERT_NONE)
		return n;
	{
		const struct mrlg_quantity all[] = {
			{ "cert.wing_loading", ct->wing_loading, "Pa", "wing loading W g / S" },
			{ "cert.limit.drop_height", l->h, "m", "limit drop: drop height h" },
			{ "cert.limit.sink_speed", l->vsink, "m/s", "limit drop: sink speed" },
			{ "cert.limit.lift_ratio", l->L, "1", "limit drop: lift / weight L" },
			{ "cert.limit.effective_mass", l->We, "kg", "limit drop: effective drop-rig mass We" },
			{ "cert.limit.travel", l->d, "m", "limit drop: tyre deflection plus axle travel d" },
			{ "cert.limit.peak_force", l->res.Fs_max, "N", "limit drop: peak strut force" },
			{ "cert.limit.peak_tyre_force", l->res.Ft_max, "N", "limit drop: peak tyre force" },
			{ "cert.limit.ground_factor", l->n_gr, "1", "limit drop: ground-reaction factor n_gr" },
			{ "cert.limit.load_factor", l->n, "1", "limit drop: inertia load factor n" },
			{ "cert.limit.max_stroke", l->res.s_max, "m", "limit drop: maximum stroke" },
			{ "cert.limit.stroke_margin", l->margin, "1", "limit drop: usable stroke left" },
			{ "cert.limit.efficiency", l->res.eta, "1", "limit drop: shock-absorber efficiency" },
			{ "cert.limit.energy_absorbed", l->res.E_absorbed, "J", "limit drop: work of Fs, compression" },
			{ "cert.reserve.drop_height", r->h, "m", "reserve drop: drop height" },
			{ "cert.reserve.sink_speed", r->vsink, "m/s", "reserve drop: sink speed" },
			{ "cert.reserve.effective_mass", r->We, "kg", "reserve drop: effective drop-rig mass We" },
			{ "cert.reserve.peak_force", r->res.Fs_max, "N", "reserve drop: peak strut force" },
			{ "cert.reserve.load_factor", r->n, "1", "reserve drop: inertia load factor n" },
			{ "cert.reserve.max_stroke", r->res.s_max, "m", "reserve drop: maximum stroke" },
			{ "cert.reserve.bottoms", r->bottoms, "1", "reserve drop: 1 if the strut bottoms" },
			{ "cert.failsafe.limit.peak_force", fl->res.Fs_max, "N", "fail-safe limit drop: peak strut force" },
			{ "cert.failsafe.limit.load_factor", fl->n, "1", "fail-safe limit drop: inertia load factor n" },
			{ "cert.failsafe.limit.bottoms", fl->bottoms, "1", "fail-safe limit drop: 1 if the strut bottoms" },
			{ "cert.failsafe.reserve.peak_force", fr->res.Fs_max, "N", "fail-safe reserve drop: peak strut force" },
			{ "cert.failsafe.reserve.bottoms", fr->bottoms, "1", "fail-safe reserve drop: 1 if the strut bottoms" },
		};

		for (i = 0; i < sizeof all / sizeof all[0]; i++, n++)
			if (n < max)
				out[n] = all[i];
	}
	if (ct->basis == MRLG_CERT_FAR23) {
		if (n < max)
			out[n] = (struct mrlg_quantity){ "cert.design_sink_speed", ct->v_design,
			    "m/s", "23.473(d) design sink speed 4.4 (W/S)^(1/4) ft/s" };
		n++;
	}
	if (t != NULL) {
		const struct mrlg_cert_case *ft = mrlg_cert_find(ct, MRLG_CERT_TAKEOFF, 1);
		const struct mrlg_quantity all[] = {
			{ "cert.takeoff.sink_speed", t->vsink, "m/s", "take-off drop: sink speed" },
			{ "cert.takeoff.effective_mass", t->We, "kg", "take-off drop: effective drop-rig mass We" },
			{ "cert.takeoff.peak_force", t->res.Fs_max, "N", "take-off drop: peak strut force" },
			{ "cert.takeoff.load_factor", t->n, "1", "take-off drop: inertia load factor n" },
			{ "cert.takeoff.max_stroke", t->res.s_max, "m", "take-off drop: maximum stroke" },
			{ "cert.failsafe.takeoff.bottoms", ft->bottoms, "1", "fail-safe take-off drop: 1 if the strut bottoms" },
		};

		for (i = 0; i < sizeof all / sizeof all[0]; i++, n++)
			if (n < max)
				out[n] = all[i];
	}
	return n;
}

size_t
mrlg_flow_quantities(const struct mrlg_flow *f, struct mrlg_quantity *out, size_t max)
{
	const struct mrlg_design *v = &f->valve, *s = &f->selected;
	const struct mrlg_impact_result *w = &f->worst_run;
	const struct mrlg_control_study *cs = &f->control;
	const struct mrlg_quantity all[] = {
		{ "valve.stages", v->geo.stages, "1", "stage number" },
		{ "valve.wraps", v->geo.wraps, "1", "coil wraps" },
		{ "valve.gap", v->geo.h, "m", "valve gap height" },
		{ "valve.l", v->geo.l, "m", "total valve length" },
		{ "valve.stage_length", v->geo.stage_l, "m", "length of one stage" },
		{ "valve.D", v->geo.D, "m", "valve diameter" },
		{ "valve.ta", v->geo.ta, "m", "bobbin core radius" },
		{ "valve.tb", v->geo.tb, "m", "flange height" },
		{ "valve.wc", v->geo.wc, "m", "coil width" },
		{ "valve.hc", v->geo.hc, "m", "coil height" },
		{ "valve.d", v->geo.d, "m", "mean valve diameter" },
		{ "valve.turns", v->geo.turns, "1", "turns per stage" },
		{ "valve.alpha", v->geo.alpha, "1", "dimensionless valve length" },
		{ "valve.Bs", v->mag.Bs, "T", "flux density in the steel at tau_y_max" },
		{ "valve.Hs", v->mag.Hs, "A/m", "field strength in the steel" },
		{ "valve.current", v->mag.current, "A", "current to achieve tau_y_max" },
		{ "valve.power", v->mag.power, "W", "power to achieve tau_y_max" },
		{ "valve.resistance", v->mag.R_stage * v->geo.stages, "ohm", "coil resistance, stages in series" },
		{ "valve.voltage_series", v->mag.v_series, "V", "supply voltage, stages in series" },
		{ "valve.voltage_parallel", v->mag.v_parallel, "V", "supply voltage, stages in parallel" },
		{ "valve.inductance", v->mag.L_stage * v->geo.stages, "H", "inductance, stages in series" },
		{ "valve.time_constant", v->mag.tau, "s", "time constant (constant voltage)" },
		{ "valve.q_max", v->Q, "m3/s", "flow of the indicators" },
		{ "valve.dp_max", v->dp_max, "Pa", "pressure drop at Q_max and tau_y_max" },
		{ "valve.dp0", v->dp0, "Pa", "pressure drop at Q_max and zero field" },
		{ "valve.control_ratio", v->control_ratio, "1", "control ratio (Eq. 7)" },
		{ "valve.reynolds", v->reynolds, "1", "Reynolds number (Eq. 8)" },
		{ "prelim.gap", f->prelim.h, "m", "preliminary gap of least worst-case peak force" },
		{ "prelim.peak_force", f->prelim.Fs_max, "N", "preliminary worst-case peak strut force" },
		{ "prelim.q_max", f->prelim.Q_max, "m3/s", "preliminary peak valve flow Q_max" },
		{ "prelim.dp_at_q_max", f->prelim.dP_Qmax, "Pa", "preliminary valve drop at Q_max" },
		{ "prelim.max_stroke", f->prelim.s_max, "m", "preliminary maximum stroke" },
		{ "target.q_max", f->Q_max, "m3/s", "design flow Q_max of steps F-I" },
		{ "target.dp_max", f->dP_target, "Pa", "design pressure drop at Q_max" },
		{ "sizing.stages", s->geo.stages, "1", "chosen stage number" },
		{ "sizing.wraps", s->geo.wraps, "1", "chosen wraps" },
		{ "sizing.gap", s->geo.h, "m", "gap tuned to the target" },
		{ "sizing.current", s->mag.current, "A", "current of the chosen design" },
		{ "sizing.control_ratio", s->control_ratio, "1", "control ratio of the chosen design" },
		{ "sizing.dp_max", s->dp_max, "Pa", "pressure drop of the chosen design at Q_max" },
		{ "target.given", f->target_given, "1", "1: target from the case, 0: from the preliminary" },
		{ "final.peak_force", f->final_run.Fs_max, "N", "final valve: worst-case peak strut force" },
		{ "final.max_stroke", f->final_run.s_max, "m", "final valve: maximum stroke" },
		{ "final.efficiency", f->final_run.eta, "1", "final valve: shock-strut efficiency" },
		{ "final.q_max", f->final_run.Q_max, "m3/s", "final valve: peak valve flow" },
		{ "final.dp_at_q_max", f->final_run.dP_Qmax, "Pa", "final valve: drop at peak flow" },
		{ "worst.peak_force", w->Fs_max, "N", "case valve, worst case: peak strut force" },
		{ "worst.peak_force_time", w->t_Fs_max, "s", "case valve, worst case: time of the peak force" },
		{ "worst.peak_tyre_force", w->Ft_max, "N", "case valve, worst case: peak tyre force" },
		{ "worst.max_stroke", w->s_max, "m", "case valve, worst case: maximum stroke" },
		{ "worst.peak_decel", w->decel_max, "1", "case valve, worst case: peak deceleration, g" },
		{ "worst.q_max", w->Q_max, "m3/s", "case valve, worst case: peak valve flow" },
		{ "worst.dp_at_q_max", w->dP_Qmax, "Pa", "case valve, worst case: drop at peak flow" },
		{ "worst.breakout_time", w->td, "s", "case valve, worst case: break-out time td" },
		{ "worst.efficiency", w->eta, "1", "case valve, worst case: shock-strut efficiency" },
		{ "worst.energy_absorbed", w->E_absorbed, "J", "case valve, worst case: work of Fs, compression" },
		{ "worst.energy_dissipated", w->E_dissipated, "J", "case valve, worst case: valve dissipation" },
		{ "soft.best_yield_stress", f->soft.best.tau_y, "Pa", "soft impact: best constant yield stress" },
		{ "soft.best_current", f->soft.best_current, "A", "soft impact: current for it" },
		{ "soft.best_peak_force", f->soft.best.Fs_max, "N", "soft impact: peak force at it" },
		{ "soft.peak_force_zero_field", f->soft.best.Fs_zero, "N", "soft impact: peak force at zero field" },
		{ "soft.peak_force_max_field", f->soft.best.Fs_top, "N", "soft impact: peak force at tau_y_max" },
		{ "vsoft.best_yield_stress", f->vsoft.best.tau_y, "Pa", "very soft impact: best constant yield stress" },
		{ "vsoft.best_current", f->vsoft.best_current, "A", "very soft impact: current for it" },
		{ "vsoft.best_peak_force", f->vsoft.best.Fs_max, "N", "very soft impact: peak force at it" },
		{ "failsafe.peak_force", f->failsafe_run.Fs_max, "N", "fail-safe (zero field) worst case: peak strut force" },
		{ "failsafe.max_stroke", f->failsafe_run.s_max, "m", "fail-safe worst case: maximum stroke" },
		{ "failsafe.bottoms", f->failsafe_bottoms, "1", "fail-safe worst case: 1 if the strut bottoms" },
		{ "worst.reynolds_max", cs->re_worst, "1", "case valve, worst case: peak Reynolds number of the gap flow" },
		{ "control.bound", cs->bound, "N", "ideal bound: least peak strut force that stops the worst case" },
		{ "control.bound_stroke", cs->bound_stroke, "m", "stroke of the ideal bound" },
		{ "control.plateau.peak_force", cs->plateau_run.Fs_max, "N", "plateau law, worst case: peak strut force" },
		{ "control.plateau.efficiency", cs->plateau_run.eta, "1", "plateau law, worst case: shock-strut efficiency" },
		{ "control.plateau.peak_current", cs->plateau_run.I_max, "A", "plateau law, worst case: peak coil current" },
		{ "control.plateau.coil_power", cs->plateau_run.P_coil_max, "W", "plateau law, worst case: peak coil power" },
		{ "control.plateau.max_stroke", cs->plateau_run.s_max, "m", "plateau law, worst case: maximum stroke" },
		{ "control.plateau.bottoms", cs->plateau_run.bottomed, "1", "plateau law, worst case: 1 if the strut bottoms" },
		{ "control.runs_failed", cs->n_failed, "1", "control study: worst-case runs that failed (bottomed or chattered)" },
		{ "control.voltage_6v3.peak_force", cs->volt_run.Fs_max, "N", "plateau law, 6.3 V voltage drive: peak strut force" },
		{ "control.current_28v.peak_force", cs->curr_run.Fs_max, "N", "plateau law, 28 V current driver: peak strut force" },
		{ "control.constant.peak_force", w->Fs_max, "N", "constant tau_y,max, worst case: peak strut force" },
		{ "control.constant.efficiency", w->eta, "1", "constant tau_y,max, worst case: efficiency" },
		{ "control.passive.peak_force", cs->passive_run.Fs_max, "N", "passive orifice strut, worst case: peak strut force" },
		{ "control.passive.efficiency", cs->passive_run.eta, "1", "passive orifice strut, worst case: efficiency" },
		{ "control.passive.orifice_area", cs->orifice.A, "m2", "passive strut: orifice area of least worst-case peak force" },
		{ "control.passive.bottoms", cs->passive_run.bottomed, "1", "passive strut, worst case: 1 if the strut bottoms" },
		{ "envelope.gain_mean", cs->env.gain_mean, "1", "envelope: mean gain of the best MR strategy over passive, percent" },
		{ "envelope.gain_worst", cs->env.gain_worst, "1", "envelope: least gain of the best MR strategy over passive, percent" },
		{ "envelope.points", cs->env.n_v * cs->env.n_m, "1", "envelope: landings in the grid" },
		{ "envelope.points_compared", cs->env.n_gain, "1", "envelope: landings where no strategy bottoms" },
		{ "envelope.bottomed", cs->env.n_bottomed, "1", "envelope: runs that bottom the strut" },
	};
	size_t i, n = 0;

	for (i = 0; i < sizeof all / sizeof all[0]; i++) {
		/* Without an admissible design there is no choice to report. */
		if (!f->sel_ok && (strncmp(all[i].key, "sizing.", 7) == 0 ||
		    strncmp(all[i].key, "final.", 6) == 0))
			continue;
		/* The envelope is landed only when asked for (flow opts). */
		if (!cs->have_envelope && strncmp(all[i].key, "envelope.", 9) == 0)
			continue;
		if (n < max)
			out[n] = all[i];
		n++;
	}
	return flow_cert_quantities(&f->cert, out, n, max);
}
