/* view-fig8.c - Figure 8: one of the six indicators of the sweep against
 * the wrap number, one line per stage count (the first gap as lines, the
 * others as dots), the limits, the chosen design marked, and the previous
 * run faintly behind. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "textplot.h"
#include "views.h"

/* Indicator q of design d in its shown unit; NAN without a geometry. */
static double
value(const struct mrlg_qty *q, const struct mrlg_design *d)
{
	return mrlg_qty_shown(q, mrlg_qty_indicator(q, d));
}

/* Series of one sweep: per gap and stage count, y over the wraps in ys. */
static size_t
add_sweep(const struct mrlg_sweep *s, const struct mrlg_qty *q, int faint, const double *xs, double *ys,
    struct textplot_series *out, char (*names)[16])
{
	int nw = s->wraps_max - s->wraps_min + 1, gi, n, w;
	size_t k = 0;

	for (gi = 0; gi < s->n_gaps; gi++) {
		for (n = s->stages_min; n <= s->stages_max; n++, k++) {
			double *y = ys + k * (size_t)nw;

			for (w = 0; w < nw; w++)
				y[w] = value(q, mrlg_sweep_at(s, gi, n, s->wraps_min + w));
			out[k] = (struct textplot_series){
				.x = xs, .y = y, .n = (size_t)nw,
				.style = faint ? CANVAS_STYLE_FAINT :
				    CANVAS_STYLE_SERIES + (n - s->stages_min),
				.glyph = (char)(n < 10 ? '0' + n : '#'),
				.points_only = gi > 0,
			};
			if (!faint && gi == 0) {
				snprintf(names[n - s->stages_min], sizeof names[0], "n=%d", n);
				out[k].name = names[n - s->stages_min];
			}
		}
	}
	return k;
}

void
view_fig8_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r)
{
	const struct workbench_run *cur = workbench_cur(&t->wb), *prev = workbench_prev(&t->wb);
	const struct mrlg_sweep *s;
	const struct mrlg_case *c = &t->c;
	struct textplot_series *series = NULL;
	struct textplot_limit limits[2];
	struct mrlg_limit_line lines[2];
	struct mrlg_limits lim;
	const struct mrlg_qty *q = mrlg_qty_fig8((size_t)t->fig8_ind, NULL);
	const char *words;
	struct textplot p = { 0 };
	struct canvas_rect plot = *r;
	char title[96], foot[160], mark[64], ylabel[32], (*names)[16] = NULL;
	double *xs = NULL, *ys = NULL, top;
	int ind = t->fig8_ind, nw, i, use_prev;
	size_t nser, k;

	mrlg_qty_fig8((size_t)ind, &words);
	if (cur == NULL || !(cur->f.done & MRLG_FLOW_SWEEP)) {
		views_text(cv, r, 0, "Figure 8: no sweep", CANVAS_STYLE_TITLE);
		views_text(cv, r, 1, cur ? cur->cause : "", CANVAS_STYLE_LIMIT);
		return;
	}
	s = &cur->f.sweep;
	use_prev = prev != NULL && (prev->f.done & MRLG_FLOW_SWEEP) && prev->f.sweep.n == s->n &&
	    prev->f.sweep.wraps_min == s->wraps_min && prev->f.sweep.stages_min == s->stages_min;
	nw = s->wraps_max - s->wraps_min + 1;
	nser = (size_t)s->n_gaps * (size_t)(s->stages_max - s->stages_min + 1);
	xs = calloc((size_t)nw, sizeof *xs);
	ys = calloc(2 * nser * (size_t)nw, sizeof *ys);
	series = calloc(2 * nser, sizeof *series);
	names = calloc((size_t)(s->stages_max - s->stages_min + 1), sizeof *names);
	if (xs == NULL || ys == NULL || series == NULL || names == NULL) {
		views_text(cv, r, 0, "Figure 8: out of memory", CANVAS_STYLE_LIMIT);
		goto done;
	}
	for (i = 0; i < nw; i++)
		xs[i] = s->wraps_min + i;
	k = 0;
	if (use_prev)
		k += add_sweep(&prev->f.sweep, q, 1, xs, ys, series, names);
	k += add_sweep(s, q, 0, xs, ys + k * (size_t)nw, series + k, names);

	p.series = series;
	p.nseries = k;
	p.limits = limits;
	mrlg_flow_limits(&cur->f, &lim);
	p.nlimits = mrlg_qty_limit_lines(q, &lim, lines);
	for (i = 0; i < (int)p.nlimits; i++)
		limits[i] = (struct textplot_limit){ .y = mrlg_qty_shown(q, lines[i].si),
		    .name = lines[i].tag };
	/* Cut the axis where the report's figure cuts it. */
	top = mrlg_qty_axis_max(q, &lim);
	if (isfinite(top)) {
		p.ymin = 0;
		p.ymax = mrlg_qty_shown(q, top);
	}
	if ((cur->f.done & MRLG_FLOW_SELECTED)) {
		p.has_mark = 1;
		p.mark_x = cur->f.sel_wraps;
		p.mark_y = value(q, &cur->f.selected);
		snprintf(mark, sizeof mark, "n=%d w=%d", cur->f.sel_stages, cur->f.sel_wraps);
		p.mark_name = mark;
	}
	snprintf(title, sizeof title, "Fig 8(%c) %s", 'a' + ind, words);
	if (strcmp(q->shown, "1") == 0)
		snprintf(ylabel, sizeof ylabel, "%s", q->plain);
	else
		snprintf(ylabel, sizeof ylabel, "%s %s", q->plain, q->shown);
	p.title = title;
	p.ylabel = ylabel;
	p.xlabel = "wraps";
	p.xmin = s->wraps_min;
	p.xmax = s->wraps_max;
	p.yzero = q->limit == MRLG_LIMIT_NONE;
	plot.h -= 1;
	textplot_draw(cv, &plot, &p, NULL);

	/* The footer: which marks are which gap, and what the keys do here. */
	k = (size_t)snprintf(foot, sizeof foot, "%c/%d lines h=%.3g mm", 'a' + ind,
	    VIEWS_FIG8_COUNT, mrlg_show(MRLG_SHOW_LENGTH, c->gaps.v[0]));
	for (i = 1; i < s->n_gaps && k < sizeof foot; i++)
		k += (size_t)snprintf(foot + k, sizeof foot - k, "%s%.3g", i == 1 ?
		    ", dots " : " ", mrlg_show(MRLG_SHOW_LENGTH, c->gaps.v[i]));
	if (k < sizeof foot)
		snprintf(foot + k, sizeof foot - k, "%s", (cur->f.done & MRLG_FLOW_SELECTED) ? "" :
		    "  no design chosen");
	views_text(cv, r, r->h - 1, foot, CANVAS_STYLE_LABEL);
done:
	free(xs);
	free(ys);
	free(series);
	free(names);
}
