/* workbench.c - the live computation behind the views: the engine's design
 * flow on the case, with its impacts of the case's valve laid out for the
 * impact view. */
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

/* The impact view's list: the worst case, then soft and very soft per level. */
static void
lay_out_impacts(struct workbench_run *r, const struct mrlg_case *c)
{
	int i, k, nl = c->tau_levels.n, ok = r->rc == 0;

	r->nimp = 1 + 2 * nl;
	r->imp[0] = (struct workbench_impact){ WORKBENCH_WORST, 0, c->tau_y_max, 0, "",
	    &r->f.worst_run };
	for (i = 0; i < nl; i++) {
		r->imp[1 + i] = (struct workbench_impact){ WORKBENCH_SOFT, 0, c->tau_levels.v[i], 0,
		    "", &r->f.soft.level[i] };
		r->imp[1 + nl + i] = (struct workbench_impact){ WORKBENCH_VSOFT, 0,
		    c->tau_levels.v[i], 0, "", &r->f.vsoft.level[i] };
	}
	for (i = 0; ok && i < (int)r->f.cert.n; i++)
		r->imp[r->nimp++] = (struct workbench_impact){ WORKBENCH_CERT, i,
		    r->f.cert.cases[i].ip.tau_y, 0, "", &r->f.cert.cases[i].res };
	for (k = 0; k < r->nimp && !ok; k++) {
		r->imp[k].rc = -2;
		snprintf(r->imp[k].cause, sizeof r->imp[k].cause, "%s", r->cause);
	}
}

void
workbench_update(struct workbench *wb, const struct mrlg_case *c, int full,
    workbench_progress_fn progress, void *arg)
{
	struct progress_arg pa = { progress, arg };
	struct mrlg_flow_opts o = { .series = 1 };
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
	mrlg_flow_free(&r->f);
	r->rc = mrlg_flow_run(&r->f, c, &o, &cause);
	snprintf(r->cause, sizeof r->cause, "%s", r->rc != 0 && cause ? cause : "");
	free(cause);
	/* mrlg_flow_run evaluates the valve, then its impacts, then the sweep. */
	r->have_valve = r->f.Q_max > 0;
	r->have_sweep = r->f.sweep.rows != NULL;
	r->have_sel = r->rc == 0 && r->f.sel_ok;
	lay_out_impacts(r, c);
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
