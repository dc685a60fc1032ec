/* impact.c - one landing impact: the rigid gear on its tyre (Eq. 4) until
 * break-out (Eq. 5), then the drop mass and wheel on the compressible MR
 * strut (Eqs. 1-3), integrated with GSL odeiv2; events are located on the
 * accepted steps, metrics gathered as the run goes.
 *
 * The state is y = (zp, dzp/dt, zw, dzw/dt, w, X, D, Ef, Vc, P1): the two
 * masses, the drop across the valve's active length (standing for P2), the
 * volume passed by the valve, two running integrals for the energy balance,
 * the valve dissipation D = ∫ Q dP dt and the fluid work
 * Ef = ∫ P2 (a2i ds/dt - Q) dt (= ∫ P2 v2 dP2/β dt by continuity; while
 * chamber 2 cavitates, P2 times the cavity's shrinkage), the volume Vc of
 * the cavity in chamber 2 (0 unless it cavitates, see strut.h), and the gas
 * pressure P1, carried with the polytropic law differentiated,
 * dP1/dt = m P1 (aann ds/dt + Q) / va, rather than evaluated as
 * Pa0 (va0 / va)^m: that saves an exp and a log per RHS, and the energy
 * balance (gas work from the closed form) checks that P1 stays on the
 * polytropic.  While the gear is locked
 * (before break-out and after a top-out) zp = zw and both masses get the
 * same acceleration, so the two stay bit-for-bit equal and s is exactly 0;
 * the strut's inner state keeps evolving (it relaxes through the valve).
 *
 * The integrator.  The RHS is cheap (no equation to solve: the valve state is
 * w, see strut.h; one exp2/log2 pair, the tyre's) and the problem is mildly
 * stiff: the chamber-2 pressure relaxes through the valve with time constant
 * v2 (ka + ki) / β, 0.25 ms at rest and ~55 µs near full stroke, beside the
 * wheel ringing on the fluid spring at 270-560 Hz, in an impact of ~0.2 s.
 * Explicit steps are limited by stability more than accuracy (the error
 * that rejects a step is w's), so the stepper with the most stability per
 * stage wins.  Measured (make bench, worst case, rtol 1e-6, to the end of
 * the compression stroke): rkck 323 steps, 2025 RHS,
 * 0.11 ms; rkf45 2349 RHS, 0.13 ms; rk8pd 225 steps but 3342 RHS, 0.17 ms;
 * all within 1e-6 of the peak force at rtol 1e-12.  An implicit BDF needs a
 * Jacobian and was ~10x slower on a similar problem.  Hence rkck at 1e-6:
 * below 1e-5 the step count hardly depends on the tolerance, so the accuracy
 * is nearly free (halving it moves the peak force by ~1e-7).  The tolerance
 * is scaled per component (abs_scale) so 1e-6 means the same for metres,
 * pascals and cubic metres.  The step control is the engine's own, a
 * proportional-integral one (see PI_SAFETY), which cut the rejected steps
 * of the worst case from 95 to 38 and its RHS from 4032 to 3894 against
 * GSL's standard control (P1 already a state).
 *
 * The last RHS of a step is at its end, where the events and the sample row
 * look at the strut again; its strut and tyre are kept (strut_at) rather
 * than worked out a second and third time.
 *
 * Events.  After each accepted step the event functions are evaluated at its
 * end; a sign change (in the event's direction) is bracketed by the step, the
 * crossing is found on the cubic Hermite interpolant of the step with GSL's
 * Brent root solver, and then polished by Newton on the stepper's own
 * solution (one stepper step from the start of the step to the estimate)
 * until the correction is below 1e-13 s: the Hermite estimate alone was up
 * to 2e-8 s off.  The run restarts from the event with the stepper reset.
 *
 * The end of a run, re-locking at top-out and the failure diagnostics are
 * described in impact.h and mrlg-model(7). */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include "error.h"
#include "impact.h"

enum { Y_ZP, Y_VP, Y_ZW, Y_VW, Y_W, Y_X, Y_D, Y_EF, Y_VC, Y_P1, NY };

enum mode { LOCKED, FREE };

/* Events, each with the direction of crossing that fires it. */
enum event {
	EV_BREAK,	/* top-out stop reaction falls through 0: break-out */
	EV_TOP,		/* stroke returns to 0: top-out */
	EV_SMAX,	/* stroke rate falls through 0: end of compression stroke */
	EV_GROUND,	/* tyre deflection through 0: lift-off or touch-down */
	EV_APEX,	/* drop-mass velocity rises through 0: top of the rebound */
	EV_BOTTOM,	/* stroke reaches the usable stroke */
	EV_CAV,		/* P2 falls to the vapour pressure: chamber 2 cavitates */
	EV_FILL,	/* the cavity closes: chamber 2 is full again */
	NEV
};

/* Absolute scales for the error control, per component: a tolerance
 * rtol allows an error rtol (|y| + scale) in each.  The velocities are on
 * the scale V of the landing and the energies on 10 J V², with V the sink
 * velocity held to [V_MIN, 1] m/s (control_set): with a fixed 1 m/s, a
 * 0.1 m/s landing was integrated ten times more loosely than rtol says,
 * and its energy books drifted by 1.4e-4 of its impact energy in 1 s. */
static const double abs_scale[NY] = {
	1e-2,	/* zp, m */
	1.0,	/* dzp/dt, m/s (times V) */
	1e-2,	/* zw, m */
	1.0,	/* dzw/dt, m/s (times V) */
	1e6,	/* w, Pa */
	1e-5,	/* X, m³ */
	10.0,	/* D, J (times V²) */
	10.0,	/* Ef, J (times V²) */
	1e-5,	/* Vc, m³ */
	1e6,	/* P1, Pa */
};

#define V_MIN		0.1	/* lowest velocity scale of the error control, m/s */

#define MAX_EVENTS	1000	/* a run with more is chattering */
#define H_FIRST		1e-4	/* first trial step, s */

/* One accepted point of the solution with its derivative. */
struct point {
	double t;
	double y[NY];
	double f[NY];
};

struct mrlg_impact_ws {
	const gsl_odeiv2_step_type *type;
	gsl_odeiv2_step *step;
	gsl_root_fsolver *root;
	gsl_min_fminimizer *min;
	gsl_odeiv2_system sys;

	/* What the right-hand side reads. */
	const struct mrlg_strut *st;
	const struct mrlg_impact_params *ip;
	struct mrlg_strut_prep prep;	/* st at ip->tau_y */
	int mode;
	int cav;		/* non-zero while chamber 2 cavitates */
	double M;		/* mp + mw, kg */
	double imp, imw, iM;	/* 1/mp, 1/mw, 1/M, 1/kg */
	double s_lim;		/* usable stroke, m */
	double rtol;		/* relative tolerance */
	double tol[NY];		/* absolute tolerances, per component */
	unsigned long nrhs;

	/* The strut and tyre at the state the RHS last saw, in mode cmode,
	 * cavitating or not as ccav: the stepper's last evaluation is at the
	 * end of its step, where the events and the sample row look again. */
	int cvalid, cmode, ccav;
	double cy[NY];
	struct mrlg_strut_rates csr;
	double cFt;

	double yerr[NY];
	double ytmp[NY];
	double ftmp[NY];
};

/* What the root and minimum solvers see: one step and what to look at. */
struct step_fn {
	struct mrlg_impact_ws *ws;
	const struct point *a;
	const struct point *b;
	int what;		/* an event, or -1 for Fs, -2 for Q */
};

static double
tyre_force(const struct mrlg_impact_params *ip, double zw)
{
	/* exp2(r log2 zw) is pow's value to ~5e-15 and quicker than pow or
	 * exp(r log zw) (11 ns against 15 ns here; it is called in every RHS). */
	return zw > 0.0 ? ip->c * exp2(ip->r * log2(zw)) : 0.0;	/* Eq. 3 */
}

/* The strut and the tyre force at state y in the current mode. */
static int
strut_eval(struct mrlg_impact_ws *ws, const double y[], struct mrlg_strut_rates *sr,
    double *Ft)
{
	int rc;

	if (ws->mode == FREE)
		rc = mrlg_strut_rates(&ws->prep, y[Y_ZP] - y[Y_ZW], y[Y_VP] - y[Y_VW],
		    y[Y_W], y[Y_X], y[Y_P1], ws->cav, sr);
	else
		rc = mrlg_strut_rates(&ws->prep, 0.0, 0.0, y[Y_W], y[Y_X], y[Y_P1], ws->cav, sr);
	*Ft = tyre_force(ws->ip, y[Y_ZW]);
	return rc;
}

/* The same, from the cache when the RHS was last called at y. */
static int
strut_at(struct mrlg_impact_ws *ws, const double y[], struct mrlg_strut_rates *sr,
    double *Ft)
{
	if (ws->cvalid && ws->cmode == ws->mode && ws->ccav == ws->cav &&
	    memcmp(y, ws->cy, sizeof ws->cy) == 0) {
		*sr = ws->csr;
		*Ft = ws->cFt;
		return 0;
	}
	return strut_eval(ws, y, sr, Ft);
}

static int
rhs(double t, const double y[], double f[], void *arg)
{
	struct mrlg_impact_ws *ws = arg;
	const struct mrlg_impact_params *ip = ws->ip;
	struct mrlg_strut_rates sr;
	double Ft, a, sdot;

	(void)t;
	ws->nrhs++;
	if (strut_eval(ws, y, &sr, &Ft) != 0) {
		ws->cvalid = 0;
		return GSL_EDOM;
	}
	ws->cvalid = 1;
	ws->cmode = ws->mode;
	ws->ccav = ws->cav;
	memcpy(ws->cy, y, sizeof ws->cy);
	ws->csr = sr;
	ws->cFt = Ft;
	f[Y_ZP] = y[Y_VP];
	f[Y_ZW] = y[Y_VW];
	if (ws->mode == FREE) {
		f[Y_VP] = ip->g - (ip->lift + sr.Fs) * ws->imp;	/* Eq. 1 */
		f[Y_VW] = ip->g + (sr.Fs - Ft) * ws->imw;	/* Eq. 2 */
	} else {
		a = ip->g - (ip->lift + Ft) * ws->iM;		/* Eq. 4 */
		f[Y_VP] = a;
		f[Y_VW] = a;
	}
	f[Y_W] = sr.wdot;
	f[Y_X] = sr.Q;
	/* P2 (a2i ds/dt - Q): P2 v2 dP2/dt / β by continuity, -P2 dVc/dt
	 * while cavitating. */
	sdot = ws->mode == FREE ? y[Y_VP] - y[Y_VW] : 0.0;
	f[Y_D] = sr.Q * sr.dP + sr.Ff * sdot;	/* valve and seal friction */
	f[Y_EF] = sr.P2 * (ws->prep.a2i * sdot - sr.Q);
	f[Y_VC] = sr.Vcdot;
	f[Y_P1] = sr.P1dot;
	return GSL_SUCCESS;
}

/* Everything a sample row holds at state y (derivative f) in mode, and the
 * rates of the strut force and of the valve drop, whose signs show where
 * the peaks of Fs and Q lie. */
static int
sample(struct mrlg_impact_ws *ws, int mode, double t, const double y[],
    const double f[], struct mrlg_impact_sample *o, double *Fs_rate, double *dP_rate)
{
	const struct mrlg_strut_prep *p = &ws->prep;
	struct mrlg_strut_rates sr;

	o->t = t;
	o->zp = y[Y_ZP];
	o->zw = y[Y_ZW];
	o->s = mode == FREE ? y[Y_ZP] - y[Y_ZW] : 0.0;
	o->sdot = mode == FREE ? y[Y_VP] - y[Y_VW] : 0.0;
	if (strut_at(ws, y, &sr, &o->Ft) != 0)
		return -1;
	o->Fs = sr.Fs;
	o->P1 = sr.P1;
	o->P2 = sr.P2;
	o->dP = sr.dP;
	o->Q = sr.Q;
	o->acc = f[Y_VP];
	*Fs_rate = p->a2i * sr.P2dot + p->aann * sr.P1dot;
	*dP_rate = sr.P2dot - sr.P1dot;
	return 0;
}

/* Mechanical energy of the masses and tyre, with gravity and lift:
 * its loss is the work done on the strut (and in top-out locks). */
static double
mech_energy(const struct mrlg_impact_params *ip, const double y[])
{
	double zw = y[Y_ZW], e;

	e = 0.5 * ip->mp * y[Y_VP] * y[Y_VP] + 0.5 * ip->mw * y[Y_VW] * y[Y_VW] -
	    (ip->mp * ip->g - ip->lift) * y[Y_ZP] - ip->mw * ip->g * zw;
	if (zw > 0.0)
		e += ip->c * pow(zw, ip->r + 1.0) / (ip->r + 1.0);
	return e;
}

/* The value of event k at state y (mode is the mode the event lives in). */
static double
event_value(struct mrlg_impact_ws *ws, int k, const double y[])
{
	const struct mrlg_impact_params *ip = ws->ip;
	struct mrlg_strut_rates sr;
	double Ft;

	switch (k) {
	case EV_BREAK:
		/* Locked, the stop holds the masses together with a reaction
		 * N = mp a - (mp g - L - Fs), a from Eq. 4; with the strut at
		 * rest N = 0 is Eq. 5. */
		if (ws->mode == LOCKED) {
			if (strut_at(ws, y, &sr, &Ft) != 0)
				return 0.0;
		} else {
			if (mrlg_strut_rates(&ws->prep, 0.0, 0.0, y[Y_W], y[Y_X], y[Y_P1],
			    ws->cav, &sr) != 0)
				return 0.0;
			Ft = tyre_force(ip, y[Y_ZW]);
		}
		return sr.Fs + (ip->mw * ip->lift - ip->mp * Ft) / ws->M;
	case EV_TOP:
		return y[Y_ZP] - y[Y_ZW];
	case EV_SMAX:
		return y[Y_VP] - y[Y_VW];
	case EV_GROUND:
		return y[Y_ZW];
	case EV_APEX:
		return y[Y_VP];
	case EV_BOTTOM:
		return ws->s_lim - (y[Y_ZP] - y[Y_ZW]);
	case EV_CAV:
		if (strut_at(ws, y, &sr, &Ft) != 0)
			return 0.0;
		return sr.P2 - MRLG_STRUT_PV;
	case EV_FILL:
		return y[Y_VC];
	}
	return 0.0;
}

/* The direction of crossing that fires each event: -1 falling, +1 rising, 0 both. */
static const int event_dir[NEV] = {
	[EV_BREAK] = -1, [EV_TOP] = -1, [EV_SMAX] = -1,
	[EV_GROUND] = 0, [EV_APEX] = +1, [EV_BOTTOM] = -1,
	[EV_CAV] = -1, [EV_FILL] = -1,
};

/* Cubic Hermite interpolation of the step a-b at time t. */
static void
hermite(const struct point *a, const struct point *b, double t, double y[])
{
	double h = b->t - a->t, x = (t - a->t) / h, x1 = x - 1.0;
	double h00 = (1.0 + 2.0 * x) * x1 * x1, h10 = x * x1 * x1;
	double h01 = x * x * (3.0 - 2.0 * x), h11 = x * x * x1;
	int i;

	for (i = 0; i < NY; i++)
		y[i] = h00 * a->y[i] + h10 * h * a->f[i] + h01 * b->y[i] + h11 * h * b->f[i];
}

/* The strut force or the valve flow at state y in the current mode. */
static double
strut_quantity(struct mrlg_impact_ws *ws, int what, const double y[])
{
	struct mrlg_strut_rates sr;
	double Ft;

	if (strut_at(ws, y, &sr, &Ft) != 0)
		return 0.0;
	return what == -1 ? sr.Fs : sr.Q;
}

static double
step_event_fn(double t, void *arg)
{
	struct step_fn *sf = arg;
	double y[NY];

	hermite(sf->a, sf->b, t, y);
	return event_value(sf->ws, sf->what, y);
}

static double
step_neg_quantity_fn(double t, void *arg)
{
	struct step_fn *sf = arg;
	double y[NY];

	hermite(sf->a, sf->b, t, y);
	return -strut_quantity(sf->ws, sf->what, y);
}

/* One stepper step from point a to time t: the exact solution (to the
 * stepper's local error) where the interpolant is not good enough. */
static int
step_to(struct mrlg_impact_ws *ws, const struct point *a, double t, struct point *out)
{
	int status;

	memcpy(out->y, a->y, sizeof out->y);
	out->t = t;
	if (t == a->t) {
		memcpy(out->f, a->f, sizeof out->f);
		return 0;
	}
	gsl_odeiv2_step_reset(ws->step);
	status = gsl_odeiv2_step_apply(ws->step, a->t, t - a->t, out->y, ws->yerr,
	    a->f, out->f, &ws->sys);
	return status == GSL_SUCCESS ? 0 : -1;
}

/* Locate the crossing of event k inside the step a-b (its value at a and b
 * have opposite signs) and leave the state there in *ev.  Returns 0, or 1
 * (with *ev = *b) when the event starts the step on its boundary and the
 * interpolant shows no excursion to bracket: the step is too long to see
 * the event leave and come back, and should be shortened. */
static int
locate(struct mrlg_impact_ws *ws, int k, const struct point *a, const struct point *b,
    struct point *ev)
{
	struct step_fn sf = { ws, a, b, k };
	gsl_function F = { step_event_fn, &sf };
	double lo = a->t, hi = b->t, t, g, dg, eps, tn;
	struct point p, q;
	int i, j, status, have;

	/* An event that starts the step exactly on its boundary (the stroke
	 * of a strut let go at top-out is 0) and ends across it has gone out
	 * and come back inside the step: bracket the return from the interior
	 * point farthest out.  Without this the event was put at the end of
	 * the step, where the stroke had gone negative, and locking there
	 * moved the masses (0.2 J off the energy books). */
	g = step_event_fn(lo, &sf);
	dg = step_event_fn(hi, &sf);
	if (g == 0.0 && dg != 0.0) {
		double best = 0.0, tb = lo, x, gx;

		for (i = 1; i < 16; i++) {
			x = a->t + i / 16.0 * (b->t - a->t);
			gx = step_event_fn(x, &sf);
			if (gx * dg < best) {
				best = gx * dg;
				tb = x;
			}
		}
		if (best == 0.0) {
			*ev = *b;
			return 1;
		}
		lo = tb;
		g = step_event_fn(lo, &sf);
	}
	/* Brent on the Hermite interpolant, to well below 1e-9 s. */
	if (!(g * dg < 0.0)) {
		*ev = *b;
		return 0;
	}
	gsl_root_fsolver_set(ws->root, &F, lo, hi);
	t = 0.5 * (lo + hi);
	for (i = 0; i < 100; i++) {
		if (gsl_root_fsolver_iterate(ws->root) != GSL_SUCCESS)
			break;
		t = gsl_root_fsolver_root(ws->root);
		lo = gsl_root_fsolver_x_lower(ws->root);
		hi = gsl_root_fsolver_x_upper(ws->root);
		status = gsl_root_test_interval(lo, hi, 1e-13, 0.0);
		if (status == GSL_SUCCESS)
			break;
	}
	/* Newton on the stepper's own solution: one step from a to the
	 * estimate gives the state there to the stepper's local error, and
	 * the event's rate along the flow comes from a directional
	 * difference.  It stops once the correction is below 1e-13 s, or
	 * falls back to the last good point if it would leave the step. */
	have = 0;
	for (i = 0; i < 4; i++) {
		if (step_to(ws, a, t, &p) != 0)
			break;
		have = 1;
		g = event_value(ws, k, p.y);
		eps = 1e-7 * (b->t - a->t);
		for (j = 0; j < NY; j++)
			q.y[j] = p.y[j] + eps * p.f[j];
		dg = (event_value(ws, k, q.y) - g) / eps;
		tn = dg != 0.0 ? t - g / dg : t;
		if (!isfinite(tn) || tn < a->t || tn > b->t ||
		    fabs(tn - t) > 0.1 * (b->t - a->t) || fabs(tn - t) < 1e-13)
			break;
		t = tn;
		have = 0;
	}
	if (!have && step_to(ws, a, t, &p) == 0)
		have = 1;
	if (have) {
		*ev = p;
		return 0;
	}
	ev->t = t;
	hermite(a, b, t, ev->y);
	rhs(t, ev->y, ev->f, ws);
	return 0;
}

/* Refine the maximum of Fs (what = -1) or Q (what = -2) inside the step a-b
 * with GSL's Brent minimiser on the interpolant.  Returns the larger of the
 * interior maximum and *v, updating *v and *t. */
static void
refine_peak(struct mrlg_impact_ws *ws, int what, const struct point *a,
    const struct point *b, double *v, double *t)
{
	struct step_fn sf = { ws, a, b, what };
	gsl_function F = { step_neg_quantity_fn, &sf };
	double fa = step_neg_quantity_fn(a->t, &sf), fb = step_neg_quantity_fn(b->t, &sf);
	double best = INFINITY, tb = a->t, x, fx, lo, hi;
	int i;

	for (i = 1; i < 4; i++) {
		x = a->t + 0.25 * i * (b->t - a->t);
		fx = step_neg_quantity_fn(x, &sf);
		if (fx < best) {
			best = fx;
			tb = x;
		}
	}
	if (!(best < fa && best < fb)) {
		return;
	}
	if (gsl_min_fminimizer_set_with_values(ws->min, &F, tb, best, a->t, fa, b->t, fb) != GSL_SUCCESS)
		return;
	for (i = 0; i < 60; i++) {
		if (gsl_min_fminimizer_iterate(ws->min) != GSL_SUCCESS)
			break;
		lo = gsl_min_fminimizer_x_lower(ws->min);
		hi = gsl_min_fminimizer_x_upper(ws->min);
		if (gsl_min_test_interval(lo, hi, 1e-12, 0.0) == GSL_SUCCESS)
			break;
	}
	fx = gsl_min_fminimizer_f_minimum(ws->min);
	if (-fx > *v) {
		*v = -fx;
		*t = gsl_min_fminimizer_x_minimum(ws->min);
	}
}

/* The step control: proportional-integral (Gustafsson; Hairer & Wanner,
 * Solving ODEs II, IV.2) on the error of rkck's embedded 4th-order
 * estimate (error ~ h^5).  The error of the last step enters with exponent
 * PI_BETA and damps the oscillation of the step about the stability limit
 * that the standard control (which sees only the current error) goes
 * through: in the rebound of the worst case, one step in three was
 * rejected there. */
#define PI_SAFETY	0.9	/* safety factor on the new step */
#define PI_ALPHA	0.17	/* exponent of the current error, 1/5 - 0.75 PI_BETA */
#define PI_BETA		0.04	/* exponent of the last accepted step's error */
#define PI_SHRINK	0.2	/* smallest factor on a rejected step */
#define PI_GROW		5.0	/* largest factor on an accepted step */
#define PI_ERR_MIN	1e-4	/* floor of the error remembered */
#define PI_SHRINK_ERR	3125.0	/* error above which PI_SHRINK applies, (0.9 / 0.2)^5 */

/* The error of the step just taken against the tolerance: the largest
 * over the components of |error| / (rtol |y| + tol), tol the absolute
 * part (abs_scale).  Above 1 the step is rejected. */
static double
step_error(const struct mrlg_impact_ws *ws, const double y[])
{
	double e = 0.0, q;
	int i;

	for (i = 0; i < NY; i++) {
		q = fabs(ws->yerr[i]) / (ws->rtol * fabs(y[i]) + ws->tol[i]);
		if (!(q <= e))
			e = q;	/* and NaN stays */
	}
	return e;
}

/* Set the absolute tolerances for rtol and velocity scale V (see abs_scale). */
static void
control_set(struct mrlg_impact_ws *ws, double rtol, double V)
{
	int i;

	for (i = 0; i < NY; i++)
		ws->tol[i] = rtol * abs_scale[i];
	ws->tol[Y_VP] *= V;
	ws->tol[Y_VW] *= V;
	ws->tol[Y_D] *= V * V;
	ws->tol[Y_EF] *= V * V;
	ws->rtol = rtol;
}

static const gsl_odeiv2_step_type *
method_type(const char *name)
{
	if (name == NULL || strcmp(name, "rkck") == 0)
		return gsl_odeiv2_step_rkck;
	if (strcmp(name, "rk8pd") == 0)
		return gsl_odeiv2_step_rk8pd;
	if (strcmp(name, "rkf45") == 0)
		return gsl_odeiv2_step_rkf45;
	if (strcmp(name, "rk4") == 0)
		return gsl_odeiv2_step_rk4;
	if (strcmp(name, "rk2") == 0)
		return gsl_odeiv2_step_rk2;
	return NULL;
}

struct mrlg_impact_ws *
mrlg_impact_ws_new(void)
{
	struct mrlg_impact_ws *ws = calloc(1, sizeof *ws);

	if (ws == NULL)
		return NULL;
	ws->type = method_type(NULL);
	ws->step = gsl_odeiv2_step_alloc(ws->type, NY);
	ws->root = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
	ws->min = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
	if (ws->step == NULL || ws->root == NULL || ws->min == NULL) {
		mrlg_impact_ws_free(ws);
		return NULL;
	}
	ws->sys.function = rhs;
	ws->sys.jacobian = NULL;
	ws->sys.dimension = NY;
	ws->sys.params = ws;
	return ws;
}

void
mrlg_impact_ws_free(struct mrlg_impact_ws *ws)
{
	if (ws == NULL)
		return;
	if (ws->step != NULL)
		gsl_odeiv2_step_free(ws->step);
	if (ws->root != NULL)
		gsl_root_fsolver_free(ws->root);
	if (ws->min != NULL)
		gsl_min_fminimizer_free(ws->min);
	free(ws);
}

int
mrlg_impact_params_check(const struct mrlg_impact_params *ip, char **cause)
{
	if (!(isfinite(ip->mp) && ip->mp > 0.0) || !(isfinite(ip->mw) && ip->mw > 0.0))
		return mrlg_error(cause, "impact: masses must be positive (got mp %g, mw %g kg)",
		    ip->mp, ip->mw);
	if (!isfinite(ip->lift) || !isfinite(ip->vsink) || ip->vsink < 0.0)
		return mrlg_error(cause, "impact: need a finite lift and Vsink >= 0 "
		    "(got L %g N, Vsink %g m/s)", ip->lift, ip->vsink);
	if (!(isfinite(ip->c) && ip->c > 0.0) || !(isfinite(ip->r) && ip->r >= 1.0))
		return mrlg_error(cause, "impact: tyre needs c > 0 and r >= 1 (got c %g, r %g)",
		    ip->c, ip->r);
	if (!(isfinite(ip->g) && ip->g > 0.0))
		return mrlg_error(cause, "impact: g must be positive (got %g m/s2)", ip->g);
	if (!isfinite(ip->tau_y) || ip->tau_y < 0.0)
		return mrlg_error(cause, "impact: tau_y must be >= 0 (got %g Pa)", ip->tau_y);
	return 0;
}

void
mrlg_impact_opts_default(struct mrlg_impact_opts *opts)
{
	opts->rtol = 1e-6;
	opts->t_max = 1.0;
	opts->max_steps = 100000;
	opts->end = MRLG_IMPACT_END_REBOUND;
	opts->series = 0;
	opts->method = NULL;
}

void
mrlg_impact_result_init(struct mrlg_impact_result *res)
{
	memset(res, 0, sizeof *res);
}

void
mrlg_impact_result_free(struct mrlg_impact_result *res)
{
	free(res->series);
	mrlg_impact_result_init(res);
}

double
mrlg_impact_breakout_acc(const struct mrlg_strut *st, const struct mrlg_impact_params *ip)
{
	return (ip->mp * ip->g - ip->lift - mrlg_strut_preload(st)) / ip->mp;	/* Eq. 5 */
}

static int
series_push(struct mrlg_impact_result *res, const struct mrlg_impact_sample *o)
{
	struct mrlg_impact_sample *p;
	size_t n;

	if (res->n == res->alloc) {
		n = res->alloc ? 2 * res->alloc : 512;
		p = realloc(res->series, n * sizeof *p);
		if (p == NULL)
			return -1;
		res->series = p;
		res->alloc = n;
	}
	res->series[res->n++] = *o;
	return 0;
}

/* The whole of one run's bookkeeping. */
struct run {
	struct mrlg_impact_ws *ws;
	const struct mrlg_impact_opts *opts;
	struct mrlg_impact_result *res;
	int side[NEV];		/* sign each event function was last seen with */
	int smax_found;
	double E0;		/* mechanical energy at first contact, J */
	double Fs_comp;		/* peak strut force over the compression stroke, N */
	double Fs_prev;		/* Fs at the start of the current step, N */
	double Q_prev;		/* Q there, m³/s */
	double Fs_rate;		/* dFs/dt there, N/s */
	double dP_rate;		/* d(P2 - P1)/dt there, Pa/s */
};

static int
event_active(const struct run *r, int k)
{
	int mode = r->ws->mode;

	switch (k) {
	case EV_BREAK:
		return mode == LOCKED;
	case EV_TOP:
	case EV_BOTTOM:
		return mode == FREE;
	case EV_SMAX:
		return mode == FREE && !r->smax_found;
	case EV_GROUND:
		return 1;
	case EV_APEX:
		return r->smax_found && r->opts->end == MRLG_IMPACT_END_REBOUND;
	case EV_CAV:
		return !r->ws->cav;
	case EV_FILL:
		return r->ws->cav;
	}
	return 0;
}

static int
sign_of(double g, int prev)
{
	return g > 0.0 ? 1 : g < 0.0 ? -1 : prev;
}

/* Set every event's side at a (re)start point. */
static void
events_reset(struct run *r, const double y[])
{
	int k;

	for (k = 0; k < NEV; k++)
		r->side[k] = sign_of(event_value(r->ws, k, y), 1);
}

/* Gather the metrics of the step a-b (b the new point, sb its row) and
 * store the row.  A peak of Fs or Q inside the step (its rate turning from
 * rising to falling) is refined on the interpolant when it could be the
 * largest so far. */
static int
account_step(struct run *r, const struct point *a, const struct point *b,
    const struct mrlg_impact_sample *sb, double Fs_rate, double dP_rate)
{
	struct mrlg_impact_ws *ws = r->ws;
	struct mrlg_impact_result *res = r->res;
	double decel = -sb->acc / ws->ip->g, q, tq, Ft, y[NY];
	struct mrlg_strut_rates sr;

	if (sb->Fs > res->Fs_max) {
		res->Fs_max = sb->Fs;
		res->t_Fs_max = b->t;
		res->s_Fs_max = sb->s;
	}
	if (r->Fs_rate > 0.0 && Fs_rate <= 0.0 && b->t > a->t &&
	    fmax(r->Fs_prev, sb->Fs) > 0.9 * res->Fs_max) {
		tq = res->t_Fs_max;
		refine_peak(ws, -1, a, b, &res->Fs_max, &res->t_Fs_max);
		if (res->t_Fs_max != tq) {
			hermite(a, b, res->t_Fs_max, y);
			res->s_Fs_max = ws->mode == FREE ? y[Y_ZP] - y[Y_ZW] : 0.0;
		}
	}
	q = res->Q_max;
	tq = res->t_Qmax;
	if (sb->Q > q) {
		q = sb->Q;
		tq = b->t;
	}
	if (r->dP_rate > 0.0 && dP_rate <= 0.0 && b->t > a->t && sb->Q > 0.0 &&
	    fmax(r->Q_prev, sb->Q) > 0.9 * q)
		refine_peak(ws, -2, a, b, &q, &tq);
	if (q > res->Q_max) {
		res->Q_max = q;
		res->t_Qmax = tq;
		if (tq == b->t) {
			res->dP_Qmax = sb->dP;
		} else {
			hermite(a, b, tq, y);
			if (strut_at(ws, y, &sr, &Ft) == 0)
				res->dP_Qmax = sr.dP;
		}
	}
	r->Fs_prev = sb->Fs;
	r->Q_prev = sb->Q;
	r->Fs_rate = Fs_rate;
	r->dP_rate = dP_rate;
	if (sb->Ft > res->Ft_max)
		res->Ft_max = sb->Ft;
	if (decel > res->decel_max)
		res->decel_max = decel;
	if (sb->P2 < res->P2_min)
		res->P2_min = sb->P2;
	if (sb->s > res->s_max)
		res->s_max = sb->s;
	if (r->opts->series && series_push(res, sb) != 0)
		return -1;
	return 0;
}

/* The run cannot go on from point p: every trial step leaves the strut
 * without gas or fluid (novolume), or the error control needs steps below
 * hmin.  With the gas or chamber 2 nearly used up that is the strut
 * bottoming; otherwise the integration has failed.  Returns -1 with *cause. */
static int
stalled(struct mrlg_impact_ws *ws, const struct point *p, int novolume, double hmin,
    struct mrlg_impact_result *res, char **cause)
{
	const struct mrlg_strut *st = ws->st;
	double s = ws->mode == FREE ? p->y[Y_ZP] - p->y[Y_ZW] : 0.0;
	double va = (st->va0 - (st->a2o - st->a2i) * s - p->y[Y_X]) / st->va0;
	double v2 = (st->v20 - st->a2i * s) / st->v20;

	if (novolume || fmin(va, v2) < 2.0 * MRLG_STRUT_CLEARANCE) {
		res->bottomed = 1;
		return mrlg_error(cause, "impact: the strut bottoms at t = %.6f s "
		    "(stroke %.2f mm): the %s is used up", p->t, 1e3 * s,
		    va < v2 ? "gas volume" : "chamber-2 fluid");
	}
	return mrlg_error(cause, "impact: integration failed at t = %.6f s (stroke %.2f mm): "
	    "the error control needs steps below %.1e s", p->t, 1e3 * s, hmin);
}

int
mrlg_impact_run(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, const struct mrlg_impact_opts *opts,
    struct mrlg_impact_result *res, char **cause)
{
	struct mrlg_impact_opts defaults;
	const gsl_odeiv2_step_type *type;
	struct mrlg_impact_sample so;
	struct point pa, pb, pe, *cur = &pa, *nxt = &pb;
	struct run r;
	double t_max, h, hnew, t_ev, hmin, Fs_rate, dP_rate, err, lerr;
	double lerr_prev = log2(PI_ERR_MIN);
	int k, k_ev, status, rejected = 0, retry, side[NEV], done = 0, rc = 0;
	unsigned long nev = 0;

	if (opts == NULL) {
		mrlg_impact_opts_default(&defaults);
		opts = &defaults;
	}
	if (mrlg_strut_check(st, cause) != 0 || mrlg_impact_params_check(ip, cause) != 0)
		return -1;
	if (!(opts->rtol > 0.0 && opts->rtol < 1e-2) || !(opts->t_max > 0.0) || !isfinite(opts->t_max))
		return mrlg_error(cause, "impact: need 0 < rtol < 0.01 and a finite t_max > 0 "
		    "(got %g, %g s)", opts->rtol, opts->t_max);
	type = method_type(opts->method);
	if (type == NULL)
		return mrlg_error(cause, "impact: unknown integration method \"%s\"", opts->method);
	if (type != ws->type) {
		gsl_odeiv2_step *s = gsl_odeiv2_step_alloc(type, NY);

		if (s == NULL)
			return mrlg_error(cause, "impact: out of memory");
		gsl_odeiv2_step_free(ws->step);
		ws->step = s;
		ws->type = type;
	}
	control_set(ws, opts->rtol, fmin(1.0, fmax(ip->vsink, V_MIN)));
	gsl_odeiv2_step_reset(ws->step);

	ws->st = st;
	ws->ip = ip;
	mrlg_strut_prepare(st, ip->tau_y, &ws->prep);
	ws->M = ip->mp + ip->mw;
	ws->imp = 1.0 / ip->mp;
	ws->imw = 1.0 / ip->mw;
	ws->iM = 1.0 / ws->M;
	ws->s_lim = mrlg_strut_stroke_limit(st);
	ws->mode = LOCKED;
	ws->cav = 0;
	ws->nrhs = 0;
	ws->cvalid = 0;

	/* Keep the result's series buffer, zero the rest. */
	{
		struct mrlg_impact_sample *keep = res->series;
		size_t alloc = res->alloc;

		memset(res, 0, sizeof *res);
		res->series = keep;
		res->alloc = alloc;
	}
	res->td = -1.0;
	res->t_s_max = -1.0;
	res->t_topout = -1.0;
	res->t_liftoff = -1.0;
	res->t_cav = -1.0;
	res->P2_min = st->Pa0;
	res->E_impact = 0.5 * ws->M * ip->vsink * ip->vsink;

	memset(&r, 0, sizeof r);
	r.ws = ws;
	r.opts = opts;
	r.res = res;

	/* First contact: z = 0, dz/dt = Vsink, the strut at rest. */
	memset(cur, 0, sizeof *cur);
	cur->y[Y_VP] = ip->vsink;
	cur->y[Y_VW] = ip->vsink;
	cur->y[Y_W] = 0.0;	/* P2 = P1 = Pa0 */
	cur->y[Y_P1] = st->Pa0;
	rhs(0.0, cur->y, cur->f, ws);
	r.E0 = mech_energy(ip, cur->y);
	events_reset(&r, cur->y);
	if (sample(ws, ws->mode, 0.0, cur->y, cur->f, &so, &Fs_rate, &dP_rate) != 0)
		return mrlg_error(cause, "impact: the strut has no gas or fluid at rest");
	r.Fs_prev = so.Fs;
	r.Q_prev = so.Q;
	if (account_step(&r, cur, cur, &so, 0.0, 0.0) != 0)
		return mrlg_error(cause, "impact: out of memory for the time series");

	t_max = opts->t_max;
	h = fmin(H_FIRST, t_max);
	while (!done) {
		if (res->nsteps >= opts->max_steps) {
			rc = mrlg_error(cause, "impact: step limit (%lu) reached at t = %.6f s",
			    opts->max_steps, cur->t);
			break;
		}
		hmin = 1e-14 * fmax(1.0, cur->t);
		if (cur->t + h > t_max)
			h = t_max - cur->t;
		memcpy(nxt->y, cur->y, sizeof nxt->y);
		status = gsl_odeiv2_step_apply(ws->step, cur->t, h, nxt->y, ws->yerr,
		    cur->f, nxt->f, &ws->sys);
		if (status != GSL_SUCCESS) {
			res->nrejected++;
			gsl_odeiv2_step_reset(ws->step);
			h *= 0.5;
			if (h < hmin) {
				rc = stalled(ws, cur, 1, hmin, res, cause);
				break;
			}
			continue;
		}
		err = step_error(ws, nxt->y);
		if (!(err <= 1.0)) {
			hnew = h * PI_SHRINK;
			if (err < PI_SHRINK_ERR)
				hnew = h * PI_SAFETY * exp2(-0.2 * log2(err));
			rejected = 1;
			/* A step at the floor that still misses the tolerance is
			 * not taken: accepting it once let the state run away
			 * (P2 of 1e13 Pa, 1e15 J dissipated) as chamber 2 emptied. */
			res->nrejected++;
			if (h <= hmin) {
				rc = stalled(ws, cur, 0, hmin, res, cause);
				break;
			}
			h = fmax(hnew, hmin);
			continue;
		}
		nxt->t = cur->t + h;
		res->nsteps++;
		for (k = 0; k < NY; k++)
			if (!isfinite(nxt->y[k]))
				break;
		if (k < NY) {
			rc = mrlg_error(cause, "impact: integration failed at t = %.6f s "
			    "(non-finite state)", nxt->t);
			break;
		}

		/* The earliest event that fires inside this step. */
		k_ev = -1;
		t_ev = nxt->t;
		retry = 0;
		memcpy(side, r.side, sizeof side);
		for (k = 0; k < NEV; k++) {
			int sd;

			if (!event_active(&r, k))
				continue;
			sd = sign_of(event_value(ws, k, nxt->y), r.side[k]);
			if (sd == r.side[k])
				continue;
			if (event_dir[k] != 0 && sd != event_dir[k]) {
				r.side[k] = sd;	/* a crossing the other way */
				continue;
			}
			if (locate(ws, k, cur, nxt, &pe) != 0 &&
			    nxt->t - cur->t > 64.0 * hmin) {
				retry = 1;
				break;
			}
			if (k_ev < 0 || pe.t < t_ev) {
				k_ev = k;
				t_ev = pe.t;
				*nxt = pe;
				/* Later events are looked at again from here. */
			}
		}
		if (retry) {
			/* A strut let go at top-out that locks again within
			 * the step: take the step again, shorter. */
			memcpy(r.side, side, sizeof side);
			res->nsteps--;
			res->nrejected++;
			h = 0.125 * (nxt->t - cur->t);
			continue;
		}
		if (k_ev >= 0) {
			res->nevents++;
			if (++nev > MAX_EVENTS) {
				rc = mrlg_error(cause, "impact: more than %d events by t = %.6f s "
				    "(the gear chatters)", MAX_EVENTS, nxt->t);
				break;
			}
		}
		if (sample(ws, ws->mode, nxt->t, nxt->y, nxt->f, &so, &Fs_rate, &dP_rate) != 0) {
			res->bottomed = 1;
			rc = mrlg_error(cause, "impact: the strut bottoms at t = %.6f s", nxt->t);
			break;
		}
		if (account_step(&r, cur, nxt, &so, Fs_rate, dP_rate) != 0) {
			rc = mrlg_error(cause, "impact: out of memory for the time series");
			break;
		}
		if (k_ev >= 0) {
			switch (k_ev) {
			case EV_BREAK:
				if (res->td < 0.0)
					res->td = nxt->t;
				ws->mode = FREE;
				break;
			case EV_TOP: {
				double v = (ip->mp * nxt->y[Y_VP] + ip->mw * nxt->y[Y_VW]) / ws->M;
				double sd = nxt->y[Y_VP] - nxt->y[Y_VW];

				if (res->t_topout < 0.0)
					res->t_topout = nxt->t;
				res->E_topout += 0.5 * ip->mp * ip->mw / ws->M * sd * sd;
				nxt->y[Y_ZP] = nxt->y[Y_ZW];
				nxt->y[Y_VP] = v;
				nxt->y[Y_VW] = v;
				/* A stop that would have to push cannot hold: the
				 * strut goes on compressing from rest at once. */
				ws->mode = event_value(ws, EV_BREAK, nxt->y) > 0.0 ? LOCKED : FREE;
				break;
			}
			case EV_SMAX:
				r.smax_found = 1;
				res->t_s_max = nxt->t;
				res->s_max = nxt->y[Y_ZP] - nxt->y[Y_ZW];
				res->E_absorbed = r.E0 - mech_energy(ip, nxt->y) - res->E_topout;
				r.Fs_comp = res->Fs_max;
				if (opts->end == MRLG_IMPACT_END_STROKE) {
					res->stop = MRLG_IMPACT_STOP_STROKE;
					done = 1;
				}
				break;
			case EV_GROUND:
				if (nxt->y[Y_VW] < 0.0 && res->t_liftoff < 0.0)
					res->t_liftoff = nxt->t;
				if (nxt->y[Y_VW] < 0.0 && r.smax_found &&
				    opts->end == MRLG_IMPACT_END_REBOUND) {
					res->stop = MRLG_IMPACT_STOP_LIFTOFF;
					done = 1;
				}
				break;
			case EV_APEX:
				res->stop = MRLG_IMPACT_STOP_REBOUND;
				done = 1;
				break;
			case EV_CAV:
				if (res->t_cav < 0.0)
					res->t_cav = nxt->t;
				ws->cav = 1;
				nxt->y[Y_VC] = 0.0;
				break;
			case EV_FILL:
				ws->cav = 0;
				nxt->y[Y_VC] = 0.0;
				break;
			case EV_BOTTOM:
				res->bottomed = 1;
				rc = mrlg_error(cause, "impact: the strut bottoms at t = %.6f s "
				    "(stroke %.2f mm reaches the usable %.2f mm%s)", nxt->t,
				    1e3 * (nxt->y[Y_ZP] - nxt->y[Y_ZW]), 1e3 * ws->s_lim,
				    ws->s_lim == mrlg_strut_chamber2_limit(st) ?
				    ": chamber 2 is emptied" : "");
				done = 1;
				break;
			}
			if (rc != 0)
				break;
			rhs(nxt->t, nxt->y, nxt->f, ws);
			gsl_odeiv2_step_reset(ws->step);
			/* The event just handled starts on its far side; a newly
			 * armed one starts where it is. */
			events_reset(&r, nxt->y);
			if (k_ev == EV_BREAK || k_ev == EV_TOP) {
				r.side[EV_TOP] = 1;
				r.side[EV_SMAX] = 1;
				r.side[EV_BREAK] = 1;
			}
			if (k_ev == EV_GROUND)
				r.side[EV_GROUND] = nxt->y[Y_VW] < 0.0 ? -1 : 1;
			if (k_ev == EV_SMAX)
				r.side[EV_APEX] = sign_of(nxt->y[Y_VP], 1);
			if (k_ev == EV_CAV || k_ev == EV_FILL) {
				r.side[EV_CAV] = 1;
				r.side[EV_FILL] = 1;
			}
		} else {
			/* Proportional-integral step control (Gustafsson; Hairer &
			 * Wanner IV.2): the err_prev term damps the oscillation
			 * of the step about the stability limit. */
			if (err < PI_ERR_MIN)
				err = PI_ERR_MIN;
			lerr = log2(err);
			hnew = h * PI_SAFETY * exp2(PI_BETA * lerr_prev - PI_ALPHA * lerr);
			if (hnew > PI_GROW * h)
				hnew = PI_GROW * h;
			if (rejected && hnew > h)
				hnew = h;
			h = hnew;
			lerr_prev = lerr;
			rejected = 0;
		}
		{
			struct point *tmp = cur;

			cur = nxt;
			nxt = tmp;
		}
		if (!done && cur->t >= t_max) {
			res->stop = MRLG_IMPACT_STOP_TIME;
			done = 1;
		}
	}

	/* Energies at the end (or where the run stopped). */
	res->t_end = cur->t;
	res->nrhs = ws->nrhs;
	{
		double s = ws->mode == FREE ? cur->y[Y_ZP] - cur->y[Y_ZW] : 0.0;
		double va = st->va0 - (st->a2o - st->a2i) * s - cur->y[Y_X];

		res->E_strut = r.E0 - mech_energy(ip, cur->y) - res->E_topout;
		res->E_dissipated = cur->y[Y_D];
		res->E_fluid = cur->y[Y_EF];
		res->E_gas = va > 0.0 ? mrlg_strut_gas_work(st, va) : 0.0;
		res->E_residual = res->E_strut - res->E_dissipated - res->E_gas - res->E_fluid;
	}
	if (!r.smax_found)
		r.Fs_comp = res->Fs_max;
	if (res->s_max > 0.0 && r.Fs_comp > 0.0 && r.smax_found)
		res->eta = res->E_absorbed / (r.Fs_comp * res->s_max);
	{
		/* The peak deceleration follows the peak strut force in 2DOF. */
		double d = ((ip->lift + res->Fs_max) / ip->mp - ip->g) / ip->g;

		if (res->td >= 0.0 && res->t_Fs_max >= res->td && d > res->decel_max)
			res->decel_max = d;
	}
	return rc;
}
