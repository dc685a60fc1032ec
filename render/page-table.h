/* page-table.h - aligned tables for the report's pages: a caption, a
 * header row and rows of Pango markup cells, drawn across a width and
 * continued on the next page when they do not fit (page_doc_table in
 * page.h does that).  Every call copies what it is given. */
#ifndef MRLG_PAGE_TABLE_H
#define MRLG_PAGE_TABLE_H

#include <stddef.h>

#include <cairo.h>

#include "text.h"

/* An aligned table: a header row and rows of markup cells. */
struct page_table;

/* A table of ncols columns (1..32), left-aligned, empty headers.  NULL with
 * *cause on a bad ncols or no memory. */
struct page_table *page_table_new(size_t ncols, char **cause);

/* Free a table (NULL is fine). */
void page_table_free(struct page_table *t);

/* Header text (copied) and alignment of column col. */
int page_table_set_column(struct page_table *t, size_t col,
    const char *header, enum text_align align, char **cause);

/* Caption above the table ("Table 1: ..."), copied; NULL clears. */
int page_table_set_caption(struct page_table *t, const char *markup, char **cause);

/* Append a row of ncols cells (copied; a NULL cell is empty). */
int page_table_add_row(struct page_table *t, const char *const *cells,
    char **cause);

/* Append a row given as ncols char * arguments. */
int page_table_add(struct page_table *t, char **cause, ...);

size_t page_table_rows(const struct page_table *t);

/* The most columns a table has. */
#define TABLE_MAXCOLS	32

/* The widths (content, without padding) of t's columns in a table w pt
 * wide, into colw (TABLE_MAXCOLS slots): their natural widths, shared out
 * when they are too wide together (those cells wrap).  Every row is laid
 * out for it, so a table drawn over several pages measures once.  Returns
 * 0, or -1 with *cause when the columns cannot fit. */
int page_table_widths(const struct page_table *t, cairo_t *cr, double w, double *colw,
    char **cause);

/* Draw the caption (if first_row is 0, else "(continued)"), header and
 * rows first_row.. of t at (x, y), width w, as far as fits in height avail,
 * with the column widths colw of page_table_widths for w.  Stores the first
 * row not drawn in *next_row and the height used in *used. */
int page_table_draw(const struct page_table *t, const double *colw, cairo_t *cr, double x,
    double y, double w, double avail, size_t first_row, size_t *next_row,
    double *used, char **cause);

/* A black horizontal rule from (x, y), w pt long and width pt thick: the
 * rules of a table, and the one above a page's footer. */
void page_rule(cairo_t *cr, double x, double y, double w, double width);

#endif
