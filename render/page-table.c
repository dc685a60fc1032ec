/* page-table.c - aligned tables of markup cells for the report's pages:
 * columns share the width by their natural widths, cells wrap if they
 * must, and a long table continues below a "(continued)" caption with its
 * header repeated (page-table.h). */
#include <config.h>

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "page-table.h"

#define TABLE_PADX	6.0	/* cell padding left and right, pt */
#define TABLE_PADY	2.5	/* cell padding above and below */

struct page_table {
	size_t		  ncols, nrows, cap;
	char		**header;	/* ncols */
	enum text_align	 *align;	/* ncols */
	char		**cells;	/* nrows × ncols, row-major */
	char		 *caption;
};

struct page_table *
page_table_new(size_t ncols, char **cause)
{
	struct page_table *t;

	if (ncols < 1 || ncols > TABLE_MAXCOLS) {
		mrlg_error(cause, "a table of %zu columns", ncols);
		return NULL;
	}
	if ((t = calloc(1, sizeof *t)) == NULL ||
	    (t->header = calloc(ncols, sizeof *t->header)) == NULL ||
	    (t->align = calloc(ncols, sizeof *t->align)) == NULL) {
		if (t != NULL)
			free(t->header);
		free(t);
		mrlg_error(cause, "table: out of memory");
		return NULL;
	}
	t->ncols = ncols;
	return t;
}

void
page_table_free(struct page_table *t)
{
	size_t i;

	if (t == NULL)
		return;
	for (i = 0; i < t->ncols; i++)
		free(t->header[i]);
	for (i = 0; i < t->nrows * t->ncols; i++)
		free(t->cells[i]);
	free(t->header);
	free(t->align);
	free(t->cells);
	free(t->caption);
	free(t);
}

/* A checked copy of markup ("" for NULL) in *out. */
static int
page_copy_markup(const char *markup, const char *what, char **out, char **cause)
{
	*out = NULL;
	if (markup == NULL)
		markup = "";
	if (text_markup_check(markup, what, cause) != 0)
		return -1;
	if ((*out = strdup(markup)) == NULL)
		return mrlg_error(cause, "%s: out of memory", what);
	return 0;
}

int
page_table_set_column(struct page_table *t, size_t col, const char *header,
    enum text_align align, char **cause)
{
	char *copy;

	if (col >= t->ncols)
		return mrlg_error(cause, "table column %zu of %zu", col, t->ncols);
	if (page_copy_markup(header, "table header", &copy, cause) != 0)
		return -1;
	free(t->header[col]);
	t->header[col] = copy;
	t->align[col] = align;
	return 0;
}

int
page_table_set_caption(struct page_table *t, const char *markup, char **cause)
{
	return text_markup_replace(&t->caption, markup, "table caption", cause);
}

int
page_table_add_row(struct page_table *t, const char *const *cells, char **cause)
{
	char **grown;
	size_t i, cap, base;

	if (t->nrows == t->cap) {
		cap = t->cap ? 2 * t->cap : 16;
		grown = realloc(t->cells, cap * t->ncols * sizeof *t->cells);
		if (grown == NULL)
			return mrlg_error(cause, "table: out of memory");
		t->cells = grown;
		t->cap = cap;
	}
	base = t->nrows * t->ncols;
	for (i = 0; i < t->ncols; i++) {
		if (page_copy_markup(cells[i], "table cell", &t->cells[base + i],
		    cause) != 0) {
			while (i-- > 0)
				free(t->cells[base + i]);
			return -1;
		}
	}
	t->nrows++;
	return 0;
}

int
page_table_add(struct page_table *t, char **cause, ...)
{
	const char *cells[TABLE_MAXCOLS];
	va_list ap;
	size_t i;

	va_start(ap, cause);
	for (i = 0; i < t->ncols; i++)
		cells[i] = va_arg(ap, const char *);
	va_end(ap);
	return page_table_add_row(t, cells, cause);
}

size_t
page_table_rows(const struct page_table *t)
{
	return t->nrows;
}

/* Natural (unwrapped) width of markup in a table cell, pt. */
static int
table_natural(cairo_t *cr, const char *markup, int bold, double *w, char **cause)
{
	PangoLayout *l;

	if ((l = text_layout(cr, markup, TEXT_LABEL, bold, 0, TEXT_LEFT, cause)) == NULL)
		return -1;
	text_size(l, w, NULL);
	g_object_unref(l);
	return 0;
}

int
page_table_widths(const struct page_table *t, cairo_t *cr, double w, double *colw,
    char **cause)
{
	double need = 0, fair, narrow = 0, wide = 0, space, cw;
	size_t i, r, nwide = 0;

	for (i = 0; i < t->ncols; i++) {
		if (table_natural(cr, t->header[i] ? t->header[i] : "", 1, &colw[i],
		    cause) != 0)
			return -1;
		for (r = 0; r < t->nrows; r++) {
			if (table_natural(cr, t->cells[r * t->ncols + i], 0, &cw,
			    cause) != 0)
				return -1;
			colw[i] = fmax(colw[i], cw);
		}
		colw[i] += 0.5;		/* so rounding never wraps a cell */
		need += colw[i] + 2 * TABLE_PADX;
	}
	if (need <= w)
		return 0;
	/* Too wide: the columns wider than a fair share give up the excess, in
	 * proportion to their widths, and wrap. */
	fair = w / t->ncols - 2 * TABLE_PADX;
	for (i = 0; i < t->ncols; i++) {
		if (colw[i] <= fair)
			narrow += colw[i] + 2 * TABLE_PADX;
		else {
			wide += colw[i];
			nwide++;
		}
	}
	space = w - narrow - 2 * TABLE_PADX * nwide;
	/* Only a column made narrower must keep room to wrap into: one narrow
	 * by nature ("η" over zeros, 7 pt) is no sign of a table too wide. */
	for (i = 0; i < t->ncols; i++) {
		if (colw[i] <= fair)
			continue;
		colw[i] = space * colw[i] / wide;
		if (colw[i] < 12)
			return mrlg_error(cause, "a table of %zu columns does not fit "
			    "in %.0f pt", t->ncols, w);
	}
	return 0;
}

/* The layout of a cell in a column colw wide: the unwrapped one its width
 * was measured with (page_table_widths; text_layout gives it again) when
 * that fits and needs no aligning line by line, else one wrapped at colw. */
static PangoLayout *
table_cell_layout(cairo_t *cr, const char *markup, int bold, double colw,
    enum text_align align, char **cause)
{
	PangoLayout *l;
	double w;

	if ((l = text_layout(cr, markup, TEXT_LABEL, bold, 0, TEXT_LEFT, cause)) == NULL)
		return NULL;
	text_size(l, &w, NULL);
	if (w <= colw && (align == TEXT_LEFT || pango_layout_get_line_count(l) == 1))
		return l;
	g_object_unref(l);
	return text_layout(cr, markup, TEXT_LABEL, bold, colw, align, cause);
}

/* Layouts of one row (header if cells is NULL) and its height. */
static int
table_row_layouts(const struct page_table *t, cairo_t *cr, char *const *cells,
    const double *colw, PangoLayout **out, double *height, char **cause)
{
	double h;
	size_t i;

	*height = 0;
	for (i = 0; i < t->ncols; i++) {
		out[i] = table_cell_layout(cr, cells != NULL ? cells[i] :
		    (t->header[i] != NULL ? t->header[i] : ""), cells == NULL, colw[i],
		    t->align[i], cause);
		if (out[i] == NULL) {
			while (i-- > 0)
				g_object_unref(out[i]);
			return -1;
		}
		text_size(out[i], NULL, &h);
		*height = fmax(*height, h + 2 * TABLE_PADY);
	}
	return 0;
}

static void
table_row_draw(const struct page_table *t, cairo_t *cr, PangoLayout **row,
    const double *colw, double x, double y)
{
	static const double ax[] = { [TEXT_LEFT] = 0, [TEXT_CENTRE] = 0.5, [TEXT_RIGHT] = 1,
		[TEXT_JUSTIFY] = 0 };
	double a;
	size_t i;

	cairo_set_source_rgb(cr, 0, 0, 0);
	for (i = 0; i < t->ncols; i++) {
		/* A wrapped layout is its column's width, aligned inside; an
		 * unwrapped one is aligned here. */
		a = pango_layout_get_width(row[i]) > 0 ? 0 : ax[t->align[i]];
		text_draw(cr, row[i], x + TABLE_PADX + a * colw[i], y + TABLE_PADY, a, 0, 0);
		x += colw[i] + 2 * TABLE_PADX;
	}
}

void
page_rule(cairo_t *cr, double x, double y, double w, double width)
{
	cairo_new_path(cr);
	cairo_set_source_rgb(cr, 0, 0, 0);
	cairo_set_line_width(cr, width);
	cairo_set_dash(cr, NULL, 0, 0);
	cairo_move_to(cr, x, y);
	cairo_line_to(cr, x + w, y);
	cairo_stroke(cr);
}

int
page_table_draw(const struct page_table *t, const double *colw, cairo_t *cr, double x,
    double y, double w, double avail, size_t first_row, size_t *next_row, double *used,
    char **cause)
{
	double tw = 0, top = y, ch = 0, hh, rh;
	double left, capw, capx = x;
	PangoLayout *head[TABLE_MAXCOLS], *row[TABLE_MAXCOLS], *cap = NULL;
	char *captext = NULL;
	size_t i, r;
	int status = -1;

	*next_row = first_row;
	*used = 0;
	cairo_save(cr);
	for (i = 0; i < t->ncols; i++)
		tw += colw[i] + 2 * TABLE_PADX;
	left = x;
	x += (w - tw) / 2;	/* tables sit in the middle of the column */

	if (t->caption != NULL) {
		if (first_row > 0 && asprintf(&captext, "%s (continued)", t->caption) < 0) {
			captext = NULL;
			mrlg_error(cause, "table: out of memory");
			goto out;
		}
		/* As wide as it needs, up to the column; from the table's left
		 * edge, moved left if it would run out of the column. */
		cap = text_layout(cr, captext != NULL ? captext : t->caption,
		    TEXT_LABEL, 0, 0, TEXT_LEFT, cause);
		if (cap == NULL)
			goto out;
		text_size(cap, &capw, NULL);
		if (capw > w) {
			g_object_unref(cap);
			cap = text_layout(cr, captext != NULL ? captext : t->caption,
			    TEXT_LABEL, 0, w, TEXT_LEFT, cause);
			if (cap == NULL)
				goto out;
			capw = w;
		}
		capx = fmin(x, left + w - capw);
		text_size(cap, NULL, &ch);
		ch += 4;
	}
	if (table_row_layouts(t, cr, NULL, colw, head, &hh, cause) != 0)
		goto out;

	r = first_row;
	if (r < t->nrows) {
		if (table_row_layouts(t, cr, t->cells + r * t->ncols, colw, row,
		    &rh, cause) != 0)
			goto out_head;
		for (i = 0; i < t->ncols; i++)
			g_object_unref(row[i]);
		if (ch + hh + rh + 2 > avail) {	/* not even one row fits */
			status = 0;
			goto out_head;
		}
	} else if (ch + hh + 2 > avail) {
		status = 0;
		goto out_head;
	}

	if (cap != NULL) {
		cairo_set_source_rgb(cr, 0, 0, 0);
		text_draw(cr, cap, capx, y, 0, 0, 0);
		y += ch;
	}
	page_rule(cr, x, y, tw, 0.9);
	table_row_draw(t, cr, head, colw, x, y);
	y += hh;
	page_rule(cr, x, y, tw, 0.5);
	for (; r < t->nrows; r++) {
		if (table_row_layouts(t, cr, t->cells + r * t->ncols, colw, row,
		    &rh, cause) != 0)
			goto out_head;
		if (y + rh + 1 - top > avail) {
			for (i = 0; i < t->ncols; i++)
				g_object_unref(row[i]);
			break;
		}
		if ((r - first_row) % 2 == 1) {	/* light bands guide the eye */
			cairo_new_path(cr);
			cairo_rectangle(cr, x, y + 0.3, tw, rh - 0.6);
			cairo_set_source_rgb(cr, 0.93, 0.93, 0.93);
			cairo_fill(cr);
		}
		table_row_draw(t, cr, row, colw, x, y);
		for (i = 0; i < t->ncols; i++)
			g_object_unref(row[i]);
		y += rh;
	}
	page_rule(cr, x, y, tw, 0.9);
	*next_row = r;
	*used = y + 1 - top;
	status = 0;

out_head:
	for (i = 0; i < t->ncols; i++)
		g_object_unref(head[i]);
out:
	if (cap != NULL)
		g_object_unref(cap);
	free(captext);
	if (status == 0 && cairo_status(cr) != CAIRO_STATUS_SUCCESS)
		status = mrlg_error(cause, "drawing a table: %s",
		    cairo_status_to_string(cairo_status(cr)));
	cairo_restore(cr);
	return status;
}

