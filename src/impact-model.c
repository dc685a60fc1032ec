/* impact-model.c - the model of the impact: its state vector and
 * right-hand side (Eqs. 1-4 with the strut of strut.h), the strut and tyre
 * at a state, the sample row, the mechanical energy and the scale of each
 * state for the error control.  The boundary between the physics and the
 * integrator: the stepper, the control and the events see only y, f and
 * ws->ny (see impact-private.h for adding states).
 *
 * The core state is y = (zp, dzp/dt, zw, dzw/dt, w, X, D, Ef, Vc, P1): the
 * two masses, the drop across the valve's active length (standing for
 * P2), the volume passed by the valve, two running integrals for the
 * energy balance, the valve dissipation D = ∫ Q dP dt and the fluid work
 * Ef = ∫ P2 (a2i ds/dt - Q) dt (= ∫ P2 v2 dP2/β dt by continuity; while
 * chamber 2 cavitates, P2 times the cavity's shrinkage), the volume Vc of
 * the cavity in chamber 2 (0 unless it cavitates, see strut.h), and the gas
 * pressure P1, carried with the polytropic law differentiated,
 * dP1/dt = m P1 (aann ds/dt + Q) / va, rather than evaluated as
 * Pa0 (va0 / va)^m: that saves an exp and a log per RHS, and the energy
 * balance (gas work from the closed form) checks that P1 stays on the
 * polytropic.  While the gear is locked (before break-out and after a
 * top-out) zp = zw and both masses get the same acceleration, so the two
 * stay bit-for-bit equal and s is exactly 0; the strut's inner state keeps
 * evolving (it relaxes through the valve).
 *
 * The last RHS of a step is at its end, where the events and the sample row
 * look at the strut again; its strut and tyre are kept (strut_at) rather
 * than worked out a second and third time. */
#include <config.h>

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "control.h"
#include "impact-private.h"
#include "strut-rates.h"

/* The control law's states (control.h) follow the core ones. */
#define Y_CTL MRLG_IMPACT_NY_CORE
_Static_assert(Y_CTL + MRLG_CTL_NX <= MRLG_IMPACT_NY_MAX, "room for the control states");

/* Their absolute scales: current (A), its integral (A s), yield stress (Pa),
 * delayed command (A). */
static const double ctl_scale[MRLG_CTL_NX] = { 0.1, 1e-3, 1e3, 0.1 };

/* Absolute scales for the error control, per component: a tolerance
 * rtol allows an error rtol (|y| + scale) in each.  The velocities are on
 * the scale V of the landing and the energies on 10 J V², with V the sink
 * velocity held to [V_MIN, 1] m/s: with a fixed 1 m/s, a 0.1 m/s landing
 * was integrated ten times more loosely than rtol says, and its energy
 * books drifted by 1.4e-4 of its impact energy in 1 s. */
static const double abs_scale[MRLG_IMPACT_NY_CORE] = {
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

void
mrlg_impact_model_set(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip)
{
	ws->ny = MRLG_IMPACT_NY_CORE;
	ws->st = st;
	ws->ip = ip;
	mrlg_strut_prepare(st, ip->tau_y, &ws->prep);
	mrlg_powtab_clear(&ws->tyre, ip->r);
	ws->law_ctl = ip->control;
	ws->plateau = ws->law_ctl != NULL && ws->law_ctl->strategy == MRLG_CONTROL_PLATEAU;
	ws->law = ws->law_ctl != NULL || ws->prep.km != 0.0;
	/* Without a delay its state is left out (control.h). */
	if (ws->plateau)
		ws->ny = Y_CTL + (ws->law_ctl->delay > 0.0 ? MRLG_CTL_NX : MRLG_CTL_DELAY);
	ws->M = ip->mp + ip->mw;
	ws->imp = 1.0 / ip->mp;
	ws->imw = 1.0 / ip->mw;
	ws->iM = 1.0 / ws->M;
	ws->s_lim = mrlg_strut_stroke_limit(st);
	ws->mode = MRLG_IMPACT_LOCKED;
	ws->cav = 0;
	ws->nrhs = 0;
	ws->cvalid = 0;
}

void
mrlg_impact_model_start(struct mrlg_impact_ws *ws, double y[])
{
	memset(y, 0, ws->ny * sizeof *y);
	y[Y_VP] = ws->ip->vsink;
	y[Y_VW] = ws->ip->vsink;
	y[Y_W] = 0.0;	/* P2 = P1 = Pa0 */
	y[Y_P1] = ws->st->Pa0;
	if (ws->plateau)
		mrlg_control_init(ws->law_ctl, y + Y_CTL, &ws->held);
}

void
mrlg_impact_model_tolerances(const struct mrlg_impact_ws *ws, double rtol, double tol[])
{
	double V = fmin(1.0, fmax(ws->ip->vsink, V_MIN));
	int i;

	for (i = 0; i < MRLG_IMPACT_NY_CORE; i++)
		tol[i] = rtol * abs_scale[i];
	tol[Y_VP] *= V;
	tol[Y_VW] *= V;
	tol[Y_D] *= V * V;
	tol[Y_EF] *= V * V;
	for (i = Y_CTL; i < ws->ny; i++)
		tol[i] = rtol * ctl_scale[i - Y_CTL];
}

static inline double
tyre_force(struct mrlg_impact_ws *ws, double zw)
{
	return zw > 0.0 ? ws->ip->c * mrlg_powtab_pow_lazy(&ws->tyre, zw) : 0.0;	/* Eq. 3 */
}

double
mrlg_impact_tyre_force(struct mrlg_impact_ws *ws, double zw)
{
	return tyre_force(ws, zw);
}

double
mrlg_impact_stroke(const struct mrlg_impact_ws *ws, const double y[])
{
	return ws->mode == MRLG_IMPACT_FREE ? y[Y_ZP] - y[Y_ZW] : 0.0;
}

/* The strut at state y, stroke s and rate sdot under ip->control (or with
 * the minor losses of the valve): the orifice, or the MR valve at the yield
 * stress the control's states give now.  *dwdy as mrlg_strut_rates_y. */
static int
strut_law(struct mrlg_impact_ws *ws, const double y[], double s, double sdot,
    struct mrlg_strut_rates *sr, double *dwdy)
{
	const struct mrlg_control *c = ws->law_ctl;
	double yield = ws->prep.y, I;

	*dwdy = 0.0;
	if (c != NULL && c->strategy == MRLG_CONTROL_PASSIVE)
		return mrlg_strut_rates_orifice(&ws->prep, c->kor, c->klam, s, sdot, y[Y_W], y[Y_X],
		    y[Y_P1], ws->cav, sr);
	if (ws->plateau) {
		ws->law_tau = mrlg_control_tau(c, &ws->held, y + Y_CTL, &I);
		ws->law_I = I;
		yield = ws->prep.y_per_tau * ws->law_tau;
	}
	return mrlg_strut_rates_y_inline(&ws->prep, yield, s, sdot, y[Y_W], y[Y_X], y[Y_P1],
	    ws->cav, sr, dwdy);
}

/* The strut and the tyre force at state y in the current mode, and the
 * factor of dy/dt in dw/dt (0 unless the yield pressure varies).  Inline,
 * with the strut's rates inline in the common case (no law, strut free):
 * the calls were a third of the RHS's instructions. */
static inline int
strut_eval(struct mrlg_impact_ws *ws, const double y[], struct mrlg_strut_rates *sr,
    double *Ft, double *dwdy)
{
	int rc;

	*dwdy = 0.0;
	if (ws->law)
		rc = strut_law(ws, y, mrlg_impact_stroke(ws, y), ws->mode == MRLG_IMPACT_FREE ?
		    y[Y_VP] - y[Y_VW] : 0.0, sr, dwdy);
	else if (ws->mode == MRLG_IMPACT_FREE)
		rc = mrlg_strut_rates_inline(&ws->prep, y[Y_ZP] - y[Y_ZW], y[Y_VP] - y[Y_VW],
		    y[Y_W], y[Y_X], y[Y_P1], ws->cav, sr);
	else
		rc = mrlg_strut_rates(&ws->prep, 0.0, 0.0, y[Y_W], y[Y_X], y[Y_P1], ws->cav, sr);
	*Ft = tyre_force(ws, y[Y_ZW]);
	return rc;
}

int
mrlg_impact_strut_rest(struct mrlg_impact_ws *ws, const double y[], struct mrlg_strut_rates *sr)
{
	double dwdy;

	if (ws->law)
		return strut_law(ws, y, 0.0, 0.0, sr, &dwdy);
	return mrlg_strut_rates(&ws->prep, 0.0, 0.0, y[Y_W], y[Y_X], y[Y_P1], ws->cav, sr);
}

/* The last RHS kept is at y, in the current mode. */
static int
cache_at(const struct mrlg_impact_ws *ws, const double y[])
{
	return ws->cvalid && ws->cmode == ws->mode && ws->ccav == ws->cav &&
	    memcmp(y, ws->cy, ws->ny * sizeof *y) == 0;
}

/* The strut at y from the last RHS kept there (1), or anew (0, or -1 when
 * it is used up). */
static inline int
strut_lookup(struct mrlg_impact_ws *ws, const double y[], struct mrlg_strut_rates *sr,
    double *Ft)
{
	double dwdy;

	if (cache_at(ws, y)) {
		*sr = ws->csr;
		*Ft = ws->cFt;
		return 1;
	}
	return strut_eval(ws, y, sr, Ft, &dwdy);
}

int
mrlg_impact_strut_at(struct mrlg_impact_ws *ws, const double y[], struct mrlg_strut_rates *sr,
    double *Ft)
{
	return strut_lookup(ws, y, sr, Ft) < 0 ? -1 : 0;
}

int
mrlg_impact_strut_pt(struct mrlg_impact_ws *ws, const double y[], struct mrlg_impact_strut_pt *pt)
{
	int rc = strut_lookup(ws, y, &pt->sr, &pt->Ft);

	pt->kept = rc == 1;
	return rc < 0 ? -1 : 0;
}

/* The right-hand side at y with the strut and tyre there in *sr, *Ft. */
static inline int
model_rhs(struct mrlg_impact_ws *ws, const double y[], double f[], struct mrlg_strut_rates *sr,
    double *Ft)
{
	const struct mrlg_impact_params *ip = ws->ip;
	double a, sdot, dwdy, taudot, v;

	ws->nrhs++;
	if (strut_eval(ws, y, sr, Ft, &dwdy) != 0)
		return GSL_EDOM;
	f[Y_ZP] = y[Y_VP];
	f[Y_ZW] = y[Y_VW];
	if (ws->mode == MRLG_IMPACT_FREE) {
		f[Y_VP] = ip->g - (ip->lift + sr->Fs) * ws->imp;	/* Eq. 1 */
		f[Y_VW] = ip->g + (sr->Fs - *Ft) * ws->imw;	/* Eq. 2 */
	} else {
		a = ip->g - (ip->lift + *Ft) * ws->iM;		/* Eq. 4 */
		f[Y_VP] = a;
		f[Y_VW] = a;
	}
	f[Y_W] = sr->wdot;
	f[Y_X] = sr->Q;
	/* P2 (a2i ds/dt - Q): P2 v2 dP2/dt / β by continuity, -P2 dVc/dt
	 * while cavitating. */
	sdot = ws->mode == MRLG_IMPACT_FREE ? y[Y_VP] - y[Y_VW] : 0.0;
	f[Y_D] = sr->Q * sr->dP + sr->Ff * sdot;	/* valve and seal friction */
	f[Y_EF] = sr->P2 * (ws->prep.a2i * sdot - sr->Q);
	f[Y_VC] = sr->Vcdot;
	f[Y_P1] = sr->P1dot;
	if (ws->plateau) {
		/* The law's states, and the yield pressure's rate in dw/dt. */
		mrlg_control_rates(ws->law_ctl, &ws->held, y + Y_CTL, f + Y_CTL, &taudot, &v);
		f[Y_W] -= dwdy * ws->prep.y_per_tau * taudot;
		ws->law_V = v;
	}
	return GSL_SUCCESS;
}

int
mrlg_impact_rhs_stage(double t, const double y[], double f[], void *arg)
{
	struct mrlg_strut_rates sr;
	double Ft;

	(void)t;
	return model_rhs(arg, y, f, &sr, &Ft);
}

int
mrlg_impact_rhs(double t, const double y[], double f[], void *arg)
{
	struct mrlg_impact_ws *ws = arg;

	(void)t;
	if (model_rhs(ws, y, f, &ws->csr, &ws->cFt) != GSL_SUCCESS) {
		ws->cvalid = 0;
		return GSL_EDOM;
	}
	ws->cvalid = 1;
	ws->cmode = ws->mode;
	ws->ccav = ws->cav;
	memcpy(ws->cy, y, ws->ny * sizeof *y);
	if (ws->plateau) {
		ws->cI = ws->law_I;
		ws->ctau = ws->law_tau;
		ws->cV = ws->law_V;
	}
	return GSL_SUCCESS;
}

int
mrlg_impact_law_sample(struct mrlg_impact_ws *ws, const double y[], struct mrlg_control_held *hd)
{
	struct mrlg_strut_rates sr;
	double Ft;

	if (mrlg_impact_strut_at(ws, y, &sr, &Ft) != 0)
		return -1;
	mrlg_control_sample(ws->law_ctl, hd, mrlg_impact_stroke(ws, y), ws->mode ==
	    MRLG_IMPACT_FREE ? y[Y_VP] - y[Y_VW] : 0.0, sr.Fs);
	return 0;
}

int
mrlg_impact_law_take(struct mrlg_impact_ws *ws, double y[], const struct mrlg_control_held *hd)
{
	const struct mrlg_control *c = ws->law_ctl;
	struct mrlg_strut_rates sr;
	double Ft, I, Q;

	if (hd->u == ws->held.u) {
		ws->held = *hd;
		return 0;
	}
	/* An ideal coil and fluid take the new command's yield stress at
	 * once: w is set to carry the valve's drop, and so P2, across it. */
	if (!(c->L > 0.0) && !(c->t_fluid > 0.0)) {
		if (mrlg_impact_strut_at(ws, y, &sr, &Ft) != 0)
			return -1;
		Q = mrlg_valve_q(&ws->st->valve, sr.dP, mrlg_control_tau(c, hd, y + Y_CTL, &I));
		y[Y_W] = sr.dP - ws->prep.ki * Q - ws->prep.km * Q * fabs(Q);
	}
	ws->held = *hd;
	ws->cvalid = 0;
	return 1;
}

int
mrlg_impact_sample(struct mrlg_impact_ws *ws, double t, const double y[], const double f[],
    const struct mrlg_impact_strut_pt *at, struct mrlg_impact_sample *o, double *Fs_rate,
    double *dP_rate)
{
	const struct mrlg_strut_prep *p = &ws->prep;
	struct mrlg_impact_strut_pt here;
	const struct mrlg_strut_rates *sr;
	int kept;

	if (at == NULL || !at->kept) {
		if (mrlg_impact_strut_pt(ws, y, &here) != 0)
			return -1;
		at = &here;
	}
	sr = &at->sr;
	kept = ws->plateau && at->kept;
	o->t = t;
	o->zp = y[Y_ZP];
	o->zw = y[Y_ZW];
	o->s = mrlg_impact_stroke(ws, y);
	o->sdot = ws->mode == MRLG_IMPACT_FREE ? y[Y_VP] - y[Y_VW] : 0.0;
	o->Ft = at->Ft;
	o->Fs = sr->Fs;
	o->P1 = sr->P1;
	o->P2 = sr->P2;
	o->dP = sr->dP;
	o->Q = sr->Q;
	o->Re = ws->law_ctl != NULL && ws->law_ctl->strategy == MRLG_CONTROL_PASSIVE ? 0.0 :
	    mrlg_valve_reynolds(&ws->st->valve, sr->Q, ws->st->valve.rho);
	o->acc = f[Y_VP];
	o->I = 0.0;
	o->V = 0.0;
	o->tau_y = ws->law_ctl != NULL && ws->law_ctl->strategy == MRLG_CONTROL_PASSIVE ? 0.0 :
	    ws->ip->tau_y;
	if (kept) {
		/* The law as the last RHS, at y with derivative f, gave it. */
		o->tau_y = ws->ctau;
		o->I = ws->cI;
		o->V = ws->cV;
	} else if (ws->plateau) {
		double dx[MRLG_CTL_NX], taudot;

		o->tau_y = mrlg_control_tau(ws->law_ctl, &ws->held, y + Y_CTL, &o->I);
		mrlg_control_rates(ws->law_ctl, &ws->held, y + Y_CTL, dx, &taudot, &o->V);
	}
	*Fs_rate = p->a2i * sr->P2dot + p->aann * sr->P1dot;
	*dP_rate = sr->P2dot - sr->P1dot;
	return 0;
}

/* Its loss is the work done on the strut (and in top-out locks). */
double
mrlg_impact_mech_energy(const struct mrlg_impact_params *ip, const double y[])
{
	double zw = y[Y_ZW], e;

	e = 0.5 * ip->mp * y[Y_VP] * y[Y_VP] + 0.5 * ip->mw * y[Y_VW] * y[Y_VW] -
	    (ip->mp * ip->g - ip->lift) * y[Y_ZP] - ip->mw * ip->g * zw;
	if (zw > 0.0)
		e += ip->c * pow(zw, ip->r + 1.0) / (ip->r + 1.0);
	return e;
}
