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
	c->v_contact = ip->vsink;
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
	c->mwg = ip->mw * ip->g;
	c->tyre_c = ip->c;
	c->tyre_r = ip->r;
	c->F_top = c->va0 - c->a2o * c->s_target > 0.0 ? c->Pa0 * c->a2o *
	    pow(c->va0 / (c->va0 - c->a2o * c->s_target), c->gas_m) : HUGE_VAL;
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

/* The tyre's deflection at force Ft (m) and the energy it then stores (J). */
static double
tyre_deflection(const struct mrlg_control *c, double Ft, double *E)
{
	double z = Ft > 0.0 ? pow(Ft / c->tyre_c, 1.0 / c->tyre_r) : 0.0;

	if (E != NULL)
		*E = Ft * z / (c->tyre_r + 1.0);
	return z;
}

/* φ(F) = (F - W)(se - s) - (W + mw g) zw(F) + Et(F) - K and its slope:
 * the energy books of a plateau at F from stroke s (see mrlg_control_level). */
static double
level_residual(const struct mrlg_control *c, double s, double K, double F, double *dphi)
{
	double dse, se = gas_stroke(c->Pa0, c->va0, c->a2o, c->gas_m, F, &dse), Ft = F + c->mwg;
	double Et, zw = tyre_deflection(c, Ft, &Et);

	if (se >= c->s_target) {
		se = c->s_target;
		dse = 0.0;
	}
	*dphi = (se - s) + (F - c->W) * dse + zw * (F - c->W) / (c->tyre_r * Ft);
	return (F - c->W) * (se - s) - (c->W + c->mwg) * zw + Et - K;
}

/* The level from a guess F near it (the last sample's): Newton to 1e-13, or
 * the bracketed solve where that does not converge at once. */
static double
level_near(const struct mrlg_control *c, double s, double K, double F)
{
	double phi, d, Fn;
	int i;

	if (!(c->s_target - s > 0.0))
		return HUGE_VAL;
	for (i = 0; i < 6 && F > c->W; i++) {
		phi = level_residual(c, s, K, F, &d);
		if (!(d > 0.0))
			break;
		Fn = F - phi / d;
		/* Quadratic convergence: the next step would be below 1e-13 F. */
		if (fabs(Fn - F) <= 1e-7 * F)
			return Fn;
		F = Fn;
	}
	return mrlg_control_level(c, s, K);
}

double
mrlg_control_level(const struct mrlg_control *c, double s, double K)
{
	double lo = fmax(c->W, 0.0), hi, F, Fn, phi, d;
	int i;

	if (!(c->s_target - s > 0.0))
		return HUGE_VAL;
	/* φ increases with F above W (its slope above is positive there):
	 * bracket, then safeguarded Newton.  A lift above the weight (W < 0)
	 * brackets from 0, where φ = W s - K <= 0 (no gas stroke below the
	 * preload, no tyre). */
	hi = 2.0 * lo + 1.0;
	while (hi < 1e12 && level_residual(c, s, K, hi, &d) < 0.0) {
		lo = hi;
		hi *= 2.0;
	}
	F = 0.5 * (lo + hi);
	for (i = 0; i < 100; i++) {
		phi = level_residual(c, s, K, F, &d);
		if (phi < 0.0)
			lo = F;
		else
			hi = F;
		Fn = d > 0.0 ? F - phi / d : 0.5 * (lo + hi);
		if (!(Fn > lo && Fn < hi))
			Fn = 0.5 * (lo + hi);
		if (fabs(Fn - F) <= 1e-13 * F || hi - lo <= 1e-13 * hi)
			return Fn;
		F = Fn;
	}
	return F;
}

/* mrlg_control_energy with the tyre at deflection zw, storing Et. */
static double
energy_at(const struct mrlg_control *c, double v, double zw, double Et)
{
	return 0.5 * c->mp * v * v - (c->W + c->mwg) * zw + Et;
}

double
mrlg_control_energy(const struct mrlg_control *c, double v, double Fs)
{
	double Et, zw = tyre_deflection(c, Fs + c->mwg, &Et);

	return energy_at(c, v, zw, Et);
}

/* The gas pressure at stroke s on the polytropic of an incompressible
 * transfer, Pa (HUGE_VAL at or past the gas volume). */
static double
gas_pressure(const struct mrlg_control *c, double s)
{
	double va = c->va0 - c->a2o * s;

	return va > 0.0 ? c->Pa0 * pow(c->va0 / va, c->gas_m) : HUGE_VAL;
}

/* The law is continuously differentiable in its inputs (s, the filtered
 * ds/dt, the held level) and so are the driver's limits: where they would
 * switch or saturate they turn a corner of width d instead.  A switch or a
 * sharp corner inside the closed loop makes the step-size control chatter
 * at it (the old law's anti-windup switch, its one-sided extrapolation and
 * its clamps did), and the answer then hinged on the last bit of the input:
 * 590 um and 0.59 mm gave efficiencies 1e-6 apart.  With corners of 10 % of
 * the top yield pressure and current and 20 % of the supply voltage, runs
 * from inputs one bit apart agree to 1e-11 (tests/test-control.c). */
#define CORNER_YIELD	0.1	/* of the top yield pressure */
#define CORNER_CURRENT	0.1	/* of the top current */
#define CORNER_VOLTAGE	0.2	/* of the supply voltage */

/* The positive part of v, rounded over [-d, d] by a parabola (C1). */
static double
round_pos(double v, double d)
{
	if (v <= -d)
		return 0.0;
	if (v >= d)
		return v;
	return (v + d) * (v + d) / (4.0 * d);
}

/* The most current the law can use, A: the driver's limit or the top of
 * the coil's table (the yield stress is flat above it). */
static double
current_top(const struct mrlg_control *c)
{
	return fmin(c->I_max, c->map->I_top);
}

/* The yield stress that makes the strut push with force F at stroke s and
 * rate sdot >= 0, Pa: Fs = P1 a2o + dP a2i, so the valve must drop x over
 * its active length at the flow Q = a2i ds/dt. */
static double
hold_tau(const struct mrlg_control *c, double F, double s, double sdot)
{
	double P1 = gas_pressure(c, s), q = c->a2i * sdot, x, kq, r, zeta, d;

	if (!isfinite(P1))
		return HUGE_VAL;
	/* Where the viscous losses alone exceed the level (x <= kq) no field
	 * is needed; the corner is rounded. */
	d = CORNER_YIELD * mrlg_coil_map_tau(c->map, c->map->I_top, NULL) / c->h_2la;
	kq = c->ka * q;
	x = kq + round_pos((F - P1 * c->a2o) / c->a2i - c->ki * q - kq, d);
	if (!(x > 0.0))
		return 0.0;
	/* Buckingham, ka Q = x (1 - 3ζ/2 + ζ³/2) with ζ = y / x, is the cubic
	 * ζ³ - 3ζ + 2 (1 - r) = 0, r = ka Q / x; its root in [0, 1] (1 at rest:
	 * the plug holds until the force reaches F): */
	r = kq / x;
	zeta = 2.0 * cos((acos(r - 1.0) - 2.0 * M_PI) / 3.0);
	return zeta * x * c->h_2la;
}

double
mrlg_control_law(const struct mrlg_control *c, double s, double sdot, double F)
{
	double t = 1.0 + sdot / MRLG_CONTROL_V_FADE, fade;

	if (!(t > 0.0))
		return 0.0;	/* rebound: zero field */
	t = fmin(t, 1.0);
	fade = t * t * (3.0 - 2.0 * t);	/* C1 from 0 to 1 */
	return fade * mrlg_coil_map_current(c->map, hold_tau(c, F, s, fmax(sdot, 0.0)));
}

/* The observer over one sample period with its inputs held: the drop
 * mass's acceleration a and, when closed (off the top stop), its measured
 * travel y.  Exact for the held inputs: the deviation from the observer's
 * rest (travel y + a/ω², speed 2ζa/ω) decays as exp(A T), A its matrix
 * [-2ζω 1; -ω² 0] with eigenvalues -ζω ± iωd (an explicit Euler step of
 * the 20 Hz observer at 5 kHz took 0.4 % off the ideal coil's efficiency). */
static void
observe(struct mrlg_control_held *hd, double y, double a, int closed)
{
	const double T = MRLG_CONTROL_SAMPLE_TIME, w = MRLG_CONTROL_OBSERVER_W;
	const double z = MRLG_CONTROL_OBSERVER_ZETA, wd = w * sqrt(1.0 - z * z);
	double ex, cs, sn, p0, v0;

	if (!closed) {
		hd->pos += T * (hd->speed + 0.5 * a * T);
		hd->speed += a * T;
		return;
	}
	ex = exp(-z * w * T);
	cs = cos(wd * T);
	sn = sin(wd * T) / wd;
	p0 = hd->pos - y - a / (w * w);
	v0 = hd->speed - 2.0 * z * a / w;
	/* exp(A T) = e^(-ζωT) (cos(ωd T) I + sin(ωd T) / ωd (A + ζω I)) */
	hd->pos = y + a / (w * w) + ex * ((cs - sn * z * w) * p0 + sn * v0);
	hd->speed = 2.0 * z * a / w + ex * (-sn * w * w * p0 + (cs + sn * z * w) * v0);
}

/* Whether a field helps at level F, from stroke s with the energy K of the
 * books: from 0 (no) to 1 (yes).  The tyre brought to Ft = F + mw g leaves
 * the drop mass ½ mp v² = K + (W + mw g) zw - Et (mrlg_control_level), and
 * v is the stroke rate the strut then takes up; at zero field the valve
 * pushes there with Fv = P1 a2o + (ka + ki) a2i² v, the least the strut
 * can.  Below Fv the plateau is out of the valve's reach: a field would only
 * lock the strut while the tyre loads, and the tyre would throw the wheel
 * back into a faster stroke than zero field gives (mrlg-model(7)).  C1 from
 * 0 to 1 over a margin of CORNER_YIELD of the top yield pressure. */
static double
reach(const struct mrlg_control *c, double s, double K, double F)
{
	double P1 = gas_pressure(c, s), Et, zw, e, d, m;

	if (!isfinite(P1) || !isfinite(F))
		return 1.0;
	zw = tyre_deflection(c, F + c->mwg, &Et);
	e = K + (c->W + c->mwg) * zw - Et;
	d = CORNER_YIELD * mrlg_coil_map_tau(c->map, c->map->I_top, NULL) / c->h_2la;
	m = (F - P1 * c->a2o) / c->a2i - (c->ki + c->ka) * c->a2i *
	    (e > 0.0 ? sqrt(2.0 * e / c->mp) : 0.0);
	if (m <= 0.0)
		return 0.0;
	if (m >= d)
		return 1.0;
	m /= d;
	return m * m * (3.0 - 2.0 * m);
}

/* The factor on a first-order lag's error over one sample period, for a
 * time constant T: the lag exact under a held input. */
static double
lag_gain(double T)
{
	return -expm1(-MRLG_CONTROL_SAMPLE_TIME / T);
}

void
mrlg_control_sample(const struct mrlg_control *c, struct mrlg_control_held *hd,
    double s, double sdot, double Fs)
{
	double Et, zw = tyre_deflection(c, Fs + c->mwg, &Et), K, want, top, ahead_s, ahead_rate;

	hd->rate += lag_gain(MRLG_CONTROL_RATE_TIME) * (sdot - hd->rate);
	/* The drop mass's travel and speed, observed: its own dynamics under
	 * the measured strut force, corrected by its travel as measured, the
	 * stroke plus the tyre's deflection at the strut force (only off the
	 * top stop: topped out the chamber pressures do not see the tyre). */
	observe(hd, s + zw, (c->W - Fs) / c->mp, s > 0.0);
	/* Past the target stroke the level is unbounded: it is held to the
	 * gas force there (the law then asks for the most the valve gives). */
	/* Newton from the last sample's root, which moves little in a sample
	 * (from the held level, 3 ms behind, it took a residual more). */
	K = energy_at(c, hd->speed, zw, Et);
	want = fmin(level_near(c, s, K, hd->want), c->F_top);
	hd->want = want;
	/* Once within reach it stays so: the test matters while the tyre
	 * loads; once the strut strokes its rate is measured and the valve's
	 * inversion gives no field where the viscous drop alone is enough
	 * (tested at every sample instead: envelope mean 8.41 % against
	 * 8.34 %, the worst case 1e-6 apart, each sample ~370 instructions). */
	if (hd->reach < 1.0)
		hd->reach = fmax(hd->reach, reach(c, s, K, want));
	hd->level += lag_gain(MRLG_CONTROL_LEVEL_TIME) * (want - hd->level);
	/* The command is held for the period to come: the law's at the
	 * stroke and the filtered rate one period ahead, along the stroke
	 * rate and the filter's own slope (mrlg-model(7)).  The law's current
	 * is >= 0: only the top corner is needed. */
	ahead_s = s + MRLG_CONTROL_SAMPLE_TIME * sdot;
	ahead_rate = hd->rate + MRLG_CONTROL_SAMPLE_TIME / MRLG_CONTROL_RATE_TIME *
	    (sdot - hd->rate);
	top = current_top(c);
	hd->u = top - round_pos(top - hd->reach * mrlg_control_law(c, ahead_s, ahead_rate,
	    hd->level), CORNER_CURRENT * top);
}

void
mrlg_control_init(const struct mrlg_control *c, double x[MRLG_CTL_NX],
    struct mrlg_control_held *hd)
{
	double top = current_top(c), K;

	memset(x, 0, MRLG_CTL_NX * sizeof x[0]);
	memset(hd, 0, sizeof *hd);
	hd->speed = c->v_contact;
	hd->level = mrlg_control_level(c, 0.0, 0.0);
	hd->want = hd->level;
	K = energy_at(c, hd->speed, 0.0, 0.0);
	hd->reach = reach(c, 0.0, K, mrlg_control_level(c, 0.0, K));
	hd->u = top - round_pos(top - hd->reach * mrlg_control_law(c, 0.0, 0.0, hd->level),
	    CORNER_CURRENT * top);
}

/* v limited to [-hi, hi], the corners rounded over d (C1). */
static double
round_limit(double v, double hi, double d)
{
	return v >= 0.0 ? hi - round_pos(hi - v, d) : -hi + round_pos(hi + v, d);
}

/* The slope of round_pos at v. */
static double
round_pos_slope(double v, double d)
{
	if (v <= -d)
		return 0.0;
	return v >= d ? 1.0 : (v + d) / (2.0 * d);
}

/* The command after the delay and the driver's limit (the corners
 * rounded: clamped to [0, top]), and its slope in the delay's state, *dxd. */
static double
command(const struct mrlg_control *c, const struct mrlg_control_held *hd, const double x[],
    double *dxd)
{
	double top = current_top(c), d = CORNER_CURRENT * top, v;

	*dxd = 0.0;
	if (!(c->delay > 0.0))
		return hd->u;
	v = 2.0 * x[MRLG_CTL_DELAY] - hd->u;
	*dxd = 2.0 * round_pos_slope(v, d);
	v = round_pos(v, d);
	if (!isfinite(top))
		return v;
	*dxd *= round_pos_slope(top - v, d);
	return top - round_pos(top - v, d);
}

double
mrlg_control_tau(const struct mrlg_control *c, const struct mrlg_control_held *hd,
    const double x[MRLG_CTL_NX], double *I)
{
	double dxd;

	*I = c->L > 0.0 ? x[MRLG_CTL_I] : command(c, hd, x, &dxd);
	if (c->t_fluid > 0.0)
		return x[MRLG_CTL_TAU];
	return mrlg_coil_map_tau(c->map, *I, NULL);
}

void
mrlg_control_rates(const struct mrlg_control *c, const struct mrlg_control_held *hd,
    const double x[MRLG_CTL_NX], double dx[MRLG_CTL_NX], double *taudot, double *v)
{
	double icmd, i, e, vu, Vs = c->V_supply, d = CORNER_VOLTAGE * Vs, tss, slope, dxd;
	double ddel = 0.0;	/* the delay's rate */

	icmd = command(c, hd, x, &dxd);
	if (c->delay > 0.0) {
		ddel = 2.0 * (hd->u - x[MRLG_CTL_DELAY]) / c->delay;
		dx[MRLG_CTL_DELAY] = ddel;
	}
	if (c->L > 0.0) {
		i = x[MRLG_CTL_I];
		if (c->driver == MRLG_DRIVER_VOLTAGE) {
			*v = isfinite(Vs) ? Vs - round_pos(Vs - c->R * icmd, d) : c->R * icmd;
			dx[MRLG_CTL_INT] = 0.0;
		} else {
			e = icmd - i;
			vu = c->w_loop * (c->L * e + c->R * x[MRLG_CTL_INT]);
			*v = isfinite(Vs) ? round_limit(vu, Vs, d) : vu;
			/* Anti-windup by back-calculation: while the output
			 * saturates the integral is pulled back at the loop's
			 * rate (continuous, where stopping it would switch). */
			dx[MRLG_CTL_INT] = e - (vu - *v) / c->R;
		}
		dx[MRLG_CTL_I] = (*v - c->R * i) / c->L;
	} else {
		i = icmd;
		*v = c->R * i;
		dx[MRLG_CTL_I] = 0.0;
		dx[MRLG_CTL_INT] = 0.0;
	}
	tss = mrlg_coil_map_tau(c->map, i, c->t_fluid > 0.0 ? NULL : &slope);
	if (c->t_fluid > 0.0) {
		dx[MRLG_CTL_TAU] = (tss - x[MRLG_CTL_TAU]) / c->t_fluid;
		*taudot = dx[MRLG_CTL_TAU];
	} else {
		/* An ideal coil follows the held command: only the delay moves
		 * it between samples (the step at a sample is the driver's,
		 * impact-model.c). */
		dx[MRLG_CTL_TAU] = 0.0;
		*taudot = slope * (c->L > 0.0 ? dx[MRLG_CTL_I] : dxd * ddel);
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
