/* param-sweep.c - one run of the design flow per point of --sweep. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "param-sweep.h"
#include "units.h"

#define MAX_Q 256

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

int
sweep_run(struct sweep_table *t, const struct mrlg_case *c, const struct sweep_spec *spec,
    const char *const *sets, int n_sets, run_progress_fn progress, void *arg, char **cause)
{
	const struct mrlg_key *k = mrlg_case_key_find(spec->key);
	struct mrlg_quantity q[MAX_Q];
	struct mrlg_flow empty;
	struct report_run *r = NULL;
	struct mrlg_case *pc = NULL;
	double from, to, step, span;
	char text[96], *why = NULL, label[96];
	size_t i, j, n;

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
	if (span + 1 > SWEEP_MAX_POINTS)
		return mrlg_error(cause, "--sweep %s.%s: more than %d points", k->section, k->name,
		    SWEEP_MAX_POINTS);
	t->npoints = (size_t)floor(span + 1e-9) + 1;
	snprintf(t->key, sizeof t->key, "%s.%s", k->section, k->name);
	snprintf(t->key_unit, sizeof t->key_unit, "%s", k->unit);

	/* The columns are the --summary keys, the same for every flow. */
	memset(&empty, 0, sizeof empty);
	n = mrlg_flow_quantities(&empty, q, MAX_Q);
	t->ncols = n < SWEEP_MAX_COLS ? n : SWEEP_MAX_COLS;
	for (j = 0; j < t->ncols; j++) {
		t->col_key[j] = q[j].key;
		t->col_unit[j] = q[j].unit;
	}
	t->x = calloc(t->npoints, sizeof *t->x);
	t->v = calloc(t->npoints * t->ncols, sizeof *t->v);
	t->status = calloc(t->npoints, sizeof *t->status);
	/* Zeroed: a point refused before run_case is freed like one run. */
	r = calloc(1, sizeof *r);
	pc = malloc(sizeof *pc);
	if (t->x == NULL || t->v == NULL || t->status == NULL || r == NULL || pc == NULL)
		goto nomem;
	for (i = 0; i < t->npoints; i++) {
		t->x[i] = k->kind == MRLG_KEY_INT ? from + (double)i * step :
		    from + (double)i * step;
		if (k->kind == MRLG_KEY_INT)
			snprintf(text, sizeof text, "%.0f", t->x[i]);
		else if (strcmp(k->unit, "1") == 0)
			snprintf(text, sizeof text, "%.17g", t->x[i]);
		else
			snprintf(text, sizeof text, "%.17g %s", t->x[i], k->unit);
		for (j = 0; j < t->ncols; j++)
			t->v[i * t->ncols + j] = NAN;
		if (progress) {
			snprintf(label, sizeof label, "sweep %s", t->key);
			progress(arg, label, (int)i, (int)t->npoints);
		}
		*pc = *c;
		if (mrlg_case_set(pc, t->key, text, &why) != 0 ||
		    run_case(r, pc, sets, n_sets, 0, NULL, NULL, &why) != 0) {
			if (asprintf(&t->status[i], "failed: %s", why ? why : "invalid") < 0)
				t->status[i] = NULL;
			t->n_failed++;
			free(why);
			why = NULL;
			run_free(r);
			if (t->status[i] == NULL)
				goto nomem;
			continue;
		}
		n = mrlg_flow_quantities(&r->f, q, MAX_Q);
		for (j = 0; j < t->ncols && j < n; j++)
			t->v[i * t->ncols + j] = q[j].value;
		run_free(r);
		if ((t->status[i] = strdup("ok")) == NULL)
			goto nomem;
	}
	t->created = 0;
	free(r);
	free(pc);
	return 0;
nomem:
	free(r);
	free(pc);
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
