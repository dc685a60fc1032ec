/* control.h - semi-active control of the MR strut: the coil as a dynamic
 * element and the laws that command it (issue 10; derivation in mrlg-model(7)).
 *
 * The chain, all of it ODE states of the impact (mrlg_control_rates):
 *	law:	u = current commanded from the measured stroke s and stroke rate ds/dt
 *	delay:	the command seen through the sensor delay d, first-order Padé
 *		e^(-pd) ~ (1 - pd/2) / (1 + pd/2):  dxd/dt = 2 (u - xd) / d,
 *		icmd = clamp(2 xd - u, 0, Imax)  (d = 0: icmd = clamp(u, 0, Imax))
 *	coil:	L di/dt = v - R i, the drive voltage v limited to +-Vsupply:
 *		voltage drive	v = clamp(R icmd, 0, Vsupply) (no reverse voltage),
 *		current driver	v = clamp(Kp e + Ki ∫e, -Vsupply, Vsupply), e = icmd - i,
 *				Kp = L ωc, Ki = R ωc (the PI zero on the coil's pole: a
 *				first-order loop of bandwidth ωc while unsaturated; the
 *				integral is held while the output saturates);
 *		L = 0: an ideal coil, i = icmd.
 *	fluid:	dτ/dt = (τss(i) - τ) / tf, τss the forward chain (coil.h);
 *		tf = 0: τ = τss(i).
 * The valve then sees the yield pressure y = 2 τ la / h.  SI units. */
#ifndef MRLG_CONTROL_H
#define MRLG_CONTROL_H

#include "coil.h"
#include "impact.h"
#include "strut.h"

enum mrlg_control_strategy {
	MRLG_CONTROL_CONSTANT,	/* one τy for the whole impact */
	MRLG_CONTROL_PLATEAU,	/* closed loop on s, ds/dt: the constant-force ideal */
	MRLG_CONTROL_PASSIVE,	/* a fixed turbulent orifice, no MR effect */
	MRLG_CONTROL_NSTRATEGIES
};

enum mrlg_control_driver { MRLG_DRIVER_CURRENT, MRLG_DRIVER_VOLTAGE };

/* The strategy or driver of a name ("constant", "plateau", "passive";
 * "current", "voltage"), or -1. */
int mrlg_control_strategy_parse(const char *name);
int mrlg_control_driver_parse(const char *name);

/* The name of strategy k. */
const char *mrlg_control_strategy_name(int k);

/* The extra ODE states of a controlled impact. */
enum { MRLG_CTL_I, MRLG_CTL_INT, MRLG_CTL_TAU, MRLG_CTL_DELAY, MRLG_CTL_DIFF, MRLG_CTL_NX };

/* The time constant of the law's differentiator of the stroke rate, s:
 * the measured stroke acceleration is (ds/dt - xf) / TD, dxf/dt = the same
 * (a first-order "dirty" derivative, as a real one is filtered). */
#define MRLG_CONTROL_DIFF_TIME 1e-3

/* The horizon over which the law extrapolates a rising stroke rate to the
 * drop mass's speed, s (see mrlg_control_law).  The hand-over's own time
 * constant, tyre compliance times the valve's zero-field damping, is about
 * 20 ms on the I-23 at break-out; 40 ms was chosen on its worst case
 * (peak 14.34 kN, against 14.46 kN at 20 ms and 15.08 kN at 10 ms). */
#define MRLG_CONTROL_HANDOVER 40e-3

struct mrlg_control {
	enum mrlg_control_strategy strategy;	/* PLATEAU or PASSIVE (CONSTANT needs none) */
	double kor;		/* PASSIVE: the orifice's ρ / (2 Cd² A²), Pa s²/m⁶ (orifice.h) */
	double klam;		/* PASSIVE: its laminar term at small flows, Pa s/m³ (orifice.h) */
	enum mrlg_control_driver driver;
	double V_supply;	/* supply voltage limit, V (> 0; HUGE_VAL: unlimited) */
	double I_max;		/* the driver's current limit, A */
	double R, L;		/* coil resistance (ohm) and inductance (H; 0: ideal) */
	double w_loop;		/* bandwidth ωc of the PI current loop, rad/s */
	double delay;		/* sensor delay d, s (0: none) */
	double t_fluid;		/* fluid response time tf, s (0: instant) */
	const struct mrlg_coil_map *map;	/* τss(i) of the valve */
	/* What the plateau law knows of the gear: its design values, not the
	 * state of the run (see mrlg_control_setup). */
	double mp;		/* drop mass, kg */
	double W;		/* mp g - L, N */
	double s_target;	/* stroke the law aims to stop in, m */
	double Pa0, va0, a2o, a2i, gas_m;	/* gas spring, SI */
	double ka, ki;		/* valve slot resistances, Pa s/m³ */
	double h_2la;		/* h / (2 la): yield stress per yield pressure */
};

/* Fill the plateau law's model of strut st and impact ip, aiming at the
 * fraction stroke_use of the usable stroke; the coil and driver fields are
 * the caller's to set. */
void mrlg_control_setup(struct mrlg_control *c, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double stroke_use);

/* The plateau law: the current commanded at measured stroke s (m), stroke
 * rate sdot (m/s) and its measured rate sddot (m/s², the differentiator's),
 * before the delay and the driver's limit, A: the current whose yield
 * stress holds the level (mrlg_control_level) at the stroke rate sdot, or,
 * while it still rises (the tyre is still handing the drop mass's motion
 * to the strut, so sdot is not yet its speed), at sdot + T sddot with T =
 * MRLG_CONTROL_HANDOVER; none in rebound. */
double mrlg_control_law(const struct mrlg_control *c, double s, double sdot, double sddot);

/* The strut force level the law holds at (s, sdot): the constant force that
 * absorbs ½ mp sdot² + W (se - s) between s and se, se the target stroke or
 * where the gas alone reaches that force if sooner, N. */
double mrlg_control_level(const struct mrlg_control *c, double s, double sdot);

/* The states at first contact (no current, nothing in the loop). */
void mrlg_control_init(const struct mrlg_control *c, double x[MRLG_CTL_NX]);

/* The current in the coil and the yield stress the valve sees now, from the
 * states x and the measurements (s, sdot): τ (Pa) returned, *I (A). */
double mrlg_control_tau(const struct mrlg_control *c, const double x[MRLG_CTL_NX],
    double s, double sdot, double *I);

/* The rates of the states dx and of the yield stress *taudot (Pa/s), given
 * the stroke's acceleration sddot (m/s²: the rate of the law's own command
 * along the motion, needed when neither the coil nor the fluid lags); *v
 * the drive voltage (V). */
void mrlg_control_rates(const struct mrlg_control *c, const double x[MRLG_CTL_NX],
    double s, double sdot, double sddot, double dx[MRLG_CTL_NX], double *taudot, double *v);

/* The ideal bound: the least peak strut force that can stop impact ip on
 * strut st within the fraction stroke_use of its usable stroke, all the
 * kinetic energy ½ (mp + mw) V² and the work of weight less lift over the
 * drop mass's travel taken up by a constant strut force F (or the gas force
 * where that is higher) and by the tyre at Ft = F + mw g.  *stroke (may be
 * NULL) gets the stroke used, m.  Returns F, N. */
double mrlg_control_bound(const struct mrlg_strut *st, const struct mrlg_impact_params *ip,
    double stroke_use, double *stroke);

#endif
