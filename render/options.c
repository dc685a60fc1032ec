/* options.c - the option table of mrlg-report and its parser. */
#include <config.h>

#include <getopt.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "options.h"

enum {
	O_OUTPUT = 'o', O_QUIET = 'q', O_HELP = 'h', O_VERSION = 'V',
	O_SUMMARY = 256, O_TABLE, O_SET, O_SWEEP, O_FORMAT, O_FIGURE, O_DPI, O_DATA,
	O_CHECK, O_KEYS, O_SERIES, O_FIT,
};

/* One option: getopt's view of it and what --help says. */
struct opt_def {
	const char *name;
	int has_arg;
	int id;
	const char *arg;	/* metavariable, NULL if none */
	const char *help;
};

static const struct opt_def opt_table[] = {
	{ "output", required_argument, O_OUTPUT, "PATH", "write to PATH: .pdf .png .xlsx .csv, or a directory DIR/ (repeatable)" },
	{ "format", required_argument, O_FORMAT, "LIST", "kinds written into a directory or device: pdf,png,xlsx,csv (default pdf)" },
	{ "figure", required_argument, O_FIGURE, "N", "one figure only: 7, 8, 9, 10, 11, failsafe or cert (with a certification basis)" },
	{ "dpi", required_argument, O_DPI, "N", "resolution of PNG output, 36-1200 (default 150)" },
	{ "series", required_argument, O_SERIES, "FILE.csv", "the worst case's time series, with units (-o FILE.csv --data worst)" },
	{ "data", required_argument, O_DATA, "WHAT", "one CSV table only: summary, table1, table2, fig8, metrics, series, worst, requirements, certification, measured" },
	{ "set", required_argument, O_SET, "KEY=VALUE", "override a case value, e.g. valve.h=0.6mm (repeatable)" },
	{ "fit", required_argument, O_FIT, "KEY[,KEY...]", "identify these case keys from the measured tests (as measurement.fit)" },
	{ "sweep", required_argument, O_SWEEP, "KEY=FROM:TO:STEP", "run the case at each point; one table row per point" },
	{ "summary", no_argument, O_SUMMARY, NULL, "print every result as key, value, SI unit" },
	{ "table", required_argument, O_TABLE, "1|2", "print Table 1 (inputs) or Table 2 (valve)" },
	{ "keys", no_argument, O_KEYS, NULL, "list every case-file key with its unit, default and range" },
	{ "check", no_argument, O_CHECK, NULL, "exit 3 if a requirement of the design is not met; print those not met and the conditional ones" },
	{ "quiet", no_argument, O_QUIET, NULL, "no progress or notes on standard error" },
	{ "help", no_argument, O_HELP, NULL, "print this help" },
	{ "version", no_argument, O_VERSION, NULL, "print the version" },
};
#define N_OPTS (sizeof opt_table / sizeof opt_table[0])

static const struct { const char *ext; unsigned kind; } kinds[] = {
	{ "pdf", OUT_PDF }, { "png", OUT_PNG }, { "xlsx", OUT_XLSX }, { "csv", OUT_CSV },
};

static const struct { const char *name; enum figure_id id; } figures[] = {
	{ "7", FIG_7 }, { "8", FIG_8 }, { "9", FIG_9 }, { "10", FIG_10 }, { "11", FIG_11 },
	{ "failsafe", FIG_FAILSAFE }, { "cert", FIG_CERT },
};

static const struct { const char *name; enum csv_data data; } datas[] = {
	{ "summary", CSV_SUMMARY }, { "table1", CSV_TABLE1 }, { "table2", CSV_TABLE2 },
	{ "fig8", CSV_FIG8 }, { "metrics", CSV_METRICS }, { "series", CSV_SERIES },
	{ "worst", CSV_WORST }, { "requirements", CSV_REQUIREMENTS },
	{ "certification", CSV_CERTIFICATION }, { "measured", CSV_MEASURED },
};

void
options_usage(FILE *fp)
{
	char left[64];
	size_t i;

	fprintf(fp, "usage: mrlg-report [OPTION]... [CASE]...\n"
	    "Runs the MR landing-gear design flow on each CASE (default: the built-in I-23\n"
	    "case) and writes its design review; without -o, prints the summary.\n\n");
	for (i = 0; i < N_OPTS; i++) {
		/* "-o, --output PATH" or "    --set KEY=VALUE" */
		if (opt_table[i].id < 256)
			snprintf(left, sizeof left, "-%c, --%s%s%s", opt_table[i].id,
			    opt_table[i].name, opt_table[i].arg ? " " : "",
			    opt_table[i].arg ? opt_table[i].arg : "");
		else
			snprintf(left, sizeof left, "    --%s%s%s", opt_table[i].name,
			    opt_table[i].arg ? " " : "", opt_table[i].arg ? opt_table[i].arg : "");
		fprintf(fp, "  %-26s %s\n", left, opt_table[i].help);
	}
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
	for (i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
		if (strcasecmp(dot + 1, kinds[i].ext) == 0)
			return kinds[i].kind;
	return 0;
}

const char *
options_kind_ext(unsigned kind)
{
	size_t i;

	for (i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
		if (kinds[i].kind == kind)
			return kinds[i].ext;
	return "?";
}

const char *
options_figure_name(enum figure_id id)
{
	size_t i;

	for (i = 0; i < sizeof figures / sizeof figures[0]; i++)
		if (figures[i].id == id)
			return figures[i].name;
	return "?";
}

static int
bad(const char *opt, const char *arg, const char *why)
{
	fprintf(stderr, "mrlg-report: --%s %s: %s\n", opt, arg, why);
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
		for (k = 0, i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
			if (strcasecmp(tok, kinds[i].ext) == 0)
				k = kinds[i].kind;
		if (k == 0)
			return bad("format", arg, "expected pdf, png, xlsx or csv, comma-separated");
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
	char *end;
	long v;
	size_t i;
	int ch, found;

	memset(o, 0, sizeof *o);
	o->dpi = 150;
	memset(longopts, 0, sizeof longopts);
	for (i = 0; i < N_OPTS; i++) {
		longopts[i].name = opt_table[i].name;
		longopts[i].has_arg = opt_table[i].has_arg;
		longopts[i].val = opt_table[i].id;
	}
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
			for (found = 0, i = 0; i < sizeof figures / sizeof figures[0]; i++)
				if (strcasecmp(optarg, figures[i].name) == 0) {
					o->figure = figures[i].id;
					found = 1;
				}
			if (!found)
				return bad("figure", optarg, "expected 7, 8, 9, 10, 11, failsafe or cert");
			break;
		case O_DPI:
			v = strtol(optarg, &end, 10);
			if (end == optarg || *end != '\0' || v < 36 || v > 1200)
				return bad("dpi", optarg, "expected a whole number from 36 to 1200");
			o->dpi = (int)v;
			break;
		case O_DATA:
			for (found = 0, i = 0; i < sizeof datas / sizeof datas[0]; i++)
				if (strcasecmp(optarg, datas[i].name) == 0) {
					o->data = datas[i].data;
					found = 1;
				}
			if (!found)
				return bad("data", optarg,
				    "expected summary, table1, table2, fig8, metrics, series, worst, "
				    "requirements, certification or measured");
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
		case O_KEYS:
			o->keys = 1;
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
	for (; optind < argc; optind++)
		if (push(o->cases, &o->n_cases, argv[optind], "cases") != 0)
			return -1;
	if ((o->summary || o->table) && o->n_outputs > 0) {
		fprintf(stderr, "mrlg-report: --summary and --table print to standard output; "
		    "they do not go with -o\n");
		return -1;
	}
	if (o->summary && o->table) {
		fprintf(stderr, "mrlg-report: --summary or --table, not both\n");
		return -1;
	}
	return 0;
}
