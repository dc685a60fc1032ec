/* plot.c - the plot module's objects: panels (their setters, series,
 * reference lines and marked points) and figures (a grid of panels with a
 * title and a caption).  The files that draw them are named in plot-int.h. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "plot-int.h"
#include "text.h"

/* Between the panels of a figure, and the smallest panel. */
#define FIGURE_HGAP		14.0
#define FIGURE_VGAP		10.0
#define FIGURE_TITLE_GAP	8.0	/* title to panels, panels to caption */
#define FIGURE_MIN_PANEL	60.0
#define FIGURE_MAX_GRID		16	/* most rows or columns */

/* The default look of reference lines and marked points. */
#define MARK_POINT_SIZE		9.0
#define MARK_POINT_WIDTH	1.4
#define MARK_LINE_GREY		0.3
#define MARK_LINE_WIDTH		1.0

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
	s.width = PLOT_LINE_WIDTH;
	return s;
}

/* ---- panels ---- */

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
	return text_markup_replace(&p->title, markup, "panel title", cause);
}

int
plot_panel_set_xlabel(struct plot_panel *p, const char *markup, char **cause)
{
	return text_markup_replace(&p->ax.label, markup, "x axis label", cause);
}

int
plot_panel_set_ylabel(struct plot_panel *p, const char *markup, char **cause)
{
	return text_markup_replace(&p->ay.label, markup, "y axis label", cause);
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
		ref.marker = PLOT_MARK_CIRCLE;	/* a large ring */
		ref.marker_size = MARK_POINT_SIZE;
		ref.width = MARK_POINT_WIDTH;
	} else {
		ref.rgb[0] = ref.rgb[1] = ref.rgb[2] = MARK_LINE_GREY;
		ref.dash = PLOT_DASHED;
		ref.width = MARK_LINE_WIDTH;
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

void
plot_panel_set_trace(struct plot_panel *p, struct plot_trace *t)
{
	p->trace = t;
}

void
plot_trace_clear(struct plot_trace *t)
{
	free(t->box);
	free(t->seg);
	memset(t, 0, sizeof *t);
}

/* ---- figures ---- */

struct plot_figure *
plot_figure_new(int rows, int cols, char **cause)
{
	struct plot_figure *f;
	int i;

	if (rows < 1 || cols < 1 || rows > FIGURE_MAX_GRID || cols > FIGURE_MAX_GRID) {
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

void
plot_figure_set_trace(struct plot_figure *f, struct plot_trace *t)
{
	int i;

	for (i = 0; i < f->rows * f->cols; i++)
		f->panels[i]->trace = t;
}

int
plot_figure_set_title(struct plot_figure *f, const char *markup, char **cause)
{
	return text_markup_replace(&f->title, markup, "figure title", cause);
}

int
plot_figure_set_caption(struct plot_figure *f, const char *markup, char **cause)
{
	return text_markup_replace(&f->caption, markup, "figure caption", cause);
}

int
plot_figure_finish(struct plot_figure **f, const char *markup, char **cause)
{
	if (plot_figure_set_caption(*f, markup, cause) == 0)
		return 0;
	plot_figure_free(*f);
	*f = NULL;
	return -1;
}

int
plot_figure_draw(const struct plot_figure *f, cairo_t *cr, double x, double y,
    double w, double h, char **cause)
{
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
	top = y + (title != NULL ? th + FIGURE_TITLE_GAP : 0);
	pw = (w - (f->cols - 1) * FIGURE_HGAP) / f->cols;
	ph = (h - (top - y) - (caption != NULL ? ch + FIGURE_TITLE_GAP : 0) -
	    (f->rows - 1) * FIGURE_VGAP) / f->rows;
	if (pw < FIGURE_MIN_PANEL || ph < FIGURE_MIN_PANEL) {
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
			    x + c * (pw + FIGURE_HGAP), top + r * (ph + FIGURE_VGAP), pw, ph,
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

