/* stats.c - moments, exact percentiles by radix selection, histogram bins
 * and the Clopper-Pearson interval (GSL's inverse beta CDF). */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>

#include "stats.h"

#define RADIX_BITS 16
#define RADIX_BINS (1u << RADIX_BITS)
#define COLLECT_MAX ((uint64_t)1 << 22)	/* values of one bin sorted in memory */

void
mrlg_moments_init(struct mrlg_moments *m)
{
	memset(m, 0, sizeof *m);
	m->min = INFINITY;
	m->max = -INFINITY;
}

void
mrlg_moments_add(struct mrlg_moments *m, double x)
{
	double d = x - m->mean;

	m->n++;
	m->mean += d / (double)m->n;
	m->m2 += d * (x - m->mean);
	if (x < m->min)
		m->min = x;
	if (x > m->max)
		m->max = x;
}

double
mrlg_moments_sd(const struct mrlg_moments *m)
{
	return m->n < 2 ? 0 : sqrt(m->m2 / (double)(m->n - 1));
}

/* A double's bits as an unsigned key in the same order. */
static uint64_t
order_key(double x)
{
	uint64_t b;

	memcpy(&b, &x, sizeof b);
	return b >> 63 ? ~b : b | (uint64_t)1 << 63;
}

static double
order_value(uint64_t k)
{
	uint64_t b = k >> 63 ? k & ~((uint64_t)1 << 63) : ~k;
	double x;

	memcpy(&x, &b, sizeof x);
	return x;
}

/* One order statistic being looked for. */
struct rank {
	uint64_t rank;		/* 0-based */
	uint64_t prefix;	/* the top `bits` bits its value's key has */
	int bits;
	uint64_t below;		/* values with a key below the prefix's range */
	uint64_t count;		/* values within it */
	int done;
	double value;
};

/* What a pass does for the ranks that share one prefix. */
struct group {
	uint64_t prefix;
	int bits;
	int collect;		/* 1: keep the keys; 0: histogram the next 16 bits */
	uint64_t *hist;		/* RADIX_BINS counts */
	uint64_t *keys;		/* up to cap collected keys */
	uint64_t nkeys, cap;
};

struct mrlg_quantiles {
	uint64_t n, seen;
	size_t np, nr, ng;
	double *p;
	struct rank *r;		/* two per percentile: floor and ceiling */
	struct group *g;
};

struct mrlg_quantiles *
mrlg_quantiles_new(uint64_t n, const double *p, size_t np)
{
	struct mrlg_quantiles *q = calloc(1, sizeof *q);
	size_t k;

	if (q == NULL)
		return NULL;
	q->n = n;
	q->np = np;
	q->nr = 2 * np;
	q->p = calloc(np, sizeof *q->p);
	q->r = calloc(q->nr, sizeof *q->r);
	q->g = calloc(q->nr, sizeof *q->g);
	if (q->p == NULL || q->r == NULL || q->g == NULL || n == 0) {
		mrlg_quantiles_free(q);
		return NULL;
	}
	for (k = 0; k < np; k++) {
		double h = (double)(n - 1) * p[k];
		uint64_t r0 = (uint64_t)floor(h);

		if (r0 > n - 1)
			r0 = n - 1;
		q->p[k] = h - (double)r0;
		q->r[2 * k].rank = r0;
		q->r[2 * k + 1].rank = r0 + 1 < n ? r0 + 1 : n - 1;
		q->r[2 * k].count = q->r[2 * k + 1].count = n;
	}
	return q;
}

void
mrlg_quantiles_free(struct mrlg_quantiles *q)
{
	size_t k;

	if (q == NULL)
		return;
	for (k = 0; k < q->ng; k++) {
		free(q->g[k].hist);
		free(q->g[k].keys);
	}
	free(q->g);
	free(q->r);
	free(q->p);
	free(q);
}

int
mrlg_quantiles_pending(const struct mrlg_quantiles *q)
{
	size_t k;

	for (k = 0; k < q->nr; k++)
		if (!q->r[k].done)
			return 1;
	return 0;
}

int
mrlg_quantiles_begin(struct mrlg_quantiles *q)
{
	size_t k, j;

	for (k = 0; k < q->ng; k++) {
		free(q->g[k].hist);
		free(q->g[k].keys);
	}
	memset(q->g, 0, q->nr * sizeof *q->g);
	q->ng = 0;
	q->seen = 0;
	for (k = 0; k < q->nr; k++) {
		struct rank *r = &q->r[k];
		struct group *g;

		if (r->done)
			continue;
		for (j = 0; j < q->ng; j++)
			if (q->g[j].prefix == r->prefix && q->g[j].bits == r->bits)
				break;
		if (j < q->ng)
			continue;
		g = &q->g[q->ng++];
		g->prefix = r->prefix;
		g->bits = r->bits;
		g->collect = r->count <= COLLECT_MAX;
		if (g->collect) {
			g->cap = r->count;
			g->keys = malloc((size_t)(g->cap ? g->cap : 1) * sizeof *g->keys);
			if (g->keys == NULL)
				return -1;
		} else if ((g->hist = calloc(RADIX_BINS, sizeof *g->hist)) == NULL)
			return -1;
	}
	return 0;
}

void
mrlg_quantiles_add(struct mrlg_quantiles *q, double x)
{
	uint64_t key = order_key(x);
	size_t j;

	q->seen++;
	for (j = 0; j < q->ng; j++) {
		struct group *g = &q->g[j];

		if (g->bits > 0 && key >> (64 - g->bits) != g->prefix)
			continue;
		if (!g->collect)
			g->hist[(key << g->bits) >> (64 - RADIX_BITS)]++;
		else if (g->nkeys < g->cap)
			g->keys[g->nkeys++] = key;
	}
}

static int
key_cmp(const void *a, const void *b)
{
	uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;

	return x < y ? -1 : x > y;
}

int
mrlg_quantiles_end(struct mrlg_quantiles *q)
{
	size_t k, j;

	if (q->seen != q->n)
		return -1;
	for (j = 0; j < q->ng; j++)
		if (q->g[j].collect)
			qsort(q->g[j].keys, (size_t)q->g[j].nkeys, sizeof *q->g[j].keys, key_cmp);
	for (k = 0; k < q->nr; k++) {
		struct rank *r = &q->r[k];
		struct group *g = NULL;
		uint64_t at, b;

		if (r->done)
			continue;
		for (j = 0; j < q->ng; j++)
			if (q->g[j].prefix == r->prefix && q->g[j].bits == r->bits)
				g = &q->g[j];
		at = r->rank - r->below;
		if (g->collect) {
			if (g->nkeys != r->count || at >= g->nkeys)
				return -1;
			r->value = order_value(g->keys[at]);
			r->done = 1;
			continue;
		}
		for (b = 0; b < RADIX_BINS && at >= g->hist[b]; b++) {
			at -= g->hist[b];
			r->below += g->hist[b];
		}
		if (b == RADIX_BINS)
			return -1;
		r->count = g->hist[b];
		r->prefix = r->prefix << RADIX_BITS | b;
		r->bits += RADIX_BITS;
		if (r->bits == 64) {
			r->value = order_value(r->prefix);
			r->done = 1;
		}
	}
	return 0;
}

double
mrlg_quantiles_value(const struct mrlg_quantiles *q, size_t k)
{
	double x0 = q->r[2 * k].value, x1 = q->r[2 * k + 1].value;

	return q->p[k] == 0 ? x0 : x0 + q->p[k] * (x1 - x0);
}

size_t
mrlg_stats_bin(double lo, double hi, size_t nbins, double x)
{
	double f;
	size_t b;

	if (!(hi > lo) || !(x > lo))
		return 0;
	f = (x - lo) / (hi - lo) * (double)nbins;
	b = f >= (double)nbins ? nbins - 1 : (size_t)f;
	return b;
}

/* The p in (0, 1) where the beta(a, b) CDF is target (upper: its
 * complement), by bisection: GSL's inverse fails to converge for the
 * b ~ 10^7 of a large survey, the CDF itself does not. */
static double
beta_root(double target, double a, double b, int upper)
{
	double lo = 0, hi = 1, mid, f;
	int i;

	for (i = 0; i < 200 && hi - lo > 1e-17 * hi; i++) {
		mid = 0.5 * (lo + hi);
		f = upper ? gsl_cdf_beta_Q(mid, a, b) : gsl_cdf_beta_P(mid, a, b);
		/* The CDF rises with p, its complement falls. */
		if ((f < target) != upper)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

void
mrlg_stats_clopper_pearson(uint64_t k, uint64_t n, double conf, double *lo, double *hi)
{
	double a = (1 - conf) / 2;

	/* The lower bound is the a-quantile of beta(k, n - k + 1), the upper the
	 * (1 - a)-quantile of beta(k + 1, n - k). */
	*lo = k == 0 ? 0 : beta_root(a, (double)k, (double)(n - k + 1), 0);
	*hi = k >= n ? 1 : beta_root(a, (double)(k + 1), (double)(n - k), 1);
}
