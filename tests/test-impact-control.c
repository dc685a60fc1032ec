/* test-impact-control.c - the step-size control of the impact integrator
 * (src/impact-control.c) against its law worked by hand: a rejected step h
 * with error err > 1 becomes h max(0.2, 0.9 err^-1/5), an accepted one
 * h 0.9 err^-0.17 err_prev^0.04 within [.., 5 h]. */
#include <config.h>

#include <math.h>

#include "check.h"
#include "impact-control.h"

int
main(void)
{
	static const double tol[3] = { 1e-8, 1e-6, 1e-2 };
	struct mrlg_impact_control c;
	double y[3] = { 1.0, -2.0, 0.0 }, yerr[3], err, f, fmin_seen = INFINITY, prev;
	int i, monotone = 1;

	mrlg_impact_control_init(&c, 3, 1e-6, tol);

	/* The error: max |yerr| / (rtol |y| + tol). */
	yerr[0] = 1.1e-6;	/* / (1e-6 + 1e-8) = 1.0891 */
	yerr[1] = 2e-6;		/* / (2e-6 + 1e-6) = 0.667 */
	yerr[2] = 1e-3;		/* / 1e-2 = 0.1 */
	check_rel(mrlg_impact_control_error(&c, y, yerr), 1.1e-6 / 1.01e-6, 1e-15,
	    "error is the largest scaled component (1.1e-6 / 1.01e-6)");
	yerr[1] = NAN;
	check_true(isnan(mrlg_impact_control_error(&c, y, yerr)), "a NaN error stays NaN");

	/* Rejected steps: the factor 0.9 err^-0.2 meets the floor 0.2 at
	 * err = 4.5^5 = 1845.28; with a threshold of 3125 errors between the
	 * two shrank the step to as little as 0.18 h. */
	check_rel(mrlg_impact_control_reject(&c, 1.0, 32.0), 0.9 / 2.0, 1e-15,
	    "err 32: factor 0.9 / 32^0.2 = 0.45");
	check_true(c.rejected, "a rejection is remembered");
	check_rel(mrlg_impact_control_reject(&c, 1.0, 1845.28125), 0.2, 1e-12,
	    "err 4.5^5: factor 0.2, where the two laws meet");
	check_rel(mrlg_impact_control_reject(&c, 1.0, 2500.0), 0.2, 0.0,
	    "err 2500 (between 1845 and 3125): factor 0.2, not 0.9 / 2500^0.2 = 0.188");
	check_rel(mrlg_impact_control_reject(&c, 2.0, 1e9), 0.4, 0.0, "err 1e9: factor 0.2");
	check_rel(mrlg_impact_control_reject(&c, 2.0, NAN), 0.4, 0.0, "err NaN: factor 0.2");
	prev = INFINITY;
	for (i = 0; i <= 400; i++) {
		err = pow(10.0, 0.02 * i);	/* 1 .. 1e8 */
		f = mrlg_impact_control_reject(&c, 1.0, err);
		fmin_seen = fmin(fmin_seen, f);
		if (f > prev)
			monotone = 0;
		prev = f;
	}
	check_rel(fmin_seen, 0.2, 0.0, "err 1 .. 1e8: no rejected step shrinks below 0.2 h");
	check_true(monotone, "err 1 .. 1e8: the factor never grows with the error");

	/* Accepted steps: after a rejection the step does not grow; then the
	 * PI law with the remembered error, capped at 5 h. */
	check_rel(mrlg_impact_control_accept(&c, 1.0, 1e-3), 1.0, 0.0,
	    "right after a rejection an accepted step keeps h");
	/* err_prev 1e-3 now: 0.9 * (1e-3)^0.04 * (0.5)^-0.17. */
	check_rel(mrlg_impact_control_accept(&c, 1.0, 0.5),
	    0.9 * pow(1e-3, 0.04) * pow(0.5, -0.17), 1e-14,
	    "PI law: 0.9 err^-0.17 err_prev^0.04 (err 0.5, err_prev 1e-3)");
	return check_done();
}
