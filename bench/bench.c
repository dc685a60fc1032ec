/* bench.c - make bench: how fast and how accurate the impact engine is.
 *
 * Prints the table of cost and accuracy against the tolerance (the source
 * of the README's and mrlg-model(7)'s figures), medians over repeated runs
 * of one worst-case impact (per stepper, the measurement behind the
 * default), the impact-based design flow
 * (gap tuning, soft and very soft best yield stress) on the built-in case and
 * on each case file named on the command line (make bench names the FAR 23
 * example, whose certification drop cases add impacts), and a sweep of 10,000
 * impacts on all processors against the same sweep on one, with step and RHS
 * counts and the error against a tight-tolerance run, and one controlled
 * impact against one uncontrolled with the landing envelope's time and
 * the floor of both: how many of their steps sit at the stability limit of
 * the valve's pressure relaxation.
 * Wall-clock times. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench-util.h"
#include "case-model.h"
#include "gaptune.h"
#include "design.h"
#include "impact.h"
#include "i23.h"
#include "impact-sweep.h"
#include "strut.h"

#define NSWEEP	10000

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
		t0 = bench_clock(CLOCK_MONOTONIC);
		if (mrlg_impact_run(ws, st, ip, opts, res, &cause) != 0)
			die("impact", cause);
		t[i] = bench_clock(CLOCK_MONOTONIC) - t0;
	}
	return bench_median(t, i);
}

/* The table behind every speed and accuracy sentence of the README and the
 * man pages: the worst case to the end of the first rebound at rtol 1e-4
 * ... 1e-9, with steps, rejected steps, RHS, the median time and the peak
 * force's error against a run at rtol 1e-10.  The rows are timed in turn,
 * round after round, so a change of the machine's load falls on all of
 * them alike. */
static void
bench_table(struct mrlg_impact_ws *ws)
{
	static const double rtols[] = { 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9 };
	enum { NR = sizeof rtols / sizeof rtols[0], ROUNDS = 301 };
	static double t[NR][ROUNDS];
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result res[NR], ref;
	char *cause = NULL;
	double load[3] = { 0 }, t0;
	int i, k;

	i23_load(&st, &ip, 0.57e-3, NULL);
	mrlg_impact_result_init(&ref);
	mrlg_impact_opts_default(&opts);
	opts.rtol = 1e-10;
	opts.max_steps = 10000000;
	if (mrlg_impact_run(ws, &st, &ip, &opts, &ref, &cause) != 0)
		die("reference impact", cause);
	for (i = 0; i < NR; i++)
		mrlg_impact_result_init(&res[i]);
	for (k = 0; k < ROUNDS; k++)
		for (i = 0; i < NR; i++) {
			mrlg_impact_opts_default(&opts);
			opts.rtol = rtols[i];
			t0 = bench_clock(CLOCK_MONOTONIC);
			if (mrlg_impact_run(ws, &st, &ip, &opts, &res[i], &cause) != 0)
				die("impact", cause);
			t[i][k] = bench_clock(CLOCK_MONOTONIC) - t0;
		}
	if (getloadavg(load, 3) < 0)
		load[0] = -1.0;
	printf("Worst case (Table 1, h 0.57 mm, tau_y 55 kPa) to the end of the first rebound,\n"
	    "the engine's Cash-Karp stepper; median of %d runs (load average %.1f);\n"
	    "peak-force error against rtol 1e-10 (%lu steps, Fs,max %.3f N):\n"
	    "    rtol   steps  rejected    RHS      us   Fs,max err\n", ROUNDS, load[0],
	    ref.nsteps, ref.Fs_max);
	for (i = 0; i < NR; i++)
		printf("  %6.0e  %6lu  %8lu  %5lu  %6.1f   %.1e%s\n", rtols[i], res[i].nsteps,
		    res[i].nrejected, res[i].nrhs, 1e6 * bench_median(t[i], ROUNDS),
		    fabs(res[i].Fs_max - ref.Fs_max) / ref.Fs_max,
		    rtols[i] == 1e-6 ? "  (default)" : "");
	for (i = 0; i < NR; i++)
		mrlg_impact_result_free(&res[i]);
	mrlg_impact_result_free(&ref);
	printf("\n");
}

static void
bench_impact(struct mrlg_impact_ws *ws)
{
	static const char *methods[] = { "rkck", "gsl-rkck", "rkf45", "rk8pd" };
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

	i23_load(&st, &ip, 0.57e-3, NULL);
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

/* The whole design flow of Figure 3 on case c (what names it), certification
 * drop cases included when the case has a [certification] section. */
static void
bench_design(const struct mrlg_case *c, const char *what)
{
	static const struct mrlg_flow_opts design = { .no_control = 1 };
	struct mrlg_flow f;
	char *cause = NULL;
	double t[21], tc[21], t0;
	int i;

	/* In turn, so that the two medians see the same load. */
	for (i = 0; i < 21; i++) {
		t0 = bench_clock(CLOCK_MONOTONIC);
		if (mrlg_flow_run(&f, c, NULL, &cause) != 0)
			die("design flow", cause);
		tc[i] = bench_clock(CLOCK_MONOTONIC) - t0;
		mrlg_flow_free(&f);
		t0 = bench_clock(CLOCK_MONOTONIC);
		if (mrlg_flow_run(&f, c, &design, &cause) != 0)
			die("design flow", cause);
		t[i] = bench_clock(CLOCK_MONOTONIC) - t0;
		if (i < 20)
			mrlg_flow_free(&f);
	}
	printf("\nDesign flow of Figure 3 (mrlg_flow_run, %s), median of 21: %.1f ms "
	    "(target 50 ms);\n"
	    "  with the semi-active control study (mrlg-report's flow, not the TUI's): %.1f ms\n"
	    "  preliminary: %u impacts, h %.4f mm, Fs,max %.0f N, Qmax %.4g m3/s, dP %.2f MPa\n"
	    "  sizing: %d stages, %d wraps, h %.4f mm; final Fs,max %.0f N\n"
	    "  soft best tau_y %.0f Pa (%u impacts), very soft %.0f Pa (%u impacts)\n"
	    "  certification drop cases: %zu\n",
	    what, 1e3 * bench_median(t, 21), 1e3 * bench_median(tc, 21), f.prelim.evals,
	    1e3 * f.prelim.h, f.prelim.Fs_max,
	    f.prelim.Q_max, 1e-6 * f.prelim.dP_Qmax, f.sel_stages, f.sel_wraps, 1e3 * f.sel_h,
	    f.final_run.Fs_max, f.soft.best.tau_y, f.soft.best.evals, f.vsoft.best.tau_y,
	    f.vsoft.best.evals, f.cert.n);
	mrlg_flow_free(&f);
}

/* The flow on the built-in case, then on each case file named. */
static void
bench_designs(int ncase, char **paths)
{
	struct mrlg_case c;
	char *cause = NULL;
	int i;

	if (mrlg_case_builtin(&c, &cause) != 0)
		die("built-in case", cause);
	bench_design(&c, "built-in case");
	for (i = 0; i < ncase; i++) {
		if (mrlg_case_read_file(&c, paths[i], &cause) != 0)
			die(paths[i], cause);
		bench_design(&c, strrchr(paths[i], '/') != NULL ? strrchr(paths[i], '/') + 1 : paths[i]);
	}
}

static void
bench_sweep(enum mrlg_impact_end end, const char *what)
{
	static struct mrlg_impact_sweep_point pts[NSWEEP];
	static struct mrlg_impact_result a[NSWEEP], b[NSWEEP];
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	char *cause = NULL;
	double t[3], ts, steps = 0, rhs = 0;
	int i, k, same = 1;

	i23_load(&st, &ip, 0.57e-3, NULL);
	mrlg_impact_opts_default(&opts);
	opts.end = end;
	/* 25 sink speeds x 20 masses x 20 yield stresses. */
	for (i = 0; i < NSWEEP; i++) {
		pts[i].vsink = 1.0 + 1.43 * (i % 25) / 24.0;
		pts[i].mp = 284.0 + 189.0 * ((i / 25) % 20) / 19.0;
		pts[i].tau_y = 55e3 * (i / 500) / 19.0;
	}
	for (k = 0; k < 3; k++) {
		t[k] = bench_clock(CLOCK_MONOTONIC);
		if (mrlg_impact_sweep_run(&st, &ip, &opts, pts, NSWEEP, 0, a, NULL, NULL, NULL, &cause) != 0)
			die("sweep", cause);
		t[k] = bench_clock(CLOCK_MONOTONIC) - t[k];
	}
	ts = bench_clock(CLOCK_MONOTONIC);
	if (mrlg_impact_sweep_run(&st, &ip, &opts, pts, NSWEEP, 1, b, NULL, NULL, NULL, &cause) != 0)
		die("serial sweep", cause);
	ts = bench_clock(CLOCK_MONOTONIC) - ts;
	for (i = 0; i < NSWEEP; i++) {
		same &= memcmp(&a[i], &b[i], sizeof a[i]) == 0;
		steps += a[i].nsteps;
		rhs += a[i].nrhs;
	}
	printf("\nSweep of %d impacts (Vsink 1-2.43 m/s, mp 284-473 kg, tau_y 0-55 kPa),\n"
	    "runs %s:\n  all processors: %.3f s (median of 3, target 2 s); one thread: %.3f s; "
	    "identical to serial: %s\n  mean %.0f steps, %.0f RHS per impact\n",
	    NSWEEP, what, bench_median(t, 3), ts, same ? "yes" : "NO", steps / NSWEEP, rhs / NSWEEP);
}

/* The stability floor.  The valve drop w relaxes through the valve at
 * λ = ∂(dw/dt)/∂w (negative, the other states held), worked out here at
 * every accepted step of a run from its time series by a central
 * difference of the strut's rates (strut.h: w = dP - ki Q - km Q|Q|, the
 * gas volume from P1 on the polytropic); Cash-Karp is stable for h λ down
 * to about -3.7 on the real axis.  FLOOR_HL is where a step counts as held
 * by that limit rather than by the error it makes. */
#define FLOOR_HL 3.0

struct floor {
	unsigned long steps, held;	/* accepted steps, those with h |λ| > FLOOR_HL */
};

static void
floor_count(const struct mrlg_strut *st, const struct mrlg_impact_params *ip, double rtol,
    struct floor *fl)
{
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_impact_opts opts;
	struct mrlg_impact_result res;
	struct mrlg_strut_prep p;
	struct mrlg_strut_rates r;
	const struct mrlg_impact_sample *o;
	double w, va, X, y, dw, wp, wm, dwdy, hl;
	char *cause = NULL;
	size_t k;

	mrlg_impact_result_init(&res);
	mrlg_impact_opts_default(&opts);
	opts.rtol = rtol;
	opts.series = 1;
	opts.max_steps = 10000000;
	if (ws == NULL || mrlg_impact_run(ws, st, ip, &opts, &res, &cause) != 0)
		die("floor: impact", cause);
	mrlg_strut_prepare(st, 0.0, &p);
	memset(fl, 0, sizeof *fl);
	for (k = 0; k + 1 < res.n; k++) {
		o = &res.series[k];
		y = p.y_per_tau * o->tau_y;
		w = o->dP - p.ki * o->Q - p.km * o->Q * fabs(o->Q);
		va = st->va0 * pow(st->Pa0 / o->P1, 1.0 / st->m);
		X = st->va0 - (st->a2o - st->a2i) * o->s - va;
		dw = 1e-6 * fmax(fabs(w), 1e3);
		if (mrlg_strut_rates_y(&p, y, o->s, o->sdot, w + dw, X, o->P1,
		    o->P2 <= MRLG_STRUT_PV, &r, &dwdy) != 0)
			continue;
		wp = r.wdot;
		if (mrlg_strut_rates_y(&p, y, o->s, o->sdot, w - dw, X, o->P1,
		    o->P2 <= MRLG_STRUT_PV, &r, &dwdy) != 0)
			continue;
		wm = r.wdot;
		hl = (res.series[k + 1].t - o->t) * (wp - wm) / (2.0 * dw);
		fl->steps++;
		fl->held += -hl > FLOOR_HL;
	}
	mrlg_impact_result_free(&res);
	mrlg_impact_ws_free(ws);
}

/* The floor of one run at rtol 1e-6 and what it would take without it:
 * the steps of the loosest of rtol 1e-7 .. 1e-9 whose run has no more than
 * 1 % of its steps held, scaled to 1e-6 as a 5th-order pair's steps go,
 * tol^(-1/5). */
static void
floor_print(const char *what, const struct mrlg_strut *st, const struct mrlg_impact_params *ip)
{
	struct floor f6, f;
	double rtol = 1e-7, est = 0.0;

	floor_count(st, ip, 1e-6, &f6);
	for (; rtol >= 1e-9; rtol *= 0.1) {
		floor_count(st, ip, rtol, &f);
		if (f.held <= f.steps / 100) {
			est = f.steps * pow(rtol / 1e-6, 0.2);
			break;
		}
	}
	printf("  %s: at rtol 1e-6 %lu of %lu steps held by w's stability "
	    "(h |lambda| > %.1f);\n", what, f6.held, f6.steps, FLOOR_HL);
	if (est > 0.0)
		printf("    accuracy alone: %lu steps at rtol %.0e (%lu held) -> about %.0f at "
		    "1e-6\n", f.steps, rtol, f.held, est);
	else
		printf("    held at every rtol down to 1e-9\n");
}

/* The semi-active control (issue 10): one controlled worst-case impact (the
 * plateau law with the built-in case's 28 V current driver and 18.7 ms
 * coil) against one uncontrolled (constant tau_y,max), the two timed in
 * turn, round after round, on the case's final valve, with the stability
 * floor of each; the passive orifice's tuning; and the landing envelope
 * (the case's 11 x 7 grid, every strategy) on all processors. */
static void
bench_control(void)
{
	enum { ROUNDS = 201 };
	static double t[2][ROUNDS];
	struct mrlg_case c;
	struct mrlg_flow *f = calloc(1, sizeof *f);
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_impact_result res[2];
	struct mrlg_impact_params ip[2];
	struct mrlg_impact_opts opts;
	struct mrlg_envelope env;
	struct mrlg_envelope_spec es;
	struct mrlg_envelope_stats pl;
	struct mrlg_strut st;
	struct mrlg_valve v;
	const struct mrlg_control_study *cs;
	struct mrlg_orifice_result orf;
	double te[3], to[7], t0;
	char *cause = NULL;
	unsigned long runs;
	int i, k;

	if (f == NULL || ws == NULL || mrlg_case_builtin(&c, &cause) != 0 ||
	    mrlg_flow_run(f, &c, NULL, &cause) != 0)
		die("control: the built-in case's flow", cause);
	cs = &f->control;
	v = mrlg_geometry_valve(&f->valve.geo, c.mu);
	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact(&c, MRLG_WORST, c.tau_y_max, &ip[0]);
	ip[1] = ip[0];
	ip[1].control = &cs->plateau;
	mrlg_case_impact_opts(&c, 0, &opts);
	for (k = 0; k < 2; k++)
		mrlg_impact_result_init(&res[k]);
	/* The thread's CPU time, not the wall clock: on a loaded machine a
	 * 3 ms run is mostly preempted at least once and a 0.2 ms one mostly
	 * not, so wall-clock medians made the ratio 1.5-2 times too large. */
	for (i = 0; i < ROUNDS; i++)
		for (k = 0; k < 2; k++) {
			t0 = bench_clock(CLOCK_THREAD_CPUTIME_ID);
			if (mrlg_impact_run(ws, &st, &ip[k], &opts, &res[k], &cause) != 0)
				die("control: impact", cause);
			t[k][i] = bench_clock(CLOCK_THREAD_CPUTIME_ID) - t0;
		}
	printf("\nSemi-active control, the worst case on the case's valve, median of %d runs "
	    "each, timed in turn (thread CPU time):\n"
	    "  uncontrolled (tau_y,max): %7.1f us  %4lu steps %5lu RHS\n"
	    "  plateau law (28 V current driver, 18.7 ms coil): %7.1f us  %4lu steps %5lu RHS"
	    "  (%.1f x, target 2 x)\n", ROUNDS, 1e6 * bench_median(t[0], ROUNDS), res[0].nsteps,
	    res[0].nrhs, 1e6 * bench_median(t[1], ROUNDS), res[1].nsteps, res[1].nrhs,
	    bench_median(t[1], ROUNDS) / bench_median(t[0], ROUNDS));
	floor_print("uncontrolled", &st, &ip[0]);
	floor_print("plateau law", &st, &ip[1]);
	/* The passive orifice's tuning, as the study runs it. */
	ip[0].tau_y = 0.0;
	for (i = 0; i < 7; i++) {
		t0 = bench_clock(CLOCK_MONOTONIC);
		if (mrlg_orifice_tune(ws, &st, &ip[0], c.rho, c.Cd, f->worst_run.Q_max, &orf,
		    &cause) != 0)
			die("control: orifice", cause);
		to[i] = bench_clock(CLOCK_MONOTONIC) - t0;
	}
	printf("  passive orifice tuning (worst case): %.1f ms (median of 7), %u runs, %lu steps; "
	    "A %.4f mm2 (first guess %.2f), Fs,max %.1f N\n", 1e3 * bench_median(to, 7),
	    orf.evals, orf.steps, 1e6 * orf.A, 1e6 * orf.A0, orf.Fs_max);
	ip[0].tau_y = c.tau_y_max;
	es = (struct mrlg_envelope_spec){
		.v_min = c.env_v_min, .v_max = c.env_v_max, .n_v = c.env_n_v,
		.m_min = c.env_m_min * c.mp, .m_max = c.env_m_max * c.mp, .n_m = c.env_n_m,
		.plateau = &cs->plateau, .passive = &cs->passive, .tau_max = c.tau_y_max,
		.re_per_q = cs->re_per_q, .opts = &opts,
	};
	ip[0].control = NULL;
	for (i = 0; i < 3; i++) {
		t0 = bench_clock(CLOCK_MONOTONIC);
		if (mrlg_envelope_run(&env, &es, &st, &ip[0], &cause) != 0)
			die("control: envelope", cause);
		te[i] = bench_clock(CLOCK_MONOTONIC) - t0;
		if (i < 2)
			mrlg_envelope_free(&env);
	}
	mrlg_envelope_stats(&env, MRLG_CONTROL_PLATEAU, &pl);
	for (k = 0, runs = 0; k < env.n_v * env.n_m; k++)
		runs += env.run[(size_t)k * MRLG_CONTROL_NSTRATEGIES + MRLG_CONTROL_CONSTANT].search_runs;
	printf("  envelope, %d x %d points x %d strategies, all processors: %.3f s "
	    "(median of 3, target 0.5 s); gain over passive: worst %.2f %%, mean %.2f %%;\n"
	    "    the plateau law alone: worst %.1f %% (at %.2f m/s, %.0f kg), mean %.1f %%;\n"
	    "    the constant strategy's best yield stress searches: %lu impacts\n",
	    env.n_v, env.n_m, MRLG_CONTROL_NSTRATEGIES, bench_median(te, 3), env.gain_worst,
	    env.gain_mean, pl.gain_worst, env.vsink[pl.worst_v], env.mp[pl.worst_m],
	    pl.gain_mean, runs);
	mrlg_envelope_free(&env);
	for (k = 0; k < 2; k++)
		mrlg_impact_result_free(&res[k]);
	mrlg_impact_ws_free(ws);
	mrlg_flow_free(f);
	free(f);
}

int
main(int argc, char **argv)
{
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();

	if (ws == NULL)
		die("workspace", NULL);
	bench_table(ws);
	bench_impact(ws);
	bench_designs(argc - 1, argv + 1);
	bench_sweep(MRLG_IMPACT_END_STROKE, "to the end of the compression stroke (design map)");
	bench_sweep(MRLG_IMPACT_END_REBOUND, "to the end of the first rebound (default)");
	bench_control();
	mrlg_impact_ws_free(ws);
	return 0;
}
