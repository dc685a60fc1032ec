/* workbench.c - the live computation behind the views: the design flow of
 * the case, then the landing impacts of the case's valve. */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "geometry.h"
#include "workbench.h"

static double
now_ms(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

int
workbench_init(struct workbench *wb)
{
	int i, k;

	memset(wb, 0, sizeof *wb);
	for (i = 0; i < 2; i++)
		for (k = 0; k < WORKBENCH_IMPACTS; k++)
			mrlg_impact_result_init(&wb->run[i].imp[k].res);
	wb->ws = mrlg_impact_ws_new();
	return wb->ws != NULL ? 0 : -1;
}

void
workbench_free(struct workbench *wb)
{
	int i, k;

	for (i = 0; i < 2; i++) {
		mrlg_flow_free(&wb->run[i].f);
		for (k = 0; k < WORKBENCH_IMPACTS; k++)
			mrlg_impact_result_free(&wb->run[i].imp[k].res);
	}
	mrlg_impact_ws_free(wb->ws);
	memset(wb, 0, sizeof *wb);
}

/* Table 1's strut with the valve v between its chambers. */
void
workbench_strut(const struct mrlg_case *c, const struct mrlg_valve *v, struct mrlg_strut *st)
{
	*st = (struct mrlg_strut){
		.Pa0 = c->Pa0, .va0 = c->va0, .v10 = c->v10, .v20 = c->v20,
		.a2i = c->a2i, .a2o = c->a2o, .m = c->m, .beta = c->beta, .stroke = c->stroke,
		.valve = *v,
	};
}

/* The drop test of kind k: [impact] for the worst case, [soft] or [vsoft]
 * (whose lift -1 keeps the worst case's) for the less severe ones of §4.4. */
void
workbench_impact_params(const struct mrlg_case *c, enum workbench_impact_kind k, double tau_y,
    struct mrlg_impact_params *ip)
{
	const struct mrlg_case_impact *soft = k == WORKBENCH_SOFT ? &c->soft : &c->vsoft;

	*ip = (struct mrlg_impact_params){
		.mp = c->mp, .mw = c->mw, .lift = c->L, .vsink = c->Vsink,
		.c = c->c, .r = c->r, .g = c->g, .tau_y = tau_y,
	};
	if (k != WORKBENCH_WORST) {
		ip->mp = soft->mp;
		ip->vsink = soft->Vsink;
		if (soft->L >= 0)
			ip->lift = soft->L;
	}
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
	r->ms_flow = now_ms() - t0;
}

static const char *
kind_name(enum workbench_impact_kind k)
{
	return k == WORKBENCH_WORST ? "worst case" : k == WORKBENCH_SOFT ? "soft" : "very soft";
}

static void
run_impact(struct workbench *wb, struct workbench_impact *im, const struct mrlg_case *c,
    const struct mrlg_strut *st)
{
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts o;
	char *cause = NULL;

	workbench_impact_params(c, im->kind, im->tau_y, &ip);
	mrlg_impact_opts_default(&o);
	o.rtol = c->rtol;
	o.t_max = c->t_end;
	o.series = 1;
	im->rc = mrlg_impact_run(wb->ws, st, &ip, &o, &im->res, &cause);
	snprintf(im->cause, sizeof im->cause, "%s", im->rc != 0 && cause ? cause : "");
	free(cause);
}

int
workbench_update(struct workbench *wb, const struct mrlg_case *c,
    workbench_progress_fn progress, void *arg)
{
	struct workbench_run *r;
	struct mrlg_valve v;
	struct mrlg_strut st;
	char what[96];
	double t0;
	int k, i, stopped = 0;

	if (wb->nruns > 0)
		wb->cur = !wb->cur;
	r = &wb->run[wb->cur];
	wb->nruns++;
	r->nimp = 1 + 2 * c->tau_levels.n;
	r->imp[0].kind = WORKBENCH_WORST;
	r->imp[0].tau_y = c->tau_y_max;
	for (i = 0; i < c->tau_levels.n; i++) {
		r->imp[1 + i].kind = WORKBENCH_SOFT;
		r->imp[1 + c->tau_levels.n + i].kind = WORKBENCH_VSOFT;
		r->imp[1 + i].tau_y = r->imp[1 + c->tau_levels.n + i].tau_y = c->tau_levels.v[i];
	}
	for (k = 0; k < r->nimp; k++) {
		r->imp[k].rc = -2;
		snprintf(r->imp[k].cause, sizeof r->imp[k].cause, "not run");
	}

	if (progress != NULL && progress(arg, 0, "design flow"))
		stopped = 1;
	if (!stopped)
		run_flow(r, c);
	else
		r->rc = -1, r->have_valve = r->have_sweep = r->have_sel = 0;
	if (stopped || !r->have_valve || !r->f.valve.feasible) {
		snprintf(r->imp[0].cause, sizeof r->imp[0].cause, "%s", stopped ? "stopped" :
		    "the valve has no geometry");
		return stopped;
	}
	v = mrlg_geometry_valve(&r->f.valve.geo, c->mu);
	workbench_strut(c, &v, &st);
	t0 = now_ms();
	for (k = 0; k < r->nimp; k++) {
		snprintf(what, sizeof what, "%s impact, tau_y %.3g kPa", kind_name(r->imp[k].kind),
		    r->imp[k].tau_y * 1e-3);
		if (progress != NULL && progress(arg, (1.0 + k) / (1.0 + r->nimp), what)) {
			stopped = 1;
			break;
		}
		run_impact(wb, &r->imp[k], c, &st);
	}
	r->ms_impact = now_ms() - t0;
	if (progress != NULL && !stopped)
		progress(arg, 1, "done");
	return stopped;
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
