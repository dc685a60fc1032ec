/* tui.c - the keys of the normal mode and the modal prompts (save as, quit
 * with unsaved changes, the recovery offer), and the bookkeeping of edits:
 * undo, redo and the saved state. */
#include <config.h>

#include <curses.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "tui.h"
#include "views.h"

#define CTRL(c) ((c) & 0x1f)
#define DEFAULT_SAVE_NAME "mrlg-case.ini"

double
tui_now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

void
tui_message(struct tui *t, int error, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(t->msg, sizeof t->msg, fmt, ap);
	va_end(ap);
	t->msg_error = error;
}

void
tui_case_changed(struct tui *t, const struct mrlg_case *before)
{
	history_push(&t->undo, before, t->gen);
	history_clear(&t->redo);
	t->gen = ++t->next_gen;
}

/* Undo (from = undo, to = redo) or redo (the other way round). */
static int
undo_redo(struct tui *t, struct tui_history *from, struct tui_history *to, const char *what)
{
	struct mrlg_case c;
	unsigned long gen;

	if (history_pop(from, &c, &gen) != 0) {
		tui_message(t, 1, "nothing to %s", what);
		return TUI_REDRAW;
	}
	history_push(to, &t->c, t->gen);
	t->c = c;
	t->gen = gen;
	tui_message(t, 0, "%s: %d more", what, from->n);
	return TUI_REDRAW | TUI_RECOMPUTE;
}

static int
save_to(struct tui *t, const char *path)
{
	char *cause = NULL;

	if (tui_case_save(&t->c, path, NULL, &cause) != 0) {
		tui_message(t, 1, "not saved: %s", cause ? cause : "write error");
		free(cause);
		return -1;
	}
	if (path != t->path)
		snprintf(t->path, sizeof t->path, "%s", path);
	t->saved_gen = t->gen;
	tui_message(t, 0, "saved %s", path);
	return 0;
}

static int
start_save_as(struct tui *t, int then_quit)
{
	field_set(&t->field, t->path[0] ? t->path : DEFAULT_SAVE_NAME);
	t->mode = TUI_MODE_SAVE_AS;
	t->quit_after_save = then_quit;
	return TUI_REDRAW;
}

static int
save(struct tui *t, int then_quit)
{
	if (t->path[0] == '\0')
		return start_save_as(t, then_quit);
	if (save_to(t, t->path) != 0)
		return TUI_REDRAW;
	return then_quit ? TUI_QUIT : TUI_REDRAW;
}

static int
key_save_as(struct tui *t, int key)
{
	switch (key) {
	case 27:
		t->mode = TUI_MODE_NORMAL;
		t->quit_after_save = 0;
		tui_message(t, 0, "not saved");
		return TUI_REDRAW;
	case '\r':
	case '\n':
	case KEY_ENTER:
		if (t->field.len == 0)
			return TUI_REDRAW;
		t->mode = TUI_MODE_NORMAL;
		if (save_to(t, t->field.buf) != 0)
			return TUI_REDRAW;
		return t->quit_after_save ? TUI_QUIT : TUI_REDRAW;
	}
	field_key(&t->field, key);
	return TUI_REDRAW;
}

static int
key_quit(struct tui *t, int key)
{
	switch (key) {
	case 's':
	case 'S':
		t->mode = TUI_MODE_NORMAL;
		return save(t, 1);
	case 'q':
	case 'Q':
		return TUI_QUIT;
	default:
		t->mode = TUI_MODE_NORMAL;
		tui_message(t, 0, "not quitting");
		return TUI_REDRAW;
	}
}

void
tui_recovery_offer(struct tui *t)
{
	const struct tui_recovery *r = &t->recover[t->i_recover];
	char when[64], which[32] = "";

	if (t->i_recover >= t->n_recover) {
		t->mode = TUI_MODE_NORMAL;
		return;
	}
	if (t->n_recover > 1)
		snprintf(which, sizeof which, "%d of %d, ", t->i_recover + 1, t->n_recover);
	strftime(when, sizeof when, "%Y-%m-%d %H:%M", localtime(&r->mtime));
	t->mode = TUI_MODE_RECOVER;
	tui_message(t, 0, "Unsaved case found: l load it, d discard it, other keys keep it "
	    "(%s%s, %s)", which, when, r->path);
}

static int
key_recover(struct tui *t, int key)
{
	const char *path = t->recover[t->i_recover].path;
	struct mrlg_case c;
	char orig[TUI_PATH_MAX], *cause = NULL;
	int left;

	t->mode = TUI_MODE_NORMAL;
	t->i_recover++;
	left = t->n_recover - t->i_recover;
	switch (key) {
	case 'l':
	case 'L':
	case 'y':
		if (recovery_read(path, &c, orig, sizeof orig, &cause) != 0) {
			tui_message(t, 1, "recovery file not loaded: %s", cause ? cause : "invalid");
			free(cause);
			return TUI_REDRAW;
		}
		tui_case_changed(t, &t->c);
		t->c = c;
		/* The built-in case has no file to save to. */
		snprintf(t->path, sizeof t->path, "%s",
		    strcmp(orig, MRLG_CASE_BUILTIN_FILE) == 0 ? "" : orig);
		unlink(path);
		/* The others stay for a later start; one case is loaded at a time. */
		tui_message(t, 0, "recovered the unsaved case%s%s; s saves it%s", orig[0] ? " of " :
		    "", orig, left > 0 ? " (older unsaved copies kept)" : "");
		t->i_recover = t->n_recover;
		return TUI_REDRAW | TUI_RECOMPUTE;
	case 'd':
	case 'D':
	case 'n':
		unlink(path);
		tui_message(t, 0, "recovery file discarded");
		break;
	default:
		tui_message(t, 0, "recovery file kept: %s", path);
		break;
	}
	tui_recovery_offer(t);
	return TUI_REDRAW;
}

int
tui_key_normal(struct tui *t, int key)
{
	switch (t->mode) {
	case TUI_MODE_EDIT:
		return editor_key_edit(t, key);
	case TUI_MODE_SAVE_AS:
		return key_save_as(t, key);
	case TUI_MODE_HELP:
		t->mode = TUI_MODE_NORMAL;
		return TUI_REDRAW;
	case TUI_MODE_QUIT:
		return key_quit(t, key);
	case TUI_MODE_RECOVER:
		return key_recover(t, key);
	case TUI_MODE_NORMAL:
		break;
	}
	switch (key) {
	case '?':
	case KEY_F(1):
		t->mode = TUI_MODE_HELP;
		return TUI_REDRAW;
	case 'q':
	case 'Q':
		if (t->gen == t->saved_gen)
			return TUI_QUIT;
		t->mode = TUI_MODE_QUIT;
		return TUI_REDRAW;
	case '\t':
	case KEY_BTAB:
		t->focus = t->focus == TUI_PANE_EDITOR ? TUI_PANE_VIEW : TUI_PANE_EDITOR;
		return TUI_REDRAW;
	case '1':
	case '2':
	case '3':
	case '4':
	case '5':
	case '6':
		t->view = (enum tui_view)(key - '1');
		return TUI_REDRAW;
	case 'u':
		return undo_redo(t, &t->undo, &t->redo, "undo");
	case CTRL('r'):
		return undo_redo(t, &t->redo, &t->undo, "redo");
	case '+':
	case '=':
		return editor_step(t, 1);
	case '-':
	case '_':
		return editor_step(t, -1);
	case 's':
		return save(t, 0);
	case 'S':
		return start_save_as(t, 0);
	case 'e':
		return TUI_EXPORT | TUI_REDRAW;
	case 'r':
		return TUI_FULL_RUN | TUI_REDRAW;
	case CTRL('l'):
		clearok(curscr, TRUE);
		return TUI_REDRAW;
	case KEY_RESIZE:
		return TUI_REDRAW;
	}
	if (t->focus == TUI_PANE_VIEW) {
		if (key == '\r' || key == '\n' || key == KEY_ENTER) {
			t->focus = TUI_PANE_EDITOR;
			return editor_key_normal(t, key);
		}
		return views_key(t, key);
	}
	return editor_key_normal(t, key);
}
