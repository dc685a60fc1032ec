/* options.h - mrlg-report's command line: one table of options that the
 * parser, --help and the checks of mrlg-report(1) all read. */
#ifndef MRLG_OPTIONS_H
#define MRLG_OPTIONS_H

#include <stdio.h>

#define OPT_LIST_MAX 64		/* most --set, --sweep, -o or cases in one call */

/* The kinds of output file; a bit set of them for a directory. */
enum out_kind {
	OUT_PDF = 1 << 0,
	OUT_PNG = 1 << 1,
	OUT_XLSX = 1 << 2,
	OUT_CSV = 1 << 3,
};

/* One figure of the review, as --figure names it. */
enum figure_id {
	FIG_ALL = 0,
	FIG_7 = 7, FIG_8, FIG_9, FIG_10, FIG_11,
	FIG_FAILSAFE = 12,
	FIG_CERT = 13,		/* the drop cases of [certification] */
	FIG_ENVELOPE,		/* the landing envelope: peak force per strategy */
	FIG_GAIN,		/* the envelope: gain over the passive strut */
	FIG_DRIVES,		/* the plateau law under the two coil drives */
	FIG_COIL,		/* the coil-speed study */
};

/* What a CSV output holds (--data). */
enum csv_data {
	CSV_ALL = 0,
	CSV_SUMMARY, CSV_TABLE1, CSV_TABLE2, CSV_FIG8, CSV_METRICS, CSV_SERIES,
	CSV_WORST,	/* the worst case's time series alone (--series) */
	CSV_REQUIREMENTS,	/* the verdicts of requirements.h */
	CSV_CERTIFICATION,	/* the drop cases of [certification] */
	CSV_MEASURED,	/* the measured tests as used, with the simulation beside them */
	CSV_ENVELOPE,	/* the landing envelope: every point under every strategy */
	CSV_COIL_SPEED,	/* the coil-speed study of the plateau law */
};

/* A parsed --sweep section.key=FROM:TO:STEP (texts as given, with units). */
struct sweep_spec {
	char key[64];
	char from[64], to[64], step[64];
};

struct report_opts {
	int summary;			/* --summary */
	int table;			/* --table 1|2, 0 if not given */
	int keys;			/* --keys */
	int check;			/* --check */
	int no_envelope;		/* --no-envelope */
	int quiet;			/* --quiet */
	int dpi;			/* --dpi, default 150 */
	int dpi_given;			/* 1: --dpi was given */
	enum figure_id figure;		/* --figure */
	enum csv_data data;		/* --data */
	unsigned formats;		/* --format: enum out_kind bits, 0 if not given */
	const char *sets[OPT_LIST_MAX];	/* --set section.key=value, in order */
	int n_sets;
	char fit[256];			/* --fit as "measurement.fit=KEYS", in sets[] */
	struct sweep_spec sweep;	/* --sweep */
	int have_sweep;
	const char *outputs[OPT_LIST_MAX];	/* -o */
	int n_outputs;
	const char *cases[OPT_LIST_MAX];	/* case files ("-": standard input); none: the built-in case */
	int n_cases;
	int have_stdin;			/* 1: one of cases is "-" */
	const char *stdin_name;		/* --stdin-name: the name of "-", or NULL */
};

/* Parse argv into o.  Returns 0; 1 when --help or --version was answered
 * (exit 0); -1 after printing why the arguments are wrong (exit 1). */
int options_parse(struct report_opts *o, int argc, char **argv);

/* The usage text with every option of the table. */
void options_usage(FILE *fp);

/* The output kind of a file name's extension (".pdf" ...), or 0. */
unsigned options_kind_of(const char *path);

/* The extension of an output kind, without the dot. */
const char *options_kind_ext(unsigned kind);

/* The file-name part of a figure: "7" ... "11", "failsafe". */
const char *options_figure_name(enum figure_id id);

#endif
