/* sizing.c - the Figure 8 sweep, the choice of design, and the gap tuning. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "case.h"
#include "error.h"
#include "sizing.h"
#include "valve.h"

#define TUNE_MAX_ITER 100

void
mrlg_design_eval(struct mrlg_design *d, const struct mrlg_case *c,
    const struct mrlg_materials *mat, int stages, int wraps, double h, double Q)
{
	struct mrlg_valve v;
	char *why = NULL;

	*d = (struct mrlg_design){ 0 };
	d->geo = (struct mrlg_geometry){
		.D = c->D, .l = c->l, .h = h, .wire_d = c->wire_d, .stages = stages, .wraps = wraps,
	};
	d->Q = Q;
	if (mrlg_geometry_solve(&d->geo, &why) != 0) {
		snprintf(d->why, sizeof d->why, "%s", why ? why : "infeasible");
		free(why);
		return;
	}
	d->feasible = 1;
	mrlg_magnet_solve(&d->mag, &d->geo, mat, c->Bf, c->Hf, c->resistivity);
	v = mrlg_geometry_valve(&d->geo, c->mu);
	v.K = c->K_minor;
	v.rho = c->rho;
	d->dp_max = mrlg_valve_dp(&v, Q, c->tau_y_max);
	d->dp0 = mrlg_valve_dp(&v, Q, 0.0);
	d->control_ratio = d->dp_max / d->dp0;
	d->reynolds = mrlg_valve_reynolds(&v, Q, c->rho);
	d->Bs_ok = d->mag.Bs < c->Bs_max && d->mag.Bs_in_data;
	d->current = d->mag.current <= c->I_rating ? MRLG_CURRENT_RATED :
	    d->mag.current <= c->I_short ? MRLG_CURRENT_SHORT_TIME : MRLG_CURRENT_OVER;
	d->Re_ok = d->reynolds < c->Re_max;
	d->admissible = d->Bs_ok && d->current != MRLG_CURRENT_OVER && d->Re_ok;
}

int
mrlg_sweep_run(struct mrlg_sweep *s, const struct mrlg_case *c,
    const struct mrlg_materials *mat, double Q, char **cause)
{
	int gi, n, w;
	size_t k = 0;

	s->n_gaps = c->gaps.n;
	s->stages_min = c->stages_min;
	s->stages_max = c->stages_max;
	s->wraps_min = c->wraps_min;
	s->wraps_max = c->wraps_max;
	s->n = (size_t)s->n_gaps * (size_t)(s->stages_max - s->stages_min + 1) *
	    (size_t)(s->wraps_max - s->wraps_min + 1);
	s->rows = calloc(s->n, sizeof *s->rows);
	if (s->rows == NULL)
		return mrlg_error(cause, "out of memory");
	for (gi = 0; gi < s->n_gaps; gi++)
		for (n = s->stages_min; n <= s->stages_max; n++)
			for (w = s->wraps_min; w <= s->wraps_max; w++)
				mrlg_design_eval(&s->rows[k++], c, mat, n, w, c->gaps.v[gi], Q);
	return 0;
}

void
mrlg_sweep_free(struct mrlg_sweep *s)
{
	free(s->rows);
	s->rows = NULL;
	s->n = 0;
}

const struct mrlg_design *
mrlg_sweep_at(const struct mrlg_sweep *s, int gap, int stages, int wraps)
{
	int ns = s->stages_max - s->stages_min + 1, nw = s->wraps_max - s->wraps_min + 1;

	if (gap < 0 || gap >= s->n_gaps || stages < s->stages_min || stages > s->stages_max ||
	    wraps < s->wraps_min || wraps > s->wraps_max)
		return NULL;
	return &s->rows[((size_t)gap * ns + (size_t)(stages - s->stages_min)) * nw +
	    (size_t)(wraps - s->wraps_min)];
}

int
mrlg_sweep_select(const struct mrlg_sweep *s, int *stages, int *wraps, char **cause)
{
	const struct mrlg_design *d, *best = NULL;
	int n, w, gi, ok;

	for (n = s->stages_min; n <= s->stages_max; n++) {
		for (w = s->wraps_min; w <= s->wraps_max; w++) {
			for (ok = 1, gi = 0; gi < s->n_gaps; gi++)
				ok &= mrlg_sweep_at(s, gi, n, w)->admissible;
			d = mrlg_sweep_at(s, 0, n, w);
			if (ok && (best == NULL || d->control_ratio > best->control_ratio))
				best = d;
		}
	}
	if (best == NULL)
		return mrlg_error(cause, "no design of the sweep meets every limit");
	*stages = best->geo.stages;
	*wraps = best->geo.wraps;
	return 0;
}

struct tune_arg {
	const struct mrlg_case *c;
	int stages, wraps;
	double Q, target;
};

/* ln ΔP(h) - ln target: ΔP falls steeply with h, the log keeps it tame. */
static double
tune_residual(double h, void *p)
{
	const struct tune_arg *a = p;
	struct mrlg_geometry g = {
		.D = a->c->D, .l = a->c->l, .h = h, .wire_d = a->c->wire_d,
		.stages = a->stages, .wraps = a->wraps,
	};
	struct mrlg_valve v;

	if (mrlg_geometry_solve(&g, NULL) != 0)
		return GSL_NAN;
	v = mrlg_geometry_valve(&g, a->c->mu);
	v.K = a->c->K_minor;
	v.rho = a->c->rho;
	return log(mrlg_valve_dp(&v, a->Q, a->c->tau_y_max) / a->target);
}

int
mrlg_sizing_tune_gap(const struct mrlg_case *c, int stages, int wraps, double Q,
    double dp_target, double *h, char **cause)
{
	struct tune_arg a = { c, stages, wraps, Q, dp_target };
	gsl_function f = { tune_residual, &a };
	gsl_root_fsolver *s;
	double lo = c->h_min, hi = c->h_max, flo, fhi;
	int status = GSL_CONTINUE, i;

	flo = tune_residual(lo, &a);
	fhi = tune_residual(hi, &a);
	if (!isfinite(flo) || !isfinite(fhi))
		return mrlg_error(cause, "no %d-stage %d-wrap geometry over the whole gap range "
		    "%.3g-%.3g mm", stages, wraps, lo * 1e3, hi * 1e3);
	if (flo * fhi > 0)
		return mrlg_error(cause, "no gap in %.3g-%.3g mm gives %.4g MPa at %.4g m3/s "
		    "(%.4g-%.4g MPa)", lo * 1e3, hi * 1e3, dp_target * 1e-6, Q,
		    dp_target * exp(fhi) * 1e-6, dp_target * exp(flo) * 1e-6);
	gsl_set_error_handler_off();
	if ((s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent)) == NULL)
		return mrlg_error(cause, "out of memory");
	gsl_root_fsolver_set(s, &f, lo, hi);
	for (i = 0; i < TUNE_MAX_ITER && status == GSL_CONTINUE; i++) {
		if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS)
			break;
		lo = gsl_root_fsolver_x_lower(s);
		hi = gsl_root_fsolver_x_upper(s);
		status = gsl_root_test_interval(lo, hi, 1e-12, 1e-12);
	}
	*h = gsl_root_fsolver_root(s);
	gsl_root_fsolver_free(s);
	if (status != GSL_SUCCESS)
		return mrlg_error(cause, "gap tuning did not converge");
	return 0;
}
