/* strut.c - the MR shock strut: gas spring, compressible chamber 2 and the
 * MR valve between them, evaluated at one instant for the impact integrator. */
#include <config.h>

#include <math.h>

#include "error.h"
#include "strut.h"
#include "strut-rates.h"

void
mrlg_strut_valve_set(struct mrlg_valve *v, double l, double d, double alpha,
    double h, double mu)
{
	*v = (struct mrlg_valve){
		.b = M_PI * d, .h = h, .la = alpha * l, .li = l - alpha * l, .mu = mu,
	};
}

/* A parameter that must be finite and strictly positive. */
static int
positive(double x)
{
	return isfinite(x) && x > 0.0;
}

int
mrlg_strut_check(const struct mrlg_strut *st, char **cause)
{
	const struct mrlg_valve *v = &st->valve;

	if (!positive(st->Pa0))
		return mrlg_error(cause, "strut: Pa0 must be positive (got %g Pa)", st->Pa0);
	if (!positive(st->va0))
		return mrlg_error(cause, "strut: va0 must be positive (got %g m3)", st->va0);
	if (!positive(st->v20))
		return mrlg_error(cause, "strut: v20 must be positive (got %g m3)", st->v20);
	if (!positive(st->a2i) || !positive(st->a2o) || st->a2o < st->a2i)
		return mrlg_error(cause, "strut: need 0 < a2i <= a2o (got a2i %g, a2o %g m2)",
		    st->a2i, st->a2o);
	if (!positive(st->m))
		return mrlg_error(cause, "strut: gas exponent m must be positive (got %g)", st->m);
	if (!positive(st->beta))
		return mrlg_error(cause, "strut: bulk modulus must be positive and finite (got %g Pa)",
		    st->beta);
	if (!isfinite(st->friction) || st->friction < 0.0)
		return mrlg_error(cause, "strut: friction must be 0 or positive (got %g N)",
		    st->friction);
	if (!isfinite(st->stroke) || st->stroke < 0.0)
		return mrlg_error(cause, "strut: stroke must be 0 or positive (got %g m)", st->stroke);
	if (!positive(v->b) || !positive(v->h) || !positive(v->mu) ||
	    !isfinite(v->la) || !isfinite(v->li) || v->la < 0.0 || v->li < 0.0 ||
	    v->la + v->li <= 0.0)
		return mrlg_error(cause, "strut: valve needs b, h, mu > 0 and la, li >= 0 "
		    "(got b %g, h %g, la %g, li %g m, mu %g Pa s)", v->b, v->h, v->la, v->li, v->mu);
	return 0;
}

double
mrlg_strut_gas_pressure(const struct mrlg_strut *st, double va)
{
	return st->Pa0 * pow(st->va0 / va, st->m);
}

double
mrlg_strut_gas_work(const struct mrlg_strut *st, double va)
{
	double pv = st->Pa0 * st->va0, ratio = st->va0 / va;

	/* ∫ P dv from va to va0 for P v^m = Pa0 va0^m. */
	if (fabs(st->m - 1.0) < 1e-12)
		return pv * log(ratio);
	return pv / (st->m - 1.0) * expm1((st->m - 1.0) * log(ratio));
}

double
mrlg_strut_preload(const struct mrlg_strut *st)
{
	return st->Pa0 * st->a2o;
}

double
mrlg_strut_chamber2_limit(const struct mrlg_strut *st)
{
	return (1.0 - MRLG_STRUT_CLEARANCE) * st->v20 / st->a2i;
}

double
mrlg_strut_stroke_limit(const struct mrlg_strut *st)
{
	double s2 = mrlg_strut_chamber2_limit(st);

	if (st->stroke > 0.0)
		return fmin(st->stroke, s2);
	return fmin(st->va0 / st->a2o, s2);
}

void
mrlg_strut_prepare(const struct mrlg_strut *st, double tau_y, struct mrlg_strut_prep *p)
{
	const struct mrlg_valve *v = &st->valve;
	double bh3 = v->b * v->h * v->h * v->h;

	p->Pa0 = st->Pa0;
	p->va0 = st->va0;
	p->v20 = st->v20;
	p->a2i = st->a2i;
	p->aann = st->a2o - st->a2i;
	p->m = st->m;
	p->beta = st->beta;
	p->ka = 12.0 * v->mu * v->la / bh3;
	p->ki = 12.0 * v->mu * v->li / bh3;
	p->y = mrlg_valve_yield_dp(v, fabs(tau_y));
	p->ff = st->friction;
	p->km = mrlg_valve_minor(v);
	p->y_per_tau = 2.0 * v->la / v->h;
}

int
mrlg_strut_rates(const struct mrlg_strut_prep *p, double s, double sdot, double w,
    double X, double P1, int cav, struct mrlg_strut_rates *r)
{
	return mrlg_strut_rates_inline(p, s, sdot, w, X, P1, cav, r);
}

double
mrlg_strut_w_of_dp(const struct mrlg_strut *st, double tau_y, double dp)
{
	struct mrlg_strut_prep p;

	mrlg_strut_prepare(st, tau_y, &p);
	return dp - p.ki * mrlg_valve_q(&st->valve, dp, tau_y);
}

int
mrlg_strut_eval(const struct mrlg_strut *st, double s, double sdot, double P2,
    double X, double tau_y, struct mrlg_strut_eval *e)
{
	double va = st->va0 - (st->a2o - st->a2i) * s - X;
	double v2 = st->v20 - st->a2i * s;

	if (!(va > 0.0) || !(v2 > 0.0))
		return -1;
	e->va = va;
	e->v2 = v2;
	e->P1 = mrlg_strut_gas_pressure(st, va);
	e->dP = P2 - e->P1;
	e->Q = mrlg_valve_q(&st->valve, e->dP, tau_y);
	e->Fs = P2 * st->a2i + e->P1 * (st->a2o - st->a2i);
	if (st->friction != 0.0)
		e->Fs += st->friction * tanh(sdot * (1.0 / MRLG_STRUT_FRICTION_V));
	e->dP2 = st->beta / v2 * (st->a2i * sdot - e->Q);
	return 0;
}

int
mrlg_strut_rates_y(const struct mrlg_strut_prep *p, double yield, double s, double sdot,
    double w, double X, double P1, int cav, struct mrlg_strut_rates *r, double *dwdy)
{
	return mrlg_strut_rates_y_inline(p, yield, s, sdot, w, X, P1, cav, r, dwdy);
}

int
mrlg_strut_rates_orifice(const struct mrlg_strut_prep *p, double kor, double klam, double s,
    double sdot, double w, double X, double P1, int cav, struct mrlg_strut_rates *r)
{
	double va = p->va0 - p->aann * s - X, v2 = p->v20 - p->a2i * s;

	if (!(va > 0.0) || !(v2 > 0.0))
		return -1;
	r->va = va;
	r->v2 = v2;
	/* kor Q² + klam Q = |w|, the root without cancellation. */
	r->Q = copysign(2.0 * fabs(w) / (klam + sqrt(klam * klam + 4.0 * kor * fabs(w))), w);
	r->dP = w;
	mrlg_strut_balance(p, sdot, P1, 1.0 / va, v2, cav, r);
	r->wdot = r->P2dot - r->P1dot;
	return 0;
}
