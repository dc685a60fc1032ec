/* findings.c - what a reviewer checks, in the order of §4. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "case-model.h"
#include "findings.h"
#include "tables.h"


static struct finding *
add(struct finding *out, size_t *n, int met)
{
	struct finding *f = &out[(*n)++];

	memset(f, 0, sizeof *f);
	f->met = met;
	return f;
}

/* The landing impacts of §4.2 and §4.4 and the fail-safe case. */
static size_t
impact_findings(const struct report_run *r, struct finding *out, size_t n)
{
	const struct mrlg_review *rv = &r->rv;
	const struct mrlg_review_run *pre = &rv->runs[rv->worst_pre];
	const struct mrlg_review_run *fin = &rv->runs[rv->worst_final];
	const struct mrlg_review_run *fs = &rv->runs[rv->failsafe];
	const struct mrlg_review_run *best = &rv->runs[rv->gap_best];
	const struct mrlg_gaptune_result *tune = &r->f.prelim;
	struct mrlg_strut st;
	struct finding *x;
	double smax, ratio;
	size_t i, used;
	int all;

	mrlg_case_strut(&r->c, &fin->valve, &st);
	smax = mrlg_strut_stroke_limit(&st);

	x = add(out, &n, 1);
	snprintf(x->what, sizeof x->what, "Steps A–E: the preliminary gap is tuned by impact "
	    "(§4.2, Figure 7)");
	snprintf(x->numbers, sizeof x->numbers, "lowest worst-case peak %.4g kN at "
	    "<i>h</i> = %.4g mm (%u impacts); of the five gaps drawn, %.3g mm gives the "
	    "lowest, %.4g kN", tune->Fs_max * 1e-3, tune->h * 1e3, tune->evals,
	    best->valve.h * 1e3, best->res->Fs_max * 1e-3);

	{
		double eq = tune->Q_max / r->f.Q_max - 1, ep = tune->dP_Qmax / r->f.dP_target - 1;

		x = add(out, &n, fabs(eq) <= REVIEW_TOLERANCE && fabs(ep) <= REVIEW_TOLERANCE);
		snprintf(x->what, sizeof x->what, "The sizing target (Δ<i>P</i><sub>max</sub>, "
		    "<i>Q</i><sub>max</sub>) is the preliminary impact's (within %g %%)",
		    REVIEW_TOLERANCE * 100);
		snprintf(x->numbers, sizeof x->numbers, "the tuned impact asks for %.4g MPa at "
		    "%.4g m<sup>3</sup>/s; the sizing used %.4g MPa (%+.1f %%) at %.4g "
		    "m<sup>3</sup>/s (%+.1f %%)", tune->dP_Qmax * 1e-6, tune->Q_max,
		    r->f.dP_target * 1e-6, -ep * 100 / (1 + ep), r->f.Q_max, -eq * 100 / (1 + eq));
	}

	x = add(out, &n, fin->ok && fin->res->s_max < smax);
	snprintf(x->what, sizeof x->what, "The worst-case landing stays within the stroke");
	if (fin->ok)
		snprintf(x->numbers, sizeof x->numbers, "stroke %.4g mm of %.4g mm, peak "
		    "deceleration %.3g <i>g</i>", fin->res->s_max * 1e3, smax * 1e3,
		    fin->res->decel_max);
	else
		snprintf(x->numbers, sizeof x->numbers, "the impact fails: %s", fin->why);

	ratio = fin->res->Fs_max / pre->res->Fs_max;
	x = add(out, &n, fin->ok && pre->ok && ratio <= 1 + REVIEW_TOLERANCE);
	snprintf(x->what, sizeof x->what, "The final valve keeps the preliminary design's "
	    "worst-case peak force (within %g %%, Figure 10)", REVIEW_TOLERANCE * 100);
	snprintf(x->numbers, sizeof x->numbers, "peak strut force %.4g kN against %.4g kN "
	    "(%+.1f %%)", fin->res->Fs_max * 1e-3, pre->res->Fs_max * 1e-3, (ratio - 1) * 100);

	/* The seed's model has no cavitation; mrlg-model(7) holds chamber 2 at
	 * the vapour pressure, so a cavity in rebound is worth a look but does
	 * not change the compression stroke the design is judged on. */
	x = add(out, &n, fin->ok && fin->res->t_cav < 0);
	x->advisory = 1;
	snprintf(x->what, sizeof x->what, "Chamber 2 does not cavitate in the worst case");
	if (fin->res->t_cav >= 0)
		snprintf(x->numbers, sizeof x->numbers, "chamber 2 cavitates at <i>t</i> = %.3g s, "
		    "%s (peak force at %.3g s, end of stroke at %.3g s)", fin->res->t_cav,
		    fin->res->t_cav > fin->res->t_s_max ? "in the rebound" : "during compression",
		    fin->res->t_Fs_max, fin->res->t_s_max);
	else
		snprintf(x->numbers, sizeof x->numbers, "lowest chamber-2 pressure %.3g MPa",
		    fin->res->P2_min * 1e-6);

	x = add(out, &n, fs->ok && fs->res->s_max < smax);
	snprintf(x->what, sizeof x->what, "Fail-safe: the worst-case landing without power "
	    "(τ<sub>y</sub> = 0) stays within the stroke");
	if (fs->ok)
		snprintf(x->numbers, sizeof x->numbers, "stroke %.4g mm of %.4g mm, peak strut "
		    "force %.3g kN (powered %.3g kN), peak deceleration %.3g <i>g</i>",
		    fs->res->s_max * 1e3, smax * 1e3, fs->res->Fs_max * 1e-3,
		    fin->res->Fs_max * 1e-3, fs->res->decel_max);
	else
		snprintf(x->numbers, sizeof x->numbers, "the impact fails: %s", fs->why);

	for (all = 1, i = 0; i < rv->n_tau; i++)
		all &= rv->runs[rv->soft0 + i].ok && rv->runs[rv->vsoft0 + i].ok;
	x = add(out, &n, all && rv->n_tau > 0);
	snprintf(x->what, sizeof x->what, "The less severe impacts complete at every "
	    "τ<sub>y</sub> level (Figure 11)");
	used = (size_t)snprintf(x->numbers, sizeof x->numbers, "of the levels, %.3g kPa is best "
	    "for the soft impact (%.3g kN) and %.3g kPa for the very soft (%.3g kN)",
	    rv->runs[rv->soft_best].ip.tau_y * 1e-3, rv->runs[rv->soft_best].res->Fs_max * 1e-3,
	    rv->runs[rv->vsoft_best].ip.tau_y * 1e-3, rv->runs[rv->vsoft_best].res->Fs_max * 1e-3);
	if (used < sizeof x->numbers)
		used += (size_t)snprintf(x->numbers + used, sizeof x->numbers - used, "; searched "
		    "over 0–%.3g kPa: %.3g kPa (%.3g kN) and %.3g kPa (%.3g kN)",
		    r->c.tau_y_max * 1e-3, r->f.soft.best.tau_y * 1e-3, r->f.soft.best.Fs_max * 1e-3,
		    r->f.vsoft.best.tau_y * 1e-3, r->f.vsoft.best.Fs_max * 1e-3);
	for (i = 0; i < 2 * rv->n_tau && used < sizeof x->numbers; i++)
		if (!rv->runs[rv->soft0 + i].ok)
			used += (size_t)snprintf(x->numbers + used, sizeof x->numbers - used,
			    "; %s fails", rv->runs[rv->soft0 + i].name);
	return n;
}

size_t
findings_list(const struct report_run *r, struct finding *out)
{
	const struct mrlg_flow *f = &r->f;
	const struct mrlg_design *v = &f->valve, *s = &f->selected;
	const struct mrlg_case *c = &r->c;
	struct finding *x;
	double err;
	size_t n = 0;

	x = add(out, &n, v->feasible);
	snprintf(x->what, sizeof x->what, "The valve fits its envelope (<i>l</i> = %.4g mm, "
	    "<i>D</i> = %.4g mm)", c->l * 1e3, c->D * 1e3);
	if (v->feasible)
		snprintf(x->numbers, sizeof x->numbers, "%d stages of %d wraps: "
		    "<i>t</i><sub>a</sub> = %.3g mm, <i>t</i><sub>b</sub> = %.3g mm, housing "
		    "wall %.3g mm", v->geo.stages, v->geo.wraps, v->geo.ta * 1e3,
		    v->geo.tb * 1e3, v->geo.housing_t * 1e3);
	if (!v->feasible)
		snprintf(x->numbers, sizeof x->numbers, "%d stages of %d wraps: %s",
		    v->geo.stages, v->geo.wraps, v->why);
	if (!v->feasible)
		return n;

	x = add(out, &n, v->Bs_ok);
	snprintf(x->what, sizeof x->what, "The steel stays below saturation");
	snprintf(x->numbers, sizeof x->numbers, "<i>B</i><sub>s</sub> = %.3g T against the "
	    "limit %.3g T%s", v->mag.Bs, c->Bs_max, v->mag.Bs_in_data ? "" :
	    " (beyond the B–H data)");

	x = add(out, &n, v->current != MRLG_CURRENT_OVER);
	snprintf(x->what, sizeof x->what, "The coil current is within the wire's rating");
	snprintf(x->numbers, sizeof x->numbers, "<i>I</i> = %.3g A for τ<sub>y,max</sub>: "
	    "rating %.3g A, short-time allowance %.3g A%s", v->mag.current, c->I_rating,
	    c->I_short, v->current == MRLG_CURRENT_SHORT_TIME ?
	    " — short periods only, as §4.3 accepts" : "");

	x = add(out, &n, v->Re_ok);
	snprintf(x->what, sizeof x->what, "The flow stays laminar");
	snprintf(x->numbers, sizeof x->numbers, "<i>Re</i> = %.3g at <i>Q</i><sub>max</sub> "
	    "against the critical %.4g", v->reynolds, c->Re_max);

	err = (v->dp_max - f->dP_target) / f->dP_target;
	x = add(out, &n, fabs(err) <= REVIEW_TOLERANCE);
	snprintf(x->what, sizeof x->what, "The valve delivers the desired Δ<i>P</i><sub>max</sub> "
	    "at <i>Q</i><sub>max</sub> (within %g %%)", REVIEW_TOLERANCE * 100);
	snprintf(x->numbers, sizeof x->numbers, "Δ<i>P</i><sub>max</sub> = %.3g MPa against "
	    "%.3g MPa at %.3g m<sup>3</sup>/s (%+.1f %%)", v->dp_max * 1e-6,
	    f->dP_target * 1e-6, f->Q_max, err * 100);

	x = add(out, &n, v->geo.stages == s->geo.stages && v->geo.wraps == s->geo.wraps);
	snprintf(x->what, sizeof x->what, "The valve is the sweep's best admissible design");
	snprintf(x->numbers, sizeof x->numbers, "the sweep chooses %d stages, %d wraps "
	    "(λ = %.3g, <i>I</i> = %.3g A) with the gap tuned to %.4g mm; the case has %d "
	    "stages, %d wraps, <i>h</i> = %.4g mm (λ = %.3g)", s->geo.stages, s->geo.wraps,
	    s->control_ratio, s->mag.current, s->geo.h * 1e3, v->geo.stages, v->geo.wraps,
	    v->geo.h * 1e3, v->control_ratio);
	if (r->impacts)
		n = impact_findings(r, out, n);
	return n;
}

int
findings_all_met(const struct report_run *r)
{
	struct finding out[FINDINGS_MAX];
	size_t n = findings_list(r, out), i;

	for (i = 0; i < n; i++)
		if (!out[i].met && !out[i].advisory)
			return 0;
	return 1;
}

const char *
finding_verdict(const struct finding *f)
{
	return f->met ? "met" : f->advisory ? "advisory" : "NOT MET";
}
