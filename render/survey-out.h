/* survey-out.h - mrlg-survey's run: samples computed on worker threads,
 * formatted there as CSV rows, and written in index order by the calling
 * thread, in whole rows, with a progress line and a clean stop on SIGINT.
 * Memory is flat: a ring of a few chunks of rows per thread. */
#ifndef MRLG_SURVEY_OUT_H
#define MRLG_SURVEY_OUT_H

#include <stddef.h>
#include <stdint.h>

#include "survey.h"

/* What a run did. */
struct survey_report {
	uint64_t done;		/* samples written, from the first */
	uint64_t status[MRLG_SURVEY_OUT_OF_RANGE + 1];	/* rows of each status */
	double seconds;		/* wall time of the samples */
	int interrupted;	/* the signal that stopped it, or 0 */
};

/* The CSV header of survey s, with its line end, into buf; returns its
 * length, or 0 if it does not fit. */
size_t survey_out_header(const struct mrlg_survey *s, char *buf, size_t size);

/* Install the SIGINT/SIGTERM/SIGHUP handler that asks a run to stop (and
 * ignore SIGXFSZ: a write past ulimit -f fails as on a full disk). */
void survey_out_signals(void);

/* Write the rows of samples [first, end) of s to fd on nthreads threads,
 * the progress line on standard error when progress is set.  Returns 0
 * (also when interrupted: rep says so), or -1 with *cause on a write error,
 * after which the output holds only whole rows when it is a regular file. */
int survey_out_run(const struct mrlg_survey *s, uint64_t first, uint64_t end, int nthreads,
    int fd, int progress, struct survey_report *rep, char **cause);

#endif
