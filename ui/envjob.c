/* envjob.c - the worker thread behind the envelope view (envjob.h).
 *
 * The request and the finished run are handed over under one mutex; the
 * loop is woken through a pipe.  The engine is safe for this: every flow
 * has its own workspaces, and its process-wide caches (the units of
 * units.c, the built-in curves of material.c, the case defaults and the
 * key index of case.c and case-schema.c) are filled under a mutex or once.
 * The worker runs at a lower priority where threads have their own (Linux),
 * so the loop's edits keep a core; the envelope's own threads inherit it. */
#include <config.h>

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "envjob.h"
#include "error.h"

/* How much the worker yields to the loop (nice increment). */
#define ENVJOB_NICE 19

struct envjob {
	pthread_mutex_t lock;
	pthread_cond_t cond;
	pthread_t tid;
	int started;			/* the thread exists */
	int fd[2];			/* the pipe that wakes the loop */

	/* Under lock. */
	int stop;			/* the worker is to end */
	int want;			/* a request not yet taken by the worker */
	struct mrlg_case want_case;
	struct mrlg_gaptune_result want_prelim;
	int want_reuse;			/* want_prelim holds a gap */
	unsigned long want_id;
	double want_t0;
	struct envjob_result *ready;	/* finished, not yet collected */
	unsigned long running;		/* the run under way's request, or 0 */
	unsigned long cancelled;	/* runs cancelled midway */

	/* Raised under lock when the run under way is superseded, lowered
	 * when the worker takes a request; the flow reads it (design.h). */
	atomic_int cancel;

	/* The worker's own. */
	struct mrlg_case run_case;
	struct mrlg_flow *reuse;	/* only its prelim is read by the flow */

	/* The loop's own. */
	unsigned long asked;
	struct envjob_result *shown;
};

static void
result_free(struct envjob_result *r)
{
	if (r == NULL)
		return;
	mrlg_flow_free(&r->f);
	free(r);
}

/* One run of the flow with the envelope on the worker's copy of the case. */
static struct envjob_result *
job_run(struct envjob *j, int reuse, unsigned long id, double t0)
{
	struct mrlg_flow_opts o = { .envelope = 1 };
	struct envjob_result *r;
	char *cause = NULL;

	if ((r = calloc(1, sizeof *r)) == NULL)
		return NULL;
	r->id = id;
	r->t0 = t0;
	if (reuse)
		o.reuse = j->reuse;
	o.cancel = &j->cancel;
	r->rc = mrlg_flow_run(&r->f, &j->run_case, &o, &cause);
	if (r->rc == 0 && !r->f.control.have_envelope) {
		r->rc = -1;
		snprintf(r->cause, sizeof r->cause, "the flow gave no envelope");
	} else {
		snprintf(r->cause, sizeof r->cause, "%s", r->rc != 0 && cause ? cause : "");
	}
	free(cause);
	return r;
}

static void *
worker(void *arg)
{
	struct envjob *j = arg;
	struct envjob_result *r;
	unsigned long id;
	double t0;
	int reuse;
	char byte = 1;

#ifdef __linux__
	/* Linux: the calling thread alone (POSIX would take the process). */
	setpriority(PRIO_PROCESS, 0, getpriority(PRIO_PROCESS, 0) + ENVJOB_NICE);
#endif
	pthread_mutex_lock(&j->lock);
	for (;;) {
		while (!j->want && !j->stop)
			pthread_cond_wait(&j->cond, &j->lock);
		if (j->stop)
			break;
		j->run_case = j->want_case;
		j->reuse->prelim = j->want_prelim;
		reuse = j->want_reuse;
		id = j->want_id;
		t0 = j->want_t0;
		j->want = 0;
		j->running = id;
		atomic_store_explicit(&j->cancel, 0, memory_order_relaxed);
		pthread_mutex_unlock(&j->lock);

		r = job_run(j, reuse, id, t0);

		pthread_mutex_lock(&j->lock);
		j->running = 0;
		if (r != NULL && r->rc != 0 && atomic_load_explicit(&j->cancel, memory_order_relaxed))
			j->cancelled++;
		if (j->want || j->stop || r == NULL) {
			result_free(r);	/* superseded, or no memory to say so */
			continue;
		}
		result_free(j->ready);
		j->ready = r;
		/* A full pipe already wakes the loop. */
		while (write(j->fd[1], &byte, 1) < 0 && errno == EINTR)
			continue;
	}
	pthread_mutex_unlock(&j->lock);
	return NULL;
}

struct envjob *
envjob_new(char **cause)
{
	struct envjob *j;

	if ((j = calloc(1, sizeof *j)) == NULL || (j->reuse = calloc(1, sizeof *j->reuse)) ==
	    NULL) {
		free(j);
		mrlg_error(cause, "out of memory");
		return NULL;
	}
	if (pipe2(j->fd, O_CLOEXEC | O_NONBLOCK) != 0) {
		mrlg_error(cause, "envelope: pipe: %s", strerror(errno));
		free(j->reuse);
		free(j);
		return NULL;
	}
	pthread_mutex_init(&j->lock, NULL);
	pthread_cond_init(&j->cond, NULL);
	atomic_init(&j->cancel, 0);
	return j;
}

void
envjob_free(struct envjob *j)
{
	if (j == NULL)
		return;
	if (j->started) {
		pthread_mutex_lock(&j->lock);
		j->stop = 1;
		atomic_store_explicit(&j->cancel, 1, memory_order_relaxed);
		pthread_cond_signal(&j->cond);
		pthread_mutex_unlock(&j->lock);
		pthread_join(j->tid, NULL);
	}
	result_free(j->ready);
	result_free(j->shown);
	pthread_cond_destroy(&j->cond);
	pthread_mutex_destroy(&j->lock);
	close(j->fd[0]);
	close(j->fd[1]);
	free(j->reuse);
	free(j);
}

int
envjob_request(struct envjob *j, const struct mrlg_case *c,
    const struct mrlg_gaptune_result *prelim, unsigned long id, double t0, char **cause)
{
	int rc;

	if (!j->started) {
		if ((rc = pthread_create(&j->tid, NULL, worker, j)) != 0)
			return mrlg_error(cause, "envelope: cannot start its thread: %s",
			    strerror(rc));
		j->started = 1;
	}
	pthread_mutex_lock(&j->lock);
	j->want_case = *c;
	j->want_reuse = prelim != NULL;
	if (prelim != NULL)
		j->want_prelim = *prelim;
	j->want_id = id;
	j->want_t0 = t0;
	j->want = 1;
	/* The run under way is of an older case: stop it. */
	if (j->running != 0)
		atomic_store_explicit(&j->cancel, 1, memory_order_relaxed);
	pthread_cond_signal(&j->cond);
	pthread_mutex_unlock(&j->lock);
	j->asked = id;
	return 0;
}

unsigned long
envjob_asked(const struct envjob *j)
{
	return j->asked;
}

int
envjob_fd(const struct envjob *j)
{
	return j->started ? j->fd[0] : -1;
}

int
envjob_collect(struct envjob *j, double now)
{
	struct envjob_result *r;
	char buf[64];

	while (read(j->fd[0], buf, sizeof buf) > 0)
		continue;
	pthread_mutex_lock(&j->lock);
	r = j->ready;
	j->ready = NULL;
	pthread_mutex_unlock(&j->lock);
	if (r == NULL)
		return 0;
	r->ms = (now - r->t0) * 1e3;
	result_free(j->shown);
	j->shown = r;
	return 1;
}

const struct envjob_result *
envjob_result(const struct envjob *j)
{
	return j->shown;
}

int
envjob_busy(const struct envjob *j)
{
	return j->asked != 0 && (j->shown == NULL || j->shown->id != j->asked);
}

void
envjob_worker(struct envjob *j, unsigned long *running, unsigned long *cancelled)
{
	pthread_mutex_lock(&j->lock);
	*running = j->running;
	*cancelled = j->cancelled;
	pthread_mutex_unlock(&j->lock);
}
