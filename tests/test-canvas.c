/* test-canvas.c - the text plots: dot mapping, lines, clipping, ticks,
 * limit lines, legends, tiny canvases, ASCII purity and speed. */
#include <config.h>

#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "axis.h"
#include "canvas.h"
#include "check.h"
#include "textplot.h"

#define ROW_MAX 2048

/* The braille dot mask of a cell, or -1 if it is not a braille glyph. */
static int
braille_mask(const struct canvas *c, int x, int y)
{
	const struct canvas_cell *cell = canvas_cell(c, x, y);
	const unsigned char *g;

	if (cell == NULL)
		return -1;
	g = (const unsigned char *)cell->glyph;
	if (g[0] == 0xe2 && (g[1] & 0xfc) == 0xa0 && (g[2] & 0xc0) == 0x80 && g[3] == 0)
		return ((g[1] & 0x03) << 6) | (g[2] & 0x3f);
	if (strcmp(cell->glyph, " ") == 0)
		return 0;
	return -1;
}

/* Whether braille dot (dx, dy) is set. */
static int
dot_at(const struct canvas *c, int dx, int dy)
{
	static const int bit[4][2] = { { 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 },
	    { 0x40, 0x80 } };
	int m = braille_mask(c, dx / 2, dy / 4);

	return m > 0 && (m & bit[dy % 4][dx % 2]) != 0;
}

/* Print a dump as TAP comments, then free it. */
static void
show(const char *what, char *dump)
{
	char *line;

	printf("# %s:\n", what);
	for (line = strtok(dump, "\n"); line != NULL; line = strtok(NULL, "\n"))
		printf("#   %s\n", line);
	free(dump);
}

static const char *
row_text(const struct canvas *c, int y)
{
	static char buf[ROW_MAX];

	canvas_dump_row(c, y, 0, buf, sizeof buf);
	return buf;
}

/* Whether any cell outside r is anything but a plain blank. */
static int
touched_outside(const struct canvas *c, const struct canvas_rect *r)
{
	const struct canvas_cell *cell;
	int x, y;

	for (y = 0; y < canvas_height(c); y++) {
		for (x = 0; x < canvas_width(c); x++) {
			if (x >= r->x && x < r->x + r->w && y >= r->y && y < r->y + r->h)
				continue;
			cell = canvas_cell(c, x, y);
			if (strcmp(cell->glyph, " ") != 0 || cell->style != 0)
				return 1;
		}
	}
	return 0;
}

static void
test_braille_dots(void)
{
	struct canvas *c = canvas_new(1, 1, CANVAS_BRAILLE, NULL);
	int i, ok = 1;

	canvas_dot(c, NULL, 0, 0, CANVAS_STYLE_SERIES, '*');
	check_true(strcmp(canvas_cell(c, 0, 0)->glyph, "\u2801") == 0,
	    "top-left dot is U+2801");
	canvas_clear(c);
	canvas_dot(c, NULL, 1, 3, CANVAS_STYLE_SERIES, '*');
	check_true(strcmp(canvas_cell(c, 0, 0)->glyph, "\u2880") == 0,
	    "bottom-right dot is U+2880");
	canvas_clear(c);
	canvas_dot(c, NULL, 0, 3, 0, '*');
	canvas_dot(c, NULL, 1, 0, 0, '*');
	check_true(strcmp(canvas_cell(c, 0, 0)->glyph, "\u2848") == 0,
	    "bottom-left and top-right dots merge into U+2848");
	for (i = 0; i < 8; i++)
		canvas_dot(c, NULL, i % 2, i / 2, 0, '*');
	check_true(strcmp(canvas_cell(c, 0, 0)->glyph, "\u28ff") == 0,
	    "all eight dots give U+28FF");
	canvas_free(c);

	c = canvas_new(3, 2, CANVAS_BRAILLE, NULL);
	for (i = 0; i < 24; i++) {
		canvas_clear(c);
		canvas_dot(c, NULL, i % 6, i / 6 + 4 * (i % 2), 0, '*');
		ok &= dot_at(c, i % 6, i / 6 + 4 * (i % 2));
	}
	check_true(ok, "each dot of a 3 x 2 canvas reads back where it was put");
	canvas_free(c);

	c = canvas_new(1, 1, CANVAS_QUADRANT, NULL);
	canvas_dot(c, NULL, 0, 0, 0, '*');
	check_true(strcmp(canvas_cell(c, 0, 0)->glyph, "\u2598") == 0,
	    "quadrant top-left is U+2598");
	canvas_dot(c, NULL, 1, 1, 0, '*');
	check_true(strcmp(canvas_cell(c, 0, 0)->glyph, "\u259a") == 0,
	    "quadrant top-left and bottom-right is U+259A");
	canvas_free(c);
}

/* A single point at the corners of a plot lands on the corner dots. */
static void
test_plot_corners(void)
{
	struct canvas *c = canvas_new(40, 12, CANVAS_BRAILLE, NULL);
	struct canvas_rect all = { 0, 0, 40, 12 };
	double x0[] = { 0.0 }, y0[] = { 1.0 }, x1[] = { 1.0 }, y1[] = { 0.0 };
	struct textplot_series s = { .x = x0, .y = y0, .n = 1 };
	struct textplot p = { .xmin = 0, .xmax = 1, .ymin = 0, .ymax = 1,
	    .series = &s, .nseries = 1 };
	struct textplot_layout l;
	const struct canvas_rect *a = &l.area;

	textplot_draw(c, &all, &p, &l);
	check_true(a->w > 0 && a->h > 0, "a 40 x 12 plot has a data area");
	check_true(braille_mask(c, a->x, a->y) == 0x01,
	    "point (xmin, ymax) is the top-left dot of the data area (U+2801)");
	s.x = x1;
	s.y = y1;
	textplot_draw(c, &all, &p, &l);
	check_true(braille_mask(c, a->x + a->w - 1, a->y + a->h - 1) == 0x80,
	    "point (xmax, ymin) is the bottom-right dot of the data area (U+2880)");
	check_true(braille_mask(c, a->x, a->y) == 0, "redrawing blanks the old point");
	canvas_free(c);
}

/* Dot columns lo..hi of a canvas each have a set dot, and the dots of each
 * column touch those of the next (8-connected). */
static int
continuous(const struct canvas *c, int x0, int x1, int y0, int y1)
{
	int x, y, lo, hi, plo = -1, phi = -1;

	for (x = x0; x <= x1; x++) {
		lo = INT_MAX;
		hi = -1;
		for (y = y0; y <= y1; y++) {
			if (dot_at(c, x, y)) {
				if (y < lo)
					lo = y;
				hi = y;
			}
		}
		if (hi < 0)
			return 0;
		if (phi >= 0 && (lo > phi + 1 || hi < plo - 1))
			return 0;
		plo = lo;
		phi = hi;
	}
	return 1;
}

static void
test_diagonal(void)
{
	struct canvas *c = canvas_new(30, 10, CANVAS_BRAILLE, NULL);
	struct canvas_rect all = { 0, 0, 30, 10 };
	double x[] = { 0.0, 1.0 }, y[] = { 0.0, 1.0 };
	struct textplot_series s = { .x = x, .y = y, .n = 2 };
	struct textplot p = { .xmin = 0, .xmax = 1, .ymin = 0, .ymax = 1,
	    .series = &s, .nseries = 1 };
	struct textplot_layout l;
	int dx0, dx1, dy0, dy1, ok;

	canvas_line(c, NULL, 0, 0, 59, 39, 0, '*');
	check_true(continuous(c, 0, 59, 0, 39), "a canvas diagonal is continuous");
	check_true(dot_at(c, 0, 0) && dot_at(c, 59, 39), "and includes both ends");
	canvas_clear(c);
	canvas_line(c, NULL, 0, 39, 59, 0, 0, '*');
	check_true(continuous(c, 0, 59, 0, 39), "the other diagonal is continuous");
	canvas_clear(c);
	canvas_line(c, NULL, 3, 0, 5, 39, 0, '*');
	ok = 1;
	for (dy0 = 0; dy0 < 40; dy0++)
		ok &= dot_at(c, 3, dy0) || dot_at(c, 4, dy0) || dot_at(c, 5, dy0);
	check_true(ok, "a steep line has a dot on every dot row");

	textplot_draw(c, &all, &p, &l);
	dx0 = l.area.x * 2;
	dx1 = dx0 + l.dots_x - 1;
	dy0 = l.area.y * 4;
	dy1 = dy0 + l.dots_y - 1;
	check_true(continuous(c, dx0, dx1, dy0, dy1),
	    "a plotted diagonal covers every dot column of the area, continuously");
	check_true(dot_at(c, dx0, dy1) && dot_at(c, dx1, dy0),
	    "and runs from the bottom-left to the top-right dot");
	canvas_free(c);
}

/* Cells of rows [y0, y1) holding braille dots. */
static int
braille_cells(const struct canvas *c, int y0, int y1)
{
	int x, y, n = 0;

	for (y = y0; y < y1; y++) {
		for (x = 0; x < canvas_width(c); x++)
			n += braille_mask(c, x, y) > 0;
	}
	return n;
}

/* The step a text plot asks for: at most maxn ticks over [lo, hi]; 0 for
 * an empty or non-finite range. */
static double
nice_step(double lo, double hi, int maxn)
{
	return hi > lo ? mrlg_axis_nice((hi - lo) / (maxn - 1), 1) : 0;
}

/* The ticks of step over [lo, hi] as the axis module counts them, the
 * first cap of them into t. */
static int
ticks(double lo, double hi, double step, double *t, int cap)
{
	struct mrlg_axis a;
	int i;

	if (mrlg_axis_fit(lo, hi, 2, MRLG_AXIS_FIX_LO | MRLG_AXIS_FIX_HI, step,
	    &a, NULL) != 0)
		return 0;
	for (i = 0; i < a.count && i < cap; i++)
		t[i] = mrlg_axis_value(&a, i);
	return a.count;
}

static void
test_ticks(void)
{
	double t[16];
	char buf[32];
	int n;

	check_abs(nice_step(0, 10, 6), 2, 1e-12, "step for 0..10, 6 ticks");
	check_abs(nice_step(0, 1, 5), 0.5, 1e-12, "step for 0..1, 5 ticks");
	check_abs(nice_step(0, 100, 11), 10, 1e-12, "step for 0..100, 11 ticks");
	check_abs(nice_step(-3.7, 12.2, 5), 5, 1e-12, "step for -3.7..12.2, 5 ticks");
	check_abs(nice_step(0, 0.003, 4), 0.001, 1e-15, "step for 0..0.003, 4 ticks");
	check_abs(nice_step(0, 2500, 3), 2000, 1e-9, "step for 0..2500, 3 ticks");
	check_abs(nice_step(1, 1, 5), 0, 0, "no step for an empty range");
	check_abs(nice_step(0, NAN, 5), 0, 0, "no step for a NaN range");

	n = ticks(-3.7, 12.2, 5, t, 16);
	check_true(n == 3 && t[0] == 0 && t[1] == 5 && t[2] == 10,
	    "ticks of 5 in -3.7..12.2 are 0 5 10");
	n = ticks(0, 1, 0.1, t, 16);
	check_true(n == 11, "0..1 in steps of 0.1 has 11 ticks, both ends included");
	n = ticks(0, 1, 0.1, t, 4);
	check_true(n == 11, "the count is returned even when cap is smaller");

	mrlg_axis_format(0.30000000000000004, 0.1, 0, MRLG_AXIS_ASCII, buf, sizeof buf);
	check_true(strcmp(buf, "0.3") == 0, "label 0.3 at step 0.1");
	mrlg_axis_format(-0.0, 1, 0, MRLG_AXIS_ASCII, buf, sizeof buf);
	check_true(strcmp(buf, "0") == 0, "label -0 reads 0");
	mrlg_axis_format(-1e-17, 0.2, 0, MRLG_AXIS_ASCII, buf, sizeof buf);
	check_true(strcmp(buf, "0.0") == 0, "label of a rounding error near 0 reads 0.0");
	mrlg_axis_format(200, 50, 0, MRLG_AXIS_ASCII, buf, sizeof buf);
	check_true(strcmp(buf, "200") == 0, "label 200 at step 50");
	mrlg_axis_format(1.5, 0.5, 0, MRLG_AXIS_ASCII, buf, sizeof buf);
	check_true(strcmp(buf, "1.5") == 0, "label 1.5 at step 0.5");
	mrlg_axis_format(0.0025, 0.0005, 0, MRLG_AXIS_ASCII, buf, sizeof buf);
	check_true(strcmp(buf, "0.0025") == 0, "label 0.0025 at step 0.0005");
}

/* The TUI's axes, as the issue found them: an x axis label that pushed
 * Figure 8's last tick labels (15, 16) off, and a 5-row ASCII Fs(t) with
 * a "0" tick only. */
static void
test_axis_labels(void)
{
	struct canvas *c = canvas_new(78, 40, CANVAS_BRAILLE, NULL);
	struct canvas_rect all = { 0, 0, 78, 40 };
	double x[13], y[13], t[3] = { 0, 150, 300 }, f[3] = { 1, 14.6, 0.5 };
	struct textplot_series s = { .x = x, .y = y, .n = 13 };
	struct textplot p = { .title = "Fig 8", .xlabel = "wraps", .ylabel = "Bs T",
	    .series = &s, .nseries = 1 };
	struct textplot_series fs = { .x = t, .y = f, .n = 3 };
	struct textplot q = { .title = "Fs(t)", .xlabel = "t ms", .ylabel = "Fs kN",
	    .series = &fs, .nseries = 1, .yzero = 1 };
	struct textplot_layout l;
	const char *row;
	int i, ticks = 0, r;

	for (i = 0; i < 13; i++) {
		x[i] = 4 + i;
		y[i] = 0.85 + 0.05 * i;
	}
	textplot_draw(c, &all, &p, &l);
	row = row_text(c, l.area.y + l.area.h + 1);
	check_true(strstr(row, "16") != NULL && strstr(row, "14") != NULL &&
	    strstr(row, "wraps") != NULL,
	    "wraps 4..16: the last tick labels 14 and 16 and the axis label all shown");

	canvas_resize(c, 46, 8, NULL);
	canvas_set_mode(c, CANVAS_ASCII);
	all = (struct canvas_rect){ 0, 0, 46, 8 };
	textplot_draw(c, &all, &q, &l);
	for (r = l.area.y; r < l.area.y + l.area.h; r++)
		ticks += strchr(row_text(c, r), '+') != NULL;
	check_true(l.area.h == 5 && ticks >= 2,
	    "a 5-row ASCII Fs(t) of 0..14.6 kN has two or more labelled y ticks");
	canvas_free(c);
}

/* Fitted axes widen to whole ticks, and the labels show in the dump. */
static void
test_fitted_axes(void)
{
	struct canvas *c = canvas_new(60, 20, CANVAS_BRAILLE, NULL);
	struct canvas_rect all = { 0, 0, 60, 20 };
	double x[] = { 0.3, 5.0, 9.7 }, y[] = { 12.0, 187.0, 40.0 };
	struct textplot_series s = { .x = x, .y = y, .n = 3 };
	struct textplot p = { .title = "force", .xlabel = "t ms", .ylabel = "Fs kN",
	    .series = &s, .nseries = 1 };
	struct textplot_layout l;
	char *dump;

	textplot_draw(c, &all, &p, &l);
	check_abs(l.xmin, 0, 1e-12, "x fitted to 0.3..9.7 starts at 0");
	check_abs(l.xmax, 10, 1e-12, "and ends at 10");
	check_abs(l.ymin, 0, 1e-12, "y fitted to 12..187 starts at 0");
	check_abs(l.ymax, 200, 1e-12, "and ends at 200");
	dump = canvas_dump(c, NULL);
	check_true(strstr(dump, "200 \u2524") != NULL, "the top y tick reads 200 at a tick mark");
	check_true(strstr(dump, "Fs kN") != NULL && strstr(dump, "t ms") != NULL,
	    "both axis labels are in the dump");
	check_true(strstr(dump, "\u2514") != NULL, "the axes meet in a corner");
	show("fitted plot, 60 x 20 braille", dump);

	/* Widening -2..150 to whole steps of 100 would waste half the axis. */
	y[0] = -2.0;
	y[1] = 150.0;
	canvas_resize(c, 64, 10, NULL);
	all = (struct canvas_rect){ 0, 0, 64, 10 };
	textplot_draw(c, &all, &p, &l);
	check_true(l.ymin <= -2.0 && l.ymax >= 150.0, "a fitted axis covers the data");
	check_true(l.ymax - l.ymin <= 1.25 * 152.0,
	    "and wastes no more than a fifth of itself on a short axis");
	dump = canvas_dump(c, NULL);
	check_true(strstr(dump, "100 \u2524") != NULL && strstr(dump, "  0 \u2524") != NULL,
	    "the ticks inside it are still labelled");
	show("-2..150, 64 x 10 braille", dump);
	canvas_free(c);
}

static void
test_limit_line(void)
{
	struct canvas *c = canvas_new(50, 24, CANVAS_ASCII, NULL);
	struct canvas_rect all = { 0, 0, 50, 24 };
	struct textplot_limit lim = { .y = 2.0, .name = "Bs 1.3 T" };
	struct textplot p = { .xmin = 0, .xmax = 1, .ymin = 0, .ymax = 4,
	    .limits = &lim, .nlimits = 1 };
	struct textplot_layout l;
	const struct canvas_cell *cell;
	int row, y, others = 0, dashes = 0, x;

	textplot_draw(c, &all, &p, &l);
	/* 24 rows: a header, 21 data rows, the axis and its labels; y = 2 is
	 * halfway down 21 rows, on data row 10, canvas row 11. */
	check_true(l.area.y == 1 && l.area.h == 21, "24 rows leave 21 data rows from row 1");
	row = textplot_row(&l, CANVAS_ASCII, 2.0);
	check_true(row == 11, "limit y = 2 of 0..4 maps to canvas row 11");
	for (x = l.area.x; x < l.area.x + l.area.w; x++) {
		cell = canvas_cell(c, x, row);
		if (strcmp(cell->glyph, "-") == 0 && cell->style == CANVAS_STYLE_LIMIT)
			dashes++;
	}
	check_true(dashes >= l.area.w / 2 - 6, "row 11 is dashed in the limit style");
	check_true(strstr(row_text(c, row), "- - -") != NULL, "the dashes have gaps");
	check_true(strstr(row_text(c, row), "Bs 1.3 T") != NULL, "the label is on the line");
	for (y = l.area.y; y < l.area.y + l.area.h; y++)
		others += y != row && strstr(row_text(c, y), "- -") != NULL;
	check_true(others == 0, "no other data row has dashes");

	canvas_set_mode(c, CANVAS_BRAILLE);
	textplot_draw(c, &all, &p, &l);
	row = textplot_row(&l, CANVAS_BRAILLE, 2.0);
	check_true(row == 11, "in braille the limit is on row 11 too");
	check_true(braille_mask(c, l.area.x, row) > 0 &&
	    canvas_cell(c, l.area.x, row)->style == CANVAS_STYLE_LIMIT,
	    "and its first cell holds braille dots in the limit style");
	canvas_free(c);
}

static void
test_nan_gap(void)
{
	struct canvas *c = canvas_new(40, 10, CANVAS_ASCII, NULL);
	struct canvas_rect all = { 0, 0, 40, 10 };
	double x[11], y[11];
	struct textplot_series s = { .x = x, .y = y, .n = 11, .glyph = 'o' };
	struct textplot p = { .xmin = 0, .xmax = 10, .ymin = 0, .ymax = 2,
	    .series = &s, .nseries = 1 };
	struct textplot_layout l;
	int i, row, c4, c6, gap = 1, ends;

	for (i = 0; i < 11; i++) {
		x[i] = i;
		y[i] = 1.0;
	}
	y[5] = NAN;
	textplot_draw(c, &all, &p, &l);
	row = textplot_row(&l, CANVAS_ASCII, 1.0);
	c4 = textplot_col(&l, CANVAS_ASCII, 4.0);
	c6 = textplot_col(&l, CANVAS_ASCII, 6.0);
	ends = strcmp(canvas_cell(c, c4, row)->glyph, "o") == 0 &&
	    strcmp(canvas_cell(c, c6, row)->glyph, "o") == 0;
	check_true(ends, "the points either side of the NaN are drawn");
	for (i = c4 + 1; i < c6; i++)
		gap &= strcmp(canvas_cell(c, i, row)->glyph, " ") == 0;
	check_true(c6 - c4 > 2 && gap, "nothing is drawn between them");
	x[7] = INFINITY;
	textplot_draw(c, &all, &p, &l);
	check_true(strcmp(canvas_cell(c, textplot_col(&l, CANVAS_ASCII, 6.5), row)->glyph,
	    " ") == 0, "an infinity breaks the line too");
	x[7] = 7;
	y[5] = 1.0;
	textplot_draw(c, &all, &p, &l);
	gap = 1;
	for (i = c4 + 1; i < c6; i++)
		gap &= strcmp(canvas_cell(c, i, row)->glyph, "o") == 0;
	check_true(gap, "without the NaN the line is whole");
	canvas_free(c);
}

/* Points far outside the ranges, and wild coordinates, stay inside. */
static void
test_clipping(void)
{
	static const enum canvas_mode modes[] = { CANVAS_ASCII, CANVAS_QUADRANT, CANVAS_BRAILLE };
	struct canvas *c = canvas_new(40, 20, CANVAS_BRAILLE, NULL);
	struct canvas_rect r = { 10, 5, 20, 10 };
	double x[] = { -1e300, 0.5, 0.5, 2.0, 0.5, 1e308, -1e308, 0.2, INFINITY, 0.4 };
	double y[] = { 0.5, 1e300, 0.5, 2.0, -5.0, 1e308, -1e308, 0.2, 0.3, -INFINITY };
	struct textplot_series s = { .name = "wild", .x = x, .y = y, .n = 10 };
	struct textplot_limit lim[] = { { .y = 1e300 }, { .y = -3 }, { .y = NAN } };
	struct textplot p = { .title = "a title far too long for the rectangle it is in",
	    .xmin = 0, .xmax = 1, .ymin = 0, .ymax = 1, .series = &s, .nseries = 1,
	    .limits = lim, .nlimits = 3, .has_mark = 1, .mark_x = 7, .mark_y = -2 };
	struct textplot_layout l;
	size_t m;
	int outside = 0, top = 0, i;

	for (m = 0; m < sizeof modes / sizeof modes[0]; m++) {
		canvas_set_mode(c, modes[m]);
		textplot_draw(c, &r, &p, &l);
		outside |= touched_outside(c, &r);
		if (modes[m] == CANVAS_BRAILLE) {
			for (i = l.area.x; i < l.area.x + l.area.w; i++)
				top |= braille_mask(c, i, l.area.y) > 0;
		}
	}
	check_true(!outside, "a plot with wild points writes nothing outside its rectangle");
	check_true(top, "a segment to a point above the range reaches the top row");

	canvas_set_mode(c, CANVAS_BRAILLE);
	canvas_line(c, &r, INT_MIN, INT_MIN, INT_MAX, INT_MAX, 1, '*');
	canvas_line(c, &r, INT_MAX, INT_MIN, INT_MIN, INT_MAX, 1, '*');
	canvas_line(c, &r, -5, 50, 500, 50, 1, '*');
	canvas_segment(c, &r, -1e300, 1e300, 1e300, -1e300, 1, '*');
	canvas_segment(c, &r, NAN, 0, 10, 10, 1, '*');
	canvas_dot(c, &r, -1, -1, 1, '*');
	canvas_dot(c, &r, INT_MAX, INT_MIN, 1, '*');
	canvas_dot(c, NULL, 80, 80, 1, '*');
	canvas_text(c, &r, -3, 7, "clipped text", 1);
	canvas_text(c, &r, INT_MAX - 2, 7, "clipped text", 1);
	canvas_text(c, NULL, 35, 19, "runs off the edge", 1);
	canvas_glyph(c, -1, 0, "x", 'x', 1);
	canvas_glyph(c, 40, 0, "x", 'x', 1);
	canvas_clear_rect(c, &(struct canvas_rect){ 35, 19, 5, 1 });
	check_true(!touched_outside(c, &r),
	    "lines, dots and text at extreme coordinates stay in the clip");
	check_true(canvas_cell(c, -1, 0) == NULL && canvas_cell(c, 40, 0) == NULL &&
	    canvas_cell(c, 0, 20) == NULL, "cells outside the canvas are NULL");
	canvas_free(c);
}

/* The data area of a plot in a small rectangle of every size. */
static void
test_tiny(void)
{
	static const enum canvas_mode modes[] = { CANVAS_ASCII, CANVAS_QUADRANT, CANVAS_BRAILLE };
	double x[] = { 0, 1, 2, 3 }, y[] = { 0, 3, 1, 2 };
	struct textplot_series s[] = {
		{ .name = "prev", .x = x, .y = y, .n = 4, .style = CANVAS_STYLE_FAINT },
		{ .name = "Fs", .x = y, .y = x, .n = 4 },
	};
	struct textplot_limit lim = { .y = 2.5, .name = "limit" };
	struct textplot p = { .title = "tiny", .xlabel = "t ms", .ylabel = "Fs kN",
	    .series = s, .nseries = 2, .limits = &lim, .nlimits = 1,
	    .has_mark = 1, .mark_x = 1, .mark_y = 1, .mark_name = "design" };
	struct textplot_layout l;
	struct canvas *c;
	struct canvas_rect r;
	int w, h, lines_ok = 1, outside = 0, drew = 0, ok;
	size_t m;
	char *dump;

	c = canvas_new(20, 6, CANVAS_BRAILLE, NULL);
	r = (struct canvas_rect){ 0, 0, 20, 6 };
	textplot_draw(c, &r, &p, &l);
	dump = canvas_dump(c, NULL);
	check_true(l.area.w > 0 && l.area.h > 0, "a 20 x 6 plot still has a data area");
	check_true(strstr(dump, "tiny") != NULL, "and its title");
	show("20 x 6 braille", dump);
	canvas_free(c);

	c = canvas_new(1, 1, CANVAS_BRAILLE, NULL);
	r = (struct canvas_rect){ 0, 0, 1, 1 };
	textplot_draw(c, &r, &p, &l);
	check_true(strcmp(canvas_cell(c, 0, 0)->glyph, " ") != 0,
	    "a 1 x 1 plot still draws its one cell");
	canvas_free(c);

	c = canvas_new(0, 0, CANVAS_BRAILLE, NULL);
	textplot_draw(c, NULL, &p, &l);
	dump = canvas_dump(c, NULL);
	check_true(dump != NULL && *dump == '\0', "a 0 x 0 canvas dumps as nothing");
	free(dump);
	canvas_free(c);

	/* Every size up to 26 x 9, each mode, at an offset in a larger canvas. */
	c = canvas_new(30, 12, CANVAS_BRAILLE, NULL);
	for (m = 0; m < sizeof modes / sizeof modes[0]; m++) {
		canvas_set_mode(c, modes[m]);
		for (w = -1; w <= 26; w++) {
			for (h = -1; h <= 9; h++) {
				r = (struct canvas_rect){ 2, 1, w, h };
				canvas_clear(c);
				textplot_draw(c, &r, &p, &l);
				outside |= touched_outside(c, &r);
				ok = l.area.x >= 2 && l.area.y >= 1 &&
				    l.area.x + l.area.w <= 2 + (w > 0 ? w : 0) &&
				    l.area.y + l.area.h <= 1 + (h > 0 ? h : 0);
				lines_ok &= ok || l.area.w <= 0 || l.area.h <= 0;
				drew |= w > 0 && h > 0 && l.area.w > 0;
			}
		}
	}
	check_true(!outside, "plots of every size from -1 x -1 to 26 x 9 stay in their rectangle");
	check_true(lines_ok && drew, "and their data areas lie inside it");
	r = (struct canvas_rect){ 25, 8, 40, 40 };
	canvas_clear(c);
	textplot_draw(c, &r, &p, &l);
	check_true(l.area.x + l.area.w <= 30 && l.area.y + l.area.h <= 12,
	    "a rectangle hanging off the canvas is cut to it");
	canvas_free(c);
}

static void
test_big(void)
{
	struct canvas *c = canvas_new(200, 60, CANVAS_BRAILLE, NULL);
	double x[] = { 0, 50, 100 }, y[] = { 0, 1, 0 };
	struct textplot_series s = { .name = "Fs", .x = x, .y = y, .n = 3 };
	struct textplot p = { .title = "big", .xlabel = "N", .ylabel = "B T",
	    .series = &s, .nseries = 1 };
	struct textplot_layout l;
	char *dump, *q;
	int lines = 0;

	textplot_draw(c, NULL, &p, &l);
	check_true(l.area.w >= 190 && l.area.h == 57, "a 200 x 60 plot has a 57-row data area");
	check_true(l.ystep > 0 && l.xstep > 0, "with ticks on both axes");
	dump = canvas_dump(c, NULL);
	for (q = dump; *q != '\0'; q++)
		lines += *q == '\n';
	check_true(lines == 60, "the dump has one line per row");
	check_true(canvas_resize(c, 3, 2, NULL) == 0 && canvas_width(c) == 3 &&
	    canvas_height(c) == 2 && strcmp(canvas_cell(c, 2, 1)->glyph, " ") == 0,
	    "resizing gives a blank canvas of the new size");
	free(dump);
	canvas_free(c);
}

static void
test_legend_and_styles(void)
{
	struct canvas *c = canvas_new(80, 16, CANVAS_BRAILLE, NULL);
	struct canvas_rect all = { 0, 0, 80, 16 };
	double x[] = { 0, 1 }, y1[] = { 0, 1 }, y2[] = { 1, 0 };
	struct textplot_series s[] = {
		{ .name = "Fs prev", .x = x, .y = y1, .n = 2, .style = CANVAS_STYLE_FAINT },
		{ .name = "Fs", .x = x, .y = y2, .n = 2 },
	};
	struct textplot p = { .title = "Strut force", .xmin = 0, .xmax = 1, .ymin = 0,
	    .ymax = 1, .series = s, .nseries = 2, .has_mark = 1, .mark_x = 0.25,
	    .mark_y = 0.75, .mark_name = "design" };
	struct textplot_layout l;
	int row, col, mask, mcol, mrow;
	char *dump;

	textplot_draw(c, &all, &p, &l);
	dump = canvas_dump(c, NULL);
	check_true(strstr(dump, "\u2501 Fs prev") != NULL && strstr(dump, "\u2501 Fs ") != NULL,
	    "the legend names both series");
	check_true(strstr(dump, "\u25c6 design") != NULL, "and the marked point");
	check_true(strstr(row_text(c, 0), "design") != NULL, "it fits in the header row");
	free(dump);

	/* The lines cross in the middle: the shared cell takes the later style. */
	row = textplot_row(&l, CANVAS_BRAILLE, 0.5);
	col = textplot_col(&l, CANVAS_BRAILLE, 0.5);
	mask = braille_mask(c, col, row);
	check_true(mask > 0 && canvas_cell(c, col, row)->style == CANVAS_STYLE_SERIES + 1,
	    "where two series share a cell, the later series' style wins");
	check_true(canvas_cell(c, l.area.x, l.area.y + l.area.h - 1)->style == CANVAS_STYLE_FAINT,
	    "a cell only the faint series reaches keeps the faint style");
	mcol = textplot_col(&l, CANVAS_BRAILLE, 0.25);
	mrow = textplot_row(&l, CANVAS_BRAILLE, 0.75);
	check_true(strcmp(canvas_cell(c, mcol, mrow)->glyph, "\u25c6") == 0 &&
	    canvas_cell(c, mcol, mrow)->style == CANVAS_STYLE_MARK,
	    "the marked point is a diamond in the mark style");

	/* Too narrow for the header: the legend moves into the data area. */
	canvas_resize(c, 36, 12, NULL);
	all = (struct canvas_rect){ 0, 0, 36, 12 };
	textplot_draw(c, &all, &p, &l);
	dump = canvas_dump(c, NULL);
	check_true(strstr(dump, "Fs prev") != NULL && strstr(dump, "design") != NULL,
	    "in a narrow plot the legend is still in the dump");
	check_true(strstr(row_text(c, 0), "design") == NULL &&
	    strstr(row_text(c, l.area.y), "Fs prev") != NULL,
	    "stacked at the top of the data area");
	free(dump);
	canvas_free(c);
}

static void
test_ascii(void)
{
	struct canvas *c = canvas_new(60, 20, CANVAS_ASCII, NULL);
	struct canvas_rect all = { 0, 0, 60, 20 };
	double x[50], y[50], y2[50];
	struct textplot_series s[] = {
		{ .name = "\u03c4y prev", .x = x, .y = y2, .n = 50, .style = CANVAS_STYLE_FAINT,
		  .glyph = '.' },
		{ .name = "\u03c4y", .x = x, .y = y, .n = 50 },
	};
	struct textplot_limit lim = { .y = 1.3, .name = "Bs = 1.3 T" };
	struct textplot p = { .title = "B \u2014 \u03c4 \xff", .xlabel = "N", .ylabel = "B T",
	    .series = s, .nseries = 2, .limits = &lim, .nlimits = 1, .has_mark = 1,
	    .mark_x = 20, .mark_y = 0.9, .mark_name = "design" };
	const unsigned char *u;
	int i, high = 0;
	char *dump;

	for (i = 0; i < 50; i++) {
		x[i] = i;
		y[i] = 1.5 * (1 - exp(-i / 15.0));
		y2[i] = 0.9 * y[i];
	}
	textplot_draw(c, &all, &p, NULL);
	dump = canvas_dump(c, NULL);
	for (u = (const unsigned char *)dump; *u != '\0'; u++)
		high |= *u >= 0x80;
	check_true(!high, "ASCII mode output is all bytes below 128, even from UTF-8 labels");
	check_true(strchr(dump, 'o') && strchr(dump, '.') && strchr(dump, '@') &&
	    strchr(dump, '|') && strstr(dump, "-+-"), "with series glyphs, mark and axes");
	check_true(strstr(dump, "Bs = 1.3 T") != NULL && strstr(dump, "o ?y") != NULL,
	    "and a readable legend and limit label");
	show("60 x 20 ASCII", dump);
	canvas_free(c);
}

static void
test_text(void)
{
	struct canvas *c = canvas_new(8, 2, CANVAS_BRAILLE, NULL);
	char buf[8];
	int n;

	n = canvas_text(c, NULL, 0, 0, "\u03c4_y \xff\x01kPa", CANVAS_STYLE_LABEL);
	check_true(n == 9, "text needs one cell per code point");
	check_true(strcmp(row_text(c, 0), "\u03c4_y ??kP") == 0,
	    "UTF-8 kept, bad bytes and controls become '?', cut at the edge");
	check_true(canvas_text_width("\u03c4_y\nmore") == 3, "width stops at a newline");
	n = canvas_dump_row(c, 0, 1, buf, sizeof buf);
	check_true(n == 9 && strcmp(buf, "\u03c4_y ??") == 0,
	    "a short buffer gets whole glyphs and the full length is returned");
	check_true(canvas_dump_row(c, 2, 1, buf, sizeof buf) == -1, "no row 2");
	canvas_free(c);
}

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* Two 2000-point plots into 80 x 24, the TUI's everyday frame. */
static void
test_speed(void)
{
	static double t[2000], f[2000], f0[2000], d[2000];
	struct canvas *c = canvas_new(80, 24, CANVAS_BRAILLE, NULL);
	struct canvas_rect top = { 0, 0, 80, 12 }, bottom = { 0, 12, 80, 12 };
	struct textplot_series ts[] = {
		{ .name = "prev", .x = t, .y = f0, .n = 2000, .style = CANVAS_STYLE_FAINT },
		{ .name = "Fs", .x = t, .y = f, .n = 2000 },
	};
	struct textplot_series ds[] = { { .name = "Fs", .x = d, .y = f, .n = 2000 } };
	struct textplot_limit lim = { .y = 150, .name = "limit" };
	struct textplot pt = { .title = "Strut force", .xlabel = "t ms", .ylabel = "Fs kN",
	    .series = ts, .nseries = 2, .limits = &lim, .nlimits = 1 };
	struct textplot pd = { .title = "Force-stroke", .xlabel = "s mm", .ylabel = "Fs kN",
	    .series = ds, .nseries = 1, .has_mark = 1, .mark_x = 100, .mark_y = 100 };
	double start, per;
	char *dump;
	int i, reps = 500;

	for (i = 0; i < 2000; i++) {
		t[i] = 0.1 * i;
		f[i] = 180 * sin(t[i] / 40) * exp(-t[i] / 150) + 5 * sin(t[i]);
		f0[i] = 0.9 * f[i];
		d[i] = 250 * (1 - exp(-t[i] / 50));
	}
	start = now();
	for (i = 0; i < reps; i++) {
		textplot_draw(c, &top, &pt, NULL);
		textplot_draw(c, &bottom, &pd, NULL);
	}
	per = (now() - start) / reps;
	dump = canvas_dump(c, NULL);
	check_true(dump != NULL && strstr(dump, "Strut force") != NULL &&
	    strstr(dump, "Force-stroke") != NULL && strstr(dump, "limit") != NULL &&
	    braille_cells(c, 0, 12) > 40 && braille_cells(c, 12, 24) > 40,
	    "two 2000-point plots into 80 x 24 braille: both titles, the limit, "
	    "over 40 cells of data each (the time only reported)");
	free(dump);
	printf("# %.1f us per frame (%d frames)\n", per * 1e6, reps);
	canvas_free(c);
}

int
main(void)
{
	test_braille_dots();
	test_plot_corners();
	test_diagonal();
	test_ticks();
	test_fitted_axes();
	test_axis_labels();
	test_limit_line();
	test_nan_gap();
	test_clipping();
	test_tiny();
	test_big();
	test_legend_and_styles();
	test_ascii();
	test_text();
	test_speed();
	return check_done();
}
