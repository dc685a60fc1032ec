/* report-cert.c - the certification page and its load-stroke figure.  The
 * numbers and verdicts are the engine's (certification.h, requirements.h);
 * this file only lays them out. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "error.h"
#include "report-cert.h"

#define LB 0.45359237	/* kg */
#define FT 0.3048	/* m */
#define IN 0.0254	/* m */

int
cert_applies(const struct report_run *r)
{
	return r->f.cert.basis != MRLG_CERT_NONE && r->f.cert.n > 0;
}

/* A short column name for drop case k: "limit", "reserve, τy = 0". */
static void
case_name(const struct mrlg_cert_case *k, int markup, char *buf, size_t size)
{
	static const char *const kinds[] = {
		[MRLG_CERT_LIMIT] = "limit", [MRLG_CERT_RESERVE] = "reserve",
		[MRLG_CERT_TAKEOFF] = "take-off",
	};

	snprintf(buf, size, "%s%s", kinds[k->kind], !k->failsafe ? "" : markup ?
	    ", τ<sub>y</sub> = 0" : ", τy = 0");
}

/* Fs (kN) against stroke (mm) of case k. */
static int
add_case(struct plot_panel *p, const struct mrlg_cert_case *k, size_t i, char **cause)
{
	struct plot_style st = plot_style_auto(i);
	char label[128], name[64];

	st.highlight = k->kind == MRLG_CERT_LIMIT;
	case_name(k, 1, name, sizeof name);
	snprintf(label, sizeof label, "%s: <i>n</i> = %.3g%s", name, k->n, k->bottoms ?
	    ", bottoms" : "");
	return figures_add_impact(p, &k->res, 1, &st, label, cause);
}

int
cert_build_figure(const struct report_run *r, struct plot_figure **out, char **cause)
{
	const struct mrlg_cert *ct = &r->f.cert;
	const struct mrlg_case_cert *x = &r->c.cert;
	const struct mrlg_cert_case *lim = mrlg_cert_find(ct, MRLG_CERT_LIMIT, 0);
	struct plot_panel *p;
	char title[96], label[160], caption[768];
	size_t i;
	int col;

	if (!cert_applies(r) || lim == NULL)
		return mrlg_error(cause, "the case has no certification basis "
		    "(certification.basis = none)");
	if ((*out = plot_figure_new(1, 2, cause)) == NULL)
		return -1;
	for (col = 0; col < 2; col++) {
		p = plot_figure_panel(*out, 0, col);
		snprintf(title, sizeof title, "(%c) %s", 'a' + col, col ? "fail-safe, "
		    "τ<sub>y</sub> = 0" : "powered, τ<sub>y,max</sub>");
		if (plot_panel_set_title(p, title, cause) != 0 ||
		    plot_panel_set_xlabel(p, "Stroke <i>s</i> / mm", cause) != 0 ||
		    plot_panel_set_ylabel(p, "Strut force <i>F</i><sub>s</sub> / kN", cause) != 0 ||
		    plot_panel_set_xrange(p, 0, NAN, cause) != 0 ||
		    plot_panel_set_yrange(p, 0, NAN, cause) != 0)
			goto fail;
		plot_panel_set_legend(p, PLOT_LEGEND_BEST);
		for (i = 0; i < ct->n; i++)
			if (ct->cases[i].failsafe == col &&
			    add_case(p, &ct->cases[i], i % (ct->n / 2), cause) != 0)
				goto fail;
		snprintf(label, sizeof label, "usable stroke %.4g mm",
		    mrlg_show(MRLG_SHOW_LENGTH, lim->stroke));
		if (plot_panel_add_vline(p, mrlg_show(MRLG_SHOW_LENGTH, lim->stroke), NULL, label,
		    cause) != 0)
			goto fail;
		snprintf(label, sizeof label, "%.3g %% margin",
		    mrlg_show(MRLG_SHOW_FRACTION, x->stroke_margin));
		if (x->stroke_margin > 0 && plot_panel_add_vline(p,
		    mrlg_show(MRLG_SHOW_LENGTH, ct->s_margin), NULL, label,
		    cause) != 0)
			goto fail;
		snprintf(label, sizeof label, "(<i>n</i><sub>limit</sub> − <i>L</i>) <i>W g</i> = "
		    "%.4g kN", mrlg_show(MRLG_SHOW_FORCE, ct->F_limit));
		if (plot_panel_add_hline(p, mrlg_show(MRLG_SHOW_FORCE, ct->F_limit), NULL, label,
		    cause) != 0)
			goto fail;
	}
	snprintf(caption, sizeof caption, "<b>Certification (%s):</b> strut force against stroke "
	    "in the drop cases with the case's valve, powered (a) and at zero field (b); the "
	    "limit drop thick.  Vertical lines: the usable stroke and the stroke that leaves the "
	    "required margin; horizontal: the ground force (<i>n</i><sub>limit</sub> − "
	    "<i>L</i>) <i>W g</i> at which the limit drop would reach <i>n</i><sub>limit</sub> = "
	    "%.3g (the strut force is the tyre force less the wheel's inertia).",
	    x->basis, x->n_limit);
	return plot_figure_finish(out, caption, cause);
fail:
	plot_figure_free(*out);
	*out = NULL;
	return -1;
}

size_t
cert_landings(const struct report_run *r, struct figure_landing *out)
{
	const struct mrlg_cert *ct = &r->f.cert;
	struct mrlg_strut st;
	size_t i;

	mrlg_case_strut(&r->c, &r->rv.runs[r->rv.worst_final].valve, &st);
	for (i = 0; i < ct->n && i < FIGURE_LANDINGS_MAX; i++) {
		case_name(&ct->cases[i], 0, out[i].name, sizeof out[i].name);
		out[i].ok = !ct->cases[i].bottoms;
		mrlg_landing_metrics(&st, &ct->cases[i].ip, &ct->cases[i].res,
		    ct->cases[i].bottoms, &out[i].m);
	}
	return i;
}

static double g_tau(const struct mrlg_cert_case *k) { return mrlg_show(MRLG_SHOW_STRESS,
    k->ip.tau_y); }
static double g_h(const struct mrlg_cert_case *k) { return mrlg_show(MRLG_SHOW_LENGTH, k->h); }
static double g_h_in(const struct mrlg_cert_case *k) { return k->h / IN; }
static double g_v(const struct mrlg_cert_case *k) { return k->vsink; }
static double g_v_fps(const struct mrlg_cert_case *k) { return k->vsink / FT; }
static double g_L(const struct mrlg_cert_case *k) { return k->L; }
static double g_W(const struct mrlg_cert_case *k) { return k->W; }
static double g_We(const struct mrlg_cert_case *k) { return k->We; }
static double g_d(const struct mrlg_cert_case *k) { return mrlg_show(MRLG_SHOW_LENGTH, k->d); }
static double g_Fs(const struct mrlg_cert_case *k) { return mrlg_show(MRLG_SHOW_FORCE,
    k->res.Fs_max); }
static double g_Ft(const struct mrlg_cert_case *k) { return mrlg_show(MRLG_SHOW_FORCE,
    k->res.Ft_max); }
static double g_ngr(const struct mrlg_cert_case *k) { return k->n_gr; }
static double g_n(const struct mrlg_cert_case *k) { return k->n; }
static double g_s(const struct mrlg_cert_case *k) { return mrlg_show(MRLG_SHOW_LENGTH,
    k->res.s_max); }
static double g_margin(const struct mrlg_cert_case *k) { return mrlg_show(MRLG_SHOW_FRACTION,
    k->margin); }
static double g_eta(const struct mrlg_cert_case *k) { return k->res.eta; }
static double g_Eabs(const struct mrlg_cert_case *k) { return k->res.E_absorbed; }
static double g_Ediss(const struct mrlg_cert_case *k) { return k->res.E_dissipated; }

static const struct cert_row cert_table[] = {
	{ "Yield stress τ<sub>y</sub>", "yield stress tau_y", "kPa", g_tau },
	{ "Drop height <i>h</i>", "drop height h", "mm", g_h },
	{ "Drop height <i>h</i>", "drop height h", "in", g_h_in },
	{ "Sink speed <i>V</i><sub>sink</sub>", "sink speed Vsink", "m/s", g_v },
	{ "Sink speed <i>V</i><sub>sink</sub>", "sink speed Vsink", "ft/s", g_v_fps },
	{ "Lift ratio <i>L</i>", "lift ratio L", "-", g_L },
	{ "Unit mass <i>W</i>", "unit mass W", "kg", g_W },
	{ "Drop-rig mass <i>W</i><sub>e</sub>", "drop-rig mass We", "kg", g_We },
	{ "Travel <i>d</i>", "travel d", "mm", g_d },
	{ "Peak strut force <i>F</i><sub>s</sub>", "peak strut force Fs", "kN", g_Fs },
	{ "Peak tyre force <i>F</i><sub>t</sub>", "peak tyre force Ft", "kN", g_Ft },
	{ "Ground-reaction factor <i>n</i><sub>gr</sub>", "ground-reaction factor n_gr", "-",
	  g_ngr },
	{ "Inertia load factor <i>n</i>", "inertia load factor n", "-", g_n },
	{ "Stroke", "stroke", "mm", g_s },
	{ "Stroke margin left", "stroke margin left", "%", g_margin },
	{ "Efficiency η", "efficiency eta", "-", g_eta },
	{ "Energy absorbed", "energy absorbed", "J", g_Eabs },
	{ "Energy dissipated", "energy dissipated", "J", g_Ediss },
};

const struct cert_row *
cert_rows(size_t *n)
{
	*n = sizeof cert_table / sizeof cert_table[0];
	return cert_table;
}

void
cert_case_name(const struct mrlg_cert_case *k, char *buf, size_t size)
{
	case_name(k, 0, buf, size);
}

/* A row of text cells: what, unit, then text(case) per case. */
static int
text_row(struct page_table *t, const struct report_run *r, const char *what,
    void (*text)(const struct report_run *, const struct mrlg_cert_case *, char *, size_t),
    char **cause)
{
	const struct mrlg_cert *ct = &r->f.cert;
	const char *cells[2 + MRLG_CERT_CASES_MAX] = { what, "" };
	char buf[MRLG_CERT_CASES_MAX][96];
	size_t i;

	for (i = 0; i < ct->n; i++) {
		text(r, &ct->cases[i], buf[i], sizeof buf[i]);
		cells[2 + i] = buf[i];
	}
	return page_table_add_row(t, cells, cause);
}

static void
t_rule(const struct report_run *r, const struct mrlg_cert_case *k, char *b, size_t n)
{
	(void)r;
	snprintf(b, n, "%s", k->rule);
}

static void
t_bottoms(const struct report_run *r, const struct mrlg_cert_case *k, char *b, size_t n)
{
	(void)r;
	snprintf(b, n, "%s", k->bottoms ? "<b>yes</b>" : "no");
}

static void
t_verdict(const struct report_run *r, const struct mrlg_cert_case *k, char *b, size_t n)
{
	enum mrlg_verdict v = cert_case_verdict(r, k);

	snprintf(b, n, v == MRLG_MET ? "%s" : "<b>%s</b>", mrlg_verdict_name(v));
}

enum mrlg_verdict
cert_case_verdict(const struct report_run *r, const struct mrlg_cert_case *k)
{
	return mrlg_requirements_case_verdict(r->f.req, r->f.n_req, (int)(k - r->f.cert.cases));
}

/* A row of numbers: row q of cert_table. */
static int
number_row(struct page_table *t, const struct report_run *r, const struct cert_row *q,
    char **cause)
{
	const struct mrlg_cert *ct = &r->f.cert;
	const char *cells[2 + MRLG_CERT_CASES_MAX] = { q->markup, q->unit };
	char buf[MRLG_CERT_CASES_MAX][32];
	size_t i;

	for (i = 0; i < ct->n; i++) {
		snprintf(buf[i], sizeof buf[i], "%.4g", q->get(&ct->cases[i]));
		cells[2 + i] = buf[i];
	}
	return page_table_add_row(t, cells, cause);
}

int
cert_page(struct page_doc *d, const struct report_run *r, char **cause)
{
	const struct mrlg_cert *ct = &r->f.cert;
	const struct mrlg_case_cert *x = &r->c.cert;
	struct page_table *t;
	char para[1024], head[64];
	double ws_psf = ct->wing_loading / r->c.g / (LB / (FT * FT));
	size_t i;
	int rc = -1;

	if (!cert_applies(r))
		return 0;
	if (page_doc_new_page(d, cause) != 0 ||
	    page_doc_heading(d, 1, "Certification drop cases", cause) != 0)
		return -1;
	snprintf(para, sizeof para, "Basis <b>%s</b>%s. Landing mass <i>W</i> = %.4g kg on "
	    "<i>S</i> = %.4g m<sup>2</sup>: <i>W</i>/<i>S</i> = %.4g kg/m<sup>2</sup> (%.4g "
	    "lb/ft<sup>2</sup>); unit mass %.4g kg; <i>n</i><sub>limit</sub> = %.3g; required "
	    "stroke margin %.3g %% and efficiency %.3g at the limit drop.", x->basis,
	    ct->basis == MRLG_CERT_FAR23 ? " (14 CFR 23 before amendment 23-64, CS-23)" :
	    " (14 CFR 25)", x->mass, x->wing_area, ct->wing_loading / r->c.g, ws_psf,
	    x->unit_mass, x->n_limit, mrlg_show(MRLG_SHOW_FRACTION, x->stroke_margin),
	    x->efficiency_min);
	if (ct->basis == MRLG_CERT_FAR23)
		snprintf(para + strlen(para), sizeof para - strlen(para), " 23.473(d)'s design "
		    "sink speed 4.4 (<i>W</i>/<i>S</i>)<sup>¼</sup> = %.3g ft/s (%.3g m/s) for "
		    "comparison with the limit drop's.", ct->v_design / FT, ct->v_design);
	if (page_doc_paragraph(d, para, cause) != 0)
		return -1;
	if ((t = page_table_new(2 + ct->n, cause)) == NULL)
		return -1;
	if (page_table_set_column(t, 0, "Quantity", TEXT_LEFT, cause) != 0 ||
	    page_table_set_column(t, 1, "Unit", TEXT_LEFT, cause) != 0)
		goto out;
	for (i = 0; i < ct->n; i++) {
		case_name(&ct->cases[i], 1, head, sizeof head);
		if (page_table_set_column(t, 2 + i, head, TEXT_RIGHT, cause) != 0)
			goto out;
	}
	if (text_row(t, r, "Rule", t_rule, cause) != 0)
		goto out;
	for (i = 0; i < sizeof cert_table / sizeof cert_table[0]; i++)
		if (number_row(t, r, &cert_table[i], cause) != 0)
			goto out;
	if (text_row(t, r, "Bottoms", t_bottoms, cause) != 0 ||
	    text_row(t, r, "Verdict", t_verdict, cause) != 0)
		goto out;
	if (page_doc_table(d, t, cause) != 0)
		goto out;
	rc = page_doc_paragraph(d, "<i>W</i><sub>e</sub> = <i>W</i> [<i>h</i> + (1 − <i>L</i>) "
	    "<i>d</i>] / (<i>h</i> + <i>d</i>) (23.725(b)) is the mass of a drop-rig test without "
	    "lift that reproduces each case; <i>d</i> is the drop mass's largest travel (tyre "
	    "deflection plus axle travel); <i>n</i><sub>gr</sub> = max <i>F</i><sub>t</sub> / "
	    "(<i>W g</i>), <i>n</i> = <i>n</i><sub>gr</sub> + <i>L</i> (23.725(f)). A case's "
	    "verdict is the worst of its requirements on the requirements page.", cause);
out:
	page_table_free(t);
	return rc;
}
