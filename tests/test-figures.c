/* test-figures.c - the report's figures, rendered from the built-in case
 * and checked by their geometry (the plot module's trace, plot.h): no
 * legend box covers a drawn line segment or marker of its panel, and no
 * annotation covers a marker.  The box-segment test here is its own
 * (slab intersection), not the plot module's clipper. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "case.h"
#include "check.h"
#include "page.h"
#include "report-figures.h"
#include "run.h"

/* Does the segment (x0, y0)-(x1, y1) meet the open box b? */
static int
segment_hits(const struct plot_trace_segment *s, const struct plot_trace_box *b)
{
	double t0 = 0, t1 = 1, d[2] = { s->x1 - s->x0, s->y1 - s->y0 };
	double o[2] = { s->x0, s->y0 }, lo[2] = { b->x, b->y };
	double hi[2] = { b->x + b->w, b->y + b->h }, ta, tb, tmp;
	int k;

	for (k = 0; k < 2; k++) {
		if (d[k] == 0) {
			if (o[k] <= lo[k] || o[k] >= hi[k])
				return 0;
			continue;
		}
		ta = (lo[k] - o[k]) / d[k];
		tb = (hi[k] - o[k]) / d[k];
		if (ta > tb)
			tmp = ta, ta = tb, tb = tmp;
		t0 = fmax(t0, ta);
		t1 = fmin(t1, tb);
		if (t0 >= t1)
			return 0;
	}
	return 1;
}

static int
boxes_meet(const struct plot_trace_box *a, const struct plot_trace_box *b)
{
	return a->x < b->x + b->w && b->x < a->x + a->w &&
	    a->y < b->y + b->h && b->y < a->y + a->h;
}

/* Count what the legends and annotations of trace t cover, printing the
 * first few. */
static int
covered(const struct plot_trace *t, const char *fig)
{
	const struct plot_trace_box *b, *m;
	size_t i, j;
	int bad = 0;

	for (i = 0; i < t->nbox; i++) {
		b = &t->box[i];
		if (b->kind == PLOT_TRACE_MARKER)
			continue;
		for (j = 0; b->kind == PLOT_TRACE_LEGEND && j < t->nseg; j++) {
			if (t->seg[j].panel == b->panel && segment_hits(&t->seg[j], b)) {
				if (bad++ < 3)
					printf("# %s panel %d: legend at (%.0f, %.0f) %.0f × %.0f pt "
					    "covers the segment (%.0f, %.0f)-(%.0f, %.0f)\n", fig,
					    b->panel, b->x, b->y, b->w, b->h, t->seg[j].x0,
					    t->seg[j].y0, t->seg[j].x1, t->seg[j].y1);
				break;
			}
		}
		for (j = 0; j < t->nbox; j++) {
			m = &t->box[j];
			if (m->kind == PLOT_TRACE_MARKER && m->panel == b->panel &&
			    boxes_meet(b, m)) {
				if (bad++ < 3)
					printf("# %s panel %d: %s at (%.0f, %.0f) covers a marker "
					    "at (%.0f, %.0f)\n", fig, b->panel,
					    b->kind == PLOT_TRACE_LEGEND ? "legend" : "annotation",
					    b->x, b->y, m->x, m->y);
				break;
			}
		}
	}
	return bad;
}

/* n skipped checks of figure what, for reason. */
static void
check_skip(int n, const char *what, const char *reason)
{
	while (n-- > 0)
		printf("ok %d - %s # SKIP %s\n", ++check_count, what, reason);
}

int
main(void)
{
	const struct figure_def *defs;
	struct report_run r;
	struct mrlg_case c;
	struct plot_figure *fig;
	struct plot_trace t = { 0 };
	cairo_surface_t *s;
	cairo_t *cr;
	char *cause = NULL, what[160];
	size_t n, i, k;
	int legends;

	if (mrlg_case_builtin(&c, &cause) != 0 ||
	    run_case(&r, &c, NULL, 0, RUN_IMPACTS | RUN_ENVELOPE, NULL, NULL, &cause) != 0) {
		printf("Bail out! built-in case: %s\n", cause);
		return 1;
	}
	defs = figures_table(&n);
	for (i = 0; i < n; i++) {
		/* Figures that need what the built-in case has not (a
		 * certification basis, measured data) refuse it: skipped. */
		if (defs[i].build(&r, &fig, &cause) != 0) {
			check_skip(2, defs[i].heading, cause);
			free(cause);
			cause = NULL;
			continue;
		}
		/* The text column of an A4 page, the height the report gives it. */
		s = cairo_recording_surface_create(CAIRO_CONTENT_COLOR, NULL);
		cr = cairo_create(s);
		plot_figure_set_trace(fig, &t);
		if (plot_figure_draw(fig, cr, PAGE_MARGIN, PAGE_MARGIN,
		    PAGE_A4_WIDTH - 2 * PAGE_MARGIN, defs[i].height, &cause) != 0) {
			printf("Bail out! drawing figure %zu: %s\n", i, cause);
			return 1;
		}
		for (k = 0, legends = 0; k < t.nbox; k++)
			legends += t.box[k].kind == PLOT_TRACE_LEGEND;
		snprintf(what, sizeof what, "%s: %d legends, %zu annotations and markers, "
		    "%zu segments traced", defs[i].heading, legends, t.nbox - legends, t.nseg);
		check_true(!t.nomem && t.nseg > 0 && legends > 0, what);
		snprintf(what, sizeof what, "%s: no legend covers a line or a marker, no "
		    "annotation a marker", defs[i].heading);
		check_true(covered(&t, defs[i].heading) == 0, what);
		plot_trace_clear(&t);
		cairo_destroy(cr);
		cairo_surface_destroy(s);
		plot_figure_free(fig);
	}
	run_free(&r);
	text_cleanup();
	return check_done();
}
