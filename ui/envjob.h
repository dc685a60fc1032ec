/* envjob.h - the landing envelope of mrlg-tui, computed beside the loop.
 *
 * The design flow with the control study and the envelope (a few hundred
 * milliseconds) is too slow for the edit-to-redraw path, so one worker
 * thread runs it on a copy of the case and tells the loop through a file
 * descriptor when it is done.  A newer request supersedes an older one: a
 * run under way is cancelled (the envelope, the bulk of it, stops at its
 * next landing; design.h's cancel flag), and the newest request runs next.
 * A collected result belongs to the loop's thread alone.  No curses here. */
#ifndef MRLG_ENVJOB_H
#define MRLG_ENVJOB_H

#include "case.h"
#include "design.h"

/* A finished run. */
struct envjob_result {
	unsigned long id;	/* the request's id */
	int rc;			/* mrlg_flow_run's status */
	char cause[256];	/* why it failed, or "" */
	double t0;		/* the request's time */
	double ms;		/* from t0 to its collection, ms */
	struct mrlg_flow f;	/* f.control.env when f.control.have_envelope */
};

struct envjob;

/* A job with no thread yet (it starts at the first request); NULL and
 * *cause when out of memory or out of file descriptors. */
struct envjob *envjob_new(char **cause);

/* Stop the worker (a run under way cancelled, and waited for) and free
 * everything, the results too; NULL is allowed. */
void envjob_free(struct envjob *j);

/* Ask for the envelope of case c under request id, its preliminary gap
 * taken from prelim (NULL: tuned again), t0 the time (tui_now) the request
 * stands for.  Never waits for a run.  0, or -1 with *cause when the worker
 * cannot be started. */
int envjob_request(struct envjob *j, const struct mrlg_case *c,
    const struct mrlg_gaptune_result *prelim, unsigned long id, double t0, char **cause);

/* The id of the newest request, 0 before the first. */
unsigned long envjob_asked(const struct envjob *j);

/* The descriptor that becomes readable when a run has finished, or -1
 * before the first request (poll skips it). */
int envjob_fd(const struct envjob *j);

/* Take a finished run, if there is one, as the result, now being the
 * time on the clock of the requests' t0; 1 if it was taken. */
int envjob_collect(struct envjob *j, double now);

/* The last result collected, or NULL. */
const struct envjob_result *envjob_result(const struct envjob *j);

/* 1 while the newest request has no result collected. */
int envjob_busy(const struct envjob *j);

/* What the worker is doing: *running the id of the request whose run is
 * under way (0 while it waits), *cancelled how many runs a newer request
 * has cancelled midway. */
void envjob_worker(struct envjob *j, unsigned long *running, unsigned long *cancelled);

#endif
