/* plot-sample.c - draws sample report pages with fake data, for
 * test-plot-output.sh and for looking at the plots by eye.
 *
 *   plot-sample pdf FILE        a 2-page A4 PDF: a six-panel figure, a table page
 *   plot-sample long FILE       a PDF whose 100-row table runs over several pages
 *   plot-sample png FILE DPI    a two-panel figure as a PNG, 400 × 250 pt
 *   plot-sample ink FILE        print "WIDTH HEIGHT INK" of a PNG: its size
 *                               and how many pixels are not white */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "page.h"
#include "plot.h"
#include "text.h"

#define NWRAP 7

static const double wraps[NWRAP] = { 4, 6, 8, 10, 12, 14, 16 };

/* Four made-up curves over the wrap numbers: y0 + k (w - 4)^p, scaled by
 * stage number and gap for the four (n, h) combinations. */
static int
sample_panel(struct plot_panel *p, const char *title, const char *ylabel,
    double y0, double k, double pw, const double scale[4], char **cause)
{
	static const char *labels[4] = {
		"<i>n</i> = 1, <i>h</i> = 0.57 mm", "<i>n</i> = 1, <i>h</i> = 0.59 mm",
		"<i>n</i> = 3, <i>h</i> = 0.57 mm", "<i>n</i> = 3, <i>h</i> = 0.59 mm",
	};
	struct plot_style s;
	double y[NWRAP];
	int c, i;

	if (plot_panel_set_title(p, title, cause) != 0 ||
	    plot_panel_set_xlabel(p, "Wrap number", cause) != 0 ||
	    plot_panel_set_ylabel(p, ylabel, cause) != 0)
		return -1;
	plot_panel_set_xstep(p, 2);
	for (c = 0; c < 4; c++) {
		for (i = 0; i < NWRAP; i++)
			y[i] = scale[c] * (y0 + k * pow(wraps[i] - 3, pw));
		s = plot_style_auto(c < 2 ? 0 : 1);
		s.dash = c % 2 ? PLOT_DASHED : PLOT_SOLID;
		s.marker = c < 2 ? PLOT_MARK_CIRCLE : PLOT_MARK_SQUARE;
		s.marker_filled = c % 2;
		if (plot_panel_add_series(p, wraps, y, NWRAP, &s, labels[c], cause) != 0)
			return -1;
	}
	return 0;
}

static int
sample_figure8(struct page_doc *d, char **cause)
{
	static const double same[4] = { 1, 1, 1, 1 };
	static const double ratio[4] = { 1, 0.93, 1.9, 1.75 };
	static const double current[4] = { 1, 1.01, 1.45, 1.46 };
	static const double tau[4] = { 1, 1, 0.45, 0.45 };
	static const double dp[4] = { 1, 0.93, 1.28, 1.19 };
	struct plot_figure *f;
	struct plot_panel *p;
	int status = -1;

	if ((f = plot_figure_new(3, 2, cause)) == NULL)
		return -1;
	if (plot_figure_set_caption(f, "<b>Figure 8:</b> MR valve sizing results "
	    "(fake data). (a) Magnetic flux density, (b) control ratio, "
	    "(c) current, (d) time constant, (e) Reynolds number and (f) maximum "
	    "pressure drop. <i>Q</i> = 2 × 10<sup>−3</sup> m<sup>3</sup> s<sup>−1</sup>, "
	    "τ<sub>y</sub> = 55 kPa.", cause) != 0)
		goto out;
	p = plot_figure_panel(f, 0, 0);
	if (sample_panel(p, "(a) Magnetic flux density", "<i>B</i> / T", 0.8, 0.04,
	    1.25, same, cause) != 0 ||
	    plot_panel_add_hline(p, 1.3, NULL, "<i>B</i><sub>s</sub> limit 1.3 T",
	    cause) != 0)
		goto out;
	if (sample_panel(plot_figure_panel(f, 0, 1), "(b) Control ratio", "λ",
	    9, 0.9, 1, ratio, cause) != 0)
		goto out;
	p = plot_figure_panel(f, 1, 0);
	if (sample_panel(p, "(c) Current", "<i>I</i> / A", 3.2, -0.17, 1, current,
	    cause) != 0 ||
	    plot_panel_add_hline(p, 2.5, NULL, "safe current 2.5 A", cause) != 0)
		goto out;
	if (sample_panel(plot_figure_panel(f, 1, 1), "(d) Time constant",
	    "<i>t</i><sub>c</sub> / ms", 4, 0.9, 1.1, tau, cause) != 0)
		goto out;
	p = plot_figure_panel(f, 2, 0);
	if (sample_panel(p, "(e) Reynolds number", "<i>Re</i>", 700, 12, 1, same,
	    cause) != 0 ||
	    plot_panel_add_hline(p, 2000, NULL, "critical <i>Re</i> 2000", cause) != 0 ||
	    plot_panel_set_yrange(p, 0, NAN, cause) != 0)
		goto out;
	p = plot_figure_panel(f, 2, 1);
	if (sample_panel(p, "(f) Maximum pressure drop", "Δ<i>P</i><sub>max</sub> / MPa",
	    6.5, 0.5, 1, dp, cause) != 0 ||
	    plot_panel_add_hline(p, 12.2, NULL, "desired 12.2 MPa", cause) != 0 ||
	    plot_panel_add_point(p, 12, 12.2, NULL, "chosen design", cause) != 0)
		goto out;
	if (page_doc_heading(d, 1, "MR valve sizing", cause) != 0 ||
	    page_doc_figure(d, f, 0, cause) != 0)
		goto out;
	status = 0;
out:
	plot_figure_free(f);
	return status;
}

static int
sample_table1(struct page_doc *d, char **cause)
{
	struct page_table *t;
	int status = -1;

	if ((t = page_table_new(4, cause)) == NULL)
		return -1;
	if (page_table_set_caption(t, "<b>Table 1:</b> Parameters of the model "
	    "(sample values).", cause) != 0 ||
	    page_table_set_column(t, 0, "Parameter", TEXT_LEFT, cause) != 0 ||
	    page_table_set_column(t, 1, "Symbol", TEXT_CENTRE, cause) != 0 ||
	    page_table_set_column(t, 2, "Value", TEXT_RIGHT, cause) != 0 ||
	    page_table_set_column(t, 3, "Unit", TEXT_LEFT, cause) != 0 ||
	    page_table_add(t, cause, "Initial gas pressure", "<i>P</i><sub>a0</sub>",
	    "1.2", "MPa") != 0 ||
	    page_table_add(t, cause, "Initial gas volume", "<i>v</i><sub>a0</sub>",
	    "1.5 × 10<sup>−4</sup>", "m<sup>3</sup>") != 0 ||
	    page_table_add(t, cause, "Gas polytropic constant", "<i>m</i>", "1.1",
	    "–") != 0 ||
	    page_table_add(t, cause, "Drop mass", "<i>m</i><sub>p</sub>", "473",
	    "kg") != 0 ||
	    page_table_add(t, cause, "Sink velocity", "<i>V</i><sub>sink</sub>",
	    "2.08", "m s<sup>−1</sup>") != 0 ||
	    page_table_add(t, cause, "Maximum yield stress", "τ<sub>y,max</sub>",
	    "55", "kPa") != 0)
		goto out;
	if (page_doc_new_page(d, cause) != 0 ||
	    page_doc_heading(d, 1, "Tables and findings", cause) != 0 ||
	    page_doc_paragraph(d, "The values below are placeholders that exercise "
	    "the table layout: markup in cells, right-aligned numbers, a centred "
	    "symbol column and a caption above the table.", cause) != 0 ||
	    page_doc_table(d, t, cause) != 0 ||
	    page_doc_heading(d, 2, "Findings", cause) != 0 ||
	    page_doc_bullet(d, "The 3-stage, 12-wrap valve meets Δ<i>P</i><sub>max</sub> "
	    "= 12.2 MPa with <i>h</i> = 0.59 mm (sample sentence long enough to "
	    "wrap onto a second line under its own indent).", cause) != 0 ||
	    page_doc_bullet(d, "<i>B</i> stays below the saturation limit for "
	    "wrap numbers up to 12.", cause) != 0)
		goto out;
	status = 0;
out:
	page_table_free(t);
	return status;
}

static int
sample_pdf(const char *path, char **cause)
{
	struct page_doc *d;

	if ((d = page_doc_new_pdf(path, PAGE_A4_WIDTH, PAGE_A4_HEIGHT,
	    "mrlg plot sample", cause)) == NULL)
		return -1;
	if (page_doc_set_footer(d, "mrlg plot sample — fake data", cause) != 0 ||
	    sample_figure8(d, cause) != 0 || sample_table1(d, cause) != 0) {
		page_doc_free(d);
		return -1;
	}
	return page_doc_close(d, cause);
}

static int
sample_long(const char *path, char **cause)
{
	struct page_doc *d;
	struct page_table *t;
	char a[32], b[32];
	int i, status = -1;

	if ((d = page_doc_new_pdf(path, PAGE_A4_WIDTH, PAGE_A4_HEIGHT, NULL,
	    cause)) == NULL)
		return -1;
	if ((t = page_table_new(2, cause)) == NULL)
		goto out;
	if (page_table_set_caption(t, "<b>Table 9:</b> A long table.", cause) != 0 ||
	    page_table_set_column(t, 0, "Row", TEXT_RIGHT, cause) != 0 ||
	    page_table_set_column(t, 1, "Square", TEXT_RIGHT, cause) != 0)
		goto out;
	for (i = 1; i <= 100; i++) {
		snprintf(a, sizeof a, "%d", i);
		snprintf(b, sizeof b, "%d", i * i);
		if (page_table_add(t, cause, a, b) != 0)
			goto out;
	}
	if (page_doc_set_footer(d, "long table", cause) != 0 ||
	    page_doc_table(d, t, cause) != 0)
		goto out;
	status = page_doc_close(d, cause);
	d = NULL;
out:
	page_table_free(t);
	page_doc_free(d);
	return status;
}

/* Figure 7 look-alike: force/time and force/displacement for three gaps
 * plus "experimental" data with a gap (NaN) in it. */
static int
sample_png(const char *path, double dpi, char **cause)
{
	enum { N = 400 };
	static const double gaps[3] = { 0.5, 0.57, 0.65 };
	static const char *names[3] = { "<i>h</i> = 0.50 mm", "<i>h</i> = 0.57 mm",
	    "<i>h</i> = 0.65 mm" };
	struct page_doc *d;
	struct plot_figure *f;
	struct plot_panel *pt, *px;
	struct plot_style s;
	double t[N], x[N], fs[N], k, u;
	int g, i, status = -1;

	if ((d = page_doc_new_png(path, 400, 250, dpi, cause)) == NULL)
		return -1;
	if ((f = plot_figure_new(1, 2, cause)) == NULL)
		goto out;
	pt = plot_figure_panel(f, 0, 0);
	px = plot_figure_panel(f, 0, 1);
	if (plot_panel_set_xlabel(pt, "<i>t</i> / s", cause) != 0 ||
	    plot_panel_set_ylabel(pt, "<i>F</i><sub>s</sub> / kN", cause) != 0 ||
	    plot_panel_set_xlabel(px, "<i>x</i> / mm", cause) != 0 ||
	    plot_panel_set_ylabel(px, "<i>F</i><sub>s</sub> / kN", cause) != 0 ||
	    plot_panel_set_title(pt, "(a)", cause) != 0 ||
	    plot_panel_set_title(px, "(b)", cause) != 0)
		goto out;
	plot_panel_set_legend(px, PLOT_LEGEND_NONE);
	for (g = 0; g <= 3; g++) {
		k = g < 3 ? 0.57 / gaps[g] : 1;
		for (i = 0; i < N; i++) {
			u = (double)i / (N - 1);
			t[i] = 0.25 * u;
			x[i] = 180 * (1 - cos(M_PI * u)) / 2;
			fs[i] = 14 * pow(sin(M_PI * u), 0.6) * (k + (1 - k) * u * 2) +
			    (g == 3 ? 1.2 * sin(40 * u) : 0);
		}
		if (g == 3) {
			for (i = 200; i < 220; i++)
				fs[i] = NAN;	/* a gap in the "measurement" */
			s = plot_style_auto(7);
			s.dash = PLOT_DASH_NONE;
			s.marker = PLOT_MARK_CROSS;
			s.marker_every = 12;
		} else {
			s = plot_style_auto((size_t)g);
			s.highlight = g == 1;
		}
		if (plot_panel_add_series(pt, t, fs, N, &s, g < 3 ? names[g] :
		    "experiment", cause) != 0 ||
		    plot_panel_add_series(px, x, fs, N, &s, NULL, cause) != 0)
			goto out;
	}
	if (plot_figure_draw(f, page_doc_cairo(d), 6, 6, 388, 238, cause) != 0)
		goto out;
	plot_figure_free(f);
	return page_doc_close(d, cause);
out:
	plot_figure_free(f);
	page_doc_free(d);
	return status;
}

static int
sample_ink(const char *path)
{
	cairo_surface_t *s;
	unsigned char *data;
	long ink = 0;
	int w, h, stride, x, y;
	uint32_t px;

	s = cairo_image_surface_create_from_png(path);
	if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
		fprintf(stderr, "plot-sample: %s: %s\n", path,
		    cairo_status_to_string(cairo_surface_status(s)));
		cairo_surface_destroy(s);
		return 1;
	}
	cairo_surface_flush(s);
	w = cairo_image_surface_get_width(s);
	h = cairo_image_surface_get_height(s);
	stride = cairo_image_surface_get_stride(s);
	data = cairo_image_surface_get_data(s);
	for (y = 0; y < h; y++) {
		for (x = 0; x < w; x++) {
			memcpy(&px, data + (size_t)y * stride + 4 * (size_t)x, 4);
			if ((px & 0xffffff) != 0xffffff)
				ink++;
		}
	}
	cairo_surface_destroy(s);
	printf("%d %d %ld\n", w, h, ink);
	return 0;
}

int
main(int argc, char **argv)
{
	char *cause = NULL;
	int status;

	if (argc == 3 && strcmp(argv[1], "pdf") == 0)
		status = sample_pdf(argv[2], &cause);
	else if (argc == 3 && strcmp(argv[1], "long") == 0)
		status = sample_long(argv[2], &cause);
	else if (argc == 4 && strcmp(argv[1], "png") == 0)
		status = sample_png(argv[2], atof(argv[3]), &cause);
	else if (argc == 3 && strcmp(argv[1], "ink") == 0)
		status = sample_ink(argv[2]);
	else {
		fprintf(stderr, "usage: plot-sample pdf|long FILE | png FILE DPI | ink FILE\n");
		return 2;
	}
	text_cleanup();
	if (status != 0) {
		fprintf(stderr, "plot-sample: %s\n", cause != NULL ? cause : "failed");
		free(cause);
		return 1;
	}
	return 0;
}
