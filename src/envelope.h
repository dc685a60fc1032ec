/* envelope.h - the landing envelope: a grid of sink speed x drop mass, every
 * point landed with every strategy of control.h (issue 10 §3).
 *
 * The constant strategy finds each point's best constant yield stress (as
 * Figure 11 does, to 1 Pa; along each row of sink speeds from the answer of
 * the point before), the plateau law runs with its model set to the point's
 * mass and lift, the passive strut keeps the orifice tuned at the worst
 * case.  Each run goes to the end of the compression stroke, where a
 * landing's peak force, stroke and efficiency are all known.  The rows of
 * points run on several threads, each with its own workspace, and the
 * results do not depend on how many. */
#ifndef MRLG_ENVELOPE_H
#define MRLG_ENVELOPE_H

#include <stdatomic.h>

#include "control.h"
#include "impact.h"

/* One landing of the envelope under one strategy. */
struct mrlg_envelope_run {
	int ok;			/* 1: ran to the end of the stroke; 0: bottomed or failed */
	int bottomed;		/* 1: the strut bottomed */
	double Fs_max;		/* peak strut force, N */
	double load_factor;	/* Fs_max / (mp g), - */
	double s_max;		/* maximum stroke, m */
	double eta;		/* shock-strut efficiency, - */
	double I_max;		/* peak coil current, A */
	double P_coil;		/* peak coil power, W */
	double Re_max;		/* peak Reynolds number of the gap (orifice: 0), - */
	double tau_y;		/* constant: the best yield stress, Pa (else 0) */
	unsigned search_runs;	/* constant: the impacts its search took (else 0) */
};

struct mrlg_envelope {
	int n_v, n_m;			/* sink speeds, drop masses */
	double *vsink;			/* n_v sink speeds, m/s */
	double *mp;			/* n_m drop masses, kg */
	struct mrlg_envelope_run *run;	/* [((im n_v) + iv) MRLG_CONTROL_NSTRATEGIES + k] */
	double *gain;			/* the same, percent of the passive peak saved (NAN
					   where a strategy of the point did not finish) */
	double *gain_best;		/* per point: the better MR strategy's gain, percent
					   (NAN likewise) */
	double gain_mean;		/* mean of gain_best over the points where it exists */
	double gain_worst;		/* least gain_best, percent */
	int worst_v, worst_m;		/* where it is */
	int n_gain;			/* points with a gain (no strategy bottomed) */
	int n_bottomed;			/* runs that bottomed */
};

struct mrlg_envelope_spec {
	double v_min, v_max;	/* sink speeds, m/s */
	int n_v;
	double m_min, m_max;	/* drop masses, kg */
	int n_m;
	const struct mrlg_control *plateau;	/* the law (mp, W set per point) */
	const struct mrlg_control *passive;	/* the orifice */
	double tau_max;		/* the constant strategy's range [0, tau_max], Pa */
	double re_per_q;	/* ρ / (μ b): Reynolds number per unit flow, s/m³ */
	const struct mrlg_impact_opts *opts;	/* NULL: defaults (end of stroke is forced) */
	int nthreads;		/* 0: the number of processors */
	/* NULL, or a flag another thread may raise: the threads then start
	 * no further point and the run fails ("cancelled"). */
	const atomic_int *cancel;
};

/* The index of point (iv, im) and strategy k in e->run and e->gain. */
#define MRLG_ENVELOPE_AT(e, iv, im, k) \
	((((size_t)(im) * (e)->n_v) + (iv)) * MRLG_CONTROL_NSTRATEGIES + (k))

/* Land every point of spec on strut st from the base impact (its vsink, mp
 * and control replaced).  0, or -1 with *cause (out of memory).  Free with
 * mrlg_envelope_free, also after a failure. */
int mrlg_envelope_run(struct mrlg_envelope *e, const struct mrlg_envelope_spec *spec,
    const struct mrlg_strut *st, const struct mrlg_impact_params *base, char **cause);

/* What one strategy did over the whole envelope: its gain over the
 * passive strut (worst and mean over the points where every strategy
 * finished, and where the worst is), and its largest peak force over the
 * points where it finished (and where). */
struct mrlg_envelope_stats {
	double gain_worst, gain_mean;	/* percent; NAN when no point compares */
	int worst_v, worst_m;
	int n_gain;			/* points compared */
	double Fs_max;			/* N; NAN when no run finished */
	int peak_v, peak_m;
	int n_ok;			/* runs that finished */
};

/* The stats of strategy k of e into *s; k = MRLG_CONTROL_NSTRATEGIES takes
 * the better MR strategy of each point (gain_best: its gain_worst and
 * gain_mean are e->gain_worst and e->gain_mean; no peak force). */
void mrlg_envelope_stats(const struct mrlg_envelope *e, int k, struct mrlg_envelope_stats *s);

void mrlg_envelope_free(struct mrlg_envelope *e);

#endif
