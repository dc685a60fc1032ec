/* plot.c - panels and figures on cairo: ticks, axes, series, limit lines,
 * marked points and legends for the report's figures.
 *
 * All drawing is in points.  A panel is measured first (title, tick labels,
 * axis labels, legend below) to find the plot area, then drawn back to
 * front: grid, reference lines, series, markers, frame, ticks, labels,
 * annotations, legend. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "plot.h"
#include "text.h"

#define TICK_LEN	4.0	/* outward tick length, pt */
#define FRAME_WIDTH	0.8
#define GRID_WIDTH	0.4
#define GRID_GREY	0.85
#define LEGEND_SAMPLE	24.0	/* length of the line sample in a legend row */
#define TITLE_SIZE	9.5
#define MAX_TICKS	1000

struct plot_series {
	double			*x, *y;
	size_t			 n;
	struct plot_style	 style;
	char			*label;
};

enum plot_mark_kind {
	MARK_HLINE,
	MARK_VLINE,
	MARK_POINT
};

struct plot_mark {
	enum plot_mark_kind	 kind;
	double			 x, y;
	struct plot_style	 style;
	char			*label;
};

struct plot_axis {
	char	*label;
	double	 lo, hi;	/* NAN = automatic */
	double	 step;		/* 0 = automatic */
};

struct plot_panel {
	char			*title;
	struct plot_axis	 ax, ay;
	enum plot_legend	 legend;
	struct plot_series	*series;
	size_t			 nseries;
	struct plot_mark	*marks;
	size_t			 nmarks;
};

struct plot_figure {
	int			 rows, cols;
	struct plot_panel	**panels;
	char			*title;
	char			*caption;
};

/* A box on the page, pt. */
struct box {
	double	x, y, w, h;
};

/* The plot area and the mapping from data to page. */
struct frame {
	double			x0, y0, x1, y1;	/* area: left, top, right, bottom */
	struct plot_ticks	tx, ty;
};

/* Okabe & Ito's colour-blind-safe colours without the yellow, which
 * vanishes on white paper, then a grey. */
static const double plot_palette[8][3] = {
	{ 0.000, 0.000, 0.000 },	/* black */
	{ 0.000, 0.447, 0.698 },	/* blue */
	{ 0.835, 0.369, 0.000 },	/* vermillion */
	{ 0.000, 0.620, 0.451 },	/* bluish green */
	{ 0.800, 0.475, 0.655 },	/* reddish purple */
	{ 0.902, 0.624, 0.000 },	/* orange */
	{ 0.337, 0.706, 0.914 },	/* sky blue */
	{ 0.400, 0.400, 0.400 },	/* grey */
};

static const enum plot_dash plot_palette_dash[5] = {
	PLOT_SOLID, PLOT_DASHED, PLOT_DASHDOT, PLOT_DOTTED, PLOT_LONGDASH
};

struct plot_style
plot_style_auto(size_t i)
{
	struct plot_style s = PLOT_STYLE_INIT;

	memcpy(s.rgb, plot_palette[i % 8], sizeof s.rgb);
	s.dash = plot_palette_dash[i % 5];
	s.width = 1.2;
	return s;
}

/* ---- ticks ---- */

/* The 1, 2 or 5 × 10^k nearest raw on a log scale. */
static double
plot_nice_step(double raw)
{
	double mag, f;

	mag = pow(10, floor(log10(raw)));
	f = raw / mag;
	if (f < 1.4142)
		return mag;
	if (f < 3.1623)
		return 2 * mag;
	if (f < 7.0711)
		return 5 * mag;
	return 10 * mag;
}

int
plot_ticks_compute(double lo, double hi, int target, int flags, double step,
    struct plot_ticks *t, char **cause)
{
	const double eps = 1e-9;
	double d, tmp, amax, scaled;
	int e;

	if (!isfinite(lo) || !isfinite(hi))
		return mrlg_error(cause, "axis range [%g, %g] is not finite", lo, hi);
	if (lo > hi) {
		tmp = lo, lo = hi, hi = tmp;
		flags = ((flags & PLOT_TICKS_FIX_LO) ? PLOT_TICKS_FIX_HI : 0) |
		    ((flags & PLOT_TICKS_FIX_HI) ? PLOT_TICKS_FIX_LO : 0);
	}
	if (target < 2)
		target = 2;

	/* A (near) zero-width range: widen it around its value. */
	if (hi - lo <= 1e-12 * fmax(fabs(lo), fabs(hi)) || hi == lo) {
		d = lo != 0 ? 0.1 * fabs(lo) : 1;
		if ((flags & PLOT_TICKS_FIX_LO) && !(flags & PLOT_TICKS_FIX_HI))
			hi = lo + 2 * d;
		else if ((flags & PLOT_TICKS_FIX_HI) && !(flags & PLOT_TICKS_FIX_LO))
			lo = hi - 2 * d;
		else {
			lo -= d;
			hi += d;
			flags = 0;
		}
	}

	if (!(step > 0) || !isfinite(step))
		step = plot_nice_step((hi - lo) / target);
	if ((hi - lo) / step > MAX_TICKS)
		return mrlg_error(cause, "tick step %g too small for range [%g, %g]",
		    step, lo, hi);

	/* Round out; an ulp of rounding error must not cut into the data. */
	if (!(flags & PLOT_TICKS_FIX_LO))
		lo = fmin(lo, floor(lo / step + eps) * step);
	if (!(flags & PLOT_TICKS_FIX_HI))
		hi = fmax(hi, ceil(hi / step - eps) * step);
	t->lo = lo;
	t->hi = hi;
	t->step = step;
	t->first = ceil(lo / step - eps) * step;
	t->count = (int)floor((hi - t->first) / step + eps) + 1;
	if (t->count < 0)
		t->count = 0;

	/* Very large or very small numbers: a common power of 1000. */
	t->exponent = 0;
	amax = fmax(fabs(lo), fabs(hi));
	if (amax > 0 && (amax < 1e-2 || amax >= 1e5)) {
		e = (int)floor(log10(amax));
		t->exponent = (e >= 0 ? e / 3 : -((-e + 2) / 3)) * 3;
	}
	scaled = step / pow(10, t->exponent);
	e = (int)floor(log10(scaled) + eps);
	t->decimals = e < 0 ? -e : 0;
	if (t->decimals > 15)
		t->decimals = 15;
	return 0;
}

double
plot_ticks_value(const struct plot_ticks *t, int i)
{
	double v;

	v = (round(t->first / t->step) + i) * t->step;
	if (fabs(v) < 1e-9 * t->step)
		v = 0;
	return v;
}

void
plot_ticks_label(const struct plot_ticks *t, int i, char *buf, size_t len)
{
	char tmp[64], *p;
	const char *digits;
	double v;
	int negative;

	if (len == 0)
		return;
	v = plot_ticks_value(t, i) / pow(10, t->exponent);
	snprintf(tmp, sizeof tmp, "%.*f", t->decimals, v);
	/* Whatever LC_NUMERIC says, the point is a point. */
	for (p = tmp; *p != '\0'; p++) {
		if (*p == ',')
			*p = '.';
	}
	negative = tmp[0] == '-';
	digits = negative ? tmp + 1 : tmp;
	if (negative && strspn(digits, "0.") == strlen(digits))
		negative = 0;	/* "-0.0" */
	snprintf(buf, len, "%s%s", negative ? "\xe2\x88\x92" : "", digits);
}

/* ---- panels ---- */

/* Replace *slot with a copy of markup (NULL clears) after checking it. */
static int
plot_set_markup(char **slot, const char *markup, const char *what, char **cause)
{
	char *copy = NULL;

	if (markup != NULL) {
		if (text_markup_check(markup, what, cause) != 0)
			return -1;
		if ((copy = strdup(markup)) == NULL)
			return mrlg_error(cause, "%s: out of memory", what);
	}
	free(*slot);
	*slot = copy;
	return 0;
}

struct plot_panel *
plot_panel_new(void)
{
	struct plot_panel *p;

	if ((p = calloc(1, sizeof *p)) == NULL)
		return NULL;
	p->ax.lo = p->ax.hi = NAN;
	p->ay.lo = p->ay.hi = NAN;
	p->legend = PLOT_LEGEND_BEST;
	return p;
}

void
plot_panel_free(struct plot_panel *p)
{
	size_t i;

	if (p == NULL)
		return;
	for (i = 0; i < p->nseries; i++) {
		free(p->series[i].x);
		free(p->series[i].y);
		free(p->series[i].label);
	}
	free(p->series);
	for (i = 0; i < p->nmarks; i++)
		free(p->marks[i].label);
	free(p->marks);
	free(p->title);
	free(p->ax.label);
	free(p->ay.label);
	free(p);
}

int
plot_panel_set_title(struct plot_panel *p, const char *markup, char **cause)
{
	return plot_set_markup(&p->title, markup, "panel title", cause);
}

int
plot_panel_set_xlabel(struct plot_panel *p, const char *markup, char **cause)
{
	return plot_set_markup(&p->ax.label, markup, "x axis label", cause);
}

int
plot_panel_set_ylabel(struct plot_panel *p, const char *markup, char **cause)
{
	return plot_set_markup(&p->ay.label, markup, "y axis label", cause);
}

static int
plot_axis_set_range(struct plot_axis *a, double lo, double hi, const char *what,
    char **cause)
{
	if (isinf(lo) || isinf(hi))
		return mrlg_error(cause, "%s range [%g, %g] is not finite", what, lo, hi);
	if (!isnan(lo) && !isnan(hi) && !(lo < hi))
		return mrlg_error(cause, "%s range [%g, %g] is empty", what, lo, hi);
	a->lo = lo;
	a->hi = hi;
	return 0;
}

int
plot_panel_set_xrange(struct plot_panel *p, double lo, double hi, char **cause)
{
	return plot_axis_set_range(&p->ax, lo, hi, "x", cause);
}

int
plot_panel_set_yrange(struct plot_panel *p, double lo, double hi, char **cause)
{
	return plot_axis_set_range(&p->ay, lo, hi, "y", cause);
}

void
plot_panel_set_xstep(struct plot_panel *p, double step)
{
	p->ax.step = step > 0 && isfinite(step) ? step : 0;
}

void
plot_panel_set_ystep(struct plot_panel *p, double step)
{
	p->ay.step = step > 0 && isfinite(step) ? step : 0;
}

void
plot_panel_set_legend(struct plot_panel *p, enum plot_legend where)
{
	p->legend = where;
}

int
plot_panel_add_series(struct plot_panel *p, const double *x, const double *y,
    size_t n, const struct plot_style *style, const char *label, char **cause)
{
	struct plot_series *s, *grown;

	if (n > 0 && (x == NULL || y == NULL))
		return mrlg_error(cause, "series of %zu points without data", n);
	if (label != NULL && text_markup_check(label, "series label", cause) != 0)
		return -1;
	grown = realloc(p->series, (p->nseries + 1) * sizeof *p->series);
	if (grown == NULL)
		return mrlg_error(cause, "series: out of memory");
	p->series = grown;
	s = &p->series[p->nseries];
	memset(s, 0, sizeof *s);
	s->style = style != NULL ? *style : plot_style_auto(p->nseries);
	if (n > 0) {
		s->x = malloc(n * sizeof *s->x);
		s->y = malloc(n * sizeof *s->y);
		if (s->x == NULL || s->y == NULL)
			goto nomem;
		memcpy(s->x, x, n * sizeof *x);
		memcpy(s->y, y, n * sizeof *y);
	}
	if (label != NULL && (s->label = strdup(label)) == NULL)
		goto nomem;
	s->n = n;
	p->nseries++;
	return 0;

nomem:
	free(s->x);
	free(s->y);
	return mrlg_error(cause, "series: out of memory");
}

static int
plot_panel_add_mark(struct plot_panel *p, enum plot_mark_kind kind, double x,
    double y, const struct plot_style *style, const char *label, char **cause)
{
	struct plot_style ref = PLOT_STYLE_INIT;
	struct plot_mark *m, *grown;

	if (!isfinite(x) || !isfinite(y))
		return mrlg_error(cause, "reference line or point at a non-finite value");
	if (label != NULL && text_markup_check(label, "annotation", cause) != 0)
		return -1;
	grown = realloc(p->marks, (p->nmarks + 1) * sizeof *p->marks);
	if (grown == NULL)
		return mrlg_error(cause, "annotation: out of memory");
	p->marks = grown;
	m = &p->marks[p->nmarks];
	m->kind = kind;
	m->x = x;
	m->y = y;
	if (style != NULL)
		ref = *style;
	else if (kind == MARK_POINT) {
		ref.marker = PLOT_MARK_CIRCLE;
		ref.marker_size = 9;
		ref.width = 1.4;
	} else {
		ref.rgb[0] = ref.rgb[1] = ref.rgb[2] = 0.3;
		ref.dash = PLOT_DASHED;
		ref.width = 1.0;
	}
	m->style = ref;
	m->label = NULL;
	if (label != NULL && (m->label = strdup(label)) == NULL)
		return mrlg_error(cause, "annotation: out of memory");
	p->nmarks++;
	return 0;
}

int
plot_panel_add_hline(struct plot_panel *p, double y,
    const struct plot_style *style, const char *label, char **cause)
{
	return plot_panel_add_mark(p, MARK_HLINE, 0, y, style, label, cause);
}

int
plot_panel_add_vline(struct plot_panel *p, double x,
    const struct plot_style *style, const char *label, char **cause)
{
	return plot_panel_add_mark(p, MARK_VLINE, x, 0, style, label, cause);
}

int
plot_panel_add_point(struct plot_panel *p, double x, double y,
    const struct plot_style *style, const char *label, char **cause)
{
	return plot_panel_add_mark(p, MARK_POINT, x, y, style, label, cause);
}

/* ---- drawing helpers ---- */

static double
frame_x(const struct frame *f, double x)
{
	return f->x0 + (x - f->tx.lo) / (f->tx.hi - f->tx.lo) * (f->x1 - f->x0);
}

static double
frame_y(const struct frame *f, double y)
{
	return f->y1 - (y - f->ty.lo) / (f->ty.hi - f->ty.lo) * (f->y1 - f->y0);
}

static double
style_width(const struct plot_style *s)
{
	double w = s->width > 0 ? s->width : 1.2;

	return s->highlight ? 2.2 * w : w;
}

static void
style_set_line(cairo_t *cr, const struct plot_style *s)
{
	static const double dashed[] = { 4.5, 2.5 };
	static const double dotted[] = { 0.01, 2.4 };
	static const double dashdot[] = { 5.5, 2.2, 0.01, 2.2 };
	static const double longdash[] = { 9, 3 };
	double pattern[4], w, k;
	const double *d = NULL;
	int i, n = 0;

	w = style_width(s);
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
	k = w > 1.2 ? w / 1.2 : 1;
	for (i = 0; i < n; i++)
		pattern[i] = d[i] * k;
	cairo_set_dash(cr, pattern, n, 0);
}

/* Liang-Barsky: clip the segment to the box; 0 if nothing is left. */
static int
clip_segment(double *x0, double *y0, double *x1, double *y1,
    const struct box *b)
{
	double t0 = 0, t1 = 1, dx = *x1 - *x0, dy = *y1 - *y0;
	double p[4] = { -dx, dx, -dy, dy };
	double q[4] = { *x0 - b->x, b->x + b->w - *x0, *y0 - b->y, b->y + b->h - *y0 };
	double r;
	int i;

	for (i = 0; i < 4; i++) {
		if (p[i] == 0) {
			if (q[i] < 0)
				return 0;
			continue;
		}
		r = q[i] / p[i];
		if (p[i] < 0) {
			if (r > t1)
				return 0;
			if (r > t0)
				t0 = r;
		} else {
			if (r < t0)
				return 0;
			if (r < t1)
				t1 = r;
		}
	}
	*x1 = *x0 + t1 * dx;
	*y1 = *y0 + t1 * dy;
	*x0 = *x0 + t0 * dx;
	*y0 = *y0 + t0 * dy;
	return 1;
}

/* Page position of point i of s, 0 if it is not drawable. */
static int
series_point(const struct frame *f, const struct plot_series *s, size_t i,
    double *px, double *py)
{
	if (!isfinite(s->x[i]) || !isfinite(s->y[i]))
		return 0;
	*px = frame_x(f, s->x[i]);
	*py = frame_y(f, s->y[i]);
	return isfinite(*px) && isfinite(*py);
}

/* The polyline of s, broken at non-finite points and clipped to a box a
 * little larger than the area, so cairo never sees huge coordinates. */
static void
draw_polyline(cairo_t *cr, const struct frame *f, const struct plot_series *s)
{
	struct box b = { f->x0 - 4, f->y0 - 4, f->x1 - f->x0 + 8, f->y1 - f->y0 + 8 };
	double ax, ay, bx, by, cx0, cy0, cx1, cy1, lx = 0, ly = 0;
	int have_a, have_b, pen = 0;
	size_t i;

	if (s->style.dash == PLOT_DASH_NONE || s->n < 2)
		return;
	cairo_new_path(cr);
	have_a = series_point(f, s, 0, &ax, &ay);
	for (i = 1; i < s->n; i++) {
		have_b = series_point(f, s, i, &bx, &by);
		if (have_a && have_b) {
			cx0 = ax, cy0 = ay, cx1 = bx, cy1 = by;
			if (clip_segment(&cx0, &cy0, &cx1, &cy1, &b)) {
				if (!pen || cx0 != lx || cy0 != ly)
					cairo_move_to(cr, cx0, cy0);
				cairo_line_to(cr, cx1, cy1);
				lx = cx1, ly = cy1;
				pen = 1;
			} else
				pen = 0;
		} else
			pen = 0;
		ax = bx, ay = by, have_a = have_b;
	}
	style_set_line(cr, &s->style);
	cairo_stroke(cr);
}

static void
draw_marker(cairo_t *cr, const struct plot_style *s, double x, double y)
{
	double r, lw, a;
	int i;

	r = (s->marker_size > 0 ? s->marker_size : 5) / 2;
	if (s->highlight)
		r *= 1.3;
	lw = fmin(style_width(s), 1.4);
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
draw_markers(cairo_t *cr, const struct frame *f, const struct plot_series *s)
{
	size_t i, every = s->style.marker_every > 0 ? s->style.marker_every : 1;
	double px, py;

	if (s->style.marker == PLOT_MARK_NONE)
		return;
	for (i = 0; i < s->n; i += every) {
		if (!series_point(f, s, i, &px, &py))
			continue;
		if (px < f->x0 - 0.5 || px > f->x1 + 0.5 ||
		    py < f->y0 - 0.5 || py > f->y1 + 0.5)
			continue;
		draw_marker(cr, &s->style, px, py);
	}
}

/* A line and marker sample for a legend row centred at (x + len/2, y). */
static void
draw_sample(cairo_t *cr, const struct plot_style *s, double x, double y,
    double len)
{
	if (s->dash != PLOT_DASH_NONE) {
		cairo_new_path(cr);
		cairo_move_to(cr, x, y);
		cairo_line_to(cr, x + len, y);
		style_set_line(cr, s);
		cairo_stroke(cr);
	}
	if (s->marker != PLOT_MARK_NONE)
		draw_marker(cr, s, x + len / 2, y);
}

/* Text on a white backing so it stays readable over grid and lines. */
static void
draw_label(cairo_t *cr, PangoLayout *l, double x, double y)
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

static int
box_overlap(const struct box *a, const struct box *b)
{
	return a->x < b->x + b->w && b->x < a->x + a->w &&
	    a->y < b->y + b->h && b->y < a->y + a->h;
}

/* ---- panel layout ---- */

/* Finite data extent of the panel on one axis (0: x, 1: y).  When the x
 * range is fixed the y extent only counts points inside it. */
static void
panel_extent(const struct plot_panel *p, int axis, double *lo, double *hi)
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
static int
axis_ticks(const struct plot_panel *p, int axis, double dlo, double dhi,
    int target, struct plot_ticks *t, char **cause)
{
	const struct plot_axis *a = axis == 0 ? &p->ax : &p->ay;
	double lo = isnan(a->lo) ? dlo : a->lo;
	double hi = isnan(a->hi) ? dhi : a->hi;
	double v, tol;
	int flags = 0, grow_lo, grow_hi;
	size_t i;

	if (!isnan(a->lo))
		flags |= PLOT_TICKS_FIX_LO;
	if (!isnan(a->hi))
		flags |= PLOT_TICKS_FIX_HI;
	if (lo > hi) {		/* one fixed end beyond all the data */
		if (isnan(a->hi))
			hi = lo;
		else
			lo = hi;
	}
	if (plot_ticks_compute(lo, hi, target, flags, a->step, t, cause) != 0)
		return -1;
	grow_lo = grow_hi = 0;
	tol = 1e-9 * t->step;
	for (i = 0; i < p->nmarks; i++) {
		if (p->marks[i].kind != (axis == 0 ? MARK_VLINE : MARK_HLINE))
			continue;
		v = axis == 0 ? p->marks[i].x : p->marks[i].y;
		grow_lo |= !(flags & PLOT_TICKS_FIX_LO) && fabs(v - t->lo) < tol;
		grow_hi |= !(flags & PLOT_TICKS_FIX_HI) && fabs(v - t->hi) < tol;
	}
	if (!grow_lo && !grow_hi)
		return 0;
	/* The same spacing, one more tick at each crowded end. */
	lo = grow_lo ? t->lo - t->step : t->lo;
	hi = grow_hi ? t->hi + t->step : t->hi;
	return plot_ticks_compute(lo, hi, target,
	    PLOT_TICKS_FIX_LO | PLOT_TICKS_FIX_HI, t->step, t, cause);
}

/* The common "×10^e" of an axis as markup, or "" if there is none. */
static void
axis_exponent(const struct plot_ticks *t, char *buf, size_t len)
{
	if (t->exponent == 0)
		buf[0] = '\0';
	else
		snprintf(buf, len, "\xc3\x97" "10<sup>%s%d</sup>",
		    t->exponent < 0 ? "\xe2\x88\x92" : "", abs(t->exponent));
}

/* Widest and tallest tick label of an axis. */
static void
ticks_measure(cairo_t *cr, const struct plot_ticks *t, double *maxw,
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
		plot_ticks_label(t, i, buf, sizeof buf);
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
static int
xticks_fit(cairo_t *cr, const struct plot_ticks *t, double scale)
{
	PangoLayout *l;
	char buf[64];
	double w, prev = 0;
	int i;

	for (i = 0; i < t->count; i++) {
		plot_ticks_label(t, i, buf, sizeof buf);
		if ((l = text_layout(cr, buf, TEXT_SMALL, 0, 0, TEXT_LEFT, NULL)) == NULL)
			continue;
		text_size(l, &w, NULL);
		g_object_unref(l);
		if (i > 0 && t->step * scale < (prev + w) / 2 + 6)
			return 0;
		prev = w;
	}
	return 1;
}

/* Legend rows of a panel, measured. */
struct legend {
	size_t		  n;
	PangoLayout	**text;		/* one per labelled series */
	size_t		 *series;	/* index of the series */
	double		  roww, rowh;	/* widest text, tallest row */
	double		  w, h;		/* the whole box */
	int		  cols;		/* BELOW: entries per row */
};

static void
legend_clear(struct legend *lg)
{
	size_t i;

	for (i = 0; i < lg->n; i++)
		g_object_unref(lg->text[i]);
	free(lg->text);
	free(lg->series);
	memset(lg, 0, sizeof *lg);
}

/* Measure the legend; for BELOW, lay entries out in rows of width avail. */
static int
legend_measure(cairo_t *cr, const struct plot_panel *p, double avail,
    struct legend *lg, char **cause)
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
		legend_clear(lg);
		return mrlg_error(cause, "legend: out of memory");
	}
	for (i = 0; i < p->nseries; i++) {
		if (p->series[i].label == NULL)
			continue;
		lg->text[k] = text_layout(cr, p->series[i].label, TEXT_SMALL, 0,
		    p->legend == PLOT_LEGEND_BELOW ? 0 : avail * 0.6, TEXT_LEFT, cause);
		if (lg->text[k] == NULL) {
			lg->n = k;
			legend_clear(lg);
			return -1;
		}
		lg->series[k] = i;
		text_size(lg->text[k], &w, &h);
		msize = p->series[i].style.marker != PLOT_MARK_NONE ?
		    (p->series[i].style.marker_size > 0 ?
		    p->series[i].style.marker_size : 5) + 2 : 0;
		lg->roww = fmax(lg->roww, w);
		lg->rowh = fmax(lg->rowh, fmax(h, msize) + 1);
		k++;
	}
	entryw = LEGEND_SAMPLE + 4 + lg->roww;
	if (p->legend == PLOT_LEGEND_BELOW) {
		lg->cols = (int)((avail + 12) / (entryw + 12));
		if (lg->cols < 1)
			lg->cols = 1;
		if ((size_t)lg->cols > lg->n)
			lg->cols = (int)lg->n;
		lg->w = lg->cols * (entryw + 12) - 12;
		lg->h = ((lg->n + lg->cols - 1) / lg->cols) * lg->rowh;
	} else {
		lg->cols = 1;
		lg->w = entryw + 10;
		lg->h = lg->n * lg->rowh + 6;
	}
	return 0;
}

/* How bad a legend or annotation at b would be: the drawn data it covers
 * (about one count per 3 pt of line), plus much more for each box of
 * labels[] it overlaps and for leaving the plot area. */
static double
cover_cost(const struct plot_panel *p, const struct frame *f,
    const struct box *b, const struct box *labels, size_t nlabels)
{
	double ax, ay, bx, by, len, t, cost = 0;
	size_t i, j;
	int k, steps, have_a, have_b;

	for (i = 0; i < p->nseries; i++) {
		const struct plot_series *s = &p->series[i];

		have_a = s->n > 0 && series_point(f, s, 0, &ax, &ay);
		for (j = 0; j < s->n; j++) {
			have_b = series_point(f, s, j, &bx, &by);
			if (!have_b) {
				have_a = 0;
				continue;
			}
			if (!have_a || s->style.dash == PLOT_DASH_NONE)
				ax = bx, ay = by;
			len = hypot(bx - ax, by - ay);
			steps = len > 3 ? (int)fmin(len / 3, 400) : 1;
			for (k = 0; k <= steps; k++) {
				t = (double)k / steps;
				if (ax + t * (bx - ax) >= b->x && ax + t * (bx - ax) <= b->x + b->w &&
				    ay + t * (by - ay) >= b->y && ay + t * (by - ay) <= b->y + b->h)
					cost += 1;
			}
			ax = bx, ay = by, have_a = 1;
		}
	}
	for (i = 0; i < nlabels; i++) {
		if (box_overlap(b, &labels[i]))
			cost += 1000;
	}
	if (b->x < f->x0 + 1 || b->y < f->y0 + 1 || b->x + b->w > f->x1 - 1 ||
	    b->y + b->h > f->y1 - 1)
		cost += 5000;
	return cost;
}

static void
legend_draw(cairo_t *cr, const struct plot_panel *p, const struct legend *lg,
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
		x += 5;
		y += 3;
	}
	for (i = 0; i < lg->n; i++) {
		s = &p->series[lg->series[i]].style;
		rx = x + (i % lg->cols) * (LEGEND_SAMPLE + 4 + lg->roww + 12);
		ry = y + (i / lg->cols) * lg->rowh;
		text_size(lg->text[i], NULL, &th);
		draw_sample(cr, s, rx, ry + lg->rowh / 2, LEGEND_SAMPLE);
		cairo_set_source_rgb(cr, 0, 0, 0);
		text_draw(cr, lg->text[i], rx + LEGEND_SAMPLE + 4,
		    ry + (lg->rowh - th) / 2, 0, 0, 0);
	}
}

/* Draw the reference lines' lines (clipped to the area). */
static void
marks_draw_lines(cairo_t *cr, const struct plot_panel *p, const struct frame *f)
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
			v = frame_y(f, m->y);
			cairo_move_to(cr, f->x0, v);
			cairo_line_to(cr, f->x1, v);
		} else {
			v = frame_x(f, m->x);
			cairo_move_to(cr, v, f->y0);
			cairo_line_to(cr, v, f->y1);
		}
		style_set_line(cr, &m->style);
		cairo_stroke(cr);
	}
}

/* Candidate k for the box (w × h) of the annotation of m: at either end
 * of a reference line, above or below it; around a marked point.  0 when
 * there is no candidate k. */
static int
mark_candidate(const struct plot_mark *m, const struct frame *f, double w,
    double h, int k, struct box *b)
{
	double px, py, r;

	b->w = w;
	b->h = h;
	switch (m->kind) {
	case MARK_HLINE:
		if (k > 3)
			return 0;
		py = frame_y(f, m->y);
		b->x = k % 2 == 0 ? f->x1 - 4 - w : f->x0 + 4;
		b->y = k < 2 ? py - 1.5 - h : py + 1.5;
		return 1;
	case MARK_VLINE:
		if (k > 3)
			return 0;
		px = frame_x(f, m->x);
		b->x = k % 2 == 0 ? px + 3 : px - 3 - w;
		b->y = k < 2 ? f->y0 + 3 : f->y1 - 3 - h;
		return 1;
	case MARK_POINT:
		if (k > 5)
			return 0;
		px = frame_x(f, m->x);
		py = frame_y(f, m->y);
		r = (m->style.marker_size > 0 ? m->style.marker_size : 5) / 2 + 2;
		if (k < 4) {	/* the four diagonals, right-above first */
			b->x = k % 2 == 0 ? px + r : px - r - w;
			b->y = k < 2 ? py - r - h + 2 : py + r - 2;
		} else {	/* straight above, straight below */
			b->x = px - w / 2;
			b->y = k == 4 ? py - r - h : py + r;
		}
		return 1;
	}
	return 0;
}

/* Box around the marker of a marked point, so labels keep off it. */
static void
mark_marker_box(const struct plot_mark *m, const struct frame *f, struct box *b)
{
	double r = (m->style.marker_size > 0 ? m->style.marker_size : 5) / 2 + 1;

	b->x = frame_x(f, m->x) - r;
	b->y = frame_y(f, m->y) - r;
	b->w = b->h = 2 * r;
}

/* Measure everything, find the plot area, then draw. */
int
plot_panel_draw(const struct plot_panel *p, cairo_t *cr, double x, double y,
    double w, double h, char **cause)
{
	PangoLayout *title = NULL, *xlabel = NULL, *ylabel = NULL, *l;
	PangoLayout **mark_text = NULL;
	struct box *mark_box = NULL, cand, best;
	struct legend lg;
	struct frame f;
	double dxlo, dxhi, dylo, dyhi, th = 0, xlh = 0, ylh = 0, tickh, tickw;
	double lastw, top, bottom, left, right, v, cost, best_cost, lw, lh;
	char buf[64];
	int i, target, status = -1, corner;
	size_t j, nbox = 0;

	memset(&lg, 0, sizeof lg);
	cairo_save(cr);
	if (p->title != NULL &&
	    (title = text_layout(cr, p->title, TITLE_SIZE, 1, w, TEXT_CENTRE, cause)) == NULL)
		goto out;
	if (p->ax.label != NULL &&
	    (xlabel = text_layout(cr, p->ax.label, TEXT_LABEL, 0, 0, TEXT_LEFT, cause)) == NULL)
		goto out;
	if (p->ay.label != NULL &&
	    (ylabel = text_layout(cr, p->ay.label, TEXT_LABEL, 0, 0, TEXT_LEFT, cause)) == NULL)
		goto out;
	if (legend_measure(cr, p, w, &lg, cause) != 0)
		goto out;
	if (title != NULL)
		text_size(title, NULL, &th);
	if (xlabel != NULL)
		text_size(xlabel, NULL, &xlh);
	if (ylabel != NULL)
		text_size(ylabel, NULL, &ylh);
	l = text_layout(cr, "0123456789", TEXT_SMALL, 0, 0, TEXT_LEFT, cause);
	if (l == NULL)
		goto out;
	text_size(l, NULL, &tickh);
	g_object_unref(l);

	panel_extent(p, 0, &dxlo, &dxhi);
	panel_extent(p, 1, &dylo, &dyhi);

	/* Vertical layout: title, [y exponent], area, ticks, x label, legend. */
	top = y + (title != NULL ? th + 5 : 3);
	bottom = y + h - TICK_LEN - 2 - tickh - (xlabel != NULL ? xlh + 2 : 0);
	if (p->legend == PLOT_LEGEND_BELOW && lg.n > 0)
		bottom -= lg.h + 6;
	if (bottom - top < 30) {
		mrlg_error(cause, "panel %.0f × %.0f pt is too small for its axes", w, h);
		goto out;
	}
	target = (int)fmin(fmax((bottom - top) / 36, 2), 10);
	if (axis_ticks(p, 1, dylo, dyhi, target, &f.ty, cause) != 0)
		goto out;
	if (f.ty.exponent != 0)
		top += tickh + 1;
	target = (int)fmin(fmax((bottom - top) / 36, 2), 10);
	if (axis_ticks(p, 1, dylo, dyhi, target, &f.ty, cause) != 0)
		goto out;
	ticks_measure(cr, &f.ty, &tickw, &lh, NULL);

	/* Horizontal layout: y label, tick labels, area, half a tick label. */
	left = x + (ylabel != NULL ? ylh + 4 : 0) + tickw + TICK_LEN + 3;
	right = x + w - 8;
	for (i = 0; i < 2; i++) {
		if (right - left < 30) {
			mrlg_error(cause, "panel %.0f × %.0f pt is too small for its axes",
			    w, h);
			goto out;
		}
		target = (int)fmin(fmax((right - left) / 45, 2), 10);
		for (;;) {
			if (axis_ticks(p, 0, dxlo, dxhi, target, &f.tx, cause) != 0)
				goto out;
			if (p->ax.step > 0 || target <= 2 ||
			    xticks_fit(cr, &f.tx, (right - left) / (f.tx.hi - f.tx.lo)))
				break;
			target--;
		}
		ticks_measure(cr, &f.tx, &lw, &lh, &lastw);
		v = plot_ticks_value(&f.tx, f.tx.count - 1);
		/* The last label hangs over the right end by up to half its width. */
		if (f.tx.count == 0 || fabs(v - f.tx.hi) > 1e-9 * f.tx.step ||
		    lastw / 2 + 1 <= 8)
			break;
		right = x + w - lastw / 2 - 1;
	}
	f.x0 = left;
	f.x1 = right;
	f.y0 = top;
	f.y1 = bottom;

	/* Grid. */
	cairo_set_line_width(cr, GRID_WIDTH);
	cairo_set_dash(cr, NULL, 0, 0);
	cairo_set_source_rgb(cr, GRID_GREY, GRID_GREY, GRID_GREY);
	cairo_new_path(cr);
	for (i = 0; i < f.tx.count; i++) {
		v = frame_x(&f, plot_ticks_value(&f.tx, i));
		cairo_move_to(cr, v, f.y0);
		cairo_line_to(cr, v, f.y1);
	}
	for (i = 0; i < f.ty.count; i++) {
		v = frame_y(&f, plot_ticks_value(&f.ty, i));
		cairo_move_to(cr, f.x0, v);
		cairo_line_to(cr, f.x1, v);
	}
	cairo_stroke(cr);

	/* Reference lines and series, clipped to the area; highlights on top. */
	cairo_save(cr);
	cairo_new_path(cr);
	cairo_rectangle(cr, f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0);
	cairo_clip(cr);
	marks_draw_lines(cr, p, &f);
	for (i = 0; i < 2; i++) {
		for (j = 0; j < p->nseries; j++) {
			if (!p->series[j].style.highlight == !i)
				draw_polyline(cr, &f, &p->series[j]);
		}
	}
	cairo_restore(cr);
	for (i = 0; i < 2; i++) {
		for (j = 0; j < p->nseries; j++) {
			if (!p->series[j].style.highlight == !i)
				draw_markers(cr, &f, &p->series[j]);
		}
	}

	/* Frame and ticks. */
	cairo_set_source_rgb(cr, 0, 0, 0);
	cairo_set_line_width(cr, FRAME_WIDTH);
	cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
	cairo_set_dash(cr, NULL, 0, 0);
	cairo_new_path(cr);
	cairo_rectangle(cr, f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0);
	for (i = 0; i < f.tx.count; i++) {
		v = frame_x(&f, plot_ticks_value(&f.tx, i));
		cairo_move_to(cr, v, f.y1);
		cairo_line_to(cr, v, f.y1 + TICK_LEN);
	}
	for (i = 0; i < f.ty.count; i++) {
		v = frame_y(&f, plot_ticks_value(&f.ty, i));
		cairo_move_to(cr, f.x0, v);
		cairo_line_to(cr, f.x0 - TICK_LEN, v);
	}
	cairo_stroke(cr);

	/* Tick labels. */
	for (i = 0; i < f.tx.count; i++) {
		plot_ticks_label(&f.tx, i, buf, sizeof buf);
		if ((l = text_layout(cr, buf, TEXT_SMALL, 0, 0, TEXT_LEFT, cause)) == NULL)
			goto out;
		text_draw(cr, l, frame_x(&f, plot_ticks_value(&f.tx, i)),
		    f.y1 + TICK_LEN + 1.5, 0.5, 0, 0);
		g_object_unref(l);
	}
	for (i = 0; i < f.ty.count; i++) {
		plot_ticks_label(&f.ty, i, buf, sizeof buf);
		if ((l = text_layout(cr, buf, TEXT_SMALL, 0, 0, TEXT_LEFT, cause)) == NULL)
			goto out;
		text_draw(cr, l, f.x0 - TICK_LEN - 2,
		    frame_y(&f, plot_ticks_value(&f.ty, i)), 1, 0.5, 0);
		g_object_unref(l);
	}
	axis_exponent(&f.ty, buf, sizeof buf);
	if (buf[0] != '\0') {
		if ((l = text_layout(cr, buf, TEXT_SMALL, 0, 0, TEXT_LEFT, cause)) == NULL)
			goto out;
		text_draw(cr, l, f.x0, f.y0 - 1, 0, 1, 0);
		g_object_unref(l);
	}
	v = f.y1 + TICK_LEN + 2 + tickh;
	axis_exponent(&f.tx, buf, sizeof buf);
	if (buf[0] != '\0') {
		if ((l = text_layout(cr, buf, TEXT_SMALL, 0, 0, TEXT_LEFT, cause)) == NULL)
			goto out;
		text_draw(cr, l, f.x1, v, 1, 0, 0);
		g_object_unref(l);
	}

	/* Axis labels and title. */
	if (xlabel != NULL)
		text_draw(cr, xlabel, (f.x0 + f.x1) / 2, v, 0.5, 0, 0);
	if (ylabel != NULL)
		text_draw(cr, ylabel, x, (f.y0 + f.y1) / 2, 0.5, 0, -M_PI / 2);
	if (title != NULL)
		text_draw(cr, title, x + w / 2, y, 0.5, 0, 0);

	/* Marked points, then annotations where they cover the least. */
	if (p->nmarks > 0) {
		mark_text = calloc(p->nmarks, sizeof *mark_text);
		mark_box = calloc(2 * p->nmarks, sizeof *mark_box);
		if (mark_text == NULL || mark_box == NULL) {
			mrlg_error(cause, "annotations: out of memory");
			goto out;
		}
	}
	for (j = 0; j < p->nmarks; j++) {
		const struct plot_mark *m = &p->marks[j];

		if (m->kind != MARK_POINT)
			continue;
		v = frame_x(&f, m->x);
		lw = frame_y(&f, m->y);
		if (v < f.x0 - 0.5 || v > f.x1 + 0.5 || lw < f.y0 - 0.5 ||
		    lw > f.y1 + 0.5)
			continue;
		draw_marker(cr, &m->style, v, lw);
		if (m->style.marker == PLOT_MARK_CIRCLE && !m->style.marker_filled) {
			cairo_new_path(cr);	/* a ring with a dot: "this one" */
			cairo_arc(cr, v, lw, 1.3, 0, 2 * M_PI);
			cairo_fill(cr);
		}
		mark_marker_box(m, &f, &mark_box[nbox++]);
	}
	for (j = 0; j < p->nmarks; j++) {
		const struct plot_mark *m = &p->marks[j];

		if (m->label == NULL)
			continue;
		mark_text[j] = text_layout(cr, m->label, TEXT_SMALL, 0,
		    (f.x1 - f.x0) * 0.6, TEXT_LEFT, cause);
		if (mark_text[j] == NULL)
			goto out;
		text_size(mark_text[j], &lw, &lh);
		best_cost = INFINITY;
		memset(&best, 0, sizeof best);
		for (corner = 0; mark_candidate(m, &f, lw, lh, corner, &cand); corner++) {
			cost = cover_cost(p, &f, &cand, mark_box, nbox);
			if (cost < best_cost) {
				best_cost = cost;
				best = cand;
			}
		}
		mark_box[nbox++] = best;
		draw_label(cr, mark_text[j], best.x, best.y);
	}

	/* Legend. */
	if (lg.n > 0 && p->legend == PLOT_LEGEND_BELOW) {
		legend_draw(cr, p, &lg, (f.x0 + f.x1 - lg.w) / 2,
		    y + h - lg.h, 0);
	} else if (lg.n > 0) {
		best_cost = INFINITY;
		memset(&best, 0, sizeof best);
		for (corner = PLOT_LEGEND_TOP_RIGHT; corner <= PLOT_LEGEND_BOTTOM_LEFT;
		    corner++) {
			if (p->legend != PLOT_LEGEND_BEST && (int)p->legend != corner)
				continue;
			cand.w = lg.w;
			cand.h = lg.h;
			cand.x = corner == PLOT_LEGEND_TOP_RIGHT ||
			    corner == PLOT_LEGEND_BOTTOM_RIGHT ? f.x1 - 4 - lg.w : f.x0 + 4;
			cand.y = corner == PLOT_LEGEND_TOP_RIGHT ||
			    corner == PLOT_LEGEND_TOP_LEFT ? f.y0 + 4 : f.y1 - 4 - lg.h;
			cost = cover_cost(p, &f, &cand, mark_box, nbox);
			if (cost < best_cost) {
				best_cost = cost;
				best = cand;
			}
		}
		legend_draw(cr, p, &lg, best.x, best.y, 1);
	}

	if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
		mrlg_error(cause, "drawing a panel: %s",
		    cairo_status_to_string(cairo_status(cr)));
		goto out;
	}
	status = 0;

out:
	if (mark_text != NULL) {
		for (j = 0; j < p->nmarks; j++) {
			if (mark_text[j] != NULL)
				g_object_unref(mark_text[j]);
		}
	}
	free(mark_text);
	free(mark_box);
	legend_clear(&lg);
	if (title != NULL)
		g_object_unref(title);
	if (xlabel != NULL)
		g_object_unref(xlabel);
	if (ylabel != NULL)
		g_object_unref(ylabel);
	cairo_restore(cr);
	return status;
}

/* ---- figures ---- */

struct plot_figure *
plot_figure_new(int rows, int cols, char **cause)
{
	struct plot_figure *f;
	int i;

	if (rows < 1 || cols < 1 || rows > 16 || cols > 16) {
		mrlg_error(cause, "a figure of %d × %d panels", rows, cols);
		return NULL;
	}
	if ((f = calloc(1, sizeof *f)) == NULL ||
	    (f->panels = calloc((size_t)(rows * cols), sizeof *f->panels)) == NULL) {
		free(f);
		mrlg_error(cause, "figure: out of memory");
		return NULL;
	}
	f->rows = rows;
	f->cols = cols;
	for (i = 0; i < rows * cols; i++) {
		if ((f->panels[i] = plot_panel_new()) == NULL) {
			plot_figure_free(f);
			mrlg_error(cause, "figure: out of memory");
			return NULL;
		}
	}
	return f;
}

void
plot_figure_free(struct plot_figure *f)
{
	int i;

	if (f == NULL)
		return;
	for (i = 0; i < f->rows * f->cols; i++)
		plot_panel_free(f->panels[i]);
	free(f->panels);
	free(f->title);
	free(f->caption);
	free(f);
}

struct plot_panel *
plot_figure_panel(struct plot_figure *f, int row, int col)
{
	if (row < 0 || col < 0 || row >= f->rows || col >= f->cols)
		return NULL;
	return f->panels[row * f->cols + col];
}

int
plot_figure_set_title(struct plot_figure *f, const char *markup, char **cause)
{
	return plot_set_markup(&f->title, markup, "figure title", cause);
}

int
plot_figure_set_caption(struct plot_figure *f, const char *markup, char **cause)
{
	return plot_set_markup(&f->caption, markup, "figure caption", cause);
}

int
plot_figure_draw(const struct plot_figure *f, cairo_t *cr, double x, double y,
    double w, double h, char **cause)
{
	const double hgap = 14, vgap = 10;
	PangoLayout *title = NULL, *caption = NULL;
	double th = 0, ch = 0, pw, ph, top;
	int r, c, status = -1;

	if (f->title != NULL && (title = text_layout(cr, f->title, TEXT_HEAD2 - 1,
	    1, w, TEXT_CENTRE, cause)) == NULL)
		goto out;
	if (f->caption != NULL && (caption = text_layout(cr, f->caption,
	    TEXT_LABEL, 0, w, TEXT_LEFT, cause)) == NULL)
		goto out;
	if (title != NULL)
		text_size(title, NULL, &th);
	if (caption != NULL)
		text_size(caption, NULL, &ch);
	top = y + (title != NULL ? th + 8 : 0);
	pw = (w - (f->cols - 1) * hgap) / f->cols;
	ph = (h - (top - y) - (caption != NULL ? ch + 8 : 0) -
	    (f->rows - 1) * vgap) / f->rows;
	if (pw < 60 || ph < 60) {
		mrlg_error(cause, "figure %.0f × %.0f pt is too small for %d × %d panels",
		    w, h, f->rows, f->cols);
		goto out;
	}
	cairo_save(cr);
	cairo_set_source_rgb(cr, 0, 0, 0);
	if (title != NULL)
		text_draw(cr, title, x + w / 2, y, 0.5, 0, 0);
	if (caption != NULL)
		text_draw(cr, caption, x, y + h - ch, 0, 0, 0);
	cairo_restore(cr);
	for (r = 0; r < f->rows; r++) {
		for (c = 0; c < f->cols; c++) {
			const struct plot_panel *p = f->panels[r * f->cols + c];

			if (p->nseries == 0 && p->nmarks == 0 && p->title == NULL &&
			    p->ax.label == NULL && p->ay.label == NULL)
				continue;	/* an unused cell of the grid */
			if (plot_panel_draw(p, cr,
			    x + c * (pw + hgap), top + r * (ph + vgap), pw, ph,
			    cause) != 0)
				goto out;
		}
	}
	status = 0;
out:
	if (title != NULL)
		g_object_unref(title);
	if (caption != NULL)
		g_object_unref(caption);
	return status;
}
