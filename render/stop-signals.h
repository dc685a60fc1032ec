/* stop-signals.h - the signals that ask a batch program to stop cleanly. */
#ifndef MRLG_STOP_SIGNALS_H
#define MRLG_STOP_SIGNALS_H

/* Call handler on SIGINT, SIGTERM and SIGHUP, and ignore SIGXFSZ. */
void stop_signals_install(void (*handler)(int));

#endif
