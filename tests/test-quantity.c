/* test-quantity.c - the engine's quantity tables: every shown unit's scale
 * is udunits' conversion, keys are unique, Table 2 has the seed's rows in
 * its order, values are formatted to their digits, limits are judged and
 * worded once, and every --summary row resolves to its quantity. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "design.h"
#include "quantity.h"
#include "units.h"

/* Each table: unique keys, every text set, the scale udunits gives. */
static void
test_table(const char *what, const struct mrlg_qty *t, size_t n)
{
	char msg[160];
	double scale;
	size_t i, j;
	int unique = 1, texts = 1;

	for (i = 0; i < n; i++) {
		for (j = i + 1; j < n; j++)
			unique &= strcmp(t[i].key, t[j].key) != 0;
		texts &= t[i].label[0] && t[i].title[0] && t[i].column[0] && t[i].unit[0] &&
		    t[i].shown[0] && t[i].get != NULL;
		/* The peak deceleration is a multiple of g, a pure number shown as
		 * "g" (which udunits reads as the gram). */
		if (strcmp(t[i].shown, "g") == 0) {
			snprintf(msg, sizeof msg, "%s.%s: shown in g, a pure number kept as is",
			    what, t[i].key);
			check_true(strcmp(t[i].unit, "1") == 0 && t[i].scale == 1, msg);
			continue;
		}
		snprintf(msg, sizeof msg, "%s.%s: %s to %s is x%g as udunits says", what, t[i].key,
		    t[i].unit, t[i].shown, t[i].scale);
		if (mrlg_units_from_si(1.0, t[i].unit, t[i].shown, &scale, NULL) != 0)
			scale = NAN;
		check_rel(t[i].scale, scale, 1e-12, msg);
	}
	snprintf(msg, sizeof msg, "%s: %zu keys, each once", what, n);
	check_true(unique, msg);
	snprintf(msg, sizeof msg, "%s: every row has its words, units and getter", what);
	check_true(texts, msg);
}

/* The units of values shown outside the tables: each scale udunits'. */
static void
test_show(void)
{
	const struct mrlg_show_unit *u;
	char msg[160];
	double scale;
	int k;

	for (k = 0; k < MRLG_SHOW_KINDS; k++) {
		u = mrlg_show_unit((enum mrlg_show)k);
		snprintf(msg, sizeof msg, "shown kind %d: %s to %s is x%g as udunits says, and "
		    "mrlg_show scales by it", k, u->unit, u->shown, u->scale);
		if (mrlg_units_from_si(1.0, u->unit, u->shown, &scale, NULL) != 0)
			scale = NAN;
		check_rel(u->scale, scale, 1e-12, msg);
		check_rel(mrlg_show((enum mrlg_show)k, 0.25), 0.25 * scale, 1e-12, msg);
	}
}

/* Table 2: the 22 rows of the seed's Table 2 (with R and dP0), in its order. */
static void
test_table2(void)
{
	static const char *const want[] = {
		"stage_length", "stages", "wraps", "gap", "ta", "tb", "wc", "d", "D", "turns",
		"alpha", "Bs", "current", "power", "resistance", "voltage_series",
		"voltage_parallel", "dp_max", "dp0", "control_ratio", "reynolds", "time_constant",
	};
	const struct mrlg_qty *t;
	size_t n, i, k = 0;
	int order = 1;

	t = mrlg_qty_design(&n);
	for (i = 0; i < n; i++) {
		if (!(t[i].flags & MRLG_QTY_TABLE2))
			continue;
		order &= k < sizeof want / sizeof want[0] && strcmp(t[i].key, want[k]) == 0;
		k++;
	}
	check_true(order && k == sizeof want / sizeof want[0],
	    "Table 2: the seed's 22 rows in its order, R and dP0 among them");
}

static void
test_format(void)
{
	const struct mrlg_qty *t, *gap, *stages, *dp;
	char buf[32];
	size_t n;

	t = mrlg_qty_design(&n);
	gap = mrlg_qty_find(t, n, "gap");
	stages = mrlg_qty_find(t, n, "stages");
	dp = mrlg_qty_find(t, n, "dp_max");
	mrlg_qty_format(gap, 0.00059, buf, sizeof buf);
	check_true(strcmp(buf, "0.59") == 0, "0.00059 m as a gap: \"0.59\" (mm)");
	mrlg_qty_format(gap, 0.000586849, buf, sizeof buf);
	check_true(strcmp(buf, "0.5868") == 0, "0.000586849 m: \"0.5868\", 4 digits");
	mrlg_qty_format(stages, 3, buf, sizeof buf);
	check_true(strcmp(buf, "3") == 0, "3 stages: \"3\"");
	mrlg_qty_format(dp, 12.31e6, buf, sizeof buf);
	check_true(strcmp(buf, "12.31") == 0, "12.31e6 Pa as dPmax: \"12.31\" (MPa)");
	mrlg_qty_format(dp, -1e-20, buf, sizeof buf);
	check_true(strcmp(buf, "-1e-26") == 0, "-1e-20 Pa as dPmax: \"-1e-26\" (MPa), its digits kept");
	mrlg_qty_format(stages, -0.2, buf, sizeof buf);
	check_true(strcmp(buf, "0") == 0, "-0.2 as a whole number: \"0\", never \"-0\"");
	mrlg_qty_format(dp, NAN, buf, sizeof buf);
	check_true(buf[0] == '\0', "a value that is not finite is written as nothing");
	mrlg_format_change(0.049, buf, sizeof buf);
	check_true(strcmp(buf, "+4.9 %") == 0, "a change of 0.049: \"+4.9 %\"");
	mrlg_format_change(-0.0003, buf, sizeof buf);
	check_true(strcmp(buf, "0.0 %") == 0, "-0.0003: \"0.0 %\", never \"-0.0 %\"");
	mrlg_format_change(-0.012, buf, sizeof buf);
	check_true(strcmp(buf, "−1.2 %") == 0, "-0.012: \"−1.2 %\" with a true minus");
	mrlg_qty_heading(gap, buf, sizeof buf);
	check_true(strcmp(buf, "gap h (mm)") == 0, "heading of the gap: \"gap h (mm)\"");
	mrlg_qty_heading(stages, buf, sizeof buf);
	check_true(strcmp(buf, "stages n") == 0, "heading of a count: \"stages n\"");
}

/* The seed's limits: Bs 1.3 T, 2.5 A rated and 2.65 A short-time, Re 1000,
 * ΔPmax 12.4 MPa within 5 %. */
static void
test_limits(void)
{
	const struct mrlg_limits lim = { 1.3, 2.5, 2.65, 1000, 12.4e6 };
	const struct mrlg_qty *t, *bs, *cur, *dp, *re, *power;
	struct mrlg_limit_line lines[2];
	struct mrlg_design d;
	char buf[96];
	size_t n;

	t = mrlg_qty_design(&n);
	bs = mrlg_qty_find(t, n, "Bs");
	cur = mrlg_qty_find(t, n, "current");
	dp = mrlg_qty_find(t, n, "dp_max");
	re = mrlg_qty_find(t, n, "reynolds");
	power = mrlg_qty_find(t, n, "power");
	memset(&d, 0, sizeof d);
	d.feasible = 1;
	d.Bs_ok = 1;
	d.current = MRLG_CURRENT_SHORT_TIME;
	d.Re_ok = 0;
	d.dp_max = 12.4e6 * 1.049;
	check_true(mrlg_qty_judge(bs, &d, &lim) == MRLG_MET, "Bs below its limit: met");
	check_true(mrlg_qty_judge(cur, &d, &lim) == MRLG_CONDITIONAL,
	    "current within the allowance only: conditional");
	check_true(mrlg_qty_judge(re, &d, &lim) == MRLG_NOT_MET, "Re over: NOT MET");
	check_true(mrlg_qty_judge(dp, &d, &lim) == MRLG_MET, "dPmax +4.9 %: met");
	d.dp_max = 12.4e6 * 0.949;
	check_true(mrlg_qty_judge(dp, &d, &lim) == MRLG_NOT_MET, "dPmax -5.1 %: NOT MET");
	check_true(power->limit == MRLG_LIMIT_NONE, "power: no limit");
	mrlg_qty_limit_text(cur, &lim, buf, sizeof buf);
	check_true(strcmp(buf, "≤ 2.5 A (short-time 2.65 A)") == 0, buf);
	mrlg_qty_limit_text(dp, &lim, buf, sizeof buf);
	check_true(strcmp(buf, "12.4 MPa ± 5 %") == 0, buf);
	check_true(mrlg_qty_limit_lines(cur, &lim, lines) == 2 && lines[0].si == 2.5 &&
	    lines[1].si == 2.65, "the current has two limit lines: 2.5 A rated, 2.65 A short-time");
	check_abs(mrlg_qty_axis_max(cur, &lim), 3 * 2.65, 1e-12,
	    "Figure 8(c) is cut at three times the allowance, A");
	check_true(isnan(mrlg_qty_axis_max(bs, &lim)), "Figure 8(a) is scaled to its data");
	d.feasible = 0;
	check_true(isnan(mrlg_qty_indicator(bs, &d)), "an indicator without a geometry is NAN");
}

/* Every --summary row names a quantity of its table. */
static void
test_summary_rows(void)
{
	struct mrlg_quantity q[256];
	struct mrlg_flow *f = calloc(1, sizeof *f);
	size_t n, i;
	int all = 1;

	if (f == NULL)
		return;
	f->sel_ok = 1;
	n = mrlg_flow_quantities(f, q, 256);
	for (i = 0; i < n && i < 256; i++)
		all &= q[i].key != NULL && q[i].unit != NULL && q[i].label != NULL &&
		    q[i].of != NULL && (strncmp(q[i].key, "valve.", 6) != 0 || q[i].q != NULL);
	check_true(n > 60 && all, "every --summary row resolves to a label, a unit and, for "
	    "the valve, its quantity");
	for (i = 0, all = 1; i < n && i < 256; i++)
		all &= strncmp(q[i].key, "envelope.", 9) != 0;
	check_true(all, "a flow without the envelope has no envelope.* rows");
	f->sel_ok = 0;
	check_true(mrlg_flow_quantities(f, q, 256) < n, "without a chosen design, no sizing.* "
	    "or final.* rows");
	free(f);
}

int
main(void)
{
	const struct mrlg_qty *t;
	size_t n, i;
	int all = 1;

	t = mrlg_qty_design(&n);
	test_table("design", t, n);
	t = mrlg_qty_impact(&n);
	test_table("impact", t, n);
	t = mrlg_qty_sample(&n);
	test_table("sample", t, n);
	t = mrlg_qty_envelope(&n);
	test_table("envelope", t, n);
	t = mrlg_qty_coil_speed(&n);
	test_table("coil speed", t, n);
	test_show();
	for (i = 0; i < MRLG_FIG8_PANELS; i++)
		all &= mrlg_qty_fig8(i, NULL) != NULL;
	for (i = 0; i < MRLG_GRID_COLUMNS; i++)
		all &= mrlg_qty_grid(i) != NULL;
	check_true(all, "Figure 8's panels and grid columns name design quantities");
	test_table2();
	test_format();
	test_limits();
	test_summary_rows();
	return check_done();
}
