/* impact-events.c - the events of an impact: their values on the state,
 * which are armed, their location inside an accepted step, the cubic
 * Hermite interpolant they are located on, the refinement of the force
 * and flow peaks on it, and what each event does to the run.
 *
 * After each accepted step the event functions are evaluated at its end;
 * a sign change (in the event's direction) is bracketed by the step, the
 * crossing is found on the cubic Hermite interpolant of the step with
 * GSL's Brent root solver, and then polished by Newton on the stepper's own
 * solution (one stepper step from the start of the step to the estimate)
 * until the correction is below 1e-13 s: the Hermite estimate alone was up
 * to 2e-8 s off.  The run restarts from the event with the stepper reset.
 * The end of a run, re-locking at top-out and the failure diagnostics are
 * described in impact.h and mrlg-model(7). */
#include <config.h>

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "error.h"
#include "impact-private.h"

/* The direction of crossing that fires each event: -1 falling, +1 rising, 0 both. */
static const int event_dir[MRLG_IMPACT_NEV] = {
	[EV_BREAK] = -1, [EV_TOP] = -1, [EV_SMAX] = -1,
	[EV_GROUND] = 0, [EV_APEX] = +1, [EV_BOTTOM] = -1,
	[EV_CAV] = -1, [EV_FILL] = -1,
};

/* What the root and minimum solvers see: one step and what to look at. */
struct step_fn {
	struct mrlg_impact_ws *ws;
	const struct mrlg_impact_point *a;
	const struct mrlg_impact_point *b;
	int what;		/* an event, or -1 for Fs, -2 for Q */
};

/* The values at y (in the current mode) of the events in armed, a bit
 * each; the others' are left undefined.  The strut there is looked up once,
 * into *pt, when an armed event reads it; *rc is then 0, or -1 when the
 * strut is used up (their values 0).  For the break-out only while locked
 * (event_value has it free). */
static void
events_values(struct mrlg_impact_ws *ws, unsigned armed, const double y[],
    struct mrlg_impact_strut_pt *pt, int *rc, double g[])
{
	const struct mrlg_impact_params *ip = ws->ip;
	int ok = 0;

	if (armed & (1u << EV_BREAK | 1u << EV_CAV))
		ok = (*rc = mrlg_impact_strut_pt(ws, y, pt)) == 0;
	/* Locked, the stop holds the masses together with a reaction
	 * N = mp a - (mp g - L - Fs), a from Eq. 4; with the strut at rest
	 * N = 0 is Eq. 5. */
	g[EV_BREAK] = ok ? pt->sr.Fs + (ip->mw * ip->lift - ip->mp * pt->Ft) / ws->M : 0.0;
	g[EV_TOP] = y[Y_ZP] - y[Y_ZW];
	g[EV_SMAX] = y[Y_VP] - y[Y_VW];
	g[EV_GROUND] = y[Y_ZW];
	g[EV_APEX] = y[Y_VP];
	g[EV_BOTTOM] = ws->s_lim - (y[Y_ZP] - y[Y_ZW]);
	g[EV_CAV] = ok ? pt->sr.P2 - MRLG_STRUT_PV : 0.0;
	g[EV_FILL] = y[Y_VC];
}

/* The value of event k at state y (in the current mode). */
static double
event_value(struct mrlg_impact_ws *ws, int k, const double y[])
{
	const struct mrlg_impact_params *ip = ws->ip;
	struct mrlg_impact_strut_pt pt;
	double g[MRLG_IMPACT_NEV];
	int rc;

	if (k == EV_BREAK && ws->mode == MRLG_IMPACT_FREE) {
		/* The reaction with the strut held at rest. */
		if (mrlg_impact_strut_rest(ws, y, &pt.sr) != 0)
			return 0.0;
		return pt.sr.Fs + (ip->mw * ip->lift - ip->mp * mrlg_impact_tyre_force(ws,
		    y[Y_ZW])) / ws->M;
	}
	events_values(ws, 1u << k, y, &pt, &rc, g);
	return g[k];
}

/* The events armed in the current mode, a bit each. */
static unsigned
events_armed(const struct mrlg_impact_run_state *r)
{
	int free = r->ws->mode == MRLG_IMPACT_FREE;
	unsigned m = 1u << EV_GROUND;

	m |= (free ? 1u << EV_TOP | 1u << EV_BOTTOM : 1u << EV_BREAK);
	if (free && !r->smax_found)
		m |= 1u << EV_SMAX;
	if (r->smax_found && r->opts->end == MRLG_IMPACT_END_REBOUND)
		m |= 1u << EV_APEX;
	m |= r->ws->cav ? 1u << EV_FILL : 1u << EV_CAV;
	return m;
}

static int
sign_of(double g, int prev)
{
	return g > 0.0 ? 1 : g < 0.0 ? -1 : prev;
}

void
mrlg_impact_events_reset(struct mrlg_impact_run_state *r, const double y[])
{
	int k;

	for (k = 0; k < MRLG_IMPACT_NEV; k++)
		r->side[k] = sign_of(event_value(r->ws, k, y), 1);
}

void
mrlg_impact_hermite(int ny, const struct mrlg_impact_point *a,
    const struct mrlg_impact_point *b, double t, double y[])
{
	double h = b->t - a->t, x = (t - a->t) / h, x1 = x - 1.0;
	double h00 = (1.0 + 2.0 * x) * x1 * x1, h10 = x * x1 * x1;
	double h01 = x * x * (3.0 - 2.0 * x), h11 = x * x * x1;
	int i;

	for (i = 0; i < ny; i++)
		y[i] = h00 * a->y[i] + h10 * h * a->f[i] + h01 * b->y[i] + h11 * h * b->f[i];
}

/* The strut force or the valve flow at state y in the current mode. */
static double
strut_quantity(struct mrlg_impact_ws *ws, int what, const double y[])
{
	struct mrlg_strut_rates sr;
	double Ft;

	if (mrlg_impact_strut_at(ws, y, &sr, &Ft) != 0)
		return 0.0;
	return what == -1 ? sr.Fs : sr.Q;
}

static double
step_event_fn(double t, void *arg)
{
	struct step_fn *sf = arg;
	double y[MRLG_IMPACT_NY_MAX];

	mrlg_impact_hermite(sf->ws->ny, sf->a, sf->b, t, y);
	return event_value(sf->ws, sf->what, y);
}

static double
step_neg_quantity_fn(double t, void *arg)
{
	struct step_fn *sf = arg;
	double y[MRLG_IMPACT_NY_MAX];

	mrlg_impact_hermite(sf->ws->ny, sf->a, sf->b, t, y);
	return -strut_quantity(sf->ws, sf->what, y);
}

/* One stepper step from point a to time t: the exact solution (to the
 * stepper's local error) where the interpolant is not good enough. */
static int
step_to(struct mrlg_impact_ws *ws, const struct mrlg_impact_point *a, double t,
    struct mrlg_impact_point *out)
{
	size_t n = ws->ny * sizeof *out->y;

	memcpy(out->y, a->y, n);
	out->t = t;
	if (t == a->t) {
		memcpy(out->f, a->f, n);
		return 0;
	}
	mrlg_impact_step_reset(ws);
	return mrlg_impact_step_apply(ws, a->t, t - a->t, out->y, a->f, out->f);
}

/* Locate the crossing of event k inside the step a-b (its value at a and b
 * have opposite signs) and leave the state there in *ev.  Returns 0, or 1
 * (with *ev = *b) when the event starts the step on its boundary and the
 * interpolant shows no excursion to bracket: the step is too long to see
 * the event leave and come back, and should be shortened. */
static int
locate(struct mrlg_impact_ws *ws, int k, const struct mrlg_impact_point *a,
    const struct mrlg_impact_point *b, struct mrlg_impact_point *ev)
{
	struct step_fn sf = { ws, a, b, k };
	gsl_function F = { step_event_fn, &sf };
	double lo = a->t, hi = b->t, t, g, dg, eps, tn;
	struct mrlg_impact_point p, q;
	int i, j, status, have;

	/* An event that starts the step exactly on its boundary (the stroke
	 * of a strut let go at top-out is 0) and ends across it has gone out
	 * and come back inside the step: bracket the return from the interior
	 * point farthest out.  Without this the event was put at the end of
	 * the step, where the stroke had gone negative, and locking there
	 * moved the masses (0.2 J off the energy books). */
	g = step_event_fn(lo, &sf);
	dg = step_event_fn(hi, &sf);
	if (g == 0.0 && dg != 0.0) {
		double best = 0.0, tb = lo, x, gx;

		for (i = 1; i < 16; i++) {
			x = a->t + i / 16.0 * (b->t - a->t);
			gx = step_event_fn(x, &sf);
			if (gx * dg < best) {
				best = gx * dg;
				tb = x;
			}
		}
		if (best == 0.0) {
			*ev = *b;
			return 1;
		}
		lo = tb;
		g = step_event_fn(lo, &sf);
	}
	/* Brent on the Hermite interpolant, to well below 1e-9 s. */
	if (!(g * dg < 0.0)) {
		*ev = *b;
		return 0;
	}
	gsl_root_fsolver_set(ws->root, &F, lo, hi);
	t = 0.5 * (lo + hi);
	for (i = 0; i < 100; i++) {
		if (gsl_root_fsolver_iterate(ws->root) != GSL_SUCCESS)
			break;
		t = gsl_root_fsolver_root(ws->root);
		lo = gsl_root_fsolver_x_lower(ws->root);
		hi = gsl_root_fsolver_x_upper(ws->root);
		status = gsl_root_test_interval(lo, hi, 1e-13, 0.0);
		if (status == GSL_SUCCESS)
			break;
	}
	/* Newton on the stepper's own solution: one step from a to the
	 * estimate gives the state there to the stepper's local error, and
	 * the event's rate along the flow comes from a directional
	 * difference.  It stops once the correction is below 1e-13 s, or
	 * falls back to the last good point if it would leave the step. */
	have = 0;
	for (i = 0; i < 4; i++) {
		if (step_to(ws, a, t, &p) != 0)
			break;
		have = 1;
		g = event_value(ws, k, p.y);
		eps = 1e-7 * (b->t - a->t);
		for (j = 0; j < ws->ny; j++)
			q.y[j] = p.y[j] + eps * p.f[j];
		dg = (event_value(ws, k, q.y) - g) / eps;
		tn = dg != 0.0 ? t - g / dg : t;
		if (!isfinite(tn) || tn < a->t || tn > b->t ||
		    fabs(tn - t) > 0.1 * (b->t - a->t) || fabs(tn - t) < 1e-13)
			break;
		t = tn;
		have = 0;
	}
	if (!have && step_to(ws, a, t, &p) == 0)
		have = 1;
	if (have) {
		*ev = p;
		return 0;
	}
	ev->t = t;
	mrlg_impact_hermite(ws->ny, a, b, t, ev->y);
	mrlg_impact_rhs(t, ev->y, ev->f, ws);
	return 0;
}

int
mrlg_impact_events_find(struct mrlg_impact_run_state *r, const struct mrlg_impact_point *a,
    struct mrlg_impact_point *b, double hmin, int *k_ev)
{
	struct mrlg_impact_ws *ws = r->ws;
	struct mrlg_impact_point pe;
	unsigned armed = events_armed(r);
	int k, sd, located = 0, rc = -1, side[MRLG_IMPACT_NEV];
	double t_ev = b->t, g[MRLG_IMPACT_NEV];

	*k_ev = -1;
	memcpy(side, r->side, sizeof side);
	events_values(ws, armed, b->y, &r->end, &rc, g);
	for (k = 0; k < MRLG_IMPACT_NEV; k++) {
		if (!(armed >> k & 1u))
			continue;
		sd = sign_of(g[k], r->side[k]);
		if (sd == r->side[k])
			continue;
		if (event_dir[k] != 0 && sd != event_dir[k]) {
			r->side[k] = sd;	/* a crossing the other way */
			continue;
		}
		/* Locating runs the RHS elsewhere: the strut kept at b is gone. */
		located = 1;
		if (locate(ws, k, a, b, &pe) != 0 && b->t - a->t > 64.0 * hmin) {
			memcpy(r->side, side, sizeof side);
			r->end.kept = 0;
			return 1;
		}
		if (*k_ev < 0 || pe.t < t_ev) {
			*k_ev = k;
			t_ev = pe.t;
			*b = pe;
			/* Later events are looked at again from here. */
			events_values(ws, armed, b->y, &r->end, &rc, g);
		}
	}
	r->end.kept = !located && rc == 0 && r->end.kept;
	return 0;
}

int
mrlg_impact_event_apply(struct mrlg_impact_run_state *r, int k, struct mrlg_impact_point *p,
    int *done, char **cause)
{
	struct mrlg_impact_ws *ws = r->ws;
	struct mrlg_impact_result *res = r->res;
	const struct mrlg_impact_params *ip = ws->ip;
	double *y = p->y;

	switch (k) {
	case EV_BREAK:
		if (res->td < 0.0)
			res->td = p->t;
		ws->mode = MRLG_IMPACT_FREE;
		break;
	case EV_TOP: {
		double v = (ip->mp * y[Y_VP] + ip->mw * y[Y_VW]) / ws->M;
		double sd = y[Y_VP] - y[Y_VW];

		if (res->t_topout < 0.0)
			res->t_topout = p->t;
		res->E_topout += 0.5 * ip->mp * ip->mw / ws->M * sd * sd;
		y[Y_ZP] = y[Y_ZW];
		y[Y_VP] = v;
		y[Y_VW] = v;
		/* A stop that would have to push cannot hold: the strut goes
		 * on compressing from rest at once. */
		ws->mode = event_value(ws, EV_BREAK, y) > 0.0 ? MRLG_IMPACT_LOCKED :
		    MRLG_IMPACT_FREE;
		break;
	}
	case EV_SMAX:
		r->smax_found = 1;
		res->t_s_max = p->t;
		res->s_max = y[Y_ZP] - y[Y_ZW];
		res->s_stop = res->s_max;
		res->E_absorbed = r->E0 - mrlg_impact_mech_energy(ip, y) - res->E_topout;
		r->Fs_comp = res->Fs_max;
		if (r->opts->end == MRLG_IMPACT_END_STROKE) {
			res->stop = MRLG_IMPACT_STOP_STROKE;
			*done = 1;
		}
		break;
	case EV_GROUND:
		if (y[Y_VW] < 0.0 && res->t_liftoff < 0.0)
			res->t_liftoff = p->t;
		if (y[Y_VW] < 0.0 && r->smax_found && r->opts->end == MRLG_IMPACT_END_REBOUND) {
			res->stop = MRLG_IMPACT_STOP_LIFTOFF;
			*done = 1;
		}
		break;
	case EV_APEX:
		res->stop = MRLG_IMPACT_STOP_REBOUND;
		*done = 1;
		break;
	case EV_CAV:
		if (res->t_cav < 0.0)
			res->t_cav = p->t;
		ws->cav = 1;
		y[Y_VC] = 0.0;
		break;
	case EV_FILL:
		ws->cav = 0;
		y[Y_VC] = 0.0;
		break;
	case EV_BOTTOM:
		res->bottomed = 1;
		*done = 1;
		return mrlg_error(cause, "impact: the strut bottoms at t = %.6f s "
		    "(stroke %.2f mm reaches the usable %.2f mm%s)", p->t,
		    1e3 * (y[Y_ZP] - y[Y_ZW]), 1e3 * ws->s_lim,
		    ws->s_lim == mrlg_strut_chamber2_limit(ws->st) ?
		    ": chamber 2 is emptied" : "");
	}
	mrlg_impact_rhs(p->t, y, p->f, ws);
	mrlg_impact_step_reset(ws);
	/* The event just handled starts on its far side; a newly armed one
	 * starts where it is. */
	mrlg_impact_events_reset(r, y);
	if (k == EV_BREAK || k == EV_TOP) {
		r->side[EV_TOP] = 1;
		r->side[EV_SMAX] = 1;
		r->side[EV_BREAK] = 1;
	}
	if (k == EV_GROUND)
		r->side[EV_GROUND] = y[Y_VW] < 0.0 ? -1 : 1;
	if (k == EV_SMAX)
		r->side[EV_APEX] = sign_of(y[Y_VP], 1);
	if (k == EV_CAV || k == EV_FILL) {
		r->side[EV_CAV] = 1;
		r->side[EV_FILL] = 1;
	}
	return 0;
}

/* Brent's minimiser on the negated quantity over the step's interpolant. */
void
mrlg_impact_refine_peak(struct mrlg_impact_ws *ws, int what, const struct mrlg_impact_point *a,
    const struct mrlg_impact_point *b, double *v, double *t)
{
	struct step_fn sf = { ws, a, b, what };
	gsl_function F = { step_neg_quantity_fn, &sf };
	double fa = step_neg_quantity_fn(a->t, &sf), fb = step_neg_quantity_fn(b->t, &sf);
	double best = INFINITY, tb = a->t, x, fx, lo, hi;
	int i;

	for (i = 1; i < 4; i++) {
		x = a->t + 0.25 * i * (b->t - a->t);
		fx = step_neg_quantity_fn(x, &sf);
		if (fx < best) {
			best = fx;
			tb = x;
		}
	}
	if (!(best < fa && best < fb))
		return;
	if (gsl_min_fminimizer_set_with_values(ws->min, &F, tb, best, a->t, fa, b->t, fb) !=
	    GSL_SUCCESS)
		return;
	for (i = 0; i < 60; i++) {
		if (gsl_min_fminimizer_iterate(ws->min) != GSL_SUCCESS)
			break;
		lo = gsl_min_fminimizer_x_lower(ws->min);
		hi = gsl_min_fminimizer_x_upper(ws->min);
		if (gsl_min_test_interval(lo, hi, 1e-12, 0.0) == GSL_SUCCESS)
			break;
	}
	fx = gsl_min_fminimizer_f_minimum(ws->min);
	if (-fx > *v) {
		*v = -fx;
		*t = gsl_min_fminimizer_x_minimum(ws->min);
	}
}
