/* options.c - the option table of mrlg-report and its parser. */
#include <config.h>

#include <getopt.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "csv.h"
#include "opt-table.h"
#include "options.h"
#include "page.h"
#include "report-figures.h"

enum {
	O_OUTPUT = 'o', O_QUIET = 'q', O_HELP = 'h', O_VERSION = 'V',
	O_SUMMARY = 256, O_TABLE, O_SET, O_SWEEP, O_FORMAT, O_FIGURE, O_DPI, O_DATA,
	O_CHECK, O_KEYS, O_SERIES, O_FIT, O_STDIN_NAME, O_NO_ENVELOPE,
};

/* The choices of an option, from the table of what it names. */
static void figure_choices(char *buf, size_t size);
static void data_choices(char *buf, size_t size);
static void format_choices(char *buf, size_t size);
static void dpi_choices(char *buf, size_t size);

/* The options: the parser, --help and the error messages read this. */
static const struct opt_def opt_table[] = {
	{ "output", required_argument, O_OUTPUT, "PATH", "write to PATH: .pdf .png .xlsx .csv, or a directory DIR/ (repeatable)", NULL },
	{ "format", required_argument, O_FORMAT, "LIST", "kinds written into a directory or device (default pdf):", format_choices },
	{ "figure", required_argument, O_FIGURE, "N", "one figure only:", figure_choices },
	{ "dpi", required_argument, O_DPI, "N", "resolution of PNG output:", dpi_choices },
	{ "series", required_argument, O_SERIES, "FILE.csv", "the worst case's time series, with units (-o FILE.csv --data worst)", NULL },
	{ "data", required_argument, O_DATA, "WHAT", "one CSV table only:", data_choices },
	{ "set", required_argument, O_SET, "KEY=VALUE", "override a case value, e.g. valve.h=0.6mm (repeatable)", NULL },
	{ "fit", required_argument, O_FIT, "KEY[,KEY...]", "identify these case keys from the measured tests (as measurement.fit)", NULL },
	{ "sweep", required_argument, O_SWEEP, "KEY=FROM:TO:STEP", "run the case at each point; one table row per point", NULL },
	{ "summary", no_argument, O_SUMMARY, NULL, "print every result as key, value, SI unit", NULL },
	{ "table", required_argument, O_TABLE, "1|2", "print Table 1 (inputs) or Table 2 (valve)", NULL },
	{ "keys", no_argument, O_KEYS, NULL, "list every case-file key with its unit, default and range", NULL },
	{ "check", no_argument, O_CHECK, NULL, "exit 3 if a requirement of the design is not met; print those not met and the conditional ones", NULL },
	{ "no-envelope", no_argument, O_NO_ENVELOPE, NULL, "leave out the landing envelope and the coil-speed study (their figures, sheets, tables and envelope.* keys): quicker", NULL },
	{ "stdin-name", required_argument, O_STDIN_NAME, "FILE", "the case given as - (read from standard input) is named FILE: shown so, its data files read beside FILE", NULL },
	{ "quiet", no_argument, O_QUIET, NULL, "no progress or notes on standard error", NULL },
	{ "help", no_argument, O_HELP, NULL, "print this help", NULL },
	{ "version", no_argument, O_VERSION, NULL, "print the version", NULL },
};
#define N_OPTS (sizeof opt_table / sizeof opt_table[0])

static const struct { const char *ext; unsigned kind; } kinds[] = {
	{ "pdf", OUT_PDF }, { "png", OUT_PNG }, { "xlsx", OUT_XLSX }, { "csv", OUT_CSV },
};

#define N_KINDS (sizeof kinds / sizeof kinds[0])

/* The name of figure i of the figure table, NULL past its end. */
static const char *
figure_name(size_t i)
{
	size_t n;
	const struct figure_def *t = figures_table(&n);

	return i < n ? t[i].name : NULL;
}

static void
figure_choices(char *buf, size_t size)
{
	opt_join_names(buf, size, figure_name);
}

static void
data_choices(char *buf, size_t size)
{
	opt_join_names(buf, size, csv_data_name_at);
}

static void
format_choices(char *buf, size_t size)
{
	size_t i, used = 0;

	buf[0] = '\0';
	for (i = 0; i < N_KINDS && used < size; i++)
		used += (size_t)snprintf(buf + used, size - used, "%s%s", i ? "," : "",
		    kinds[i].ext);
}

static void
dpi_choices(char *buf, size_t size)
{
	snprintf(buf, size, "%d-%d (default %d)", PAGE_DPI_MIN, PAGE_DPI_MAX, PAGE_DPI_DEFAULT);
}

void
options_usage(FILE *fp)
{
	fprintf(fp, "usage: mrlg-report [OPTION]... [CASE]...\n"
	    "Runs the MR landing-gear design flow on each CASE (default: the built-in I-23\n"
	    "case) and writes its design review; without -o, prints the summary.\n\n");
	opt_table_usage(fp, opt_table, N_OPTS, 26);
	fprintf(fp, "\nExit status: 0 ok, 1 invalid case or arguments, 2 output failure,\n"
	    "3 a requirement not met (with --check).  See mrlg-report(1) and mrlg-case(5).\n");
}

unsigned
options_kind_of(const char *path)
{
	const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
	size_t i;

	if (dot == NULL || (slash != NULL && dot < slash))
		return 0;
	for (i = 0; i < N_KINDS; i++)
		if (strcasecmp(dot + 1, kinds[i].ext) == 0)
			return kinds[i].kind;
	return 0;
}

const char *
options_kind_ext(unsigned kind)
{
	size_t i;

	for (i = 0; i < N_KINDS; i++)
		if (kinds[i].kind == kind)
			return kinds[i].ext;
	return "?";
}

const char *
options_figure_name(enum figure_id id)
{
	const struct figure_def *d = figures_find(id);

	return d != NULL ? d->name : "?";
}

static int __attribute__((format(printf, 3, 4)))
bad(const char *opt, const char *arg, const char *fmt, ...)
{
	va_list ap;

	fprintf(stderr, "mrlg-report: --%s %s: ", opt, arg);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	return -1;
}

static int
parse_formats(const char *arg, unsigned *out)
{
	char buf[128], *tok, *save = NULL;
	unsigned k;
	size_t i;

	if (strlen(arg) >= sizeof buf)
		return bad("format", arg, "too long");
	strcpy(buf, arg);
	*out = 0;
	for (tok = strtok_r(buf, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save)) {
		for (k = 0, i = 0; i < N_KINDS; i++)
			if (strcasecmp(tok, kinds[i].ext) == 0)
				k = kinds[i].kind;
		if (k == 0) {
			char why[128];

			format_choices(why, sizeof why);
			return bad("format", arg, "expected one or more of %s, comma-separated", why);
		}
		*out |= k;
	}
	return *out ? 0 : bad("format", arg, "no format given");
}

/* "section.key=FROM:TO:STEP" */
static int
parse_sweep(const char *arg, struct sweep_spec *s)
{
	const char *eq = strchr(arg, '='), *c1, *c2;

	if (eq == NULL || eq == arg || (size_t)(eq - arg) >= sizeof s->key ||
	    (c1 = strchr(eq + 1, ':')) == NULL || (c2 = strchr(c1 + 1, ':')) == NULL ||
	    strchr(c2 + 1, ':') != NULL)
		return bad("sweep", arg, "expected section.key=FROM:TO:STEP");
	if ((size_t)(c1 - eq) > sizeof s->from || (size_t)(c2 - c1) > sizeof s->to ||
	    strlen(c2 + 1) >= sizeof s->step)
		return bad("sweep", arg, "too long");
	memcpy(s->key, arg, (size_t)(eq - arg));
	s->key[eq - arg] = '\0';
	memcpy(s->from, eq + 1, (size_t)(c1 - eq - 1));
	s->from[c1 - eq - 1] = '\0';
	memcpy(s->to, c1 + 1, (size_t)(c2 - c1 - 1));
	s->to[c2 - c1 - 1] = '\0';
	strcpy(s->step, c2 + 1);
	if (!*s->from || !*s->to || !*s->step)
		return bad("sweep", arg, "expected section.key=FROM:TO:STEP");
	return 0;
}

static int
push(const char **list, int *n, const char *v, const char *what)
{
	if (*n == OPT_LIST_MAX) {
		fprintf(stderr, "mrlg-report: more than %d %s\n", OPT_LIST_MAX, what);
		return -1;
	}
	list[(*n)++] = v;
	return 0;
}

int
options_parse(struct report_opts *o, int argc, char **argv)
{
	struct option longopts[N_OPTS + 1];
	const struct figure_def *fig;
	char choices[128];
	int ch;

	memset(o, 0, sizeof *o);
	o->dpi = PAGE_DPI_DEFAULT;
	opt_table_longopts(opt_table, N_OPTS, longopts);
	opterr = 0;
	while ((ch = getopt_long(argc, argv, ":o:qhV", longopts, NULL)) != -1) {
		switch (ch) {
		case O_OUTPUT:
			if (*optarg == '\0')
				return bad("output", "''", "empty path");
			if (push(o->outputs, &o->n_outputs, optarg, "outputs") != 0)
				return -1;
			break;
		case O_FORMAT:
			if (parse_formats(optarg, &o->formats) != 0)
				return -1;
			break;
		case O_FIGURE:
			if ((fig = figures_find_name(optarg)) == NULL) {
				figure_choices(choices, sizeof choices);
				return bad("figure", optarg, "expected %s", choices);
			}
			o->figure = fig->id;
			break;
		case O_DPI:
			if (page_dpi_parse(optarg, &o->dpi) != 0)
				return bad("dpi", optarg, "expected a whole number from %d to %d",
				    PAGE_DPI_MIN, PAGE_DPI_MAX);
			o->dpi_given = 1;
			break;
		case O_DATA:
			if (csv_data_find(optarg, &o->data) != 0) {
				data_choices(choices, sizeof choices);
				return bad("data", optarg, "expected %s", choices);
			}
			break;
		case O_SERIES:
			if (*optarg == '\0')
				return bad("series", "''", "empty path");
			if (push(o->outputs, &o->n_outputs, optarg, "outputs") != 0)
				return -1;
			o->data = CSV_WORST;
			break;
		case O_SET:
			if (push(o->sets, &o->n_sets, optarg, "--set options") != 0)
				return -1;
			break;
		case O_FIT:
			if (o->fit[0] != '\0')
				return bad("fit", optarg, "give the keys to fit in one --fit");
			if (*optarg == '\0' || strlen(optarg) + 17 > sizeof o->fit)
				return bad("fit", optarg, "expected KEY[,KEY...]");
			snprintf(o->fit, sizeof o->fit, "measurement.fit=%s", optarg);
			if (push(o->sets, &o->n_sets, o->fit, "--set options") != 0)
				return -1;
			break;
		case O_SWEEP:
			if (o->have_sweep) {
				fprintf(stderr, "mrlg-report: one --sweep at a time\n");
				return -1;
			}
			if (parse_sweep(optarg, &o->sweep) != 0)
				return -1;
			o->have_sweep = 1;
			break;
		case O_SUMMARY:
			o->summary = 1;
			break;
		case O_TABLE:
			if (strcmp(optarg, "1") != 0 && strcmp(optarg, "2") != 0)
				return bad("table", optarg, "expected 1 or 2");
			o->table = optarg[0] - '0';
			break;
		case O_CHECK:
			o->check = 1;
			break;
		case O_NO_ENVELOPE:
			o->no_envelope = 1;
			break;
		case O_KEYS:
			o->keys = 1;
			break;
		case O_STDIN_NAME:
			if (*optarg == '\0')
				return bad("stdin-name", "''", "empty name");
			o->stdin_name = optarg;
			break;
		case O_QUIET:
			o->quiet = 1;
			break;
		case O_HELP:
			options_usage(stdout);
			return 1;
		case O_VERSION:
			printf("mrlg-report %s\n", PACKAGE_VERSION);
			return 1;
		case ':':
			fprintf(stderr, "mrlg-report: %s needs an argument\n", argv[optind - 1]);
			return -1;
		default:
			fprintf(stderr, "mrlg-report: unknown option %s\n", argv[optind - 1]);
			fprintf(stderr, "Try 'mrlg-report --help'.\n");
			return -1;
		}
	}
	for (; optind < argc; optind++) {
		if (strcmp(argv[optind], "-") == 0 && o->have_stdin++) {
			fprintf(stderr, "mrlg-report: standard input (-) is one case, given twice\n");
			return -1;
		}
		if (push(o->cases, &o->n_cases, argv[optind], "cases") != 0)
			return -1;
	}
	if (o->stdin_name != NULL && !o->have_stdin) {
		fprintf(stderr, "mrlg-report: --stdin-name names the case read from standard "
		    "input, given as -\n");
		return -1;
	}
	if ((o->summary || o->table) && o->n_outputs > 0) {
		fprintf(stderr, "mrlg-report: --summary and --table print to standard output; "
		    "they do not go with -o\n");
		return -1;
	}
	if (o->summary && o->table) {
		fprintf(stderr, "mrlg-report: --summary or --table, not both\n");
		return -1;
	}
	/* An option that would be ignored is a mistake, not a no-op. */
	if (o->have_sweep && (o->summary || o->table || o->check)) {
		fprintf(stderr, "mrlg-report: --%s does not go with --sweep, which writes one "
		    "table row per point\n", o->summary ? "summary" : o->table ? "table" : "check");
		return -1;
	}
	return 0;
}
