/* valve.c - Buckingham (Bingham plastic) slot flow in both directions.
 *
 * Over the active length, with yield pressure y = 2 τy la / h and the
 * pressure drop x over that length (x > y), Buckingham's equation reads
 *	ka Q = x (1 - 3/2 ζ + 1/2 ζ³),	ζ = y / x,	ka = 12 μ la / (b h³),
 * which factors as ka Q = u² (u + 3y/2) / (u + y)² with u = x - y.  Working in
 * u, the excess over the yield pressure, keeps full precision right at the
 * yield point.  The inactive length adds ki Q, ki = 12 μ li / (b h³). */
#include <config.h>

#include <math.h>

#include "valve.h"

/* Newton steps on a convex increasing function converge from above in a
 * handful of iterations; the cap only guards against a pathological input. */
#define MRLG_VALVE_MAX_ITER 60

static double bingham_dp(const struct mrlg_valve *v, double q, double tau_y);

static double
slot_resistance(const struct mrlg_valve *v, double length)
{
	return 12.0 * v->mu * length / (v->b * v->h * v->h * v->h);
}

/* ka Q as a function of the excess u over the yield pressure y. */
static double
plug_flow(double u, double y)
{
	double s = u + y;

	return u * u * (u + 1.5 * y) / (s * s);
}

static double
plug_flow_slope(double u, double y)
{
	double s = u + y;

	return u * (u * u + 3.0 * u * y + 3.0 * y * y) / (s * s * s);
}

double
mrlg_valve_yield_dp(const struct mrlg_valve *v, double tau_y)
{
	return 2.0 * tau_y * v->la / v->h;
}

double
mrlg_valve_minor(const struct mrlg_valve *v)
{
	double a = v->b * v->h;

	return v->K > 0.0 ? 0.5 * v->rho * v->K / (a * a) : 0.0;
}

double
mrlg_valve_dp(const struct mrlg_valve *v, double q, double tau_y)
{
	if (v->K > 0.0)
		return bingham_dp(v, q, tau_y) + mrlg_valve_minor(v) * q * fabs(q);
	return bingham_dp(v, q, tau_y);
}

/* The drop without minor losses. */
static double
bingham_dp(const struct mrlg_valve *v, double q, double tau_y)
{
	double ka = slot_resistance(v, v->la), ki = slot_resistance(v, v->li);
	double y = mrlg_valve_yield_dp(v, fabs(tau_y)), aq = fabs(q);
	double target = ka * aq, u, step;
	int i;

	if (aq == 0.0)
		return 0.0;
	if (y == 0.0)
		return copysign((ka + ki) * aq, q);
	/* Both q and sqrt(2 q y / 3) are lower bounds of the root; one
	 * Newton step from a lower bound of a convex function lands above it,
	 * and from there the iteration decreases monotonically. */
	u = fmax(target, sqrt(2.0 * target * y / 3.0));
	for (i = 0; i < MRLG_VALVE_MAX_ITER; i++) {
		step = (plug_flow(u, y) - target) / plug_flow_slope(u, y);
		u -= step;
		if (fabs(step) <= 1e-15 * u)
			break;
	}
	return copysign(y + u + ki * aq, q);
}

/* Q with minor losses km Q²: solve u + ki Q(u) + km Q(u)² = e, Q(u) =
 * plug_flow(u, y) / ka, convex and increasing in u, by Newton from u = e
 * (above the root). */
static double
minor_q(const struct mrlg_valve *v, double dp, double tau_y)
{
	double ka = slot_resistance(v, v->la), ki = slot_resistance(v, v->li);
	double km = mrlg_valve_minor(v), y = mrlg_valve_yield_dp(v, fabs(tau_y));
	double e = fabs(dp) - y, k = ka + ki, u, q, dq, g, step;
	int i;

	if (e <= 0.0)
		return 0.0;
	if (y == 0.0)	/* k Q + km Q² = |dp|, the root without cancellation */
		return copysign(2.0 * fabs(dp) / (k + sqrt(k * k + 4.0 * km * fabs(dp))), dp);
	u = e;
	for (i = 0; i < MRLG_VALVE_MAX_ITER; i++) {
		q = plug_flow(u, y) / ka;
		dq = plug_flow_slope(u, y) / ka;
		g = u + ki * q + km * q * q - e;
		step = g / (1.0 + (ki + 2.0 * km * q) * dq);
		u -= step;
		if (fabs(step) <= 1e-15 * u)
			break;
	}
	return copysign(plug_flow(u, y) / ka, dp);
}

double
mrlg_valve_q(const struct mrlg_valve *v, double dp, double tau_y)
{
	double ka = slot_resistance(v, v->la), ki = slot_resistance(v, v->li);
	double y = mrlg_valve_yield_dp(v, fabs(tau_y));
	double e = fabs(dp) - y, r = ki / ka, u, g, step;
	int i;

	if (v->K > 0.0)
		return minor_q(v, dp, tau_y);
	if (e <= 0.0)
		return 0.0;
	if (y == 0.0)
		return copysign(fabs(dp) / (ka + ki), dp);
	/* Solve u + r plug_flow(u) = e.  The left side is convex and
	 * increasing with slope >= 1, so both e and the root of its linear
	 * asymptote bound the root from above and Newton descends onto it. */
	u = fmin(e, (e + 0.5 * r * y) / (1.0 + r));
	for (i = 0; i < MRLG_VALVE_MAX_ITER; i++) {
		g = u + r * plug_flow(u, y) - e;
		step = g / (1.0 + r * plug_flow_slope(u, y));
		u -= step;
		if (fabs(step) <= 1e-15 * u)
			break;
	}
	return copysign(plug_flow(u, y) / ka, dp);
}

double
mrlg_valve_control_ratio(const struct mrlg_valve *v, double q, double tau_y_max)
{
	return mrlg_valve_dp(v, q, tau_y_max) / mrlg_valve_dp(v, q, 0.0);
}

double
mrlg_valve_reynolds(const struct mrlg_valve *v, double q, double rho)
{
	return rho * fabs(q) / (v->mu * v->b);
}
