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

struct mrlg_orifice_result {
	double A;		/* the area of least peak strut force, m² */
	double Fs_max;		/* that peak force, N */
	unsigned evals;		/* impact runs used */
};

/* Tune the orifice of strut st (its MR valve is not used) for impact ip
 * (ip->control is ignored): the area in [MRLG_ORIFICE_A_MIN, _MAX] that
 * minimises the peak strut force of the run to its first rebound, to 1e-4
 * relative in A; runs that bottom or chatter are kept out of the optimum.  ws is the caller's.  0, or -1 and *cause
 * when every area bottoms the strut. */
int mrlg_orifice_tune(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double rho, double Cd,
    struct mrlg_orifice_result *res, char **cause);

#endif
