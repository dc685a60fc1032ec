/* figures.c - the preliminary valve and the P-Q curves of Figure 9. */
#include <config.h>

#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "error.h"
#include "figures.h"

#define PRELIM_MAX_ITER 100

struct mrlg_valve
mrlg_preliminary_valve(const struct mrlg_case *c, double h)
{
	/* §4.2: la = α l, the rest of the length inactive, plates of width π d. */
	return (struct mrlg_valve){
		.b = M_PI * c->d_pre, .h = h, .la = c->alpha_pre * c->l,
		.li = (1 - c->alpha_pre) * c->l, .mu = c->mu,
	};
}

struct prelim_arg {
	const struct mrlg_case *c;
	double q, dp;
};

/* ln ΔP(h) - ln target, as the sizing's gap tuning does. */
static double
prelim_residual(double h, void *p)
{
	const struct prelim_arg *a = p;
	struct mrlg_valve v = mrlg_preliminary_valve(a->c, h);

	return log(mrlg_valve_dp(&v, a->q, a->c->tau_y_max) / a->dp);
}

int
mrlg_preliminary_gap(const struct mrlg_case *c, double q, double dp, double *h,
    char **cause)
{
	struct prelim_arg a = { c, q, dp };
	gsl_function f = { prelim_residual, &a };
	gsl_root_fsolver *s;
	double lo = c->h_min, hi = c->h_max, flo, fhi;
	int status = GSL_CONTINUE, i;

	flo = prelim_residual(lo, &a);
	fhi = prelim_residual(hi, &a);
	if (!isfinite(flo) || !isfinite(fhi) || flo * fhi > 0)
		return mrlg_error(cause, "no preliminary gap in %.3g-%.3g mm gives %.4g MPa at "
		    "%.4g m3/s", lo * 1e3, hi * 1e3, dp * 1e-6, q);
	gsl_set_error_handler_off();
	if ((s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent)) == NULL)
		return mrlg_error(cause, "out of memory");
	gsl_root_fsolver_set(s, &f, lo, hi);
	for (i = 0; i < PRELIM_MAX_ITER && status == GSL_CONTINUE; i++) {
		if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS)
			break;
		status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s),
		    gsl_root_fsolver_x_upper(s), 1e-12, 1e-12);
	}
	*h = gsl_root_fsolver_root(s);
	gsl_root_fsolver_free(s);
	if (status != GSL_SUCCESS)
		return mrlg_error(cause, "preliminary gap search did not converge");
	return 0;
}

void
mrlg_pq_curve(const struct mrlg_valve *v, double tau_y, double q_max, size_t n,
    double *q, double *dp)
{
	size_t i;

	for (i = 0; i < n; i++) {
		q[i] = q_max * (double)i / (double)(n - 1);
		dp[i] = mrlg_valve_dp(v, q[i], tau_y);
	}
}
