/* impact.h - the landing impact of the MR landing gear (seed §3.2, Eqs. 1-5).
 *
 * z is positive downward from the first tyre contact.  The gear falls at
 * Vsink onto the tyre as one rigid body (Eq. 4) until its acceleration falls
 * to the break-out value of Eq. 5; then the drop mass and the wheel move
 * apart on the strut (Eqs. 1, 2) with the compressible MR strut of strut.h.
 * A strut that comes back to full extension while extending locks again:
 * the top-out stop is a perfectly inelastic contact, the two masses take
 * their common momentum and move as one body, and the stop lets go when its
 * reaction falls to zero (which for the strut at rest is Eq. 5 again).
 *
 * By default a run ends after the first rebound: when, after the compression
 * stroke, the tyre leaves the ground or the drop mass stops rising, or at the
 * time limit, whichever comes first.  Runs that bottom the strut, run out
 * of steps or fail to integrate end with -1 and a cause naming the time.
 *
 * Integration is the engine's own Cash-Karp 5(4) stepper (the same method
 * and arithmetic as GSL's rkck, chosen by measurement, see impact-step.c
 * and mrlg-model(7)) with its own step control; a run it has not finished
 * in 20 000 steps is stiff (a wide gap: the valve drop relaxes in
 * microseconds) and goes on with GSL's linearly implicit bsimp (see
 * impact.c, res->t_stiff).  Events are located on the steps by cubic
 * Hermite interpolation and a bracketing root solve.  SI units throughout. */
#ifndef MRLG_IMPACT_H
#define MRLG_IMPACT_H

#include <stddef.h>

#include "strut.h"

struct mrlg_control;

struct mrlg_impact_params {
	double mp;	/* drop (aircraft) mass, kg */
	double mw;	/* wheel and tyre mass, kg */
	double lift;	/* lift L, N */
	double vsink;	/* sink velocity Vsink at first contact, m/s */
	double c;	/* tyre constant c in Ft = c zw^r, N/m^r */
	double r;	/* tyre exponent r, - */
	double g;	/* gravity, m/s² (9.81) */
	double tau_y;	/* MR yield stress, held constant through the run, Pa */
	/* NULL: tau_y constant, the seed's model.  Else the semi-active law or
	 * the passive orifice of control.h, whose states join the run's. */
	const struct mrlg_control *control;
};

/* How a run ends. */
enum mrlg_impact_end {
	MRLG_IMPACT_END_REBOUND,	/* after the first rebound: lift-off, apex or t_max */
	MRLG_IMPACT_END_STROKE,		/* at the end of the compression stroke */
	MRLG_IMPACT_END_TIME,		/* at t_max only */
};

/* The loosest relative tolerance an impact run accepts (the schema's maximum
 * of solver.rtol too). */
#define MRLG_IMPACT_RTOL_MAX 1e-2

struct mrlg_impact_opts {
	double rtol;		/* relative (and scaled absolute) tolerance; 1e-6 */
	double t_max;		/* time limit, s; 1 */
	unsigned long max_steps;	/* step limit; 100000 */
	enum mrlg_impact_end end;	/* MRLG_IMPACT_END_REBOUND */
	int series;		/* non-zero: keep the time series (one row per step) */
	const char *method;	/* stepper: "rkck" (NULL, the engine's own, going on with
				 * "bsimp" when stiff), or GSL odeiv2's "gsl-rkck",
				 * "rk8pd", "rkf45", "rk4", "rk2", "bsimp" */
};

/* One row of the time series; z positive downward. */
struct mrlg_impact_sample {
	double t;	/* time from first contact, s */
	double zp;	/* drop-mass displacement, m */
	double zw;	/* wheel displacement (tyre deflection when > 0), m */
	double s;	/* strut stroke zp - zw, m */
	double sdot;	/* stroke rate, m/s */
	double Fs;	/* strut force, N */
	double Ft;	/* tyre force, N */
	double P1;	/* chamber-1 (gas) pressure, Pa */
	double P2;	/* chamber-2 pressure, Pa */
	double dP;	/* valve pressure drop P2 - P1, Pa */
	double Q;	/* valve flow, m³/s */
	double acc;	/* drop-mass acceleration d²zp/dt², m/s² (negative decelerating) */
	double I;	/* coil current under ip->control's plateau law, A (else 0) */
	double tau_y;	/* yield stress in the gap, Pa (ip->tau_y; 0 for the orifice) */
	double V;	/* drive voltage of the coil, V (0 without the plateau law) */
	double Re;	/* Reynolds number of the gap flow, ρ |Q| / (μ b) (Eq. 8; 0 for the
			 * passive orifice, which has no gap) */
};

/* Why a successful run stopped. */
enum mrlg_impact_stop {
	MRLG_IMPACT_STOP_REBOUND,	/* top of the first rebound */
	MRLG_IMPACT_STOP_LIFTOFF,	/* the tyre left the ground after the stroke */
	MRLG_IMPACT_STOP_STROKE,	/* end of the compression stroke */
	MRLG_IMPACT_STOP_TIME,		/* t_max reached */
};

struct mrlg_impact_result {
	/* Metrics; times from first contact. */
	double Fs_max;		/* peak strut force, N */
	double t_Fs_max;	/* its time, s */
	double s_Fs_max;	/* the stroke then, m */
	double Ft_max;		/* peak tyre force (largest on the steps), N */
	double s_max;		/* maximum stroke, m */
	double t_s_max;		/* end of the compression stroke, s (-1 if not reached) */
	double s_stop;		/* the stroke then, m (-1): below s_max when the stroke went on */
	double decel_max;	/* peak deceleration of the drop mass, in g */
	double Q_max;		/* peak valve flow, m³/s */
	double dP_Qmax;		/* valve pressure drop at Q_max, Pa */
	double t_Qmax;		/* time of Q_max, s */
	double td;		/* break-out (first strut deflection) time, Eq. 5, s */
	double t_topout;	/* first return to full extension, s (-1: none) */
	double t_liftoff;	/* first time the tyre leaves the ground, s (-1: none) */
	double t_end;		/* end of the run, s */
	double P2_min;		/* lowest chamber-2 pressure (MRLG_STRUT_PV when it cavitates), Pa */
	double t_cav;		/* first time chamber 2 cavitates, s (-1: never) */
	double t_stiff;		/* time the run went on with the stiff stepper, s (-1: never) */
	double eta;		/* strut efficiency ∫Fs ds / (Fs,max s_max), compression stroke */
	double E_impact;	/* kinetic energy at first contact ½ (mp + mw) Vsink², J */
	double E_absorbed;	/* ∫Fs ds over the compression stroke, J */
	double E_dissipated;	/* valve (and seal-friction) dissipation ∫ (Q dP + Ff ds/dt) dt, J */
	double E_strut;		/* work of Fs on the strut over the run, J */
	double E_gas;		/* work stored in the gas at the end, J */
	double E_fluid;		/* fluid work ∫ P2 (a2i ds/dt - Q) dt over the run, J (compression) */
	double E_topout;	/* kinetic energy lost in top-out locks, J */
	double E_residual;	/* E_strut - E_dissipated - E_gas - E_fluid, J */
	double I_max;		/* peak coil current under the plateau law, A (else 0) */
	double P_coil_max;	/* peak power into the coil, max of V I, W (else 0) */
	enum mrlg_impact_stop stop;	/* why the run stopped */
	int bottomed;		/* 1: the run failed because the strut bottomed */
	/* Work counts. */
	unsigned long nsteps;	/* accepted steps */
	unsigned long nrejected;	/* rejected step attempts */
	unsigned long nrhs;	/* right-hand-side evaluations */
	unsigned long nevents;	/* located events */
	/* The time series when opts->series is set: owned by the result. */
	struct mrlg_impact_sample *series;
	size_t n;		/* rows in series */
	size_t alloc;		/* rows allocated */
};

/* Opaque, caller-owned workspace; one per thread for repeated runs. */
struct mrlg_impact_ws;

/* Check that every parameter is finite and physical; -1 and *cause if not. */
int mrlg_impact_params_check(const struct mrlg_impact_params *ip, char **cause);

/* Fill opts with the defaults above (metrics only, no time series). */
void mrlg_impact_opts_default(struct mrlg_impact_opts *opts);

/* A new workspace, or NULL when out of memory; free with mrlg_impact_ws_free. */
struct mrlg_impact_ws *mrlg_impact_ws_new(void);

/* Free a workspace (NULL is allowed). */
void mrlg_impact_ws_free(struct mrlg_impact_ws *ws);

/* Zero a result so that it can be passed to mrlg_impact_run and freed. */
void mrlg_impact_result_init(struct mrlg_impact_result *res);

/* Free the time series a result holds and zero it; the struct itself is the caller's. */
void mrlg_impact_result_free(struct mrlg_impact_result *res);

/* Simulate one impact (opts NULL: defaults).  res must have been initialised;
 * its series is reused and grown.  Returns 0 when the run ends as opts->end
 * says, or at the time limit t_max (res->stop is then MRLG_IMPACT_STOP_TIME:
 * the time limit is an end, not a failure); -1 with *cause when the
 * parameters are bad, the strut bottoms, the step limit is reached, or the
 * integration fails.  The metrics describe the run up to where it stopped
 * and contain no NaN or infinity. */
int mrlg_impact_run(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, const struct mrlg_impact_opts *opts,
    struct mrlg_impact_result *res, char **cause);

/* The critical acceleration of Eq. 5, m/s²: the rigid gear breaks out when
 * its acceleration falls to this value. */
double mrlg_impact_breakout_acc(const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip);

#endif
