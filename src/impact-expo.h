/* impact-expo.h - the exponential Cash-Karp stepper of the impact
 * integrator, "expo" (impact-expo.c; not installed). */
#ifndef MRLG_IMPACT_EXPO_H
#define MRLG_IMPACT_EXPO_H

#include "impact-private.h"

/* The stepper's tag in ws->type (no GSL stepper behind it). */
extern const gsl_odeiv2_step_type mrlg_impact_expo_type;

/* One step of h from (t, y) as mrlg_impact_step_apply: k1 = f(t, y), y and
 * kout = f(t + h, y) replaced, the error in ws->yerr; 0, or -1 when the RHS
 * fails inside the step (y, kout left as they were). */
int mrlg_impact_expo_apply(struct mrlg_impact_ws *ws, double t, double h, double y[],
    const double k1[], double kout[]);

#endif
