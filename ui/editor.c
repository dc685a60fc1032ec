/* editor.c - the case editor: every key of the schema table, grouped by
 * section, each with its value in the unit people read it in.  Enter types
 * a new value, +/- step it; each goes through mrlg_case_set, so a value is
 * checked exactly as the case file is and refused in place with the reason. */
#include <config.h>

#include <curses.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "term.h"
#include "tui.h"
#include "units.h"

int
editor_init(struct tui_editor *ed)
{
	const struct mrlg_key *keys;
	const char *section = "";
	size_t n, i;
	int r = 0;

	keys = mrlg_case_keys(&n);
	memset(ed, 0, sizeof *ed);
	if ((ed->rows = calloc(2 * n, sizeof *ed->rows)) == NULL)
		return -1;
	for (i = 0; i < n; i++) {
		if (strcmp(section, keys[i].section) != 0) {
			section = keys[i].section;
			ed->rows[r++] = -1 - (int)i;	/* heading of keys[i]'s section */
		}
		ed->rows[r++] = (int)i;
	}
	ed->nrows = r;
	ed->cur = 1;
	ed->step_row = -1;
	return 0;
}

void
editor_free(struct tui_editor *ed)
{
	free(ed->rows);
	ed->rows = NULL;
}

const struct mrlg_key *
editor_key(const struct tui *t)
{
	size_t n;
	const struct mrlg_key *keys = mrlg_case_keys(&n);

	return &keys[t->ed.rows[t->ed.cur]];
}

static void
dotted_name(const struct mrlg_key *k, char *buf, size_t size)
{
	snprintf(buf, size, "%s.%s", k->section, k->name);
}

/* Move the selection by delta key rows, skipping headings. */
static void
select_by(struct tui_editor *ed, int delta)
{
	int step = delta < 0 ? -1 : 1, r = ed->cur, left = abs(delta);

	while (left > 0) {
		int next = r + step;

		while (next >= 0 && next < ed->nrows && ed->rows[next] < 0)
			next += step;
		if (next < 0 || next >= ed->nrows)
			break;
		r = next;
		left--;
	}
	ed->cur = r;
	ed->step_row = -1;
}

/* Apply text to the selected key; 0, or -1 with the reason on the status line. */
static int
apply(struct tui *t, const char *text)
{
	const struct mrlg_key *k = editor_key(t);
	struct mrlg_case before = t->c;
	char dotted[64], *cause = NULL;

	dotted_name(k, dotted, sizeof dotted);
	if (mrlg_case_set(&t->c, dotted, text, &cause) != 0) {
		tui_message(t, 1, "refused: %s", cause ? cause : "invalid value");
		free(cause);
		return -1;
	}
	tui_case_changed(t, &before);
	tui_format_value(&t->c, k, before.name, sizeof before.name);
	tui_message(t, 0, "%s = %s", dotted, before.name);
	return 0;
}

int
editor_key_normal(struct tui *t, int key)
{
	char value[TUI_LINE_MAX];

	switch (key) {
	case KEY_UP:
	case 'k':
		select_by(&t->ed, -1);
		return TUI_REDRAW;
	case KEY_DOWN:
	case 'j':
		select_by(&t->ed, 1);
		return TUI_REDRAW;
	case KEY_PPAGE:
		select_by(&t->ed, -(t->ed.height > 2 ? t->ed.height - 2 : 1));
		return TUI_REDRAW;
	case KEY_NPAGE:
	case ' ':
		select_by(&t->ed, t->ed.height > 2 ? t->ed.height - 2 : 1);
		return TUI_REDRAW;
	case KEY_HOME:
	case 'g':
		select_by(&t->ed, -t->ed.nrows);
		return TUI_REDRAW;
	case KEY_END:
	case 'G':
		select_by(&t->ed, t->ed.nrows);
		return TUI_REDRAW;
	case '\r':
	case '\n':
	case KEY_ENTER:
		tui_format_value(&t->c, editor_key(t), value, sizeof value);
		field_set(&t->field, value);
		t->mode = TUI_MODE_EDIT;
		tui_message(t, 0, "Enter accepts, Esc cancels; a unit may be given");
		return TUI_REDRAW;
	}
	return 0;
}

int
editor_key_edit(struct tui *t, int key)
{
	char before[TUI_LINE_MAX];

	switch (key) {
	case 27:	/* Esc */
		t->mode = TUI_MODE_NORMAL;
		tui_message(t, 0, "edit cancelled");
		return TUI_REDRAW;
	case '\r':
	case '\n':
	case KEY_ENTER:
		tui_format_value(&t->c, editor_key(t), before, sizeof before);
		if (strcmp(before, t->field.buf) == 0) {
			t->mode = TUI_MODE_NORMAL;
			tui_message(t, 0, "unchanged");
			return TUI_REDRAW;
		}
		if (apply(t, t->field.buf) != 0)
			return TUI_REDRAW;	/* stays in the field, with the reason */
		t->ed.step_row = -1;
		t->mode = TUI_MODE_NORMAL;
		return TUI_REDRAW | TUI_RECOMPUTE;
	}
	field_key(&t->field, key);
	return TUI_REDRAW;
}

/* One unit of the last digit that "%.6g" shows of v, at least 1e-3 of |v|
 * so that stepping 3120 N moves by 10 N, not 1 N.  The step is kept while
 * the same row is stepped, so 0.59 mm goes to 0.60 and 0.61 mm. */
static double
step_of(double v)
{
	char buf[64], *e, *dot;
	int decimals = 0, exp10 = 0;
	double digit, floor3;

	if (v == 0)
		return 1;
	snprintf(buf, sizeof buf, "%.6g", v);
	if ((e = strpbrk(buf, "eE")) != NULL) {
		exp10 = atoi(e + 1);
		*e = '\0';
	}
	if ((dot = strchr(buf, '.')) != NULL)
		decimals = (int)strlen(dot + 1);
	digit = pow(10, exp10 - decimals);
	floor3 = pow(10, floor(log10(fabs(v))) - 2);
	return digit > floor3 ? digit : floor3;
}

int
editor_step(struct tui *t, int dir)
{
	const struct mrlg_key *k = editor_key(t);
	const void *slot = (const char *)&t->c + k->offset;
	char text[TUI_LINE_MAX];
	double v, step;

	switch (k->kind) {
	case MRLG_KEY_INT:
		snprintf(text, sizeof text, "%d", *(const int *)slot + dir);
		break;
	case MRLG_KEY_REAL:
		v = *(const double *)slot;
		if (k->shown[0] != '\0' && mrlg_units_from_si(v, k->unit, k->shown, &v, NULL) != 0)
			v = *(const double *)slot;
		if (t->ed.step_row != t->ed.cur) {
			t->ed.step_row = t->ed.cur;
			t->ed.step = step_of(v);
		}
		step = t->ed.step;
		/* Round to the step so that repeated steps stay on the grid. */
		v = (round(v / step) + dir) * step;
		snprintf(text, sizeof text, "%.10g%s%s", v, k->shown[0] ? " " : "", k->shown);
		break;
	default:
		tui_message(t, 1, "%s.%s: +/- step numbers; press Enter to type a %s", k->section,
		    k->name, k->kind == MRLG_KEY_LIST ? "list" : "text");
		return TUI_REDRAW;
	}
	if (apply(t, text) != 0)
		return TUI_REDRAW;
	return TUI_REDRAW | TUI_RECOMPUTE;
}

/* A range bound in the shown unit, "inf" for none. */
static void
bound(const struct mrlg_key *k, double si, char *buf, size_t size)
{
	double v = si;

	if (si >= DBL_MAX) {
		snprintf(buf, size, "inf");
		return;
	}
	if (k->shown[0] != '\0' && mrlg_units_from_si(si, k->unit, k->shown, &v, NULL) != 0)
		v = si;
	snprintf(buf, size, "%.6g", v);
}

/* Write s at (y, x) in at most w columns. */
static void
put(int y, int x, int w, const char *s)
{
	if (w > 0)
		mvaddnstr(y, x, s, w);
}

/* The help of the selected key, on the last two rows of the pane. */
static void
draw_help(const struct tui *t, int y, int x, int w)
{
	const struct mrlg_key *k = editor_key(t);
	char line[TUI_LINE_MAX], lo[32], hi[32];

	const char *p;
	int row, len;

	snprintf(line, sizeof line, "%s.%s: %s", k->section, k->name, k->help);
	attrset(term_attr(TERM_HEADING));
	/* Two rows of help, broken at a space. */
	for (p = line, row = 0; row < 2; row++) {
		mvhline(y + row, x, ' ', w);
		len = (int)strlen(p);
		if (len > w) {
			len = w;
			while (len > w / 2 && p[len] != ' ')
				len--;
			if (p[len] != ' ')
				len = w;
		}
		mvaddnstr(y + row, x, p, len);
		p += len;
		while (*p == ' ')
			p++;
	}
	attrset(term_attr(TERM_NORMAL));
	y++;
	mvhline(y + 1, x, ' ', w);
	if (k->kind == MRLG_KEY_REAL || k->kind == MRLG_KEY_INT || k->kind == MRLG_KEY_LIST) {
		bound(k, k->min, lo, sizeof lo);
		bound(k, k->max, hi, sizeof hi);
		snprintf(line, sizeof line, "range %s%s, %s]%s%s%s", k->min_open ? "(" : "[", lo, hi,
		    k->shown[0] ? " " : "", k->shown, t->c.line[t->ed.rows[t->ed.cur]] < 0 ?
		    "  * edited" : "");
		put(y + 1, x, w, line);
	}
}

void
editor_draw(struct tui *t, int y, int x, int h, int w)
{
	const struct mrlg_key *keys;
	struct tui_editor *ed = &t->ed;
	char value[TUI_LINE_MAX], line[TUI_LINE_MAX + 64];
	int list_h = h - 3, r, row, namew = 12, sel, cx = -1;
	size_t n;

	keys = mrlg_case_keys(&n);
	if (list_h < 1)
		return;
	ed->height = list_h;
	if (ed->cur < ed->top + 1)
		ed->top = ed->cur > 0 && ed->rows[ed->cur - 1] < 0 ? ed->cur - 1 : ed->cur;
	if (ed->cur >= ed->top + list_h)
		ed->top = ed->cur - list_h + 1;
	for (row = 0; row < list_h; row++) {
		r = ed->top + row;
		attrset(term_attr(TERM_NORMAL));
		mvhline(y + row, x, ' ', w);
		if (r >= ed->nrows)
			continue;
		if (ed->rows[r] < 0) {
			attrset(term_attr(TERM_HEADING));
			snprintf(line, sizeof line, "[%s]", keys[-1 - ed->rows[r]].section);
			put(y + row, x, w, line);
			continue;
		}
		sel = r == ed->cur;
		if (sel && t->mode == TUI_MODE_EDIT) {
			/* The field, scrolled so that the cursor shows. */
			int fw = w - namew - 1, start = 0;

			snprintf(line, sizeof line, " %-*.*s", namew - 1, namew - 1, keys[ed->rows[r]].name);
			attrset(term_attr(TERM_SELECT));
			put(y + row, x, namew, line);
			attrset(A_UNDERLINE);
			mvhline(y + row, x + namew, ' ', fw + 1);
			if ((int)t->field.pos >= fw)
				start = (int)t->field.pos - fw + 1;
			while (start > 0 && (t->field.buf[start] & 0xc0) == 0x80)
				start--;
			put(y + row, x + namew + 1, fw, t->field.buf + start);
			cx = x + namew + 1 + (int)t->field.pos - start;
			if (cx > x + w - 1)
				cx = x + w - 1;
			continue;
		}
		tui_format_value(&t->c, &keys[ed->rows[r]], value, sizeof value);
		snprintf(line, sizeof line, "%c%-*.*s %s", t->c.line[ed->rows[r]] < 0 ? '*' : ' ',
		    namew - 1, namew - 1, keys[ed->rows[r]].name, value);
		attrset(sel ? (t->focus == TUI_PANE_EDITOR ? term_attr(TERM_SELECT) : A_BOLD |
		    A_UNDERLINE) : term_attr(TERM_NORMAL));
		if (sel)
			mvhline(y + row, x, ' ', w);
		put(y + row, x, w, line);
	}
	attrset(term_attr(TERM_NORMAL));
	draw_help(t, y + list_h, x, w);
	if (cx >= 0) {
		t->cursor_y = y + (ed->cur - ed->top);
		t->cursor_x = cx;
	}
}
