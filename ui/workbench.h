/* workbench.h - what mrlg-tui computes from a case, kept for the current and
 * the previous run so that the views can show the last change faintly:
 * the design flow (the case's valve, the Figure 8 sweep, the chosen design
 * and its tuned gap) and the landing impacts of the case's valve (the worst
 * case at tau_y,max, the soft and very soft cases at each tau level).
 *
 * No curses here: a test or another front end can drive it. */
#ifndef MRLG_WORKBENCH_H
#define MRLG_WORKBENCH_H

#include "case.h"
#include "design.h"
#include "impact.h"
#include "review.h"

/* One run of everything on one state of the case.  What holds results is
 * the flow's to say (f.done, enum mrlg_flow_step); the impacts are the
 * review's layout of the flow's runs (review.h), when the flow got as far. */
struct workbench_run {
	struct mrlg_flow f;
	int rc;			/* mrlg_flow_run's status */
	char cause[256];	/* why it failed, or "" */
	struct mrlg_review rv;	/* the impacts; rv.n = 0 when not run */
	double ms_flow;		/* how long the flow took */
};

struct workbench {
	struct workbench_run run[2];
	int cur;		/* run[cur] is current, the other the previous */
	int nruns;		/* runs done, so 1 has no previous */
};

/* Told between the steps of a run with the fraction done and what runs. */
typedef void (*workbench_progress_fn)(void *arg, double done, const char *what);

void workbench_init(struct workbench *wb);

void workbench_free(struct workbench *wb);

/* Run the design flow on c; the current run becomes the previous one.  With
 * full set (and on the first run) the preliminary gap is tuned again by
 * impact simulation; otherwise the last run's is kept, so an edit costs only
 * the impacts of the case.  progress may be NULL. */
void workbench_update(struct workbench *wb, const struct mrlg_case *c, int full,
    workbench_progress_fn progress, void *arg);

/* The current run, and the previous one (NULL before the second run). */
const struct workbench_run *workbench_cur(const struct workbench *wb);
const struct workbench_run *workbench_prev(const struct workbench *wb);

#endif
