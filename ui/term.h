/* term.h - the terminal: curses set up and put back (one restore path),
 * the signals that end or resize a session, colours and the characters
 * that the terminal can show. */
#ifndef MRLG_TERM_H
#define MRLG_TERM_H

#include <curses.h>
#include <signal.h>

/* Set by the signal handlers, read and cleared by the loop. */
extern volatile sig_atomic_t term_sig_winch;
extern volatile sig_atomic_t term_sig_end;	/* the number of SIGHUP, SIGINT or SIGTERM */

/* Colour pairs and attributes by role; monochrome uses attributes only. */
enum term_role {
	TERM_NORMAL,
	TERM_BAR,		/* title and key bars */
	TERM_HEADING,		/* section headings, pane titles */
	TERM_SELECT,		/* the selected row */
	TERM_ERROR,		/* refusals, limits not met */
	TERM_OK,		/* limits met */
	TERM_WARN,		/* short-time current */
	TERM_FAINT,		/* the previous run */
	TERM_KEY,		/* key names in the key bar */
	TERM_SERIES,		/* first of six series colours */
	TERM_ROLE_MAX = TERM_SERIES + 6
};

/* Install the signal handlers, start curses.  0, or -1 if the terminal
 * cannot be used (a message has been printed). */
int term_start(int ascii);

/* Put the terminal back as it was; safe to call more than once and from
 * atexit. */
void term_restore(void);

/* Follow a SIGWINCH: take the new size from the terminal. */
void term_resize(void);

/* The curses attribute of a role. */
attr_t term_attr(enum term_role role);

/* Whether colours are in use. */
int term_has_colour(void);

/* Lines and corners: Unicode box drawing, or ASCII. */
struct term_glyphs {
	const char *hline, *vline, *arrow, *ellipsis, *to;
};
const struct term_glyphs *term_glyphs(void);

#endif
