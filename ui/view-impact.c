/* view-impact.c - the landing impact: strut force against time and against
 * stroke, the previous run faintly behind, and the key metrics (peak force,
 * stroke, efficiency, Qmax, dP at Qmax).  Up and Down choose the worst case
 * (at tau_y,max), the soft or very soft impacts (at each tau level) or, with
 * a certification basis, one of its drop cases (with n, We and its verdict).
 * With a [measurement], the first measured drop test is drawn faintly under
 * the worst case (':') and the engine's comparison with it is the last line. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "term.h"
#include "textplot.h"
#include "views.h"

#define SERIES_MAX (2 * (1 + 2 * MRLG_LIST_MAX))

/* The groups of Up/Down: the review's runs of each kind. */
static const struct {
	enum mrlg_review_kind kind;
	const char *name;
} groups[VIEWS_IMPACT_GROUPS] = {
	{ MRLG_REVIEW_WORST_FINAL, "worst case" },
	{ MRLG_REVIEW_SOFT, "soft" },
	{ MRLG_REVIEW_VSOFT, "very soft" },
};

/* The time series of one impact as plot arrays in the units the engine
 * shows them: t, Fs and stroke. */
struct arrays {
	double *t, *f, *s;
	size_t n;
};

static int
fill(struct arrays *a, const struct mrlg_impact_result *res)
{
	const struct mrlg_qty *tab, *qt, *qf, *qs;
	size_t i, n;

	tab = mrlg_qty_sample(&n);
	qt = mrlg_qty_find(tab, n, "t");
	qf = mrlg_qty_find(tab, n, "Fs");
	qs = mrlg_qty_find(tab, n, "stroke");
	a->n = res->n;
	a->t = malloc((res->n + 1) * sizeof *a->t);
	a->f = malloc((res->n + 1) * sizeof *a->f);
	a->s = malloc((res->n + 1) * sizeof *a->s);
	if (a->t == NULL || a->f == NULL || a->s == NULL)
		return -1;
	for (i = 0; i < res->n; i++) {
		a->t[i] = mrlg_qty_shown(qt, mrlg_qty_si(qt, &res->series[i]));
		a->f[i] = mrlg_qty_shown(qf, mrlg_qty_si(qf, &res->series[i]));
		a->s[i] = mrlg_qty_shown(qs, mrlg_qty_si(qs, &res->series[i]));
	}
	return 0;
}

/* The first measured test's Fs against time from touchdown and against
 * stroke, in the units the engine shows them; 0 without a measurement. */
static int
fill_measured(struct arrays *a, const struct mrlg_flow *f)
{
	const struct mrlg_qty *tab, *qf, *qs;
	const struct mrlg_test *t;
	size_t i, n, k;

	if (f->val == NULL || f->val->n == 0 || f->val->test[0].m.v[MRLG_MQ_FS] == NULL)
		return 0;
	t = &f->val->test[0];
	tab = mrlg_qty_sample(&n);
	qf = mrlg_qty_find(tab, n, "Fs");
	qs = mrlg_qty_find(tab, n, "stroke");
	a->n = t->i1 - t->i0;
	a->t = malloc((a->n + 1) * sizeof *a->t);
	a->f = malloc((a->n + 1) * sizeof *a->f);
	a->s = malloc((a->n + 1) * sizeof *a->s);
	if (a->t == NULL || a->f == NULL || a->s == NULL)
		return -1;
	for (i = 0; i < a->n; i++) {
		k = t->i0 + i;
		a->t[i] = t->m.t[k] - t->offset;
		a->f[i] = mrlg_qty_shown(qf, t->m.v[MRLG_MQ_FS][k]);
		a->s[i] = t->m.v[MRLG_MQ_STROKE] ? mrlg_qty_shown(qs, t->m.v[MRLG_MQ_STROKE][k]) :
		    NAN;
	}
	return 1;
}

/* The engine's comparison of the case with the first measured test. */
static void
measured_line(char *buf, size_t size, const struct mrlg_flow *f)
{
	const struct mrlg_test *t = &f->val->test[0];
	const struct mrlg_compare *c = &t->cmp[MRLG_MQ_FS];
	const char *name = strrchr(t->m.file, '/');
	size_t used;

	used = (size_t)snprintf(buf, size, "vs %s: Fs,max %+.2g %%  NRMSE %.3f  r %.3f",
	    name ? name + 1 : t->m.file, c->peak_error_pct, c->nrmse, c->corr);
	if (t->m.v[MRLG_MQ_STROKE] != NULL && used < size)
		snprintf(buf + used, size - used, "  smax %+.2g mm",
		    (t->s_max_sim - t->s_max_meas) * 1e3);
}

/* "Fs,max 14.52 kN": metric key of run x as its symbol, value and unit. */
static int
metric(char *buf, size_t size, const char *key, const struct mrlg_review_run *x)
{
	const struct mrlg_qty *tab, *q;
	char v[32];
	size_t n;

	tab = mrlg_qty_impact(&n);
	q = mrlg_qty_find(tab, n, key);
	mrlg_qty_format(q, mrlg_qty_si(q, x->res), v, sizeof v);
	return snprintf(buf, size, "%s %s%s%s", q->plain, v, strcmp(q->shown, "1") ? " " : "",
	    strcmp(q->shown, "1") ? q->shown : "");
}

/* Metrics keys of run x, two spaces apart, into buf. */
static void
metrics(char *buf, size_t size, const struct mrlg_review_run *x, const char *const *keys,
    size_t nkeys)
{
	size_t i, used = 0;

	buf[0] = '\0';
	for (i = 0; i < nkeys && used < size; i++) {
		if (i > 0)
			used += (size_t)snprintf(buf + used, size - used, "  ");
		if (used < size)
			used += (size_t)metric(buf + used, size - used, keys[i], x);
	}
}

int
views_impact_groups(const struct tui *t)
{
	const struct workbench_run *cur = workbench_cur(&t->wb);

	return VIEWS_IMPACT_GROUPS + (cur != NULL && cur->rc == 0 ? (int)cur->f.cert.n : 0);
}

/* The drop case of group (past the paper's three) in run, or NULL. */
static const struct mrlg_cert_case *
cert_case(const struct workbench_run *run, int group)
{
	if (run == NULL || run->rc != 0 || group < VIEWS_IMPACT_GROUPS ||
	    group - VIEWS_IMPACT_GROUPS >= (int)run->f.cert.n)
		return NULL;
	return &run->f.cert.cases[group - VIEWS_IMPACT_GROUPS];
}

/* The three lines under a drop case's plots. */
static void
cert_lines(struct canvas *cv, const struct canvas_rect *r, int row,
    const struct workbench_run *cur, const struct mrlg_cert_case *k)
{
	enum mrlg_verdict v = mrlg_requirements_case_verdict(cur->f.req, cur->f.n_req,
	    (int)(k - cur->f.cert.cases));
	char line[192];

	snprintf(line, sizeof line, "Fs,max %.4g kN  stroke %.4g mm (%.3g%% left)  eta %.1f%%",
	    k->res.Fs_max * 1e-3, k->res.s_max * 1e3, k->margin * 100, k->res.eta * 100);
	views_text(cv, r, row, line, k->bottoms ? CANVAS_STYLE_LIMIT : CANVAS_STYLE_TITLE);
	snprintf(line, sizeof line, "h %.4g mm  Vsink %.3g m/s  L %.3g  We %.4g kg",
	    k->h * 1e3, k->vsink, k->L, k->We);
	views_text(cv, r, row + 1, line, CANVAS_STYLE_TITLE);
	snprintf(line, sizeof line, "n %.3g = n_gr %.3g + L  (limit %.3g)  %s%s", k->n, k->n_gr,
	    cur->f.c.cert.n_limit, mrlg_verdict_name(v), k->bottoms ? ", bottoms" : "");
	views_text(cv, r, row + 2, line, v == MRLG_MET ? CANVAS_STYLE_FAINT : CANVAS_STYLE_LIMIT);
}

/* The yield stress of a run, kPa as the case file writes it. */
static double
tau_kpa(const struct mrlg_review_run *x)
{
	return x->ip.tau_y * 1e-3;
}

void
view_impact_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r)
{
	static const char *const line1[] = { "peak_force", "max_stroke", "efficiency" };
	static const char *const line2[] = { "q_max", "dp_at_q_max" };
	static const char *const soft_line[] = { "peak_force", "max_stroke" };
	const struct workbench_run *cur = workbench_cur(&t->wb), *prev = workbench_prev(&t->wb);
	const struct workbench_run *runs[2] = { prev, cur };
	struct textplot_series ft[SERIES_MAX], fs[SERIES_MAX];
	struct arrays arr[SERIES_MAX] = { { 0 } };
	char names[SERIES_MAX][24], line[320], title[96];
	struct textplot p = { 0 };
	struct canvas_rect top, bottom;
	const struct mrlg_review_run *x, *worst = NULL, *before = NULL;
	const struct mrlg_cert_case *ck;
	int group, n = 0, i, nlines, row, nm = 0, wide, meas = 0;
	size_t k, used;

	if (cur == NULL || cur->rv.n == 0) {
		views_text(cv, r, 0, "Impact: not computed", CANVAS_STYLE_TITLE);
		views_text(cv, r, 1, cur ? cur->cause : "", CANVAS_STYLE_LIMIT);
		return;
	}
	/* A basis taken away leaves no drop case to show. */
	if (t->impact_group >= views_impact_groups(t))
		t->impact_group = 0;
	group = t->impact_group;
	wide = group == 0 || group >= VIEWS_IMPACT_GROUPS;
	worst = &cur->rv.runs[cur->rv.worst_final];
	if (prev != NULL && prev->rv.n > 0 && prev->rv.runs[prev->rv.worst_final].ok)
		before = &prev->rv.runs[prev->rv.worst_final];
	/* The measured drop test faintly under everything, with the worst case. */
	if (group == 0 && (meas = fill_measured(&arr[n], &cur->f)) < 0)
		goto done;
	if (meas) {
		ft[n] = (struct textplot_series){ .x = arr[n].t, .y = arr[n].f, .n = arr[n].n,
		    .style = CANVAS_STYLE_FAINT, .glyph = ':' };
		fs[n] = ft[n];
		fs[n].x = arr[n].s;
		if (cur->f.val->test[0].m.v[MRLG_MQ_STROKE] == NULL)
			fs[n].n = 0;
		n++;
	}
	/* The previous run first, so that the current one draws over it. */
	for (i = 0; i < 2; i++) {
		if (runs[i] == NULL)
			continue;
		if ((ck = cert_case(runs[i], group)) != NULL && ck->res.n > 0) {
			if (fill(&arr[n], &ck->res) != 0)
				goto done;
			ft[n] = (struct textplot_series){ .x = arr[n].t, .y = arr[n].f, .n = arr[n].n,
			    .style = i == 0 ? CANVAS_STYLE_FAINT : CANVAS_STYLE_SERIES,
			    .glyph = i == 0 ? '.' : '*' };
			fs[n] = ft[n];
			fs[n].x = arr[n].s;
			n++;
			continue;
		}
		for (k = 0; group < VIEWS_IMPACT_GROUPS && k < runs[i]->rv.n && n < SERIES_MAX;
		    k++) {
			x = &runs[i]->rv.runs[k];
			if (x->kind != groups[group].kind || x->res->n == 0)
				continue;
			if (fill(&arr[n], x->res) != 0)
				goto done;
			ft[n] = (struct textplot_series){ .x = arr[n].t, .y = arr[n].f, .n = arr[n].n };
			if (i == 0) {
				ft[n].style = CANVAS_STYLE_FAINT;
				ft[n].glyph = '.';
			} else {
				ft[n].style = CANVAS_STYLE_SERIES + (wide ? 0 : nm);
				ft[n].glyph = wide ? '*' : (char)('a' + nm);
				if (!wide) {
					snprintf(names[n], sizeof names[n], "%.3g kPa", tau_kpa(x));
					ft[n].name = names[n];
				}
				nm++;
			}
			fs[n] = ft[n];
			fs[n].x = arr[n].s;
			n++;
		}
	}
	nlines = wide ? 3 + meas : nm;
	if (nlines > 3 + meas)
		nlines = 3 + meas;
	top = bottom = *r;
	top.h = (r->h - nlines) / 2;
	bottom.y = r->y + top.h;
	bottom.h = r->h - nlines - top.h;

	if ((ck = cert_case(cur, group)) != NULL)
		snprintf(title, sizeof title, "%.8s %s%s: Fs(t)", cur->f.c.cert.basis, ck->name,
		    ck->failsafe ? ", tau_y 0" : "");
	else
		snprintf(title, sizeof title, "Impact, %s: Fs(t)", groups[group].name);
	p.title = title;
	p.xlabel = "t s";
	p.ylabel = "Fs kN";
	p.series = ft;
	p.nseries = (size_t)n;
	p.yzero = 1;
	p.no_legend = wide;
	textplot_draw(cv, &top, &p, NULL);
	p.title = "Fs(stroke)";
	p.xlabel = "s mm";
	p.series = fs;
	p.no_legend = 1;
	textplot_draw(cv, &bottom, &p, NULL);

	row = r->h - nlines;
	if ((ck = cert_case(cur, group)) != NULL) {
		cert_lines(cv, r, row, cur, ck);
	} else if (wide) {
		metrics(line, sizeof line, worst, line1, 3);
		views_text(cv, r, row, line, worst->ok ? CANVAS_STYLE_TITLE : CANVAS_STYLE_LIMIT);
		metrics(line, sizeof line, worst, line2, 2);
		views_text(cv, r, row + 1, line, CANVAS_STYLE_TITLE);
		if (!worst->ok) {
			snprintf(line, sizeof line, "%s", worst->why);
		} else if (before != NULL) {
			used = (size_t)snprintf(line, sizeof line, "before: ");
			metrics(line + used, sizeof line - used, before, line1, 2);
		} else {
			snprintf(line, sizeof line, "Up/Down: soft, very soft impacts%s",
			    cur->f.cert.n > 0 ? ", drop cases" : "");
		}
		views_text(cv, r, row + 2, line, !worst->ok ? CANVAS_STYLE_LIMIT :
		    CANVAS_STYLE_FAINT);
		if (meas) {
			measured_line(line, sizeof line, &cur->f);
			views_text(cv, r, row + 3, line, CANVAS_STYLE_TITLE);
		}
	} else {
		for (k = 0, i = 0; k < cur->rv.n && i < nlines; k++) {
			x = &cur->rv.runs[k];
			if (x->kind != groups[group].kind)
				continue;
			/* The line is the legend too: the series' mark, in its style. */
			used = (size_t)snprintf(line, sizeof line, "%s %.3g kPa: ", t->ascii ?
			    (char[2]){ (char)('a' + i), '\0' } : term_glyphs()->hline, tau_kpa(x));
			if (!x->ok)
				snprintf(line + used, sizeof line - used, "%s", x->why);
			else
				metrics(line + used, sizeof line - used, x, soft_line, 2);
			views_text(cv, r, row + i, line, !x->ok ? CANVAS_STYLE_LIMIT :
			    CANVAS_STYLE_SERIES + i);
			i++;
		}
	}
done:
	for (i = 0; i < SERIES_MAX; i++) {
		free(arr[i].t);
		free(arr[i].f);
		free(arr[i].s);
	}
}
