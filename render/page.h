/* page.h - report documents: a multi-page PDF or a single PNG, with text,
 * tables (page-table.h) and figures flowed down the page between fixed margins, so every
 * page of the report looks alike.
 *
 * A document writes to a temporary file next to its path and renames it
 * into place only when page_doc_close succeeds: a failed run leaves no
 * partial file behind.  Cairo user units are points on every surface; a PNG
 * is scaled by dpi / 72.  Text is Pango markup. */
#ifndef MRLG_PAGE_H
#define MRLG_PAGE_H

#include <stddef.h>

#include <cairo.h>

#include "page-table.h"
#include "plot.h"
#include "text.h"

/* A4 portrait, pt. */
#define PAGE_A4_WIDTH	595.0
#define PAGE_A4_HEIGHT	842.0
#define PAGE_MARGIN	56.0	/* about 20 mm on every side */

/* An open document. */
struct page_doc;

/* With on set, the documents opened from then on write to their path itself,
 * for a caller whose path is already a temporary file of its own that it
 * puts in place (mrlg-report): one temporary, one sync to the disk.  0
 * restores the temporary file of each document. */
void page_doc_in_place(int on);

/* A PDF of pages w × h pt at path, titled title (PDF metadata; may be NULL).
 * NULL with *cause if the file cannot be created. */
struct page_doc *page_doc_new_pdf(const char *path, double w, double h,
    const char *title, char **cause);

/* The resolutions a PNG can have, dots per inch (mrlg-report --dpi). */
#define PAGE_DPI_MIN 36
#define PAGE_DPI_MAX 1200
#define PAGE_DPI_DEFAULT 150

/* The whole number text as a resolution into *dpi: 0, or -1 (untouched)
 * when it is not one from PAGE_DPI_MIN to PAGE_DPI_MAX. */
int page_dpi_parse(const char *text, int *dpi);

/* A one-page PNG of w × h pt at dpi dots per inch (PAGE_DPI_MIN to
 * PAGE_DPI_MAX): the image is round(w dpi / 72) × round(h dpi / 72) pixels
 * on a white background. */
struct page_doc *page_doc_new_png(const char *path, double w, double h,
    double dpi, char **cause);

/* The document's drawing context, owned by the document: draw on it in
 * points, but leave its state as you found it (cairo_save/cairo_restore). */
cairo_t *page_doc_cairo(struct page_doc *d);

/* The text column: left edge, current top, width and bottom, pt. */
void page_doc_column(const struct page_doc *d, double *x, double *y,
    double *w, double *bottom);

/* Move the flow down by dy pt (as if something dy tall had been drawn). */
void page_doc_advance(struct page_doc *d, double dy);

/* Footer text on every page, left; the page number is printed right.
 * Copied; NULL clears. */
int page_doc_set_footer(struct page_doc *d, const char *markup, char **cause);

/* End the page and start the next (-1 for a PNG, which has one page). */
int page_doc_new_page(struct page_doc *d, char **cause);

/* Flowed items: each starts a new page first if it does not fit below
 * what is already on the page. */

/* A heading: level 1 (page title, 16 pt) or 2 (section, 12 pt). */
int page_doc_heading(struct page_doc *d, int level, const char *markup,
    char **cause);

/* A paragraph of body text (10 pt), justified to the column. */
int page_doc_paragraph(struct page_doc *d, const char *markup, char **cause);

/* A bulleted paragraph with a hanging indent. */
int page_doc_bullet(struct page_doc *d, const char *markup, char **cause);

/* A table; long tables continue on the next pages with the header repeated. */
int page_doc_table(struct page_doc *d, const struct page_table *t,
    char **cause);

/* A figure h pt tall across the column (h <= 0: the rest of the page). */
int page_doc_figure(struct page_doc *d, const struct plot_figure *f,
    double h, char **cause);

/* Finish the last page, write the file and free the document.  -1 with
 * *cause (and no file at path) if anything failed on the way. */
int page_doc_close(struct page_doc *d, char **cause);

/* Figure f alone into path: a PNG w × h pt at dpi (pdf 0), or a PDF page
 * with the margins round it, titled title (pdf non-zero).  f stays the
 * caller's.  -1 with *cause, and no file, on failure. */
int page_figure_write(const char *path, int pdf, const struct plot_figure *f, double w,
    double h, double dpi, const char *title, char **cause);

/* Abandon the document: free it and remove its temporary file (NULL is fine). */
void page_doc_free(struct page_doc *d);

#endif
