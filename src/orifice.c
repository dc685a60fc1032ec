/* orifice.c - the passive orifice strut and its area tuning: a closed-form
 * first area, a bracket of the kink of the peak force, and a secant search
 * on the kink's two smooth branches. */
#include <config.h>

#include <math.h>
#include <stdlib.h>

#include "error.h"
#include "orifice.h"

#define MAX_EVALS	40	/* impact runs; a search takes about ten */
#define TOL		1e-4	/* the width of the final bracket on ln A */
#define STEP0		0.3	/* the first bracketing step on ln A (a factor 1.35) */
/* A run's peak is at the end of the compression stroke when it comes in
 * the stroke's last 2 % of time or later (it is some 1e-4 of it before the
 * end on that branch, and half the stroke before it on the other). */
#define LATE		0.02
/* A run this long rings on a soft orifice (the stroke stops and goes on):
 * it counts as a too large area. */
#define TUNE_MAX_STEPS	20000

double
mrlg_orifice_k(double rho, double Cd, double A)
{
	return rho / (2.0 * Cd * Cd * A * A);
}

void
mrlg_orifice_control(struct mrlg_control *c, double rho, double Cd, double A)
{
	*c = (struct mrlg_control){
		.strategy = MRLG_CONTROL_PASSIVE, .kor = mrlg_orifice_k(rho, Cd, A),
		.klam = mrlg_orifice_k(rho, Cd, A) * MRLG_ORIFICE_Q_LAM,
	};
}

double
mrlg_orifice_estimate(const struct mrlg_strut *st, double F, double Q, double rho, double Cd)
{
	/* Fs = P1 a2o + ΔP a2i with P1 still near its preload at the peak
	 * flow; a preload above F leaves the whole force to the orifice. */
	double dP = (F - st->Pa0 * st->a2o) / st->a2i;

	if (!(dP > 0.0))
		dP = F / st->a2i;
	return Q / Cd * sqrt(rho / (2.0 * dP));
}

/* One impact of the search: where its peak force falls. */
struct point {
	double x;	/* ln A */
	double F;	/* the peak strut force, N (when ok) */
	int side;	/* -1: the peak is at the flow's peak, the orifice too small;
			 * +1: at the end of the stroke, or the run bottomed or
			 * failed: too large */
	int ok;		/* the run finished */
};

/* The search's state: the bracket xl < kink < xr and the finished runs
 * nearest the kink on each side (l[0] and r[0] the nearest). */
struct tune {
	struct mrlg_impact_ws *ws;
	const struct mrlg_strut *st;
	struct mrlg_impact_params ip;
	struct mrlg_control ctl;
	double rho, Cd;
	struct mrlg_orifice_result *res;
	double xl, xr;
	int have_l, have_r;
	struct point l[2], r[2];
	int nl, nr;
};

static struct point
eval_at(struct tune *t, double x)
{
	struct mrlg_impact_result r;
	struct mrlg_impact_opts o;
	struct point p = { x, 0.0, 1, 0 };

	mrlg_orifice_control(&t->ctl, t->rho, t->Cd, exp(x));
	t->ip.control = &t->ctl;
	/* To the first rebound, not the end of the stroke: a soft orifice
	 * lets the stroke stop and go on (the gear rings), its peak later. */
	mrlg_impact_opts_default(&o);
	o.max_steps = TUNE_MAX_STEPS;
	mrlg_impact_result_init(&r);
	p.ok = mrlg_impact_run(t->ws, t->st, &t->ip, &o, &r, NULL) == 0 && r.t_s_max > 0.0;
	t->res->evals++;
	t->res->steps += r.nsteps;
	if (p.ok) {
		p.F = r.Fs_max;
		p.side = r.t_s_max - r.t_Fs_max > LATE * r.t_s_max ? -1 : 1;
	}
	mrlg_impact_result_free(&r);
	return p;
}

/* Evaluate at x, which is nearer the kink than every point of its side. */
static int
add_at(struct tune *t, double x)
{
	struct point p = eval_at(t, x);

	if (p.side < 0) {
		t->xl = x;
		t->have_l = 1;
		t->l[1] = t->l[0];
		t->l[0] = p;
		t->nl += t->nl < 2;
	} else {
		t->xr = x;
		t->have_r = 1;
		if (p.ok) {
			t->r[1] = t->r[0];
			t->r[0] = p;
			t->nr += t->nr < 2;
		}
	}
	return p.side;
}

/* The kink of the two branches' secant lines; 0 when they do not make a V. */
static int
kink(const struct tune *t, double *x)
{
	const struct point *l = t->l, *r = t->r;
	double sl, sr;

	if (t->nl < 2 || t->nr < 2)
		return 0;
	sl = (l[0].F - l[1].F) / (l[0].x - l[1].x);
	sr = (r[0].F - r[1].F) / (r[0].x - r[1].x);
	if (!(sl < 0.0 && sr > 0.0))
		return 0;
	*x = (r[0].F - l[0].F + sl * l[0].x - sr * r[0].x) / (sl - sr);
	return isfinite(*x);
}

int
mrlg_orifice_tune(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double rho, double Cd, double Q,
    struct mrlg_orifice_result *res, char **cause)
{
	struct tune t = { .ws = ws, .st = st, .ip = *ip, .rho = rho, .Cd = Cd, .res = res };
	double lo = log(MRLG_ORIFICE_A_MIN), hi = log(MRLG_ORIFICE_A_MAX), x, step = STEP0;
	double w, w1 = HUGE_VAL, w2 = HUGE_VAL;
	const struct point *best = NULL;
	int side;

	res->evals = 0;
	res->steps = 0;
	if (!(Q > 0.0))
		Q = st->a2i * ip->vsink;
	res->A0 = mrlg_orifice_estimate(st, mrlg_control_bound(st, ip, 1.0, NULL), Q, rho, Cd);
	x = fmin(hi, fmax(lo, log(res->A0)));

	/* The bracket: from the estimate outwards in doubling steps until the
	 * peak changes branch or the range ends. */
	for (side = add_at(&t, x); !(t.have_l && t.have_r); step *= 2.0) {
		if ((side < 0 && x >= hi) || (side > 0 && x <= lo))
			break;
		x = side < 0 ? fmin(hi, x + step) : fmax(lo, x - step);
		side = add_at(&t, x);
	}

	/* The search: at the kink of the branches' secant lines, or halfway
	 * while they are not known, when their kink is out of the bracket or
	 * when the bracket has not halved in two runs (a stale line, its
	 * points far from the kink, keeps the kink on one side). */
	while (t.have_l && t.have_r && (w = t.xr - t.xl) > TOL && res->evals < MAX_EVALS) {
		if (w > 0.5 * w2 || !kink(&t, &x) || !(x > t.xl && x < t.xr))
			x = t.xl + 0.5 * w;
		/* At least nearly TOL from both ends: a kink known to about
		 * TOL then takes one or two runs to close the bracket. */
		if (w > 2.0 * TOL)
			x = fmin(t.xr - 0.9 * TOL, fmax(t.xl + 0.9 * TOL, x));
		else
			x = t.xl + 0.5 * w;
		w2 = w1;
		w1 = w;
		add_at(&t, x);
	}
	/* The least peak is at one of the two runs nearest the kink (or at
	 * the end of the range the peak falls towards). */
	if (t.nl > 0)
		best = &t.l[0];
	if (t.nr > 0 && (best == NULL || t.r[0].F < best->F))
		best = &t.r[0];
	if (best == NULL)
		return mrlg_error(cause, "passive strut: every orifice area from %g to %g mm2 "
		    "bottoms the strut", MRLG_ORIFICE_A_MIN * 1e6, MRLG_ORIFICE_A_MAX * 1e6);
	res->A = exp(best->x);
	res->Fs_max = best->F;
	return 0;
}
