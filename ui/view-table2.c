/* view-table2.c - Table 2 as text: the case's valve, its geometry and its
 * indicators at Q_max with each limit met or not, then the design the
 * Figure 8 sweep chooses.  The rows, values, units and verdicts are those of
 * mrlg-report --table 2, from the engine's quantity table (quantity.h). */
#include <config.h>

#include <curses.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "term.h"
#include "views.h"

#define ROWS_MAX 40

struct row {
	char text[160];
	enum term_role role;
};

struct table {
	struct row r[ROWS_MAX];
	int n;
};

static void __attribute__((format(printf, 3, 4)))
add(struct table *tb, enum term_role role, const char *fmt, ...)
{
	va_list ap;

	if (tb->n == ROWS_MAX)
		return;
	va_start(ap, fmt);
	vsnprintf(tb->r[tb->n].text, sizeof tb->r[0].text, fmt, ap);
	va_end(ap);
	tb->r[tb->n++].role = role;
}

/* A shown unit as text: "1" is "-", "ohm" is "Ω" where the terminal has it. */
static const char *
unit_text(const struct tui *t, const struct mrlg_qty *q)
{
	if (strcmp(q->shown, "ohm") == 0 && !t->ascii)
		return "Ω";
	return mrlg_qty_unit_text(q);
}

/* Table 2 of the engine's design quantities: the rows of mrlg-report
 * --table 2, in its order, with its values, units and verdicts; the names
 * are the quantities' short column names, to fit the pane. */
static void
build(const struct tui *t, const struct workbench_run *run, struct table *tb)
{
	const struct mrlg_design *d = &run->f.valve;
	const struct mrlg_design *s = &run->f.selected;
	const struct mrlg_qty *q, *all;
	struct mrlg_limits lim;
	enum mrlg_verdict v;
	char value[32];
	size_t i, n;
	int wname = 0, judged;

	add(tb, TERM_HEADING, "Table 2: the valve at Q_max %.4g m3/s", d->Q);
	if (!d->feasible) {
		add(tb, TERM_ERROR, "no geometry: %s", d->why);
		return;
	}
	all = mrlg_qty_design(&n);
	mrlg_flow_limits(&run->f, &lim);
	for (i = 0; i < n; i++)
		if ((all[i].flags & MRLG_QTY_TABLE2) && (int)strlen(all[i].column) > wname)
			wname = (int)strlen(all[i].column);
	for (i = 0; i < n; i++) {
		q = &all[i];
		if (!(q->flags & MRLG_QTY_TABLE2))
			continue;
		mrlg_qty_format(q, mrlg_qty_si(q, d), value, sizeof value);
		v = mrlg_qty_judge(q, d, &lim);
		judged = q->limit != MRLG_LIMIT_NONE;
		add(tb, !judged ? TERM_NORMAL : v == MRLG_MET ? TERM_OK :
		    v == MRLG_CONDITIONAL ? TERM_WARN : TERM_ERROR, "%-*s %7s %-3s %s",
		    wname, q->column, value, unit_text(t, q), judged ? mrlg_verdict_name(v) : "");
	}
	add(tb, TERM_NORMAL, "%s", "");
	if ((run->f.done & MRLG_FLOW_SELECTED)) {
		add(tb, TERM_HEADING, "Sweep's choice: n=%d, %d wraps, h %.4g mm", run->f.sel_stages,
		    run->f.sel_wraps, mrlg_show(MRLG_SHOW_LENGTH, run->f.sel_h));
		add(tb, TERM_NORMAL, "  dPmax %.3g MPa (target %.3g), lambda %.3g, I %.3g A",
		    mrlg_show(MRLG_SHOW_PRESSURE, s->dp_max),
		    mrlg_show(MRLG_SHOW_PRESSURE, run->f.dP_target), s->control_ratio,
		    s->mag.current);
	} else {
		add(tb, TERM_ERROR, "No design chosen: %s", run->cause);
	}
}

void
view_table2_draw(struct tui *t, int y, int x, int h, int w)
{
	const struct workbench_run *run = workbench_cur(&t->wb);
	static struct table tb;
	int i, row;

	tb.n = 0;
	if (run == NULL || !(run->f.done & MRLG_FLOW_VALVE))
		add(&tb, TERM_ERROR, "Table 2: %s", run ? run->cause : "not computed");
	else
		build(t, run, &tb);
	if (t->table_top > tb.n - h)
		t->table_top = tb.n - h > 0 ? tb.n - h : 0;
	for (row = 0; row < h; row++) {
		attrset(A_NORMAL);
		mvhline(y + row, x, ' ', w);
		i = t->table_top + row;
		if (i >= tb.n)
			continue;
		attrset(term_attr(tb.r[i].role));
		mvaddnstr(y + row, x, tb.r[i].text, w);
	}
	attrset(A_NORMAL);
}
