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
		    mrlg_show(MRLG_SHOW_LENGTH, t->s_max_sim - t->s_max_meas));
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
	    mrlg_show(MRLG_SHOW_FORCE, k->res.Fs_max), mrlg_show(MRLG_SHOW_LENGTH, k->res.s_max),
	    mrlg_show(MRLG_SHOW_FRACTION, k->margin), mrlg_show(MRLG_SHOW_FRACTION, k->res.eta));
	views_text(cv, r, row, line, k->bottoms ? CANVAS_STYLE_LIMIT : CANVAS_STYLE_TITLE);
	snprintf(line, sizeof line, "h %.4g mm  Vsink %.3g m/s  L %.3g  We %.4g kg",
	    mrlg_show(MRLG_SHOW_LENGTH, k->h), k->vsink, k->L, k->We);
	views_text(cv, r, row + 1, line, CANVAS_STYLE_TITLE);
	snprintf(line, sizeof line, "n %.3g = n_gr %.3g + L  (limit %.3g)  %s%s", k->n, k->n_gr,
	    cur->f.c.cert.n_limit, mrlg_verdict_name(v), k->bottoms ? ", bottoms" : "");
	views_text(cv, r, row + 2, line, v == MRLG_MET ? CANVAS_STYLE_FAINT : CANVAS_STYLE_LIMIT);
}

/* The yield stress of a run, kPa as the case file writes it. */
static double
tau_kpa(const struct mrlg_review_run *x)
{
	return mrlg_show(MRLG_SHOW_STRESS, x->ip.tau_y);
}

/* The series of the two plots, Fs(t) and Fs(stroke), and their arrays. */
struct impact_plot {
	struct textplot_series ft[SERIES_MAX], fs[SERIES_MAX];
	struct arrays arr[SERIES_MAX];
	char names[SERIES_MAX][24];
	int n;		/* series */
	int nm;		/* of them, the current run's */
	int meas;	/* 1: the first is the measured test */
};

/* Add the series of res to both plots in style and glyph, named name (or
 * NULL).  Returns 0, or -1 when out of memory. */
static int
series_add(struct impact_plot *ip, const struct mrlg_impact_result *res, int style, char glyph,
    const char *name)
{
	int n = ip->n;

	if (fill(&ip->arr[n], res) != 0)
		return -1;
	ip->ft[n] = (struct textplot_series){ .x = ip->arr[n].t, .y = ip->arr[n].f,
	    .n = ip->arr[n].n, .style = style, .glyph = glyph, .name = name };
	ip->fs[n] = ip->ft[n];
	ip->fs[n].x = ip->arr[n].s;
	ip->n++;
	return 0;
}

/* The measured drop test of flow f faintly under everything (':'), when it
 * has one.  Returns 0, or -1 when out of memory. */
static int
series_measured(struct impact_plot *ip, const struct mrlg_flow *f)
{
	int n = ip->n;

	if ((ip->meas = fill_measured(&ip->arr[n], f)) <= 0)
		return ip->meas;
	ip->ft[n] = (struct textplot_series){ .x = ip->arr[n].t, .y = ip->arr[n].f,
	    .n = ip->arr[n].n, .style = CANVAS_STYLE_FAINT, .glyph = ':' };
	ip->fs[n] = ip->ft[n];
	ip->fs[n].x = ip->arr[n].s;
	if (f->val->test[0].m.v[MRLG_MQ_STROKE] == NULL)
		ip->fs[n].n = 0;
	ip->n++;
	return 0;
}

/* The runs of group of the previous and the current run (runs[0], runs[1];
 * either NULL), the previous first so that the current one draws over it:
 * a drop case's impact, or the review's runs of the group's kind, one mark
 * and colour each when not wide.  Returns 0, or -1 when out of memory. */
static int
series_gather(struct impact_plot *ip, const struct workbench_run *const *runs, int group,
    int wide)
{
	const struct mrlg_review_run *x;
	const struct mrlg_cert_case *ck;
	const char *name;
	size_t k;
	int i;

	for (i = 0; i < 2; i++) {
		if (runs[i] == NULL)
			continue;
		if ((ck = cert_case(runs[i], group)) != NULL && ck->res.n > 0) {
			if (series_add(ip, &ck->res, i == 0 ? CANVAS_STYLE_FAINT :
			    CANVAS_STYLE_SERIES, i == 0 ? '.' : '*', NULL) != 0)
				return -1;
			continue;
		}
		for (k = 0; group < VIEWS_IMPACT_GROUPS && k < runs[i]->rv.n && ip->n < SERIES_MAX;
		    k++) {
			x = &runs[i]->rv.runs[k];
			if (x->kind != groups[group].kind || x->res->n == 0)
				continue;
			if (i == 0) {
				if (series_add(ip, x->res, CANVAS_STYLE_FAINT, '.', NULL) != 0)
					return -1;
				continue;
			}
			name = NULL;
			if (!wide) {
				snprintf(ip->names[ip->n], sizeof ip->names[ip->n], "%.3g kPa",
				    tau_kpa(x));
				name = ip->names[ip->n];
			}
			if (series_add(ip, x->res, CANVAS_STYLE_SERIES + (wide ? 0 : ip->nm),
			    wide ? '*' : (char)('a' + ip->nm), name) != 0)
				return -1;
			ip->nm++;
		}
	}
	return 0;
}

static void
impact_plot_free(struct impact_plot *ip)
{
	int i;

	for (i = 0; i < SERIES_MAX; i++) {
		free(ip->arr[i].t);
		free(ip->arr[i].f);
		free(ip->arr[i].s);
	}
}

/* Fs(t) in top (titled title, a legend when not wide) and Fs(stroke) in
 * bottom. */
static void
plots_draw(struct canvas *cv, const struct canvas_rect *top, const struct canvas_rect *bottom,
    struct impact_plot *ip, const char *title, int wide)
{
	struct textplot p = { 0 };

	p.title = title;
	p.xlabel = "t s";
	p.ylabel = "Fs kN";
	p.series = ip->ft;
	p.nseries = (size_t)ip->n;
	p.yzero = 1;
	p.no_legend = wide;
	textplot_draw(cv, top, &p, NULL);
	p.title = "Fs(stroke)";
	p.xlabel = "s mm";
	p.series = ip->fs;
	p.no_legend = 1;
	textplot_draw(cv, bottom, &p, NULL);
}

/* The worst case's lines from row: its metrics, then why it failed, the
 * previous run's metrics or a hint, and with a measurement the comparison. */
static void
worst_lines(struct canvas *cv, const struct canvas_rect *r, int row,
    const struct workbench_run *cur, const struct workbench_run *prev, int meas)
{
	static const char *const line1[] = { "peak_force", "max_stroke", "efficiency" };
	static const char *const line2[] = { "q_max", "dp_at_q_max" };
	const struct mrlg_review_run *worst = &cur->rv.runs[cur->rv.worst_final], *before = NULL;
	char line[320];
	size_t used;

	if (prev != NULL && prev->rv.n > 0 && prev->rv.runs[prev->rv.worst_final].ok)
		before = &prev->rv.runs[prev->rv.worst_final];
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
	views_text(cv, r, row + 2, line, !worst->ok ? CANVAS_STYLE_LIMIT : CANVAS_STYLE_FAINT);
	if (meas) {
		measured_line(line, sizeof line, &cur->f);
		views_text(cv, r, row + 3, line, CANVAS_STYLE_TITLE);
	}
}

/* One line from row per run of group (soft or very soft) of cur, at most
 * nlines: the series' mark in its style (so the line is the legend too),
 * the yield stress and the metrics or why the run failed. */
static void
level_lines(const struct tui *t, struct canvas *cv, const struct canvas_rect *r, int row,
    const struct workbench_run *cur, int group, int nlines)
{
	static const char *const soft_line[] = { "peak_force", "max_stroke" };
	const struct mrlg_review_run *x;
	char line[320];
	size_t k, used;
	int i;

	for (k = 0, i = 0; k < cur->rv.n && i < nlines; k++) {
		x = &cur->rv.runs[k];
		if (x->kind != groups[group].kind)
			continue;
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

void
view_impact_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r)
{
	const struct workbench_run *cur = workbench_cur(&t->wb), *prev = workbench_prev(&t->wb);
	const struct workbench_run *runs[2] = { prev, cur };
	struct impact_plot ip = { .n = 0 };
	struct canvas_rect top, bottom;
	const struct mrlg_cert_case *ck;
	char title[96];
	int group, nlines, row, wide;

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
	/* The measured drop test goes with the worst case. */
	if ((group == 0 && series_measured(&ip, &cur->f) != 0) ||
	    series_gather(&ip, runs, group, wide) != 0)
		goto done;
	nlines = wide ? 3 + ip.meas : ip.nm;
	if (nlines > 3 + ip.meas)
		nlines = 3 + ip.meas;
	top = bottom = *r;
	top.h = (r->h - nlines) / 2;
	bottom.y = r->y + top.h;
	bottom.h = r->h - nlines - top.h;

	ck = cert_case(cur, group);
	if (ck != NULL)
		snprintf(title, sizeof title, "%.8s %s%s: Fs(t)", cur->f.c.cert.basis, ck->name,
		    ck->failsafe ? ", tau_y 0" : "");
	else
		snprintf(title, sizeof title, "Impact, %s: Fs(t)", groups[group].name);
	plots_draw(cv, &top, &bottom, &ip, title, wide);

	row = r->h - nlines;
	if (ck != NULL)
		cert_lines(cv, r, row, cur, ck);
	else if (wide)
		worst_lines(cv, r, row, cur, prev, ip.meas);
	else
		level_lines(t, cv, r, row, cur, group, nlines);
done:
	impact_plot_free(&ip);
}
