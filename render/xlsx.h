/* xlsx.h - the review as an Excel workbook (libxlsxwriter): Summary,
 * Table 1, Table 2, the Figure 8 grid with native scatter charts, Findings;
 * and a sweep's table.  Units in the headers, frozen header rows, number
 * formats; the document time is the run's fixed created time, so the same
 * case gives the same file. */
#ifndef MRLG_XLSX_H
#define MRLG_XLSX_H

#include "run.h"
#include "param-sweep.h"

/* Write r's workbook to path.  Returns 0, or -1 with *cause. */
int xlsx_write_review(const char *path, const struct report_run *r, char **cause);

/* Write the table of sweep s (one row per point) to path. */
int xlsx_write_sweep(const char *path, const struct sweep_table *s, char **cause);

#endif
