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

/* Fritsch-Carlson: secant-based slopes, limited so each piece is monotone. */
static void
map_slopes(struct mrlg_coil_map *m)
{
	double d[MRLG_COIL_MAP_N - 1], a, b, r;
	int k, n = MRLG_COIL_MAP_N;

	for (k = 0; k < n - 1; k++)
		d[k] = (m->tau[k + 1] - m->tau[k]) / m->dI;
	m->slope[0] = d[0];
	m->slope[n - 1] = d[n - 2];
	for (k = 1; k < n - 1; k++)
		m->slope[k] = d[k - 1] * d[k] <= 0.0 ? 0.0 : 0.5 * (d[k - 1] + d[k]);
	for (k = 0; k < n - 1; k++) {
		if (d[k] == 0.0) {
			m->slope[k] = m->slope[k + 1] = 0.0;
			continue;
		}
		a = m->slope[k] / d[k];
		b = m->slope[k + 1] / d[k];
		r = a * a + b * b;
		if (r > 9.0) {
			r = 3.0 / sqrt(r);
			m->slope[k] = r * a * d[k];
			m->slope[k + 1] = r * b * d[k];
		}
	}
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
	map_slopes(map);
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
	double x = fabs(I) / m->dI, t, t2, t3, h00, h10, h01, h11, dI = m->dI;
	int k;

	if (!(x < MRLG_COIL_MAP_N - 1)) {
		if (slope != NULL)
			*slope = 0.0;
		return m->tau[MRLG_COIL_MAP_N - 1];
	}
	k = (int)x;
	t = x - k;
	t2 = t * t;
	t3 = t2 * t;
	h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
	h10 = t3 - 2.0 * t2 + t;
	h01 = -2.0 * t3 + 3.0 * t2;
	h11 = t3 - t2;
	if (slope != NULL)
		*slope = (6.0 * t2 - 6.0 * t) * (m->tau[k] - m->tau[k + 1]) / dI +
		    (3.0 * t2 - 4.0 * t + 1.0) * m->slope[k] + (3.0 * t2 - 2.0 * t) * m->slope[k + 1];
	return h00 * m->tau[k] + h10 * dI * m->slope[k] + h01 * m->tau[k + 1] +
	    h11 * dI * m->slope[k + 1];
}

double
mrlg_coil_map_current(const struct mrlg_coil_map *m, double tau)
{
	double lo, hi, x, xn, f, df, step;
	int a = 0, b = MRLG_COIL_MAP_N - 1, c, i;

	if (!(tau > m->tau[0]))
		return 0.0;
	if (!(tau < m->tau[b]))
		return m->I_top;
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
