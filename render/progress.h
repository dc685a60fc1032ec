/* progress.h - a one-line progress display on standard error, shown only
 * when it is a terminal, after the run has taken more than a moment, and
 * never with --quiet.  Also where an interrupt is noticed. */
#ifndef MRLG_PROGRESS_H
#define MRLG_PROGRESS_H

#include <signal.h>
#include <sys/types.h>

/* Set by the signal handler: the signal that asked us to stop, or 0. */
extern volatile sig_atomic_t progress_interrupted;

/* Start: quiet suppresses all output; install the SIGINT/SIGTERM/SIGHUP
 * handlers (a second signal removes the temporary files and dies at once). */
void progress_init(int quiet);

/* Pass every stop signal on to process pid as well (the writer of the
 * tables, which removes its own temporary files); 0: to none. */
void progress_forward(pid_t pid);

/* Which case of how many is running (1-based), and its file. */
void progress_case(int index, int count, const char *file);

/* A run_progress_fn: what is being done, step done of total. */
void progress_step(void *arg, const char *what, int done, int total);

/* Erase the line if one was drawn. */
void progress_clear(void);

/* Draw no more lines (a second process writing beside the first). */
void progress_off(void);

#endif
