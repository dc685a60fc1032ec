/* magnet.h - the valve's magnetic and electric circuit (§3.3, §4.3).
 *
 * The path, per stage: flux Φ = Bf π d tb crosses the gap at each of the two
 * poles (2 h Hf of magnetomotive force) and closes through the steel, where
 * the equal critical areas of Eq. 6 carry Bs = Φ / (π ta²) everywhere; Hs
 * comes from the steel's B-H curve and acts over the mean steel path (see
 * mrlg_magnet_path).  Kirchhoff: N I = 2 h Hf + Hs lpath. */
#ifndef MRLG_MAGNET_H
#define MRLG_MAGNET_H

#include "geometry.h"
#include "material.h"

struct mrlg_magnet {
	double Bf, Hf;		/* fluid operating point, T and A/m */
	double flux;		/* Φ per stage, Wb */
	double Bs, Hs;		/* steel operating point, T and A/m */
	int Bs_in_data;		/* 0: Bs lies beyond the steel curve's data */
	double lpath;		/* mean steel path length per stage, m */
	double current;		/* I, A */
	double turn_length;	/* mean length of one turn, m */
	double R_stage;		/* coil resistance of one stage, ohm */
	double power;		/* all stages, W */
	double v_series;	/* supply voltage, stages in series, V */
	double v_parallel;	/* supply voltage, stages in parallel, V */
	double L_stage;		/* inductance N Φ / I of one stage, H */
	double tau;		/* time constant L / R at constant voltage, s */
};

/* Mean steel path of one stage, m: axially through core and housing between
 * the flange mid-planes, 2 (hc + tb), and radially through both flanges from
 * the core's mid-radius ta/2 to the housing's mid-radius, less the gap. */
double mrlg_magnet_path(const struct mrlg_geometry *g);

/* Solve the circuit of geometry g for the fluid operating point (Bf, Hf).
 * resistivity in ohm m. */
void mrlg_magnet_solve(struct mrlg_magnet *mc, const struct mrlg_geometry *g,
    const struct mrlg_materials *mat, double Bf, double Hf, double resistivity);

/* Current that yields tau_y in the fluid of geometry g, from the fluid curve. */
double mrlg_magnet_current_for(const struct mrlg_geometry *g, const struct mrlg_materials *mat,
    double tau_y);

#endif
