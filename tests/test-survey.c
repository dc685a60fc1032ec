/* test-survey.c - the survey's engine parts against independent values:
 * SplitMix64's published outputs, the distributions' quantiles in closed
 * form, exact percentiles against a sort, the Clopper-Pearson interval's
 * closed forms, and a survey sample against the design flow's own run. */
#include <config.h>

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "check.h"
#include "design.h"
#include "dist.h"
#include "rng.h"
#include "stats.h"
#include "survey.h"

static void
test_rng(void)
{
	/* Vigna's splitmix64.c from state 0 (also Java's SplittableRandom). */
	static const uint64_t want[4] = {
		0xe220a8397b1dcdafu, 0x6e789e6aa1b965f4u, 0x06c45d188009454fu, 0xf88bb8a8724c81ecu,
	};
	uint64_t key, state, z;
	int i, ok = 1, inside = 1;

	for (i = 0; i < 4; i++)
		check_true(mrlg_rng_at(0, (uint64_t)i) == want[i], "SplitMix64(0) output i is the "
		    "published value");
	/* Draw i of any stream is the i-th output of the sequential generator. */
	key = mrlg_rng_stream(12345, "impact.Vsink");
	for (i = 0, state = key; i < 1000; i++) {
		state += 0x9e3779b97f4a7c15u;
		z = (state ^ (state >> 30)) * 0xbf58476d1ce4e5b9u;
		z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
		z ^= z >> 31;
		ok = ok && mrlg_rng_at(key, (uint64_t)i) == z;
	}
	check_true(ok, "mrlg_rng_at(key, i) equals the sequential SplitMix64, 1000 draws");
	check_true(mrlg_rng_stream(1, "impact.Vsink") != mrlg_rng_stream(2, "impact.Vsink") &&
	    mrlg_rng_stream(1, "impact.Vsink") != mrlg_rng_stream(1, "impact.mp"),
	    "streams differ by seed and by key");
	check_true(mrlg_rng_u01(0) > 0 && mrlg_rng_u01(UINT64_MAX) < 1, "u01 is inside (0, 1) "
	    "at both ends");
	check_abs(mrlg_rng_u01(UINT64_MAX), 1 - 0x1p-53, 0, "u01 of the largest draw is 1 - 2^-53");
	check_abs(mrlg_rng_u01(0), 0x1p-53, 0, "u01 of draw 0 is 2^-53");
	for (i = 0; i < 100000; i++) {
		double u = mrlg_rng_u01(mrlg_rng_at(key, (uint64_t)i));

		inside = inside && u > 0 && u < 1;
	}
	check_true(inside, "100000 draws all inside (0, 1)");
}

static struct mrlg_dist
parse(const char *text, const char *unit, double min, double max, int min_open)
{
	struct mrlg_dist d;
	char *why = NULL;

	if (mrlg_dist_parse(&d, text, unit, min, max, min_open, &why) != 0) {
		check_report(0, "parse %s: %s", text, why);
		free(why);
	}
	return d;
}

static void
refused(const char *text, const char *unit, double min, double max, const char *want)
{
	struct mrlg_dist d;
	char *why = NULL;
	int rc = mrlg_dist_parse(&d, text, unit, min, max, 1, &why);

	check_report(rc != 0 && why != NULL && strstr(why, want) != NULL, "%s refused: \"%s\" "
	    "(want \"%s\")", text, why ? why : "(accepted)", want);
	free(why);
}

static void
test_dist(void)
{
	struct mrlg_dist d;

	/* Φ⁻¹(0.975) = 1.959963984540054, Φ⁻¹(0.8413447460685429) = 1. */
	d = parse("normal(2.0 m/s, 0.4 m/s)", "m/s", 0, DBL_MAX, 1);
	check_rel(mrlg_dist_quantile(&d, 0.975), 2.0 + 0.4 * 1.959963984540054, 1e-12,
	    "normal(2, 0.4) at u = 0.975");
	check_rel(mrlg_dist_quantile(&d, 0.5), 2.0, 1e-15, "normal median");
	check_true(strcmp(d.unit, "m/s") == 0, "normal's unit is the one typed");
	/* A bare value takes the unit of the others: 9.5 bar, not 9.5 Pa. */
	d = parse("uniform(9.5, 10.5 bar)", "Pa", 0, DBL_MAX, 1);
	check_rel(d.a, 9.5e5, 1e-15, "uniform(9.5, 10.5 bar): a is 9.5 bar");
	check_rel(mrlg_dist_quantile(&d, 0.25), 9.75e5, 1e-15, "uniform at u = 0.25");
	/* lognormal(median, factor): u = Φ(1) gives median × factor. */
	d = parse("lognormal(0.5 Pa s, 1.2)", "Pa s", 0, DBL_MAX, 1);
	check_rel(mrlg_dist_quantile(&d, 0.8413447460685429), 0.6, 1e-12,
	    "lognormal(0.5, 1.2) at Φ(1) = median × factor");
	/* truncnormal(0, 1, 0, inf-ish): the half-normal, u -> Φ⁻¹((1 + u) / 2). */
	d = parse("truncnormal(0 m/s, 1 m/s, 0 m/s, 100 m/s)", "m/s", 0, DBL_MAX, 0);
	check_rel(mrlg_dist_quantile(&d, 0.9), 1.6448536269514722, 1e-10,
	    "half-normal at u = 0.9 is Φ⁻¹(0.95)");
	/* Far in the upper tail the complement keeps the digits: the
	 * conditional median of N(0,1) above 8 is 8 + ln 2 / 8 to first order,
	 * 8.0856 (exact: Q⁻¹(Q(8)/2) = 8.08554). */
	d = parse("truncnormal(0 m/s, 1 m/s, 8 m/s, 20 m/s)", "m/s", 0, DBL_MAX, 0);
	check_abs(mrlg_dist_quantile(&d, 0.5), 8.0855, 2e-3, "truncnormal above 8 sd: median");
	check_true(mrlg_dist_quantile(&d, 1e-9) >= 8 && mrlg_dist_quantile(&d, 1 - 1e-9) <= 20,
	    "truncnormal stays within its bounds");
	d = parse("list(1 m/s, 2, 3)", "m/s", 0, DBL_MAX, 1);
	check_true(mrlg_dist_quantile(&d, 0.01) == 1 && mrlg_dist_quantile(&d, 0.5) == 2 &&
	    mrlg_dist_quantile(&d, 0.99) == 3, "list picks each value for a third of (0, 1)");
	d = parse("grid(1 mm, 2 mm, 5)", "m", 0, DBL_MAX, 1);
	check_true(d.n == 5 && mrlg_dist_grid_point(&d, 0) == 1e-3 &&
	    mrlg_dist_grid_point(&d, 4) == 2e-3, "grid ends are exact");
	check_rel(mrlg_dist_grid_point(&d, 1), 1.25e-3, 1e-15, "grid point 1 of 5");

	refused("gauss(1, 2)", "m", 0, DBL_MAX, "unknown distribution 'gauss'");
	refused("normal(1 m, 0 m)", "m", 0, DBL_MAX, "sd must be greater than 0");
	refused("normal(1 m, -1 m)", "m", 0, DBL_MAX, "sd must be greater than 0");
	refused("uniform(2 m, 1 m)", "m", 0, DBL_MAX, "a must be below b");
	refused("truncnormal(1 m, 1 m, 3 m, 2 m)", "m", 0, DBL_MAX, "lo must be below hi");
	refused("lognormal(1 m, 0.5)", "m", 0, DBL_MAX, "factor must be greater than 1");
	/* Found by fuzz-dist: draws beyond the range of a double. */
	refused("lognormal(1 m, 3e61)", "m", 0, DBL_MAX, "beyond the range of a double");
	refused("normal(1 m, 1e307 m)", "m", 0, DBL_MAX, "beyond the range of a double");
	refused("uniform(-1e308 m, 1e308 m)", "m", -DBL_MAX, DBL_MAX, "beyond the range of a double");
	refused("uniform(1 kg, 2 kg)", "m", 0, DBL_MAX, "cannot be converted");
	refused("uniform(0 kg, 2 kg)", "kg", 0, DBL_MAX, "out of the key's range");
	refused("normal(1 m)", "m", 0, DBL_MAX, "takes 2 values, not 1");
	refused("grid(1 m, 2 m, 2.5)", "m", 0, DBL_MAX, "n must be a whole number");
	refused("normal(1 m, 1 m) x", "m", 0, DBL_MAX, "text after ')'");
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

static void
test_quantiles(void)
{
	static const double p[] = { 0, 0.01, 0.05, 0.5, 0.95, 0.99, 0.999, 1 };
	enum { N = 200001 };
	double *x = malloc(N * sizeof *x), *sorted = malloc(N * sizeof *x), lo, hi;
	struct mrlg_quantiles *q = mrlg_quantiles_new(N, p, 8);
	struct mrlg_moments m;
	size_t i, k;
	int passes = 0, ok = 1;

	/* Values with ties, signs and a narrow spread: the radix passes see them all. */
	for (i = 0; i < N; i++)
		x[i] = (double)(mrlg_rng_at(7, i) % 1000) * 1e-3 - 0.3 + (i % 5 == 0 ? 1e6 : 0);
	memcpy(sorted, x, N * sizeof *x);
	qsort(sorted, N, sizeof *x, cmp_double);
	while (mrlg_quantiles_pending(q)) {
		mrlg_quantiles_begin(q);
		for (i = 0; i < N; i++)
			mrlg_quantiles_add(q, x[N - 1 - i]);
		mrlg_quantiles_end(q);
		passes++;
	}
	for (k = 0; k < 8; k++) {
		double h = (N - 1) * p[k], want;
		size_t r = (size_t)h;

		want = r + 1 < N ? sorted[r] + (h - r) * (sorted[r + 1] - sorted[r]) : sorted[r];
		ok = ok && mrlg_quantiles_value(q, k) == want;
	}
	check_true(ok, "radix-selected percentiles equal those of a sort (definition 7)");
	check_true(passes <= 4, "percentiles in at most 4 passes");
	mrlg_quantiles_free(q);
	/* The textbook case: 1..10, p50 = 5.5, p95 = 9.55. */
	q = mrlg_quantiles_new(10, (const double[]){ 0.5, 0.95 }, 2);
	while (mrlg_quantiles_pending(q)) {
		mrlg_quantiles_begin(q);
		for (i = 10; i >= 1; i--)
			mrlg_quantiles_add(q, (double)i);
		mrlg_quantiles_end(q);
	}
	check_abs(mrlg_quantiles_value(q, 0), 5.5, 0, "median of 1..10");
	check_abs(mrlg_quantiles_value(q, 1), 9.55, 1e-12, "p95 of 1..10");
	mrlg_quantiles_free(q);
	mrlg_moments_init(&m);
	for (i = 1; i <= 10; i++)
		mrlg_moments_add(&m, (double)i);
	check_abs(m.mean, 5.5, 1e-15, "mean of 1..10");
	check_rel(mrlg_moments_sd(&m), sqrt(55.0 / 6.0), 1e-14, "sd of 1..10 is sqrt(55/6)");
	free(x);
	free(sorted);

	/* Clopper-Pearson closed forms: k = 0 gives [0, 1 - 0.025^(1/n)],
	 * k = n gives [0.025^(1/n), 1]; and the textbook n = 10, k = 1:
	 * [0.002529, 0.445016]. */
	mrlg_stats_clopper_pearson(0, 1000, 0.95, &lo, &hi);
	check_true(lo == 0, "CP k = 0: lower bound 0");
	check_rel(hi, 1 - pow(0.025, 1.0 / 1000), 1e-9, "CP k = 0, n = 1000: upper bound");
	mrlg_stats_clopper_pearson(50, 50, 0.95, &lo, &hi);
	check_rel(lo, pow(0.025, 1.0 / 50), 1e-9, "CP k = n = 50: lower bound");
	check_true(hi == 1, "CP k = n: upper bound 1");
	mrlg_stats_clopper_pearson(1, 10, 0.95, &lo, &hi);
	check_rel(lo, 0.002529, 1e-3, "CP k = 1, n = 10: lower");
	check_rel(hi, 0.445016, 1e-5, "CP k = 1, n = 10: upper");
	mrlg_stats_clopper_pearson(0, 10000000, 0.95, &lo, &hi);
	check_rel(hi, 3.6888794541e-7, 1e-6, "CP k = 0, n = 10^7: the rule of three, -ln 0.025 / n");
	check_true(mrlg_stats_bin(0, 10, 5, 10) == 4 && mrlg_stats_bin(0, 10, 5, 0) == 0 &&
	    mrlg_stats_bin(0, 10, 5, 3.9) == 1, "histogram bins: ends and inside");
}

/* Make s a survey of flow f with one value of impact.Vsink, vs. */
static void
one_value_survey(struct mrlg_survey *s, const struct mrlg_flow *f, struct mrlg_case *c, double vs)
{
	char text[64], *why = NULL;
	const char *one[1] = { text };
	int rc;

	snprintf(text, sizeof text, "survey.impact.Vsink=list(%.17g)", vs);
	rc = mrlg_case_set_all(c, one, 1, &why) || mrlg_survey_init(s, c, &why) ||
	    mrlg_survey_design(s, f, MRLG_IMPACT_END_REBOUND, &why);
	check_true(rc == 0, "a one-value survey is accepted");
	free(why);
}

static void
test_survey(void)
{
	struct mrlg_case c;
	struct mrlg_flow *f = calloc(1, sizeof *f);
	struct mrlg_survey *s = malloc(sizeof *s);
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_survey_row row;
	char *why = NULL;
	const char *sets[] = {
		"survey.impact.Vsink=list(2.71 m/s)",
		"survey.impact.mp=grid(400 kg, 500 kg, 3)",
		"survey.fluid.mu=grid(0.1 Pa s, 0.2 Pa s, 2)",
		"survey.samples=4",
	};
	double x[MRLG_VARY_MAX], vs;
	int rc;

	/* A survey with one value, the case's own, lands one impact of the
	 * case's strategy: under constant, the flow's final run. */
	const char *constant[] = { "control.strategy=constant" };

	rc = mrlg_case_builtin(&c, &why) || mrlg_case_set_all(&c, constant, 1, &why) ||
	    mrlg_flow_run(f, &c, NULL, &why);
	check_true(rc == 0, "the built-in case's flow runs (control.strategy = constant)");
	vs = c.Vsink;
	one_value_survey(s, f, &c, vs);
	mrlg_survey_sample(s, ws, 0, &row);
	check_true(row.status == MRLG_SURVEY_OK && row.Fs_max == f->final_run.Fs_max &&
	    row.s_max == f->final_run.s_max && row.eta == f->final_run.eta,
	    "constant: sample 0 at the case's values is the flow's final run, bit for bit");
	check_rel(row.n, (f->final_run.Ft_max + c.L) / (c.mp * c.g), 1e-15,
	    "load factor (Ft,max + L) / (mp g)");
	{
		/* mrlg-survey's flow, the design alone, chooses the same design. */
		const struct mrlg_flow_opts design = { .design_only = 1 };
		struct mrlg_flow *g = calloc(1, sizeof *g);

		rc = mrlg_flow_run(g, &c, &design, &why);
		check_true(rc == 0 && g->sel_ok && memcmp(&g->selected.geo, &f->selected.geo,
		    sizeof g->selected.geo) == 0 && g->prelim.h == f->prelim.h &&
		    g->Q_max == f->Q_max && g->dP_target == f->dP_target, "the design-only flow "
		    "finds the same preliminary gap and target and chooses the same design, bit "
		    "for bit");
		check_true(!(g->done & MRLG_FLOW_IMPACTS) && g->worst_run.nsteps == 0 &&
		    g->prelim_run.nsteps == 0 && g->final_run.nsteps == 0 && g->n_req == 0,
		    "the design-only flow lands nothing of the case's valve, neither the "
		    "preliminary nor the final worst case, and judges nothing");
		mrlg_flow_free(g);
		/* Given the target the preliminary found, the design alone
		 * searches no preliminary gap and chooses the same design. */
		{
			char q[64], dp[64];
			const char *target[2] = { q, dp };
			struct mrlg_case ct = c;

			snprintf(q, sizeof q, "sizing.Q_max=%.17g", f->Q_max);
			snprintf(dp, sizeof dp, "sizing.dP_target=%.17g", f->dP_target);
			rc = mrlg_case_set_all(&ct, target, 2, &why) ||
			    mrlg_flow_run(g, &ct, &design, &why);
			check_true(rc == 0 && g->sel_ok && g->target_given &&
			    !(g->done & MRLG_FLOW_PRELIM) && g->prelim.h == 0 &&
			    memcmp(&g->selected.geo, &f->selected.geo, sizeof g->selected.geo) == 0,
			    "given the target, the design-only flow searches no preliminary gap "
			    "and chooses the same design, bit for bit");
			mrlg_flow_free(g);
		}
		free(g);
	}
	mrlg_flow_free(f);
	/* Under the built-in case's plateau law: one controlled impact of the
	 * final design, the law set up here from the case's values. */
	rc = mrlg_case_builtin(&c, &why) || mrlg_flow_run(f, &c, NULL, &why);
	check_true(rc == 0 && strcmp(c.strategy, "plateau") == 0,
	    "the built-in case's flow runs (control.strategy = plateau)");
	one_value_survey(s, f, &c, vs);
	mrlg_survey_sample(s, ws, 0, &row);
	{
		struct mrlg_coil_map map;
		struct mrlg_control law;
		struct mrlg_strut st;
		struct mrlg_impact_params ip;
		struct mrlg_impact_opts o = f->opts;
		struct mrlg_impact_result res;
		struct mrlg_valve v = mrlg_geometry_valve(&f->selected.geo, c.mu);

		mrlg_coil_map_init(&map, &f->selected.geo, &f->mat, c.tau_y_max, c.resistivity,
		    1.25 * c.I_short, NULL);
		law = (struct mrlg_control){
			.strategy = MRLG_CONTROL_PLATEAU, .driver = MRLG_DRIVER_CURRENT,
			.V_supply = c.supply_voltage, .I_max = c.I_short, .R = map.R,
			.L = map.L * c.L_scale, .w_loop = 2.0 * M_PI * c.bandwidth,
			.delay = c.delay, .t_fluid = c.response_time, .map = &map,
			.v_contact = c.Vsink,
		};
		mrlg_case_strut(&c, &v, &st);
		mrlg_case_impact(&c, MRLG_WORST, c.tau_y_max, &ip);
		mrlg_control_setup(&law, &st, &ip, c.stroke_use);
		ip.control = &law;
		o.series = 0;
		o.end = MRLG_IMPACT_END_REBOUND;
		mrlg_impact_result_init(&res);
		rc = mrlg_impact_run(ws, &st, &ip, &o, &res, NULL);
		check_true(rc == 0 && row.status == MRLG_SURVEY_OK && row.Fs_max == res.Fs_max &&
		    row.s_max == res.s_max && row.eta == res.eta && row.Ft_max == res.Ft_max,
		    "plateau: sample 0 at the case's values is one controlled impact, bit for bit");
		printf("# plateau sample: peak %.1f N, eta %.4f; constant final run: %.1f N, %.4f\n",
		    row.Fs_max, row.eta, f->final_run.Fs_max, f->final_run.eta);
		check_true(fabs(row.Fs_max - f->final_run.Fs_max) > 1e-3 * f->final_run.Fs_max,
		    "plateau: the sample is not the constant-yield-stress final run (peak force)");
		/* At another sink speed the law's observer starts from the
		 * sample's, which the aircraft measures at touchdown; the rest
		 * of the law's model stays the case's. */
		one_value_survey(s, f, &c, 1.5);
		mrlg_survey_sample(s, ws, 0, &row);
		law.v_contact = 1.5;
		ip.vsink = 1.5;
		rc = mrlg_impact_run(ws, &st, &ip, &o, &res, NULL);
		check_true(rc == 0 && row.status == MRLG_SURVEY_OK && row.Fs_max == res.Fs_max &&
		    row.s_max == res.s_max && row.eta == res.eta,
		    "plateau at 1.5 m/s: the observer starts from the sample's sink speed, bit for bit");
		law.v_contact = c.Vsink;
		rc = mrlg_impact_run(ws, &st, &ip, &o, &res, NULL);
		check_true(rc == 0 && row.Fs_max != res.Fs_max,
		    "plateau at 1.5 m/s: not the run whose observer starts from the case's speed");
		mrlg_impact_result_free(&res);
	}
	/* Full factorial: 3 × 2 cells × 4 draws, the last grid key fastest. */
	mrlg_case_builtin(&c, NULL);
	rc = mrlg_case_set_all(&c, sets, 4, &why) || mrlg_survey_init(s, &c, &why);
	check_true(rc == 0 && s->cells == 6 && s->total == 24, "3 × 2 grid × 4 draws = 24 samples");
	{
		/* The varied keys survive a save (the TUI's) and a read back. */
		struct mrlg_case back;
		char *text = NULL;
		size_t len = 0;
		FILE *mem = open_memstream(&text, &len);

		rc = mrlg_case_write(&c, mem, NULL);
		fclose(mem);
		rc = rc || mrlg_case_read_text(&back, text, len, "back.ini", "", &why);
		check_true(rc == 0 && back.n_vary == 3 && back.survey_samples == 4 &&
		    strcmp(back.vary[1].dist, "grid(400 kg, 500 kg, 3)") == 0 &&
		    strcmp(back.vary[2].key, "fluid.mu") == 0, "[survey] written and read back");
		free(text);
	}
	mrlg_survey_inputs(s, 4 * 3 + 2, x);	/* cell 3: mp 450 kg, mu 0.2 Pa s; draw 2 */
	check_true(x[0] == 2.71 && x[1] == 450 && x[2] == 0.2, "sample 14 is cell (450 kg, "
	    "0.2 Pa s)");
	mrlg_case_builtin(&c, NULL);
	{
		const char *bad[] = { "survey.valve.h=normal(0.6 mm, 0.01 mm)" };
		const char *bad2[] = { "survey.valve.stages=list(2, 3)" };
		const char *bad3[] = { "survey.fluid.curve=list(1, 2)" };

		check_true(mrlg_case_set_all(&c, bad, 1, &why) != 0 && strstr(why, "shapes the "
		    "design") != NULL, "valve.h cannot vary: it shapes the design");
		free(why);
		why = NULL;
		check_true(mrlg_case_set_all(&c, bad2, 1, &why) != 0 && strstr(why, "whole "
		    "number") != NULL, "valve.stages cannot vary: a whole number of the geometry");
		free(why);
		why = NULL;
		check_true(mrlg_case_set_all(&c, bad3, 1, &why) != 0 && strstr(why, "file name") !=
		    NULL, "fluid.curve cannot vary: a file name");
		free(why);
		why = NULL;
	}
	mrlg_impact_ws_free(ws);
	mrlg_flow_free(f);
	free(f);
	free(s);
	free(why);
}

/* mrlg-survey's design-only flow under each strategy against the full flow:
 * under passive it tunes the orifice as the full control study does (from
 * the worst run's peak flow), bit for bit, and a sample lands the same; the
 * others run nothing of the study. */
static void
test_design_only(void)
{
	static const char *const strategy[] = { "passive", "plateau", "constant" };
	const struct mrlg_flow_opts design = { .design_only = 1 };
	struct mrlg_flow *f = calloc(1, sizeof *f), *g = calloc(1, sizeof *g);
	struct mrlg_survey *s = malloc(sizeof *s), *t = malloc(sizeof *t);
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_survey_row a, b;
	struct mrlg_case c;
	char set[64], what[200], *why = NULL;
	const char *one[1] = { set };
	size_t k;
	int rc;

	for (k = 0; k < sizeof strategy / sizeof strategy[0]; k++) {
		snprintf(set, sizeof set, "control.strategy=%s", strategy[k]);
		rc = mrlg_case_builtin(&c, &why) || mrlg_case_set_all(&c, one, 1, &why) ||
		    mrlg_flow_run(g, &c, &design, &why);
		check_true(rc == 0, set);
		if (k > 0) {
			snprintf(what, sizeof what, "%s: the design-only flow tunes no orifice and "
			    "lands no worst case of the case's valve", strategy[k]);
			check_true(g->control.orifice.A == 0 && g->worst_run.nsteps == 0, what);
			mrlg_flow_free(g);
			continue;
		}
		rc = mrlg_flow_run(f, &c, NULL, &why);
		printf("# passive: full study A %.17g m2 (%u runs), design-only A %.17g m2, "
		    "worst Q_max %.6g m3/s, design Q_max %.6g m3/s\n", f->control.orifice.A,
		    f->control.orifice.evals, g->control.orifice.A, f->worst_run.Q_max, f->Q_max);
		check_true(rc == 0 && g->control.orifice.A == f->control.orifice.A &&
		    g->control.orifice.evals == f->control.orifice.evals &&
		    g->control.orifice.Fs_max == f->control.orifice.Fs_max &&
		    memcmp(&g->control.passive, &f->control.passive, sizeof g->control.passive) == 0,
		    "passive: the design-only flow's tuned orifice is the full study's, bit for bit");
		one_value_survey(s, f, &c, c.Vsink);
		one_value_survey(t, g, &c, c.Vsink);
		mrlg_survey_sample(s, ws, 0, &a);
		mrlg_survey_sample(t, ws, 0, &b);
		check_true(a.status == MRLG_SURVEY_OK && b.status == a.status &&
		    a.Fs_max == b.Fs_max && a.Ft_max == b.Ft_max && a.s_max == b.s_max &&
		    a.eta == b.eta, "passive: a sample of the design-only flow is the full "
		    "flow's, bit for bit");
		mrlg_flow_free(f);
		mrlg_flow_free(g);
	}
	mrlg_impact_ws_free(ws);
	free(f);
	free(g);
	free(s);
	free(t);
	free(why);
}

int
main(void)
{
	test_rng();
	test_dist();
	test_quantiles();
	test_survey();
	test_design_only();
	return check_done();
}
