/* review.c - the impacts of a design review, each with its time series:
 * the Figure 7 gaps run here, the rest taken from the design flow. */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "error.h"
#include "review.h"

static struct mrlg_review_run *
add(struct mrlg_review *rv, enum mrlg_review_kind kind, enum mrlg_case_impact_kind impact,
    double tau_y, const struct mrlg_valve *v, const struct mrlg_impact_result *res,
    const char *name)
{
	struct mrlg_review_run *r = &rv->runs[rv->n++];

	r->kind = kind;
	mrlg_case_impact(&rv->f->c, impact, tau_y, &r->ip);
	r->valve = *v;
	r->ok = 1;
	r->res = res != NULL ? res : &r->own;
	snprintf(r->name, sizeof r->name, "%s", name);
	return r;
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
		if (!found || rv->runs[i].res->Fs_max < rv->runs[best].res->Fs_max)
			best = i;
		found = 1;
	}
	return best;
}

/* Figure 7: the preliminary valve at its tuned gap and the round gaps
 * about it. */
static int
run_gaps(struct mrlg_review *rv, char **cause)
{
	const struct mrlg_flow *f = rv->f;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_review_run *r;
	struct mrlg_strut st;
	struct mrlg_valve v;
	double h[MRLG_FIG7_GAPS_MAX];
	char name[64], *why = NULL;
	size_t k, n, tuned;

	if (ws == NULL)
		return mrlg_error(cause, "out of memory");
	n = mrlg_fig7_gaps(f->prelim_valve.h, h, &tuned);
	rv->gap_tuned = rv->n + tuned;
	for (k = 0; k < n; k++) {
		v = f->prelim_valve;
		v.h = h[k];
		/* The round gaps by their two digits, "0.50 mm". */
		if (k == tuned)
			snprintf(name, sizeof name, "preliminary, tuned h = %.4g mm", v.h * 1e3);
		else
			snprintf(name, sizeof name, "preliminary, h = %#.2g mm", v.h * 1e3);
		r = add(rv, MRLG_REVIEW_GAP, MRLG_WORST, f->c.tau_y_max, &v, NULL, name);
		mrlg_impact_result_init(&r->own);
		mrlg_case_strut(&f->c, &v, &st);
		r->ok = mrlg_impact_run(ws, &st, &r->ip, &f->opts, &r->own, &why) == 0;
		if (!r->ok)
			snprintf(r->why, sizeof r->why, "%s", why ? why : "failed");
		free(why);
		why = NULL;
	}
	mrlg_impact_ws_free(ws);
	return 0;
}

int
mrlg_review_run(struct mrlg_review *rv, const struct mrlg_flow *f, int gaps, char **cause)
{
	const struct mrlg_case *c = &f->c;
	const struct mrlg_valve *fin = &f->case_valve;
	struct mrlg_review_run *r;
	char name[64];
	int k;

	memset(rv, 0, sizeof *rv);
	rv->f = f;
	rv->runs = calloc(MRLG_REVIEW_N_GAPS + 3 + 2 * (size_t)c->tau_levels.n, sizeof *rv->runs);
	if (rv->runs == NULL)
		return mrlg_error(cause, "out of memory");
	rv->gap0 = rv->gap_tuned = rv->n;
	if (gaps && run_gaps(rv, cause) != 0)
		return -1;
	rv->n_gaps = rv->n - rv->gap0;
	rv->worst_pre = rv->n;
	add(rv, MRLG_REVIEW_WORST_PRE, MRLG_WORST, c->tau_y_max, &f->prelim_valve, &f->prelim_run,
	    "worst case, preliminary");
	rv->worst_final = rv->n;
	r = add(rv, MRLG_REVIEW_WORST_FINAL, MRLG_WORST, c->tau_y_max, fin, &f->worst_run,
	    "worst case, final");
	if (f->worst_bottoms) {
		r->ok = 0;
		snprintf(r->why, sizeof r->why, "%s", f->worst_cause);
	}
	rv->n_tau = (size_t)f->soft.n;
	rv->soft0 = rv->n;
	for (k = 0; k < f->soft.n; k++) {
		snprintf(name, sizeof name, "soft, tau_y = %.3g kPa", f->soft.tau[k] * 1e-3);
		add(rv, MRLG_REVIEW_SOFT, MRLG_SOFT, f->soft.tau[k], fin, &f->soft.level[k], name);
	}
	rv->vsoft0 = rv->n;
	for (k = 0; k < f->vsoft.n; k++) {
		snprintf(name, sizeof name, "very soft, tau_y = %.3g kPa", f->vsoft.tau[k] * 1e-3);
		add(rv, MRLG_REVIEW_VSOFT, MRLG_VSOFT, f->vsoft.tau[k], fin, &f->vsoft.level[k],
		    name);
	}
	rv->failsafe = rv->n;
	r = add(rv, MRLG_REVIEW_FAILSAFE, MRLG_WORST, 0.0, fin, &f->failsafe_run,
	    "fail-safe, tau_y = 0");
	if (f->failsafe_bottoms) {
		r->ok = 0;
		snprintf(r->why, sizeof r->why, "%s", f->failsafe_cause);
	}
	rv->soft_best = lowest_peak(rv, rv->soft0, rv->n_tau);
	rv->vsoft_best = lowest_peak(rv, rv->vsoft0, rv->n_tau);
	return 0;
}

void
mrlg_review_free(struct mrlg_review *rv)
{
	size_t i;

	for (i = 0; i < rv->n; i++)
		if (rv->runs[i].res == &rv->runs[i].own)
			mrlg_impact_result_free(&rv->runs[i].own);
	free(rv->runs);
	memset(rv, 0, sizeof *rv);
}
