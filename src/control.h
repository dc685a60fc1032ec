/* control.h - semi-active control of the MR strut: the coil as a dynamic
 * element and the laws that command it (issue 10; derivation in mrlg-model(7)).
 *
 * The controller is digital: every MRLG_CONTROL_SAMPLE_TIME it samples the
 * stroke s, the stroke rate ds/dt and the strut force Fs, updates its own
 * states (mrlg_control_sample) and sets the command it then holds until the
 * next sample (zero-order hold).  The rest of the chain is continuous, ODE
 * states of the impact (mrlg_control_rates):
 *	law:	u = current commanded, held between samples (mrlg_control_law)
 *	delay:	the command seen through the sensor delay d, first-order Padé
 *		e^(-pd) ~ (1 - pd/2) / (1 + pd/2):  dxd/dt = 2 (u - xd) / d,
 *		icmd = lim(2 xd - u, 0, Imax)  (d = 0: icmd = lim(u, 0, Imax))
 *	coil:	L di/dt = v - R i, the drive voltage v limited to +-Vsupply:
 *		voltage drive	v = lim(R icmd, Vsupply) (no reverse voltage),
 *		current driver	v = lim(Kp e + Ki ∫e, +-Vsupply), e = icmd - i,
 *				Kp = L ωc, Ki = R ωc (the PI zero on the coil's pole: a
 *				first-order loop of bandwidth ωc while unsaturated;
 *				anti-windup by back-calculation, d∫e/dt = e - (vu - v) / R);
 *		L = 0: an ideal coil, i = icmd.
 *	fluid:	dτ/dt = (τss(i) - τ) / tf, τss the forward chain (coil.h);
 *		tf = 0: τ = τss(i).
 * The valve then sees the yield pressure y = 2 τ la / h.  SI units.
 *
 * Every limit "lim" above, and every switch of the law, is rounded into a
 * continuously differentiable corner (control.c says how wide): the closed
 * loop then has no corner sharp enough for the step-size control to chatter
 * on, and its results do not hinge on the last bit of the input. */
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

/* The extra ODE states of a controlled impact: coil current, the PI
 * driver's integral, the lagging yield stress and the delayed command (the
 * last: without a delay it is neither read nor written, and a caller may
 * carry only the MRLG_CTL_DELAY states before it). */
enum { MRLG_CTL_I, MRLG_CTL_INT, MRLG_CTL_TAU, MRLG_CTL_DELAY, MRLG_CTL_NX };

/* The controller's sample period, s (2 kHz: with the command looking one
 * period ahead the least of 1, 2 and 5 kHz at which the ideal coil keeps
 * an efficiency of 0.95, mrlg-model(7); the wheel's 270-560 Hz ringing is
 * below its 1 kHz Nyquist frequency). */
#define MRLG_CONTROL_SAMPLE_TIME 5e-4

/* What the sampled controller holds between samples: the stroke rate
 * through its sensor's filter, the drop mass's travel and speed as its
 * observer has them, the level the law holds, and the command. */
struct mrlg_control_held {
	double rate;		/* filtered stroke rate, m/s */
	double pos, speed;	/* the observer's drop-mass travel (m) and speed (m/s) */
	double level;		/* the strut force level held, N */
	double want;		/* the level the last sample's measurements called for, N */
	double reach;		/* 0-1: the plateau has been within the valve's reach */
	double u;		/* the current commanded, A (the law's, before the delay) */
};

/* The time constant of the first-order filter on the stroke rate that the
 * valve's inversion uses, s (it keeps the wheel's 270-560 Hz ringing out of
 * the command, which the current driver would otherwise chase). */
#define MRLG_CONTROL_RATE_TIME 3e-3

/* The drop mass's speed observer (mrlg-model(7)): its bandwidth, rad/s,
 * and damping ratio.  Its travel as measured (the stroke plus the tyre's
 * deflection at the strut force, the wheel's inertia neglected) is off by
 * about 1 mm while the wheel rings, which a faster observer turns into
 * speed; a slower one corrects the speed assumed at contact too late in
 * the 120 ms stroke.  20 Hz was chosen on the worst case and the envelope
 * at 1.5 m/s (worst case +3.9 % over the bound with 20 Hz; +6.1 % at 25,
 * +4.2 % at 15 Hz with 1.5 m/s then 14 % over its bound). */
#define MRLG_CONTROL_OBSERVER_W (2.0 * M_PI * 20.0)
#define MRLG_CONTROL_OBSERVER_ZETA 0.7

/* The time constant with which the held level follows the level the
 * measurements call for (mrlg_control_level), s (3 ms: at 1 ms the level
 * follows the observer's ringing, +4.7 % over the bound at the worst case). */
#define MRLG_CONTROL_LEVEL_TIME 3e-3

/* The stroke rate over which the field fades out as the strut turns into
 * rebound, m/s (no field in rebound; a ramp, not a switch). */
#define MRLG_CONTROL_V_FADE 1e-2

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
	double mwg;		/* wheel weight mw g, N */
	double tyre_c, tyre_r;	/* tyre law Ft = c zw^r */
	double F_top;		/* the gas force at the target stroke, N */
	double v_contact;	/* drop mass's speed the observer starts from at first
				 * contact, m/s: the sink speed the aircraft measures
				 * as it touches down (its radio altimeter's rate or
				 * inertial vertical speed; mrlg_control_setup takes
				 * the impact's, 0: the gear assumes it at rest) */
};

/* Fill the plateau law's model of strut st and impact ip, aiming at the
 * fraction stroke_use of the usable stroke, the observer starting from ip's
 * sink speed (measured at touchdown); the coil and driver fields are the
 * caller's to set. */
void mrlg_control_setup(struct mrlg_control *c, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double stroke_use);

/* The plateau law: the current commanded at stroke s (m) and filtered
 * stroke rate sdot (m/s) while the law holds the strut force level F (N),
 * before the delay and the driver's limit, A: the current whose yield stress
 * makes the valve drop what F needs over the gas force at the stroke rate
 * sdot (at rest: it holds the strut until the force reaches F), faded out
 * as the stroke turns into rebound. */
double mrlg_control_law(const struct mrlg_control *c, double s, double sdot, double F);

/* The plateau level at stroke s for the energy K (J) of the drop mass,
 * N: the constant strut force F that takes up K by the end of the stroke
 * se with the tyre brought to F + mw g on the way,
 *	(F - W)(se - s) = K + (W + mw g) zw(F) - Et(F),
 * zw and Et the tyre's deflection and stored energy at F + mw g, se the
 * target stroke or where the gas alone reaches F if sooner (HUGE_VAL at or
 * past the target). */
double mrlg_control_level(const struct mrlg_control *c, double s, double K);

/* The energy K of the books above that the measurements give now, J:
 * ½ mp v² - (W + mw g) zw + Et(zw) with the drop mass moving at v and the
 * tyre at the measured strut force Fs plus mw g (the wheel's inertia
 * neglected; on a plateau, with the tyre at F, the level is then the one
 * that absorbs ½ mp v² + W (se - s)).  The law takes v from its observer. */
double mrlg_control_energy(const struct mrlg_control *c, double v, double Fs);

/* The states at first contact (no current, nothing in the loop) and the
 * controller's first sample (the observer's drop mass at rest travel-wise
 * and at v_contact, the held level that of the gear at rest,
 * mrlg_control_level(0, 0), and its command at rest, none if the plateau
 * that v_contact calls for is out of the valve's reach, see below). */
void mrlg_control_init(const struct mrlg_control *c, double x[MRLG_CTL_NX],
    struct mrlg_control_held *hd);

/* One sample of the controller at stroke s, stroke rate sdot and strut
 * force Fs (the chamber pressures' P1 a2o + (P2 - P1) a2i, as transducers
 * on the gear measure it): all the law measures.  Its filter, observer and
 * level advance by one sample period and *hd gets the command to hold: the
 * law's at the stroke and filtered rate extrapolated one period ahead, or
 * none until the level is within the valve's reach: above its zero-field
 * force at the stroke rate the drop mass's speed will give once the tyre
 * is at the level (mrlg-model(7)). */
void mrlg_control_sample(const struct mrlg_control *c, struct mrlg_control_held *hd,
    double s, double sdot, double Fs);

/* The current in the coil and the yield stress the valve sees now, from the
 * states x and the command held: τ (Pa) returned, *I (A). */
double mrlg_control_tau(const struct mrlg_control *c, const struct mrlg_control_held *hd,
    const double x[MRLG_CTL_NX], double *I);

/* The rates of the states dx and of the yield stress *taudot (Pa/s) under
 * the command held; *v the drive voltage (V). */
void mrlg_control_rates(const struct mrlg_control *c, const struct mrlg_control_held *hd,
    const double x[MRLG_CTL_NX], double dx[MRLG_CTL_NX], double *taudot, double *v);

/* The ideal bound: the least peak strut force that can stop impact ip on
 * strut st within the fraction stroke_use of its usable stroke, all the
 * kinetic energy ½ (mp + mw) V² and the work of weight less lift over the
 * drop mass's travel taken up by a constant strut force F (or the gas force
 * where that is higher) and by the tyre at Ft = F + mw g.  *stroke (may be
 * NULL) gets the stroke used, m.  Returns F, N. */
double mrlg_control_bound(const struct mrlg_strut *st, const struct mrlg_impact_params *ip,
    double stroke_use, double *stroke);

#endif
