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

/* The points shared out over threads: each takes the next unclaimed one. */
struct sweep_pool {
	struct sweep_table *t;
	struct mrlg_case *pc;	/* npoints cases, the point's value set */
	atomic_size_t next, done;
	atomic_int nomem;
};

/* Run the flow of point i into row i of the table. */
static void
sweep_point(struct sweep_pool *pool, struct mrlg_flow *f, size_t i)
{
	/* The columns are the rows every flow has (see sweep_table_new), which
	 * the control study's are not: it is left out. */
	static const struct mrlg_flow_opts opts = { .no_control = 1 };
	struct sweep_table *t = pool->t;
	struct mrlg_quantity q[MAX_Q];
	char *why = NULL;
	size_t j, n;

	memset(f, 0, sizeof *f);
	if (mrlg_flow_run(f, &pool->pc[i], &opts, &why) != 0) {
		if (asprintf(&t->status[i], "failed: %s", why ? why : "invalid") < 0)
			t->status[i] = NULL;
	} else {
		n = mrlg_flow_quantities(f, q, MAX_Q);
		for (j = 0; j < t->ncols && j < n; j++)
			t->v[i * t->ncols + j] = q[j].value;
		t->status[i] = strdup("ok");
	}
	if (t->status[i] == NULL)
		atomic_store(&pool->nomem, 1);
	free(why);
	mrlg_flow_free(f);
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
	struct mrlg_quantity q[MAX_Q];
	struct mrlg_flow empty;
	struct sweep_pool pool;
	pthread_t tid[SWEEP_MAX_THREADS];
	double from, to, step, span, shown;
	char text[96], *why = NULL, typed[32];
	size_t i, j, n;
	int nthreads, started = 0;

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

	/* The columns are the --summary keys, the same for every flow. */
	memset(&empty, 0, sizeof empty);
	n = mrlg_flow_quantities(&empty, q, MAX_Q);
	t->ncols = n < SWEEP_MAX_COLS ? n : SWEEP_MAX_COLS;
	for (j = 0; j < t->ncols; j++) {
		t->col_key[j] = q[j].key;
		t->col_unit[j] = q[j].unit;
	}
	memset(&pool, 0, sizeof pool);
	pool.t = t;
	t->x = calloc(t->npoints, sizeof *t->x);
	t->v = calloc(t->npoints * t->ncols, sizeof *t->v);
	t->status = calloc(t->npoints, sizeof *t->status);
	pool.pc = malloc(t->npoints * sizeof *pool.pc);
	if (t->x == NULL || t->v == NULL || t->status == NULL || pool.pc == NULL)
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
		for (j = 0; j < t->ncols; j++)
			t->v[i * t->ncols + j] = NAN;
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
	for (i = 0; i < t->npoints; i++)
		if (strcmp(t->status[i], "ok") != 0)
			t->n_failed++;
	t->created = 0;
	free(pool.pc);
	return 0;
nomem:
	free(pool.pc);
	sweep_free(t);
	return mrlg_error(cause, "out of memory");
}

void
sweep_free(struct sweep_table *t)
{
	size_t i;

	if (t->status != NULL)
		for (i = 0; i < t->npoints; i++)
			free(t->status[i]);
	free(t->status);
	free(t->x);
	free(t->v);
	memset(t, 0, sizeof *t);
}
