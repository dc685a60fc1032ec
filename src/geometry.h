/* geometry.h - the Rosenfeld-Wereley valve geometry (Eq. 6) and its stacking
 * into stages (Figure 6).  Lengths in m. */
#ifndef MRLG_GEOMETRY_H
#define MRLG_GEOMETRY_H

#include "valve.h"

struct mrlg_geometry {
	/* inputs */
	double D;		/* constrained valve diameter */
	double l;		/* constrained total length, all stages */
	double h;		/* gap */
	double wire_d;		/* wire diameter */
	int stages;		/* n */
	int wraps;
	/* results */
	double wc;		/* coil width, wraps x wire diameter */
	double ta;		/* bobbin core radius (Eq. 6a) */
	double tb;		/* flange height (Eq. 6b) */
	double stage_l;		/* length of one stage, l / n */
	double hc;		/* coil height, l / n - 2 tb */
	int layers;		/* wire layers along the coil height */
	int turns;		/* turns per stage, wraps x layers */
	double d;		/* mean valve diameter, 2 (ta + wc + h / 2) */
	double la;		/* active length, n 2 tb */
	double alpha;		/* dimensionless valve length la / l */
	double r_gap;		/* inner radius of the gap, ta + wc */
	double housing_t;	/* radial wall of the housing, D/2 - (ta + wc + h) */
};

/* Solve Eq. 6 for g's inputs and stack the stages.  Returns 0, or -1 with a
 * reason when Eq. 6a has no positive root or there is no room for a coil. */
int mrlg_geometry_solve(struct mrlg_geometry *g, char **cause);

/* The three critical areas of Rosenfeld and Wereley: the core section
 * π ta², the flange cylinder 2π ta tb and the housing annulus, in m². */
void mrlg_geometry_areas(const struct mrlg_geometry *g, double area[3]);

/* The flow path of the valve with viscosity mu, for valve.h. */
struct mrlg_valve mrlg_geometry_valve(const struct mrlg_geometry *g, double mu);

#endif
