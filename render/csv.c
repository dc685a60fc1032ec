/* csv.c - tables as comma-separated values. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "csv.h"
#include "error.h"
#include "tables.h"

#define MAX_Q 256

/* One field, quoted when it holds a comma, quote or line end. */
static void
field(FILE *fp, const char *s, int last)
{
	const char *p;

	if (strpbrk(s, ",\"\n\r") == NULL) {
		fputs(s, fp);
	} else {
		fputc('"', fp);
		for (p = s; *p; p++) {
			if (*p == '"')
				fputc('"', fp);
			fputc(*p, fp);
		}
		fputc('"', fp);
	}
	fputc(last ? '\n' : ',', fp);
}

/* A number as the shortest text that reads back to the same double (at
 * most 17 significant digits); empty when not finite. */
static void
num(FILE *fp, double v, int last)
{
	char buf[32];
	int digits;

	if (isfinite(v)) {
		for (digits = 1; digits < 17; digits++) {
			snprintf(buf, sizeof buf, "%.*g", digits, v);
			if (strtod(buf, NULL) == v)
				break;
		}
		/* A whole number as one, 3120 rather than 3.12e+03. */
		if (v == floor(v) && fabs(v) < 1e15)
			snprintf(buf, sizeof buf, "%.0f", v);
		else
			snprintf(buf, sizeof buf, "%.*g", digits, v);
		fputs(buf, fp);
	}
	fputc(last ? '\n' : ',', fp);
}

/* The shortest text that reads back as v (a swept value: "0.56", as typed). */
static void
num_short(FILE *fp, double v)
{
	char buf[32], best[32] = "";
	int digits;

	/* The fewest digits, without an exponent if some form without one reads back. */
	for (digits = 1; digits <= 17; digits++) {
		snprintf(buf, sizeof buf, "%.*g", digits, v);
		if (strtod(buf, NULL) != v)
			continue;
		if (best[0] == '\0')
			strcpy(best, buf);
		if (strchr(buf, 'e') == NULL) {
			strcpy(best, buf);
			break;
		}
	}
	fprintf(fp, "%s,", best);
}

static const char *
si(const char *u)
{
	return strcmp(u, "1") == 0 ? "-" : u;
}

static void
summary(FILE *fp, const struct report_run *r)
{
	struct mrlg_quantity q[MAX_Q];
	size_t n = mrlg_flow_quantities(&r->f, q, MAX_Q), i;

	fputs("key,quantity,value,unit\n", fp);
	for (i = 0; i < n && i < MAX_Q; i++) {
		field(fp, q[i].key, 0);
		field(fp, q[i].label, 0);
		num(fp, q[i].value, 0);
		field(fp, si(q[i].unit), 1);
	}
}

static void
table1(FILE *fp, const struct report_run *r)
{
	const struct mrlg_key *keys;
	char key[80], sym[64], value[512], unit[64], source[160];
	size_t n, i;

	keys = mrlg_case_keys(&n);
	fputs("key,parameter,symbol,value,unit,SI unit,source\n", fp);
	for (i = 0; i < n; i++) {
		snprintf(key, sizeof key, "%s.%s", keys[i].section, keys[i].name);
		markup_plain(keys[i].symbol, sym, sizeof sym);
		table1_value(&r->f, &keys[i], value, sizeof value, unit, sizeof unit);
		table1_source(&r->f, i, source, sizeof source);
		field(fp, key, 0);
		field(fp, keys[i].help, 0);
		field(fp, sym, 0);
		field(fp, value, 0);
		field(fp, unit, 0);
		field(fp, si(keys[i].unit), 0);
		field(fp, source, 1);
	}
}

static void
table2(FILE *fp, const struct report_run *r)
{
	struct table2_row rows[TABLE2_MAX];
	size_t n = table2_rows(&r->f, rows), i;
	char label[160], sym[32];

	fputs("parameter,symbol,value,unit,limit,status,summary key\n", fp);
	for (i = 0; i < n; i++) {
		markup_plain(rows[i].q->title, label, sizeof label);
		markup_plain(rows[i].q->symbol, sym, sizeof sym);
		field(fp, label, 0);
		field(fp, sym, 0);
		num(fp, rows[i].value, 0);
		field(fp, mrlg_qty_unit_text(rows[i].q), 0);
		field(fp, rows[i].limit, 0);
		field(fp, table2_status(&rows[i]), 0);
		field(fp, rows[i].key, 1);
	}
}

/* The Figure 8 grid: gap, stages, wraps, then the indicators of the
 * engine's grid, each limit's verdict after its value. */
static void
fig8(FILE *fp, const struct report_run *r)
{
	const struct mrlg_sweep *s = &r->f.sweep;
	const struct mrlg_design *d;
	const struct mrlg_qty *q, *t;
	struct mrlg_limits lim;
	char head[64];
	size_t i, k, n;

	t = mrlg_qty_design(&n);
	mrlg_flow_limits(&r->f, &lim);
	for (k = 0; k < 3; k++) {
		mrlg_qty_heading(mrlg_qty_find(t, n, k == 0 ? "gap" : k == 1 ? "stages" : "wraps"),
		    head, sizeof head);
		field(fp, head, 0);
	}
	fputs("feasible,", fp);
	for (k = 0; k < MRLG_GRID_COLUMNS; k++) {
		q = mrlg_qty_grid(k);
		mrlg_qty_heading(q, head, sizeof head);
		field(fp, head, 0);
		if (q->limit != MRLG_LIMIT_NONE && q->limit != MRLG_LIMIT_DP) {
			snprintf(head, sizeof head, "%s verdict", q->column);
			field(fp, head, 0);
		}
	}
	fputs("admissible,chosen\n", fp);
	for (i = 0; i < s->n; i++) {
		d = &s->rows[i];
		num(fp, mrlg_qty_shown(mrlg_qty_find(t, n, "gap"), d->geo.h), 0);
		fprintf(fp, "%d,%d,%d,", d->geo.stages, d->geo.wraps, d->feasible);
		for (k = 0; k < MRLG_GRID_COLUMNS; k++) {
			q = mrlg_qty_grid(k);
			num(fp, mrlg_qty_shown(q, mrlg_qty_indicator(q, d)), 0);
			if (q->limit != MRLG_LIMIT_NONE && q->limit != MRLG_LIMIT_DP)
				field(fp, d->feasible ? mrlg_verdict_name(mrlg_qty_judge(q, d, &lim)) :
				    "", 0);
		}
		fprintf(fp, "%d,%d\n", d->admissible, d->geo.stages == r->f.sel_stages &&
		    d->geo.wraps == r->f.sel_wraps);
	}
}

/* A heading in SI: "Fs (N)". */
static void
si_heading(FILE *fp, const struct mrlg_qty *q, int last)
{
	char head[64];

	snprintf(head, sizeof head, "%s (%s)", q->column, si(q->unit));
	field(fp, head, last);
}

/* One row per impact run: the run's inputs, then the engine's impact metrics. */
static void
metrics(FILE *fp, const struct report_run *r)
{
	const struct mrlg_review *rv = &r->rv;
	const struct mrlg_review_run *x;
	const struct mrlg_qty *t;
	char head[64];
	size_t i, k, n;

	t = mrlg_qty_impact(&n);
	fputs("case,ok,mp (kg),Vsink (m/s),L (N),tau_y (kPa),gap (mm),", fp);
	for (k = 0; k < n; k++) {
		mrlg_qty_heading(&t[k], head, sizeof head);
		field(fp, head, 0);
	}
	fputs("why\n", fp);
	for (i = 0; i < rv->n; i++) {
		x = &rv->runs[i];
		field(fp, x->name, 0);
		fprintf(fp, "%d,", x->ok);
		num(fp, x->ip.mp, 0);
		num(fp, x->ip.vsink, 0);
		num(fp, x->ip.lift, 0);
		num(fp, mrlg_show(MRLG_SHOW_STRESS, x->ip.tau_y), 0);
		num(fp, mrlg_show(MRLG_SHOW_LENGTH, x->valve.h), 0);
		for (k = 0; k < n; k++)
			num(fp, mrlg_qty_shown(&t[k], mrlg_qty_si(&t[k], x->res)), 0);
		field(fp, x->ok ? "" : x->why, 1);
	}
}

/* The time series of runs [first, first + n), one block of rows per run, SI. */
static void
series_rows(FILE *fp, const struct mrlg_review *rv, size_t first, size_t n)
{
	const struct mrlg_qty *t;
	size_t i, k, j, nq;

	t = mrlg_qty_sample(&nq);
	fputs("case,", fp);
	for (j = 0; j < nq; j++)
		si_heading(fp, &t[j], j + 1 == nq);
	for (i = first; i < first + n; i++) {
		for (k = 0; k < rv->runs[i].res->n; k++) {
			field(fp, rv->runs[i].name, 0);
			for (j = 0; j < nq; j++)
				num(fp, mrlg_qty_si(&t[j], &rv->runs[i].res->series[k]), j + 1 == nq);
		}
	}
}

/* Every run's time series. */
static void
series(FILE *fp, const struct report_run *r)
{
	series_rows(fp, &r->rv, 0, r->rv.n);
}

/* The worst case with the case's valve: the landing the design is judged on. */
static void
worst(FILE *fp, const struct report_run *r)
{
	series_rows(fp, &r->rv, r->rv.worst_final, 1);
}

/* The engine's verdicts, one row each. */
static void
requirements(FILE *fp, const struct report_run *r)
{
	const struct mrlg_requirement *q;
	size_t i;

	fputs("id,kind,requirement,value,sense,limit,margin,unit,verdict,found\n", fp);
	for (i = 0; i < r->f.n_req; i++) {
		q = &r->f.req[i];
		field(fp, q->id, 0);
		field(fp, mrlg_req_kind_name(q->kind), 0);
		field(fp, q->statement, 0);
		num(fp, q->has_value ? q->value : NAN, 0);
		field(fp, q->has_value ? q->sense : "", 0);
		num(fp, q->has_value ? q->limit : NAN, 0);
		num(fp, q->has_value ? q->margin : NAN, 0);
		field(fp, q->has_value ? si(q->unit) : "", 0);
		field(fp, mrlg_verdict_name(q->verdict), 0);
		field(fp, q->detail, 1);
	}
}

/* The drop cases of the certification basis, one row each. */
static void
certification(FILE *fp, const struct report_run *r)
{
	const struct mrlg_cert *ct = &r->f.cert;
	const struct mrlg_cert_case *k;
	size_t i;

	fputs("case,rule,fail-safe,tau_y (Pa),drop height (m),sink speed (m/s),lift ratio (-),"
	    "unit mass (kg),travel d (m),effective mass (kg),Fs max (N),t at Fs max (s),"
	    "Ft max (N),n_gr (-),n (-),stroke max (m),usable stroke (m),stroke margin (-),"
	    "efficiency (-),E absorbed (J),E dissipated (J),bottoms,why\n", fp);
	for (i = 0; i < ct->n; i++) {
		k = &ct->cases[i];
		field(fp, k->name, 0);
		field(fp, k->rule, 0);
		fprintf(fp, "%d,", k->failsafe);
		num(fp, k->ip.tau_y, 0);
		num(fp, k->h, 0);
		num(fp, k->vsink, 0);
		num(fp, k->L, 0);
		num(fp, k->W, 0);
		num(fp, k->d, 0);
		num(fp, k->We, 0);
		num(fp, k->res.Fs_max, 0);
		num(fp, k->res.t_Fs_max, 0);
		num(fp, k->res.Ft_max, 0);
		num(fp, k->n_gr, 0);
		num(fp, k->n, 0);
		num(fp, k->res.s_max, 0);
		num(fp, k->stroke, 0);
		num(fp, k->margin, 0);
		num(fp, k->res.eta, 0);
		num(fp, k->res.E_absorbed, 0);
		num(fp, k->res.E_dissipated, 0);
		fprintf(fp, "%d,", k->bottoms);
		field(fp, k->bottoms ? k->why : "", 1);
	}
}

/* A number after a comma; the comma alone when not finite. */
static void
then_num(FILE *fp, double v)
{
	fputc(',', fp);
	if (isfinite(v))
		fprintf(fp, "%.17g", v);
}

/* The measured tests as compared: the rows within the simulated run, each
 * quantity measured beside the simulation (and the fit's, after --fit). */
static void
measured(FILE *fp, const struct report_run *r)
{
	const struct mrlg_validation *v = r->f.val, *fv = r->f.fitval;
	int used[MRLG_MQ_N] = { 0 }, i, q;
	size_t k;

	for (i = 0; i < v->n; i++)
		for (q = 0; q < MRLG_MQ_N; q++)
			used[q] |= v->test[i].m.v[q] != NULL;
	fputs("test,file,t (s),t from touchdown (s)", fp);
	for (q = 0; q < MRLG_MQ_N; q++) {
		if (!used[q])
			continue;
		fprintf(fp, ",%s measured (%s),%s simulated (%s)", mrlg_mq_name(q),
		    mrlg_mq_unit(q), mrlg_mq_name(q), mrlg_mq_unit(q));
		if (fv != NULL)
			fprintf(fp, ",%s fitted (%s)", mrlg_mq_name(q), mrlg_mq_unit(q));
	}
	fputc('\n', fp);
	for (i = 0; i < v->n; i++) {
		const struct mrlg_test *t = &v->test[i];

		for (k = t->i0; k < t->i1; k++) {
			fprintf(fp, "%d,", i + 1);
			field(fp, t->m.file, 0);
			fprintf(fp, "%.17g", t->m.t[k]);
			then_num(fp, t->m.t[k] - t->offset);
			for (q = 0; q < MRLG_MQ_N; q++) {
				if (!used[q])
					continue;
				if (t->m.v[q] == NULL) {
					fputs(fv != NULL ? ",,," : ",,", fp);
					continue;
				}
				then_num(fp, t->m.v[q][k]);
				then_num(fp, t->sim[q][k]);
				if (fv != NULL)
					then_num(fp, fv->test[i].sim[q][k]);
			}
			fputc('\n', fp);
		}
	}
}

/* Every landing of the envelope: one row per point and strategy, the
 * points in the order of the engine's grid (sink speed fastest). */
static void
envelope(FILE *fp, const struct report_run *r)
{
	const struct mrlg_envelope *e = &r->f.control.env;
	struct mrlg_envelope_cell x = { .e = e };
	const struct mrlg_qty *t;
	char head[64];
	size_t k, n;

	t = mrlg_qty_envelope(&n);
	fputs("strategy,", fp);
	for (k = 0; k < n; k++) {
		mrlg_qty_heading(&t[k], head, sizeof head);
		field(fp, head, k + 1 == n);
	}
	for (x.im = 0; x.im < e->n_m; x.im++)
		for (x.iv = 0; x.iv < e->n_v; x.iv++)
			for (x.k = 0; x.k < MRLG_CONTROL_NSTRATEGIES; x.k++) {
				field(fp, mrlg_control_strategy_name(x.k), 0);
				for (k = 0; k < n; k++)
					num(fp, mrlg_qty_shown(&t[k], mrlg_qty_si(&t[k], &x)),
					    k + 1 == n);
			}
}

/* The coil-speed study: the plateau law at the worst case, one row per
 * factor on the coil's inductance. */
static void
coil_speed(FILE *fp, const struct report_run *r)
{
	struct mrlg_coil_speed_row x = { .cs = &r->f.control };
	const struct mrlg_qty *t;
	char head[64];
	size_t k, n;

	t = mrlg_qty_coil_speed(&n);
	for (k = 0; k < n; k++) {
		mrlg_qty_heading(&t[k], head, sizeof head);
		field(fp, head, k + 1 == n);
	}
	for (x.i = 0; x.i < MRLG_STUDY_N_L; x.i++)
		for (k = 0; k < n; k++)
			num(fp, mrlg_qty_shown(&t[k], mrlg_qty_si(&t[k], &x)), k + 1 == n);
}

static const struct { enum csv_data what; const char *name; void (*write)(FILE *,
    const struct report_run *); } csv_table[] = {
	{ CSV_SUMMARY, "summary", summary },
	{ CSV_TABLE1, "table1", table1 },
	{ CSV_TABLE2, "table2", table2 },
	{ CSV_FIG8, "fig8", fig8 },
	{ CSV_METRICS, "metrics", metrics },
	{ CSV_SERIES, "series", series },
	{ CSV_WORST, "worst", worst },
	{ CSV_REQUIREMENTS, "requirements", requirements },
	{ CSV_CERTIFICATION, "certification", certification },
	{ CSV_MEASURED, "measured", measured },
	{ CSV_ENVELOPE, "envelope", envelope },
	{ CSV_COIL_SPEED, "coil_speed", coil_speed },
};

const char *
csv_data_name(enum csv_data what)
{
	size_t i;

	for (i = 0; i < sizeof csv_table / sizeof csv_table[0]; i++)
		if (csv_table[i].what == what)
			return csv_table[i].name;
	return "all";
}

int
csv_data_find(const char *name, enum csv_data *what)
{
	size_t i;

	for (i = 0; i < sizeof csv_table / sizeof csv_table[0]; i++) {
		if (strcasecmp(csv_table[i].name, name) == 0) {
			*what = csv_table[i].what;
			return 0;
		}
	}
	return -1;
}

const char *
csv_data_name_at(size_t i)
{
	return i < sizeof csv_table / sizeof csv_table[0] ? csv_table[i].name : NULL;
}

/* A table of the landing envelope's study. */
static int
csv_envelope(enum csv_data what)
{
	return what == CSV_ENVELOPE || what == CSV_COIL_SPEED;
}

size_t
csv_tables(const struct report_run *r, enum csv_data *out, size_t max)
{
	size_t i, n = 0;

	for (i = 0; i < sizeof csv_table / sizeof csv_table[0] && n < max; i++)
		/* The worst case is in the series already. */
		if (csv_table[i].what != CSV_WORST && (r->impacts ||
		    (csv_table[i].what != CSV_METRICS && csv_table[i].what != CSV_SERIES)) &&
		    (csv_table[i].what != CSV_CERTIFICATION || r->f.cert.basis != MRLG_CERT_NONE) &&
		    (csv_table[i].what != CSV_MEASURED || r->f.val != NULL) &&
		    (!csv_envelope(csv_table[i].what) || r->f.control.have_envelope))
			out[n++] = csv_table[i].what;
	return n;
}

int
csv_write(FILE *fp, const struct report_run *r, enum csv_data what, char **cause)
{
	size_t i;

	if (!r->impacts && (what == CSV_METRICS || what == CSV_SERIES || what == CSV_WORST))
		return mrlg_error(cause, "--data %s: no impacts were run", csv_data_name(what));
	if (what == CSV_CERTIFICATION && r->f.cert.basis == MRLG_CERT_NONE)
		return mrlg_error(cause, "--data certification: the case has no certification "
		    "basis (certification.basis = none)");
	if (csv_envelope(what) && !r->f.control.have_envelope)
		return mrlg_error(cause, "--data %s: the landing envelope was not run "
		    "(--no-envelope)", csv_data_name(what));
	if (what == CSV_MEASURED && r->f.val == NULL)
		return mrlg_error(cause, "--data measured: the case has no [measurement] "
		    "(measurement.file)");
	for (i = 0; i < sizeof csv_table / sizeof csv_table[0]; i++) {
		if (csv_table[i].what == what) {
			csv_table[i].write(fp, r);
			return ferror(fp) ? mrlg_error(cause, "write error") : 0;
		}
	}
	return mrlg_error(cause, "--data %s is not available yet", csv_data_name(what));
}

int
csv_write_sweep(FILE *fp, const struct sweep_table *t, char **cause)
{
	size_t i, j;

	fprintf(fp, "%s (%s)", t->key, si(t->key_unit));
	for (j = 0; j < t->ncols; j++)
		fprintf(fp, ",%s (%s)", t->col_key[j], si(t->col_unit[j]));
	fputs(",status\n", fp);
	for (i = 0; i < t->npoints; i++) {
		num_short(fp, t->x[i]);
		for (j = 0; j < t->ncols; j++)
			num(fp, t->v[i * t->ncols + j], 0);
		field(fp, t->status[i], 1);
	}
	return ferror(fp) ? mrlg_error(cause, "write error") : 0;
}
