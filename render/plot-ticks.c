/* plot-ticks.c - a panel's axes: the data extent, the ticks (from the
 * engine's axis module, axis.h), their labels, the grid and the frame. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "plot-int.h"
#include "text.h"

/* Finite data extent of the panel on one axis (0: x, 1: y).  When the x
 * range is fixed the y extent only counts points inside it. */
void
plot_extent(const struct plot_panel *p, int axis, double *lo, double *hi)
{
	double xlo = isnan(p->ax.lo) ? -INFINITY : p->ax.lo;
	double xhi = isnan(p->ax.hi) ? INFINITY : p->ax.hi;
	double v;
	size_t i, j;

	*lo = INFINITY;
	*hi = -INFINITY;
	for (i = 0; i < p->nseries; i++) {
		const struct plot_series *s = &p->series[i];

		for (j = 0; j < s->n; j++) {
			if (!isfinite(s->x[j]) || !isfinite(s->y[j]))
				continue;
			if (axis == 1 && (s->x[j] < xlo || s->x[j] > xhi))
				continue;
			v = axis == 0 ? s->x[j] : s->y[j];
			*lo = fmin(*lo, v);
			*hi = fmax(*hi, v);
		}
	}
	for (i = 0; i < p->nmarks; i++) {
		const struct plot_mark *m = &p->marks[i];

		if (m->kind == MARK_HLINE && axis == 0)
			continue;
		if (m->kind == MARK_VLINE && axis == 1)
			continue;
		v = axis == 0 ? m->x : m->y;
		*lo = fmin(*lo, v);
		*hi = fmax(*hi, v);
	}
	if (*lo > *hi) {	/* no data at all */
		*lo = 0;
		*hi = 1;
	}
}

/* Ticks for axis 0 (x) or 1 (y) of p over the data extent [dlo, dhi].  A
 * reference line that would fall on an automatic end of the axis, and so
 * vanish into the frame, gets half a step of room (one more tick). */
int
plot_axis_ticks(const struct plot_panel *p, int axis, double dlo, double dhi,
    int target, struct mrlg_axis *t, char **cause)
{
	const struct plot_axis *a = axis == 0 ? &p->ax : &p->ay;
	double lo = isnan(a->lo) ? dlo : a->lo;
	double hi = isnan(a->hi) ? dhi : a->hi;
	double v, tol;
	int flags = 0, grow_lo, grow_hi;
	size_t i;

	if (!isnan(a->lo))
		flags |= MRLG_AXIS_FIX_LO;
	if (!isnan(a->hi))
		flags |= MRLG_AXIS_FIX_HI;
	if (lo > hi) {		/* one fixed end beyond all the data */
		if (isnan(a->hi))
			hi = lo;
		else
			lo = hi;
	}
	if (mrlg_axis_fit(lo, hi, target, flags, a->step, t, cause) != 0)
		return -1;
	grow_lo = grow_hi = 0;
	tol = 1e-9 * t->step;
	for (i = 0; i < p->nmarks; i++) {
		if (p->marks[i].kind != (axis == 0 ? MARK_VLINE : MARK_HLINE))
			continue;
		v = axis == 0 ? p->marks[i].x : p->marks[i].y;
		grow_lo |= !(flags & MRLG_AXIS_FIX_LO) && fabs(v - t->lo) < tol;
		grow_hi |= !(flags & MRLG_AXIS_FIX_HI) && fabs(v - t->hi) < tol;
	}
	if (!grow_lo && !grow_hi)
		return 0;
	/* The same spacing, one more tick at each crowded end. */
	lo = grow_lo ? t->lo - t->step : t->lo;
	hi = grow_hi ? t->hi + t->step : t->hi;
	return mrlg_axis_fit(lo, hi, target,
	    MRLG_AXIS_FIX_LO | MRLG_AXIS_FIX_HI, t->step, t, cause);
}

/* The common "×10^e" of an axis as markup, or "" if there is none. */
static void
axis_exponent(const struct mrlg_axis *t, char *buf, size_t len)
{
	if (t->exponent == 0)
		buf[0] = '\0';
	else
		snprintf(buf, len, "\xc3\x97" "10<sup>%s%d</sup>",
		    t->exponent < 0 ? "\xe2\x88\x92" : "", abs(t->exponent));
}

/* Widest and tallest tick label of an axis. */
void
plot_ticks_measure(cairo_t *cr, const struct mrlg_axis *t, double *maxw,
    double *maxh, double *lastw)
{
	PangoLayout *l;
	char buf[64];
	double w, h;
	int i;

	*maxw = *maxh = 0;
	if (lastw != NULL)
		*lastw = 0;
	for (i = 0; i < t->count; i++) {
		mrlg_axis_label(t, i, 0, buf, sizeof buf);
		l = text_layout(cr, buf, TEXT_SMALL, 0, 0, TEXT_LEFT, NULL);
		if (l == NULL)
			continue;
		text_size(l, &w, &h);
		g_object_unref(l);
		*maxw = fmax(*maxw, w);
		*maxh = fmax(*maxh, h);
		if (lastw != NULL && i == t->count - 1)
			*lastw = w;
	}
}

/* Do the x tick labels fit side by side at this scale (pt per unit)? */
int
plot_xticks_fit(cairo_t *cr, const struct mrlg_axis *t, double scale)
{
	PangoLayout *l;
	char buf[64];
	double w, prev = 0;
	int i;

	for (i = 0; i < t->count; i++) {
		mrlg_axis_label(t, i, 0, buf, sizeof buf);
		if ((l = text_layout(cr, buf, TEXT_SMALL, 0, 0, TEXT_LEFT, NULL)) == NULL)
			continue;
		text_size(l, &w, NULL);
		g_object_unref(l);
		if (i > 0 && t->step * scale < (prev + w) / 2 + PLOT_XTICK_SEP)
			return 0;
		prev = w;
	}
	return 1;
}

void
plot_draw_grid(cairo_t *cr, const struct plot_frame *f)
{
	double v;
	int i;

	cairo_set_line_width(cr, PLOT_GRID_WIDTH);
	cairo_set_dash(cr, NULL, 0, 0);
	cairo_set_source_rgb(cr, PLOT_GRID_GREY, PLOT_GRID_GREY, PLOT_GRID_GREY);
	cairo_new_path(cr);
	for (i = 0; i < f->tx.count; i++) {
		v = plot_frame_x(f, mrlg_axis_value(&f->tx, i));
		cairo_move_to(cr, v, f->y0);
		cairo_line_to(cr, v, f->y1);
	}
	for (i = 0; i < f->ty.count; i++) {
		v = plot_frame_y(f, mrlg_axis_value(&f->ty, i));
		cairo_move_to(cr, f->x0, v);
		cairo_line_to(cr, f->x1, v);
	}
	cairo_stroke(cr);
}

/* Draw markup buf with its point (ax, ay) at (x, y). */
static int
ticks_text(cairo_t *cr, const char *buf, double x, double y, double ax,
    double ay, char **cause)
{
	PangoLayout *l;

	if ((l = text_layout(cr, buf, TEXT_SMALL, 0, 0, TEXT_LEFT, cause)) == NULL)
		return -1;
	text_draw(cr, l, x, y, ax, ay, 0);
	g_object_unref(l);
	return 0;
}

int
plot_draw_axes(cairo_t *cr, const struct plot_frame *f, double tickh,
    char **cause)
{
	char buf[64];
	double v;
	int i;

	cairo_set_source_rgb(cr, 0, 0, 0);
	cairo_set_line_width(cr, PLOT_FRAME_WIDTH);
	cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
	cairo_set_dash(cr, NULL, 0, 0);
	cairo_new_path(cr);
	cairo_rectangle(cr, f->x0, f->y0, f->x1 - f->x0, f->y1 - f->y0);
	for (i = 0; i < f->tx.count; i++) {
		v = plot_frame_x(f, mrlg_axis_value(&f->tx, i));
		cairo_move_to(cr, v, f->y1);
		cairo_line_to(cr, v, f->y1 + PLOT_TICK_LEN);
	}
	for (i = 0; i < f->ty.count; i++) {
		v = plot_frame_y(f, mrlg_axis_value(&f->ty, i));
		cairo_move_to(cr, f->x0, v);
		cairo_line_to(cr, f->x0 - PLOT_TICK_LEN, v);
	}
	cairo_stroke(cr);

	for (i = 0; i < f->tx.count; i++) {
		mrlg_axis_label(&f->tx, i, 0, buf, sizeof buf);
		if (ticks_text(cr, buf, plot_frame_x(f, mrlg_axis_value(&f->tx, i)),
		    f->y1 + PLOT_TICK_LEN + PLOT_XTICK_GAP, 0.5, 0, cause) != 0)
			return -1;
	}
	for (i = 0; i < f->ty.count; i++) {
		mrlg_axis_label(&f->ty, i, 0, buf, sizeof buf);
		if (ticks_text(cr, buf, f->x0 - PLOT_TICK_LEN - PLOT_YTICK_GAP,
		    plot_frame_y(f, mrlg_axis_value(&f->ty, i)), 1, 0.5, cause) != 0)
			return -1;
	}
	axis_exponent(&f->ty, buf, sizeof buf);
	if (buf[0] != '\0' && ticks_text(cr, buf, f->x0,
	    f->y0 - PLOT_EXPONENT_GAP, 0, 1, cause) != 0)
		return -1;
	axis_exponent(&f->tx, buf, sizeof buf);
	if (buf[0] != '\0' && ticks_text(cr, buf, f->x1,
	    f->y1 + PLOT_TICK_LEN + PLOT_XLABEL_GAP + tickh, 1, 0, cause) != 0)
		return -1;
	return 0;
}
