/* xlsx-cells.c - the workbook's number cells and cell names, written faster.
 *
 * libxlsxwriter 1.1.4 writes every number cell with one fprintf of "%.16G"
 * (some 3,600 instructions a cell: half the XLSX lane on the review's
 * 113,000 time-series cells) and names every cell with an snprintf.  This
 * file defines the two functions that do it, _write_number_cell (exported by
 * Debian's build and called through the PLT) and lxw_rowcol_to_cell, which
 * the dynamic linker finds before the library's, as zip-level.c does for
 * zlib:
 *  - a number that is the double nearest a decimal of at most 8 significant
 *    digits (every time-series value, rounded to 7; a summary or table value
 *    only where it is one) is written as that decimal in %G's style: it reads
 *    back as the same double (every decimal of 15 digits or fewer does), and
 *    takes a tenth of the time; every other number goes to the library's own
 *    function and keeps its 16 digits;
 *  - a cell name ("B12") is the library's, made without snprintf.
 * Where the program is linked so that the library's functions come first,
 * the workbook holds the same numbers, only written more slowly.
 * _write_number_cell is not part of the library's interface, so it is
 * replaced only when the headers are those of 1.1.4, whose signature and
 * XML this copies; with any other version the file defines nothing and
 * the library writes every cell itself. */
#include <config.h>

#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <xlsxwriter.h>

#if LXW_VERSION_ID == 114

/* Significant digits of the decimals written here. */
#define SHORT_DIGITS 8

/* Not in libxlsxwriter's headers: worksheet.c's writer of a number cell. */
void _write_number_cell(lxw_worksheet *self, char *range, int32_t style_index, lxw_cell *cell);

typedef void (*write_number_fn)(lxw_worksheet *, char *, int32_t, lxw_cell *);

/* The powers of ten a double holds exactly. */
static const double p10[] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22 };

/* Digits of m > 0 into out, most significant first; returns their count. */
static int
digits(long long m, char *out)
{
	char rev[24];
	int n = 0, i;

	while (m > 0) {
		rev[n++] = (char)('0' + m % 10);
		m /= 10;
	}
	for (i = 0; i < n; i++)
		out[i] = rev[n - 1 - i];
	return n;
}

/* v as %.16G writes the decimal of at most SHORT_DIGITS digits whose nearest
 * double v is, into out; 0 if v is no such double (0, not finite, or more
 * digits).  The test is exact: m and 10^k are exact doubles, and IEEE
 * division and multiplication round the exact quotient or product. */
static int
short_number(double v, char *out)
{
	double a = fabs(v), back;
	long long m;
	char s[24];
	int e, k, n, x, i;

	if (!(a > 0) || !isfinite(a))
		return 0;
	e = (int)floor(log10(a));
	k = (SHORT_DIGITS - 1) - e;	/* v = m 10^-k */
	if (k > 22 || -k > 22)
		return 0;
	if (k >= 0) {
		m = llrint(a * p10[k]);
		back = (double)m / p10[k];
	} else {
		m = llrint(a / p10[-k]);
		back = (double)m * p10[-k];
	}
	if (back != a || m <= 0)
		return 0;
	for (; m % 10 == 0; m /= 10)
		k--;
	n = digits(m, s);
	x = n - 1 - k;			/* v = d.ddd 10^x */
	if (v < 0)
		*out++ = '-';
	if (x < -4 || x >= 16) {
		/* %G's style e: d[.ddd]E±xx */
		*out++ = s[0];
		if (n > 1) {
			*out++ = '.';
			memcpy(out, s + 1, (size_t)(n - 1));
			out += n - 1;
		}
		sprintf(out, "E%c%02d", x < 0 ? '-' : '+', x < 0 ? -x : x);
		return 1;
	}
	/* Style f, trailing zeros gone: ddd, ddd000, dd.dd or 0.00ddd. */
	if (k <= 0) {
		memcpy(out, s, (size_t)n);
		for (i = 0; i < -k; i++)
			out[n + i] = '0';
		out[n - k] = '\0';
	} else if (n > k) {
		memcpy(out, s, (size_t)(n - k));
		out[n - k] = '.';
		memcpy(out + n - k + 1, s + n - k, (size_t)k);
		out[n + 1] = '\0';
	} else {
		out[0] = '0';
		out[1] = '.';
		for (i = 0; i < k - n; i++)
			out[2 + i] = '0';
		memcpy(out + 2 + k - n, s, (size_t)n);
		out[2 + k] = '\0';
	}
	return 1;
}

/* Append text to the cell being made at *p. */
static void
put(char **p, const char *text)
{
	size_t n = strlen(text);

	memcpy(*p, text, n);
	*p += n;
}

void
_write_number_cell(lxw_worksheet *self, char *range, int32_t style_index, lxw_cell *cell)
{
	static write_number_fn next;
	char num[40], style[24], xml[128], *p = xml;

	if (short_number(cell->u.number, num) && strlen(range) < LXW_MAX_CELL_NAME_LENGTH) {
		put(&p, "<c r=\"");
		put(&p, range);
		if (style_index) {
			style[digits(style_index, style)] = '\0';
			put(&p, "\" s=\"");
			put(&p, style);
		}
		put(&p, "\"><v>");
		put(&p, num);
		put(&p, "</v></c>");
		fwrite(xml, 1, (size_t)(p - xml), self->file);
		return;
	}
	if (next == NULL)
		next = (write_number_fn)dlsym(RTLD_NEXT, "_write_number_cell");
	if (next != NULL)
		next(self, range, style_index, cell);
	else if (style_index)
		fprintf(self->file, "<c r=\"%s\" s=\"%d\"><v>%.16G</v></c>", range,
		    (int)style_index, cell->u.number);
	else
		fprintf(self->file, "<c r=\"%s\"><v>%.16G</v></c>", range, cell->u.number);
}

void
lxw_rowcol_to_cell(char *cell_name, lxw_row_t row, lxw_col_t col)
{
	char rev[8];
	unsigned c = (unsigned)col + 1;
	int n = 0;

	/* The column in letters, A..Z, AA..: bijective base 26. */
	while (c > 0) {
		rev[n++] = (char)('A' + (c - 1) % 26);
		c = (c - 1) / 26;
	}
	while (n > 0)
		*cell_name++ = rev[--n];
	cell_name[digits((long long)row + 1, cell_name)] = '\0';
}
#endif /* LXW_VERSION_ID == 114 */
