/* material.c - monotone material curves from whitespace-separated data files.
 *
 * A file holds one row per point, '#' starts a comment; the steel file has
 * columns H (A/m) and B (T), the fluid file H (A/m), B (T) and tau_y (Pa).
 * Every column must increase strictly, so each curve can be inverted; GSL's
 * Steffen interpolation keeps the interpolant monotone between the points.
 *
 * The curves of the data built into mrlg are made once a process and shared
 * by every mrlg_materials that reads them (a case is checked after each
 * --set, and the flow loads its materials again): they are never freed, and
 * no one writes to a curve once it is made. */
#include <config.h>

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

#include "case.h"
#include "error.h"
#include "file-read.h"
#include "material.h"
#include "number.h"

#define MATERIAL_MAX_POINTS 4096
#define MATERIAL_MAX_COLS 3
#define MATERIAL_MAX_BYTES (1 << 20)
/* Built-in data files whose curves are kept (each once as a steel and once
 * as a fluid at most). */
#define MATERIAL_BUILTIN_SLOTS 8

struct mrlg_curve {
	gsl_interp *interp;
	double *x, *y;
	size_t n;
	int shared;		/* a built-in file's: kept for the process */
};

struct table {
	double *col[MATERIAL_MAX_COLS];
	int *line;		/* the file's line of each point */
	size_t n, size;		/* points, and room for them */
};

/* The curves of one built-in data file read with ncol columns. */
struct builtin_curves {
	const char *text;	/* the built-in text: its address names it */
	size_t ncol;
	struct mrlg_curve *curve[MATERIAL_MAX_COLS];
};

static pthread_mutex_t material_lock = PTHREAD_MUTEX_INITIALIZER;
static struct builtin_curves material_builtin[MATERIAL_BUILTIN_SLOTS];

static void
curve_free(struct mrlg_curve *curve)
{
	if (curve == NULL || curve->shared)
		return;
	if (curve->interp != NULL)
		gsl_interp_free(curve->interp);
	free(curve->x);
	free(curve->y);
	free(curve);
}

static struct mrlg_curve *
curve_new(const double *x, const double *y, size_t n)
{
	struct mrlg_curve *curve = calloc(1, sizeof *curve);

	if (curve == NULL)
		return NULL;
	curve->n = n;
	curve->x = malloc(n * sizeof *curve->x);
	curve->y = malloc(n * sizeof *curve->y);
	curve->interp = gsl_interp_alloc(gsl_interp_steffen, n);
	if (curve->x == NULL || curve->y == NULL || curve->interp == NULL) {
		curve_free(curve);
		return NULL;
	}
	memcpy(curve->x, x, n * sizeof *x);
	memcpy(curve->y, y, n * sizeof *y);
	gsl_interp_init(curve->interp, curve->x, curve->y, n);
	return curve;
}

double
mrlg_curve_eval(const struct mrlg_curve *curve, double x, int *inside)
{
	const double *cx = curve->x, *cy = curve->y;
	size_t n = curve->n;

	if (inside != NULL)
		*inside = x >= cx[0] && x <= cx[n - 1];
	if (x < cx[0])
		return cy[0] + (x - cx[0]) * (cy[1] - cy[0]) / (cx[1] - cx[0]);
	if (x > cx[n - 1])
		return cy[n - 1] + (x - cx[n - 1]) * (cy[n - 1] - cy[n - 2]) / (cx[n - 1] - cx[n - 2]);
	/* A NULL accelerator keeps evaluation thread-safe. */
	return gsl_interp_eval(curve->interp, cx, cy, x, NULL);
}

double
mrlg_curve_x_max(const struct mrlg_curve *curve)
{
	return curve->x[curve->n - 1];
}

/* Room for one more point in t's ncol columns; 0 or -1. */
static int
table_grow(struct table *t, size_t ncol)
{
	size_t size = t->size ? 2 * t->size : 64, i;
	void *p;

	if (t->n < t->size)
		return 0;
	for (i = 0; i < ncol; i++) {
		if ((p = realloc(t->col[i], size * sizeof *t->col[i])) == NULL)
			return -1;
		t->col[i] = p;
	}
	if ((p = realloc(t->line, size * sizeof *t->line)) == NULL)
		return -1;
	t->line = p;
	t->size = size;
	return 0;
}

/* Parse the rows of a data file into t, ncol columns each. */
static int
table_parse(struct table *t, const char *text, size_t len, size_t ncol, const char *file,
    char **cause)
{
	const char *p = text, *end = text + len, *eol, *next;
	char row[512], *q;
	int lineno = 0, rc;
	size_t i;

	memset(t, 0, sizeof *t);
	/* A UTF-8 byte-order mark reads as in a case file: as nothing. */
	if (len >= 3 && memcmp(p, "\xef\xbb\xbf", 3) == 0)
		p += 3;
	while (p < end) {
		lineno++;
		eol = memchr(p, '\n', (size_t)(end - p));
		if (eol == NULL)
			eol = end;
		if ((size_t)(eol - p) >= sizeof row)
			return mrlg_error(cause, "%s:%d: line too long", file, lineno);
		if (memchr(p, '\0', (size_t)(eol - p)) != NULL)
			return mrlg_error(cause, "%s:%d: contains a NUL byte", file, lineno);
		memcpy(row, p, (size_t)(eol - p));
		row[eol - p] = '\0';
		p = eol + 1;
		if ((q = strchr(row, '#')) != NULL)
			*q = '\0';
		for (q = row; isspace((unsigned char)*q); q++)
			;
		if (*q == '\0')
			continue;
		if (t->n == MATERIAL_MAX_POINTS)
			return mrlg_error(cause, "%s:%d: more than %d points", file, lineno,
			    MATERIAL_MAX_POINTS);
		if (table_grow(t, ncol) != 0)
			return mrlg_error(cause, "%s: out of memory", file);
		for (i = 0; i < ncol; i++) {
			rc = mrlg_number_scan(q, &t->col[i][t->n], &next);
			if (rc == MRLG_NUMBER_OVERFLOW)
				return mrlg_error(cause, "%s:%d: column %zu: '%.*s' is out of range",
				    file, lineno, i + 1, (int)strcspn(q, " \t\r\v\f"), q);
			if (rc != MRLG_NUMBER_OK || (*next != '\0' && !isspace((unsigned char)*next)))
				return mrlg_error(cause, "%s:%d: expected %zu numbers", file, lineno, ncol);
			for (q = row + (next - row); isspace((unsigned char)*q); q++)
				;
		}
		while (isspace((unsigned char)*q))
			q++;
		if (*q != '\0')
			return mrlg_error(cause, "%s:%d: expected %zu numbers", file, lineno, ncol);
		t->line[t->n++] = lineno;
	}
	if (t->n < 3)
		return mrlg_error(cause, "%s: needs at least 3 points, has %zu", file, t->n);
	for (i = 0; i < ncol; i++) {
		size_t j;

		for (j = 1; j < t->n; j++)
			if (!(t->col[i][j] > t->col[i][j - 1]))
				return mrlg_error(cause, "%s:%d: curve is not monotone: column %zu "
				    "must increase strictly (%g after %g)", file, t->line[j], i + 1,
				    t->col[i][j], t->col[i][j - 1]);
	}
	return 0;
}

static void
table_free(struct table *t)
{
	size_t i;

	for (i = 0; i < MATERIAL_MAX_COLS; i++)
		free(t->col[i]);
	free(t->line);
}

/* Where the data file that case c names is: its built-in text in *builtin
 * (*len bytes), or *builtin NULL and the file at path.  shown receives the
 * name for messages.  Returns 0, or -1 with *cause. */
static int
data_locate(const struct mrlg_case *c, const char *name, const char **builtin, size_t *len,
    char *path, size_t path_size, char *shown, size_t shown_size, char **cause)
{
	struct stat st;
	int bare = strchr(name, '/') == NULL;

	*builtin = NULL;
	if (name[0] == '/' || c->dir[0] == '\0')
		snprintf(path, path_size, "%s", name);
	else
		snprintf(path, path_size, "%s/%s", c->dir, name);
	snprintf(shown, shown_size, "%s", path);
	/* A case without a directory (the built-in one) never looks in the
	 * current directory for a bare name. */
	if (bare && (c->dir[0] == '\0' || (lstat(path, &st) != 0 && errno == ENOENT))) {
		if ((*builtin = mrlg_builtin_file(name, len)) == NULL)
			return mrlg_error(cause, "%s: no such built-in data file (a case without "
			    "a directory reads only those)", name);
		snprintf(shown, shown_size, "%s (built-in)", name);
	}
	return 0;
}

int
mrlg_data_file_read(const struct mrlg_case *c, const char *name, char **text, size_t *len,
    char *shown, size_t shown_size, char **cause)
{
	const char *builtin;
	char path[2 * MRLG_TEXT_MAX + 2];

	*text = NULL;
	if (data_locate(c, name, &builtin, len, path, sizeof path, shown, shown_size, cause) != 0)
		return -1;
	if (builtin == NULL)
		return mrlg_file_read(path, MATERIAL_MAX_BYTES, "a data file", text, len, cause);
	if ((*text = malloc(*len + 1)) == NULL)
		return mrlg_error(cause, "%s: out of memory", shown);
	memcpy(*text, builtin, *len + 1);
	return 0;
}

/* The curves of a table: the steel's H(B) (2 columns), or the fluid's B(H),
 * tau_y(H) and H(tau_y) (3 columns). */
static int
curves_make(const struct table *t, size_t ncol, struct mrlg_curve *curve[MATERIAL_MAX_COLS])
{
	size_t i, made = ncol == 2 ? 1 : 3;

	memset(curve, 0, MATERIAL_MAX_COLS * sizeof *curve);
	if (ncol == 2) {
		curve[0] = curve_new(t->col[1], t->col[0], t->n);
	} else {
		curve[0] = curve_new(t->col[0], t->col[1], t->n);
		curve[1] = curve_new(t->col[0], t->col[2], t->n);
		curve[2] = curve_new(t->col[2], t->col[0], t->n);
	}
	for (i = 0; i < made; i++)
		if (curve[i] == NULL)
			return -1;
	return 0;
}

/* The curves of text (a data file of ncol columns, named file in messages). */
static int
curves_parse(const char *text, size_t len, size_t ncol, const char *file,
    struct mrlg_curve *curve[MATERIAL_MAX_COLS], char **cause)
{
	struct table t;
	size_t i;
	int rc;

	memset(curve, 0, MATERIAL_MAX_COLS * sizeof *curve);
	if ((rc = table_parse(&t, text, len, ncol, file, cause)) == 0 &&
	    (rc = curves_make(&t, ncol, curve)) != 0) {
		mrlg_error(cause, "out of memory");
		for (i = 0; i < MATERIAL_MAX_COLS; i++)
			curve_free(curve[i]);
	}
	table_free(&t);
	return rc;
}

/* The curves of a built-in text, made on its first use and kept. */
static int
curves_builtin(const char *text, size_t len, size_t ncol, const char *file,
    struct mrlg_curve *curve[MATERIAL_MAX_COLS], char **cause)
{
	struct builtin_curves *b;
	size_t i, k;
	int rc = 0;

	pthread_mutex_lock(&material_lock);
	for (i = 0; i < MATERIAL_BUILTIN_SLOTS; i++) {
		b = &material_builtin[i];
		if (b->text == NULL || (b->text == text && b->ncol == ncol))
			break;
	}
	if (i < MATERIAL_BUILTIN_SLOTS && b->text != NULL) {
		memcpy(curve, b->curve, sizeof b->curve);
	} else if ((rc = curves_parse(text, len, ncol, file, curve, cause)) == 0 &&
	    i < MATERIAL_BUILTIN_SLOTS) {
		for (k = 0; k < MATERIAL_MAX_COLS; k++)
			if (curve[k] != NULL)
				curve[k]->shared = 1;
		memcpy(b->curve, curve, sizeof b->curve);
		b->ncol = ncol;
		b->text = text;
	}
	pthread_mutex_unlock(&material_lock);
	return rc;
}

/* The curves of the data file that case c names. */
static int
curves_load(const struct mrlg_case *c, const char *name, size_t ncol,
    struct mrlg_curve *curve[MATERIAL_MAX_COLS], char *shown, size_t shown_size, char **cause)
{
	const char *builtin;
	char path[2 * MRLG_TEXT_MAX + 2], *text = NULL;
	size_t len = 0;
	int rc;

	if (data_locate(c, name, &builtin, &len, path, sizeof path, shown, shown_size, cause) != 0)
		return -1;
	if (builtin != NULL)
		return curves_builtin(builtin, len, ncol, shown, curve, cause);
	if (mrlg_file_read(path, MATERIAL_MAX_BYTES, "a data file", &text, &len, cause) != 0)
		return -1;
	rc = curves_parse(text, len, ncol, shown, curve, cause);
	free(text);
	return rc;
}

static int
fluid_agrees(const struct mrlg_materials *m, const struct mrlg_case *c, const char *shown,
    char **cause)
{
	double B = mrlg_curve_eval(m->fluid_B_of_H, c->Hf, NULL);
	double tau = mrlg_curve_eval(m->fluid_tau_of_H, c->Hf, NULL);
	const struct mrlg_curve *curve = m->fluid_B_of_H;

	/* Outside its data the curve is only extrapolated: no evidence for the
	 * fluid's point. */
	if (c->Hf < curve->x[0] || c->Hf > curve->x[curve->n - 1])
		return mrlg_error(cause, "%s: its data span H = %.4g-%.4g kA/m, fluid.Hf = %.4g "
		    "kA/m lies outside", shown, curve->x[0] * 1e-3, curve->x[curve->n - 1] * 1e-3,
		    c->Hf * 1e-3);
	if (fabs(B - c->Bf) > 0.02 * c->Bf)
		return mrlg_error(cause, "%s: gives B = %.4g T at Hf = %.4g kA/m, but fluid.Bf is "
		    "%.4g T", shown, B, c->Hf * 1e-3, c->Bf);
	if (fabs(tau - c->tau_y_max) > 0.02 * c->tau_y_max)
		return mrlg_error(cause, "%s: gives tau_y = %.4g kPa at Hf = %.4g kA/m, but "
		    "fluid.tau_y_max is %.4g kPa", shown, tau * 1e-3, c->Hf * 1e-3,
		    c->tau_y_max * 1e-3);
	return 0;
}

int
mrlg_materials_load(struct mrlg_materials *m, const struct mrlg_case *c, char **cause)
{
	struct mrlg_curve *steel[MATERIAL_MAX_COLS], *fluid[MATERIAL_MAX_COLS];
	char shown[2 * MRLG_TEXT_MAX + 16];
	int rc;

	memset(m, 0, sizeof *m);
	gsl_set_error_handler_off();
	if (curves_load(c, c->steel_curve, 2, steel, shown, sizeof shown, cause) != 0)
		return -1;
	m->steel_H_of_B = steel[0];
	if (curves_load(c, c->fluid_curve, 3, fluid, shown, sizeof shown, cause) != 0) {
		mrlg_materials_free(m);
		return -1;
	}
	m->fluid_B_of_H = fluid[0];
	m->fluid_tau_of_H = fluid[1];
	m->fluid_H_of_tau = fluid[2];
	if ((rc = fluid_agrees(m, c, shown, cause)) != 0)
		mrlg_materials_free(m);
	return rc;
}

void
mrlg_materials_free(struct mrlg_materials *m)
{
	curve_free(m->steel_H_of_B);
	curve_free(m->fluid_B_of_H);
	curve_free(m->fluid_tau_of_H);
	curve_free(m->fluid_H_of_tau);
	memset(m, 0, sizeof *m);
}
