/* canvas.c - the cell grid behind the text plots: glyphs, styles and dots.
 *
 * Each cell keeps its glyph ready to copy, so reading the canvas costs
 * nothing; a dot cell also keeps its dot mask in a parallel array and its
 * glyph is re-encoded from the mask whenever a dot is added.  Nothing here
 * depends on the terminal or the locale. */
#include <config.h>

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "axis.h"
#include "canvas.h"
#include "error.h"

struct canvas {
	int			 w, h;
	enum canvas_mode	 mode;
	struct canvas_cell	*cells;	/* w * h, row by row */
	unsigned char		*dots;	/* w * h dot masks; 0 in text cells */
};

/* Bit of braille dot (column, row) within a cell: dots 1-2-3 down the left
 * column, 4-5-6 down the right, then 7 and 8 along the bottom row. */
static const unsigned char braille_bit[4][2] = {
	{ 0x01, 0x08 },
	{ 0x02, 0x10 },
	{ 0x04, 0x20 },
	{ 0x40, 0x80 },
};

/* Quadrant glyph for a mask with bits top-left 1, top-right 2, bottom-left 4,
 * bottom-right 8. */
static const char *const quadrant_glyph[16] = {
	" ", "\u2598", "\u259d", "\u2580", "\u2596", "\u258c", "\u259e", "\u259b",
	"\u2597", "\u259a", "\u2590", "\u259c", "\u2584", "\u2599", "\u259f", "\u2588",
};

static void
cell_set_ascii(struct canvas_cell *cell, char ch, int style)
{
	cell->glyph[0] = ch;
	cell->glyph[1] = '\0';
	cell->style = (unsigned char)style;
}

static int
clamp_style(int style)
{
	if (style < 0 || style >= CANVAS_STYLE_MAX)
		return CANVAS_STYLE_NORMAL;
	return style;
}

struct canvas_rect
canvas_clip(const struct canvas *c, const struct canvas_rect *clip)
{
	struct canvas_rect r = { 0, 0, c->w, c->h };
	long x1, y1;

	if (clip == NULL)
		return r;
	if (clip->w <= 0 || clip->h <= 0) {
		r.w = r.h = 0;
		return r;
	}
	r.x = clip->x > 0 ? clip->x : 0;
	r.y = clip->y > 0 ? clip->y : 0;
	x1 = (long)clip->x + clip->w;
	y1 = (long)clip->y + clip->h;
	if (x1 > c->w)
		x1 = c->w;
	if (y1 > c->h)
		y1 = c->h;
	r.w = x1 > r.x ? (int)(x1 - r.x) : 0;
	r.h = y1 > r.y ? (int)(y1 - r.y) : 0;
	return r;
}

static int
rect_has(const struct canvas_rect *r, int x, int y)
{
	return x >= r->x && y >= r->y && x - r->x < r->w && y - r->y < r->h;
}

static void
blank(struct canvas *c)
{
	size_t i, n = (size_t)c->w * (size_t)c->h;

	for (i = 0; i < n; i++)
		cell_set_ascii(&c->cells[i], ' ', CANVAS_STYLE_NORMAL);
	if (n != 0)
		memset(c->dots, 0, n);
}

/* Allocate cells and masks for w x h, at least one of each so that a 0 x 0
 * canvas still has valid pointers. */
static int
allocate(int w, int h, struct canvas_cell **cells, unsigned char **dots, char **cause)
{
	size_t n = (size_t)w * (size_t)h;

	if (n == 0)
		n = 1;
	*cells = calloc(n, sizeof **cells);
	*dots = calloc(n, 1);
	if (*cells == NULL || *dots == NULL) {
		free(*cells);
		free(*dots);
		return mrlg_error(cause, "canvas of %d x %d cells: out of memory", w, h);
	}
	return 0;
}

struct canvas *
canvas_new(int w, int h, enum canvas_mode mode, char **cause)
{
	struct canvas *c;

	if ((c = calloc(1, sizeof *c)) == NULL) {
		mrlg_error(cause, "canvas: out of memory");
		return NULL;
	}
	c->mode = mode;
	if (canvas_resize(c, w, h, cause) != 0) {
		free(c);
		return NULL;
	}
	return c;
}

void
canvas_free(struct canvas *c)
{
	if (c == NULL)
		return;
	free(c->cells);
	free(c->dots);
	free(c);
}

int
canvas_resize(struct canvas *c, int w, int h, char **cause)
{
	struct canvas_cell *cells;
	unsigned char *dots;

	if (w < 0)
		w = 0;
	if (h < 0)
		h = 0;
	if (w != 0 && h > INT_MAX / w)
		return mrlg_error(cause, "canvas of %d x %d cells: too big", w, h);
	if (allocate(w, h, &cells, &dots, cause) != 0)
		return -1;
	free(c->cells);
	free(c->dots);
	c->cells = cells;
	c->dots = dots;
	c->w = w;
	c->h = h;
	blank(c);
	return 0;
}

void
canvas_clear(struct canvas *c)
{
	blank(c);
}

void
canvas_clear_rect(struct canvas *c, const struct canvas_rect *r)
{
	struct canvas_rect k = canvas_clip(c, r);
	int x, y;
	size_t i;

	for (y = k.y; y < k.y + k.h; y++) {
		for (x = k.x; x < k.x + k.w; x++) {
			i = (size_t)y * c->w + x;
			cell_set_ascii(&c->cells[i], ' ', CANVAS_STYLE_NORMAL);
			c->dots[i] = 0;
		}
	}
}

void
canvas_set_mode(struct canvas *c, enum canvas_mode mode)
{
	c->mode = mode;
	blank(c);
}

int
canvas_width(const struct canvas *c)
{
	return c->w;
}

int
canvas_height(const struct canvas *c)
{
	return c->h;
}

enum canvas_mode
canvas_mode(const struct canvas *c)
{
	return c->mode;
}

void
canvas_dots_per_cell(const struct canvas *c, int *dx, int *dy)
{
	switch (c->mode) {
	case CANVAS_BRAILLE:
		*dx = 2;
		*dy = 4;
		break;
	case CANVAS_QUADRANT:
		*dx = 2;
		*dy = 2;
		break;
	case CANVAS_ASCII:
	default:
		*dx = 1;
		*dy = 1;
		break;
	}
}

const struct canvas_cell *
canvas_cell(const struct canvas *c, int x, int y)
{
	if (x < 0 || y < 0 || x >= c->w || y >= c->h)
		return NULL;
	return &c->cells[(size_t)y * c->w + x];
}

/* Decode one UTF-8 sequence at s: its length in bytes (at least 1 unless at
 * the NUL) and in *cp the code point, or -1 if the sequence is invalid. */
static int
utf8_next(const char *s, long *cp)
{
	const unsigned char *u = (const unsigned char *)s;
	int len, i;
	long v, min;

	if (u[0] < 0x80) {
		*cp = u[0];
		return u[0] == 0 ? 0 : 1;
	}
	if (u[0] >= 0xc2 && u[0] <= 0xdf) {
		len = 2, v = u[0] & 0x1f, min = 0x80;
	} else if (u[0] >= 0xe0 && u[0] <= 0xef) {
		len = 3, v = u[0] & 0x0f, min = 0x800;
	} else if (u[0] >= 0xf0 && u[0] <= 0xf4) {
		len = 4, v = u[0] & 0x07, min = 0x10000;
	} else {
		*cp = -1;
		return 1;
	}
	for (i = 1; i < len; i++) {
		if ((u[i] & 0xc0) != 0x80) {
			*cp = -1;
			return i;
		}
		v = (v << 6) | (u[i] & 0x3f);
	}
	if (v < min || v > 0x10ffff || (v >= 0xd800 && v <= 0xdfff))
		v = -1;
	*cp = v;
	return len;
}

/* Whether code point cp can go into a cell as it is. */
static int
printable(long cp)
{
	return cp >= 0x20 && cp != 0x7f && !(cp >= 0x80 && cp < 0xa0);
}

int
canvas_text_width(const char *s)
{
	int n = 0, len;
	long cp;

	while ((len = utf8_next(s, &cp)) > 0 && cp != '\n') {
		s += len;
		n++;
	}
	return n;
}

/* Make (x, y) a text cell holding the len bytes at s. */
static void
put_bytes(struct canvas *c, int x, int y, const char *s, int len, int style)
{
	size_t i = (size_t)y * c->w + x;
	struct canvas_cell *cell = &c->cells[i];

	memcpy(cell->glyph, s, len);
	cell->glyph[len] = '\0';
	cell->style = (unsigned char)clamp_style(style);
	c->dots[i] = 0;
}

int
canvas_text(struct canvas *c, const struct canvas_rect *clip, int x, int y,
    const char *s, int style)
{
	struct canvas_rect r = canvas_clip(c, clip);
	int n = 0, len;
	long cp;

	while ((len = utf8_next(s, &cp)) > 0 && cp != '\n') {
		if (x <= INT_MAX - n && rect_has(&r, x + n, y)) {
			if (!printable(cp) || (c->mode == CANVAS_ASCII && cp > 0x7f))
				put_bytes(c, x + n, y, "?", 1, style);
			else
				put_bytes(c, x + n, y, s, len, style);
		}
		s += len;
		n++;
	}
	return n;
}

void
canvas_glyph(struct canvas *c, int x, int y, const char *utf8, char ascii, int style)
{
	unsigned char a = (unsigned char)ascii;
	long cp;
	int len;

	if (x < 0 || y < 0 || x >= c->w || y >= c->h)
		return;
	if (utf8 != NULL && c->mode != CANVAS_ASCII) {
		len = utf8_next(utf8, &cp);
		if (len > 0 && printable(cp)) {
			put_bytes(c, x, y, utf8, len, style);
			return;
		}
	}
	if (a < 0x20 || a >= 0x7f)
		a = '?';
	put_bytes(c, x, y, (const char *)&a, 1, style);
}

/* Encode the dot mask of cell i as its glyph. */
static void
encode_dots(struct canvas *c, size_t i)
{
	struct canvas_cell *cell = &c->cells[i];
	unsigned m = c->dots[i];

	if (c->mode == CANVAS_BRAILLE) {
		/* U+2800 + m is E2 (A0 | m >> 6) (80 | m & 3F) in UTF-8. */
		cell->glyph[0] = (char)0xe2;
		cell->glyph[1] = (char)(0xa0 | (m >> 6));
		cell->glyph[2] = (char)(0x80 | (m & 0x3f));
		cell->glyph[3] = '\0';
	} else
		strcpy(cell->glyph, quadrant_glyph[m & 0x0f]);
}

/* Set a dot known to be inside the canvas and the clip. */
static void
dot_unchecked(struct canvas *c, int dx, int dy, int style, char ascii)
{
	int cx, cy;
	size_t i;

	switch (c->mode) {
	case CANVAS_BRAILLE:
		cx = dx >> 1, cy = dy >> 2;
		i = (size_t)cy * c->w + cx;
		c->dots[i] |= braille_bit[dy & 3][dx & 1];
		break;
	case CANVAS_QUADRANT:
		cx = dx >> 1, cy = dy >> 1;
		i = (size_t)cy * c->w + cx;
		c->dots[i] |= (unsigned char)(1u << ((dy & 1) * 2 + (dx & 1)));
		break;
	case CANVAS_ASCII:
	default:
		if ((unsigned char)ascii < 0x21 || (unsigned char)ascii >= 0x7f)
			ascii = '*';
		i = (size_t)dy * c->w + dx;
		cell_set_ascii(&c->cells[i], ascii, clamp_style(style));
		c->dots[i] = 1;
		return;
	}
	encode_dots(c, i);
	c->cells[i].style = (unsigned char)clamp_style(style);
}

/* The clip rectangle in dot coordinates: [x0, x1) x [y0, y1). */
struct dot_box {
	long	x0, y0, x1, y1;
};

static struct dot_box
dot_box(const struct canvas *c, const struct canvas_rect *clip)
{
	struct canvas_rect r = canvas_clip(c, clip);
	struct dot_box b;
	int px, py;

	canvas_dots_per_cell(c, &px, &py);
	b.x0 = (long)r.x * px;
	b.y0 = (long)r.y * py;
	b.x1 = b.x0 + (long)r.w * px;
	b.y1 = b.y0 + (long)r.h * py;
	return b;
}

static int
box_has(const struct dot_box *b, long x, long y)
{
	return x >= b->x0 && x < b->x1 && y >= b->y0 && y < b->y1;
}

/* Whether a point rounds to a dot inside the box. */
static int
box_has_f(const struct dot_box *b, double x, double y)
{
	return x >= (double)b->x0 - 0.49 && x <= (double)b->x1 - 0.51 &&
	    y >= (double)b->y0 - 0.49 && y <= (double)b->y1 - 0.51;
}

void
canvas_dot(struct canvas *c, const struct canvas_rect *clip, int dx, int dy,
    int style, char ascii)
{
	struct dot_box b = dot_box(c, clip);

	if (box_has(&b, dx, dy))
		dot_unchecked(c, dx, dy, style, ascii);
}

void
canvas_segment(struct canvas *c, const struct canvas_rect *clip, double x0,
    double y0, double x1, double y1, int style, char ascii)
{
	struct dot_box b = dot_box(c, clip);
	long ax, ay, bx, by, dx, dy, sx, sy, err, e2;

	if (b.x1 <= b.x0 || b.y1 <= b.y0)
		return;
	if (!isfinite(x0) || !isfinite(y0) || !isfinite(x1) || !isfinite(y1))
		return;
	if (!box_has_f(&b, x0, y0) || !box_has_f(&b, x1, y1)) {
		/* Cut to the dot box widened by just under half a dot, so
		 * every rounded point is a dot of the box. */
		if (!mrlg_axis_clip(&x0, &y0, &x1, &y1, (double)b.x0 - 0.49,
		    (double)b.y0 - 0.49, (double)b.x1 - 0.51, (double)b.y1 - 0.51))
			return;
	}
	ax = lround(x0), ay = lround(y0);
	bx = lround(x1), by = lround(y1);
	dx = labs(bx - ax), sx = ax < bx ? 1 : -1;
	dy = -labs(by - ay), sy = ay < by ? 1 : -1;
	err = dx + dy;
	for (;;) {
		if (box_has(&b, ax, ay))
			dot_unchecked(c, (int)ax, (int)ay, style, ascii);
		if (ax == bx && ay == by)
			break;
		e2 = 2 * err;
		if (e2 >= dy) {
			err += dy;
			ax += sx;
		}
		if (e2 <= dx) {
			err += dx;
			ay += sy;
		}
	}
}

void
canvas_line(struct canvas *c, const struct canvas_rect *clip, int x0, int y0,
    int x1, int y1, int style, char ascii)
{
	canvas_segment(c, clip, x0, y0, x1, y1, style, ascii);
}

int
canvas_dump_row(const struct canvas *c, int y, int trim, char *buf, size_t len)
{
	const struct canvas_cell *row;
	size_t need = 0, used = 0, glen;
	int x, end, full = (len == 0);

	if (y < 0 || y >= c->h) {
		if (len > 0)
			buf[0] = '\0';
		return -1;
	}
	row = &c->cells[(size_t)y * c->w];
	end = c->w;
	if (trim) {
		while (end > 0 && strcmp(row[end - 1].glyph, " ") == 0)
			end--;
	}
	for (x = 0; x < end; x++) {
		glen = strlen(row[x].glyph);
		if (!full && used + glen < len) {
			memcpy(buf + used, row[x].glyph, glen);
			used += glen;
		} else
			full = 1;
		need += glen;
	}
	if (len > 0)
		buf[used] = '\0';
	return need > INT_MAX ? INT_MAX : (int)need;
}

char *
canvas_dump(const struct canvas *c, char **cause)
{
	size_t cap = (size_t)c->w * (sizeof c->cells[0].glyph - 1) + 1, used = 0;
	char *out, *row;
	int y, n;

	if ((row = malloc(cap)) == NULL ||
	    (out = malloc(cap * (size_t)(c->h > 0 ? c->h : 1) + 1)) == NULL) {
		free(row);
		mrlg_error(cause, "canvas dump: out of memory");
		return NULL;
	}
	for (y = 0; y < c->h; y++) {
		n = canvas_dump_row(c, y, 1, row, cap);
		memcpy(out + used, row, n);
		used += n;
		out[used++] = '\n';
	}
	out[used] = '\0';
	free(row);
	return out;
}
