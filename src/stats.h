/* stats.h - the statistics of a survey's outputs: exact percentiles of a
 * stream too large to hold (read in a few passes), moments, histogram bins
 * and the exact (Clopper-Pearson) confidence interval of an exceedance
 * probability.
 *
 * Percentiles follow Hyndman and Fan's definition 7 (R's and NumPy's
 * default): of n sorted values x[0..n-1], the p-th is x[r] + w (x[r+1] - x[r])
 * with h = (n - 1) p, r = floor(h), w = h - r.  They are exact: the order
 * statistics are found by radix selection on the values' bits, 16 bits a
 * pass, until the values of a rank's bin are few enough to sort; a survey's
 * outputs take two passes after the one that counts them. */
#ifndef MRLG_STATS_H
#define MRLG_STATS_H

#include <stddef.h>
#include <stdint.h>

/* Running count, mean, variance and range (Welford). */
struct mrlg_moments {
	uint64_t n;
	double mean, m2, min, max;
};

/* Start an empty account. */
void mrlg_moments_init(struct mrlg_moments *m);

/* Add one finite value. */
void mrlg_moments_add(struct mrlg_moments *m, double x);

/* The sample standard deviation (0 for fewer than two values). */
double mrlg_moments_sd(const struct mrlg_moments *m);

/* Exact percentiles of n values presented in passes; opaque. */
struct mrlg_quantiles;

/* Percentiles p[0..np-1] (each in [0, 1]) of n > 0 values; NULL when out of
 * memory.  Free with mrlg_quantiles_free. */
struct mrlg_quantiles *mrlg_quantiles_new(uint64_t n, const double *p, size_t np);

void mrlg_quantiles_free(struct mrlg_quantiles *q);

/* 1 while another pass over the n values is needed, else 0.  Each pass is
 * mrlg_quantiles_begin, then mrlg_quantiles_add of every value (the same n
 * values in any order, every pass), then mrlg_quantiles_end. */
int mrlg_quantiles_pending(const struct mrlg_quantiles *q);

/* Prepare a pass; -1 when out of memory. */
int mrlg_quantiles_begin(struct mrlg_quantiles *q);

/* Present one value (finite) of the pass. */
void mrlg_quantiles_add(struct mrlg_quantiles *q, double x);

/* Finish the pass; -1 if it was not given the n values of the first. */
int mrlg_quantiles_end(struct mrlg_quantiles *q);

/* Percentile k, once no pass is pending. */
double mrlg_quantiles_value(const struct mrlg_quantiles *q, size_t k);

/* The bin (0 .. nbins-1) of x in nbins equal bins over [lo, hi]; hi falls
 * in the last bin, and lo == hi puts everything in bin 0. */
size_t mrlg_stats_bin(double lo, double hi, size_t nbins, double x);

/* The exact two-sided Clopper-Pearson interval, at confidence conf (0.95),
 * of a probability seen k times in n > 0 trials, into [*lo, *hi]. */
void mrlg_stats_clopper_pearson(uint64_t k, uint64_t n, double conf, double *lo, double *hi);

#endif
