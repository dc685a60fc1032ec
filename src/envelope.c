/* envelope.c - every landing of the envelope under every strategy, on
 * threads that take rows of points (one drop mass each) from a shared
 * counter. */
#include <config.h>

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "envelope.h"
#include "error.h"
#include "gaptune.h"

#define ENVELOPE_MAX_THREADS 64
#define ENVELOPE_MAX_STEPS 20000	/* a landing needing more chatters: recorded as failed */
#define TAU_TOL 1.0	/* the best yield stress to 1 Pa, as Figure 11's (design.c) */
/* A row of the grid (one drop mass) is run in this many pieces, each along
 * its sink speeds in order, each point's search starting from the point
 * before it: 7 whole rows on 2 processors left one idle for a seventh of
 * the run, 14 half rows balance. */
#define ROW_PIECES 2

struct job {
	struct mrlg_envelope *e;
	const struct mrlg_envelope_spec *spec;
	const struct mrlg_strut *st;
	const struct mrlg_impact_params *base;
	struct mrlg_impact_opts opts;
	pthread_mutex_t lock;
	size_t next;		/* the next piece of a row to take */
	int oom;
	int cancelled;		/* spec->cancel was seen raised */
};

/* One run into *out from its result. */
static void
run_keep(const struct job *j, const struct mrlg_impact_params *ip, int rc,
    const struct mrlg_impact_result *r, struct mrlg_envelope_run *out)
{
	out->ok = rc == 0;
	out->bottomed = r->bottomed;
	out->Fs_max = r->Fs_max;
	out->load_factor = r->Fs_max / (ip->mp * ip->g);
	out->s_max = r->s_max;
	out->eta = r->eta;
	out->I_max = r->I_max;
	out->P_coil = r->P_coil_max;
	out->Re_max = j->spec->re_per_q * r->Q_max;
}

/* Every strategy at point (iv, im); the constant strategy's search starts
 * from tau0, the best yield stress of the point before in the row (< 0: the
 * first, searched from 0 as Figure 11's are). */
static void
point_run(struct job *j, struct mrlg_impact_ws *ws, int iv, int im, double tau0)
{
	struct mrlg_envelope *e = j->e;
	int rc;
	struct mrlg_envelope_run *out = &e->run[MRLG_ENVELOPE_AT(e, iv, im, 0)];
	struct mrlg_impact_params ip = *j->base;
	struct mrlg_impact_result r;
	struct mrlg_tau_result best;
	struct mrlg_control law;

	ip.vsink = e->vsink[iv];
	ip.mp = e->mp[im];
	mrlg_impact_result_init(&r);
	/* constant: the best yield stress, then its run */
	ip.control = NULL;
	ip.tau_y = 0.0;
	best.evals = 0;
	if (mrlg_gaptune_best_tau_from(ws, j->st, &ip, j->spec->tau_max, TAU_TOL, tau0, NULL,
	    NULL, &best, NULL) == 0)
		ip.tau_y = best.tau_y;
	rc = mrlg_impact_run(ws, j->st, &ip, &j->opts, &r, NULL);
	run_keep(j, &ip, rc, &r, &out[MRLG_CONTROL_CONSTANT]);
	out[MRLG_CONTROL_CONSTANT].tau_y = ip.tau_y;
	out[MRLG_CONTROL_CONSTANT].search_runs = best.evals;
	/* plateau: the law with the point's mass and lift */
	law = *j->spec->plateau;
	mrlg_control_setup(&law, j->st, &ip, law.s_target / mrlg_strut_stroke_limit(j->st));
	ip.tau_y = 0.0;
	ip.control = &law;
	rc = mrlg_impact_run(ws, j->st, &ip, &j->opts, &r, NULL);
	run_keep(j, &ip, rc, &r, &out[MRLG_CONTROL_PLATEAU]);
	/* passive: the orifice tuned at the worst case */
	ip.control = j->spec->passive;
	rc = mrlg_impact_run(ws, j->st, &ip, &j->opts, &r, NULL);
	run_keep(j, &ip, rc, &r, &out[MRLG_CONTROL_PASSIVE]);
	out[MRLG_CONTROL_PASSIVE].Re_max = 0.0;
	mrlg_impact_result_free(&r);
}

/* 1 if the envelope's cancel flag is raised; the job remembers it. */
static int
cancel_seen(struct job *j)
{
	if (j->spec->cancel == NULL ||
	    !atomic_load_explicit(j->spec->cancel, memory_order_relaxed))
		return 0;
	pthread_mutex_lock(&j->lock);
	j->cancelled = 1;
	pthread_mutex_unlock(&j->lock);
	return 1;
}

static void *
worker(void *arg)
{
	struct job *j = arg;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	const struct mrlg_envelope *e = j->e;
	int len = (e->n_v + ROW_PIECES - 1) / ROW_PIECES, im, iv, iv0;
	size_t piece;

	if (ws == NULL) {
		pthread_mutex_lock(&j->lock);
		j->oom = 1;
		pthread_mutex_unlock(&j->lock);
		return NULL;
	}
	while (!cancel_seen(j)) {
		pthread_mutex_lock(&j->lock);
		piece = j->next++;
		pthread_mutex_unlock(&j->lock);
		if (piece >= (size_t)e->n_m * ROW_PIECES)
			break;
		/* Along the piece of the row in order, so that each point's
		 * start, and so its result, is the same on any number of
		 * threads; a cancel is seen before each point. */
		im = (int)(piece / ROW_PIECES);
		iv0 = (int)(piece % ROW_PIECES) * len;
		for (iv = iv0; iv < iv0 + len && iv < e->n_v && !cancel_seen(j); iv++)
			point_run(j, ws, iv, im, iv == iv0 ? -1.0 : e->run[MRLG_ENVELOPE_AT(e,
			    iv - 1, im, MRLG_CONTROL_CONSTANT)].tau_y);
	}
	mrlg_impact_ws_free(ws);
	return NULL;
}

/* The gains over the passive strut, and their worst and mean. */
static void
envelope_gains(struct mrlg_envelope *e)
{
	const struct mrlg_envelope_run *r;
	int iv, im, k, have;
	double g, sum = 0.0;
	size_t at;

	e->gain_worst = 0.0;
	e->n_gain = 0;
	e->n_bottomed = 0;
	for (im = 0; im < e->n_m; im++) {
		for (iv = 0; iv < e->n_v; iv++) {
			at = MRLG_ENVELOPE_AT(e, iv, im, 0);
			r = &e->run[at];
			have = 1;
			for (k = 0; k < MRLG_CONTROL_NSTRATEGIES; k++) {
				e->n_bottomed += r[k].bottomed;
				have &= r[k].ok;
			}
			for (k = 0; k < MRLG_CONTROL_NSTRATEGIES; k++)
				e->gain[at + k] = have ? 100.0 * (r[MRLG_CONTROL_PASSIVE].Fs_max -
				    r[k].Fs_max) / r[MRLG_CONTROL_PASSIVE].Fs_max : NAN;
			g = fmax(e->gain[at + MRLG_CONTROL_CONSTANT], e->gain[at + MRLG_CONTROL_PLATEAU]);
			e->gain_best[(size_t)im * e->n_v + iv] = g;
			if (!have)
				continue;
			if (e->n_gain == 0 || g < e->gain_worst) {
				e->gain_worst = g;
				e->worst_v = iv;
				e->worst_m = im;
			}
			sum += g;
			e->n_gain++;
		}
	}
	e->gain_mean = e->n_gain > 0 ? sum / e->n_gain : 0.0;
}

int
mrlg_envelope_run(struct mrlg_envelope *e, const struct mrlg_envelope_spec *spec,
    const struct mrlg_strut *st, const struct mrlg_impact_params *base, char **cause)
{
	pthread_t tid[ENVELOPE_MAX_THREADS];
	struct job j;
	size_t n;
	long ncpu;
	int i, nt, started = 0;

	memset(e, 0, sizeof *e);
	if (spec->n_v < 1 || spec->n_m < 1 || (long)spec->n_v * spec->n_m > 10000000L)
		return mrlg_error(cause, "envelope: bad grid %d x %d", spec->n_v, spec->n_m);
	e->n_v = spec->n_v;
	e->n_m = spec->n_m;
	n = (size_t)e->n_v * e->n_m;
	e->vsink = calloc(e->n_v, sizeof *e->vsink);
	e->mp = calloc(e->n_m, sizeof *e->mp);
	e->run = calloc(n * MRLG_CONTROL_NSTRATEGIES, sizeof *e->run);
	e->gain = calloc(n * MRLG_CONTROL_NSTRATEGIES, sizeof *e->gain);
	e->gain_best = calloc(n, sizeof *e->gain_best);
	if (e->vsink == NULL || e->mp == NULL || e->run == NULL || e->gain == NULL ||
	    e->gain_best == NULL)
		return mrlg_error(cause, "envelope: out of memory");
	for (i = 0; i < e->n_v; i++)
		e->vsink[i] = e->n_v > 1 ? spec->v_min + (spec->v_max - spec->v_min) * i /
		    (e->n_v - 1) : spec->v_min;
	for (i = 0; i < e->n_m; i++)
		e->mp[i] = e->n_m > 1 ? spec->m_min + (spec->m_max - spec->m_min) * i /
		    (e->n_m - 1) : spec->m_min;
	memset(&j, 0, sizeof j);
	j.e = e;
	j.spec = spec;
	j.st = st;
	j.base = base;
	if (spec->opts != NULL)
		j.opts = *spec->opts;
	else
		mrlg_impact_opts_default(&j.opts);
	j.opts.end = MRLG_IMPACT_END_STROKE;
	j.opts.series = 0;
	j.opts.max_steps = ENVELOPE_MAX_STEPS;
	pthread_mutex_init(&j.lock, NULL);
	ncpu = sysconf(_SC_NPROCESSORS_ONLN);
	nt = spec->nthreads > 0 ? spec->nthreads : ncpu > 0 ? (int)ncpu : 1;
	if (nt > ENVELOPE_MAX_THREADS)
		nt = ENVELOPE_MAX_THREADS;
	if (nt > e->n_m * ROW_PIECES)
		nt = e->n_m * ROW_PIECES;
	for (i = 1; i < nt; i++) {
		if (pthread_create(&tid[i], NULL, worker, &j) != 0)
			break;
		started++;
	}
	worker(&j);
	for (i = 1; i <= started; i++)
		pthread_join(tid[i], NULL);
	pthread_mutex_destroy(&j.lock);
	if (j.oom)
		return mrlg_error(cause, "envelope: out of memory");
	if (j.cancelled)
		return mrlg_error(cause, "envelope: cancelled");
	envelope_gains(e);
	return 0;
}

void
mrlg_envelope_stats(const struct mrlg_envelope *e, int k, struct mrlg_envelope_stats *s)
{
	const struct mrlg_envelope_run *r;
	const double *g;
	double sum = 0.0;
	int iv, im;

	memset(s, 0, sizeof *s);
	s->gain_worst = s->gain_mean = s->Fs_max = NAN;
	for (im = 0; im < e->n_m; im++) {
		for (iv = 0; iv < e->n_v; iv++) {
			if (k < MRLG_CONTROL_NSTRATEGIES) {
				r = &e->run[MRLG_ENVELOPE_AT(e, iv, im, k)];
				g = &e->gain[MRLG_ENVELOPE_AT(e, iv, im, k)];
				if (r->ok && (s->n_ok++ == 0 || r->Fs_max > s->Fs_max)) {
					s->Fs_max = r->Fs_max;
					s->peak_v = iv;
					s->peak_m = im;
				}
			} else {
				g = &e->gain_best[(size_t)im * e->n_v + iv];
			}
			if (isnan(*g))
				continue;
			if (s->n_gain++ == 0 || *g < s->gain_worst) {
				s->gain_worst = *g;
				s->worst_v = iv;
				s->worst_m = im;
			}
			sum += *g;
		}
	}
	if (s->n_gain > 0)
		s->gain_mean = sum / s->n_gain;
}

void
mrlg_envelope_free(struct mrlg_envelope *e)
{
	free(e->vsink);
	free(e->mp);
	free(e->run);
	free(e->gain);
	free(e->gain_best);
	memset(e, 0, sizeof *e);
}
