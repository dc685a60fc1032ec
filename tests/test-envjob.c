/* test-envjob.c - the TUI's envelope worker (ui/envjob.h) against the engine
 * run directly: its result is the design flow's envelope bit for bit (the
 * preliminary gap handed over), a request made while a run is under way
 * supersedes it (the first result collected is the newest request's, never
 * the older one's), a run superseded midway is cancelled (the flow's
 * cancel flag stops the envelope: raised, the flow fails; lowered, it is
 * the flow's envelope bit for bit), and a case the flow refuses comes back
 * as a failure with its cause.  Small grids keep it quick. */
#include <config.h>

#include <poll.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "design.h"
#include "envjob.h"

/* Wait (up to a minute) for the worker's descriptor, then collect. */
static int
wait_result(struct envjob *j)
{
	struct pollfd p = { .fd = envjob_fd(j), .events = POLLIN };
	int i;

	for (i = 0; i < 600; i++) {
		if (poll(&p, 1, 100) > 0 && envjob_collect(j, 0.0))
			return 1;
	}
	return 0;
}

/* Wait (up to a minute) until the worker runs request id. */
static int
wait_running(struct envjob *j, unsigned long id)
{
	struct timespec ms = { 0, 1000000 };
	unsigned long running, cancelled;
	int i;

	for (i = 0; i < 60000; i++) {
		envjob_worker(j, &running, &cancelled);
		if (running == id)
			return 1;
		nanosleep(&ms, NULL);
	}
	return 0;
}

static int
same_envelope(const struct mrlg_envelope *a, const struct mrlg_envelope *b)
{
	size_t n = (size_t)a->n_v * a->n_m;

	return a->n_v == b->n_v && a->n_m == b->n_m &&
	    memcmp(a->run, b->run, n * MRLG_CONTROL_NSTRATEGIES * sizeof *a->run) == 0 &&
	    memcmp(a->gain_best, b->gain_best, n * sizeof *a->gain_best) == 0 &&
	    memcmp(&a->gain_worst, &b->gain_worst, sizeof a->gain_worst) == 0 &&
	    memcmp(&a->gain_mean, &b->gain_mean, sizeof a->gain_mean) == 0;
}

int
main(void)
{
	struct mrlg_flow_opts fast = { .no_control = 1 }, full = { .envelope = 1 };
	struct mrlg_case c, c2, bad;
	struct mrlg_flow base, direct;
	const struct envjob_result *r;
	struct envjob *j;
	unsigned long running, cancelled, cancelled0;
	char *cause = NULL;

	if (mrlg_case_builtin(&c, &cause) != 0 || mrlg_case_set(&c, "envelope.n_vsink", "3",
	    &cause) != 0 || mrlg_case_set(&c, "envelope.n_mass", "2", &cause) != 0) {
		printf("Bail out! %s\n", cause ? cause : "case");
		return 1;
	}
	/* The TUI's own run first (no control study); the worker reuses its gap. */
	if (mrlg_flow_run(&base, &c, &fast, &cause) != 0) {
		printf("Bail out! %s\n", cause ? cause : "flow");
		return 1;
	}
	full.reuse = &base;
	check_true(mrlg_flow_run(&direct, &c, &full, &cause) == 0 &&
	    direct.control.have_envelope, "the flow lands the 3 x 2 envelope");

	j = envjob_new(&cause);
	check_true(j != NULL && envjob_fd(j) == -1 && !envjob_busy(j) && envjob_result(j) == NULL,
	    "a new job has no thread, no result and is not busy");
	check_true(envjob_request(j, &c, &base.prelim, 1, 0.0, &cause) == 0 && envjob_busy(j) &&
	    envjob_asked(j) == 1, "request 1 is taken and the job is busy");
	check_true(wait_result(j), "request 1 finishes");
	r = envjob_result(j);
	check_true(r != NULL && r->id == 1 && r->rc == 0 && !envjob_busy(j),
	    "result 1 is collected and the job is idle");
	check_true(r != NULL && r->rc == 0 && same_envelope(&r->f.control.env,
	    &direct.control.env), "the worker's envelope is the flow's, bit for bit");

	/* Two requests back to back: the first is under way or not yet taken
	 * when the second comes; either way only the second is collected. */
	c2 = c;
	c2.Vsink *= 0.9;
	envjob_request(j, &c, &base.prelim, 2, 0.0, &cause);
	envjob_request(j, &c2, &base.prelim, 3, 0.0, &cause);
	check_true(wait_result(j), "request 3 finishes");
	r = envjob_result(j);
	check_true(r != NULL && r->id == 3 && !envjob_busy(j),
	    "the first result after two requests is the newer one's (3)");
	check_true(r != NULL && r->rc == 0 && r->f.c.Vsink == c2.Vsink,
	    "... computed on the newer case");

	/* The cancel flag: raised, the envelope stops and the flow fails;
	 * lowered, nothing changes. */
	{
		struct mrlg_flow_opts o = full;
		struct mrlg_flow fc;
		atomic_int flag;
		char *why = NULL;

		atomic_init(&flag, 1);
		o.cancel = &flag;
		check_true(mrlg_flow_run(&fc, &c, &o, &why) != 0 && why != NULL &&
		    strstr(why, "cancelled") != NULL, "a raised cancel flag fails the flow");
		printf("# cause: %s\n", why ? why : "");
		mrlg_flow_free(&fc);
		atomic_store(&flag, 0);
		check_true(mrlg_flow_run(&fc, &c, &o, &why) == 0 && fc.control.have_envelope &&
		    same_envelope(&fc.control.env, &direct.control.env),
		    "a lowered cancel flag: the flow's envelope bit for bit");
		mrlg_flow_free(&fc);
		free(why);
	}

	/* A run under way superseded: cancelled, not finished, and the newer
	 * one collected.  The largest grid the case allows (10,000 points,
	 * some seconds of work), so that it cannot finish before the next
	 * request comes (the default 11 x 7 takes 0.06 s).  Cancelled runs are
	 * counted from here: request 2 above is cancelled too when the worker
	 * took it before request 3 came, which a loaded machine allows. */
	c2 = c;
	c2.env_n_v = 100;
	c2.env_n_m = 100;
	envjob_worker(j, &running, &cancelled0);
	envjob_request(j, &c2, &base.prelim, 10, 0.0, &cause);
	check_true(wait_running(j, 10), "request 10 is under way");
	envjob_request(j, &c, &base.prelim, 11, 0.0, &cause);
	check_true(wait_result(j), "request 11 finishes");
	r = envjob_result(j);
	envjob_worker(j, &running, &cancelled);
	check_true(r != NULL && r->id == 11 && r->rc == 0 && cancelled == cancelled0 + 1,
	    "request 11 cancels run 10 midway and is collected");
	printf("# result %lu, rc %d, runs cancelled %lu before request 10, %lu after\n",
	    r ? r->id : 0, r ? r->rc : 0, cancelled0, cancelled);

	/* A failing flow: a grid the engine refuses (mrlg_envelope_run). */
	bad = c;
	bad.env_n_v = 0;
	envjob_request(j, &bad, NULL, 12, 0.0, &cause);
	check_true(wait_result(j), "request 12 finishes");
	r = envjob_result(j);
	check_true(r != NULL && r->id == 12 && r->rc != 0 && r->cause[0] != '\0',
	    "a refused envelope comes back failed, with its cause");
	if (r != NULL)
		printf("# cause: %s\n", r->cause);

	/* A request still running when the job is freed: waited for, freed. */
	envjob_request(j, &c, &base.prelim, 13, 0.0, &cause);
	envjob_free(j);
	mrlg_flow_free(&direct);
	mrlg_flow_free(&base);
	free(cause);
	return check_done();
}
