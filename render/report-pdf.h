/* report-pdf.h - the design review as a document: the A4 PDF of cover,
 * tables, figures and findings, and single figures as PDF or PNG. */
#ifndef MRLG_REPORT_PDF_H
#define MRLG_REPORT_PDF_H

#include "options.h"
#include "run.h"

/* The whole review of r as an A4 PDF at path.  Returns 0, or -1 with *cause
 * (and no file at path). */
int report_pdf_write(const char *path, const struct report_run *r, char **cause);

/* One figure of r: a PDF page or a PNG at dpi, the width of the A4 text
 * column.  Returns 0, or -1 with *cause. */
int report_figure_write(const char *path, unsigned kind, const struct report_run *r,
    enum figure_id id, int dpi, char **cause);

/* The size of a figure's page, pt (for the PNG pixel size: round(pt dpi / 72)). */
void report_figure_size(enum figure_id id, double *w, double *h);

#endif
