/* progress.c - the progress line and the interrupt flag. */
#include <config.h>

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "atomic.h"
#include "progress.h"
#include "stop-signals.h"

#define PROGRESS_DELAY 0.3	/* s before the first line: quick runs stay silent */
#define PROGRESS_EVERY 0.1	/* s between redraws */

volatile sig_atomic_t progress_interrupted;

static int enabled, drawn, case_index, case_count;
static char case_file[128];
static double t_start, t_last;

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static volatile sig_atomic_t forward_pid;	/* a pid_t */

static void
on_signal(int sig)
{
	if (forward_pid > 0)
		kill((pid_t)forward_pid, sig);
	if (progress_interrupted) {
		/* A second signal: do not wait for the clean-up. */
		mrlg_atomic_abort_all_unsafe();
		signal(sig, SIG_DFL);
		raise(sig);
		return;
	}
	progress_interrupted = sig;
}

void
progress_init(int quiet)
{
	enabled = !quiet && isatty(STDERR_FILENO);
	t_start = t_last = now();
	stop_signals_install(on_signal);
}

void
progress_forward(pid_t pid)
{
	forward_pid = (sig_atomic_t)pid;
}

void
progress_case(int index, int count, const char *file)
{
	const char *slash = strrchr(file, '/');

	case_index = index;
	case_count = count;
	snprintf(case_file, sizeof case_file, "%s", slash ? slash + 1 : file);
	progress_step(NULL, "reading", 0, 0);
}

void
progress_step(void *arg, const char *what, int done, int total)
{
	double t = now();

	(void)arg;
	if (!enabled || t - t_start < PROGRESS_DELAY || (drawn && t - t_last < PROGRESS_EVERY))
		return;
	t_last = t;
	if (total > 0)
		fprintf(stderr, "\rmrlg-report: [%d/%d] %s: %s %d/%d\033[K", case_index, case_count,
		    case_file, what, done, total);
	else
		fprintf(stderr, "\rmrlg-report: [%d/%d] %s: %s\033[K", case_index, case_count,
		    case_file, what);
	drawn = 1;
}

void
progress_clear(void)
{
	if (drawn)
		fputs("\r\033[K", stderr);
	drawn = 0;
}

void
progress_off(void)
{
	enabled = 0;
}
