/* xlsx-envelope.c - the landing envelope and the coil-speed study as
 * sheets: one row per landing, the engine's quantity tables as columns,
 * values in the units the headers give. */
#include <config.h>

#include "xlsx-envelope.h"

/* The header of table (t, n), after `first` leading columns. */
static void
qty_header(struct book *b, lxw_worksheet *ws, lxw_col_t first, const struct mrlg_qty *t,
    size_t n)
{
	char head[64];
	size_t k;

	for (k = 0; k < n; k++) {
		mrlg_qty_heading(&t[k], head, sizeof head);
		worksheet_write_string(ws, 0, (lxw_col_t)(first + k), head, b->head);
		worksheet_set_column(ws, (lxw_col_t)(first + k), (lxw_col_t)(first + k), 11, NULL);
	}
	worksheet_freeze_panes(ws, 1, first);
}

/* Row row of table (t, n) from obj, after `first` leading columns. */
static void
qty_row(struct book *b, lxw_worksheet *ws, lxw_row_t row, lxw_col_t first,
    const struct mrlg_qty *t, size_t n, const void *obj)
{
	double v;
	size_t k;

	for (k = 0; k < n; k++) {
		v = mrlg_qty_shown(&t[k], mrlg_qty_si(&t[k], obj));
		book_number(ws, row, (lxw_col_t)(first + k), v, t[k].flags & MRLG_QTY_INT ?
		    b->integer : book_si_format(b, v));
	}
}

static void
sheet_envelope(struct book *b, const struct report_run *r)
{
	const struct mrlg_envelope *e = &r->f.control.env;
	struct mrlg_envelope_cell x = { .e = e };
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Envelope");
	const struct mrlg_qty *t;
	lxw_row_t row = 1;
	size_t n;

	t = mrlg_qty_envelope(&n);
	worksheet_write_string(ws, 0, 0, "strategy", b->head);
	worksheet_set_column(ws, 0, 0, 10, NULL);
	qty_header(b, ws, 1, t, n);
	for (x.im = 0; x.im < e->n_m; x.im++)
		for (x.iv = 0; x.iv < e->n_v; x.iv++)
			for (x.k = 0; x.k < MRLG_CONTROL_NSTRATEGIES; x.k++, row++) {
				worksheet_write_string(ws, row, 0,
				    mrlg_control_strategy_name(x.k), NULL);
				qty_row(b, ws, row, 1, t, n, &x);
			}
	worksheet_autofilter(ws, 0, 0, row - 1, (lxw_col_t)n);
}

static void
sheet_coil_speed(struct book *b, const struct report_run *r)
{
	struct mrlg_coil_speed_row x = { .cs = &r->f.control };
	lxw_worksheet *ws = workbook_add_worksheet(b->wb, "Coil speed");
	const struct mrlg_qty *t;
	size_t n;

	t = mrlg_qty_coil_speed(&n);
	qty_header(b, ws, 0, t, n);
	for (x.i = 0; x.i < MRLG_STUDY_N_L; x.i++)
		qty_row(b, ws, (lxw_row_t)(x.i + 1), 0, t, n, &x);
	worksheet_write_string(ws, MRLG_STUDY_N_L + 2, 0, "The plateau law at the worst case "
	    "with the coil's inductance L scaled by the factor (the resistance kept): how the "
	    "closed loop's peak force and efficiency change as the coil slows.", NULL);
}

void
xlsx_sheets_envelope(struct book *b, const struct report_run *r)
{
	if (!r->f.control.have_envelope)
		return;
	sheet_envelope(b, r);
	sheet_coil_speed(b, r);
}
