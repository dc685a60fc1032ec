/* measure.c - reading a measured drop test (CSV of rig data) into SI arrays,
 * its noise and its touchdown. */
#include <config.h>

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "error.h"
#include "file-read.h"
#include "measure.h"
#include "units.h"

#define MEAS_T		MRLG_MQ_N	/* the time column's slot in line[] */
#define MEAS_FIELDS_MAX	64		/* most columns of a header */
#define MEAS_FIELD_MAX	128		/* longest field, bytes */

static const struct {
	const char *name, *alias1, *alias2, *unit, *label;
} mq_table[MRLG_MQ_N + 1] = {
	[MRLG_MQ_STROKE] = { "stroke", "s", NULL, "m", "strut stroke" },
	[MRLG_MQ_FS] = { "Fs", NULL, NULL, "N", "strut force" },
	[MRLG_MQ_FT] = { "Ft", NULL, NULL, "N", "tyre force" },
	[MRLG_MQ_ACC] = { "acceleration", "acc", "a", "m/s2", "drop-mass acceleration" },
	[MRLG_MQ_P1] = { "P1", NULL, NULL, "Pa", "chamber-1 pressure" },
	[MRLG_MQ_P2] = { "P2", NULL, NULL, "Pa", "chamber-2 pressure" },
	[MEAS_T] = { "t", "time", NULL, "s", "time" },
};

const char *
mrlg_mq_name(enum mrlg_mq q)
{
	return mq_table[q].name;
}

const char *
mrlg_mq_unit(enum mrlg_mq q)
{
	return mq_table[q].unit;
}

const char *
mrlg_mq_label(enum mrlg_mq q)
{
	return mq_table[q].label;
}

/* One column of the header: which quantity (-1: ignored) and its affine
 * conversion to SI, si = scale x + shift. */
struct column {
	int q;
	double scale, shift;
};

struct reader {
	const char *file;
	const char *pos, *end;
	int lineno;
	char delim;
	int ncol;
	struct column col[MEAS_FIELDS_MAX];
	size_t alloc;
};

void
mrlg_measure_free(struct mrlg_measure *m)
{
	int q;

	free(m->t);
	for (q = 0; q < MRLG_MQ_N; q++)
		free(m->v[q]);
	memset(m, 0, sizeof *m);
}

/* The next line of the input without its line end, or NULL at the end. */
static const char *
next_line(struct reader *r, size_t *len)
{
	const char *p = r->pos, *nl;

	if (p >= r->end)
		return NULL;
	nl = memchr(p, '\n', (size_t)(r->end - p));
	*len = nl ? (size_t)(nl - p) : (size_t)(r->end - p);
	r->pos = p + *len + (nl != NULL);
	r->lineno++;
	if (*len > 0 && p[*len - 1] == '\r')
		(*len)--;
	return p;
}

/* A line with nothing but blanks, or a '#' comment. */
static int
line_ignored(const char *p, size_t len)
{
	while (len > 0 && isspace((unsigned char)*p)) {
		p++;
		len--;
	}
	return len == 0 || *p == '#';
}

/* Split a line into at most max fields, each trimmed, NUL-terminated, in
 * buf; returns the count, or -1 when a field is too long or there are too
 * many. */
static int
split(const char *p, size_t len, char delim, char buf[][MEAS_FIELD_MAX], int max)
{
	const char *end = p + len, *q;
	int n = 0;
	size_t flen;

	for (;;) {
		q = memchr(p, delim, (size_t)(end - p));
		if (q == NULL)
			q = end;
		while (p < q && isspace((unsigned char)*p))
			p++;
		flen = (size_t)(q - p);
		while (flen > 0 && isspace((unsigned char)p[flen - 1]))
			flen--;
		if (n == max || flen >= MEAS_FIELD_MAX)
			return -1;
		memcpy(buf[n], p, flen);
		buf[n][flen] = '\0';
		n++;
		if (q == end)
			return n;
		p = q + 1;
	}
}

static int
quantity_of(const char *name)
{
	int q;

	for (q = 0; q <= MEAS_T; q++)
		if (strcasecmp(name, mq_table[q].name) == 0 ||
		    (mq_table[q].alias1 && strcasecmp(name, mq_table[q].alias1) == 0) ||
		    (mq_table[q].alias2 && strcasecmp(name, mq_table[q].alias2) == 0))
			return q;
	return -1;
}

/* Read one header field "name (unit)" or "name [unit]" into column c. */
static int
read_header_field(struct reader *r, struct mrlg_measure *m, int i, char *field,
    struct column *c, char **cause)
{
	char *open = strpbrk(field, "(["), *close, *end, num[MEAS_FIELD_MAX + 4];
	char *why = NULL;
	double one, zero;

	c->q = -1;
	if (open != NULL) {
		close = strchr(open, *open == '(' ? ')' : ']');
		if (close == NULL || close[1] != '\0')
			return mrlg_error(cause, "%s:%d: column %d '%s': the unit must close the "
			    "field, as in 'Fs (kN)'", r->file, r->lineno, i + 1, field);
		*close = '\0';
		for (end = open; end > field && isspace((unsigned char)end[-1]); end--)
			;
		*end = '\0';
		open++;
		while (isspace((unsigned char)*open))
			open++;
	}
	if ((c->q = quantity_of(field)) < 0)
		return 0;	/* another channel of the rig */
	if (m->line[c->q] != 0)
		return mrlg_error(cause, "%s:%d: column %d: %s is given twice", r->file,
		    r->lineno, i + 1, mq_table[c->q].name);
	if (open == NULL || *open == '\0')
		return mrlg_error(cause, "%s:%d: column %d '%s': no unit; write it as in "
		    "'%s (%s)'", r->file, r->lineno, i + 1, field, mq_table[c->q].name,
		    mq_table[c->q].unit);
	snprintf(num, sizeof num, "1 %s", open);
	if (mrlg_units_to_si(num, mq_table[c->q].unit, &one, &why) != 0) {
		mrlg_error(cause, "%s:%d: column %d '%s (%s)': %s (the %s is in %s)", r->file,
		    r->lineno, i + 1, field, open, why, mq_table[c->q].label,
		    mq_table[c->q].unit);
		free(why);
		return -1;
	}
	snprintf(num, sizeof num, "0 %s", open);
	mrlg_units_to_si(num, mq_table[c->q].unit, &zero, NULL);
	c->scale = one - zero;
	c->shift = zero;
	m->line[c->q] = r->lineno;
	return 0;
}

static int
read_header(struct reader *r, struct mrlg_measure *m, char **cause)
{
	char fields[MEAS_FIELDS_MAX][MEAS_FIELD_MAX];
	const char *p;
	size_t len;
	int i;

	do {
		if ((p = next_line(r, &len)) == NULL)
			return mrlg_error(cause, "%s:%d: no header row (expected e.g. "
			    "'t (s), stroke (mm), Fs (kN)')", r->file, r->lineno > 0 ?
			    r->lineno : 1);
	} while (line_ignored(p, len));
	if (memchr(p, '\0', len) != NULL)
		return mrlg_error(cause, "%s:%d: contains a NUL byte (not a text file)",
		    r->file, r->lineno);
	r->delim = memchr(p, '\t', len) ? '\t' : memchr(p, ';', len) ? ';' : ',';
	if ((r->ncol = split(p, len, r->delim, fields, MEAS_FIELDS_MAX)) < 0)
		return mrlg_error(cause, "%s:%d: header has more than %d columns or a field "
		    "over %d characters", r->file, r->lineno, MEAS_FIELDS_MAX,
		    MEAS_FIELD_MAX - 1);
	for (i = 0; i < r->ncol; i++)
		if (read_header_field(r, m, i, fields[i], &r->col[i], cause) != 0)
			return -1;
	if (m->line[MEAS_T] == 0)
		return mrlg_error(cause, "%s:%d: no time column (expected 't (s)')", r->file,
		    r->lineno);
	for (i = 0; i < MRLG_MQ_N; i++)
		if (m->line[i] != 0)
			return 0;
	return mrlg_error(cause, "%s:%d: no measured quantity besides time (expected any "
	    "of stroke, Fs, Ft, acceleration, P1, P2)", r->file, r->lineno);
}

/* A field that stands for a missing value. */
static int
field_missing(const char *f)
{
	return *f == '\0' || strcasecmp(f, "nan") == 0 || strcasecmp(f, "-nan") == 0 ||
	    strcasecmp(f, "na") == 0 || strcasecmp(f, "n/a") == 0;
}

/* Parse a number the way an engineer writes it (no hexadecimal, no inf). */
static int
field_number(struct reader *r, char *f, double *v)
{
	char *end, *p;

	if (r->delim == ';')
		for (p = f; *p != '\0'; p++)
			if (*p == ',')
				*p = '.';
	if (!isdigit((unsigned char)f[0]) && f[0] != '.' && f[0] != '-' && f[0] != '+')
		return -1;
	if (strpbrk(f, "xXiInN") != NULL)
		return -1;
	errno = 0;
	*v = strtod(f, &end);
	return end == f || *end != '\0' || !isfinite(*v) ? -1 : 0;
}

static int
grow(struct reader *r, struct mrlg_measure *m)
{
	size_t want = r->alloc ? 2 * r->alloc : 1024;
	double *p;
	int q;

	if ((p = realloc(m->t, want * sizeof *p)) == NULL)
		return -1;
	m->t = p;
	for (q = 0; q < MRLG_MQ_N; q++) {
		if (m->line[q] == 0)
			continue;
		if ((p = realloc(m->v[q], want * sizeof *p)) == NULL)
			return -1;
		m->v[q] = p;
	}
	r->alloc = want;
	return 0;
}

/* One data row: stored, skipped (a missing value) or refused. */
static int
read_row(struct reader *r, struct mrlg_measure *m, const char *p, size_t len,
    int *prev_line, char **cause)
{
	char fields[MEAS_FIELDS_MAX][MEAS_FIELD_MAX];
	double row[MRLG_MQ_N + 1];
	int n, i, missing = 0;

	if (memchr(p, '\0', len) != NULL)
		return mrlg_error(cause, "%s:%d: contains a NUL byte (not a text file)",
		    r->file, r->lineno);
	n = split(p, len, r->delim, fields, MEAS_FIELDS_MAX);
	/* A delimiter at the end of the row leaves empty fields: harmless. */
	while (n > r->ncol && fields[n - 1][0] == '\0')
		n--;
	if (n != r->ncol)
		return mrlg_error(cause, "%s:%d: %d fields where the header has %d", r->file,
		    r->lineno, n < 0 ? MEAS_FIELDS_MAX + 1 : n, r->ncol);
	for (i = 0; i < n; i++) {
		const struct column *c = &r->col[i];
		double v;

		if (c->q < 0)
			continue;
		if (field_missing(fields[i])) {
			missing = 1;
			continue;
		}
		if (field_number(r, fields[i], &v) != 0)
			return mrlg_error(cause, "%s:%d: column %d (%s): '%s' is not a number",
			    r->file, r->lineno, i + 1, mq_table[c->q].name, fields[i]);
		row[c->q] = c->scale * v + c->shift;
		/* A finite number in a large unit ("1e300 GN") may not be in SI. */
		if (!isfinite(row[c->q]))
			return mrlg_error(cause, "%s:%d: column %d (%s): '%s' is out of range "
			    "once converted to %s", r->file, r->lineno, i + 1,
			    mq_table[c->q].name, fields[i], mq_table[c->q].unit);
	}
	if (missing) {
		m->skipped++;
		return 0;
	}
	if (m->n > 0 && !(row[MEAS_T] > m->t[m->n - 1]))
		return mrlg_error(cause, "%s:%d: time %.9g s does not increase (%.9g s on line "
		    "%d)", r->file, r->lineno, row[MEAS_T], m->t[m->n - 1], *prev_line);
	if (m->n == r->alloc && grow(r, m) != 0)
		return mrlg_error(cause, "%s:%d: out of memory", r->file, r->lineno);
	m->t[m->n] = row[MEAS_T];
	for (i = 0; i < MRLG_MQ_N; i++)
		if (m->line[i] != 0)
			m->v[i][m->n] = row[i];
	m->n++;
	*prev_line = r->lineno;
	return 0;
}

int
mrlg_measure_read_text(struct mrlg_measure *m, const char *text, size_t len,
    const char *file, char **cause)
{
	struct reader r = { 0 };
	const char *p;
	size_t llen;
	int prev_line = 0;

	memset(m, 0, sizeof *m);
	snprintf(m->file, sizeof m->file, "%s", file);
	r.file = file;
	r.pos = text;
	r.end = text + len;
	if (len >= 3 && memcmp(text, "\xef\xbb\xbf", 3) == 0)
		r.pos += 3;	/* a byte-order mark */
	if (read_header(&r, m, cause) != 0)
		goto fail;
	while ((p = next_line(&r, &llen)) != NULL) {
		if (line_ignored(p, llen))
			continue;
		if (read_row(&r, m, p, llen, &prev_line, cause) != 0)
			goto fail;
	}
	if (m->n < MRLG_MEASURE_MIN_ROWS) {
		mrlg_error(cause, "%s:%d: %zu usable rows (%zu skipped for missing values); a "
		    "drop test needs at least %d", file, r.lineno, m->n, m->skipped,
		    MRLG_MEASURE_MIN_ROWS);
		goto fail;
	}
	return 0;
fail:
	mrlg_measure_free(m);
	return -1;
}

int
mrlg_measure_read_file(struct mrlg_measure *m, const char *path, char **cause)
{
	char *text;
	size_t len;
	int rc;

	memset(m, 0, sizeof *m);
	if (mrlg_file_read(path, MRLG_MEASURE_MAX_BYTES, "a drop test", &text, &len, cause) != 0)
		return -1;
	rc = mrlg_measure_read_text(m, text, len, path, cause);
	free(text);
	return rc;
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/* The median of the n values of v (v is reordered). */
static double
median(double *v, size_t n)
{
	qsort(v, n, sizeof *v, cmp_double);
	return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double
mrlg_measure_noise(const struct mrlg_measure *m, enum mrlg_mq q)
{
	const double *t = m->t, *y = m->v[q];
	double *e, lo = y[0], hi = y[0], sigma = 0.0, a, b;
	size_t i;

	for (i = 1; i < m->n; i++) {
		lo = fmin(lo, y[i]);
		hi = fmax(hi, y[i]);
	}
	if ((e = malloc(m->n * sizeof *e)) != NULL && m->n >= 3) {
		/* Each row against the line through its neighbours: with noise
		 * of deviation σ the difference has σ √(1 + a² + b²). */
		for (i = 1; i + 1 < m->n; i++) {
			a = (t[i + 1] - t[i]) / (t[i + 1] - t[i - 1]);
			b = 1.0 - a;
			e[i - 1] = fabs(y[i] - a * y[i - 1] - b * y[i + 1]) /
			    sqrt(1.0 + a * a + b * b);
		}
		sigma = median(e, m->n - 2) / 0.6745;
	}
	free(e);
	return fmax(sigma, 1e-4 * (hi - lo));
}

int
mrlg_measure_touchdown(const struct mrlg_measure *m, double *t0, char **cause)
{
	enum mrlg_mq q = m->v[MRLG_MQ_FT] ? MRLG_MQ_FT : m->v[MRLG_MQ_STROKE] ?
	    MRLG_MQ_STROKE : MRLG_MQ_FS;
	const double *y = m->v[q], *t = m->t;
	size_t k = m->n / 20 > 10 ? m->n / 20 : 10, i, j;
	double *head, base, peak, thr;

	if (y == NULL)
		return mrlg_error(cause, "%s: no tyre force, stroke or strut force to find "
		    "the touchdown in; give measurement.time_offset", m->file);
	if ((head = malloc(k * sizeof *head)) == NULL)
		return mrlg_error(cause, "%s: out of memory", m->file);
	memcpy(head, y, k * sizeof *head);
	base = median(head, k);
	free(head);
	for (i = 0, peak = base; i < m->n; i++)
		peak = fmax(peak, y[i]);
	thr = fmax(5.0 * mrlg_measure_noise(m, q), 0.02 * (peak - base));
	for (i = 0; i < m->n && y[i] <= base + thr; i++)
		;
	if (i == m->n || peak - base <= 0.0)
		return mrlg_error(cause, "%s: the %s never rises above its noise; give "
		    "measurement.time_offset", m->file, mq_table[q].label);
	if (i < k / 2)
		return mrlg_error(cause, "%s: the %s rises at %g s, in the first rows of the "
		    "record, before its baseline can be seen; give measurement.time_offset",
		    m->file, mq_table[q].label, t[i]);
	for (j = i; j < m->n && y[j] <= base + 2.0 * thr; j++)
		;
	if (j == m->n || j == i)
		*t0 = t[i - 1];
	else
		*t0 = t[i] - (y[i] - base) * (t[j] - t[i]) / (y[j] - y[i]);
	/* The edge's line cannot put touchdown after the rise or before the record. */
	*t0 = fmin(fmax(*t0, t[0]), t[i]);
	return 0;
}
