/* key-list.c - every case-file key as one tab-separated line: the text that
 * mrlg-report --keys prints and from which mrlg-case(5) is generated.  It
 * needs the engine only, so the manual page is made in builds without the
 * report too (man/keys.c). */
#include <config.h>

#include "case.h"
#include "key-list.h"
#include "units.h"

/* A range bound in the unit people read the key in. */
static void
format_bound(const struct mrlg_key *k, double si, char *buf, size_t size)
{
	double v = si;

	if (si >= 1e300) {
		snprintf(buf, size, "-");
		return;
	}
	if (k->kind == MRLG_KEY_INT) {
		/* A whole number in full: 1e+09 would not read back as one. */
		snprintf(buf, size, "%.0f", si);
		return;
	}
	if (k->shown[0] != '\0')
		mrlg_units_from_si(si, k->unit, k->shown, &v, NULL);
	snprintf(buf, size, "%s%.6g", k->min_open && si == k->min ? ">" : "", v);
}

void
key_list(FILE *fp)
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
		    keys[i].shown[0] ? keys[i].shown : keys[i].unit_text ? keys[i].unit_text : "-",
		    keys[i].def ? keys[i].def : "(required)",
		    lo, hi, keys[i].help);
	}
}
