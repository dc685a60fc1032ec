/* strut.h - the MR shock strut with a compressible fluid (seed §3.1, Fig. 4).
 *
 * Fig. 4 is not in the seed's text; mrlg uses this reconstruction.  Chamber 2
 * is the fluid inside the inner cylinder below the MR valve (area a2i);
 * chamber 1 is above the valve, in contact with the gas.  With the stroke
 * s = zp - zw >= 0 and the volume X that has passed the valve,
 *
 *	dP2/dt = β / v2 (a2i ds/dt - Q),	v2 = v20 - a2i s	(continuity)
 *	Q = mrlg_valve_q(valve, P2 - P1, τy),	dX/dt = Q
 *	va = va0 - (a2o - a2i) s - X,	P1 = Pa = Pa0 (va0 / va)^m	(polytropic)
 *	Fs = P2 a2i + P1 (a2o - a2i) + Ff tanh(ds/dt / MRLG_STRUT_FRICTION_V)
 *
 * The last term is the seal friction (not in the paper, Ff = 0 by default):
 * a Coulomb force that opposes the stroke rate, smoothed through zero so
 * that the equations stay smooth.  It acts only while the masses move on the
 * strut (the locked strut has ds/dt = 0).  Its work is dissipated like the
 * valve's and is counted with it in the energy books.
 *
 * Chamber 1's own compressibility is negligible against the gas, so v10 is
 * carried for the case file but does not enter the dynamics.  SI units.
 *
 * Cavitation.  A liquid holds no tension: in a fast rebound the continuity
 * equation alone drives P2 far below zero absolute (-1.5 MPa in the I-23
 * worst case, -7 MPa in harder ones).  When P2 falls to the vapour pressure
 * MRLG_STRUT_PV, chamber 2 cavitates: P2 stays there, the valve passes
 * Q(P2 - P1) and the cavity takes up what the flow does not fill,
 *	dVc/dt = Q - a2i ds/dt,
 * until it closes again (Vc back to 0) and continuity takes over. */
#ifndef MRLG_STRUT_H
#define MRLG_STRUT_H

#include "valve.h"

/* The vapour pressure of the MR fluid, the floor of P2, Pa: the carrier
 * oils' is below 1 kPa, nothing against the strut's MPa, so 0 absolute. */
#define MRLG_STRUT_PV	0.0

/* The stroke rate over which the seal friction builds up to its Coulomb
 * value, m/s: 10 mm/s, 0.3 % of the I-23's sink velocity, so the friction
 * is at full strength through the stroke and turns over within a few
 * steps at the maximum stroke (the slope Ff / v against the wheel's mass
 * keeps the time constant mw v / Ff above 1 ms for Ff below 100 N/kg). */
#define MRLG_STRUT_FRICTION_V	0.01

struct mrlg_strut {
	double Pa0;	/* initial gas pressure, Pa */
	double va0;	/* initial gas volume, m³ */
	double v10;	/* initial fluid volume of chamber 1, m³ (not in the dynamics) */
	double v20;	/* initial fluid volume of chamber 2, m³ */
	double a2i;	/* piston area: inner area of the inner cylinder, m² */
	double a2o;	/* outer cross-sectional area of the inner cylinder, m² */
	double m;	/* polytropic gas exponent, - */
	double beta;	/* bulk modulus of the fluid β, Pa (finite) */
	double stroke;	/* available stroke, m; 0: until gas or chamber 2 runs out */
	double friction;	/* seal friction Ff, N; 0: none */
	struct mrlg_valve valve;	/* the MR valve between chambers 2 and 1 */
};

/* The strut at one instant: what follows from (s, ds/dt, P2, X). */
struct mrlg_strut_eval {
	double va;	/* gas volume, m³ */
	double v2;	/* chamber-2 fluid volume, m³ */
	double P1;	/* chamber-1 (= gas) pressure, Pa */
	double dP;	/* pressure drop across the valve P2 - P1, Pa */
	double Q;	/* valve flow from chamber 2 to chamber 1, m³/s */
	double Fs;	/* strut force, N (positive pushing the masses apart) */
	double dP2;	/* dP2/dt, Pa/s */
};

/* One strut at one yield stress with its constants worked out, for the hot
 * loop of the impact integrator; fill with mrlg_strut_prepare. */
struct mrlg_strut_prep {
	double Pa0;	/* initial gas pressure, Pa */
	double va0;	/* initial gas volume, m³ */
	double v20;	/* initial chamber-2 volume, m³ */
	double a2i;	/* piston area, m² */
	double aann;	/* annulus a2o - a2i, m² */
	double m;	/* gas exponent */
	double beta;	/* bulk modulus, Pa */
	double ka;	/* active-length slot resistance 12 μ la / (b h³), Pa s/m³ */
	double ki;	/* inactive-length slot resistance 12 μ li / (b h³), Pa s/m³ */
	double y;	/* yield pressure 2 τy la / h, Pa */
	double ff;	/* seal friction Ff, N */
	double km;	/* minor losses ΔP += km Q|Q|, Pa s²/m⁶ (valve.h; 0: none) */
	double y_per_tau;	/* 2 la / h: yield pressure per yield stress, - */
};

/* The strut at one instant in the integrator's variables, with the rates
 * the equations of motion need. */
struct mrlg_strut_rates {
	double va;	/* gas volume, m³ */
	double v2;	/* chamber-2 volume, m³ */
	double P1;	/* gas pressure, Pa */
	double P2;	/* chamber-2 pressure, Pa */
	double dP;	/* valve drop P2 - P1, Pa */
	double Q;	/* valve flow, m³/s */
	double Fs;	/* strut force, N */
	double Ff;	/* its seal-friction part, N (0 without friction) */
	double P1dot;	/* dP1/dt, Pa/s */
	double P2dot;	/* dP2/dt (continuity; 0 while cavitating), Pa/s */
	double wdot;	/* dw/dt, Pa/s */
	double Vcdot;	/* growth of the cavity dVc/dt (0 unless cavitating), m³/s */
};

/* Work out p from st at yield stress tau_y (Pa). */
void mrlg_strut_prepare(const struct mrlg_strut *st, double tau_y, struct mrlg_strut_prep *p);

/* The strut with its valve state given not by P2 but by w, the pressure drop
 * across the active length alone (|w| <= y in the plug, Q = 0).  Then Q and
 * the whole drop dP = w + ki Q follow from w in closed form, with no
 * equation to solve; dw/dt = d(dP)/dt / (1 + ki dQ/dw).  Same model, other
 * coordinates.  The gas pressure P1 (Pa) is given too, not worked out from
 * va: the caller carries it as a state with dP1/dt = r->P1dot, the
 * polytropic law differentiated (mrlg_strut_gas_pressure is the law
 * itself).  cav non-zero: chamber 2 cavitates, P2 is held (dP2/dt = 0)
 * and the cavity grows at Vcdot.  Returns 0, or -1 if the gas or chamber 2
 * is used up. */
int mrlg_strut_rates(const struct mrlg_strut_prep *p, double s, double sdot, double w,
    double X, double P1, int cav, struct mrlg_strut_rates *r);

/* As mrlg_strut_rates, with the yield pressure not p->y but yield (Pa),
 * and the minor losses p->km: the whole drop is dP = w + ki Q + km Q|Q|, and
 * a yield pressure changing at dy/dt brings the term of dQ/dy,
 *	dw/dt = (dP2/dt - dP1/dt - kt dQ/dy dy/dt) / (1 + kt dQ/dw),
 * kt = ki + 2 km |Q|.  r->wdot is that at dy/dt = 0, and *dwdy the factor
 * kt dQ/dy / (1 + kt dQ/dw) to take off times dy/dt (the caller knows dy/dt
 * only once the accelerations are known).  With yield = p->y and km = 0,
 * r is what mrlg_strut_rates gives. */
int mrlg_strut_rates_y(const struct mrlg_strut_prep *p, double yield, double s, double sdot,
    double w, double X, double P1, int cav, struct mrlg_strut_rates *r, double *dwdy);

/* The strut with a fixed orifice in place of the MR valve: ΔP = kor Q|Q| +
 * klam Q, kor = ρ / (2 Cd² A²) (Pa s²/m⁶) and a laminar klam (Pa s/m³) at
 * small flows (orifice.h), the valve state w being the whole drop ΔP.
 * Otherwise as mrlg_strut_rates. */
int mrlg_strut_rates_orifice(const struct mrlg_strut_prep *p, double kor, double klam, double s,
    double sdot, double w, double X, double P1, int cav, struct mrlg_strut_rates *r);

/* The active-length drop w that goes with a whole valve drop dp, Pa. */
double mrlg_strut_w_of_dp(const struct mrlg_strut *st, double tau_y, double dp);

/* Check that every parameter is finite and physical; -1 and *cause if not. */
int mrlg_strut_check(const struct mrlg_strut *st, char **cause);

/* Evaluate the strut at stroke s (m), stroke rate sdot (m/s), chamber-2
 * pressure P2 (Pa) and transferred volume X (m³) with yield stress tau_y (Pa).
 * Returns 0, or -1 (leaving *e undefined) if the gas or chamber 2 is used up. */
int mrlg_strut_eval(const struct mrlg_strut *st, double s, double sdot, double P2,
    double X, double tau_y, struct mrlg_strut_eval *e);

/* Polytropic gas pressure at gas volume va (m³), Pa. */
double mrlg_strut_gas_pressure(const struct mrlg_strut *st, double va);

/* Work done on the gas compressing it from va0 to va, J (negative if va > va0). */
double mrlg_strut_gas_work(const struct mrlg_strut *st, double va);

/* Extension force at rest Pa0 a2o, N: what must be overcome to deflect the strut. */
double mrlg_strut_preload(const struct mrlg_strut *st);

/* The fraction of v20 left in chamber 2 when the piston is taken to have
 * bottomed.  The continuity equation stiffens as β / v2 when chamber 2
 * empties, so the very end of its stroke cannot be integrated; 0.1 % of
 * the chamber (0.13 mm of the I-23's 130 mm) is the clearance. */
#define MRLG_STRUT_CLEARANCE	1e-3

/* The stroke at which chamber 2 is down to its clearance, m. */
double mrlg_strut_chamber2_limit(const struct mrlg_strut *st);

/* The usable stroke: st->stroke if set, otherwise the stroke at which the
 * incompressible strut would use up the gas (va0 / a2o); in either case no
 * more than mrlg_strut_chamber2_limit. */
double mrlg_strut_stroke_limit(const struct mrlg_strut *st);

/* Fill v with a single-stage valve of total length l, mean diameter d and
 * active fraction alpha (la = alpha l, li = l - la), gap h, viscosity mu. */
void mrlg_strut_valve_set(struct mrlg_valve *v, double l, double d, double alpha,
    double h, double mu);

#endif
