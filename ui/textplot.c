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

#include "axis.h"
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

/* An axis being laid out: its range and ticks. */
struct axis {
	double			lo, hi;
	int			given;	/* range from the caller, not fitted */
	struct mrlg_axis	t;	/* t.step 0: no ticks */
};

/* Everything the drawing steps share. */
struct plotter {
	struct canvas		*c;
	const struct textplot	*p;
	const struct frame	*frame;
	struct textplot_layout	 l;
	struct axis		 xa, ya;
	int			 dpx, dpy;
};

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

/* Set up an axis: the caller's range if it has one, else [dlo, dhi], with
 * a step giving at most maxn ticks, its ends rounded out to whole steps or
 * to fifths of one (the axis module's MRLG_AXIS_SNUG). */
static void
axis_fit(struct axis *a, double dlo, double dhi, int maxn)
{
	int flags = MRLG_AXIS_AT_MOST | MRLG_AXIS_SNUG;

	if (a->given) {
		dlo = a->lo;
		dhi = a->hi;
		flags |= MRLG_AXIS_FIX_LO | MRLG_AXIS_FIX_HI;
	} else if (!(dlo <= dhi)) {
		dlo = 0.0;
		dhi = 1.0;
	}
	if (mrlg_axis_fit(dlo, dhi, maxn, flags, 0, &a->t, NULL) != 0) {
		memset(&a->t, 0, sizeof a->t);
		a->lo = dlo;
		a->hi = dhi;
		return;
	}
	a->lo = a->t.lo;
	a->hi = a->t.hi;
}

/* Label of tick i of a, in the canvas's characters. */
static int
axis_label(const struct axis *a, int i, enum canvas_mode m, char *buf, size_t len)
{
	return mrlg_axis_label(&a->t, i, m == CANVAS_ASCII ? MRLG_AXIS_ASCII : 0,
	    buf, len);
}

/* Width of the widest tick label of an axis. */
static int
axis_label_width(const struct axis *a, enum canvas_mode m)
{
	char buf[TEXTPLOT_LABEL_LEN];
	int i, w = 0, k;

	for (i = 0; i < a->t.count && i < TEXTPLOT_MAX_TICKS; i++) {
		axis_label(a, i, m, buf, sizeof buf);
		k = canvas_text_width(buf);
		if (k > w)
			w = k;
	}
	return w;
}

/* Markup-free "×10^e" of an axis, or "" when its labels are plain. */
static void
axis_exponent(const struct axis *a, enum canvas_mode m, char *buf, size_t len)
{
	if (a->t.exponent == 0)
		buf[0] = '\0';
	else
		snprintf(buf, len, "%s10^%d", m == CANVAS_ASCII ? "x" : "\u00d7",
		    a->t.exponent);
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
	enum canvas_mode m = canvas_mode(pl->c);
	char buf[TEXTPLOT_LABEL_LEN];
	int i, row, last = -1, x = l->area.x - 1;
	struct canvas_rect gutter = { box->x, box->y, labelw, box->h };

	for (row = l->area.y; row < l->area.y + l->area.h; row++)
		canvas_glyph(pl->c, x, row, pl->frame->vline, '|', CANVAS_STYLE_AXIS);
	for (i = pl->ya.t.count - 1; i >= 0; i--) {
		if (i >= TEXTPLOT_MAX_TICKS)
			continue;
		row = textplot_row(l, m, mrlg_axis_value(&pl->ya.t, i));
		if (row < 0 || row == last)
			continue;
		last = row;
		canvas_glyph(pl->c, x, row, pl->frame->vtick, '+', CANVAS_STYLE_AXIS);
		axis_label(&pl->ya, i, m, buf, sizeof buf);
		canvas_text(pl->c, &gutter, box->x + labelw - canvas_text_width(buf),
		    row, buf, CANVAS_STYLE_LABEL);
	}
}

/* The columns a label of len cells centred at col takes in box. */
static int
label_start(const struct canvas_rect *box, int col, int len)
{
	int start = col - (len - 1) / 2;

	if (start + len > box->x + box->w)
		start = box->x + box->w - len;
	return start < box->x ? box->x : start;
}

/* The x axis line under the data area, then tick labels and the axis label
 * on the row below that.  The axis label goes at the right end if it
 * clears the tick labels there, else into the rightmost gap between tick
 * labels wide enough for it, else at the right end over them. */
static void
draw_xaxis(struct plotter *pl, const struct canvas_rect *box, int has_yaxis)
{
	const struct textplot_layout *l = &pl->l;
	enum canvas_mode m = canvas_mode(pl->c);
	char buf[TEXTPLOT_LABEL_LEN], xl[TEXTPLOT_LABEL_LEN * 2], ex[TEXTPLOT_LABEL_LEN];
	int start[TEXTPLOT_MAX_TICKS], len[TEXTPLOT_MAX_TICKS], tick[TEXTPLOT_MAX_TICKS];
	int i, n = 0, col, end = box->x - 1, w = 0, at, gap_end;
	int row = l->area.y + l->area.h;

	for (col = l->area.x; col < l->area.x + l->area.w; col++)
		canvas_glyph(pl->c, col, row, pl->frame->hline, '-', CANVAS_STYLE_AXIS);
	if (has_yaxis)
		canvas_glyph(pl->c, l->area.x - 1, row, pl->frame->corner, '+',
		    CANVAS_STYLE_AXIS);

	/* The tick labels that fit side by side. */
	for (i = 0; i < pl->xa.t.count && i < TEXTPLOT_MAX_TICKS; i++) {
		if ((col = textplot_col(l, m, mrlg_axis_value(&pl->xa.t, i))) < 0)
			continue;
		canvas_glyph(pl->c, col, row, pl->frame->htick, '+', CANVAS_STYLE_AXIS);
		axis_label(&pl->xa, i, m, buf, sizeof buf);
		len[n] = canvas_text_width(buf);
		start[n] = label_start(box, col, len[n]);
		if (start[n] <= end + 1)
			continue;
		end = start[n] + len[n] - 1;
		tick[n++] = i;
	}

	/* The axis label and its "×10^e". */
	axis_exponent(&pl->xa, m, ex, sizeof ex);
	snprintf(xl, sizeof xl, "%s%s%s", pl->p->xlabel != NULL ? pl->p->xlabel : "",
	    ex[0] != '\0' && pl->p->xlabel != NULL && *pl->p->xlabel != '\0' ? " " : "",
	    ex);
	if (xl[0] != '\0') {
		w = canvas_text_width(xl);
		at = box->x + box->w - w;
		if (n > 0 && start[n - 1] + len[n - 1] >= at) {
			/* A gap with a blank cell either side of the label. */
			for (i = n - 1; i >= 0; i--) {
				gap_end = i + 1 < n ? start[i + 1] - 2 : box->x + box->w - 1;
				if (gap_end - (start[i] + len[i] + 1) + 1 >= w) {
					at = gap_end - w + 1;
					break;
				}
			}
		}
		if (at < box->x)
			at = box->x;
		canvas_text(pl->c, box, at, row + 1, xl, CANVAS_STYLE_LABEL);
	}
	for (i = 0; i < n; i++) {
		if (w > 0 && start[i] + len[i] > at - 1 && start[i] < at + w + 1)
			continue;	/* under the axis label */
		axis_label(&pl->xa, tick[i], m, buf, sizeof buf);
		canvas_text(pl->c, box, start[i], row + 1, buf, CANVAS_STYLE_LABEL);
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

/* The header row: y axis label (and its "×10^e"), title, and its end
 * column in *title_end. */
static void
draw_header(struct plotter *pl, const struct canvas_rect *box, int gutter, int *title_end)
{
	const struct textplot *p = pl->p;
	struct canvas_rect row = { box->x, box->y, box->w, 1 };
	char ex[TEXTPLOT_LABEL_LEN], yl_text[TEXTPLOT_LABEL_LEN * 2];
	int x = box->x + gutter, yl;

	*title_end = box->x - 1;
	axis_exponent(&pl->ya, canvas_mode(pl->c), ex, sizeof ex);
	snprintf(yl_text, sizeof yl_text, "%s%s%s", p->ylabel != NULL ? p->ylabel : "",
	    ex[0] != '\0' && p->ylabel != NULL && *p->ylabel != '\0' ? " " : "", ex);
	if (yl_text[0] != '\0') {
		yl = canvas_text(pl->c, &row, box->x, box->y, yl_text, CANVAS_STYLE_LABEL);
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
	struct axis *xa = &pl.xa, *ya = &pl.ya;
	enum canvas_mode m = canvas_mode(c);
	double xe[2], ye[2];
	int header, xaxis, yaxis, rows, cols, labelw = 0, gutter, xlw, title_end = 0;
	int namew;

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

	xa->given = p->xmin < p->xmax && isfinite(p->xmin) && isfinite(p->xmax) &&
	    isfinite(p->xmax - p->xmin);
	ya->given = p->ymin < p->ymax && isfinite(p->ymin) && isfinite(p->ymax) &&
	    isfinite(p->ymax - p->ymin);
	if (xa->given) {
		xa->lo = p->xmin;
		xa->hi = p->xmax;
	}
	if (ya->given) {
		ya->lo = p->ymin;
		ya->hi = p->ymax;
	}
	data_extent(p, xa, xe, ye);

	/* y first: its labels decide the gutter, which decides the width. */
	axis_fit(ya, ye[0], ye[1], rows / 3 + 1);
	if (box.h >= 3)
		labelw = axis_label_width(ya, m);
	gutter = labelw + 2;	/* the labels, a space, the axis */
	yaxis = labelw > 0 && box.w >= gutter + 4;
	if (!yaxis)
		gutter = 0;
	cols = box.w - gutter;

	/* x: guess the label width, then fit to as many labels as fit
	 * beside the axis label. */
	axis_fit(xa, xe[0], xe[1], cols / 8 + 1);
	xlw = axis_label_width(xa, m);
	namew = p->xlabel != NULL && *p->xlabel != '\0' ?
	    canvas_text_width(p->xlabel) + 2 : 0;
	if (xaxis && xlw > 0)
		axis_fit(xa, xe[0], xe[1], (cols - 1 - namew) / (xlw + 4) + 1);

	pl.l.area.x = box.x + gutter;
	pl.l.area.y = box.y + header;
	pl.l.area.w = cols > 0 ? cols : 0;
	pl.l.area.h = rows > 0 ? rows : 0;
	pl.l.xmin = xa->lo;
	pl.l.xmax = xa->hi;
	pl.l.ymin = ya->lo;
	pl.l.ymax = ya->hi;
	pl.l.xstep = xaxis ? xa->t.step : 0.0;
	pl.l.ystep = yaxis ? ya->t.step : 0.0;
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
