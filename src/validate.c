/* validate.c - measured drop tests simulated with the case's strut, aligned
 * in time and compared. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "design.h"
#include "error.h"
#include "magnet.h"
#include "units.h"
#include "validate.h"

/* The search for the best offset: a scan of OFFSET_SCAN points over the
 * touchdown found ± OFFSET_SPAN, then golden sections to OFFSET_TOL. */
#define OFFSET_SCAN	41
#define OFFSET_SPAN	5e-3	/* s: a threshold crossing is not further off */
#define OFFSET_TOL	1e-9	/* s */

double
mrlg_validate_sample(const struct mrlg_impact_sample *s, enum mrlg_mq q)
{
	switch (q) {
	case MRLG_MQ_STROKE:
		return s->s;
	case MRLG_MQ_FS:
		return s->Fs;
	case MRLG_MQ_FT:
		return s->Ft;
	case MRLG_MQ_ACC:
		return s->acc;
	case MRLG_MQ_P1:
		return s->P1;
	case MRLG_MQ_P2:
	case MRLG_MQ_N:
		break;
	}
	return s->P2;
}

/* Quantity q of run res at the n times t[i] - offset (increasing), by
 * linear interpolation on its rows, held at the first and last row. */
static void
interpolate(const struct mrlg_impact_result *res, enum mrlg_mq q, const double *t, size_t n,
    double offset, double *out)
{
	const struct mrlg_impact_sample *s = res->series;
	size_t i, k = 0;
	double tau, w;

	for (i = 0; i < n; i++) {
		tau = t[i] - offset;
		if (tau <= s[0].t) {
			out[i] = mrlg_validate_sample(&s[0], q);
			continue;
		}
		while (k + 1 < res->n && s[k + 1].t < tau)
			k++;
		if (k + 1 >= res->n) {
			out[i] = mrlg_validate_sample(&s[res->n - 1], q);
			continue;
		}
		w = (tau - s[k].t) / (s[k + 1].t - s[k].t);
		out[i] = (1.0 - w) * mrlg_validate_sample(&s[k], q) + w * mrlg_validate_sample(&s[k + 1], q);
	}
}

int
mrlg_validate_tau(const struct mrlg_case *c, int i, const struct mrlg_geometry *geo,
    const struct mrlg_materials *mat, double *tau_y, char **cause)
{
	double cur = mrlg_case_list_at(&c->meas_current, i), lo = 0.0, hi, mid;
	int k;

	*tau_y = mrlg_case_list_at(&c->meas_tau_y, i);
	if (*tau_y >= 0.0)
		return 0;
	/* The current rises with the yield stress: bisect on the circuit. */
	hi = c->tau_y_max;
	if (cur > mrlg_magnet_current_for(geo, mat, hi))
		return mrlg_error(cause, "%s: measurement.current: test %d: %g A is more than the "
		    "%g A that makes fluid.tau_y_max in the case's valve", c->file, i + 1, cur,
		    mrlg_magnet_current_for(geo, mat, hi));
	for (k = 0; k < 100 && hi - lo > 1e-9 * c->tau_y_max; k++) {
		mid = 0.5 * (lo + hi);
		if (mrlg_magnet_current_for(geo, mat, mid) < cur)
			lo = mid;
		else
			hi = mid;
	}
	*tau_y = 0.5 * (lo + hi);
	return 0;
}

int
mrlg_validate_simulate(struct mrlg_validation *v, struct mrlg_test *t,
    const struct mrlg_case *c, double offset, unsigned long max_steps, char **cause)
{
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts o;
	struct mrlg_impact_ws *ws;
	struct mrlg_valve valve;
	struct mrlg_strut st;
	int rc;

	valve = mrlg_geometry_valve(&v->geo, c->mu);
	mrlg_case_strut(c, &valve, &st);
	mrlg_case_impact(c, MRLG_WORST, t->tau_y * c->tau_scale, &ip);
	ip.mp = t->ip.mp;
	ip.vsink = t->ip.vsink;
	ip.lift = t->ip.lift;
	t->ip = ip;
	mrlg_case_impact_opts(c, 1, &o);
	if (max_steps > 0)
		o.max_steps = max_steps;
	if ((ws = mrlg_impact_ws_new()) == NULL)
		return mrlg_error(cause, "out of memory");
	rc = mrlg_impact_run(ws, &st, &ip, &o, &t->run, cause);
	mrlg_impact_ws_free(ws);
	v->impacts++;
	if (rc != 0 || t->run.n < 2)
		return rc != 0 ? -1 : mrlg_error(cause, "the simulated run has no time series");
	mrlg_validate_align(t, offset);
	return 0;
}

void
mrlg_validate_align(struct mrlg_test *t, double offset)
{
	int q;

	t->offset = offset;
	for (q = 0; q < MRLG_MQ_N; q++)
		if (t->sim[q] != NULL)
			interpolate(&t->run, q, t->m.t, t->m.n, offset, t->sim[q]);
}

size_t
mrlg_validate_nres(const struct mrlg_test *t)
{
	size_t n = 0;
	int q;

	for (q = 0; q < MRLG_MQ_N; q++)
		if (t->m.v[q] != NULL)
			n += t->i1 - t->i0;
	return n;
}

void
mrlg_validate_residuals(const struct mrlg_test *t, double offset, double *r)
{
	size_t n = t->i1 - t->i0, i;
	int q;

	for (q = 0; q < MRLG_MQ_N; q++) {
		if (t->m.v[q] == NULL)
			continue;
		interpolate(&t->run, q, t->m.t + t->i0, n, offset, r);
		for (i = 0; i < n; i++)
			r[i] = (r[i] - t->m.v[q][t->i0 + i]) / t->sigma[q];
		r += n;
	}
}

/* The sum of squared residuals at an offset. */
static double
offset_cost(const struct mrlg_test *t, double offset, double *r, size_t n)
{
	double s = 0.0;
	size_t i;

	mrlg_validate_residuals(t, offset, r);
	for (i = 0; i < n; i++)
		s += r[i] * r[i];
	return s;
}

/* The offset near t->offset_est that fits the simulation best. */
static int
refine_offset(struct mrlg_test *t, double *best, char **cause)
{
	size_t n = mrlg_validate_nres(t);
	double *r = malloc(n * sizeof *r), step = 2.0 * OFFSET_SPAN / (OFFSET_SCAN - 1);
	double a, b, x1, x2, f1, f2, f, fbest = HUGE_VAL, g = 0.5 * (sqrt(5.0) - 1.0);
	int k;

	if (r == NULL)
		return mrlg_error(cause, "out of memory");
	*best = t->offset_est;
	for (k = 0; k < OFFSET_SCAN; k++) {
		double x = t->offset_est - OFFSET_SPAN + k * step;

		if ((f = offset_cost(t, x, r, n)) < fbest) {
			fbest = f;
			*best = x;
		}
	}
	a = *best - step;
	b = *best + step;
	x1 = b - g * (b - a);
	x2 = a + g * (b - a);
	f1 = offset_cost(t, x1, r, n);
	f2 = offset_cost(t, x2, r, n);
	while (b - a > OFFSET_TOL) {
		if (f1 < f2) {
			b = x2, x2 = x1, f2 = f1;
			x1 = b - g * (b - a);
			f1 = offset_cost(t, x1, r, n);
		} else {
			a = x1, x1 = x2, f1 = f2;
			x2 = a + g * (b - a);
			f2 = offset_cost(t, x2, r, n);
		}
	}
	f = offset_cost(t, 0.5 * (a + b), r, n);
	if (f < fbest)
		*best = 0.5 * (a + b);
	free(r);
	return 0;
}

/* The rows of t from `offset` to the end of its simulated run. */
static int
choose_rows(struct mrlg_test *t, double offset, char **cause)
{
	const struct mrlg_measure *m = &t->m;
	double end = offset + t->run.t_end;

	for (t->i0 = 0; t->i0 < m->n && m->t[t->i0] < offset; t->i0++)
		;
	for (t->i1 = t->i0; t->i1 < m->n && m->t[t->i1] <= end; t->i1++)
		;
	if (t->i1 - t->i0 < MRLG_MEASURE_MIN_ROWS)
		return mrlg_error(cause, "%s: %zu rows lie in the simulated run (%g s to %g s of "
		    "the record), at least %d needed: is the time offset right?", m->file,
		    t->i1 - t->i0, offset, end, MRLG_MEASURE_MIN_ROWS);
	return 0;
}

/* The offset of test i: given, or found in the data; *is_auto says which. */
static int
test_offset(const struct mrlg_case *c, struct mrlg_test *t, int i, char **cause)
{
	char item[MRLG_TEXT_MAX];
	int n = mrlg_case_item(c->meas_offset, 0, NULL, 0);

	mrlg_case_item(c->meas_offset, n == 1 ? 0 : i, item, sizeof item);
	if (strcmp(item, "auto") != 0) {
		t->offset_auto = 0;
		return mrlg_units_to_si(item, "s", &t->offset_est, cause);
	}
	t->offset_auto = 1;
	return mrlg_measure_touchdown(&t->m, &t->offset_est, cause);
}

static int
test_read(const struct mrlg_case *c, struct mrlg_test *t, int i, char **cause)
{
	char item[MRLG_TEXT_MAX], *path = NULL;
	int rc, q;

	mrlg_case_item(c->meas_file, i, item, sizeof item);
	if (item[0] == '/' || c->dir[0] == '\0')
		path = strdup(item);
	else if (asprintf(&path, "%s/%s", c->dir, item) < 0)
		path = NULL;
	if (path == NULL)
		return mrlg_error(cause, "out of memory");
	rc = mrlg_measure_read_file(&t->m, path, cause);
	free(path);
	if (rc != 0)
		return -1;
	for (q = 0; q < MRLG_MQ_N; q++) {
		if (t->m.v[q] == NULL)
			continue;
		t->sigma[q] = mrlg_measure_noise(&t->m, q);
		if ((t->sim[q] = calloc(t->m.n, sizeof *t->sim[q])) == NULL)
			return mrlg_error(cause, "out of memory");
	}
	return 0;
}

/* The largest stroke of rows [0, n) and its row. */
static size_t
stroke_peak(const double *s, size_t n)
{
	size_t i, k = 0;

	for (i = 1; i < n; i++)
		if (s[i] > s[k])
			k = i;
	return k;
}

int
mrlg_validate_metrics(struct mrlg_test *t, char **cause)
{
	const struct mrlg_measure *m = &t->m;
	size_t n = t->i1 - t->i0, k;
	double t_comp = t->offset + (t->run.t_s_max > 0 ? t->run.t_s_max : t->run.t_end);
	const double *fs = m->v[MRLG_MQ_FS], *s = m->v[MRLG_MQ_STROKE];
	char *why = NULL;
	int q;

	for (q = 0; q < MRLG_MQ_N; q++) {
		if (m->v[q] == NULL)
			continue;
		if (mrlg_compare_curves(m->t + t->i0, m->v[q] + t->i0, t->sim[q] + t->i0, n,
		    t_comp, &t->cmp[q], &why) != 0) {
			mrlg_error(cause, "%s: %s: %s", m->file, mrlg_mq_label(q), why);
			free(why);
			return -1;
		}
	}
	t->s_max_sim = t->run.s_max;
	t->E_sim = t->run.E_absorbed;
	t->s_max_meas = t->E_meas = 0.0;
	if (s != NULL) {
		k = stroke_peak(s + t->i0, n);
		t->s_max_meas = s[t->i0 + k];
		if (fs != NULL)
			t->E_meas = mrlg_compare_work(fs + t->i0, s + t->i0, k + 1);
	}
	return 0;
}

/* The summary of one test: key suffix, unit, label; the value by index. */
static const struct {
	const char *suffix, *unit, *label;
	int need;	/* the quantity it needs, or -1 for none */
} val_keys[MRLG_VALIDATE_NKEYS] = {
	{ "peak_force_error", "N", "measured test: simulated - measured peak strut force", MRLG_MQ_FS },
	{ "peak_force_error_pct", "1", "measured test: peak strut force error, % of measured", MRLG_MQ_FS },
	{ "peak_force_time_error", "s", "measured test: time-of-peak error of the strut force", MRLG_MQ_FS },
	{ "rms_force", "N", "measured test: RMS strut-force error, whole record", MRLG_MQ_FS },
	{ "nrmse_force", "1", "measured test: normalised RMS strut-force error, whole record", MRLG_MQ_FS },
	{ "nrmse_force_stroke", "1", "measured test: normalised RMS strut-force error, compression stroke", MRLG_MQ_FS },
	{ "corr_force", "1", "measured test: correlation of simulated and measured strut force", MRLG_MQ_FS },
	{ "stroke_error", "m", "measured test: simulated - measured maximum stroke", MRLG_MQ_STROKE },
	{ "nrmse_stroke", "1", "measured test: normalised RMS stroke error, whole record", MRLG_MQ_STROKE },
	{ "corr_stroke", "1", "measured test: correlation of simulated and measured stroke", MRLG_MQ_STROKE },
	{ "energy_measured", "J", "measured test: measured work of Fs to maximum stroke", MRLG_MQ_N },
	{ "energy_simulated", "J", "measured test: simulated work of Fs to maximum stroke", MRLG_MQ_N },
	{ "time_offset", "s", "measured test: time of touchdown in the record", -1 },
	{ "rows_used", "1", "measured test: rows of the file used", -1 },
	{ "rows_skipped", "1", "measured test: rows skipped for a missing value", -1 },
	{ "rows_compared", "1", "measured test: rows within the simulated run", -1 },
};

static double
val_value(const struct mrlg_test *t, int k)
{
	const struct mrlg_compare *fs = &t->cmp[MRLG_MQ_FS], *s = &t->cmp[MRLG_MQ_STROKE];
	const double v[MRLG_VALIDATE_NKEYS] = {
		fs->peak_error, fs->peak_error_pct, fs->t_peak_error, fs->rms, fs->nrmse,
		fs->nrmse_comp, fs->corr, t->s_max_sim - t->s_max_meas, s->nrmse, s->corr,
		t->E_meas, t->E_sim, t->offset, (double)t->m.n, (double)t->m.skipped,
		(double)(t->i1 - t->i0),
	};

	return v[k];
}

size_t
mrlg_validate_quantities(const struct mrlg_validation *v, struct mrlg_quantity *out,
    size_t max)
{
	size_t n = 0;
	int i, k, need;

	for (i = 0; i < v->n; i++) {
		const struct mrlg_test *t = &v->test[i];

		for (k = 0; k < MRLG_VALIDATE_NKEYS; k++) {
			need = val_keys[k].need;
			if (need == MRLG_MQ_N && (t->m.v[MRLG_MQ_FS] == NULL ||
			    t->m.v[MRLG_MQ_STROKE] == NULL))
				continue;
			if (need >= 0 && need < MRLG_MQ_N && t->m.v[need] == NULL)
				continue;
			if (out != NULL && n < max)
				out[n] = (struct mrlg_quantity){ v->key[i][k], val_value(t, k),
				    val_keys[k].unit, val_keys[k].label, t->m.file, NULL };
			n++;
		}
	}
	return n;
}

/* The summary keys of test i. */
static void
val_name_keys(struct mrlg_validation *v, int i)
{
	int k;

	for (k = 0; k < MRLG_VALIDATE_NKEYS; k++) {
		if (i == 0)
			snprintf(v->key[i][k], sizeof v->key[i][k], "measured.%s", val_keys[k].suffix);
		else
			snprintf(v->key[i][k], sizeof v->key[i][k], "measured%d.%s", i + 1,
			    val_keys[k].suffix);
	}
}

int
mrlg_validate_run(struct mrlg_validation *v, const struct mrlg_case *c,
    const struct mrlg_geometry *geo, const struct mrlg_materials *mat, char **cause)
{
	int i, n = mrlg_case_item(c->meas_file, 0, NULL, 0);
	struct mrlg_impact_params ip;
	struct mrlg_test *t;
	double off;

	memset(v, 0, sizeof *v);
	v->geo = *geo;
	v->mat = mat;
	for (i = 0; i < n; i++) {
		t = &v->test[i];
		mrlg_impact_result_init(&t->run);
		v->n = i + 1;
		val_name_keys(v, i);
		if (test_read(c, t, i, cause) != 0)
			return -1;
		if (mrlg_validate_tau(c, i, geo, mat, &t->tau_y, cause) != 0)
			return -1;
		mrlg_case_impact(c, MRLG_WORST, t->tau_y, &ip);
		if (mrlg_case_list_at(&c->meas_mp, i) >= 0)
			ip.mp = mrlg_case_list_at(&c->meas_mp, i);
		if (mrlg_case_list_at(&c->meas_Vsink, i) >= 0)
			ip.vsink = mrlg_case_list_at(&c->meas_Vsink, i);
		if (mrlg_case_list_at(&c->meas_L, i) >= 0)
			ip.lift = mrlg_case_list_at(&c->meas_L, i);
		t->ip = ip;
		if (test_offset(c, t, i, cause) != 0)
			return -1;
		if (mrlg_validate_simulate(v, t, c, t->offset_est, 0, cause) != 0) {
			char *inner = *cause;

			*cause = NULL;
			mrlg_error(cause, "%s: the simulated test: %s", t->m.file, inner);
			free(inner);
			return -1;
		}
		off = t->offset_est;
		if (choose_rows(t, off, cause) != 0)
			return -1;
		if (t->offset_auto) {
			if (refine_offset(t, &off, cause) != 0 || choose_rows(t, off, cause) != 0)
				return -1;
			mrlg_validate_align(t, off);
		}
		if (mrlg_validate_metrics(t, cause) != 0)
			return -1;
	}
	return 0;
}

void
mrlg_validate_free(struct mrlg_validation *v)
{
	int i, q;

	for (i = 0; i < v->n; i++) {
		mrlg_measure_free(&v->test[i].m);
		mrlg_impact_result_free(&v->test[i].run);
		for (q = 0; q < MRLG_MQ_N; q++)
			free(v->test[i].sim[q]);
	}
	memset(v, 0, sizeof *v);
}
