/* test-sizing.c - the seed's Table 2 and the findings of Figure 8 from the
 * built-in I-23 case. */
#include <config.h>

#include <stdlib.h>

#include "check.h"
#include "design.h"

static void
test_table2(const struct mrlg_flow *f)
{
	const struct mrlg_design *d = &f->valve;

	check_abs(d->geo.ta * 1e3, 8.88, 0.02, "Table 2 ta, mm");
	check_abs(d->geo.tb * 1e3, 4.44, 0.02, "Table 2 tb, mm");
	check_abs(d->geo.d * 1e3, 30.72, 0.02, "Table 2 d, mm");
	check_abs(d->geo.turns, 132, 0, "Table 2 N");
	check_abs(d->geo.alpha, 0.59, 0.01, "Table 2 alpha");
	check_abs(d->mag.Bs, 1.2, 0.05, "Table 2 Bs, T");
	check_rel(d->mag.current, 2.6, 0.05, "Table 2 I, A");
	check_rel(d->mag.power, 16.5, 0.05, "Table 2 P, W");
	check_rel(d->mag.v_series, 6.3, 0.05, "Table 2 series voltage, V");
	check_rel(d->mag.v_parallel, 2.1, 0.05, "Table 2 parallel voltage, V");
	check_rel(d->dp_max * 1e-6, 12.3, 0.02, "Table 2 dP_max, MPa");
	check_rel(d->control_ratio, 2.26, 0.02, "Table 2 control ratio");
	check_rel(d->reynolds, 680, 0.02, "Table 2 Reynolds number");
	check_rel(d->mag.tau * 1e3, 19, 0.10, "Table 2 time constant, ms");
	check_true(d->Bs_ok && d->Re_ok && d->current == MRLG_CURRENT_SHORT_TIME,
	    "Table 2 design: Bs and Re limits met, current within the short-time allowance only");
}

static void
test_figure8(const struct mrlg_flow *f)
{
	const struct mrlg_sweep *s = &f->sweep;
	const struct mrlg_design *d, *prev;
	int rising = 1, gap_free = 1, over = 1, w, n, first_over = 0;

	for (w = s->wraps_min + 1; w <= s->wraps_max; w++) {
		d = mrlg_sweep_at(s, 0, 1, w);
		prev = mrlg_sweep_at(s, 0, 1, w - 1);
		rising &= d->mag.Bs > prev->mag.Bs;
		gap_free &= fabs(mrlg_sweep_at(s, 1, 1, w)->mag.Bs - d->mag.Bs) < 0.01;
		if (!first_over && d->mag.Bs > f->c.Bs_max)
			first_over = w;
	}
	check_true(rising, "Figure 8(a): Bs rises with the wrap number");
	check_true(gap_free, "Figure 8(a): Bs is independent of the gap (within 0.01 T)");
	check_true(mrlg_sweep_at(s, 0, 1, s->wraps_max)->mag.Bs > 1.3,
	    "Figure 8(a): Bs exceeds 1.3 T at the top of the wrap range");
	/* The seed says wraps above 12 saturate; this circuit crosses 1.3 T one
	 * wrap later (13 wraps: 1.27 T), as mrlg-case(5) explains. */
	check_abs(first_over, 14, 0, "Figure 8(a): first wrap number over 1.3 T (seed: 13)");
	for (w = s->wraps_min; w <= s->wraps_max; w++) {
		d = mrlg_sweep_at(s, 0, 4, w);
		over &= !d->feasible || d->mag.current > f->c.I_rating;
	}
	check_true(over, "Figure 8(c): every four-stage design exceeds the current rating");
	for (n = 2, rising = 1; n <= 3; n++)
		rising &= mrlg_sweep_at(s, 0, n, 10)->control_ratio >
		    mrlg_sweep_at(s, 0, n - 1, 10)->control_ratio;
	check_true(rising, "Figure 8(b): the control ratio rises with the stage number");
	check_abs(f->sel_stages, 3, 0, "selection: stages");
	check_abs(f->sel_wraps, 12, 0, "selection: wraps");
	check_abs(f->sel_h * 1e3, 0.59, 0.01, "Figure 8(f): gap tuned to the preliminary target, mm");
	check_rel(f->selected.dp_max, f->dP_target, 1e-9, "tuned design meets the target drop");
}

static void
test_areas(const struct mrlg_flow *f)
{
	double a[3];

	mrlg_geometry_areas(&f->valve.geo, a);
	check_rel(a[1], a[0], 1e-12, "Eq. 6: flange area equals core area");
	check_rel(a[2], a[0], 1e-12, "Eq. 6: housing area equals core area");
}

/* With the seed's stated target instead of the preliminary simulation's. */
static void
test_seed_target(const struct mrlg_case *builtin)
{
	static const char *const seed[] = { "sizing.Q_max=2e-3 m3/s", "sizing.dP_target=12.2 MPa" };
	struct mrlg_case c = *builtin;
	struct mrlg_flow f;
	char *cause = NULL;

	if (mrlg_case_set_all(&c, seed, 2, &cause) != 0 || mrlg_flow_run(&f, &c, NULL, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	check_true(f.target_given, "the seed's target is taken as given");
	check_abs(f.sel_stages * 100 + f.sel_wraps, 312, 0, "seed target: 3 stages, 12 wraps");
	check_abs(f.sel_h * 1e3, 0.59, 0.01, "seed target: gap tuned to 12.2 MPa at 2e-3 m3/s, mm");
	check_rel(f.selected.dp_max, 12.2e6, 1e-9, "seed target: the tuned design gives 12.2 MPa");
	check_rel(f.valve.dp_max * 1e-6, 12.3, 0.02, "seed target: Table 2 dP_max at 2e-3 m3/s, MPa");
	check_rel(f.valve.reynolds, 680, 0.02, "seed target: Table 2 Re at 2e-3 m3/s");
	mrlg_flow_free(&f);
}

int
main(void)
{
	struct mrlg_case c;
	struct mrlg_flow f;
	char *cause = NULL;

	if (mrlg_case_builtin(&c, &cause) != 0 || mrlg_flow_run(&f, &c, NULL, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		return 1;
	}
	test_table2(&f);
	test_figure8(&f);
	test_areas(&f);
	mrlg_flow_free(&f);
	test_seed_target(&c);
	return check_done();
}
