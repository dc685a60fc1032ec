/* csv.h - the review's tables and a sweep as CSV (RFC 4180: comma, CRLF-free
 * "\n" line ends, quotes where needed), one header row with units, numbers
 * at full precision, for people who plot elsewhere. */
#ifndef MRLG_CSV_H
#define MRLG_CSV_H

#include <stdio.h>

#include "options.h"
#include "run.h"
#include "param-sweep.h"

/* Write table `what` of r to fp.  Returns 0, or -1 with *cause if r has no
 * such table yet or fp failed. */
int csv_write(FILE *fp, const struct report_run *r, enum csv_data what, char **cause);

/* Write sweep t to fp. */
int csv_write_sweep(FILE *fp, const struct sweep_table *t, char **cause);

/* The file-name part of a table, as --data names it: "summary", "table1", ...;
 * "all" for CSV_ALL. */
const char *csv_data_name(enum csv_data what);

/* The table --data name names (any case) into *what; 0, or -1 if none. */
int csv_data_find(const char *name, enum csv_data *what);

/* The name of table i of the table of tables (as --data names it), NULL
 * past its end. */
const char *csv_data_name_at(size_t i);

/* The tables csv_write can write for r, CSV_SUMMARY first; returns the count. */
size_t csv_tables(const struct report_run *r, enum csv_data *out, size_t max);

#endif
