/* coil.h - the valve's coil in both directions: the forward chain current ->
 * field -> yield stress, the exact inverse of mrlg_magnet_current_for, and a
 * table of it for the impact's hot loop (seed §3.3, Table 2).
 *
 * The backward chain (magnet.h) is τy -> Hf (fluid curve) -> Bf -> Bs = Φ/(π ta²)
 * -> Hs (steel curve) -> I = (2 h Hf + Hs lpath) / N, increasing in τy.  The
 * forward chain solves that same chain for τy at a given I, so the two are
 * inverses of each other to the root solver's tolerance, not two separate
 * interpolations that agree only roughly.  Currents in A, stresses in Pa. */
#ifndef MRLG_COIL_H
#define MRLG_COIL_H

#include "geometry.h"
#include "material.h"

/* The operating point of the valve at one coil current. */
struct mrlg_coil_point {
	double I;	/* coil current, A */
	double tau_y;	/* yield stress in the gap, Pa */
	double Hf, Bf;	/* fluid field strength (A/m) and flux density (T) */
	double Bs;	/* flux density in the steel, T */
};

/* The operating point of geometry g at current I >= 0 (A): τy solved from
 * mrlg_magnet_current_for(τy) = I to 1e-13 relative.  Returns 0, or -1 with
 * *cause when I is negative or not finite. */
int mrlg_coil_forward(const struct mrlg_geometry *g, const struct mrlg_materials *mat,
    double I, struct mrlg_coil_point *pt, char **cause);

/* Points of the coil table: τy(I) on a uniform grid of currents. */
#define MRLG_COIL_MAP_N 257

/* τy(I) of one valve for the impact's right-hand side: the forward chain at
 * MRLG_COIL_MAP_N currents from 0 to I_top, joined by monotone cubic Hermite
 * pieces (Fritsch-Carlson).  Above I_top it is held at τy(I_top).  The
 * inverse I(τy) is tabulated the same way on a uniform grid of yield
 * stresses, for the first guess of the exact inverse (mrlg_coil_map_current). */
struct mrlg_coil_map {
	double I_top;			/* A */
	double dI;			/* grid step, A */
	double tau[MRLG_COIL_MAP_N];	/* τy at I = k dI, Pa */
	double slope[MRLG_COIL_MAP_N];	/* dτy/dI there, Pa/A */
	double dtau;			/* grid step of the inverse, Pa */
	double cur[MRLG_COIL_MAP_N];	/* the inverse: I at τy = tau[0] + k dtau, A */
	double cslope[MRLG_COIL_MAP_N];	/* dI/dτy there, A/Pa */
	double R;			/* coil resistance, stages in series, ohm */
	double L;			/* coil inductance N Φ / I at τy,max, series, H */
};

/* Fill map for geometry g up to current I_top > 0 (A), with R and L from the
 * circuit at tau_y_max (Table 2's values; resistivity in ohm m).  Returns 0,
 * or -1 with *cause. */
int mrlg_coil_map_init(struct mrlg_coil_map *map, const struct mrlg_geometry *g,
    const struct mrlg_materials *mat, double tau_y_max, double resistivity,
    double I_top, char **cause);

/* τy at current I (A; |I| is used: the fluid does not know the field's sign),
 * and, if slope is not NULL, dτy/d|I| there. */
double mrlg_coil_map_tau(const struct mrlg_coil_map *map, double I, double *slope);

/* The current in [0, I_top] whose τy is tau (Pa), the table's own inverse
 * (so mrlg_coil_map_tau of it gives tau back to 1e-12); I_top above the table. */
double mrlg_coil_map_current(const struct mrlg_coil_map *map, double tau);

#endif
