/* workbench.c - the live computation behind the views: the design flow of
 * the case (its valve, the Figure 8 sweep, the choice and its tuned gap). */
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

	for (i = 0; i < 2; i++)
		mrlg_flow_free(&wb->run[i].f);
	memset(wb, 0, sizeof *wb);
}

static void
run_flow(struct workbench_run *r, const struct mrlg_case *c)
{
	char *cause = NULL;
	double t0 = now_ms();

	mrlg_flow_free(&r->f);
	r->rc = mrlg_flow_run(&r->f, c, &cause);
	snprintf(r->cause, sizeof r->cause, "%s", r->rc != 0 && cause ? cause : "");
	free(cause);
	/* mrlg_flow_run fills the flow in order and stops at the first failure. */
	r->have_valve = r->f.Q_max > 0;
	r->have_sweep = r->f.sweep.rows != NULL;
	r->have_sel = r->rc == 0;
	r->ms = now_ms() - t0;
}

void
workbench_update(struct workbench *wb, const struct mrlg_case *c)
{
	if (wb->nruns > 0)
		wb->cur = !wb->cur;
	run_flow(&wb->run[wb->cur], c);
	wb->nruns++;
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
