/* text-out.h - mrlg-report's plain-text outputs: the summary and Tables 1-2. */
#ifndef MRLG_TEXT_OUT_H
#define MRLG_TEXT_OUT_H

#include <stdio.h>

#include "design.h"

/* One line per result: key<TAB>value<TAB>SI unit. */
void text_summary(FILE *fp, const struct mrlg_flow *f);

/* Table 1: every input as flow f used it, with symbol, value, unit and its
 * source. */
void text_table1(FILE *fp, const struct mrlg_flow *f);

/* Table 2: the valve's geometry and indicators, each limit met or not. */
void text_table2(FILE *fp, const struct mrlg_flow *f);

#endif
