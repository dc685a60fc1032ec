/* plot-thin.c - a polyline's points thinned as they are drawn.
 *
 * A time series of the review has a point every few tenths of a point of
 * the page, and cairo writes each as a PDF path operator: 22,000 of them
 * were half the PDF writer's instructions.  A point is left out when the
 * line from the last point kept to the next one passes within PLOT_THIN_TOL
 * (plot-int.h) of it and of every point left out since: each left-out point
 * at distance d from the kept one allows the line's direction a window of
 * +-asin(tol / d) about its own, and the next point is taken on only while
 * its direction lies in every window so far (Zhao and Saalfeld's sleeve,
 * 1997) and it is further from the kept point than the last, so a turn
 * back is always drawn.  At 0.01 pt, a hundredth of a point of the page and
 * a sixth of a 1200 dpi printer's dot (0.06 pt), nothing drawn changes that
 * an eye or a printer could see (against 0.001 pt, the review's PDF is
 * 190 kB, not 247, and its writer takes 12 % fewer instructions). */
#include <config.h>

#include <math.h>

#include "plot-int.h"

void
plot_thin_move(struct plot_thin *t, cairo_t *cr, double x, double y)
{
	plot_thin_flush(t);
	t->cr = cr;
	cairo_move_to(cr, x, y);
	t->ex = x, t->ey = y;
	t->pending = 0;
}

/* The direction of (dx, dy) against the reference direction, in (-pi, pi]. */
static double
thin_angle(const struct plot_thin *t, double dx, double dy)
{
	return atan2(t->ux * dy - t->uy * dx, t->ux * dx + t->uy * dy);
}

/* Make (x, y) the pending point, the first after the kept one. */
static void
thin_start(struct plot_thin *t, double x, double y)
{
	double dx = x - t->ex, dy = y - t->ey, d = hypot(dx, dy), w;

	t->px = x, t->py = y;
	t->pending = 1;
	t->d = d;
	t->ux = d > 0 ? dx / d : 1.0, t->uy = d > 0 ? dy / d : 0.0;
	w = d > PLOT_THIN_TOL ? asin(PLOT_THIN_TOL / d) : M_PI / 2;
	t->lo = -w, t->hi = w;
}

void
plot_thin_line(struct plot_thin *t, double x, double y)
{
	double dx, dy, d, a, w;

	if (!t->pending) {
		thin_start(t, x, y);
		return;
	}
	dx = x - t->ex, dy = y - t->ey;
	d = hypot(dx, dy);
	a = thin_angle(t, dx, dy);
	if (d > t->d && a >= t->lo && a <= t->hi) {
		/* The pending point lies within the tolerance of the line to
		 * (x, y): (x, y) takes its place. */
		w = d > PLOT_THIN_TOL ? asin(PLOT_THIN_TOL / d) : M_PI / 2;
		t->lo = fmax(t->lo, a - w), t->hi = fmin(t->hi, a + w);
		t->px = x, t->py = y;
		t->d = d;
		return;
	}
	cairo_line_to(t->cr, t->px, t->py);
	t->ex = t->px, t->ey = t->py;
	thin_start(t, x, y);
}

void
plot_thin_flush(struct plot_thin *t)
{
	if (t->pending)
		cairo_line_to(t->cr, t->px, t->py);
	t->pending = 0;
}
