/* report-validation.h - the measured drop tests in the review: the
 * validation pages (overlays, residuals, the metrics and the fit) and the
 * measured curve laid over Figures 7 and 10.  Everything shown is the
 * engine's (validate.h, fit.h); this only draws it. */
#ifndef MRLG_REPORT_VALIDATION_H
#define MRLG_REPORT_VALIDATION_H

#include "page.h"
#include "plot.h"
#include "run.h"

/* The validation pages of r, if its case has a [measurement]; 0 or -1. */
int validation_pages(struct page_doc *d, const struct report_run *r, char **cause);

/* Lay the first test's measured strut force over panel p, against time
 * from touchdown (vs_stroke 0) or stroke; nothing without a measurement. */
int validation_add_measured(struct plot_panel *p, const struct report_run *r, int vs_stroke,
    char **cause);

/* A caption sentence for a figure carrying the measured curve, or "". */
const char *validation_caption(const struct report_run *r);

#endif
