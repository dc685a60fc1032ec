/* format.c - case values as the editor shows them: in the unit people read
 * them in, to six significant digits. */
#include <config.h>

#include <stdio.h>
#include <string.h>

#include "tui.h"
#include "units.h"

/* One number in the shown unit, without the unit. */
static void
shown_number(double si, const struct mrlg_key *k, char *buf, size_t size)
{
	double v = si;

	if (k->shown[0] != '\0' && mrlg_units_from_si(si, k->unit, k->shown, &v, NULL) != 0)
		v = si;
	snprintf(buf, size, "%.6g", v);
}

void
tui_format_value(const struct mrlg_case *c, const struct mrlg_key *k, char *buf, size_t size)
{
	const void *slot = (const char *)c + k->offset;
	const struct mrlg_list *list;
	char num[64];
	size_t used = 0;
	int i;

	if (size == 0)
		return;
	buf[0] = '\0';
	switch (k->kind) {
	case MRLG_KEY_TEXT:
	case MRLG_KEY_INT:
		mrlg_case_format(c, k, buf, size);
		return;
	case MRLG_KEY_REAL:
		shown_number(*(const double *)slot, k, num, sizeof num);
		snprintf(buf, size, "%s%s%s", num, k->shown[0] ? " " : "", k->shown);
		return;
	case MRLG_KEY_LIST:
		list = slot;
		for (i = 0; i < list->n && used + 1 < size; i++) {
			shown_number(list->v[i], k, num, sizeof num);
			used += (size_t)snprintf(buf + used, size - used, "%s%s", i ? ", " : "", num);
		}
		if (used + 1 < size && k->shown[0] != '\0' && list->n > 0)
			snprintf(buf + used, size - used, " %s", k->shown);
		return;
	}
}
