/* report-cert.h - the review's certification page and load-stroke figure:
 * the drop cases of [certification] as the engine ran and judged them. */
#ifndef MRLG_REPORT_CERT_H
#define MRLG_REPORT_CERT_H

#include "page.h"
#include "plot.h"
#include "report-figures.h"
#include "run.h"

/* 1 if r has a certification basis (the page and the figure exist). */
int cert_applies(const struct report_run *r);

/* The load-stroke figure of the drop cases, limit lines drawn. */
int cert_build_figure(const struct report_run *r, struct plot_figure **out, char **cause);

/* The drop cases as landings, for the metrics table under the figure. */
size_t cert_landings(const struct report_run *r, struct figure_landing *out);

/* One numeric row of the certification page and sheet: a drop case's value
 * in unit. */
struct cert_row {
	const char *markup;	/* the quantity, Pango markup */
	const char *plain;	/* the same in plain text */
	const char *unit;	/* as shown: "mm", "kN", "-" */
	double (*get)(const struct mrlg_cert_case *k);	/* in unit */
};

/* The numeric rows, in page order, and their count. */
const struct cert_row *cert_rows(size_t *n);

/* A short name of drop case k, plain text: "limit", "reserve, τy = 0". */
void cert_case_name(const struct mrlg_cert_case *k, char *buf, size_t size);

/* The engine's verdict of drop case k of r. */
enum mrlg_verdict cert_case_verdict(const struct report_run *r, const struct mrlg_cert_case *k);

/* The certification page: the basis, W/S and one column per drop case. */
int cert_page(struct page_doc *d, const struct report_run *r, char **cause);

#endif
