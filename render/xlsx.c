/* xlsx.c - the review and sweeps as Excel workbooks, via libxlsxwriter.
 *
 * Every sheet has one header row (frozen) whose cells give the quantity and
 * its unit, "Bs (T)"; numbers are numbers with a format, never text.  Derived
 * columns (the control ratio of the Figure 8 grid, the length of a stage) are
 * formulas written with their cached value, so a reader that does not
 * calculate still sees the number. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <xlsxwriter.h>

#include "error.h"
#include "report-cert.h"
#include "figures.h"
#include "tables.h"
#include "xlsx.h"
#include "xlsx-book.h"
#include "xlsx-envelope.h"

#define MAX_Q 256

static void
sheet_summary(struct book *b, const struct report_run *r)
{
	static const char *cols[] = { "key", "quantity", "value (SI)", "unit" };
	static const double widths[] = { 24, 44, 16, 8 };
	struct mrlg_quantity q[MAX_Q];
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Summary");
	size_t n = mrlg_flow_quantities(&r->f, q, MAX_Q), i;
	char unit[32];

	book_header(b, ws, cols, widths, 4);
	for (i = 0; i < n && i < MAX_Q; i++) {
		book_unit_text(q[i].unit, unit, sizeof unit);
		worksheet_write_string(ws, (lxw_row_t)(i + 1), 0, q[i].key, NULL);
		worksheet_write_string(ws, (lxw_row_t)(i + 1), 1, q[i].label, NULL);
		book_number(ws, (lxw_row_t)(i + 1), 2, q[i].value, book_si_format(b, q[i].value));
		worksheet_write_string(ws, (lxw_row_t)(i + 1), 3, unit, NULL);
	}
}

static void
sheet_table1(struct book *b, const struct report_run *r)
{
	static const char *cols[] = { "key", "parameter", "symbol", "value (SI)", "SI unit",
		"value as used", "unit as used", "source" };
	static const double widths[] = { 22, 50, 10, 14, 9, 18, 10, 10 };
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Table 1");
	const struct mrlg_key *keys, *k;
	size_t n, i;
	char key[80], sym[64], value[512], unit[64], source[160], si_unit[32];
	const char *from;
	const void *slot;
	double si;
	lxw_row_t row;

	keys = mrlg_case_keys(&n);
	book_header(b, ws, cols, widths, 8);
	for (i = 0; i < n; i++) {
		k = &keys[i];
		row = (lxw_row_t)(i + 1);
		slot = (const char *)&r->c + k->offset;
		snprintf(key, sizeof key, "%s.%s", k->section, k->name);
		markup_plain(k->symbol, sym, sizeof sym);
		table1_value(&r->f, k, value, sizeof value, unit, sizeof unit);
		table1_source(&r->f, i, source, sizeof source);
		book_unit_text(k->unit, si_unit, sizeof si_unit);
		worksheet_write_string(ws, row, 0, key, NULL);
		worksheet_write_string(ws, row, 1, k->help, NULL);
		worksheet_write_string(ws, row, 2, sym, NULL);
		switch (k->kind) {
		case MRLG_KEY_REAL:
			/* The value used, also where the case left it to the flow. */
			if (!mrlg_flow_input_used(&r->f, k, &si, &from))
				si = *(const double *)slot;
			book_number(ws, row, 3, si, book_si_format(b, si));
			worksheet_write_string(ws, row, 4, si_unit, NULL);
			break;
		case MRLG_KEY_INT:
			worksheet_write_number(ws, row, 3, *(const int *)slot, b->integer);
			worksheet_write_string(ws, row, 4, si_unit, NULL);
			break;
		default:
			if (k->kind == MRLG_KEY_LIST)
				worksheet_write_string(ws, row, 4, si_unit, NULL);
			break;
		}
		worksheet_write_string(ws, row, 5, value, NULL);
		worksheet_write_string(ws, row, 6, unit, NULL);
		worksheet_write_string(ws, row, 7, source, NULL);
	}
}

static void
sheet_table2(struct book *b, const struct report_run *r)
{
	static const char *cols[] = { "parameter", "symbol", "value", "unit", "limit", "status",
		"summary key" };
	static const double widths[] = { 40, 8, 12, 7, 30, 16, 22 };
	struct table2_row rows[TABLE2_MAX];
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Table 2");
	size_t n = table2_rows(&r->f, rows), i, i_n = 0, nkeys;
	size_t row_l = (size_t)(mrlg_case_key_find("valve.l") - mrlg_case_keys(&nkeys));
	char label[160], sym[32], unit[16], formula[64];
	lxw_row_t row;

	book_header(b, ws, cols, widths, 7);
	for (i = 0; i < n; i++) {
		if (strcmp(rows[i].key, "valve.stages") == 0)
			i_n = i;
	}
	for (i = 0; i < n; i++) {
		row = (lxw_row_t)(i + 1);
		markup_plain(rows[i].q->title, label, sizeof label);
		markup_plain(rows[i].q->symbol, sym, sizeof sym);
		unit_plain(rows[i].q->shown, unit, sizeof unit);
		worksheet_write_string(ws, row, 0, label, NULL);
		worksheet_write_string(ws, row, 1, sym, NULL);
		if (strcmp(rows[i].key, "valve.stage_length") == 0) {
			/* l/n: the total length of Table 1 (m) over n, with its cached value. */
			snprintf(formula, sizeof formula, "='Table 1'!D%zu*%g/C%zu",
			    row_l + 2, rows[i].q->scale, i_n + 2);
			worksheet_write_formula_num(ws, row, 2, formula, b->num, rows[i].value);
		} else {
			book_number(ws, row, 2, rows[i].value,
			    rows[i].q->flags & MRLG_QTY_INT ? b->integer : b->num);
		}
		worksheet_write_string(ws, row, 3, unit, NULL);
		if (rows[i].limit[0]) {
			worksheet_write_string(ws, row, 4, rows[i].limit, NULL);
			worksheet_write_string(ws, row, 5, table2_status(&rows[i]),
			    rows[i].verdict == MRLG_NOT_MET ? b->bad : NULL);
		}
		worksheet_write_string(ws, row, 6, rows[i].key, NULL);
	}
}

/* The Figure 8 sheet: the grid of every design of the sweep, the limit
 * lines of the charts beside it, and one native chart per indicator. */
#define LIMIT_ROWS 24

/* Where the grid's columns are. */
struct fig8_cols {
	lxw_col_t col[MRLG_GRID_COLUMNS];	/* each grid indicator's value */
	lxw_col_t c_dp, c_dp0;			/* the two pressure drops, for λ */
	lxw_col_t c;				/* admissible; chosen, why infeasible after it */
};

/* One point of a limit line of a chart: two rows a line, written beside the
 * grid from its column c + 4 (label, wraps, value). */
struct limit_row {
	size_t panel;		/* the Figure 8 panel the line is drawn in */
	char label[80];		/* "(c) rating 2.5 A" */
	double y, x;		/* shown value, wraps */
};

/* The header of the grid: gap, stages, wraps, feasible, then the engine's
 * grid indicators, each limit's verdict after its value, then admissible,
 * chosen, why a design has no geometry, and the limit lines' heading. */
static void
fig8_header(struct book *b, lxw_worksheet *ws, struct fig8_cols *fc)
{
	static const char *const keys[] = { "gap", "stages", "wraps" };
	const struct mrlg_qty *t, *q;
	char head[64];
	lxw_col_t c = 0;
	size_t k, n;

	t = mrlg_qty_design(&n);
	for (k = 0; k < sizeof keys / sizeof keys[0]; k++) {
		mrlg_qty_heading(mrlg_qty_find(t, n, keys[k]), head, sizeof head);
		worksheet_write_string(ws, 0, c++, head, b->head);
	}
	worksheet_write_string(ws, 0, c++, "feasible", b->head);
	worksheet_set_column(ws, 0, c - 1, 9, NULL);
	for (k = 0; k < MRLG_GRID_COLUMNS; k++) {
		q = mrlg_qty_grid(k);
		fc->col[k] = c;
		if (strcmp(q->key, "dp_max") == 0)
			fc->c_dp = c;
		else if (strcmp(q->key, "dp0") == 0)
			fc->c_dp0 = c;
		mrlg_qty_heading(q, head, sizeof head);
		worksheet_write_string(ws, 0, c, head, b->head);
		worksheet_set_column(ws, c, c, 11, NULL);
		c++;
		if (q->limit != MRLG_LIMIT_NONE && q->limit != MRLG_LIMIT_DP) {
			snprintf(head, sizeof head, "%s verdict", q->column);
			worksheet_write_string(ws, 0, c, head, b->head);
			worksheet_set_column(ws, c, c, 13, NULL);
			c++;
		}
	}
	fc->c = c;
	worksheet_write_string(ws, 0, c, "admissible", b->head);
	worksheet_write_string(ws, 0, c + 1, "chosen", b->head);
	worksheet_write_string(ws, 0, c + 2, "why infeasible", b->head);
	worksheet_write_string(ws, 0, c + 4, "limit line of the charts", b->head);
	worksheet_write_string(ws, 0, c + 5, "wraps", b->head);
	worksheet_write_string(ws, 0, c + 6, "value", b->head);
	worksheet_set_column(ws, c + 4, c + 4, 28, NULL);
	worksheet_set_column(ws, c, c + 1, 10, NULL);
	worksheet_set_column(ws, c + 2, c + 2, 40, NULL);
	worksheet_freeze_panes(ws, 1, 0);
}

/* The limit lines of the Figure 8 panels (the engine's, quantity.h) as two
 * points each, across the sweep's wraps, into lrow; returns how many rows. */
static size_t
fig8_limit_rows(const struct mrlg_sweep *s, const struct mrlg_limits *lim,
    struct limit_row *lrow)
{
	struct mrlg_limit_line lines[2];
	const struct mrlg_qty *q;
	size_t j, k, nl, nlim = 0;

	for (k = 0; k < MRLG_FIG8_PANELS; k++) {
		q = mrlg_qty_fig8(k, NULL);
		nl = mrlg_qty_limit_lines(q, lim, lines);
		for (j = 0; j < nl && nlim + 2 <= LIMIT_ROWS; j++, nlim += 2) {
			lrow[nlim] = lrow[nlim + 1] = (struct limit_row){ k, "",
			    mrlg_qty_shown(q, lines[j].si), s->wraps_min };
			lrow[nlim + 1].x = s->wraps_max;
			snprintf(lrow[nlim].label, sizeof lrow[nlim].label, "(%c) %s", 'a' + (int)k,
			    lines[j].label);
			snprintf(lrow[nlim + 1].label, sizeof lrow[nlim + 1].label, "%s",
			    lrow[nlim].label);
		}
	}
	return nlim;
}

/* The indicators of feasible design d on grid row row, each judged limit's
 * verdict after it; λ = ΔPmax / ΔP0 (Eq. 7) as a formula over the two
 * pressure-drop cells, with its cached value. */
static void
fig8_indicators(struct book *b, lxw_worksheet *ws, lxw_row_t row, const struct mrlg_design *d,
    const struct fig8_cols *fc, const struct mrlg_limits *lim)
{
	const struct mrlg_qty *q;
	enum mrlg_verdict v;
	char formula[64];
	size_t k;

	for (k = 0; k < MRLG_GRID_COLUMNS; k++) {
		q = mrlg_qty_grid(k);
		if (strcmp(q->key, "control_ratio") == 0) {
			snprintf(formula, sizeof formula, "=%c%u/%c%u", 'A' + fc->c_dp,
			    (unsigned)row + 1, 'A' + fc->c_dp0, (unsigned)row + 1);
			worksheet_write_formula_num(ws, row, fc->col[k], formula, b->num,
			    mrlg_qty_shown(q, mrlg_qty_indicator(q, d)));
		} else {
			book_number(ws, row, fc->col[k], mrlg_qty_shown(q, mrlg_qty_indicator(q, d)),
			    b->num);
		}
		if (q->limit != MRLG_LIMIT_NONE && q->limit != MRLG_LIMIT_DP) {
			v = mrlg_qty_judge(q, d, lim);
			worksheet_write_string(ws, row, fc->col[k] + 1, mrlg_verdict_name(v),
			    v == MRLG_NOT_MET ? b->bad : NULL);
		}
	}
}

/* The grid's rows, one per design of the sweep, and the limit rows beside
 * the first of them. */
static void
fig8_rows(struct book *b, lxw_worksheet *ws, const struct report_run *r,
    const struct fig8_cols *fc, const struct limit_row *lrow, size_t nlim,
    const struct mrlg_limits *lim)
{
	const struct mrlg_sweep *s = &r->f.sweep;
	const struct mrlg_qty *t, *gap;
	const struct mrlg_design *d;
	lxw_col_t c = fc->c;
	lxw_row_t row;
	size_t i, n;

	t = mrlg_qty_design(&n);
	gap = mrlg_qty_find(t, n, "gap");
	for (i = 0; i < s->n; i++) {
		d = &s->rows[i];
		row = (lxw_row_t)(i + 1);
		book_number(ws, row, 0, mrlg_qty_shown(gap, d->geo.h), b->num3);
		worksheet_write_number(ws, row, 1, d->geo.stages, b->integer);
		worksheet_write_number(ws, row, 2, d->geo.wraps, b->integer);
		worksheet_write_boolean(ws, row, 3, d->feasible, NULL);
		worksheet_write_boolean(ws, row, c, d->admissible, NULL);
		worksheet_write_boolean(ws, row, c + 1, d->geo.stages == r->f.sel_stages &&
		    d->geo.wraps == r->f.sel_wraps, NULL);
		if (i < nlim) {
			worksheet_write_string(ws, row, c + 4, lrow[i].label, NULL);
			worksheet_write_number(ws, row, c + 5, lrow[i].x, b->integer);
			worksheet_write_number(ws, row, c + 6, lrow[i].y, b->num);
		}
		if (d->feasible)
			fig8_indicators(b, ws, row, d, fc, lim);
		else
			worksheet_write_string(ws, row, c + 2, d->why, NULL);
	}
	worksheet_autofilter(ws, 0, 0, (lxw_row_t)s->n, c + 2);
}

/* The native scatter chart of Figure 8's panel k: one series per (gap,
 * stages), wraps along x, the panel's limit lines dashed red, the axis cut
 * where the PDF's figure cuts it. */
static void
fig8_chart(struct book *b, lxw_worksheet *ws, const struct report_run *r, size_t k,
    const struct fig8_cols *fc, const struct limit_row *lrow, size_t nlim,
    const struct mrlg_limits *lim)
{
	const struct mrlg_sweep *s = &r->f.sweep;
	const struct mrlg_qty *t, *q, *gap;
	const char *words;
	lxw_chart_options copt = { .x_scale = 1.0, .y_scale = 1.0 };
	lxw_chart_series *se;
	lxw_chart *ch;
	lxw_col_t vc = 0, c = fc->c;
	lxw_row_t first;
	char name[64], title[96], head[64];
	size_t j, n;
	double top;
	int gi, st, nw = s->wraps_max - s->wraps_min + 1;

	t = mrlg_qty_design(&n);
	gap = mrlg_qty_find(t, n, "gap");
	q = mrlg_qty_fig8(k, &words);
	for (j = 0; j < MRLG_GRID_COLUMNS; j++)
		if (mrlg_qty_grid(j) == q)
			vc = fc->col[j];
	ch = workbook_add_chart(b->wb, LXW_CHART_SCATTER_STRAIGHT_WITH_MARKERS);
	for (gi = 0; gi < s->n_gaps; gi++) {
		for (st = s->stages_min; st <= s->stages_max; st++) {
			first = (lxw_row_t)(((size_t)gi * (size_t)(s->stages_max -
			    s->stages_min + 1) + (size_t)(st - s->stages_min)) * (size_t)nw + 1);
			se = chart_add_series(ch, NULL, NULL);
			chart_series_set_categories(se, "Figure 8", first, 2,
			    first + (lxw_row_t)nw - 1, 2);
			chart_series_set_values(se, "Figure 8", first, vc,
			    first + (lxw_row_t)nw - 1, vc);
			snprintf(name, sizeof name, "n = %d, h = %.3g mm", st,
			    mrlg_qty_shown(gap, r->c.gaps.v[gi]));
			chart_series_set_name(se, name);
		}
	}
	for (j = 0; j < nlim; j += 2) {
		if (lrow[j].panel != k)
			continue;
		se = chart_add_series(ch, NULL, NULL);
		chart_series_set_categories(se, "Figure 8", (lxw_row_t)(j + 1), c + 5,
		    (lxw_row_t)(j + 2), c + 5);
		chart_series_set_values(se, "Figure 8", (lxw_row_t)(j + 1), c + 6,
		    (lxw_row_t)(j + 2), c + 6);
		chart_series_set_name(se, lrow[j].label + 4);
		chart_series_set_line(se, &(lxw_chart_line){ .color = LXW_COLOR_RED,
		    .dash_type = LXW_CHART_LINE_DASH_DASH, .width = 1.25 });
		chart_series_set_marker_type(se, LXW_CHART_MARKER_NONE);
	}
	top = mrlg_qty_axis_max(q, lim);
	if (isfinite(top)) {
		chart_axis_set_min(ch->y_axis, 0);
		chart_axis_set_max(ch->y_axis, mrlg_qty_shown(q, top));
	}
	snprintf(title, sizeof title, "(%c) %s", 'a' + (int)k, words);
	mrlg_qty_heading(q, head, sizeof head);
	chart_title_set_name(ch, title);
	chart_axis_set_name(ch->x_axis, "wrap number");
	chart_axis_set_name(ch->y_axis, head);
	chart_axis_set_min(ch->x_axis, s->wraps_min);
	chart_axis_set_max(ch->x_axis, s->wraps_max);
	chart_legend_set_position(ch, LXW_CHART_LEGEND_BOTTOM);
	worksheet_insert_chart_opt(ws, (lxw_row_t)(1 + 20 * (k / 2)),
	    (lxw_col_t)(c + 8 + 8 * (k % 2)), ch, &copt);
}

static void
sheet_fig8(struct book *b, const struct report_run *r)
{
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Figure 8");
	struct limit_row lrow[LIMIT_ROWS];
	struct mrlg_limits lim;
	struct fig8_cols fc = { .c = 0 };
	size_t k, nlim;

	mrlg_flow_limits(&r->f, &lim);
	fig8_header(b, ws, &fc);
	nlim = fig8_limit_rows(&r->f.sweep, &lim, lrow);
	fig8_rows(b, ws, r, &fc, lrow, nlim, &lim);
	for (k = 0; k < MRLG_FIG8_PANELS; k++)
		fig8_chart(b, ws, r, k, &fc, lrow, nlim, &lim);
}

/* The engine's verdicts (requirements.h), the same rows as the PDF's page. */
static void
sheet_requirements(struct book *b, const struct report_run *r)
{
	static const char *cols[] = { "id", "kind", "requirement", "value", "sense", "limit",
		"margin", "unit", "verdict", "found" };
	static const double widths[] = { 26, 11, 60, 12, 8, 12, 12, 8, 12, 90 };
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Requirements");
	const struct mrlg_requirement *q;
	lxw_row_t row;
	size_t i;

	book_header(b, ws, cols, widths, 10);
	for (i = 0; i < r->f.n_req; i++) {
		q = &r->f.req[i];
		row = (lxw_row_t)(i + 1);
		worksheet_write_string(ws, row, 0, q->id, NULL);
		worksheet_write_string(ws, row, 1, mrlg_req_kind_name(q->kind), NULL);
		worksheet_write_string(ws, row, 2, q->statement, b->wrap);
		if (q->has_value) {
			worksheet_write_number(ws, row, 3, q->value, NULL);
			worksheet_write_string(ws, row, 4, q->sense, NULL);
			worksheet_write_number(ws, row, 5, q->limit, NULL);
			worksheet_write_number(ws, row, 6, q->margin, NULL);
			worksheet_write_string(ws, row, 7, strcmp(q->unit, "1") ? q->unit : "-",
			    NULL);
		}
		worksheet_write_string(ws, row, 8, mrlg_verdict_name(q->verdict),
		    q->verdict == MRLG_NOT_MET ? b->bad : NULL);
		worksheet_write_string(ws, row, 9, q->detail, b->wrap);
	}
}

/* The certification page's rows: one column per drop case. */
static void
sheet_certification(struct book *b, const struct report_run *r)
{
	static const double widths[] = { 30, 8, 16, 16, 16, 16, 16, 16 };
	const struct mrlg_cert *ct = &r->f.cert;
	const char *cols[2 + MRLG_CERT_CASES_MAX] = { "quantity", "unit" };
	char names[MRLG_CERT_CASES_MAX][64];
	const struct cert_row *q = NULL;
	lxw_worksheet *ws;
	lxw_row_t row = 1;
	enum mrlg_verdict v;
	size_t i, k, nq;

	if (ct->basis == MRLG_CERT_NONE)
		return;
	ws = workbook_add_worksheet(b->wb, "Certification");
	for (k = 0; k < ct->n; k++) {
		cert_case_name(&ct->cases[k], names[k], sizeof names[k]);
		cols[2 + k] = names[k];
	}
	book_header(b, ws, cols, widths, 2 + (int)ct->n);
	worksheet_write_string(ws, row, 0, "rule", NULL);
	for (k = 0; k < ct->n; k++)
		worksheet_write_string(ws, row, (lxw_col_t)(2 + k), ct->cases[k].rule, NULL);
	q = cert_rows(&nq);
	for (i = 0; i < nq; i++) {
		row++;
		worksheet_write_string(ws, row, 0, q[i].plain, NULL);
		worksheet_write_string(ws, row, 1, q[i].unit, NULL);
		for (k = 0; k < ct->n; k++)
			worksheet_write_number(ws, row, (lxw_col_t)(2 + k),
			    q[i].get(&ct->cases[k]), NULL);
	}
	row++;
	worksheet_write_string(ws, row, 0, "bottoms", NULL);
	for (k = 0; k < ct->n; k++)
		worksheet_write_string(ws, row, (lxw_col_t)(2 + k), ct->cases[k].bottoms ? "yes" :
		    "no", ct->cases[k].bottoms ? b->bad : NULL);
	row++;
	worksheet_write_string(ws, row, 0, "verdict", NULL);
	for (k = 0; k < ct->n; k++) {
		v = cert_case_verdict(r, &ct->cases[k]);
		worksheet_write_string(ws, row, (lxw_col_t)(2 + k), mrlg_verdict_name(v),
		    v == MRLG_NOT_MET ? b->bad : NULL);
	}
}

static void
sheet_about(struct book *b, const struct report_run *r)
{
	static const char *cols[] = { "item", "value" };
	static const double widths[] = { 22, 80 };
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Review");
	const struct report_meta *m = &r->meta;
	char *verdict = mrlg_requirements_summary(r->f.req, r->f.n_req);
	const char *items[][2] = {
		{ "case", m->name }, { "case file", m->file },
		{ "overrides (--set)", m->overrides[0] ? m->overrides : "none" },
		{ "date", m->date }, { "mrlg version", m->version },
		{ "input hash (SHA-256)", m->hash },
		{ "verdict", verdict ? verdict : "" },
	};
	size_t i;

	book_header(b, ws, cols, widths, 2);
	for (i = 0; i < sizeof items / sizeof items[0]; i++) {
		worksheet_write_string(ws, (lxw_row_t)(i + 1), 0, items[i][0], NULL);
		worksheet_write_string(ws, (lxw_row_t)(i + 1), 1, items[i][1], NULL);
	}
	free(verdict);
}

/* A sheet name for run i: at most 31 characters, none of []:*?/\\. */
static void
run_sheet_name(const struct mrlg_review_run *x, size_t i, char *out, size_t size)
{
	static const char *kinds[] = { "Fig7", "Worst prelim", "Worst final", "Soft", "Vsoft",
		"Failsafe" };

	if (x->kind == MRLG_REVIEW_GAP)
		snprintf(out, size, "TS %zu %s h=%.3gmm", i + 1, kinds[x->kind],
		    mrlg_show(MRLG_SHOW_LENGTH, x->valve.h));
	else if (x->kind == MRLG_REVIEW_SOFT || x->kind == MRLG_REVIEW_VSOFT)
		snprintf(out, size, "TS %zu %s %.3gkPa", i + 1, kinds[x->kind],
		    mrlg_show(MRLG_SHOW_STRESS, x->ip.tau_y));
	else
		snprintf(out, size, "TS %zu %s", i + 1, kinds[x->kind]);
}

/* The impact metrics: one row per run, its inputs and the engine's impact
 * metrics, with the name of its time-series sheet. */
static void
sheet_metrics(struct book *b, const struct report_run *r)
{
	static const char *inputs[] = { "case", "completed", "mp (kg)", "Vsink (m/s)", "L (N)",
		"tau_y (kPa)", "gap h (mm)" };
	static const double widths[] = { 30, 10, 8, 9, 8, 9, 9 };
	const struct mrlg_review *rv = &r->rv;
	const struct mrlg_review_run *x;
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Impact metrics");
	const struct mrlg_qty *t;
	char sheet[64], head[64];
	size_t i, k, n, ni = sizeof inputs / sizeof inputs[0];
	lxw_row_t row;
	lxw_col_t c;

	t = mrlg_qty_impact(&n);
	book_header(b, ws, inputs, widths, (int)ni);
	for (k = 0; k < n; k++) {
		c = (lxw_col_t)(ni + k);
		mrlg_qty_heading(&t[k], head, sizeof head);
		worksheet_write_string(ws, 0, c, head, b->head);
		worksheet_set_column(ws, c, c, 11, NULL);
	}
	c = (lxw_col_t)(ni + n);
	worksheet_write_string(ws, 0, c, "time series sheet", b->head);
	worksheet_write_string(ws, 0, c + 1, "why it failed", b->head);
	worksheet_set_column(ws, c, c, 26, NULL);
	worksheet_set_column(ws, c + 1, c + 1, 40, NULL);
	for (i = 0; i < rv->n; i++) {
		x = &rv->runs[i];
		row = (lxw_row_t)(i + 1);
		worksheet_write_string(ws, row, 0, x->name, NULL);
		worksheet_write_boolean(ws, row, 1, x->ok, NULL);
		book_number(ws, row, 2, x->ip.mp, b->num3);
		book_number(ws, row, 3, x->ip.vsink, b->num3);
		book_number(ws, row, 4, x->ip.lift, b->num3);
		book_number(ws, row, 5, mrlg_show(MRLG_SHOW_STRESS, x->ip.tau_y), b->num3);
		book_number(ws, row, 6, mrlg_show(MRLG_SHOW_LENGTH, x->valve.h), b->num);
		for (k = 0; k < n; k++) {
			double v = mrlg_qty_shown(&t[k], mrlg_qty_si(&t[k], x->res));

			book_number(ws, row, (lxw_col_t)(ni + k), v, book_si_format(b, v));
		}
		run_sheet_name(x, i, sheet, sizeof sheet);
		worksheet_write_string(ws, row, c, sheet, NULL);
		if (!x->ok)
			worksheet_write_string(ws, row, c + 1, x->why, b->bad);
	}
	/* Why the absorbed energy can pass the impact's. */
	worksheet_write_string(ws, (lxw_row_t)(rv->n + 2), 0, "Note: E absorbed, the work of Fs "
	    "over the compression stroke, can exceed E impact, the kinetic energy at first "
	    "contact: the weight less the lift, mp g - L, goes on doing work as the strut "
	    "strokes.", NULL);
}

/* A simulated value to the digits it carries: the integration's relative
 * tolerance is 1e-6, so 7 significant digits hold all its meaning.  Written
 * as the double nearest that decimal, a cell then takes 7 digits of XML
 * where 17 would be noise (and the zip's deflate has less to do). */
#define SERIES_DIGITS 7

static double
series_value(double v)
{
	double a = fabs(v), p;
	char text[32];
	int e;

	if (a == 0.0 || !isfinite(v))
		return v;
	e = (int)floor(log10(a));
	/* An exact power of ten, so that the division or product is the one
	 * rounding: the result is the double nearest the 7-digit decimal. */
	if (e - (SERIES_DIGITS - 1) >= 0 && e - (SERIES_DIGITS - 1) <= 22) {
		p = pow(10.0, e - (SERIES_DIGITS - 1));
		return nearbyint(v / p) * p;
	}
	if ((SERIES_DIGITS - 1) - e <= 22) {
		p = pow(10.0, (SERIES_DIGITS - 1) - e);
		return nearbyint(v * p) / p;
	}
	/* Beyond the exact powers (a residue of 1e-34): through the decimal. */
	snprintf(text, sizeof text, "%.*e", SERIES_DIGITS - 1, v);
	return strtod(text, NULL);
}

/* Run i's time series on a sheet of its own, in the units shown. */
static void
sheet_series(struct book *b, const struct mrlg_review_run *x, size_t i)
{
	const struct mrlg_qty *t;
	lxw_worksheet *ws;
	char name[64], head[64];
	size_t k, j, n;
	lxw_row_t row;

	t = mrlg_qty_sample(&n);
	run_sheet_name(x, i, name, sizeof name);
	ws = workbook_add_worksheet(b->wb, name);
	for (j = 0; j < n; j++) {
		mrlg_qty_heading(&t[j], head, sizeof head);
		worksheet_write_string(ws, 0, (lxw_col_t)j, head, b->head);
		worksheet_set_column(ws, (lxw_col_t)j, (lxw_col_t)j, 11, NULL);
	}
	worksheet_freeze_panes(ws, 1, 0);
	worksheet_write_string(ws, 0, (lxw_col_t)n, "values rounded to 7 significant digits, "
	    "all the integration's 1e-6 tolerance gives them; the acceleration is d2zp/dt2 with "
	    "zp positive downward, so it is negative while the strut decelerates the aircraft "
	    "(its largest magnitude, in g, is the metrics' decel max)", b->wrap);
	for (k = 0; k < x->res->n; k++) {
		row = (lxw_row_t)(k + 1);
		for (j = 0; j < n; j++) {
			double v = mrlg_qty_shown(&t[j], mrlg_qty_si(&t[j], &x->res->series[k]));

			worksheet_write_number(ws, row, (lxw_col_t)j, series_value(v),
			    j == 0 || strcmp(t[j].shown, "m3/s") == 0 ? b->num6 : b->num);
		}
	}
}

/* The column of sample quantity key on a time-series sheet. */
static lxw_col_t
series_col(const char *key)
{
	size_t n;
	const struct mrlg_qty *t = mrlg_qty_sample(&n);

	return (lxw_col_t)(mrlg_qty_find(t, n, key) - t);
}

/* A row of two native charts at row `at` of ws: Fs against t and against
 * stroke of runs idx[0, n) of r's review, from their time-series sheets;
 * run `best` is named the lowest peak when there are several. */
static void
impact_charts(struct book *b, lxw_worksheet *ws, lxw_row_t at, const struct report_run *r,
    const size_t *idx, size_t n, size_t best, const char *title)
{
	const struct mrlg_review *rv = &r->rv;
	const struct mrlg_qty *qt, *qs, *qf, *t;
	lxw_chart_options copt = { .x_scale = 1.6, .y_scale = 1.6 };
	lxw_col_t ct = series_col("t"), cs = series_col("stroke"), cf = series_col("Fs");
	lxw_chart_series *se;
	lxw_chart *ch;
	char sheet[64], name[96], head[64];
	size_t i, nq;
	int xk;

	t = mrlg_qty_sample(&nq);
	qt = &t[ct];
	qs = &t[cs];
	qf = &t[cf];
	for (xk = 0; xk < 2; xk++) {
		ch = workbook_add_chart(b->wb, LXW_CHART_SCATTER_STRAIGHT);
		for (i = 0; i < n; i++) {
			const struct mrlg_review_run *x = &rv->runs[idx[i]];

			if (x->res->n == 0)
				continue;
			run_sheet_name(x, idx[i], sheet, sizeof sheet);
			se = chart_add_series(ch, NULL, NULL);
			chart_series_set_categories(se, sheet, 1, xk ? cs : ct, (lxw_row_t)x->res->n,
			    xk ? cs : ct);
			chart_series_set_values(se, sheet, 1, cf, (lxw_row_t)x->res->n, cf);
			snprintf(name, sizeof name, "%s%s%s", x->name, x->ok ? "" : " (failed)",
			    idx[i] == best && n > 1 ? " (lowest peak)" : "");
			chart_series_set_name(se, name);
		}
		snprintf(name, sizeof name, "%s: %s", title, xk ? "force/stroke" : "force/time");
		chart_title_set_name(ch, name);
		mrlg_qty_heading(xk ? qs : qt, head, sizeof head);
		chart_axis_set_name(ch->x_axis, head);
		mrlg_qty_heading(qf, head, sizeof head);
		chart_axis_set_name(ch->y_axis, head);
		chart_axis_set_min(ch->x_axis, 0);
		chart_axis_set_min(ch->y_axis, 0);
		chart_legend_set_position(ch, LXW_CHART_LEGEND_BOTTOM);
		worksheet_insert_chart_opt(ws, at, (lxw_col_t)(xk * 10), ch, &copt);
	}
}

/* A figure's sheet, name, with its heading what. */
static lxw_worksheet *
figure_sheet(struct book *b, const char *name, const char *what)
{
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, name);

	worksheet_write_string(ws, 0, 0, what, b->head);
	return ws;
}

/* impact_charts of the review runs [first, first + n), from row. */
static void
range_charts(struct book *b, lxw_worksheet *ws, lxw_row_t row, const struct report_run *r,
    size_t first, size_t n, size_t best, const char *title)
{
	size_t idx[2 * MRLG_LIST_MAX + MRLG_REVIEW_N_GAPS], i;

	for (i = 0; i < n && i < sizeof idx / sizeof idx[0]; i++)
		idx[i] = first + i;
	impact_charts(b, ws, row, r, idx, i, best, title);
}

/* Figures 7, 10 and 11 and the fail-safe case as native charts over the
 * time-series sheets, one sheet each. */
static void
sheet_impact_figures(struct book *b, const struct report_run *r)
{
	const struct mrlg_review *rv = &r->rv;
	size_t idx[2];
	lxw_worksheet *ws;

	ws = figure_sheet(b, "Figure 7", "Figure 7: preliminary gap tuning, worst-case impact "
	    "at tau_y,max; data on the TS sheets");
	range_charts(b, ws, 2, r, rv->gap0, rv->n_gaps, rv->gap_tuned, "(a), (b)");

	ws = figure_sheet(b, "Figure 10", "Figure 10: worst-case impact, preliminary and final "
	    "valve; data on the TS sheets");
	idx[0] = rv->worst_pre;
	idx[1] = rv->worst_final;
	impact_charts(b, ws, 2, r, idx, 2, rv->worst_final, "(a), (b)");

	ws = figure_sheet(b, "Figure 11", "Figure 11: soft (a, b) and very soft (c, d) impacts "
	    "at each constant yield stress; data on the TS sheets");
	range_charts(b, ws, 2, r, rv->soft0, rv->n_tau, rv->soft_best, "Soft");
	range_charts(b, ws, 26, r, rv->vsoft0, rv->n_tau, rv->vsoft_best, "Very soft");

	ws = figure_sheet(b, "Fail-safe", "Fail-safe: the worst case without power (tau_y = 0) "
	    "and powered; data on the TS sheets");
	idx[0] = rv->failsafe;
	idx[1] = rv->worst_final;
	impact_charts(b, ws, 2, r, idx, 2, rv->failsafe, "(a), (b)");
}

/* Figure 9: the P-Q characteristics of the preliminary and the final valve
 * at zero field and tau_y,max, with the desired point; data and chart. */
static void
sheet_fig9(struct book *b, const struct report_run *r)
{
	enum { NPTS = 101 };
	const struct mrlg_flow *f = &r->f;
	const struct mrlg_valve *valves[2] = { &f->prelim_valve, &f->case_valve };
	const double taus[2] = { 0, f->c.tau_y_max };
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Figure 9");
	lxw_chart_options copt = { .x_scale = 1.6, .y_scale = 1.6 };
	const struct mrlg_qty *t, *qq, *qp;
	double q[NPTS], dp[4][NPTS];
	lxw_chart_series *se;
	lxw_chart *ch;
	char head[96], unit[64];
	size_t nq;
	int vi, ti, k, i;

	t = mrlg_qty_sample(&nq);
	qq = mrlg_qty_find(t, nq, "Q");
	qp = mrlg_qty_find(t, nq, "dP");
	mrlg_qty_heading(qq, head, sizeof head);
	worksheet_write_string(ws, 0, 0, head, b->head);
	worksheet_set_column(ws, 0, 6, 16, NULL);
	for (k = 0, vi = 0; vi < 2; vi++) {
		for (ti = 0; ti < 2; ti++, k++) {
			mrlg_pq_curve(valves[vi], taus[ti], mrlg_pq_q_range(f), NPTS, q, dp[k]);
			snprintf(head, sizeof head, "%s, tau_y = %.3g kPa: dP (%s)",
			    vi ? "final" : "preliminary", mrlg_show(MRLG_SHOW_STRESS, taus[ti]),
			    mrlg_qty_unit_text(qp));
			worksheet_write_string(ws, 0, (lxw_col_t)(1 + k), head, b->head);
		}
	}
	mrlg_qty_heading(qq, head, sizeof head);
	snprintf(unit, sizeof unit, "desired dPmax (%s)", mrlg_qty_unit_text(qp));
	worksheet_write_string(ws, 0, 5, "desired Qmax", b->head);
	worksheet_write_string(ws, 0, 6, unit, b->head);
	worksheet_freeze_panes(ws, 1, 0);
	for (i = 0; i < NPTS; i++) {
		worksheet_write_number(ws, (lxw_row_t)(i + 1), 0, mrlg_qty_shown(qq, q[i]), b->num6);
		for (k = 0; k < 4; k++)
			book_number(ws, (lxw_row_t)(i + 1), (lxw_col_t)(1 + k), mrlg_qty_shown(qp, dp[k][i]),
			    b->num);
		if (i == 0) {
			worksheet_write_number(ws, 1, 5, mrlg_qty_shown(qq, f->Q_max), b->num6);
			worksheet_write_number(ws, 1, 6, mrlg_qty_shown(qp, f->dP_target), b->num);
		}
	}
	ch = workbook_add_chart(b->wb, LXW_CHART_SCATTER_STRAIGHT);
	for (k = 0; k < 4; k++) {
		se = chart_add_series(ch, NULL, NULL);
		chart_series_set_categories(se, "Figure 9", 1, 0, NPTS, 0);
		chart_series_set_values(se, "Figure 9", 1, (lxw_col_t)(1 + k), NPTS,
		    (lxw_col_t)(1 + k));
		snprintf(head, sizeof head, "%s, tau_y = %.3g kPa", k >= 2 ? "final" : "preliminary",
		    mrlg_show(MRLG_SHOW_STRESS, taus[k % 2]));
		chart_series_set_name(se, head);
		if (k % 2 == 0)
			chart_series_set_line(se, &(lxw_chart_line){ .dash_type =
			    LXW_CHART_LINE_DASH_DASH, .width = 1.5 });
	}
	se = chart_add_series(ch, NULL, NULL);
	chart_series_set_categories(se, "Figure 9", 1, 5, 1, 5);
	chart_series_set_values(se, "Figure 9", 1, 6, 1, 6);
	chart_series_set_name(se, "desired (dPmax, Qmax)");
	chart_series_set_line(se, &(lxw_chart_line){ .none = 1 });
	chart_series_set_marker_type(se, LXW_CHART_MARKER_DIAMOND);
	chart_title_set_name(ch, "Figure 9: pressure/flow characteristics");
	mrlg_qty_heading(qq, head, sizeof head);
	chart_axis_set_name(ch->x_axis, head);
	snprintf(head, sizeof head, "dP (%s)", mrlg_qty_unit_text(qp));
	chart_axis_set_name(ch->y_axis, head);
	chart_axis_set_min(ch->x_axis, 0);
	chart_axis_set_min(ch->y_axis, 0);
	chart_legend_set_position(ch, LXW_CHART_LEGEND_BOTTOM);
	worksheet_insert_chart_opt(ws, 2, 8, ch, &copt);
}

/* The measured tests as compared, each quantity measured beside the
 * simulation of the case (and of the fit): one row per row compared. */
static void
sheet_measurement(struct book *b, const struct report_run *r)
{
	const struct mrlg_validation *v = r->f.val, *fv = r->f.fitval;
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Measurement");
	int used[MRLG_MQ_N] = { 0 }, col[MRLG_MQ_N], i, q, ncol = 4;
	char head[96];
	lxw_row_t row = 1;
	size_t k;

	for (i = 0; i < v->n; i++)
		for (q = 0; q < MRLG_MQ_N; q++)
			used[q] |= v->test[i].m.v[q] != NULL;
	worksheet_write_string(ws, 0, 0, "test", b->head);
	worksheet_write_string(ws, 0, 1, "file", b->head);
	worksheet_write_string(ws, 0, 2, "t (s)", b->head);
	worksheet_write_string(ws, 0, 3, "t from touchdown (s)", b->head);
	worksheet_set_column(ws, 0, 0, 6, NULL);
	worksheet_set_column(ws, 1, 1, 24, NULL);
	for (q = 0; q < MRLG_MQ_N; q++) {
		col[q] = ncol;
		if (!used[q])
			continue;
		snprintf(head, sizeof head, "%s measured (%s)", mrlg_mq_name(q), mrlg_mq_unit(q));
		worksheet_write_string(ws, 0, (lxw_col_t)ncol++, head, b->head);
		snprintf(head, sizeof head, "%s simulated (%s)", mrlg_mq_name(q), mrlg_mq_unit(q));
		worksheet_write_string(ws, 0, (lxw_col_t)ncol++, head, b->head);
		if (fv != NULL) {
			snprintf(head, sizeof head, "%s fitted (%s)", mrlg_mq_name(q),
			    mrlg_mq_unit(q));
			worksheet_write_string(ws, 0, (lxw_col_t)ncol++, head, b->head);
		}
	}
	worksheet_set_column(ws, 2, (lxw_col_t)(ncol - 1), 14, NULL);
	worksheet_freeze_panes(ws, 1, 0);
	for (i = 0; i < v->n; i++) {
		const struct mrlg_test *t = &v->test[i];

		for (k = t->i0; k < t->i1; k++, row++) {
			worksheet_write_number(ws, row, 0, i + 1, b->integer);
			worksheet_write_string(ws, row, 1, t->m.file, NULL);
			book_number(ws, row, 2, t->m.t[k], b->num6);
			book_number(ws, row, 3, t->m.t[k] - t->offset, b->num6);
			for (q = 0; q < MRLG_MQ_N; q++) {
				if (!used[q] || t->m.v[q] == NULL)
					continue;
				book_number(ws, row, (lxw_col_t)col[q], t->m.v[q][k], b->num6);
				book_number(ws, row, (lxw_col_t)(col[q] + 1), t->sim[q][k], b->num6);
				if (fv != NULL)
					book_number(ws, row, (lxw_col_t)(col[q] + 2),
					    fv->test[i].sim[q][k], b->num6);
			}
		}
	}
}

/* The fit: each parameter with its error and interval, the residuals,
 * the work it took, and the correlation of the parameters. */
static void
sheet_fit(struct book *b, const struct report_run *r)
{
	const struct mrlg_fit *fit = r->f.fit;
	static const char *const cols[] = { "key", "case value", "fitted", "standard error",
		"95 % low", "95 % high", "unit (SI)" };
	static const double widths[] = { 24, 14, 14, 14, 14, 14, 10 };
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Fit");
	const struct { const char *what; double v; } more[] = {
		{ "RMS residual before, noise deviations", fit->residual_before },
		{ "RMS residual after, noise deviations", fit->residual_after },
		{ "iterations", fit->iterations },
		{ "impacts run", (double)fit->impacts },
		{ "residuals", (double)fit->nres },
		{ "time offsets fitted", fit->noffsets },
	};
	lxw_row_t row = 1;
	char unit[32];
	size_t k;
	int i, j;

	book_header(b, ws, cols, widths, 7);
	for (i = 0; i < fit->np; i++, row++) {
		const struct mrlg_fit_param *p = &fit->p[i];

		worksheet_write_string(ws, row, 0, p->k->key, NULL);
		book_number(ws, row, 1, p->start, book_si_format(b, p->start));
		book_number(ws, row, 2, p->value, book_si_format(b, p->value));
		book_number(ws, row, 3, p->stderr_, book_si_format(b, p->stderr_));
		book_number(ws, row, 4, p->lo95, book_si_format(b, p->lo95));
		book_number(ws, row, 5, p->hi95, book_si_format(b, p->hi95));
		book_unit_text(p->schema->unit, unit, sizeof unit);
		worksheet_write_string(ws, row, 6, unit, NULL);
	}
	row++;
	for (k = 0; k < sizeof more / sizeof more[0]; k++, row++) {
		worksheet_write_string(ws, row, 0, more[k].what, NULL);
		book_number(ws, row, 2, more[k].v, k < 2 ? b->num : b->integer);
	}
	if (fit->warning[0] != '\0')
		worksheet_write_string(ws, row++, 0, fit->warning, b->bad);
	row++;
	worksheet_write_string(ws, row, 0, "correlation", b->head);
	for (j = 0; j < fit->np; j++)
		worksheet_write_string(ws, row, (lxw_col_t)(j + 1), fit->p[j].k->key, b->head);
	for (i = 0, row++; i < fit->np; i++, row++) {
		worksheet_write_string(ws, row, 0, fit->p[i].k->key, NULL);
		for (j = 0; j < fit->np; j++)
			book_number(ws, row, (lxw_col_t)(j + 1), fit->corr[i][j], b->num3);
	}
}

int
xlsx_write_review(const char *path, const struct report_run *r, char **cause)
{
	struct book b;
	char title[2 * MRLG_TEXT_MAX];

	snprintf(title, sizeof title, "mrlg design review: %s", r->meta.name);
	if (book_open(&b, path, title, r->meta.created, cause) != 0)
		return -1;
	sheet_about(&b, r);
	sheet_summary(&b, r);
	sheet_table1(&b, r);
	sheet_table2(&b, r);
	sheet_fig8(&b, r);
	sheet_fig9(&b, r);
	if (r->impacts) {
		size_t i;

		sheet_impact_figures(&b, r);
		sheet_metrics(&b, r);
		for (i = 0; i < r->rv.n; i++)
			sheet_series(&b, &r->rv.runs[i], i);
	}
	xlsx_sheets_envelope(&b, r);
	sheet_certification(&b, r);
	if (r->f.val != NULL)
		sheet_measurement(&b, r);
	if (r->f.fit != NULL)
		sheet_fit(&b, r);
	sheet_requirements(&b, r);
	return book_close(&b, path, cause);
}

int
xlsx_write_sweep(const char *path, const struct sweep_table *t, char **cause)
{
	struct book b;
	lxw_worksheet *ws;
	char head[128], unit[32];
	size_t i, j;
	lxw_row_t row;

	if (book_open(&b, path, "mrlg sweep", t->created, cause) != 0)
		return -1;
	ws = workbook_add_worksheet(b.wb, "Sweep");
	book_unit_text(t->key_unit, unit, sizeof unit);
	snprintf(head, sizeof head, "%s (%s)", t->key, unit);
	worksheet_write_string(ws, 0, 0, head, b.head);
	worksheet_set_column(ws, 0, 0, 18, NULL);
	for (j = 0; j < t->ncols; j++) {
		book_unit_text(t->col_unit[j], unit, sizeof unit);
		snprintf(head, sizeof head, "%s (%s)", t->col_key[j], unit);
		worksheet_write_string(ws, 0, (lxw_col_t)(j + 1), head, b.head);
	}
	worksheet_set_column(ws, 1, (lxw_col_t)t->ncols, 14, NULL);
	worksheet_write_string(ws, 0, (lxw_col_t)(t->ncols + 1), "status", b.head);
	worksheet_set_column(ws, (lxw_col_t)(t->ncols + 1), (lxw_col_t)(t->ncols + 1), 40, NULL);
	worksheet_freeze_panes(ws, 1, 1);
	for (i = 0; i < t->npoints; i++) {
		row = (lxw_row_t)(i + 1);
		book_number(ws, row, 0, t->x[i], book_si_format(&b, t->x[i]));
		for (j = 0; j < t->ncols; j++)
			book_number(ws, row, (lxw_col_t)(j + 1), t->v[i * t->ncols + j],
			    book_si_format(&b, t->v[i * t->ncols + j]));
		worksheet_write_string(ws, row, (lxw_col_t)(t->ncols + 1), t->status[i],
		    strcmp(t->status[i], "ok") == 0 ? NULL : b.bad);
	}
	return book_close(&b, path, cause);
}
