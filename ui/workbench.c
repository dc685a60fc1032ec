/* workbench.c - the live computation behind the views: the engine's design
 * flow on the case and the review's layout of its impacts. */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "workbench.h"

static double
now_ms(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

void
workbench_init(struct workbench *wb)
{
	memset(wb, 0, sizeof *wb);
}

void
workbench_free(struct workbench *wb)
{
	int i;

	for (i = 0; i < 2; i++) {
		mrlg_review_free(&wb->run[i].rv);
		mrlg_flow_free(&wb->run[i].f);
	}
	memset(wb, 0, sizeof *wb);
}

struct progress_arg {
	workbench_progress_fn fn;
	void *arg;
};

static void
flow_progress(void *arg, double done)
{
	const struct progress_arg *p = arg;

	p->fn(p->arg, done, "design flow");
}

void
workbench_update(struct workbench *wb, const struct mrlg_case *c, int full,
    workbench_progress_fn progress, void *arg)
{
	struct progress_arg pa = { progress, arg };
	struct mrlg_flow_opts o = { .series = 1, .no_control = 1 };
	const struct workbench_run *prev = workbench_cur(wb);
	struct workbench_run *r;
	char *cause = NULL;
	double t0 = now_ms();

	if (progress != NULL) {
		o.progress = flow_progress;
		o.arg = &pa;
	}
	if (!full && prev != NULL && prev->f.prelim.h > 0)
		o.reuse = &prev->f;
	if (wb->nruns > 0)
		wb->cur = !wb->cur;
	r = &wb->run[wb->cur];
	wb->nruns++;
	/* This slot holds the run before the previous one; the previous one,
	 * which o.reuse may point at, is left alone. */
	mrlg_review_free(&r->rv);
	mrlg_flow_free(&r->f);
	r->rc = mrlg_flow_run(&r->f, c, &o, &cause);
	/* A later step's failure leaves the impacts as they are. */
	if ((r->f.done & MRLG_FLOW_IMPACTS) && r->rc == 0)
		r->rc = mrlg_review_run(&r->rv, &r->f, 0, &cause);
	else if (r->f.done & MRLG_FLOW_IMPACTS)
		mrlg_review_run(&r->rv, &r->f, 0, NULL);
	snprintf(r->cause, sizeof r->cause, "%s", r->rc != 0 && cause ? cause : "");
	free(cause);
	r->ms_flow = now_ms() - t0;
}

const struct workbench_run *
workbench_cur(const struct workbench *wb)
{
	return wb->nruns > 0 ? &wb->run[wb->cur] : NULL;
}

const struct workbench_run *
workbench_prev(const struct workbench *wb)
{
	return wb->nruns > 1 ? &wb->run[!wb->cur] : NULL;
}
