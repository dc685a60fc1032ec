/* textplot.h - line plots with axes, ticks and a legend, drawn on a canvas.
 *
 * A plot is described by a plain struct the caller fills in (designated
 * initializers, zero for every default) and drawn into a rectangle of a
 * canvas in whatever mode the canvas is in.  The layout, inside the
 * rectangle:
 *
 *	Fs kN  Strut force                      ━ prev  ━ Fs  ◆ design
 *	100 ┤⠉ ⠉ ⠉ ⠉ ⠉ ⠉ ⠉⢀⣉⣠⠭⠤⠭⠤⠭⠤⠭⠤⠭⣄◆⣀⠉ ⠉ ⠉ ⠉ ⠉ ⠉ ⠉ ⠉ ⠉ ⠉ ⠉ ⠉ ⠉Fmax
 *	    │        ⢀⣠⠴⠒⣋⣉⡤⠤⠤⠤⠒⠒⠒⠒⠒⠤⠤⠤⠤⣌⣉⣉⠒⠲⠤⣄⣀
 *	    │     ⣀⡤⣚⡭⠖⠚⠉⠁                ⠈⠉⠉⠓⠒⠮⠭⣑⣲⠤⣄⣀
 *	    │  ⢀⣤⡾⠓⠉                              ⠈⠉⠙⠚⠯⠷⣦⣤⣀⡀
 *	    │⣠⠴⠛⠁                                         ⠉⠙⠛⠲⠶⢤⣄⣀⡀
 *	  0 ┤⠁                                                    ⠉⠉⠓⠒
 *	    └┬──────┬──────┬──────┬──────┬──────┬──────┬──────┬──────┬
 *	     0      5      10     15     20     25     30     35  t ms
 *
 * The header row holds the y axis label, the title and, if it fits there,
 * the legend; otherwise the legend goes into the top-right corner of the
 * data area.  Ticks and their labels come from the engine's axis module
 * (axis.h), as the report's do: "nice" steps (1, 2 or 5 times a power of
 * ten), at least two ticks on an axis, the same digits and the same common
 * power of ten ("×10^3" after the axis label).  An axis fitted to the data
 * is widened to whole ticks, or to fifths of a tick when whole ticks would
 * waste more than a quarter of it.  Small rectangles
 * drop the legend, then the axes, then the header, and always draw the data;
 * nothing is ever written outside the rectangle.
 *
 * Draw order, later over earlier: limit lines, the series in array order,
 * the limit labels (at whichever end of their line hides less data), the
 * mark, the legend.  Where two series share a cell the later one gives the
 * cell its style (see canvas.h), so put a faint previous run before the
 * current one.
 *
 * Nothing here allocates, so drawing cannot fail. */
#ifndef MRLG_TEXTPLOT_H
#define MRLG_TEXTPLOT_H

#include <stddef.h>

#include "canvas.h"

/* One series: points joined by straight lines.  A NaN or infinity in x or y
 * ends a line; the next finite point starts a new one. */
struct textplot_series {
	const char	*name;		/* legend text; NULL or "" to leave it out */
	const double	*x;		/* n abscissae, borrowed */
	const double	*y;		/* n ordinates, borrowed */
	size_t		 n;
	int		 style;		/* 0: CANVAS_STYLE_SERIES + its index */
	char		 glyph;		/* ASCII mode glyph; 0: "*o+x#%" by index */
	int		 points_only;	/* dots at the points, no lines */
};

/* A dashed horizontal line across the data area, e.g. saturation Bs. */
struct textplot_limit {
	double		 y;		/* in y axis units */
	const char	*name;		/* label at its right end, or NULL */
	int		 style;		/* 0: CANVAS_STYLE_LIMIT */
};

struct textplot {
	const char	*title;		/* or NULL */
	const char	*xlabel;	/* with its unit, e.g. "t ms"; or NULL */
	const char	*ylabel;	/* e.g. "Fs kN"; or NULL */

	/* Axis ranges: used as given when min < max, otherwise fitted to the
	 * series, limits and mark (for y, only to points inside an x range
	 * given) and widened to whole ticks. */
	double		 xmin, xmax;
	double		 ymin, ymax;
	int		 yzero;		/* a fitted y range includes 0 */

	const struct textplot_series *series;	/* nseries, borrowed */
	size_t		 nseries;
	const struct textplot_limit *limits;	/* nlimits, borrowed */
	size_t		 nlimits;

	/* The marked point, e.g. the chosen design: one cell showing "◆"
	 * ('@' in ASCII mode) in CANVAS_STYLE_MARK. */
	int		 has_mark;
	double		 mark_x, mark_y;
	const char	*mark_name;	/* legend text, or NULL */

	int		 no_legend;
};

/* Where a drawn plot went: filled in by textplot_draw(). */
struct textplot_layout {
	struct canvas_rect area;	/* the cells the data is drawn in */
	double		 xmin, xmax;	/* the ranges drawn */
	double		 ymin, ymax;
	double		 xstep, ystep;	/* tick steps; 0 where no ticks */
	int		 dots_x, dots_y;	/* the area's size in dots */
};

/* Blank the cells of r on c and draw plot p there; if layout is not NULL,
 * store there where things went.  p and everything it points to are only
 * read, during the call. */
void textplot_draw(struct canvas *c, const struct canvas_rect *r,
    const struct textplot *p, struct textplot_layout *layout);

/* The canvas row (or column) of the cell where value y (or x) is drawn in a
 * layout from textplot_draw() on a canvas in mode m, or -1 if it lies
 * outside the data area. */
int textplot_row(const struct textplot_layout *l, enum canvas_mode m, double y);
int textplot_col(const struct textplot_layout *l, enum canvas_mode m, double x);

#endif
