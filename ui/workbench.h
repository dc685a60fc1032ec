/* workbench.h - what mrlg-tui computes from a case, kept for the current and
 * the previous run so that the views can show the last change faintly.
 *
 * No curses here: a test or another front end can drive it. */
#ifndef MRLG_WORKBENCH_H
#define MRLG_WORKBENCH_H

#include "case.h"
#include "design.h"

/* One run of the design flow on one state of the case. */
struct workbench_run {
	struct mrlg_flow f;
	int rc;			/* mrlg_flow_run's status */
	char cause[256];	/* why it failed, or "" */
	int have_valve;		/* f.valve is evaluated */
	int have_sweep;		/* f.sweep holds the Figure 8 grid */
	int have_sel;		/* f.selected is the chosen, tuned design */
	double ms;		/* how long it took */
};

struct workbench {
	struct workbench_run run[2];
	int cur;		/* run[cur] is current, the other the previous */
	int nruns;		/* runs done, so 1 has no previous */
};

void workbench_init(struct workbench *wb);

void workbench_free(struct workbench *wb);

/* Run the flow on c; the current run becomes the previous one. */
void workbench_update(struct workbench *wb, const struct mrlg_case *c);

/* The current run, and the previous one (NULL before the second run). */
const struct workbench_run *workbench_cur(const struct workbench *wb);
const struct workbench_run *workbench_prev(const struct workbench *wb);

#endif
