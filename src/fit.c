/* fit.c - nonlinear least squares of case parameters on measured drops. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include "design.h"
#include "error.h"
#include "fit.h"

#define FIT_MAX_ITER	100
#define FIT_XTOL	1e-10	/* relative step in x that ends the fit */
#define FIT_GTOL	1e-12	/* scaled gradient that ends it */
#define FIT_H_PARAM	1e-2	/* forward-difference step in x (a relative step) */
#define FIT_H_OFFSET	1e-6	/* ... in an offset, s */
#define FIT_FAIL_RES	1e3	/* residual of a row where the impact failed */
/* A trial's run that needs more steps than this fails (and the trust region
 * shrinks), as the envelope's and the orifice tuning's do: the fit's steps
 * in log-space can try 1e8 N of friction, which locks the strut so stiffly
 * that the run goes on to the stiff stepper at ~1 ns steps and costs ~0.3 s
 * (five such trials were 80 % of a one-drop fit).  A drop the strut can
 * take needs ~600 steps. */
#define FIT_MAX_STEPS	20000
#define FIT_OF		"fit to the measured drop tests"

/* The keys that change a simulated drop, with their bounds: the schema's
 * (strut.m, impact.r), or positive. */
static const struct mrlg_fit_key fit_keys[] = {
	{ "fluid.beta", 0, 0 },
	{ "fluid.mu", 0, 0 },
	{ "strut.m", 1, 2 },
	{ "strut.Pa0", 0, 0 },
	{ "strut.va0", 0, 0 },
	{ "strut.friction", 0, 0 },
	{ "measurement.tau_scale", 0, 0 },
	{ "impact.c", 0, 0 },
	{ "impact.r", 0.5, 5 },
	{ "impact.mw", 0, 0 },
};
#define FIT_NKEYS (sizeof fit_keys / sizeof fit_keys[0])

const struct mrlg_fit_key *
mrlg_fit_key_find(const char *dotted)
{
	size_t i;

	for (i = 0; i < FIT_NKEYS; i++)
		if (strcasecmp(fit_keys[i].key, dotted) == 0)
			return &fit_keys[i];
	return NULL;
}

const char *
mrlg_fit_keys_text(void)
{
	return "fluid.beta, fluid.mu, strut.m, strut.Pa0, strut.va0, strut.friction, "
	    "measurement.tau_scale, impact.c, impact.r, impact.mw";
}

/* x to the parameter, and dp/dx. */
static double
to_param(const struct mrlg_fit_key *k, double x, double *dpdx)
{
	double s;

	if (k->hi == 0) {
		*dpdx = exp(x);
		return k->lo + *dpdx;
	}
	s = 1.0 / (1.0 + exp(-x));
	*dpdx = (k->hi - k->lo) * s * (1.0 - s);
	return k->lo + (k->hi - k->lo) * s;
}

/* The parameter to x; a value on a bound is moved just inside it (by 1e-3
 * of the range, or to 10 units of a one-sided key, such as 10 N of friction). */
static double
to_x(const struct mrlg_fit_key *k, double p)
{
	double u;

	if (k->hi == 0)
		return log(p > k->lo ? p - k->lo : 10.0);
	u = (p - k->lo) / (k->hi - k->lo);
	u = fmin(fmax(u, 1e-3), 1.0 - 1e-3);
	return log(u / (1.0 - u));
}

struct fit_ctx {
	struct mrlg_validation *v;
	struct mrlg_fit *fit;
	struct mrlg_case c;		/* the case at the current x */
	int np;
	int off_index[MRLG_TESTS_MAX];	/* column of each test's offset, -1: fixed */
	double xsim[MRLG_TESTS_MAX][MRLG_FIT_MAX];	/* parameters of each test's run */
	int valid[MRLG_TESTS_MAX];	/* 1: its run is of xsim, 0: run it again */
	int failed[MRLG_TESTS_MAX];	/* 1: that run failed */
	char *cause;			/* the first failure */
};

static double *
param_slot(struct mrlg_case *c, const struct mrlg_fit_param *p)
{
	return (double *)((char *)c + p->schema->offset);
}

/* Residuals at x; tests whose parameters changed are simulated again. */
static int
fit_f(const gsl_vector *x, void *arg, gsl_vector *f)
{
	struct fit_ctx *ctx = arg;
	struct mrlg_validation *v = ctx->v;
	size_t at = 0, n, i;
	double d, off;
	int j, k;

	for (k = 0; k < ctx->np; k++)
		*param_slot(&ctx->c, &ctx->fit->p[k]) = to_param(ctx->fit->p[k].k,
		    gsl_vector_get(x, (size_t)k), &d);
	for (j = 0; j < v->n; j++) {
		struct mrlg_test *t = &v->test[j];
		int same = ctx->valid[j];
		char *why = NULL;

		for (k = 0; k < ctx->np && same; k++)
			same = ctx->xsim[j][k] == gsl_vector_get(x, (size_t)k);
		off = ctx->off_index[j] >= 0 ? gsl_vector_get(x, (size_t)ctx->off_index[j]) :
		    t->offset;
		if (!same) {
			ctx->failed[j] = mrlg_validate_simulate(v, t, &ctx->c, off, FIT_MAX_STEPS, &why) != 0;
			if (ctx->failed[j] && ctx->cause == NULL)
				ctx->cause = why;
			else
				free(why);
			for (k = 0; k < ctx->np; k++)
				ctx->xsim[j][k] = gsl_vector_get(x, (size_t)k);
			ctx->valid[j] = 1;
		}
		n = mrlg_validate_nres(t);
		if (ctx->failed[j]) {
			/* A trial step the strut cannot take: the trust region shrinks. */
			for (i = 0; i < n; i++)
				gsl_vector_set(f, at + i, FIT_FAIL_RES);
		} else {
			mrlg_validate_residuals(t, off, f->data + at);
		}
		at += n;
	}
	return GSL_SUCCESS;
}

/* The Jacobian by forward differences; an offset's column costs no impact. */
static int
fit_df(const gsl_vector *x, void *arg, gsl_matrix *J)
{
	struct fit_ctx *ctx = arg;
	size_t n = J->size1, p = J->size2, i, j;
	gsl_vector *f0 = gsl_vector_alloc(n), *f1 = gsl_vector_alloc(n);
	gsl_vector *xh = gsl_vector_alloc(p);
	double h;

	if (f0 == NULL || f1 == NULL || xh == NULL) {
		gsl_vector_free(f0);
		gsl_vector_free(f1);
		gsl_vector_free(xh);
		return GSL_ENOMEM;
	}
	fit_f(x, ctx, f0);
	for (j = 0; j < p; j++) {
		h = (int)j < ctx->np ? FIT_H_PARAM : FIT_H_OFFSET;
		gsl_vector_memcpy(xh, x);
		gsl_vector_set(xh, j, gsl_vector_get(x, j) + h);
		fit_f(xh, ctx, f1);
		for (i = 0; i < n; i++)
			gsl_matrix_set(J, i, j, (gsl_vector_get(f1, i) - gsl_vector_get(f0, i)) / h);
	}
	/* Leave the runs at x, where the driver goes on from. */
	fit_f(x, ctx, f0);
	gsl_vector_free(f0);
	gsl_vector_free(f1);
	gsl_vector_free(xh);
	return GSL_SUCCESS;
}

static double
rms(const gsl_vector *f)
{
	return gsl_blas_dnrm2(f) / sqrt((double)f->size);
}

/* The fitted keys of c into fit->p. */
static int
fit_params(struct mrlg_fit *fit, const struct mrlg_case *c, char **cause)
{
	char item[MRLG_TEXT_MAX];
	int n = mrlg_case_item(c->meas_fit, 0, NULL, 0), k;

	if (n == 0)
		return mrlg_error(cause, "%s: measurement.fit: no keys to fit", c->file);
	if (n > MRLG_FIT_MAX)
		return mrlg_error(cause, "%s: measurement.fit: %d keys, at most %d", c->file, n,
		    MRLG_FIT_MAX);
	for (k = 0; k < n; k++) {
		mrlg_case_item(c->meas_fit, k, item, sizeof item);
		fit->p[k].k = mrlg_fit_key_find(item);
		fit->p[k].schema = fit->p[k].k ? mrlg_case_key_find(fit->p[k].k->key) : NULL;
		if (fit->p[k].schema == NULL)
			return mrlg_error(cause, "%s: measurement.fit: '%s' cannot be fitted (%s)",
			    c->file, item, mrlg_fit_keys_text());
		fit->p[k].start = *(const double *)((const char *)c + fit->p[k].schema->offset);
		snprintf(fit->key[k][0], sizeof fit->key[k][0], "fit.%s", fit->p[k].k->key);
		snprintf(fit->key[k][1], sizeof fit->key[k][1], "fit.%s.stderr", fit->p[k].k->key);
	}
	fit->np = n;
	return 0;
}

/* Standard errors, intervals and correlations from the Jacobian at x. */
static int
fit_errors(struct mrlg_fit *fit, const gsl_matrix *J, const gsl_vector *x,
    const gsl_vector *f, char **cause)
{
	size_t n = J->size1, p = J->size2, i, j;
	gsl_matrix *cov = gsl_matrix_alloc(p, p);
	double s2, tq, d, sx, lo, hi, norm;

	if (cov == NULL)
		return mrlg_error(cause, "out of memory");
	for (j = 0; j < (size_t)fit->np; j++) {
		gsl_vector_const_view col = gsl_matrix_const_column(J, j);

		norm = gsl_blas_dnrm2(&col.vector);
		if (!(norm > 0.0) || !isfinite(norm)) {
			gsl_matrix_free(cov);
			return mrlg_error(cause, "%s does not change the simulated tests: it cannot "
			    "be fitted from them", fit->p[j].k->key);
		}
	}
	gsl_multifit_nlinear_covar(J, 0.0, cov);
	s2 = gsl_blas_dnrm2(f);
	s2 = s2 * s2 / (double)(n - p);
	tq = gsl_cdf_tdist_Pinv(0.975, (double)(n - p));
	for (j = 0; j < (size_t)fit->np; j++) {
		struct mrlg_fit_param *q = &fit->p[j];
		double xj = gsl_vector_get(x, j);

		sx = sqrt(gsl_matrix_get(cov, j, j) * s2);
		if (!isfinite(sx)) {
			gsl_matrix_free(cov);
			return mrlg_error(cause, "%s is not identifiable from the tests (singular "
			    "Jacobian)", q->k->key);
		}
		q->value = to_param(q->k, xj, &d);
		q->stderr_ = fabs(d) * sx;
		q->lo95 = to_param(q->k, xj - tq * sx, &d);
		q->hi95 = to_param(q->k, xj + tq * sx, &d);
		lo = fmin(q->lo95, q->hi95);
		hi = fmax(q->lo95, q->hi95);
		q->lo95 = lo;
		q->hi95 = hi;
	}
	fit->warning[0] = '\0';
	for (i = 0; i < (size_t)fit->np; i++) {
		for (j = 0; j < (size_t)fit->np; j++) {
			double r = gsl_matrix_get(cov, i, j) /
			    sqrt(gsl_matrix_get(cov, i, i) * gsl_matrix_get(cov, j, j));

			fit->corr[i][j] = i == j ? 1.0 : fmax(-1.0, fmin(1.0, r));
			if (j > i && fabs(fit->corr[i][j]) > MRLG_FIT_CORR_WARN) {
				size_t used = strlen(fit->warning);

				snprintf(fit->warning + used, sizeof fit->warning - used,
				    "%s%s and %s are not separately identifiable from these tests "
				    "(correlation %.3f)", used ? "; " : "", fit->p[i].k->key,
				    fit->p[j].k->key, fit->corr[i][j]);
			}
		}
	}
	gsl_matrix_free(cov);
	return 0;
}

int
mrlg_fit_run(struct mrlg_fit *fit, struct mrlg_validation *v, const struct mrlg_case *c,
    char **cause)
{
	gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
	gsl_multifit_nlinear_workspace *w = NULL;
	gsl_multifit_nlinear_fdf fdf = { 0 };
	struct fit_ctx *ctx;
	gsl_vector *x0 = NULL;
	size_t n = 0, p;
	unsigned long impacts0 = v->impacts;
	int j, k, info, status, rc = -1;
	gsl_error_handler_t *old;

	memset(fit, 0, sizeof *fit);
	if (fit_params(fit, c, cause) != 0)
		return -1;
	if ((ctx = calloc(1, sizeof *ctx)) == NULL)
		return mrlg_error(cause, "out of memory");
	ctx->v = v;
	ctx->fit = fit;
	ctx->c = *c;
	ctx->np = fit->np;
	p = (size_t)fit->np;
	for (j = 0; j < v->n; j++) {
		n += mrlg_validate_nres(&v->test[j]);
		ctx->off_index[j] = v->test[j].offset_auto ? (int)p++ : -1;
	}
	fit->noffsets = (int)p - fit->np;
	fit->nres = n;
	if (n <= p) {
		mrlg_error(cause, "%zu residuals for %zu unknowns: too few rows to fit", n, p);
		goto done;
	}
	old = gsl_set_error_handler_off();
	x0 = gsl_vector_alloc(p);
	par.scale = gsl_multifit_nlinear_scale_more;
	w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, n, p);
	if (x0 == NULL || w == NULL) {
		mrlg_error(cause, "out of memory");
		goto restore;
	}
	for (k = 0; k < fit->np; k++)
		gsl_vector_set(x0, (size_t)k, to_x(fit->p[k].k, fit->p[k].start));
	for (j = 0; j < v->n; j++)
		if (ctx->off_index[j] >= 0)
			gsl_vector_set(x0, (size_t)ctx->off_index[j], v->test[j].offset);
	fdf.f = fit_f;
	fdf.df = fit_df;
	fdf.n = n;
	fdf.p = p;
	fdf.params = ctx;
	gsl_multifit_nlinear_init(x0, &fdf, w);
	for (j = 0; j < v->n; j++)
		if (ctx->failed[j]) {
			mrlg_error(cause, "the simulated test %s fails at the start: %s",
			    v->test[j].m.file, ctx->cause ? ctx->cause : "");
			goto restore;
		}
	fit->residual_before = rms(gsl_multifit_nlinear_residual(w));
	status = gsl_multifit_nlinear_driver(FIT_MAX_ITER, FIT_XTOL, FIT_GTOL, 0.0, NULL, NULL,
	    &info, w);
	fit->iterations = (int)gsl_multifit_nlinear_niter(w);
	if (status != GSL_SUCCESS && status != GSL_ENOPROG) {
		mrlg_error(cause, "the fit did not converge in %d iterations (%s)",
		    fit->iterations, gsl_strerror(status));
		goto restore;
	}
	/* The runs at the solution (the last trial may have been elsewhere). */
	fit_f(gsl_multifit_nlinear_position(w), ctx, gsl_multifit_nlinear_residual(w));
	for (j = 0; j < v->n; j++)
		if (ctx->failed[j]) {
			mrlg_error(cause, "the simulated test %s fails at the fit: %s",
			    v->test[j].m.file, ctx->cause ? ctx->cause : "");
			goto restore;
		}
	fit->residual_after = rms(gsl_multifit_nlinear_residual(w));
	fit_df(gsl_multifit_nlinear_position(w), ctx, gsl_multifit_nlinear_jac(w));
	if (fit_errors(fit, gsl_multifit_nlinear_jac(w), gsl_multifit_nlinear_position(w),
	    gsl_multifit_nlinear_residual(w), cause) != 0)
		goto restore;
	fit->fitted = ctx->c;
	for (k = 0; k < fit->np; k++)
		*param_slot(&fit->fitted, &fit->p[k]) = fit->p[k].value;
	rc = 0;
	for (j = 0; j < v->n && rc == 0; j++) {
		struct mrlg_test *t = &v->test[j];

		if (ctx->off_index[j] >= 0)
			mrlg_validate_align(t, gsl_vector_get(gsl_multifit_nlinear_position(w),
			    (size_t)ctx->off_index[j]));
		rc = mrlg_validate_metrics(t, cause);
	}
restore:
	gsl_set_error_handler(old);
done:
	fit->impacts = v->impacts - impacts0;
	gsl_multifit_nlinear_free(w);
	gsl_vector_free(x0);
	free(ctx->cause);
	free(ctx);
	return rc;
}

size_t
mrlg_fit_quantities(const struct mrlg_fit *fit, struct mrlg_quantity *out, size_t max)
{
	struct mrlg_quantity q[2 * MRLG_FIT_MAX + 4];
	size_t n = 0, i;
	int k;

	for (k = 0; k < fit->np; k++) {
		q[n++] = (struct mrlg_quantity){ fit->key[k][0], fit->p[k].value,
		    fit->p[k].schema->unit, "fitted value", FIT_OF, NULL };
		q[n++] = (struct mrlg_quantity){ fit->key[k][1], fit->p[k].stderr_,
		    fit->p[k].schema->unit, "standard error of the fitted value", FIT_OF, NULL };
	}
	q[n++] = (struct mrlg_quantity){ "fit.residual_before", fit->residual_before, "1",
	    "RMS residual at the case's values, in noise deviations", FIT_OF, NULL };
	q[n++] = (struct mrlg_quantity){ "fit.residual_after", fit->residual_after, "1",
	    "RMS residual at the fitted values, in noise deviations", FIT_OF, NULL };
	q[n++] = (struct mrlg_quantity){ "fit.iterations", fit->iterations, "1",
	    "trust-region iterations of the fit", FIT_OF, NULL };
	q[n++] = (struct mrlg_quantity){ "fit.impacts", (double)fit->impacts, "1",
	    "impacts the fit ran", FIT_OF, NULL };
	for (i = 0; i < n && out != NULL && i < max; i++)
		out[i] = q[i];
	return n;
}
