/* mrlg-report - the headless design review: runs the design flow of each
 * case on the engine and prints it (--summary, --table) or renders it (-o):
 * PDF review, PNG figures, XLSX workbook, CSV tables; --sweep runs a case at
 * each point of a range.  Nothing here computes physics. */
#include <config.h>

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <glib.h>

#include "atomic.h"
#include "error.h"
#include "csv.h"
#include "options.h"
#include "page.h"
#include "progress.h"
#include "report-figures.h"
#include "report-pdf.h"
#include "run.h"
#include "param-sweep.h"
#include "key-list.h"
#include "text-out.h"
#include "text.h"
#include "xlsx.h"
#include "zip-level.h"

enum { EXIT_INVALID = 1, EXIT_OUTPUT = 2, EXIT_CHECK = 3 };

/* One -o: a file of one kind, or a directory of several. */
struct output {
	const char *path;
	int is_dir;
	unsigned kinds;
};

/* The exit status of the whole call: errors before a failed check. */
static int
worse(int a, int b)
{
	if (a == EXIT_INVALID || b == EXIT_INVALID)
		return EXIT_INVALID;
	if (a == EXIT_OUTPUT || b == EXIT_OUTPUT)
		return EXIT_OUTPUT;
	return a ? a : b;
}

static int quiet;

static void
complain(const char *cause)
{
	progress_clear();
	fprintf(stderr, "mrlg-report: %s\n", cause ? cause : "failed");
}

/* Decide what each -o is, before any work: an unknown extension is an error. */
static int
plan_outputs(const struct report_opts *o, struct output *outs)
{
	struct stat st;
	size_t len;
	unsigned all = 0;
	int i, n_cases = o->n_cases ? o->n_cases : 1, exists, device, dirs_or_devices = 0;

	for (i = 0; i < o->n_outputs; i++) {
		outs[i].path = o->outputs[i];
		len = strlen(o->outputs[i]);
		exists = stat(o->outputs[i], &st) == 0;
		outs[i].is_dir = o->outputs[i][len - 1] == '/' || (exists && S_ISDIR(st.st_mode));
		device = !outs[i].is_dir && mrlg_atomic_is_stream(o->outputs[i]);
		if (outs[i].is_dir) {
			outs[i].kinds = o->formats ? o->formats : o->have_sweep ? OUT_CSV : OUT_PDF;
		} else {
			outs[i].kinds = options_kind_of(o->outputs[i]);
			if (outs[i].kinds != 0 && o->formats && !(o->formats & outs[i].kinds)) {
				fprintf(stderr, "mrlg-report: -o %s: the name says %s, --format "
				    "says otherwise\n", o->outputs[i], options_kind_ext(outs[i].kinds));
				return -1;
			}
			if (outs[i].kinds == 0 && o->formats && (o->formats & (o->formats - 1)) == 0)
				outs[i].kinds = o->formats;
			if (outs[i].kinds == 0) {
				fprintf(stderr, "mrlg-report: -o %s: unknown extension: expected .pdf, "
				    ".png, .xlsx, .csv or a directory DIR/ (or --format for a device)\n",
				    o->outputs[i]);
				return -1;
			}
			/* Several files would get names made from the device's. */
			if (device && !o->have_sweep && (((outs[i].kinds & OUT_CSV) &&
			    o->data == CSV_ALL) || ((outs[i].kinds & OUT_PNG) && o->figure == FIG_ALL))) {
				fprintf(stderr, "mrlg-report: -o %s: not a regular file, and %s makes "
				    "several files: give %s, or a directory DIR/\n", o->outputs[i],
				    outs[i].kinds & OUT_CSV ? "csv" : "png",
				    outs[i].kinds & OUT_CSV ? "--data WHAT" : "--figure N");
				return -1;
			}
			if (n_cases > 1 && !o->have_sweep) {
				fprintf(stderr, "mrlg-report: -o %s: %d cases need a directory, "
				    "-o DIR/\n", o->outputs[i], n_cases);
				return -1;
			}
		}
		if (o->have_sweep && (outs[i].kinds & (OUT_PDF | OUT_PNG))) {
			fprintf(stderr, "mrlg-report: -o %s: a sweep writes a table: use .csv or "
			    ".xlsx\n", o->outputs[i]);
			return -1;
		}
		if (o->have_sweep && n_cases > 1 && !outs[i].is_dir) {
			fprintf(stderr, "mrlg-report: -o %s: %d cases need a directory, -o DIR/\n",
			    o->outputs[i], n_cases);
			return -1;
		}
		all |= outs[i].kinds;
		dirs_or_devices |= outs[i].is_dir || device || !options_kind_of(o->outputs[i]);
	}
	/* An option for outputs that are not written is a mistake, not a no-op. */
	if (o->figure != FIG_ALL && !(all & (OUT_PNG | OUT_PDF))) {
		fprintf(stderr, "mrlg-report: --figure needs a .png or .pdf output (-o)\n");
		return -1;
	}
	if (o->data != CSV_ALL && !(all & OUT_CSV)) {
		fprintf(stderr, "mrlg-report: --data needs a .csv output (-o)\n");
		return -1;
	}
	if (o->dpi_given && !(all & OUT_PNG)) {
		fprintf(stderr, "mrlg-report: --dpi needs a .png output (-o)\n");
		return -1;
	}
	if (o->formats && !dirs_or_devices) {
		fprintf(stderr, "mrlg-report: --format names the kinds written into a directory "
		    "or a device: give -o DIR/ (or a device)\n");
		return -1;
	}
	return 0;
}

/* Write one file through a temporary: kind picks the writer. */
struct job {
	const struct report_opts *o;
	const struct report_run *r;
	const struct sweep_table *sweep;
	unsigned kind;
	enum figure_id figure;
	enum csv_data data;
};

static int
write_with_stdio(const char *tmp, const struct job *j, char **cause)
{
	FILE *fp = fopen(tmp, "w");
	int rc;

	if (fp == NULL)
		return mrlg_error(cause, "%s: %s", tmp, strerror(errno));
	rc = j->sweep ? csv_write_sweep(fp, j->sweep, cause) : csv_write(fp, j->r, j->data, cause);
	if (fflush(fp) != 0 || ferror(fp)) {
		if (rc == 0)
			rc = mrlg_error(cause, "%s", strerror(errno));
	}
	if (fclose(fp) != 0 && rc == 0)
		rc = mrlg_error(cause, "%s", strerror(errno));
	return rc;
}

/* The files written for the case at hand, not yet in place. */
static struct pending {
	struct mrlg_atomic_out a;
	char *path;
} *pending;
static size_t n_pending;

/* Keep a (now owned here) for pending_finish. */
static int
pending_add(struct mrlg_atomic_out *a, const char *path)
{
	struct pending *more = realloc(pending, (n_pending + 1) * sizeof *pending);

	if (more == NULL)
		return -1;
	pending = more;
	if ((pending[n_pending].path = strdup(path)) == NULL)
		return -1;
	pending[n_pending].a = *a;
	memset(a, 0, sizeof *a);
	n_pending++;
	return 0;
}

/* A writer's message about tmp, told about path: every mention of the
 * temporary file becomes the file the user asked for, which the message then
 * names.  Heap. */
static char *
as_asked(const char *cause, const char *tmp, const char *path)
{
	GString *m = g_string_new(NULL);
	const char *p = cause, *hit;

	while (tmp[0] != '\0' && (hit = strstr(p, tmp)) != NULL) {
		g_string_append_len(m, p, hit - p);
		g_string_append(m, path);
		p = hit + strlen(tmp);
	}
	g_string_append(m, p);
	if (strstr(m->str, path) != m->str)
		g_string_prepend(g_string_prepend(m, ": "), path);
	return g_string_free(m, FALSE);
}

static int
write_file(const char *path, const struct job *j)
{
	struct mrlg_atomic_out a;
	char *cause = NULL, *msg, *tmp;
	int rc;

	if (progress_interrupted)
		return EXIT_OUTPUT;
	if (mrlg_atomic_begin(&a, path, &cause) != 0) {
		complain(cause);
		free(cause);
		return EXIT_OUTPUT;
	}
	if ((tmp = strdup(a.tmp)) == NULL) {
		mrlg_atomic_abort(&a);
		complain("out of memory");
		return EXIT_OUTPUT;
	}
	progress_step(NULL, path, 0, 0);
	switch (j->kind) {
	case OUT_PDF:
		/* Level 1 for cairo's page streams too: 18 ms less for a PDF
		 * 12 % larger, every page drawn the same (zip-level.h).  The
		 * document is written into a.tmp, which is put in place here:
		 * a temporary of its own would cost a second sync to the disk
		 * (4 ms here). */
		zip_level_set(1);
		page_doc_in_place(1);
		rc = j->figure ? report_figure_write(a.tmp, OUT_PDF, j->r, j->figure, j->o->dpi,
		    &cause) : report_pdf_write(a.tmp, j->r, &cause);
		page_doc_in_place(0);
		zip_level_set(-1);
		break;
	case OUT_PNG:
		page_doc_in_place(1);
		rc = report_figure_write(a.tmp, OUT_PNG, j->r, j->figure, j->o->dpi, &cause);
		page_doc_in_place(0);
		break;
	case OUT_XLSX:
		/* Level 1: the sheets' XML deflates twice as fast (zip-level.h). */
		zip_level_set(1);
		rc = j->sweep ? xlsx_write_sweep(a.tmp, j->sweep, &cause) :
		    xlsx_write_review(a.tmp, j->r, &cause);
		zip_level_set(-1);
		break;
	default:
		rc = write_with_stdio(a.tmp, j, &cause);
		break;
	}
	if (rc == 0 && progress_interrupted)
		rc = mrlg_error(&cause, "interrupted");
	if (rc == 0 && pending_add(&a, path) != 0)
		rc = mrlg_error(&cause, "out of memory");
	if (rc != 0) {
		mrlg_atomic_abort(&a);
		/* Writers name their temporary file; say what the user asked for. */
		msg = as_asked(cause ? cause : "failed", tmp, path);
		complain(msg);
		free(msg);
	}
	free(tmp);
	free(cause);
	return rc != 0 ? EXIT_OUTPUT : 0;
}

/* Let go of the pending files: release is mrlg_atomic_abort to remove
 * them, quietly, or mrlg_atomic_forget when another process has taken
 * them over. */
static void
pending_clear(void (*release)(struct mrlg_atomic_out *))
{
	size_t i;

	for (i = 0; i < n_pending; i++) {
		release(&pending[i].a);
		free(pending[i].path);
	}
	free(pending);
	pending = NULL;
	n_pending = 0;
}

/* Tell another process of the pending files over fd, as NUL-terminated
 * fields: copy flag, temporary file, target.  They stay ours (removed by
 * an interrupt) until it says it has taken them (pending_clear). */
static int
pending_send(int fd)
{
	GString *m = g_string_new(NULL);
	size_t i, off;
	ssize_t w;
	int rc = 0;

	for (i = 0; i < n_pending; i++) {
		g_string_append_printf(m, "%d", pending[i].a.copy);
		g_string_append_len(m, "", 1);
		g_string_append_len(m, pending[i].a.tmp, (gssize)strlen(pending[i].a.tmp) + 1);
		g_string_append_len(m, pending[i].path, (gssize)strlen(pending[i].path) + 1);
	}
	for (off = 0; off < m->len && rc == 0; off += (size_t)w)
		if ((w = write(fd, m->str + off, m->len - off)) < 0) {
			if (errno != EINTR)
				rc = -1;
			w = 0;
		}
	g_string_free(m, TRUE);
	return rc;
}

/* Take over the files that pending_send wrote to fd, until its end. */
static int
pending_receive(int fd)
{
	GString *m = g_string_new(NULL);
	struct mrlg_atomic_out a;
	char buf[4096];
	const char *p, *tmp, *path, *end;
	ssize_t n;
	int rc = 0;

	while ((n = read(fd, buf, sizeof buf)) != 0) {
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0)
			break;
		g_string_append_len(m, buf, n);
	}
	for (p = m->str, end = m->str + m->len; p < end; p = path + strlen(path) + 1) {
		tmp = p + strlen(p) + 1;
		if (tmp >= end || (path = tmp + strlen(tmp) + 1) >= end)
			break;
		if (mrlg_atomic_adopt(&a, path, tmp, p[0] == '1') != 0 || pending_add(&a, path) != 0) {
			mrlg_atomic_abort(&a);
			rc = -1;
		}
	}
	g_string_free(m, TRUE);
	return rc;
}

/* Put every pending file in place when ok (the outputs of a case appear
 * together or not at all: a full disk halfway through leaves none of them),
 * else remove them.  Returns the exit status of the outputs. */
static int
pending_finish(int ok)
{
	char *cause = NULL, *msg;
	size_t i;
	int status = ok ? 0 : EXIT_OUTPUT;

	if (!ok && n_pending > 0) {
		progress_clear();
		fprintf(stderr, "mrlg-report: %zu other file%s of this case not written either\n",
		    n_pending, n_pending == 1 ? "" : "s");
	}
	for (i = 0; i < n_pending; i++) {
		if (ok && status == 0 && !progress_interrupted) {
			if (mrlg_atomic_commit(&pending[i].a, &cause) != 0) {
				msg = as_asked(cause ? cause : "failed", "", pending[i].path);
				complain(msg);
				free(msg);
				status = EXIT_OUTPUT;
			}
		} else {
			mrlg_atomic_abort(&pending[i].a);
		}
		free(pending[i].path);
	}
	free(cause);
	free(pending);
	pending = NULL;
	n_pending = 0;
	return status;
}

/* "dir/" + stem + suffix + "." + ext, or the file name with "-suffix" before
 * its extension. */
static char *
out_name(const struct output *out, const char *stem, const char *suffix, unsigned kind)
{
	const char *dot, *slash;
	char *s = NULL;
	size_t len = strlen(out->path);

	if (out->is_dir) {
		if (asprintf(&s, "%s%s%s%s%s.%s", out->path, out->path[len - 1] == '/' ? "" : "/",
		    stem, suffix[0] ? "-" : "", suffix, options_kind_ext(kind)) < 0)
			return NULL;
		return s;
	}
	if (suffix[0] == '\0')
		return strdup(out->path);
	dot = strrchr(out->path, '.');
	slash = strrchr(out->path, '/');
	if (dot == NULL || (slash && dot < slash))
		dot = out->path + len;
	if (asprintf(&s, "%.*s-%s%s", (int)(dot - out->path), out->path, suffix, dot) < 0)
		return NULL;
	return s;
}

static int
emit(const struct output *out, const char *stem, const char *suffix, struct job *j)
{
	char *path = out_name(out, stem, suffix, j->kind);
	int rc;

	if (path == NULL) {
		complain("out of memory");
		return EXIT_OUTPUT;
	}
	rc = write_file(path, j);
	free(path);
	return rc;
}

/* Every file of the kinds in lane that output out asks for, for run r. */
static int
write_review(const struct report_opts *o, const struct output *out, const struct report_run *r,
    unsigned lane)
{
	const struct figure_def *defs;
	enum csv_data tables[16];
	struct job j = { .o = o, .r = r };
	size_t n, i;
	int status = 0;
	unsigned kind;
	char suffix[32];

	for (kind = OUT_PDF; kind <= OUT_CSV; kind <<= 1) {
		if (!(out->kinds & kind & lane))
			continue;
		j.kind = kind;
		j.figure = o->figure;
		j.data = o->data;
		if (kind == OUT_PNG && o->figure == FIG_ALL) {
			defs = figures_table(&n);
			for (i = 0; i < n; i++) {
				if (!figures_applies(&defs[i], r))
					continue;
				j.figure = defs[i].id;
				snprintf(suffix, sizeof suffix, "%s%s", out->is_dir ? "fig-" : "",
				    options_figure_name(defs[i].id));
				status = worse(status, emit(out, r->meta.stem, suffix, &j));
			}
		} else if (kind == OUT_CSV && o->data == CSV_ALL) {
			n = csv_tables(r, tables, 16);
			for (i = 0; i < n; i++) {
				j.data = tables[i];
				status = worse(status, emit(out, r->meta.stem, csv_data_name(tables[i]),
				    &j));
			}
		} else {
			if (out->is_dir && kind == OUT_PNG)
				snprintf(suffix, sizeof suffix, "fig-%s", options_figure_name(o->figure));
			else if (out->is_dir && kind == OUT_CSV)
				snprintf(suffix, sizeof suffix, "%s", csv_data_name(o->data));
			else if (out->is_dir && kind == OUT_PDF && o->figure)
				snprintf(suffix, sizeof suffix, "fig-%s", options_figure_name(o->figure));
			else
				suffix[0] = '\0';
			status = worse(status, emit(out, r->meta.stem, suffix, &j));
		}
	}
	return status;
}

/* The review's files in two lanes: the drawings (cairo: PDF, PNG) and the
 * tables (XLSX, CSV).  They only read the run, so with both asked for and a
 * second processor, the tables are written by a forked child while this
 * process draws: a full review then costs about the longer lane, not the
 * sum.  A process, not a thread: udunits2 and the drawing stack need not be
 * thread-safe, and the child's memory is the run as it is, copied on write. */
#define LANE_DRAW (OUT_PDF | OUT_PNG)
#define LANE_TABLES (OUT_XLSX | OUT_CSV)

static int
write_lane(const struct report_opts *o, const struct output *outs, const struct report_run *r,
    unsigned lane)
{
	int status = 0, i;

	for (i = 0; i < o->n_outputs; i++)
		status = worse(status, write_review(o, &outs[i], r, lane));
	return status;
}

/* 1 in the forked writer of the tables lane: it returns through one_case,
 * freeing the run, and ends there instead of going on to the next case. */
static int lane_child;

static int
write_outputs(const struct report_opts *o, const struct output *outs, const struct report_run *r)
{
	unsigned kinds = 0;
	int status, child_status, i, fds[2], ack[2];
	pid_t pid;
	void (*pipe_handler)(int);
	char got;
	ssize_t n;

	for (i = 0; i < o->n_outputs; i++)
		kinds |= outs[i].kinds;
	if (!(kinds & LANE_DRAW) || !(kinds & LANE_TABLES) || sysconf(_SC_NPROCESSORS_ONLN) < 2)
		return write_lane(o, outs, r, LANE_DRAW | LANE_TABLES);
	fflush(NULL);	/* nothing buffered may be written twice */
	if (pipe(fds) != 0)
		return write_lane(o, outs, r, LANE_DRAW | LANE_TABLES);
	if (pipe(ack) != 0) {
		close(fds[0]);
		close(fds[1]);
		return write_lane(o, outs, r, LANE_DRAW | LANE_TABLES);
	}
	if ((pid = fork()) < 0) {
		close(fds[0]);
		close(fds[1]);
		close(ack[0]);
		close(ack[1]);
		return write_lane(o, outs, r, LANE_DRAW | LANE_TABLES);
	}
	if (pid == 0) {
		/* The tables' files are handed to the parent, which puts them in
		 * place with its own, or removes them, as one.  They are ours
		 * until it says it has them: a parent that dies first (a second
		 * interrupt while it draws) leaves them to us to remove. */
		close(fds[0]);
		close(ack[1]);
		progress_off();
		lane_child = 1;
		status = write_lane(o, outs, r, LANE_TABLES);
		if (status == 0 && pending_send(fds[1]) != 0)
			status = EXIT_OUTPUT;
		close(fds[1]);
		while ((n = read(ack[0], &got, 1)) < 0 && errno == EINTR)
			;
		if (status == 0 && n == 1)
			pending_clear(mrlg_atomic_forget);
		else
			pending_clear(mrlg_atomic_abort);
		close(ack[0]);
		return status;
	}
	close(fds[1]);
	close(ack[0]);
	/* An interrupt stops the child too: it removes its own files. */
	progress_forward(pid);
	status = write_lane(o, outs, r, LANE_DRAW);
	if (pending_receive(fds[0]) != 0) {
		complain("out of memory");
		status = EXIT_OUTPUT;
	}
	close(fds[0]);
	/* Ours now: the child may let go of them (if it is still there: a
	 * child gone is no reason to die of SIGPIPE). */
	pipe_handler = signal(SIGPIPE, SIG_IGN);
	while (write(ack[1], "1", 1) < 0 && errno == EINTR)
		;
	close(ack[1]);
	signal(SIGPIPE, pipe_handler);
	while (waitpid(pid, &child_status, 0) < 0) {
		if (errno != EINTR) {
			progress_forward(0);
			complain("the table writer was lost");
			return EXIT_OUTPUT;
		}
	}
	progress_forward(0);
	if (!WIFEXITED(child_status)) {
		complain("the table writer (XLSX, CSV) died");
		return EXIT_OUTPUT;
	}
	return worse(status, WEXITSTATUS(child_status));
}

static int
write_sweep(const struct report_opts *o, const struct output *out, const struct sweep_table *t,
    const char *stem)
{
	struct job j = { .o = o, .sweep = t };
	int status = 0;
	unsigned kind;

	for (kind = OUT_XLSX; kind <= OUT_CSV; kind <<= 1) {
		if (!(out->kinds & kind))
			continue;
		j.kind = kind;
		status = worse(status, emit(out, stem, out->is_dir ? "sweep" : "", &j));
	}
	return status;
}

/* A directory output that does not exist yet is made (one level). */
static int
make_dirs(const struct output *outs, int n)
{
	struct stat st;
	int i;

	for (i = 0; i < n; i++) {
		if (!outs[i].is_dir || stat(outs[i].path, &st) == 0)
			continue;
		if (mkdir(outs[i].path, 0777) != 0) {
			progress_clear();
			fprintf(stderr, "mrlg-report: %s: cannot make the directory: %s\n",
			    outs[i].path, strerror(errno));
			return -1;
		}
	}
	return 0;
}

/* The case named by path (NULL: built in), with the overrides applied. */
/* The case on standard input ("-"), named o->stdin_name (see
 * mrlg_case_read_named) or META_STDIN_FILE with its data files in the
 * current directory. */
static int
read_stdin_case(struct mrlg_case *c, const struct report_opts *o, char **cause)
{
	const char *name = o->stdin_name ? o->stdin_name : META_STDIN_FILE;
	char *text = malloc(MRLG_CASE_MAX_BYTES + 1);
	size_t len;
	int rc;

	if (text == NULL)
		return mrlg_error(cause, "%s: out of memory", name);
	len = fread(text, 1, MRLG_CASE_MAX_BYTES + 1, stdin);
	if (ferror(stdin))
		rc = mrlg_error(cause, "%s: %s", name, strerror(errno));
	else if (len > MRLG_CASE_MAX_BYTES)
		rc = mrlg_error(cause, "%s: more than %d bytes is too large for a case file",
		    name, MRLG_CASE_MAX_BYTES);
	else if (o->stdin_name != NULL)
		rc = mrlg_case_read_named(c, text, len, name, cause);
	else
		rc = mrlg_case_read_text(c, text, len, name, ".", cause);
	free(text);
	return rc;
}

static int
load_case(struct mrlg_case *c, const char *path, const struct report_opts *o)
{
	char *cause = NULL;
	int rc = path == NULL ? mrlg_case_builtin(c, &cause) : strcmp(path, "-") == 0 ?
	    read_stdin_case(c, o, &cause) : mrlg_case_read_file(c, path, &cause);

	if (rc == 0)
		rc = mrlg_case_set_all(c, o->sets, (size_t)o->n_sets, &cause);
	if (rc != 0)
		complain(cause);
	free(cause);
	return rc;
}

/* Text output of one case on stdout. */
static int
print_text(const struct report_opts *o, const struct report_run *r, int several)
{
	if (several)
		printf("# %s\n", r->meta.file);
	if (o->table == 1)
		text_table1(stdout, &r->f);
	else if (o->table == 2)
		text_table2(stdout, &r->f);
	else
		text_summary(stdout, &r->f);
	return 0;
}

/* --check: every requirement not met, every conditional one and every
 * failed check of the computation on stderr; EXIT_CHECK if a requirement of
 * the design is not met. */
static int
check_verdicts(const struct report_run *r)
{
	const struct mrlg_requirement *q;
	size_t i, bad = 0;

	for (i = 0; i < r->f.n_req; i++) {
		q = &r->f.req[i];
		if (q->kind == MRLG_REQ_DESIGN && q->verdict == MRLG_NOT_MET)
			bad++;
		if (quiet || (q->verdict != MRLG_NOT_MET && q->verdict != MRLG_CONDITIONAL))
			continue;
		progress_clear();
		fprintf(stderr, "mrlg-report: %s: %s%s: %s: %s\n", r->meta.file,
		    q->kind == MRLG_REQ_CHECK ? "check of the computation " : "",
		    mrlg_verdict_name(q->verdict), q->id, q->detail);
	}
	return bad > 0 ? EXIT_CHECK : EXIT_SUCCESS;
}

static int
one_case(const struct report_opts *o, const struct output *outs, int index, int count)
{
	struct mrlg_case *c;
	struct report_run *r;
	struct sweep_table t;
	char *cause = NULL;
	const char *path = o->n_cases ? o->cases[index] : NULL;
	int status = 0, out_status = 0, i;

	c = malloc(sizeof *c);
	r = malloc(sizeof *r);
	if (c == NULL || r == NULL) {
		free(c);
		free(r);
		complain("out of memory");
		return EXIT_INVALID;
	}
	progress_case(index + 1, count, path ? path : "(built-in)");
	if (load_case(c, path, o) != 0) {
		status = EXIT_INVALID;
		goto out;
	}
	if (o->have_sweep) {
		if (meta_fill(&r->meta, c, o->sets, o->n_sets, &cause) != 0 ||
		    sweep_run(&t, c, &o->sweep, o->sets, o->n_sets, progress_step, NULL,
		    &cause) != 0) {
			complain(cause);
			status = EXIT_INVALID;
			goto out;
		}
		t.created = r->meta.created;
		if (o->n_outputs == 0) {
			csv_write_sweep(stdout, &t, NULL);
		}
		for (i = 0; i < o->n_outputs; i++)
			out_status = worse(out_status, write_sweep(o, &outs[i], &t, r->meta.stem));
		status = worse(status, pending_finish(out_status == 0));
		if (t.n_failed > 0 && !quiet) {
			progress_clear();
			fprintf(stderr, "mrlg-report: %s: %d of %zu sweep points failed (see the "
			    "status column)\n", c->file, t.n_failed, t.npoints);
		}
		sweep_free(&t);
		goto out;
	}
	/* The landing envelope runs for every review and summary (unless
	 * --no-envelope), so that --summary's envelope.* keys are those of the
	 * PDF and the XLSX; a --sweep, above, runs none. */
	if (run_case(r, c, o->sets, o->n_sets, (o->n_outputs > 0 ? RUN_IMPACTS : 0) |
	    (o->no_envelope ? 0 : RUN_ENVELOPE), progress_step, NULL, &cause) != 0) {
		complain(cause);
		run_free(r);
		status = EXIT_INVALID;
		goto out;
	}
	if (o->summary || o->table || o->n_outputs == 0)
		print_text(o, r, count > 1);
	out_status = write_outputs(o, outs, r);
	/* The parent puts the files of both lanes in place (or none). */
	status = worse(status, lane_child ? out_status : pending_finish(out_status == 0));
	if (o->check && !lane_child)
		status = worse(status, check_verdicts(r));
	run_free(r);
out:
	free(cause);
	free(c);
	free(r);
	if (lane_child) {
		/* The tables' writer ends here: its parent reports the rest. */
		fflush(NULL);
		_exit(status);
	}
	return status;
}

/* Two cases whose files have the same name would write the same files of a
 * directory output. */
static int
same_stems(const struct report_opts *o, const struct output *outs)
{
	const char *a, *b, *sa, *sb;
	size_t la, lb;
	int i, j, dirs = 0;

	for (i = 0; i < o->n_outputs; i++)
		dirs |= outs[i].is_dir;
	for (i = 0; dirs && i < o->n_cases; i++) {
		for (j = 0; j < i; j++) {
			a = (sa = strrchr(o->cases[i], '/')) ? sa + 1 : o->cases[i];
			b = (sb = strrchr(o->cases[j], '/')) ? sb + 1 : o->cases[j];
			la = strrchr(a, '.') && strrchr(a, '.') != a ? (size_t)(strrchr(a, '.') - a) : strlen(a);
			lb = strrchr(b, '.') && strrchr(b, '.') != b ? (size_t)(strrchr(b, '.') - b) : strlen(b);
			if (la == lb && strncmp(a, b, la) == 0) {
				fprintf(stderr, "mrlg-report: %s and %s would write the same files; "
				    "give the cases different names\n", o->cases[j], o->cases[i]);
				return -1;
			}
		}
	}
	return 0;
}

/* The heap is kept, not given back to the kernel as it empties: the engine's
 * runs and the table writer free and take again megabytes (time series,
 * sheets, zip buffers), each time faulted in again page by page, which cost
 * a full review some 1,500 page faults and 20 ms of CPU. */
static void
heap_keep(void)
{
#if defined(__GLIBC__)
	mallopt(M_TRIM_THRESHOLD, 64 << 20);
	mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
}

int
main(int argc, char **argv)
{
	struct report_opts o;
	struct output outs[OPT_LIST_MAX];
	int rc, status = 0, i, count;

	heap_keep();
	rc = options_parse(&o, argc, argv);
	if (rc != 0)
		return rc > 0 ? 0 : EXIT_INVALID;
	quiet = o.quiet;
	if (o.keys) {
		key_list(stdout);
		return fflush(stdout) == 0 ? 0 : EXIT_OUTPUT;
	}
	if (plan_outputs(&o, outs) != 0)
		return EXIT_INVALID;
	progress_init(o.quiet);
	if (make_dirs(outs, o.n_outputs) != 0)
		return EXIT_OUTPUT;
	count = o.n_cases ? o.n_cases : 1;
	if (same_stems(&o, outs) != 0)
		return EXIT_INVALID;
	for (i = 0; i < count && !progress_interrupted; i++)
		status = worse(status, one_case(&o, outs, i, count));
	progress_clear();
	if (fflush(stdout) != 0 || ferror(stdout)) {
		fprintf(stderr, "mrlg-report: standard output: %s\n", strerror(errno));
		status = worse(status, EXIT_OUTPUT);
	}
	text_cleanup();
	if (progress_interrupted) {
		fprintf(stderr, "mrlg-report: interrupted; no partial output left behind\n");
		signal(progress_interrupted, SIG_DFL);
		raise(progress_interrupted);
	}
	return status;
}
