/* term.c - the terminal's setup and its one restore path.
 *
 * The handlers of SIGHUP, SIGINT, SIGTERM and SIGWINCH only set flags; the
 * loop notices them between keys (getch returns early on a signal, since
 * the handlers are installed without SA_RESTART).  Every way out of the
 * program goes through term_restore(), registered with atexit as well. */
#include <config.h>

#include <curses.h>
#include <term.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "term.h"

volatile sig_atomic_t term_sig_winch;
volatile sig_atomic_t term_sig_end;

static int started, colour;
static attr_t role_attr[TERM_ROLE_MAX];
static struct term_glyphs glyphs;

static void
on_winch(int sig)
{
	(void)sig;
	term_sig_winch = 1;
}

static void
on_end(int sig)
{
	term_sig_end = sig;
}

static void
handle(int sig, void (*fn)(int))
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = fn;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = 0;	/* no SA_RESTART: a signal wakes getch */
	sigaction(sig, &sa, NULL);
}

static void
setup_roles(void)
{
	static const short fg[TERM_ROLE_MAX] = {
		[TERM_BAR] = COLOR_BLACK, [TERM_HEADING] = COLOR_CYAN,
		[TERM_SELECT] = COLOR_BLACK, [TERM_ERROR] = COLOR_RED, [TERM_OK] = COLOR_GREEN,
		[TERM_WARN] = COLOR_YELLOW, [TERM_FAINT] = COLOR_BLUE, [TERM_KEY] = COLOR_BLACK,
		[TERM_SERIES + 0] = COLOR_CYAN, [TERM_SERIES + 1] = COLOR_YELLOW,
		[TERM_SERIES + 2] = COLOR_GREEN, [TERM_SERIES + 3] = COLOR_MAGENTA,
		[TERM_SERIES + 4] = COLOR_RED, [TERM_SERIES + 5] = COLOR_BLUE,
	};
	static const short bg[TERM_ROLE_MAX] = {
		[TERM_BAR] = COLOR_CYAN, [TERM_SELECT] = COLOR_CYAN, [TERM_KEY] = COLOR_WHITE,
	};
	int i;

	static const attr_t mono_series[] = {
		A_BOLD, A_NORMAL, A_UNDERLINE, A_REVERSE, A_BOLD | A_UNDERLINE,
		A_BOLD | A_REVERSE,
	};

	/* Monochrome: attributes alone tell the roles apart. */
	role_attr[TERM_NORMAL] = A_NORMAL;
	role_attr[TERM_BAR] = A_REVERSE;
	role_attr[TERM_HEADING] = A_BOLD;
	role_attr[TERM_SELECT] = A_REVERSE;
	role_attr[TERM_ERROR] = A_BOLD;
	role_attr[TERM_OK] = A_NORMAL;
	role_attr[TERM_WARN] = A_UNDERLINE;
	role_attr[TERM_FAINT] = A_DIM;
	role_attr[TERM_KEY] = A_BOLD;
	/* Series told apart without colour, as mrlg-tui(1) promises: each
	 * its own attribute (the legend and the metric lines carry it too). */
	for (i = TERM_SERIES; i < TERM_ROLE_MAX; i++)
		role_attr[i] = mono_series[(i - TERM_SERIES) % (sizeof mono_series /
		    sizeof mono_series[0])];
	if (!colour)
		return;
	for (i = 1; i < TERM_ROLE_MAX; i++) {
		init_pair((short)i, fg[i], bg[i] ? bg[i] : -1);
		role_attr[i] = (attr_t)COLOR_PAIR(i) | (i == TERM_HEADING || i == TERM_ERROR ||
		    i == TERM_KEY ? A_BOLD : 0);
	}
}

int
term_start(int ascii)
{
	const char *cup;
	static const struct term_glyphs uni = { "─", "│", "▸", "…", "→" };
	static const struct term_glyphs asc = { "-", "|", ">", "~", "->" };

	glyphs = ascii ? asc : uni;
	handle(SIGWINCH, on_winch);
	handle(SIGHUP, on_end);
	handle(SIGINT, on_end);
	handle(SIGTERM, on_end);
	signal(SIGPIPE, SIG_IGN);
	/* Past ulimit -f a write fails (a save, the recovery file: reported, the
	 * temporary file removed) instead of killing the session. */
	signal(SIGXFSZ, SIG_IGN);
	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
		fprintf(stderr, "mrlg-tui: needs a terminal (use mrlg-report without one)\n");
		return -1;
	}
	if (newterm(NULL, stdout, stdin) == NULL) {
		fprintf(stderr, "mrlg-tui: cannot use terminal '%s'\n",
		    getenv("TERM") ? getenv("TERM") : "(TERM not set)");
		return -1;
	}
	/* A terminal that cannot place the cursor (TERM=dumb) would show a blank
	 * screen: refuse it. */
	cup = tigetstr("cup");
	if (cup == NULL || cup == (char *)-1 || cup[0] == '\0') {
		endwin();
		fprintf(stderr, "mrlg-tui: terminal '%s' cannot move the cursor; set TERM to "
		    "the terminal's type (use mrlg-report without one)\n",
		    getenv("TERM") ? getenv("TERM") : "(TERM not set)");
		return -1;
	}
	started = 1;
	atexit(term_restore);
	cbreak();
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	set_escdelay(25);
	curs_set(0);
	if (has_colors() && start_color() == OK) {
		use_default_colors();
		colour = COLORS >= 8;
	}
	setup_roles();
	return 0;
}

void
term_restore(void)
{
	if (!started)
		return;
	started = 0;
	curs_set(1);
	endwin();
	fflush(stdout);
}

void
term_resize(void)
{
	struct winsize ws;

	if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_row > 0 && ws.ws_col > 0)
		resizeterm(ws.ws_row, ws.ws_col);
}

attr_t
term_attr(enum term_role role)
{
	return role >= 0 && role < TERM_ROLE_MAX ? role_attr[role] : A_NORMAL;
}

int
term_has_colour(void)
{
	return colour;
}

const struct term_glyphs *
term_glyphs(void)
{
	return &glyphs;
}
