/* coil.c - current -> yield stress: the forward chain by root solving the
 * backward one, and its table for the impact integrator. */
#include <config.h>

#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "coil.h"
#include "error.h"
#include "magnet.h"

#define COIL_ITER_MAX 200	/* Brent converges in tens; this guards a bad curve */

struct chain {
	const struct mrlg_geometry *g;
	const struct mrlg_materials *mat;
	double I;
};

static double
chain_residual(double tau, void *arg)
{
	const struct chain *c = arg;

	return mrlg_magnet_current_for(c->g, c->mat, tau) - c->I;
}

int
mrlg_coil_forward(const struct mrlg_geometry *g, const struct mrlg_materials *mat,
    double I, struct mrlg_coil_point *pt, char **cause)
{
	struct chain c = { g, mat, I };
	gsl_function F = { chain_residual, &c };
	gsl_root_fsolver *s;
	struct mrlg_magnet mc;
	double lo = 0.0, hi = 1e3, tau = 0.0;
	int i, status = GSL_CONTINUE;

	if (!isfinite(I) || I < 0.0)
		return mrlg_error(cause, "coil: the current must be finite and >= 0 (got %g A)", I);
	pt->I = I;
	if (I > 0.0) {
		/* I(τy) increases from I(0) = 0: double hi until it brackets. */
		for (i = 0; i < 200 && chain_residual(hi, &c) < 0.0; i++) {
			lo = hi;
			hi *= 2.0;
		}
		if (!(chain_residual(hi, &c) >= 0.0))
			return mrlg_error(cause, "coil: no yield stress gives %g A", I);
		if ((s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent)) == NULL)
			return mrlg_error(cause, "coil: out of memory");
		gsl_root_fsolver_set(s, &F, lo, hi);
		for (i = 0; i < COIL_ITER_MAX && status == GSL_CONTINUE; i++) {
			if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS)
				break;
			status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s),
			    gsl_root_fsolver_x_upper(s), 0.0, 1e-14);
		}
		tau = gsl_root_fsolver_root(s);
		gsl_root_fsolver_free(s);
	}
	pt->tau_y = tau;
	pt->Hf = tau > 0.0 ? mrlg_curve_eval(mat->fluid_H_of_tau, tau, NULL) : 0.0;
	pt->Bf = tau > 0.0 ? mrlg_curve_eval(mat->fluid_B_of_H, pt->Hf, NULL) : 0.0;
	mrlg_magnet_solve(&mc, g, mat, pt->Bf, pt->Hf, 0.0);
	pt->Bs = mc.Bs;
	return 0;
}

/* Fritsch-Carlson: secant-based slopes of the n values v on a grid of step
 * dx, limited so each piece is monotone. */
static void
map_slopes(const double *v, double dx, double *slope, int n)
{
	double d[MRLG_COIL_MAP_N - 1], a, b, r;
	int k;

	for (k = 0; k < n - 1; k++)
		d[k] = (v[k + 1] - v[k]) / dx;
	slope[0] = d[0];
	slope[n - 1] = d[n - 2];
	for (k = 1; k < n - 1; k++)
		slope[k] = d[k - 1] * d[k] <= 0.0 ? 0.0 : 0.5 * (d[k - 1] + d[k]);
	for (k = 0; k < n - 1; k++) {
		if (d[k] == 0.0) {
			slope[k] = slope[k + 1] = 0.0;
			continue;
		}
		a = slope[k] / d[k];
		b = slope[k + 1] / d[k];
		r = a * a + b * b;
		if (r > 9.0) {
			r = 3.0 / sqrt(r);
			slope[k] = r * a * d[k];
			slope[k + 1] = r * b * d[k];
		}
	}
}

/* The cubic Hermite piece through the table v, slope of step dx at x (in
 * steps, 0 <= x < n - 1); *dv (may be NULL) its derivative. */
static double
map_hermite(const double *v, const double *slope, double dx, double x, double *dv)
{
	int k = (int)x;
	double t = x - k, t2 = t * t, t3 = t2 * t;
	double h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h10 = t3 - 2.0 * t2 + t;
	double h01 = -2.0 * t3 + 3.0 * t2, h11 = t3 - t2;

	if (dv != NULL)
		*dv = (6.0 * t2 - 6.0 * t) * (v[k] - v[k + 1]) / dx +
		    (3.0 * t2 - 4.0 * t + 1.0) * slope[k] + (3.0 * t2 - 2.0 * t) * slope[k + 1];
	return h00 * v[k] + h10 * dx * slope[k] + h01 * v[k + 1] + h11 * dx * slope[k + 1];
}

/* The current of yield stress tau inside the table (tau[0] < tau < the top)
 * by bisection of the pieces and safeguarded Newton on the one that holds
 * it: the exact inverse of mrlg_coil_map_tau, slow (the table's own
 * inverse is made from it). */
static double
map_solve(const struct mrlg_coil_map *m, double tau)
{
	double lo, hi, x, xn, f, df, step;
	int a = 0, b = MRLG_COIL_MAP_N - 1, c, i;

	while (b - a > 1) {
		c = (a + b) / 2;
		if (m->tau[c] <= tau)
			a = c;
		else
			b = c;
	}
	/* Safeguarded Newton on the monotone piece, from the chord's root. */
	lo = a * m->dI;
	hi = b * m->dI;
	x = lo + m->dI * (tau - m->tau[a]) / (m->tau[b] - m->tau[a]);
	for (i = 0; i < 60; i++) {
		f = mrlg_coil_map_tau(m, x, &df) - tau;
		if (f < 0.0)
			lo = x;
		else
			hi = x;
		step = df > 0.0 ? f / df : 0.0;
		xn = x - step;
		if (!(xn > lo && xn < hi))
			xn = 0.5 * (lo + hi);
		if (fabs(xn - x) <= 1e-15 * m->I_top || hi - lo <= 1e-15 * m->I_top)
			return xn;
		x = xn;
	}
	return x;
}

int
mrlg_coil_map_init(struct mrlg_coil_map *map, const struct mrlg_geometry *g,
    const struct mrlg_materials *mat, double tau_y_max, double resistivity,
    double I_top, char **cause)
{
	struct mrlg_coil_point pt;
	struct mrlg_magnet mc;
	double H, B;
	int k;

	if (!(isfinite(I_top) && I_top > 0.0))
		return mrlg_error(cause, "coil: the table needs a top current > 0 (got %g A)", I_top);
	map->I_top = I_top;
	map->dI = I_top / (MRLG_COIL_MAP_N - 1);
	for (k = 0; k < MRLG_COIL_MAP_N; k++) {
		if (mrlg_coil_forward(g, mat, k * map->dI, &pt, cause) != 0)
			return -1;
		map->tau[k] = pt.tau_y;
	}
	map_slopes(map->tau, map->dI, map->slope, MRLG_COIL_MAP_N);
	map->dtau = (map->tau[MRLG_COIL_MAP_N - 1] - map->tau[0]) / (MRLG_COIL_MAP_N - 1);
	map->cur[0] = 0.0;
	map->cur[MRLG_COIL_MAP_N - 1] = I_top;
	for (k = 1; k < MRLG_COIL_MAP_N - 1; k++)
		map->cur[k] = map_solve(map, map->tau[0] + k * map->dtau);
	map_slopes(map->cur, map->dtau, map->cslope, MRLG_COIL_MAP_N);
	H = mrlg_curve_eval(mat->fluid_H_of_tau, tau_y_max, NULL);
	B = mrlg_curve_eval(mat->fluid_B_of_H, H, NULL);
	mrlg_magnet_solve(&mc, g, mat, B, H, resistivity);
	map->R = mc.R_stage * g->stages;
	map->L = mc.L_stage * g->stages;
	return 0;
}

double
mrlg_coil_map_tau(const struct mrlg_coil_map *m, double I, double *slope)
{
	double x = fabs(I) / m->dI;

	if (!(x < MRLG_COIL_MAP_N - 1)) {
		if (slope != NULL)
			*slope = 0.0;
		return m->tau[MRLG_COIL_MAP_N - 1];
	}
	return map_hermite(m->tau, m->slope, m->dI, x, slope);
}

/* Newton steps on the forward table from the inverse table's guess (within
 * ~1e-7 I_top).  A cubic piece's curvature over its slope is below ~10 / dI,
 * so after a step of 1e-10 I_top the next would be below 1e-15 I_top: that
 * step is the last.  A step that leaves the guess's piece, a flat piece or
 * more than INVERSE_NEWTON steps go to map_solve. */
#define INVERSE_NEWTON	4
#define INVERSE_LAST	1e-10	/* of I_top */

double
mrlg_coil_map_current(const struct mrlg_coil_map *m, double tau)
{
	double x, f, df, xn, lo, hi;
	int i, k;

	if (!(tau > m->tau[0]))
		return 0.0;
	if (!(tau < m->tau[MRLG_COIL_MAP_N - 1]))
		return m->I_top;
	x = (tau - m->tau[0]) / m->dtau;
	if (!(x < MRLG_COIL_MAP_N - 1))
		x = MRLG_COIL_MAP_N - 1 - 1e-9;
	x = map_hermite(m->cur, m->cslope, m->dtau, x, NULL);
	k = (int)(x / m->dI);
	if (k < 0 || k >= MRLG_COIL_MAP_N - 1 || !(m->tau[k] <= tau && tau <= m->tau[k + 1]))
		return map_solve(m, tau);
	lo = k * m->dI;
	hi = lo + m->dI;
	for (i = 0; i < INVERSE_NEWTON; i++) {
		f = mrlg_coil_map_tau(m, x, &df) - tau;
		if (!(df > 0.0))
			break;
		xn = x - f / df;
		if (!(xn >= lo && xn <= hi))
			break;
		if (fabs(xn - x) <= INVERSE_LAST * m->I_top)
			return xn;
		x = xn;
	}
	return map_solve(m, tau);
}
