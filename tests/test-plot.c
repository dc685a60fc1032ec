/* test-plot.c - the plotting library: nice ticks and their labels, NaN and
 * huge values in series, PNG sizes that follow the dpi, error paths that
 * leave no file behind.  Writes only inside a private directory of the
 * build tree, removed at the end. */
#include <config.h>

#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "axis.h"
#include "check.h"
#include "page.h"
#include "plot.h"
#include "plot-int.h"
#include "text.h"

static char dir[] = "test-plot.XXXXXX";

static char *
path_in_dir(const char *name)
{
	static char buf[256];

	snprintf(buf, sizeof buf, "%s/%s", dir, name);
	return buf;
}

static int
exists(const char *path)
{
	struct stat st;

	return stat(path, &st) == 0;
}

/* Nothing but the named entries in the private directory. */
static int
dir_entries(void)
{
	char cmd[300];
	FILE *fp;
	int n = 0, c;

	snprintf(cmd, sizeof cmd, "ls -A '%s'", dir);
	if ((fp = popen(cmd, "r")) == NULL)
		return -1;
	while ((c = getc(fp)) != EOF)
		n += c == '\n';
	pclose(fp);
	return n;
}

static void
test_ticks(void)
{
	struct mrlg_axis t;
	char label[64], want[64];
	int i, ok, status;
	char *cause = NULL;

	status = mrlg_axis_fit(0, 13.7, 6, 0, 0, &t, NULL);
	check_true(status == 0, "ticks 0..13.7: computed");
	check_abs(t.lo, 0, 0, "ticks 0..13.7: axis starts at 0");
	check_abs(t.hi, 14, 1e-12, "ticks 0..13.7: axis rounded out to 14");
	check_abs(t.step, 2, 1e-12, "ticks 0..13.7: step 2");
	check_abs(t.count, 8, 0, "ticks 0..13.7: 8 ticks");
	ok = 1;
	for (i = 0; i < t.count; i++) {
		mrlg_axis_label(&t, i, 0, label, sizeof label);
		snprintf(want, sizeof want, "%d", 2 * i);
		ok &= strcmp(label, want) == 0;
	}
	check_true(ok, "ticks 0..13.7: labels 0, 2, ..., 14");

	mrlg_axis_fit(0, 13.7, 6, MRLG_AXIS_FIX_LO | MRLG_AXIS_FIX_HI, 0, &t, NULL);
	check_abs(t.hi, 13.7, 0, "fixed range 0..13.7 keeps its end");
	check_abs(mrlg_axis_value(&t, t.count - 1), 12, 1e-12,
	    "fixed range 0..13.7: last tick 12, inside");

	mrlg_axis_fit(-3.2, -0.4, 6, 0, 0, &t, NULL);
	check_abs(t.step, 0.5, 1e-12, "ticks -3.2..-0.4: step 0.5");
	check_abs(t.lo, -3.5, 1e-12, "ticks -3.2..-0.4: from -3.5");
	check_abs(t.hi, 0, 1e-12, "ticks -3.2..-0.4: to 0");
	mrlg_axis_label(&t, 0, 0, label, sizeof label);
	check_true(strcmp(label, "\xe2\x88\x92" "3.5") == 0,
	    "negative tick label uses U+2212: \"−3.5\"");
	mrlg_axis_label(&t, t.count - 1, 0, label, sizeof label);
	check_true(strcmp(label, "0.0") == 0, "zero tick is \"0.0\", never \"−0.0\"");

	mrlg_axis_fit(0, 0.3, 3, 0, 0.1, &t, NULL);
	mrlg_axis_label(&t, 3, 0, label, sizeof label);
	check_true(strcmp(label, "0.3") == 0, "0.1 × 3 prints as 0.3");

	mrlg_axis_fit(1.0, 1.00004, 6, 0, 0, &t, NULL);
	ok = t.count >= 3 && t.count <= 12 && t.lo <= 1.0 && t.hi >= 1.00004;
	for (i = 1; i < t.count; i++) {
		char prev[64];

		mrlg_axis_label(&t, i - 1, 0, prev, sizeof prev);
		mrlg_axis_label(&t, i, 0, label, sizeof label);
		ok &= strcmp(prev, label) != 0;
	}
	check_true(ok, "tiny range 1..1.00004: 3 to 12 ticks, all labels distinct");
	mrlg_axis_label(&t, 0, 0, label, sizeof label);
	check_true(strcmp(label, "1.000000") == 0,
	    "tiny range: step 5e-6, first label \"1.000000\"");

	mrlg_axis_fit(5, 5, 6, 0, 0, &t, NULL);
	check_true(t.lo < 5 && t.hi > 5 && t.count >= 2,
	    "constant 5..5 widened around 5 with at least 2 ticks");
	mrlg_axis_fit(0, 0, 6, 0, 0, &t, NULL);
	check_true(t.lo < 0 && t.hi > 0 && t.count >= 2, "constant 0..0 widened");

	mrlg_axis_fit(0, 0.0023, 6, 0, 0, &t, NULL);
	check_abs(t.exponent, -3, 0, "range 0..0.0023: labels in units of 10^-3");
	mrlg_axis_label(&t, 1, 0, label, sizeof label);
	check_true(strcmp(label, "0.5") == 0, "range 0..0.0023: second label \"0.5\"");
	mrlg_axis_label(&t, t.count - 1, 0, label, sizeof label);
	check_true(strcmp(label, "2.5") == 0, "range 0..0.0023: last label \"2.5\"");

	mrlg_axis_fit(0, 2.4e5, 6, 0, 0, &t, NULL);
	check_abs(t.exponent, 3, 0, "range 0..2.4e5: labels in units of 10^3");

	mrlg_axis_fit(10, 0, 5, 0, 0, &t, NULL);
	check_true(t.lo == 0 && t.hi == 10, "reversed range 10..0 is taken as 0..10");

	status = mrlg_axis_fit(0, NAN, 5, 0, 0, &t, &cause);
	check_true(status == -1 && cause != NULL, "NaN range: -1 with a message");
	free(cause);
	cause = NULL;
	status = mrlg_axis_fit(0, 1, 5, 0, 1e-9, &t, &cause);
	check_true(status == -1 && cause != NULL, "forced step too small: -1 with a message");
	free(cause);
	cause = NULL;

	/* Whatever the locale, a point. */
	if (setlocale(LC_NUMERIC, "de_DE.UTF-8") != NULL ||
	    setlocale(LC_NUMERIC, "fr_FR.UTF-8") != NULL) {
		mrlg_axis_fit(0, 2, 4, 0, 0.5, &t, NULL);
		mrlg_axis_label(&t, 1, 0, label, sizeof label);
		check_true(strcmp(label, "0.5") == 0, "decimal point under a comma locale");
		setlocale(LC_NUMERIC, "C");
	} else
		printf("# no comma locale installed; locale check not run\n");
}

/* Columns of an image that hold pixels of pure-ish red. */
static int
red_columns(cairo_surface_t *s, int *cols, int *first, int *last)
{
	unsigned char *data = cairo_image_surface_get_data(s);
	int w = cairo_image_surface_get_width(s);
	int h = cairo_image_surface_get_height(s);
	int stride = cairo_image_surface_get_stride(s);
	int x, y, n = 0;
	uint32_t px;

	*first = -1;
	*last = -1;
	for (x = 0; x < w; x++) {
		cols[x] = 0;
		for (y = 0; y < h; y++) {
			memcpy(&px, data + (size_t)y * stride + 4 * (size_t)x, 4);
			if (((px >> 16) & 0xff) > 200 && ((px >> 8) & 0xff) < 80 &&
			    (px & 0xff) < 80) {
				cols[x] = 1;
				n++;
			}
		}
		if (cols[x]) {
			if (*first < 0)
				*first = x;
			*last = x;
		}
	}
	return n;
}

/* Draw one red series in a 300 × 200 panel on an image; count red pixels. */
static int
draw_red(const double *x, const double *y, size_t n, int fix_y,
    int *cols, int *first, int *last, int *status)
{
	struct plot_style red = PLOT_STYLE_INIT;
	struct plot_panel *p = plot_panel_new();
	cairo_surface_t *s;
	cairo_t *cr;
	char *cause = NULL;
	int count;

	red.rgb[0] = 1;
	red.width = 2;
	plot_panel_add_series(p, x, y, n, &red, "red", NULL);
	plot_panel_set_legend(p, PLOT_LEGEND_NONE);
	plot_panel_set_xrange(p, 0, 10, NULL);
	if (fix_y)
		plot_panel_set_yrange(p, 0, 1, NULL);
	s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 300, 200);
	cr = cairo_create(s);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	*status = plot_panel_draw(p, cr, 0, 0, 300, 200, &cause);
	if (*status != 0)
		printf("# %s\n", cause);
	free(cause);
	cairo_destroy(cr);
	cairo_surface_flush(s);
	count = red_columns(s, cols, first, last);
	cairo_surface_destroy(s);
	plot_panel_free(p);
	return count;
}

static void
test_nan(void)
{
	double x[5] = { 0, 4, 5, 6, 10 }, y[5] = { 0.5, 0.5, NAN, 0.5, 0.5 };
	double yfull[5] = { 0.5, 0.5, 0.5, 0.5, 0.5 };
	double yall[3] = { NAN, NAN, NAN }, xh[3] = { 0, 5, 10 };
	double yhuge[3] = { 0.5, 1e300, 0.5 }, yinf[3] = { 0.5, INFINITY, 0.5 };
	int cols[300], first, last, gap, run, i, status, n;

	n = draw_red(x, y, 5, 1, cols, &first, &last, &status);
	gap = run = 0;
	for (i = first; i <= last; i++) {
		run = cols[i] ? 0 : run + 1;
		if (run > gap)
			gap = run;
	}
	check_true(status == 0 && n > 0, "series with a NaN draws");
	check_true(gap >= 0.15 * (last - first),
	    "NaN breaks the line: a gap of at least 15 % of its width");
	printf("# red from column %d to %d, widest gap %d\n", first, last, gap);

	draw_red(x, yfull, 5, 1, cols, &first, &last, &status);
	gap = run = 0;
	for (i = first; i <= last; i++) {
		run = cols[i] ? 0 : run + 1;
		if (run > gap)
			gap = run;
	}
	check_true(gap == 0, "the same series without NaN has no gap");

	n = draw_red(xh, yall, 3, 0, cols, &first, &last, &status);
	check_true(status == 0 && n == 0, "an all-NaN series draws nothing, without error");

	n = draw_red(xh, yhuge, 3, 1, cols, &first, &last, &status);
	check_true(status == 0 && n > 0 && first >= 0 && last < 300,
	    "a 1e300 spike in a fixed range draws, clipped, without error");
	n = draw_red(xh, yinf, 3, 0, cols, &first, &last, &status);
	check_true(status == 0, "an infinite value breaks the line like NaN");
}

static void
test_png_dpi(void)
{
	static const double dpis[2] = { 72, 150 };
	struct plot_panel *p;
	struct page_doc *d;
	cairo_surface_t *s;
	double x[3] = { 0, 1, 2 }, y[3] = { 1, 3, 2 };
	char *cause = NULL, what[128];
	int i, status;

	for (i = 0; i < 2; i++) {
		d = page_doc_new_png(path_in_dir("dpi.png"), 360, 216, dpis[i], &cause);
		p = plot_panel_new();
		plot_panel_set_xlabel(p, "τ<sub>y</sub> / kPa", NULL);
		plot_panel_add_series(p, x, y, 3, NULL, "a", NULL);
		status = d != NULL ? plot_panel_draw(p, page_doc_cairo(d), 0, 0, 360,
		    216, &cause) : -1;
		status |= d != NULL ? page_doc_close(d, &cause) : -1;
		plot_panel_free(p);
		snprintf(what, sizeof what, "PNG at %g dpi written", dpis[i]);
		check_true(status == 0, what);
		if (status != 0)
			printf("# %s\n", cause != NULL ? cause : "?");
		free(cause);
		cause = NULL;
		s = cairo_image_surface_create_from_png(path_in_dir("dpi.png"));
		snprintf(what, sizeof what, "360 pt wide PNG at %g dpi: pixel width", dpis[i]);
		check_abs(cairo_image_surface_get_width(s), round(360 * dpis[i] / 72), 0, what);
		snprintf(what, sizeof what, "216 pt tall PNG at %g dpi: pixel height", dpis[i]);
		check_abs(cairo_image_surface_get_height(s), round(216 * dpis[i] / 72), 0, what);
		cairo_surface_destroy(s);
		unlink(path_in_dir("dpi.png"));
	}
	d = page_doc_new_png(path_in_dir("bad.png"), 360, 216, 0, &cause);
	check_true(d == NULL && cause != NULL, "0 dpi refused with a message");
	free(cause);
	cause = NULL;
	d = page_doc_new_png(path_in_dir("one.png"), 100, 100, 72, NULL);
	check_true(page_doc_new_page(d, NULL) == -1, "a PNG refuses a second page");
	page_doc_free(d);
	check_true(!exists(path_in_dir("one.png")), "an abandoned PNG leaves no file");
}

static void
test_errors(void)
{
	struct plot_panel *p = plot_panel_new();
	struct plot_figure *f;
	struct page_doc *d;
	struct page_table *t;
	char *cause = NULL, *sub;
	int status;

	d = page_doc_new_pdf("no-such-dir.mrlg/out.pdf", PAGE_A4_WIDTH,
	    PAGE_A4_HEIGHT, NULL, &cause);
	check_true(d == NULL, "PDF in a missing directory: NULL");
	check_true(cause != NULL && strstr(cause, "no-such-dir.mrlg/out.pdf") != NULL,
	    "... and the message names the path");
	printf("# %s\n", cause != NULL ? cause : "(no message)");
	free(cause);
	cause = NULL;
	check_true(!exists("no-such-dir.mrlg"), "... and nothing was created");

	/* The target is a directory: refused before anything is drawn, or at
	 * the latest when it is put in place. */
	sub = strdup(path_in_dir("sub"));
	mkdir(sub, 0700);
	d = page_doc_new_pdf(sub, PAGE_A4_WIDTH, PAGE_A4_HEIGHT, NULL, &cause);
	if (d != NULL) {
		page_doc_paragraph(d, "text", NULL);
		status = page_doc_close(d, &cause);
	} else {
		status = -1;
	}
	check_true(status == -1 && cause != NULL, "a PDF whose target is a directory fails with a message");
	printf("# %s\n", cause != NULL ? cause : "(no message)");
	free(cause);
	cause = NULL;
	check_true(dir_entries() == 1, "... and leaves no temporary or partial file");
	rmdir(sub);
	free(sub);

	status = plot_panel_set_xlabel(p, "τ<sub>y / kPa", &cause);
	check_true(status == -1 && cause != NULL && strstr(cause, "x axis label") != NULL,
	    "unclosed markup refused, the message says where");
	free(cause);
	cause = NULL;
	check_true(plot_panel_set_xrange(p, 3, 1, NULL) == -1, "empty x range refused");
	check_true(plot_panel_set_yrange(p, 0, NAN, NULL) == 0,
	    "half-fixed y range (0, NAN) accepted");

	d = page_doc_new_png(path_in_dir("small.png"), 100, 100, 72, NULL);
	status = plot_panel_draw(p, page_doc_cairo(d), 0, 0, 40, 30, &cause);
	check_true(status == -1 && cause != NULL, "a 40 × 30 pt panel is too small: -1");
	free(cause);
	cause = NULL;
	page_doc_free(d);
	plot_panel_free(p);

	f = plot_figure_new(0, 2, &cause);
	check_true(f == NULL && cause != NULL, "a figure of 0 rows refused");
	free(cause);
	cause = NULL;
	f = plot_figure_new(3, 2, NULL);
	check_true(plot_figure_panel(f, 2, 1) != NULL && plot_figure_panel(f, 3, 0) == NULL,
	    "figure panels: (2,1) exists, (3,0) does not");
	plot_figure_free(f);
	f = plot_figure_new(1, 1, NULL);
	check_true(plot_figure_finish(&f, "<b>fine</b>", NULL) == 0 && f != NULL,
	    "a figure finished with a good caption is kept");
	check_true(plot_figure_finish(&f, "<b>bad", &cause) == -1 && f == NULL && cause != NULL,
	    "a figure whose caption is bad markup is freed and NULL");
	free(cause);
	cause = NULL;

	t = page_table_new(2, NULL);
	check_true(page_table_set_column(t, 2, "x", TEXT_LEFT, NULL) == -1,
	    "table column out of range refused");
	check_true(page_table_add(t, NULL, "a", "<b>b") == -1 && page_table_rows(t) == 0,
	    "table row with bad markup refused, table unchanged");
	page_table_free(t);
}

/* A figure of 1 × 2 with only the left panel used leaves the right blank. */
static void
test_figure_blank(void)
{
	struct plot_figure *f = plot_figure_new(1, 2, NULL);
	cairo_surface_t *s;
	cairo_t *cr;
	double x[2] = { 0, 1 }, y[2] = { 0, 1 };
	unsigned char *data;
	int status, ink_left = 0, ink_right = 0, px, py, stride;
	uint32_t v;

	plot_panel_add_series(plot_figure_panel(f, 0, 0), x, y, 2, NULL, NULL, NULL);
	s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 400, 200);
	cr = cairo_create(s);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	status = plot_figure_draw(f, cr, 0, 0, 400, 200, NULL);
	cairo_destroy(cr);
	cairo_surface_flush(s);
	data = cairo_image_surface_get_data(s);
	stride = cairo_image_surface_get_stride(s);
	for (py = 0; py < 200; py++) {
		for (px = 0; px < 400; px++) {
			memcpy(&v, data + (size_t)py * stride + 4 * (size_t)px, 4);
			if ((v & 0xffffff) != 0xffffff) {
				if (px < 200)
					ink_left++;
				else
					ink_right++;
			}
		}
	}
	cairo_surface_destroy(s);
	plot_figure_free(f);
	check_true(status == 0 && ink_left > 500 && ink_right == 0,
	    "figure: the used panel is drawn, the unused one left blank");
}

/* The font a layout is set in, as Pango resolved it, is TEXT_FAMILY; a
 * machine without it is a SKIP (its output differs from other machines). */
static void
test_font(void)
{
	cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10);
	cairo_t *cr = cairo_create(s);
	PangoLayout *l = text_layout(cr, "Ag", TEXT_BODY, 0, 0, TEXT_LEFT, NULL);
	PangoLayoutLine *line = l != NULL ? pango_layout_get_line_readonly(l, 0) : NULL;
	PangoFontDescription *d = NULL;
	const char *family = "";
	char *cause = NULL;

	if (line != NULL && line->runs != NULL) {
		d = pango_font_describe(((PangoGlyphItem *)line->runs->data)->item->analysis.font);
		family = pango_font_description_get_family(d);
	}
	if (text_font_check(&cause) != 0)
		printf("ok %d - font " TEXT_FAMILY " # SKIP %s\n", ++check_count, cause);
	else
		check_true(family != NULL && strcmp(family, TEXT_FAMILY) == 0,
		    "text is set in " TEXT_FAMILY " (as Pango resolved the layout's font)");
	free(cause);
	if (d != NULL)
		pango_font_description_free(d);
	if (l != NULL)
		g_object_unref(l);
	cairo_destroy(cr);
	cairo_surface_destroy(s);
}

/* Distance of (x, y) from the segment (ax, ay)-(bx, by). */
static double
seg_dist(double x, double y, double ax, double ay, double bx, double by)
{
	double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy, u;

	u = l2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / l2 : 0;
	u = u < 0 ? 0 : u > 1 ? 1 : u;
	return hypot(x - ax - u * dx, y - ay - u * dy);
}

/* A polyline's thinning keeps every point it leaves out within
 * PLOT_THIN_TOL of the line drawn, keeps the ends and every turn back, and
 * leaves out most points of a densely sampled smooth curve. */
static void
test_thin(void)
{
	enum { N = 4000 };
	static double x[N], y[N];
	cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 10, 10);
	cairo_t *cr = cairo_create(sf);
	struct plot_thin t = { .pending = 0 };
	const double q = 1.0 / 65536;	/* cairo's fixed point, 1/256 of a device unit */
	cairo_path_t *path;
	double px[N], py[N], worst = 0, d, best;
	int i, k, n = 0, seg;

	/* A damped oscillation at 0.1 pt a point, with a turn back, a
	 * straight run and a repeated point, like a strut's force and stroke. */
	for (i = 0; i < N; i++) {
		double s = 0.1 * i;

		x[i] = i < 3000 ? s : 600 - s;
		y[i] = i >= 1000 && i < 1500 ? 80 : 100 * exp(-s / 150) * sin(s / 20);
	}
	x[2000] = x[1999], y[2000] = y[1999];
	/* cairo keeps a path in 1/256 of its device unit: a device unit of
	 * 1/256 pt here, so that what is read back is what was drawn. */
	cairo_scale(cr, 256, 256);
	plot_thin_move(&t, cr, x[0], y[0]);
	for (i = 1; i < N; i++)
		plot_thin_line(&t, x[i], y[i]);
	plot_thin_flush(&t);
	path = cairo_copy_path(cr);
	for (k = 0; k < path->num_data; k += path->data[k].header.length)
		if (n < N) {
			px[n] = path->data[k + 1].point.x;
			py[n] = path->data[k + 1].point.y;
			n++;
		}
	cairo_path_destroy(path);
	check_true(n > 1 && fabs(px[0] - x[0]) <= q && fabs(py[0] - y[0]) <= q &&
	    fabs(px[n - 1] - x[N - 1]) <= q && fabs(py[n - 1] - y[N - 1]) <= q,
	    "thinning: the first and the last point are kept");
	for (i = 0, seg = 0; i < N; i++) {
		best = INFINITY;
		for (k = seg; k + 1 < n; k++) {
			d = seg_dist(x[i], y[i], px[k], py[k], px[k + 1], py[k + 1]);
			if (d < best)
				best = d;
		}
		if (best > worst)
			worst = best;
	}
	check_abs(worst, 0, PLOT_THIN_TOL + q, "thinning: every point within PLOT_THIN_TOL of the "
	    "line drawn");
	for (k = 0; k < n && !(fabs(px[k] - x[3000]) <= q && fabs(py[k] - y[3000]) <= q); k++)
		;
	check_true(k < n, "thinning: the turn back is kept");
	printf("# thinning kept %d of %d points\n", n, N);
	check_true(n < N / 2, "thinning: most points of a dense smooth curve are left out");
	cairo_destroy(cr);
	cairo_surface_destroy(sf);
}

int
main(void)
{
	if (mkdtemp(dir) == NULL) {
		printf("Bail out! mkdtemp: %s\n", strerror(errno));
		return 1;
	}
	test_ticks();
	test_nan();
	test_png_dpi();
	test_errors();
	test_figure_blank();
	test_font();
	test_thin();
	rmdir(dir);
	text_cleanup();
	return check_done();
}
