/* text-out.c - the summary and Tables 1 and 2 as aligned text. */
#include <config.h>

#include <string.h>

#include "tables.h"
#include "text-out.h"
#include "units.h"

#define MAX_QUANTITIES 256

void
text_summary(FILE *fp, const struct mrlg_flow *f)
{
	struct mrlg_quantity q[MAX_QUANTITIES];
	size_t n = mrlg_flow_quantities(f, q, MAX_QUANTITIES), i;

	for (i = 0; i < n && i < MAX_QUANTITIES; i++)
		fprintf(fp, "%s\t%.6g\t%s\n", q[i].key, q[i].value, q[i].unit);
}

/* Pango markup without its tags, for plain text. */
static void
strip_markup(const char *in, char *out, size_t size)
{
	size_t o = 0;
	int tag = 0;

	for (; *in != '\0' && o + 1 < size; in++) {
		if (*in == '<')
			tag = 1;
		else if (*in == '>')
			tag = 0;
		else if (!tag)
			out[o++] = *in;
	}
	out[o] = '\0';
}

void
text_table1(FILE *fp, const struct mrlg_flow *f)
{
	const struct mrlg_key *keys;
	char dotted[64], value[512], unit[64], shown[600], symbol[64], source[160];
	size_t n, i;

	keys = mrlg_case_keys(&n);
	fprintf(fp, "Table 1: inputs as used (%s)\n\n", f->c.file);
	fprintf(fp, "%-22s %-10s %-26s %s\n", "key", "symbol", "value", "source");
	for (i = 0; i < n; i++) {
		snprintf(dotted, sizeof dotted, "%s.%s", keys[i].section, keys[i].name);
		strip_markup(keys[i].symbol, symbol, sizeof symbol);
		table1_value(f, &keys[i], value, sizeof value, unit, sizeof unit);
		snprintf(shown, sizeof shown, "%s%s%s", value, unit[0] ? " " : "", unit);
		table1_source(f, i, source, sizeof source);
		fprintf(fp, "%-22s %-10s %-26s %s\n", dotted, symbol, shown, source);
	}
}

/* s left-aligned in width columns, counting UTF-8 characters, not bytes. */
static void
pad(FILE *fp, const char *s, int width)
{
	int n = 0;
	const char *p;

	for (p = s; *p; p++)
		n += ((unsigned char)*p & 0xc0) != 0x80;
	fputs(s, fp);
	for (; n < width; n++)
		fputc(' ', fp);
}

void
text_table2(FILE *fp, const struct mrlg_flow *f)
{
	struct table2_row rows[TABLE2_MAX];
	size_t n = table2_rows(f, rows), i;
	char label[160], unit[16], param[200];

	fprintf(fp, "Table 2: geometry and key performance indicators of the valve\n\n");
	fprintf(fp, "%-46s %-6s %10s  %-28s %s\n", "parameter", "unit", "value", "limit", "status");
	for (i = 0; i < n; i++) {
		markup_plain(rows[i].q->title, label, sizeof label);
		unit_plain(rows[i].q->shown, unit, sizeof unit);
		snprintf(param, sizeof param, "%s%s%s", label, rows[i].q->plain[0] ? ", " : "",
		    rows[i].q->plain);
		pad(fp, param, 47);
		pad(fp, unit, 7);
		fprintf(fp, "%10s", rows[i].text);
		if (rows[i].limit[0]) {
			fputs("  ", fp);
			pad(fp, rows[i].limit, 29);
			fputs(table2_status(&rows[i]), fp);
		}
		fputc('\n', fp);
	}
	fprintf(fp, "\nIndicators at Q_max = %.4g m3/s and tau_y,max = %.4g kPa.\n", f->Q_max,
	    mrlg_show(MRLG_SHOW_STRESS, f->c.tau_y_max));
}
