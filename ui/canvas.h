/* canvas.h - a grid of character cells that text plots are drawn into.
 *
 * The canvas knows nothing about terminals: each cell holds one UTF-8 glyph
 * (always one column wide) and a small style index, and the TUI copies the
 * cells to the screen, mapping styles to colours or attributes.  Tests and
 * headless snapshots read the same cells back as text with canvas_dump().
 *
 * Besides text, cells can be drawn in "dot space", a finer grid whose
 * resolution depends on the mode:
 *	CANVAS_BRAILLE	2 x 4 dots per cell, U+2800 braille patterns
 *	CANVAS_QUADRANT	2 x 2 dots per cell, U+2596..U+259F quadrant blocks
 *	CANVAS_ASCII	1 x 1 dot per cell; the cell shows the caller's ASCII
 *			glyph, and every byte the canvas holds is below 128
 * Dot (0, 0) is the top-left dot of cell (0, 0); dot x grows to the right and
 * dot y grows downwards.  A cell that receives a dot takes the style of the
 * last dot drawn into it, so where two series share a cell the later one
 * gives the colour (the dots themselves merge).  Writing text into a cell
 * clears its dots; drawing a dot into a text cell replaces the text.
 *
 * Every drawing call clips: coordinates outside the canvas (or outside the
 * clip rectangle given) are ignored, never written. */
#ifndef MRLG_CANVAS_H
#define MRLG_CANVAS_H

#include <stddef.h>

enum canvas_mode {
	CANVAS_ASCII,		/* 7-bit only, for non-UTF-8 terminals and --ascii */
	CANVAS_QUADRANT,	/* block quadrants, 2 x 2 dots per cell */
	CANVAS_BRAILLE,		/* braille patterns, 2 x 4 dots per cell */
};

/* Style indices; the TUI maps each to a colour pair and attributes (the
 * comments say what each is for, not how it must look).  Series use
 * CANVAS_STYLE_SERIES + i; any style from 0 to CANVAS_STYLE_MAX - 1 is kept
 * as given, anything else is stored as CANVAS_STYLE_NORMAL. */
enum canvas_style {
	CANVAS_STYLE_NORMAL = 0,	/* plain text */
	CANVAS_STYLE_AXIS,		/* axis lines and tick marks */
	CANVAS_STYLE_LABEL,		/* tick labels and axis labels */
	CANVAS_STYLE_TITLE,		/* the title line (bold) */
	CANVAS_STYLE_FAINT,		/* a previous run kept for comparison (dim) */
	CANVAS_STYLE_LIMIT,		/* horizontal limit lines and their labels */
	CANVAS_STYLE_MARK,		/* the marked point, e.g. the chosen design */
	CANVAS_STYLE_SERIES,		/* first of the series colours */
	CANVAS_STYLE_MAX = 32
};

/* One cell: a NUL-terminated UTF-8 glyph, and its style.  The canvas takes
 * every code point to be one column wide (it has no wcwidth()), so text for it
 * should keep to narrow characters; everything it draws itself is. */
struct canvas_cell {
	char		glyph[7];
	unsigned char	style;
};

/* A rectangle of cells. */
struct canvas_rect {
	int	x, y;	/* top-left cell */
	int	w, h;	/* size in cells; empty if either is <= 0 */
};

struct canvas;

/* A blank canvas of w x h cells in the given mode; sizes below 0 count as 0.
 * Returns NULL (and sets *cause if cause is not NULL) when out of memory;
 * the caller frees the result with canvas_free(). */
struct canvas *canvas_new(int w, int h, enum canvas_mode mode, char **cause);

/* Free a canvas from canvas_new(); NULL is allowed. */
void canvas_free(struct canvas *c);

/* Change the size to w x h cells and blank every cell; 0 or -1 (with *cause)
 * when out of memory, in which case the canvas keeps its old size. */
int canvas_resize(struct canvas *c, int w, int h, char **cause);

/* Blank every cell: a space in CANVAS_STYLE_NORMAL, no dots. */
void canvas_clear(struct canvas *c);

/* Blank the cells of r that lie on the canvas. */
void canvas_clear_rect(struct canvas *c, const struct canvas_rect *r);

/* Change the mode; blanks the canvas, since dots do not carry over. */
void canvas_set_mode(struct canvas *c, enum canvas_mode mode);

/* The size in cells and the mode. */
int canvas_width(const struct canvas *c);
int canvas_height(const struct canvas *c);
enum canvas_mode canvas_mode(const struct canvas *c);

/* Dots per cell across (*dx) and down (*dy) in the current mode. */
void canvas_dots_per_cell(const struct canvas *c, int *dx, int *dy);

/* The part of r (the whole canvas if r is NULL) that lies on the canvas;
 * empty (w = h = 0) if none does. */
struct canvas_rect canvas_clip(const struct canvas *c, const struct canvas_rect *r);

/* The cell at column x, row y, owned by the canvas and valid until the next
 * resize or free; NULL outside the canvas. */
const struct canvas_cell *canvas_cell(const struct canvas *c, int x, int y);

/* Write UTF-8 text from cell (x, y) rightwards, one code point per cell,
 * stopping at a newline and writing only cells inside clip (NULL for the
 * whole canvas).  Invalid UTF-8, control characters and, in ASCII mode,
 * anything above 127 become '?'.  Returns the number of cells the text needs,
 * written or not. */
int canvas_text(struct canvas *c, const struct canvas_rect *clip, int x, int y,
    const char *s, int style);

/* Put one glyph into cell (x, y): the first code point of utf8 (borrowed) in
 * the UTF-8 modes, or ascii in ASCII mode and whenever utf8 is NULL or does
 * not start with a printable character; an unprintable ascii becomes '?'. */
void canvas_glyph(struct canvas *c, int x, int y, const char *utf8, char ascii, int style);

/* Number of cells text occupies: its code points up to a newline or NUL. */
int canvas_text_width(const char *s);

/* Set dot (dx, dy), clipped to the cells of clip (NULL for the whole
 * canvas); in ASCII mode the cell shows ascii. */
void canvas_dot(struct canvas *c, const struct canvas_rect *clip, int dx, int dy,
    int style, char ascii);

/* Draw a line of dots from (x0, y0) to (x1, y1), both ends included
 * (Bresenham), clipped like canvas_dot().  Any int coordinates are safe. */
void canvas_line(struct canvas *c, const struct canvas_rect *clip, int x0, int y0,
    int x1, int y1, int style, char ascii);

/* Like canvas_line() with coordinates in dots as doubles, each rounded to the
 * nearest dot after clipping, so that points far off the canvas keep the
 * right slope; a segment with a non-finite coordinate draws nothing. */
void canvas_segment(struct canvas *c, const struct canvas_rect *clip, double x0,
    double y0, double x1, double y1, int style, char ascii);

/* Row y as text, without a newline, into buf of len bytes (always
 * NUL-terminated if len > 0).  With trim, trailing spaces are dropped.
 * Returns the length the whole row needs, excluding the NUL, or -1 if y is
 * outside the canvas. */
int canvas_dump_row(const struct canvas *c, int y, int trim, char *buf, size_t len);

/* The whole canvas as text, one line per row, each ending in '\n', trailing
 * spaces trimmed.  Returns a heap string the caller frees, or NULL (and sets
 * *cause) when out of memory. */
char *canvas_dump(const struct canvas *c, char **cause);

#endif
