/* impact-step.c - the stepper of the impact integrator: one embedded
 * Runge-Kutta step with its error estimate, GSL odeiv2's (rkck by default,
 * see impact.c for why), on ws->ny states. */
#include <config.h>

#include <string.h>

#include <gsl/gsl_errno.h>

#include "error.h"
#include "impact-private.h"

static const gsl_odeiv2_step_type *
method_type(const char *name)
{
	if (name == NULL || strcmp(name, "rkck") == 0)
		return gsl_odeiv2_step_rkck;
	if (strcmp(name, "rk8pd") == 0)
		return gsl_odeiv2_step_rk8pd;
	if (strcmp(name, "rkf45") == 0)
		return gsl_odeiv2_step_rkf45;
	if (strcmp(name, "rk4") == 0)
		return gsl_odeiv2_step_rk4;
	if (strcmp(name, "rk2") == 0)
		return gsl_odeiv2_step_rk2;
	return NULL;
}

int
mrlg_impact_step_set(struct mrlg_impact_ws *ws, const char *name, char **cause)
{
	const gsl_odeiv2_step_type *type = method_type(name);
	size_t ny = (size_t)ws->ny;

	if (type == NULL)
		return mrlg_error(cause, "impact: unknown integration method \"%s\"", name);
	if (type != ws->type || ny != ws->step_ny || ws->step == NULL) {
		gsl_odeiv2_step *s = gsl_odeiv2_step_alloc(type, ny);

		if (s == NULL)
			return mrlg_error(cause, "impact: out of memory");
		if (ws->step != NULL)
			gsl_odeiv2_step_free(ws->step);
		ws->step = s;
		ws->type = type;
		ws->step_ny = ny;
	}
	ws->sys.function = mrlg_impact_rhs;
	ws->sys.jacobian = NULL;
	ws->sys.dimension = ny;
	ws->sys.params = ws;
	gsl_odeiv2_step_reset(ws->step);
	return 0;
}

void
mrlg_impact_step_reset(struct mrlg_impact_ws *ws)
{
	gsl_odeiv2_step_reset(ws->step);
}

int
mrlg_impact_step_apply(struct mrlg_impact_ws *ws, double t, double h, double y[],
    const double f_in[], double f_out[])
{
	return gsl_odeiv2_step_apply(ws->step, t, h, y, ws->yerr, f_in, f_out, &ws->sys) ==
	    GSL_SUCCESS ? 0 : -1;
}
