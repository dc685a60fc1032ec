/* powtab.c - the tables of powtab.h. */
#include <config.h>

#include <math.h>
#include <string.h>

#include "powtab.h"

void
mrlg_powtab_clear(struct mrlg_powtab *t, double r)
{
	double b = 1.0;
	int i;

	if (t->valid && t->r == r)
		return;
	t->r = r;
	t->valid = 1;
	t->tables = fabs(r) <= MRLG_POWTAB_R_MAX;
	/* 0 marks an entry not yet made (every one is positive). */
	memset(t->e, 0, sizeof t->e);
	memset(t->m, 0, sizeof t->m);
	for (i = 0; i < MRLG_POWTAB_NJ; i++)
		t->inv[i] = 1.0 / (1.0 + (double)i / MRLG_POWTAB_NJ);
	for (i = 0; i < MRLG_POWTAB_NB; i++) {
		b *= (r - i) / (i + 1.0);	/* C(r, i + 1) */
		t->b[i] = b;
	}
}

double
mrlg_powtab_fill(struct mrlg_powtab *t, int e, int j)
{
	double mj = 1.0 + (double)j / MRLG_POWTAB_NJ;

	if (t->e[e] == 0.0)
		t->e[e] = pow(ldexp(1.0, e + MRLG_POWTAB_E_MIN), t->r);	/* exact base */
	if (t->m[j] == 0.0)
		t->m[j] = pow(mj, t->r);
	return t->e[e] * t->m[j];
}

void
mrlg_powtab_make(struct mrlg_powtab *t, double r)
{
	int e, j;

	t->valid = 0;
	mrlg_powtab_clear(t, r);
	for (e = 0; e < MRLG_POWTAB_NE; e++)
		for (j = 0; j < MRLG_POWTAB_NJ; j++)
			if (e == 0 || j == 0)
				mrlg_powtab_fill(t, e, j);
}
