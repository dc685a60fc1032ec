/* survey-stats.c - the statistics and the merge of survey outputs; the
 * numbers are the engine's (stats.h), this file reads rows and prints. */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "atomic.h"
#include "error.h"
#include "stats.h"
#include "survey-read.h"
#include "survey-stats.h"
#include "survey.h"
#include "units.h"

#define NSTATUS (MRLG_SURVEY_OUT_OF_RANGE + 1)

static const double percentiles[] = { 0.01, 0.05, 0.50, 0.95, 0.99, 0.999 };
static const char *const percentile_names[] = { "p1", "p5", "p50", "p95", "p99", "p99.9" };
#define NPCT (sizeof percentiles / sizeof percentiles[0])

struct stats {
	int nf;
	struct survey_csv *f;
	uint64_t rows, status[NSTATUS];
	struct mrlg_moments m[SURVEY_READ_COLS];
	struct mrlg_quantiles *q[SURVEY_READ_COLS];
	uint64_t *hist;		/* ncols × bins */
	int hist_filled;	/* 1 after the pass that counted them */
	int lim_col;		/* column of the limit, -1: none */
	double lim;		/* SI of that column */
	uint64_t exceed;	/* landed rows above the limit */
};

static int
stats_open(struct stats *st, const char *const *files, int n, char **cause)
{
	int i;

	st->nf = n;
	if ((st->f = calloc((size_t)n, sizeof *st->f)) == NULL)
		return mrlg_error(cause, "out of memory");
	for (i = 0; i < n; i++) {
		if (survey_csv_open(&st->f[i], files[i], cause) != 0)
			return -1;
		if (strcmp(st->f[i].header, st->f[0].header) != 0)
			return mrlg_error(cause, "%s:1: not the same survey as %s (the headers "
			    "differ)", files[i], files[0]);
	}
	return 0;
}

static void
stats_close(struct stats *st)
{
	int i, k;

	for (i = 0; i < st->nf && st->f != NULL; i++)
		survey_csv_close(&st->f[i]);
	free(st->f);
	for (k = 0; k < SURVEY_READ_COLS; k++)
		mrlg_quantiles_free(st->q[k]);
	free(st->hist);
}

/* "COLUMN=VALUE" into the limit's column and value in that column's unit. */
static int
stats_limit(struct stats *st, const char *spec, char **cause)
{
	const struct survey_csv *f = &st->f[0];
	const char *eq;
	char *why = NULL;
	int k;

	st->lim_col = -1;
	if (spec == NULL)
		return 0;
	if ((eq = strchr(spec, '=')) == NULL)
		return mrlg_error(cause, "--limit %s: expected COLUMN=VALUE", spec);
	for (k = 0; k < f->ncols; k++)
		if (strlen(f->name[k]) == (size_t)(eq - spec) &&
		    strncmp(f->name[k], spec, (size_t)(eq - spec)) == 0)
			break;
	if (k == f->ncols)
		return mrlg_error(cause, "--limit %.*s: no such column in %s", (int)(eq - spec),
		    spec, f->path);
	if (mrlg_units_to_si(eq + 1, f->unit[k], &st->lim, &why) != 0) {
		mrlg_error(cause, "--limit %s: %s", spec, why ? why : "invalid");
		free(why);
		return -1;
	}
	st->lim_col = k;
	return 0;
}

/* One pass over every row of every file; fn sees each landed ("ok") row. */
static int
stats_pass(struct stats *st, void (*fn)(struct stats *, const double *, int), char **cause)
{
	double v[SURVEY_READ_COLS];
	uint64_t index;
	int i, status, rc;

	for (i = 0; i < st->nf; i++) {
		if (survey_csv_rewind(&st->f[i], cause) != 0)
			return -1;
		while ((rc = survey_csv_next(&st->f[i], &index, v, &status, cause)) == 1)
			fn(st, v, status);
		if (rc < 0)
			return -1;
	}
	return 0;
}

static void
count_row(struct stats *st, const double *v, int status)
{
	int k;

	st->rows++;
	st->status[status]++;
	if (status != MRLG_SURVEY_OK)
		return;
	for (k = 0; k < st->f[0].ncols; k++)
		mrlg_moments_add(&st->m[k], v[k]);
	if (st->lim_col >= 0 && v[st->lim_col] > st->lim)
		st->exceed++;
}

static int hist_bins;

static void
select_row(struct stats *st, const double *v, int status)
{
	int k;

	if (status != MRLG_SURVEY_OK)
		return;
	for (k = 0; k < st->f[0].ncols; k++) {
		if (mrlg_quantiles_pending(st->q[k]))
			mrlg_quantiles_add(st->q[k], v[k]);
		if (st->hist != NULL && !st->hist_filled)
			st->hist[(size_t)k * (size_t)hist_bins + mrlg_stats_bin(st->m[k].min,
			    st->m[k].max, (size_t)hist_bins, v[k])]++;
	}
}

static int
stats_histogram(const struct stats *st, const char *path, int bins, char **cause)
{
	const struct survey_csv *f = &st->f[0];
	struct mrlg_atomic_out a;
	FILE *fp;
	int k, b, rc;

	if (mrlg_atomic_begin(&a, path, cause) != 0)
		return -1;
	if ((fp = fopen(a.tmp, "w")) == NULL) {
		mrlg_atomic_abort(&a);
		return mrlg_error(cause, "%s: cannot write", path);
	}
	fprintf(fp, "column,unit,bin,from,to,count\n");
	for (k = 0; k < f->ncols; k++) {
		double lo = st->m[k].min, hi = st->m[k].max;

		for (b = 0; b < bins; b++)
			fprintf(fp, "%s,%s,%d,%.9g,%.9g,%llu\n", f->name[k], f->unit[k], b,
			    lo + (hi - lo) * b / bins, b + 1 == bins ? hi : lo + (hi - lo) * (b + 1) / bins,
			    (unsigned long long)st->hist[(size_t)k * (size_t)bins + (size_t)b]);
	}
	rc = ferror(fp);
	if (fclose(fp) != 0 || rc) {
		mrlg_atomic_abort(&a);
		return mrlg_error(cause, "%s: write error", path);
	}
	return mrlg_atomic_commit(&a, cause);
}

static void
stats_print(const struct stats *st, FILE *out)
{
	const struct survey_csv *f = &st->f[0];
	uint64_t trials, k_ex;
	double lo, hi;
	int k, s;
	size_t j;

	fprintf(out, "samples\t%llu\t1\n", (unsigned long long)st->rows);
	for (s = 0; s < NSTATUS; s++)
		fprintf(out, "status.%s\t%llu\t1\n", mrlg_survey_status_name(s),
		    (unsigned long long)st->status[s]);
	for (k = 0; k < f->ncols && st->status[MRLG_SURVEY_OK] > 0; k++) {
		const struct mrlg_survey_output *o = mrlg_survey_output_find(f->name[k]);

		if (o != NULL && o->flag)
			continue;
		fprintf(out, "%s.mean\t%.9g\t%s\n", f->name[k], st->m[k].mean, f->unit[k]);
		fprintf(out, "%s.sd\t%.9g\t%s\n", f->name[k], mrlg_moments_sd(&st->m[k]), f->unit[k]);
		fprintf(out, "%s.min\t%.9g\t%s\n", f->name[k], st->m[k].min, f->unit[k]);
		for (j = 0; j < NPCT; j++)
			fprintf(out, "%s.%s\t%.9g\t%s\n", f->name[k], percentile_names[j],
			    mrlg_quantiles_value(st->q[k], j), f->unit[k]);
		fprintf(out, "%s.max\t%.9g\t%s\n", f->name[k], st->m[k].max, f->unit[k]);
	}
	if (st->lim_col < 0)
		return;
	/* A landing that did not end normally counts as an exceedance; one whose
	 * inputs were out of range was no landing and is not counted at all. */
	trials = st->rows - st->status[MRLG_SURVEY_OUT_OF_RANGE];
	k_ex = st->exceed + trials - st->status[MRLG_SURVEY_OK];
	fprintf(out, "exceed.%s.limit\t%.9g\t%s\n", f->name[st->lim_col], st->lim,
	    f->unit[st->lim_col]);
	fprintf(out, "exceed.%s.count\t%llu\t1\n", f->name[st->lim_col], (unsigned long long)k_ex);
	fprintf(out, "exceed.%s.trials\t%llu\t1\n", f->name[st->lim_col],
	    (unsigned long long)trials);
	if (trials == 0)
		return;
	mrlg_stats_clopper_pearson(k_ex, trials, 0.95, &lo, &hi);
	fprintf(out, "exceed.%s.probability\t%.9g\t1\n", f->name[st->lim_col],
	    (double)k_ex / (double)trials);
	fprintf(out, "exceed.%s.ci95_low\t%.9g\t1\n", f->name[st->lim_col], lo);
	fprintf(out, "exceed.%s.ci95_high\t%.9g\t1\n", f->name[st->lim_col], hi);
}

int
survey_stats(const char *const *files, int n, const struct stats_opts *o, FILE *out,
    char **cause)
{
	struct stats st;
	int k, pending, rc = -1;

	memset(&st, 0, sizeof st);
	for (k = 0; k < SURVEY_READ_COLS; k++)
		mrlg_moments_init(&st.m[k]);
	if (stats_open(&st, files, n, cause) != 0 || stats_limit(&st, o->limit, cause) != 0)
		goto done;
	if (stats_pass(&st, count_row, cause) != 0)
		goto done;
	if (st.status[MRLG_SURVEY_OK] > 0) {
		for (k = 0; k < st.f[0].ncols; k++)
			if ((st.q[k] = mrlg_quantiles_new(st.status[MRLG_SURVEY_OK], percentiles,
			    NPCT)) == NULL)
				goto nomem;
		hist_bins = o->bins;
		if (o->histogram != NULL && (st.hist = calloc((size_t)st.f[0].ncols *
		    (size_t)o->bins, sizeof *st.hist)) == NULL)
			goto nomem;
		do {
			for (k = 0; k < st.f[0].ncols; k++)
				if (mrlg_quantiles_pending(st.q[k]) &&
				    mrlg_quantiles_begin(st.q[k]) != 0)
					goto nomem;
			if (stats_pass(&st, select_row, cause) != 0)
				goto done;
			for (k = 0, pending = 0; k < st.f[0].ncols; k++) {
				if (mrlg_quantiles_pending(st.q[k]) &&
				    mrlg_quantiles_end(st.q[k]) != 0) {
					mrlg_error(cause, "the files changed while they were read");
					goto done;
				}
				pending |= mrlg_quantiles_pending(st.q[k]);
			}
			st.hist_filled = 1;
		} while (pending);
		if (st.hist != NULL && stats_histogram(&st, o->histogram, o->bins, cause) != 0)
			goto done;
	} else if (o->histogram != NULL) {
		mrlg_error(cause, "%s: no sample landed: no histogram to write", o->histogram);
		goto done;
	}
	stats_print(&st, out);
	rc = 0;
	goto done;
nomem:
	mrlg_error(cause, "out of memory");
done:
	stats_close(&st);
	return rc;
}

/* A file of a merge: its first index, or UINT64_MAX when it has no rows. */
struct part {
	struct survey_csv f;
	uint64_t first;
};

static int
part_cmp(const void *a, const void *b)
{
	const struct part *x = a, *y = b;

	return x->first < y->first ? -1 : x->first > y->first;
}

int
survey_merge(const char *const *files, int n, FILE *out, char **cause)
{
	struct part *p = calloc((size_t)n, sizeof *p);
	double v[SURVEY_READ_COLS];
	uint64_t index, expect = 0;
	int i, rc = -1, got, status, started = 0;

	if (p == NULL)
		return mrlg_error(cause, "out of memory");
	for (i = 0; i < n; i++) {
		if (survey_csv_open(&p[i].f, files[i], cause) != 0)
			goto done;
		if (strcmp(p[i].f.header, p[0].f.header) != 0) {
			mrlg_error(cause, "%s:1: not the same survey as %s (the headers differ)",
			    files[i], files[0]);
			goto done;
		}
		got = survey_csv_next(&p[i].f, &p[i].first, v, &status, cause);
		if (got < 0)
			goto done;
		if (got == 0)
			p[i].first = UINT64_MAX;
	}
	qsort(p, (size_t)n, sizeof *p, part_cmp);
	fprintf(out, "%s\n", p[0].f.header);
	for (i = 0; i < n && p[i].first != UINT64_MAX; i++) {
		if (survey_csv_rewind(&p[i].f, cause) != 0)
			goto done;
		while ((got = survey_csv_next(&p[i].f, &index, v, &status, cause)) == 1) {
			if (started && index != expect) {
				mrlg_error(cause, "%s:%ld: sample %llu where %llu was expected: %s",
				    p[i].f.path, p[i].f.line, (unsigned long long)index,
				    (unsigned long long)expect, index < expect ? "the outputs overlap" :
				    "a shard is missing or incomplete");
				goto done;
			}
			started = 1;
			expect = index + 1;
			fputs(survey_csv_text(&p[i].f), out);
		}
		if (got < 0)
			goto done;
	}
	rc = ferror(out) ? mrlg_error(cause, "write error") : 0;
done:
	for (i = 0; i < n; i++)
		survey_csv_close(&p[i].f);
	free(p);
	return rc;
}
