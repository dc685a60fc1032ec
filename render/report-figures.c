/* report-figures.c - Figures 8 and 9 of the seed from the engine's results: the
 * sizing sweep against wrap number and the valves' P-Q characteristics. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "axis.h"
#include "error.h"
#include "figures.h"
#include "case-model.h"
#include "report-cert.h"
#include "report-envelope.h"
#include "report-figures.h"
#include "report-validation.h"
#include "tables.h"

#define PQ_POINTS 101

/* One colour per stage count; the gap is told by the dash. */
static struct plot_style
stage_style(int stages, int gap_index)
{
	struct plot_style s = plot_style_auto((size_t)(stages - 1));
	static const enum plot_marker marks[] = {
		PLOT_MARK_CIRCLE, PLOT_MARK_SQUARE, PLOT_MARK_TRIANGLE, PLOT_MARK_DIAMOND,
		PLOT_MARK_CROSS, PLOT_MARK_PLUS, PLOT_MARK_STAR,
	};

	s.dash = gap_index == 0 ? PLOT_SOLID : gap_index == 1 ? PLOT_DASHED : PLOT_DOTTED;
	s.marker = marks[(stages - 1) % 7];
	s.marker_size = 4;
	s.marker_filled = gap_index == 0;
	return s;
}

/* Indicator q of design d in its shown unit, NAN without a geometry. */
static double
indicator(const struct mrlg_qty *q, const struct mrlg_design *d)
{
	return mrlg_qty_shown(q, mrlg_qty_indicator(q, d));
}

/* v rounded up to a whole step of about four over [0, v], so that a cut
 * axis ends on a labelled tick. */
static double
top_on_tick(double v)
{
	double step = mrlg_axis_nice(v / 4, 0);

	return step > 0 ? ceil(v / step - 1e-9) * step : v;
}

/* Limit line l of quantity q on panel p: the first grey dashed, a second
 * (the short-time current beside the rating) dotted.  The desired ΔPmax
 * line is crowded by the data wherever a label could go, so it is named in
 * a legend of its own, placed where no data is (an empty series in the
 * line's style). */
static int
limit_line(struct plot_panel *p, const struct mrlg_qty *q,
    const struct mrlg_limit_line *line, size_t l, char **cause)
{
	struct plot_style st = PLOT_STYLE_INIT;
	double v = mrlg_qty_shown(q, line->si);

	st.rgb[0] = st.rgb[1] = st.rgb[2] = 0.3;
	st.dash = l == 0 ? PLOT_DASHED : PLOT_DOTTED;
	st.width = l == 0 ? 1.0 : 1.2;
	if (q->limit != MRLG_LIMIT_DP)
		return plot_panel_add_hline(p, v, &st, line->label, cause);
	plot_panel_set_legend(p, PLOT_LEGEND_BEST);
	if (plot_panel_add_hline(p, v, &st, NULL, cause) != 0)
		return -1;
	return plot_panel_add_series(p, NULL, NULL, 0, &st, line->label, cause);
}

static int
build_fig8(const struct report_run *r, struct plot_figure **out, char **cause)
{
	const struct mrlg_flow *f = &r->f;
	const struct mrlg_sweep *s = &f->sweep;
	const struct mrlg_case *c = &r->c;
	const struct mrlg_design *d;
	const struct mrlg_qty *q;
	struct mrlg_limit_line lines[2];
	struct mrlg_limits lim;
	struct plot_figure *fig;
	struct plot_panel *p;
	struct plot_style st;
	const char *words;
	char label[128], caption[1024], title[96], unit[64];
	int nw = s->wraps_max - s->wraps_min + 1, gi, n, w;
	size_t k, l, nl;
	double *x = NULL, *y = NULL, top;

	mrlg_flow_limits(f, &lim);
	if ((fig = plot_figure_new(3, 2, cause)) == NULL)
		return -1;
	if ((x = calloc((size_t)nw, sizeof *x)) == NULL ||
	    (y = calloc((size_t)nw, sizeof *y)) == NULL) {
		mrlg_error(cause, "out of memory");
		goto fail;
	}
	for (w = 0; w < nw; w++)
		x[w] = s->wraps_min + w;
	for (k = 0; k < MRLG_FIG8_PANELS; k++) {
		q = mrlg_qty_fig8(k, &words);
		p = plot_figure_panel(fig, (int)k / 2, (int)k % 2);
		snprintf(title, sizeof title, "(%c) %s", 'a' + (int)k, words);
		unit_markup(q->shown, unit, sizeof unit);
		if (strcmp(q->shown, "1") == 0)
			snprintf(label, sizeof label, "%s", q->symbol);
		else
			snprintf(label, sizeof label, "%s / %s", q->symbol, unit);
		if (plot_panel_set_title(p, title, cause) != 0 ||
		    plot_panel_set_xlabel(p, "Wrap number", cause) != 0 ||
		    plot_panel_set_ylabel(p, label, cause) != 0)
			goto fail;
		plot_panel_set_xstep(p, nw > 10 ? 2 : 1);
		/* One legend, above the Reynolds numbers (whose axis goes to twice the critical value). */
		plot_panel_set_legend(p, q->limit == MRLG_LIMIT_RE ? PLOT_LEGEND_TOP_LEFT :
		    PLOT_LEGEND_NONE);
		for (n = s->stages_min; n <= s->stages_max; n++) {
			for (gi = 0; gi < s->n_gaps; gi++) {
				for (w = 0; w < nw; w++) {
					d = mrlg_sweep_at(s, gi, n, s->wraps_min + w);
					y[w] = indicator(q, d);
				}
				st = stage_style(n, gi);
				/* The legend names the stage counts; the caption the gaps. */
				snprintf(label, sizeof label, "<i>n</i> = %d", n);
				if (plot_panel_add_series(p, x, y, (size_t)nw, &st,
				    gi == 0 && q->limit == MRLG_LIMIT_RE ? label : NULL,
				    cause) != 0)
					goto fail;
			}
		}
		nl = mrlg_qty_limit_lines(q, &lim, lines);
		for (l = 0; l < nl; l++) {
			if (limit_line(p, q, &lines[l], l, cause) != 0)
				goto fail;
		}
		/* Values far beyond a limit leave the frame, as in the seed's
		 * Figure 8(c); the cut is on a tick, so the axis top is labelled. */
		top = mrlg_qty_axis_max(q, &lim);
		if (isfinite(top) && plot_panel_set_yrange(p, 0,
		    top_on_tick(mrlg_qty_shown(q, top)), cause) != 0)
			goto fail;
		/* The chosen design, at its tuned gap. */
		if (f->selected.feasible &&
		    plot_panel_add_point(p, f->sel_wraps, indicator(q, &f->selected), NULL, NULL,
		    cause) != 0)
			goto fail;
	}
	snprintf(caption, sizeof caption, "<b>Figure 8:</b> MR valve sizing results against "
	    "wrap number for %d to %d stages (colour, marker) and each swept gap (solid: "
	    "%.3g mm%s). <i>Q</i> = %.3g × 10<sup>−3</sup> m<sup>3</sup>/s, τ<sub>y</sub> = "
	    "%.3g kPa. Ring: the chosen design, %d stages and %d wraps with <i>h</i> tuned to "
	    "%.4g mm (the evaluated valve of Table 2 and Figures 9–11 is the case's, <i>h</i> = "
	    "%.4g mm). Missing points: no geometry (Eq. 6).", s->stages_min, s->stages_max,
	    mrlg_show(MRLG_SHOW_LENGTH, c->gaps.v[0]),
	    s->n_gaps > 1 ? ", dashed: the second gap" : "",
	    mrlg_show(MRLG_SHOW_FLOW, f->Q_max), mrlg_show(MRLG_SHOW_STRESS, c->tau_y_max),
	    f->sel_stages, f->sel_wraps, mrlg_show(MRLG_SHOW_LENGTH, f->sel_h),
	    mrlg_show(MRLG_SHOW_LENGTH, f->valve.geo.h));
	if (s->n_gaps == 2) {
		snprintf(caption, sizeof caption, "<b>Figure 8:</b> MR valve sizing results "
		    "against wrap number for %d to %d stages (colour, marker) at <i>h</i> = "
		    "%.3g mm (solid, filled) and %.3g mm (dashed, open). <i>Q</i> = %.3g × "
		    "10<sup>−3</sup> m<sup>3</sup>/s, τ<sub>y</sub> = %.3g kPa. Ring: the chosen "
		    "design, %d stages and %d wraps with <i>h</i> tuned to %.4g mm (the evaluated "
		    "valve of Table 2 and Figures 9–11 is the case's, <i>h</i> = %.4g mm). Missing "
		    "points: no geometry (Eq. 6); (c) is cut at %.3g A, three times the "
		    "short-time current rounded up to a tick.",
		    s->stages_min, s->stages_max,
		    mrlg_show(MRLG_SHOW_LENGTH, c->gaps.v[0]),
		    mrlg_show(MRLG_SHOW_LENGTH, c->gaps.v[1]), mrlg_show(MRLG_SHOW_FLOW, f->Q_max),
		    mrlg_show(MRLG_SHOW_STRESS, c->tau_y_max),
		    f->sel_stages, f->sel_wraps, mrlg_show(MRLG_SHOW_LENGTH, f->sel_h),
		    mrlg_show(MRLG_SHOW_LENGTH, f->valve.geo.h),
		    top_on_tick(3 * lim.I_short));
	}
	if (plot_figure_set_caption(fig, caption, cause) != 0)
		goto fail;
	free(x);
	free(y);
	*out = fig;
	return 0;
fail:
	free(x);
	free(y);
	plot_figure_free(fig);
	return -1;
}

static int
build_fig9(const struct report_run *r, struct plot_figure **out, char **cause)
{
	const struct mrlg_flow *f = &r->f;
	const struct mrlg_case *c = &r->c;
	const struct mrlg_valve *valves[2] = { &f->prelim_valve, &f->case_valve };
	const double taus[2] = { 0, c->tau_y_max };
	double q[PQ_POINTS], dp[PQ_POINTS];
	struct plot_figure *fig;
	struct plot_panel *p;
	struct plot_style st;
	char label[160], caption[768];
	int vi, ti, i;

	if ((fig = plot_figure_new(1, 1, cause)) == NULL)
		return -1;
	p = plot_figure_panel(fig, 0, 0);
	if (plot_panel_set_xlabel(p, "<i>Q</i> / (10<sup>−3</sup> m<sup>3</sup>/s)", cause) != 0 ||
	    plot_panel_set_ylabel(p, "Δ<i>P</i> / MPa", cause) != 0 ||
	    plot_panel_set_xrange(p, 0, NAN, cause) != 0 ||
	    plot_panel_set_yrange(p, 0, NAN, cause) != 0)
		goto fail;
	plot_panel_set_legend(p, PLOT_LEGEND_TOP_LEFT);
	for (vi = 0; vi < 2; vi++) {
		for (ti = 1; ti >= 0; ti--) {
			mrlg_pq_curve(valves[vi], taus[ti], mrlg_pq_q_range(f), PQ_POINTS, q, dp);
			for (i = 0; i < PQ_POINTS; i++) {
				q[i] = mrlg_show(MRLG_SHOW_FLOW, q[i]);
				dp[i] = mrlg_show(MRLG_SHOW_PRESSURE, dp[i]);
			}
			st = plot_style_auto((size_t)vi);
			st.dash = ti ? PLOT_SOLID : PLOT_DASHED;
			snprintf(label, sizeof label, "%s, τ<sub>y</sub> = %.3g kPa",
			    vi ? "final" : "preliminary", mrlg_show(MRLG_SHOW_STRESS, taus[ti]));
			if (plot_panel_add_series(p, q, dp, PQ_POINTS, &st, label, cause) != 0)
				goto fail;
		}
	}
	if (plot_panel_add_point(p, mrlg_show(MRLG_SHOW_FLOW, f->Q_max),
	    mrlg_show(MRLG_SHOW_PRESSURE, f->dP_target), NULL,
	    "desired (Δ<i>P</i><sub>max</sub>, <i>Q</i><sub>max</sub>)", cause) != 0)
		goto fail;
	snprintf(caption, sizeof caption, "<b>Figure 9:</b> Pressure/flow-rate characteristics "
	    "of the preliminary valve (1 stage, <i>d</i> = %.3g mm, α = %.3g, <i>h</i> = %.3g mm) "
	    "and the final valve (%d stages, %d wraps, <i>h</i> = %.3g mm, α = %.3g) at "
	    "τ<sub>y</sub> = 0 (dashed) and τ<sub>y,max</sub> = %.3g kPa (solid).",
	    mrlg_show(MRLG_SHOW_LENGTH, c->d_pre), c->alpha_pre,
	    mrlg_show(MRLG_SHOW_LENGTH, f->prelim_valve.h),
	    f->valve.feasible ? f->valve.geo.stages : f->selected.geo.stages,
	    f->valve.feasible ? f->valve.geo.wraps : f->selected.geo.wraps,
	    mrlg_show(MRLG_SHOW_LENGTH, f->case_valve.h),
	    (f->valve.feasible ? f->valve.geo.alpha : f->selected.geo.alpha),
	    mrlg_show(MRLG_SHOW_STRESS, c->tau_y_max));
	if (plot_figure_set_caption(fig, caption, cause) != 0)
		goto fail;
	*out = fig;
	return 0;
fail:
	plot_figure_free(fig);
	return -1;
}

/* ---- the impact figures: strut force against time and against stroke ---- */

enum impact_x { X_TIME, X_STROKE };

int
figures_add_samples(struct plot_panel *p, const struct mrlg_impact_result *res,
    double (*xf)(const struct mrlg_impact_sample *), double (*yf)(const struct mrlg_impact_sample *),
    const struct plot_style *st, const char *label, char **cause)
{
	double *x, *y;
	size_t i;
	int rc;

	x = malloc((res->n ? res->n : 1) * sizeof *x);
	y = malloc((res->n ? res->n : 1) * sizeof *y);
	if (x == NULL || y == NULL) {
		free(x);
		free(y);
		return mrlg_error(cause, "out of memory");
	}
	for (i = 0; i < res->n; i++) {
		x[i] = xf(&res->series[i]);
		y[i] = yf(&res->series[i]);
	}
	rc = plot_panel_add_series(p, x, y, res->n, st, label, cause);
	free(x);
	free(y);
	return rc;
}

double
figures_sample_time(const struct mrlg_impact_sample *o)
{
	return o->t;
}

double
figures_sample_force(const struct mrlg_impact_sample *o)
{
	return mrlg_show(MRLG_SHOW_FORCE, o->Fs);
}

static double
sample_stroke(const struct mrlg_impact_sample *o)
{
	return mrlg_show(MRLG_SHOW_LENGTH, o->s);
}

int
figures_add_impact(struct plot_panel *p, const struct mrlg_impact_result *res, int stroke,
    const struct plot_style *st, const char *label, char **cause)
{
	if (res->n == 0)
		return 0;
	return figures_add_samples(p, res, stroke ? sample_stroke : figures_sample_time,
	    figures_sample_force, st, label, cause);
}

/* One run's Fs (kN) against time (s) or stroke (mm). */
static int
add_run(struct plot_panel *p, const struct mrlg_review_run *run, enum impact_x xk,
    const struct plot_style *st, const char *label, char **cause)
{
	return figures_add_impact(p, run->res, xk == X_STROKE, st, label, cause);
}

static int
impact_axes(struct plot_panel *p, enum impact_x xk, const char *title, char **cause)
{
	if (plot_panel_set_title(p, title, cause) != 0 ||
	    plot_panel_set_xlabel(p, xk == X_TIME ? "<i>t</i> / s" : "Stroke <i>s</i> / mm",
	    cause) != 0 ||
	    plot_panel_set_ylabel(p, "Strut force <i>F</i><sub>s</sub> / kN", cause) != 0 ||
	    plot_panel_set_xrange(p, 0, NAN, cause) != 0 ||
	    plot_panel_set_yrange(p, 0, NAN, cause) != 0)
		return -1;
	return 0;
}

/* A label for run with its peak force, and "failed" if it did not finish. */
static void
run_label(char *buf, size_t size, const char *what, const struct mrlg_review_run *run)
{
	const struct mrlg_qty *q, *t;
	char v[32];
	size_t n;

	t = mrlg_qty_impact(&n);

	q = mrlg_qty_find(t, n, "peak_force");
	mrlg_qty_format(q, run->res->Fs_max, v, sizeof v);
	if (run->ok)
		snprintf(buf, size, "%s: peak %s %s", what, v, q->shown);
	else
		snprintf(buf, size, "%s (failed)", what);
}

/* A figure of one row per impact group: force/time left, force/stroke right.
 * Group g has runs first[g] .. first[g] + count[g], best[g] highlighted. */
static int
impact_figure(const struct report_run *r, int rows, const size_t *first, const size_t *count,
    const size_t *best, const char *const *row_title, const char *const *labels,
    struct plot_figure **out, char **cause)
{
	const struct mrlg_review *rv = &r->rv;
	struct plot_figure *fig;
	struct plot_panel *p;
	struct plot_style st;
	char label[160], title[160];
	size_t i;
	int g, xk;

	if ((fig = plot_figure_new(rows, 2, cause)) == NULL)
		return -1;
	for (g = 0; g < rows; g++) {
		for (xk = X_TIME; xk <= X_STROKE; xk++) {
			p = plot_figure_panel(fig, g, xk);
			snprintf(title, sizeof title, "(%c) %s%s%s", 'a' + 2 * g + xk, row_title[g],
			    row_title[g][0] ? ": " : "", xk == X_TIME ? "force/time" :
			    "force/stroke");
			if (impact_axes(p, (enum impact_x)xk, title, cause) != 0)
				goto fail;
			plot_panel_set_legend(p, xk == X_TIME ? PLOT_LEGEND_BEST : PLOT_LEGEND_NONE);
			for (i = first[g]; i < first[g] + count[g]; i++) {
				st = plot_style_auto(i - first[g]);
				st.highlight = i == best[g] && count[g] > 1;
				run_label(label, sizeof label, labels[i], &rv->runs[i]);
				if (add_run(p, &rv->runs[i], (enum impact_x)xk, &st, label,
				    cause) != 0)
					goto fail;
			}
		}
	}
	*out = fig;
	return 0;
fail:
	plot_figure_free(fig);
	return -1;
}

/* The first measured drop test over both panels of a one-row impact figure;
 * on failure *fig is freed and set NULL. */
static int
add_measured_overlay(const struct report_run *r, struct plot_figure **fig, char **cause)
{
	if (validation_add_measured(plot_figure_panel(*fig, 0, 0), r, 0, cause) != 0 ||
	    validation_add_measured(plot_figure_panel(*fig, 0, 1), r, 1, cause) != 0) {
		plot_figure_free(*fig);
		*fig = NULL;
		return -1;
	}
	return 0;
}

static int
need_impacts(const struct report_run *r, char **cause)
{
	if (!r->impacts)
		return mrlg_error(cause, "the landing impacts were not run");
	return 0;
}

static int
build_fig7(const struct report_run *r, struct plot_figure **out, char **cause)
{
	const struct mrlg_review *rv = &r->rv;
	const char *labels[64] = { 0 };
	char names[MRLG_REVIEW_N_GAPS][64], others[128] = "", caption[768];
	const char *rt[1] = { "" };
	size_t i, k = 0, first = rv->gap0, count = rv->n_gaps, best = rv->gap_tuned;

	if (need_impacts(r, cause) != 0)
		return -1;
	/* The round gaps by their two digits ("0.50 mm"), the tuned one as the
	 * caption gives it. */
	for (i = 0; i < count && i < MRLG_REVIEW_N_GAPS; i++) {
		double h = mrlg_show(MRLG_SHOW_LENGTH, rv->runs[first + i].valve.h);

		if (first + i == best)
			snprintf(names[i], sizeof names[i], "<i>h</i> = %.4g mm, tuned", h);
		else {
			snprintf(names[i], sizeof names[i], "<i>h</i> = %#.2g mm", h);
			k += (size_t)snprintf(others + k, k < sizeof others ? sizeof others - k : 0,
			    "%s%#.2g", k ? ", " : "", h);
		}
		labels[first + i] = names[i];
	}
	if (impact_figure(r, 1, &first, &count, &best, rt, labels, out, cause) != 0 ||
	    add_measured_overlay(r, out, cause) != 0)
		return -1;
	snprintf(caption, sizeof caption, "<b>Figure 7:</b> Tuning the gap of the "
		    "preliminary valve for the worst-case landing impact (<i>m</i><sub>p</sub> = "
		    "%.4g kg, <i>V</i><sub>sink</sub> = %.3g m/s), τ<sub>y</sub> = %.3g kPa. Thick "
		    "line: the gap of lowest peak force found by search over %.3g–%.3g mm, "
		    "<i>h</i> = %.4g mm (%.4g kN); the others, %s mm, are round gaps about it as "
		    "in the paper (0.50, 0.57, 0.65 mm about its 0.57 mm).%s",
		    r->c.mp, r->c.Vsink, mrlg_show(MRLG_SHOW_STRESS, r->c.tau_y_max),
		    mrlg_show(MRLG_SHOW_LENGTH, r->c.h_min),
		    mrlg_show(MRLG_SHOW_LENGTH, r->c.h_max),
		    mrlg_show(MRLG_SHOW_LENGTH, r->f.prelim.h),
		    mrlg_show(MRLG_SHOW_FORCE, r->f.prelim.Fs_max), others, validation_caption(r));
	return plot_figure_finish(out, caption, cause);
}

static int
build_fig10(const struct report_run *r, struct plot_figure **out, char **cause)
{
	const struct mrlg_review *rv = &r->rv;
	const char *labels[64] = { 0 };
	const char *rt[1] = { "" };
	char pre[96], fin[96], caption[768];
	size_t first = rv->worst_pre, count = 2, best = rv->worst_final;

	if (need_impacts(r, cause) != 0)
		return -1;
	snprintf(pre, sizeof pre, "preliminary");
	snprintf(fin, sizeof fin, "final");
	labels[rv->worst_pre] = pre;
	labels[rv->worst_final] = fin;
	if (impact_figure(r, 1, &first, &count, &best, rt, labels, out, cause) != 0 ||
	    add_measured_overlay(r, out, cause) != 0)
		return -1;
	snprintf(caption, sizeof caption, "<b>Figure 10:</b> Worst-case landing impact with the "
	    "final valve (thick; %d stages, %d wraps, <i>h</i> = %.3g mm) and the preliminary "
	    "valve (<i>h</i> = %.3g mm), τ<sub>y</sub> = %.3g kPa: peak strut force %.4g kN "
	    "against %.4g kN.%s", r->f.valve.feasible ? r->f.valve.geo.stages : r->f.selected.geo.stages,
	    r->f.valve.feasible ? r->f.valve.geo.wraps : r->f.selected.geo.wraps,
	    mrlg_show(MRLG_SHOW_LENGTH, rv->runs[rv->worst_final].valve.h),
	    mrlg_show(MRLG_SHOW_LENGTH, rv->runs[rv->worst_pre].valve.h),
	    mrlg_show(MRLG_SHOW_STRESS, r->c.tau_y_max),
	    mrlg_show(MRLG_SHOW_FORCE, rv->runs[rv->worst_final].res->Fs_max),
	    mrlg_show(MRLG_SHOW_FORCE, rv->runs[rv->worst_pre].res->Fs_max), validation_caption(r));
	return plot_figure_finish(out, caption, cause);
}

/* run's strut force at time t, kN, interpolated in its series. */
static double
force_at(const struct mrlg_impact_result *res, double t)
{
	size_t i;

	for (i = 1; i + 1 < res->n && res->series[i].t < t; i++)
		;
	if (res->n < 2 || res->series[i].t <= res->series[i - 1].t)
		return mrlg_show(MRLG_SHOW_FORCE, res->series[i].Fs);
	return mrlg_show(MRLG_SHOW_FORCE, res->series[i - 1].Fs + (res->series[i].Fs -
	    res->series[i - 1].Fs) * (t - res->series[i - 1].t) / (res->series[i].t -
	    res->series[i - 1].t));
}

/* A diamond in the run's colour on a force/time panel where the strut
 * first returns to full extension (the engine's t_topout), labelled when
 * label is not NULL. */
static int
mark_topout(struct plot_panel *p, const struct mrlg_review_run *run,
    const struct plot_style *run_style, const char *label, char **cause)
{
	const struct mrlg_impact_result *res = run->res;
	struct plot_style st = PLOT_STYLE_INIT;

	if (!run->ok || res->n == 0 || res->t_topout < 0 || res->t_topout > res->t_end)
		return 0;
	memcpy(st.rgb, run_style->rgb, sizeof st.rgb);
	st.marker = PLOT_MARK_DIAMOND;
	st.marker_size = 7;
	st.marker_filled = 1;
	st.width = 1;
	return plot_panel_add_point(p, res->t_topout, force_at(res, res->t_topout), &st,
	    label, cause);
}

static int
build_fig11(const struct report_run *r, struct plot_figure **out, char **cause)
{
	const struct mrlg_review *rv = &r->rv;
	const char *labels[64] = { 0 };
	char names[2 * MRLG_LIST_MAX][64], rt0[128], rt1[128], caption[768];
	const char *rt[2] = { rt0, rt1 };
	size_t first[2] = { rv->soft0, rv->vsoft0 }, count[2] = { rv->n_tau, rv->n_tau };
	size_t best[2] = { rv->soft_best, rv->vsoft_best }, i;
	int named[2] = { 0, 0 };

	if (need_impacts(r, cause) != 0)
		return -1;
	if (rv->n_tau == 0)
		return mrlg_error(cause, "control.tau_levels is empty");
	for (i = 0; i < 2 * rv->n_tau && i < 2 * MRLG_LIST_MAX; i++) {
		snprintf(names[i], sizeof names[i], "τ<sub>y</sub> = %.3g kPa",
		    mrlg_show(MRLG_SHOW_STRESS, rv->runs[rv->soft0 + i].ip.tau_y));
		labels[rv->soft0 + i] = names[i];
	}
	snprintf(rt0, sizeof rt0, "Soft impact");
	snprintf(rt1, sizeof rt1, "Very soft impact");
	if (impact_figure(r, 2, first, count, best, rt, labels, out, cause) != 0)
		return -1;
	/* The top-outs, as in the seed's Figure 11 the steps near the end;
	 * the first of each panel named, the rest by colour. */
	for (i = 0; i < 2 * rv->n_tau && i < 2 * MRLG_LIST_MAX; i++) {
		struct plot_style st = plot_style_auto(i % rv->n_tau);
		const struct mrlg_review_run *run = &rv->runs[rv->soft0 + i];
		int g = i < rv->n_tau ? 0 : 1;

		if (mark_topout(plot_figure_panel(*out, g, 0), run, &st,
		    named[g] ? NULL : "top-out", cause) != 0) {
			plot_figure_free(*out);
			*out = NULL;
			return -1;
		}
		named[g] |= run->ok && run->res->t_topout >= 0;
	}
	snprintf(caption, sizeof caption, "<b>Figure 11:</b> Landing impacts with less severe "
	    "inputs and constant yield stress (open loop), final valve. Soft: <i>m</i><sub>p</sub> "
	    "= %.4g kg, <i>V</i><sub>sink</sub> = %.3g m/s; very soft: <i>m</i><sub>p</sub> = "
	    "%.4g kg, <i>V</i><sub>sink</sub> = %.3g m/s. Thick line: the τ<sub>y</sub> of lowest "
	    "peak force — %.3g kPa (soft, %.4g kN) and %.3g kPa (very soft, %.4g kN).",
	    r->c.soft.mp, r->c.soft.Vsink, r->c.vsoft.mp, r->c.vsoft.Vsink,
	    mrlg_show(MRLG_SHOW_STRESS, rv->runs[rv->soft_best].ip.tau_y),
	    mrlg_show(MRLG_SHOW_FORCE, rv->runs[rv->soft_best].res->Fs_max),
	    mrlg_show(MRLG_SHOW_STRESS, rv->runs[rv->vsoft_best].ip.tau_y),
	    mrlg_show(MRLG_SHOW_FORCE, rv->runs[rv->vsoft_best].res->Fs_max));
	{
		size_t used = strlen(caption);

		snprintf(caption + used, sizeof caption - used, " Searched over 0–%.3g kPa, the "
		    "best constant τ<sub>y</sub> is %.3g kPa (soft) and %.3g kPa (very soft).",
		    mrlg_show(MRLG_SHOW_STRESS, r->c.tau_y_max),
		    mrlg_show(MRLG_SHOW_STRESS, r->f.soft.best.tau_y),
		    mrlg_show(MRLG_SHOW_STRESS, r->f.vsoft.best.tau_y));
		used = strlen(caption);
		snprintf(caption + used, sizeof caption - used, " Each run ends after its "
		    "first rebound (the tyre leaves the ground or the drop mass stops rising), so "
		    "the curves end at different times. ◆: first return to full extension "
		    "(top-out); the step up in force that follows comes when the top-out "
		    "stop takes the load or, after chamber 2 has cavitated, when its cavity "
		    "has closed.");
	}
	return plot_figure_finish(out, caption, cause);
}

static int
build_failsafe(const struct report_run *r, struct plot_figure **out, char **cause)
{
	const struct mrlg_review *rv = &r->rv;
	const struct mrlg_review_run *fs = &rv->runs[rv->failsafe], *fin = &rv->runs[rv->worst_final];
	char a[96], b[96], caption[768], lim[96];
	struct mrlg_strut st;
	struct plot_panel *p;
	struct plot_style sty;
	char label[160], title[96];
	double smax;
	int xk;

	if (need_impacts(r, cause) != 0)
		return -1;
	/* The fail-safe run is last; draw it and the powered final valve. */
	if ((*out = plot_figure_new(1, 2, cause)) == NULL)
		return -1;
	snprintf(a, sizeof a, "no power");
	snprintf(b, sizeof b, "powered");
	mrlg_case_strut(&r->c, &fin->valve, &st);
	smax = mrlg_strut_stroke_limit(&st);
	for (xk = X_TIME; xk <= X_STROKE; xk++) {

		p = plot_figure_panel(*out, 0, xk);
		snprintf(title, sizeof title, "(%c) %s", 'a' + xk, xk == X_TIME ? "force/time" :
		    "force/stroke");
		if (impact_axes(p, (enum impact_x)xk, title, cause) != 0)
			goto fail;
		plot_panel_set_legend(p, xk == X_STROKE ? PLOT_LEGEND_BEST : PLOT_LEGEND_NONE);
		sty = plot_style_auto(0);
		sty.highlight = 1;
		run_label(label, sizeof label, a, fs);
		if (add_run(p, fs, (enum impact_x)xk, &sty, label, cause) != 0)
			goto fail;
		sty = plot_style_auto(1);
		run_label(label, sizeof label, b, fin);
		if (add_run(p, fin, (enum impact_x)xk, &sty, label, cause) != 0)
			goto fail;
		if (xk == X_STROKE) {
			snprintf(lim, sizeof lim, "stroke limit %.4g mm",
			    mrlg_show(MRLG_SHOW_LENGTH, smax));
			if (plot_panel_add_vline(p, mrlg_show(MRLG_SHOW_LENGTH, smax), NULL, lim,
			    cause) != 0)
				goto fail;
		}
	}
	if (fs->ok)
		snprintf(caption, sizeof caption, "<b>Fail-safe case:</b> the worst-case landing "
		    "impact with the final valve and no field (power lost, τ<sub>y</sub> = 0): peak "
		    "strut force %.4g kN (%.4g kN powered), stroke %.4g mm of %.4g mm, peak "
		    "deceleration %.3g <i>g</i>.", mrlg_show(MRLG_SHOW_FORCE, fs->res->Fs_max),
		    mrlg_show(MRLG_SHOW_FORCE, fin->res->Fs_max),
		    mrlg_show(MRLG_SHOW_LENGTH, fs->res->s_max), mrlg_show(MRLG_SHOW_LENGTH, smax),
		    fs->res->decel_max);
	else
		snprintf(caption, sizeof caption, "<b>Fail-safe case:</b> the worst-case landing "
		    "impact with the final valve and no field (power lost, τ<sub>y</sub> = 0) "
		    "fails: %s.", fs->why);
	return plot_figure_finish(out, caption, cause);
fail:
	plot_figure_free(*out);
	*out = NULL;
	return -1;
}

void
figures_landing(const struct report_run *r, const struct mrlg_review_run *x, const char *name,
    struct figure_landing *out)
{
	struct mrlg_strut st;

	snprintf(out->name, sizeof out->name, "%s", name);
	out->ok = x->ok;
	mrlg_case_strut(&r->c, &x->valve, &st);
	mrlg_landing_metrics(&st, &x->ip, x->res, !x->ok, &out->m);
}

/* The review runs [first, first + n) under their own names. */
static size_t
landings_of(const struct report_run *r, size_t first, size_t n, struct figure_landing *out,
    size_t k)
{
	size_t i;

	for (i = first; i < first + n && k < FIGURE_LANDINGS_MAX; i++)
		figures_landing(r, &r->rv.runs[i], r->rv.runs[i].name, &out[k++]);
	return k;
}

static size_t
landings_fig7(const struct report_run *r, struct figure_landing *out)
{
	return landings_of(r, r->rv.gap0, r->rv.n_gaps, out, 0);
}

static size_t
landings_fig10(const struct report_run *r, struct figure_landing *out)
{
	return landings_of(r, r->rv.worst_pre, 2, out, 0);
}

static size_t
landings_fig11(const struct report_run *r, struct figure_landing *out)
{
	return landings_of(r, r->rv.soft0, 2 * r->rv.n_tau, out, 0);
}

static size_t
landings_failsafe(const struct report_run *r, struct figure_landing *out)
{
	figures_landing(r, &r->rv.runs[r->rv.failsafe], "fail-safe, no power", &out[0]);
	figures_landing(r, &r->rv.runs[r->rv.worst_final], "worst case, powered", &out[1]);
	return 2;
}

static const struct figure_def figure_table[] = {
	{ .id = FIG_7, .name = "7", .heading = "Figure 7: preliminary gap tuning", .height = 330,
	  .build = build_fig7, .landings = landings_fig7 },
	{ .id = FIG_8, .name = "8", .heading = "Figure 8: valve sizing", .height = 640, .build = build_fig8 },
	{ .id = FIG_9, .name = "9", .heading = "Figure 9: pressure/flow characteristics", .height = 420,
	  .build = build_fig9 },
	{ .id = FIG_10, .name = "10", .heading = "Figure 10: worst-case impact, final valve", .height = 330,
	  .build = build_fig10, .landings = landings_fig10 },
	{ .id = FIG_11, .name = "11", .heading = "Figure 11: less severe impacts", .height = 520,
	  .build = build_fig11, .landings = landings_fig11 },
	{ .id = FIG_ENVELOPE, .name = "envelope", .heading = "Landing envelope: peak strut force",
	  .height = 560, .build = envelope_build_force, .applies = envelope_applies },
	{ .id = FIG_GAIN, .name = "gain", .heading = "Landing envelope: gain over the passive strut",
	  .height = 330, .build = envelope_build_gain, .applies = envelope_applies,
	  .table = envelope_gain_table },
	{ .id = FIG_DRIVES, .name = "drives", .heading = "Plateau law: voltage drive against a current driver",
	  .height = 560, .build = envelope_build_drives, .applies = envelope_applies },
	{ .id = FIG_COIL, .name = "coil", .heading = "Coil speed: where the closed loop stops paying off",
	  .height = 300, .build = envelope_build_coil, .applies = envelope_applies },
	{ .id = FIG_FAILSAFE, .name = "failsafe", .heading = "Fail-safe: worst case without power", .height = 330,
	  .build = build_failsafe, .landings = landings_failsafe },
	{ .id = FIG_CERT, .name = "cert", .heading = "Certification: load against stroke of the drop cases",
	  .height = 400, .build = cert_build_figure, .landings = cert_landings,
	  .applies = cert_applies },
};

int
figures_applies(const struct figure_def *def, const struct report_run *r)
{
	return def->applies == NULL || def->applies(r);
}

const struct figure_def *
figures_table(size_t *n)
{
	*n = sizeof figure_table / sizeof figure_table[0];
	return figure_table;
}

const struct figure_def *
figures_find_name(const char *name)
{
	size_t i;

	for (i = 0; i < sizeof figure_table / sizeof figure_table[0]; i++)
		if (strcasecmp(figure_table[i].name, name) == 0)
			return &figure_table[i];
	return NULL;
}

const struct figure_def *
figures_find(enum figure_id id)
{
	size_t i;

	for (i = 0; i < sizeof figure_table / sizeof figure_table[0]; i++)
		if (figure_table[i].id == id)
			return &figure_table[i];
	return NULL;
}
