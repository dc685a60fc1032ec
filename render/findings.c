/* findings.c - what a reviewer checks, in the order of §4. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "findings.h"

/* How close the valve's ΔPmax must come to the target of steps F-I. */
#define DP_TOLERANCE 0.05

static struct finding *
add(struct finding *out, size_t *n, int met)
{
	struct finding *f = &out[(*n)++];

	memset(f, 0, sizeof *f);
	f->met = met;
	return f;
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
	x = add(out, &n, fabs(err) <= DP_TOLERANCE);
	snprintf(x->what, sizeof x->what, "The valve delivers the desired Δ<i>P</i><sub>max</sub> "
	    "at <i>Q</i><sub>max</sub> (within %g %%)", DP_TOLERANCE * 100);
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
	return n;
}

int
findings_all_met(const struct report_run *r)
{
	struct finding out[FINDINGS_MAX];
	size_t n = findings_list(r, out), i;

	for (i = 0; i < n; i++)
		if (!out[i].met)
			return 0;
	return 1;
}
