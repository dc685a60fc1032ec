/* tables.c - Table 2 from the engine's quantity table, and Table 1's cells. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tables.h"
#include "units.h"

size_t
table2_rows(const struct mrlg_flow *f, struct table2_row *rows)
{
	const struct mrlg_qty *t;
	struct mrlg_limits lim;
	struct table2_row *r;
	size_t i, n, k = 0;

	t = mrlg_qty_design(&n);
	mrlg_flow_limits(f, &lim);
	for (i = 0; i < n && k < TABLE2_MAX; i++) {
		if (!(t[i].flags & MRLG_QTY_TABLE2))
			continue;
		r = &rows[k++];
		memset(r, 0, sizeof *r);
		r->q = &t[i];
		snprintf(r->key, sizeof r->key, "valve.%s", t[i].key);
		r->si = mrlg_qty_si(&t[i], &f->valve);
		r->value = mrlg_qty_shown(&t[i], r->si);
		mrlg_qty_format(&t[i], r->si, r->text, sizeof r->text);
		mrlg_qty_limit_text(&t[i], &lim, r->limit, sizeof r->limit);
		r->judged = t[i].limit != MRLG_LIMIT_NONE;
		r->verdict = mrlg_qty_judge(&t[i], &f->valve, &lim);
	}
	return k;
}

const char *
table2_status(const struct table2_row *r)
{
	return r->judged ? mrlg_verdict_name(r->verdict) : "";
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
unit_plain(const char *unit, char *out, size_t size)
{
	if (unit[0] == '\0' || strcmp(unit, "1") == 0)
		snprintf(out, size, "-");
	else if (strcmp(unit, "ohm") == 0)
		snprintf(out, size, "Ω");
	else
		snprintf(out, size, "%s", unit);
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

/* A real value in the unit people read key k in, to 6 digits ("8e+06",
 * "3120 N"); the tyre constant's unit depends on its exponent (N/m^r). */
static void
table1_real(const struct mrlg_key *k, double si, char *buf, size_t size)
{
	double v = si;

	if (k->shown[0] != '\0' && mrlg_units_from_si(si, k->unit, k->shown, &v, NULL) == 0)
		snprintf(buf, size, "%.6g %s", v, k->shown);
	else
		snprintf(buf, size, "%.6g", si);
}

void
table1_value(const struct mrlg_flow *f, const struct mrlg_key *k, char *value, size_t vsize,
    char *unit, size_t usize)
{
	const struct mrlg_case *c = &f->c;
	char buf[512], *sp;
	const char *from;
	double si;

	if (k->kind == MRLG_KEY_REAL) {
		if (!mrlg_flow_input_used(f, k, &si, &from))
			si = *(const double *)((const char *)c + k->offset);
		table1_real(k, si, buf, sizeof buf);
	} else {
		mrlg_case_format(c, k, buf, sizeof buf);
	}
	unit[0] = '\0';
	if (k->kind == MRLG_KEY_REAL && (sp = strchr(buf, ' ')) != NULL) {
		*sp = '\0';
		snprintf(unit, usize, "%s", sp + 1);
	} else if (k->kind == MRLG_KEY_REAL && k->unit_text != NULL) {
		snprintf(unit, usize, "%s", k->unit_text);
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
table1_source(const struct mrlg_flow *f, size_t i, char *buf, size_t size)
{
	const struct mrlg_case *c = &f->c;
	const struct mrlg_key *k = &mrlg_case_keys(&(size_t){ 0 })[i];
	char where[32], placeholder[64];
	const char *from;
	double si;

	if (c->line[i] > 0)
		snprintf(where, sizeof where, "line %d", c->line[i]);
	else
		snprintf(where, sizeof where, "%s", c->line[i] < 0 ? "--set" : "default");
	if (k->kind == MRLG_KEY_REAL && mrlg_flow_input_used(f, k, &si, &from)) {
		mrlg_case_format(c, k, placeholder, sizeof placeholder);
		snprintf(buf, size, "from %s (%s: %s)", from, where, placeholder);
	} else {
		snprintf(buf, size, "%s", where);
	}
}
