/* mrlg-survey-plot.c - the histograms that mrlg-survey --stats --histogram
 * writes (CSV: column,unit,bin,from,to,count), drawn as a PNG or PDF with
 * the report's plot module: one panel per column (or the columns asked
 * for), the counts as a step outline over the bins.  A program of its own
 * so that mrlg-survey links no cairo or pango; the numbers are the CSV's,
 * shown, not worked out again. */
#include <config.h>

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "opt-table.h"
#include "page.h"
#include "plot.h"

#define MAX_COLUMNS	64	/* columns a histogram file may hold */
#define MAX_ASKED	16	/* --column options */
#define PANEL_HEIGHT	190.0	/* pt, one row of panels */

/* One column's histogram: bins [from[i], to[i]) with count[i] landings. */
struct hist {
	char name[128];
	char unit[64];
	size_t n, alloc;
	double *from, *to, *count;
};

struct hists {
	struct hist h[MAX_COLUMNS];
	int n;
};

static void
hists_free(struct hists *hs)
{
	int i;

	for (i = 0; i < hs->n; i++) {
		free(hs->h[i].from);
		free(hs->h[i].to);
		free(hs->h[i].count);
	}
	hs->n = 0;
}

/* A field of the comma-separated line at *p into buf (at most size - 1
 * bytes); -1 if it is too long or the line ends early. */
static int
field(char **p, char *buf, size_t size, int last)
{
	size_t n = strcspn(*p, last ? "\n" : ",\n");

	if (n >= size || (!last && (*p)[n] != ','))
		return -1;
	memcpy(buf, *p, n);
	buf[n] = '\0';
	*p += n + ((*p)[n] != '\0');
	return 0;
}

/* A number field: finite, and the whole field. */
static int
number(const char *s, double *v)
{
	char *end;

	errno = 0;
	*v = strtod(s, &end);
	return s[0] != '\0' && *end == '\0' && errno == 0 && isfinite(*v) ? 0 : -1;
}

/* The histogram of column name, added if new. */
static struct hist *
hist_of(struct hists *hs, const char *name, const char *unit)
{
	int i;

	for (i = 0; i < hs->n; i++)
		if (strcmp(hs->h[i].name, name) == 0)
			return strcmp(hs->h[i].unit, unit) == 0 ? &hs->h[i] : NULL;
	if (hs->n == MAX_COLUMNS)
		return NULL;
	memset(&hs->h[hs->n], 0, sizeof hs->h[hs->n]);
	snprintf(hs->h[hs->n].name, sizeof hs->h[hs->n].name, "%s", name);
	snprintf(hs->h[hs->n].unit, sizeof hs->h[hs->n].unit, "%s", unit);
	return &hs->h[hs->n++];
}

static int
hist_push(struct hist *h, double from, double to, double count)
{
	if (h->n == h->alloc) {
		size_t n = h->alloc ? 2 * h->alloc : 64;
		double *a = realloc(h->from, n * sizeof *a), *b, *c;

		if (a == NULL)
			return -1;
		h->from = a;
		if ((b = realloc(h->to, n * sizeof *b)) == NULL)
			return -1;
		h->to = b;
		if ((c = realloc(h->count, n * sizeof *c)) == NULL)
			return -1;
		h->count = c;
		h->alloc = n;
	}
	h->from[h->n] = from;
	h->to[h->n] = to;
	h->count[h->n] = count;
	h->n++;
	return 0;
}

/* Read path into hs; -1 with *cause naming path:line and what is wrong. */
static int
hists_read(struct hists *hs, const char *path, char **cause)
{
	static const char header[] = "column,unit,bin,from,to,count";
	char line[1024], name[128], unit[64], bin[32], from[64], to[64], count[64], *p;
	double v[4];
	struct hist *h;
	unsigned long ln = 0;
	FILE *fp = fopen(path, "r");

	memset(hs, 0, sizeof *hs);
	if (fp == NULL)
		return mrlg_error(cause, "%s: %s", path, strerror(errno));
	while (fgets(line, sizeof line, fp) != NULL) {
		ln++;
		if (strchr(line, '\n') == NULL && !feof(fp)) {
			fclose(fp);
			return mrlg_error(cause, "%s:%lu: line too long", path, ln);
		}
		line[strcspn(line, "\r\n")] = '\0';
		if (ln == 1) {
			if (strcmp(line, header) == 0)
				continue;
			fclose(fp);
			return mrlg_error(cause, "%s:1: not a histogram of mrlg-survey --stats "
			    "(the header must be %s)", path, header);
		}
		p = line;
		if (field(&p, name, sizeof name, 0) || field(&p, unit, sizeof unit, 0) ||
		    field(&p, bin, sizeof bin, 0) || field(&p, from, sizeof from, 0) ||
		    field(&p, to, sizeof to, 0) || field(&p, count, sizeof count, 1) ||
		    name[0] == '\0') {
			fclose(fp);
			return mrlg_error(cause, "%s:%lu: expected 6 fields: column,unit,bin,from,"
			    "to,count", path, ln);
		}
		if (number(bin, &v[0]) || number(from, &v[1]) || number(to, &v[2]) ||
		    number(count, &v[3]) || v[3] < 0 || v[2] < v[1]) {
			fclose(fp);
			return mrlg_error(cause, "%s:%lu: bin, from, to and count must be finite "
			    "numbers, count >= 0 and from <= to", path, ln);
		}
		if ((h = hist_of(hs, name, unit)) == NULL || v[0] != (double)h->n) {
			fclose(fp);
			return mrlg_error(cause, "%s:%lu: %s: bins out of order, a unit that "
			    "changes, or more than %d columns", path, ln, name, MAX_COLUMNS);
		}
		if (hist_push(h, v[1], v[2], v[3]) != 0) {
			fclose(fp);
			return mrlg_error(cause, "out of memory");
		}
	}
	if (ferror(fp)) {
		fclose(fp);
		return mrlg_error(cause, "%s: read error", path);
	}
	fclose(fp);
	if (hs->n == 0)
		return mrlg_error(cause, "%s: no histogram in it", path);
	return 0;
}

/* text as Pango markup (the labels are markup): & < > escaped, into buf. */
static const char *
markup(const char *text, char *buf, size_t size)
{
	size_t k = 0;
	const char *rep;

	for (; *text != '\0' && k + 6 < size; text++) {
		rep = *text == '&' ? "&amp;" : *text == '<' ? "&lt;" : *text == '>' ? "&gt;" : NULL;
		if (rep != NULL) {
			memcpy(buf + k, rep, strlen(rep));
			k += strlen(rep);
		} else {
			buf[k++] = *text;
		}
	}
	buf[k] = '\0';
	return buf;
}

/* One panel: the counts of h as a step outline from the axis up and back. */
static int
panel_fill(struct plot_panel *p, const struct hist *h, char **cause)
{
	size_t n = 2 * h->n + 2, i, k = 0;
	double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
	char label[1100], name[512], unit[512];
	int rc;

	if (x == NULL || y == NULL) {
		free(x);
		free(y);
		return mrlg_error(cause, "out of memory");
	}
	x[k] = h->from[0];
	y[k++] = 0;
	for (i = 0; i < h->n; i++) {
		x[k] = h->from[i];
		y[k++] = h->count[i];
		x[k] = h->to[i];
		y[k++] = h->count[i];
	}
	x[k] = h->to[h->n - 1];
	y[k++] = 0;
	markup(h->name, name, sizeof name);
	snprintf(label, sizeof label, "%s / %s", name, markup(h->unit[0] ? h->unit : "1", unit,
	    sizeof unit));
	rc = plot_panel_set_title(p, name, cause) || plot_panel_set_xlabel(p, label, cause) ||
	    plot_panel_set_ylabel(p, "landings", cause) ||
	    plot_panel_set_yrange(p, 0, NAN, cause) ||
	    plot_panel_add_series(p, x, y, k, NULL, NULL, cause);
	if (rc == 0 && x[0] == x[k - 1])
		rc = plot_panel_set_xrange(p, x[0] - 0.5, x[0] + 0.5, cause);
	plot_panel_set_legend(p, PLOT_LEGEND_NONE);
	free(x);
	free(y);
	return rc ? -1 : 0;
}

/* Draw the histograms picked[0 .. n) of hs into path (.pdf or .png). */
static int
draw(const struct hists *hs, const int *picked, int n, const char *path, int dpi,
    char **cause)
{
	int cols = n > 1 ? 2 : 1, rows = (n + cols - 1) / cols, i, pdf, rc;
	size_t len = strlen(path);
	double w = PAGE_A4_WIDTH - 2 * PAGE_MARGIN, h = rows * PANEL_HEIGHT;
	struct plot_figure *fig = plot_figure_new(rows, cols, cause);

	if (fig == NULL)
		return -1;
	for (i = 0; i < n; i++)
		if (panel_fill(plot_figure_panel(fig, i / cols, i % cols), &hs->h[picked[i]],
		    cause) != 0) {
			plot_figure_free(fig);
			return -1;
		}
	pdf = len >= 4 && strcmp(path + len - 4, ".pdf") == 0;
	rc = page_figure_write(path, pdf, fig, w, h, dpi, "Survey histograms", cause);
	plot_figure_free(fig);
	return rc;
}

enum { O_OUTPUT = 'o', O_HELP = 'h', O_VERSION = 'V', O_COLUMN = 256, O_DPI };

static void
dpi_choices(char *buf, size_t size)
{
	snprintf(buf, size, "%d-%d (default %d)", PAGE_DPI_MIN, PAGE_DPI_MAX, PAGE_DPI_DEFAULT);
}

/* The options: the parser and --help read this. */
static const struct opt_def opt_table[] = {
	{ "output", required_argument, O_OUTPUT, "FILE", "the PNG (or, ending in .pdf, the PDF) to write", NULL },
	{ "column", required_argument, O_COLUMN, "NAME", "only this column (repeatable; default every column)", NULL },
	{ "dpi", required_argument, O_DPI, "N", "PNG resolution:", dpi_choices },
	{ "help", no_argument, O_HELP, NULL, "print this help", NULL },
	{ "version", no_argument, O_VERSION, NULL, "print the version", NULL },
};
#define N_OPTS (sizeof opt_table / sizeof opt_table[0])

static void
usage(FILE *fp)
{
	fprintf(fp, "usage: mrlg-survey-plot -o FILE.png|FILE.pdf [--column NAME]... [--dpi N] "
	    "HISTOGRAM.csv\n"
	    "Draws the histograms of mrlg-survey --stats --histogram HISTOGRAM.csv.\n");
	opt_table_usage(fp, opt_table, N_OPTS, 22);
}

int
main(int argc, char **argv)
{
	struct option lopts[N_OPTS + 1];
	const char *out = NULL, *asked[MAX_ASKED];
	struct hists hs;
	int picked[MAX_COLUMNS], n_asked = 0, n = 0, dpi = PAGE_DPI_DEFAULT, c, i, j;
	char *cause = NULL;

	opt_table_longopts(opt_table, N_OPTS, lopts);
	while ((c = getopt_long(argc, argv, "o:hV", lopts, NULL)) != -1) {
		switch (c) {
		case O_OUTPUT:
			out = optarg;
			break;
		case O_COLUMN:
			if (n_asked == MAX_ASKED) {
				fprintf(stderr, "mrlg-survey-plot: --column: at most %d\n", MAX_ASKED);
				return 2;
			}
			asked[n_asked++] = optarg;
			break;
		case O_DPI:
			if (page_dpi_parse(optarg, &dpi) != 0) {
				fprintf(stderr, "mrlg-survey-plot: --dpi %s: must be a whole number "
				    "from %d to %d\n", optarg, PAGE_DPI_MIN, PAGE_DPI_MAX);
				return 2;
			}
			break;
		case O_HELP:
			usage(stdout);
			return 0;
		case O_VERSION:
			printf("mrlg-survey-plot %s\n", PACKAGE_VERSION);
			return 0;
		default:
			usage(stderr);
			return 2;
		}
	}
	if (out == NULL || optind != argc - 1) {
		usage(stderr);
		return 2;
	}
	if (hists_read(&hs, argv[optind], &cause) != 0) {
		fprintf(stderr, "mrlg-survey-plot: %s\n", cause);
		free(cause);
		return 1;
	}
	for (i = 0; i < (n_asked ? n_asked : hs.n); i++) {
		for (j = 0; j < hs.n && n_asked && strcmp(hs.h[j].name, asked[i]) != 0; j++)
			continue;
		if (j == hs.n) {
			fprintf(stderr, "mrlg-survey-plot: --column %s: no such column in %s\n",
			    asked[i], argv[optind]);
			hists_free(&hs);
			return 1;
		}
		picked[n++] = n_asked ? j : i;
	}
	if (draw(&hs, picked, n, out, dpi, &cause) != 0) {
		fprintf(stderr, "mrlg-survey-plot: %s\n", cause ? cause : "failed");
		free(cause);
		hists_free(&hs);
		return 1;
	}
	hists_free(&hs);
	return 0;
}
