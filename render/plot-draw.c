/* plot-draw.c - drawing a panel: lines in their dash patterns, markers,
 * labels on a white backing, and plot_panel_draw, which measures the panel
 * to find the plot area and then draws back to front: grid, reference
 * lines, series, markers, frame and ticks, axis labels, annotations and the
 * legend (placed by plot-place.c). */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "plot-int.h"
#include "text.h"

double
plot_frame_x(const struct plot_frame *f, double x)
{
	return f->x0 + (x - f->tx.lo) / (f->tx.hi - f->tx.lo) * (f->x1 - f->x0);
}

double
plot_frame_y(const struct plot_frame *f, double y)
{
	return f->y1 - (y - f->ty.lo) / (f->ty.hi - f->ty.lo) * (f->y1 - f->y0);
}

double
plot_line_width(const struct plot_style *s)
{
	double w = s->width > 0 ? s->width : PLOT_LINE_WIDTH;

	return s->highlight ? PLOT_HIGHLIGHT * w : w;
}

void
plot_set_line(cairo_t *cr, const struct plot_style *s)
{
	static const double dashed[] = { 4.5, 2.5 };
	static const double dotted[] = { 0.01, 2.4 };
	static const double dashdot[] = { 5.5, 2.2, 0.01, 2.2 };
	static const double longdash[] = { 9, 3 };
	double pattern[4], w, k;
	const double *d = NULL;
	int i, n = 0;

	w = plot_line_width(s);
	cairo_set_source_rgb(cr, s->rgb[0], s->rgb[1], s->rgb[2]);
	cairo_set_line_width(cr, w);
	cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
	cairo_set_line_cap(cr, s->dash == PLOT_DOTTED || s->dash == PLOT_DASHDOT ?
	    CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
	switch (s->dash) {
	case PLOT_DASHED:
		d = dashed, n = 2;
		break;
	case PLOT_DOTTED:
		d = dotted, n = 2;
		break;
	case PLOT_DASHDOT:
		d = dashdot, n = 4;
		break;
	case PLOT_LONGDASH:
		d = longdash, n = 2;
		break;
	case PLOT_SOLID:
	case PLOT_DASH_NONE:
		break;
	}
	/* Thick lines get longer dashes so the pattern stays visible. */
	k = w > PLOT_LINE_WIDTH ? w / PLOT_LINE_WIDTH : 1;
	for (i = 0; i < n; i++)
		pattern[i] = d[i] * k;
	cairo_set_dash(cr, pattern, n, 0);
}

/* Page position of point i of s, 0 if it is not drawable. */
int
plot_series_point(const struct plot_frame *f, const struct plot_series *s, size_t i,
    double *px, double *py)
{
	if (!isfinite(s->x[i]) || !isfinite(s->y[i]))
		return 0;
	*px = plot_frame_x(f, s->x[i]);
	*py = plot_frame_y(f, s->y[i]);
	return isfinite(*px) && isfinite(*py);
}

/* The polyline of s, broken at non-finite points and clipped to a box a
 * little larger than the area, so cairo never sees huge coordinates. */
static void
draw_polyline(cairo_t *cr, const struct plot_frame *f, const struct plot_series *s)
{
	double ax, ay, bx, by, cx0, cy0, cx1, cy1, lx = 0, ly = 0;
	struct plot_thin thin = { .pending = 0 };
	int have_a, have_b, pen = 0;
	size_t i;

	if (s->style.dash == PLOT_DASH_NONE || s->n < 2)
		return;
	cairo_new_path(cr);
	have_a = plot_series_point(f, s, 0, &ax, &ay);
	for (i = 1; i < s->n; i++) {
		have_b = plot_series_point(f, s, i, &bx, &by);
		if (have_a && have_b) {
			cx0 = ax, cy0 = ay, cx1 = bx, cy1 = by;
			if (mrlg_axis_clip(&cx0, &cy0, &cx1, &cy1,
			    f->x0 - PLOT_CLIP_MARGIN, f->y0 - PLOT_CLIP_MARGIN,
			    f->x1 + PLOT_CLIP_MARGIN, f->y1 + PLOT_CLIP_MARGIN)) {
				if (!pen || cx0 != lx || cy0 != ly)
					plot_thin_move(&thin, cr, cx0, cy0);
				plot_thin_line(&thin, cx1, cy1);
				lx = cx1, ly = cy1;
				pen = 1;
			} else
				pen = 0;
		} else
			pen = 0;
		ax = bx, ay = by, have_a = have_b;
	}
	plot_thin_flush(&thin);
	plot_set_line(cr, &s->style);
	cairo_stroke(cr);
}

double
plot_marker_radius(const struct plot_style *s)
{
	double r = (s->marker_size > 0 ? s->marker_size : PLOT_MARKER_SIZE) / 2;

	return s->highlight ? 1.3 * r : r;
}

void
plot_draw_marker(cairo_t *cr, const struct plot_style *s, double x, double y)
{
	double r, lw, a;
	int i;

	r = plot_marker_radius(s);
	lw = fmin(plot_line_width(s), 1.4);
	cairo_new_path(cr);
	switch (s->marker) {
	case PLOT_MARK_NONE:
		return;
	case PLOT_MARK_CIRCLE:
		cairo_arc(cr, x, y, r, 0, 2 * M_PI);
		break;
	case PLOT_MARK_SQUARE:
		cairo_rectangle(cr, x - 0.9 * r, y - 0.9 * r, 1.8 * r, 1.8 * r);
		break;
	case PLOT_MARK_TRIANGLE:
		cairo_move_to(cr, x, y - 1.15 * r);
		cairo_line_to(cr, x + r, y + 0.6 * r);
		cairo_line_to(cr, x - r, y + 0.6 * r);
		cairo_close_path(cr);
		break;
	case PLOT_MARK_DIAMOND:
		cairo_move_to(cr, x, y - 1.2 * r);
		cairo_line_to(cr, x + 0.9 * r, y);
		cairo_line_to(cr, x, y + 1.2 * r);
		cairo_line_to(cr, x - 0.9 * r, y);
		cairo_close_path(cr);
		break;
	case PLOT_MARK_STAR:
		for (i = 0; i < 10; i++) {
			a = -M_PI / 2 + i * M_PI / 5;
			if (i == 0)
				cairo_move_to(cr, x + 1.3 * r * cos(a), y + 1.3 * r * sin(a));
			else
				cairo_line_to(cr, x + (i % 2 ? 0.55 : 1.3) * r * cos(a),
				    y + (i % 2 ? 0.55 : 1.3) * r * sin(a));
		}
		cairo_close_path(cr);
		break;
	case PLOT_MARK_CROSS:
	case PLOT_MARK_PLUS:
		a = s->marker == PLOT_MARK_CROSS ? 0.8 * r : r;
		cairo_set_dash(cr, NULL, 0, 0);
		cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
		cairo_set_line_width(cr, lw);
		cairo_set_source_rgb(cr, s->rgb[0], s->rgb[1], s->rgb[2]);
		if (s->marker == PLOT_MARK_CROSS) {
			cairo_move_to(cr, x - a, y - a);
			cairo_line_to(cr, x + a, y + a);
			cairo_move_to(cr, x - a, y + a);
			cairo_line_to(cr, x + a, y - a);
		} else {
			cairo_move_to(cr, x - a, y);
			cairo_line_to(cr, x + a, y);
			cairo_move_to(cr, x, y - a);
			cairo_line_to(cr, x, y + a);
		}
		cairo_stroke(cr);
		return;
	}
	if (s->marker_filled)
		cairo_set_source_rgb(cr, s->rgb[0], s->rgb[1], s->rgb[2]);
	else
		cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_fill_preserve(cr);
	cairo_set_dash(cr, NULL, 0, 0);
	cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
	cairo_set_line_width(cr, lw);
	cairo_set_source_rgb(cr, s->rgb[0], s->rgb[1], s->rgb[2]);
	cairo_stroke(cr);
}

static void
draw_markers(cairo_t *cr, const struct plot_frame *f, const struct plot_series *s)
{
	size_t i, every = s->style.marker_every > 0 ? s->style.marker_every : 1;
	double px, py;

	if (s->style.marker == PLOT_MARK_NONE)
		return;
	for (i = 0; i < s->n; i += every) {
		if (!plot_series_point(f, s, i, &px, &py))
			continue;
		if (px < f->x0 - 0.5 || px > f->x1 + 0.5 ||
		    py < f->y0 - 0.5 || py > f->y1 + 0.5)
			continue;
		plot_draw_marker(cr, &s->style, px, py);
	}
}

/* A line and marker sample for a legend row centred at (x + len/2, y). */
void
plot_draw_sample(cairo_t *cr, const struct plot_style *s, double x, double y,
    double len)
{
	if (s->dash != PLOT_DASH_NONE) {
		cairo_new_path(cr);
		cairo_move_to(cr, x, y);
		cairo_line_to(cr, x + len, y);
		plot_set_line(cr, s);
		cairo_stroke(cr);
	}
	if (s->marker != PLOT_MARK_NONE)
		plot_draw_marker(cr, s, x + len / 2, y);
}

/* Text on a white backing so it stays readable over grid and lines. */
void
plot_draw_label(cairo_t *cr, PangoLayout *l, double x, double y)
{
	double w, h;

	text_size(l, &w, &h);
	cairo_save(cr);
	cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
	cairo_rectangle(cr, x - 1.5, y, w + 3, h);
	cairo_fill(cr);
	cairo_set_source_rgb(cr, 0, 0, 0);
	text_draw(cr, l, x, y, 0, 0, 0);
	cairo_restore(cr);
}

/* Draw the reference lines' lines (clipped to the area). */
static void
marks_draw_lines(cairo_t *cr, const struct plot_panel *p, const struct plot_frame *f)
{
	const struct plot_mark *m;
	double v;
	size_t i;

	for (i = 0; i < p->nmarks; i++) {
		m = &p->marks[i];
		if (m->kind == MARK_POINT)
			continue;
		cairo_new_path(cr);
		if (m->kind == MARK_HLINE) {
			v = plot_frame_y(f, m->y);
			cairo_move_to(cr, f->x0, v);
			cairo_line_to(cr, f->x1, v);
		} else {
			v = plot_frame_x(f, m->x);
			cairo_move_to(cr, v, f->y0);
			cairo_line_to(cr, v, f->y1);
		}
		plot_set_line(cr, &m->style);
		cairo_stroke(cr);
	}
}

/* ---- the panel ---- */

/* A panel's text, measured once. */
struct panel_text {
	PangoLayout		*title, *xlabel, *ylabel;
	double			 th, xlh, ylh;	/* their heights */
	double			 tickh;		/* a tick label's height */
};

/* Where the annotations and the legend go in one layout of the panel. */
struct panel_places {
	PangoLayout		**text;		/* per mark; NULL: no label */
	struct plot_box		 *at;		/* per mark: its label */
	struct plot_box		 *taken;	/* marker boxes and labels */
	size_t			  ntaken;
	struct plot_legend_rows	  lg;
	int			  below;	/* the legend under the x axis */
	int			  corner;	/* in the corner asked for */
	struct plot_box		  legend;	/* its box, when not below */
};

static void
text_clear(struct panel_text *pt)
{
	if (pt->title != NULL)
		g_object_unref(pt->title);
	if (pt->xlabel != NULL)
		g_object_unref(pt->xlabel);
	if (pt->ylabel != NULL)
		g_object_unref(pt->ylabel);
	memset(pt, 0, sizeof *pt);
}

static int
text_measure(const struct plot_panel *p, cairo_t *cr, double w,
    struct panel_text *pt, char **cause)
{
	PangoLayout *l;

	memset(pt, 0, sizeof *pt);
	if (p->title != NULL && (pt->title = text_layout(cr, p->title,
	    PLOT_TITLE_SIZE, 1, w, TEXT_CENTRE, cause)) == NULL)
		return -1;
	if (p->ax.label != NULL && (pt->xlabel = text_layout(cr, p->ax.label,
	    TEXT_LABEL, 0, 0, TEXT_LEFT, cause)) == NULL)
		return -1;
	if (p->ay.label != NULL && (pt->ylabel = text_layout(cr, p->ay.label,
	    TEXT_LABEL, 0, 0, TEXT_LEFT, cause)) == NULL)
		return -1;
	if (pt->title != NULL)
		text_size(pt->title, NULL, &pt->th);
	if (pt->xlabel != NULL)
		text_size(pt->xlabel, NULL, &pt->xlh);
	if (pt->ylabel != NULL)
		text_size(pt->ylabel, NULL, &pt->ylh);
	if ((l = text_layout(cr, "0123456789", TEXT_SMALL, 0, 0, TEXT_LEFT,
	    cause)) == NULL)
		return -1;
	text_size(l, NULL, &pt->tickh);
	g_object_unref(l);
	return 0;
}

static int
panel_too_small(double w, double h, char **cause)
{
	return mrlg_error(cause, "panel %.0f × %.0f pt is too small for its axes", w, h);
}

/* About one tick per spacing pt of an axis len pt long. */
static int
ticks_target(double len, double spacing)
{
	return (int)fmin(fmax(len / spacing, 2), PLOT_MAX_TARGET);
}

/* The plot area and ticks of p in box b, leaving room below for a legend
 * of height below_h (0: none). */
static int
panel_layout(const struct plot_panel *p, cairo_t *cr, const struct panel_text *pt,
    const struct plot_box *b, double below_h, struct plot_frame *f, char **cause)
{
	double dxlo, dxhi, dylo, dyhi, top, bottom, left, right, tickw, lh, lw, lastw, v;
	int i, target;

	plot_extent(p, 0, &dxlo, &dxhi);
	plot_extent(p, 1, &dylo, &dyhi);

	/* Top to bottom: title, [y exponent], area, ticks, x label, legend. */
	top = b->y + (pt->title != NULL ? pt->th + PLOT_TITLE_GAP : PLOT_TOP_PAD);
	bottom = b->y + b->h - PLOT_TICK_LEN - PLOT_XLABEL_GAP - pt->tickh -
	    (pt->xlabel != NULL ? pt->xlh + PLOT_XLABEL_GAP : 0);
	if (below_h > 0)
		bottom -= below_h + PLOT_BELOW_GAP;
	if (bottom - top < PLOT_MIN_AREA)
		return panel_too_small(b->w, b->h, cause);
	target = ticks_target(bottom - top, PLOT_YTICK_SPACING);
	if (plot_axis_ticks(p, 1, dylo, dyhi, target, &f->ty, cause) != 0)
		return -1;
	if (f->ty.exponent != 0) {
		top += pt->tickh + PLOT_EXPONENT_GAP;
		target = ticks_target(bottom - top, PLOT_YTICK_SPACING);
		if (plot_axis_ticks(p, 1, dylo, dyhi, target, &f->ty, cause) != 0)
			return -1;
	}
	plot_ticks_measure(cr, &f->ty, &tickw, &lh, NULL);

	/* Left to right: y label, tick labels, area, half the last x label. */
	left = b->x + (pt->ylabel != NULL ? pt->ylh + PLOT_YLABEL_GAP : 0) + tickw +
	    PLOT_TICK_LEN + PLOT_YTICK_ROOM;
	right = b->x + b->w - PLOT_RIGHT_PAD;
	for (i = 0; i < 2; i++) {
		if (right - left < PLOT_MIN_AREA)
			return panel_too_small(b->w, b->h, cause);
		target = ticks_target(right - left, PLOT_XTICK_SPACING);
		for (;;) {
			if (plot_axis_ticks(p, 0, dxlo, dxhi, target, &f->tx, cause) != 0)
				return -1;
			if (p->ax.step > 0 || target <= 2 || plot_xticks_fit(cr, &f->tx,
			    (right - left) / (f->tx.hi - f->tx.lo)))
				break;
			target--;
		}
		plot_ticks_measure(cr, &f->tx, &lw, &lh, &lastw);
		v = mrlg_axis_value(&f->tx, f->tx.count - 1);
		/* The last label hangs over the right end by half its width. */
		if (f->tx.count == 0 || fabs(v - f->tx.hi) > 1e-9 * f->tx.step ||
		    lastw / 2 + 1 <= PLOT_RIGHT_PAD)
			break;
		right = b->x + b->w - lastw / 2 - 1;
	}
	f->x0 = left;
	f->x1 = right;
	f->y0 = top;
	f->y1 = bottom;
	return 0;
}

static void
places_clear(const struct plot_panel *p, struct panel_places *pl)
{
	size_t j;

	if (pl->text != NULL) {
		for (j = 0; j < p->nmarks; j++) {
			if (pl->text[j] != NULL)
				g_object_unref(pl->text[j]);
		}
	}
	free(pl->text);
	free(pl->at);
	free(pl->taken);
	plot_legend_clear(&pl->lg);
	memset(pl, 0, sizeof *pl);
}

/* Is the marked point m inside the area (so drawn)? */
static int
mark_shown(const struct plot_mark *m, const struct plot_frame *f)
{
	double px = plot_frame_x(f, m->x), py = plot_frame_y(f, m->y);

	return m->kind == MARK_POINT && px >= f->x0 - 0.5 && px <= f->x1 + 0.5 &&
	    py >= f->y0 - 0.5 && py <= f->y1 + 0.5;
}

/* Place the annotations of p in frame f, then its legend (unless below). */
static int
places_find(const struct plot_panel *p, cairo_t *cr, const struct plot_frame *f,
    struct panel_places *pl, char **cause)
{
	double lw, lh;
	size_t j;

	if (p->nmarks > 0) {
		pl->text = calloc(p->nmarks, sizeof *pl->text);
		pl->at = calloc(p->nmarks, sizeof *pl->at);
		pl->taken = calloc(2 * p->nmarks + 1, sizeof *pl->taken);
	} else if (pl->corner) {
		pl->taken = calloc(1, sizeof *pl->taken);
		if (pl->taken == NULL)
			return mrlg_error(cause, "legend: out of memory");
		if (pl->text == NULL || pl->at == NULL || pl->taken == NULL)
			return mrlg_error(cause, "annotations: out of memory");
	}
	for (j = 0; j < p->nmarks; j++) {
		if (mark_shown(&p->marks[j], f))
			plot_mark_box(&p->marks[j], f, &pl->taken[pl->ntaken++]);
	}
	/* A legend in a corner asked for is there first: labels keep off it. */
	if (pl->corner)
		pl->taken[pl->ntaken++] = pl->legend;
	for (j = 0; j < p->nmarks; j++) {
		const struct plot_mark *m = &p->marks[j];

		if (m->label == NULL)
			continue;
		pl->text[j] = text_layout(cr, m->label, TEXT_SMALL, 0,
		    (f->x1 - f->x0) * PLOT_LEGEND_WRAP, TEXT_LEFT, cause);
		if (pl->text[j] == NULL)
			return -1;
		text_size(pl->text[j], &lw, &lh);
		plot_place_annotation(p, f, m, lw, lh, pl->taken, pl->ntaken, &pl->at[j]);
		pl->taken[pl->ntaken++] = pl->at[j];
	}
	return 0;
}

/* Lay p out in box b with its legend inside, or under the x axis when it
 * asks for that or no place inside is free of data. */
static int
panel_plan(const struct plot_panel *p, cairo_t *cr, const struct panel_text *pt,
    const struct plot_box *b, struct plot_frame *f, struct panel_places *pl,
    char **cause)
{
	int below = p->legend == PLOT_LEGEND_BELOW;

	for (;;) {
		if (plot_legend_measure(cr, p, below, b->w, &pl->lg, cause) != 0)
			return -1;
		pl->below = below && pl->lg.n > 0;
		if (panel_layout(p, cr, pt, b, pl->below ? pl->lg.h : 0, f, cause) != 0)
			return -1;
		pl->corner = pl->lg.n > 0 && !below && p->legend != PLOT_LEGEND_BEST;
		if (pl->corner)
			plot_place_legend(p, f, &pl->lg, NULL, 0, &pl->legend);
		if (places_find(p, cr, f, pl, cause) != 0)
			return -1;
		if (pl->lg.n == 0 || below || pl->corner ||
		    plot_place_legend(p, f, &pl->lg, pl->taken, pl->ntaken, &pl->legend))
			return 0;
		places_clear(p, pl);
		below = 1;
	}
}

/* Reference lines, series and markers: normal ones first, highlights on top. */
static void
panel_draw_data(const struct plot_panel *p, cairo_t *cr, const struct plot_frame *f)
{
	size_t j;
	int i;

	cairo_save(cr);
	cairo_new_path(cr);
	cairo_rectangle(cr, f->x0, f->y0, f->x1 - f->x0, f->y1 - f->y0);
	cairo_clip(cr);
	marks_draw_lines(cr, p, f);
	for (i = 0; i < 2; i++) {
		for (j = 0; j < p->nseries; j++) {
			if (!p->series[j].style.highlight == !i)
				draw_polyline(cr, f, &p->series[j]);
		}
	}
	cairo_restore(cr);
	for (i = 0; i < 2; i++) {
		for (j = 0; j < p->nseries; j++) {
			if (!p->series[j].style.highlight == !i)
				draw_markers(cr, f, &p->series[j]);
		}
	}
}

/* Axis labels and title around the area of box b. */
static void
panel_draw_labels(const struct panel_text *pt, cairo_t *cr,
    const struct plot_frame *f, const struct plot_box *b)
{
	double v = f->y1 + PLOT_TICK_LEN + PLOT_XLABEL_GAP + pt->tickh;

	if (pt->xlabel != NULL)
		text_draw(cr, pt->xlabel, (f->x0 + f->x1) / 2, v, 0.5, 0, 0);
	if (pt->ylabel != NULL)
		text_draw(cr, pt->ylabel, b->x, (f->y0 + f->y1) / 2, 0.5, 0, -M_PI / 2);
	if (pt->title != NULL)
		text_draw(cr, pt->title, b->x + b->w / 2, b->y, 0.5, 0, 0);
}

/* Marked points (a ring with a dot says "this one"), annotations, legend. */
static void
panel_draw_places(const struct plot_panel *p, cairo_t *cr,
    const struct plot_frame *f, const struct panel_places *pl,
    const struct plot_box *b)
{
	struct plot_box lb;
	double px, py;
	size_t j;

	for (j = 0; j < p->nmarks; j++) {
		const struct plot_mark *m = &p->marks[j];

		if (!mark_shown(m, f))
			continue;
		px = plot_frame_x(f, m->x);
		py = plot_frame_y(f, m->y);
		plot_draw_marker(cr, &m->style, px, py);
		if (m->style.marker == PLOT_MARK_CIRCLE && !m->style.marker_filled) {
			cairo_new_path(cr);
			cairo_arc(cr, px, py, 1.3, 0, 2 * M_PI);
			cairo_fill(cr);
		}
		plot_mark_box(m, f, &lb);
		plot_trace_box(p->trace, PLOT_TRACE_MARKER, &lb);
	}
	for (j = 0; j < p->nmarks; j++) {
		if (pl->text[j] == NULL)
			continue;
		plot_draw_label(cr, pl->text[j], pl->at[j].x, pl->at[j].y);
		plot_trace_box(p->trace, PLOT_TRACE_ANNOTATION, &pl->at[j]);
	}
	if (pl->lg.n == 0)
		return;
	if (pl->below) {
		lb = (struct plot_box){ (f->x0 + f->x1 - pl->lg.w) / 2,
		    b->y + b->h - pl->lg.h, pl->lg.w, pl->lg.h };
		plot_legend_draw(cr, p, &pl->lg, lb.x, lb.y, 0);
	} else {
		lb = pl->legend;
		plot_legend_draw(cr, p, &pl->lg, lb.x, lb.y, 1);
	}
	plot_trace_box(p->trace, PLOT_TRACE_LEGEND, &lb);
}

int
plot_panel_draw(const struct plot_panel *p, cairo_t *cr, double x, double y,
    double w, double h, char **cause)
{
	struct plot_box b = { x, y, w, h };
	struct panel_text pt;
	struct panel_places pl;
	struct plot_frame f;
	int status = -1;

	memset(&pl, 0, sizeof pl);
	cairo_save(cr);
	if (text_measure(p, cr, w, &pt, cause) != 0 ||
	    panel_plan(p, cr, &pt, &b, &f, &pl, cause) != 0)
		goto out;
	plot_draw_grid(cr, &f);
	panel_draw_data(p, cr, &f);
	if (plot_draw_axes(cr, &f, pt.tickh, cause) != 0)
		goto out;
	panel_draw_labels(&pt, cr, &f, &b);
	plot_trace_series(p->trace, p, &f);
	panel_draw_places(p, cr, &f, &pl, &b);
	if (p->trace != NULL)
		p->trace->panels++;
	if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
		mrlg_error(cause, "drawing a panel: %s",
		    cairo_status_to_string(cairo_status(cr)));
		goto out;
	}
	status = 0;
out:
	places_clear(p, &pl);
	text_clear(&pt);
	cairo_restore(cr);
	return status;
}
