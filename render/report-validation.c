/* report-validation.c - the review's pages of measured drop tests: the
 * simulated and measured curves overlaid, the residuals, the metrics and
 * the fit, from the engine's validation and fit. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <glib.h>

#include "error.h"
#include "report-validation.h"
#include "units.h"

#define VAL_FIG_HEIGHT	560	/* pt: two rows of panels on an A4 page */
#define MEAS_GREY	0.6	/* the measured data: thin grey, under the model */
#define MEAS_WIDTH	0.5

/* How a measured quantity is shown: factor from SI, axis label, unit. */
static const struct {
	const char *key;	/* the time-series quantity (quantity.h) it is shown as */
	const char *axis, *unit;
} shown[MRLG_MQ_N] = {
	[MRLG_MQ_STROKE] = { "stroke", "Stroke <i>s</i> / mm", "mm" },
	[MRLG_MQ_FS] = { "Fs", "Strut force <i>F</i><sub>s</sub> / kN", "kN" },
	[MRLG_MQ_FT] = { "Ft", "Tyre force <i>F</i><sub>t</sub> / kN", "kN" },
	[MRLG_MQ_ACC] = { "acceleration", "Acceleration / m s<sup>−2</sup>", "m/s²" },
	[MRLG_MQ_P1] = { "P1", "<i>P</i><sub>1</sub> / MPa", "MPa" },
	[MRLG_MQ_P2] = { "P2", "<i>P</i><sub>2</sub> / MPa", "MPa" },
};

/* A measured quantity q's SI value v in the unit it is shown in: the time
 * series' quantity's (quantity.h). */
static double
show_mq(int q, double v)
{
	size_t n;
	const struct mrlg_qty *t = mrlg_qty_sample(&n);

	return mrlg_qty_shown(mrlg_qty_find(t, n, shown[q].key), v);
}

static const char *
base_name(const char *path)
{
	const char *s = strrchr(path, '/');

	return s ? s + 1 : path;
}

/* Measured quantity qy of test t against time from touchdown (qx < 0) or
 * against measured quantity qx, over the rows compared. */
static int
add_measured(struct plot_panel *p, const struct mrlg_test *t, int qx, int qy,
    const char *label, char **cause)
{
	size_t n = t->i1 - t->i0, i;
	double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
	struct plot_style st = PLOT_STYLE_INIT;
	int rc;

	if (x == NULL || y == NULL) {
		free(x);
		free(y);
		return mrlg_error(cause, "out of memory");
	}
	for (i = 0; i < n; i++) {
		x[i] = qx < 0 ? t->m.t[t->i0 + i] - t->offset : show_mq(qx, t->m.v[qx][t->i0 + i]);
		y[i] = show_mq(qy, t->m.v[qy][t->i0 + i]);
	}
	st.rgb[0] = st.rgb[1] = st.rgb[2] = MEAS_GREY;
	st.width = MEAS_WIDTH;
	rc = plot_panel_add_series(p, x, y, n, &st, label, cause);
	free(x);
	free(y);
	return rc;
}

/* The simulation of a test: qy against time from the measured touchdown
 * (shifted by dt) or against qx. */
static int
add_sim(struct plot_panel *p, const struct mrlg_impact_result *res, int qx, int qy, double dt,
    const struct plot_style *st, const char *label, char **cause)
{
	double *x = malloc(res->n * sizeof *x), *y = malloc(res->n * sizeof *y);
	size_t i;
	int rc;

	if (x == NULL || y == NULL) {
		free(x);
		free(y);
		return mrlg_error(cause, "out of memory");
	}
	for (i = 0; i < res->n; i++) {
		x[i] = qx < 0 ? res->series[i].t + dt : show_mq(qx, mrlg_validate_sample(&res->series[i], qx));
		y[i] = show_mq(qy, mrlg_validate_sample(&res->series[i], qy));
	}
	rc = plot_panel_add_series(p, x, y, res->n, st, label, cause);
	free(x);
	free(y);
	return rc;
}

int
validation_add_measured(struct plot_panel *p, const struct report_run *r, int vs_stroke,
    char **cause)
{
	const struct mrlg_test *t;
	char label[160];

	if (r->f.val == NULL || r->f.val->n == 0)
		return 0;
	t = &r->f.val->test[0];
	if (t->m.v[MRLG_MQ_FS] == NULL || (vs_stroke && t->m.v[MRLG_MQ_STROKE] == NULL))
		return 0;
	snprintf(label, sizeof label, "measured (%s)", base_name(t->m.file));
	return add_measured(p, t, vs_stroke ? MRLG_MQ_STROKE : -1, MRLG_MQ_FS, label, cause);
}

const char *
validation_caption(const struct report_run *r)
{
	if (r->f.val == NULL || r->f.val->test[0].m.v[MRLG_MQ_FS] == NULL)
		return "";
	return " Thin grey: the first measured drop test (its own conditions; see the "
	    "validation page), against time from its touchdown.";
}

/* One overlay panel: qy against time (qx < 0) or qx, every test. */
static int
overlay_panel(struct plot_panel *p, const struct report_run *r, int qx, int qy,
    const char *title, char **cause)
{
	const struct mrlg_validation *v = r->f.val, *fv = r->f.fitval;
	struct plot_style st;
	char label[200];
	int i;

	if (plot_panel_set_title(p, title, cause) != 0 ||
	    plot_panel_set_xlabel(p, qx < 0 ? "<i>t</i> from touchdown / s" : shown[qx].axis,
	    cause) != 0 || plot_panel_set_ylabel(p, shown[qy].axis, cause) != 0)
		return -1;
	plot_panel_set_legend(p, qx < 0 && qy == MRLG_MQ_FS ? PLOT_LEGEND_BEST : PLOT_LEGEND_NONE);
	for (i = 0; i < v->n; i++) {
		const struct mrlg_test *t = &v->test[i];

		if (t->m.v[qy] == NULL || (qx >= 0 && t->m.v[qx] == NULL))
			continue;
		snprintf(label, sizeof label, "measured: %s", base_name(t->m.file));
		if (add_measured(p, t, qx, qy, v->n == 1 ? "measured" : label, cause) != 0)
			return -1;
		st = plot_style_auto(2 * (size_t)i);
		snprintf(label, sizeof label, "case%s%s", v->n == 1 ? "" : ", ",
		    v->n == 1 ? "" : base_name(t->m.file));
		if (add_sim(p, &t->run, qx, qy, 0.0, &st, label, cause) != 0)
			return -1;
		if (fv == NULL)
			continue;
		st = plot_style_auto(2 * (size_t)i + 1);
		snprintf(label, sizeof label, "fitted%s%s", v->n == 1 ? "" : ", ",
		    v->n == 1 ? "" : base_name(t->m.file));
		/* The fit moved the touchdown: its curve keeps its own offset. */
		if (add_sim(p, &fv->test[i].run, qx, qy, fv->test[i].offset - t->offset, &st,
		    label, cause) != 0)
			return -1;
	}
	return 0;
}

/* (simulated - measured) / noise of every quantity, of the fit if it ran. */
static int
residual_panel(struct plot_panel *p, const struct report_run *r, const char *title,
    char **cause)
{
	const struct mrlg_validation *v = r->f.fitval ? r->f.fitval : r->f.val;
	static const char *const names[MRLG_MQ_N] = { "stroke", "<i>F</i><sub>s</sub>",
		"<i>F</i><sub>t</sub>", "acceleration", "<i>P</i><sub>1</sub>",
		"<i>P</i><sub>2</sub>" };
	struct plot_style st;
	char label[200];
	int i, q, k = 0;

	if (plot_panel_set_title(p, title, cause) != 0 ||
	    plot_panel_set_xlabel(p, "<i>t</i> from touchdown / s", cause) != 0 ||
	    plot_panel_set_ylabel(p, "(simulated − measured) / noise", cause) != 0)
		return -1;
	plot_panel_set_legend(p, PLOT_LEGEND_BEST);
	for (i = 0; i < v->n; i++) {
		const struct mrlg_test *t = &v->test[i];
		size_t n = t->i1 - t->i0, j;
		double *x, *res, *y;
		int rc = 0;

		/* The engine's residuals: n per measured quantity, in enum order. */
		x = malloc(n * sizeof *x);
		res = malloc(mrlg_validate_nres(t) * sizeof *res);
		if (x == NULL || res == NULL) {
			free(x);
			free(res);
			return mrlg_error(cause, "out of memory");
		}
		mrlg_validate_residuals(t, t->offset, res);
		for (j = 0; j < n; j++)
			x[j] = t->m.t[t->i0 + j] - t->offset;
		for (q = 0, y = res; q < MRLG_MQ_N && rc == 0; q++) {
			if (t->m.v[q] == NULL)
				continue;
			st = plot_style_auto((size_t)k++);
			st.width = MEAS_WIDTH;
			snprintf(label, sizeof label, "%s%s%s", names[q], v->n == 1 ? "" : ", test ",
			    v->n == 1 ? "" : (const char *[]){ "1", "2", "3", "4", "5", "6", "7",
			    "8" }[i]);
			rc = plot_panel_add_series(p, x, y, n, &st, label, cause);
			y += n;
		}
		free(x);
		free(res);
		if (rc != 0)
			return -1;
	}
	return 0;
}

static int
overlay_figure(const struct report_run *r, struct plot_figure **out, char **cause)
{
	const struct mrlg_test *t0 = &r->f.val->test[0];
	int have_fs = t0->m.v[MRLG_MQ_FS] != NULL, have_s = t0->m.v[MRLG_MQ_STROKE] != NULL;
	int first = have_fs ? MRLG_MQ_FS : have_s ? MRLG_MQ_STROKE : 0, rows, q;
	struct plot_figure *fig;
	char caption[1024];

	while (first < MRLG_MQ_N && t0->m.v[first] == NULL)
		first++;
	rows = have_fs && have_s ? 2 : 1;
	if ((fig = plot_figure_new(rows, 2, cause)) == NULL)
		return -1;
	q = have_fs && have_s ? MRLG_MQ_FS : first;
	if (overlay_panel(plot_figure_panel(fig, 0, 0), r, -1, q, have_fs && have_s ?
	    "(a) strut force/time" : "(a) against time", cause) != 0)
		goto fail;
	if (rows == 2) {
		if (overlay_panel(plot_figure_panel(fig, 0, 1), r, -1, MRLG_MQ_STROKE,
		    "(b) stroke/time", cause) != 0 ||
		    overlay_panel(plot_figure_panel(fig, 1, 0), r, MRLG_MQ_STROKE, MRLG_MQ_FS,
		    "(c) force/stroke", cause) != 0 ||
		    residual_panel(plot_figure_panel(fig, 1, 1), r, r->f.fitval ?
		    "(d) residuals of the fit" : "(d) residuals", cause) != 0)
			goto fail;
	} else if (residual_panel(plot_figure_panel(fig, 0, 1), r, r->f.fitval ?
	    "(b) residuals of the fit" : "(b) residuals", cause) != 0) {
		goto fail;
	}
	snprintf(caption, sizeof caption, "<b>Validation:</b> the case's valve simulated at the "
	    "conditions of each measured drop test (grey: measured; solid: the case as given%s). "
	    "Time is from the touchdown found in (or given for) each record. Residuals are in "
	    "units of each quantity's noise, estimated from the data.", r->f.fitval ?
	    "; the other: with the fitted values" : "");
	if (plot_figure_set_caption(fig, caption, cause) != 0)
		goto fail;
	*out = fig;
	return 0;
fail:
	plot_figure_free(fig);
	return -1;
}

/* "%.4g" of v in SI unit si shown in unit to (as given when it cannot be). */
static void
in_unit(char *buf, size_t size, double v, const char *si, const char *to)
{
	double x;

	if (to[0] == '\0' || mrlg_units_from_si(v, si, to, &x, NULL) != 0)
		x = v;
	snprintf(buf, size, "%.4g", x);
}

/* A table of n columns with these headers (the first nleft left-aligned,
 * the rest right-aligned) and caption; NULL with *cause on failure. */
static struct page_table *
new_table(size_t n, const char *const *heads, size_t nleft, const char *caption, char **cause)
{
	struct page_table *t = page_table_new(n, cause);
	size_t k;

	if (t == NULL)
		return NULL;
	for (k = 0; k < n; k++)
		if (page_table_set_column(t, k, heads[k], k < nleft ? TEXT_LEFT : TEXT_RIGHT,
		    cause) != 0)
			break;
	if (k < n || page_table_set_caption(t, caption, cause) != 0) {
		page_table_free(t);
		return NULL;
	}
	return t;
}

static int
metrics_table(struct page_doc *d, const struct report_run *r, char **cause)
{
	const struct mrlg_validation *v = r->f.val;
	static const char *const heads[] = { "Test: quantity", "Peak meas. / sim.",
		"Peak error", "Time-of-peak error", "RMS", "NRMSE record / stroke", "r" };
	struct page_table *t = new_table(7, heads, 1, "<b>Metrics</b> of the case as given "
	    "against each measured test (simulated − measured): peaks, the time of the peak, "
	    "RMS over the whole record compared, RMS normalised by the measured range over the "
	    "record and over the compression stroke, and the correlation coefficient r.", cause);
	char c[7][96];
	int i, q, rc = -1;

	if (t == NULL)
		return -1;
	for (i = 0; i < v->n; i++) {
		const struct mrlg_test *ts = &v->test[i];

		for (q = 0; q < MRLG_MQ_N; q++) {
			const struct mrlg_compare *m = &ts->cmp[q];

			if (ts->m.v[q] == NULL)
				continue;
			snprintf(c[0], sizeof c[0], "%d: %s / %s", i + 1, mrlg_mq_label(q),
			    shown[q].unit);
			snprintf(c[1], sizeof c[1], "%.4g / %.4g", show_mq(q, m->peak_meas),
			    show_mq(q, m->peak_sim));
			snprintf(c[2], sizeof c[2], "%.3g (%.2g %%)", show_mq(q, m->peak_error),
			    m->peak_error_pct);
			snprintf(c[3], sizeof c[3], "%.3g ms",
			    mrlg_show(MRLG_SHOW_TIME, m->t_peak_error));
			snprintf(c[4], sizeof c[4], "%.3g", show_mq(q, m->rms));
			snprintf(c[5], sizeof c[5], "%.3g / %.3g", m->nrmse, m->nrmse_comp);
			snprintf(c[6], sizeof c[6], "%.4f", m->corr);
			if (page_table_add(t, cause, c[0], c[1], c[2], c[3], c[4], c[5], c[6]) != 0)
				goto out;
		}
	}
	rc = page_doc_table(d, t, cause);
out:
	page_table_free(t);
	return rc;
}

static int
tests_table(struct page_doc *d, const struct report_run *r, char **cause)
{
	const struct mrlg_validation *v = r->f.val;
	static const char *const heads[] = { "Test: file", "Conditions", "Touchdown",
		"Rows used / skipped / compared", "Max. stroke meas. / sim.",
		"Energy to max. stroke meas. / sim." };
	struct page_table *t = new_table(6, heads, 6, "<b>The tests</b> as read and simulated.",
	    cause);
	char c[6][400];
	int i, rc = -1;

	if (t == NULL)
		return -1;
	for (i = 0; i < v->n; i++) {
		const struct mrlg_test *ts = &v->test[i];
		gchar *e = g_markup_escape_text(base_name(ts->m.file), -1);

		snprintf(c[0], sizeof c[0], "%d: %.300s", i + 1, e);
		g_free(e);
		snprintf(c[1], sizeof c[1], "%.4g kg, %.3g m/s, <i>L</i> %.4g N, τ<sub>y</sub> "
		    "%.3g kPa", ts->ip.mp, ts->ip.vsink, ts->ip.lift,
		    mrlg_show(MRLG_SHOW_STRESS, ts->ip.tau_y));
		snprintf(c[2], sizeof c[2], "%.4g ms (%s)", mrlg_show(MRLG_SHOW_TIME, ts->offset),
		    ts->offset_auto ? "found" : "given");
		snprintf(c[3], sizeof c[3], "%zu / %zu / %zu", ts->m.n, ts->m.skipped,
		    ts->i1 - ts->i0);
		if (ts->m.v[MRLG_MQ_STROKE] != NULL)
			snprintf(c[4], sizeof c[4], "%.4g / %.4g mm",
			    mrlg_show(MRLG_SHOW_LENGTH, ts->s_max_meas),
			    mrlg_show(MRLG_SHOW_LENGTH, ts->s_max_sim));
		else
			snprintf(c[4], sizeof c[4], "not measured / %.4g mm",
			    mrlg_show(MRLG_SHOW_LENGTH, ts->s_max_sim));
		if (ts->m.v[MRLG_MQ_STROKE] != NULL && ts->m.v[MRLG_MQ_FS] != NULL)
			snprintf(c[5], sizeof c[5], "%.4g / %.4g J", ts->E_meas, ts->E_sim);
		else
			snprintf(c[5], sizeof c[5], "not measured / %.4g J", ts->E_sim);
		if (page_table_add(t, cause, c[0], c[1], c[2], c[3], c[4], c[5]) != 0)
			goto out;
	}
	rc = page_doc_table(d, t, cause);
out:
	page_table_free(t);
	return rc;
}

static int
fit_tables(struct page_doc *d, const struct report_run *r, char **cause)
{
	const struct mrlg_fit *fit = r->f.fit;
	static const char *const heads[] = { "Parameter", "Case", "Fitted", "Standard error",
		"95 % interval", "Unit" };
	struct page_table *t = new_table(6, heads, 1, "<b>Fit</b>: the parameters identified "
	    "from all the tests at once (nonlinear least squares, GSL's trust region), with "
	    "standard errors from the Jacobian and 95 % intervals.", cause), *cm = NULL;
	char c[6][160], para[1024], lo[64], hi[64];
	const char *cells[MRLG_FIT_MAX + 1];
	int i, j, rc = -1;

	if (t == NULL)
		return -1;
	for (i = 0; i < fit->np; i++) {
		const struct mrlg_fit_param *p = &fit->p[i];
		const char *u = p->schema->shown[0] ? p->schema->shown : "";

		snprintf(c[0], sizeof c[0], "<tt>%s</tt>", p->k->key);
		in_unit(c[1], sizeof c[1], p->start, p->schema->unit, u);
		in_unit(c[2], sizeof c[2], p->value, p->schema->unit, u);
		in_unit(c[3], sizeof c[3], p->stderr_, p->schema->unit, u);
		in_unit(lo, sizeof lo, p->lo95, p->schema->unit, u);
		in_unit(hi, sizeof hi, p->hi95, p->schema->unit, u);
		snprintf(c[4], sizeof c[4], "%s – %s", lo, hi);
		snprintf(c[5], sizeof c[5], "%s", u[0] ? u : "–");
		if (page_table_add(t, cause, c[0], c[1], c[2], c[3], c[4], c[5]) != 0)
			goto out;
	}
	if (page_doc_table(d, t, cause) != 0)
		goto out;
	snprintf(para, sizeof para, "RMS residual %.4g noise deviations at the case's values, "
	    "%.4g at the fit (about 1 when the model explains the data to their noise); %d "
	    "iterations, %lu impacts, %zu residuals, %d time offset%s fitted with the "
	    "parameters.%s%s%s", fit->residual_before, fit->residual_after, fit->iterations,
	    fit->impacts, fit->nres, fit->noffsets, fit->noffsets == 1 ? "" : "s",
	    fit->warning[0] ? " <b>Warning: " : "", fit->warning, fit->warning[0] ? ".</b>" : "");
	if (page_doc_paragraph(d, para, cause) != 0)
		goto out;
	if (fit->np < 2) {
		rc = 0;
		goto out;
	}
	if ((cm = page_table_new((size_t)fit->np + 1, cause)) == NULL ||
	    page_table_set_caption(cm, "<b>Correlation</b> of the fitted parameters.",
	    cause) != 0 || page_table_set_column(cm, 0, "", TEXT_LEFT, cause) != 0)
		goto out;
	for (j = 0; j < fit->np; j++)
		if (page_table_set_column(cm, (size_t)j + 1, fit->p[j].k->key, TEXT_RIGHT,
		    cause) != 0)
			goto out;
	for (i = 0; i < fit->np; i++) {
		char cc[MRLG_FIT_MAX + 1][64];

		snprintf(cc[0], sizeof cc[0], "%s", fit->p[i].k->key);
		cells[0] = cc[0];
		for (j = 0; j < fit->np; j++) {
			snprintf(cc[j + 1], sizeof cc[j + 1], "%.3f", fit->corr[i][j]);
			cells[j + 1] = cc[j + 1];
		}
		if (page_table_add_row(cm, cells, cause) != 0)
			goto out;
	}
	rc = page_doc_table(d, cm, cause);
out:
	page_table_free(t);
	page_table_free(cm);
	return rc;
}

int
validation_pages(struct page_doc *d, const struct report_run *r, char **cause)
{
	struct plot_figure *fig = NULL;
	int rc;

	if (r->f.val == NULL)
		return 0;
	if (overlay_figure(r, &fig, cause) != 0)
		return -1;
	rc = page_doc_new_page(d, cause) != 0 ||
	    page_doc_heading(d, 1, "Validation against measured drop tests", cause) != 0 ||
	    page_doc_figure(d, fig, VAL_FIG_HEIGHT, cause) != 0 ? -1 : 0;
	plot_figure_free(fig);
	if (rc != 0 || page_doc_new_page(d, cause) != 0 ||
	    page_doc_heading(d, 1, "Validation: metrics", cause) != 0 ||
	    tests_table(d, r, cause) != 0 || metrics_table(d, r, cause) != 0)
		return -1;
	return r->f.fit != NULL ? fit_tables(d, r, cause) : 0;
}
