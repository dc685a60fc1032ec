/* figures.h - the data behind the report's figures that the design flow does
 * not keep: the preliminary valve of §4.2, its gap at the (ΔPmax, Qmax)
 * target, and the pressure/flow characteristics of Figure 9. */
#ifndef MRLG_FIGURES_H
#define MRLG_FIGURES_H

#include <stddef.h>

#include "case.h"
#include "valve.h"

/* The preliminary single-stage valve of steps A-E (§4.2): total length l,
 * mean diameter d and active fraction α of case c's [preliminary], gap h. */
struct mrlg_valve mrlg_preliminary_valve(const struct mrlg_case *c, double h);

/* The gap in case c's [h_min, h_max] at which the preliminary valve gives
 * the pressure drop dp at flow q and τy,max (quasi-steady).  Returns 0, or
 * -1 with *cause if no gap in the bracket does. */
int mrlg_preliminary_gap(const struct mrlg_case *c, double q, double dp, double *h,
    char **cause);

/* n >= 2 points of valve v's characteristic at yield stress tau_y: q[i]
 * from 0 to q_max evenly, dp[i] = ΔP(q[i]) (Pa; Figure 9). */
void mrlg_pq_curve(const struct mrlg_valve *v, double tau_y, double q_max, size_t n,
    double *q, double *dp);

#endif
