/* impact-private.h - what the files of the impact engine share (not installed).
 *
 * The engine is split as GSL's odeiv2 is: the model (impact-model.c: the
 * state vector, its right-hand side, the strut and tyre at a state), the
 * stepper (impact-step.c), the step-size control (impact-control.c), the
 * events (impact-events.c: values, location, interpolation, what an event
 * does) and the driver that loops over them (impact.c).
 *
 * The state.  y[0 .. ws->ny) holds the core states below, then any the
 * model adds (a coil current, a lagging yield stress, a controller's
 * states): append them after Y_P1, give each an absolute scale in
 * mrlg_impact_model_tolerances and an initial value in
 * mrlg_impact_model_start, and set ws->ny.  Everything else (stepper,
 * control, interpolation, events) loops over ws->ny and needs no change.
 * SI units throughout. */
#ifndef MRLG_IMPACT_PRIVATE_H
#define MRLG_IMPACT_PRIVATE_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include <gsl/gsl_min.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include "control.h"
#include "impact-control.h"
#include "impact.h"
#include "powtab.h"
#include "strut.h"

/* The core states. */
enum {
	Y_ZP,	/* drop-mass displacement zp, m */
	Y_VP,	/* dzp/dt, m/s */
	Y_ZW,	/* wheel displacement zw, m */
	Y_VW,	/* dzw/dt, m/s */
	Y_W,	/* drop across the valve's active length w (stands for P2), Pa */
	Y_X,	/* volume passed by the valve X, m³ */
	Y_D,	/* valve dissipation ∫ Q dP dt, J */
	Y_EF,	/* fluid work ∫ P2 (a2i ds/dt - Q) dt, J */
	Y_VC,	/* cavity volume in chamber 2 Vc, m³ */
	Y_P1,	/* gas pressure P1, Pa */
	MRLG_IMPACT_NY_CORE
};

/* Whether the RHS reads state i: not D, Ef or Vc, integrals of its outputs
 * (the energy books, and the cavity an event watches), so the stepper
 * leaves them out of its inner stages (impact-step.c). */
static inline int
mrlg_impact_rhs_reads(int i)
{
	return i < Y_D || i > Y_VC;
}

/* Locked (one rigid body: before break-out and after a top-out) or free. */
enum { MRLG_IMPACT_LOCKED, MRLG_IMPACT_FREE };

/* Events, each with the direction of crossing that fires it. */
enum {
	EV_BREAK,	/* top-out stop reaction falls through 0: break-out */
	EV_TOP,		/* stroke returns to 0: top-out */
	EV_SMAX,	/* stroke rate falls through 0: end of compression stroke */
	EV_GROUND,	/* tyre deflection through 0: lift-off or touch-down */
	EV_APEX,	/* drop-mass velocity rises through 0: top of the rebound */
	EV_BOTTOM,	/* stroke reaches the usable stroke */
	EV_CAV,		/* P2 falls to the vapour pressure: chamber 2 cavitates */
	EV_FILL,	/* the cavity closes: chamber 2 is full again */
	MRLG_IMPACT_NEV
};

/* One accepted point of the solution with its derivative. */
struct mrlg_impact_point {
	double t;
	double y[MRLG_IMPACT_NY_MAX];
	double f[MRLG_IMPACT_NY_MAX];
};

struct mrlg_impact_ws {
	/* The stepper (impact-step.c): the engine's own (type NULL) or GSL's. */
	const gsl_odeiv2_step_type *type;
	const gsl_odeiv2_step_type *gsl_type;	/* the type step was allocated as */
	gsl_odeiv2_step *step;
	size_t step_ny;		/* the dimension step was allocated for */
	gsl_odeiv2_system sys;
	double k[5][MRLG_IMPACT_NY_MAX];	/* the own stepper's inner stages */
	double ytmp[MRLG_IMPACT_NY_MAX];
	double yerr[MRLG_IMPACT_NY_MAX];

	/* The solvers of the events (impact-events.c). */
	gsl_root_fsolver *root;
	gsl_min_fminimizer *min;

	/* The step-size control (impact-control.c). */
	struct mrlg_impact_control ctl;

	/* What the right-hand side reads (impact-model.c). */
	int ny;			/* states in use, MRLG_IMPACT_NY_CORE .. MRLG_IMPACT_NY_MAX */
	const struct mrlg_strut *st;
	const struct mrlg_impact_params *ip;
	struct mrlg_strut_prep prep;	/* st at ip->tau_y */
	struct mrlg_powtab tyre;	/* zw^r at ip->r, its entries made as needed */
	const struct mrlg_control *law_ctl;	/* ip->control */
	int plateau;		/* law_ctl is the plateau law: its states follow the core ones */
	struct mrlg_control_held held;	/* the plateau law's controller, held between samples */
	double t_sample;	/* the plateau law's next sample, s */
	int law_steady;		/* its last sample left the command as it was: the
				 * steps run across the samples (impact.c) */
	int law;		/* the strut goes through strut_law (a control or minor losses) */
	int mode;		/* MRLG_IMPACT_LOCKED or MRLG_IMPACT_FREE */
	int cav;		/* non-zero while chamber 2 cavitates */
	double M;		/* mp + mw, kg */
	double imp, imw, iM;	/* 1/mp, 1/mw, 1/M, 1/kg */
	double s_lim;		/* usable stroke, m */
	unsigned long nrhs;

	/* The strut and tyre at the state the RHS last saw, in mode cmode,
	 * cavitating or not as ccav: the stepper's last evaluation is at the
	 * end of its step, where the events and the sample row look again. */
	int cvalid, cmode, ccav;
	double cy[MRLG_IMPACT_NY_MAX];
	struct mrlg_strut_rates csr;
	double cFt;
	/* Under the plateau law, what the RHS's law gave there too: the
	 * current (A), the yield stress (Pa) and the drive voltage (V) of the
	 * sample row, which then need not evaluate the law again; law_* are
	 * the last RHS's, c* those kept. */
	double law_I, law_tau, law_V;
	double cI, ctau, cV;
};

/* The strut and tyre at a point, and whether they are the last RHS's
 * (mrlg_impact_strut_at's cache) rather than worked out anew. */
struct mrlg_impact_strut_pt {
	struct mrlg_strut_rates sr;
	double Ft;		/* tyre force, N */
	int kept;
};

/* The bookkeeping of one run that the driver and the events share. */
struct mrlg_impact_run_state {
	struct mrlg_impact_ws *ws;
	const struct mrlg_impact_opts *opts;
	struct mrlg_impact_result *res;
	int side[MRLG_IMPACT_NEV];	/* sign each event function was last seen with */
	int smax_found;
	double E0;		/* mechanical energy at first contact, J */
	double Fs_comp;		/* peak strut force over the compression stroke, N */
	double Fs_prev;		/* Fs at the start of the current step, N */
	double Q_prev;		/* Q there, m³/s */
	double Fs_rate;		/* dFs/dt there, N/s */
	double dP_rate;		/* d(P2 - P1)/dt there, Pa/s */
	/* The strut at the end of the step the events last looked at, for
	 * its sample row (kept 0: look again). */
	struct mrlg_impact_strut_pt end;
};

/* impact-model.c */

/* Set up ws for a run of st under ip: the prepared strut, the masses, the
 * mode, the counters and ws->ny. */
void mrlg_impact_model_set(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    const struct mrlg_impact_params *ip);

/* The state at first contact (z = 0, dz/dt = Vsink, the strut at rest) into y. */
void mrlg_impact_model_start(struct mrlg_impact_ws *ws, double y[]);

/* The absolute tolerance of each state for rtol (rtol times its scale). */
void mrlg_impact_model_tolerances(const struct mrlg_impact_ws *ws, double rtol, double tol[]);

/* The right-hand side f = dy/dt at (t, y) in the current mode; ws is the
 * struct mrlg_impact_ws.  GSL_SUCCESS, or GSL_EDOM when the strut has no
 * gas or fluid left at y.  The strut and tyre at y are kept for
 * mrlg_impact_strut_at. */
int mrlg_impact_rhs(double t, const double y[], double f[], void *ws);

/* The same for an inner stage of a step: the strut there is not kept for
 * mrlg_impact_strut_at (which still holds the last point mrlg_impact_rhs
 * saw). */
int mrlg_impact_rhs_stage(double t, const double y[], double f[], void *ws);

/* The strut and the tyre force at state y in the current mode (from the
 * last RHS when it was at y).  0, or -1 when the strut is used up. */
int mrlg_impact_strut_at(struct mrlg_impact_ws *ws, const double y[],
    struct mrlg_strut_rates *sr, double *Ft);

/* The same into *pt, with pt->kept set when it came from the last RHS. */
int mrlg_impact_strut_pt(struct mrlg_impact_ws *ws, const double y[],
    struct mrlg_impact_strut_pt *pt);

/* The strut at state y held at rest (s = ds/dt = 0), for the break-out
 * reaction.  0, or -1 when the strut is used up. */
int mrlg_impact_strut_rest(struct mrlg_impact_ws *ws, const double y[], struct mrlg_strut_rates *sr);

/* The tyre force at deflection zw, N (Eq. 3), from ws->tyre. */
double mrlg_impact_tyre_force(struct mrlg_impact_ws *ws, double zw);

/* The stroke at y in the current mode, m (0 while locked). */
double mrlg_impact_stroke(const struct mrlg_impact_ws *ws, const double y[]);

/* One sample of the plateau law's controller into *hd (the controller
 * held so far) at the state y: its stroke, stroke rate and strut force.
 * 0, or -1 if the strut has no gas or fluid at y. */
int mrlg_impact_law_sample(struct mrlg_impact_ws *ws, const double y[],
    struct mrlg_control_held *hd);

/* Hold *hd from the state y on.  Where its command differs from the one
 * held, y's w is set anew if the yield stress steps with it (an ideal
 * coil and fluid), the last RHS kept is stale, and 1 is returned; 0 when
 * the command is the same, -1 if the strut is used up at y. */
int mrlg_impact_law_take(struct mrlg_impact_ws *ws, double y[], const struct mrlg_control_held *hd);

/* The sample row at (t, y, f) and the rates of the strut force and of the
 * valve drop, whose signs show where the peaks of Fs and Q lie; at, if not
 * NULL and kept, is the strut at y from the last RHS.  0, or -1 when the
 * strut is used up. */
int mrlg_impact_sample(struct mrlg_impact_ws *ws, double t, const double y[],
    const double f[], const struct mrlg_impact_strut_pt *at, struct mrlg_impact_sample *o,
    double *Fs_rate, double *dP_rate);

/* Mechanical energy of the masses and tyre with gravity and lift, J. */
double mrlg_impact_mech_energy(const struct mrlg_impact_params *ip, const double y[]);

/* impact-step.c */

/* Use the stepper called name (NULL or rkck: the engine's own Cash-Karp;
 * or one of GSL odeiv2's: gsl-rkck, rk8pd, rkf45, rk4, rk2) for ws->ny states.
 * 0, or -1 with *cause for an unknown name or no memory. */
int mrlg_impact_step_set(struct mrlg_impact_ws *ws, const char *name, char **cause);

/* Forget the stepper's history (after an event changed the state). */
void mrlg_impact_step_reset(struct mrlg_impact_ws *ws);

/* One step of h from (t, y) with derivative f_in there: y becomes the new
 * state, f_out its derivative and ws->yerr the error estimate.  0, or -1
 * when the RHS failed inside the step. */
int mrlg_impact_step_apply(struct mrlg_impact_ws *ws, double t, double h, double y[],
    const double f_in[], double f_out[]);

/* impact-events.c */

/* Set every event's side at a (re)start point y. */
void mrlg_impact_events_reset(struct mrlg_impact_run_state *r, const double y[]);

/* The earliest event that fires inside the accepted step a-b: *k is it (or
 * -1) and *b becomes the state at it; r->end is the strut at b when it is
 * the last RHS's.  Returns 0, or 1 when the step must be taken again
 * shorter (an event that leaves and comes back inside it); the sides are
 * then as they were. */
int mrlg_impact_events_find(struct mrlg_impact_run_state *r, const struct mrlg_impact_point *a,
    struct mrlg_impact_point *b, double hmin, int *k);

/* Do what event k does at point p (unlock, lock, stop, cavitate, ...),
 * restart the solution from p and re-arm the events.  *done is set when
 * the run ends there.  0, or -1 with *cause (the strut bottoms). */
int mrlg_impact_event_apply(struct mrlg_impact_run_state *r, int k, struct mrlg_impact_point *p,
    int *done, char **cause);

/* Cubic Hermite interpolation of the step a-b at time t into y. */
void mrlg_impact_hermite(int ny, const struct mrlg_impact_point *a,
    const struct mrlg_impact_point *b, double t, double y[]);

/* Refine the maximum of Fs (what = -1) or Q (what = -2) inside the step
 * a-b on its interpolant: *v and *t become the interior maximum and its
 * time when it is larger than *v. */
void mrlg_impact_refine_peak(struct mrlg_impact_ws *ws, int what,
    const struct mrlg_impact_point *a, const struct mrlg_impact_point *b, double *v, double *t);

#endif
