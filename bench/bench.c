/* bench.c - make bench: how fast and how accurate the impact engine is.
 *
 * Prints medians over repeated runs of one worst-case impact (per odeiv2
 * method, the measurement behind the default), the impact-based design flow
 * (gap tuning, soft and very soft best yield stress), and a sweep of 10,000
 * impacts on all processors against the same sweep on one, with step and RHS
 * counts and the error against a tight-tolerance run.  Wall-clock times. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "gaptune.h"
#include "impact.h"
#include "sweep.h"

#define NSWEEP	10000

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

static double
median(double *v, int n)
{
	qsort(v, n, sizeof *v, cmp_double);
	return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void
die(const char *what, char *cause)
{
	fprintf(stderr, "mrlg-bench: %s: %s\n", what, cause != NULL ? cause : "failed");
	exit(1);
}

/* Median time of one impact with these options, over reps runs. */
static double
time_impact(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, const struct mrlg_impact_opts *opts, int reps,
    struct mrlg_impact_result *res)
{
	static double t[2000];
	char *cause = NULL;
	double t0;
	int i;

	for (i = 0; i < reps && i < 2000; i++) {
		t0 = now();
		if (mrlg_impact_run(ws, st, ip, opts, res, &cause) != 0)
			die("impact", cause);
		t[i] = now() - t0;
	}
	return median(t, i);
}

static void
bench_impact(struct mrlg_impact_ws *ws)
{
	static const char *methods[] = { "rkck", "rkf45", "rk8pd" };
	static const struct { enum mrlg_impact_end end; const char *what; } ends[] = {
		{ MRLG_IMPACT_END_STROKE, "to the end of the compression stroke (design flow)" },
		{ MRLG_IMPACT_END_REBOUND, "to the end of the first rebound (default)" },
	};
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result res, ref;
	char *cause = NULL;
	double t;
	size_t e, m;

	mrlg_strut_set_i23(&st);
	mrlg_impact_params_set_i23(&ip);
	mrlg_impact_result_init(&res);
	mrlg_impact_result_init(&ref);
	printf("One worst-case impact (Table 1, h 0.57 mm, tau_y 55 kPa), metrics only,\n"
	    "median of 1000 runs; error against rk8pd at rtol 1e-12:\n");
	for (e = 0; e < 2; e++) {
		mrlg_impact_opts_default(&opts);
		opts.end = ends[e].end;
		opts.rtol = 1e-12;
		opts.method = "rk8pd";
		opts.max_steps = 10000000;
		if (mrlg_impact_run(ws, &st, &ip, &opts, &ref, &cause) != 0)
			die("reference impact", cause);
		printf("  %s:\n", ends[e].what);
		for (m = 0; m < sizeof methods / sizeof methods[0]; m++) {
			mrlg_impact_opts_default(&opts);
			opts.end = ends[e].end;
			opts.method = methods[m];
			t = time_impact(ws, &st, &ip, &opts, 1000, &res);
			printf("    %-6s rtol 1e-6: %7.1f us  %4lu steps %3lu rejected %5lu RHS  "
			    "Fs,max err %.1e  smax err %.1e  Qmax err %.1e%s\n", methods[m], 1e6 * t,
			    res.nsteps, res.nrejected, res.nrhs,
			    fabs(res.Fs_max - ref.Fs_max) / ref.Fs_max,
			    fabs(res.s_max - ref.s_max) / ref.s_max,
			    fabs(res.Q_max - ref.Q_max) / ref.Q_max, m == 0 ? "  (default)" : "");
		}
	}
	mrlg_impact_opts_default(&opts);
	opts.series = 1;
	t = time_impact(ws, &st, &ip, &opts, 1000, &res);
	printf("  default run with its time series (%zu rows): %.1f us\n", res.n, 1e6 * t);
	mrlg_impact_result_free(&res);
	mrlg_impact_result_free(&ref);
}

static void
bench_design(struct mrlg_impact_ws *ws)
{
	struct mrlg_strut st, fin;
	struct mrlg_impact_params ip, soft, vsoft;
	struct mrlg_gaptune_spec spec;
	struct mrlg_gaptune_result g;
	struct mrlg_tau_result ts, tv;
	char *cause = NULL;
	double t[21], tg[21], t0, t1;
	int i;

	mrlg_strut_set_i23(&st);
	mrlg_impact_params_set_i23(&ip);
	mrlg_gaptune_spec_default(&spec);
	fin = st;
	mrlg_strut_valve_set(&fin.valve, 45e-3, 30.72e-3, 26.63 / 45.0, 0.59e-3, 0.1);
	soft = ip;
	soft.vsink = 1.0;
	vsoft = soft;
	vsoft.mp = 284.0;
	for (i = 0; i < 21; i++) {
		t0 = now();
		if (mrlg_gaptune_run(ws, &st, &ip, &spec, NULL, NULL, &g, &cause) != 0)
			die("gap tuning", cause);
		t1 = now();
		if (mrlg_gaptune_best_tau(ws, &fin, &soft, 55e3, 10.0, NULL, NULL, &ts, &cause) != 0 ||
		    mrlg_gaptune_best_tau(ws, &fin, &vsoft, 55e3, 10.0, NULL, NULL, &tv, &cause) != 0)
			die("best tau_y", cause);
		t[i] = now() - t0;
		tg[i] = t1 - t0;
	}
	printf("\nDesign flow, median of 21:\n"
	    "  gap tuning (0.3-1.0 mm, Brent to 0.1 um): %.1f ms, %u impacts: h %.4f mm, "
	    "Fs,max %.0f N, Qmax %.4g m3/s, dP %.2f MPa\n"
	    "  + soft best tau_y (%u impacts): %.0f Pa, very soft (%u impacts): %.0f Pa\n"
	    "  whole flow: %.1f ms (target 50 ms)\n",
	    1e3 * median(tg, 21), g.evals, 1e3 * g.h, g.Fs_max, g.Q_max, 1e-6 * g.dP_Qmax,
	    ts.evals, ts.tau_y, tv.evals, tv.tau_y, 1e3 * median(t, 21));
}

static void
bench_sweep(enum mrlg_impact_end end, const char *what)
{
	static struct mrlg_sweep_point pts[NSWEEP];
	static struct mrlg_impact_result a[NSWEEP], b[NSWEEP];
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	char *cause = NULL;
	double t[3], ts, steps = 0, rhs = 0;
	int i, k, same = 1;

	mrlg_strut_set_i23(&st);
	mrlg_impact_params_set_i23(&ip);
	mrlg_impact_opts_default(&opts);
	opts.end = end;
	/* 25 sink speeds x 20 masses x 20 yield stresses. */
	for (i = 0; i < NSWEEP; i++) {
		pts[i].vsink = 1.0 + 1.43 * (i % 25) / 24.0;
		pts[i].mp = 284.0 + 189.0 * ((i / 25) % 20) / 19.0;
		pts[i].tau_y = 55e3 * (i / 500) / 19.0;
	}
	for (k = 0; k < 3; k++) {
		t[k] = now();
		if (mrlg_sweep_run(&st, &ip, &opts, pts, NSWEEP, 0, a, NULL, NULL, NULL, &cause) != 0)
			die("sweep", cause);
		t[k] = now() - t[k];
	}
	ts = now();
	if (mrlg_sweep_run(&st, &ip, &opts, pts, NSWEEP, 1, b, NULL, NULL, NULL, &cause) != 0)
		die("serial sweep", cause);
	ts = now() - ts;
	for (i = 0; i < NSWEEP; i++) {
		same &= memcmp(&a[i], &b[i], sizeof a[i]) == 0;
		steps += a[i].nsteps;
		rhs += a[i].nrhs;
	}
	printf("\nSweep of %d impacts (Vsink 1-2.43 m/s, mp 284-473 kg, tau_y 0-55 kPa),\n"
	    "runs %s:\n  all processors: %.3f s (median of 3, target 2 s); one thread: %.3f s; "
	    "identical to serial: %s\n  mean %.0f steps, %.0f RHS per impact\n",
	    NSWEEP, what, median(t, 3), ts, same ? "yes" : "NO", steps / NSWEEP, rhs / NSWEEP);
}

int
main(void)
{
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();

	if (ws == NULL)
		die("workspace", NULL);
	bench_impact(ws);
	bench_design(ws);
	bench_sweep(MRLG_IMPACT_END_STROKE, "to the end of the compression stroke (design map)");
	bench_sweep(MRLG_IMPACT_END_REBOUND, "to the end of the first rebound (default)");
	mrlg_impact_ws_free(ws);
	return 0;
}
