/* kink.c - bracket and false-position search for the kink of a V of two
 * smooth branches, an impact run's early and late peaks (kink.h). */
#include <config.h>

#include <math.h>
#include <stddef.h>

#include "kink.h"

/* How far past the secant's root of its last two runs the bracket steps
 * while on one branch, a fraction of the way there: far enough to cross
 * the kink when the difference of the peaks bends a little. */
#define OVERSHOOT 0.25

/* Where a run's early peak ends and its late one begins: halfway from the
 * flow's peak to the end of the stroke, s. */
static double
early_end(const struct mrlg_impact_result *r)
{
	return 0.5 * (r->t_Qmax + r->t_s_max);
}

struct mrlg_kink_point
mrlg_kink_run_point(double x, const struct mrlg_impact_result *r)
{
	struct mrlg_kink_point p = { x, r->Fs_max, NAN, -1, 1 };
	double ts = early_end(r), E = -HUGE_VAL, L = -HUGE_VAL;
	size_t i;

	if (!(r->Q_max > 0.0))
		return p;
	for (i = 0; i < r->n; i++) {
		if (r->series[i].t <= ts)
			E = fmax(E, r->series[i].Fs);
		else
			L = fmax(L, r->series[i].Fs);
	}
	/* The peak itself as the run located it, between steps. */
	if (r->t_Fs_max < ts) {
		E = r->Fs_max;
	} else {
		L = r->Fs_max;
		p.side = 1;
	}
	if (E > -HUGE_VAL && L > -HUGE_VAL)
		p.g = E - L;
	return p;
}

/* One side of the kink: the bracket's end there and the finished runs
 * nearest the kink (p[0] the nearest). */
struct branch {
	double x;	/* the bracket's end, when have */
	int have;
	struct mrlg_kink_point p[2];
	int n;		/* runs in p */
	double g;	/* p[0].g, scaled down each time the other side's end
			   moves twice running (Anderson-Bjorck) */
};

/* The search's state: the falling branch (side -1, below the kink) and
 * the rising one (+1, above it). */
struct kink {
	mrlg_kink_eval_fn eval;
	void *arg;
	unsigned evals;
	struct branch b[2];
	int last;	/* the side of the last run (0: none yet) */
};

/* Run at x, which is nearer the kink than every run of its side; its side. */
static int
add_at(struct kink *k, double x)
{
	struct mrlg_kink_point p = k->eval(k->arg, x);
	struct branch *b = &k->b[p.side > 0];
	double m = 0.5;

	k->evals++;
	/* The other end kept twice running weighs less in the next false
	 * position, which would otherwise creep up on the kink from here: by
	 * as much less as this run came nearer the kink than the last. */
	if (p.side == k->last) {
		if (p.ok && b->n > 0 && 1.0 - p.g / b->p[0].g > 0.0)
			m = 1.0 - p.g / b->p[0].g;
		k->b[p.side < 0].g *= m;
	}
	k->last = p.side;
	b->x = x;
	b->have = 1;
	if (p.ok) {
		b->p[1] = b->p[0];
		b->p[0] = p;
		b->n += b->n < 2;
		b->g = p.g;
	}
	return p.side;
}

/* Whether a branch's two runs nearest the kink slope the wrong way (the
 * falling one up, the rising one down). */
static int
not_v(const struct kink *k)
{
	const struct mrlg_kink_point *p;
	double slope;
	int i;

	for (i = 0; i < 2; i++) {
		if (k->b[i].n < 2)
			continue;
		p = k->b[i].p;
		slope = (p[0].F - p[1].F) / (p[0].x - p[1].x);
		if (!((i ? slope : -slope) > 0.0))
			return 1;
	}
	return 0;
}

/* The root of the line through (a, ga) and (b, gb) into *x; 0 when it has
 * none. */
static int
root(double a, double ga, double b, double gb, double *x)
{
	*x = a + (b - a) * ga / (ga - gb);
	return isfinite(*x);
}

/* The next bracketing run from the last, x, on side: a step on, or, when
 * the side's two runs tell the difference of the peaks, OVERSHOOT past the
 * root of their line if that is nearer. */
static double
bracket_next(const struct kink *k, int side, double x, double step)
{
	const struct branch *b = &k->b[side > 0];
	double xs, d = step;

	if (b->n == 2 && -side * b->p[0].g > 0.0 && -side * b->p[1].g > 0.0 &&
	    root(b->p[0].x, b->p[0].g, b->p[1].x, b->p[1].g, &xs) && -side * (xs - x) > 0.0)
		d = fmin(step, (1.0 + OVERSHOOT) * fabs(xs - x));
	return x - side * d;
}

/* The false position of the kink from the two branches' runs nearest it,
 * into *x; 0 when their differences do not tell it (one is not known, as
 * when the valve held the strut closed, or is 0). */
static int
false_position(const struct kink *k, double *x)
{
	const struct branch *l = &k->b[0], *r = &k->b[1];

	return l->n > 0 && r->n > 0 && l->g > 0.0 && r->g < 0.0 &&
	    root(l->p[0].x, l->g, r->p[0].x, r->g, x);
}

int
mrlg_kink_search(const struct mrlg_kink_spec *spec, mrlg_kink_eval_fn eval, void *arg,
    struct mrlg_kink_point *best, unsigned *evals)
{
	struct kink k = { .eval = eval, .arg = arg };
	struct branch *l = &k.b[0], *r = &k.b[1];
	double lo = spec->lo, hi = spec->hi, tol = spec->tol, step = spec->step, w;
	double w1 = HUGE_VAL, w2 = HUGE_VAL, w3 = HUGE_VAL, x = fmin(hi, fmax(lo, spec->x0));
	const struct mrlg_kink_point *b = NULL;
	int side;

	/* The bracket: from the guess outwards in doubling steps (or a
	 * shorter one past where the branch's last two runs put the kink)
	 * until the peak changes branch or the range ends. */
	for (side = add_at(&k, x); !(l->have && r->have); step *= 2.0) {
		if ((side < 0 && x >= hi) || (side > 0 && x <= lo) || (spec->v_only && not_v(&k)))
			break;
		x = fmin(hi, fmax(lo, bracket_next(&k, side, x, step)));
		side = add_at(&k, x);
	}

	/* The search: at the false position, or halfway while it is not
	 * known, when it is out of the bracket or when the bracket has not
	 * halved in three runs (the difference of the peaks is far from a
	 * line).  One within tol of the nearer end is taken on past itself,
	 * away from that end, by tol / 2 but no further than tol from it: a
	 * kink known that well then closes the bracket in this run. */
	while (l->have && r->have && (w = r->x - l->x) > tol && k.evals < spec->max_evals) {
		if (spec->v_only && not_v(&k))
			break;
		if (w > 0.5 * w3 || !false_position(&k, &x) || !(x > l->x && x < r->x))
			x = l->x + 0.5 * w;
		if (x - l->x < r->x - x) {
			if (x - l->x < tol)
				x = fmin(x + 0.5 * tol, l->x + tol);
		} else if (r->x - x < tol) {
			x = fmax(x - 0.5 * tol, r->x - tol);
		}
		w3 = w2;
		w2 = w1;
		w1 = w;
		add_at(&k, x);
	}
	*evals = k.evals;
	if (spec->v_only && not_v(&k))
		return 1;
	/* The least peak is at one of the two runs nearest the kink (or at
	 * the end of the range the peak falls towards). */
	if (l->n > 0)
		b = &l->p[0];
	if (r->n > 0 && (b == NULL || r->p[0].F < b->F))
		b = &r->p[0];
	if (b == NULL)
		return -1;
	*best = *b;
	return 0;
}
