/* geometry.c - Rosenfeld-Wereley optimal valve geometry, stacked in stages. */
#include <config.h>

#include <limits.h>
#include <math.h>

#include "error.h"
#include "geometry.h"

int
mrlg_geometry_solve(struct mrlg_geometry *g, char **cause)
{
	char n[MRLG_ERROR_VALUE], wire[MRLG_ERROR_VALUE], hc[MRLG_ERROR_VALUE];
	double k, disc, layers;

	if (!(g->D > 0 && g->l > 0 && g->h > 0 && g->wire_d > 0 && g->stages >= 1 && g->wraps >= 1))
		return mrlg_error(cause, "geometry needs positive D, l, h, wire, stages and wraps");
	g->wc = g->wraps * g->wire_d;
	k = g->wc + g->h;
	disc = 0.5 * g->D * g->D - k * k;
	if (!isfinite(disc))
		return mrlg_error(cause, "geometry out of range: D = %g m, coil width %s",
		    g->D, mrlg_error_value(wire, g->wc, 1, "m", "m"));
	/* Eq. 6a has a positive root only while wc + h < D / 2. */
	if (disc <= k * k)
		return mrlg_error(cause, "Eq. 6a has no positive root: coil width %.3g mm plus gap "
		    "%.3g mm must be less than D/2 = %.3g mm", g->wc * 1e3, g->h * 1e3, g->D * 500);
	g->ta = 0.5 * (-k + sqrt(disc));	/* Eq. 6a */
	g->tb = 0.5 * g->ta;			/* Eq. 6b */
	g->stage_l = g->l / g->stages;
	g->hc = g->stage_l - 2.0 * g->tb;
	g->d = 2.0 * (g->ta + g->wc + 0.5 * g->h);
	g->la = g->stages * 2.0 * g->tb;
	g->alpha = g->la / g->l;
	g->r_gap = g->ta + g->wc;
	g->housing_t = 0.5 * g->D - (g->r_gap + g->h);
	if (g->hc <= 0)
		return mrlg_error(cause, "no room for a coil: stage length %.3g mm is less than "
		    "the two flanges, 2 tb = %.3g mm", g->stage_l * 1e3, 2e3 * g->tb);
	/* A small tolerance keeps an exact fit (hc = k wire_d) from losing a layer. */
	layers = floor(g->hc / g->wire_d * (1.0 + 1e-12));
	if (layers < 1)
		return mrlg_error(cause, "no room for a coil: coil height %s is less than "
		    "one wire diameter", mrlg_error_value(hc, g->hc, 1e3, "mm", "m"));
	/* The turns are counted in an int. */
	if (!(layers <= INT_MAX / g->wraps))
		return mrlg_error(cause, "%s layers of %s wire in a %s coil are too many turns "
		    "to count", mrlg_error_value(n, layers, 1, "", ""),
		    mrlg_error_value(wire, g->wire_d, 1e3, "mm", "m"),
		    mrlg_error_value(hc, g->hc, 1e3, "mm", "m"));
	g->layers = (int)layers;
	g->turns = g->wraps * g->layers;
	return 0;
}

void
mrlg_geometry_areas(const struct mrlg_geometry *g, double area[3])
{
	double ro = 0.5 * g->D, ri = g->r_gap + g->h;

	area[0] = M_PI * g->ta * g->ta;
	area[1] = 2.0 * M_PI * g->ta * g->tb;
	area[2] = M_PI * (ro * ro - ri * ri);
}

struct mrlg_valve
mrlg_geometry_valve(const struct mrlg_geometry *g, double mu)
{
	struct mrlg_valve v = {
		.b = M_PI * g->d, .h = g->h, .la = g->la, .li = g->l - g->la, .mu = mu,
	};

	return v;
}
