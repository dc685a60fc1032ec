/* survey-out.c - the threaded, ordered, streamed run of mrlg-survey.
 *
 * Workers claim chunks of CHUNK consecutive samples from a counter, run and
 * format them into the chunk's slot of a ring of RING_PER_THREAD slots per
 * thread; the calling thread writes the slots in order and frees them.  A
 * worker waits when the ring is full, so memory does not grow with the
 * number of samples, and the bytes written do not depend on the number of
 * threads: each row's text depends on its sample alone. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "error.h"
#include "stop-signals.h"
#include "survey-out.h"

#define CHUNK		64	/* samples a worker takes at a time */
#define RING_PER_THREAD	4	/* chunks in flight per thread */
#define MAX_THREADS	256
#define ROW_MAX		(48 * (MRLG_VARY_MAX + 12))	/* longest row of text */
#define PROGRESS_EVERY	0.25	/* s between redraws of the progress line */

static volatile sig_atomic_t stop_signal;

static void
on_signal(int sig)
{
	if (stop_signal) {
		/* A second signal: do not wait. */
		signal(sig, SIG_DFL);
		raise(sig);
		return;
	}
	stop_signal = sig;
}

void
survey_out_signals(void)
{
	stop_signals_install(on_signal);
}

struct slot {
	char *text;
	size_t len;
	uint64_t status[MRLG_SURVEY_OUT_OF_RANGE + 1];
	int ready;
};

struct pipeline {
	const struct mrlg_survey *s;
	uint64_t first, end, nchunks;
	size_t nslots;
	struct slot *slot;
	pthread_mutex_t mu;
	pthread_cond_t ready, freed;
	uint64_t next;		/* next chunk to claim */
	uint64_t written;	/* chunks written */
	int stop;		/* no more chunks to be claimed */
	int nomem;
};

size_t
survey_out_header(const struct mrlg_survey *s, char *buf, size_t size)
{
	const struct mrlg_survey_output *out;
	size_t n, i, len;
	int j;

	len = (size_t)snprintf(buf, size, "index");
	for (j = 0; j < s->nvar && len < size; j++)
		len += (size_t)snprintf(buf + len, size - len, ",%s.%s [%s]",
		    s->var[j].key->section, s->var[j].key->name, s->var[j].unit);
	out = mrlg_survey_outputs(&n);
	for (i = 0; i < n && len < size; i++)
		len += (size_t)snprintf(buf + len, size - len, ",%s [%s]", out[i].name, out[i].unit);
	if (len < size)
		len += (size_t)snprintf(buf + len, size - len, ",status\n");
	return len < size ? len : 0;
}

/* One row of text for row r, into buf of ROW_MAX bytes; its length. */
static size_t
format_row(const struct mrlg_survey *s, const struct mrlg_survey_row *r, char *buf)
{
	const struct mrlg_survey_output *out;
	size_t n, i, len;
	int j;

	len = (size_t)snprintf(buf, ROW_MAX, "%llu", (unsigned long long)r->index);
	for (j = 0; j < s->nvar; j++)
		len += (size_t)snprintf(buf + len, ROW_MAX - len, ",%.10g",
		    r->x[j] * s->var[j].scale + s->var[j].offset);
	out = mrlg_survey_outputs(&n);
	for (i = 0; i < n; i++)
		len += (size_t)snprintf(buf + len, ROW_MAX - len, ",%.9g",
		    *(const double *)((const char *)r + out[i].offset));
	len += (size_t)snprintf(buf + len, ROW_MAX - len, ",%s\n",
	    mrlg_survey_status_name(r->status));
	return len;
}

static void *
worker(void *arg)
{
	struct pipeline *p = arg;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_survey_row row;
	uint64_t c, i, lo, hi;
	struct slot *sl;

	pthread_mutex_lock(&p->mu);
	if (ws == NULL) {
		p->nomem = 1;
		p->stop = 1;
		pthread_cond_broadcast(&p->ready);
	}
	for (;;) {
		while (!p->stop && p->next < p->nchunks && p->next >= p->written + p->nslots)
			pthread_cond_wait(&p->freed, &p->mu);
		if (p->stop || p->next >= p->nchunks)
			break;
		c = p->next++;
		pthread_mutex_unlock(&p->mu);

		sl = &p->slot[c % p->nslots];
		sl->len = 0;
		memset(sl->status, 0, sizeof sl->status);
		lo = p->first + c * CHUNK;
		hi = lo + CHUNK < p->end ? lo + CHUNK : p->end;
		for (i = lo; i < hi; i++) {
			mrlg_survey_sample(p->s, ws, i, &row);
			sl->len += format_row(p->s, &row, sl->text + sl->len);
			sl->status[row.status]++;
		}

		pthread_mutex_lock(&p->mu);
		sl->ready = 1;
		pthread_cond_broadcast(&p->ready);
	}
	pthread_mutex_unlock(&p->mu);
	mrlg_impact_ws_free(ws);
	return NULL;
}

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Write all of buf; -1 with errno on failure. */
static int
write_all(int fd, const char *buf, size_t len)
{
	ssize_t w;

	while (len > 0) {
		w = write(fd, buf, len);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return -1;
		buf += w;
		len -= (size_t)w;
	}
	return 0;
}

static void
draw_progress(uint64_t done, uint64_t total, double elapsed)
{
	double rate = elapsed > 0 ? (double)done / elapsed : 0, eta;

	eta = rate > 0 ? (double)(total - done) / rate : 0;
	fprintf(stderr, "\rmrlg-survey: %llu of %llu samples (%.1f %%), %.0f /s, ETA %d:%02d:%02d ",
	    (unsigned long long)done, (unsigned long long)total,
	    total ? 100.0 * (double)done / (double)total : 100.0, rate, (int)(eta / 3600),
	    (int)fmod(eta / 60, 60), (int)fmod(eta, 60));
}

int
survey_out_run(const struct mrlg_survey *s, uint64_t first, uint64_t end, int nthreads,
    int fd, int progress, struct survey_report *rep, char **cause)
{
	pthread_t tid[MAX_THREADS];
	struct pipeline p;
	struct stat sb;
	off_t good = 0;
	int started = 0, i, err = 0, regular;
	double t0 = now(), t_drawn = t0;
	size_t k;
	uint64_t c;

	memset(rep, 0, sizeof *rep);
	memset(&p, 0, sizeof p);
	if (nthreads < 1)
		nthreads = 1;
	if (nthreads > MAX_THREADS)
		nthreads = MAX_THREADS;
	p.s = s;
	p.first = first;
	p.end = end;
	p.nchunks = end > first ? (end - first + CHUNK - 1) / CHUNK : 0;
	p.nslots = (size_t)nthreads * RING_PER_THREAD;
	if ((p.slot = calloc(p.nslots, sizeof *p.slot)) == NULL)
		return mrlg_error(cause, "out of memory");
	for (k = 0; k < p.nslots; k++)
		if ((p.slot[k].text = malloc((size_t)CHUNK * ROW_MAX)) == NULL)
			err = 1;
	regular = fstat(fd, &sb) == 0 && S_ISREG(sb.st_mode);
	if (regular)
		good = lseek(fd, 0, SEEK_END);
	pthread_mutex_init(&p.mu, NULL);
	pthread_cond_init(&p.ready, NULL);
	pthread_cond_init(&p.freed, NULL);
	for (i = 0; i < nthreads && !err; i++) {
		if (pthread_create(&tid[i], NULL, worker, &p) != 0)
			break;	/* fewer threads; the bytes are the same */
		started++;
	}
	if (started == 0)
		err = 1;

	for (c = 0; c < p.nchunks && !err; c++) {
		struct slot *sl = &p.slot[c % p.nslots];
		int j;

		pthread_mutex_lock(&p.mu);
		while (!sl->ready && !p.nomem)
			pthread_cond_wait(&p.ready, &p.mu);
		pthread_mutex_unlock(&p.mu);
		if (!sl->ready) {
			err = 1;
			break;
		}
		if (write_all(fd, sl->text, sl->len) != 0) {
			mrlg_error(cause, "write error after sample %llu: %s",
			    (unsigned long long)(first + rep->done), strerror(errno));
			err = 2;
			break;
		}
		good += (off_t)sl->len;
		rep->done += c + 1 < p.nchunks ? CHUNK : end - first - c * CHUNK;
		for (j = 0; j <= MRLG_SURVEY_OUT_OF_RANGE; j++)
			rep->status[j] += sl->status[j];
		pthread_mutex_lock(&p.mu);
		sl->ready = 0;
		p.written++;
		pthread_cond_broadcast(&p.freed);
		pthread_mutex_unlock(&p.mu);
		if (stop_signal) {
			rep->interrupted = stop_signal;
			break;
		}
		if (progress && now() - t_drawn >= PROGRESS_EVERY) {
			t_drawn = now();
			draw_progress(rep->done, end - first, t_drawn - t0);
		}
	}
	pthread_mutex_lock(&p.mu);
	p.stop = 1;
	pthread_cond_broadcast(&p.freed);
	pthread_mutex_unlock(&p.mu);
	for (i = 0; i < started; i++)
		pthread_join(tid[i], NULL);
	if (progress)
		fprintf(stderr, "\r\033[K");
	rep->seconds = now() - t0;
	/* A failed write may have left part of a row: cut the file back. */
	if (err == 2 && regular && ftruncate(fd, good) != 0)
		err = 2;
	for (k = 0; k < p.nslots; k++)
		free(p.slot[k].text);
	free(p.slot);
	pthread_mutex_destroy(&p.mu);
	pthread_cond_destroy(&p.ready);
	pthread_cond_destroy(&p.freed);
	if (err == 1)
		return mrlg_error(cause, "out of memory for the worker threads");
	return err ? -1 : 0;
}
