/* test-kink.c - the kink search of kink.h on V's of known kink: found to
 * its tolerance in few runs from guesses on either side and far off, by
 * bisection when the runs tell no difference of the peaks, past runs that
 * fail, at the end of the range the kink lies beyond; no V and no finished
 * run reported as such; and a run's point read off its time series. */
#include <config.h>

#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "kink.h"

/* A V: the early peak 50 e^-x falling, the late 20 e^x rising (slope
 * 1 / 5 of the early's at the kink, x* = ln 2.5 / 2), or, "no V", a late
 * peak 60 e^(-x / 5) that falls too.  Runs at x above fail_above fail; no_g
 * hides the difference of the peaks. */
struct vee {
	int no_v, no_g;
	double fail_above;
	unsigned runs;
};

#define X_KINK	(0.5 * log(2.5))

static double
early(double x)
{
	return 50.0 * exp(-x);
}

static double
late(const struct vee *v, double x)
{
	return v->no_v ? 60.0 * exp(-0.2 * x) : 20.0 * exp(x);
}

static struct mrlg_kink_point
vee_at(void *arg, double x)
{
	struct vee *v = arg;
	double E = early(x), L = late(v, x);
	struct mrlg_kink_point p = { x, fmax(E, L), v->no_g ? NAN : E - L, E > L ? -1 : 1, 1 };

	v->runs++;
	if (x > v->fail_above)
		p = (struct mrlg_kink_point){ x, 0.0, NAN, 1, 0 };
	return p;
}

static const struct mrlg_kink_spec spec0 = {
	.lo = -3.0, .hi = 3.0, .step = 0.3, .tol = 1e-4, .max_evals = 60,
};

/* The kink from x0 within tol, the best a finished run at it, in at most
 * max_runs runs. */
static void
check_found(struct vee *v, double x0, unsigned max_runs, const char *what)
{
	struct mrlg_kink_spec spec = spec0;
	struct mrlg_kink_point best;
	unsigned evals = 0;
	char buf[160];
	int rc;

	spec.x0 = x0;
	v->runs = 0;
	rc = mrlg_kink_search(&spec, vee_at, v, &best, &evals);
	snprintf(buf, sizeof buf, "%s, from %g: found", what, x0);
	check_true(rc == 0, buf);
	if (rc != 0)
		return;
	snprintf(buf, sizeof buf, "%s, from %g: the kink to tol (%u runs)", what, x0, evals);
	check_abs(best.x, X_KINK, spec.tol, buf);
	snprintf(buf, sizeof buf, "%s, from %g: the best is the run there", what, x0);
	check_true(best.ok && best.F == fmax(early(best.x), late(v, best.x)), buf);
	snprintf(buf, sizeof buf, "%s, from %g: %u runs, counted as made, at most %u", what, x0,
	    evals, max_runs);
	check_true(evals == v->runs && evals <= max_runs, buf);
}

static void
test_vee(void)
{
	struct vee v = { .fail_above = HUGE_VAL };
	static const double x0[] = { 0.3, 0.6, X_KINK, -3.0, 3.0 };
	static const unsigned most[] = { 6, 6, 6, 10, 10 };
	size_t i;

	for (i = 0; i < sizeof x0 / sizeof x0[0]; i++)
		check_found(&v, x0[i], most[i], "a V");
	/* Bisection alone: a 0.3 bracket halved to 1e-4 takes 12 runs. */
	v.no_g = 1;
	check_found(&v, 0.3, 16, "a V, its runs telling no difference of the peaks");
	v.no_g = 0;
	v.fail_above = 1.0;
	check_found(&v, 2.5, 10, "a V, every run above 1 failing");
}

/* The kink beyond the range: the end it lies beyond, in a run or two. */
static void
test_end(void)
{
	struct vee v = { .fail_above = HUGE_VAL };
	struct mrlg_kink_spec spec = spec0;
	struct mrlg_kink_point best;
	unsigned evals;

	spec.hi = 0.2;
	spec.x0 = 0.0;
	check_true(mrlg_kink_search(&spec, vee_at, &v, &best, &evals) == 0 && best.x == spec.hi &&
	    best.side < 0, "the kink above the range: the top of the range, on the falling branch");
	spec = spec0;
	spec.lo = 0.7;
	spec.x0 = 1.0;
	check_true(mrlg_kink_search(&spec, vee_at, &v, &best, &evals) == 0 && best.x == spec.lo &&
	    best.side > 0, "the kink below the range: the bottom of the range, on the rising branch");
}

/* A late peak that falls too is no V: v_only gives up; no finished run at
 * all is -1. */
static void
test_refused(void)
{
	struct vee v = { .no_v = 1, .fail_above = HUGE_VAL };
	struct mrlg_kink_spec spec = spec0;
	struct mrlg_kink_point best;
	unsigned evals;

	spec.x0 = 2.0;
	spec.v_only = 1;
	check_true(mrlg_kink_search(&spec, vee_at, &v, &best, &evals) == 1,
	    "a late peak falling too: no V (1)");
	v.no_v = 0;
	v.fail_above = -HUGE_VAL;
	check_true(mrlg_kink_search(&spec, vee_at, &v, &best, &evals) == -1,
	    "every run failing: -1");
}

/* A run's point: the flow peaks at 0.02 s and the stroke ends at 0.10 s,
 * so the early peak is the largest force up to 0.06 s. */
static void
test_run_point(void)
{
	struct mrlg_impact_sample rows[] = {
		{ .t = 0.00, .Fs = 0.0 }, { .t = 0.02, .Fs = 900.0 }, { .t = 0.04, .Fs = 700.0 },
		{ .t = 0.06, .Fs = 600.0 }, { .t = 0.08, .Fs = 800.0 }, { .t = 0.10, .Fs = 950.0 },
	};
	struct mrlg_impact_result r = {
		.Q_max = 1e-3, .t_Qmax = 0.02, .t_s_max = 0.10, .Fs_max = 960.0, .t_Fs_max = 0.099,
		.series = rows, .n = sizeof rows / sizeof rows[0],
	};
	struct mrlg_kink_point p = mrlg_kink_run_point(1.5, &r);

	check_true(p.x == 1.5 && p.ok && p.F == 960.0 && p.side == 1,
	    "run point: a peak after halfway to the end of the stroke is late");
	check_abs(p.g, 900.0 - 960.0, 1e-12, "run point: early less late, the late as located, N");
	rows[5].Fs = 850.0;
	r.Fs_max = 910.0;
	r.t_Fs_max = 0.021;
	p = mrlg_kink_run_point(1.5, &r);
	check_true(p.side == -1, "run point: a peak before halfway is early");
	check_abs(p.g, 910.0 - 850.0, 1e-12, "run point: early as located less late, N");
	r.Q_max = 0.0;
	p = mrlg_kink_run_point(1.5, &r);
	check_true(p.side == -1 && isnan(p.g), "run point: no flow (the valve held the strut "
	    "closed) is early, no difference told");
}

int
main(void)
{
	test_vee();
	test_end();
	test_refused();
	test_run_point();
	return check_done();
}
