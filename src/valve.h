/* valve.h - the quasi-steady MR valve: Buckingham's equation for Bingham
 * plastic flow between parallel plates over the active length, in series with
 * Newtonian slot flow over the inactive length (seed §3.1, §3.3).
 *
 * The annular gap is unrolled into plates of width b = π d.  Pressures in Pa,
 * flows in m³/s, lengths in m.  Both directions are exact (no lookup table)
 * and odd in their first argument, so rebound flow is the mirror of
 * compression flow. */
#ifndef MRLG_VALVE_H
#define MRLG_VALVE_H

struct mrlg_valve {
	double b;	/* mean annular circumference π d, m */
	double h;	/* valve gap height, m */
	double la;	/* active (magnetised) length, m */
	double li;	/* inactive length, m */
	double mu;	/* plastic viscosity μ, Pa s */
	double K;	/* minor (entrance + exit) loss coefficient Kin + Kout, - (0: none) */
	double rho;	/* fluid density, kg/m³ (for the minor losses) */
};

/* The minor losses add ½ ρ K (Q / (b h))² to every drop (Q|Q| with the sign
 * of the flow).  With K = 0 every function below computes exactly what it
 * did without them. */

/* The minor-loss coefficient km of ΔP = km Q|Q|, Pa s²/m⁶ (0 when K = 0). */
double mrlg_valve_minor(const struct mrlg_valve *v);

/* Pressure drop needed to pass flow q at yield stress tau_y (Pa). */
double mrlg_valve_dp(const struct mrlg_valve *v, double q, double tau_y);

/* Flow passed under pressure drop dp at yield stress tau_y: zero while
 * |dp| is at or below the yield pressure; relative accuracy better than 1e-12. */
double mrlg_valve_q(const struct mrlg_valve *v, double dp, double tau_y);

/* Yield pressure 2 τy la / h: the drop the plug holds without flowing. */
double mrlg_valve_yield_dp(const struct mrlg_valve *v, double tau_y);

/* Control ratio λ = ΔP(q, τy,max) / ΔP(q, 0) (Eq. 7). */
double mrlg_valve_control_ratio(const struct mrlg_valve *v, double q, double tau_y_max);

/* Reynolds number ρ Q / (μ b) (Eq. 8). */
double mrlg_valve_reynolds(const struct mrlg_valve *v, double q, double rho);

#endif
