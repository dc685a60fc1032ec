/* view-table2.c - Table 2 as text: the case's valve, its geometry and its
 * indicators at Q_max with each limit met or not, then the design the
 * Figure 8 sweep chooses.  Numbers are printed as mrlg-report --table 2
 * prints them. */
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

static void
build(const struct tui *t, const struct workbench_run *run, struct table *tb)
{
	const struct mrlg_design *d = &run->f.valve;
	const struct mrlg_case *c = &t->c;
	const struct mrlg_design *s = &run->f.selected;

	add(tb, TERM_HEADING, "Table 2: the valve at Q_max %.4g m3/s", d->Q);
	if (!d->feasible) {
		add(tb, TERM_ERROR, "no geometry: %s", d->why);
		return;
	}
	add(tb, TERM_NORMAL, "%-21s %7.4g mm", "Stage length, l/n", d->geo.stage_l * 1e3);
	add(tb, TERM_NORMAL, "%-21s %7d", "Stage number, n", d->geo.stages);
	add(tb, TERM_NORMAL, "%-21s %7d", "Wrap number", d->geo.wraps);
	add(tb, TERM_NORMAL, "%-21s %7.4g mm", "Gap height, h", d->geo.h * 1e3);
	add(tb, TERM_NORMAL, "%-21s %7.4g mm", "Bobbin core radius, ta", d->geo.ta * 1e3);
	add(tb, TERM_NORMAL, "%-21s %7.4g mm", "Flange height, tb", d->geo.tb * 1e3);
	add(tb, TERM_NORMAL, "%-21s %7.4g mm", "Mean diameter, d", d->geo.d * 1e3);
	add(tb, TERM_NORMAL, "%-21s %7.4g mm", "Valve diameter, D", d->geo.D * 1e3);
	add(tb, TERM_NORMAL, "%-21s %7d", "Turns per stage, N", d->geo.turns);
	add(tb, TERM_NORMAL, "%-21s %7.3g", "Dimensionless l, alpha", d->geo.alpha);
	add(tb, d->Bs_ok ? TERM_OK : TERM_ERROR, "%-21s %7.3g T   %s <%.3g", "Steel flux, Bs",
	    d->mag.Bs, d->Bs_ok ? "ok" : "NOT MET", c->Bs_max);
	add(tb, d->current == MRLG_CURRENT_RATED ? TERM_OK : d->current ==
	    MRLG_CURRENT_SHORT_TIME ? TERM_WARN : TERM_ERROR, "%-21s %7.3g A   %s", "Current, I",
	    d->mag.current, d->current == MRLG_CURRENT_RATED ? "ok" :
	    d->current == MRLG_CURRENT_SHORT_TIME ? "short-time" : "NOT MET");
	add(tb, TERM_NORMAL, "%-21s %7.3g W", "Power, P", d->mag.power);
	add(tb, TERM_NORMAL, "%-21s %7.3g V", "Voltage, in series", d->mag.v_series);
	add(tb, TERM_NORMAL, "%-21s %7.3g V", "Voltage, in parallel", d->mag.v_parallel);
	add(tb, TERM_NORMAL, "%-21s %7.3g MPa", "dPmax at tau_y,max", d->dp_max * 1e-6);
	add(tb, TERM_NORMAL, "%-21s %7.3g", "Control ratio, lambda", d->control_ratio);
	add(tb, d->Re_ok ? TERM_OK : TERM_ERROR, "%-21s %7.3g     %s <%.4g", "Reynolds, Re",
	    d->reynolds, d->Re_ok ? "ok" : "NOT MET", c->Re_max);
	add(tb, TERM_NORMAL, "%-21s %7.3g ms", "Time constant, tau", d->mag.tau * 1e3);
	add(tb, TERM_NORMAL, "%s", "");
	if (run->have_sel) {
		add(tb, TERM_HEADING, "Sweep's choice: n=%d, %d wraps, h %.4g mm", run->f.sel_stages,
		    run->f.sel_wraps, run->f.sel_h * 1e3);
		add(tb, TERM_NORMAL, "  dPmax %.3g MPa (target %.3g), lambda %.3g, I %.3g A",
		    s->dp_max * 1e-6, run->f.dP_target * 1e-6, s->control_ratio, s->mag.current);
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
	if (run == NULL || !run->have_valve)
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
