/* view-impact.c - the landing impact: strut force against time and against
 * stroke, the previous run faintly behind, and the key metrics (peak force,
 * stroke, efficiency, Qmax, dP at Qmax).  Up and Down choose the worst case
 * (at tau_y,max), the soft or very soft impacts (at each tau level) or, with
 * a certification basis, one of its drop cases (with n, We and its verdict). */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "textplot.h"
#include "views.h"

#define SERIES_MAX (2 * WORKBENCH_IMPACTS)

static const char *const group_name[VIEWS_IMPACT_GROUPS] = {
	"worst case", "soft", "very soft",
};

/* The time series of one impact as plot arrays: t ms, Fs kN, stroke mm. */
struct arrays {
	double *t, *f, *s;
	size_t n;
};

static int
fill(struct arrays *a, const struct mrlg_impact_result *res)
{
	size_t i;

	a->n = res->n;
	a->t = malloc((res->n + 1) * sizeof *a->t);
	a->f = malloc((res->n + 1) * sizeof *a->f);
	a->s = malloc((res->n + 1) * sizeof *a->s);
	if (a->t == NULL || a->f == NULL || a->s == NULL)
		return -1;
	for (i = 0; i < res->n; i++) {
		a->t[i] = res->series[i].t * 1e3;
		a->f[i] = res->series[i].Fs * 1e-3;
		a->s[i] = res->series[i].s * 1e3;
	}
	return 0;
}

int
views_impact_groups(const struct tui *t)
{
	const struct workbench_run *cur = workbench_cur(&t->wb);

	return VIEWS_IMPACT_GROUPS + (cur != NULL && cur->rc == 0 ? (int)cur->f.cert.n : 0);
}

/* Groups past the paper's three are the drop cases, one each. */
static int
in_group(const struct workbench_impact *im, int group)
{
	if (group >= VIEWS_IMPACT_GROUPS)
		return im->kind == WORKBENCH_CERT && im->cert == group - VIEWS_IMPACT_GROUPS;
	return (int)im->kind == group;
}

/* The first impact of group in run, or NULL. */
static const struct workbench_impact *
group_first(const struct workbench_run *run, int group)
{
	int k;

	for (k = 0; run != NULL && k < run->nimp; k++)
		if (in_group(&run->imp[k], group))
			return &run->imp[k];
	return NULL;
}

/* The three lines under a drop case's plots. */
static void
cert_lines(struct canvas *cv, const struct canvas_rect *r, int row,
    const struct workbench_run *cur, const struct workbench_impact *im)
{
	const struct mrlg_cert_case *k = &cur->f.cert.cases[im->cert];
	enum mrlg_verdict v = mrlg_requirements_case_verdict(cur->f.req, cur->f.n_req,
	    im->cert);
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

/* The metrics of one impact on one line. */
static void
metrics(char *buf, size_t size, const struct workbench_impact *im)
{
	const struct mrlg_impact_result *r = im->res;

	snprintf(buf, size, "tau %-4.3g Fs %.4g kN s %.4g mm eta %.0f%% Q %.3g L/s",
	    im->tau_y * 1e-3, r->Fs_max * 1e-3, r->s_max * 1e3, r->eta * 100, r->Q_max * 1e3);
}

void
view_impact_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r)
{
	const struct workbench_run *cur = workbench_cur(&t->wb), *prev = workbench_prev(&t->wb);
	const struct workbench_run *runs[2] = { prev, cur };
	struct textplot_series ft[SERIES_MAX], fs[SERIES_MAX];
	struct arrays arr[SERIES_MAX] = { { 0 } };
	char names[SERIES_MAX][24], line[192], title[64];
	struct textplot p = { 0 };
	struct canvas_rect top, bottom;
	int group, n = 0, i, k, nlines, row, failed = 0, nm = 0, wide;

	if (cur == NULL || cur->nimp == 0 || cur->imp[0].rc == -2) {
		views_text(cv, r, 0, "Impact: not computed", CANVAS_STYLE_TITLE);
		views_text(cv, r, 1, cur ? cur->imp[0].cause : "", CANVAS_STYLE_LIMIT);
		return;
	}
	/* A basis taken away leaves no drop case to show. */
	if (t->impact_group >= views_impact_groups(t))
		t->impact_group = 0;
	group = t->impact_group;
	wide = group == WORKBENCH_WORST || group >= VIEWS_IMPACT_GROUPS;
	/* The previous run first, so that the current one draws over it. */
	for (i = 0; i < 2; i++) {
		if (runs[i] == NULL)
			continue;
		for (k = 0; k < runs[i]->nimp && n < SERIES_MAX; k++) {
			const struct workbench_impact *im = &runs[i]->imp[k];

			if (!in_group(im, group) || im->rc == -2 || im->res->n == 0)
				continue;
			if (fill(&arr[n], im->res) != 0)
				goto done;
			ft[n] = (struct textplot_series){ .x = arr[n].t, .y = arr[n].f, .n = arr[n].n };
			if (i == 0) {
				ft[n].style = CANVAS_STYLE_FAINT;
				ft[n].glyph = '.';
			} else {
				ft[n].style = CANVAS_STYLE_SERIES + (wide ? 0 : nm);
				ft[n].glyph = wide ? '*' : (char)('a' + nm);
				if (!wide) {
					snprintf(names[n], sizeof names[n], "%.3g kPa", im->tau_y * 1e-3);
					ft[n].name = names[n];
				}
				nm++;
			}
			fs[n] = ft[n];
			fs[n].x = arr[n].s;
			n++;
		}
	}
	nlines = wide ? 3 : nm;
	if (nlines > 3)
		nlines = 3;
	top = bottom = *r;
	top.h = (r->h - nlines) / 2;
	bottom.y = r->y + top.h;
	bottom.h = r->h - nlines - top.h;

	if (group >= VIEWS_IMPACT_GROUPS) {
		const struct mrlg_cert_case *ck = &cur->f.cert.cases[group - VIEWS_IMPACT_GROUPS];

		snprintf(title, sizeof title, "%.8s %s%s: Fs(t)", cur->f.c.cert.basis, ck->name,
		    ck->failsafe ? ", tau_y 0" : "");
	} else {
		snprintf(title, sizeof title, "Impact, %s: Fs(t)", group_name[group]);
	}
	p.title = title;
	p.xlabel = "t ms";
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
	if (group >= VIEWS_IMPACT_GROUPS) {
		const struct workbench_impact *im = group_first(cur, group);

		if (im != NULL)
			cert_lines(cv, r, row, cur, im);
	} else if (wide) {
		const struct workbench_impact *im = &cur->imp[0];
		const struct mrlg_impact_result *m = im->res;

		snprintf(line, sizeof line, "Fs,max %.4g kN  stroke %.4g mm  eta %.1f%%",
		    m->Fs_max * 1e-3, m->s_max * 1e3, m->eta * 100);
		views_text(cv, r, row, line, im->rc == 0 ? CANVAS_STYLE_TITLE : CANVAS_STYLE_LIMIT);
		snprintf(line, sizeof line, "Qmax %.3g L/s  dP@Qmax %.3g MPa  tau_y %.3g kPa",
		    m->Q_max * 1e3, m->dP_Qmax * 1e-6, im->tau_y * 1e-3);
		views_text(cv, r, row + 1, line, CANVAS_STYLE_TITLE);
		if (im->rc != 0)
			snprintf(line, sizeof line, "%s", im->cause);
		else if (prev != NULL && prev->nimp > 0 && prev->imp[0].rc == 0)
			snprintf(line, sizeof line, "before: Fs,max %.4g kN, stroke %.4g mm, eta %.1f%%",
			    prev->imp[0].res->Fs_max * 1e-3, prev->imp[0].res->s_max * 1e3,
			    prev->imp[0].res->eta * 100);
		else
			snprintf(line, sizeof line, "Up/Down: soft, very soft impacts%s",
			    cur->f.cert.n > 0 ? ", drop cases" : "");
		views_text(cv, r, row + 2, line, im->rc != 0 ? CANVAS_STYLE_LIMIT :
		    CANVAS_STYLE_FAINT);
	} else {
		for (k = 0, i = 0; k < cur->nimp && i < nlines; k++) {
			const struct workbench_impact *im = &cur->imp[k];

			if (!in_group(im, group))
				continue;
			if (im->rc != 0) {
				failed = 1;
				snprintf(line, sizeof line, "tau %.3g: %s", im->tau_y * 1e-3, im->cause);
			} else {
				metrics(line, sizeof line, im);
			}
			views_text(cv, r, row + i, line, failed ? CANVAS_STYLE_LIMIT :
			    CANVAS_STYLE_SERIES + i);
			failed = 0;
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
