/* plot-place.c - where a panel's legend and annotations go: measured, then
 * tried at candidate places, each scored by the drawn data it would cover
 * (segments and markers, as drawn), the labels it would overlap and
 * whether it leaves the plot area; the first of the best wins.  Also the
 * trace of what was drawn, for tests (plot.h). */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "plot-int.h"
#include "text.h"

/* The scores: data covered counts one per segment plus one per
 * COST_LENGTH pt of line, and COST_MARKER per marker; overlapping a label or leaving the area is
 * worse than covering any data a panel has. */
#define COST_LENGTH	3.0
#define COST_MARKER	200.0	/* a data point hidden: worse than a line crossed */
#define COST_LABEL	1000.0
#define COST_OUTSIDE	5000.0
/* Data this close to a box counts as covered (the line's own width is
 * added). */
#define CLEARANCE	1.0
#define MARKER_CLEARANCE 3.0	/* around a marker */
/* The legend is tried on a grid of LEGEND_GRID_X × LEGEND_GRID_Y places
 * inside the area, corners included. */
#define LEGEND_GRID_X	11
#define LEGEND_GRID_Y	9
/* A reference line's label is tried at this many places along it. */
#define HLINE_STEPS	48

void
plot_legend_clear(struct plot_legend_rows *lg)
{
	size_t i;

	for (i = 0; i < lg->n; i++)
		g_object_unref(lg->text[i]);
	free(lg->text);
	free(lg->series);
	memset(lg, 0, sizeof *lg);
}

/* Measure the legend; for BELOW, lay entries out in rows of width avail. */
int
plot_legend_measure(cairo_t *cr, const struct plot_panel *p, int below,
    double avail, struct plot_legend_rows *lg, char **cause)
{
	double w, h, msize, entryw;
	size_t i, k = 0;

	memset(lg, 0, sizeof *lg);
	if (p->legend == PLOT_LEGEND_NONE)
		return 0;
	for (i = 0; i < p->nseries; i++)
		lg->n += p->series[i].label != NULL;
	if (lg->n == 0)
		return 0;
	lg->text = calloc(lg->n, sizeof *lg->text);
	lg->series = calloc(lg->n, sizeof *lg->series);
	if (lg->text == NULL || lg->series == NULL) {
		lg->n = 0;
		plot_legend_clear(lg);
		return mrlg_error(cause, "legend: out of memory");
	}
	for (i = 0; i < p->nseries; i++) {
		if (p->series[i].label == NULL)
			continue;
		lg->text[k] = text_layout(cr, p->series[i].label, TEXT_SMALL, 0,
		    below ? 0 : avail * PLOT_LEGEND_WRAP, TEXT_LEFT, cause);
		if (lg->text[k] == NULL) {
			lg->n = k;
			plot_legend_clear(lg);
			return -1;
		}
		lg->series[k] = i;
		text_size(lg->text[k], &w, &h);
		msize = p->series[i].style.marker != PLOT_MARK_NONE ?
		    2 * plot_marker_radius(&p->series[i].style) + 2 : 0;
		lg->roww = fmax(lg->roww, w);
		lg->rowh = fmax(lg->rowh, fmax(h, msize) + 1);
		k++;
	}
	entryw = PLOT_LEGEND_SAMPLE + PLOT_LEGEND_TEXT_GAP + lg->roww;
	if (below) {
		lg->cols = (int)((avail + PLOT_LEGEND_COL_GAP) / (entryw + PLOT_LEGEND_COL_GAP));
		if (lg->cols < 1)
			lg->cols = 1;
		if ((size_t)lg->cols > lg->n)
			lg->cols = (int)lg->n;
		lg->w = lg->cols * (entryw + PLOT_LEGEND_COL_GAP) - PLOT_LEGEND_COL_GAP;
		lg->h = ((lg->n + lg->cols - 1) / lg->cols) * lg->rowh;
	} else {
		lg->cols = 1;
		lg->w = entryw + 2 * PLOT_LEGEND_PAD_X;
		lg->h = lg->n * lg->rowh + 2 * PLOT_LEGEND_PAD_Y;
	}
	return 0;
}

void
plot_legend_draw(cairo_t *cr, const struct plot_panel *p, const struct plot_legend_rows *lg,
    double x, double y, int boxed)
{
	const struct plot_style *s;
	double rx, ry, th;
	size_t i;

	if (boxed) {
		cairo_new_path(cr);
		cairo_rectangle(cr, x, y, lg->w, lg->h);
		cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
		cairo_fill_preserve(cr);
		cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
		cairo_set_line_width(cr, 0.5);
		cairo_set_dash(cr, NULL, 0, 0);
		cairo_stroke(cr);
		x += PLOT_LEGEND_PAD_X;
		y += PLOT_LEGEND_PAD_Y;
	}
	for (i = 0; i < lg->n; i++) {
		s = &p->series[lg->series[i]].style;
		rx = x + (i % lg->cols) * (PLOT_LEGEND_SAMPLE + PLOT_LEGEND_TEXT_GAP +
		    lg->roww + PLOT_LEGEND_COL_GAP);
		ry = y + (i / lg->cols) * lg->rowh;
		text_size(lg->text[i], NULL, &th);
		plot_draw_sample(cr, s, rx, ry + lg->rowh / 2, PLOT_LEGEND_SAMPLE);
		cairo_set_source_rgb(cr, 0, 0, 0);
		text_draw(cr, lg->text[i], rx + PLOT_LEGEND_SAMPLE + PLOT_LEGEND_TEXT_GAP,
		    ry + (lg->rowh - th) / 2, 0, 0, 0);
	}
}


static int
box_overlap(const struct plot_box *a, const struct plot_box *b)
{
	return a->x < b->x + b->w && b->x < a->x + a->w &&
	    a->y < b->y + b->h && b->y < a->y + a->h;
}

/* The page positions of p's points, made once for all the places a legend
 * or an annotation is tried at (each place looks at every point: some 200
 * places for a reference line's label).  A series without its row (no
 * memory) has its points computed again where they are needed. */
struct place_point {
	double x, y;
	int ok;
};

struct place_points {
	const struct plot_panel *p;
	const struct plot_frame *f;
	struct place_point **row;	/* per series, or NULL */
};

static void
points_make(struct place_points *pp, const struct plot_panel *p, const struct plot_frame *f)
{
	size_t i, j;

	pp->p = p;
	pp->f = f;
	pp->row = p->nseries > 0 ? calloc(p->nseries, sizeof *pp->row) : NULL;
	for (i = 0; pp->row != NULL && i < p->nseries; i++) {
		if ((pp->row[i] = malloc((p->series[i].n + 1) * sizeof **pp->row)) == NULL)
			continue;
		for (j = 0; j < p->series[i].n; j++)
			pp->row[i][j].ok = plot_series_point(f, &p->series[i], j,
			    &pp->row[i][j].x, &pp->row[i][j].y);
	}
}

static void
points_free(struct place_points *pp)
{
	size_t i;

	for (i = 0; pp->row != NULL && i < pp->p->nseries; i++)
		free(pp->row[i]);
	free(pp->row);
}

/* Point j of series i, as plot_series_point gives it. */
static int
point_at(const struct place_points *pp, size_t i, size_t j, double *x, double *y)
{
	const struct place_point *q;

	if (pp->row == NULL || pp->row[i] == NULL)
		return plot_series_point(pp->f, &pp->p->series[i], j, x, y);
	q = &pp->row[i][j];
	*x = q->x;
	*y = q->y;
	return q->ok;
}

/* The drawn data of p that box b covers: every segment crossing b (grown
 * by half the line's width and CLEARANCE), by its length, and every marker
 * touching it. */
static double
data_cost(const struct place_points *pp, const struct plot_box *b)
{
	const struct plot_panel *p = pp->p;
	double ax = 0, ay = 0, bx, by, cx0, cy0, cx1, cy1, g, r, cost = 0, xl, yt, xr, yb;
	size_t i, j, every;
	int have_a, have_b, line;

	for (i = 0; i < p->nseries; i++) {
		const struct plot_series *s = &p->series[i];

		line = s->style.dash != PLOT_DASH_NONE;
		g = plot_line_width(&s->style) / 2 + CLEARANCE;
		xl = b->x - g, yt = b->y - g, xr = b->x + b->w + g, yb = b->y + b->h + g;
		have_a = 0;
		for (j = 0; line && j < s->n; j++) {
			have_b = point_at(pp, i, j, &bx, &by);
			/* Both ends past one edge: the clip's own first test, inline. */
			if (have_a && have_b && !((ax < xl && bx < xl) || (ax > xr && bx > xr) ||
			    (ay < yt && by < yt) || (ay > yb && by > yb))) {
				cx0 = ax, cy0 = ay, cx1 = bx, cy1 = by;
				if (mrlg_axis_clip(&cx0, &cy0, &cx1, &cy1, xl, yt, xr, yb))
					cost += 1 + hypot(cx1 - cx0, cy1 - cy0) / COST_LENGTH;
			}
			ax = bx, ay = by, have_a = have_b;
		}
		if (s->style.marker == PLOT_MARK_NONE)
			continue;
		every = s->style.marker_every > 0 ? s->style.marker_every : 1;
		r = plot_marker_radius(&s->style) + MARKER_CLEARANCE;
		for (j = 0; j < s->n; j += every) {
			if (point_at(pp, i, j, &bx, &by) &&
			    bx > b->x - r && bx < b->x + b->w + r &&
			    by > b->y - r && by < b->y + b->h + r)
				cost += COST_MARKER;
		}
	}
	return cost;
}

/* How bad a legend or annotation at b would be. */
static double
cover_cost(const struct place_points *pp, const struct plot_box *b,
    const struct plot_box *taken, size_t ntaken)
{
	const struct plot_frame *f = pp->f;
	double cost = 0;
	size_t i;

	if (b->x < f->x0 + 1 || b->y < f->y0 + 1 || b->x + b->w > f->x1 - 1 ||
	    b->y + b->h > f->y1 - 1)
		cost += COST_OUTSIDE;
	for (i = 0; i < ntaken; i++) {
		if (box_overlap(b, &taken[i]))
			cost += COST_LABEL;
	}
	return cost + data_cost(pp, b);
}

/* The corner of the area a corner legend takes. */
static void
legend_corner(const struct plot_frame *f, const struct plot_legend_rows *lg,
    int corner, struct plot_box *b)
{
	int right = corner == PLOT_LEGEND_TOP_RIGHT || corner == PLOT_LEGEND_BOTTOM_RIGHT;
	int top = corner == PLOT_LEGEND_TOP_RIGHT || corner == PLOT_LEGEND_TOP_LEFT;

	b->w = lg->w;
	b->h = lg->h;
	b->x = right ? f->x1 - PLOT_LEGEND_INSET - lg->w : f->x0 + PLOT_LEGEND_INSET;
	b->y = top ? f->y0 + PLOT_LEGEND_INSET : f->y1 - PLOT_LEGEND_INSET - lg->h;
}

int
plot_place_legend(const struct plot_panel *p, const struct plot_frame *f,
    const struct plot_legend_rows *lg, const struct plot_box *taken,
    size_t ntaken, struct plot_box *b)
{
	struct place_points pp;
	struct plot_box c, tr, bl;
	double cost, best_cost = INFINITY, d, best_d = INFINITY, fx, fy;
	int i, j;

	points_make(&pp, p, f);
	if (p->legend != PLOT_LEGEND_BEST) {
		legend_corner(f, lg, p->legend, b);
		cost = cover_cost(&pp, b, taken, ntaken);
		points_free(&pp);
		return cost < 1;
	}
	/* The grid of places, from the top right corner to the bottom left;
	 * of the places equally good, the one nearest a corner (the top
	 * right first) wins, so a free corner is always taken. */
	legend_corner(f, lg, PLOT_LEGEND_TOP_RIGHT, &tr);
	legend_corner(f, lg, PLOT_LEGEND_BOTTOM_LEFT, &bl);
	*b = tr;
	c.w = lg->w;
	c.h = lg->h;
	for (j = 0; j < LEGEND_GRID_Y; j++) {
		for (i = 0; i < LEGEND_GRID_X; i++) {
			fx = (double)i / (LEGEND_GRID_X - 1);
			fy = (double)j / (LEGEND_GRID_Y - 1);
			c.x = tr.x + fx * (bl.x - tr.x);
			c.y = tr.y + fy * (bl.y - tr.y);
			d = fmin(fx, 1 - fx) + fmin(fy, 1 - fy) +
			    0.01 * (fx > 0.5) + 0.02 * (fy > 0.5);
			cost = cover_cost(&pp, &c, taken, ntaken);
			if (cost < best_cost || (cost == best_cost && d < best_d)) {
				best_cost = cost;
				best_d = d;
				*b = c;
			}
		}
	}
	points_free(&pp);
	return best_cost < 1;
}

/* Candidate k of the box (w × h) of the annotation of m, in the order
 * tried; 0 when there is no candidate k.  A reference line's label sits
 * above or below it, at the right end, the left end, or inside (and then
 * the same one label height further off); a vertical
 * line's beside it, at the top, the bottom, or between; a point's label
 * at a diagonal, straight above or below, or beside it. */
static int
annotation_candidate(const struct plot_mark *m, const struct plot_frame *f,
    double w, double h, int k, struct plot_box *b)
{
	static const double along[] = { 1, 0, 0.9375, 0.875, 0.8125, 0.75,
	    0.6875, 0.625, 0.5625, 0.5, 0.4375, 0.375, 0.3125, 0.25, 0.1875,
	    0.125, 0.0625 };
	const int nalong = (int)(sizeof along / sizeof along[0]);
	double px, py, r, t;
	int far;

	b->w = w;
	b->h = h;
	switch (m->kind) {
	case MARK_HLINE:
		/* Next to the line, then (where the data crowds it) one
		 * label height further off; the ends above, the ends below,
		 * then inside above and below, every HLINE_STEPS-th of the way. */
		far = k / (4 + 2 * (HLINE_STEPS - 1));
		k %= 4 + 2 * (HLINE_STEPS - 1);
		if (far > 1)
			return 0;
		py = plot_frame_y(f, m->y);
		t = k < 4 ? (k % 2 == 0 ? 1 : 0) : 1 - (double)((k - 4) / 2 + 1) / HLINE_STEPS;
		b->x = f->x0 + PLOT_LINE_LABEL_INSET +
		    t * (f->x1 - f->x0 - 2 * PLOT_LINE_LABEL_INSET - w);
		b->y = (k < 4 ? k < 2 : k % 2 == 0) ?
		    py - PLOT_LINE_LABEL_GAP - h - far * h : py + PLOT_LINE_LABEL_GAP + far * h;
		return 1;
	case MARK_VLINE:
		if (k >= 4 + 2 * (nalong - 2))
			return 0;
		px = plot_frame_x(f, m->x);
		/* Top and bottom on either side, then between. */
		t = along[k < 4 ? k / 2 : 2 + (k - 4) / 2];
		b->x = k % 2 == 0 ? px + PLOT_VLINE_LABEL_GAP : px - PLOT_VLINE_LABEL_GAP - w;
		b->y = f->y1 - PLOT_VLINE_LABEL_GAP - h -
		    t * (f->y1 - f->y0 - 2 * PLOT_VLINE_LABEL_GAP - h);
		return 1;
	case MARK_POINT:
		if (k > 7)
			return 0;
		px = plot_frame_x(f, m->x);
		py = plot_frame_y(f, m->y);
		r = plot_marker_radius(&m->style) + PLOT_POINT_LABEL_GAP;
		if (k < 4) {	/* the four diagonals, right-above first */
			b->x = k % 2 == 0 ? px + r : px - r - w;
			b->y = k < 2 ? py - r - h + PLOT_POINT_LABEL_GAP :
			    py + r - PLOT_POINT_LABEL_GAP;
		} else if (k < 6) {	/* straight above, straight below */
			b->x = px - w / 2;
			b->y = k == 4 ? py - r - h : py + r;
		} else {	/* right, left */
			b->x = k == 6 ? px + r : px - r - w;
			b->y = py - h / 2;
		}
		return 1;
	}
	return 0;
}

void
plot_place_annotation(const struct plot_panel *p, const struct plot_frame *f,
    const struct plot_mark *m, double w, double h, const struct plot_box *taken,
    size_t ntaken, struct plot_box *b)
{
	struct place_points pp;
	struct plot_box c;
	double cost, best_cost = INFINITY;
	int k;

	memset(b, 0, sizeof *b);
	points_make(&pp, p, f);
	for (k = 0; annotation_candidate(m, f, w, h, k, &c); k++) {
		cost = cover_cost(&pp, &c, taken, ntaken);
		if (cost < best_cost) {
			best_cost = cost;
			*b = c;
		}
	}
	points_free(&pp);
}

void
plot_mark_box(const struct plot_mark *m, const struct plot_frame *f,
    struct plot_box *b)
{
	double r = plot_marker_radius(&m->style) + 1;

	b->x = plot_frame_x(f, m->x) - r;
	b->y = plot_frame_y(f, m->y) - r;
	b->w = b->h = 2 * r;
}

/* ---- the trace ---- */

void
plot_trace_box(struct plot_trace *t, enum plot_trace_kind kind,
    const struct plot_box *b)
{
	struct plot_trace_box *grown;

	if (t == NULL)
		return;
	if ((grown = realloc(t->box, (t->nbox + 1) * sizeof *t->box)) == NULL) {
		t->nomem = 1;
		return;
	}
	t->box = grown;
	t->box[t->nbox++] = (struct plot_trace_box){ kind, t->panels, b->x, b->y,
	    b->w, b->h };
}

static void
trace_segment(struct plot_trace *t, double x0, double y0, double x1, double y1)
{
	struct plot_trace_segment *grown;

	if ((grown = realloc(t->seg, (t->nseg + 1) * sizeof *t->seg)) == NULL) {
		t->nomem = 1;
		return;
	}
	t->seg = grown;
	t->seg[t->nseg++] = (struct plot_trace_segment){ t->panels, x0, y0, x1, y1 };
}

void
plot_trace_series(struct plot_trace *t, const struct plot_panel *p,
    const struct plot_frame *f)
{
	struct plot_box mb;
	double ax = 0, ay = 0, bx, by, cx0, cy0, cx1, cy1, r;
	size_t i, j, every;
	int have_a, have_b;

	if (t == NULL)
		return;
	for (i = 0; i < p->nseries; i++) {
		const struct plot_series *s = &p->series[i];

		have_a = 0;
		for (j = 0; s->style.dash != PLOT_DASH_NONE && j < s->n; j++) {
			have_b = plot_series_point(f, s, j, &bx, &by);
			cx0 = ax, cy0 = ay, cx1 = bx, cy1 = by;
			if (have_a && have_b && mrlg_axis_clip(&cx0, &cy0, &cx1, &cy1,
			    f->x0, f->y0, f->x1, f->y1))
				trace_segment(t, cx0, cy0, cx1, cy1);
			ax = bx, ay = by, have_a = have_b;
		}
		if (s->style.marker == PLOT_MARK_NONE)
			continue;
		every = s->style.marker_every > 0 ? s->style.marker_every : 1;
		r = plot_marker_radius(&s->style);
		for (j = 0; j < s->n; j += every) {
			if (!plot_series_point(f, s, j, &bx, &by) ||
			    bx < f->x0 - 0.5 || bx > f->x1 + 0.5 ||
			    by < f->y0 - 0.5 || by > f->y1 + 0.5)
				continue;
			mb = (struct plot_box){ bx - r, by - r, 2 * r, 2 * r };
			plot_trace_box(t, PLOT_TRACE_MARKER, &mb);
		}
	}
}
