/* report-pdf.c - the review's pages in the order a reviewer reads them:
 * cover, Table 1, Table 2, the figures, the requirements. */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <glib.h>

#include "error.h"
#include "page.h"
#include "report-cert.h"
#include "report-figures.h"
#include "report-pdf.h"
#include "report-validation.h"
#include "tables.h"

/* Markup-escaped copy of plain text (file names, case names). */
static void
escape(const char *in, char *out, size_t size)
{
	gchar *e = g_markup_escape_text(in, -1);

	snprintf(out, size, "%s", e);
	g_free(e);
}

static int
cover(struct page_doc *d, const struct report_run *r, char **cause)
{
	const struct report_meta *m = &r->meta;
	const struct mrlg_flow *f = &r->f;
	struct page_table *t;
	char name[2 * MRLG_TEXT_MAX], file[2 * MRLG_TEXT_MAX], sets[2048], verdict[512];
	char title[3 * MRLG_TEXT_MAX], *v;
	int rc = -1;

	escape(m->name, name, sizeof name);
	escape(m->file, file, sizeof file);
	escape(m->overrides[0] ? m->overrides : "none", sets, sizeof sets);
	v = mrlg_requirements_summary(f->req, f->n_req);
	snprintf(verdict, sizeof verdict, "%s%s%s", mrlg_requirements_count(f->req, f->n_req,
	    MRLG_REQ_DESIGN, MRLG_NOT_MET) > 0 ? "<b>" : "", v ? v : "", mrlg_requirements_count(
	    f->req, f->n_req, MRLG_REQ_DESIGN, MRLG_NOT_MET) > 0 ? "</b>" : "");
	free(v);
	snprintf(title, sizeof title, "Design review: %s", name);
	if (page_doc_heading(d, 1, "MR landing gear design review", cause) != 0 ||
	    page_doc_heading(d, 2, name, cause) != 0)
		return -1;
	if ((t = page_table_new(2, cause)) == NULL)
		return -1;
	if (page_table_set_column(t, 0, "Review of", TEXT_LEFT, cause) != 0 ||
	    page_table_set_column(t, 1, "", TEXT_LEFT, cause) != 0 ||
	    page_table_add(t, cause, "Case", name) != 0 ||
	    page_table_add(t, cause, "Case file", file) != 0 ||
	    page_table_add(t, cause, "Overrides (--set)", sets) != 0 ||
	    page_table_add(t, cause, "Date", m->date) != 0 ||
	    page_table_add(t, cause, "mrlg version", m->version) != 0 ||
	    page_table_add(t, cause, "Input hash (SHA-256)", m->hash) != 0 ||
	    page_table_add(t, cause, "Verdict", verdict) != 0)
		goto out;
	if (page_doc_table(d, t, cause) != 0)
		goto out;
	if (page_doc_paragraph(d, "This review runs the design method of Batterbee et al. "
	    "(2007), <i>Magnetorheological landing gear: 1. A design methodology</i>, on the "
	    "case above: Table 1 lists every input as used and where it came from; Table 2 "
	    "gives the valve's geometry and indicators against their limits; the figures "
	    "follow the paper's numbering; the requirements page judges each requirement of "
	    "the design (met, conditional, not met) with its numbers and lists the checks of "
	    "the computation apart, which are not counted as requirements. The input hash "
	    "covers the case as used and its material data files: two reviews with the same "
	    "hash had the same inputs.", cause) != 0)
		goto out;
	rc = 0;
out:
	page_table_free(t);
	return rc;
}

/* A page of its own for table t under heading, with an optional paragraph
 * after it; frees t either way. */
static int
table_page(struct page_doc *d, const char *heading, struct page_table *t, const char *para,
    char **cause)
{
	int rc = page_doc_new_page(d, cause) != 0 || page_doc_heading(d, 1, heading, cause) != 0 ||
	    page_doc_table(d, t, cause) != 0 ||
	    (para != NULL && page_doc_paragraph(d, para, cause) != 0) ? -1 : 0;

	page_table_free(t);
	return rc;
}

static int
table1(struct page_doc *d, const struct report_run *r, char **cause)
{
	const struct mrlg_key *keys;
	struct page_table *t;
	char value[512], unit[64], umark[128], source[160], param[512], val[600], help[400];
	size_t n, i;
	int rc = -1;

	keys = mrlg_case_keys(&n);
	if ((t = page_table_new(5, cause)) == NULL)
		return -1;
	if (page_table_set_caption(t, "<b>Table 1:</b> Inputs as used — every key of the case, "
	    "its value and where it came from (a line of the case file, the default of "
	    "mrlg-case(5), or --set).", cause) != 0 ||
	    page_table_set_column(t, 0, "Parameter (case-file key)", TEXT_LEFT, cause) != 0 ||
	    page_table_set_column(t, 1, "Symbol", TEXT_CENTRE, cause) != 0 ||
	    page_table_set_column(t, 2, "Value", TEXT_RIGHT, cause) != 0 ||
	    page_table_set_column(t, 3, "Unit", TEXT_LEFT, cause) != 0 ||
	    page_table_set_column(t, 4, "Source", TEXT_LEFT, cause) != 0)
		goto out;
	for (i = 0; i < n; i++) {
		escape(keys[i].help, help, sizeof help);
		snprintf(param, sizeof param, "%s\n<span size=\"small\" foreground=\"#555555\">"
		    "<tt>%s.%s</tt></span>", help, keys[i].section, keys[i].name);
		table1_value(&r->f, &keys[i], value, sizeof value, unit, sizeof unit);
		escape(value, val, sizeof val);
		if (keys[i].kind == MRLG_KEY_TEXT)
			umark[0] = '\0';
		else
			unit_markup(unit, umark, sizeof umark);
		table1_source(&r->f, i, source, sizeof source);
		if (page_table_add(t, cause, param, keys[i].symbol, val, umark, source) != 0)
			goto out;
	}
	return table_page(d, "Inputs", t, NULL, cause);
out:
	page_table_free(t);
	return rc;
}

static int
table2(struct page_doc *d, const struct report_run *r, char **cause)
{
	struct table2_row rows[TABLE2_MAX];
	struct page_table *t;
	size_t n = table2_rows(&r->f, rows), i;
	const struct mrlg_qty *gap, *design;
	char unit[64], status[64], para[1024], limit[192], h_case[32], h_sel[32];
	size_t nq, used;
	int rc = -1;

	if ((t = page_table_new(6, cause)) == NULL)
		return -1;
	if (page_table_set_caption(t, "<b>Table 2:</b> Geometry and key performance indicators "
	    "of the valve, each limit met or not.", cause) != 0 ||
	    page_table_set_column(t, 0, "Parameter", TEXT_LEFT, cause) != 0 ||
	    page_table_set_column(t, 1, "Symbol", TEXT_CENTRE, cause) != 0 ||
	    page_table_set_column(t, 2, "Value", TEXT_RIGHT, cause) != 0 ||
	    page_table_set_column(t, 3, "Unit", TEXT_LEFT, cause) != 0 ||
	    page_table_set_column(t, 4, "Limit", TEXT_LEFT, cause) != 0 ||
	    page_table_set_column(t, 5, "Status", TEXT_LEFT, cause) != 0)
		goto out;
	for (i = 0; i < n; i++) {
		unit_markup(strcmp(rows[i].q->shown, "1") == 0 ? "" : rows[i].q->shown, unit,
		    sizeof unit);
		escape(rows[i].limit, limit, sizeof limit);
		snprintf(status, sizeof status, rows[i].verdict == MRLG_NOT_MET ?
		    "<b>%s</b>" : "%s", table2_status(&rows[i]));
		if (page_table_add(t, cause, rows[i].q->title, rows[i].q->symbol, rows[i].text,
		    unit, limit, status) != 0)
			goto out;
	}
	/* Two statements: an argument's order of evaluation is unspecified, and
	 * nq must be set before it is read. */
	design = mrlg_qty_design(&nq);
	gap = mrlg_qty_find(design, nq, "gap");
	mrlg_qty_format(gap, r->f.valve.geo.h, h_case, sizeof h_case);
	mrlg_qty_format(gap, r->f.sel_h, h_sel, sizeof h_sel);
	used = (size_t)snprintf(para, sizeof para, "The indicators are taken at "
	    "<i>Q</i><sub>max</sub> = %.4g m<sup>3</sup>/s and τ<sub>y,max</sub> = %.4g kPa; "
	    "the target of steps F–I is Δ<i>P</i><sub>max</sub> = %.4g MPa. This is the "
	    "evaluated valve, the case's own (<i>h</i> = %s mm): Figures 9–11 and the fail-safe "
	    "case impact it.", r->f.Q_max, mrlg_show(MRLG_SHOW_STRESS, r->c.tau_y_max),
	    mrlg_show(MRLG_SHOW_PRESSURE, r->f.dP_target), h_case);
	if (r->f.sel_ok && used < sizeof para)
		snprintf(para + used, sizeof para - used, " The sweep's choice of Figure 8, "
		    "%d stages and %d wraps, has its gap tuned to the target, <i>h</i> = %s mm; "
		    "the requirements compare the two.", r->f.sel_stages, r->f.sel_wraps, h_sel);
	return table_page(d, "The valve", t, para, cause);
out:
	page_table_free(t);
	return rc;
}

/* The verdicts of the engine (requirements.h): the requirements of the
 * design, then the checks of the computation, which are not requirements. */
static int
requirements(struct page_doc *d, const struct report_run *r, char **cause)
{
	const struct mrlg_flow *f = &r->f;
	const struct mrlg_requirement *q;
	struct page_table *t;
	char what[400], found[700], verdict[64];
	size_t i;
	int kind, rc = -1;

	if ((t = page_table_new(3, cause)) == NULL)
		return -1;
	if (page_table_set_column(t, 0, "Requirement", TEXT_LEFT, cause) != 0 ||
	    page_table_set_column(t, 1, "Found", TEXT_LEFT, cause) != 0 ||
	    page_table_set_column(t, 2, "Verdict", TEXT_LEFT, cause) != 0)
		goto out;
	for (kind = MRLG_REQ_DESIGN; kind <= MRLG_REQ_CHECK; kind++) {
		if (kind == MRLG_REQ_CHECK && page_table_add(t, cause, "<b>Checks of the "
		    "computation</b> (not requirements of the design)", "", "") != 0)
			goto out;
		for (i = 0; i < f->n_req; i++) {
			q = &f->req[i];
			if ((int)q->kind != kind)
				continue;
			escape(q->statement, what, sizeof what);
			escape(q->detail, found, sizeof found);
			snprintf(verdict, sizeof verdict, q->verdict == MRLG_NOT_MET ?
			    "<b>NOT MET</b>" : q->verdict == MRLG_CONDITIONAL ? "<b>conditional</b>" :
			    "%s", mrlg_verdict_name(q->verdict));
			if (page_table_add(t, cause, what, found, verdict) != 0)
				goto out;
		}
	}
	return table_page(d, "Requirements", t, NULL, cause);
out:
	page_table_free(t);
	return rc;
}

/* The metrics of the landings a figure draws, under it. */
static int
landings_table(struct page_doc *d, const struct report_run *r, const struct figure_def *def,
    char **cause)
{
	static const char *const heads[] = { "Impact", "Peak <i>F</i><sub>s</sub> / kN",
		"at <i>t</i> / s", "<i>n</i>", "Stroke / mm", "Margin", "η",
		"<i>E</i><sub>abs</sub> / J", "<i>E</i><sub>diss</sub> / J" };
	struct figure_landing l[FIGURE_LANDINGS_MAX];
	char c[9][96];
	const char *cells[9];
	struct page_table *t;
	size_t n, i, k;
	int rc = -1;

	if (def->landings == NULL || (n = def->landings(r, l)) == 0)
		return 0;
	if ((t = page_table_new(9, cause)) == NULL)
		return -1;
	for (k = 0; k < 9; k++) {
		cells[k] = c[k];
		if (page_table_set_column(t, k, heads[k], k ? TEXT_RIGHT : TEXT_LEFT, cause) != 0)
			goto out;
	}
	for (i = 0; i < n; i++) {
		escape(l[i].name, c[0], sizeof c[0]);
		snprintf(c[1], sizeof c[1], "%.4g", mrlg_show(MRLG_SHOW_FORCE, l[i].m.Fs_max));
		snprintf(c[2], sizeof c[2], "%.3g", l[i].m.t_Fs_max);
		snprintf(c[3], sizeof c[3], "%.3g", l[i].m.n);
		snprintf(c[4], sizeof c[4], "%.4g%s", mrlg_show(MRLG_SHOW_LENGTH, l[i].m.s_max),
		    l[i].ok ? "" : " (bottoms)");
		snprintf(c[5], sizeof c[5], "%.3g %%",
		    mrlg_show(MRLG_SHOW_FRACTION, l[i].m.margin));
		snprintf(c[6], sizeof c[6], "%.3g", l[i].m.eta);
		snprintf(c[7], sizeof c[7], "%.4g", l[i].m.E_absorbed);
		snprintf(c[8], sizeof c[8], "%.4g", l[i].m.E_dissipated);
		if (page_table_add_row(t, cells, cause) != 0)
			goto out;
	}
	rc = page_doc_table(d, t, cause);
out:
	page_table_free(t);
	return rc;
}

static int
figure_page(struct page_doc *d, const struct report_run *r, const struct figure_def *def,
    char **cause)
{
	struct plot_figure *fig = NULL;
	int rc;

	if (def->build(r, &fig, cause) != 0)
		return -1;
	rc = page_doc_new_page(d, cause) != 0 || page_doc_heading(d, 1, def->heading, cause) != 0 ||
	    page_doc_figure(d, fig, def->height, cause) != 0 ||
	    landings_table(d, r, def, cause) != 0 ||
	    (def->table != NULL && def->table(d, r, cause) != 0) ? -1 : 0;
	plot_figure_free(fig);
	return rc;
}

int
report_pdf_write(const char *path, const struct report_run *r, char **cause)
{
	const struct figure_def *defs;
	struct page_doc *d;
	char title[2 * MRLG_TEXT_MAX], footer[3 * MRLG_TEXT_MAX], name[2 * MRLG_TEXT_MAX];
	size_t n, i;

	snprintf(title, sizeof title, "mrlg design review: %s", r->meta.name);
	if ((d = page_doc_new_pdf(path, PAGE_A4_WIDTH, PAGE_A4_HEIGHT, title, cause)) == NULL)
		return -1;
	escape(r->meta.name, name, sizeof name);
	snprintf(footer, sizeof footer, "mrlg %s — %s — inputs %.12s", r->meta.version, name,
	    r->meta.hash);
	if (page_doc_set_footer(d, footer, cause) != 0 || cover(d, r, cause) != 0 ||
	    table1(d, r, cause) != 0 || table2(d, r, cause) != 0)
		goto fail;
	defs = figures_table(&n);
	for (i = 0; i < n; i++) {
		if (!figures_applies(&defs[i], r))
			continue;
		if (defs[i].id == FIG_CERT && cert_page(d, r, cause) != 0)
			goto fail;
		if (figure_page(d, r, &defs[i], cause) != 0)
			goto fail;
	}
	if (validation_pages(d, r, cause) != 0 || requirements(d, r, cause) != 0)
		goto fail;
	return page_doc_close(d, cause);
fail:
	page_doc_free(d);
	return -1;
}

void
report_figure_size(enum figure_id id, double *w, double *h)
{
	const struct figure_def *def = figures_find(id);

	*w = PAGE_A4_WIDTH - 2 * PAGE_MARGIN;
	*h = def ? def->height : 400;
}

int
report_figure_write(const char *path, unsigned kind, const struct report_run *r,
    enum figure_id id, int dpi, char **cause)
{
	const struct figure_def *def = figures_find(id);
	struct plot_figure *fig = NULL;
	double w, h;
	int rc;

	if (def == NULL)
		return mrlg_error(cause, "Figure %s is not available yet", options_figure_name(id));
	report_figure_size(id, &w, &h);
	if (def->build(r, &fig, cause) != 0)
		return -1;
	rc = page_figure_write(path, kind != OUT_PNG, fig, w, h, dpi, def->heading, cause);
	plot_figure_free(fig);
	return rc;
}
