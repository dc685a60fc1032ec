/* axis.h - the axes of every plot mrlg draws: "nice" 1-2-5 tick steps, the
 * ticks of a range, their labels, and clipping a segment to a box.
 *
 * One module for both front ends, so the PDF's cairo charts (render/plot.c)
 * and the TUI's text plots (ui/textplot.c) label the same axis alike: the
 * same steps, the same digits, the same common power of ten.  No drawing,
 * no curses, no cairo: numbers in, numbers and text out.  Nothing here
 * allocates. */
#ifndef MRLG_AXIS_H
#define MRLG_AXIS_H

#include <stddef.h>

/* The ticks of one axis: count ticks at first, first + step, ... */
struct mrlg_axis {
	double	lo, hi;		/* the axis range */
	double	first, step;
	int	count;
	int	exponent;	/* labels show value / 10^exponent; 0 = plain */
	int	decimals;	/* digits after the decimal point in labels */
};

/* Flags for mrlg_axis_fit. */
#define MRLG_AXIS_FIX_LO	0x1	/* keep lo as the axis start */
#define MRLG_AXIS_FIX_HI	0x2	/* keep hi as the axis end */
#define MRLG_AXIS_AT_MOST	0x4	/* target is the most ticks over [lo, hi]
					   (a text plot's cells), not about */
#define MRLG_AXIS_SNUG		0x8	/* round free ends out to a fifth of a step
					   (a quarter of a 2) when whole steps would
					   waste more than a quarter of the axis */
#define MRLG_AXIS_NO_EXPONENT	0x10	/* exponent always 0 */

/* Flags for mrlg_axis_label. */
#define MRLG_AXIS_ASCII		0x1	/* "-" for minus, not U+2212 */

/* The 1, 2 or 5 × 10^k for a raw step: the nearest on a log scale, or with
 * at_least the smallest not below raw.  0 if raw is not finite and > 0. */
double mrlg_axis_nice(double raw, int at_least);

/* Ticks over [lo, hi] (either order) at a 1, 2 or 5 × 10^k spacing: about
 * target of them (at most target with MRLG_AXIS_AT_MOST).  Ends not fixed
 * are rounded out to a tick (or a fifth of one, MRLG_AXIS_SNUG), so that at
 * least two ticks fall inside the axis.  step > 0 forces the spacing.  A
 * zero-width range is widened around its value.  -1 with *cause if lo or hi
 * is not finite or step is too small for the range. */
int mrlg_axis_fit(double lo, double hi, int target, int flags, double step,
    struct mrlg_axis *t, char **cause);

/* Value of tick i (rounded so 0.1 × 3 is 0.3 and 0 is never -0). */
double mrlg_axis_value(const struct mrlg_axis *t, int i);

/* Label of tick i into buf (size len): value / 10^exponent with the axis's
 * decimals, "." as the point whatever the locale, U+2212 for minus (or "-"
 * with MRLG_AXIS_ASCII), never "-0".  Returns the length, as snprintf. */
int mrlg_axis_label(const struct mrlg_axis *t, int i, int flags, char *buf,
    size_t len);

/* Label value v of an axis of this step and exponent, as mrlg_axis_label. */
int mrlg_axis_format(double v, double step, int exponent, int flags, char *buf,
    size_t len);

/* Cut the segment (x0, y0)-(x1, y1) to the closed box [xl, xr] × [yt, yb]
 * (Cohen-Sutherland: each cut puts one coordinate exactly on an edge and
 * interpolates the other from the far end, which keeps precision when the
 * point cut was astronomically far away).  0 if nothing is left. */
int mrlg_axis_clip(double *x0, double *y0, double *x1, double *y1, double xl,
    double yt, double xr, double yb);

#endif
