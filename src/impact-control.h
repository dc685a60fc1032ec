/* impact-control.h - the step-size control of the impact integrator (not
 * installed): a proportional-integral control (Gustafsson; Hairer & Wanner,
 * Solving ODEs II, IV.2) on the error estimate of a 5th-order embedded
 * Runge-Kutta pair (local error ~ h^5), as GSL's odeiv2 control is apart
 * from its stepper and its driver.  The controller is a plain struct the
 * caller owns; it keeps the error of the last accepted step and whether
 * the last attempt was rejected. */
#ifndef MRLG_IMPACT_CONTROL_H
#define MRLG_IMPACT_CONTROL_H

/* The most states an impact carries (the core ten and those a model adds). */
#define MRLG_IMPACT_NY_MAX	18

struct mrlg_impact_control {
	int ny;				/* states controlled */
	double rtol;			/* relative tolerance */
	double tol[MRLG_IMPACT_NY_MAX];	/* absolute tolerance of each state */
	double lerr_prev;		/* log2 of the last accepted step's error */
	int rejected;			/* non-zero: the last attempt was rejected */
};

/* Start a control of ny states with relative tolerance rtol and absolute
 * tolerances tol[0 .. ny) (copied). */
void mrlg_impact_control_init(struct mrlg_impact_control *c, int ny, double rtol,
    const double tol[]);

/* The error of a step against the tolerance: the largest over the states
 * of |yerr| / (rtol |y| + tol), NaN if any is NaN.  Above 1 the step is
 * rejected. */
double mrlg_impact_control_error(const struct mrlg_impact_control *c, const double y[],
    const double yerr[]);

/* The next trial step after a step h rejected with error err > 1 (or NaN):
 * h PI_SAFETY err^-1/5, but no less than h PI_SHRINK. */
double mrlg_impact_control_reject(struct mrlg_impact_control *c, double h, double err);

/* The next step after a step h accepted with error err <= 1: the PI law,
 * no more than PI_GROW h, and no more than h right after a rejection. */
double mrlg_impact_control_accept(struct mrlg_impact_control *c, double h, double err);

/* The next step after an accepted step h of error err by the plain
 * error-per-step law, without the PI memory (the safety factor, the floor
 * of err and the growth limit as above): for a step that must not inherit
 * the smooth stretch's history. */
double mrlg_impact_control_plain(double h, double err);

#endif
