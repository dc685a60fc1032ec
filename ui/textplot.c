/* textplot.c - lays out and draws a line plot on a canvas.
 *
 * Values map linearly onto the dots of the data area: the low end of an axis
 * onto the first dot, the high end onto the last, y upwards.  Everything is
 * computed in double and clipped before it becomes a dot, so wild values
 * cannot overflow an int or reach outside the rectangle. */
#include <config.h>

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "canvas.h"
#include "textplot.h"

/* Most ticks an axis can have; far more than any terminal can label. */
#define TEXTPLOT_MAX_TICKS 64
/* Width of a tick label buffer, "-1.23e+100" and then some. */
#define TEXTPLOT_LABEL_LEN 32
/* Fraction of a step allowed as rounding error at tick boundaries. */
#define TEXTPLOT_TICK_EPS 1e-9

static const char default_glyphs[] = "*o+x#%";

/* The frame in one mode. */
struct frame {
	const char	*vline, *vtick, *corner, *hline, *htick, *legend, *mark;
};

static const struct frame frame_utf8 = {
	.vline = "\u2502", .vtick = "\u2524", .corner = "\u2514", .hline = "\u2500",
	.htick = "\u252c", .legend = "\u2501", .mark = "\u25c6",
};

static const struct frame frame_ascii = {
	.vline = "|", .vtick = "+", .corner = "+", .hline = "-",
	.htick = "+", .legend = NULL, .mark = "@",
};

/* An axis being laid out: its range and tick step. */
struct axis {
	double	lo, hi, step;
	int	given;		/* range from the caller, not fitted */
};

/* Everything the drawing steps share. */
struct plotter {
	struct canvas		*c;
	const struct textplot	*p;
	const struct frame	*frame;
	struct textplot_layout	 l;
	int			 dpx, dpy;
};

double
textplot_nice_step(double lo, double hi, int maxn)
{
	static const double mult[] = { 1.0, 2.0, 5.0, 10.0 };
	double range = hi - lo, raw, p;
	size_t i;

	if (!isfinite(lo) || !isfinite(hi) || !isfinite(range) || !(range > 0.0))
		return 0.0;
	if (maxn < 2)
		maxn = 2;
	raw = range / (maxn - 1);
	p = pow(10.0, floor(log10(raw)));
	for (i = 0; i < sizeof mult / sizeof mult[0]; i++) {
		if (mult[i] * p >= raw * (1.0 - TEXTPLOT_TICK_EPS))
			return mult[i] * p;
	}
	return 10.0 * p;
}

int
textplot_ticks(double lo, double hi, double step, double *ticks, int cap)
{
	double k0, k1;
	int i, n;

	if (!(step > 0.0) || !isfinite(lo) || !isfinite(hi) || !(hi >= lo))
		return 0;
	k0 = ceil(lo / step - TEXTPLOT_TICK_EPS);
	k1 = floor(hi / step + TEXTPLOT_TICK_EPS);
	if (!isfinite(k0) || !isfinite(k1) || k1 < k0)
		return 0;
	n = k1 - k0 >= INT_MAX - 1 ? INT_MAX : (int)(k1 - k0) + 1;
	for (i = 0; i < n && i < cap; i++)
		ticks[i] = k0 + i == 0.0 ? 0.0 : (k0 + i) * step;
	return n;
}

int
textplot_tick_label(double v, double step, char *buf, size_t len)
{
	double e;
	int dec;

	if (fabs(v) < fabs(step) * 1e-6 || v == 0.0)
		v = 0.0;	/* also turns -0 into 0 */
	e = step > 0.0 ? floor(log10(step) + TEXTPLOT_TICK_EPS) : 0.0;
	if (!isfinite(e) || e <= -7.0 || e >= 7.0 || fabs(v) >= 1e9)
		return snprintf(buf, len, "%.3g", v);
	dec = e < 0.0 ? (int)-e : 0;
	return snprintf(buf, len, "%.*f", dec, v);
}

/* How many series and limits there are, counting a NULL array as none. */
static size_t
nseries(const struct textplot *p)
{
	return p->series == NULL ? 0 : p->nseries;
}

static size_t
nlimits(const struct textplot *p)
{
	return p->limits == NULL ? 0 : p->nlimits;
}

/* Widen [*lo, *hi] to cover v. */
static void
extend(double *lo, double *hi, double v)
{
	if (!isfinite(v))
		return;
	if (v < *lo)
		*lo = v;
	if (v > *hi)
		*hi = v;
}

/* The extent of everything to be drawn, in *x and *y as [lo, hi]; lo > hi
 * where there is nothing. */
static void
data_extent(const struct textplot *p, const struct axis *xa, double x[2], double y[2])
{
	const struct textplot_series *s;
	size_t i, j;

	x[0] = y[0] = INFINITY;
	x[1] = y[1] = -INFINITY;
	for (i = 0; i < nseries(p); i++) {
		s = &p->series[i];
		if (s->x == NULL || s->y == NULL)
			continue;
		for (j = 0; j < s->n; j++) {
			if (!isfinite(s->x[j]) || !isfinite(s->y[j]))
				continue;
			extend(&x[0], &x[1], s->x[j]);
			if (!xa->given || (s->x[j] >= xa->lo && s->x[j] <= xa->hi))
				extend(&y[0], &y[1], s->y[j]);
		}
	}
	for (i = 0; i < nlimits(p); i++)
		extend(&y[0], &y[1], p->limits[i].y);
	if (p->has_mark && isfinite(p->mark_x) && isfinite(p->mark_y)) {
		extend(&x[0], &x[1], p->mark_x);
		extend(&y[0], &y[1], p->mark_y);
	}
	if (p->yzero)
		extend(&y[0], &y[1], 0.0);
}

/* Set up an axis: the caller's range if it has one, else [dlo, dhi] with
 * a step giving at most maxn ticks inside it, its ends widened to whole steps
 * when that wastes at most a quarter of the axis, else to whole fifths of a
 * step (quarters if the step is a 2). */
static void
axis_fit(struct axis *a, double dlo, double dhi, int maxn)
{
	double d, s, lo, hi, minor, mant;

	if (a->given) {
		a->step = textplot_nice_step(a->lo, a->hi, maxn);
		return;
	}
	if (!(dlo <= dhi)) {
		dlo = 0.0;
		dhi = 1.0;
	}
	if (dlo == dhi) {
		d = fabs(dlo) * 0.1;
		if (d == 0.0 || !isfinite(dlo - d) || !isfinite(dhi + d))
			d = 1.0;
		dlo -= d;
		dhi += d;
	}
	a->lo = dlo;
	a->hi = dhi;
	if ((a->step = s = textplot_nice_step(dlo, dhi, maxn)) == 0.0)
		return;
	lo = floor(dlo / s + TEXTPLOT_TICK_EPS) * s;
	hi = ceil(dhi / s - TEXTPLOT_TICK_EPS) * s;
	if (!isfinite(lo) || !isfinite(hi) || !(hi > lo))
		return;
	if ((dlo - lo) + (hi - dhi) > 0.25 * (hi - lo)) {
		mant = s / pow(10.0, floor(log10(s) + TEXTPLOT_TICK_EPS));
		minor = s / (fabs(mant - 2.0) < 0.5 ? 4.0 : 5.0);
		lo = floor(dlo / minor + TEXTPLOT_TICK_EPS) * minor;
		hi = ceil(dhi / minor - TEXTPLOT_TICK_EPS) * minor;
		if (!isfinite(lo) || !isfinite(hi) || !(hi > lo))
			return;
	}
	a->lo = lo;
	a->hi = hi;
}

/* Width of the widest tick label of an axis. */
static int
axis_label_width(const struct axis *a)
{
	double ticks[TEXTPLOT_MAX_TICKS];
	char buf[TEXTPLOT_LABEL_LEN];
	int i, n, w = 0, k;

	n = textplot_ticks(a->lo, a->hi, a->step, ticks, TEXTPLOT_MAX_TICKS);
	if (n > TEXTPLOT_MAX_TICKS)
		n = TEXTPLOT_MAX_TICKS;
	for (i = 0; i < n; i++) {
		k = textplot_tick_label(ticks[i], a->step, buf, sizeof buf);
		if (k > w)
			w = k;
	}
	return w;
}

/* Dot coordinates (canvas-wide, as doubles) of data values.  draw_series()
 * repeats these with the scale hoisted out of its loop; keep them the same
 * operations so that both round alike. */
static double
map_x(const struct textplot_layout *l, int dpx, double v)
{
	return (double)l->area.x * dpx + (v - l->xmin) * ((l->dots_x - 1) / (l->xmax - l->xmin));
}

static double
map_y(const struct textplot_layout *l, int dpy, double v)
{
	return (double)l->area.y * dpy + (l->ymax - v) * ((l->dots_y - 1) / (l->ymax - l->ymin));
}

static void
mode_dots(enum canvas_mode m, int *dpx, int *dpy)
{
	*dpx = m == CANVAS_ASCII ? 1 : 2;
	*dpy = m == CANVAS_BRAILLE ? 4 : m == CANVAS_QUADRANT ? 2 : 1;
}

int
textplot_row(const struct textplot_layout *l, enum canvas_mode m, double y)
{
	double d;
	int dpx, dpy;
	long r;

	mode_dots(m, &dpx, &dpy);
	d = map_y(l, dpy, y);
	if (l->area.w <= 0 || l->area.h <= 0 || !isfinite(d) || fabs(d) > 1e9)
		return -1;
	r = (long)floor(floor(d + 0.5) / dpy);
	return r >= l->area.y && r < (long)l->area.y + l->area.h ? (int)r : -1;
}

int
textplot_col(const struct textplot_layout *l, enum canvas_mode m, double x)
{
	double d;
	int dpx, dpy;
	long r;

	mode_dots(m, &dpx, &dpy);
	d = map_x(l, dpx, x);
	if (l->area.w <= 0 || l->area.h <= 0 || !isfinite(d) || fabs(d) > 1e9)
		return -1;
	r = (long)floor(floor(d + 0.5) / dpx);
	return r >= l->area.x && r < (long)l->area.x + l->area.w ? (int)r : -1;
}

static int
series_style(const struct textplot_series *s, size_t i)
{
	if (s->style > 0 && s->style < CANVAS_STYLE_MAX)
		return s->style;
	return CANVAS_STYLE_SERIES + (int)(i % (CANVAS_STYLE_MAX - CANVAS_STYLE_SERIES));
}

static char
series_glyph(const struct textplot_series *s, size_t i)
{
	if (s->glyph > 0x20 && s->glyph < 0x7f)
		return s->glyph;
	return default_glyphs[i % (sizeof default_glyphs - 1)];
}

/* The dashed limit lines, under the data. */
static void
draw_limits(struct plotter *pl)
{
	const struct textplot_layout *l = &pl->l;
	const struct textplot_limit *lim;
	double dy;
	long dx, x0 = (long)l->area.x * pl->dpx;
	int style;
	size_t i;

	for (i = 0; i < nlimits(pl->p); i++) {
		lim = &pl->p->limits[i];
		if (textplot_row(l, canvas_mode(pl->c), lim->y) < 0)
			continue;
		style = lim->style > 0 ? lim->style : CANVAS_STYLE_LIMIT;
		dy = floor(map_y(l, pl->dpy, lim->y) + 0.5);
		/* Dashes a cell long with a cell's gap between them. */
		for (dx = 0; dx < l->dots_x; dx++) {
			if (dx % (2 * pl->dpx) < pl->dpx)
				canvas_dot(pl->c, &l->area, (int)(x0 + dx), (int)dy, style, '-');
		}
	}
}

/* Cells of row y from x (n of them) that hold something other than a limit
 * line or a blank. */
static int
busy_cells(const struct plotter *pl, int x, int y, int n)
{
	const struct canvas_cell *cell;
	int i, busy = 0;

	for (i = 0; i < n; i++) {
		cell = canvas_cell(pl->c, x + i, y);
		if (cell != NULL && cell->style != CANVAS_STYLE_NORMAL &&
		    cell->style != CANVAS_STYLE_LIMIT)
			busy++;
	}
	return busy;
}

/* The limit labels, over the data at whichever end of their line hides
 * less of it (the right end on a tie). */
static void
draw_limit_labels(struct plotter *pl)
{
	const struct textplot_layout *l = &pl->l;
	const struct textplot_limit *lim;
	int row, n, x, style;
	size_t i;

	for (i = 0; i < nlimits(pl->p); i++) {
		lim = &pl->p->limits[i];
		if (lim->name == NULL || *lim->name == '\0')
			continue;
		if ((row = textplot_row(l, canvas_mode(pl->c), lim->y)) < 0)
			continue;
		style = lim->style > 0 ? lim->style : CANVAS_STYLE_LIMIT;
		/* The label and a blank cell between it and the line. */
		n = canvas_text_width(lim->name) + 1;
		x = l->area.x + l->area.w - n;
		if (x > l->area.x &&
		    busy_cells(pl, l->area.x, row, n) < busy_cells(pl, x, row, n)) {
			x = l->area.x;
			canvas_text(pl->c, &l->area, x + n - 1, row, " ", style);
		} else
			canvas_text(pl->c, &l->area, x++, row, " ", style);
		canvas_text(pl->c, &l->area, x, row, lim->name, style);
	}
}

static void
draw_series(struct plotter *pl)
{
	const struct textplot_layout *l = &pl->l;
	const struct textplot_series *s;
	double px, py, rx, ry, qx = 0.0, qy = 0.0, qrx = 0.0, qry = 0.0;
	double ox, oy, kx, ky;
	int style, have_prev;
	size_t i, j;
	char glyph;

	/* map_x() and map_y() with the divisions taken out of the loop. */
	ox = (double)l->area.x * pl->dpx;
	oy = (double)l->area.y * pl->dpy;
	kx = (l->dots_x - 1) / (l->xmax - l->xmin);
	ky = (l->dots_y - 1) / (l->ymax - l->ymin);
	for (i = 0; i < nseries(pl->p); i++) {
		s = &pl->p->series[i];
		if (s->x == NULL || s->y == NULL)
			continue;
		style = series_style(s, i);
		glyph = series_glyph(s, i);
		have_prev = 0;
		for (j = 0; j < s->n; j++) {
			if (!isfinite(s->x[j]) || !isfinite(s->y[j])) {
				have_prev = 0;
				continue;
			}
			px = ox + (s->x[j] - l->xmin) * kx;
			py = oy + (l->ymax - s->y[j]) * ky;
			/* Dense data puts many points on one dot: skip the
			 * repeats, whose dot the previous point already set
			 * (only near the area, where rounding is exact). */
			rx = floor(px + 0.5);
			ry = floor(py + 0.5);
			if (have_prev && rx == qrx && ry == qry && fabs(rx) < 1e9 &&
			    fabs(ry) < 1e9)
				continue;
			if (have_prev && !s->points_only)
				canvas_segment(pl->c, &l->area, qx, qy, px, py, style, glyph);
			else
				canvas_segment(pl->c, &l->area, px, py, px, py, style, glyph);
			qx = px;
			qy = py;
			qrx = rx;
			qry = ry;
			have_prev = 1;
		}
	}
}

static void
draw_mark(struct plotter *pl)
{
	const struct textplot *p = pl->p;
	enum canvas_mode m = canvas_mode(pl->c);
	int row, col;

	if (!p->has_mark)
		return;
	row = textplot_row(&pl->l, m, p->mark_y);
	col = textplot_col(&pl->l, m, p->mark_x);
	if (row >= 0 && col >= 0)
		canvas_glyph(pl->c, col, row, pl->frame->mark, pl->frame->mark[0],
		    CANVAS_STYLE_MARK);
}

/* The y axis, its ticks and labels in the gutter left of the data area. */
static void
draw_yaxis(struct plotter *pl, const struct canvas_rect *box, int labelw)
{
	const struct textplot_layout *l = &pl->l;
	double ticks[TEXTPLOT_MAX_TICKS];
	char buf[TEXTPLOT_LABEL_LEN];
	int i, n, row, last = -1, x = l->area.x - 1, len;
	struct canvas_rect gutter = { box->x, box->y, labelw, box->h };

	for (row = l->area.y; row < l->area.y + l->area.h; row++)
		canvas_glyph(pl->c, x, row, pl->frame->vline, '|', CANVAS_STYLE_AXIS);
	n = textplot_ticks(l->ymin, l->ymax, l->ystep, ticks, TEXTPLOT_MAX_TICKS);
	if (n > TEXTPLOT_MAX_TICKS)
		n = TEXTPLOT_MAX_TICKS;
	for (i = n - 1; i >= 0; i--) {
		row = textplot_row(l, canvas_mode(pl->c), ticks[i]);
		if (row < 0 || row == last)
			continue;
		last = row;
		canvas_glyph(pl->c, x, row, pl->frame->vtick, '+', CANVAS_STYLE_AXIS);
		len = textplot_tick_label(ticks[i], l->ystep, buf, sizeof buf);
		canvas_text(pl->c, &gutter, box->x + labelw - len, row, buf,
		    CANVAS_STYLE_LABEL);
	}
}

/* The x axis line under the data area, then tick labels and the axis label
 * on the row below that. */
static void
draw_xaxis(struct plotter *pl, const struct canvas_rect *box, int has_yaxis)
{
	const struct textplot_layout *l = &pl->l;
	double ticks[TEXTPLOT_MAX_TICKS];
	char buf[TEXTPLOT_LABEL_LEN];
	int i, n, col, len, start, end = box->x - 1, limit;
	int row = l->area.y + l->area.h;

	for (col = l->area.x; col < l->area.x + l->area.w; col++)
		canvas_glyph(pl->c, col, row, pl->frame->hline, '-', CANVAS_STYLE_AXIS);
	if (has_yaxis)
		canvas_glyph(pl->c, l->area.x - 1, row, pl->frame->corner, '+',
		    CANVAS_STYLE_AXIS);

	/* The axis label goes right-aligned first; tick labels keep clear. */
	limit = box->x + box->w;
	if (pl->p->xlabel != NULL && *pl->p->xlabel != '\0') {
		len = canvas_text_width(pl->p->xlabel);
		start = box->x + box->w - len;
		if (start < box->x)
			start = box->x;
		canvas_text(pl->c, box, start, row + 1, pl->p->xlabel, CANVAS_STYLE_LABEL);
		limit = start - 1;
	}
	n = textplot_ticks(l->xmin, l->xmax, l->xstep, ticks, TEXTPLOT_MAX_TICKS);
	if (n > TEXTPLOT_MAX_TICKS)
		n = TEXTPLOT_MAX_TICKS;
	for (i = 0; i < n; i++) {
		if ((col = textplot_col(l, canvas_mode(pl->c), ticks[i])) < 0)
			continue;
		canvas_glyph(pl->c, col, row, pl->frame->htick, '+', CANVAS_STYLE_AXIS);
		len = textplot_tick_label(ticks[i], l->xstep, buf, sizeof buf);
		start = col - (len - 1) / 2;
		if (start + len > box->x + box->w)
			start = box->x + box->w - len;
		if (start < box->x)
			start = box->x;
		if (start <= end + 1 || start + len > limit)
			continue;
		canvas_text(pl->c, box, start, row + 1, buf, CANVAS_STYLE_LABEL);
		end = start + len - 1;
	}
}

/* One legend entry: a marker in the series' style, a space, the name. */
struct legend_entry {
	const char	*name;
	int		 style;
	char		 glyph;
	int		 is_mark;
};

static size_t
legend_entries(const struct plotter *pl, struct legend_entry *e, size_t cap)
{
	const struct textplot *p = pl->p;
	size_t i, n = 0;

	for (i = 0; i < nseries(p) && n < cap; i++) {
		if (p->series[i].name == NULL || *p->series[i].name == '\0')
			continue;
		e[n].name = p->series[i].name;
		e[n].style = series_style(&p->series[i], i);
		e[n].glyph = series_glyph(&p->series[i], i);
		e[n].is_mark = 0;
		n++;
	}
	if (p->has_mark && p->mark_name != NULL && *p->mark_name != '\0' && n < cap) {
		e[n].name = p->mark_name;
		e[n].style = CANVAS_STYLE_MARK;
		e[n].glyph = pl->frame->mark[0];
		e[n].is_mark = 1;
		n++;
	}
	return n;
}

/* Draw entry e at (x, y), clipped to clip; returns the cells it takes. */
static int
legend_draw_entry(struct plotter *pl, const struct canvas_rect *clip, int x, int y,
    const struct legend_entry *e)
{
	const char *marker = e->is_mark ? pl->frame->mark : pl->frame->legend;
	struct canvas_rect k = canvas_clip(pl->c, clip);

	if (x >= k.x && x < k.x + k.w && y >= k.y && y < k.y + k.h)
		canvas_glyph(pl->c, x, y, marker, e->glyph, e->style);
	return 2 + canvas_text(pl->c, clip, x + 2, y, e->name, CANVAS_STYLE_NORMAL);
}

#define TEXTPLOT_MAX_LEGEND 16

/* The legend: in the header after the title if it fits, else stacked in the
 * top-right corner of the data area. */
static void
draw_legend(struct plotter *pl, const struct canvas_rect *box, int header, int title_end)
{
	struct legend_entry e[TEXTPLOT_MAX_LEGEND];
	const struct canvas_rect *area = &pl->l.area;
	size_t n, i;
	int total = 0, x, w, row;

	n = legend_entries(pl, e, TEXTPLOT_MAX_LEGEND);
	if (n == 0)
		return;
	for (i = 0; i < n; i++)
		total += (i > 0 ? 2 : 0) + 2 + canvas_text_width(e[i].name);
	if (header && box->x + box->w - total >= title_end + 2) {
		x = box->x + box->w - total;
		for (i = 0; i < n; i++)
			x += legend_draw_entry(pl, box, x, box->y, &e[i]) + 2;
		return;
	}
	/* In the corner only if it leaves most of the data in view. */
	for (i = 0, w = 0; i < n; i++) {
		if (2 + canvas_text_width(e[i].name) > w)
			w = 2 + canvas_text_width(e[i].name);
	}
	if ((int)n > area->h / 2 || w > area->w / 2)
		return;
	/* A blank column before the entries keeps them apart from the data. */
	x = area->x + area->w - w;
	canvas_clear_rect(pl->c, &(struct canvas_rect){ x - 1, area->y, w + 1, (int)n });
	for (i = 0, row = area->y; i < n; i++, row++)
		legend_draw_entry(pl, area, x, row, &e[i]);
}

/* The header row: y axis label, title, and its end column in *title_end. */
static void
draw_header(struct plotter *pl, const struct canvas_rect *box, int gutter, int *title_end)
{
	const struct textplot *p = pl->p;
	struct canvas_rect row = { box->x, box->y, box->w, 1 };
	int x = box->x + gutter, yl;

	*title_end = box->x - 1;
	if (p->ylabel != NULL && *p->ylabel != '\0') {
		yl = canvas_text(pl->c, &row, box->x, box->y, p->ylabel, CANVAS_STYLE_LABEL);
		if (x < box->x + yl + 2)
			x = box->x + yl + 2;
		*title_end = box->x + yl - 1;
	}
	if (p->title != NULL && *p->title != '\0') {
		if (x >= box->x + box->w)	/* no room after the label: share */
			x = *title_end + 2;
		*title_end = x - 1 + canvas_text(pl->c, &row, x, box->y, p->title,
		    CANVAS_STYLE_TITLE);
	}
}

void
textplot_draw(struct canvas *c, const struct canvas_rect *r,
    const struct textplot *p, struct textplot_layout *layout)
{
	struct plotter pl = { .c = c, .p = p };
	struct canvas_rect box = canvas_clip(c, r);
	struct axis xa = { 0 }, ya = { 0 };
	double xe[2], ye[2];
	int header, xaxis, yaxis, rows, cols, labelw = 0, gutter, xlw, title_end = 0;

	canvas_clear_rect(c, &box);
	canvas_dots_per_cell(c, &pl.dpx, &pl.dpy);
	pl.frame = canvas_mode(c) == CANVAS_ASCII ? &frame_ascii : &frame_utf8;
	memset(&pl.l, 0, sizeof pl.l);

	/* Rows: a header if there are at least 3, an x axis and its labels
	 * if that still leaves two rows of data. */
	header = box.h >= 3;
	rows = box.h - header;
	xaxis = rows >= 4;
	if (xaxis)
		rows -= 2;

	xa.given = p->xmin < p->xmax && isfinite(p->xmin) && isfinite(p->xmax) &&
	    isfinite(p->xmax - p->xmin);
	ya.given = p->ymin < p->ymax && isfinite(p->ymin) && isfinite(p->ymax) &&
	    isfinite(p->ymax - p->ymin);
	if (xa.given) {
		xa.lo = p->xmin;
		xa.hi = p->xmax;
	}
	if (ya.given) {
		ya.lo = p->ymin;
		ya.hi = p->ymax;
	}
	data_extent(p, &xa, xe, ye);

	/* y first: its labels decide the gutter, which decides the width. */
	axis_fit(&ya, ye[0], ye[1], rows / 3 + 1);
	if (box.h >= 3)
		labelw = axis_label_width(&ya);
	gutter = labelw + 2;	/* the labels, a space, the axis */
	yaxis = labelw > 0 && box.w >= gutter + 4;
	if (!yaxis)
		gutter = 0;
	cols = box.w - gutter;

	/* x: guess the label width, then fit to as many labels as fit. */
	axis_fit(&xa, xe[0], xe[1], cols / 8 + 1);
	xlw = axis_label_width(&xa);
	if (xaxis && xlw > 0)
		axis_fit(&xa, xe[0], xe[1], (cols - 1) / (xlw + 4) + 1);

	pl.l.area.x = box.x + gutter;
	pl.l.area.y = box.y + header;
	pl.l.area.w = cols > 0 ? cols : 0;
	pl.l.area.h = rows > 0 ? rows : 0;
	pl.l.xmin = xa.lo;
	pl.l.xmax = xa.hi;
	pl.l.ymin = ya.lo;
	pl.l.ymax = ya.hi;
	pl.l.xstep = xaxis ? xa.step : 0.0;
	pl.l.ystep = yaxis ? ya.step : 0.0;
	pl.l.dots_x = pl.l.area.w * pl.dpx;
	pl.l.dots_y = pl.l.area.h * pl.dpy;
	if (layout != NULL)
		*layout = pl.l;
	if (pl.l.area.w <= 0 || pl.l.area.h <= 0)
		return;

	if (yaxis)
		draw_yaxis(&pl, &box, labelw);
	if (xaxis)
		draw_xaxis(&pl, &box, yaxis);
	if (header)
		draw_header(&pl, &box, gutter, &title_end);
	draw_limits(&pl);
	draw_series(&pl);
	draw_limit_labels(&pl);
	draw_mark(&pl);
	if (header && !p->no_legend)
		draw_legend(&pl, &box, header, title_end);
}
