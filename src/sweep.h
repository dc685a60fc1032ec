/* sweep.h - many impacts over (Vsink, mp, τy) on several threads.
 *
 * Each run is independent and deterministic, and each thread has its own
 * workspace, so a sweep gives the same results, bit for bit, on any number
 * of threads. */
#ifndef MRLG_SWEEP_H
#define MRLG_SWEEP_H

#include <stddef.h>

#include "gaptune.h"
#include "impact.h"

/* One impact of a sweep: what differs from the base impact. */
struct mrlg_sweep_point {
	double vsink;	/* sink velocity, m/s */
	double mp;	/* drop mass, kg */
	double tau_y;	/* yield stress, Pa */
};

/* Run the impacts base-with-pts[i] for i < n on nthreads threads (0: the
 * number of processors), with opts (NULL: defaults; no time series is kept).
 * out[i] receives each run's metrics and, if status is not NULL, status[i]
 * its return value.  progress (may be NULL) is called from the calling thread
 * only.  Returns 0 if every run succeeded, else -1 with *cause naming the
 * first failed point and why. */
int mrlg_sweep_run(const struct mrlg_strut *st, const struct mrlg_impact_params *base,
    const struct mrlg_impact_opts *opts, const struct mrlg_sweep_point *pts, size_t n,
    int nthreads, struct mrlg_impact_result *out, int *status,
    mrlg_progress_fn progress, void *arg, char **cause);

#endif
