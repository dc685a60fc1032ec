/* sweep.c - a sweep of impacts shared out over POSIX threads: workers take
 * the next unclaimed point from an atomic counter; the calling thread works
 * too and reports progress between its runs. */
#include <config.h>

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "sweep.h"

#define MAX_THREADS	64

struct sweep {
	const struct mrlg_strut *st;
	const struct mrlg_impact_params *base;
	struct mrlg_impact_opts opts;
	const struct mrlg_sweep_point *pts;
	size_t n;
	struct mrlg_impact_result *out;
	int *status;
	atomic_size_t next;	/* the next point to claim */
	atomic_size_t done;	/* points finished */
	atomic_int nomem;	/* a worker could not get a workspace */
};

/* Run points until none is left; the caller's thread passes progress. */
static void
work(struct sweep *sw, mrlg_progress_fn progress, void *arg)
{
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_impact_params ip;
	size_t i;
	int rc;

	if (ws == NULL) {
		atomic_store(&sw->nomem, 1);
		return;
	}
	while ((i = atomic_fetch_add(&sw->next, 1)) < sw->n) {
		ip = *sw->base;
		ip.vsink = sw->pts[i].vsink;
		ip.mp = sw->pts[i].mp;
		ip.tau_y = sw->pts[i].tau_y;
		mrlg_impact_result_init(&sw->out[i]);
		rc = mrlg_impact_run(ws, sw->st, &ip, &sw->opts, &sw->out[i], NULL);
		if (sw->status != NULL)
			sw->status[i] = rc;
		atomic_fetch_add(&sw->done, 1);
		if (progress != NULL)
			progress(arg, (double)atomic_load(&sw->done) / (double)sw->n);
	}
	mrlg_impact_ws_free(ws);
}

static void *
worker(void *arg)
{
	work(arg, NULL, NULL);
	return NULL;
}

int
mrlg_sweep_run(const struct mrlg_strut *st, const struct mrlg_impact_params *base,
    const struct mrlg_impact_opts *opts, const struct mrlg_sweep_point *pts, size_t n,
    int nthreads, struct mrlg_impact_result *out, int *status,
    mrlg_progress_fn progress, void *arg, char **cause)
{
	pthread_t tid[MAX_THREADS];
	struct sweep sw;
	struct mrlg_impact_params ip;
	int i, started = 0, *st_own = NULL, *sts;
	size_t k;
	long ncpu;

	memset(&sw, 0, sizeof sw);
	sw.st = st;
	sw.base = base;
	if (opts != NULL)
		sw.opts = *opts;
	else
		mrlg_impact_opts_default(&sw.opts);
	sw.opts.series = 0;
	sw.pts = pts;
	sw.n = n;
	sw.out = out;
	atomic_init(&sw.next, 0);
	atomic_init(&sw.done, 0);
	atomic_init(&sw.nomem, 0);
	if (mrlg_strut_check(st, cause) != 0 || mrlg_impact_params_check(base, cause) != 0)
		return -1;
	for (k = 0; k < n; k++) {
		ip = *base;
		ip.vsink = pts[k].vsink;
		ip.mp = pts[k].mp;
		ip.tau_y = pts[k].tau_y;
		if (mrlg_impact_params_check(&ip, cause) != 0)
			return mrlg_error(cause, "sweep: point %zu: bad impact "
			    "(Vsink %g m/s, mp %g kg, tau_y %g Pa)", k, ip.vsink, ip.mp, ip.tau_y);
	}
	/* Per-point status, the caller's or ours, to name the first failure. */
	sts = status;
	if (sts == NULL && n > 0) {
		st_own = calloc(n, sizeof *st_own);
		if (st_own == NULL)
			return mrlg_error(cause, "sweep: out of memory");
		sts = st_own;
	}
	sw.status = sts;

	if (nthreads <= 0) {
		ncpu = sysconf(_SC_NPROCESSORS_ONLN);
		nthreads = ncpu > 0 ? (int)ncpu : 1;
	}
	if (nthreads > MAX_THREADS)
		nthreads = MAX_THREADS;
	if ((size_t)nthreads > n)
		nthreads = n > 0 ? (int)n : 1;
	for (i = 1; i < nthreads; i++) {
		if (pthread_create(&tid[i], NULL, worker, &sw) != 0)
			break;	/* fewer threads; the work still gets done */
		started++;
	}
	work(&sw, progress, arg);
	for (i = 1; i <= started; i++)
		pthread_join(tid[i], NULL);
	if (progress != NULL)
		progress(arg, 1.0);

	if (atomic_load(&sw.nomem) && atomic_load(&sw.done) < n) {
		free(st_own);
		return mrlg_error(cause, "sweep: out of memory for a workspace");
	}
	for (k = 0; k < n; k++)
		if (sts[k] != 0)
			break;
	if (k < n) {
		char *why = NULL;
		struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
		struct mrlg_impact_result res;

		/* Run the first failed point again to say why it failed. */
		ip = *base;
		ip.vsink = pts[k].vsink;
		ip.mp = pts[k].mp;
		ip.tau_y = pts[k].tau_y;
		mrlg_impact_result_init(&res);
		if (ws != NULL)
			mrlg_impact_run(ws, st, &ip, &sw.opts, &res, &why);
		mrlg_impact_ws_free(ws);
		mrlg_error(cause, "sweep: point %zu (Vsink %g m/s, mp %g kg, tau_y %g Pa): %s",
		    k, ip.vsink, ip.mp, ip.tau_y, why != NULL ? why : "failed");
		free(why);
		free(st_own);
		return -1;
	}
	free(st_own);
	return 0;
}
