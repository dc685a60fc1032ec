/* bench-util.h - what the benchmarks share: a clock and the median of
 * repeated timings. */
#ifndef MRLG_BENCH_UTIL_H
#define MRLG_BENCH_UTIL_H

#include <time.h>

/* Clock id's time in seconds. */
double bench_clock(clockid_t id);

/* The median of the n >= 1 values of v (sorted in place). */
double bench_median(double *v, int n);

#endif
