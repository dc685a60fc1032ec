/* views.c - the view pane: its tab bar, the canvas the plots are drawn on,
 * and the copy of that canvas to the screen. */
#include <config.h>

#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "term.h"
#include "textplot.h"
#include "views.h"

static struct canvas *canvas;

const char *
views_title(enum tui_view v)
{
	static const char *titles[TUI_VIEW_COUNT] = {
		[TUI_VIEW_IMPACT] = "Impact", [TUI_VIEW_FIG8] = "Fig 8",
		[TUI_VIEW_FIG9] = "Fig 9", [TUI_VIEW_TABLE2] = "Table 2",
		[TUI_VIEW_REQS] = "Reqs", [TUI_VIEW_ENVELOPE] = "Envelope",
	};

	return v < TUI_VIEW_COUNT ? titles[v] : "";
}

struct canvas *
views_canvas(const struct tui *t, int w, int h)
{
	enum canvas_mode mode = t->ascii ? CANVAS_ASCII : CANVAS_BRAILLE;

	if (canvas == NULL) {
		if ((canvas = canvas_new(w, h, mode, NULL)) == NULL)
			return NULL;
	} else if (canvas_width(canvas) != w || canvas_height(canvas) != h) {
		if (canvas_resize(canvas, w, h, NULL) != 0)
			return NULL;
	}
	if (canvas_mode(canvas) != mode)
		canvas_set_mode(canvas, mode);
	canvas_clear(canvas);
	return canvas;
}

void
views_free(void)
{
	canvas_free(canvas);
	canvas = NULL;
}

static attr_t
style_attr(int style)
{
	switch (style) {
	case CANVAS_STYLE_NORMAL:
	case CANVAS_STYLE_AXIS:
	case CANVAS_STYLE_LABEL:
		return term_attr(TERM_NORMAL);
	case CANVAS_STYLE_TITLE:
		return A_BOLD;
	case CANVAS_STYLE_FAINT:
		return term_attr(TERM_FAINT);
	case CANVAS_STYLE_LIMIT:
		return term_attr(TERM_ERROR) & ~A_BOLD;
	case CANVAS_STYLE_MARK:
		return A_BOLD | A_REVERSE;
	}
	return term_attr(TERM_SERIES + (style - CANVAS_STYLE_SERIES) % 6);
}

void
views_blit(const struct canvas *cv, int y, int x)
{
	const struct canvas_cell *cell;
	int w = canvas_width(cv), h = canvas_height(cv), r, col, style = -1;

	for (r = 0; r < h; r++) {
		move(y + r, x);
		for (col = 0; col < w; col++) {
			cell = canvas_cell(cv, col, r);
			if (cell->style != style) {
				style = cell->style;
				attrset(style_attr(style));
			}
			addstr(cell->glyph);
		}
	}
	attrset(A_NORMAL);
}

void
views_text(struct canvas *cv, const struct canvas_rect *r, int y, const char *s, int style)
{
	canvas_text(cv, r, r->x, r->y + y, s, style);
}

/* The tab bar: each view with its number key. */
static void
draw_tabs(const struct tui *t, int y, int x, int w)
{
	char tab[64];
	int v, col = x;

	attrset(term_attr(TERM_NORMAL));
	mvhline(y, x, ' ', w);
	for (v = 0; v < TUI_VIEW_COUNT; v++) {
		snprintf(tab, sizeof tab, " %d %s ", v + 1, views_title((enum tui_view)v));
		if ((int)strlen(tab) > x + w - col)
			break;
		attrset(v == (int)t->view ? (t->focus == TUI_PANE_VIEW ? term_attr(TERM_SELECT) :
		    A_REVERSE) : term_attr(TERM_NORMAL));
		mvaddstr(y, col, tab);
		col += (int)strlen(tab) + 1;
	}
	attrset(A_NORMAL);
}

void
views_draw(struct tui *t, int y, int x, int h, int w)
{
	struct canvas *cv;
	struct canvas_rect r;

	draw_tabs(t, y, x, w);
	y++;
	h--;
	if (h < 1 || w < 1)
		return;
	if (t->view == TUI_VIEW_TABLE2) {
		view_table2_draw(t, y, x, h, w);
		return;
	}
	if (t->view == TUI_VIEW_REQS) {
		view_reqs_draw(t, y, x, h, w);
		return;
	}
	if ((cv = views_canvas(t, w, h)) == NULL) {
		mvaddstr(y, x, "out of memory");
		return;
	}
	r = (struct canvas_rect){ 0, 0, w, h };
	switch (t->view) {
	case TUI_VIEW_IMPACT:
		view_impact_draw(t, cv, &r);
		break;
	case TUI_VIEW_FIG8:
		view_fig8_draw(t, cv, &r);
		break;
	case TUI_VIEW_FIG9:
		view_fig9_draw(t, cv, &r);
		break;
	case TUI_VIEW_ENVELOPE:
		view_envelope_draw(t, cv, &r);
		break;
	default:
		break;
	}
	views_blit(cv, y, x);
}

int
views_key(struct tui *t, int key)
{
	switch (key) {
	case KEY_LEFT:
	case 'h':
		t->view = (enum tui_view)((t->view + TUI_VIEW_COUNT - 1) % TUI_VIEW_COUNT);
		return TUI_REDRAW;
	case KEY_RIGHT:
	case 'l':
		t->view = (enum tui_view)((t->view + 1) % TUI_VIEW_COUNT);
		return TUI_REDRAW;
	case KEY_UP:
	case 'k':
		if (t->view == TUI_VIEW_FIG8)
			t->fig8_ind = (t->fig8_ind + VIEWS_FIG8_COUNT - 1) % VIEWS_FIG8_COUNT;
		else if (t->view == TUI_VIEW_IMPACT)
			t->impact_group = (t->impact_group + views_impact_groups(t) - 1) %
			    views_impact_groups(t);
		else if (t->view == TUI_VIEW_TABLE2 && t->table_top > 0)
			t->table_top--;
		else if (t->view == TUI_VIEW_REQS && t->req_top > 0)
			t->req_top--;
		else if (t->view == TUI_VIEW_ENVELOPE)
			t->env_map = (t->env_map + view_envelope_maps() - 1) % view_envelope_maps();
		return TUI_REDRAW;
	case KEY_DOWN:
	case 'j':
		if (t->view == TUI_VIEW_FIG8)
			t->fig8_ind = (t->fig8_ind + 1) % VIEWS_FIG8_COUNT;
		else if (t->view == TUI_VIEW_IMPACT)
			t->impact_group = (t->impact_group + 1) % views_impact_groups(t);
		else if (t->view == TUI_VIEW_TABLE2)
			t->table_top++;
		else if (t->view == TUI_VIEW_REQS)
			t->req_top++;
		else if (t->view == TUI_VIEW_ENVELOPE)
			t->env_map = (t->env_map + 1) % view_envelope_maps();
		return TUI_REDRAW;
	}
	return 0;
}
