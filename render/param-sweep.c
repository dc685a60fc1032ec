/* param-sweep.c - one run of the design flow per point of --sweep, the points
 * shared out over every core; swept values shown in the unit typed. */
#include <config.h>

#include <math.h>
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "param-sweep.h"
#include "units.h"

#define MAX_Q 256
#define SWEEP_MAX_THREADS 64

/* FROM, TO or STEP of the spec in the key's SI unit. */
static int
sweep_number(const struct mrlg_key *k, const char *what, const char *text, double *v,
    char **cause)
{
	char *why = NULL, *end;

	if (k->kind == MRLG_KEY_INT) {
		*v = strtod(text, &end);
		if (end == text || *end != '\0' || *v != floor(*v))
			return mrlg_error(cause, "--sweep %s.%s: %s '%s' is not a whole number",
			    k->section, k->name, what, text);
		return 0;
	}
	if (mrlg_units_to_si(text, k->unit, v, &why) != 0) {
		mrlg_error(cause, "--sweep %s.%s: %s: %s", k->section, k->name, what,
		    why ? why : "invalid");
		free(why);
		return -1;
	}
	return 0;
}

/* The unit written with the first of FROM, TO, STEP that has one, or "". */
static void
sweep_typed_unit(const struct sweep_spec *spec, char *unit, size_t size)
{
	const char *texts[3] = { spec->from, spec->to, spec->step }, *p;
	size_t i, len;
	char *end;

	unit[0] = '\0';
	for (i = 0; i < 3 && unit[0] == '\0'; i++) {
		strtod(texts[i], &end);
		for (p = end; *p == ' '; p++)
			;
		len = strlen(p);
		while (len > 0 && p[len - 1] == ' ')
			len--;
		if (len > 0 && len < size) {
			memcpy(unit, p, len);
			unit[len] = '\0';
		}
	}
}

/* The --summary rows of one point's flow, keys and units copied (some are
 * the flow's own strings, freed with it). */
struct sweep_rows {
	size_t n;
	char **key, **unit;
	double *v;
};

/* The points shared out over threads: each takes the next unclaimed one. */
struct sweep_pool {
	struct sweep_table *t;
	struct mrlg_case *pc;	/* npoints cases, the point's value set */
	struct sweep_rows *rows;	/* npoints */
	atomic_size_t next, done;
	atomic_int nomem;
};

static void
sweep_rows_free(struct sweep_rows *r)
{
	size_t j;

	for (j = 0; j < r->n; j++) {
		free(r->key[j]);
		free(r->unit[j]);
	}
	free(r->key);
	free(r->unit);
	free(r->v);
	memset(r, 0, sizeof *r);
}

/* Keep the n rows q of a flow in r; -1 when out of memory. */
static int
sweep_rows_keep(struct sweep_rows *r, const struct mrlg_quantity *q, size_t n)
{
	size_t j;

	r->key = calloc(n ? n : 1, sizeof *r->key);
	r->unit = calloc(n ? n : 1, sizeof *r->unit);
	r->v = calloc(n ? n : 1, sizeof *r->v);
	if (r->key == NULL || r->unit == NULL || r->v == NULL)
		return -1;
	for (r->n = 0; r->n < n; r->n++) {
		j = r->n;
		if ((r->key[j] = strdup(q[j].key)) == NULL ||
		    (r->unit[j] = strdup(q[j].unit)) == NULL) {
			r->n++;
			return -1;
		}
		r->v[j] = q[j].value;
	}
	return 0;
}

/* Run the flow of point i into its rows. */
static void
sweep_point(struct sweep_pool *pool, struct mrlg_flow *f, size_t i)
{
	/* The control study's rows are left out of a sweep: it would run ~60 ms
	 * a point, for a study of the control law, not of the design. */
	static const struct mrlg_flow_opts opts = { .no_control = 1 };
	struct sweep_table *t = pool->t;
	struct mrlg_quantity q[MAX_Q];
	char *why = NULL;
	size_t n;

	memset(f, 0, sizeof *f);
	if (mrlg_flow_run(f, &pool->pc[i], &opts, &why) != 0) {
		if (asprintf(&t->status[i], "failed: %s", why ? why : "invalid") < 0)
			t->status[i] = NULL;
	} else {
		n = mrlg_flow_quantities(f, q, MAX_Q);
		if (n > MAX_Q || sweep_rows_keep(&pool->rows[i], q, n) != 0)
			atomic_store(&pool->nomem, 1);
		t->status[i] = strdup("ok");
	}
	if (t->status[i] == NULL)
		atomic_store(&pool->nomem, 1);
	free(why);
	mrlg_flow_free(f);
}

/* Column of key among the table's, or -1. */
static long
sweep_col(const struct sweep_table *t, const char *key)
{
	size_t j;

	for (j = 0; j < t->ncols; j++)
		if (strcmp(t->col_key[j], key) == 0)
			return (long)j;
	return -1;
}

/* The columns: the keys of every point, each point's in its order (the
 * points' orders agree: they are --summary's), then the values under them.
 * 0, or -1 with *cause. */
static int
sweep_columns(struct sweep_table *t, const struct sweep_rows *rows, char **cause)
{
	size_t i, j, at, cells;
	long c;

	for (i = 0; i < t->npoints; i++)
		for (j = 0, at = 0; j < rows[i].n; j++) {
			if ((c = sweep_col(t, rows[i].key[j])) >= 0) {
				at = (size_t)c + 1;
				continue;
			}
			if (t->ncols == SWEEP_MAX_COLS)
				return mrlg_error(cause, "--sweep %s: more than %d result columns",
				    t->key, SWEEP_MAX_COLS);
			memmove(t->col_key + at + 1, t->col_key + at,
			    (t->ncols - at) * sizeof *t->col_key);
			memmove(t->col_unit + at + 1, t->col_unit + at,
			    (t->ncols - at) * sizeof *t->col_unit);
			t->col_key[at] = strdup(rows[i].key[j]);
			t->col_unit[at] = strdup(rows[i].unit[j]);
			t->ncols++;
			if (t->col_key[at] == NULL || t->col_unit[at] == NULL)
				return mrlg_error(cause, "out of memory");
			at++;
		}
	cells = t->npoints * t->ncols;
	if ((t->v = malloc((cells > 0 ? cells : 1) * sizeof *t->v)) == NULL)
		return mrlg_error(cause, "out of memory");
	for (i = 0; i < cells; i++)
		t->v[i] = NAN;
	for (i = 0; i < t->npoints; i++)
		for (j = 0; j < rows[i].n; j++)
			t->v[i * t->ncols + (size_t)sweep_col(t, rows[i].key[j])] = rows[i].v[j];
	return 0;
}

static void
sweep_work(struct sweep_pool *pool, run_progress_fn progress, void *arg)
{
	struct mrlg_flow *f = malloc(sizeof *f);
	char label[96];
	size_t i;

	if (f == NULL) {
		atomic_store(&pool->nomem, 1);
		return;
	}
	while ((i = atomic_fetch_add(&pool->next, 1)) < pool->t->npoints) {
		if (pool->t->status[i] == NULL)	/* refused before the flow: done already */
			sweep_point(pool, f, i);
		atomic_fetch_add(&pool->done, 1);
		if (progress) {
			snprintf(label, sizeof label, "sweep %s", pool->t->key);
			progress(arg, label, (int)atomic_load(&pool->done), (int)pool->t->npoints);
		}
	}
	free(f);
}

static void *
sweep_worker(void *arg)
{
	sweep_work(arg, NULL, NULL);
	return NULL;
}

/* The processors this process may run on. */
static int
sweep_threads(void)
{
	cpu_set_t set;
	long n;

	if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
		return CPU_COUNT(&set) < SWEEP_MAX_THREADS ? CPU_COUNT(&set) : SWEEP_MAX_THREADS;
	n = sysconf(_SC_NPROCESSORS_ONLN);
	return n > 0 ? (n < SWEEP_MAX_THREADS ? (int)n : SWEEP_MAX_THREADS) : 1;
}

int
sweep_run(struct sweep_table *t, const struct mrlg_case *c, const struct sweep_spec *spec,
    const char *const *sets, int n_sets, run_progress_fn progress, void *arg, char **cause)
{
	const struct mrlg_key *k = mrlg_case_key_find(spec->key);
	struct sweep_pool pool;
	pthread_t tid[SWEEP_MAX_THREADS];
	double from, to, step, span, shown;
	char text[96], *why = NULL, typed[32];
	size_t i;
	int nthreads, started = 0, rc = -1;

	(void)sets;
	(void)n_sets;
	memset(t, 0, sizeof *t);
	if (k == NULL)
		return mrlg_error(cause, "--sweep %s: unknown key", spec->key);
	if (k->kind != MRLG_KEY_REAL && k->kind != MRLG_KEY_INT)
		return mrlg_error(cause, "--sweep %s.%s: only a number can be swept", k->section,
		    k->name);
	if (sweep_number(k, "FROM", spec->from, &from, cause) != 0 ||
	    sweep_number(k, "TO", spec->to, &to, cause) != 0 ||
	    sweep_number(k, "STEP", spec->step, &step, cause) != 0)
		return -1;
	if (!(step > 0))
		return mrlg_error(cause, "--sweep %s.%s: STEP must be greater than 0", k->section,
		    k->name);
	span = (to - from) / step;
	if (span < -1e-9)
		return mrlg_error(cause, "--sweep %s.%s: TO is below FROM", k->section, k->name);
	/* The count is floor(span + 1e-9) + 1, and the cap is judged on the same
	 * count, slack included: 0:0.999:0.001 is exactly 1000 points. */
	if (span + 1e-9 >= SWEEP_MAX_POINTS)
		return mrlg_error(cause, "--sweep %s.%s: more than %d points", k->section, k->name,
		    SWEEP_MAX_POINTS);
	t->npoints = (size_t)floor(span + 1e-9) + 1;
	snprintf(t->key, sizeof t->key, "%s.%s", k->section, k->name);
	snprintf(t->key_unit, sizeof t->key_unit, "%s", k->unit);
	/* Swept values are shown in the unit they were typed in. */
	sweep_typed_unit(spec, typed, sizeof typed);
	if (k->kind == MRLG_KEY_INT || typed[0] == '\0' ||
	    mrlg_units_from_si(from, k->unit, typed, &shown, NULL) != 0)
		typed[0] = '\0';

	memset(&pool, 0, sizeof pool);
	pool.t = t;
	t->x = calloc(t->npoints, sizeof *t->x);
	t->status = calloc(t->npoints, sizeof *t->status);
	pool.pc = malloc(t->npoints * sizeof *pool.pc);
	pool.rows = calloc(t->npoints, sizeof *pool.rows);
	if (t->x == NULL || t->status == NULL || pool.pc == NULL || pool.rows == NULL)
		goto nomem;
	/* Each point's case, on this thread: udunits2's parser is not reentrant. */
	for (i = 0; i < t->npoints; i++) {
		t->x[i] = from + (double)i * step;
		if (k->kind == MRLG_KEY_INT)
			snprintf(text, sizeof text, "%.0f", t->x[i]);
		else if (strcmp(k->unit, "1") == 0)
			snprintf(text, sizeof text, "%.17g", t->x[i]);
		else
			snprintf(text, sizeof text, "%.17g %s", t->x[i], k->unit);
		pool.pc[i] = *c;
		if (mrlg_case_set(&pool.pc[i], t->key, text, &why) != 0) {
			if (asprintf(&t->status[i], "failed: %s", why ? why : "invalid") < 0)
				t->status[i] = NULL;
			free(why);
			why = NULL;
			if (t->status[i] == NULL)
				goto nomem;
		}
		if (typed[0] == '\0' || mrlg_units_from_si(t->x[i], k->unit, typed, &shown,
		    NULL) != 0)
			shown = t->x[i];
		/* To 15 digits, what was typed: 0.56 mm, not 0.56000000000000005. */
		snprintf(text, sizeof text, "%.15g", shown);
		t->x[i] = strtod(text, NULL);
	}
	if (typed[0] != '\0')
		snprintf(t->key_unit, sizeof t->key_unit, "%s", typed);
	/* The flows on every core; each point's row is its own, so the table is
	 * the same on any number of threads. */
	atomic_init(&pool.next, 0);
	atomic_init(&pool.done, 0);
	atomic_init(&pool.nomem, 0);
	nthreads = sweep_threads();
	for (i = 1; i < (size_t)nthreads && i < t->npoints; i++) {
		if (pthread_create(&tid[started], NULL, sweep_worker, &pool) != 0)
			break;
		started++;
	}
	sweep_work(&pool, progress, arg);
	while (started > 0)
		pthread_join(tid[--started], NULL);
	if (atomic_load(&pool.nomem))
		goto nomem;
	if (sweep_columns(t, pool.rows, cause) != 0)
		goto out;
	for (i = 0; i < t->npoints; i++)
		if (strcmp(t->status[i], "ok") != 0)
			t->n_failed++;
	t->created = 0;
	rc = 0;
	goto out;
nomem:
	mrlg_error(cause, "out of memory");
out:
	if (pool.rows != NULL)
		for (i = 0; i < t->npoints; i++)
			sweep_rows_free(&pool.rows[i]);
	free(pool.rows);
	free(pool.pc);
	if (rc != 0)
		sweep_free(t);
	return rc;
}

void
sweep_free(struct sweep_table *t)
{
	size_t i;

	if (t->status != NULL)
		for (i = 0; i < t->npoints; i++)
			free(t->status[i]);
	for (i = 0; i < t->ncols; i++) {
		free(t->col_key[i]);
		free(t->col_unit[i]);
	}
	free(t->status);
	free(t->x);
	free(t->v);
	memset(t, 0, sizeof *t);
}
