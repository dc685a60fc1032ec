/* report-envelope.c - the landing envelope's figures and gain table, from
 * the engine's control study (control-study.h, envelope.h). */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "axis.h"
#include "error.h"
#include "page-table.h"
#include "report-envelope.h"
#include "report-figures.h"

#define LEVELS_MAX 8	/* contour levels of a panel: the palette's distinct styles */

int
envelope_applies(const struct report_run *r)
{
	return r->f.control.have_envelope;
}

/* -1 with *cause when r's flow did not run the envelope. */
static int
need_envelope(const struct report_run *r, char **cause)
{
	if (r->f.control.have_envelope)
		return 0;
	return mrlg_error(cause, "the landing envelope was not run (--no-envelope, or a sweep)");
}

/* Quantity key of the envelope table. */
static const struct mrlg_qty *
env_qty(const char *key)
{
	size_t n;
	const struct mrlg_qty *t = mrlg_qty_envelope(&n);

	return mrlg_qty_find(t, n, key);
}

/* Quantity q of strategy k at every point, shown, as z[im n_v + iv]. */
static void
env_field(const struct mrlg_envelope *e, int k, const struct mrlg_qty *q, double *z)
{
	struct mrlg_envelope_cell x = { .e = e, .k = k };

	for (x.im = 0; x.im < e->n_m; x.im++)
		for (x.iv = 0; x.iv < e->n_v; x.iv++)
			z[(size_t)x.im * e->n_v + x.iv] = mrlg_qty_shown(q, mrlg_qty_si(q, &x));
}

/* Levels at a nice step over the finite values of z[0, n): at most
 * LEVELS_MAX, each named with its unit ("14 kN"); returns how many. */
static size_t
env_levels(const double *z, size_t n, const char *unit, double *lv, char (*names)[48])
{
	double lo = INFINITY, hi = -INFINITY, step, v;
	char num[32];
	size_t i, k = 0;

	for (i = 0; i < n; i++) {
		if (isfinite(z[i])) {
			lo = fmin(lo, z[i]);
			hi = fmax(hi, z[i]);
		}
	}
	if (!(hi > lo))
		return 0;
	step = mrlg_axis_nice((hi - lo) / (LEVELS_MAX - 1), 1);
	for (v = ceil(lo / step) * step; v <= hi && k < LEVELS_MAX; v += step, k++) {
		lv[k] = fabs(v) < 1e-9 * step ? 0.0 : v;
		mrlg_axis_format(lv[k], step, 0, 0, num, sizeof num);
		snprintf(names[k], sizeof names[k], "%s %s", num, unit);
	}
	return k;
}

/* A marked point at (vsink, mp) named label; outside the grid it is left out. */
static int
env_mark(struct plot_panel *p, const struct mrlg_envelope *e, double vsink, double mp,
    enum plot_marker m, const char *label, char **cause)
{
	struct plot_style st = PLOT_STYLE_INIT;

	if (vsink < e->vsink[0] || vsink > e->vsink[e->n_v - 1] || mp < e->mp[0] ||
	    mp > e->mp[e->n_m - 1])
		return 0;
	st.marker = m;
	st.marker_size = 7;
	st.marker_filled = 1;
	st.dash = PLOT_DASH_NONE;
	return plot_panel_add_point(p, vsink, mp, &st, label, cause);
}

/* One contour panel of field z (n_v x n_m) at levels lv: axes, the lines,
 * the runs of strategy k that did not finish crossed out, the worst case
 * and the Figure 11 impacts marked. */
static int
env_panel(struct plot_panel *p, const struct report_run *r, const char *title, const double *z,
    const double *lv, char (*names)[48], size_t nl, int k, char **cause)
{
	const struct mrlg_envelope *e = &r->f.control.env;
	const char *labels[LEVELS_MAX];
	struct plot_style st = PLOT_STYLE_INIT;
	double *x = NULL, *y = NULL;
	size_t i, n = 0;
	int iv, im, rc = -1;

	for (i = 0; i < nl; i++)
		labels[i] = names[i];
	if (plot_panel_set_title(p, title, cause) != 0 ||
	    plot_panel_set_xlabel(p, "<i>V</i><sub>sink</sub> / m/s", cause) != 0 ||
	    plot_panel_set_ylabel(p, "<i>m</i><sub>p</sub> / kg", cause) != 0 ||
	    (e->n_v > 1 && plot_panel_set_xrange(p, e->vsink[0], e->vsink[e->n_v - 1],
	    cause) != 0) ||
	    (e->n_m > 1 && plot_panel_set_yrange(p, e->mp[0], e->mp[e->n_m - 1], cause) != 0))
		return -1;
	plot_panel_set_legend(p, PLOT_LEGEND_BELOW);
	if (plot_panel_add_contour(p, e->vsink, (size_t)e->n_v, e->mp, (size_t)e->n_m, z, lv, nl,
	    labels, cause) != 0)
		return -1;
	x = malloc((size_t)e->n_v * e->n_m * sizeof *x);
	y = malloc((size_t)e->n_v * e->n_m * sizeof *y);
	if (x == NULL || y == NULL) {
		mrlg_error(cause, "out of memory");
		goto out;
	}
	for (im = 0; im < e->n_m; im++) {
		for (iv = 0; iv < e->n_v; iv++) {
			if (e->run[MRLG_ENVELOPE_AT(e, iv, im, k)].ok)
				continue;
			x[n] = e->vsink[iv];
			y[n++] = e->mp[im];
		}
	}
	st.dash = PLOT_DASH_NONE;
	st.marker = PLOT_MARK_CROSS;
	st.rgb[0] = st.rgb[1] = st.rgb[2] = 0.45;
	if (n > 0 && plot_panel_add_series(p, x, y, n, &st, "did not finish", cause) != 0)
		goto out;
	if (env_mark(p, e, r->c.Vsink, r->c.mp, PLOT_MARK_STAR, "worst case", cause) != 0 ||
	    env_mark(p, e, r->c.soft.Vsink, r->c.soft.mp, PLOT_MARK_CIRCLE, "soft (Fig. 11)",
	    cause) != 0 ||
	    env_mark(p, e, r->c.vsoft.Vsink, r->c.vsoft.mp, PLOT_MARK_SQUARE,
	    "very soft (Fig. 11)", cause) != 0)
		goto out;
	rc = 0;
out:
	free(x);
	free(y);
	return rc;
}

/* Contour panels of quantity key for strategies ks[0, n) in a grid of
 * rows x cols, on common levels. */
static int
env_figure(const struct report_run *r, const char *key, const int *ks, const char *const *titles,
    int n, int rows, int cols, struct plot_figure **out, char **cause)
{
	const struct mrlg_envelope *e = &r->f.control.env;
	const struct mrlg_qty *q = env_qty(key);
	size_t np = (size_t)e->n_v * e->n_m, nl;
	double *z, lv[LEVELS_MAX];
	char names[LEVELS_MAX][48];
	int j, rc = -1;

	*out = NULL;
	if (need_envelope(r, cause) != 0)
		return -1;
	if ((z = malloc((size_t)n * np * sizeof *z)) == NULL)
		return mrlg_error(cause, "out of memory");
	for (j = 0; j < n; j++)
		env_field(e, ks[j], q, z + (size_t)j * np);
	nl = env_levels(z, (size_t)n * np, mrlg_qty_unit_text(q), lv, names);
	if ((*out = plot_figure_new(rows, cols, cause)) == NULL)
		goto out;
	for (j = 0; j < n; j++)
		if (env_panel(plot_figure_panel(*out, j / cols, j % cols), r, titles[j],
		    z + (size_t)j * np, lv, names, nl, ks[j], cause) != 0)
			goto out;
	rc = 0;
out:
	free(z);
	if (rc != 0) {
		plot_figure_free(*out);
		*out = NULL;
	}
	return rc;
}

int
envelope_build_force(const struct report_run *r, struct plot_figure **out, char **cause)
{
	static const int ks[] = { MRLG_CONTROL_CONSTANT, MRLG_CONTROL_PLATEAU,
		MRLG_CONTROL_PASSIVE };
	static const char *const titles[] = { "(a) constant, best τ<sub>y</sub> per landing",
		"(b) plateau law", "(c) passive orifice strut" };
	const struct mrlg_envelope *e = &r->f.control.env;
	char caption[1024];

	if (env_figure(r, "peak_force", ks, titles, 3, 2, 2, out, cause) != 0)
		return -1;
	snprintf(caption, sizeof caption, "<b>Envelope, peak force:</b> contours of the peak "
	    "strut force of every landing of the envelope (%d sink speeds × %d drop masses, "
	    "%.3g–%.3g m/s × %.4g–%.4g kg) under each strategy, the passive strut's orifice "
	    "tuned at the worst case (<i>A</i> = %.4g mm²). ✕: the run did not finish the "
	    "stroke (it bottomed or failed; %d bottomed); ★ the worst case, ● and ■ the soft "
	    "and very soft impacts of Figure 11.", e->n_v, e->n_m, e->vsink[0],
	    e->vsink[e->n_v - 1], e->mp[0], e->mp[e->n_m - 1], r->f.control.orifice.A * 1e6,
	    e->n_bottomed);
	return plot_figure_finish(out, caption, cause);
}

int
envelope_build_gain(const struct report_run *r, struct plot_figure **out, char **cause)
{
	static const int ks[] = { MRLG_CONTROL_CONSTANT, MRLG_CONTROL_PLATEAU };
	static const char *const titles[] = { "(a) constant, best τ<sub>y</sub> per landing",
		"(b) plateau law" };
	char caption[1024];

	if (env_figure(r, "gain", ks, titles, 2, 1, 2, out, cause) != 0)
		return -1;
	snprintf(caption, sizeof caption, "<b>Envelope, gain over the passive strut:</b> the "
	    "peak force each MR strategy saves over the passive orifice strut at the same "
	    "landing, percent of the passive peak (negative: the MR strut is the harder), "
	    "where all three strategies finished the stroke (%d of %d points). ✕: the "
	    "strategy's run did not finish; ★ the worst case, ● and ■ the Figure 11 impacts. "
	    "The table gives the least and the mean gain and where the least is.",
	    r->f.control.env.n_gain, r->f.control.env.n_v * r->f.control.env.n_m);
	return plot_figure_finish(out, caption, cause);
}

static double
sample_current(const struct mrlg_impact_sample *o)
{
	return o->I;
}

static double
sample_yield_stress(const struct mrlg_impact_sample *o)
{
	return mrlg_show(MRLG_SHOW_STRESS, o->tau_y);
}

/* What the drives' panels draw against time: current (A), tau_y (kPa), Fs (kN). */
static double (*const drive_y[])(const struct mrlg_impact_sample *) = {
	sample_current, sample_yield_stress, figures_sample_force,
};

/* Panel what of the drives' figure: res's drive_y[what] against time. */
static int
series_add(struct plot_panel *p, const struct mrlg_impact_result *res, int what,
    const struct plot_style *st, const char *label, char **cause)
{
	if (res->n == 0)
		return mrlg_error(cause, "the plateau law's runs have no time series");
	return figures_add_samples(p, res, figures_sample_time, drive_y[what], st, label, cause);
}

int
envelope_build_drives(const struct report_run *r, struct plot_figure **out, char **cause)
{
	static const char *const titles[] = { "(a) coil current", "(b) yield stress in the gap",
		"(c) strut force" };
	static const char *const ylabels[] = { "<i>I</i> / A", "τ<sub>y</sub> / kPa",
		"<i>F</i><sub>s</sub> / kN" };
	const struct mrlg_control_study *cs = &r->f.control;
	struct plot_panel *p;
	struct plot_style a = plot_style_auto(0), b = plot_style_auto(1);
	char caption[1024];
	int i;

	if (need_envelope(r, cause) != 0 || (*out = plot_figure_new(3, 1, cause)) == NULL)
		return -1;
	for (i = 0; i < 3; i++) {
		p = plot_figure_panel(*out, i, 0);
		if (plot_panel_set_title(p, titles[i], cause) != 0 ||
		    plot_panel_set_xlabel(p, "<i>t</i> / s", cause) != 0 ||
		    plot_panel_set_ylabel(p, ylabels[i], cause) != 0 ||
		    series_add(p, &cs->volt_run, i, &a, "6.3 V voltage drive", cause) != 0 ||
		    series_add(p, &cs->curr_run, i, &b, "28 V current driver", cause) != 0)
			goto fail;
		plot_panel_set_legend(p, i == 0 ? PLOT_LEGEND_BEST : PLOT_LEGEND_NONE);
	}
	snprintf(caption, sizeof caption, "<b>Coil drives:</b> the worst-case landing under the "
	    "plateau law with the coil driven by the seed's 6.3 V series supply as plain "
	    "voltage drive and by a PI current driver on the 28 V bus (coil <i>L</i>/<i>R</i> "
	    "= %.3g ms): peak strut force %.4g kN and %.4g kN, the ideal bound %.4g kN.",
	    mrlg_show(MRLG_SHOW_TIME, cs->map.L / cs->map.R),
	    mrlg_show(MRLG_SHOW_FORCE, cs->volt_run.Fs_max),
	    mrlg_show(MRLG_SHOW_FORCE, cs->curr_run.Fs_max), mrlg_show(MRLG_SHOW_FORCE, cs->bound));
	return plot_figure_finish(out, caption, cause);
fail:
	plot_figure_free(*out);
	*out = NULL;
	return -1;
}

int
envelope_build_coil(const struct report_run *r, struct plot_figure **out, char **cause)
{
	const struct mrlg_control_study *cs = &r->f.control;
	struct mrlg_coil_speed_row row = { .cs = cs };
	const struct mrlg_qty *t, *qt, *qf, *qe;
	struct plot_style st = plot_style_auto(0), ref = PLOT_STYLE_INIT;
	double x[MRLG_STUDY_N_L], ye[MRLG_STUDY_N_L], yf[MRLG_STUDY_N_L], own = NAN, even;
	char label[96], caption[1024], even_text[96] = "";
	struct plot_panel *p;
	size_t n;

	if (need_envelope(r, cause) != 0)
		return -1;
	t = mrlg_qty_coil_speed(&n);
	qt = mrlg_qty_find(t, n, "time_constant");
	qf = mrlg_qty_find(t, n, "peak_force");
	qe = mrlg_qty_find(t, n, "efficiency");
	for (row.i = 0; row.i < MRLG_STUDY_N_L; row.i++) {
		x[row.i] = mrlg_qty_shown(qt, mrlg_qty_si(qt, &row));
		ye[row.i] = mrlg_qty_shown(qe, mrlg_qty_si(qe, &row));
		yf[row.i] = mrlg_qty_shown(qf, mrlg_qty_si(qf, &row));
		if (cs->L_factor[row.i] == 1.0)
			own = x[row.i];
	}
	if ((*out = plot_figure_new(1, 2, cause)) == NULL)
		return -1;
	st.marker = PLOT_MARK_CIRCLE;
	st.marker_filled = 1;
	ref.rgb[0] = ref.rgb[1] = ref.rgb[2] = 0.35;
	ref.dash = PLOT_DASHED;
	p = plot_figure_panel(*out, 0, 0);
	if (plot_panel_set_title(p, "(a) efficiency", cause) != 0 ||
	    plot_panel_set_xlabel(p, "coil <i>L</i>/<i>R</i> / ms", cause) != 0 ||
	    plot_panel_set_ylabel(p, "η", cause) != 0 ||
	    plot_panel_set_xrange(p, 0, NAN, cause) != 0 ||
	    plot_panel_add_series(p, x, ye, MRLG_STUDY_N_L, &st, NULL, cause) != 0 ||
	    (isfinite(own) && plot_panel_add_vline(p, own, NULL, "this coil", cause) != 0))
		goto fail;
	p = plot_figure_panel(*out, 0, 1);
	if (plot_panel_set_title(p, "(b) peak strut force", cause) != 0 ||
	    plot_panel_set_xlabel(p, "coil <i>L</i>/<i>R</i> / ms", cause) != 0 ||
	    plot_panel_set_ylabel(p, "<i>F</i><sub>s,max</sub> / kN", cause) != 0 ||
	    plot_panel_set_xrange(p, 0, NAN, cause) != 0 ||
	    plot_panel_add_series(p, x, yf, MRLG_STUDY_N_L, &st, "plateau law", cause) != 0)
		goto fail;
	if (isfinite(even = mrlg_flow_coil_breakeven(&r->f))) {
		snprintf(label, sizeof label, "pays off below %.3g ms", mrlg_qty_shown(qt, even));
		if (plot_panel_add_vline(p, mrlg_qty_shown(qt, even), NULL, label, cause) != 0)
			goto fail;
		snprintf(even_text, sizeof even_text, ", at <i>L</i>/<i>R</i> = %.3g ms",
		    mrlg_qty_shown(qt, even));
	}
	snprintf(label, sizeof label, "constant τ<sub>y,max</sub> %.4g kN",
	    mrlg_show(MRLG_SHOW_FORCE, r->f.worst_run.Fs_max));
	if (plot_panel_add_hline(p, mrlg_show(MRLG_SHOW_FORCE, r->f.worst_run.Fs_max), &ref, label,
	    cause) != 0)
		goto fail;
	snprintf(label, sizeof label, "passive %.4g kN",
	    mrlg_show(MRLG_SHOW_FORCE, cs->passive_run.Fs_max));
	ref.dash = PLOT_DOTTED;
	if (plot_panel_add_hline(p, mrlg_show(MRLG_SHOW_FORCE, cs->passive_run.Fs_max), &ref,
	    label, cause) != 0)
		goto fail;
	snprintf(label, sizeof label, "ideal bound %.4g kN", mrlg_show(MRLG_SHOW_FORCE, cs->bound));
	ref.dash = PLOT_DASHDOT;
	if (plot_panel_add_hline(p, mrlg_show(MRLG_SHOW_FORCE, cs->bound), &ref, label,
	    cause) != 0)
		goto fail;
	snprintf(caption, sizeof caption, "<b>Coil speed:</b> the plateau law at the worst case "
	    "with the coil's inductance scaled by 0 to 8 (its resistance kept), the case's "
	    "driver and supply: where the peak force rises above the constant strategy's "
	    "(τ<sub>y,max</sub> throughout), the closed loop has stopped paying off%s.%s",
	    even_text, cs->n_failed ? " Some runs of the study failed: see the Coil speed "
	    "sheet." : "");
	return plot_figure_finish(out, caption, cause);
fail:
	plot_figure_free(*out);
	*out = NULL;
	return -1;
}

int
envelope_gain_table(struct page_doc *d, const struct report_run *r, char **cause)
{
	static const char *const heads[] = { "Strategy", "Least gain / %",
		"at <i>V</i><sub>sink</sub> / m/s", "at <i>m</i><sub>p</sub> / kg",
		"Mean gain / %", "Points compared", "Largest <i>F</i><sub>s,max</sub> / kN" };
	static const struct { int k; const char *name; } rows[] = {
		{ MRLG_CONTROL_CONSTANT, "constant" }, { MRLG_CONTROL_PLATEAU, "plateau" },
		{ MRLG_CONTROL_NSTRATEGIES, "better of the two" },
		{ MRLG_CONTROL_PASSIVE, "passive (baseline)" },
	};
	const struct mrlg_envelope *e = &r->f.control.env;
	const struct mrlg_qty *gq = env_qty("gain"), *fq = env_qty("peak_force"),
	    *vq = env_qty("sink_speed"), *mq = env_qty("drop_mass");
	struct mrlg_envelope_stats s;
	struct page_table *t;
	char c[7][64];
	const char *cells[7];
	size_t i, k;
	int rc = -1;

	if (need_envelope(r, cause) != 0 || (t = page_table_new(7, cause)) == NULL)
		return -1;
	if (page_table_set_caption(t, "<b>Envelope gains:</b> peak force saved over the passive "
	    "strut, percent (as --summary's envelope.* keys)", cause) != 0)
		goto out;
	for (k = 0; k < 7; k++) {
		cells[k] = c[k];
		if (page_table_set_column(t, k, heads[k], k ? TEXT_RIGHT : TEXT_LEFT, cause) != 0)
			goto out;
	}
	for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
		mrlg_envelope_stats(e, rows[i].k, &s);
		snprintf(c[0], sizeof c[0], "%s", rows[i].name);
		for (k = 1; k < 7; k++)
			snprintf(c[k], sizeof c[k], "—");
		if (rows[i].k != MRLG_CONTROL_PASSIVE && s.n_gain > 0) {
			mrlg_qty_format(gq, s.gain_worst, c[1], sizeof c[1]);
			mrlg_qty_format(vq, e->vsink[s.worst_v], c[2], sizeof c[2]);
			mrlg_qty_format(mq, e->mp[s.worst_m], c[3], sizeof c[3]);
			mrlg_qty_format(gq, s.gain_mean, c[4], sizeof c[4]);
		}
		snprintf(c[5], sizeof c[5], "%d of %d", s.n_gain, e->n_v * e->n_m);
		if (s.n_ok > 0)
			mrlg_qty_format(fq, s.Fs_max, c[6], sizeof c[6]);
		if (page_table_add_row(t, cells, cause) != 0)
			goto out;
	}
	rc = page_doc_table(d, t, cause);
out:
	page_table_free(t);
	return rc;
}
