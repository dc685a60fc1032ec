/* plot.h - line charts on cairo for the report's figures: panels with
 * linear axes, "nice" 1-2-5 ticks, polylines, markers, limit lines, marked
 * points and a legend; figures that lay panels out in a grid.
 *
 * No physics here: series are arrays of doubles, labels are Pango markup
 * ("τ<sub>y</sub> / kPa").  A non-finite x or y ends a line; the next finite
 * point starts a new one.  Drawing goes to any cairo context whose user
 * units are points, so the caller owns the PDF or PNG surface (page.h has
 * helpers that open them).  Every object copies what it is given: the caller
 * keeps its arrays and strings. */
#ifndef MRLG_PLOT_H
#define MRLG_PLOT_H

#include <stddef.h>

#include <cairo.h>

/* Dash patterns; PLOT_DASH_NONE draws no line (markers only). */
enum plot_dash {
	PLOT_SOLID,
	PLOT_DASHED,
	PLOT_DOTTED,
	PLOT_DASHDOT,
	PLOT_LONGDASH,
	PLOT_DASH_NONE
};

enum plot_marker {
	PLOT_MARK_NONE,
	PLOT_MARK_CIRCLE,
	PLOT_MARK_SQUARE,
	PLOT_MARK_TRIANGLE,
	PLOT_MARK_DIAMOND,
	PLOT_MARK_CROSS,
	PLOT_MARK_PLUS,
	PLOT_MARK_STAR
};

/* Where a panel puts its legend.  PLOT_LEGEND_BEST picks a place inside the
 * frame that covers no data and no annotation, or, when there is none, puts
 * it under the x axis as PLOT_LEGEND_BELOW does.  A corner covers the least
 * data it can there. */
enum plot_legend {
	PLOT_LEGEND_BEST,
	PLOT_LEGEND_TOP_RIGHT,
	PLOT_LEGEND_TOP_LEFT,
	PLOT_LEGEND_BOTTOM_RIGHT,
	PLOT_LEGEND_BOTTOM_LEFT,
	PLOT_LEGEND_BELOW,
	PLOT_LEGEND_NONE
};

/* How a line or marker looks.  A zeroed struct is a black 1.2 pt solid line;
 * PLOT_STYLE_INIT says the same. */
struct plot_style {
	double rgb[3];		/* colour, 0..1 each */
	double width;		/* line width, pt; 0 = 1.2 pt */
	enum plot_dash dash;
	enum plot_marker marker;
	double marker_size;	/* marker width, pt; 0 = 5 pt */
	int marker_filled;	/* filled (else open, white inside) */
	size_t marker_every;	/* a marker on every n-th point; 0 = every point */
	int highlight;		/* drawn 2.2 times as thick, on top of the rest */
};
#define PLOT_STYLE_INIT { { 0, 0, 0 }, 0, PLOT_SOLID, PLOT_MARK_NONE, 0, 0, 0, 0 }

/* The i-th style of the report's palette: colours that stay apart for
 * colour-blind readers, each with its own dash pattern so the series can be
 * told apart in black-and-white print too.  Cycles after 8.  No markers. */
struct plot_style plot_style_auto(size_t i);

/* One chart: axes, series, reference lines and points, legend. */
struct plot_panel;

/* An empty panel, auto ranges, legend PLOT_LEGEND_BEST.  NULL if out of memory. */
struct plot_panel *plot_panel_new(void);

/* Free a panel made by plot_panel_new (NULL is fine).  Not for a panel that
 * belongs to a figure. */
void plot_panel_free(struct plot_panel *p);

/* Title above the frame, e.g. "(a) Magnetic flux density"; NULL clears. */
int plot_panel_set_title(struct plot_panel *p, const char *markup, char **cause);

/* Axis labels, e.g. "<i>F</i><sub>s</sub> / kN"; NULL clears. */
int plot_panel_set_xlabel(struct plot_panel *p, const char *markup, char **cause);
int plot_panel_set_ylabel(struct plot_panel *p, const char *markup, char **cause);

/* Fix an axis range; NAN for an end leaves it automatic (so (0, NAN)
 * starts the axis at zero).  -1 if lo >= hi with both given. */
int plot_panel_set_xrange(struct plot_panel *p, double lo, double hi, char **cause);
int plot_panel_set_yrange(struct plot_panel *p, double lo, double hi, char **cause);

/* Force a tick spacing on an axis (0 = automatic), e.g. 2 for wrap numbers. */
void plot_panel_set_xstep(struct plot_panel *p, double step);
void plot_panel_set_ystep(struct plot_panel *p, double step);

void plot_panel_set_legend(struct plot_panel *p, enum plot_legend where);

/* Add a series of n points (x[i], y[i]); the arrays are copied.  style NULL
 * takes plot_style_auto(number of series so far).  label NULL keeps it out
 * of the legend. */
int plot_panel_add_series(struct plot_panel *p, const double *x,
    const double *y, size_t n, const struct plot_style *style,
    const char *label, char **cause);

/* A horizontal line across the panel at y, with label (may be NULL) written
 * on it at the right end, e.g. "B<sub>s</sub> limit 1.3 T".  style NULL is a
 * grey dashed line.  The axis range always includes y. */
int plot_panel_add_hline(struct plot_panel *p, double y,
    const struct plot_style *style, const char *label, char **cause);

/* A vertical line at x, label near its top. */
int plot_panel_add_vline(struct plot_panel *p, double x,
    const struct plot_style *style, const char *label, char **cause);

/* A marked point at (x, y) with an annotation, e.g. "chosen design".  style
 * NULL is a large black ring with a centre dot. */
int plot_panel_add_point(struct plot_panel *p, double x, double y,
    const struct plot_style *style, const char *label, char **cause);

/* Contour lines of a field on the grid x[0, nx) × y[0, ny) (both
 * ascending; z[j nx + i] is the value at (x[i], y[j]), NAN where there is
 * none: cells touching it get no line) at each of levels[0, nlevels), by
 * marching squares: level l is one series in style plot_style_auto(l),
 * named labels[l] (labels may be NULL). */
int plot_panel_add_contour(struct plot_panel *p, const double *x, size_t nx, const double *y,
    size_t ny, const double *z, const double *levels, size_t nlevels,
    const char *const *labels, char **cause);

/* Draw the panel (title, labels and all) inside the box (x, y, w, h), pt.
 * -1 with *cause if the box is too small for the axes or cairo fails. */
int plot_panel_draw(const struct plot_panel *p, cairo_t *cr, double x,
    double y, double w, double h, char **cause);

/* A grid of panels with an optional title and caption. */
struct plot_figure;

/* A figure of rows × cols empty panels.  NULL with *cause on bad sizes. */
struct plot_figure *plot_figure_new(int rows, int cols, char **cause);

/* Free the figure and its panels (NULL is fine). */
void plot_figure_free(struct plot_figure *f);

/* The panel at row, col (row-major from the top left), owned by the figure;
 * NULL if out of range. */
struct plot_panel *plot_figure_panel(struct plot_figure *f, int row, int col);

/* Bold title above the grid and a wrapped caption below ("Figure 7: ...");
 * NULL clears. */
int plot_figure_set_title(struct plot_figure *f, const char *markup, char **cause);
int plot_figure_set_caption(struct plot_figure *f, const char *markup, char **cause);
/* The last step of a figure builder: sets *f's caption, and on failure frees
 * *f and sets it NULL, so that a failed builder leaves nothing to free. */
int plot_figure_finish(struct plot_figure **f, const char *markup, char **cause);

/* Draw title, panels and caption inside the box (x, y, w, h), pt.  A panel
 * left untouched (no series, marks, title or labels) stays blank. */
int plot_figure_draw(const struct plot_figure *f, cairo_t *cr, double x,
    double y, double w, double h, char **cause);

/* What panels drew, for tests that check a figure by its geometry: the
 * page boxes of legends, annotations and markers, and every line segment
 * of the series as drawn (cut to the plot area), in points.  Zero it before
 * use; plot_trace_clear frees what it holds. */
enum plot_trace_kind {
	PLOT_TRACE_LEGEND,
	PLOT_TRACE_ANNOTATION,
	PLOT_TRACE_MARKER	/* a series' or a marked point's marker */
};

struct plot_trace_box {
	enum plot_trace_kind	kind;
	int			panel;	/* panels drawn before this one */
	double			x, y, w, h;
};

struct plot_trace_segment {
	int	panel;
	double	x0, y0, x1, y1;
};

struct plot_trace {
	struct plot_trace_box		*box;
	size_t				 nbox;
	struct plot_trace_segment	*seg;
	size_t				 nseg;
	int				 panels;	/* panels drawn */
	int				 nomem;		/* something was not recorded */
};

/* Free what t holds and zero it. */
void plot_trace_clear(struct plot_trace *t);

/* Record what p (or every panel of f) draws into t from now on; NULL stops.
 * t is not owned and must outlive the drawing. */
void plot_panel_set_trace(struct plot_panel *p, struct plot_trace *t);
void plot_figure_set_trace(struct plot_figure *f, struct plot_trace *t);

#endif
