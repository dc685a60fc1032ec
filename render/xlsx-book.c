/* xlsx-book.c - the workbook, its formats and the cell helpers every
 * sheet of mrlg-report uses. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "error.h"
#include "xlsx-book.h"

int
book_open(struct book *b, const char *path, const char *title, time_t created, char **cause)
{
	lxw_workbook_options opt = { .constant_memory = LXW_TRUE, .tmpdir = NULL };
	lxw_doc_properties props = { 0 };

	memset(b, 0, sizeof *b);
	if ((b->wb = workbook_new_opt(path, &opt)) == NULL)
		return mrlg_error(cause, "%s: cannot start the workbook", path);
	props.title = (char *)title;
	props.author = (char *)"mrlg-report " PACKAGE_VERSION;
	props.comments = (char *)"Written by mrlg-report; see mrlg-report(1).";
	props.created = created;
	workbook_set_properties(b->wb, &props);
	b->head = workbook_add_format(b->wb);
	format_set_bold(b->head);
	format_set_bottom(b->head, LXW_BORDER_THIN);
	format_set_text_wrap(b->head);
	format_set_align(b->head, LXW_ALIGN_VERTICAL_TOP);
	b->num = workbook_add_format(b->wb);
	format_set_num_format(b->num, "0.0000");
	b->num3 = workbook_add_format(b->wb);
	format_set_num_format(b->num3, "0.000");
	b->num6 = workbook_add_format(b->wb);
	format_set_num_format(b->num6, "0.00000E+00");
	b->integer = workbook_add_format(b->wb);
	format_set_num_format(b->integer, "0");
	b->wrap = workbook_add_format(b->wb);
	format_set_text_wrap(b->wrap);
	b->bad = workbook_add_format(b->wb);
	format_set_bold(b->bad);
	format_set_font_color(b->bad, LXW_COLOR_RED);
	return 0;
}

int
book_close(struct book *b, const char *path, char **cause)
{
	lxw_error e = workbook_close(b->wb);

	b->wb = NULL;
	if (e != LXW_NO_ERROR)
		return mrlg_error(cause, "%s: %s", path, lxw_strerror(e));
	return 0;
}

/* A header row: texts, frozen, with widths. */
void
book_header(struct book *b, lxw_worksheet *ws, const char *const *cols, const double *widths,
    int n)
{
	int i;

	for (i = 0; i < n; i++) {
		worksheet_write_string(ws, 0, (lxw_col_t)i, cols[i], b->head);
		worksheet_set_column(ws, (lxw_col_t)i, (lxw_col_t)i, widths[i], NULL);
	}
	worksheet_freeze_panes(ws, 1, 0);
}

/* A number, or an empty cell when it is not finite. */
void
book_number(lxw_worksheet *ws, lxw_row_t row, lxw_col_t col, double v, lxw_format *fmt)
{
	if (isfinite(v))
		worksheet_write_number(ws, row, col, v, fmt);
}

/* A format by the size of the value: SI values span many decades. */
lxw_format *
book_si_format(struct book *b, double v)
{
	double a = fabs(v);

	return a == 0 || (a >= 1e-2 && a < 1e5) ? b->num : b->num6;
}

void
book_unit_text(const char *si, char *out, size_t size)
{
	snprintf(out, size, "%s", strcmp(si, "1") == 0 ? "-" : si);
}
