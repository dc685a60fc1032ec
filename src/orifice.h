/* orifice.h - the passive strut an MR gear is compared with: the MR valve
 * replaced by a fixed orifice with turbulent losses, ΔP = ρ Q|Q| / (2 Cd² A²)
 * (no metering pin: one area for the whole stroke), its area tuned to the
 * least peak strut force of the worst case.  SI units. */
#ifndef MRLG_ORIFICE_H
#define MRLG_ORIFICE_H

#include "control.h"
#include "impact.h"

/* At small flows an orifice's loss is not turbulent but laminar (linear in
 * Q); without that the conductance of Q|Q| is infinite at Q = 0 and the
 * strut's pressure would relax infinitely fast at every reversal of the
 * flow.  The drop is taken as kor Q|Q| + klam Q with klam = kor Q_LAM, so the
 * turbulent law holds above Q_LAM (0.5 % of the I-23 worst case's flow). */
#define MRLG_ORIFICE_Q_LAM 1e-5	/* m³/s */

/* The loss coefficient kor of ΔP = kor Q|Q| for density rho (kg/m³),
 * discharge coefficient Cd and area A (m²), Pa s²/m⁶. */
double mrlg_orifice_k(double rho, double Cd, double A);

/* Fill c as the passive orifice of area A (the other fields zeroed): kor
 * and klam = kor MRLG_ORIFICE_Q_LAM. */
void mrlg_orifice_control(struct mrlg_control *c, double rho, double Cd, double A);

/* The orifice areas the tuning searches, m²: log-spaced, 1 mm² to 300 mm². */
#define MRLG_ORIFICE_A_MIN 1e-6
#define MRLG_ORIFICE_A_MAX 3e-4

/* The options of the tuning's runs in o: the defaults, to the first
 * rebound, with at most 20 000 steps (a run that long rings on a soft
 * orifice and counts as a too large area) and the exponential Cash-Karp
 * stepper, "expo" (impact-expo.c): the orifice's drop relaxes within
 * microseconds near every reversal of the flow, which holds Cash-Karp's
 * steps there, and the runs need only the peak force and its time. */
void mrlg_orifice_run_opts(struct mrlg_impact_opts *o);

/* The area whose orifice drops (F - Pa0 a2o) / a2i at flow Q (m³/s): the
 * strut st's force F (N) with the gas at its preload, the first guess of
 * the tuning (F the ideal bound, Q the worst case's peak flow), m². */
double mrlg_orifice_estimate(const struct mrlg_strut *st, double F, double Q, double rho,
    double Cd);

struct mrlg_orifice_result {
	double A;		/* the area of least peak strut force, m² */
	double Fs_max;		/* that peak force, N */
	double A0;		/* the first guess (mrlg_orifice_estimate), m² */
	unsigned evals;		/* impact runs used */
	unsigned long steps;	/* their steps */
};

/* Tune the orifice of strut st (its MR valve is not used) for impact ip
 * (ip->control is ignored): the area in [MRLG_ORIFICE_A_MIN, _MAX] that
 * minimises the peak strut force of the compression stroke.  That peak is
 * either at the peak flow (a small orifice; it falls as A grows) or at the
 * end of the stroke (a large one; it rises): the least is the kink where
 * the two meet, found to 1e-4 relative in A (the final bracket's width on
 * ln A) from the estimate at the ideal bound's force and flow Q (the worst
 * case's peak flow, m³/s; 0: a2i Vsink), bracketed by where the peak falls,
 * then by false position on the difference of the two peaks, which each
 * run gives (kink.h).  Each run goes to the first rebound: a soft orifice
 * lets the stroke stop and go on, its peak then later.  A run that bottoms
 * or fails counts as a too large orifice.  ws is the caller's.  0, or -1
 * and *cause when every run bottoms the strut. */
int mrlg_orifice_tune(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double rho, double Cd, double Q,
    struct mrlg_orifice_result *res, char **cause);

#endif
