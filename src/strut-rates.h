/* strut-rates.h - the strut's rates (mrlg_strut_rates) as inline
 * functions, so that the impact's right-hand side, which calls them about
 * 4000 times an impact, has them inlined (not installed; strut.c's
 * mrlg_strut_rates and mrlg_strut_rates_y are these). */
#ifndef MRLG_STRUT_RATES_H
#define MRLG_STRUT_RATES_H

#include <math.h>

#include "strut.h"

/* The seal friction's part of Fs; without friction Fs is untouched. */
static inline void
mrlg_strut_friction(const struct mrlg_strut_prep *p, double sdot, struct mrlg_strut_rates *r)
{
	r->Ff = 0.0;
	if (p->ff != 0.0) {
		r->Ff = p->ff * tanh(sdot * (1.0 / MRLG_STRUT_FRICTION_V));
		r->Fs += r->Ff;
	}
}

/* Over the active length, with u = |w| - y the excess over the yield
 * pressure y, Buckingham's equation is ka Q = u² (u + 3y/2) / (u + y)² (see
 * valve.c); its slope in u is u (u² + 3uy + 3y²) / (u + y)³.  *Q (signed as
 * w) and *dQdw (0 in the plug, |w| <= y).  Each is one quotient of its own,
 * so that neither waits on the other's division: Q and dQ/dw are on the
 * path from one stage of the integrator to the next. */
static inline void
mrlg_strut_buckingham(double ka, double y, double w, double *Q, double *dQdw)
{
	double u = fabs(w) - y, uy, d2;

	*Q = 0.0;
	*dQdw = 0.0;
	if (!(u > 0.0))
		return;
	uy = u + y;
	d2 = ka * (uy * uy);
	*Q = copysign(u * u * (u + 1.5 * y) / d2, w);
	*dQdw = u * (u * u + 3.0 * u * y + 3.0 * y * y) / (d2 * uy);
}

/* The gas, chamber 2 and the force balance once Q and dP are known. */
static inline void
mrlg_strut_balance(const struct mrlg_strut_prep *p, double sdot, double P1, double iva,
    double v2, int cav, struct mrlg_strut_rates *r)
{
	r->P1 = P1;
	r->P2 = r->P1 + r->dP;
	r->Fs = r->P2 * p->a2i + r->P1 * p->aann;			/* force balance */
	mrlg_strut_friction(p, sdot, r);
	r->P1dot = p->m * P1 * (p->aann * sdot + r->Q) * iva;		/* polytropic */
	if (cav) {
		r->P2dot = 0.0;						/* at the vapour pressure */
		r->Vcdot = r->Q - p->a2i * sdot;
	} else {
		r->P2dot = p->beta / v2 * (p->a2i * sdot - r->Q);	/* continuity */
		r->Vcdot = 0.0;
	}
}

/* The strut's rates at (s, ds/dt, w, X, P1): mrlg_strut_rates. */
static inline int
mrlg_strut_rates_inline(const struct mrlg_strut_prep *p, double s, double sdot, double w,
    double X, double P1, int cav, struct mrlg_strut_rates *r)
{
	double va = p->va0 - p->aann * s - X, v2 = p->v20 - p->a2i * s;
	double Q, dQdw, iva;

	if (!(va > 0.0) || !(v2 > 0.0))
		return -1;
	mrlg_strut_buckingham(p->ka, p->y, w, &Q, &dQdw);
	iva = 1.0 / va;
	r->va = va;
	r->v2 = v2;
	r->Q = Q;
	r->dP = w + p->ki * Q;
	mrlg_strut_balance(p, sdot, P1, iva, v2, cav, r);
	r->wdot = (r->P2dot - r->P1dot) / (1.0 + p->ki * dQdw);
	return 0;
}

/* The strut's rates at yield pressure yield: mrlg_strut_rates_y.  Inline
 * for the right-hand side under a control law, where the call was 8 % of
 * a controlled impact's instructions. */
static inline int
mrlg_strut_rates_y_inline(const struct mrlg_strut_prep *p, double yield, double s, double sdot,
    double w, double X, double P1, int cav, struct mrlg_strut_rates *r, double *dwdy)
{
	double va = p->va0 - p->aann * s - X, v2 = p->v20 - p->a2i * s;
	double y = yield, u = fabs(w) - y, Q, dQdw, dQdy = 0.0, kt;

	if (!(va > 0.0) || !(v2 > 0.0))
		return -1;
	mrlg_strut_buckingham(p->ka, y, w, &Q, &dQdw);
	/* ∂Q/∂y at fixed w: -(3/2) u (u + 2y) / (ka (u + y)²), signed as Q. */
	if (u > 0.0)
		dQdy = copysign(1.5 * u * (u + 2.0 * y) / (p->ka * ((u + y) * (u + y))), -w);
	r->va = va;
	r->v2 = v2;
	r->Q = Q;
	r->dP = w + p->ki * Q + p->km * Q * fabs(Q);
	mrlg_strut_balance(p, sdot, P1, 1.0 / va, v2, cav, r);
	kt = p->ki + 2.0 * p->km * fabs(Q);
	r->wdot = (r->P2dot - r->P1dot) / (1.0 + kt * dQdw);
	*dwdy = kt * dQdy / (1.0 + kt * dQdw);
	return 0;
}

#endif
