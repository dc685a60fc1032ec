/* tables.c - Table 2 from the engine's named results. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tables.h"

#define MAX_Q 256

double
summary_value(const struct mrlg_flow *f, const char *key)
{
	struct mrlg_quantity q[MAX_Q];
	size_t n = mrlg_flow_quantities(f, q, MAX_Q), i;

	for (i = 0; i < n && i < MAX_Q; i++)
		if (strcmp(q[i].key, key) == 0)
			return q[i].value;
	return NAN;
}

const char *
limit_word(enum limit_status s)
{
	switch (s) {
	case LIMIT_MET:
		return "met";
	case LIMIT_NOT_MET:
		return "NOT MET";
	case LIMIT_SHORT_TIME:
		return "short-time only";
	default:
		return "";
	}
}

/* Rows in the order of the seed's Table 2: label, symbol, plain, unit, key, scale. */
static const struct {
	const char *label, *symbol, *plain, *unit, *key;
	double scale;
	int is_int;
} t2[] = {
	{ "Length of 1 valve (stage)", "<i>l</i>/<i>n</i>", "l/n", "mm", "valve.stage_length", 1e3, 0 },
	{ "Stage number", "<i>n</i>", "n", "-", "valve.stages", 1, 1 },
	{ "Wrap number", "", "", "-", "valve.wraps", 1, 1 },
	{ "Valve gap height", "<i>h</i>", "h", "mm", "valve.gap", 1e3, 0 },
	{ "Bobbin core radius", "<i>t</i><sub>a</sub>", "ta", "mm", "valve.ta", 1e3, 0 },
	{ "Flange height", "<i>t</i><sub>b</sub>", "tb", "mm", "valve.tb", 1e3, 0 },
	{ "Coil width", "<i>w</i><sub>c</sub>", "wc", "mm", "valve.wc", 1e3, 0 },
	{ "Mean valve diameter", "<i>d</i>", "d", "mm", "valve.d", 1e3, 0 },
	{ "Valve diameter", "<i>D</i>", "D", "mm", "valve.D", 1e3, 0 },
	{ "Number of turns per stage", "<i>N</i>", "N", "-", "valve.turns", 1, 1 },
	{ "Dimensionless valve length", "α", "alpha", "-", "valve.alpha", 1, 0 },
	{ "Flux density in the steel", "<i>B</i><sub>s</sub>", "Bs", "T", "valve.Bs", 1, 0 },
	{ "Current to achieve τ<sub>y,max</sub>", "<i>I</i>", "I", "A", "valve.current", 1, 0 },
	{ "Power to achieve τ<sub>y,max</sub>", "<i>P</i>", "P", "W", "valve.power", 1, 0 },
	{ "Coil resistance, stages in series", "<i>R</i>", "R", "Ω", "valve.resistance", 1, 0 },
	{ "Supply voltage, stages in series", "<i>V</i>", "V", "V", "valve.voltage_series", 1, 0 },
	{ "Supply voltage, stages in parallel", "<i>V</i><sub>par</sub>", "Vpar", "V", "valve.voltage_parallel", 1, 0 },
	{ "Maximum pressure drop at <i>Q</i><sub>max</sub>", "Δ<i>P</i><sub>max</sub>", "dPmax", "MPa", "valve.dp_max", 1e-6, 0 },
	{ "Zero-field pressure drop at <i>Q</i><sub>max</sub>", "Δ<i>P</i><sub>0</sub>", "dP0", "MPa", "valve.dp0", 1e-6, 0 },
	{ "Control ratio (Eq. 7)", "λ", "lambda", "-", "valve.control_ratio", 1, 0 },
	{ "Reynolds number (Eq. 8)", "<i>Re</i>", "Re", "-", "valve.reynolds", 1, 0 },
	{ "Time constant", "τ", "tau", "ms", "valve.time_constant", 1e3, 0 },
};

size_t
table2_rows(const struct mrlg_flow *f, struct table2_row *rows)
{
	const struct mrlg_design *d = &f->valve;
	const struct mrlg_case *c = &f->c;
	size_t i, n = sizeof t2 / sizeof t2[0];
	struct table2_row *r;

	for (i = 0; i < n && i < TABLE2_MAX; i++) {
		r = &rows[i];
		memset(r, 0, sizeof *r);
		r->label = t2[i].label;
		r->symbol = t2[i].symbol;
		r->plain = t2[i].plain;
		r->unit = t2[i].unit;
		r->key = t2[i].key;
		r->si = summary_value(f, t2[i].key);
		r->value = r->si * t2[i].scale;
		r->is_int = t2[i].is_int;
		r->status = LIMIT_NONE;
		if (strcmp(r->key, "valve.Bs") == 0) {
			snprintf(r->limit, sizeof r->limit, "&lt; %.3g T", c->Bs_max);
			r->status = d->Bs_ok ? LIMIT_MET : LIMIT_NOT_MET;
		} else if (strcmp(r->key, "valve.current") == 0) {
			snprintf(r->limit, sizeof r->limit, "≤ %.3g A (short-time %.3g A)",
			    c->I_rating, c->I_short);
			r->status = d->current == MRLG_CURRENT_RATED ? LIMIT_MET :
			    d->current == MRLG_CURRENT_SHORT_TIME ? LIMIT_SHORT_TIME : LIMIT_NOT_MET;
		} else if (strcmp(r->key, "valve.dp_max") == 0) {
			snprintf(r->limit, sizeof r->limit, "%.3g MPa ± %g %%", f->dP_target * 1e-6,
			    REVIEW_TOLERANCE * 100);
			r->status = fabs(d->dp_max - f->dP_target) <= REVIEW_TOLERANCE * f->dP_target ?
			    LIMIT_MET : LIMIT_NOT_MET;
		} else if (strcmp(r->key, "valve.reynolds") == 0) {
			snprintf(r->limit, sizeof r->limit, "&lt; %.4g", c->Re_max);
			r->status = d->Re_ok ? LIMIT_MET : LIMIT_NOT_MET;
		}
	}
	return i;
}

void
markup_plain(const char *in, char *out, size_t size)
{
	static const struct { const char *ent; char c; } ents[] = {
		{ "&amp;", '&' }, { "&lt;", '<' }, { "&gt;", '>' }, { "&quot;", '"' },
	};
	size_t o = 0, i;
	int tag = 0, done;

	for (; *in != '\0' && o + 1 < size; in++) {
		if (*in == '<') {
			tag = 1;
		} else if (*in == '>') {
			tag = 0;
		} else if (!tag) {
			for (done = 0, i = 0; i < sizeof ents / sizeof ents[0]; i++) {
				if (strncmp(in, ents[i].ent, strlen(ents[i].ent)) == 0) {
					out[o++] = ents[i].c;
					in += strlen(ents[i].ent) - 1;
					done = 1;
					break;
				}
			}
			if (!done)
				out[o++] = *in;
		}
	}
	out[o] = '\0';
}

void
unit_markup(const char *unit, char *out, size_t size)
{
	size_t o = 0;
	const char *p;

	out[0] = '\0';
	if (unit[0] == '\0' || strcmp(unit, "1") == 0) {
		snprintf(out, size, "-");
		return;
	}
	for (p = unit; *p != '\0' && o + 16 < size; p++) {
		if (strncmp(p, "ohm", 3) == 0) {
			o += (size_t)snprintf(out + o, size - o, "Ω");
			p += 2;
		} else if (*p >= '0' && *p <= '9' && p > unit &&
		    ((p[-1] >= 'a' && p[-1] <= 'z') || (p[-1] >= 'A' && p[-1] <= 'Z'))) {
			o += (size_t)snprintf(out + o, size - o, "<sup>%c</sup>", *p);
		} else {
			out[o++] = *p;
			out[o] = '\0';
		}
	}
}

void
table1_value(const struct mrlg_case *c, const struct mrlg_key *k, char *value, size_t vsize,
    char *unit, size_t usize)
{
	char buf[512], *sp;

	mrlg_case_format(c, k, buf, sizeof buf);
	unit[0] = '\0';
	if (k->kind == MRLG_KEY_REAL && (sp = strchr(buf, ' ')) != NULL) {
		*sp = '\0';
		snprintf(unit, usize, "%s", sp + 1);
	} else if (k->kind == MRLG_KEY_LIST && k->shown[0] != '\0') {
		/* "0.57 mm, 0.59 mm" -> "0.57, 0.59" and "mm" */
		char *o = buf, *in = buf, *hit;
		size_t ul = strlen(k->shown);

		while ((hit = strstr(in, k->shown)) != NULL) {
			size_t len = (size_t)(hit - in);

			memmove(o, in, len);
			o += len;
			in = hit + ul;
			if (o > buf && o[-1] == ' ')
				o--;
		}
		memmove(o, in, strlen(in) + 1);
		snprintf(unit, usize, "%s", k->shown);
	}
	snprintf(value, vsize, "%s", buf);
}

void
table1_source(const struct mrlg_case *c, size_t i, char *buf, size_t size)
{
	if (c->line[i] > 0)
		snprintf(buf, size, "line %d", c->line[i]);
	else
		snprintf(buf, size, "%s", c->line[i] < 0 ? "--set" : "default");
}
