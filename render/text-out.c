/* text-out.c - the summary and Tables 1 and 2 as aligned text. */
#include <config.h>

#include <string.h>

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
text_table1(FILE *fp, const struct mrlg_case *c)
{
	const struct mrlg_key *keys;
	char dotted[64], value[512], symbol[64], source[32];
	size_t n, i;

	keys = mrlg_case_keys(&n);
	fprintf(fp, "Table 1: inputs as used (%s)\n\n", c->file);
	fprintf(fp, "%-22s %-10s %-26s %s\n", "key", "symbol", "value", "source");
	for (i = 0; i < n; i++) {
		snprintf(dotted, sizeof dotted, "%s.%s", keys[i].section, keys[i].name);
		strip_markup(keys[i].symbol, symbol, sizeof symbol);
		mrlg_case_format(c, &keys[i], value, sizeof value);
		if (c->line[i] > 0)
			snprintf(source, sizeof source, "line %d", c->line[i]);
		else
			snprintf(source, sizeof source, "%s", c->line[i] < 0 ? "--set" : "default");
		fprintf(fp, "%-22s %-10s %-26s %s\n", dotted, symbol, value, source);
	}
}

static const char *
met(int ok)
{
	return ok ? "met" : "NOT MET";
}

void
text_table2(FILE *fp, const struct mrlg_flow *f)
{
	const struct mrlg_design *d = &f->valve;
	const struct mrlg_case *c = &f->c;
	const char *rating = d->current == MRLG_CURRENT_RATED ? "met" :
	    d->current == MRLG_CURRENT_SHORT_TIME ? "short-time only" : "NOT MET";
	char limit[64];

	fprintf(fp, "Table 2: geometry and key performance indicators of the valve\n\n");
	fprintf(fp, "%-44s %-10s %10s  %s\n", "parameter", "unit", "value", "limit");
	fprintf(fp, "%-44s %-10s %10.4g\n", "Length of 1 valve (stage), l/n", "mm", d->geo.stage_l * 1e3);
	fprintf(fp, "%-44s %-10s %10d\n", "Stage number, n", "-", d->geo.stages);
	fprintf(fp, "%-44s %-10s %10d\n", "Wrap number", "-", d->geo.wraps);
	fprintf(fp, "%-44s %-10s %10.4g\n", "Valve gap height, h", "mm", d->geo.h * 1e3);
	fprintf(fp, "%-44s %-10s %10.4g\n", "Bobbin core radius, ta", "mm", d->geo.ta * 1e3);
	fprintf(fp, "%-44s %-10s %10.4g\n", "Flange height, tb", "mm", d->geo.tb * 1e3);
	fprintf(fp, "%-44s %-10s %10.4g\n", "Mean valve diameter, d", "mm", d->geo.d * 1e3);
	fprintf(fp, "%-44s %-10s %10.4g\n", "Valve diameter, D", "mm", d->geo.D * 1e3);
	fprintf(fp, "%-44s %-10s %10d\n", "Number of turns per stage, N", "-", d->geo.turns);
	fprintf(fp, "%-44s %-10s %10.3g\n", "Dimensionless valve length, alpha", "-", d->geo.alpha);
	snprintf(limit, sizeof limit, "< %.3g T: %s", c->Bs_max, met(d->Bs_ok));
	fprintf(fp, "%-44s %-10s %10.3g  %s\n", "Flux density in the steel, Bs", "T", d->mag.Bs, limit);
	snprintf(limit, sizeof limit, "<= %.3g A (short-time %.3g A): %s", c->I_rating, c->I_short, rating);
	fprintf(fp, "%-44s %-10s %10.3g  %s\n", "Current to achieve tau_y,max, I", "A", d->mag.current, limit);
	fprintf(fp, "%-44s %-10s %10.3g\n", "Power to achieve tau_y,max, P", "W", d->mag.power);
	fprintf(fp, "%-44s %-10s %10.3g\n", "Supply voltage, stages in series", "V", d->mag.v_series);
	fprintf(fp, "%-44s %-10s %10.3g\n", "Supply voltage, stages in parallel", "V", d->mag.v_parallel);
	fprintf(fp, "%-44s %-10s %10.3g\n", "Maximum pressure drop at tau_y,max, dPmax", "MPa", d->dp_max * 1e-6);
	fprintf(fp, "%-44s %-10s %10.3g\n", "Control ratio, lambda", "-", d->control_ratio);
	snprintf(limit, sizeof limit, "< %.4g: %s", c->Re_max, met(d->Re_ok));
	fprintf(fp, "%-44s %-10s %10.3g  %s\n", "Reynolds number, Re", "-", d->reynolds, limit);
	fprintf(fp, "%-44s %-10s %10.3g\n", "Time constant, tau", "ms", d->mag.tau * 1e3);
	fprintf(fp, "\nIndicators at Q_max = %.4g m3/s and tau_y,max = %.4g kPa.\n", d->Q,
	    c->tau_y_max * 1e-3);
}

/* A range bound in the unit people read the key in. */
static void
format_bound(const struct mrlg_key *k, double si, char *buf, size_t size)
{
	double v = si;

	if (si >= 1e300) {
		snprintf(buf, size, "-");
		return;
	}
	if (k->shown[0] != '\0')
		mrlg_units_from_si(si, k->unit, k->shown, &v, NULL);
	snprintf(buf, size, "%s%.6g", k->min_open && si == k->min ? ">" : "", v);
}

void
text_keys(FILE *fp)
{
	const struct mrlg_key *keys;
	char lo[32], hi[32];
	size_t n, i;

	keys = mrlg_case_keys(&n);
	fprintf(fp, "key\tunit\tdefault\tmin\tmax\thelp\n");
	for (i = 0; i < n; i++) {
		if (keys[i].kind == MRLG_KEY_TEXT) {
			snprintf(lo, sizeof lo, "-");
			snprintf(hi, sizeof hi, "-");
		} else {
			format_bound(&keys[i], keys[i].min, lo, sizeof lo);
			format_bound(&keys[i], keys[i].max, hi, sizeof hi);
		}
		fprintf(fp, "%s.%s\t%s\t%s\t%s\t%s\t%s\n", keys[i].section, keys[i].name,
		    keys[i].shown[0] ? keys[i].shown : "-", keys[i].def ? keys[i].def : "(required)",
		    lo, hi, keys[i].help);
	}
}
