/* test-case.c - case files: a written case reads back to the same values;
 * units convert; lists take their trailing unit. */
#include <config.h>

#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "check.h"
#include "units.h"

static void
test_units(void)
{
	static const struct { const char *text, *unit; double want; } cases[] = {
		{ "0.59 mm", "m", 0.59e-3 }, { "9.5 bar", "Pa", 9.5e5 }, { "170 cm3", "m3", 170e-6 },
		{ "10.18 cm2", "m2", 10.18e-4 }, { "1.7 GPa", "Pa", 1.7e9 }, { "55 kPa", "Pa", 55e3 },
		{ "236 kA/m", "A/m", 236e3 }, { "0.1 Pa s", "Pa s", 0.1 }, { "2.43 m/s", "m/s", 2.43 },
		{ "473 kg", "kg", 473 }, { "2e-3", "m3/s", 2e-3 }, { "0.59mm", "m", 0.59e-3 },
	};
	char what[96];
	double v;
	size_t i;

	for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		snprintf(what, sizeof what, "'%s' in %s", cases[i].text, cases[i].unit);
		v = NAN;
		mrlg_units_to_si(cases[i].text, cases[i].unit, &v, NULL);
		check_rel(v, cases[i].want, 1e-12, what);
	}
}

static void
test_round_trip(void)
{
	struct mrlg_case a, b;
	const struct mrlg_key *keys;
	char *text = NULL, *cause = NULL;
	size_t len = 0, n, i;
	FILE *fp;
	int same = 1;

	if (mrlg_case_builtin(&a, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	check_abs(a.tau_levels.n, 3, 0, "'0, 6, 55 kPa' has three values");
	check_rel(a.tau_levels.v[1], 6e3, 1e-15, "a bare number in a list takes the list's unit");
	fp = open_memstream(&text, &len);
	mrlg_case_write(&a, fp, NULL);
	fclose(fp);
	if (mrlg_case_read_text(&b, text, len, "written", "", &cause) != 0)
		printf("# %s\n", cause);
	keys = mrlg_case_keys(&n);
	for (i = 0; i < n; i++) {
		const char *pa = (const char *)&a + keys[i].offset, *pb = (const char *)&b + keys[i].offset;
		int eq;

		if (keys[i].kind == MRLG_KEY_REAL)
			eq = fabs(*(const double *)pa - *(const double *)pb) <=
			    1e-14 * fabs(*(const double *)pa);
		else if (keys[i].kind == MRLG_KEY_INT)
			eq = *(const int *)pa == *(const int *)pb;
		else if (keys[i].kind == MRLG_KEY_TEXT)
			eq = strcmp(pa, pb) == 0;
		else
			eq = memcmp(pa, pb, sizeof(struct mrlg_list)) == 0 ||
			    fabs(((const struct mrlg_list *)pa)->v[0] - ((const struct mrlg_list *)pb)->v[0]) < 1e-18;
		if (!eq)
			printf("# %s.%s differs after the round trip\n", keys[i].section, keys[i].name);
		same &= eq;
	}
	check_true(same, "a written case reads back to the same values");
	free(text);
	free(cause);
}

int
main(void)
{
	test_units();
	test_round_trip();
	return check_done();
}
