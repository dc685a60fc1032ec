/* control.c - the plateau law, the coil and driver, the fluid's lag, and the
 * ideal bound the plateau is measured against (mrlg-model(7), CONTROL). */
#include <config.h>

#include <math.h>
#include <string.h>

#include "control.h"

static const char *const strategy_names[MRLG_CONTROL_NSTRATEGIES] = {
	[MRLG_CONTROL_CONSTANT] = "constant",
	[MRLG_CONTROL_PLATEAU] = "plateau",
	[MRLG_CONTROL_PASSIVE] = "passive",
};

int
mrlg_control_strategy_parse(const char *name)
{
	int k;

	for (k = 0; k < MRLG_CONTROL_NSTRATEGIES; k++)
		if (strcmp(name, strategy_names[k]) == 0)
			return k;
	return -1;
}

const char *
mrlg_control_strategy_name(int k)
{
	return k >= 0 && k < MRLG_CONTROL_NSTRATEGIES ? strategy_names[k] : "?";
}

int
mrlg_control_driver_parse(const char *name)
{
	if (strcmp(name, "current") == 0)
		return MRLG_DRIVER_CURRENT;
	if (strcmp(name, "voltage") == 0)
		return MRLG_DRIVER_VOLTAGE;
	return -1;
}

void
mrlg_control_setup(struct mrlg_control *c, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double stroke_use)
{
	struct mrlg_strut_prep p;

	mrlg_strut_prepare(st, 0.0, &p);
	c->mp = ip->mp;
	c->W = ip->mp * ip->g - ip->lift;
	c->s_target = stroke_use * mrlg_strut_stroke_limit(st);
	c->Pa0 = st->Pa0;
	c->va0 = st->va0;
	c->a2o = st->a2o;
	c->a2i = st->a2i;
	c->gas_m = st->m;
	c->ka = p.ka;
	c->ki = p.ki;
	c->h_2la = st->valve.la > 0.0 ? st->valve.h / (2.0 * st->valve.la) : 0.0;
}

/* The stroke at which the gas alone pushes with force F, m (0 below the
 * preload): Pa0 a2o (va0 / (va0 - a2o s))^m = F, the fluid incompressible. */
static double
gas_stroke(double Pa0, double va0, double a2o, double m, double F, double *dsdF)
{
	double pre = Pa0 * a2o, x;

	if (!(F > pre)) {
		if (dsdF != NULL)
			*dsdF = 0.0;
		return 0.0;
	}
	x = pow(pre / F, 1.0 / m);
	if (dsdF != NULL)
		*dsdF = va0 / a2o * x / (m * F);
	return va0 / a2o * (1.0 - x);
}

double
mrlg_control_level(const struct mrlg_control *c, double s, double sdot)
{
	double ke = 0.5 * c->mp * sdot * sdot, room = c->s_target - s, F, lo, hi, phi, d, se, Fn;
	int i;

	if (!(room > 0.0))
		return HUGE_VAL;
	F = c->W + ke / room;
	if (gas_stroke(c->Pa0, c->va0, c->a2o, c->gas_m, F, NULL) >= c->s_target)
		return F;
	/* The gas reaches F before the target: solve (F - W)(se(F) - s) = ke
	 * with se the gas stroke, increasing in F; safeguarded Newton. */
	lo = F;
	hi = 2.0 * F;
	while (hi < 1e12 && (hi - c->W) * (gas_stroke(c->Pa0, c->va0, c->a2o, c->gas_m, hi,
	    NULL) - s) < ke)
		hi *= 2.0;
	F = hi;
	for (i = 0; i < 60; i++) {
		se = gas_stroke(c->Pa0, c->va0, c->a2o, c->gas_m, F, &d);
		phi = (F - c->W) * (se - s) - ke;
		if (phi < 0.0)
			lo = F;
		else
			hi = F;
		d = (se - s) + (F - c->W) * d;
		Fn = d > 0.0 ? F - phi / d : 0.5 * (lo + hi);
		if (!(Fn > lo && Fn < hi))
			Fn = 0.5 * (lo + hi);
		if (fabs(Fn - F) <= 1e-10 * F)
			return Fn;
		F = Fn;
	}
	return F;
}

double
mrlg_control_law(const struct mrlg_control *c, double s, double sdot, double sddot)
{
	double F, va, P1, q, x, kq, r, zeta;

	if (!(sdot > 0.0))
		return 0.0;	/* rebound and rest: zero field */
	/* While the stroke rate rises the tyre is still handing the drop
	 * mass's motion over to the strut: the drop mass moves at about
	 * sdot + T sddot, T the time constant of that hand-over. */
	if (sddot > 0.0)
		sdot += MRLG_CONTROL_HANDOVER * sddot;
	F = mrlg_control_level(c, s, sdot);
	va = c->va0 - c->a2o * s;
	if (!isfinite(F) || !(va > 0.0))
		return HUGE_VAL;	/* at or past the target stroke */
	/* Fs = P1 a2o + dP a2i with P1 on the polytropic of an incompressible
	 * transfer, so the valve must drop x over its active length at the
	 * flow Q = a2i ds/dt. */
	P1 = c->Pa0 * pow(c->va0 / va, c->gas_m);
	q = c->a2i * sdot;
	x = (F - P1 * c->a2o) / c->a2i - c->ki * q;
	kq = c->ka * q;
	if (!(x > kq))
		return 0.0;	/* viscous losses alone exceed the level */
	/* Buckingham, ka Q = x (1 - 3ζ/2 + ζ³/2) with ζ = y / x, is the cubic
	 * ζ³ - 3ζ + 2 (1 - r) = 0, r = ka Q / x; its root in [0, 1): */
	r = kq / x;
	zeta = 2.0 * cos((acos(r - 1.0) - 2.0 * M_PI) / 3.0);
	return mrlg_coil_map_current(c->map, zeta * x * c->h_2la);
}

void
mrlg_control_init(const struct mrlg_control *c, double x[MRLG_CTL_NX])
{
	(void)c;
	memset(x, 0, MRLG_CTL_NX * sizeof x[0]);
}

static double
clamp(double v, double lo, double hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

/* The command after the driver's limit and the delay; *u the law's. */
static double
command(const struct mrlg_control *c, const double x[], double s, double sdot, double *u)
{
	double a = (sdot - x[MRLG_CTL_DIFF]) / MRLG_CONTROL_DIFF_TIME;

	*u = clamp(mrlg_control_law(c, s, sdot, a), 0.0, c->I_max);
	if (c->delay > 0.0)
		return clamp(2.0 * x[MRLG_CTL_DELAY] - *u, 0.0, c->I_max);
	return *u;
}

double
mrlg_control_tau(const struct mrlg_control *c, const double x[MRLG_CTL_NX],
    double s, double sdot, double *I)
{
	double u;

	*I = c->L > 0.0 ? x[MRLG_CTL_I] : command(c, x, s, sdot, &u);
	if (c->t_fluid > 0.0)
		return x[MRLG_CTL_TAU];
	return mrlg_coil_map_tau(c->map, *I, NULL);
}

/* d icmd / dt of an ideal coil, by a central difference of the command
 * along the motion: (s, ds/dt) moved by (ds/dt, d²s/dt²) and the law's
 * states by their rates dx.  The command is a function of these only, so
 * this is its rate to O(LAW_DT²) (across a switch of the law, the mean). */
#define LAW_DT 1e-7	/* s */

static double
command_rate(const struct mrlg_control *c, const double x[], double s, double sdot,
    double sddot, const double dx[])
{
	double xp[MRLG_CTL_NX], xm[MRLG_CTL_NX], u;
	int k;

	for (k = 0; k < MRLG_CTL_NX; k++) {
		xp[k] = x[k] + LAW_DT * dx[k];
		xm[k] = x[k] - LAW_DT * dx[k];
	}
	return (command(c, xp, s + LAW_DT * sdot, sdot + LAW_DT * sddot, &u) -
	    command(c, xm, s - LAW_DT * sdot, sdot - LAW_DT * sddot, &u)) / (2.0 * LAW_DT);
}

void
mrlg_control_rates(const struct mrlg_control *c, const double x[MRLG_CTL_NX],
    double s, double sdot, double sddot, double dx[MRLG_CTL_NX], double *taudot, double *v)
{
	double u, icmd, i, e, vu, Vs = c->V_supply, tss, slope;

	icmd = command(c, x, s, sdot, &u);
	dx[MRLG_CTL_DELAY] = c->delay > 0.0 ? 2.0 * (u - x[MRLG_CTL_DELAY]) / c->delay : 0.0;
	dx[MRLG_CTL_DIFF] = (sdot - x[MRLG_CTL_DIFF]) / MRLG_CONTROL_DIFF_TIME;
	if (c->L > 0.0) {
		i = x[MRLG_CTL_I];
		if (c->driver == MRLG_DRIVER_VOLTAGE) {
			*v = clamp(c->R * icmd, 0.0, Vs);
			dx[MRLG_CTL_INT] = 0.0;
		} else {
			e = icmd - i;
			vu = c->w_loop * (c->L * e + c->R * x[MRLG_CTL_INT]);
			*v = clamp(vu, -Vs, Vs);
			/* Anti-windup: integrate only while the output is not
			 * saturated, or when the error pulls it back. */
			dx[MRLG_CTL_INT] = (*v == vu || (vu > Vs && e < 0.0) ||
			    (vu < -Vs && e > 0.0)) ? e : 0.0;
		}
		dx[MRLG_CTL_I] = (*v - c->R * i) / c->L;
	} else {
		i = icmd;
		*v = c->R * i;
		dx[MRLG_CTL_I] = 0.0;
		dx[MRLG_CTL_INT] = 0.0;
	}
	tss = mrlg_coil_map_tau(c->map, i, &slope);
	if (c->t_fluid > 0.0) {
		dx[MRLG_CTL_TAU] = (tss - x[MRLG_CTL_TAU]) / c->t_fluid;
		*taudot = dx[MRLG_CTL_TAU];
	} else {
		dx[MRLG_CTL_TAU] = 0.0;
		*taudot = slope * (c->L > 0.0 ? dx[MRLG_CTL_I] :
		    command_rate(c, x, s, sdot, sddot, dx));
	}
}

/* F se + tyre energy - energy to absorb, at a plateau of F (see below). */
static double
bound_residual(const struct mrlg_strut *st, const struct mrlg_impact_params *ip,
    double s_max, double F, double *se)
{
	double W = ip->mp * ip->g - ip->lift, Ft = F + ip->mw * ip->g, zw, Ein, Eout;

	*se = fmin(s_max, gas_stroke(st->Pa0, st->va0, st->a2o, st->m, F, NULL));
	zw = pow(Ft / ip->c, 1.0 / ip->r);
	Ein = 0.5 * (ip->mp + ip->mw) * ip->vsink * ip->vsink + W * (*se + zw) +
	    ip->mw * ip->g * zw;
	Eout = F * *se + Ft * zw / (ip->r + 1.0);
	return Eout - Ein;
}

double
mrlg_control_bound(const struct mrlg_strut *st, const struct mrlg_impact_params *ip,
    double stroke_use, double *stroke)
{
	double s_max = stroke_use * mrlg_strut_stroke_limit(st), W = ip->mp * ip->g - ip->lift;
	double lo = fmax(W, st->Pa0 * st->a2o), hi = 2.0 * lo + 1.0, mid = lo, se = 0.0;
	int i;

	/* The residual increases with F above W: more force, more stroke
	 * before the gas takes over, and a tyre deflected further at a force
	 * above the weight less lift. */
	while (hi < 1e15 && bound_residual(st, ip, s_max, hi, &se) < 0.0) {
		lo = hi;
		hi *= 2.0;
	}
	for (i = 0; i < 200 && hi - lo > 1e-12 * hi; i++) {
		mid = 0.5 * (lo + hi);
		if (bound_residual(st, ip, s_max, mid, &se) < 0.0)
			lo = mid;
		else
			hi = mid;
	}
	mid = 0.5 * (lo + hi);
	bound_residual(st, ip, s_max, mid, &se);
	if (stroke != NULL)
		*stroke = se;
	return mid;
}
