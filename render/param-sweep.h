/* param-sweep.h - --sweep section.key=FROM:TO:STEP: the case run at each point,
 * one table row per point with the swept value and every --summary result
 * (the columns are every key that any point's flow gives, in --summary's
 * order: a certification case's cert.* and a measured case's measured.* among
 * them; a point without one, e.g. with no admissible design, has none there). */
#ifndef MRLG_PARAM_SWEEP_H
#define MRLG_PARAM_SWEEP_H

#include <stddef.h>
#include <time.h>

#include "case.h"
#include "options.h"
#include "run.h"

#define SWEEP_MAX_POINTS 1000
#define SWEEP_MAX_COLS 512

struct sweep_table {
	char key[64];			/* the swept key, section.name */
	char key_unit[32];		/* its SI unit ("1": none) */
	size_t ncols;			/* result columns: every --summary key of a point */
	char *col_key[SWEEP_MAX_COLS];	/* --summary keys, in their order */
	char *col_unit[SWEEP_MAX_COLS];	/* their SI units */
	size_t npoints;
	double *x;			/* npoints swept values, SI */
	double *v;			/* npoints × ncols results (NAN where a point failed) */
	char **status;			/* npoints: "ok" or why the point failed */
	int n_failed;
	time_t created;			/* document time for the XLSX */
};

/* Run the sweep of spec on case c (after the --set overrides).  Returns 0, or
 * -1 with *cause when the spec is invalid (unknown key, bad numbers, too many
 * points); a point whose design flow fails is a row with its reason.  Free
 * with sweep_free. */
int sweep_run(struct sweep_table *t, const struct mrlg_case *c, const struct sweep_spec *spec,
    const char *const *sets, int n_sets, run_progress_fn progress, void *arg, char **cause);

void sweep_free(struct sweep_table *t);

#endif
