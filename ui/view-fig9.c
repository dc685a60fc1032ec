/* view-fig9.c - Figure 9: the quasi-steady pressure-flow characteristics of
 * the preliminary valve and of the case's valve at zero field and at the
 * maximum yield stress, with the (Q_max, dP_max) target marked and the
 * previous run's valve faintly behind. */
#include <config.h>

#include <math.h>
#include <stdio.h>

#include "figures.h"
#include "geometry.h"
#include "textplot.h"
#include "valve.h"
#include "views.h"

#define NPTS 48

/* Valve v's characteristic in the plot's units, L/s and MPa. */
static void
curve(const struct mrlg_valve *v, double tau, double qmax, double *x, double *y)
{
	int i;

	mrlg_pq_curve(v, tau, qmax, NPTS, x, y);
	for (i = 0; i < NPTS; i++) {
		x[i] = mrlg_show(MRLG_SHOW_FLOW, x[i]);
		y[i] = mrlg_show(MRLG_SHOW_PRESSURE, y[i]);
	}
}

void
view_fig9_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r)
{
	const struct workbench_run *cur = workbench_cur(&t->wb), *prev = workbench_prev(&t->wb);
	const struct mrlg_case *c = &t->c;
	static double x[6][NPTS], y[6][NPTS];
	struct textplot_series s[6];
	struct mrlg_valve pre, val, old;
	struct textplot p = { 0 };
	struct canvas_rect plot = *r;
	char foot[160];
	double qmax, tmax = c->tau_y_max;
	size_t n = 0;

	if (cur == NULL || !(cur->f.done & MRLG_FLOW_VALVE) || !cur->f.valve.feasible) {
		views_text(cv, r, 0, "Figure 9: the valve has no geometry", CANVAS_STYLE_TITLE);
		views_text(cv, r, 1, cur && (cur->f.done & MRLG_FLOW_VALVE) ? cur->f.valve.why :
		    cur ? cur->cause : "", CANVAS_STYLE_LIMIT);
		return;
	}
	qmax = mrlg_pq_q_range(&cur->f);
	pre = cur->f.prelim_valve;	/* at the gap of steps A-E */
	val = cur->f.case_valve;
	if (prev != NULL && (prev->f.done & MRLG_FLOW_VALVE) && prev->f.valve.feasible) {
		old = prev->f.case_valve;
		curve(&old, prev->f.c.tau_y_max, qmax, x[n], y[n]);
		s[n] = (struct textplot_series){ .x = x[n], .y = y[n], .n = NPTS,
		    .style = CANVAS_STYLE_FAINT, .glyph = '.' };
		n++;
		curve(&old, 0, qmax, x[n], y[n]);
		s[n] = (struct textplot_series){ .x = x[n], .y = y[n], .n = NPTS,
		    .style = CANVAS_STYLE_FAINT, .glyph = '.', .name = "prev" };
		n++;
	}
	curve(&pre, tmax, qmax, x[n], y[n]);
	s[n] = (struct textplot_series){ .x = x[n], .y = y[n], .n = NPTS, .name = "prelim",
	    .style = CANVAS_STYLE_SERIES + 1, .glyph = 'p' };
	n++;
	curve(&pre, 0, qmax, x[n], y[n]);
	s[n] = (struct textplot_series){ .x = x[n], .y = y[n], .n = NPTS,
	    .style = CANVAS_STYLE_SERIES + 1, .glyph = 'p' };
	n++;
	curve(&val, tmax, qmax, x[n], y[n]);
	s[n] = (struct textplot_series){ .x = x[n], .y = y[n], .n = NPTS, .name = "valve",
	    .style = CANVAS_STYLE_SERIES, .glyph = 'v' };
	n++;
	curve(&val, 0, qmax, x[n], y[n]);
	s[n] = (struct textplot_series){ .x = x[n], .y = y[n], .n = NPTS,
	    .style = CANVAS_STYLE_SERIES, .glyph = 'v' };
	n++;

	p.title = "Fig 9 P-Q";
	p.xlabel = "Q L/s";
	p.ylabel = "dP MPa";
	p.series = s;
	p.nseries = n;
	p.xmin = 0;
	p.xmax = mrlg_show(MRLG_SHOW_FLOW, qmax);
	p.yzero = 1;
	p.has_mark = 1;
	p.mark_x = mrlg_show(MRLG_SHOW_FLOW, cur->f.Q_max);
	p.mark_y = mrlg_show(MRLG_SHOW_PRESSURE, cur->f.dP_target);
	p.mark_name = "target";
	/* The caption in two lines that fit 45 columns (80x24). */
	plot.h -= 2;
	textplot_draw(cv, &plot, &p, NULL);
	snprintf(foot, sizeof foot, "valve n=%d w=%d h=%.4g mm; prelim h=%.4g mm", c->stages,
	    c->wraps, mrlg_show(MRLG_SHOW_LENGTH, c->h), mrlg_show(MRLG_SHOW_LENGTH, pre.h));
	views_text(cv, r, r->h - 2, foot, CANVAS_STYLE_LABEL);
	snprintf(foot, sizeof foot, "upper tau_y %.3g kPa, lower 0; prelim d=%.3g mm",
	    mrlg_show(MRLG_SHOW_STRESS, tmax), mrlg_show(MRLG_SHOW_LENGTH, c->d_pre));
	views_text(cv, r, r->h - 1, foot, CANVAS_STYLE_LABEL);
}
