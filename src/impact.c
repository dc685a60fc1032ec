/* impact.c - one landing impact: the rigid gear on its tyre (Eq. 4) until
 * break-out (Eq. 5), then the drop mass and wheel on the compressible MR
 * strut (Eqs. 1-3).  This file is the driver, the public calls of impact.h
 * and the metrics gathered as the run goes; the model is impact-model.c,
 * the stepper impact-step.c, the step-size control impact-control.c and
 * the events impact-events.c (see impact-private.h).
 *
 * The integrator.  The RHS is cheap (no equation to solve: the valve state is
 * w, see strut.h; the tyre's power law from tables, powtab.h) and the
 * problem is mildly stiff: the chamber-2 pressure relaxes through the
 * valve with time constant v2 (ka + ki) / β, 0.25 ms at rest and ~55 µs
 * near full stroke, beside the wheel ringing on the fluid spring at
 * 270-560 Hz, in an impact of ~0.2 s.
 * In the middle of the stroke the steps are near the stability limit of
 * that relaxation (the error that rejects a step is w's), so the pair with
 * the most stability per stage wins: Cash-Karp (impact-step.c says why and
 * gives the figures).  rk8pd takes fewer steps but more RHS; an implicit BDF
 * needs a Jacobian and was ~10x slower on a similar problem.  The tolerance
 * is scaled per component (see impact-model.c) so 1e-6 means the same for
 * metres, pascals and cubic metres; what each tolerance costs and buys is
 * the table of make bench.  The step control is the engine's own, a
 * proportional-integral one (impact-control.c).
 *
 * The driver.  Each pass tries a step (impact-step.c), judges its error
 * (impact-control.c), looks for the earliest event inside an accepted step
 * (impact-events.c), gathers the step's metrics and row here, and then
 * either applies the event, which restarts the solution, or lets the
 * control choose the next step.  Under the plateau law the steps also end
 * at the controller's samples while its held command moves (control.h). */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "impact-private.h"

#define MAX_EVENTS	1000	/* a run with more is chattering */
#define H_FIRST		1e-4	/* first trial step, s */
/* A run the explicit pair has not finished in STIFF_STEPS steps is stiff
 * beyond its reach: with a wide gap the valve drop w relaxes with the time
 * constant v2 (ka + ki) / β, which falls as h³ (0.25 ms at rest at the
 * I-23's 0.59 mm, ~2 µs at 3 mm, 0.1 µs at 8 mm), and the pair's step is
 * held near 3.7 times it by stability, not by accuracy (100 000 steps
 * reached only 0.06 s of an 8 mm impact).  The run goes on from where it
 * is with GSL's bsimp (Bader-Deuflhard, linearly implicit: stable at any
 * step, with the Jacobian by differences, impact-step.c), its step capped
 * at STIFF_H_MAX so that the peaks of the metrics are still found on the
 * steps (the peak strut force of a 3 mm gap within 1e-6 of the explicit
 * pair's, tests/test-impact-step.c).
 * 20 000 steps is 33 times the worst case's 597: no run of a usable valve
 * comes near it, so those stay bit for bit the explicit pair's. */
#define STIFF_STEPS	20000
#define STIFF_H_MAX	5e-5	/* the stiff stepper's longest step, s */

struct mrlg_impact_ws *
mrlg_impact_ws_new(void)
{
	struct mrlg_impact_ws *ws = calloc(1, sizeof *ws);

	if (ws == NULL)
		return NULL;
	ws->root = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
	ws->min = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
	if (ws->root == NULL || ws->min == NULL) {
		mrlg_impact_ws_free(ws);
		return NULL;
	}
	return ws;
}

void
mrlg_impact_ws_free(struct mrlg_impact_ws *ws)
{
	if (ws == NULL)
		return;
	if (ws->step != NULL)
		gsl_odeiv2_step_free(ws->step);
	if (ws->root != NULL)
		gsl_root_fsolver_free(ws->root);
	if (ws->min != NULL)
		gsl_min_fminimizer_free(ws->min);
	free(ws);
}

int
mrlg_impact_params_check(const struct mrlg_impact_params *ip, char **cause)
{
	if (!(isfinite(ip->mp) && ip->mp > 0.0) || !(isfinite(ip->mw) && ip->mw > 0.0))
		return mrlg_error(cause, "impact: masses must be positive (got mp %g, mw %g kg)",
		    ip->mp, ip->mw);
	if (!isfinite(ip->lift) || !isfinite(ip->vsink) || ip->vsink < 0.0)
		return mrlg_error(cause, "impact: need a finite lift and Vsink >= 0 "
		    "(got L %g N, Vsink %g m/s)", ip->lift, ip->vsink);
	if (!(isfinite(ip->c) && ip->c > 0.0) || !(isfinite(ip->r) && ip->r >= 1.0))
		return mrlg_error(cause, "impact: tyre needs c > 0 and r >= 1 (got c %g, r %g)",
		    ip->c, ip->r);
	if (!(isfinite(ip->g) && ip->g > 0.0))
		return mrlg_error(cause, "impact: g must be positive (got %g m/s2)", ip->g);
	if (!isfinite(ip->tau_y) || ip->tau_y < 0.0)
		return mrlg_error(cause, "impact: tau_y must be >= 0 (got %g Pa)", ip->tau_y);
	return 0;
}

void
mrlg_impact_opts_default(struct mrlg_impact_opts *opts)
{
	opts->rtol = 1e-6;
	opts->t_max = 1.0;
	opts->max_steps = 100000;
	opts->end = MRLG_IMPACT_END_REBOUND;
	opts->series = 0;
	opts->method = NULL;
}

void
mrlg_impact_result_init(struct mrlg_impact_result *res)
{
	memset(res, 0, sizeof *res);
}

void
mrlg_impact_result_free(struct mrlg_impact_result *res)
{
	free(res->series);
	mrlg_impact_result_init(res);
}

double
mrlg_impact_breakout_acc(const struct mrlg_strut *st, const struct mrlg_impact_params *ip)
{
	return (ip->mp * ip->g - ip->lift - mrlg_strut_preload(st)) / ip->mp;	/* Eq. 5 */
}

static int
series_push(struct mrlg_impact_result *res, const struct mrlg_impact_sample *o)
{
	struct mrlg_impact_sample *p;
	size_t n;

	if (res->n == res->alloc) {
		n = res->alloc ? 2 * res->alloc : 512;
		p = realloc(res->series, n * sizeof *p);
		if (p == NULL)
			return -1;
		res->series = p;
		res->alloc = n;
	}
	res->series[res->n++] = *o;
	return 0;
}

/* Gather the metrics of the step a-b (b the new point, sb its row) and
 * store the row.  A peak of Fs or Q inside the step (its rate turning from
 * rising to falling) is refined on the interpolant when it could be the
 * largest so far. */
static int
account_step(struct mrlg_impact_run_state *r, const struct mrlg_impact_point *a, const struct mrlg_impact_point *b,
    const struct mrlg_impact_sample *sb, double Fs_rate, double dP_rate)
{
	struct mrlg_impact_ws *ws = r->ws;
	struct mrlg_impact_result *res = r->res;
	double decel = -sb->acc / ws->ip->g, q, tq, Ft, y[MRLG_IMPACT_NY_MAX];
	struct mrlg_strut_rates sr;

	if (sb->Fs > res->Fs_max) {
		res->Fs_max = sb->Fs;
		res->t_Fs_max = b->t;
		res->s_Fs_max = sb->s;
	}
	if (r->Fs_rate > 0.0 && Fs_rate <= 0.0 && b->t > a->t &&
	    fmax(r->Fs_prev, sb->Fs) > 0.9 * res->Fs_max) {
		tq = res->t_Fs_max;
		mrlg_impact_refine_peak(ws, -1, a, b, &res->Fs_max, &res->t_Fs_max);
		if (res->t_Fs_max != tq) {
			mrlg_impact_hermite(ws->ny, a, b, res->t_Fs_max, y);
			res->s_Fs_max = mrlg_impact_stroke(ws, y);
		}
	}
	q = res->Q_max;
	tq = res->t_Qmax;
	if (sb->Q > q) {
		q = sb->Q;
		tq = b->t;
	}
	if (r->dP_rate > 0.0 && dP_rate <= 0.0 && b->t > a->t && sb->Q > 0.0 &&
	    fmax(r->Q_prev, sb->Q) > 0.9 * q)
		mrlg_impact_refine_peak(ws, -2, a, b, &q, &tq);
	if (q > res->Q_max) {
		res->Q_max = q;
		res->t_Qmax = tq;
		if (tq == b->t) {
			res->dP_Qmax = sb->dP;
		} else {
			mrlg_impact_hermite(ws->ny, a, b, tq, y);
			if (mrlg_impact_strut_at(ws, y, &sr, &Ft) == 0)
				res->dP_Qmax = sr.dP;
		}
	}
	r->Fs_prev = sb->Fs;
	r->Q_prev = sb->Q;
	r->Fs_rate = Fs_rate;
	r->dP_rate = dP_rate;
	if (sb->I > res->I_max)
		res->I_max = sb->I;
	if (sb->V * sb->I > res->P_coil_max)
		res->P_coil_max = sb->V * sb->I;
	if (sb->Ft > res->Ft_max)
		res->Ft_max = sb->Ft;
	if (decel > res->decel_max)
		res->decel_max = decel;
	/* Chamber 2 holds at the vapour pressure when it cavitates; P1 + dP
	 * then misses it by rounding (-1.4e-9 Pa), which is not a pressure. */
	if (sb->P2 < res->P2_min)
		res->P2_min = fmax(sb->P2, MRLG_STRUT_PV);
	if (sb->s > res->s_max)
		res->s_max = sb->s;
	if (r->opts->series && series_push(res, sb) != 0)
		return -1;
	return 0;
}

/* The run cannot go on from point p: every trial step leaves the strut
 * without gas or fluid (novolume), or the error control needs steps below
 * hmin.  With the gas or chamber 2 nearly used up that is the strut
 * bottoming; otherwise the integration has failed.  Returns -1 with *cause. */
static int
stalled(struct mrlg_impact_ws *ws, const struct mrlg_impact_point *p, int novolume, double hmin,
    struct mrlg_impact_result *res, char **cause)
{
	const struct mrlg_strut *st = ws->st;
	double s = mrlg_impact_stroke(ws, p->y);
	double va = (st->va0 - (st->a2o - st->a2i) * s - p->y[Y_X]) / st->va0;
	double v2 = (st->v20 - st->a2i * s) / st->v20;

	if (novolume || fmin(va, v2) < 2.0 * MRLG_STRUT_CLEARANCE) {
		res->bottomed = 1;
		return mrlg_error(cause, "impact: the strut bottoms at t = %.6f s "
		    "(stroke %.2f mm): the %s is used up", p->t, 1e3 * s,
		    va < v2 ? "gas volume" : "chamber-2 fluid");
	}
	return mrlg_error(cause, "impact: integration failed at t = %.6f s (stroke %.2f mm): "
	    "the error control needs steps below %.1e s", p->t, 1e3 * s, hmin);
}

/* Start the run r from first contact: the state, the events, the first row. */
static int
run_start(struct mrlg_impact_run_state *r, struct mrlg_impact_point *p, char **cause)
{
	struct mrlg_impact_ws *ws = r->ws;
	struct mrlg_impact_result *res = r->res;
	struct mrlg_impact_sample so;
	struct mrlg_impact_sample *keep = res->series;
	size_t alloc = res->alloc;
	double Fs_rate, dP_rate;

	/* Keep the result's series buffer, zero the rest. */
	memset(res, 0, sizeof *res);
	res->series = keep;
	res->alloc = alloc;
	res->td = -1.0;
	res->t_s_max = -1.0;
	res->t_topout = -1.0;
	res->t_liftoff = -1.0;
	res->t_cav = -1.0;
	res->t_stiff = -1.0;
	res->s_stop = -1.0;
	res->P2_min = ws->st->Pa0;
	res->E_impact = 0.5 * ws->M * ws->ip->vsink * ws->ip->vsink;

	p->t = 0.0;
	mrlg_impact_model_start(ws, p->y);
	mrlg_impact_rhs(0.0, p->y, p->f, ws);
	r->E0 = mrlg_impact_mech_energy(ws->ip, p->y);
	mrlg_impact_events_reset(r, p->y);
	if (mrlg_impact_sample(ws, 0.0, p->y, p->f, NULL, &so, &Fs_rate, &dP_rate) != 0)
		return mrlg_error(cause, "impact: the strut has no gas or fluid at rest");
	r->Fs_prev = so.Fs;
	r->Q_prev = so.Q;
	if (account_step(r, p, p, &so, 0.0, 0.0) != 0)
		return mrlg_error(cause, "impact: out of memory for the time series");
	return 0;
}

/* The energies and the metrics that need the whole run, at its last point p. */
static void
run_finish(struct mrlg_impact_run_state *r, const struct mrlg_impact_point *p)
{
	struct mrlg_impact_ws *ws = r->ws;
	struct mrlg_impact_result *res = r->res;
	const struct mrlg_strut *st = ws->st;
	const struct mrlg_impact_params *ip = ws->ip;
	double s = mrlg_impact_stroke(ws, p->y);
	double va = st->va0 - (st->a2o - st->a2i) * s - p->y[Y_X];
	double d;

	res->t_end = p->t;
	res->nrhs = ws->nrhs;
	res->E_strut = r->E0 - mrlg_impact_mech_energy(ip, p->y) - res->E_topout;
	res->E_dissipated = p->y[Y_D];
	res->E_fluid = p->y[Y_EF];
	res->E_gas = va > 0.0 ? mrlg_strut_gas_work(st, va) : 0.0;
	res->E_residual = res->E_strut - res->E_dissipated - res->E_gas - res->E_fluid;
	if (!r->smax_found)
		r->Fs_comp = res->Fs_max;
	if (res->s_max > 0.0 && r->Fs_comp > 0.0 && r->smax_found)
		res->eta = res->E_absorbed / (r->Fs_comp * res->s_max);
	/* The peak deceleration follows the peak strut force in 2DOF. */
	d = ((ip->lift + res->Fs_max) / ip->mp - ip->g) / ip->g;
	if (res->td >= 0.0 && res->t_Fs_max >= res->td && d > res->decel_max)
		res->decel_max = d;
}

/* The controller's next sample, at point p (its time): the law's states
 * move on, and where its command moves the solution restarts from there
 * (the RHS at p again); the steps run across the samples while it does
 * not.  *n counts the samples taken.  0, or -1 if the strut is used up at
 * p. */
static int
law_sample(struct mrlg_impact_ws *ws, struct mrlg_impact_point *p, unsigned long *n)
{
	struct mrlg_control_held hd = ws->held;
	int moved;

	if (mrlg_impact_law_sample(ws, p->y, &hd) != 0 ||
	    (moved = mrlg_impact_law_take(ws, p->y, &hd)) < 0)
		return -1;
	if (moved) {
		if (mrlg_impact_rhs(p->t, p->y, p->f, ws) != 0)
			return -1;
		mrlg_impact_step_reset(ws);
	}
	ws->law_steady = !moved;
	ws->t_sample = (double)(++*n + 1) * MRLG_CONTROL_SAMPLE_TIME;
	return 0;
}

/* The samples inside the step a-b, its states there from the interpolant,
 * while the command holds: 0 with them taken (*n counts them), or -1,
 * nothing taken, at the first that moves the command (or finds the strut
 * used up). */
static int
steady_samples(struct mrlg_impact_ws *ws, const struct mrlg_impact_point *a,
    const struct mrlg_impact_point *b, unsigned long *n)
{
	struct mrlg_control_held hd = ws->held;
	double y[MRLG_IMPACT_NY_MAX], ts = ws->t_sample;
	unsigned long k = *n;

	while (ts <= b->t) {
		mrlg_impact_hermite(ws->ny, a, b, ts, y);
		if (mrlg_impact_law_sample(ws, y, &hd) != 0 || hd.u != ws->held.u)
			return -1;
		ts = (double)(++k + 1) * MRLG_CONTROL_SAMPLE_TIME;
	}
	ws->held = hd;
	ws->t_sample = ts;
	*n = k;
	return 0;
}

static int
finite_state(int ny, const double y[])
{
	int i;

	for (i = 0; i < ny; i++)
		if (!isfinite(y[i]))
			return 0;
	return 1;
}

/* The integrator's stepping: the step being tried and what the run counts. */
struct stepping {
	double h;		/* the step being tried, s */
	double h_want;		/* what the control chose, before a sample cut it short */
	double hmin;		/* the least step at the current time, s */
	double err;		/* the tried step's error, in tolerances */
	int clipped;		/* the step ends at the controller's next sample */
	int cut;		/* the way to that sample made it other than h_want */
	int kicked;		/* the step starts at a sample that moved the command */
	double h_kick;		/* the first step after the next such sample, s (0: none yet) */
	unsigned long nev;	/* events so far */
	unsigned long nsample;	/* controller samples so far */
};

enum step_outcome { STEP_TAKEN, STEP_AGAIN, STEP_FAILED };

/* Check the run's inputs and set the model, the stepper and its control up. */
static int
run_setup(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, const struct mrlg_impact_opts *opts, double tol[],
    char **cause)
{
	if (mrlg_strut_check(st, cause) != 0 || mrlg_impact_params_check(ip, cause) != 0)
		return -1;
	if (!(opts->rtol > 0.0 && opts->rtol <= MRLG_IMPACT_RTOL_MAX) || !(opts->t_max > 0.0) ||
	    !isfinite(opts->t_max))
		return mrlg_error(cause, "impact: need 0 < rtol <= %g and a finite t_max > 0 "
		    "(got %g, %g s)", MRLG_IMPACT_RTOL_MAX, opts->rtol, opts->t_max);
	mrlg_impact_model_set(ws, st, ip);
	if (mrlg_impact_step_set(ws, opts->method, cause) != 0)
		return -1;
	mrlg_impact_model_tolerances(ws, opts->rtol, tol);
	mrlg_impact_control_init(&ws->ctl, ws->ny, opts->rtol, tol);
	return 0;
}

/* The next step's size from cur: the step limit, the switch to the stiff
 * stepper, the stiff step's cap, the end of the run and the controller's
 * next sample.  0, or -1 with *cause. */
static int
step_size(struct mrlg_impact_ws *ws, const struct mrlg_impact_opts *opts, const double tol[],
    const struct mrlg_impact_point *cur, struct mrlg_impact_result *res, struct stepping *sp,
    char **cause)
{
	double gap, n;

	if (res->nsteps >= opts->max_steps)
		return mrlg_error(cause, "impact: step limit (%lu) reached at t = %.6f s",
		    opts->max_steps, cur->t);
	if (res->nsteps == STIFF_STEPS && ws->type == NULL) {
		if (mrlg_impact_step_set(ws, "bsimp", cause) != 0)
			return -1;
		mrlg_impact_control_init(&ws->ctl, ws->ny, opts->rtol, tol);
		res->t_stiff = cur->t;
	}
	if (res->t_stiff >= 0.0)
		sp->h = fmin(sp->h, STIFF_H_MAX);
	sp->hmin = 1e-14 * fmax(1.0, cur->t);
	if (cur->t + sp->h > opts->t_max)
		sp->h = opts->t_max - cur->t;
	/* Steps end at the controller's next sample, where its held command
	 * steps: the way there is split into equal steps no longer than h
	 * (a step clipped there left a short one behind it, and the next
	 * step, sized from that short one's tiny error, was rejected). */
	sp->h_want = sp->h;
	sp->clipped = 0;
	sp->cut = 0;
	if (ws->plateau && !ws->law_steady) {
		gap = ws->t_sample - cur->t;
		/* Never longer than h: a step to the sample a rounding longer
		 * than a rejected step's h at the floor was rejected again and
		 * again (an 8 mm gap's stiff run looped so). */
		sp->clipped = gap <= sp->h;
		n = sp->clipped ? 1.0 : fmax(ceil(gap / sp->h), 2.0);
		sp->h = sp->clipped ? gap : fmin(gap / n, sp->h);
		sp->cut = sp->h != sp->h_want;
	}
	return 0;
}

/* One trial step from cur into nxt: taken (its error in sp->err), to be
 * tried again (sp->h changed), or failed with the run stalled (*rc). */
static enum step_outcome
step_try(struct mrlg_impact_ws *ws, const struct mrlg_impact_point *cur,
    struct mrlg_impact_point *nxt, struct stepping *sp, struct mrlg_impact_result *res,
    int *rc, char **cause)
{
	double hnew;

	memcpy(nxt->y, cur->y, ws->ny * sizeof *nxt->y);
	if (mrlg_impact_step_apply(ws, cur->t, sp->h, nxt->y, cur->f, nxt->f) != 0) {
		/* The strut ran out of gas or fluid inside the step. */
		res->nrejected++;
		mrlg_impact_step_reset(ws);
		sp->h *= 0.5;
		if (sp->h < sp->hmin) {
			*rc = stalled(ws, cur, 1, sp->hmin, res, cause);
			return STEP_FAILED;
		}
		return STEP_AGAIN;
	}
	sp->err = mrlg_impact_control_error(&ws->ctl, nxt->y, ws->yerr);
	if (!(sp->err <= 1.0)) {
		/* A step at the floor that still misses the tolerance is not
		 * taken: accepting it once let the state run away (P2 of
		 * 1e13 Pa, 1e15 J dissipated) as chamber 2 emptied. */
		hnew = mrlg_impact_control_reject(&ws->ctl, sp->h, sp->err);
		res->nrejected++;
		if (sp->h <= sp->hmin) {
			*rc = stalled(ws, cur, 0, sp->hmin, res, cause);
			return STEP_FAILED;
		}
		sp->h = fmax(hnew, sp->hmin);
		return STEP_AGAIN;
	}
	return STEP_TAKEN;
}

/* The step cur-nxt, within its tolerance, checked: its state finite, the
 * earliest event inside it found (*k_ev, -1: none), and under the plateau
 * law the samples it runs across holding the command.  Taken, to be tried
 * again shorter, or failed (*rc). */
static enum step_outcome
step_check(struct mrlg_impact_run_state *r, const struct mrlg_impact_point *cur,
    struct mrlg_impact_point *nxt, struct stepping *sp, int *k_ev, int *rc, char **cause)
{
	struct mrlg_impact_ws *ws = r->ws;
	struct mrlg_impact_result *res = r->res;
	int side[MRLG_IMPACT_NEV];

	nxt->t = sp->clipped ? ws->t_sample : cur->t + sp->h;
	res->nsteps++;
	if (!finite_state(ws->ny, nxt->y)) {
		*rc = mrlg_error(cause, "impact: integration failed at t = %.6f s "
		    "(non-finite state)", nxt->t);
		return STEP_FAILED;
	}
	memcpy(side, r->side, sizeof side);
	if (mrlg_impact_events_find(r, cur, nxt, sp->hmin, k_ev) != 0) {
		/* A strut let go at top-out that locks again within the step:
		 * take the step again, shorter. */
		res->nsteps--;
		res->nrejected++;
		sp->h = 0.125 * (nxt->t - cur->t);
		return STEP_AGAIN;
	}
	if (ws->plateau && !sp->clipped && nxt->t >= ws->t_sample &&
	    steady_samples(ws, cur, nxt, &sp->nsample) != 0) {
		/* The command moves at a sample inside the step: the step is
		 * taken again, up to that sample. */
		memcpy(r->side, side, sizeof side);
		res->nsteps--;
		res->nrejected++;
		ws->law_steady = 0;
		return STEP_AGAIN;
	}
	if (*k_ev >= 0) {
		res->nevents++;
		if (++sp->nev > MAX_EVENTS) {
			*rc = mrlg_error(cause, "impact: more than %d events by t = %.6f s "
			    "(the gear chatters)", MAX_EVENTS, nxt->t);
			return STEP_FAILED;
		}
	}
	return STEP_TAKEN;
}

/* The step cur-nxt taken: its metrics and row kept, then its event applied
 * (the solution restarts, h kept) or the next step chosen, and the
 * controller sampled where the step ends at its sample.  0, or -1 with
 * *cause. */
static int
step_keep(struct mrlg_impact_run_state *r, const struct mrlg_impact_point *cur,
    struct mrlg_impact_point *nxt, struct stepping *sp, int k_ev, int *done, char **cause)
{
	struct mrlg_impact_ws *ws = r->ws;
	struct mrlg_impact_sample so;
	double Fs_rate, dP_rate;

	if (mrlg_impact_sample(ws, nxt->t, nxt->y, nxt->f, &r->end, &so, &Fs_rate,
	    &dP_rate) != 0) {
		r->res->bottomed = 1;
		return mrlg_error(cause, "impact: the strut bottoms at t = %.6f s", nxt->t);
	}
	if (account_step(r, cur, nxt, &so, Fs_rate, dP_rate) != 0)
		return mrlg_error(cause, "impact: out of memory for the time series");
	if (k_ev >= 0) {
		if (mrlg_impact_event_apply(r, k_ev, nxt, done, cause) != 0)
			return -1;
	} else {
		if (sp->kicked)
			sp->h_kick = mrlg_impact_control_plain(sp->h, sp->err);
		sp->h = mrlg_impact_control_accept(&ws->ctl, sp->h, sp->err);
		/* A step cut short by the sample does not hold the next one
		 * back. */
		if (sp->cut && sp->h > nxt->t - cur->t)
			sp->h = fmax(sp->h, sp->h_want);
	}
	sp->kicked = 0;
	if (sp->clipped && nxt->t == ws->t_sample) {
		if (law_sample(ws, nxt, &sp->nsample) != 0) {
			r->res->bottomed = 1;
			return mrlg_error(cause, "impact: the strut bottoms at t = %.6f s", nxt->t);
		}
		/* The command's step kicks w's fast relaxation: the first step
		 * after it is sized from the one after the last sample, not
		 * from the smooth stretch before (which overshot it 6-8 times
		 * in error, one rejection a sample). */
		sp->kicked = k_ev < 0 && !ws->law_steady;
		if (sp->kicked && sp->h_kick > 0.0)
			sp->h = fmin(sp->h, sp->h_kick);
	}
	return 0;
}

int
mrlg_impact_run(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip, const struct mrlg_impact_opts *opts,
    struct mrlg_impact_result *res, char **cause)
{
	struct mrlg_impact_opts defaults;
	struct mrlg_impact_point pa, pb, *cur = &pa, *nxt = &pb, *tmp;
	struct mrlg_impact_run_state r;
	struct stepping sp = { 0 };
	double tol[MRLG_IMPACT_NY_MAX];
	enum step_outcome out;
	int k_ev, done = 0, rc = 0;

	if (opts == NULL) {
		mrlg_impact_opts_default(&defaults);
		opts = &defaults;
	}
	if (run_setup(ws, st, ip, opts, tol, cause) != 0)
		return -1;
	memset(&r, 0, sizeof r);
	r.ws = ws;
	r.opts = opts;
	r.res = res;
	if (run_start(&r, cur, cause) != 0)
		return -1;

	sp.h = fmin(H_FIRST, opts->t_max);
	ws->t_sample = MRLG_CONTROL_SAMPLE_TIME;
	ws->law_steady = 0;
	while (!done) {
		if ((rc = step_size(ws, opts, tol, cur, res, &sp, cause)) != 0)
			break;
		out = step_try(ws, cur, nxt, &sp, res, &rc, cause);
		if (out == STEP_TAKEN)
			out = step_check(&r, cur, nxt, &sp, &k_ev, &rc, cause);
		if (out == STEP_FAILED)
			break;
		if (out == STEP_AGAIN)
			continue;
		if ((rc = step_keep(&r, cur, nxt, &sp, k_ev, &done, cause)) != 0)
			break;
		tmp = cur;
		cur = nxt;
		nxt = tmp;
		if (!done && cur->t >= opts->t_max) {
			res->stop = MRLG_IMPACT_STOP_TIME;
			done = 1;
		}
	}
	run_finish(&r, cur);
	return rc;
}
