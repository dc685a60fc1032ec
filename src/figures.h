/* figures.h - the data behind the report's figures that the design flow does
 * not keep: the gaps of Figure 7 and the pressure/flow characteristics of
 * Figure 9. */
#ifndef MRLG_FIGURES_H
#define MRLG_FIGURES_H

#include <stddef.h>

#include "design.h"
#include "valve.h"

/* The most gaps mrlg_fig7_gaps gives. */
#define MRLG_FIG7_GAPS_MAX 4

/* The gaps of Figure 7 for the tuned preliminary gap h_tuned (m > 0), in
 * ascending order into h[MRLG_FIG7_GAPS_MAX]: three round gaps about it, as
 * the paper draws 0.50, 0.57 and 0.65 mm about its tuned 0.57 mm, and
 * h_tuned itself; *tuned is set to the index of h_tuned.  The middle round
 * gap is h_tuned to two significant digits, the outer ones that gap times
 * 0.88 and 1.14 to two digits (0.50 and 0.65 mm about 0.57 mm).  A round gap
 * equal to h_tuned is not repeated.  Returns how many gaps, 1 to
 * MRLG_FIG7_GAPS_MAX (only h_tuned when it is not a positive number). */
size_t mrlg_fig7_gaps(double h_tuned, double *h, size_t *tuned);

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
