/* mrlg-report - the headless design review: runs the design flow of one case
 * and prints or renders its results. */
#include <config.h>

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design.h"
#include "text-out.h"

#define MAX_SETS 64

enum { EXIT_INVALID = 1, EXIT_OUTPUT = 2 };

struct options {
	int summary;
	int table;
	int keys;
	const char *sets[MAX_SETS];	/* "section.key=value", applied together */
	int n_sets;
	const char *case_path;
};

static void
usage(FILE *fp)
{
	fprintf(fp, "usage: mrlg-report [--summary | --table 1|2 | --keys] [--set section.key=value]... [CASE]\n"
	    "Runs the MR landing-gear design flow on CASE (default: the built-in I-23 case).\n"
	    "See mrlg-report(1) and mrlg-case(5).\n");
}

static int
parse_options(int argc, char **argv, struct options *o)
{
	static const struct option longopts[] = {
		{ "summary", no_argument, NULL, 's' },
		{ "table", required_argument, NULL, 't' },
		{ "keys", no_argument, NULL, 'k' },
		{ "set", required_argument, NULL, 'S' },
		{ "help", no_argument, NULL, 'h' },
		{ "version", no_argument, NULL, 'V' },
		{ NULL, 0, NULL, 0 },
	};
	int ch;

	memset(o, 0, sizeof *o);
	while ((ch = getopt_long(argc, argv, "", longopts, NULL)) != -1) {
		switch (ch) {
		case 's':
			o->summary = 1;
			break;
		case 't':
			if (strcmp(optarg, "1") != 0 && strcmp(optarg, "2") != 0) {
				fprintf(stderr, "mrlg-report: --table: '%s' is not 1 or 2\n", optarg);
				return -1;
			}
			o->table = atoi(optarg);
			break;
		case 'k':
			o->keys = 1;
			break;
		case 'S':
			if (o->n_sets == MAX_SETS) {
				fprintf(stderr, "mrlg-report: more than %d --set options\n", MAX_SETS);
				return -1;
			}
			o->sets[o->n_sets++] = optarg;
			break;
		case 'h':
			usage(stdout);
			exit(0);
		case 'V':
			printf("mrlg-report %s\n", PACKAGE_VERSION);
			exit(0);
		default:
			usage(stderr);
			return -1;
		}
	}
	if (argc - optind > 1) {
		fprintf(stderr, "mrlg-report: one case at a time, got %d\n", argc - optind);
		return -1;
	}
	o->case_path = optind < argc ? argv[optind] : NULL;
	return 0;
}

int
main(int argc, char **argv)
{
	struct options o;
	struct mrlg_case c;
	struct mrlg_flow f;
	char *cause = NULL;
	int rc;

	if (parse_options(argc, argv, &o) != 0)
		return EXIT_INVALID;
	if (o.keys) {
		text_keys(stdout);
		return fflush(stdout) == 0 ? 0 : EXIT_OUTPUT;
	}
	rc = o.case_path ? mrlg_case_read_file(&c, o.case_path, &cause) :
	    mrlg_case_builtin(&c, &cause);
	if (rc != 0 || mrlg_case_set_all(&c, o.sets, (size_t)o.n_sets, &cause) != 0) {
		if (cause != NULL)
			fprintf(stderr, "mrlg-report: %s\n", cause);
		free(cause);
		return EXIT_INVALID;
	}
	if (o.table == 1) {
		text_table1(stdout, &c);
		return fflush(stdout) == 0 ? 0 : EXIT_OUTPUT;
	}
	if (mrlg_flow_run(&f, &c, NULL, &cause) != 0) {
		fprintf(stderr, "mrlg-report: %s\n", cause ? cause : "design flow failed");
		free(cause);
		mrlg_flow_free(&f);
		return EXIT_INVALID;
	}
	if (o.table == 2)
		text_table2(stdout, &f);
	else
		text_summary(stdout, &f);
	mrlg_flow_free(&f);
	if (fflush(stdout) != 0 || ferror(stdout)) {
		perror("mrlg-report: standard output");
		return EXIT_OUTPUT;
	}
	return 0;
}
