/* tui-loop.c - the main loop of mrlg-tui.
 *
 * Each pass: wait for a key, a signal or (while an export runs) a tick;
 * read every key that is waiting and hand each to its handler, which
 * returns TUI_* bits; recompute once if any key changed the case; draw once.
 * Signals only set flags (term.c); they are acted on here, at the top of a
 * pass.  The time from a key that changed the case to the end of the redraw
 * it caused is measured and shown in the title bar. */
#include <config.h>

#include <curses.h>
#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "term.h"
#include "tui.h"
#include "views.h"

/* A session ends on a signal (or the terminal going away): keep unsaved
 * work in the recovery file, put the terminal back, and die of the signal. */
static int
end_on_signal(struct tui *t, int sig)
{
	char *cause = NULL, path[TUI_PATH_MAX];
	int saved = -1, stopped;

	if (t->gen != t->saved_gen)
		saved = recovery_write(t, path, sizeof path, &cause);
	stopped = export_stop(t);
	term_restore();
	if (stopped)
		fprintf(stderr, "mrlg-tui: %s: the export of %s was stopped\n", strsignal(sig),
		    t->export_out);
	if (saved == 0)
		fprintf(stderr, "mrlg-tui: %s: the unsaved case is in %s\n", strsignal(sig), path);
	else if (t->gen != t->saved_gen)
		fprintf(stderr, "mrlg-tui: %s: the unsaved case is lost: %s\n", strsignal(sig),
		    cause ? cause : "no recovery file");
	free(cause);
	return 128 + sig;
}

/* Progress of the full run on the status line; like ncdu, the long
 * computation calls back into the loop, so a resize is noticed while it
 * runs (the run itself takes a few tens of milliseconds and is not stopped). */
static void
full_progress(void *arg, double done, const char *what)
{
	struct tui *t = arg;
	const struct term_glyphs *g = term_glyphs();
	char bar[41];
	int i, n = (int)(done * 40 + 0.5);

	for (i = 0; i < 40; i++)
		bar[i] = i < n ? '#' : '.';
	bar[40] = '\0';
	tui_message(t, 0, "full run [%s] %3.0f%% %s %s", bar, mrlg_show(MRLG_SHOW_FRACTION, done),
	    g->to, what);
	if (term_sig_winch) {
		term_sig_winch = 0;
		term_resize();
	}
	screen_draw(t);
	wnoutrefresh(stdscr);
	doupdate();
}

/* The full design flow and every impact, with progress. */
static void
full_run(struct tui *t)
{
	const struct workbench_run *r;
	double t0 = tui_now();

	workbench_update(&t->wb, &t->c, 1, full_progress, t);
	r = workbench_cur(&t->wb);
	if (r->rc == 0)
		tui_message(t, 0, "full run done in %.1f ms: preliminary gap %.4g mm; chosen "
		    "n=%d, %d wraps, gap %.4g mm", mrlg_show(MRLG_SHOW_TIME, tui_now() - t0),
		    mrlg_show(MRLG_SHOW_LENGTH, r->f.prelim.h),
		    r->f.sel_stages, r->f.sel_wraps, mrlg_show(MRLG_SHOW_LENGTH, r->f.sel_h));
	else
		tui_message(t, 1, "design flow: %s", r->cause);
}

int
tui_loop(struct tui *t)
{
	struct pollfd pfd[2] = {
		{ .fd = STDIN_FILENO, .events = POLLIN },
		{ .fd = -1, .events = POLLIN },	/* the envelope's worker */
	};
	int bits = TUI_RECOMPUTE | TUI_REDRAW, key, n, sig;

	nodelay(stdscr, TRUE);
	for (;;) {
		if ((sig = term_sig_end) != 0)
			return end_on_signal(t, sig);
		if (term_sig_winch) {
			term_sig_winch = 0;
			term_resize();
			bits |= TUI_REDRAW;
		}
		if (t->export_pid != 0)
			bits |= export_poll(t);
		if (bits & TUI_QUIT)
			return 0;
		if (bits & TUI_FULL_RUN)
			full_run(t);
		else if (bits & TUI_RECOMPUTE)
			workbench_update(&t->wb, &t->c, 0, NULL, NULL);
		if (bits & TUI_EXPORT)
			bits |= export_start(t);
		/* Never waits: the envelope is computed beside the loop. */
		view_envelope_sync(t);
		if (bits & (TUI_REDRAW | TUI_RECOMPUTE | TUI_FULL_RUN)) {
			screen_draw(t);
			wnoutrefresh(stdscr);
			doupdate();
			if (t->lat_pending) {
				t->lat_last = mrlg_show(MRLG_SHOW_TIME, tui_now() - t->t_key);
				if (t->lat_last > t->lat_max)
					t->lat_max = t->lat_last;
				t->lat_count++;
				t->lat_pending = 0;
				/* Show the measurement alone, on the status line. */
				screen_status(t);
				wnoutrefresh(stdscr);
				doupdate();
			}
		}
		bits = 0;

		pfd[1].fd = envjob_fd(t->env);
		n = poll(pfd, 2, t->export_pid != 0 ? 100 : -1);
		if (n < 0) {
			if (errno == EINTR)
				continue;
			return end_on_signal(t, SIGHUP);
		}
		if ((pfd[1].revents & POLLIN) && envjob_collect(t->env, tui_now()))
			bits |= TUI_REDRAW;
		if (n == 0 || pfd[0].revents == 0)
			continue;
		if (pfd[0].revents & (POLLHUP | POLLERR | POLLNVAL) && !(pfd[0].revents & POLLIN))
			return end_on_signal(t, SIGHUP);
		t->t_key = tui_now();
		while ((key = getch()) != ERR) {
			int got = tui_key_normal(t, key);

			if (got & TUI_RECOMPUTE)
				t->lat_pending = 1;
			bits |= got;
			if (bits & TUI_QUIT)
				break;
		}
	}
}
