/* mrlg-survey.c - the landing survey: thousands to millions of impacts of
 * one design with inputs drawn from distributions, sharded over machines,
 * streamed as CSV; and the statistics and merge of the shards' outputs.
 * Engine only: no cairo, pango or libxlsxwriter (see survey.h). */
#include <config.h>

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic.h"
#include "case.h"
#include "design.h"
#include "error.h"
#include "opt-table.h"
#include "survey-out.h"
#include "survey-stats.h"
#include "survey.h"

#define MAX_SETS 256

enum {
	O_OUTPUT = 'o', O_QUIET = 'q', O_HELP = 'h', O_VERSION = 'V',
	O_VARY = 256, O_SET, O_SAMPLES, O_SEED, O_SHARD, O_THREADS, O_START, O_END, O_PLAN,
	O_STATS, O_LIMIT, O_CASE, O_HISTOGRAM, O_BINS, O_MERGE,
};

/* The options: the parser and --help read this. */
static const struct opt_def opt_table[] = {
	{ "output", required_argument, O_OUTPUT, "FILE", "write to FILE instead of standard output", NULL },
	{ "vary", required_argument, O_VARY, "KEY=DIST", "vary KEY, e.g. impact.Vsink='normal(2 m/s, 0.4 m/s)' (repeatable)", NULL },
	{ "set", required_argument, O_SET, "KEY=VALUE", "override a case value, e.g. strut.Pa0=10bar (repeatable)", NULL },
	{ "samples", required_argument, O_SAMPLES, "N", "Monte Carlo samples per grid point (survey.samples)", NULL },
	{ "seed", required_argument, O_SEED, "S", "seed of the generator (survey.seed)", NULL },
	{ "shard", required_argument, O_SHARD, "K/N", "only block K (0 to N-1) of N contiguous blocks of samples", NULL },
	{ "threads", required_argument, O_THREADS, "T", "worker threads (default: every core this process may use)", NULL },
	{ "start", required_argument, O_START, "I", "begin at sample I, appending to -o FILE (resume)", NULL },
	{ "end", required_argument, O_END, "stroke|rebound", "end each impact at the end of the stroke or of the rebound (default)", NULL },
	{ "plan", no_argument, O_PLAN, NULL, "print the sample count and this shard's range, run nothing", NULL },
	{ "stats", no_argument, O_STATS, NULL, "statistics of the survey outputs FILE... instead of a run", NULL },
	{ "limit", required_argument, O_LIMIT, "COLUMN=VALUE", "with --stats: probability of COLUMN exceeding VALUE, e.g. load_factor=2.67", NULL },
	{ "case", required_argument, O_CASE, "CASE", "with --stats: the limit is load_factor=certification.n_limit of CASE", NULL },
	{ "histogram", required_argument, O_HISTOGRAM, "FILE.csv", "with --stats: write a histogram of every column", NULL },
	{ "bins", required_argument, O_BINS, "N", "with --histogram: bins per column, 1-10000 (default 50)", NULL },
	{ "merge", no_argument, O_MERGE, NULL, "the outputs FILE... as one, checked for gaps and overlaps", NULL },
	{ "quiet", no_argument, O_QUIET, NULL, "no progress line or summary on standard error", NULL },
	{ "help", no_argument, O_HELP, NULL, "print this help", NULL },
	{ "version", no_argument, O_VERSION, NULL, "print the version", NULL },
};
#define N_OPTS (sizeof opt_table / sizeof opt_table[0])

struct survey_opts {
	const char *output;
	const char *sets[MAX_SETS];
	char *owned[MAX_SETS];		/* the sets this program built */
	int n_sets;
	unsigned long long shard_k, shard_n;
	int threads;
	int have_start;
	unsigned long long start;
	enum mrlg_impact_end end;
	int plan, stats, merge, quiet;
	struct stats_opts st;
	const char *stats_case;		/* --case */
	char limit[64];			/* the limit made from it */
	const char *const *args;
	int n_args;
};

static void
usage(FILE *fp)
{
	fprintf(fp, "usage: mrlg-survey [OPTION]... [CASE]\n"
	    "       mrlg-survey --stats [--limit COLUMN=VALUE] [--histogram FILE.csv] FILE...\n"
	    "       mrlg-survey --merge [-o FILE] FILE...\n"
	    "Lands the final design of CASE (default: the built-in I-23 case) once per sample\n"
	    "of its [survey] distributions and writes one CSV row per sample.\n\n");
	opt_table_usage(fp, opt_table, N_OPTS, 30);
	fprintf(fp, "\nExit status: 0 ok, 1 invalid case, arguments or files, 2 usage or output\n"
	    "failure, 130 interrupted (the rows written are whole; resume with --start).\n"
	    "See mrlg-survey(1).\n");
}

static int
bad(const char *opt, const char *arg, const char *why)
{
	fprintf(stderr, "mrlg-survey: --%s %s: %s\n", opt, arg, why);
	return -1;
}

/* A whole number in [lo, hi] from text. */
static int
whole(const char *opt, const char *text, unsigned long long lo, unsigned long long hi,
    unsigned long long *v)
{
	char *end;

	errno = 0;
	if (*text < '0' || *text > '9')
		return bad(opt, text, "not a whole number");
	*v = strtoull(text, &end, 10);
	if (*end != '\0' || errno != 0)
		return bad(opt, text, "not a whole number");
	if (*v < lo || *v > hi) {
		fprintf(stderr, "mrlg-survey: --%s %s: must be from %llu to %llu\n", opt, text, lo, hi);
		return -1;
	}
	return 0;
}

/* Add "prefix" + arg as a --set assignment. */
static int
add_set(struct survey_opts *o, const char *prefix, const char *arg)
{
	char *s;

	if (o->n_sets == MAX_SETS) {
		fprintf(stderr, "mrlg-survey: more than %d --set and --vary\n", MAX_SETS);
		return -1;
	}
	if (asprintf(&s, "%s%s", prefix, arg) < 0)
		return -1;
	o->owned[o->n_sets] = s;
	o->sets[o->n_sets++] = s;
	return 0;
}

/* Parse argv; 1: done (help, version), 0: run, -1: usage error. */
static int
parse_options(struct survey_opts *o, int argc, char **argv)
{
	struct option lopts[N_OPTS + 1];
	unsigned long long v;
	char *slash;
	int c;

	opt_table_longopts(opt_table, N_OPTS, lopts);
	o->shard_n = 1;
	o->end = MRLG_IMPACT_END_REBOUND;
	o->st.bins = 50;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":o:qhV", lopts, NULL)) != -1) {
		switch (c) {
		case O_OUTPUT:
			o->output = optarg;
			break;
		case O_VARY:
			if (strchr(optarg, '=') == NULL)
				return bad("vary", optarg, "expected KEY=DIST");
			if (add_set(o, "survey.", optarg) != 0)
				return -1;
			break;
		case O_SET:
			if (add_set(o, "", optarg) != 0)
				return -1;
			break;
		case O_SAMPLES:
			if (add_set(o, "survey.samples=", optarg) != 0)
				return -1;
			break;
		case O_SEED:
			if (add_set(o, "survey.seed=", optarg) != 0)
				return -1;
			break;
		case O_SHARD:
			slash = strchr(optarg, '/');
			if (slash == NULL)
				return bad("shard", optarg, "expected K/N");
			*slash = '\0';
			if (whole("shard", slash + 1, 1, 1000000, &o->shard_n) != 0 ||
			    whole("shard", optarg, 0, 999999, &o->shard_k) != 0)
				return -1;
			*slash = '/';
			if (o->shard_k >= o->shard_n)
				return bad("shard", optarg, "K must be below N (shards are 0 to N-1)");
			break;
		case O_THREADS:
			if (whole("threads", optarg, 1, 256, &v) != 0)
				return -1;
			o->threads = (int)v;
			break;
		case O_START:
			if (whole("start", optarg, 0, MRLG_SURVEY_MAX_SAMPLES, &o->start) != 0)
				return -1;
			o->have_start = 1;
			break;
		case O_END:
			if (strcmp(optarg, "stroke") == 0)
				o->end = MRLG_IMPACT_END_STROKE;
			else if (strcmp(optarg, "rebound") == 0)
				o->end = MRLG_IMPACT_END_REBOUND;
			else
				return bad("end", optarg, "expected stroke or rebound");
			break;
		case O_PLAN:
			o->plan = 1;
			break;
		case O_STATS:
			o->stats = 1;
			break;
		case O_LIMIT:
			if (strchr(optarg, '=') == NULL)
				return bad("limit", optarg, "expected COLUMN=VALUE");
			o->st.limit = optarg;
			break;
		case O_CASE:
			o->stats_case = optarg;
			break;
		case O_HISTOGRAM:
			o->st.histogram = optarg;
			break;
		case O_BINS:
			if (whole("bins", optarg, 1, 10000, &v) != 0)
				return -1;
			o->st.bins = (int)v;
			break;
		case O_MERGE:
			o->merge = 1;
			break;
		case O_QUIET:
			o->quiet = 1;
			break;
		case O_HELP:
			usage(stdout);
			return 1;
		case O_VERSION:
			printf("mrlg-survey %s\n", PACKAGE_VERSION);
			return 1;
		case ':':
			fprintf(stderr, "mrlg-survey: %s needs an argument\n", argv[optind - 1]);
			return -1;
		default:
			fprintf(stderr, "mrlg-survey: unknown option %s (see --help)\n",
			    argv[optind - 1]);
			return -1;
		}
	}
	o->args = (const char *const *)argv + optind;
	o->n_args = argc - optind;
	if (o->stats + o->merge > 1 || ((o->stats || o->merge) && (o->n_sets > 0 ||
	    o->shard_n > 1 || o->have_start || o->plan || o->threads))) {
		fprintf(stderr, "mrlg-survey: --stats and --merge read outputs: they take no "
		    "options of a run\n");
		return -1;
	}
	if (!o->stats && (o->st.limit || o->st.histogram || o->stats_case)) {
		fprintf(stderr, "mrlg-survey: --limit, --case and --histogram go with --stats\n");
		return -1;
	}
	if (o->st.limit && o->stats_case) {
		fprintf(stderr, "mrlg-survey: --limit or --case, not both\n");
		return -1;
	}
	if ((o->stats || o->merge) && o->n_args == 0) {
		fprintf(stderr, "mrlg-survey: --%s needs the survey outputs to read\n",
		    o->stats ? "stats" : "merge");
		return -1;
	}
	if (!o->stats && !o->merge && o->n_args > 1) {
		fprintf(stderr, "mrlg-survey: one case at a time\n");
		return -1;
	}
	return 0;
}

/* The processors this process may run on (a Slurm job's, not the node's). */
static int
cores(void)
{
	cpu_set_t set;
	long n;

	if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
		return CPU_COUNT(&set);
	n = sysconf(_SC_NPROCESSORS_ONLN);
	return n > 0 ? (int)n : 1;
}

/* Check a file about to be resumed: its header is ours and its last row is
 * sample start - 1, ending in a line end.  Returns 0, or -1 with a message. */
static int
check_resume(const char *path, const char *header, unsigned long long start)
{
	char buf[8192], *nl, *last;
	size_t len = strlen(header), got;
	unsigned long long idx;
	FILE *fp = fopen(path, "r");
	long size;

	if (fp == NULL) {
		fprintf(stderr, "mrlg-survey: --start %llu: %s: %s (resume appends to the output "
		    "of the interrupted run)\n", start, path, strerror(errno));
		return -1;
	}
	got = fread(buf, 1, len, fp);
	if (got != len || memcmp(buf, header, len) != 0) {
		fclose(fp);
		fprintf(stderr, "mrlg-survey: --start %llu: %s is not the output of this survey "
		    "(its header differs)\n", start, path);
		return -1;
	}
	fseek(fp, 0, SEEK_END);
	size = ftell(fp);
	fseek(fp, size > (long)sizeof buf - 1 ? size - (long)sizeof buf + 1 : 0, SEEK_SET);
	got = fread(buf, 1, sizeof buf - 1, fp);
	fclose(fp);
	buf[got] = '\0';
	if (got == 0 || buf[got - 1] != '\n') {
		fprintf(stderr, "mrlg-survey: --start %llu: %s ends in a partial row; remove it "
		    "and resume after the last whole row\n", start, path);
		return -1;
	}
	buf[got - 1] = '\0';
	nl = strrchr(buf, '\n');
	last = nl ? nl + 1 : buf;
	if (size <= (long)len + 1 || sscanf(last, "%llu,", &idx) != 1) {
		fprintf(stderr, "mrlg-survey: --start %llu: %s holds no row yet: run without "
		    "--start\n", start, path);
		return -1;
	}
	if (idx + 1 != start) {
		fprintf(stderr, "mrlg-survey: --start %llu: the last row of %s is sample %llu: "
		    "resume with --start %llu\n", start, path, idx, idx + 1);
		return -1;
	}
	return 0;
}

static int
run_stats_or_merge(struct survey_opts *o)
{
	struct mrlg_atomic_out a = { 0 };
	char *cause = NULL;
	FILE *fp = stdout;
	int rc;

	if (o->stats_case != NULL) {
		/* The case's certification limit, the inertia load factor n. */
		struct mrlg_case c;

		if (mrlg_case_read_file(&c, o->stats_case, &cause) != 0) {
			fprintf(stderr, "mrlg-survey: %s\n", cause ? cause : o->stats_case);
			free(cause);
			return 1;
		}
		if (!(c.cert.n_limit > 0)) {
			fprintf(stderr, "mrlg-survey: --case %s: certification.n_limit is not given: "
			    "give it, or the limit with --limit\n", o->stats_case);
			return 1;
		}
		snprintf(o->limit, sizeof o->limit, "load_factor=%.17g", c.cert.n_limit);
		o->st.limit = o->limit;
	}
	if (o->output != NULL) {
		if (mrlg_atomic_begin(&a, o->output, &cause) != 0 ||
		    (fp = fopen(a.tmp, "w")) == NULL) {
			fprintf(stderr, "mrlg-survey: %s\n", cause ? cause : o->output);
			mrlg_atomic_abort(&a);
			free(cause);
			return 2;
		}
	}
	rc = o->stats ? survey_stats(o->args, o->n_args, &o->st, fp, &cause) :
	    survey_merge(o->args, o->n_args, fp, &cause);
	if (o->output != NULL) {
		if (fclose(fp) != 0 && rc == 0)
			rc = mrlg_error(&cause, "%s: write error", o->output);
		if (rc == 0)
			rc = mrlg_atomic_commit(&a, &cause);
		else
			mrlg_atomic_abort(&a);
	} else if (fflush(stdout) != 0 && rc == 0)
		rc = mrlg_error(&cause, "write error on standard output");
	if (rc != 0) {
		fprintf(stderr, "mrlg-survey: %s\n", cause ? cause : "failed");
		free(cause);
		return 1;
	}
	return 0;
}

static int
run_survey(struct survey_opts *o)
{
	struct mrlg_case c;
	struct mrlg_survey *s = NULL;
	struct mrlg_flow *f = NULL;
	/* The design alone: a survey lands the chosen design, not the case's valve. */
	const struct mrlg_flow_opts flow_opts = { .design_only = 1 };
	struct survey_report rep;
	char *cause = NULL, header[8192];
	unsigned long long lo, hi, first;
	int fd = STDOUT_FILENO, created = 0, rc = 1, i;
	size_t hlen;

	/* Everything is checked before any work and before the output is touched. */
	if ((o->n_args == 1 ? mrlg_case_read_file(&c, o->args[0], &cause) :
	    mrlg_case_builtin(&c, &cause)) != 0 ||
	    mrlg_case_set_all(&c, o->sets, (size_t)o->n_sets, &cause) != 0)
		goto fail;
	if ((s = malloc(sizeof *s)) == NULL || (f = calloc(1, sizeof *f)) == NULL) {
		cause = strdup("out of memory");
		goto fail;
	}
	if (mrlg_survey_init(s, &c, &cause) != 0)
		goto fail;
	lo = s->total * o->shard_k / o->shard_n;
	hi = s->total * (o->shard_k + 1) / o->shard_n;
	first = o->have_start ? o->start : lo;
	if (first < lo || first > hi) {
		fprintf(stderr, "mrlg-survey: --start %llu: shard %llu/%llu holds samples %llu to "
		    "%llu\n", first, o->shard_k, o->shard_n, lo, hi - 1);
		goto out;
	}
	hlen = survey_out_header(s, header, sizeof header);
	if (o->plan) {
		printf("samples\t%llu\t1\nfirst\t%llu\t1\nend\t%llu\t1\n",
		    (unsigned long long)s->total, first, hi);
		rc = 0;
		goto out;
	}
	if (o->output != NULL) {
		header[hlen] = '\0';
		if (first > lo && check_resume(o->output, header, first) != 0)
			goto out;
		/* Written in place (it is resumed), so a link planted in a shared
		 * directory must not lead the truncation to another file. */
		if (!mrlg_atomic_link_trusted(o->output)) {
			fprintf(stderr, "mrlg-survey: %s: a symbolic link of another user in a "
			    "shared directory: not followed\n", o->output);
			rc = 2;
			goto out;
		}
		fd = open(o->output, O_WRONLY | (first > lo ? O_APPEND : O_CREAT | O_EXCL), 0666);
		if (fd < 0 && errno == EEXIST && first == lo)
			fd = open(o->output, O_WRONLY);
		else
			created = fd >= 0 && first == lo;
		if (fd < 0) {
			fprintf(stderr, "mrlg-survey: %s: %s\n", o->output, strerror(errno));
			rc = 2;
			goto out;
		}
	}
	if (mrlg_flow_run(f, &c, &flow_opts, &cause) != 0 ||
	    mrlg_survey_design(s, f, o->end, &cause) != 0)
		goto fail;
	if (first == lo && o->output != NULL && ftruncate(fd, 0) != 0) {
		fprintf(stderr, "mrlg-survey: %s: %s\n", o->output, strerror(errno));
		rc = 2;
		goto out;
	}
	survey_out_signals();
	if (first == lo && (hlen == 0 || write(fd, header, hlen) != (ssize_t)hlen)) {
		fprintf(stderr, "mrlg-survey: %s: cannot write the header\n",
		    o->output ? o->output : "standard output");
		rc = 2;
		goto out;
	}
	created = 0;
	if (survey_out_run(s, first, hi, o->threads ? o->threads : cores(), fd,
	    !o->quiet && isatty(STDERR_FILENO), &rep, &cause) != 0) {
		fprintf(stderr, "mrlg-survey: %s: %s\n", o->output ? o->output : "standard output",
		    cause);
		rc = 2;
		goto out;
	}
	if (!o->quiet) {
		fprintf(stderr, "mrlg-survey: samples %llu to %llu of %llu: %llu in %.1f s "
		    "(%.0f /s)", first, first + rep.done - 1, (unsigned long long)s->total,
		    (unsigned long long)rep.done, rep.seconds,
		    rep.seconds > 0 ? (double)rep.done / rep.seconds : 0.0);
		for (i = 1; i <= MRLG_SURVEY_OUT_OF_RANGE; i++)
			if (rep.status[i] > 0)
				fprintf(stderr, ", %llu %s", (unsigned long long)rep.status[i],
				    mrlg_survey_status_name(i));
		fprintf(stderr, "\n");
	}
	if (rep.interrupted && rep.done == 0) {
		fprintf(stderr, "mrlg-survey: interrupted (signal %d) before the first row; "
		    "run again%s\n", rep.interrupted, first > lo ? " with the same --start" : "");
		rc = 130;
		goto out;
	}
	if (rep.interrupted) {
		fprintf(stderr, "mrlg-survey: interrupted (signal %d) after sample %llu; the rows "
		    "written are whole: resume with --start %llu%s%s\n", rep.interrupted,
		    first + rep.done - 1, first + rep.done, o->output ? " -o " : "",
		    o->output ? o->output : "");
		rc = 130;
		goto out;
	}
	rc = 0;
	goto out;
fail:
	fprintf(stderr, "mrlg-survey: %s\n", cause ? cause : "failed");
	rc = 1;
out:
	if (fd != STDOUT_FILENO)
		close(fd);
	if (created)
		unlink(o->output);
	if (f != NULL)
		mrlg_flow_free(f);
	free(f);
	free(s);
	free(cause);
	return rc;
}

int
main(int argc, char **argv)
{
	struct survey_opts o;
	int rc, i;

	memset(&o, 0, sizeof o);
	rc = parse_options(&o, argc, argv);
	if (rc == 0)
		rc = o.stats || o.merge ? run_stats_or_merge(&o) : run_survey(&o);
	else
		rc = rc > 0 ? 0 : 2;
	for (i = 0; i < o.n_sets; i++)
		free(o.owned[i]);
	return rc;
}
