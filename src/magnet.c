/* magnet.c - magnetic circuit, coil resistance, power, voltage, time constant. */
#include <config.h>

#include <math.h>

#include "magnet.h"

double
mrlg_magnet_path(const struct mrlg_geometry *g)
{
	double housing_mid = 0.5 * (g->r_gap + g->h + 0.5 * g->D);
	double radial = housing_mid - 0.5 * g->ta - g->h;

	return 2.0 * (g->hc + g->tb) + 2.0 * radial;
}

void
mrlg_magnet_solve(struct mrlg_magnet *mc, const struct mrlg_geometry *g,
    const struct mrlg_materials *mat, double Bf, double Hf, double resistivity)
{
	double wire_area = 0.25 * M_PI * g->wire_d * g->wire_d;

	mc->Bf = Bf;
	mc->Hf = Hf;
	mc->flux = Bf * M_PI * g->d * g->tb;		/* pole face area π d tb */
	mc->Bs = mc->flux / (M_PI * g->ta * g->ta);	/* critical area π ta² */
	mc->Hs = mrlg_curve_eval(mat->steel_H_of_B, mc->Bs, &mc->Bs_in_data);
	mc->lpath = mrlg_magnet_path(g);
	mc->current = (2.0 * g->h * Hf + mc->Hs * mc->lpath) / g->turns;
	/* Turns sit between the core (radius ta) and the gap (ta + wc). */
	mc->turn_length = 2.0 * M_PI * (g->ta + 0.5 * g->wc);
	mc->R_stage = resistivity * g->turns * mc->turn_length / wire_area;
	mc->power = g->stages * mc->current * mc->current * mc->R_stage;
	mc->v_series = mc->current * mc->R_stage * g->stages;
	mc->v_parallel = mc->current * mc->R_stage;
	mc->L_stage = g->turns * mc->flux / mc->current;
	/* In series n L over n R, in parallel L/n over R/n: the same L/R. */
	mc->tau = mc->L_stage / mc->R_stage;
}

double
mrlg_magnet_current_for(const struct mrlg_geometry *g, const struct mrlg_materials *mat,
    double tau_y)
{
	struct mrlg_magnet mc;
	double H, B;

	if (tau_y <= 0)
		return 0.0;
	H = mrlg_curve_eval(mat->fluid_H_of_tau, tau_y, NULL);
	B = mrlg_curve_eval(mat->fluid_B_of_H, H, NULL);
	mrlg_magnet_solve(&mc, g, mat, B, H, 0.0);
	return mc.current;
}
