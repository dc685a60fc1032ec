/* fit.h - case parameters identified from measured drop tests (--fit).
 *
 * Nonlinear least squares on every test of a validation at once (GSL's
 * gsl_multifit_nlinear, trust region with Levenberg-Marquardt steps): the
 * residuals are (simulated - measured) / noise for each measured quantity
 * and row compared (validate.h), so each quantity weighs by its noise.
 * Bounds hold by reparametrisation: a parameter with a lower bound only is
 * lo + e^x, one with both bounds lo + (hi - lo) / (1 + e^-x).  The time
 * offset of every test whose offset is auto is fitted with the parameters
 * (a nuisance parameter, not reported as a fit key).  The Jacobian is by
 * forward differences in x; a column of the offsets needs no impact.
 *
 * Standard errors come from the covariance (JᵀJ)⁻¹ scaled by the residual
 * variance χ² / (n - p), carried to each parameter through dp/dx; the 95 %
 * interval is x ± t(0.975, n - p) σx mapped back, so it respects the bounds. */
#ifndef MRLG_FIT_H
#define MRLG_FIT_H

#include "case.h"
#include "validate.h"

#define MRLG_FIT_MAX 8		/* most keys fitted at once */

/* Two fitted parameters whose correlation exceeds this in size are not
 * separately identifiable from the tests. */
#define MRLG_FIT_CORR_WARN 0.95

/* A case key that can be fitted, with its bounds (SI; hi = 0: none). */
struct mrlg_fit_key {
	const char *key;	/* "fluid.beta" */
	double lo, hi;
};

/* The fittable key named dotted (case-insensitive), or NULL. */
const struct mrlg_fit_key *mrlg_fit_key_find(const char *dotted);

/* The fittable keys as "fluid.beta, fluid.mu, ...", for messages. */
const char *mrlg_fit_keys_text(void);

struct mrlg_fit_param {
	const struct mrlg_fit_key *k;
	const struct mrlg_key *schema;	/* its case-file key */
	double start;		/* the case's value, SI */
	double value;		/* fitted, SI */
	double stderr_;		/* standard error, SI */
	double lo95, hi95;	/* 95 % interval, SI */
};

struct mrlg_quantity;

struct mrlg_fit {
	int np;				/* parameters fitted */
	struct mrlg_fit_param p[MRLG_FIT_MAX];
	int noffsets;			/* time offsets fitted with them */
	double corr[MRLG_FIT_MAX][MRLG_FIT_MAX];	/* correlation of the parameters */
	char warning[512];		/* "" or the pairs not separately identifiable */
	size_t nres;			/* residuals */
	double residual_before;		/* RMS weighted residual at the start (noise units) */
	double residual_after;		/* at the fit */
	int iterations;			/* trust-region iterations */
	unsigned long impacts;		/* impacts run by the fit */
	struct mrlg_case fitted;	/* the case with the fitted values */
	char key[MRLG_FIT_MAX][2][64];	/* summary keys fit.<key>, fit.<key>.stderr */
};

/* Fit the keys of c->meas_fit to the tests of v (already run on c); on
 * return the tests hold the simulation with the fitted values and their
 * metrics.  Returns 0, or -1 with *cause (a key the tests do not depend on,
 * an impact that fails throughout, no convergence). */
int mrlg_fit_run(struct mrlg_fit *fit, struct mrlg_validation *v, const struct mrlg_case *c,
    char **cause);

/* Fill out[] (NULL: count only) with at most max summary results of fit;
 * returns how many there are. */
size_t mrlg_fit_quantities(const struct mrlg_fit *fit, struct mrlg_quantity *out, size_t max);

#endif
