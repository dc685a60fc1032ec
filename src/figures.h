/* figures.h - the data behind the report's figures that the design flow does
 * not keep: the pressure/flow characteristics of Figure 9. */
#ifndef MRLG_FIGURES_H
#define MRLG_FIGURES_H

#include <stddef.h>

#include "design.h"
#include "valve.h"

/* The flow range of Figure 9 for flow f: from 0 to a quarter beyond the
 * design flow Q_max, m³/s. */
double mrlg_pq_q_range(const struct mrlg_flow *f);

/* n >= 2 points of valve v's characteristic at yield stress tau_y (Pa;
 * Figure 9): dp[i] = ΔP(q[i]) with q from 0 to q_max evenly.  At tau_y != 0
 * (and n >= 3) the first two points are both at q = 0, at 0 and at the yield
 * pressure (mrlg_valve_yield_dp), so the curve jumps there as a Bingham
 * valve does; the other n - 1 points then run from 0 to q_max evenly. */
void mrlg_pq_curve(const struct mrlg_valve *v, double tau_y, double q_max, size_t n,
    double *q, double *dp);

#endif
