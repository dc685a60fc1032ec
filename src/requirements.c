/* requirements.c - what a reviewer judges, in the order of §4, then the
 * drop cases of the certification basis, then the checks of the
 * computation.  Every verdict of the review is decided here. */
#include <config.h>

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "design.h"
#include "requirements.h"

/* In the reserve energy drop the rules ask only that the gear not fail:
 * loads up to the ultimate, 1.5 times the limit (23.303, 25.303), are a
 * conditional verdict, not a failure. */
#define ULTIMATE_FACTOR 1.5

/* The requirements being filled. */
struct judge {
	struct mrlg_requirement *out;
	size_t n, max;
	struct mrlg_requirement spare;	/* written to when out is full */
};

static struct mrlg_requirement * __attribute__((format(printf, 4, 5)))
add(struct judge *j, const char *id, enum mrlg_req_kind kind, const char *fmt, ...)
{
	struct mrlg_requirement *r = j->n < j->max ? &j->out[j->n] : &j->spare;
	va_list ap;

	j->n++;
	memset(r, 0, sizeof *r);
	r->id = id;
	r->kind = kind;
	r->unit = "1";
	r->sense = "";
	r->cert_case = -1;
	va_start(ap, fmt);
	vsnprintf(r->statement, sizeof r->statement, fmt, ap);
	va_end(ap);
	return r;
}

static void __attribute__((format(printf, 2, 3)))
detail(struct mrlg_requirement *r, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(r->detail, sizeof r->detail, fmt, ap);
	va_end(ap);
}

/* value must be below (upper = 1, sense "<" or "≤") or above limit. */
static void
bound(struct mrlg_requirement *r, double value, double limit, const char *unit,
    const char *sense, int upper)
{
	r->has_value = 1;
	r->value = value;
	r->limit = limit;
	r->unit = unit;
	r->sense = sense;
	r->margin = upper ? limit - value : value - limit;
	if (r->verdict == MRLG_MET)
		r->verdict = r->margin > 0 || (r->margin == 0 && strcmp(sense, "<") != 0) ?
		    MRLG_MET : MRLG_NOT_MET;
}

/* The valve of Table 2: envelope, saturation, current, Reynolds, ΔPmax. */
static int
judge_valve(struct judge *j, const struct mrlg_flow *f)
{
	const struct mrlg_design *v = &f->valve;
	const struct mrlg_case *c = &f->c;
	struct mrlg_requirement *r;
	char c1[32];
	double err;

	r = add(j, "valve.envelope", MRLG_REQ_DESIGN, "The valve fits its envelope "
	    "(l = %.4g mm, D = %.4g mm)", c->l * 1e3, c->D * 1e3);
	r->verdict = v->feasible ? MRLG_MET : MRLG_NOT_MET;
	if (!v->feasible) {
		detail(r, "%d stages of %d wraps: %s", v->geo.stages, v->geo.wraps, v->why);
		return 0;
	}
	detail(r, "%d stages of %d wraps: ta = %.3g mm, tb = %.3g mm, housing wall %.3g mm",
	    v->geo.stages, v->geo.wraps, v->geo.ta * 1e3, v->geo.tb * 1e3,
	    v->geo.housing_t * 1e3);

	r = add(j, "valve.Bs", MRLG_REQ_DESIGN, "The steel stays below saturation");
	bound(r, v->mag.Bs, c->Bs_max, "T", "<", 1);
	detail(r, "Bs = %.3g T against the limit %.3g T%s", v->mag.Bs, c->Bs_max,
	    v->mag.Bs_in_data ? "" : " (beyond the B–H data)");

	r = add(j, "valve.current", MRLG_REQ_DESIGN, "The coil current is within the wire's "
	    "continuous rating");
	bound(r, v->mag.current, c->I_rating, "A", "≤", 1);
	if (v->current == MRLG_CURRENT_SHORT_TIME) {
		r->verdict = MRLG_CONDITIONAL;
		detail(r, "I = %.4g A for τy,max is above the %.3g A rating but within the "
		    "short-time allowance %.3g A: only for the short periods of a landing "
		    "(§4.3)", v->mag.current, c->I_rating, c->I_short);
	} else {
		r->verdict = v->current == MRLG_CURRENT_RATED ? MRLG_MET : MRLG_NOT_MET;
		detail(r, "I = %.4g A for τy,max: rating %.3g A, short-time allowance %.3g A",
		    v->mag.current, c->I_rating, c->I_short);
	}

	r = add(j, "valve.reynolds", MRLG_REQ_DESIGN, "The flow stays laminar");
	bound(r, v->reynolds, c->Re_max, "1", "<", 1);
	detail(r, "Re = %.4g at Qmax = %.4g m³/s against the critical %.4g", v->reynolds, v->Q,
	    c->Re_max);

	err = (v->dp_max - f->dP_target) / f->dP_target;
	r = add(j, "valve.dp_max", MRLG_REQ_DESIGN, "The valve delivers the desired ΔPmax at "
	    "Qmax (within %g %%)", MRLG_REVIEW_TOLERANCE * 100);
	r->has_value = 1;
	r->value = v->dp_max;
	r->limit = f->dP_target;
	r->unit = "Pa";
	r->sense = "= ± 5 %";
	r->margin = MRLG_REVIEW_TOLERANCE * f->dP_target - fabs(v->dp_max - f->dP_target);
	r->verdict = r->margin >= 0 ? MRLG_MET : MRLG_NOT_MET;
	mrlg_format_change(err, c1, sizeof c1);
	detail(r, "ΔPmax = %.4g MPa against %.4g MPa at %.4g m³/s (%s)", v->dp_max * 1e-6,
	    f->dP_target * 1e-6, f->Q_max, c1);
	return 0;
}

/* A landing of the paper (the worst case, powered or not) within the stroke. */
static void
judge_stroke(struct judge *j, const char *id, const char *statement,
    const struct mrlg_impact_result *res, int bottoms, const char *why, double smax)
{
	struct mrlg_requirement *r = add(j, id, MRLG_REQ_DESIGN, "%s", statement);

	bound(r, res->s_max, smax, "m", "<", 1);
	if (bottoms) {
		r->verdict = MRLG_NOT_MET;
		detail(r, "the strut bottoms: %s", why);
	} else {
		detail(r, "stroke %.4g mm of %.4g mm, peak strut force %.4g kN, peak "
		    "deceleration %.3g g", res->s_max * 1e3, smax * 1e3, res->Fs_max * 1e-3,
		    res->decel_max);
	}
}

/* A stroke that stops and then compresses further by more than this
 * fraction of the usable stroke (1.2 mm of the I-23's 123 mm) has not
 * absorbed the landing in one stroke.  Not in the paper: its landings
 * compress once; the fraction only keeps a stall of rounding size out. */
#define RESTART_FRACTION 0.01

/* A landing absorbed in one compression stroke.  With a valve too open to
 * damp (a wide gap: ΔP ~ 1/h³) the wheel rings on its tyre against the
 * gas spring, the stroke stops early and goes on later, and the energy
 * comes back in the rebound instead of being dissipated: a finding about
 * the design, not a failure of the computation. */
static void
judge_one_stroke(struct judge *j, const char *id, const char *statement,
    const struct mrlg_impact_result *res, int bottoms, double smax)
{
	struct mrlg_requirement *r = add(j, id, MRLG_REQ_DESIGN, "%s", statement);
	double stop = res->s_stop >= 0.0 ? res->s_stop : res->s_max;
	double share = res->E_impact > 0.0 ? res->E_dissipated / res->E_impact : 0.0;

	bound(r, res->s_max - stop, RESTART_FRACTION * smax, "m", "≤", 1);
	if (bottoms) {
		r->verdict = MRLG_NOT_MET;
		detail(r, "the strut bottoms before the stroke ends");
	} else if (r->verdict == MRLG_NOT_MET) {
		detail(r, "the stroke stops at %.4g mm (t = %.3g s) and then goes on to %.4g mm: "
		    "the gear oscillates on its tyre and gas spring; the valve dissipates %.3g J, "
		    "%.3g %% of the %.4g J of the impact", stop * 1e3, res->t_s_max,
		    res->s_max * 1e3, res->E_dissipated, 100.0 * share, res->E_impact);
	} else {
		detail(r, "one stroke to %.4g mm (t = %.3g s); the valve dissipates %.3g %% of "
		    "the %.4g J of the impact", res->s_max * 1e3, res->t_s_max, 100.0 * share,
		    res->E_impact);
	}
}

/* The gap's flow along the landings of the case's valve: the worst case,
 * the fail-safe case, Figure 11's impacts at each level and at the best
 * yield stress, and the worst case under each drive of the control study.
 * Each run's peak Reynolds number is that of its peak flow (Re grows with
 * |Q|, Eq. 8); the time series carry Re along the run (sample.Re).  A flow
 * past limits.Re_max is not laminar: Eq. 8's laminar plug-flow model of the
 * gap no longer holds there. */
struct re_run {
	const char *name;
	const struct mrlg_impact_result *res;
};

static void
judge_reynolds(struct judge *j, const struct mrlg_flow *f, const struct mrlg_valve *v)
{
	struct re_run run[4 + 2 * (MRLG_LIST_MAX + 1)];
	const struct mrlg_flow_soft *soft[2] = { &f->soft, &f->vsoft };
	struct mrlg_requirement *r;
	size_t n = 0, i, top = 0, over = 0;
	double re, re_top = -1.0;
	int k, l;

	run[n++] = (struct re_run){ "worst case", &f->worst_run };
	run[n++] = (struct re_run){ "fail-safe case", &f->failsafe_run };
	for (k = 0; k < 2; k++) {
		for (l = 0; l < soft[k]->n; l++)
			run[n++] = (struct re_run){ k ? "very soft impact" : "soft impact",
			    &soft[k]->level[l] };
		run[n++] = (struct re_run){ k ? "very soft impact, best tau_y" :
		    "soft impact, best tau_y", &soft[k]->best_run };
	}
	if (f->done & MRLG_FLOW_CONTROL) {
		run[n++] = (struct re_run){ "worst case, plateau law", &f->control.plateau_run };
		run[n++] = (struct re_run){ "worst case, plateau law at 6.3 V",
		    &f->control.volt_run };
	}
	for (i = 0; i < n; i++) {
		re = mrlg_valve_reynolds(v, run[i].res->Q_max, f->c.rho);
		over += re >= f->c.Re_max;
		if (re > re_top) {
			re_top = re;
			top = i;
		}
	}
	r = add(j, "impacts.reynolds", MRLG_REQ_DESIGN, "The gap flow stays laminar along "
	    "every landing of the case's valve");
	bound(r, re_top, f->c.Re_max, "1", "<", 1);
	detail(r, "peak Re = %.4g in the %s (Q = %.4g m³/s at t = %.3g s) against the critical "
	    "%.4g; %zu of %zu landings reach it", re_top, run[top].name, run[top].res->Q_max,
	    run[top].res->t_Qmax, f->c.Re_max, over, n);
}

/* The worst case of §4.2 and the fail-safe case with the case's valve. */
static void
judge_landings(struct judge *j, const struct mrlg_flow *f)
{
	const struct mrlg_impact_result *w = &f->worst_run;
	struct mrlg_requirement *r;
	struct mrlg_valve v = mrlg_geometry_valve(&f->valve.geo, f->c.mu);
	struct mrlg_strut st;
	double smax;

	mrlg_case_strut(&f->c, &v, &st);
	smax = mrlg_strut_stroke_limit(&st);
	judge_stroke(j, "worst.stroke", "The worst-case landing stays within the stroke", w,
	    f->worst_bottoms, f->worst_cause, smax);
	judge_stroke(j, "failsafe.stroke", "Fail-safe: the worst-case landing without power "
	    "(τy = 0) stays within the stroke", &f->failsafe_run, f->failsafe_bottoms,
	    f->failsafe_cause, smax);
	judge_one_stroke(j, "worst.one_stroke", "The worst-case landing is absorbed in one "
	    "compression stroke", w, f->worst_bottoms, smax);
	judge_one_stroke(j, "failsafe.one_stroke", "Fail-safe: the worst-case landing without "
	    "power is absorbed in one compression stroke", &f->failsafe_run, f->failsafe_bottoms,
	    smax);

	/* The seed's model has no cavitation; mrlg-model(7) holds chamber 2 at
	 * the vapour pressure, so a cavity is worth a look but judges nothing. */
	r = add(j, "worst.cavitation", MRLG_REQ_DESIGN, "Chamber 2 in the worst case "
	    "(the seed's model has no cavitation)");
	r->verdict = MRLG_ADVISORY;
	if (w->t_cav >= 0)
		detail(r, "chamber 2 cavitates at t = %.3g s, %s (peak force at %.3g s, end of "
		    "stroke at %.3g s)", w->t_cav, w->t_cav > w->t_s_max ? "in the rebound" :
		    "during compression", w->t_Fs_max, w->t_s_max);
	else
		detail(r, "no cavitation; lowest chamber-2 pressure %.3g MPa", w->P2_min * 1e-6);
	judge_reynolds(j, f, &v);
}

/* The index of drop case k in ct. */
static int
case_index(const struct mrlg_cert *ct, const struct mrlg_cert_case *k)
{
	return (int)(k - ct->cases);
}

/* n ≤ n_limit at a drop case; the reserve drop may reach the ultimate. */
static void
judge_load(struct judge *j, const struct mrlg_flow *f, const struct mrlg_cert_case *k,
    const char *id)
{
	const struct mrlg_case *c = &f->c;
	struct mrlg_requirement *r;

	r = add(j, id, MRLG_REQ_DESIGN, "The inertia load factor is within the airframe's "
	    "limit in the %s (%s)", k->name, k->rule);
	r->cert_case = case_index(&f->cert, k);
	bound(r, k->n, c->cert.n_limit, "1", "≤", 1);
	if (k->bottoms)
		r->verdict = MRLG_NOT_MET;
	else if (r->verdict == MRLG_NOT_MET && k->kind == MRLG_CERT_RESERVE &&
	    k->n <= ULTIMATE_FACTOR * c->cert.n_limit)
		r->verdict = MRLG_CONDITIONAL;
	detail(r, "n = n_gr + L = %.3g + %.3g = %.3g against n_limit %.3g%s%s", k->n_gr, k->L,
	    k->n, c->cert.n_limit, k->bottoms ? "; the strut bottoms" : "",
	    r->verdict == MRLG_CONDITIONAL ? "; within the ultimate 1.5 n_limit, which is "
	    "all a reserve drop must not exceed" : "");
}

/* No bottoming in a drop case. */
static void
judge_bottoming(struct judge *j, const struct mrlg_flow *f, const struct mrlg_cert_case *k,
    const char *id)
{
	struct mrlg_requirement *r;

	r = add(j, id, MRLG_REQ_DESIGN, "The gear does not bottom in the %s%s (%s)",
	    k->failsafe ? "fail-safe (τy = 0) " : "", k->name, k->rule);
	r->cert_case = case_index(&f->cert, k);
	bound(r, k->res.s_max, k->stroke, "m", "<", 1);
	if (k->bottoms) {
		r->verdict = MRLG_NOT_MET;
		detail(r, "%s", k->why);
	} else {
		detail(r, "stroke %.4g mm of %.4g mm; peak strut force %.4g kN, n = %.3g",
		    k->res.s_max * 1e3, k->stroke * 1e3, k->res.Fs_max * 1e-3, k->n);
	}
}

/* The drop cases of the certification basis. */
static void
judge_cert(struct judge *j, const struct mrlg_flow *f)
{
	static const char *const fs_id[] = {
		[MRLG_CERT_LIMIT] = "cert.failsafe.limit.bottoms",
		[MRLG_CERT_RESERVE] = "cert.failsafe.reserve.bottoms",
		[MRLG_CERT_TAKEOFF] = "cert.failsafe.takeoff.bottoms",
	};
	const struct mrlg_case *c = &f->c;
	const struct mrlg_cert *ct = &f->cert;
	const struct mrlg_cert_case *lim = mrlg_cert_find(ct, MRLG_CERT_LIMIT, 0);
	const struct mrlg_cert_case *res = mrlg_cert_find(ct, MRLG_CERT_RESERVE, 0);
	const struct mrlg_cert_case *to = mrlg_cert_find(ct, MRLG_CERT_TAKEOFF, 0);
	struct mrlg_requirement *r;
	size_t i;

	if (ct->basis == MRLG_CERT_NONE || lim == NULL || res == NULL)
		return;
	judge_load(j, f, lim, "cert.limit.load_factor");
	if (to != NULL)
		judge_load(j, f, to, "cert.takeoff.load_factor");
	judge_load(j, f, res, "cert.reserve.load_factor");

	r = add(j, "cert.limit.stroke_margin", MRLG_REQ_DESIGN, "At least %.3g %% of the "
	    "stroke remains in the limit drop (%s)", c->cert.stroke_margin * 100, lim->rule);
	r->cert_case = case_index(ct, lim);
	bound(r, lim->margin, c->cert.stroke_margin, "1", "≥", 0);
	if (lim->bottoms)
		r->verdict = MRLG_NOT_MET;
	detail(r, "stroke %.4g mm of %.4g mm: %.3g %% remains%s", lim->res.s_max * 1e3,
	    lim->stroke * 1e3, lim->margin * 100, lim->bottoms ? "; the strut bottoms" : "");

	r = add(j, "cert.limit.efficiency", MRLG_REQ_DESIGN, "The shock absorber's "
	    "efficiency is at least %.3g in the limit drop (%s)", c->cert.efficiency_min,
	    lim->rule);
	r->cert_case = case_index(ct, lim);
	bound(r, lim->res.eta, c->cert.efficiency_min, "1", "≥", 0);
	if (lim->bottoms)
		r->verdict = MRLG_NOT_MET;
	detail(r, "η = ∫Fs ds / (Fs,max smax) = %.4g kJ / (%.4g kN × %.4g mm) = %.3g",
	    lim->res.E_absorbed * 1e-3, lim->res.Fs_max * 1e-3, lim->res.s_max * 1e3,
	    lim->res.eta);

	judge_bottoming(j, f, res, "cert.reserve.bottoms");
	for (i = 0; i < ct->n; i++)
		if (ct->cases[i].failsafe)
			judge_bottoming(j, f, &ct->cases[i], fs_id[ct->cases[i].kind]);

	if (ct->basis == MRLG_CERT_FAR23) {
		r = add(j, "cert.limit.sink_speed", MRLG_REQ_DESIGN, "Limit drop: its sink "
		    "speed beside the design sink speed of 23.473(d)");
		r->verdict = MRLG_ADVISORY;
		r->has_value = 1;
		r->value = lim->vsink;
		r->limit = ct->v_design;
		r->unit = "m/s";
		r->sense = "≥";
		r->margin = lim->vsink - ct->v_design;
		detail(r, "the drop of h = %.4g in reaches %.3g ft/s (%.3g m/s); 23.473(d) gives "
		    "V = 4.4 (W/S)^¼ = %.3g ft/s (%.3g m/s, 7–10 ft/s)", lim->h / 0.0254,
		    lim->vsink / 0.3048, lim->vsink, ct->v_design / 0.3048, ct->v_design);
	}
}

/* The checks of the computation: listed, never counted as requirements met. */
static void
judge_checks(struct judge *j, const struct mrlg_flow *f)
{
	const struct mrlg_gaptune_result *tune = &f->prelim;
	const struct mrlg_design *v = &f->valve, *s = &f->selected;
	const struct mrlg_case *c = &f->c;
	struct mrlg_requirement *r;
	char c1[32], c2[32];
	double eq, ep, ratio, dh;

	/* A minimum on an end of the bracket is the bracket's, not the valve's. */
	r = add(j, "check.prelim_tuned", MRLG_REQ_CHECK, "Steps A–E: the preliminary gap is a "
	    "minimum of the worst-case peak force inside the search bracket (§4.2, Figure 7)");
	r->verdict = tune->h > c->h_min * 1.001 && tune->h < c->h_max * 0.999 ? MRLG_MET :
	    MRLG_NOT_MET;
	detail(r, "lowest worst-case peak %.4g kN at h = %.4g mm (%u impacts) in %.3g–%.3g mm",
	    tune->Fs_max * 1e-3, tune->h * 1e3, tune->evals, c->h_min * 1e3, c->h_max * 1e3);

	eq = tune->Q_max / f->Q_max - 1;
	ep = tune->dP_Qmax / f->dP_target - 1;
	r = add(j, "check.target", MRLG_REQ_CHECK, "The sizing target (ΔPmax, Qmax) is the "
	    "preliminary impact's (within %g %%)", MRLG_REVIEW_TOLERANCE * 100);
	if (f->target_given)
		r->verdict = MRLG_ADVISORY;
	else
		r->verdict = fabs(eq) <= MRLG_REVIEW_TOLERANCE && fabs(ep) <= MRLG_REVIEW_TOLERANCE ?
		    MRLG_MET : MRLG_NOT_MET;
	mrlg_format_change(-ep / (1 + ep), c1, sizeof c1);
	mrlg_format_change(-eq / (1 + eq), c2, sizeof c2);
	detail(r, "%sthe tuned impact asks for %.4g MPa at %.4g m³/s; the sizing used %.4g MPa "
	    "(%s) at %.4g m³/s (%s)", f->target_given ? "the case gives the "
	    "target; " : "", tune->dP_Qmax * 1e-6, tune->Q_max, f->dP_target * 1e-6,
	    c1, f->Q_max, c2);

	r = add(j, "check.final_peak", MRLG_REQ_CHECK, "Steps F–I keep the preliminary design's "
	    "worst-case peak force (within %g %%, Figure 10)", MRLG_REVIEW_TOLERANCE * 100);
	if (!f->sel_ok) {
		r->verdict = MRLG_NOT_MET;
		detail(r, "no design of the sweep is chosen: %s", f->sel_why);
		return;
	}
	ratio = f->final_run.Fs_max / f->prelim_run.Fs_max;
	r->verdict = ratio <= 1 + MRLG_REVIEW_TOLERANCE ? MRLG_MET : MRLG_NOT_MET;
	mrlg_format_change(ratio - 1, c1, sizeof c1);
	detail(r, "final valve: peak strut force %.4g kN against %.4g kN (%s)",
	    f->final_run.Fs_max * 1e-3, f->prelim_run.Fs_max * 1e-3, c1);

	/* The whole valve: stages, wraps and the gap, which sets ΔP. */
	dh = (v->geo.h - s->geo.h) / s->geo.h;
	r = add(j, "check.sweep_choice", MRLG_REQ_CHECK, "The valve evaluated is the sweep's "
	    "choice: the same stages and wraps, its gap within %g %% of the tuned gap",
	    MRLG_REVIEW_TOLERANCE * 100);
	r->verdict = v->geo.stages == s->geo.stages && v->geo.wraps == s->geo.wraps &&
	    fabs(dh) <= MRLG_REVIEW_TOLERANCE ? MRLG_MET : MRLG_ADVISORY;
	mrlg_format_change(dh, c1, sizeof c1);
	detail(r, "the sweep chooses %d stages, %d wraps (λ = %.3g, I = %.3g A) with the gap "
	    "tuned to %.4g mm; the case has %d stages, %d wraps, h = %.4g mm (%s, "
	    "λ = %.3g)", s->geo.stages, s->geo.wraps, s->control_ratio, s->mag.current,
	    s->geo.h * 1e3, v->geo.stages, v->geo.wraps, v->geo.h * 1e3, c1,
	    v->control_ratio);
}

size_t
mrlg_requirements_judge(const struct mrlg_flow *f, struct mrlg_requirement *out, size_t max)
{
	struct judge j = { out, 0, max, { 0 } };

	judge_valve(&j, f);
	judge_landings(&j, f);
	judge_cert(&j, f);
	judge_checks(&j, f);
	return j.n;
}

enum mrlg_verdict
mrlg_requirements_case_verdict(const struct mrlg_requirement *req, size_t n, int k)
{
	enum mrlg_verdict v = MRLG_MET;
	size_t i;

	for (i = 0; i < n; i++) {
		if (req[i].cert_case != k || req[i].kind != MRLG_REQ_DESIGN)
			continue;
		if (req[i].verdict == MRLG_NOT_MET)
			return MRLG_NOT_MET;
		if (req[i].verdict == MRLG_CONDITIONAL)
			v = MRLG_CONDITIONAL;
	}
	return v;
}

size_t
mrlg_requirements_count(const struct mrlg_requirement *req, size_t n,
    enum mrlg_req_kind kind, enum mrlg_verdict v)
{
	size_t i, k = 0;

	for (i = 0; i < n; i++)
		k += req[i].kind == kind && req[i].verdict == v;
	return k;
}

char *
mrlg_requirements_summary(const struct mrlg_requirement *req, size_t n)
{
	static const enum mrlg_verdict order[] = { MRLG_NOT_MET, MRLG_CONDITIONAL, MRLG_MET,
		MRLG_ADVISORY };
	static const char *const kinds[] = { "requirements", "checks of the computation" };
	char buf[512];
	size_t used = 0, i, k, total;
	int kind;

	buf[0] = '\0';
	for (kind = MRLG_REQ_DESIGN; kind <= MRLG_REQ_CHECK; kind++) {
		for (total = 0, i = 0; i < 4; i++)
			total += mrlg_requirements_count(req, n, kind, order[i]);
		used += (size_t)snprintf(buf + used, sizeof buf - used, "%s%zu %s:", kind ? "; " :
		    "", total, kinds[kind]);
		for (k = 0, i = 0; i < 4 && used < sizeof buf; i++) {
			size_t c = mrlg_requirements_count(req, n, kind, order[i]);

			if (c > 0)
				used += (size_t)snprintf(buf + used, sizeof buf - used, "%s %zu %s",
				    k++ ? "," : "", c, mrlg_verdict_name(order[i]));
		}
		if (used >= sizeof buf)
			break;
	}
	return strdup(buf);
}

const char *
mrlg_verdict_name(enum mrlg_verdict v)
{
	switch (v) {
	case MRLG_MET:
		return "met";
	case MRLG_CONDITIONAL:
		return "conditional";
	case MRLG_NOT_MET:
		return "not met";
	case MRLG_ADVISORY:
		return "advisory";
	}
	return "?";
}

const char *
mrlg_req_kind_name(enum mrlg_req_kind k)
{
	return k == MRLG_REQ_CHECK ? "check" : "requirement";
}
