/* harness.c - one fuzz input through the case reader, --set and the design
 * flow (see harness.h for the input format), and the curve, distribution
 * and measured-data readers alone.
 *
 * The promises checked: a refused case, a refused --set and a failed design
 * flow always come with a message; a refused --set leaves the case as it
 * was; an accepted case writes out as a case file that reads back to the same
 * values; and the design flow of an accepted case gives finite results only.
 * Crashes, hangs, leaks and undefined behaviour are the sanitizers' part. */
#include <config.h>

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "case.h"
#include "design.h"
#include "dist.h"
#include "harness.h"
#include "material.h"
#include "measure.h"

#define FUZZ_SETS_MAX 64	/* mrlg-report's own limit on --set options */
#define FUZZ_QUANTITIES 128

int fuzz_abort_on_fault;

/* udunits2 2.2.28 leaks the identifier of some malformed units ("3 0m"
 * followed by any other parse): its lexer's strdup, in utlex.  That is not
 * ours to fix, so LeakSanitizer is told to pass over it, and only it. */
const char *__lsan_default_suppressions(void);

const char *
__lsan_default_suppressions(void)
{
	return "leak:utlex\n";
}

static char fuzz_dir[MRLG_TEXT_MAX - 16];
static char fuzz_bh[MRLG_TEXT_MAX], fuzz_bht[MRLG_TEXT_MAX];

enum { SEG_CASE, SEG_SET, SEG_BH, SEG_BHT, SEG_N };
static const char *const seg_marker[SEG_N] = { NULL, "%%set", "%%bh", "%%bht" };

struct segment {
	const uint8_t *p;
	size_t len;
	int present;
};

static void __attribute__((format(printf, 2, 3)))
fault(struct fuzz_result *res, const char *fmt, ...)
{
	char msg[sizeof res->what - 8];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	if (res->faults++ == 0)
		snprintf(res->what, sizeof res->what, "FAULT: %s", msg);
	if (fuzz_abort_on_fault) {
		fprintf(stderr, "fuzz: FAULT: %s\n", msg);
		abort();
	}
}

/* The input of the run, for prints_nonfinite. */
static const uint8_t *fuzz_data;
static size_t fuzz_size;

/* Whether the input holds word (three letters, any case) anywhere. */
static int
input_holds(const char *word)
{
	size_t i;

	for (i = 0; i + 3 <= fuzz_size; i++)
		if (strncasecmp((const char *)fuzz_data + i, word, 3) == 0)
			return 1;
	return 0;
}

/* Whether a message prints a NaN or an infinity of its own: a word "nan" or
 * "inf" that the input does not hold (messages echo names, paths and values
 * from the input, quoted or not). */
static int
prints_nonfinite(const char *msg)
{
	const char *p = msg, *w;

	while (*p != '\0') {
		if (!isalnum((unsigned char)*p)) {
			p++;
			continue;
		}
		for (w = p; isalnum((unsigned char)*p); p++)
			;
		if (p - w != 3)
			continue;
		if ((strncasecmp(w, "nan", 3) == 0 && !input_holds("nan")) ||
		    (strncasecmp(w, "inf", 3) == 0 && !input_holds("inf")))
			return 1;
	}
	return 0;
}

/* Keep the first message; it must not print NaN or inf. */
static void
note(struct fuzz_result *res, const char *msg)
{
	if (prints_nonfinite(msg))
		fault(res, "a message prints a non-finite number: %s", msg);
	if (res->faults == 0 && res->what[0] == '\0')
		snprintf(res->what, sizeof res->what, "%s", msg);
}

int
fuzz_init(void)
{
	const char *tmp = getenv("TMPDIR");

	snprintf(fuzz_dir, sizeof fuzz_dir, "%s/mrlg-fuzz.XXXXXX", tmp && *tmp ? tmp : "/tmp");
	if (mkdtemp(fuzz_dir) == NULL) {
		fprintf(stderr, "fuzz: %s: %s\n", fuzz_dir, strerror(errno));
		return -1;
	}
	snprintf(fuzz_bh, sizeof fuzz_bh, "%s/fuzz.bh", fuzz_dir);
	snprintf(fuzz_bht, sizeof fuzz_bht, "%s/fuzz.bht", fuzz_dir);
	return 0;
}

void
fuzz_cleanup(void)
{
	if (fuzz_dir[0] == '\0')
		return;
	unlink(fuzz_bh);
	unlink(fuzz_bht);
	rmdir(fuzz_dir);
	fuzz_dir[0] = '\0';
}

/* Split the input at lines that are exactly a marker. */
static void
split(const uint8_t *data, size_t size, struct segment seg[SEG_N])
{
	size_t i = 0, start = 0, eol, len;
	int cur = SEG_CASE, s;

	memset(seg, 0, SEG_N * sizeof *seg);
	seg[SEG_CASE].p = data;
	seg[SEG_CASE].present = 1;
	while (i <= size) {
		const uint8_t *nl = i < size ? memchr(data + i, '\n', size - i) : NULL;

		eol = nl ? (size_t)(nl - data) : size;
		len = eol - i;
		for (s = SEG_SET; s < SEG_N; s++) {
			if (len == strlen(seg_marker[s]) && memcmp(data + i, seg_marker[s], len) == 0)
				break;
		}
		if (s < SEG_N) {
			seg[cur].len = i - start;
			cur = s;
			start = eol + (nl != NULL);
			seg[cur].p = data + start;
			seg[cur].present = 1;
		}
		if (nl == NULL)
			break;
		i = eol + 1;
	}
	seg[cur].len = size - start;
}

/* Write a curve segment to its file, or remove the file if there is none. */
static void
put_file(const char *path, const struct segment *seg)
{
	FILE *fp;

	unlink(path);
	if (!seg->present || (fp = fopen(path, "w")) == NULL)
		return;
	if (seg->len > 0)
		fwrite(seg->p, 1, seg->len, fp);
	fclose(fp);
}

static int
same_real(double a, double b)
{
	return a == b || fabs(a - b) <= 1e-12 * fmax(fabs(a), fabs(b));
}

/* The case must write out and read back to the same values. */
static void
round_trip(const struct mrlg_case *c, struct fuzz_result *res)
{
	const struct mrlg_key *keys, *k;
	struct mrlg_case *back;
	const void *a, *b;
	char *text = NULL, *cause = NULL;
	size_t len = 0, n, i;
	FILE *fp;
	int j, same;

	if ((fp = open_memstream(&text, &len)) == NULL)
		return;
	if (mrlg_case_write(c, fp, &cause) != 0)
		fault(res, "mrlg_case_write failed: %s", cause ? cause : "(no message)");
	fclose(fp);
	free(cause);
	cause = NULL;
	if ((back = malloc(sizeof *back)) == NULL) {
		free(text);
		return;
	}
	if (mrlg_case_read_text(back, text, len, "(written)", c->dir, &cause) != 0) {
		fault(res, "a written case does not read back: %s", cause ? cause : "(no message)");
		goto out;
	}
	keys = mrlg_case_keys(&n);
	for (i = 0; i < n; i++) {
		k = &keys[i];
		a = (const char *)c + k->offset;
		b = (const char *)back + k->offset;
		switch (k->kind) {
		case MRLG_KEY_REAL:
			same = same_real(*(const double *)a, *(const double *)b);
			break;
		case MRLG_KEY_INT:
			same = *(const int *)a == *(const int *)b;
			break;
		case MRLG_KEY_TEXT:
			same = strcmp(a, b) == 0;
			break;
		case MRLG_KEY_LIST:
			same = ((const struct mrlg_list *)a)->n == ((const struct mrlg_list *)b)->n;
			for (j = 0; same && j < ((const struct mrlg_list *)a)->n; j++)
				same = same_real(((const struct mrlg_list *)a)->v[j],
				    ((const struct mrlg_list *)b)->v[j]);
			break;
		default:
			same = 0;
		}
		if (!same) {
			fault(res, "%s.%s changes when the case is written and read back",
			    k->section, k->name);
			break;
		}
	}
out:
	free(cause);
	free(back);
	free(text);
}

/* Apply the lines of the %%set segment as mrlg-report applies its --set
 * options: all in one mrlg_case_set_all, so the case is checked once (the
 * check loads the material curves) and a refusal leaves it as it was.  Empty
 * lines are skipped, and lines past mrlg-report's limit of options. */
static void
apply_sets(struct mrlg_case *c, const struct segment *seg, struct fuzz_result *res)
{
	const char *p = (const char *)seg->p, *end = p + seg->len, *nl;
	char *line[FUZZ_SETS_MAX], *cause = NULL;
	struct mrlg_case *before;
	size_t len, n = 0, i;

	if ((before = malloc(sizeof *before)) == NULL)
		return;
	while (p < end && n < FUZZ_SETS_MAX) {
		nl = memchr(p, '\n', (size_t)(end - p));
		len = nl ? (size_t)(nl - p) : (size_t)(end - p);
		/* An argument cannot hold a NUL: the line ends at the first one. */
		if (len > 0 && *p != '\0' && (line[n] = strndup(p, len)) != NULL)
			n++;
		p += len + (nl != NULL);
	}
	*before = *c;
	if (n > 0 && mrlg_case_set_all(c, (const char *const *)line, n, &cause) != 0) {
		if (cause == NULL)
			fault(res, "--set %s... refused without a message", line[0]);
		else
			note(res, cause);
		if (memcmp(before, c, sizeof *c) != 0)
			fault(res, "a refused --set %s... changed the case", line[0]);
	}
	for (i = 0; i < n; i++)
		free(line[i]);
	free(cause);
	free(before);
}

static void
run_flow(const struct mrlg_case *c, struct fuzz_result *res)
{
	struct mrlg_quantity q[FUZZ_QUANTITIES];
	struct mrlg_flow *f;
	char *cause = NULL;
	size_t n, i;

	if ((f = malloc(sizeof *f)) == NULL)
		return;
	if (mrlg_flow_run(f, c, NULL, &cause) != 0) {
		if (cause == NULL)
			fault(res, "the design flow failed without a message");
		else
			note(res, cause);
	} else {
		res->ran = 1;
		n = mrlg_flow_quantities(f, q, FUZZ_QUANTITIES);
		if (n > FUZZ_QUANTITIES)
			n = FUZZ_QUANTITIES;
		for (i = 0; i < n; i++)
			if (!isfinite(q[i].value))
				fault(res, "an accepted case gives %s = %g", q[i].key, q[i].value);
	}
	mrlg_flow_free(f);
	free(cause);
	free(f);
}

/* Read the case of an input and apply its --set lines: the case, or NULL
 * when there is nothing more to run (res says why). */
static struct mrlg_case *
read_case(const uint8_t *data, size_t size, struct segment seg[SEG_N], struct fuzz_result *res)
{
	struct mrlg_case *c;
	char *text, *cause = NULL;
	int rc;

	memset(res, 0, sizeof *res);
	fuzz_data = data;
	fuzz_size = size;
	split(data, size, seg);
	put_file(fuzz_bh, &seg[SEG_BH]);
	put_file(fuzz_bht, &seg[SEG_BHT]);
	/* A copy of exactly the case's length, so that reading past it is caught. */
	if ((text = malloc(seg[SEG_CASE].len)) == NULL && seg[SEG_CASE].len > 0)
		return NULL;
	if (seg[SEG_CASE].len > 0)
		memcpy(text, seg[SEG_CASE].p, seg[SEG_CASE].len);
	if ((c = malloc(sizeof *c)) == NULL) {
		free(text);
		return NULL;
	}
	rc = mrlg_case_read_text(c, text, seg[SEG_CASE].len, "fuzz.ini", fuzz_dir, &cause);
	free(text);
	if (rc != 0) {
		if (cause == NULL)
			fault(res, "a case was refused without a message");
		else
			note(res, cause);
		free(cause);
		cause = NULL;
		/* --set lines are still tried, on the built-in case. */
		if (!seg[SEG_SET].present || mrlg_case_builtin(c, &cause) != 0) {
			if (seg[SEG_SET].present)
				fault(res, "the built-in case is refused: %s", cause ? cause : "");
			free(cause);
			free(c);
			return NULL;
		}
		snprintf(c->dir, sizeof c->dir, "%s", fuzz_dir);
	}
	res->accepted = rc == 0;
	if (seg[SEG_SET].present)
		apply_sets(c, &seg[SEG_SET], res);
	round_trip(c, res);
	return c;
}

void
fuzz_one(const uint8_t *data, size_t size, struct fuzz_result *res)
{
	struct segment seg[SEG_N];
	struct mrlg_case *c;

	if ((c = read_case(data, size, seg, res)) == NULL)
		return;
	run_flow(c, res);
	free(c);
}

void
fuzz_case_only(const uint8_t *data, size_t size, struct fuzz_result *res)
{
	struct segment seg[SEG_N];

	free(read_case(data, size, seg, res));
}

/* An accepted curve gives finite values inside, at and beyond its data. */
static void
check_curve(const struct mrlg_curve *curve, const char *what, struct fuzz_result *res)
{
	static const double at[] = { -1.0, 0.0, 0.25, 0.5, 1.0, 2.0 };
	double x_max = mrlg_curve_x_max(curve), y;
	size_t i;

	if (!isfinite(x_max)) {
		fault(res, "%s: the data's largest x is %g", what, x_max);
		return;
	}
	for (i = 0; i < sizeof at / sizeof at[0]; i++) {
		y = mrlg_curve_eval(curve, at[i] * x_max, NULL);
		if (!isfinite(y))
			fault(res, "%s at %g gives %g", what, at[i] * x_max, y);
	}
}

void
fuzz_curves(const uint8_t *data, size_t size, struct fuzz_result *res)
{
	static struct mrlg_case *builtin;
	struct segment seg[SEG_N];
	struct mrlg_materials m;
	struct mrlg_case *c;
	char *cause = NULL;

	memset(res, 0, sizeof *res);
	fuzz_data = data;
	fuzz_size = size;
	split(data, size, seg);
	if (!seg[SEG_BH].present && !seg[SEG_BHT].present)
		seg[SEG_BH] = seg[SEG_BHT] = seg[SEG_CASE];
	put_file(fuzz_bh, &seg[SEG_BH]);
	put_file(fuzz_bht, &seg[SEG_BHT]);
	/* The built-in case is read once: this target is the curves' alone. */
	if (builtin == NULL) {
		if ((builtin = malloc(sizeof *builtin)) == NULL)
			return;
		if (mrlg_case_builtin(builtin, &cause) != 0) {
			fault(res, "the built-in case is refused: %s", cause ? cause : "");
			free(cause);
			free(builtin);
			builtin = NULL;
			return;
		}
	}
	if ((c = malloc(sizeof *c)) == NULL)
		return;
	*c = *builtin;
	snprintf(c->dir, sizeof c->dir, "%s", fuzz_dir);
	if (seg[SEG_BH].present)
		snprintf(c->steel_curve, sizeof c->steel_curve, "fuzz.bh");
	if (seg[SEG_BHT].present)
		snprintf(c->fluid_curve, sizeof c->fluid_curve, "fuzz.bht");
	if (mrlg_materials_load(&m, c, &cause) != 0) {
		if (cause == NULL)
			fault(res, "a curve was refused without a message");
		else
			note(res, cause);
		goto out;
	}
	res->accepted = res->ran = 1;
	check_curve(m.steel_H_of_B, "the steel's H(B)", res);
	check_curve(m.fluid_B_of_H, "the fluid's B(H)", res);
	check_curve(m.fluid_tau_of_H, "the fluid's tau_y(H)", res);
	check_curve(m.fluid_H_of_tau, "the fluid's H(tau_y)", res);
	mrlg_materials_free(&m);
out:
	free(cause);
	free(c);
}

/* A grid point of an accepted distribution: finite and within the key's range. */
static void
check_point(const struct mrlg_key *k, double v, int at, struct fuzz_result *res)
{
	if (!isfinite(v) || v > k->max || v < k->min || (k->min_open && v == k->min))
		fault(res, "%s.%s: grid point %d is %g, outside [%g, %g]", k->section, k->name,
		    at, v, k->min, k->max);
}

/* A draw of an accepted distribution: finite, and within the distribution's
 * own bounds where it has them (a normal's tail may leave the key's range:
 * the survey marks such a sample out of range, it does not clip it). */
static void
check_draw(const struct mrlg_dist *d, double v, double u, struct fuzz_result *res)
{
	double lo = -HUGE_VAL, hi = HUGE_VAL;
	int j, listed = d->kind != MRLG_DIST_LIST;

	if (d->kind == MRLG_DIST_UNIFORM)
		lo = d->a, hi = d->b;
	else if (d->kind == MRLG_DIST_TRUNCNORMAL)
		lo = d->lo, hi = d->hi;
	for (j = 0; !listed && j < d->n; j++)
		listed = v == d->v[j];
	if (!isfinite(v) || v < lo || v > hi || !listed)
		fault(res, "the draw at u = %g is %g (bounds %g, %g%s)", u, v, lo, hi,
		    listed ? "" : ", not a listed value");
}

void
fuzz_dist(const uint8_t *data, size_t size, struct fuzz_result *res)
{
	static const double u[] = { 1e-300, 1e-12, 0.001, 0.3, 0.5, 0.7, 0.999, 1 - 1e-12 };
	const struct mrlg_key *k = NULL;
	struct mrlg_dist d;
	char *text, *eq, *cause = NULL;
	const char *dist;
	size_t i;
	int j;

	memset(res, 0, sizeof *res);
	fuzz_data = data;
	fuzz_size = size;
	/* An argument or a case value: no NUL inside, so the text ends at one. */
	if ((text = strndup((const char *)data, size)) == NULL)
		return;
	dist = text;
	if ((eq = strchr(text, '=')) != NULL) {
		*eq = '\0';
		k = mrlg_case_key_find(text);
		dist = eq + 1;
	}
	if (k == NULL || (k->kind != MRLG_KEY_REAL))
		k = mrlg_case_key_find("impact.Vsink");
	if (mrlg_dist_parse(&d, dist, k->unit, k->min, k->max, k->min_open, &cause) != 0) {
		if (cause == NULL)
			fault(res, "a distribution was refused without a message");
		else
			note(res, cause);
		goto out;
	}
	res->accepted = res->ran = 1;
	if (mrlg_dist_is_random(&d)) {
		for (i = 0; i < sizeof u / sizeof u[0]; i++)
			check_draw(&d, mrlg_dist_quantile(&d, u[i]), u[i], res);
	} else if (d.n < 2 || d.n > MRLG_DIST_GRID_MAX) {
		fault(res, "a grid of %d points was accepted", d.n);
	} else {
		for (j = 0; j < d.n; j += j < 3 || j + 4 > d.n ? 1 : d.n / 7 + 1)
			check_point(k, mrlg_dist_grid_point(&d, j), j, res);
	}
out:
	free(cause);
	free(text);
}

/* A refusal of the measurement reader names the file and a line: "fuzz.csv:N: ". */
static int
names_line(const char *msg)
{
	const char *p;

	if (strncmp(msg, "fuzz.csv:", 9) != 0)
		return 0;
	for (p = msg + 9; isdigit((unsigned char)*p); p++)
		;
	return p > msg + 9 && msg[9] != '0' && p[0] == ':' && p[1] == ' ';
}

/* An accepted measurement: enough rows, time finite and strictly rising,
 * every measured value finite, finite noise, a touchdown inside the record
 * or a refusal with a message. */
static void
check_measure(const struct mrlg_measure *m, struct fuzz_result *res)
{
	size_t i, n_q = 0;
	double noise, t0 = NAN;
	char *cause = NULL;
	int q;

	if (m->n < MRLG_MEASURE_MIN_ROWS)
		fault(res, "a measurement of %zu rows was accepted", m->n);
	for (i = 0; i < m->n; i++)
		if (!isfinite(m->t[i]) || (i > 0 && !(m->t[i] > m->t[i - 1]))) {
			fault(res, "time at row %zu is %g after %g", i, m->t[i],
			    i > 0 ? m->t[i - 1] : NAN);
			break;
		}
	for (q = 0; q < MRLG_MQ_N; q++) {
		if (m->v[q] == NULL)
			continue;
		n_q++;
		for (i = 0; i < m->n; i++)
			if (!isfinite(m->v[q][i])) {
				fault(res, "%s at row %zu is %g", mrlg_mq_name(q), i, m->v[q][i]);
				break;
			}
		noise = mrlg_measure_noise(m, q);
		if (!isfinite(noise) || noise < 0)
			fault(res, "the noise of %s is %g", mrlg_mq_name(q), noise);
	}
	if (n_q == 0)
		fault(res, "a measurement of time alone was accepted");
	if (mrlg_measure_touchdown(m, &t0, &cause) == 0) {
		if (!isfinite(t0) || t0 < m->t[0] || t0 > m->t[m->n - 1])
			fault(res, "touchdown at %g s, outside the record %g-%g s", t0, m->t[0],
			    m->t[m->n - 1]);
	} else if (cause == NULL) {
		fault(res, "no touchdown, and no message");
	} else {
		note(res, cause);
	}
	free(cause);
}

void
fuzz_measure(const uint8_t *data, size_t size, struct fuzz_result *res)
{
	struct mrlg_measure m;
	char *text, *cause = NULL;

	memset(res, 0, sizeof *res);
	fuzz_data = data;
	fuzz_size = size;
	/* A copy of exactly the input's length, so that reading past it is caught. */
	if ((text = malloc(size > 0 ? size : 1)) == NULL)
		return;
	memcpy(text, data, size);
	if (mrlg_measure_read_text(&m, text, size, "fuzz.csv", &cause) != 0) {
		if (cause == NULL)
			fault(res, "a measurement was refused without a message");
		else if (!names_line(cause))
			fault(res, "a refusal does not name the file and line: %s", cause);
		else
			note(res, cause);
	} else {
		res->accepted = res->ran = 1;
		check_measure(&m, res);
	}
	mrlg_measure_free(&m);
	free(cause);
	free(text);
}
