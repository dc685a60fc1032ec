/* review.c - the impacts of a design review, each with its time series. */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "review.h"

void
mrlg_review_strut(struct mrlg_strut *st, const struct mrlg_case *c, const struct mrlg_valve *v)
{
	memset(st, 0, sizeof *st);
	st->Pa0 = c->Pa0;
	st->va0 = c->va0;
	st->v10 = c->v10;
	st->v20 = c->v20;
	st->a2i = c->a2i;
	st->a2o = c->a2o;
	st->m = c->m;
	st->beta = c->beta;
	st->stroke = c->stroke;
	st->valve = *v;
}

/* The impact (mp, Vsink, L) of case c at yield stress tau_y; L < 0 keeps the
 * worst case's lift (the [soft] and [vsoft] convention). */
static struct mrlg_impact_params
params(const struct mrlg_case *c, double mp, double vsink, double lift, double tau_y)
{
	return (struct mrlg_impact_params){
		.mp = mp, .mw = c->mw, .lift = lift < 0 ? c->L : lift, .vsink = vsink,
		.c = c->c, .r = c->r, .g = c->g, .tau_y = tau_y,
	};
}

static size_t
add(struct mrlg_review *rv, enum mrlg_review_kind kind, const struct mrlg_impact_params *ip,
    const struct mrlg_valve *v, const char *name)
{
	struct mrlg_review_run *r = &rv->runs[rv->n];

	r->kind = kind;
	r->ip = *ip;
	r->valve = *v;
	snprintf(r->name, sizeof r->name, "%s", name);
	mrlg_impact_result_init(&r->res);
	return rv->n++;
}

/* The run of [first, first + n) with the lowest peak strut force among those
 * that completed; first if none did. */
static size_t
lowest_peak(const struct mrlg_review *rv, size_t first, size_t n)
{
	size_t i, best = first;
	int found = 0;

	for (i = first; i < first + n; i++) {
		if (!rv->runs[i].ok)
			continue;
		if (!found || rv->runs[i].res.Fs_max < rv->runs[best].res.Fs_max)
			best = i;
		found = 1;
	}
	return best;
}

int
mrlg_review_run(struct mrlg_review *rv, const struct mrlg_case *c,
    const struct mrlg_valve *pre, const struct mrlg_valve *fin, mrlg_progress_fn progress,
    void *arg, char **cause)
{
	static const double factors[MRLG_REVIEW_N_GAPS] = MRLG_REVIEW_GAP_FACTORS;
	struct mrlg_impact_params worst = params(c, c->mp, c->Vsink, c->L, c->tau_y_max), ip;
	struct mrlg_impact_opts opts;
	struct mrlg_impact_ws *ws;
	struct mrlg_strut st;
	struct mrlg_valve v;
	struct mrlg_review_run *r;
	char *why = NULL, name[64];
	size_t i, total;
	int k;

	struct mrlg_gaptune_spec spec = {
		.l = c->l, .d = c->d_pre, .alpha = c->alpha_pre, .h_lo = c->h_min, .h_hi = c->h_max,
		.h_tol = 1e-7,
	};
	struct mrlg_valve tuned = *pre;

	memset(rv, 0, sizeof *rv);
	total = MRLG_REVIEW_N_GAPS + 3 + 2 * (size_t)c->tau_levels.n;
	if ((rv->runs = calloc(total, sizeof *rv->runs)) == NULL)
		return mrlg_error(cause, "out of memory");
	if (mrlg_impact_params_check(&worst, cause) != 0)
		return -1;
	if ((ws = mrlg_impact_ws_new()) == NULL)
		return mrlg_error(cause, "out of memory");

	/* Steps A-E: the preliminary gap of lowest worst-case peak force. */
	if (progress)
		progress(arg, 0.0);
	mrlg_review_strut(&st, c, pre);
	rv->tuned = mrlg_gaptune_run(ws, &st, &worst, &spec, NULL, NULL, &rv->tune, &why) == 0;
	if (rv->tuned)
		tuned.h = rv->tune.h;
	else
		snprintf(rv->tune_why, sizeof rv->tune_why, "%s", why ? why : "failed");
	free(why);
	why = NULL;
	pre = &tuned;

	rv->gap0 = rv->n;
	rv->n_gaps = MRLG_REVIEW_N_GAPS;
	for (k = 0; k < MRLG_REVIEW_N_GAPS; k++) {
		v = *pre;
		v.h = pre->h * factors[k];
		snprintf(name, sizeof name, "preliminary, h = %.3g mm", v.h * 1e3);
		add(rv, MRLG_REVIEW_GAP, &worst, &v, name);
	}
	rv->worst_pre = add(rv, MRLG_REVIEW_WORST_PRE, &worst, pre, "worst case, preliminary");
	rv->worst_final = add(rv, MRLG_REVIEW_WORST_FINAL, &worst, fin, "worst case, final");
	rv->n_tau = (size_t)c->tau_levels.n;
	rv->soft0 = rv->n;
	for (k = 0; k < c->tau_levels.n; k++) {
		ip = params(c, c->soft.mp, c->soft.Vsink, c->soft.L, c->tau_levels.v[k]);
		snprintf(name, sizeof name, "soft, tau_y = %.3g kPa", ip.tau_y * 1e-3);
		add(rv, MRLG_REVIEW_SOFT, &ip, fin, name);
	}
	rv->vsoft0 = rv->n;
	for (k = 0; k < c->tau_levels.n; k++) {
		ip = params(c, c->vsoft.mp, c->vsoft.Vsink, c->vsoft.L, c->tau_levels.v[k]);
		snprintf(name, sizeof name, "very soft, tau_y = %.3g kPa", ip.tau_y * 1e-3);
		add(rv, MRLG_REVIEW_VSOFT, &ip, fin, name);
	}
	ip = worst;
	ip.tau_y = 0;
	rv->failsafe = add(rv, MRLG_REVIEW_FAILSAFE, &ip, fin, "fail-safe, tau_y = 0");

	mrlg_impact_opts_default(&opts);
	opts.rtol = c->rtol;
	opts.t_max = c->t_end;
	opts.series = 1;
	for (i = 0; i < rv->n; i++) {
		r = &rv->runs[i];
		if (progress)
			progress(arg, 0.3 + 0.5 * (double)i / (double)rv->n);
		mrlg_review_strut(&st, c, &r->valve);
		r->ok = mrlg_impact_run(ws, &st, &r->ip, &opts, &r->res, &why) == 0;
		if (!r->ok)
			snprintf(r->why, sizeof r->why, "%s", why ? why : "failed");
		free(why);
		why = NULL;
	}
	/* §4.4: the best constant τy of each less severe impact. */
	if (progress)
		progress(arg, 0.8);
	mrlg_review_strut(&st, c, fin);
	ip = params(c, c->soft.mp, c->soft.Vsink, c->soft.L, 0);
	rv->soft_searched = mrlg_gaptune_best_tau(ws, &st, &ip, c->tau_y_max, 100, NULL, NULL,
	    &rv->soft_tau, NULL) == 0;
	ip = params(c, c->vsoft.mp, c->vsoft.Vsink, c->vsoft.L, 0);
	rv->vsoft_searched = mrlg_gaptune_best_tau(ws, &st, &ip, c->tau_y_max, 100, NULL, NULL,
	    &rv->vsoft_tau, NULL) == 0;
	if (progress)
		progress(arg, 1.0);
	mrlg_impact_ws_free(ws);
	rv->gap_best = lowest_peak(rv, rv->gap0, rv->n_gaps);
	rv->soft_best = lowest_peak(rv, rv->soft0, rv->n_tau);
	rv->vsoft_best = lowest_peak(rv, rv->vsoft0, rv->n_tau);
	return 0;
}

void
mrlg_review_free(struct mrlg_review *rv)
{
	size_t i;

	for (i = 0; i < rv->n; i++)
		mrlg_impact_result_free(&rv->runs[i].res);
	free(rv->runs);
	memset(rv, 0, sizeof *rv);
}
