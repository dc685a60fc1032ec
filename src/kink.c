/* kink.c - bracket and secant search for the kink of a V of two smooth
 * branches (kink.h). */
#include <config.h>

#include <math.h>
#include <stddef.h>

#include "kink.h"

/* The search's state: the bracket xl < kink < xr and the finished runs
 * nearest the kink on each side (l[0] and r[0] the nearest). */
struct kink {
	mrlg_kink_eval_fn eval;
	void *arg;
	unsigned evals;
	double xl, xr;
	int have_l, have_r;
	struct mrlg_kink_point l[2], r[2];
	int nl, nr;
};

/* Run at x, which is nearer the kink than every run of its side; its side. */
static int
add_at(struct kink *k, double x)
{
	struct mrlg_kink_point p = k->eval(k->arg, x);

	k->evals++;
	if (p.side < 0) {
		k->xl = x;
		k->have_l = 1;
		if (p.ok) {
			k->l[1] = k->l[0];
			k->l[0] = p;
			k->nl += k->nl < 2;
		}
	} else {
		k->xr = x;
		k->have_r = 1;
		if (p.ok) {
			k->r[1] = k->r[0];
			k->r[0] = p;
			k->nr += k->nr < 2;
		}
	}
	return p.side;
}

/* Whether a branch's two runs nearest the kink slope the wrong way. */
static int
not_v(const struct kink *k)
{
	const struct mrlg_kink_point *l = k->l, *r = k->r;

	return (k->nl == 2 && !((l[0].F - l[1].F) / (l[0].x - l[1].x) < 0.0)) ||
	    (k->nr == 2 && !((r[0].F - r[1].F) / (r[0].x - r[1].x) > 0.0));
}

/* The kink of the two branches' secant lines; 0 when they do not make a V. */
static int
kink_of_lines(const struct kink *k, double *x)
{
	const struct mrlg_kink_point *l = k->l, *r = k->r;
	double sl, sr;

	if (k->nl < 2 || k->nr < 2)
		return 0;
	sl = (l[0].F - l[1].F) / (l[0].x - l[1].x);
	sr = (r[0].F - r[1].F) / (r[0].x - r[1].x);
	if (!(sl < 0.0 && sr > 0.0))
		return 0;
	*x = (r[0].F - l[0].F + sl * l[0].x - sr * r[0].x) / (sl - sr);
	return isfinite(*x);
}

int
mrlg_kink_search(const struct mrlg_kink_spec *spec, mrlg_kink_eval_fn eval, void *arg,
    struct mrlg_kink_point *best, unsigned *evals)
{
	struct kink k = { .eval = eval, .arg = arg };
	double lo = spec->lo, hi = spec->hi, tol = spec->tol, step = spec->step, w;
	double w1 = HUGE_VAL, w2 = HUGE_VAL, x = fmin(hi, fmax(lo, spec->x0));
	const struct mrlg_kink_point *b = NULL;
	int side;

	/* The bracket: from the guess outwards in doubling steps until the
	 * peak changes branch or the range ends. */
	for (side = add_at(&k, x); !(k.have_l && k.have_r); step *= 2.0) {
		if ((side < 0 && x >= hi) || (side > 0 && x <= lo) || (spec->v_only && not_v(&k)))
			break;
		x = side < 0 ? fmin(hi, x + step) : fmax(lo, x - step);
		side = add_at(&k, x);
	}

	/* The search: at the kink of the branches' secant lines, or halfway
	 * while they are not known, when their kink is out of the bracket or
	 * when the bracket has not halved in two runs (a stale line, its
	 * points far from the kink, keeps the kink on one side). */
	while (k.have_l && k.have_r && (w = k.xr - k.xl) > tol && k.evals < spec->max_evals) {
		if (spec->v_only && not_v(&k))
			break;
		if (w > 0.5 * w2 || !kink_of_lines(&k, &x) || !(x > k.xl && x < k.xr))
			x = k.xl + 0.5 * w;
		/* At least nearly tol from both ends: a kink known to about
		 * tol then takes one or two runs to close the bracket. */
		if (w > 2.0 * tol)
			x = fmin(k.xr - 0.9 * tol, fmax(k.xl + 0.9 * tol, x));
		else
			x = k.xl + 0.5 * w;
		w2 = w1;
		w1 = w;
		add_at(&k, x);
	}
	*evals = k.evals;
	if (spec->v_only && not_v(&k))
		return 1;
	/* The least peak is at one of the two runs nearest the kink (or at
	 * the end of the range the peak falls towards). */
	if (k.nl > 0)
		b = &k.l[0];
	if (k.nr > 0 && (b == NULL || k.r[0].F < b->F))
		b = &k.r[0];
	if (b == NULL)
		return -1;
	*best = *b;
	return 0;
}
