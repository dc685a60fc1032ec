/* tui.h - mrlg-tui, the interactive workbench: the state the modules share.
 *
 * The program is a loop (tui-loop.c) over one struct tui.  Key handlers
 * change the state and return TUI_* bits; the loop recomputes when asked,
 * and draws once per pass.  Curses is used only by term.c, the loop, the
 * editor and the views; the engine (src/) never sees it. */
#ifndef MRLG_TUI_H
#define MRLG_TUI_H

#include <stddef.h>
#include <stdio.h>
#include <time.h>

#include "case.h"
#include "envjob.h"
#include "history.h"
#include "workbench.h"

/* What a handler asks of the loop. */
enum {
	TUI_REDRAW = 1,		/* draw the screen again */
	TUI_RECOMPUTE = 2,	/* the case changed: run the live views again */
	TUI_QUIT = 4,		/* leave the loop */
	TUI_FULL_RUN = 8,	/* run the full design flow with progress */
	TUI_EXPORT = 16,	/* export the review PDF */
};

enum tui_pane { TUI_PANE_EDITOR, TUI_PANE_VIEW };

enum tui_view {
	TUI_VIEW_IMPACT, TUI_VIEW_FIG8, TUI_VIEW_FIG9, TUI_VIEW_TABLE2,
	TUI_VIEW_REQS,		/* the verdicts of requirements.h, key 5 */
	TUI_VIEW_ENVELOPE,	/* the landing envelope's heat map, key 6 */
	TUI_VIEW_COUNT
};

/* Modal states: what the next key goes to. */
enum tui_mode {
	TUI_MODE_NORMAL,
	TUI_MODE_EDIT,		/* typing a value into the editor's field */
	TUI_MODE_SAVE_AS,	/* typing the file name to save to */
	TUI_MODE_HELP,		/* the key list; any key closes it */
	TUI_MODE_QUIT,		/* unsaved changes: save, quit or cancel */
	TUI_MODE_RECOVER,	/* a recovery file exists: load, discard or keep */
};

#define TUI_LINE_MAX 512	/* an edited value or a file name */
#define TUI_PATH_MAX 4096
#define TUI_RECOVERY_MAX 8	/* recovery files of one case offered at start */

/* A recovery file found at start. */
struct tui_recovery {
	char path[TUI_PATH_MAX];
	time_t mtime;
};

/* A one-line text field with a cursor. */
struct tui_field {
	char buf[TUI_LINE_MAX];
	size_t len, pos;	/* bytes; pos is always at a character boundary */
};

struct tui_editor {
	int *rows;		/* schema index per row, -1 for a section heading */
	int nrows;
	int cur;		/* the selected row (always a key) */
	int step_row;		/* the row +/- stepped last, or -1 */
	double step;		/* its step, kept while the same row is stepped */
	int top;		/* first row shown */
	int height;		/* rows shown at the last draw */
};

struct tui {
	struct mrlg_case c;		/* the case being edited */
	unsigned long gen;		/* identity of the current state of c */
	unsigned long saved_gen;	/* the state last saved or loaded */
	unsigned long next_gen;
	char path[TUI_PATH_MAX];	/* where s saves; "" until named */
	struct tui_history undo, redo;

	struct workbench wb;		/* results of the case */

	struct tui_editor ed;
	struct tui_field field;		/* the edit, save-as or recovery line */
	enum tui_mode mode;
	enum tui_pane focus;
	enum tui_view view;
	int fig8_ind;			/* indicator (a)-(f) of Figure 8 shown */
	int impact_group;		/* worst, soft, very soft or a drop case shown */
	int table_top;			/* first line of Table 2 shown */
	int req_top;			/* first line of the requirements shown */
	int env_map;			/* the envelope's map shown */
	struct envjob *env;		/* the envelope's worker (envjob.h) */

	int ascii;			/* no characters beyond 7 bits */
	int colour;			/* the terminal has colours */

	int cursor_y, cursor_x;		/* where text is typed, or -1 */
	int quit_after_save;		/* the save as was asked for by q */
	char msg[TUI_LINE_MAX];		/* the status line */
	int msg_error;			/* msg is an error */

	double t_key;			/* when the key of a pending edit came, s */
	double lat_last, lat_max;	/* edit to redraw, ms */
	int lat_pending;		/* the next redraw ends an edit */
	int lat_count;

	struct tui_recovery recover[TUI_RECOVERY_MAX];	/* this case's, newest first */
	int n_recover;			/* how many were found at start */
	int i_recover;			/* the one offered */
	const char *report_prog;	/* mrlg-report, for e */
	int export_pid;			/* a running export, or 0 */
	char export_out[TUI_PATH_MAX];	/* the PDF it writes */
	int export_log;			/* its messages: an unnamed file, or -1 */
};

/* Seconds on a monotonic clock. */
double tui_now(void);

/* Set the status line (printf format); error says it is a refusal. */
void tui_message(struct tui *t, int error, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* The case was replaced by an edit: keep the old one for undo. */
void tui_case_changed(struct tui *t, const struct mrlg_case *before);

/* tui-loop.c: run until quit or a terminating signal; returns the exit status. */
int tui_loop(struct tui *t);

/* Handle one key in the normal mode; returns TUI_* bits. */
int tui_key_normal(struct tui *t, int key);

/* editor.c */
int editor_init(struct tui_editor *ed);
void editor_free(struct tui_editor *ed);
/* The schema key of the selected row. */
const struct mrlg_key *editor_key(const struct tui *t);
/* Keys while the editor has the focus, and while a value is typed. */
int editor_key_normal(struct tui *t, int key);
int editor_key_edit(struct tui *t, int key);
/* Step the selected value by dir (+1 or -1) units of its last shown digit. */
int editor_step(struct tui *t, int dir);

/* Draw the editor into the rectangle at (y, x), h rows by w columns. */
void editor_draw(struct tui *t, int y, int x, int h, int w);

/* screen.c: draw the whole screen (not yet shown: the loop calls doupdate). */
void screen_draw(struct tui *t);
/* Draw the last edit-to-redraw time alone, on the status line. */
void screen_status(struct tui *t);

/* field.c: edit a text field; returns 1 if the key was used. */
void field_set(struct tui_field *f, const char *text);
int field_key(struct tui_field *f, int key);

/* format.c: a value as shown in the editor, at most 6 significant digits. */
void tui_format_value(const struct mrlg_case *c, const struct mrlg_key *k, char *buf,
    size_t size);

/* casefile.c: write c to path through a temporary file and a rename: over
 * the text c was read from (its comments and layout kept, the changed values
 * edited in place) or, with comment lines header first (a recovery file),
 * whole.  0, or -1 with *cause. */
int tui_case_save(const struct mrlg_case *c, const char *path, const char *header,
    char **cause);

/* recovery.c: write the session's case to a new recovery file of its own
 * (never over another), its path into out; 0, or -1 with *cause. */
int recovery_write(const struct tui *t, char *out, size_t size, char **cause);
/* The recovery files of the session's case, newest first, at most max;
 * how many (0 without a private state directory). */
int recovery_find(const struct tui *t, struct tui_recovery *found, int max);
/* Read the recovery file at path into c and its original path into orig. */
int recovery_read(const char *path, struct mrlg_case *c, char *orig, size_t size,
    char **cause);

/* tui.c: offer the recovery file t->recover[t->i_recover], if there is one. */
void tui_recovery_offer(struct tui *t);

/* casefile.c: write c to fp as tui_case_save does (header first if not
 * NULL); 0, or -1 on a write error. */
int tui_case_print(const struct mrlg_case *c, FILE *fp, const char *header);

/* export.c: start exporting the review PDF of the case; poll for its end. */
int export_start(struct tui *t);
int export_poll(struct tui *t);
/* Stop a running export (a session that ends on a signal), its temporary
 * files removed by mrlg-report; 1 if one was running, else 0. */
int export_stop(struct tui *t);

#endif
