/* screen.c - the whole screen, drawn once per pass of the loop: the title
 * bar, the editor and the view pane, the status line and the key bar; or
 * the help, or the "terminal too small" screen. */
#include <config.h>

#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "term.h"
#include "tui.h"
#include "views.h"


#define MIN_COLS 80
#define MIN_LINES 24

static const char *const help_lines[] = {
	"mrlg-tui keys",
	"",
	"Up Down j k    select a key (editor); in the view pane an indicator,",
	"               an impact or drop case, a scroll, an envelope map",
	"PgUp PgDn g G  page, first, last key",
	"Left Right h l previous, next view (view pane)",
	"1 2 3 4        Impact, Fig 8, Fig 9, Table 2",
	"5 6            Reqs (verdicts, live), Envelope (landing heat map)",
	"Tab            editor <-> view pane",
	"Enter          edit the value; Esc cancels, Enter accepts",
	"+ -            step the value by its last digit",
	"u  ^R          undo, redo",
	"r              run the full design flow again",
	"s  S           save the case, save it as",
	"e              export the review PDF (mrlg-report)",
	"^L             redraw the screen",
	"?              this help",
	"q              quit (asks when there are unsaved changes)",
	"",
	"A value may carry any unit of its kind: 0.6 mm, 9 bar, 2e-3 m3/s.",
	"Press any key to close.",
};

static void
bar(int y, const char *left, const char *right)
{
	int w = COLS, rl = (int)strlen(right);

	attrset(term_attr(TERM_BAR));
	mvhline(y, 0, ' ', w);
	mvaddnstr(y, 1, left, w - 2);
	if (rl + 2 < w && (int)strlen(left) + rl + 4 < w)
		mvaddstr(y, w - rl - 1, right);
	attrset(A_NORMAL);
}

static void
draw_too_small(void)
{
	char line[128];
	int y = LINES / 2 - 1;

	erase();
	snprintf(line, sizeof line, "terminal too small: %dx%d", COLS, LINES);
	mvaddnstr(y > 0 ? y : 0, 0, line, COLS);
	snprintf(line, sizeof line, "mrlg-tui needs %dx%d; q quits", MIN_COLS, MIN_LINES);
	mvaddnstr(y > 0 ? y + 1 : 1, 0, line, COLS);
}

static void
draw_help(void)
{
	int n = (int)(sizeof help_lines / sizeof help_lines[0]), w = 70, i;
	int y0 = (LINES - n - 2) / 2, x0 = (COLS - w) / 2;

	attrset(term_attr(TERM_NORMAL));
	for (i = -1; i <= n; i++) {
		mvhline(y0 + 1 + i, x0 - 1, ' ', w + 2);
		if (i >= 0 && i < n) {
			attrset(i == 0 ? A_BOLD : A_NORMAL);
			mvaddnstr(y0 + 1 + i, x0 + 1, help_lines[i], w - 2);
			attrset(A_NORMAL);
		}
	}
	attrset(A_REVERSE);
	mvhline(y0 - 1, x0 - 1, ' ', w + 2);
	mvhline(y0 + n + 2, x0 - 1, ' ', w + 2);
	attrset(A_NORMAL);
}

/* The status line: a prompt with its field, or the last message. */
static int
draw_status(struct tui *t, int y)
{
	const char *prompt = NULL;
	int cx = -1;

	attrset(A_NORMAL);
	mvhline(y, 0, ' ', COLS);
	switch (t->mode) {
	case TUI_MODE_SAVE_AS:
		prompt = "Save as: ";
		break;
	case TUI_MODE_QUIT:
		attrset(term_attr(TERM_WARN) | A_BOLD);
		mvaddnstr(y, 0, "Unsaved changes: s save and quit, q quit without saving, "
		    "Esc keep working", COLS);
		attrset(A_NORMAL);
		return -1;
	case TUI_MODE_RECOVER:
		attrset(term_attr(TERM_WARN) | A_BOLD);
		mvaddnstr(y, 0, t->msg, COLS);
		attrset(A_NORMAL);
		return -1;
	default:
		break;
	}
	if (prompt != NULL) {
		int pw = (int)strlen(prompt), fw = COLS - pw - 1, start = 0;

		mvaddstr(y, 0, prompt);
		if ((int)t->field.pos >= fw)
			start = (int)t->field.pos - fw + 1;
		mvaddnstr(y, pw, t->field.buf + start, fw);
		cx = pw + (int)t->field.pos - start;
		return cx;
	}
	attrset(t->msg_error ? term_attr(TERM_ERROR) : A_NORMAL);
	mvaddnstr(y, 0, t->msg, COLS);
	attrset(A_NORMAL);
	return -1;
}

static void
draw_keys(int y)
{
	static const char *const keys[][2] = {
		{ "?", "help" }, { "Enter", "edit" }, { "+-", "step" }, { "u", "undo" },
		{ "Tab", "pane" }, { "1-4", "view" }, { "5", "reqs" }, { "6", "env" }, { "r", "rerun" },
		{ "s", "save" },
		{ "e", "PDF" }, { "q", "quit" },
	};
	size_t i;
	int x = 0, need;

	attrset(A_NORMAL);
	mvhline(y, 0, ' ', COLS);
	for (i = 0; i < sizeof keys / sizeof keys[0]; i++) {
		need = (int)(strlen(keys[i][0]) + strlen(keys[i][1])) + 1;
		if (x + need > COLS)
			break;
		attrset(term_attr(TERM_KEY));
		mvaddstr(y, x, keys[i][0]);
		attrset(term_attr(TERM_BAR));
		addstr(keys[i][1]);
		attrset(A_NORMAL);
		x += need;
	}
}

static void
draw_title(const struct tui *t)
{
	char left[TUI_LINE_MAX];

	snprintf(left, sizeof left, "mrlg-tui  %.200s%s  %.200s", t->path[0] ? t->path :
	    "(built-in case)", t->gen != t->saved_gen ? " [modified]" : "", t->c.name);
	bar(0, left, "");
}

/* The last edit-to-redraw time, at the right of the status line. */
static void
draw_latency(const struct tui *t, int y)
{
	const struct term_glyphs *g = term_glyphs();
	char right[96];
	int len;

	if (t->lat_count == 0 || t->mode == TUI_MODE_SAVE_AS || t->mode == TUI_MODE_QUIT ||
	    t->mode == TUI_MODE_RECOVER)
		return;
	len = snprintf(right, sizeof right, " edit%sredraw %.1f ms, max %.1f", g->to, t->lat_last,
	    t->lat_max);
	if ((int)strlen(t->msg) + len + 1 > COLS)
		return;	/* the message comes first */
	attrset(A_NORMAL);
	mvaddstr(y, COLS - len - 1, right);
}

void
screen_status(struct tui *t)
{
	if (COLS < MIN_COLS || LINES < MIN_LINES || t->mode == TUI_MODE_HELP)
		return;
	draw_latency(t, LINES - 2);
	if (t->cursor_y >= 0)
		move(t->cursor_y, t->cursor_x);
}

void
screen_draw(struct tui *t)
{
	const struct term_glyphs *g = term_glyphs();
	int body = LINES - 3, ew, cx, row;

	t->cursor_y = t->cursor_x = -1;
	if (COLS < MIN_COLS || LINES < MIN_LINES) {
		curs_set(0);
		draw_too_small();
		return;
	}
	draw_title(t);

	ew = COLS / 3;
	if (ew < 34)
		ew = 34;
	if (ew > 52)
		ew = 52;
	editor_draw(t, 1, 0, body, ew);
	for (row = 0; row < body; row++)
		mvaddstr(1 + row, ew, g->vline);
	views_draw(t, 1, ew + 1, body, COLS - ew - 1);

	cx = draw_status(t, LINES - 2);
	draw_latency(t, LINES - 2);
	draw_keys(LINES - 1);
	if (t->mode == TUI_MODE_HELP)
		draw_help();

	/* The cursor shows only where text is typed. */
	if (cx >= 0) {
		t->cursor_y = LINES - 2;
		t->cursor_x = cx;
	}
	if (t->cursor_y >= 0 && t->mode != TUI_MODE_HELP) {
		move(t->cursor_y, t->cursor_x);
		curs_set(1);
	} else {
		curs_set(0);
	}
}
