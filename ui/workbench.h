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

/* The impacts of one run: the worst case, then soft and very soft at each
 * of the case's tau levels, then the drop cases of [certification]. */
#define WORKBENCH_IMPACTS (1 + 2 * MRLG_LIST_MAX + MRLG_CERT_CASES_MAX)

enum workbench_impact_kind { WORKBENCH_WORST, WORKBENCH_SOFT, WORKBENCH_VSOFT, WORKBENCH_CERT };

struct workbench_impact {
	enum workbench_impact_kind kind;
	int cert;			/* WORKBENCH_CERT: the index in f.cert.cases */
	double tau_y;			/* yield stress held through the run, Pa */
	int rc;				/* 0 ran; -2: not run (see cause) */
	char cause[192];
	const struct mrlg_impact_result *res;	/* in the run's flow */
};

/* One run of everything on one state of the case. */
struct workbench_run {
	struct mrlg_flow f;
	int rc;			/* mrlg_flow_run's status */
	char cause[256];	/* why it failed, or "" */
	int have_valve;		/* f.valve is evaluated */
	int have_sweep;		/* f.sweep holds the Figure 8 grid */
	int have_sel;		/* f.selected is the chosen, tuned design */
	struct workbench_impact imp[WORKBENCH_IMPACTS];
	int nimp;		/* impacts: 1 + 2 x tau levels + drop cases */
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
