/* test-case.c - case files: a written case reads back to the same values;
 * units convert; lists take their trailing unit; what the reader keeps for
 * the process (unit converters, the built-in curves and case) gives what a
 * fresh reading gives, from several threads too. */
#include <config.h>

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "case.h"
#include "check.h"
#include "material.h"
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

/* Unit spellings and their size in SI, for conversions between any two of
 * a kind: 11 x 11 + 11 x 11 + 7 x 7 = 291 pairs, more than the converter
 * table's 256 slots, so pairs give way to others and come back. */
static const struct unit_kind {
	const char *si;
	const char *name[11];
	double size[11];
} unit_kinds[] = {
	{ "m", { "m", "mm", "cm", "km", "um", "nm", "dm", "Mm", "Gm", "pm", "fm" },
	    { 1, 1e-3, 1e-2, 1e3, 1e-6, 1e-9, 1e-1, 1e6, 1e9, 1e-12, 1e-15 } },
	{ "m2", { "m2", "mm2", "cm2", "km2", "um2", "nm2", "dm2", "Mm2", "Gm2", "pm2", "fm2" },
	    { 1, 1e-6, 1e-4, 1e6, 1e-12, 1e-18, 1e-2, 1e12, 1e18, 1e-24, 1e-30 } },
	{ "Pa", { "Pa", "kPa", "MPa", "GPa", "bar", "mbar", "hPa" },
	    { 1, 1e3, 1e6, 1e9, 1e5, 1e2, 1e2 } },
};

/* Every pair of a kind, converted three times: the first and the later
 * conversions (from the table, or made again after giving way) agree to
 * the bit, and with the sizes above.  Returns the number of mismatches. */
static int
units_all_pairs(int quiet)
{
	char text[64];
	double v, first;
	size_t k, i, j;
	int round, bad = 0;

	for (k = 0; k < sizeof unit_kinds / sizeof unit_kinds[0]; k++) {
		const struct unit_kind *u = &unit_kinds[k];

		for (i = 0; i < 11 && u->name[i] != NULL; i++) {
			for (j = 0; j < 11 && u->name[j] != NULL; j++) {
				snprintf(text, sizeof text, "2.5 %s", u->name[i]);
				first = NAN;
				for (round = 0; round < 3; round++) {
					v = NAN;
					if (mrlg_units_from_si(2.5 * u->size[i], u->si, u->name[j], &v,
					    NULL) != 0 || !(fabs(v - 2.5 * u->size[i] / u->size[j]) <=
					    1e-14 * fabs(v)) || (round > 0 && v != first)) {
						if (!quiet)
							printf("# %s to %s: %.17g\n", u->name[i],
							    u->name[j], v);
						bad++;
					}
					if (round == 0)
						first = v;
				}
				v = NAN;
				mrlg_units_to_si(text, u->si, &v, NULL);
				if (!(fabs(v - 2.5 * u->size[i]) <= 1e-14 * v))
					bad++;
			}
		}
	}
	return bad;
}

/* A spelling too long for the converter table: udunits2 parses it each time. */
#define UNITS_LONG "millimeter millimeter millimeter / millimeter / millimeter"

static void *
units_thread(void *arg)
{
	int *bad = arg, r, i;
	double v;

	for (r = 0; r < 20; r++) {
		*bad += units_all_pairs(1);
		for (i = 0; i < 100; i++) {
			v = NAN;
			mrlg_units_to_si("4 " UNITS_LONG, "m", &v, NULL);
			*bad += !(fabs(v - 4e-3) <= 1e-15);
		}
	}
	return NULL;
}

static void
test_units_kept(void)
{
	pthread_t th[4];
	int bad[4] = { 0 }, i, started = 0, total = 0;
	char *c1 = NULL, *c2 = NULL;
	double v;

	check_true(units_all_pairs(0) == 0, "291 unit pairs (more than the converter table "
	    "holds), each converted three times: the same bits each time, the sizes of the "
	    "units' definitions");
	mrlg_units_to_si("3 kg", "m", &v, &c1);
	mrlg_units_to_si("3 kg", "m", &v, &c2);
	check_true(c1 && c2 && strcmp(c1, c2) == 0 && strcmp(c1, "unit 'kg' cannot be converted "
	    "to m") == 0, "a refused conversion says the same the second time (kept refusal)");
	free(c1);
	free(c2);
	c1 = c2 = NULL;
	mrlg_units_to_si("3 furlongz", "m", &v, &c1);
	mrlg_units_to_si("3 furlongz", "m", &v, &c2);
	check_true(c1 && c2 && strcmp(c1, c2) == 0 && strcmp(c1, "unknown unit 'furlongz'") == 0,
	    "an unknown unit is unknown the second time too");
	free(c1);
	free(c2);
	/* udunits2's parser is not reentrant: four threads at once, each
	 * meeting pairs the others evict, must all convert right. */
	for (i = 0; i < 4; i++)
		started += pthread_create(&th[i], NULL, units_thread, &bad[i]) == 0;
	for (i = 0; i < started; i++) {
		pthread_join(th[i], NULL);
		total += bad[i];
	}
	check_true(started == 4 && total == 0, "4 threads x 20 x (291 unit pairs + 100 parses "
	    "of '" UNITS_LONG "') at once: every conversion right");
}

/* The built-in curves are made once and shared; a case's own curve file is
 * read again at each load (it may have changed). */
static void
test_curves_kept(void)
{
	struct mrlg_case c;
	struct mrlg_materials m1, m2;
	char dir[] = "/tmp/mrlg-test-case.XXXXXX", path[sizeof dir + 16], *cause = NULL;
	double h1, h2;
	FILE *fp;
	int ok;

	if (mrlg_case_builtin(&c, &cause) != 0 || mrlg_materials_load(&m1, &c, &cause) != 0 ||
	    mrlg_materials_load(&m2, &c, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	check_true(m1.steel_H_of_B == m2.steel_H_of_B && m1.fluid_H_of_tau == m2.fluid_H_of_tau,
	    "two loads of the built-in curves share them");
	h1 = mrlg_curve_eval(m1.fluid_H_of_tau, 55e3, NULL);
	mrlg_materials_free(&m1);
	check_true(mrlg_curve_eval(m2.fluid_H_of_tau, 55e3, NULL) == h1 && h1 == 236e3,
	    "freeing one leaves the other's curves whole: H(55 kPa) = 236 kA/m");
	mrlg_materials_free(&m2);

	if (mkdtemp(dir) == NULL)
		return;
	snprintf(path, sizeof path, "%s/own.bh", dir);
	snprintf(c.dir, sizeof c.dir, "%s", dir);
	snprintf(c.steel_curve, sizeof c.steel_curve, "own.bh");
	ok = (fp = fopen(path, "w")) != NULL;
	if (ok) {
		fputs("0 0\n1000 1\n2000 1.5\n", fp);
		fclose(fp);
	}
	ok = ok && mrlg_materials_load(&m1, &c, &cause) == 0;
	h1 = ok ? mrlg_curve_eval(m1.steel_H_of_B, 1.0, NULL) : NAN;
	if (ok)
		mrlg_materials_free(&m1);
	ok = ok && (fp = fopen(path, "w")) != NULL;
	if (ok) {
		fputs("0 0\n3000 1\n4000 1.5\n", fp);
		fclose(fp);
	}
	ok = ok && mrlg_materials_load(&m1, &c, &cause) == 0;
	h2 = ok ? mrlg_curve_eval(m1.steel_H_of_B, 1.0, NULL) : NAN;
	if (ok)
		mrlg_materials_free(&m1);
	check_true(ok && h1 == 1000 && h2 == 3000, "a case's own curve file is read again "
	    "at each load: H(1 T) = 1000 A/m, then 3000 A/m after the file changed");
	if (cause != NULL)
		printf("# %s\n", cause);
	free(cause);
	unlink(path);
	rmdir(dir);
}

/* The built-in case is read once; each copy is the same. */
static void
test_builtin_kept(void)
{
	struct mrlg_case *a = malloc(sizeof *a), *b = malloc(sizeof *b);
	char *cause = NULL;

	if (a == NULL || b == NULL || mrlg_case_builtin(a, &cause) != 0) {
		printf("Bail out! %s\n", cause ? cause : "out of memory");
		exit(1);
	}
	a->Pa0 = 1;	/* a caller's change stays in the caller's copy */
	mrlg_case_builtin(b, NULL);
	check_true(b->Pa0 != 1 && strcmp(b->file, MRLG_CASE_BUILTIN_FILE) == 0,
	    "the built-in case is handed out as a copy");
	free(a);
	free(b);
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

/* Assignments a[0..n-1] to c are refused and leave it byte for byte was. */
static void
set_all_refused(struct mrlg_case *c, const struct mrlg_case *was, const char *const *a,
    size_t n, const char *what)
{
	char text[160], *why = NULL;
	int rc = mrlg_case_set_all(c, a, n, &why);

	snprintf(text, sizeof text, "%s: the case is as it was, byte for byte", what);
	check_true(rc != 0 && memcmp(c, was, sizeof *c) == 0, text);
	printf("# %s\n", why ? why : "(no cause)");
	free(why);
}

/* A set of assignments that fails, at its last assignment or at the check
 * of the whole case, leaves the case as it was, byte for byte: values, the
 * lines they came from, the [survey] entries, a key assigned twice. */
static void
test_set_all_undone(void)
{
	static const char *const fail_last[] = {
		"strut.Pa0=12 bar", "survey.impact.Vsink=normal(2 m/s, 0.4 m/s)",
		"case.name=changed", "impact.r=1.5", "strut.Pa0=13 bar",
		"survey.impact.Vsink=uniform(1 m/s, 3 m/s)", "survey.impact.mp=uniform(400, 500 kg)",
		"impact.Vsink=fast",
	};
	static const char *const fail_check[] = {
		"preliminary.h_min=0.9 mm", "survey.fluid.mu=list(0.1 Pa s, 0.2 Pa s)",
		"preliminary.h_max=0.8 mm",
	};
	static const char *const good[] = {
		"strut.Pa0=12 bar", "survey.impact.Vsink=normal(2 m/s, 0.4 m/s)", "strut.Pa0=13 bar",
	};
	struct mrlg_case *c = malloc(sizeof *c), *was = malloc(sizeof *was);
	char *why = NULL;
	int rc;

	if (mrlg_case_builtin(c, &why) != 0) {
		printf("Bail out! %s\n", why);
		exit(1);
	}
	memcpy(was, c, sizeof *c);
	set_all_refused(c, was, fail_last, sizeof fail_last / sizeof fail_last[0],
	    "8 assignments, the last refused");
	set_all_refused(c, was, fail_check, sizeof fail_check / sizeof fail_check[0],
	    "3 assignments that fail the case's check");
	rc = mrlg_case_set_all(c, good, sizeof good / sizeof good[0], &why);
	check_true(rc == 0 && c->Pa0 == 13e5 && c->n_vary == was->n_vary + 1 &&
	    strcmp(c->vary[c->n_vary - 1].dist, "normal(2 m/s, 0.4 m/s)") == 0,
	    "3 assignments that hold: the last of a key given twice stays, the entry added");
	free(why);
	free(c);
	free(was);
}

int
main(void)
{
	test_units();
	test_units_kept();
	test_curves_kept();
	test_builtin_kept();
	test_round_trip();
	test_set_all_undone();
	return check_done();
}
