/* stop-signals.c - the signals that ask a batch program to stop cleanly.
 *
 * Past a file-size limit (ulimit -f) a write fails with EFBIG and the
 * program handles it as a full disk (its temporary file removed, or a
 * streamed output cut back to whole rows); SIGXFSZ's default would instead
 * kill it and leave the output half written. */
#include <config.h>

#include <signal.h>
#include <string.h>

#include "stop-signals.h"

void
stop_signals_install(void (*handler)(int))
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = handler;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
	signal(SIGXFSZ, SIG_IGN);
}
