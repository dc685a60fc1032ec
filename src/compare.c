/* compare.c - peak, timing, RMS and correlation of a simulated curve
 * against a measured one at the same instants. */
#include <config.h>

#include <math.h>

#include "compare.h"
#include "error.h"

/* The time of the extreme of y in direction sign near row i: the vertex
 * of the parabola through rows i-1, i, i+1 (row i at either end). */
static double
peak_time(const double *t, const double *y, size_t n, size_t i, int sign)
{
	double t0, t1, t2, y0, y1, y2, d1, d2, a, b, tv;

	if (i == 0 || i + 1 >= n)
		return t[i];
	t0 = t[i - 1], t1 = t[i], t2 = t[i + 1];
	y0 = sign * y[i - 1], y1 = sign * y[i], y2 = sign * y[i + 1];
	/* Newton's divided differences: y = y0 + d1 (t - t0) + a (t - t0)(t - t1). */
	d1 = (y1 - y0) / (t1 - t0);
	d2 = (y2 - y1) / (t2 - t1);
	a = (d2 - d1) / (t2 - t0);
	if (!(a < 0.0))
		return t1;
	b = d1 - a * (t0 + t1);
	tv = -b / (2.0 * a);
	return fmin(fmax(tv, t0), t2);
}

/* The row of the extreme of y in direction sign. */
static size_t
peak_row(const double *y, size_t n, int sign)
{
	size_t i, best = 0;

	for (i = 1; i < n; i++)
		if (sign * y[i] > sign * y[best])
			best = i;
	return best;
}

/* Time averages over rows [0, n) by the trapezoidal rule: the mean square
 * of y - x and, about the means mx and my, the (co)variances of x and y. */
struct moments {
	double T, e2, x, y, xx, yy, xy;
};

static void
moments(const double *t, const double *x, const double *y, size_t n, double mx, double my,
    struct moments *m)
{
	size_t i, j;
	double w, e, dx, dy;

	*m = (struct moments){ 0 };
	for (i = 0; i + 1 < n; i++) {
		w = 0.5 * (t[i + 1] - t[i]);
		m->T += 2.0 * w;
		for (j = i; j <= i + 1; j++) {
			e = y[j] - x[j];
			dx = x[j] - mx;
			dy = y[j] - my;
			m->e2 += w * e * e;
			m->x += w * x[j];
			m->y += w * y[j];
			m->xx += w * dx * dx;
			m->yy += w * dy * dy;
			m->xy += w * dx * dy;
		}
	}
}

static double
range(const double *y, size_t n)
{
	double lo = y[0], hi = y[0];
	size_t i;

	for (i = 1; i < n; i++) {
		lo = fmin(lo, y[i]);
		hi = fmax(hi, y[i]);
	}
	return hi - lo;
}

int
mrlg_compare_curves(const double *t, const double *meas, const double *sim, size_t n,
    double t_comp, struct mrlg_compare *c, char **cause)
{
	struct moments all, comp;
	double r_all, r_comp, vx, vy;
	size_t i, im, is;

	*c = (struct mrlg_compare){ 0 };
	if (n < 3)
		return mrlg_error(cause, "%zu instants to compare, at least 3 needed", n);
	if ((r_all = range(meas, n)) <= 0.0)
		return mrlg_error(cause, "the measured curve is constant");
	c->n = n;
	for (i = 0; i < n && t[i] <= t_comp; i++)
		;
	c->n_comp = i < 3 ? (n < 3 ? n : 3) : i;
	im = peak_row(meas, n, +1);
	is = peak_row(meas, n, -1);
	c->sign = meas[im] - meas[0] >= meas[0] - meas[is] ? +1 : -1;
	im = peak_row(meas, n, c->sign);
	is = peak_row(sim, n, c->sign);
	c->peak_meas = meas[im];
	c->peak_sim = sim[is];
	c->peak_error = c->peak_sim - c->peak_meas;
	c->peak_error_pct = c->peak_meas != 0.0 ? 100.0 * c->peak_error / fabs(c->peak_meas) : 0.0;
	c->t_peak_meas = peak_time(t, meas, n, im, c->sign);
	c->t_peak_sim = peak_time(t, sim, n, is, c->sign);
	c->t_peak_error = c->t_peak_sim - c->t_peak_meas;
	/* Twice: the means first, then the variances about them (no cancellation). */
	moments(t, meas, sim, n, 0.0, 0.0, &all);
	moments(t, meas, sim, n, all.x / all.T, all.y / all.T, &all);
	moments(t, meas, sim, c->n_comp, 0.0, 0.0, &comp);
	c->rms = sqrt(all.e2 / all.T);
	c->nrmse = c->rms / r_all;
	c->rms_comp = sqrt(comp.e2 / comp.T);
	r_comp = range(meas, c->n_comp);
	c->nrmse_comp = r_comp > 0.0 ? c->rms_comp / r_comp : c->nrmse;
	vx = all.xx / all.T;
	vy = all.yy / all.T;
	c->corr = vx > 0.0 && vy > 0.0 ? all.xy / all.T / sqrt(vx * vy) : 0.0;
	return 0;
}

double
mrlg_compare_work(const double *f, const double *s, size_t n)
{
	double w = 0.0;
	size_t i;

	for (i = 0; i + 1 < n; i++)
		w += 0.5 * (f[i] + f[i + 1]) * (s[i + 1] - s[i]);
	return w;
}
