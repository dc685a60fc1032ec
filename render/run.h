/* run.h - one case taken through the engine for the report: the case as
 * used, the design flow and the data of the figures, plus the review's
 * identity.  Everything the outputs show comes from here. */
#ifndef MRLG_RUN_H
#define MRLG_RUN_H

#include "design.h"
#include "meta.h"
#include "review.h"
#include "valve.h"

struct report_run {
	struct mrlg_case c;		/* the case as used (after --set) */
	struct mrlg_flow f;		/* Figure 3: valve, sweep, chosen design */
	struct report_meta meta;
	int impacts;			/* 1: rv holds the impacts */
	struct mrlg_review rv;		/* Figures 7, 10, 11 and the fail-safe case */
	void (*progress)(void *, const char *, int, int);	/* for the engine's callback */
	void *progress_arg;
};

/* A progress callback: what is being done, step done of total. */
typedef void (*run_progress_fn)(void *arg, const char *what, int done, int total);

/* What run_case runs besides the design flow. */
#define RUN_IMPACTS	0x1	/* lay out the review's impacts, run Figure 7's gaps */
#define RUN_ENVELOPE	0x2	/* the landing envelope and the coil-speed study */

/* Run case c (already read and overridden) into r, with what the RUN_*
 * bits of what ask.  Returns 0, or -1 with *cause.  Free with run_free,
 * also after a failure. */
int run_case(struct report_run *r, const struct mrlg_case *c, const char *const *sets,
    int n_sets, int what, run_progress_fn progress, void *arg, char **cause);

void run_free(struct report_run *r);

#endif
