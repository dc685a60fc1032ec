/* impact-step.c - the stepper of the impact integrator: one embedded
 * Runge-Kutta step with its error estimate on ws->ny states.
 *
 * "rkck", the default, is the engine's own Cash-Karp 5(4) pair (Cash &
 * Karp, ACM TOMS 16, 1990, Table II): six stages, the 5th-order solution
 * carried, the error the difference of the 5th- and 4th-order weights, and
 * the derivative at the new point evaluated at once (the next step's first
 * stage), so a step costs six right-hand sides.  It is the same method as
 * GSL's gsl_odeiv2_step_rkck, its sums taken in another order (the newest
 * stage added last, see rkck_apply), so the two differ by rounding only:
 * tests/test-impact-step.c runs both on eleven impacts and finds the same
 * steps and the metrics within 1e-13 at rtol 1e-6 (7e-11 at 1e-9).  GSL
 * also copies y and dydt_in, calls the RHS through a pointer and loops
 * over heap vectors, about 1300 instructions a step (callgrind) against
 * about 1250 here with plain loops.  The stages run one after the other and each waits for
 * the last, so what counts is the chain from one RHS to the next.  Loops
 * of constant count that the compiler vectorises cut the count to ~800 but
 * were 10 % slower in time: the vector loads of a stage read the RHS's
 * scalar stores just made, which defeats store forwarding.  So the loops
 * are unrolled in full and kept scalar, at the core model's ten states as
 * a constant, and the inner stages leave out the three states the RHS
 * does not read: ~770 instructions a step, the worst case to the end of
 * the rebound 2.60 -> 2.34 M instructions and 160 -> 151 us of thread CPU
 * time, every result bit for bit the same.
 *
 * Why Cash-Karp.  In the middle of the worst case's stroke the step is set
 * by stability more than by accuracy (the valve drop w relaxes with a time
 * constant of ~55 us and the steps are ~250 us at rtol 1e-6, ~300-500 us at
 * rtol 1e-4), so the pair with the longest real stability interval per RHS
 * wins: Cash-Karp 3.73 for 6 RHS, Dormand-Prince 5(4) 3.31 and Tsitouras
 * 5(4) 3.51 for 6 RHS (both first-same-as-last).  Measured on the worst
 * case to the end of the rebound at rtol 1e-6 with this driver: Cash-Karp
 * 597 steps, 3894 RHS, peak force 4.1e-7 off an rtol 1e-10 run;
 * Dormand-Prince 711 steps, 4572 RHS, 3.3e-7; Tsitouras 627 steps, 4068
 * RHS, 5.9e-7.  Taking the limit away gains less than it seems: w's error
 * also sets the steps where stability does not (the largest term of the
 * error norm in 84 % of the trial steps at rtol 1e-9, 85 % at 1e-6), and with w
 * left out of the norm the run still needs ~400 steps at 1e-6.  A pair
 * exponential in w (w's stage sums and weights from the phi functions of
 * h lambda, lambda = -dw'/dw frozen over the step, Cash-Karp itself at
 * lambda = 0) took 715 steps for a peak force 3.3e-6 off: Cash-Karp's
 * coupling conditions (sum b_i a_i2 = 0, its third stage of order 3) hold
 * for weights that depend on lambda only at lambda = 0.
 *
 * The other names are GSL odeiv2's steppers ("gsl-rkck", "rkf45", "rk8pd",
 * "rk4", "rk2"), kept to check the engine's own against and to compare in
 * make bench, and "bsimp", GSL's linearly implicit Bader-Deuflhard
 * extrapolation with the Jacobian by differences, which the driver
 * switches to when a run turns out stiff (impact.c, STIFF_STEPS).
 *
 * "expo" is Cash-Karp exponential in w (impact-expo.c), which the passive
 * orifice's tuning runs use: near each reversal of its flow the orifice's
 * w relaxes within microseconds and holds Cash-Karp at its stability limit
 * (a third of the steps there; orifice.c gives the figures). */
#include <config.h>

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "error.h"
#include "impact-expo.h"
#include "impact-ck.h"
#include "impact-private.h"


/* The stage loops unrolled in full (their count is at most
 * MRLG_IMPACT_NY_MAX) and kept scalar: see the top of the file.  GCC's
 * spelling; other compilers get plain loops. */
#if defined(__GNUC__) && !defined(__clang__)
#define SCALAR		__attribute__((optimize("no-tree-vectorize")))
#define UNROLLED	_Pragma("GCC unroll 18")
#else
#define SCALAR
#define UNROLLED
#endif
_Static_assert(MRLG_IMPACT_NY_MAX <= 18, "UNROLLED covers every state");

/* One Cash-Karp step of h from (t, y), k1 = f(t, y), n = ws->ny; kout
 * receives f at the new y (left as it was if the step fails).  The inner
 * stages leave out the states the RHS does not read (their sums are
 * needed only at the end, for y and the error).  Each stage's sum adds
 * the newest stage last, onto the older ones already summed with their
 * weights times h: the next RHS waits for one multiply and one add after
 * the last, not for the whole sum (the stages run one after the other, so
 * that latency is the step's; 6 % of an impact). */
static inline __attribute__((always_inline)) SCALAR int
rkck_n(struct mrlg_impact_ws *ws, double t, double h, double *restrict y,
    const double *restrict k1, double *restrict kout, const int n)
{
	double *restrict k2 = ws->k[0], *restrict k3 = ws->k[1], *restrict k4 = ws->k[2];
	double *restrict k5 = ws->k[3], *restrict k6 = ws->k[4];
	double *restrict yt = ws->ytmp, *restrict err = ws->yerr;
	int i;

	UNROLLED
	for (i = 0; i < n && i < MRLG_IMPACT_NY_MAX; i++)
		if (mrlg_impact_rhs_reads(i))
			yt[i] = y[i] + A21 * h * k1[i];
	if (mrlg_impact_rhs_stage(t + C2 * h, yt, k2, ws) != GSL_SUCCESS)
		return -1;
	UNROLLED
	for (i = 0; i < n && i < MRLG_IMPACT_NY_MAX; i++)
		if (mrlg_impact_rhs_reads(i))
			yt[i] = (y[i] + A31 * h * k1[i]) + A32 * h * k2[i];
	if (mrlg_impact_rhs_stage(t + C3 * h, yt, k3, ws) != GSL_SUCCESS)
		return -1;
	UNROLLED
	for (i = 0; i < n && i < MRLG_IMPACT_NY_MAX; i++)
		if (mrlg_impact_rhs_reads(i))
			yt[i] = (y[i] + A41 * h * k1[i] + A42 * h * k2[i]) + A43 * h * k3[i];
	if (mrlg_impact_rhs_stage(t + C4 * h, yt, k4, ws) != GSL_SUCCESS)
		return -1;
	UNROLLED
	for (i = 0; i < n && i < MRLG_IMPACT_NY_MAX; i++)
		if (mrlg_impact_rhs_reads(i))
			yt[i] = (y[i] + A51 * h * k1[i] + A52 * h * k2[i] +
			    A53 * h * k3[i]) + A54 * h * k4[i];
	if (mrlg_impact_rhs_stage(t + h, yt, k5, ws) != GSL_SUCCESS)
		return -1;
	UNROLLED
	for (i = 0; i < n && i < MRLG_IMPACT_NY_MAX; i++)
		if (mrlg_impact_rhs_reads(i))
			yt[i] = (y[i] + A61 * h * k1[i] + A62 * h * k2[i] +
			    A63 * h * k3[i] + A64 * h * k4[i]) + A65 * h * k5[i];
	if (mrlg_impact_rhs_stage(t + C6 * h, yt, k6, ws) != GSL_SUCCESS)
		return -1;
	UNROLLED
	for (i = 0; i < n && i < MRLG_IMPACT_NY_MAX; i++) {
		yt[i] = (y[i] + B1 * h * k1[i] + B3 * h * k3[i] + B4 * h * k4[i]) + B6 * h * k6[i];
		err[i] = (E1 * h * k1[i] + E3 * h * k3[i] + E4 * h * k4[i] + E5 * h * k5[i]) +
		    E6 * h * k6[i];
	}
	if (mrlg_impact_rhs(t + h, yt, kout, ws) != GSL_SUCCESS)
		return -1;
	memcpy(y, yt, n * sizeof *y);
	return 0;
}

/* The core model's ten states, a count the compiler knows, or any other. */
static SCALAR int
rkck_apply(struct mrlg_impact_ws *ws, double t, double h, double *restrict y,
    const double *restrict k1, double *restrict kout)
{
	if (ws->ny == MRLG_IMPACT_NY_CORE)
		return rkck_n(ws, t, h, y, k1, kout, MRLG_IMPACT_NY_CORE);
	return rkck_n(ws, t, h, y, k1, kout, ws->ny);
}

/* The Jacobian df/dy (row-major) and df/dt at (t, y) by forward differences,
 * for "bsimp": a step of 1.5e-8 (about the square root of the machine
 * epsilon) times |y_j|, or times the state's absolute scale near 0. */
static int
fd_jacobian(double t, const double y[], double *dfdy, double dfdt[], void *arg)
{
	struct mrlg_impact_ws *ws = arg;
	double f0[MRLG_IMPACT_NY_MAX], f1[MRLG_IMPACT_NY_MAX], yy[MRLG_IMPACT_NY_MAX];
	double scale[MRLG_IMPACT_NY_MAX], d;
	int n = ws->ny, i, j;

	mrlg_impact_model_tolerances(ws, 1.0, scale);
	if (mrlg_impact_rhs_stage(t, y, f0, ws) != GSL_SUCCESS)
		return GSL_EBADFUNC;
	memcpy(yy, y, n * sizeof *yy);
	for (j = 0; j < n; j++) {
		d = 1.5e-8 * fmax(fabs(y[j]), scale[j]);
		yy[j] = y[j] + d;
		if (mrlg_impact_rhs_stage(t, yy, f1, ws) != GSL_SUCCESS)
			return GSL_EBADFUNC;
		for (i = 0; i < n; i++)
			dfdy[i * n + j] = (f1[i] - f0[i]) / d;
		yy[j] = y[j];
	}
	d = 1.5e-8 * fmax(1e-3, fabs(t));
	if (mrlg_impact_rhs_stage(t + d, y, f1, ws) != GSL_SUCCESS)
		return GSL_EBADFUNC;
	for (i = 0; i < n; i++)
		dfdt[i] = (f1[i] - f0[i]) / d;
	return GSL_SUCCESS;
}

static const gsl_odeiv2_step_type *
gsl_type(const char *name)
{
	if (strcmp(name, "gsl-rkck") == 0)
		return gsl_odeiv2_step_rkck;
	if (strcmp(name, "rk8pd") == 0)
		return gsl_odeiv2_step_rk8pd;
	if (strcmp(name, "rkf45") == 0)
		return gsl_odeiv2_step_rkf45;
	if (strcmp(name, "rk4") == 0)
		return gsl_odeiv2_step_rk4;
	if (strcmp(name, "rk2") == 0)
		return gsl_odeiv2_step_rk2;
	if (strcmp(name, "bsimp") == 0)
		return gsl_odeiv2_step_bsimp;
	return NULL;
}

int
mrlg_impact_step_set(struct mrlg_impact_ws *ws, const char *name, char **cause)
{
	const gsl_odeiv2_step_type *type;
	size_t ny = (size_t)ws->ny;

	if (name == NULL || strcmp(name, "rkck") == 0) {
		ws->type = NULL;
		return 0;
	}
	if (strcmp(name, "expo") == 0) {
		ws->type = &mrlg_impact_expo_type;
		return 0;
	}
	type = gsl_type(name);
	if (type == NULL)
		return mrlg_error(cause, "impact: unknown integration method \"%s\"", name);
	if (type != ws->gsl_type || ny != ws->step_ny || ws->step == NULL) {
		gsl_odeiv2_step *s = gsl_odeiv2_step_alloc(type, ny);

		if (s == NULL)
			return mrlg_error(cause, "impact: out of memory");
		if (ws->step != NULL)
			gsl_odeiv2_step_free(ws->step);
		ws->step = s;
		ws->gsl_type = type;
		ws->step_ny = ny;
	}
	ws->type = type;
	ws->sys.function = mrlg_impact_rhs;
	ws->sys.jacobian = fd_jacobian;
	ws->sys.dimension = ny;
	ws->sys.params = ws;
	gsl_odeiv2_step_reset(ws->step);
	return 0;
}

void
mrlg_impact_step_reset(struct mrlg_impact_ws *ws)
{
	if (ws->type != NULL && ws->type != &mrlg_impact_expo_type)
		gsl_odeiv2_step_reset(ws->step);
}

int
mrlg_impact_step_apply(struct mrlg_impact_ws *ws, double t, double h, double y[],
    const double f_in[], double f_out[])
{
	if (ws->type == NULL)
		return rkck_apply(ws, t, h, y, f_in, f_out);
	if (ws->type == &mrlg_impact_expo_type)
		return mrlg_impact_expo_apply(ws, t, h, y, f_in, f_out);
	return gsl_odeiv2_step_apply(ws->step, t, h, y, ws->yerr, f_in, f_out, &ws->sys) ==
	    GSL_SUCCESS ? 0 : -1;
}
