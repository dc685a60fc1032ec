/* page.c - PDF and PNG documents with flowed text, tables (page-table.c)
 * and figures, for the report's cover, tables, findings and figure pages.
 *
 * Output goes through the engine's atomic output (atomic.h): put in place
 * by page_doc_close only when cairo and stdio both succeeded. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cairo-pdf.h>

#include "error.h"
#include "atomic.h"
#include "page.h"

#define PNG_MARGIN	12.0

enum page_kind {
	PAGE_PDF,
	PAGE_PNG
};

struct page_doc {
	enum page_kind	  kind;
	char		 *path;
	struct mrlg_atomic_out out;	/* what we write, put in place at close */
	FILE		 *fp;
	int		  write_errno;	/* first failed write, 0 if none */
	cairo_surface_t	 *surface;
	cairo_t		 *cr;
	double		  w, h, margin;
	double		  y;		/* top of the free space on the page */
	int		  page;		/* 1-based */
	char		 *footer;
};

static cairo_status_t
page_doc_write(void *closure, const unsigned char *data, unsigned int length)
{
	struct page_doc *d = closure;

	if (d->write_errno != 0)
		return CAIRO_STATUS_WRITE_ERROR;
	if (fwrite(data, 1, length, d->fp) != length) {
		d->write_errno = errno != 0 ? errno : EIO;
		return CAIRO_STATUS_WRITE_ERROR;
	}
	return CAIRO_STATUS_SUCCESS;
}

/* 1: documents write to their path, which is someone's temporary file. */
static int in_place;

void
page_doc_in_place(int on)
{
	in_place = on != 0;
}

/* A document writing to the temporary file of path, or to path itself. */
static struct page_doc *
page_doc_open(const char *path, enum page_kind kind, double w, double h,
    char **cause)
{
	struct page_doc *d;
	const char *to = path;

	if (!(w >= 36 && h >= 36 && w <= 14400 && h <= 14400)) {
		mrlg_error(cause, "%s: page size %g × %g pt", path, w, h);
		return NULL;
	}
	if ((d = calloc(1, sizeof *d)) == NULL || (d->path = strdup(path)) == NULL) {
		free(d);
		mrlg_error(cause, "%s: out of memory", path);
		return NULL;
	}
	if (!in_place) {
		if (mrlg_atomic_begin(&d->out, path, cause) != 0) {
			page_doc_free(d);
			return NULL;
		}
		to = d->out.tmp;
	}
	if ((d->fp = fopen(to, "wb")) == NULL) {
		mrlg_error(cause, "cannot write %s: %s", path, strerror(errno));
		page_doc_free(d);
		return NULL;
	}
	d->kind = kind;
	d->w = w;
	d->h = h;
	d->page = 1;
	return d;
}

/* Draw d on surface (d owns it from here).  0, or -1 with *cause and d
 * freed: a surface or context cairo could not make. */
static int
page_doc_draw_on(struct page_doc *d, cairo_surface_t *surface, char **cause)
{
	d->surface = surface;
	d->cr = cairo_create(d->surface);
	if (cairo_status(d->cr) != CAIRO_STATUS_SUCCESS) {
		mrlg_error(cause, "%s: %s", d->path, cairo_status_to_string(cairo_status(d->cr)));
		page_doc_free(d);
		return -1;
	}
	return 0;
}

/* White paper, for surfaces that start transparent. */
static void
page_doc_blank(struct page_doc *d)
{
	cairo_save(d->cr);
	cairo_set_source_rgb(d->cr, 1, 1, 1);
	cairo_paint(d->cr);
	cairo_restore(d->cr);
	d->y = d->margin;
}

struct page_doc *
page_doc_new_pdf(const char *path, double w, double h, const char *title,
    char **cause)
{
	struct page_doc *d;
	const char *epoch;
	char date[32];
	struct tm tm;
	time_t when;

	if ((d = page_doc_open(path, PAGE_PDF, w, h, cause)) == NULL)
		return NULL;
	d->margin = PAGE_MARGIN;
	if (page_doc_draw_on(d, cairo_pdf_surface_create_for_stream(page_doc_write, d, w, h),
	    cause) != 0)
		return NULL;
	cairo_pdf_surface_set_metadata(d->surface, CAIRO_PDF_METADATA_CREATOR,
	    PACKAGE_NAME " " PACKAGE_VERSION);
	if (title != NULL)
		cairo_pdf_surface_set_metadata(d->surface,
		    CAIRO_PDF_METADATA_TITLE, title);
	/* Reproducible builds: the date of the sources, not of the run. */
	if ((epoch = getenv("SOURCE_DATE_EPOCH")) != NULL && *epoch != '\0') {
		when = (time_t)strtoll(epoch, NULL, 10);
		if (gmtime_r(&when, &tm) != NULL &&
		    strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tm) > 0)
			cairo_pdf_surface_set_metadata(d->surface,
			    CAIRO_PDF_METADATA_CREATE_DATE, date);
	}
	d->y = d->margin;
	return d;
}

int
page_dpi_parse(const char *text, int *dpi)
{
	char *end;
	long v;

	errno = 0;
	v = strtol(text, &end, 10);
	if (end == text || *end != '\0' || errno != 0 || v < PAGE_DPI_MIN || v > PAGE_DPI_MAX)
		return -1;
	*dpi = (int)v;
	return 0;
}

struct page_doc *
page_doc_new_png(const char *path, double w, double h, double dpi,
    char **cause)
{
	struct page_doc *d;
	double px, py;

	if (!(dpi >= PAGE_DPI_MIN && dpi <= PAGE_DPI_MAX)) {
		mrlg_error(cause, "%s: %g dpi is out of range (%d to %d)", path, dpi, PAGE_DPI_MIN,
		    PAGE_DPI_MAX);
		return NULL;
	}
	px = round(w * dpi / 72);
	py = round(h * dpi / 72);
	if (px > 32767 || py > 32767 || px * py > 400e6) {
		mrlg_error(cause, "%s: %.0f × %.0f pixels is too large", path, px, py);
		return NULL;
	}
	if ((d = page_doc_open(path, PAGE_PNG, w, h, cause)) == NULL)
		return NULL;
	d->margin = PNG_MARGIN;
	if (page_doc_draw_on(d, cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)px, (int)py),
	    cause) != 0)
		return NULL;
	cairo_scale(d->cr, px / w, py / h);
	page_doc_blank(d);
	return d;
}

cairo_t *
page_doc_cairo(struct page_doc *d)
{
	return d->cr;
}

void
page_doc_column(const struct page_doc *d, double *x, double *y, double *w,
    double *bottom)
{
	if (x != NULL)
		*x = d->margin;
	if (y != NULL)
		*y = d->y;
	if (w != NULL)
		*w = d->w - 2 * d->margin;
	if (bottom != NULL)
		*bottom = d->h - d->margin;
}

void
page_doc_advance(struct page_doc *d, double dy)
{
	d->y += dy;
}

int
page_doc_set_footer(struct page_doc *d, const char *markup, char **cause)
{
	return text_markup_replace(&d->footer, markup, "footer", cause);
}

/* The footer and page number in the bottom margin. */
static int
page_doc_footer(struct page_doc *d, char **cause)
{
	PangoLayout *l;
	char num[16];
	double y = d->h - d->margin + 14, x0 = d->margin, x1 = d->w - d->margin;

	if (d->footer == NULL)
		return 0;
	cairo_save(d->cr);
	page_rule(d->cr, x0, y - 3, x1 - x0, 0.4);
	cairo_set_source_rgb(d->cr, 0.25, 0.25, 0.25);
	if ((l = text_layout(d->cr, d->footer, TEXT_SMALL, 0, x1 - x0 - 40,
	    TEXT_LEFT, cause)) == NULL) {
		cairo_restore(d->cr);
		return -1;
	}
	text_draw(d->cr, l, x0, y, 0, 0, 0);
	g_object_unref(l);
	snprintf(num, sizeof num, "%d", d->page);
	if ((l = text_layout(d->cr, num, TEXT_SMALL, 0, 0, TEXT_LEFT, cause)) == NULL) {
		cairo_restore(d->cr);
		return -1;
	}
	text_draw(d->cr, l, x1, y, 1, 0, 0);
	g_object_unref(l);
	cairo_restore(d->cr);
	return 0;
}

int
page_doc_new_page(struct page_doc *d, char **cause)
{
	if (d->kind == PAGE_PNG)
		return mrlg_error(cause, "%s: a PNG holds one page", d->path);
	if (page_doc_footer(d, cause) != 0)
		return -1;
	cairo_show_page(d->cr);
	d->page++;
	d->y = d->margin;
	return 0;
}

/* Room for h pt below the flow, starting a new page if needed and possible. */
static int
page_doc_room(struct page_doc *d, double h, const char *what, char **cause)
{
	double bottom = d->h - d->margin;

	if (d->y + h <= bottom + 0.01)
		return 0;
	if (d->y > d->margin + 0.01 && d->kind == PAGE_PDF) {
		if (page_doc_new_page(d, cause) != 0)
			return -1;
		if (d->y + h <= bottom + 0.01)
			return 0;
	}
	return mrlg_error(cause, "%s: %.0f pt tall, %.0f pt left on page %d",
	    what, h, bottom - d->y, d->page);
}

/* Lay out, make room for and draw one block of text. */
static int
page_doc_text(struct page_doc *d, const char *markup, double size, int bold,
    double indent, double before, double after, double keep, const char *what,
    char **cause)
{
	PangoLayout *l;
	double w = d->w - 2 * d->margin, h;

	if ((l = text_layout(d->cr, markup, size, bold, w - indent,
	    bold ? TEXT_LEFT : TEXT_JUSTIFY, cause)) == NULL)
		return -1;
	text_size(l, NULL, &h);
	if (d->y <= d->margin + 0.01)
		before = 0;
	if (page_doc_room(d, before + h + keep, what, cause) != 0) {
		g_object_unref(l);
		return -1;
	}
	if (d->y > d->margin + 0.01)
		d->y += before;
	cairo_save(d->cr);
	cairo_set_source_rgb(d->cr, 0, 0, 0);
	if (indent > 0) {
		PangoLayout *bullet = text_layout(d->cr, "\xe2\x80\xa2", size, 0,
		    0, TEXT_LEFT, NULL);

		if (bullet != NULL) {
			text_draw(d->cr, bullet, d->margin + indent / 3, d->y, 0, 0, 0);
			g_object_unref(bullet);
		}
	}
	text_draw(d->cr, l, d->margin + indent, d->y, 0, 0, 0);
	cairo_restore(d->cr);
	g_object_unref(l);
	d->y += h + after;
	return 0;
}

int
page_doc_heading(struct page_doc *d, int level, const char *markup, char **cause)
{
	/* A heading keeps about three lines of what follows on its page. */
	if (level <= 1)
		return page_doc_text(d, markup, TEXT_HEAD1, 1, 0, 12, 10, 40,
		    "heading", cause);
	return page_doc_text(d, markup, TEXT_HEAD2, 1, 0, 10, 5, 40, "heading",
	    cause);
}

int
page_doc_paragraph(struct page_doc *d, const char *markup, char **cause)
{
	return page_doc_text(d, markup, TEXT_BODY, 0, 0, 0, 6, 0, "paragraph",
	    cause);
}

int
page_doc_bullet(struct page_doc *d, const char *markup, char **cause)
{
	return page_doc_text(d, markup, TEXT_BODY, 0, 14, 0, 4, 0, "bullet",
	    cause);
}

int
page_doc_table(struct page_doc *d, const struct page_table *t, char **cause)
{
	double x, w, bottom, used, colw[TABLE_MAXCOLS];
	size_t row = 0, next;

	page_doc_column(d, &x, NULL, &w, &bottom);
	if (page_table_widths(t, d->cr, w, colw, cause) != 0)
		return -1;
	if (d->y > d->margin + 0.01)
		d->y += 6;
	for (;;) {
		if (page_table_draw(t, colw, d->cr, x, d->y, w, bottom - d->y, row,
		    &next, &used, cause) != 0)
			return -1;
		if (used > 0 && next >= page_table_rows(t)) {
			d->y += used + 10;
			return 0;
		}
		if (used == 0 && d->y <= d->margin + 0.01)
			return mrlg_error(cause, "table row %zu is taller than a page",
			    row + 1);
		if (page_doc_new_page(d, cause) != 0)
			return -1;
		row = next;
	}
}

int
page_doc_figure(struct page_doc *d, const struct plot_figure *f, double h,
    char **cause)
{
	double x, w, bottom;

	page_doc_column(d, &x, NULL, &w, &bottom);
	if (h <= 0)
		h = bottom - d->y;
	if (page_doc_room(d, h, "figure", cause) != 0)
		return -1;
	if (plot_figure_draw(f, d->cr, x, d->y, w, h, cause) != 0)
		return -1;
	d->y += h + 10;
	return 0;
}

int
page_doc_close(struct page_doc *d, char **cause)
{
	cairo_status_t st;
	int status = 0;

	if (page_doc_footer(d, cause) != 0)
		status = -1;
	if (status == 0 && cairo_status(d->cr) != CAIRO_STATUS_SUCCESS)
		status = mrlg_error(cause, "%s: %s", d->path,
		    cairo_status_to_string(cairo_status(d->cr)));
	cairo_destroy(d->cr);
	d->cr = NULL;
	if (d->kind == PAGE_PNG) {
		st = status == 0 ? cairo_surface_write_to_png_stream(d->surface,
		    page_doc_write, d) : CAIRO_STATUS_SUCCESS;
	} else {
		cairo_surface_finish(d->surface);
		st = cairo_surface_status(d->surface);
	}
	cairo_surface_destroy(d->surface);
	d->surface = NULL;
	/* cairo can finish a PDF "successfully" after a write of it failed: the
	 * write callback's error is what counts. */
	if (status == 0 && (st != CAIRO_STATUS_SUCCESS || d->write_errno != 0))
		status = mrlg_error(cause, "cannot write %s: %s", d->path,
		    d->write_errno != 0 ? strerror(d->write_errno) :
		    cairo_status_to_string(st));
	if (status == 0 && (fflush(d->fp) != 0 || ferror(d->fp)))
		status = mrlg_error(cause, "cannot write %s: %s", d->path,
		    strerror(errno != 0 ? errno : EIO));
	if (fclose(d->fp) != 0 && status == 0)
		status = mrlg_error(cause, "cannot write %s: %s", d->path,
		    strerror(errno));
	d->fp = NULL;
	if (status == 0 && d->out.tmp != NULL)
		status = mrlg_atomic_commit(&d->out, cause);
	page_doc_free(d);
	return status;
}

int
page_figure_write(const char *path, int pdf, const struct plot_figure *f, double w, double h,
    double dpi, const char *title, char **cause)
{
	struct page_doc *d = pdf ? page_doc_new_pdf(path, w + 2 * PAGE_MARGIN, h + 2 * PAGE_MARGIN,
	    title, cause) : page_doc_new_png(path, w, h, dpi, cause);
	double x, y, cw, bottom;

	if (d == NULL)
		return -1;
	page_doc_column(d, &x, &y, &cw, &bottom);
	if (page_doc_figure(d, f, bottom - y, cause) != 0) {
		page_doc_free(d);
		return -1;
	}
	return page_doc_close(d, cause);
}

void
page_doc_free(struct page_doc *d)
{
	if (d == NULL)
		return;
	if (d->cr != NULL)
		cairo_destroy(d->cr);
	if (d->surface != NULL) {
		cairo_surface_finish(d->surface);
		cairo_surface_destroy(d->surface);
	}
	if (d->fp != NULL)
		fclose(d->fp);
	mrlg_atomic_abort(&d->out);
	free(d->path);
	free(d->footer);
	free(d);
}

