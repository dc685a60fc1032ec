/* plot-int.h - what the files of the plot module share and no caller sees:
 * the panel's insides, the plot area and the layout numbers, named.
 *
 *	plot.c		panels and figures: new, free, setters, figure grid
 *	plot-ticks.c	a panel's axes: data extent, ticks, tick labels
 *	plot-draw.c	lines, markers, labels, and plot_panel_draw
 *	plot-place.c	where legends and annotations go: off the data
 *
 * All lengths are points. */
#ifndef MRLG_PLOT_INT_H
#define MRLG_PLOT_INT_H

#include <stddef.h>

#include <cairo.h>
#include <pango/pangocairo.h>

#include "axis.h"
#include "plot.h"

/* The panel's frame and grid. */
#define PLOT_TICK_LEN		4.0	/* outward tick length */
#define PLOT_FRAME_WIDTH	0.8
#define PLOT_GRID_WIDTH		0.4
#define PLOT_GRID_GREY		0.85
#define PLOT_TITLE_SIZE		9.5

/* The panel's layout, top to bottom and left to right. */
#define PLOT_TITLE_GAP		5.0	/* title to the top of the area */
#define PLOT_TOP_PAD		3.0	/* above the area when there is no title */
#define PLOT_EXPONENT_GAP	1.0	/* the "×10^e" line above the area */
#define PLOT_XTICK_GAP		1.5	/* tick end to an x tick label */
#define PLOT_XLABEL_GAP		2.0	/* tick end to the x axis label line */
#define PLOT_BELOW_GAP		6.0	/* x axis label to a legend below */
#define PLOT_YLABEL_GAP		4.0	/* rotated y label to the tick labels */
#define PLOT_YTICK_GAP		2.0	/* y tick label to its tick */
#define PLOT_YTICK_ROOM		3.0	/* room left of the y tick labels */
#define PLOT_RIGHT_PAD		8.0	/* right of the area */
#define PLOT_MIN_AREA		30.0	/* smallest area width or height */
#define PLOT_YTICK_SPACING	36.0	/* about one y tick per this much */
#define PLOT_XTICK_SPACING	45.0	/* about one x tick per this much */
#define PLOT_MAX_TARGET		10	/* most ticks asked of an axis */
#define PLOT_XTICK_SEP		6.0	/* least space between x tick labels */
#define PLOT_CLIP_MARGIN	4.0	/* polylines are cut this far outside */

/* A polyline drawn with its points thinned (plot-thin.c): a move, lines,
 * and a flush before the path is stroked or moved again.  No point left out
 * lies farther than PLOT_THIN_TOL from the line drawn. */
#define PLOT_THIN_TOL		0.01	/* pt */
struct plot_thin {
	cairo_t *cr;
	double ex, ey;		/* the last point kept */
	double px, py;		/* the point pending, not yet drawn */
	double d;		/* its distance from the kept point */
	double ux, uy;		/* the direction angles are measured from */
	double lo, hi;		/* the window of directions the line may take */
	int pending;
};
void plot_thin_move(struct plot_thin *t, cairo_t *cr, double x, double y);
void plot_thin_line(struct plot_thin *t, double x, double y);
void plot_thin_flush(struct plot_thin *t);

/* Legends and annotations. */
#define PLOT_LEGEND_SAMPLE	24.0	/* line sample of a legend row */
#define PLOT_LEGEND_TEXT_GAP	4.0	/* sample to text */
#define PLOT_LEGEND_COL_GAP	12.0	/* between entries of a legend below */
#define PLOT_LEGEND_PAD_X	5.0	/* inside the legend's box */
#define PLOT_LEGEND_PAD_Y	3.0
#define PLOT_LEGEND_INSET	4.0	/* legend box to the frame */
#define PLOT_LEGEND_WRAP	0.6	/* legend and annotation text wraps at this
					   fraction of the panel (area) width */
#define PLOT_LINE_LABEL_GAP	1.5	/* reference line to its label */
#define PLOT_LINE_LABEL_INSET	4.0	/* label to the frame, along the line */
#define PLOT_VLINE_LABEL_GAP	3.0	/* vertical line to its label */
#define PLOT_POINT_LABEL_GAP	2.0	/* marker edge to its label */
#define PLOT_MARKER_SIZE	5.0	/* default marker width */
#define PLOT_LINE_WIDTH		1.2	/* default line width */
#define PLOT_HIGHLIGHT		2.2	/* a highlighted line is this much wider */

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
	struct plot_trace	*trace;		/* or NULL; not owned */
};

struct plot_figure {
	int			 rows, cols;
	struct plot_panel	**panels;
	char			*title;
	char			*caption;
};

/* A box on the page. */
struct plot_box {
	double	x, y, w, h;
};

/* The plot area and the mapping from data to page. */
struct plot_frame {
	double			x0, y0, x1, y1;	/* area: left, top, right, bottom */
	struct mrlg_axis	tx, ty;
};

/* Legend rows of a panel, measured. */
struct plot_legend_rows {
	size_t		  n;
	PangoLayout	**text;		/* one per labelled series */
	size_t		 *series;	/* index of the series */
	double		  roww, rowh;	/* widest text, tallest row */
	double		  w, h;		/* the whole box */
	int		  cols;		/* BELOW: entries per row */
};

/* plot-ticks.c */

/* Finite data extent of p on axis 0 (x) or 1 (y); for y, only of points
 * inside a fixed x range. */
void plot_extent(const struct plot_panel *p, int axis, double *lo, double *hi);

/* Ticks of axis 0 (x) or 1 (y) of p over the data extent [dlo, dhi]. */
int plot_axis_ticks(const struct plot_panel *p, int axis, double dlo,
    double dhi, int target, struct mrlg_axis *t, char **cause);

/* Widest and tallest tick label of an axis, and the width of the last. */
void plot_ticks_measure(cairo_t *cr, const struct mrlg_axis *t, double *maxw,
    double *maxh, double *lastw);

/* Do the x tick labels fit side by side at scale pt per unit? */
int plot_xticks_fit(cairo_t *cr, const struct mrlg_axis *t, double scale);

/* Grid lines under the data; frame, ticks, tick labels and the common
 * "×10^e" over it. */
void plot_draw_grid(cairo_t *cr, const struct plot_frame *f);
int plot_draw_axes(cairo_t *cr, const struct plot_frame *f, double tickh,
    char **cause);

/* plot-draw.c */

double plot_frame_x(const struct plot_frame *f, double x);
double plot_frame_y(const struct plot_frame *f, double y);

/* Page position of point i of s; 0 if it is not drawable. */
int plot_series_point(const struct plot_frame *f, const struct plot_series *s,
    size_t i, double *px, double *py);

/* Drawn width of the line of style s. */
double plot_line_width(const struct plot_style *s);

/* Radius of the marker of style s. */
double plot_marker_radius(const struct plot_style *s);

void plot_set_line(cairo_t *cr, const struct plot_style *s);
void plot_draw_marker(cairo_t *cr, const struct plot_style *s, double x, double y);

/* A legend row's line and marker sample from (x, y), len long. */
void plot_draw_sample(cairo_t *cr, const struct plot_style *s, double x,
    double y, double len);

/* Text on a white backing so it stays readable over grid and lines. */
void plot_draw_label(cairo_t *cr, PangoLayout *l, double x, double y);

/* plot-place.c */

/* Measure the legend of p; for BELOW, in rows of width avail. */
int plot_legend_measure(cairo_t *cr, const struct plot_panel *p, int below,
    double avail, struct plot_legend_rows *lg, char **cause);
void plot_legend_clear(struct plot_legend_rows *lg);
void plot_legend_draw(cairo_t *cr, const struct plot_panel *p,
    const struct plot_legend_rows *lg, double x, double y, int boxed);

/* Where the boxed legend goes inside the area, in *b, avoiding the data and
 * the nbox boxes taken; 0 if no place inside is free of data (the caller
 * then puts it below). */
int plot_place_legend(const struct plot_panel *p, const struct plot_frame *f,
    const struct plot_legend_rows *lg, const struct plot_box *taken,
    size_t ntaken, struct plot_box *b);

/* Where the annotation (w × h) of mark m goes, in *b, avoiding the data and
 * the boxes taken. */
void plot_place_annotation(const struct plot_panel *p, const struct plot_frame *f,
    const struct plot_mark *m, double w, double h, const struct plot_box *taken,
    size_t ntaken, struct plot_box *b);

/* Box around the marker of a marked point, so labels keep off it. */
void plot_mark_box(const struct plot_mark *m, const struct plot_frame *f,
    struct plot_box *b);

/* Record what the panel drew into its trace, if it has one. */
void plot_trace_series(struct plot_trace *t, const struct plot_panel *p,
    const struct plot_frame *f);
void plot_trace_box(struct plot_trace *t, enum plot_trace_kind kind,
    const struct plot_box *b);

#endif
