/* orifice.c - the passive orifice strut and its area tuning: a closed-form
 * first area, then the kink of the peak force against ln A (kink.h). */
#include <config.h>

#include <math.h>
#include <stdlib.h>

#include "error.h"
#include "kink.h"
#include "orifice.h"

#define MAX_EVALS	40	/* impact runs; a search takes about five */
#define TOL		1e-4	/* the width of the final bracket on ln A */
#define STEP0		0.3	/* the first bracketing step on ln A (a factor 1.35) */
/* A run this long rings on a soft orifice (the stroke stops and goes on):
 * it counts as a too large area. */
#define TUNE_MAX_STEPS	20000
/* The runs' stepper.  On the built-in case's worst case at the tuned area,
 * to the first rebound at rtol 1e-6, against Cash-Karp's 2667 steps and
 * 16140 RHS (11.4 M instructions): 892 steps, 6425 RHS (6.8 M); the peak
 * force 3.0e-7 off an rtol 1e-10 run (Cash-Karp 3.4e-7), the end of the
 * compression stroke 2.4e-6 (Cash-Karp 3.8e-9, a step's time there).  The
 * tuning 123 M -> 69 M instructions, A 27.945114 -> 27.945112 mm2. */
#define TUNE_METHOD	"expo"

double
mrlg_orifice_k(double rho, double Cd, double A)
{
	return rho / (2.0 * Cd * Cd * A * A);
}

void
mrlg_orifice_control(struct mrlg_control *c, double rho, double Cd, double A)
{
	*c = (struct mrlg_control){
		.strategy = MRLG_CONTROL_PASSIVE, .kor = mrlg_orifice_k(rho, Cd, A),
		.klam = mrlg_orifice_k(rho, Cd, A) * MRLG_ORIFICE_Q_LAM,
	};
}

void
mrlg_orifice_run_opts(struct mrlg_impact_opts *o)
{
	mrlg_impact_opts_default(o);
	o->max_steps = TUNE_MAX_STEPS;
	o->method = TUNE_METHOD;
}

double
mrlg_orifice_estimate(const struct mrlg_strut *st, double F, double Q, double rho, double Cd)
{
	/* Fs = P1 a2o + ΔP a2i with P1 still near its preload at the peak
	 * flow; a preload above F leaves the whole force to the orifice. */
	double dP = (F - st->Pa0 * st->a2o) / st->a2i;

	if (!(dP > 0.0))
		dP = F / st->a2i;
	return Q / Cd * sqrt(rho / (2.0 * dP));
}

/* What the runs of the search share. */
struct tune {
	struct mrlg_impact_ws *ws;
	const struct mrlg_strut *st;
	struct mrlg_impact_params ip;
	struct mrlg_control ctl;
	double rho, Cd;
	struct mrlg_orifice_result *res;
	struct mrlg_impact_result run;	/* the last run, its series reused */
};

/* The run at x = ln A: its peak is on the falling branch (side -1, the
 * orifice too small) when it comes at the flow's peak, on the rising one
 * (+1, too large) when at the end of the stroke (kink.h) or when the run
 * bottomed or failed. */
static struct mrlg_kink_point
eval_at(void *arg, double x)
{
	struct tune *t = arg;
	struct mrlg_impact_opts o;
	struct mrlg_kink_point p = { x, 0.0, NAN, 1, 0 };

	mrlg_orifice_control(&t->ctl, t->rho, t->Cd, exp(x));
	t->ip.control = &t->ctl;
	/* To the first rebound, not the end of the stroke: a soft orifice
	 * lets the stroke stop and go on (the gear rings), its peak later. */
	mrlg_orifice_run_opts(&o);
	o.series = 1;
	if (mrlg_impact_run(t->ws, t->st, &t->ip, &o, &t->run, NULL) == 0 && t->run.t_s_max > 0.0)
		p = mrlg_kink_run_point(x, &t->run);
	t->res->steps += t->run.nsteps;
	return p;
}

int
mrlg_orifice_tune(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, double rho, double Cd, double Q,
    struct mrlg_orifice_result *res, char **cause)
{
	struct tune t = { .ws = ws, .st = st, .ip = *ip, .rho = rho, .Cd = Cd, .res = res };
	struct mrlg_kink_spec ks = {
		.lo = log(MRLG_ORIFICE_A_MIN), .hi = log(MRLG_ORIFICE_A_MAX), .step = STEP0,
		.tol = TOL, .max_evals = MAX_EVALS,
	};
	struct mrlg_kink_point best;
	int rc;

	res->evals = 0;
	res->steps = 0;
	if (!(Q > 0.0))
		Q = st->a2i * ip->vsink;
	res->A0 = mrlg_orifice_estimate(st, mrlg_control_bound(st, ip, 1.0, NULL), Q, rho, Cd);
	ks.x0 = log(res->A0);
	mrlg_impact_result_init(&t.run);
	rc = mrlg_kink_search(&ks, eval_at, &t, &best, &res->evals);
	mrlg_impact_result_free(&t.run);
	if (rc != 0)
		return mrlg_error(cause, "passive strut: every orifice area from %g to %g mm2 "
		    "bottoms the strut", MRLG_ORIFICE_A_MIN * 1e6, MRLG_ORIFICE_A_MAX * 1e6);
	res->A = exp(best.x);
	res->Fs_max = best.F;
	return 0;
}
