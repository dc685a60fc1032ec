/* xlsx-book.h - what the sheets of mrlg-report's workbooks share: the
 * workbook and its cell formats, the frozen header row, numbers that are
 * numbers (an empty cell for one that is not finite) and unit texts. */
#ifndef MRLG_XLSX_BOOK_H
#define MRLG_XLSX_BOOK_H

#include <stddef.h>
#include <time.h>

#include <xlsxwriter.h>

struct book {
	lxw_workbook *wb;
	lxw_format *head, *num, *num3, *num6, *integer, *wrap, *bad;
};

/* Start the workbook at path with its title and fixed created time, and
 * make the formats.  0, or -1 with *cause. */
int book_open(struct book *b, const char *path, const char *title, time_t created,
    char **cause);

/* Write the workbook out and free it.  0, or -1 with *cause. */
int book_close(struct book *b, const char *path, char **cause);

/* A header row of n texts with column widths, frozen. */
void book_header(struct book *b, lxw_worksheet *ws, const char *const *cols,
    const double *widths, int n);

/* A number, or an empty cell when it is not finite. */
void book_number(lxw_worksheet *ws, lxw_row_t row, lxw_col_t col, double v, lxw_format *fmt);

/* A format by the size of the value: SI values span many decades. */
lxw_format *book_si_format(struct book *b, double v);

/* An SI unit as a header shows it: "-" for a pure number. */
void book_unit_text(const char *si, char *out, size_t size);

#endif
